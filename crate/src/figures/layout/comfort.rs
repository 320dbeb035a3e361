//! The figures against train speed and along the car: rms acceleration against speed
//! (Fig. 12), rms, a_w and W_z at every seat (Figs. 13a–b), a_w against speed (Fig. 14): the
//! layouts both car models share (the paper's figures in `paper_comfort`, the extended car's in
//! `extended`).

use super::{fmt, linear_plot, speed_text, x_label, y_axis, AW_UNITS, PALETTE};
use crate::analysis::{comfort_reaction, sperling_scale};
use crate::excitation::RandomInput;
use crate::figures::catalogue::FigureSpec;
use crate::figures::plot::{fmt_tick, Dash, Marker, Plot, Series, Style};
use crate::study::{ComfortSpeedFigure, FigureSettings};
use crate::units::{Quantity, Units, M_S2_PER_G};

/// The comfort figures' input named for a description, with why it was chosen.
pub(super) fn comfort_input_text(s: &FigureSettings, units: Units) -> String {
    let t = s.comfort_input();
    let what = format!(
        "{} at {}",
        t.spectrum.label(),
        speed_text(t.speed_mph, units)
    );
    match s.spectrum {
        RandomInput::Track(_) => what,
        RandomInput::Paper(_) => format!(
            "{what} (comfort needs an absolute roughness level; the chosen input is per unit K)"
        ),
    }
}

/// The seat figures' input and band, for a description.
pub(super) fn seat_input_text(s: &FigureSettings, units: Units) -> String {
    format!(
        "{} over {}–{} Hz",
        comfort_input_text(s, units),
        s.rms_band.lo_hz,
        s.rms_band.hi_hz
    )
}

/// One curve of Figs. 13a–b: `value` at each seat `x_ft` along the car, drawn as `to(value)`
/// against x in the display's length (`kx` per ft).
pub(super) fn seat_series(
    name: &str,
    colour: [u8; 3],
    x_ft: &[f64],
    value: &[f64],
    kx: f64,
    to: &dyn Fn(f64) -> f64,
) -> Series {
    Series {
        name: name.into(),
        colour,
        width: 2.5,
        faint: false,
        ghost: false,
        style: Style::PLAIN,
        x: x_ft.iter().map(|v| v * kx).collect(),
        y: value.iter().map(|&v| Some(to(v))).collect(),
    }
}

/// A marked a_w (m/s²) in words, with its ISO 2631-1 Annex C reaction.
pub(super) fn aw_said(m: &Marker) -> String {
    format!(
        "{} {} m/s² ({})",
        m.label,
        fmt_tick(m.y),
        comfort_reaction(m.y)
    )
}

/// A marked W_z in words, with Sperling's ride-index scale.
pub(super) fn wz_said(m: &Marker) -> String {
    format!("{} {} ({})", m.label, fmt_tick(m.y), sperling_scale(m.y))
}

/// One curve of Figs. 13a–b: `value` at each seat `x_ft` along the car (g, or W_z), and the
/// points marked on it: (label, colour, x in ft, value).
pub(super) struct SeatCurve {
    pub x_ft: Vec<f64>,
    pub value: Vec<f64>,
    pub marked: Vec<(String, [u8; 3], f64, f64)>,
}

/// What Fig. 13a or 13b draws: the rms and a_w (g), or W_z.
pub(super) enum SeatCurves {
    Aw { rms: SeatCurve, aw: SeatCurve },
    Wz(SeatCurve),
}

/// The car's part of a seat figure's description: its marked points in words and, after the
/// input (", for …"), what else names the car.
pub(super) struct SeatWords {
    pub places: &'static str,
    pub car_text: String,
}

/// Figs. 13a–b laid out from their curves, of either car model: on Fig. 13a the rms and the
/// ISO 2631-1 a_w along the car in m/s² ([`AW_UNITS`], a_w's points marked), on Fig. 13b
/// Sperling's W_z; the description quotes the marked points (a_w with its Annex C reaction and
/// the rms beside it, W_z on Sperling's scale).
pub(super) fn seat_layout(
    spec: &FigureSpec,
    s: &FigureSettings,
    units: Units,
    curves: SeatCurves,
    words: &SeatWords,
) -> Plot {
    let kx = units.factor(Quantity::Length);
    let ka = AW_UNITS.factor(Quantity::Rms);
    let at = seat_input_text(s, units);
    let car = &words.car_text;
    let marked = |c: &SeatCurve, to: &dyn Fn(f64) -> f64| {
        c.marked
            .iter()
            .map(|(label, colour, x_ft, v)| Marker {
                label: label.clone(),
                colour: *colour,
                x: x_ft * kx,
                y: to(*v),
            })
            .collect::<Vec<_>>()
    };
    let series = |name: &str, colour: [u8; 3], c: &SeatCurve, to: &dyn Fn(f64) -> f64| {
        seat_series(name, colour, &c.x_ft, &c.value, kx, to)
    };
    let (series, markers, description) = match &curves {
        SeatCurves::Aw { rms, aw } => {
            // g in m/s² (AW_UNITS), as drawn and as the standard's boundaries are quoted.
            let display = |g: f64| g * ka;
            let markers = marked(aw, &display);
            let said: Vec<String> = markers.iter().map(aw_said).collect();
            let rms_said: Vec<String> = marked(rms, &display)
                .iter()
                .map(|m| format!("{} {}", m.label, fmt(Some(m.y))))
                .collect();
            (
                vec![
                    series("rms acceleration", PALETTE[0], rms, &display),
                    series("ISO 2631-1 a_w (W_k)", PALETTE[4], aw, &display),
                ],
                markers,
                format!(
                    "rms acceleration and the ISO 2631-1 frequency-weighted a_w (W_k; dots: a_w at {}) at every seat along the car, {at}{car}. rms ({}): {}. a_w: {}.",
                    words.places,
                    AW_UNITS.symbol(Quantity::Rms),
                    rms_said.join(", "),
                    said.join(", ")
                ),
            )
        }
        SeatCurves::Wz(wz) => {
            let markers = marked(wz, &|v| v);
            let said: Vec<String> = markers.iter().map(wz_said).collect();
            (
                vec![series("W_z", PALETTE[5], wz, &|v| v)],
                markers,
                format!(
                    "Sperling's ride index W_z (vertical weighting) at every seat along the car, {at}{car}: {}.",
                    said.join(", ")
                ),
            )
        }
    };
    linear_plot(
        spec,
        x_label(spec, None, units),
        // a_w in m/s² (W_z has no unit).
        y_axis(spec, true, AW_UNITS).0,
        series,
        markers,
        None,
        description,
    )
}

/// ISO 2631-1 Annex C's first comfort boundaries, m/s², drawn on Fig. 14 when in range.
const COMFORT_LINES_M_S2: [f64; 3] = [0.315, 0.63, 1.0];

/// How Fig. 14 names and colours a car model's points, and describes them.
pub(super) struct ComfortLooks<'a> {
    /// The points' names in the legend.
    pub names: &'a [String],
    /// Line colours per point, of the current car and of the optimised one.
    pub colours: [&'a [[u8; 3]]; 2],
    /// Line styles per point (the same for both cars: the optimised one is darker and thinner).
    pub styles: &'a [Style],
    /// The points' names in the description's values.
    pub short_names: &'a [&'a str],
    /// The points in words, for the description.
    pub places: &'a str,
    /// The car's own words in the description (the extended car's delay), if any.
    pub car_text: Option<String>,
    /// What the description ends with when there is no optimised car.
    pub no_optimum: &'a str,
}

/// Fig. 14's plot: the a_w curves and the ISO 2631-1 Annex C boundaries below 1.3 times the
/// highest curve.
pub(super) fn comfort_speed_layout<C>(
    spec: &FigureSpec,
    s: &FigureSettings,
    units: Units,
    d: &ComfortSpeedFigure<C>,
    looks: &ComfortLooks,
) -> Plot {
    let input = &d.input;
    let (kx, ka) = (
        units.factor(Quantity::Speed),
        AW_UNITS.factor(Quantity::Rms),
    );
    let x: Vec<f64> = d.speeds_mph.iter().map(|v| v * kx).collect();
    let to_display = |v: &Option<f64>| v.map(|v| v / M_S2_PER_G * ka);
    let widths = [("current", 2.5), ("optimised", 2.0)];
    let mut series = Vec::new();
    let mut top = 0.0f64;
    for ((car, colours), (what, width)) in d.cars.iter().zip(looks.colours).zip(widths) {
        for (i, v) in car.aw_m_s2.iter().enumerate() {
            let y: Vec<Option<f64>> = v.iter().map(to_display).collect();
            top = y.iter().flatten().fold(top, |a, b| a.max(*b));
            series.push(Series {
                name: format!("{}, {what}", looks.names[i]),
                colour: colours[i],
                width,
                faint: false,
                ghost: false,
                style: looks.styles[i],
                x: x.clone(),
                y,
            });
        }
    }
    for v in COMFORT_LINES_M_S2 {
        let y = v / M_S2_PER_G * ka;
        if y < 1.3 * top {
            series.push(Series {
                name: format!("ISO 2631: {} m/s²", fmt_tick(v)),
                colour: [90, 90, 90],
                width: 1.5,
                faint: false,
                ghost: false,
                style: Style {
                    dash: Dash::Medium,
                    mark: None,
                    label_on_line: true,
                },
                x: vec![x[0], x[x.len() - 1]],
                y: vec![Some(y), Some(y)],
            });
        }
    }
    let at_speed = |v: &[Option<f64>]| {
        let one = |a: Option<f64>| {
            a.map_or("unbounded".to_string(), |a| {
                format!("{} m/s² ({})", fmt_tick(a), comfort_reaction(a))
            })
        };
        looks
            .short_names
            .iter()
            .zip(v)
            .map(|(name, a)| format!("{name} {}", one(*a)))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let for_car = looks
        .car_text
        .as_ref()
        .map_or(String::new(), |t| format!(", for {t}"));
    let mut description = format!(
        "ISO 2631-1 weighted acceleration a_w at {} against train speed on {} over {}–{} Hz{for_car}. At {}: current car {}",
        looks.places,
        input.spectrum.label(),
        s.rms_band.lo_hz,
        s.rms_band.hi_hz,
        speed_text(input.speed_mph, units),
        at_speed(&d.cars[0].at_input_m_s2)
    );
    match d.cars.get(1) {
        Some(o) => description += &format!("; optimised car {}.", at_speed(&o.at_input_m_s2)),
        None => description += &format!(".{}", looks.no_optimum),
    }
    linear_plot(
        spec,
        x_label(spec, None, units),
        y_axis(spec, true, AW_UNITS).0,
        series,
        vec![],
        Some(input.speed_mph * kx),
        description,
    )
}
