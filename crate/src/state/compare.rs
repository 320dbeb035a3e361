//! What a share link keeps of the page's compare (issue 12): the pinned designs (`pins`: each
//! a name and its car's nine parameters) and the fixed axes (`yaxes`: a vertical range per
//! figure), their texts read, checked and written here; and the lines every export carries of
//! the state it was computed with ([`export_notes`]).
//!
//! `pins` is `name~W~W_g~L~x_t~f_s~f_B~f_g~n_g~n_s` per design of the paper's model (the
//! parameters in [`Parameter::ALL`]'s order and the paper's units, as the link writes numbers),
//! and for a design pinned with the extended car ten fields more,
//! `~r~n_B~x_g~W_t~r_t~2a~f_p~n_p~delay~fb_ff` ([`ExtParameter::ALL`]'s order, the delay `on` or
//! `off`, `fb_ff` 0 for none, as the state's keys), designs separated by `|`; `yaxes` is `id:lo:hi` per figure, separated by `,`. A name is sanitised
//! ([`sanitise_pin_name`]): the page shows it only as text and every export escapes it, and it
//! carries no control or direction-override character and none of the separators.
//!
//! The page's module (wasm32 without the feature `extra`) checks only a text's length
//! ([`check_text`]): the full reading costs its first load about 5 KiB gzipped. The on-demand
//! module, which the page loads whenever a link carries either key, reads them in full
//! ([`read_compare`]) and the page lists what it refuses as a link's problems; natively and
//! in the on-demand module the state's own check reads them in full.

use super::codec::{js_number, js_number_string, js_slice, to_precision_10};
use super::{DelayChoice, PageState, FULL_CHECK};
use crate::car::extended::{ExtParameter, ExtendedCar};
use crate::car::{CarParameters, Parameter};

/// At most this many pinned designs.
pub const MAX_PINS: usize = 3;
/// The longest pin name, in characters.
pub const MAX_PIN_NAME_CHARS: usize = 40;
/// The longest `pins` or `yaxes` text a link may carry, in characters.
pub const MAX_COMPARE_TEXT_CHARS: usize = 1000;
const FIELD: char = '~';
const PIN: char = '|';

/// A pinned design: its name (sanitised), its car's paper parameters and, when it was pinned
/// with the extended model, the rest of its extended car. Also the page's ghosts and compared
/// designs (`{name, params, extended?}`).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Pin {
    pub name: String,
    pub params: CarParameters,
    /// The extended car (`None`: the paper's model).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub extended: Option<PinnedExtended>,
}

/// What a pin of the extended car keeps beyond the paper's parameters: the extended car (its
/// `car` is the pin's `params` when it is used, its `speed_mph` none) and whether the axles'
/// delay is on. The speed is the input's, not the design's: a ghost is drawn at the page's.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PinnedExtended {
    pub car: ExtendedCar,
    pub delay: DelayChoice,
}

impl Pin {
    /// The pin of the page state `s`'s design under `name` (sanitised): the extended car too
    /// when that model is chosen.
    pub fn of_state(s: &PageState, name: &str) -> Pin {
        let extended = (s.model == super::ModelChoice::Extended).then(|| PinnedExtended {
            car: ExtendedCar {
                speed_mph: None,
                ..s.extended_car()
            },
            delay: s.delay,
        });
        Pin {
            name: sanitise_pin_name(name, "design"),
            params: s.car(),
            extended,
        }
    }

    /// The pin's extended car with the axles' delay at `speed_mph` when its delay is on
    /// (`None`: a pin of the paper's model).
    pub fn extended_car(&self, speed_mph: f64) -> Option<ExtendedCar> {
        self.extended.map(|e| ExtendedCar {
            car: self.params,
            speed_mph: (e.delay == DelayChoice::On).then_some(speed_mph),
            ..e.car
        })
    }

    /// Checks the pin's car in its model (the message names the field and its range).
    pub fn validate(&self) -> Result<(), crate::error::InputError> {
        match self.extended_car(1.0) {
            None => self.params.validate(),
            Some(e) => e.validate(),
        }
    }
}

/// A name as a pin keeps it: control characters and the bidirectional overrides and isolates
/// (U+202A–U+202E, U+2066–U+2069) dropped, the link's separators `~` and `|` made `-`, runs of
/// white space one space, trimmed, at most [`MAX_PIN_NAME_CHARS`] characters; `fallback` when
/// nothing is left. Markup characters stay (a name is text, escaped wherever it is written).
pub fn sanitise_pin_name(name: &str, fallback: &str) -> String {
    let mut out = String::new();
    let mut space = false;
    for c in name.chars() {
        let c = match c {
            FIELD | PIN => '-',
            c if c.is_control() && !c.is_whitespace() => continue,
            '\u{202A}'..='\u{202E}' | '\u{2066}'..='\u{2069}' | '\u{200E}' | '\u{200F}' => continue,
            c => c,
        };
        if c.is_whitespace() {
            space = !out.is_empty();
            continue;
        }
        if space {
            out.push(' ');
            space = false;
        }
        out.push(c);
    }
    let out: String = out.chars().take(MAX_PIN_NAME_CHARS).collect();
    let out = out.trim_end().to_string();
    if out.is_empty() {
        fallback.to_string()
    } else {
        out
    }
}

/// The check of a `pins` or `yaxes` text as [`super::PageState::check`] does it: its length,
/// and where the build reads them in full ([`FULL_CHECK`]) [`parse_pins`] or [`parse_yaxes`].
pub(super) fn check_text(key: &str, t: &str) -> Result<(), String> {
    too_long(key, t)?;
    match key {
        _ if !FULL_CHECK => Ok(()),
        "pins" => parse_pins(t).map(|_| ()),
        _ => parse_yaxes(t).map(|_| ()),
    }
}

/// A checked `pins` or `yaxes` text as the state keeps it: canonical (names sanitised, numbers
/// as the link writes them) where the build reads them in full, as it is otherwise.
pub(super) fn canonical(key: &str, t: String) -> String {
    if !FULL_CHECK {
        return t;
    }
    let read = match key {
        "pins" => parse_pins(&t).map(|p| pins_text(&p)),
        _ => parse_yaxes(&t).map(|a| yaxes_text(&a)),
    };
    read.unwrap_or(t)
}

/// The compare's part of a state read in full: its pins and fixed axes, and for a text that
/// does not read, none of it and a line as a link's problems are written (`pins=… ignored:
/// …`, as [`super::decode`] writes them).
pub fn read_compare(s: &PageState) -> (Vec<Pin>, Vec<FixedAxis>, Vec<String>) {
    let mut problems = Vec::new();
    let mut note = |key: &str, raw: &str, m: String| {
        problems.push(format!("{key}={} ignored: {m}", js_slice(raw, 40)));
    };
    let pins = parse_pins(&s.pins).unwrap_or_else(|m| {
        note("pins", &s.pins, m);
        Vec::new()
    });
    let axes = parse_yaxes(&s.yaxes).unwrap_or_else(|m| {
        note("yaxes", &s.yaxes, m);
        Vec::new()
    });
    (pins, axes, problems)
}

fn too_long(key: &str, t: &str) -> Result<(), String> {
    let n = t.chars().count();
    if n > MAX_COMPARE_TEXT_CHARS {
        return Err(format!(
            "{key}: at most {MAX_COMPARE_TEXT_CHARS} characters, got {n}"
        ));
    }
    Ok(())
}

/// The pinned designs of a `pins` text (empty: none). Refuses more than [`MAX_PINS`], a
/// design without nine numbers (nineteen and the delay for the extended car), or a car the core
/// refuses; the message names the design.
pub fn parse_pins(t: &str) -> Result<Vec<Pin>, String> {
    too_long("pins", t)?;
    if t.is_empty() {
        return Ok(Vec::new());
    }
    let designs: Vec<&str> = t.split(PIN).collect();
    if designs.len() > MAX_PINS {
        return Err(format!(
            "pins: at most {MAX_PINS} pinned designs, got {}",
            designs.len()
        ));
    }
    let mut out = Vec::new();
    for (i, d) in designs.iter().enumerate() {
        let parts: Vec<&str> = d.split(FIELD).collect();
        let fallback = format!("design {}", i + 1);
        let name = sanitise_pin_name(parts[0], &fallback);
        let at = format!("pins: design {} (“{}”)", i + 1, js_slice(&name, 40));
        let paper_len = 1 + Parameter::ALL.len();
        if parts.len() != paper_len && parts.len() != paper_len + EXTENDED_FIELDS {
            return Err(format!(
                "{at}: a name and the car’s {} parameters expected (and {EXTENDED_FIELDS} more for the extended car)",
                Parameter::ALL.len()
            ));
        }
        let number = |key: &str, raw: &str| {
            let v = js_number(raw);
            if raw.trim().is_empty() || !v.is_finite() {
                return Err(format!("{at}: {key}: not a number"));
            }
            Ok(v)
        };
        let mut p = CarParameters::PAPER;
        for (param, raw) in Parameter::ALL.iter().zip(&parts[1..]) {
            p = param.with(&p, number(param.key(), raw)?);
        }
        let extended = match parts.get(paper_len..) {
            Some(rest) if !rest.is_empty() => {
                let mut e = ExtendedCar::from_paper(p);
                for (param, raw) in ExtParameter::ALL.iter().zip(rest) {
                    e = param.with(&e, number(param.key(), raw)?);
                }
                let delay = DelayChoice::parse(rest[EXTENDED_FIELDS - 2])
                    .ok_or_else(|| format!("{at}: delay: on or off expected"))?;
                let fb_ff = number(super::FB_FF, rest[EXTENDED_FIELDS - 1])?;
                super::check_fb_ff(&super::Value::Number(fb_ff))
                    .map_err(|m| format!("{at}: {m}"))?;
                e.fb_free_free_hz = (fb_ff > 0.0).then_some(fb_ff);
                Some(PinnedExtended { car: e, delay })
            }
            _ => None,
        };
        let pin = Pin {
            name,
            params: p,
            extended,
        };
        pin.validate().map_err(|e| format!("{at}: {e}"))?;
        out.push(pin);
    }
    Ok(out)
}

/// The fields an extended car's pin has beyond the paper's: [`ExtParameter::ALL`], the delay
/// and the measured free-free bending frequency.
const EXTENDED_FIELDS: usize = ExtParameter::ALL.len() + 2;

/// The `pins` text of `pins` (each name sanitised again, each number as the link writes it).
pub fn pins_text(pins: &[Pin]) -> String {
    pins.iter()
        .enumerate()
        .map(|(i, pin)| {
            let mut s = sanitise_pin_name(&pin.name, &format!("design {}", i + 1));
            let mut field = |v: String| {
                s.push(FIELD);
                s.push_str(&v);
            };
            for p in Parameter::ALL {
                field(num(p.get(&pin.params)));
            }
            if let Some(e) = &pin.extended {
                for p in ExtParameter::ALL {
                    field(num(p.get(&e.car)));
                }
                field(e.delay.as_str().to_string());
                field(num(e.car.fb_free_free_hz.unwrap_or(0.0)));
            }
            s
        })
        .collect::<Vec<_>>()
        .join(&PIN.to_string())
}

/// One figure's fixed vertical range.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FixedAxis {
    /// A figure id of either model (the catalogue's [`crate::figures::FigureId::EXTENDED`]).
    pub figure: String,
    pub lo: f64,
    pub hi: f64,
}

/// The fixed axes of a `yaxes` text (empty: none): each a figure's id (of either model: the
/// extended car's filters and modes too) at most once, and a finite range lo < hi.
pub fn parse_yaxes(t: &str) -> Result<Vec<FixedAxis>, String> {
    too_long("yaxes", t)?;
    if t.is_empty() {
        return Ok(Vec::new());
    }
    // Either model's figures: the extended car's are the paper's and its filters and modes.
    let ids = crate::figures::extended_figure_ids();
    let mut out: Vec<FixedAxis> = Vec::new();
    for item in t.split(',') {
        let parts: Vec<&str> = item.split(':').collect();
        let [id, lo, hi] = parts[..] else {
            return Err(format!(
                "yaxes: “{}”: figure:lo:hi expected",
                js_slice(item, 40)
            ));
        };
        if !ids.contains(&id) {
            return Err(format!(
                "yaxes: “{}” is not a figure ({})",
                js_slice(id, 40),
                ids.join(", ")
            ));
        }
        if out.iter().any(|a| a.figure == id) {
            return Err(format!("yaxes: figure {id} given twice"));
        }
        let (lo, hi) = (js_number(lo), js_number(hi));
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return Err(format!(
                "yaxes: figure {id}: a range lo < hi of finite numbers expected"
            ));
        }
        out.push(FixedAxis {
            figure: id.to_string(),
            lo,
            hi,
        });
    }
    Ok(out)
}

/// The `yaxes` text of `axes`, each number as the link writes it.
pub fn yaxes_text(axes: &[FixedAxis]) -> String {
    axes.iter()
        .map(|a| {
            format!(
                "{}:{}:{}",
                a.figure,
                js_number_string(to_precision_10(a.lo)),
                js_number_string(to_precision_10(a.hi))
            )
        })
        .collect::<Vec<_>>()
        .join(",")
}

/// A number as the link writes it.
fn num(v: f64) -> String {
    js_number_string(to_precision_10(v))
}

/// The lines an export (SVG, CSV, the report) carries of the state `s` it was computed with,
/// in the paper's units as the share link keeps them: the model, the car's parameters, the
/// input (sine, or random with its track, slope and speed) and bands, the extended car's
/// parameters when that model is chosen, the pinned designs, and the share link's hash (when
/// it is short enough to be a line, 400 characters).
pub fn export_notes(s: &PageState) -> Vec<String> {
    let c = s.car();
    let extended = s.model == super::ModelChoice::Extended;
    let mut out = vec![format!(
        "railcar (Mixson & Steiner 1969), model: {}; values in the share link’s units (lb, ft, Hz, mph)",
        if extended {
            "extended car (issue 11)"
        } else {
            "the paper’s 3-DOF car"
        }
    )];
    out.push(format!(
        "Car: W = {} lb, W_g = {} lb, L = {} ft, x_t = {} ft, f_s = {} Hz, f_B = {} Hz, f_g = {} Hz, n_g = {}, n_s = {}",
        num(c.car_weight_lb),
        num(c.transformer_weight_lb),
        num(c.length_ft),
        num(c.truck_ft),
        num(c.fs_hz),
        num(c.fb_hz),
        num(c.fg_hz),
        num(c.ng),
        num(c.ns)
    ));
    let track = match s.track {
        super::TrackChoice::Paper => format!("the paper’s K·f^−n per unit K, n = {}", num(s.n)),
        super::TrackChoice::PowerLaw => format!(
            "K·ν^−n, K = {} ft²·(cycle/ft)^(n−1), n = {}, at {} mph",
            num(s.k),
            num(s.n),
            num(s.speed)
        ),
        super::TrackChoice::MeasuredFit | super::TrackChoice::Measured => format!(
            "{} (fitted K = {}, n = {}), at {} mph",
            s.track.as_str(),
            num(s.k),
            num(s.n),
            num(s.speed)
        ),
        t => format!("{} at {} mph", t.as_str(), num(s.speed)),
    };
    out.push(format!(
        "Input: {} (Figs. 4–6 sine; 7–12 random: {track}); peak band {}–{} Hz, rms band {}–{} Hz",
        s.input.as_str(),
        num(s.fmin),
        num(s.fmax),
        num(s.rms_fmin),
        num(s.rms_fmax)
    ));
    if extended {
        out.push(format!(
            "Extended car: r = {} ft, n_B = {}, x_g = {} ft, W_t = {} lb, r_t = {} ft, 2a = {} ft, f_p = {} Hz, n_p = {}, delay {}, measured f_B,ff = {}",
            num(s.pitch_radius_ft),
            num(s.nb),
            num(s.transformer_x_ft),
            num(s.bogie_lb),
            num(s.bogie_radius_ft),
            num(s.axle_spacing_ft),
            num(s.fp),
            num(s.np),
            s.delay.as_str(),
            if s.fb_ff > 0.0 { format!("{} Hz", num(s.fb_ff)) } else { "none".into() }
        ));
    }
    if let Ok(pins) = parse_pins(&s.pins) {
        if !pins.is_empty() {
            let list: Vec<String> = pins
                .iter()
                .map(|p| {
                    format!(
                        "{} (f_g = {} Hz, n_g = {}, n_s = {}{})",
                        p.name,
                        num(p.params.fg_hz),
                        num(p.params.ng),
                        num(p.params.ns),
                        if p.extended.is_some() {
                            "; extended car"
                        } else {
                            ""
                        }
                    )
                })
                .collect();
            out.push(format!("Pinned designs: {}", list.join("; ")));
        }
    }
    let hash = super::encode(s);
    if hash.len() <= 400 - 20 {
        out.push(if hash.is_empty() {
            "Share link: no hash (every value the paper’s default)".to_string()
        } else {
            format!("Share link: #{hash}")
        });
    }
    out
}
