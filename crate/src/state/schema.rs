//! What the page builds its controls from: every key's kind, default, choices, slider, label and
//! quantity, and the constants the page needs (tracks and their sources, slopes, figure ids,
//! criteria, …), each taken from the core where the core has it.

use super::{
    CritChoice, DelayChoice, InputChoice, LocChoice, ModelChoice, PageState, PresentChoice,
    RunChoice, TrackChoice, UnitsChoice, Value, DEFAULT_K, DRAFT_POINTS, FRONT, FRONT_POINTS,
    REPRODUCE, WALK_STEPS,
};
use crate::car::extended::{ExtParameter, ExtendedCar};
use crate::car::{CarParameters, Parameter};
use crate::design::MAX_SEATS;
use crate::excitation::{PowerLawSpectrum, MAX_BAND_HZ, MAX_RANDOM_SLOPE};
use crate::excitation::{
    ERRI_OMEGA_C, ERRI_OMEGA_R, FRA_K, FRA_OMEGA_C, MAX_SPEED_MPH, SMOOTHING_PER_DECADE,
};
use crate::units::M_PER_FT;
use serde::Serialize;
use std::collections::BTreeMap;

/// Every share-link key, in the link's order.
pub const LINK_KEYS: [&str; 55] = [
    "car_lb",
    "tr_lb",
    "length_ft",
    "truck_ft",
    "fs",
    "fb",
    "fg",
    "ng",
    "ns",
    "input",
    "track",
    "n",
    "k",
    "speed",
    "fmin",
    "fmax",
    "rms_fmin",
    "rms_fmax",
    "points",
    "units",
    "view",
    "crit",
    "loc",
    "seats",
    "vary",
    "fg_lo",
    "fg_hi",
    "ng_lo",
    "ng_hi",
    "ns_lo",
    "ns_hi",
    "run",
    "run_from",
    // The extended car (issue 11): after the paper's keys, so that old links read as before.
    "model",
    "delay",
    "pitch_radius_ft",
    "nb",
    "transformer_x_ft",
    "bogie_lb",
    "bogie_radius_ft",
    "axle_spacing_ft",
    "fp",
    "np",
    // The measured free-free bending frequency (0 or absent: none, the paper's 1.034 f_B).
    "fb_ff",
    // The page's walkthrough step and presentation mode (issue 12): last, so that the extended
    // car's keys stay where old links and [`extended_keys`] have them.
    "walk",
    "present",
    // The ride in the time domain (issue 13): last, after the walkthrough's.
    "ride",
    "ride_seed",
    "defect",
    "defect_ft",
    "defect_in",
    "ride_s",
    "ride_dt",
    // The compare's pinned designs and fixed axes (issue 12).
    "pins",
    "yaxes",
];

/// The ride's keys (issue 13), in [`LINK_KEYS`]'s order: what it runs over, the synthetic
/// profile's seed, the defect's kind, length and depth, the duration and the step. A slice of
/// [`LINK_KEYS`] (the seven before the compare's two), so that the list is written once.
pub const RIDE_KEYS: &[&str] = LINK_KEYS.split_at(LINK_KEYS.len() - 9).1.split_at(7).0;

/// The numeric keys whose empty field (or empty link value) means none, stored as 0.
pub const BLANK_IS_NONE: [&str; 3] = [super::FB_FF, "ride_s", "ride_dt"];

/// The control of the measured free-free bending frequency (in the extended car's group,
/// after [`EXT_PARAMS`]): label, quantity, slider (0 = none) and the field of the core's
/// ExtendedCar.
const FB_FF_LABEL: &str =
    "Measured free-free bending frequency (replaces f_B’s 1.034 f_B; empty: none)";
const FB_FF_SLIDER: Slider = Slider {
    min: 0.0,
    max: 20.0,
    step: 0.05,
};

/// The keys that follow the extended car's in [`LINK_KEYS`]: the measured free-free bending
/// frequency (its own control, checked apart), the walkthrough's step and presentation mode,
/// and the ride's seven, the compare's pins and fixed axes.
const AFTER_EXTENDED: usize = 12;

/// The extended car's keys ([`ExtParameter`]'s, a test checks): the slice of [`LINK_KEYS`]
/// before fb_ff, the walkthrough's and presentation's, looked up there, not through
/// `ExtParameter::from_key`, to keep the page's module small.
pub fn extended_keys() -> &'static [&'static str] {
    let end = LINK_KEYS.len() - AFTER_EXTENDED;
    &LINK_KEYS[end - ExtParameter::ALL.len()..end]
}

/// The keys whose values are texts (the rest are numbers).
pub const TEXT_KEYS: [&str; 17] = [
    "input", "track", "units", "view", "crit", "loc", "seats", "vary", "run", "run_from", "model",
    "delay", "present", "ride", "defect", "pins", "yaxes",
];

pub fn is_text_key(key: &str) -> bool {
    TEXT_KEYS.contains(&key)
}

/// One car parameter's control: its key, the label shown, the quantity of its unit and the
/// slider's range in the paper's units.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Param {
    pub parameter: Parameter,
    pub label: &'static str,
    pub quantity: &'static str,
    pub slider: Slider,
}

/// A slider's range and step, in the paper's units.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Slider {
    pub min: f64,
    pub max: f64,
    pub step: f64,
}

const fn param(
    parameter: Parameter,
    label: &'static str,
    quantity: &'static str,
    min: f64,
    max: f64,
    step: f64,
) -> Param {
    Param {
        parameter,
        label,
        quantity,
        slider: Slider { min, max, step },
    }
}

/// The car parameters' controls, in [`Parameter::ALL`]'s order.
pub const PARAMS: [Param; 9] = [
    param(
        Parameter::CarWeight,
        "Car weight W",
        "weight",
        50000.0,
        300000.0,
        100.0,
    ),
    param(
        Parameter::TransformerWeight,
        "Transformer weight W_g",
        "weight",
        100.0,
        40000.0,
        50.0,
    ),
    param(
        Parameter::Length,
        "Car length L",
        "length",
        40.0,
        120.0,
        0.5,
    ),
    param(
        Parameter::Truck,
        "Suspension point x_t",
        "length",
        1.0,
        30.0,
        0.1,
    ),
    param(
        Parameter::Fs,
        "Car bounce frequency f_s",
        "frequency",
        0.3,
        3.0,
        0.01,
    ),
    param(
        Parameter::Fb,
        "Car bending frequency f_B",
        "frequency",
        2.0,
        15.0,
        0.05,
    ),
    param(
        Parameter::Fg,
        "Transformer frequency f_g",
        "frequency",
        2.0,
        8.0,
        0.01,
    ),
    param(
        Parameter::Ng,
        "Transformer damping n_g",
        "ratio",
        0.0,
        1.0,
        0.005,
    ),
    param(Parameter::Ns, "Car damping n_s", "ratio", 0.0, 1.0, 0.005),
];

/// One extended-car parameter's control (its own group on the page): the core's
/// [`ExtParameter`] (whose key is the link's), the label shown, its quantity and the slider's
/// range in the paper's units.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ExtParam {
    pub parameter: ExtParameter,
    pub label: &'static str,
    pub quantity: &'static str,
    pub slider: Slider,
    /// The field of the core's ExtendedCar it is.
    pub field: &'static str,
}

const fn ext(
    parameter: ExtParameter,
    label: &'static str,
    quantity: &'static str,
    field: &'static str,
    min: f64,
    max: f64,
    step: f64,
) -> ExtParam {
    ExtParam {
        parameter,
        label,
        quantity,
        slider: Slider { min, max, step },
        field,
    }
}

/// The extended car's parameter controls, in [`ExtParameter::ALL`]'s order (the sliders' ranges
/// are the page's choice; the allowed ranges are the core's, [`ExtendedCar::range`]).
pub const EXT_PARAMS: [ExtParam; 8] = [
    ext(
        ExtParameter::PitchRadius,
        "Body pitch radius of gyration r",
        "length",
        "pitch_radius_ft",
        5.0,
        60.0,
        0.1,
    ),
    ext(
        ExtParameter::Nb,
        "Body bending damping n_B",
        "ratio",
        "nb",
        0.0,
        0.1,
        0.001,
    ),
    ext(
        ExtParameter::TransformerX,
        "Transformer position x_g (from the front end)",
        "length",
        "transformer_x_ft",
        0.0,
        120.0,
        0.5,
    ),
    ext(
        ExtParameter::BogieWeight,
        "Bogie weight W_t (0: massless, rigid primary)",
        "weight",
        "bogie_weight_lb",
        0.0,
        20000.0,
        50.0,
    ),
    ext(
        ExtParameter::BogieRadius,
        "Bogie pitch radius of gyration r_t",
        "length",
        "bogie_radius_ft",
        0.5,
        5.0,
        0.01,
    ),
    ext(
        ExtParameter::AxleSpacing,
        "Axle spacing 2a (0: one input per truck)",
        "length",
        "axle_spacing_ft",
        0.0,
        15.0,
        0.05,
    ),
    ext(
        ExtParameter::Fp,
        "Primary frequency f_p",
        "frequency",
        "fp_hz",
        2.0,
        20.0,
        0.05,
    ),
    ext(
        ExtParameter::Np,
        "Primary damping n_p",
        "ratio",
        "np",
        0.0,
        1.0,
        0.005,
    ),
];

/// The speed slider, mph (the field takes up to [`MAX_SPEED_MPH`]).
pub const SPEED_SLIDER_MPH: Slider = Slider {
    min: 10.0,
    max: 250.0,
    step: 1.0,
};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum KeyKind {
    /// A number, in the paper's units.
    Number,
    /// One of `choices`.
    Choice,
    /// A text with its own grammar (seats, vary, run_from).
    Text,
}

/// The allowed range of a number, as the core checks it (where it is a fixed one).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Range {
    pub min: f64,
    pub min_inclusive: bool,
    pub max: f64,
    pub max_inclusive: bool,
}

/// One key of the state.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct KeySchema {
    pub key: &'static str,
    pub kind: KeyKind,
    pub default: Value,
    /// The allowed values of a choice.
    pub choices: Vec<&'static str>,
    /// The allowed range of a number (`None` where it depends on other keys or the core
    /// checks it some other way).
    pub range: Option<Range>,
    pub slider: Option<Slider>,
    pub label: Option<&'static str>,
    /// The quantity of its display unit (a key of the units table, or `k`).
    pub quantity: Option<&'static str>,
    /// The field of the core's CarParameters it is.
    pub field: Option<&'static str>,
}

/// The spectral slopes of the paper's Fig. 8.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Slopes {
    pub high: f64,
    pub middle: f64,
}

/// Everything the page builds its controls and messages from.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Schema {
    pub keys: Vec<KeySchema>,
    pub link_keys: Vec<&'static str>,
    pub text_keys: Vec<&'static str>,
    /// The paper's figures, by id, in the page's order.
    pub figures: Vec<&'static str>,
    /// The extended car's figures, by id, in the page's order (the core's
    /// [`crate::figures::FigureId::EXTENDED`]).
    pub extended_figures: Vec<&'static str>,
    /// The study's figures the page draws with the on-demand module whatever the car model
    /// ([`crate::figures::Layout::drawn_on_demand`]: the page's module does not lay them out).
    pub on_demand_figures: Vec<&'static str>,
    /// The extended car's parameter keys, in the order of their group on the page.
    pub extended_params: Vec<&'static str>,
    /// The extended car's presets (the core's [`ExtendedCar::presets`]), by name.
    pub presets: Vec<&'static str>,
    /// The body's free-free bending frequency over the paper's f_B (1.034).
    pub free_free_bending_ratio: f64,
    /// The numeric keys whose empty field means none (0): [`BLANK_IS_NONE`].
    pub blank_is_none: Vec<&'static str>,
    pub front: &'static str,
    pub reproduce: &'static str,
    pub tracks: Vec<&'static str>,
    pub measured: Vec<&'static str>,
    /// Where each spectrum comes from (`fra` and `erri` for every class and level).
    pub track_sources: BTreeMap<&'static str, String>,
    pub slopes: Slopes,
    pub max_seats: usize,
    pub front_points: usize,
    pub figure_points: usize,
    pub draft_points: usize,
    /// The walkthrough's steps ([`super::WALK_STEPS`]).
    pub walk_steps: usize,
    /// The compare's most pinned designs ([`super::MAX_PINS`]) and the longest name.
    pub max_pins: usize,
    pub max_pin_name_chars: usize,
    pub criteria: Vec<&'static str>,
    pub locations: Vec<&'static str>,
    pub varied: Vec<&'static str>,
    pub runs: Vec<&'static str>,
    pub units: Vec<&'static str>,
    pub speed_slider_mph: Slider,
    pub default_k: f64,
    /// Metres per foot.
    pub m_per_ft: f64,
    /// Metres per inch (the ride's defect depth, in or mm).
    pub m_per_in: f64,
    /// A field refused because of its partner may be valid once the partner changes.
    pub partners: BTreeMap<&'static str, &'static str>,
    /// The realistic ranges: a value outside is accepted but flagged with the reason
    /// ([`super::PLAUSIBLE`]).
    pub plausible: Vec<super::Plausible>,
}

/// The fields of the core's [`CarParameters`], in [`Parameter::ALL`]'s order (checked against
/// its serde names by the tests).
const CAR_FIELDS: [&str; 9] = [
    "car_weight_lb",
    "transformer_weight_lb",
    "length_ft",
    "truck_ft",
    "fs_hz",
    "fb_hz",
    "fg_hz",
    "ng",
    "ns",
];

/// The texts under the roughness choice.
fn track_sources() -> BTreeMap<&'static str, String> {
    BTreeMap::from([
        ("paper", "Mixson & Steiner (1969), Fig. 8: φ(f) = K f^−n with K = 1; results per unit K.".to_string()),
        ("power_law", "The paper’s form as a spatial spectrum φ(ν) = K ν^−n at the train speed: absolute results.".to_string()),
        ("fra", format!("US FRA track classes (one-sided, per rad/m): S(Ω) = k A_v Ω_c² / (Ω²(Ω² + Ω_c²)), k = {FRA_K}, Ω_c = {FRA_OMEGA_C} rad/m, as tabulated by Berawi (2013) and used in TTB-2D (NTNU).")),
        ("erri", format!("ERRI B176 / ORE B176 (1989): S(Ω) = A_v Ω_c² / ((Ω² + Ω_r²)(Ω² + Ω_c²)), Ω_c = {ERRI_OMEGA_C}, Ω_r = {ERRI_OMEGA_R} rad/m; checked against GENSYS’s and SIMPACK’s tables.")),
        ("measured", format!("The imported profile’s Welch spectrum, smoothed to {SMOOTHING_PER_DECADE} values per decade and continued beyond its ends with the fitted slope.")),
        ("measured_fit", "The imported profile’s least-squares fit K ν^−n over the fit band; a share link carries this K and n.".to_string()),
    ])
}

/// The ride's controls' labels (issue 13).
fn ride_label(key: &str) -> Option<&'static str> {
    Some(match key {
        "ride" => "Ride over",
        "ride_seed" => "Seed of the synthetic profile",
        "defect" => "Defect",
        "defect_ft" => "Defect length",
        "defect_in" => "Defect depth (negative: a bump)",
        "ride_s" => "Duration (s; empty: the default)",
        "ride_dt" => "Time step (s; empty: the default)",
        _ => return None,
    })
}

/// The range of a key the core checks against fixed limits.
fn range(key: &str) -> Option<Range> {
    let r = |min, min_inclusive, max, max_inclusive| {
        Some(Range {
            min,
            min_inclusive,
            max,
            max_inclusive,
        })
    };
    if let Some(p) = Parameter::from_key(key) {
        if p == Parameter::Truck {
            return None; // 0 < x_t < L/2
        }
        let (lo, inclusive, hi) = CarParameters::PAPER.range(p);
        return r(lo, inclusive, hi, true);
    }
    if let Some(p) = ExtParameter::from_key(key) {
        return match p {
            // They depend on L and x_t.
            ExtParameter::PitchRadius | ExtParameter::TransformerX | ExtParameter::AxleSpacing => {
                None
            }
            _ => {
                let (lo, inclusive, hi) = ExtendedCar::paper().range(p);
                r(lo, inclusive, hi, true)
            }
        };
    }
    match key {
        super::FB_FF => r(0.0, true, crate::car::MAX_FREQUENCY_HZ, true),
        "n" => r(0.0, true, MAX_RANDOM_SLOPE, false),
        "speed" => r(0.0, false, MAX_SPEED_MPH, true),
        "fmin" | "rms_fmin" => r(0.0, true, MAX_BAND_HZ, true),
        "fmax" | "rms_fmax" => r(0.0, false, MAX_BAND_HZ, true),
        "walk" => r(0.0, true, WALK_STEPS as f64, true),
        "ride_seed" => r(0.0, true, super::MAX_LINK_SEED, true),
        // 0: the default; else the core's ranges.
        "ride_s" => r(0.0, true, crate::simulation::MAX_DURATION_S, true),
        "ride_dt" => r(0.0, true, crate::simulation::MAX_DT_S, true),
        "defect_ft" => r(0.0, true, crate::simulation::MAX_DEFECT_LENGTH_FT, true),
        "defect_in" => {
            let d = crate::simulation::MAX_DEFECT_DEPTH_FT * crate::units::IN_PER_FT;
            r(-d, true, d, true)
        }
        _ => None,
    }
}

/// [`schema()`] as JSON (`serde_json::to_string`, compact, and a newline), what the page's module
/// hands the page: the module then holds this text, not the code that builds the schema. A test
/// (`crate/tests/state.rs`) checks it is `schema()`'s, byte for byte; regenerate it with
/// `RAILCAR_BLESS=1 cargo test --test state`.
pub const SCHEMA_JSON: &str = include_str!("schema.json");

/// The page's schema.
pub fn schema() -> Schema {
    let d = PageState::default();
    let figures: Vec<&'static str> = crate::figures::figure_ids();
    let extended_figures = crate::figures::extended_figure_ids();
    let mut views = figures.clone();
    views.extend(extended_figures.iter().filter(|id| !figures.contains(id)));
    views.extend([FRONT, REPRODUCE]);
    let keys = LINK_KEYS
        .iter()
        .map(|&key| {
            let choices: Vec<&'static str> = match key {
                "input" => InputChoice::names(),
                "track" => TrackChoice::names(),
                "units" => UnitsChoice::names(),
                "view" => views.clone(),
                "crit" => CritChoice::names(),
                "loc" => LocChoice::names(),
                "run" => RunChoice::names(),
                "model" => ModelChoice::names(),
                "delay" => DelayChoice::names(),
                "present" => PresentChoice::names(),
                "ride" => super::RideChoice::names(),
                "defect" => crate::simulation::DefectKind::ALL
                    .iter()
                    .map(|k| k.key())
                    .collect(),
                _ => Vec::new(),
            };
            let kind = if !choices.is_empty() {
                KeyKind::Choice
            } else if is_text_key(key) {
                KeyKind::Text
            } else {
                KeyKind::Number
            };
            let p = PARAMS.iter().position(|p| p.parameter.key() == key);
            let e = EXT_PARAMS.iter().find(|p| p.parameter.key() == key);
            let ff = key == super::FB_FF;
            KeySchema {
                key,
                kind,
                default: d.get(key).unwrap_or(Value::Number(f64::NAN)),
                choices,
                range: range(key),
                slider: match (p, e) {
                    (Some(i), _) => Some(PARAMS[i].slider),
                    (None, Some(e)) => Some(e.slider),
                    _ if ff => Some(FB_FF_SLIDER),
                    _ if key == "speed" => Some(SPEED_SLIDER_MPH),
                    _ => None,
                },
                label: p
                    .map(|i| PARAMS[i].label)
                    .or(e.map(|e| e.label))
                    .or(ff.then_some(FB_FF_LABEL))
                    .or(ride_label(key)),
                quantity: match (p, e, key) {
                    (Some(i), _, _) => Some(PARAMS[i].quantity),
                    (None, Some(e), _) => Some(e.quantity),
                    (None, None, "speed") => Some("speed"),
                    (None, None, "k") => Some("k"),
                    (None, None, super::FB_FF) => Some("frequency"),
                    (None, None, "defect_ft") => Some("length"),
                    // in or mm: the schema's m_per_in converts it.
                    (None, None, "defect_in") => Some("depth"),
                    _ => None,
                },
                field: p
                    .map(|i| CAR_FIELDS[i])
                    .or(e.map(|e| e.field))
                    .or(ff.then_some("fb_free_free_hz")),
            }
        })
        .collect();
    Schema {
        keys,
        link_keys: LINK_KEYS.to_vec(),
        text_keys: TEXT_KEYS.to_vec(),
        figures,
        extended_figures,
        on_demand_figures: crate::figures::on_demand_figure_ids(),
        extended_params: EXT_PARAMS
            .iter()
            .map(|p| p.parameter.key())
            .chain([super::FB_FF])
            .collect(),
        presets: ExtendedCar::presets(d.speed).iter().map(|p| p.0).collect(),
        free_free_bending_ratio: crate::car::extended::free_free_bending_ratio(),
        blank_is_none: BLANK_IS_NONE.to_vec(),
        front: FRONT,
        reproduce: REPRODUCE,
        tracks: TrackChoice::names(),
        measured: TrackChoice::MEASURED.iter().map(|t| t.as_str()).collect(),
        track_sources: track_sources(),
        slopes: Slopes {
            high: PowerLawSpectrum::HIGH.n,
            middle: PowerLawSpectrum::MIDDLE.n,
        },
        max_seats: MAX_SEATS,
        front_points: FRONT_POINTS,
        figure_points: d.points,
        draft_points: DRAFT_POINTS,
        walk_steps: WALK_STEPS,
        max_pins: super::MAX_PINS,
        max_pin_name_chars: super::MAX_PIN_NAME_CHARS,
        criteria: CritChoice::names(),
        locations: LocChoice::names(),
        varied: [Parameter::Fg, Parameter::Ng, Parameter::Ns]
            .iter()
            .map(|p| p.key())
            .collect(),
        runs: RunChoice::names(),
        units: UnitsChoice::names(),
        speed_slider_mph: SPEED_SLIDER_MPH,
        default_k: DEFAULT_K,
        m_per_ft: M_PER_FT,
        m_per_in: crate::units::M_PER_IN,
        partners: BTreeMap::from([
            ("fmin", "fmax"),
            ("fmax", "fmin"),
            ("rms_fmin", "rms_fmax"),
            ("rms_fmax", "rms_fmin"),
            ("length_ft", "truck_ft"),
            ("truck_ft", "length_ft"),
            ("fg_lo", "fg_hi"),
            ("fg_hi", "fg_lo"),
            ("ng_lo", "ng_hi"),
            ("ng_hi", "ng_lo"),
            ("ns_lo", "ns_hi"),
            ("ns_hi", "ns_lo"),
            ("transformer_x_ft", "length_ft"),
            ("pitch_radius_ft", "length_ft"),
            ("axle_spacing_ft", "truck_ft"),
        ]),
        plausible: super::PLAUSIBLE.to_vec(),
    }
}
