//! The page's state in JavaScript (wasm32, the page's module): the schema, the defaults, the
//! check of one value, the share-link codec and the conversions to the core's inputs. A
//! malformed argument throws an Error with its message, a bad value is a message, never a
//! panic.
//!
//! `state` is the object of [`PageState`] (`{car_lb, …, run_from}`, every key), `fit` the
//! kept profile's fitted power law (its analysis's `fit_us`, `{k, n}`) or null, `profile` its
//! analysis result (`{fit_us, measured, …}`) or null.
//!
//! Kept small, since every visit loads this module: the schema is the text of
//! `state/schema.json` (checked against [`crate::state::schema`] by the tests), and the state,
//! the fit and the profile are read key by key with `Reflect` (the state written back the same
//! way) rather than through serde's derived code for 33 fields.

use super::js::{
    absent, field, js_error, profile_spectra, refused, state, state_object, to_js, value_of,
};
use crate::car::CarParameters;
use crate::state::SCHEMA_JSON;
use crate::state::{decode, encode, PageState, ProfileFit};
use js_sys::{Array, Object, Reflect};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// The fit's `k` and `n` (other fields ignored), or None for null or undefined.
fn fit(v: JsValue) -> Result<Option<ProfileFit>, JsValue> {
    if absent(&v) {
        return Ok(None);
    }
    let number = |key: &str| match field(&v, key)?.as_f64() {
        Some(x) => Ok(x),
        None => Err(refused("fit", &format!("{key}: a number expected"))),
    };
    Ok(Some(ProfileFit {
        k: number("k")?,
        n: number("n")?,
    }))
}

/// The schema: `{keys: [{key, kind, default, choices, range, slider, label, quantity,
/// field}], link_keys, text_keys, figures, front, reproduce, tracks, measured, track_sources,
/// slopes: {high, middle}, max_seats, front_points, figure_points, draft_points, criteria,
/// locations, varied, runs, units, speed_slider_mph, default_k, m_per_ft, partners}`.
#[wasm_bindgen]
pub fn state_schema() -> Result<JsValue, JsValue> {
    js_sys::JSON::parse(SCHEMA_JSON)
}

/// The paper's state: every key at its default.
#[wasm_bindgen]
pub fn state_defaults() -> Result<JsValue, JsValue> {
    Ok(state_object(&PageState::default()))
}

/// Checks `value` (a number for the numeric keys, a string for the others) for `key` against
/// the rest of `state`: the message (naming the key) if it is refused, else null.
#[wasm_bindgen]
pub fn state_check(
    state_: JsValue,
    key: &str,
    value: JsValue,
    fit_: JsValue,
) -> Result<Option<String>, JsValue> {
    let s = state(state_)?;
    let fit = fit(fit_)?;
    Ok(s.check(key, &value_of(&value), fit)
        .err()
        .map(|e| e.message))
}

/// Reads a share link (`location.hash`, with or without `#`): `{state, problems}`, the lines
/// of what was not used.
#[wasm_bindgen]
pub fn state_decode(hash: &str, fit_: JsValue) -> Result<JsValue, JsValue> {
    let d = decode(hash, fit(fit_)?);
    let problems: Array = d.problems.iter().map(|p| JsValue::from_str(p)).collect();
    let o = Object::new();
    let _ = Reflect::set(&o, &"state".into(), &state_object(&d.state));
    let _ = Reflect::set(&o, &"problems".into(), &problems);
    Ok(o.into())
}

/// The share link of `state`, without `#` (empty at the paper's values).
#[wasm_bindgen]
pub fn state_encode(state_: JsValue) -> Result<String, JsValue> {
    Ok(encode(&state(state_)?))
}

/// The core's CarParameters of `state`.
#[wasm_bindgen]
pub fn state_car(state_: JsValue) -> Result<JsValue, JsValue> {
    to_js(&state(state_)?.car())
}

/// FigureSettings and the display units, in one object.
#[derive(Serialize)]
struct Settings {
    points: usize,
    peak_band: crate::excitation::Band,
    rms_band: crate::excitation::Band,
    spectrum: crate::excitation::RandomInput,
    draft: bool,
    optimum: Option<CarParameters>,
    units: crate::units::Units,
}

/// The figure settings of `state` (`{points, peak_band, rms_band, spectrum, draft, optimum,
/// units}`, what `figure`, `draw_figure` and `all_figures` take): `draft` caps the points,
/// `optimum` (a CarParameters or null) is the open joint result's car for Fig. 14.
#[wasm_bindgen]
pub fn state_settings(
    state_: JsValue,
    draft: bool,
    profile_: JsValue,
    optimum: JsValue,
) -> Result<JsValue, JsValue> {
    let s = state(state_)?;
    let profile = profile_spectra(profile_)?;
    // Fields it does not know ignored, as the page passes its result's car as it is.
    let optimum: Option<CarParameters> = if absent(&optimum) {
        None
    } else {
        Some(
            serde_wasm_bindgen::from_value(optimum)
                .map_err(|e| refused("optimum", &e.to_string()))?,
        )
    };
    let f = s
        .settings(draft, profile.as_ref(), optimum)
        .map_err(js_error)?;
    to_js(&Settings {
        points: f.points,
        peak_band: f.peak_band,
        rms_band: f.rms_band,
        spectrum: f.spectrum,
        draft: f.draft,
        optimum: f.optimum,
        units: s.units.core(),
    })
}

/// The core's Input of `state` (`{kind: 'sine'}` or `{kind: 'random', …}`).
#[wasm_bindgen]
pub fn state_input(state_: JsValue, profile_: JsValue) -> Result<JsValue, JsValue> {
    let profile = profile_spectra(profile_)?;
    to_js(&state(state_)?.input(profile.as_ref()).map_err(js_error)?)
}
