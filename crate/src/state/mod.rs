//! The page's state, defined once: every share-link key with its paper default
//! ([`PageState`]), the schema the page builds its controls from ([`schema`]), the check of one
//! changed value against the rest ([`PageState::check`]), the link codec ([`decode`],
//! [`encode`]), the seat lists ([`parse_seats`]) and the conversions to the core's types
//! ([`PageState::car`], [`PageState::settings`], [`PageState::objective`], …).
//!
//! Plain Rust, no web dependency: the page reaches it through `web_state` (wasm32 only). The
//! messages are the page's own, word for word, and the core's for the values it checks.

mod codec;
mod compare;
mod plausible;
mod schema;
mod seats;

pub use codec::{
    decode, encode, form_pairs, js_number, js_number_string, to_precision_10, Decoded,
};
pub use compare::{
    export_notes, parse_pins, parse_yaxes, pins_text, read_compare, sanitise_pin_name, yaxes_text,
    FixedAxis, Pin, PinnedExtended, MAX_COMPARE_TEXT_CHARS, MAX_PINS, MAX_PIN_NAME_CHARS,
};
pub use plausible::{Plausible, PLAUSIBLE};
pub use schema::{
    schema, ExtParam, KeyKind, KeySchema, Param, Range, Schema, Slider, BLANK_IS_NONE, EXT_PARAMS,
    LINK_KEYS, PARAMS, RIDE_KEYS, SCHEMA_JSON, SPEED_SLIDER_MPH, TEXT_KEYS,
};
pub use seats::{parse_seats, SeatPosition};

use crate::car::extended::{ExtParameter, ExtendedCar};
use crate::car::{CarParameters, Location, Parameter};
use crate::design::{Bands, Bounds, CarModel, Criterion, Objective, Seat};
use crate::error::check_range;
use crate::excitation::{Band, Input, PowerLawSpectrum, RandomInput};
use crate::excitation::{Disturbance, MeasuredSpectrum, TrackInput, TrackSpectrum};
use crate::simulation::{
    Defect, DefectKind, MAX_DEFECT_DEPTH_FT, MAX_DEFECT_LENGTH_FT, MAX_DT_S, MAX_DURATION_S,
    MIN_DT_S,
};
use crate::study::{FigureSettings, COMFORT_FALLBACK};
use crate::units::{Units, IN_PER_FT};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::sync::Arc;

/// A closed set of link values, each written as its string in links and in the JS state.
macro_rules! choice {
    ($(#[$doc:meta])* $name:ident { $($(#[$vdoc:meta])* $var:ident = $s:literal),* $(,)? }) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
        pub enum $name { $($(#[$vdoc])* #[serde(rename = $s)] $var),* }
        impl $name {
            pub const ALL: &'static [$name] = &[$($name::$var),*];
            pub fn as_str(self) -> &'static str {
                match self { $($name::$var => $s),* }
            }
            pub fn parse(s: &str) -> Option<$name> {
                Self::ALL.iter().copied().find(|c| c.as_str() == s)
            }
            /// Every value's string, in order.
            pub fn names() -> Vec<&'static str> {
                Self::ALL.iter().map(|c| c.as_str()).collect()
            }
        }
    };
}

choice!(
    /// The input: a sine of unit amplitude or random roughness.
    InputChoice { Sine = "sine", Random = "random" }
);
choice!(
    /// The roughness: the paper's per-unit-K input, or a track spectrum at the train speed.
    TrackChoice {
        Paper = "paper", PowerLaw = "power_law", Fra1 = "fra1", Fra2 = "fra2", Fra3 = "fra3",
        Fra4 = "fra4", Fra5 = "fra5", Fra6 = "fra6", ErriLow = "erri_low",
        ErriHigh = "erri_high", Measured = "measured", MeasuredFit = "measured_fit",
    }
);
choice!(
    /// Display units (the link keeps the paper's US values whatever they are).
    UnitsChoice { Us = "us", Si = "si" }
);
choice!(
    /// The design search's criterion (the core's [`Criterion`]).
    CritChoice { Peak = "peak", Rms = "rms", Aw = "aw", Wz = "wz" }
);
choice!(
    /// Where the criterion is computed: one of the paper's locations, or weighted seats.
    LocChoice { End = "end", Centre = "centre", Transformer = "transformer", Seats = "seats" }
);
choice!(
    /// Which design result a link re-opens: none, the joint optimum or the Pareto front.
    RunChoice { None = "", Joint = "joint", Front = "front" }
);
choice!(
    /// The car model: the paper's 3-DOF car, or the extended car of issue 11 (pitch, the axles'
    /// delay, bogies, bending damping, the transformer anywhere).
    ModelChoice { Paper = "paper", Extended = "extended" }
);
choice!(
    /// The extended car's axle delays at the train speed: on, or off (every axle in phase, the
    /// paper's input).
    DelayChoice { On = "on", Off = "off" }
);
choice!(
    /// Presentation mode (issue 12): large plot text and legends, one figure per screen.
    PresentChoice { Off = "off", On = "on" }
);
choice!(
    /// The page's ride in the time domain (issue 13): none (its panel closed), over a
    /// synthetic profile of the state's track spectrum, or over a discrete defect. A link with
    /// a ride runs it once the page is ready.
    RideChoice { None = "", Track = "track", Defect = "defect" }
);

impl TrackChoice {
    /// The two tracks that need the profile kept in the browser.
    pub const MEASURED: [TrackChoice; 2] = [TrackChoice::Measured, TrackChoice::MeasuredFit];

    pub fn is_measured(self) -> bool {
        Self::MEASURED.contains(&self)
    }

    /// The core's spectrum of a standard track (`None` for the paper's, the power law and the
    /// measured ones, which take values from elsewhere).
    fn standard(self) -> Option<TrackSpectrum> {
        use TrackChoice as T;
        Some(match self {
            T::Fra1 | T::Fra2 | T::Fra3 | T::Fra4 | T::Fra5 | T::Fra6 => TrackSpectrum::Fra {
                class: self.as_str()[3..].parse().unwrap_or(4),
            },
            T::ErriLow => TrackSpectrum::Erri {
                level: Disturbance::Low,
            },
            T::ErriHigh => TrackSpectrum::Erri {
                level: Disturbance::High,
            },
            T::Paper | T::PowerLaw | T::Measured | T::MeasuredFit => return None,
        })
    }
}

impl UnitsChoice {
    pub fn core(self) -> Units {
        match self {
            UnitsChoice::Us => Units::Us,
            UnitsChoice::Si => Units::Si,
        }
    }
}

impl CritChoice {
    pub fn core(self) -> Criterion {
        match self {
            CritChoice::Peak => Criterion::Peak,
            CritChoice::Rms => Criterion::Rms,
            CritChoice::Aw => Criterion::Aw,
            CritChoice::Wz => Criterion::Wz,
        }
    }
}

/// The roughness level K of the default power law, ft²·(cycle/ft)^(n−1): about FRA class 4 at
/// a 10 m wavelength with n = 2.07.
pub const DEFAULT_K: f64 = 3.5e-6;
/// The seats of the default seat list: spread over the car's middle (x/L:weight).
pub const DEFAULT_SEATS: &str = "0.25:1, 0.5:1, 0.75:1";
/// Values per sweep while a control moves (minimisers unrefined).
pub const DRAFT_POINTS: usize = 21;
/// Designs of the page's Pareto front.
pub const FRONT_POINTS: usize = 21;
/// The figure id of the Pareto front (shown once the worker has computed it).
pub const FRONT: &str = "front";
/// The view of the reproduction of the paper.
pub const REPRODUCE: &str = "reproduce";
/// The steps of the guided walkthrough of the paper (issue 12; their texts are the page's,
/// `www/walkthrough.js`, which holds one per step): the link's `walk` is 0 (closed) or 1…this.
pub const WALK_STEPS: usize = 7;
/// The largest seed a link carries: 10¹⁰ − 1, the largest whole number its ten significant
/// digits (`toPrecision(10)`) hold exactly.
pub const MAX_LINK_SEED: f64 = 9_999_999_999.0;
/// The page's default defect: a dipped joint 20 ft long, 0.5 in deep (the CLI's example).
pub const DEFAULT_DEFECT_LENGTH_FT: f64 = 20.0;
/// The page's default defect's depth, in.
pub const DEFAULT_DEFECT_DEPTH_IN: f64 = 0.5;

/// Whether this build checks the texts and values only the on-demand module uses in full: the
/// compare's `pins` and `yaxes` texts (read in full, not only their length) and the ride's
/// numbers (their ranges, not only that they are numbers). Every build but the page's module,
/// which holds neither the compare nor the ride: the page asks the on-demand module
/// (`ride_check`, `ride_link_problems`, `compare_link`) before it uses them, and the worker's
/// ride checks them again, so a value the page's module let through is refused there with the
/// same message. This keeps the page's first load within its budget.
pub(crate) const FULL_CHECK: bool = cfg!(any(not(target_arch = "wasm32"), feature = "extra"));

/// Every share-link key of the page, its field named as the key (so the JavaScript object is
/// `state.fg`, `state.length_ft`, …). Values in the paper's units: lb, ft, Hz, mph.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PageState {
    /// Car weight W, lb.
    pub car_lb: f64,
    /// Transformer weight W_g, lb.
    pub tr_lb: f64,
    /// Car length L, ft.
    pub length_ft: f64,
    /// Suspension point x_t, ft from the car end.
    pub truck_ft: f64,
    /// Car bounce frequency f_s, Hz.
    pub fs: f64,
    /// Car bending frequency f_B, Hz.
    pub fb: f64,
    /// Transformer frequency f_g, Hz.
    pub fg: f64,
    /// Transformer damping n_g.
    pub ng: f64,
    /// Car damping n_s.
    pub ns: f64,
    pub input: InputChoice,
    pub track: TrackChoice,
    /// Slope n of K f^−n (the paper's) or K ν^−n (a track).
    pub n: f64,
    /// Level K of K ν^−n, ft²·(cycle/ft)^(n−1).
    pub k: f64,
    /// Train speed, mph.
    pub speed: f64,
    /// The peak band, Hz.
    pub fmin: f64,
    pub fmax: f64,
    /// The rms (and comfort) band, Hz.
    pub rms_fmin: f64,
    pub rms_fmax: f64,
    /// Values per sweep.
    pub points: usize,
    pub units: UnitsChoice,
    /// The figure (or `front`, `reproduce`) the link scrolls to.
    pub view: String,
    pub crit: CritChoice,
    pub loc: LocChoice,
    /// Seats as `x/L:weight` pairs, comma separated.
    pub seats: String,
    /// The varied parameters: `fg`, `ng`, `ns`, comma separated.
    pub vary: String,
    pub fg_lo: f64,
    pub fg_hi: f64,
    pub ng_lo: f64,
    pub ng_hi: f64,
    pub ns_lo: f64,
    pub ns_hi: f64,
    pub run: RunChoice,
    /// f_g, n_g, n_s the open result started from, comma separated.
    pub run_from: String,
    /// The car model (the keys below are the extended car's, unused by the paper's).
    pub model: ModelChoice,
    /// The axles' delays at [`speed`](Self::speed) (the extended car).
    pub delay: DelayChoice,
    /// Body pitch radius of gyration r, ft.
    pub pitch_radius_ft: f64,
    /// Body bending damping ratio n_B.
    pub nb: f64,
    /// Transformer position x_g from the front end, ft.
    pub transformer_x_ft: f64,
    /// One bogie's weight W_t, lb (0 = massless, rigid primary).
    pub bogie_lb: f64,
    /// Bogie pitch radius of gyration r_t, ft.
    pub bogie_radius_ft: f64,
    /// Axle spacing 2a, ft (0 = one input per truck).
    pub axle_spacing_ft: f64,
    /// Primary frequency f_p, Hz.
    pub fp: f64,
    /// Primary damping ratio n_p.
    pub np: f64,
    /// The body's measured free-free bending frequency, Hz, replacing the paper's 1.034 f_B in
    /// the extended car ([`ExtendedCar::fb_free_free_hz`]); 0 (the default, an empty field or
    /// a link without the key) = none: the bending stiffness is the paper's, from f_B.
    pub fb_ff: f64,
    /// The walkthrough's step, 1…[`WALK_STEPS`] (0: closed), a whole number.
    pub walk: f64,
    /// Presentation mode.
    pub present: PresentChoice,
    /// The ride (issue 13): what it runs over ("" none, "track", "defect").
    pub ride: RideChoice,
    /// The synthetic profile's seed, a whole number 0 … [`MAX_LINK_SEED`].
    pub ride_seed: f64,
    /// The defect's kind: a [`DefectKind`] key (dip, cosine, step).
    pub defect: String,
    /// The defect's length, ft.
    pub defect_ft: f64,
    /// The defect's depth, in (positive down; a negative cosine dip is a bump).
    pub defect_in: f64,
    /// The ride's duration, s (0: the core's default for its source).
    pub ride_s: f64,
    /// The ride's step, s (0: the core's default for the car and the profile).
    pub ride_dt: f64,
    /// The pinned designs (compare, issue 12): [`parse_pins`]'s text, empty for none.
    pub pins: String,
    /// The fixed axes (compare): [`parse_yaxes`]'s text, empty for none.
    pub yaxes: String,
}

impl Default for PageState {
    /// The paper's car at its sine optimum, the paper's bands and slopes, the design search
    /// over [`Bounds::PAPER`]; the paper's model. The extended car's keys default to the preset
    /// "the paper's car with pitch and delay" ([`ExtendedCar::paper_with_pitch_and_delay`]:
    /// r = L/√12, n_B = 0, x_g = L/2, massless rigid bogies on one input per truck, the delay
    /// on), so that choosing the extended model shows what pitch and the trucks' delay change.
    fn default() -> Self {
        let p = CarParameters::PAPER;
        let b = Bounds::PAPER;
        let e = ExtendedCar::paper_with_pitch_and_delay(COMFORT_FALLBACK.speed_mph);
        PageState {
            car_lb: p.car_weight_lb,
            tr_lb: p.transformer_weight_lb,
            length_ft: p.length_ft,
            truck_ft: p.truck_ft,
            fs: p.fs_hz,
            fb: p.fb_hz,
            fg: p.fg_hz,
            ng: p.ng,
            ns: p.ns,
            input: InputChoice::Sine,
            track: TrackChoice::Paper,
            n: PowerLawSpectrum::HIGH.n,
            k: DEFAULT_K,
            // The README's example, as the comfort figures' fallback.
            speed: COMFORT_FALLBACK.speed_mph,
            fmin: Band::PEAKS.lo_hz,
            fmax: Band::PEAKS.hi_hz,
            rms_fmin: Band::RMS.lo_hz,
            rms_fmax: Band::RMS.hi_hz,
            points: FigureSettings::default().points,
            units: UnitsChoice::Us,
            view: crate::figures::FigureId::ALL[0].as_str().to_string(),
            crit: CritChoice::Peak,
            loc: LocChoice::End,
            seats: DEFAULT_SEATS.to_string(),
            vary: [Parameter::Fg, Parameter::Ng, Parameter::Ns]
                .map(Parameter::key)
                .join(","),
            fg_lo: b.fg_hz[0],
            fg_hi: b.fg_hz[1],
            ng_lo: b.ng[0],
            ng_hi: b.ng[1],
            ns_lo: b.ns[0],
            ns_hi: b.ns[1],
            run: RunChoice::None,
            run_from: String::new(),
            model: ModelChoice::Paper,
            delay: DelayChoice::On,
            pitch_radius_ft: e.pitch_radius_ft,
            nb: e.nb,
            transformer_x_ft: e.transformer_x_ft,
            bogie_lb: e.bogie_weight_lb,
            bogie_radius_ft: e.bogie_radius_ft,
            axle_spacing_ft: e.axle_spacing_ft,
            fp: e.fp_hz,
            np: e.np,
            fb_ff: e.fb_free_free_hz.unwrap_or(0.0),
            walk: 0.0,
            present: PresentChoice::Off,
            ride: RideChoice::None,
            ride_seed: 1.0,
            defect: DefectKind::DippedJoint.key().to_string(),
            defect_ft: DEFAULT_DEFECT_LENGTH_FT,
            defect_in: DEFAULT_DEFECT_DEPTH_IN,
            ride_s: 0.0,
            ride_dt: 0.0,
            pins: String::new(),
            yaxes: String::new(),
        }
    }
}

/// One value of a key: a number (numeric keys) or a text (the others).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Value {
    Number(f64),
    Text(String),
}

/// A refused value: the key that was set and why (the message names the key, or the key it
/// conflicts with, as the page shows it).
#[derive(Clone, Debug, PartialEq)]
pub struct FieldError {
    pub key: String,
    pub message: String,
}

impl fmt::Display for FieldError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for FieldError {}

/// The fitted K ν^−n (K in ft²·(cycle/ft)^(n−1)) of the profile kept in the browser: what a
/// link carries of it, and what the measured tracks are checked with.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ProfileFit {
    pub k: f64,
    pub n: f64,
}

/// The spectra of the imported profile, as its analysis gives them: `fit_us` (a power law in
/// the core's units) and `measured` (the smoothed spectrum). Other fields are ignored, so the
/// page can pass its analysis result as it is.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ProfileSpectra {
    pub fit_us: TrackSpectrum,
    pub measured: Arc<MeasuredSpectrum>,
}

impl ProfileSpectra {
    /// The fit's K and n, if the fit is the power law it should be.
    pub fn fit(&self) -> Option<ProfileFit> {
        match self.fit_us {
            TrackSpectrum::PowerLaw { k, n } => Some(ProfileFit { k, n }),
            _ => None,
        }
    }
}

/// The design search as the worker takes it: the car, the objective, the varied parameters and
/// their bounds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignRequest {
    pub car: CarParameters,
    pub objective: Objective,
    pub free: Vec<Parameter>,
    pub bounds: Bounds,
}

const NEEDS_PROFILE: &str = "track: import a measured profile first";

/// The keys of the car parameters, in [`Parameter::ALL`]'s order.
fn parameter(key: &str) -> Option<Parameter> {
    Parameter::from_key(key)
}

const BOUND_KEYS: [&str; 6] = ["fg_lo", "fg_hi", "ng_lo", "ng_hi", "ns_lo", "ns_hi"];
const SETTINGS_KEYS: [&str; 8] = [
    "n", "k", "speed", "fmin", "fmax", "rms_fmin", "rms_fmax", "points",
];

impl PageState {
    /// The value of `key` (`None` for an unknown key).
    pub fn get(&self, key: &str) -> Option<Value> {
        if let Some(v) = self.number(key) {
            return Some(Value::Number(v));
        }
        Some(Value::Text(
            match key {
                "input" => self.input.as_str(),
                "track" => self.track.as_str(),
                "units" => self.units.as_str(),
                "view" => &self.view,
                "crit" => self.crit.as_str(),
                "loc" => self.loc.as_str(),
                "seats" => &self.seats,
                "vary" => &self.vary,
                "run" => self.run.as_str(),
                "run_from" => &self.run_from,
                "model" => self.model.as_str(),
                "delay" => self.delay.as_str(),
                "present" => self.present.as_str(),
                "ride" => self.ride.as_str(),
                "defect" => &self.defect,
                "pins" => &self.pins,
                "yaxes" => &self.yaxes,
                _ => return None,
            }
            .to_string(),
        ))
    }

    fn number(&self, key: &str) -> Option<f64> {
        Some(match key {
            "car_lb" => self.car_lb,
            "tr_lb" => self.tr_lb,
            "length_ft" => self.length_ft,
            "truck_ft" => self.truck_ft,
            "fs" => self.fs,
            "fb" => self.fb,
            "fg" => self.fg,
            "ng" => self.ng,
            "ns" => self.ns,
            "n" => self.n,
            "k" => self.k,
            "speed" => self.speed,
            "fmin" => self.fmin,
            "fmax" => self.fmax,
            "rms_fmin" => self.rms_fmin,
            "rms_fmax" => self.rms_fmax,
            "points" => self.points as f64,
            "fg_lo" => self.fg_lo,
            "fg_hi" => self.fg_hi,
            "ng_lo" => self.ng_lo,
            "ng_hi" => self.ng_hi,
            "ns_lo" => self.ns_lo,
            "ns_hi" => self.ns_hi,
            "pitch_radius_ft" => self.pitch_radius_ft,
            "nb" => self.nb,
            "transformer_x_ft" => self.transformer_x_ft,
            "bogie_lb" => self.bogie_lb,
            "bogie_radius_ft" => self.bogie_radius_ft,
            "axle_spacing_ft" => self.axle_spacing_ft,
            "fp" => self.fp,
            "np" => self.np,
            FB_FF => self.fb_ff,
            "walk" => self.walk,
            "ride_seed" => self.ride_seed,
            "defect_ft" => self.defect_ft,
            "defect_in" => self.defect_in,
            "ride_s" => self.ride_s,
            "ride_dt" => self.ride_dt,
            _ => return None,
        })
    }

    fn number_slot(&mut self, key: &str) -> Option<&mut f64> {
        Some(match key {
            "car_lb" => &mut self.car_lb,
            "tr_lb" => &mut self.tr_lb,
            "length_ft" => &mut self.length_ft,
            "truck_ft" => &mut self.truck_ft,
            "fs" => &mut self.fs,
            "fb" => &mut self.fb,
            "fg" => &mut self.fg,
            "ng" => &mut self.ng,
            "ns" => &mut self.ns,
            "n" => &mut self.n,
            "k" => &mut self.k,
            "speed" => &mut self.speed,
            "fmin" => &mut self.fmin,
            "fmax" => &mut self.fmax,
            "rms_fmin" => &mut self.rms_fmin,
            "rms_fmax" => &mut self.rms_fmax,
            "fg_lo" => &mut self.fg_lo,
            "fg_hi" => &mut self.fg_hi,
            "ng_lo" => &mut self.ng_lo,
            "ng_hi" => &mut self.ng_hi,
            "ns_lo" => &mut self.ns_lo,
            "ns_hi" => &mut self.ns_hi,
            "pitch_radius_ft" => &mut self.pitch_radius_ft,
            "nb" => &mut self.nb,
            "transformer_x_ft" => &mut self.transformer_x_ft,
            "bogie_lb" => &mut self.bogie_lb,
            "bogie_radius_ft" => &mut self.bogie_radius_ft,
            "axle_spacing_ft" => &mut self.axle_spacing_ft,
            "fp" => &mut self.fp,
            "np" => &mut self.np,
            FB_FF => &mut self.fb_ff,
            "walk" => &mut self.walk,
            "ride_seed" => &mut self.ride_seed,
            "defect_ft" => &mut self.defect_ft,
            "defect_in" => &mut self.defect_in,
            "ride_s" => &mut self.ride_s,
            "ride_dt" => &mut self.ride_dt,
            _ => return None,
        })
    }

    /// Stores a value already checked by [`check`](Self::check).
    fn put(&mut self, key: &str, value: Value) {
        match value {
            Value::Number(v) if key == "points" => self.points = v as usize,
            Value::Number(v) => {
                if let Some(slot) = self.number_slot(key) {
                    *slot = v;
                }
            }
            Value::Text(t) => match key {
                "input" => self.input = InputChoice::parse(&t).unwrap_or(self.input),
                "track" => self.track = TrackChoice::parse(&t).unwrap_or(self.track),
                "units" => self.units = UnitsChoice::parse(&t).unwrap_or(self.units),
                "crit" => self.crit = CritChoice::parse(&t).unwrap_or(self.crit),
                "loc" => self.loc = LocChoice::parse(&t).unwrap_or(self.loc),
                "run" => self.run = RunChoice::parse(&t).unwrap_or(self.run),
                "model" => self.model = ModelChoice::parse(&t).unwrap_or(self.model),
                "delay" => self.delay = DelayChoice::parse(&t).unwrap_or(self.delay),
                "present" => self.present = PresentChoice::parse(&t).unwrap_or(self.present),
                "ride" => self.ride = RideChoice::parse(&t).unwrap_or(self.ride),
                "defect" if DefectKind::from_key(&t).is_some() => self.defect = t,
                "view" => self.view = t,
                "seats" => self.seats = t,
                "vary" => self.vary = t,
                "run_from" => self.run_from = t,
                // Kept in their canonical form (names sanitised, numbers as the link writes them).
                "pins" => self.pins = compare::canonical(key, t),
                "yaxes" => self.yaxes = compare::canonical(key, t),
                _ => {}
            },
        }
    }

    /// Stores `value` at `key` unchecked against the rest of the state (a whole state handed
    /// back by the page, which built it through [`check`](Self::check) and [`decode`]),
    /// refusing only what the field cannot hold: a text for a number or the reverse, a choice
    /// not in its list, a count of points that is not a whole number up to `u32::MAX` (what a
    /// wasm32 `usize` holds). The message names the key.
    pub fn assign(&mut self, key: &str, value: Value) -> Result<(), String> {
        let text = schema::is_text_key(key);
        let fits = match &value {
            Value::Number(_) if text => false,
            Value::Number(v) if key == "points" => {
                v.fract() == 0.0 && (0.0..=u32::MAX as f64).contains(v)
            }
            Value::Number(_) => self.number(key).is_some(),
            Value::Text(t) => {
                text && match key {
                    "input" => InputChoice::parse(t).is_some(),
                    "track" => TrackChoice::parse(t).is_some(),
                    "units" => UnitsChoice::parse(t).is_some(),
                    "crit" => CritChoice::parse(t).is_some(),
                    "loc" => LocChoice::parse(t).is_some(),
                    "run" => RunChoice::parse(t).is_some(),
                    "model" => ModelChoice::parse(t).is_some(),
                    "delay" => DelayChoice::parse(t).is_some(),
                    "present" => PresentChoice::parse(t).is_some(),
                    "ride" => RideChoice::parse(t).is_some(),
                    "defect" => DefectKind::from_key(t).is_some(),
                    _ => true,
                }
            }
        };
        if !fits {
            let what = match key {
                _ if !text && self.number(key).is_none() => "a key of the link",
                "points" => "a whole number of values per sweep",
                _ if !text => "a number",
                "input" | "track" | "units" | "crit" | "loc" | "run" | "model" | "delay"
                | "present" | "ride" | "defect" => "one of its choices",
                _ => "a text",
            };
            return Err(format!("{}: {what} expected", codec::js_slice(key, 40)));
        }
        self.put(key, value);
        Ok(())
    }

    /// Checks `value` for `key` against the rest of the state, and stores it if it passes.
    /// `fit` is the profile kept in the browser, if any (the measured tracks need one).
    pub fn set(
        &mut self,
        key: &str,
        value: Value,
        fit: Option<ProfileFit>,
    ) -> Result<(), FieldError> {
        self.check(key, &value, fit)?;
        self.put(key, value);
        Ok(())
    }

    /// [`set`](Self::set) from the text of a link or a field: numeric keys read it as
    /// JavaScript's `Number` does (empty or blank is not a number).
    pub fn set_raw(
        &mut self,
        key: &str,
        raw: &str,
        fit: Option<ProfileFit>,
    ) -> Result<(), FieldError> {
        self.set(key, Self::value_of(key, raw), fit)
    }

    /// The value a link's text stands for at `key`.
    pub fn value_of(key: &str, raw: &str) -> Value {
        if schema::is_text_key(key) {
            Value::Text(raw.to_string())
        } else if codec::js_trim(raw).is_empty() && schema::BLANK_IS_NONE.contains(&key) {
            Value::Number(0.0)
        } else if codec::js_trim(raw).is_empty() {
            Value::Number(f64::NAN)
        } else {
            Value::Number(js_number(raw))
        }
    }

    /// Checks one changed value against the rest of the state; the error's message is the
    /// page's (or the core's, for the values the core checks).
    pub fn check(
        &self,
        key: &str,
        value: &Value,
        fit: Option<ProfileFit>,
    ) -> Result<(), FieldError> {
        self.problem(key, value, fit).map_err(|message| FieldError {
            key: key.to_string(),
            message,
        })
    }

    fn problem(&self, key: &str, value: &Value, fit: Option<ProfileFit>) -> Result<(), String> {
        let text = match value {
            Value::Text(t) => Some(t.as_str()),
            Value::Number(_) => None,
        };
        let one_of = |ok: bool, message: String| if ok { Ok(()) } else { Err(message) };
        let list = |names: Vec<&str>| names.join(", ");
        match key {
            "input" => {
                return one_of(
                    text.and_then(InputChoice::parse).is_some(),
                    "input must be sine or random".into(),
                )
            }
            "track" => {
                let Some(t) = text.and_then(TrackChoice::parse) else {
                    return Err(format!(
                        "track must be one of {}",
                        list(TrackChoice::names())
                    ));
                };
                return one_of(!(t.is_measured() && fit.is_none()), NEEDS_PROFILE.into());
            }
            "units" => {
                return one_of(
                    text.and_then(UnitsChoice::parse).is_some(),
                    "units must be us or si".into(),
                )
            }
            "view" => {
                // The paper's figures, then the extended car's own (filters, modes).
                let paper = crate::figures::figure_ids();
                let extended = crate::figures::extended_figure_ids();
                let mut ids = paper.clone();
                ids.extend(extended.into_iter().filter(|id| !paper.contains(id)));
                let ok = text.is_some_and(|t| ids.contains(&t) || t == FRONT || t == REPRODUCE);
                return one_of(
                    ok,
                    format!(
                        "view must be one of {}, {FRONT} or {REPRODUCE}",
                        ids.join(", ")
                    ),
                );
            }
            "crit" => {
                return one_of(
                    text.and_then(CritChoice::parse).is_some(),
                    format!("crit must be one of {}", list(CritChoice::names())),
                )
            }
            "loc" => {
                return one_of(
                    text.and_then(LocChoice::parse).is_some(),
                    format!("loc must be one of {}", list(LocChoice::names())),
                )
            }
            "run" => {
                return one_of(
                    text.and_then(RunChoice::parse).is_some(),
                    "run must be joint or front".into(),
                )
            }
            "delay" => {
                return one_of(
                    text.and_then(DelayChoice::parse).is_some(),
                    format!("delay must be one of {}", list(DelayChoice::names())),
                )
            }
            "present" => {
                return one_of(
                    text.and_then(PresentChoice::parse).is_some(),
                    format!("present must be one of {}", list(PresentChoice::names())),
                )
            }
            "walk" => {
                return match value {
                    Value::Number(v) if v.is_nan() => Err("walk: not a number".into()),
                    Value::Number(v) if v.fract() == 0.0 && (0.0..=WALK_STEPS as f64).contains(v) => Ok(()),
                    Value::Number(v) => Err(format!(
                        "walk: the walkthrough's step must be a whole number from 0 (closed) to {WALK_STEPS}, got {}",
                        js_number_string(*v)
                    )),
                    Value::Text(_) => Err("walk: not a number".into()),
                }
            }
            "model" => {
                let Some(m) = text.and_then(ModelChoice::parse) else {
                    return Err(format!(
                        "model must be one of {}",
                        list(ModelChoice::names())
                    ));
                };
                let next = PageState {
                    model: m,
                    ..self.clone()
                };
                return next.check_car();
            }
            "pins" | "yaxes" => {
                let Some(t) = text else {
                    return Err(format!("{key}: not text"));
                };
                return compare::check_text(key, t);
            }
            "seats" | "vary" | "run_from" => {
                let Some(t) = text else {
                    return Err(format!("{key}: not text"));
                };
                return match key {
                    "seats" => {
                        parse_seats(t, SeatPosition::FractionOfLength, self.length_ft).map(|_| ())
                    }
                    "vary" => parse_vary(t).map(|_| ()),
                    _ => self.check_run_from(t),
                };
            }
            _ => {}
        }
        if key == FB_FF {
            return check_fb_ff(value);
        }
        if let Some(checked) = self.check_ride(key, value) {
            return checked;
        }
        // The extended car's keys (a test checks they are ExtParameter's keys); looked up in
        // the link's keys, not through ExtParameter::from_key, to keep the page's module small.
        let extended = schema::extended_keys().contains(&key);
        let numeric = parameter(key).is_some()
            || extended
            || BOUND_KEYS.contains(&key)
            || SETTINGS_KEYS.contains(&key);
        if !numeric {
            return Err(format!("unknown key “{}”", codec::js_slice(key, 40)));
        }
        let v = match value {
            Value::Number(v) if !v.is_nan() => *v,
            _ => return Err(format!("{key}: not a number")),
        };
        let mut next = self.clone();
        if extended {
            // Checked whatever the model (it applies once the model changes).
            next.put(key, Value::Number(v));
            return next.extended_car().validate().map_err(|e| e.to_string());
        }
        if parameter(key).is_some() {
            next.put(key, Value::Number(v));
            return next.check_car();
        }
        if BOUND_KEYS.contains(&key) {
            next.put(key, Value::Number(v));
            return next.bounds().validate().map_err(|e| e.to_string());
        }
        if key == "points" {
            next.points = points_as_usize(v)?;
        } else {
            next.put(key, Value::Number(v));
        }
        // n, K and the speed are checked whatever the track (they apply once it changes).
        if ["n", "k", "speed"].contains(&key) {
            next.track = TrackChoice::PowerLaw;
        }
        let spectrum = next.checked_random_input(fit)?;
        FigureSettings {
            points: next.points,
            peak_band: next.bands().peak,
            rms_band: next.bands().rms,
            spectrum,
            draft: false,
            optimum: None,
        }
        .validate()
        .map_err(|e| e.to_string())
    }

    /// The random input a check sees: a measured track is checked with the profile's fitted
    /// K ν^−n (the measured spectrum itself was checked by the profile's analysis).
    fn checked_random_input(&self, fit: Option<ProfileFit>) -> Result<RandomInput, String> {
        if self.track.is_measured() {
            let fit = fit.ok_or_else(|| NEEDS_PROFILE.to_string())?;
            return Ok(RandomInput::Track(TrackInput {
                spectrum: TrackSpectrum::PowerLaw { k: fit.k, n: fit.n },
                speed_mph: self.speed,
            }));
        }
        self.random_input(None).map_err(|e| e.message)
    }

    /// The ride's keys (issue 13) checked as the core's ride checks them (`None` for another
    /// key): `ride` and `defect` one of their choices, `ride_seed` a whole number up to
    /// [`MAX_LINK_SEED`], the defect's length and depth in [`Defect::validate`]'s ranges (in ft
    /// and in; a step may have length 0), `ride_s` 0 (the default) or the core's range of a
    /// duration, `ride_dt` 0 (the default) or its range of a step. One range check for all;
    /// the message names the key, its range and unit. The page's module checks the numbers
    /// only for being numbers ([`FULL_CHECK`]).
    fn check_ride(&self, key: &str, value: &Value) -> Option<Result<(), String>> {
        let depth = MAX_DEFECT_DEPTH_FT * IN_PER_FT;
        // (label, lo, lo inclusive, hi, 0 allowed as "the default")
        let (label, lo, inclusive, hi, zero) = match key {
            "ride" | "defect" => {
                let ok = match value {
                    Value::Text(t) if key == "ride" => RideChoice::parse(t).is_some(),
                    Value::Text(t) => DefectKind::from_key(t).is_some(),
                    Value::Number(_) => false,
                };
                return Some(if ok {
                    Ok(())
                } else if key == "ride" {
                    Err("ride must be track or defect (or empty: none)".into())
                } else {
                    Err("defect must be one of dip, cosine, step".into())
                });
            }
            // The page's module: a number; its range is the on-demand module's ([`FULL_CHECK`]).
            "ride_seed" | "defect_ft" | "defect_in" | "ride_s" | "ride_dt" if !FULL_CHECK => {
                return Some(match value {
                    Value::Number(v) if v.is_finite() => Ok(()),
                    _ => Err(format!("{key}: not a number")),
                })
            }
            "ride_seed" => ("seed", 0.0, true, MAX_LINK_SEED, false),
            "defect_ft" => (
                "defect length (ft)",
                0.0,
                self.defect == DefectKind::Step.key(),
                MAX_DEFECT_LENGTH_FT,
                false,
            ),
            "defect_in" => (
                "defect depth (in; negative: a bump)",
                -depth,
                true,
                depth,
                false,
            ),
            "ride_s" => (
                "ride duration (s; 0: the default)",
                0.0,
                false,
                MAX_DURATION_S,
                true,
            ),
            "ride_dt" => (
                "time step (s; 0: the default)",
                MIN_DT_S,
                true,
                MAX_DT_S,
                true,
            ),
            _ => return None,
        };
        let v = match value {
            Value::Number(v) if !v.is_nan() => *v,
            _ => return Some(Err(format!("{key}: not a number"))),
        };
        if zero && v == 0.0 {
            return Some(Ok(()));
        }
        Some(
            check_range(key, label, v, lo, inclusive, hi)
                .map_err(|e| e.to_string())
                .and_then(|()| match key {
                    "ride_seed" if v.fract() != 0.0 => {
                        Err(format!("ride_seed: seed must be a whole number, got {v}"))
                    }
                    _ => Ok(()),
                }),
        )
    }

    /// The ride's defect (its kind, length and depth; not checked), at the start of level
    /// track.
    pub fn defect(&self) -> Defect {
        Defect {
            kind: DefectKind::from_key(&self.defect).unwrap_or(DefectKind::DippedJoint),
            length_ft: self.defect_ft,
            depth_ft: self.defect_in / IN_PER_FT,
            start_ft: 0.0,
        }
    }

    fn check_run_from(&self, t: &str) -> Result<(), String> {
        let [fg, ng, ns] = run_from_values(t)
            .ok_or_else(|| "run_from: f_g, n_g and n_s of the run’s start".to_string())?;
        let car = CarParameters {
            fg_hz: fg,
            ng,
            ns,
            ..self.car()
        };
        car.validate().map_err(|e| format!("run_from: {e}"))
    }

    /// The car of the chosen model checked: the paper's, or the extended one (which also
    /// allows no transformer, W_g = 0).
    fn check_car(&self) -> Result<(), String> {
        match self.model {
            ModelChoice::Paper => self.car().validate(),
            ModelChoice::Extended => self.extended_car().validate(),
        }
        .map_err(|e| e.to_string())
    }

    // --- conversions to the core's types -------------------------------------------------

    /// The extended car: the paper's parameters, the extended ones, the measured free-free
    /// bending frequency `fb_ff` when it is set (above 0), and the axles' delay at the train
    /// speed when `delay` is on (not checked, as [`car`](Self::car)).
    pub fn extended_car(&self) -> ExtendedCar {
        ExtendedCar {
            car: self.car(),
            pitch_radius_ft: self.pitch_radius_ft,
            nb: self.nb,
            transformer_x_ft: self.transformer_x_ft,
            bogie_weight_lb: self.bogie_lb,
            bogie_radius_ft: self.bogie_radius_ft,
            axle_spacing_ft: self.axle_spacing_ft,
            fp_hz: self.fp,
            np: self.np,
            speed_mph: match self.delay {
                DelayChoice::On => Some(self.speed),
                DelayChoice::Off => None,
            },
            fb_free_free_hz: (self.fb_ff > 0.0).then_some(self.fb_ff),
        }
    }

    /// The state's keys of an extended car (`model` extended, every car key, `delay`, the
    /// measured free-free bending frequency `fb_ff` (0 when the car has none), and the speed
    /// when the car has one): what a preset or a vehicle file sets.
    pub fn extended_patch(car: &ExtendedCar) -> Vec<(&'static str, Value)> {
        let c = &car.car;
        let n = Value::Number;
        let mut out = vec![
            ("model", Value::Text(ModelChoice::Extended.as_str().into())),
            (
                "delay",
                Value::Text(
                    match car.speed_mph {
                        Some(_) => DelayChoice::On,
                        None => DelayChoice::Off,
                    }
                    .as_str()
                    .into(),
                ),
            ),
        ];
        for p in Parameter::ALL {
            out.push((p.key(), n(p.get(c))));
        }
        for p in ExtParameter::ALL {
            out.push((p.key(), n(p.get(car))));
        }
        out.push((FB_FF, n(car.fb_free_free_hz.unwrap_or(0.0))));
        if let Some(v) = car.speed_mph {
            out.push(("speed", n(v)));
        }
        out
    }

    /// Sets every key of [`extended_patch`](Self::extended_patch) of `car` (a checked car),
    /// each number to the 10 significant digits a link carries, so that the link restores
    /// the state exactly (an SI file's values read back to the paper's units would otherwise
    /// differ from the defaults in the last bit).
    /// A value the link cannot tell from the default is the default.
    pub fn apply_extended(&mut self, car: &ExtendedCar) {
        let d = PageState::default();
        for (key, value) in Self::extended_patch(car) {
            let value = match (value, d.number(key)) {
                (Value::Number(v), Some(dv)) if to_precision_10(v) == to_precision_10(dv) => {
                    Value::Number(dv)
                }
                (Value::Number(v), _) => Value::Number(to_precision_10(v)),
                (text, _) => text,
            };
            self.put(key, value);
        }
    }

    /// The car (not checked: a state built by [`set`](Self::set) and [`decode`] holds a valid
    /// one).
    pub fn car(&self) -> CarParameters {
        CarParameters {
            car_weight_lb: self.car_lb,
            transformer_weight_lb: self.tr_lb,
            length_ft: self.length_ft,
            truck_ft: self.truck_ft,
            fs_hz: self.fs,
            fb_hz: self.fb,
            fg_hz: self.fg,
            ng: self.ng,
            ns: self.ns,
        }
    }

    /// The roughness's spectrum (`None` for the paper's per-unit-K input); the measured tracks
    /// take the imported profile's.
    pub fn track_spectrum(
        &self,
        profile: Option<&ProfileSpectra>,
    ) -> Result<Option<TrackSpectrum>, FieldError> {
        let need = || FieldError {
            key: "track".into(),
            message: NEEDS_PROFILE.into(),
        };
        Ok(match self.track {
            TrackChoice::Paper => None,
            TrackChoice::PowerLaw => Some(TrackSpectrum::PowerLaw {
                k: self.k,
                n: self.n,
            }),
            TrackChoice::MeasuredFit => Some(profile.ok_or_else(need)?.fit_us.clone()),
            TrackChoice::Measured => Some(TrackSpectrum::Measured(
                profile.ok_or_else(need)?.measured.clone(),
            )),
            t => t.standard(),
        })
    }

    /// The random input: K f^−n with K = 1 for the paper's, the track at the speed otherwise.
    pub fn random_input(
        &self,
        profile: Option<&ProfileSpectra>,
    ) -> Result<RandomInput, FieldError> {
        Ok(match self.track_spectrum(profile)? {
            None => RandomInput::Paper(PowerLawSpectrum { k: 1.0, n: self.n }),
            Some(spectrum) => RandomInput::Track(TrackInput {
                spectrum,
                speed_mph: self.speed,
            }),
        })
    }

    /// The core's input: sine, or the random input above.
    pub fn input(&self, profile: Option<&ProfileSpectra>) -> Result<Input, FieldError> {
        Ok(match self.input {
            InputChoice::Sine => Input::Sine,
            InputChoice::Random => Input::Random(self.random_input(profile)?),
        })
    }

    /// The analysis bands: the peaks over one, rms and the comfort indices over the other.
    pub fn bands(&self) -> Bands {
        Bands {
            peak: Band {
                lo_hz: self.fmin,
                hi_hz: self.fmax,
            },
            rms: Band {
                lo_hz: self.rms_fmin,
                hi_hz: self.rms_fmax,
            },
        }
    }

    /// The figure settings: a draft takes at most [`DRAFT_POINTS`] values per sweep; `optimum`
    /// is the open joint result's car, for Fig. 14.
    pub fn settings(
        &self,
        draft: bool,
        profile: Option<&ProfileSpectra>,
        optimum: Option<CarParameters>,
    ) -> Result<FigureSettings, FieldError> {
        Ok(FigureSettings {
            points: if draft {
                DRAFT_POINTS.min(self.points)
            } else {
                self.points
            },
            peak_band: self.bands().peak,
            rms_band: self.bands().rms,
            spectrum: self.random_input(profile)?,
            draft,
            optimum,
        })
    }

    /// The search ranges of the design search.
    pub fn bounds(&self) -> Bounds {
        Bounds {
            fg_hz: [self.fg_lo, self.fg_hi],
            ng: [self.ng_lo, self.ng_hi],
            ns: [self.ns_lo, self.ns_hi],
        }
    }

    /// The varied parameters, in the link's order.
    pub fn free(&self) -> Result<Vec<Parameter>, FieldError> {
        parse_vary(&self.vary).map_err(|message| FieldError {
            key: "vary".into(),
            message,
        })
    }

    /// The design search's objective: the criterion over its band, at the location or over
    /// the seats (x/L turned into ft from the car end).
    pub fn objective(&self, profile: Option<&ProfileSpectra>) -> Result<Objective, FieldError> {
        let criterion = self.crit.core();
        let seats: Vec<Seat> = if self.loc == LocChoice::Seats {
            parse_seats(&self.seats, SeatPosition::FractionOfLength, self.length_ft).map_err(
                |message| FieldError {
                    key: "seats".into(),
                    message,
                },
            )?
        } else {
            Vec::new()
        };
        Ok(Objective {
            input: self.input(profile)?,
            criterion,
            location: match self.loc {
                LocChoice::End | LocChoice::Seats => Location::End,
                LocChoice::Centre => Location::Centre,
                LocChoice::Transformer => Location::Transformer,
            },
            band: self.bands().of(criterion),
            seats,
        })
    }

    /// The whole design request: car, objective, varied parameters and bounds.
    pub fn request(&self, profile: Option<&ProfileSpectra>) -> Result<DesignRequest, FieldError> {
        Ok(DesignRequest {
            car: self.car(),
            objective: self.objective(profile)?,
            free: self.free()?,
            bounds: self.bounds(),
        })
    }

    /// The car model the design search evaluates: the paper's 3-DOF car, or (model extended)
    /// [`extended_car`](Self::extended_car), whose extensions are held while f_g, n_g and n_s
    /// are searched ([`CarModel`]); not checked, as [`car`](Self::car).
    pub fn design_model(&self) -> CarModel {
        match self.model {
            ModelChoice::Paper => CarModel::Paper,
            ModelChoice::Extended => CarModel::Extended(self.extended_car()),
        }
    }

    /// f_g, n_g and n_s the open result started from (`None` when the link names none).
    pub fn run_from(&self) -> Option<[f64; 3]> {
        run_from_values(&self.run_from)
    }

    /// The state once a profile's analysis becomes the input: its fit's K and n, a measured
    /// track (unless one is chosen already), random input.
    pub fn apply_profile(&mut self, fit: ProfileFit) {
        self.k = fit.k;
        self.n = fit.n;
        if !self.track.is_measured() {
            self.track = TrackChoice::Measured;
        }
        self.input = InputChoice::Random;
    }
}

/// The link key of the measured free-free bending frequency ([`PageState::fb_ff`]).
pub const FB_FF: &str = "fb_ff";

/// Checks a measured free-free bending frequency: 0 (none) or within the core's range of a
/// frequency ([`ExtendedCar::validate`]'s for `fb_free_free_hz`, 0 < f ≤ MAX_FREQUENCY_HZ).
fn check_fb_ff(value: &Value) -> Result<(), String> {
    let v = match value {
        Value::Number(v) if !v.is_nan() => *v,
        _ => return Err(format!("{FB_FF}: not a number")),
    };
    let max = crate::car::MAX_FREQUENCY_HZ;
    if v == 0.0 || (v > 0.0 && v <= max) {
        return Ok(());
    }
    Err(format!(
        "{FB_FF}: the measured free-free bending frequency must be empty or 0 (none: 1.034 f_B) \
         or 0 < value ≤ {max} Hz, got {}",
        codec::js_number_string(v)
    ))
}

/// `fg,ng,ns` in any order, each at most once.
fn parse_vary(t: &str) -> Result<Vec<Parameter>, String> {
    let varied = [Parameter::Fg, Parameter::Ng, Parameter::Ns];
    let mut out: Vec<Parameter> = Vec::new();
    for k in t.split(',') {
        match varied.into_iter().find(|p| p.key() == k) {
            Some(p) if !out.contains(&p) => out.push(p),
            _ => return Err("vary: a list of fg, ng, ns, each at most once".into()),
        }
    }
    Ok(out)
}

/// Three finite numbers, comma separated, read as JavaScript's `Number` reads each.
fn run_from_values(t: &str) -> Option<[f64; 3]> {
    let v: Vec<f64> = t.split(',').map(js_number).collect();
    match v[..] {
        [a, b, c] if v.iter().all(|x| x.is_finite()) => Some([a, b, c]),
        _ => None,
    }
}

/// A whole number of points as the page's module reads it (serde-wasm-bindgen into a wasm32
/// `usize`), with the same messages.
fn points_as_usize(v: f64) -> Result<usize, String> {
    use serde::de::{Error, Unexpected};
    type E = serde::de::value::Error;
    if !(v.is_finite() && v.fract() == 0.0) {
        return Err("points: values per sweep must be a whole number".into());
    }
    const MAX_SAFE: f64 = 9_007_199_254_740_991.0;
    let wrap = |e: E| format!("figure settings: {e}");
    if v.abs() > MAX_SAFE || v < 0.0 {
        return Err(wrap(E::invalid_type(Unexpected::Float(v), &"usize")));
    }
    if v > u32::MAX as f64 {
        return Err(wrap(E::invalid_value(
            Unexpected::Unsigned(v as u64),
            &"usize",
        )));
    }
    Ok(v as usize)
}
