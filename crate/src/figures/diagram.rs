//! The model, drawn (issue 12): the car of the paper's Fig. 2 (Mixson & Steiner 1969) as a
//! diagram that follows the parameters. The car body is a beam of length L on two trucks at x_t
//! and L − x_t from its front end, each on a secondary spring and damper (f_s, n_s); the
//! transformer (W_g) hangs under it at x_g on its own spring and damper (f_g, n_g); the track is
//! the input. For the extended car (docs/model.md §14) each truck is a bogie (W_t) with two
//! axles at its centre ± a on a primary suspension (f_p, n_p), and the body also pitches (its
//! radius of gyration r) and bends with damping n_B.
//!
//! Drawn to scale along x: every position (the body's ends, the trucks, the transformer, the
//! axles) is its value in the display units, mapped linearly to pixels. The heights are a
//! schematic stack (the body, the suspensions, the trucks, the track), in pixels of a 640-wide
//! drawing. Springs are zig-zags, dampers dashpots. Every symbol is a [`Label`] with the
//! state key of the control that sets it; [`diagram_frame`] places the labels in pixels (so the
//! page can lay buttons over them) and [`draw_diagram`] draws the same boxes on any plotters
//! backend (a canvas in the page, SVG for the export).

use crate::car::extended::ExtendedCar;
use crate::figures::plot::FigureError;
use crate::figures::FigureId;
use crate::units::{Quantity, Units};
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use serde::Serialize;

/// Nominal drawing size in pixels: every height and pixel offset below is at this size, scaled
/// to the drawing's (by the smaller of width/640 and height/256).
pub const NOMINAL_WIDTH_PX: f64 = 640.0;
pub const NOMINAL_HEIGHT_PX: f64 = 240.0;
/// Margins left and right of the car's to-scale span, nominal pixels.
const MARGIN_PX: f64 = 26.0;
/// A label's nominal font size, pixels (scaled with the drawing and the page's text scale).
const LABEL_FONT_PX: f64 = 11.0;
/// The advance of a character of a sans-serif font in font sizes, generous (DejaVu Sans's, wider
/// than Arial's): a label's box is estimated from it (plotters measures text only through a
/// canvas in wasm), and the text drawn inside.
fn char_em(c: char) -> f64 {
    match c {
        ' ' | '.' | ',' | '(' | ')' | '/' | '\'' | 'i' | 'l' | 'j' | 't' | 'f' | 'r' => 0.36,
        '0'..='9' | '=' | '_' => 0.64,
        'm' | 'w' | 'W' | 'M' => 0.9,
        'A'..='Z' => 0.7,
        _ => 0.6,
    }
}

// The schematic stack, nominal pixels from the top.
const Y_L_DIM: f64 = 32.0;
const Y_BODY: [f64; 2] = [52.0, 76.0];
const Y_TRUCK_TOP: f64 = 134.0;
/// The extended car's bogie frames sit higher, to leave room for the primary suspension.
const Y_BOGIE_TOP: f64 = 118.0;
const Y_TRANSFORMER: [f64; 2] = [112.0, 132.0];
const Y_TRACK: f64 = 172.0;
const Y_XT_DIM: f64 = 188.0;
const Y_XG_DIM: f64 = 216.0;

const BODY_FILL: [u8; 3] = [214, 220, 230];
const TRANSFORMER_FILL: [u8; 3] = [196, 226, 200];
const TRUCK_FILL: [u8; 3] = [120, 120, 120];
const INK: [u8; 3] = [30, 30, 30];
const PITCH: [u8; 3] = [30, 90, 200];

/// How a label's box sits on its anchor, horizontally.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Align {
    Left,
    Centre,
    Right,
}

/// One symbol of the model, its value and the control that sets it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Label {
    /// The symbol as the paper writes it: "x_t", "f_s", "2a".
    pub symbol: &'static str,
    /// What is drawn: "x_t = 12.5 ft".
    pub text: String,
    /// What it is, in words (the button's accessible name begins with it).
    pub name: &'static str,
    /// The page-state key of its control ("truck_ft"; "model" for the paper model's x_g, which
    /// only the extended car moves).
    pub key: &'static str,
    /// Where it is: x in display length units (to scale), y in nominal pixels from the top.
    pub at: [f64; 2],
    /// A pixel offset along x from `at` (nominal), so that a label sits beside its spring.
    pub dx_px: f64,
    pub align: Align,
}

/// A part of the drawing. x in display length units (to scale along the car), y in nominal
/// pixels from the top; `dx_px` offsets in nominal pixels.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Shape {
    /// A filled box between two x (plus a nominal pixel half-width beyond each, 0 for to-scale).
    Block {
        x: [f64; 2],
        pad_px: f64,
        y: [f64; 2],
        fill: [u8; 3],
    },
    /// A wheel (an axle's input point) resting on the track at `y`, hung from `hang_y` (the
    /// bottom of what it carries, met however the drawing's height stretches the stack).
    Wheel {
        x: f64,
        y: f64,
        r_px: f64,
        hang_y: f64,
    },
    /// A zig-zag spring from y[0] down to y[1].
    Spring { x: f64, dx_px: f64, y: [f64; 2] },
    /// A dashpot from y[0] down to y[1].
    Damper { x: f64, dx_px: f64, y: [f64; 2] },
    /// A plain line (the track, extension lines; dashed when `dashed`).
    Line { points: Vec<[f64; 2]>, dashed: bool },
    /// A dimension between two x at height y, with end ticks.
    Dimension { x: [f64; 2], y: f64 },
    /// The track: a line with hatching under it.
    Track { x: [f64; 2], y: f64 },
    /// The body's pitch: an arc with an arrowhead around (x, y).
    Pitch { x: f64, y: f64, r_px: f64 },
}

/// Where the model's points are, in display length units from the front end: what the
/// tests hold to the parameters.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Marks {
    /// The trucks' (bogies') centres: x_t and L − x_t.
    pub trucks: Vec<f64>,
    /// The transformer: x_g (L/2 in the paper's model).
    pub transformer: f64,
    /// Every axle (input point): the trucks for the paper's model, each bogie's centre ± a.
    pub axles: Vec<f64>,
    /// The body's ends: 0 and L.
    pub body: [f64; 2],
}

/// The model laid out: its parts, its labels, where its points are and a text alternative.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Diagram {
    pub id: FigureId,
    pub title: String,
    /// The extended car (bogies, axles, pitch) rather than the paper's model.
    pub extended: bool,
    /// The span drawn along x, display length units.
    pub x_range: [f64; 2],
    /// The length unit of every x ("ft" or "m").
    pub unit: &'static str,
    pub shapes: Vec<Shape>,
    pub labels: Vec<Label>,
    pub marks: Marks,
    pub description: String,
}

/// A label placed in pixels: its box (x, y from the top left, width, height).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LabelBox {
    pub symbol: &'static str,
    pub text: String,
    pub name: &'static str,
    pub key: &'static str,
    pub box_px: [f64; 4],
}

/// Where a drawn diagram's parts landed, in the drawing's pixels.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DiagramFrame {
    pub width_px: u32,
    pub height_px: u32,
    pub labels: Vec<LabelBox>,
    /// [`Marks`] in pixels along x.
    pub marks_px: Marks,
    pub font_px: f64,
}

/// The significant digits of a value as written shortest ("12.5" → 3, "153600" → 4).
fn sig_digits(v: f64) -> usize {
    let t = format!("{}", v.abs());
    let digits: String = t.chars().filter(char::is_ascii_digit).collect();
    let digits = digits.trim_start_matches('0');
    let digits = if t.contains('.') {
        digits
    } else {
        digits.trim_end_matches('0')
    };
    digits.len().max(1)
}

/// `v` (in the paper's units) in `units`: as given in US units; converted, to the digits of
/// the value it comes from, at least 3 (as the page's fields show it: 153600 lb is 69670 kg,
/// 85 ft 25.9 m).
/// A value in its own units with more than 6 significant digits (a preset's conversion from
/// metres) is shown to 4.
fn shown(v: f64, q: Quantity, units: Units) -> String {
    let f = units.factor(q);
    let sig = sig_digits(v);
    if (f == 1.0 && sig <= 6) || v == 0.0 || !v.is_finite() {
        return trim(format!("{v}"));
    }
    let x = v * f;
    let digits = if f == 1.0 { 4 } else { sig.clamp(3, 6) as i32 };
    let e = x.abs().log10().floor() as i32;
    let step = 10f64.powi(e + 1 - digits);
    let r = (x / step).round() * step;
    let decimals = (digits - 1 - e).max(0) as usize;
    trim(format!("{r:.decimals$}"))
}

fn trim(t: String) -> String {
    if t.contains('.') {
        t.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        t
    }
}

/// "f_s = 1 Hz", "n_s = 0.085", "W = 69670 kg".
fn text(symbol: &str, v: f64, q: Quantity, units: Units) -> String {
    let unit = units.symbol(q);
    let value = shown(v, q, units);
    if unit.is_empty() {
        format!("{symbol} = {value}")
    } else {
        format!("{symbol} = {value} {unit}")
    }
}

/// The model of `car` laid out in `units`: the paper's (`extended` false: trucks as input
/// points, the transformer at L/2, `car`'s extended fields unused) or the extended car.
pub fn model_diagram(car: &ExtendedCar, extended: bool, units: Units) -> Diagram {
    let c = &car.car;
    let len = units.factor(Quantity::Length);
    let l = c.length_ft * len;
    let xt = c.truck_ft * len;
    let trucks = vec![xt, l - xt];
    let xg = if extended {
        car.transformer_x_ft * len
    } else {
        l / 2.0
    };
    let a = if extended {
        car.axle_spacing_ft * len / 2.0
    } else {
        0.0
    };
    let axles: Vec<f64> = if extended {
        car.axle_positions_ft().iter().map(|x| x * len).collect()
    } else {
        trucks.clone()
    };
    let x_range = [0.0, l.max(1e-9)];
    // W_t = 0: a massless bogie on a rigid primary, whose f_p and n_p are unused.
    let rigid_primary = extended && car.bogie_weight_lb == 0.0;
    let t = |symbol, v, q| text(symbol, v, q, units);
    let unused = |text: String| {
        if rigid_primary {
            format!("{text} (unused)")
        } else {
            text
        }
    };
    let label = |symbol, text, name, key, at: [f64; 2], dx_px, align| Label {
        symbol,
        text,
        name,
        key,
        at,
        dx_px,
        align,
    };
    let mid = |y: [f64; 2]| (y[0] + y[1]) / 2.0;

    let mut shapes = vec![
        Shape::Dimension {
            x: [0.0, l],
            y: Y_L_DIM,
        },
        Shape::Block {
            x: [0.0, l],
            pad_px: 0.0,
            y: Y_BODY,
            fill: BODY_FILL,
        },
    ];
    let truck_top = if extended { Y_BOGIE_TOP } else { Y_TRUCK_TOP };
    let y_sec = [Y_BODY[1], truck_top];
    for &x in &trucks {
        shapes.push(Shape::Spring {
            x,
            dx_px: -7.0,
            y: y_sec,
        });
        shapes.push(Shape::Damper {
            x,
            dx_px: 7.0,
            y: y_sec,
        });
    }
    // The trucks and their wheels (axles) on the track.
    let wheel_r = 7.0;
    let y_wheel = Y_TRACK - wheel_r;
    if extended {
        let y_frame = [truck_top, truck_top + 9.0];
        for &x in &trucks {
            shapes.push(Shape::Block {
                x: [x - a, x + a],
                pad_px: 14.0,
                y: y_frame,
                fill: TRUCK_FILL,
            });
        }
        for &x in &axles {
            let y_pri = [y_frame[1], y_wheel - wheel_r + 1.0];
            if rigid_primary {
                // A massless bogie on a rigid primary (W_t = 0, docs/model.md §14): no spring or
                // damper, the frame stands on its axles (a rigid post).
                shapes.push(Shape::Block {
                    x: [x, x],
                    pad_px: 2.0,
                    y: y_pri,
                    fill: TRUCK_FILL,
                });
                continue;
            }
            shapes.push(Shape::Spring {
                x,
                dx_px: -5.0,
                y: y_pri,
            });
            shapes.push(Shape::Damper {
                x,
                dx_px: 5.0,
                y: y_pri,
            });
        }
    } else {
        for &x in &trucks {
            shapes.push(Shape::Block {
                x: [x, x],
                pad_px: 18.0,
                y: [Y_TRUCK_TOP, y_wheel - wheel_r + 2.0],
                fill: TRUCK_FILL,
            });
        }
    }
    for &x in &axles {
        shapes.push(Shape::Wheel {
            x,
            y: Y_TRACK,
            r_px: wheel_r,
            hang_y: y_wheel - wheel_r + 1.0,
        });
    }
    // The transformer on its spring and damper under the body.
    let y_tr_sus = [Y_BODY[1], Y_TRANSFORMER[0]];
    shapes.push(Shape::Spring {
        x: xg,
        dx_px: -7.0,
        y: y_tr_sus,
    });
    shapes.push(Shape::Damper {
        x: xg,
        dx_px: 7.0,
        y: y_tr_sus,
    });
    shapes.push(Shape::Block {
        x: [xg, xg],
        pad_px: 20.0,
        y: Y_TRANSFORMER,
        fill: TRANSFORMER_FILL,
    });
    shapes.push(Shape::Track {
        x: [x_range[0], x_range[1]],
        y: Y_TRACK,
    });
    // Extension lines down to the dimensions, then the dimensions from the front end.
    shapes.push(Shape::Line {
        points: vec![[0.0, Y_BODY[1]], [0.0, Y_XG_DIM + 4.0]],
        dashed: true,
    });
    shapes.push(Shape::Line {
        points: vec![[xt, Y_TRACK + 2.0], [xt, Y_XT_DIM + 4.0]],
        dashed: true,
    });
    shapes.push(Shape::Line {
        points: vec![[xg, Y_TRANSFORMER[1]], [xg, Y_XG_DIM + 4.0]],
        dashed: true,
    });
    shapes.push(Shape::Dimension {
        x: [0.0, xt],
        y: Y_XT_DIM,
    });
    shapes.push(Shape::Dimension {
        x: [0.0, xg],
        y: Y_XG_DIM,
    });

    let (f_s, f_b, f_g) = (c.fs_hz, c.fb_hz, c.fg_hz);
    let q_len = Quantity::Length;
    let q_w = Quantity::Weight;
    let q_f = Quantity::Frequency;
    let q_r = Quantity::Ratio;
    let mut labels = vec![
        label(
            "L",
            t("L", c.length_ft, q_len),
            "car length",
            "length_ft",
            [l / 2.0, Y_L_DIM],
            0.0,
            Align::Centre,
        ),
        label(
            "W",
            t("W", c.car_weight_lb, q_w),
            "car weight",
            "car_lb",
            [l * 0.25, mid(Y_BODY)],
            0.0,
            Align::Centre,
        ),
        label(
            "f_B",
            t("f_B", f_b, q_f),
            "first bending frequency of the body",
            "fb",
            [l * 0.75, mid(Y_BODY)],
            if extended { -4.0 } else { 0.0 },
            if extended {
                Align::Right
            } else {
                Align::Centre
            },
        ),
        label(
            "f_s",
            t("f_s", f_s, q_f),
            "secondary suspension (bounce) frequency",
            "fs",
            [xt, mid(y_sec) - 8.0],
            16.0,
            Align::Left,
        ),
        label(
            "n_s",
            t("n_s", c.ns, q_r),
            "secondary damping, a fraction of critical",
            "ns",
            [xt, mid(y_sec) + 8.0],
            16.0,
            Align::Left,
        ),
        label(
            "f_g",
            t("f_g", f_g, q_f),
            "transformer suspension frequency",
            "fg",
            [xg, mid(y_tr_sus)],
            -16.0,
            Align::Right,
        ),
        label(
            "n_g",
            t("n_g", c.ng, q_r),
            "transformer damping, a fraction of critical",
            "ng",
            [xg, mid(y_tr_sus)],
            16.0,
            Align::Left,
        ),
        label(
            "W_g",
            t("W_g", c.transformer_weight_lb, q_w),
            "transformer weight",
            "tr_lb",
            [xg, mid(Y_TRANSFORMER)],
            26.0,
            Align::Left,
        ),
        label(
            "x_t",
            t("x_t", c.truck_ft, q_len),
            "truck position from the car end",
            "truck_ft",
            [xt / 2.0, Y_XT_DIM],
            0.0,
            Align::Centre,
        ),
        if extended {
            label(
                "x_g",
                t("x_g", car.transformer_x_ft, q_len),
                "transformer position from the front end",
                "transformer_x_ft",
                [xg / 2.0, Y_XG_DIM],
                0.0,
                Align::Centre,
            )
        } else {
            label(
                "x_g",
                format!(
                    "x_g = L/2 = {} {} (the extended car moves it)",
                    shown(c.length_ft / 2.0, q_len, units),
                    units.symbol(q_len)
                ),
                "transformer position, at the centre in the paper's model: the model choice",
                "model",
                [xg / 2.0, Y_XG_DIM],
                0.0,
                Align::Centre,
            )
        },
    ];
    if extended {
        let right = trucks[1];
        let y_frame_mid = truck_top + 4.5;
        let y_pri_mid = (truck_top + 9.0 + y_wheel - wheel_r) / 2.0;
        shapes.push(Shape::Pitch {
            x: l / 2.0,
            y: mid(Y_BODY),
            r_px: 22.0,
        });
        shapes.push(Shape::Dimension {
            x: [right - a, right + a],
            y: Y_XT_DIM,
        });
        labels.extend([
            label(
                "n_B",
                t("n_B", car.nb, q_r),
                "body bending damping, a fraction of critical",
                "nb",
                [l * 0.75, mid(Y_BODY)],
                4.0,
                Align::Left,
            ),
            label(
                "r",
                format!(
                    "r = {} {} (pitch)",
                    shown(car.pitch_radius_ft, q_len, units),
                    units.symbol(q_len)
                ),
                "body pitch radius of gyration",
                "pitch_radius_ft",
                [l / 2.0, Y_BODY[0] - 9.0],
                26.0,
                Align::Left,
            ),
            label(
                "W_t",
                if rigid_primary {
                    format!("{} (massless: rigid primary)", t("W_t", 0.0, q_w))
                } else {
                    t("W_t", car.bogie_weight_lb, q_w)
                },
                "bogie weight",
                "bogie_lb",
                [trucks[0] + a, y_frame_mid],
                18.0,
                Align::Left,
            ),
            label(
                "f_p",
                unused(t("f_p", car.fp_hz, q_f)),
                "primary suspension frequency",
                "fp",
                [right - a, y_pri_mid - 7.0],
                -14.0,
                Align::Right,
            ),
            label(
                "n_p",
                unused(t("n_p", car.np, q_r)),
                "primary damping, a fraction of critical",
                "np",
                [right - a, y_pri_mid + 7.0],
                -14.0,
                Align::Right,
            ),
            label(
                "2a",
                t("2a", car.axle_spacing_ft, q_len),
                "axle spacing (bogie wheelbase)",
                "axle_spacing_ft",
                [right, Y_XT_DIM],
                0.0,
                Align::Centre,
            ),
        ]);
    }
    let unit = units.symbol(q_len);
    let labels_text: Vec<&str> = labels.iter().map(|l| l.text.as_str()).collect();
    let description = if extended {
        // Axle spacing 0: the bogie's one input is at its centre (`axle_positions_ft`).
        let axles_text = if a > 0.0 {
            format!(
                "each with two axles {} {unit} either side of its centre",
                trim(format!("{a:.3}"))
            )
        } else {
            "each with one input, at its centre (axle spacing 0)".to_string()
        };
        let primary = if rigid_primary {
            "on a rigid primary (massless bogies, W_t = 0)"
        } else {
            "on a primary suspension"
        };
        format!(
            "The extended car, drawn to scale along its length: a body of {} pitching and bending \
             on two bogies centred {} and {} {unit} from its front end, {axles_text} {primary}; \
             the transformer hangs under the body at {} {unit}. Symbols: {}.",
            shown(c.length_ft, q_len, units) + " " + unit,
            trim(format!("{:.3}", trucks[0])),
            trim(format!("{:.3}", trucks[1])),
            trim(format!("{xg:.3}")),
            labels_text.join("; ")
        )
    } else {
        format!(
            "The paper's model (its Fig. 2), drawn to scale along the car: a beam of {} on two \
             trucks {} and {} {unit} from its front end, each on a secondary spring and damper; \
             the transformer hangs under the centre on its own spring and damper; the track moves \
             both trucks alike. Symbols: {}.",
            shown(c.length_ft, q_len, units) + " " + unit,
            trim(format!("{:.3}", trucks[0])),
            trim(format!("{:.3}", trucks[1])),
            labels_text.join("; ")
        )
    };
    Diagram {
        id: FigureId::Diagram,
        title: if extended {
            "The model: the extended car (pitch, bogies, axles)".into()
        } else {
            "The model: the paper's car (its Fig. 2)".into()
        },
        extended,
        x_range,
        unit,
        shapes,
        labels,
        marks: Marks {
            trucks,
            transformer: xg,
            axles,
            body: [0.0, l],
        },
        description,
    }
}

/// The pixel mapping of a diagram drawn at `size`: the scale of its nominal pixels (sizes and
/// offsets by the width, heights by the height: a taller drawing, as a phone's, stretches the
/// stack to make room for larger labels) and x from display units to pixels.
#[derive(Clone, Copy, Debug)]
struct Geometry {
    scale: f64,
    y_scale: f64,
    x0: f64,
    x1: f64,
    left: f64,
    right: f64,
}

impl Geometry {
    fn new(d: &Diagram, (w, h): (u32, u32)) -> Geometry {
        let scale = (f64::from(w) / NOMINAL_WIDTH_PX)
            .min(f64::from(h) / NOMINAL_HEIGHT_PX)
            .max(0.1);
        Geometry {
            scale,
            y_scale: (f64::from(h) / NOMINAL_HEIGHT_PX).max(0.1),
            x0: d.x_range[0],
            x1: d.x_range[1],
            left: MARGIN_PX * scale,
            right: f64::from(w) - MARGIN_PX * scale,
        }
    }
    fn x(&self, x: f64) -> f64 {
        let span = (self.x1 - self.x0).max(1e-12);
        self.left + (x - self.x0) / span * (self.right - self.left)
    }
    fn y(&self, y: f64) -> f64 {
        y * self.y_scale
    }
    fn px(&self, v: f64) -> f64 {
        v * self.scale
    }
}

fn overlaps(a: &[f64; 4], b: &[f64; 4]) -> bool {
    a[0] < b[0] + b[2] && b[0] < a[0] + a[2] && a[1] < b[1] + b[3] && b[1] < a[1] + a[3]
}

/// The diagram's labels and marks in the pixels of a drawing of `size`, its text `text_scale`
/// times larger (0.5–4, as the figures'): each label's box from its anchor, kept inside the
/// drawing, and moved down (then up) past any label placed before it that it would cover.
pub fn diagram_frame(d: &Diagram, size: (u32, u32), text_scale: f64) -> DiagramFrame {
    let g = Geometry::new(d, size);
    let text_scale = if text_scale.is_finite() {
        text_scale.clamp(0.5, 4.0)
    } else {
        1.0
    };
    let font_px = (LABEL_FONT_PX * g.scale * text_scale).round().max(6.0);
    let (w, h) = (f64::from(size.0), f64::from(size.1));
    let shapes = obstacles(d, &g);
    let mut boxes: Vec<LabelBox> = Vec::with_capacity(d.labels.len());
    for l in &d.labels {
        let bw = (l.text.chars().map(char_em).sum::<f64>() * font_px + font_px * 0.6).round();
        let bh = (font_px * 1.3).round();
        let ax = g.x(l.at[0]) + g.px(l.dx_px);
        let x = match l.align {
            Align::Left => ax,
            Align::Centre => ax - bw / 2.0,
            Align::Right => ax - bw,
        };
        let x = x.clamp(0.0, (w - bw).max(0.0)).round();
        let y0 = (g.y(l.at[1]) - bh / 2.0)
            .clamp(0.0, (h - bh).max(0.0))
            .round();
        // The free place nearest the anchor: rows below and above, then along the row.
        let (max_x, max_y) = ((w - bw).max(0.0), (h - bh).max(0.0));
        // The free place nearest the anchor, clear of the other labels and, where the drawing
        // has room, of the springs, dampers, trucks, the transformer and the wheels too (a
        // phone's larger labels would cover them): a place that covers a shape costs as much as
        // moving a whole drawing's width away.
        let mut b = [x, y0, bw, bh];
        let mut best: Option<(f64, [f64; 4])> = None;
        let rows = (h / (bh + 1.0)).ceil() as i32;
        let cols = (w / (bw / 4.0).max(1.0)).ceil() as i32;
        for k in -rows..=rows {
            let y = (y0 + f64::from(k) * (bh + 1.0)).clamp(0.0, max_y);
            for j in -cols..=cols {
                let xx = (x + f64::from(j) * bw / 4.0).clamp(0.0, max_x);
                let trial = [xx, y, bw, bh];
                let covered = shapes.iter().filter(|o| overlaps(o, &trial)).count() as f64;
                let cost = (xx - x).abs() + 2.0 * (y - y0).abs() + covered * (w + h);
                if best.is_some_and(|(c, _)| c <= cost) {
                    continue;
                }
                if !boxes.iter().any(|o| overlaps(&o.box_px, &trial)) {
                    best = Some((cost, trial));
                }
            }
        }
        if let Some((_, trial)) = best {
            b = trial;
        }
        boxes.push(LabelBox {
            symbol: l.symbol,
            text: l.text.clone(),
            name: l.name,
            key: l.key,
            box_px: b,
        });
    }
    let to_px = |v: &[f64]| v.iter().map(|&x| g.x(x)).collect::<Vec<_>>();
    DiagramFrame {
        width_px: size.0,
        height_px: size.1,
        labels: boxes,
        marks_px: Marks {
            trucks: to_px(&d.marks.trucks),
            transformer: g.x(d.marks.transformer),
            axles: to_px(&d.marks.axles),
            body: [g.x(d.marks.body[0]), g.x(d.marks.body[1])],
        },
        font_px,
    }
}

/// The boxes (x, y, width, height in pixels) of the shapes a label should not cover: the
/// springs, dampers, trucks, bogie frames, the transformer and the wheels (not the body, which
/// carries its own labels, nor the track and the dimension lines).
fn obstacles(d: &Diagram, g: &Geometry) -> Vec<[f64; 4]> {
    let strip = |x: f64, dx_px: f64, y: &[f64; 2], half_px: f64| {
        let cx = g.x(x) + g.px(dx_px);
        let half = g.px(half_px);
        [cx - half, g.y(y[0]), 2.0 * half, g.y(y[1]) - g.y(y[0])]
    };
    d.shapes
        .iter()
        .filter_map(|s| match s {
            Shape::Spring { x, dx_px, y } => Some(strip(*x, *dx_px, y, 6.0)),
            Shape::Damper { x, dx_px, y } => Some(strip(*x, *dx_px, y, 5.0)),
            Shape::Block { x, pad_px, y, fill } if *fill != BODY_FILL => {
                let pad = g.px(*pad_px);
                let (x0, x1) = (g.x(x[0]) - pad, g.x(x[1]) + pad);
                Some([x0, g.y(y[0]), x1 - x0, g.y(y[1]) - g.y(y[0])])
            }
            Shape::Wheel { x, y, r_px, .. } => {
                let r = g.px(*r_px);
                Some([g.x(*x) - r, g.y(*y) - 2.0 * r, 2.0 * r, 2.0 * r])
            }
            _ => None,
        })
        .collect()
}

fn err<E: std::fmt::Display>(e: E) -> FigureError {
    e.to_string()
}

fn rgb(c: [u8; 3]) -> RGBColor {
    RGBColor(c[0], c[1], c[2])
}

/// Draws `d` on `root` (its text `text_scale` times larger) and tells where its labels and
/// points landed: the same [`diagram_frame`] the page lays its buttons from.
pub fn draw_diagram<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    d: &Diagram,
    text_scale: f64,
) -> Result<DiagramFrame, FigureError> {
    root.fill(&WHITE).map_err(err)?;
    let size = root.dim_in_pixel();
    let g = Geometry::new(d, size);
    let frame = diagram_frame(d, size, text_scale);
    let p = |x: f64, y: f64| (g.x(x).round() as i32, g.y(y).round() as i32);
    let px = |v: f64| g.px(v).round() as i32;
    let lw = (g.scale * 1.5).round().max(1.0) as u32;
    let ink = rgb(INK);
    let pen = ink.stroke_width(lw);
    let thin = ink.stroke_width((g.scale).round().max(1.0) as u32);
    let title_font = TextStyle::from((FontFamily::SansSerif, frame.font_px * 1.15).into_font());
    root.draw(&Text::new(d.title.clone(), (px(8.0), px(4.0)), &title_font))
        .map_err(err)?;
    for s in &d.shapes {
        match s {
            Shape::Block { x, pad_px, y, fill } => {
                let (x0, y0) = p(x[0], y[0]);
                let (x1, y1) = p(x[1], y[1]);
                let corners = [(x0 - px(*pad_px), y0), (x1 + px(*pad_px), y1)];
                root.draw(&Rectangle::new(corners, rgb(*fill).filled()))
                    .map_err(err)?;
                root.draw(&Rectangle::new(corners, pen)).map_err(err)?;
            }
            Shape::Wheel { x, y, r_px, hang_y } => {
                let (cx, track) = p(*x, *y);
                let at = (cx, track - px(*r_px));
                root.draw(&PathElement::new(vec![at, p(*x, *hang_y)], pen))
                    .map_err(err)?;
                root.draw(&Circle::new(at, px(*r_px), WHITE.filled()))
                    .map_err(err)?;
                root.draw(&Circle::new(at, px(*r_px), pen)).map_err(err)?;
                root.draw(&Circle::new(at, px(1.5).max(1), ink.filled()))
                    .map_err(err)?;
            }
            Shape::Spring { x, dx_px, y } => {
                let (cx, top) = p(*x, y[0]);
                let cx = cx + px(*dx_px);
                let bottom = g.y(y[1]).round() as i32;
                let lead = (bottom - top) / 6;
                let half = px(5.0);
                let zigs = 8;
                let mut pts = vec![(cx, top), (cx, top + lead)];
                let body = (bottom - lead) - (top + lead);
                for i in 0..zigs {
                    let yy = top + lead + body * (2 * i + 1) / (2 * zigs);
                    pts.push((if i % 2 == 0 { cx - half } else { cx + half }, yy));
                }
                pts.push((cx, bottom - lead));
                pts.push((cx, bottom));
                root.draw(&PathElement::new(pts, pen)).map_err(err)?;
            }
            Shape::Damper { x, dx_px, y } => {
                let (cx, top) = p(*x, y[0]);
                let cx = cx + px(*dx_px);
                let bottom = g.y(y[1]).round() as i32;
                let len = bottom - top;
                let half = px(4.0);
                // The cylinder (open at its top) fixed below, the piston rod from above.
                let cyl_top = top + len * 2 / 5;
                let cyl_bottom = top + len * 4 / 5;
                let piston = top + len * 3 / 5;
                root.draw(&PathElement::new(
                    vec![
                        (cx - half, cyl_top),
                        (cx - half, cyl_bottom),
                        (cx + half, cyl_bottom),
                        (cx + half, cyl_top),
                    ],
                    pen,
                ))
                .map_err(err)?;
                root.draw(&PathElement::new(vec![(cx, cyl_bottom), (cx, bottom)], pen))
                    .map_err(err)?;
                root.draw(&PathElement::new(vec![(cx, top), (cx, piston)], pen))
                    .map_err(err)?;
                root.draw(&PathElement::new(
                    vec![(cx - half + px(1.5), piston), (cx + half - px(1.5), piston)],
                    ink.stroke_width(lw + 1),
                ))
                .map_err(err)?;
            }
            Shape::Line { points, dashed } => {
                let pts: Vec<(i32, i32)> = points.iter().map(|q| p(q[0], q[1])).collect();
                let light = RGBColor(150, 150, 150).stroke_width(thin.stroke_width);
                if *dashed {
                    root.draw(&DashedPathElement::new(
                        pts,
                        px(3.0).max(1) as u32,
                        px(3.0).max(1) as u32,
                        light,
                    ))
                    .map_err(err)?;
                } else {
                    root.draw(&PathElement::new(pts, light)).map_err(err)?;
                }
            }
            Shape::Dimension { x, y } => {
                let (x0, yy) = p(x[0], *y);
                let (x1, _) = p(x[1], *y);
                let t = px(5.0);
                root.draw(&PathElement::new(vec![(x0, yy), (x1, yy)], thin))
                    .map_err(err)?;
                for xe in [x0, x1] {
                    root.draw(&PathElement::new(vec![(xe, yy - t), (xe, yy + t)], thin))
                        .map_err(err)?;
                }
                // Arrowheads inwards when there is room for them.
                let a = px(5.0);
                if x1 - x0 > 3 * a {
                    for (xe, dir) in [(x0, 1), (x1, -1)] {
                        root.draw(&Polygon::new(
                            vec![
                                (xe, yy),
                                (xe + dir * a, yy - a / 2),
                                (xe + dir * a, yy + a / 2),
                            ],
                            ink.filled(),
                        ))
                        .map_err(err)?;
                    }
                }
            }
            Shape::Track { x, y } => {
                let (x0, yy) = p(x[0], *y);
                let (x1, _) = p(x[1], *y);
                let (x0, x1) = (x0 - px(MARGIN_PX - 6.0), x1 + px(MARGIN_PX - 6.0));
                root.draw(&PathElement::new(
                    vec![(x0, yy), (x1, yy)],
                    ink.stroke_width(lw + 1),
                ))
                .map_err(err)?;
                let step = px(10.0).max(3);
                let mut xh = x0;
                while xh + px(6.0) <= x1 {
                    root.draw(&PathElement::new(
                        vec![(xh + px(6.0), yy), (xh, yy + px(6.0))],
                        thin,
                    ))
                    .map_err(err)?;
                    xh += step;
                }
            }
            Shape::Pitch { x, y, r_px } => {
                let (cx, cy) = p(*x, *y);
                let r = g.px(*r_px);
                let colour = rgb(PITCH);
                let pts: Vec<(i32, i32)> = (0..=16)
                    .map(|i| {
                        let t = (150.0 - 120.0 * f64::from(i) / 16.0).to_radians();
                        (
                            cx + (r * t.cos()).round() as i32,
                            cy - (r * t.sin()).round() as i32,
                        )
                    })
                    .collect();
                let end = *pts.last().expect("points");
                root.draw(&PathElement::new(pts, colour.stroke_width(lw)))
                    .map_err(err)?;
                let a = px(5.0);
                root.draw(&Polygon::new(
                    vec![(end.0 + a / 2, end.1 - a), (end.0 - a, end.1 - a / 3), end],
                    colour.filled(),
                ))
                .map_err(err)?;
            }
        }
    }
    let font = TextStyle::from((FontFamily::SansSerif, frame.font_px).into_font());
    for b in &frame.labels {
        let [x, y, w, h] = b.box_px;
        let corners = [
            (x.round() as i32, y.round() as i32),
            ((x + w).round() as i32, (y + h).round() as i32),
        ];
        root.draw(&Rectangle::new(corners, WHITE.mix(0.9).filled()))
            .map_err(err)?;
        root.draw(&Rectangle::new(corners, RGBColor(170, 170, 170)))
            .map_err(err)?;
        root.draw(&Text::new(
            b.text.clone(),
            (
                (x + frame.font_px * 0.3).round() as i32,
                (y + frame.font_px * 0.15).round() as i32,
            ),
            &font,
        ))
        .map_err(err)?;
    }
    root.present().map_err(err)?;
    Ok(frame)
}

/// The diagram as an SVG document of `size` pixels (the export).
pub fn diagram_svg(d: &Diagram, size: (u32, u32)) -> Result<String, FigureError> {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, size).into_drawing_area();
        draw_diagram(&root, d, 1.0)?;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn labels_keep_clear_of_the_springs_dampers_trucks_and_wheels() {
        // The page's sizes: a phone (370 CSS px at 2×, text scale 191 %, the drawing stretched
        // to 0.597 of its width: www/model.js) and a laptop's 1280 × 480 at 100 %.
        let mut manchester = ExtendedCar::manchester_benchmark_1(100.0);
        manchester.transformer_x_ft = 0.3 * manchester.car.length_ft;
        for (car, extended) in [(ExtendedCar::paper(), false), (manchester, true)] {
            let d = model_diagram(&car, extended, Units::Us);
            for (size, scale) in [((740, 442), 1.91), ((1280, 480), 1.0)] {
                let f = diagram_frame(&d, size, scale);
                let g = Geometry::new(&d, size);
                let shapes = obstacles(&d, &g);
                assert!(shapes.len() >= 7, "{} shapes", shapes.len());
                for l in &f.labels {
                    for o in &shapes {
                        assert!(
                            !overlaps(&l.box_px, o),
                            "extended {extended}, {size:?}: {} at {:?} covers a shape at {o:?}",
                            l.text,
                            l.box_px
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn converted_values_keep_the_digits_they_come_from() {
        assert_eq!(shown(153_600.0, Quantity::Weight, Units::Si), "69670");
        assert_eq!(shown(85.0, Quantity::Length, Units::Si), "25.9");
        assert_eq!(shown(12.5, Quantity::Length, Units::Si), "3.81");
        assert_eq!(shown(12.5, Quantity::Length, Units::Us), "12.5");
        assert_eq!(shown(0.085, Quantity::Ratio, Units::Si), "0.085");
        assert_eq!(
            shown(8.398_950_131_233_596, Quantity::Length, Units::Us),
            "8.399"
        );
        assert_eq!(
            shown(8.398_950_131_233_596, Quantity::Length, Units::Si),
            "2.56"
        );
        assert_eq!(sig_digits(153_600.0), 4);
        assert_eq!(sig_digits(0.085), 2);
    }
}
