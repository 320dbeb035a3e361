//! The page's state in JavaScript (wasm32, the page's module): the schema, the defaults, the
//! check of one value, the share-link codec and the conversions to the core's inputs. Plain
//! objects in and out through serde-wasm-bindgen; a malformed argument throws an Error with
//! its message, a bad value is a message, never a panic.
//!
//! `state` is the object of [`PageState`] (`{car_lb, …, run_from}`, every key), `fit` the
//! kept profile's fitted power law (its analysis's `fit_us`, `{k, n}`) or null, `profile` its
//! analysis result (`{fit_us, measured, …}`) or null.

use super::js::{from_js, js_error, message_error, to_js};
use crate::car::CarParameters;
use crate::state::{decode, encode, schema, PageState, ProfileFit, ProfileSpectra, Value};
use serde::de::DeserializeOwned;
use serde::Serialize;
use wasm_bindgen::prelude::*;

fn state(v: JsValue) -> Result<PageState, JsValue> {
    from_js("state", v)
}

/// null or undefined → None; else a `T`, fields it does not know ignored.
fn optional<T: DeserializeOwned>(what: &str, v: JsValue) -> Result<Option<T>, JsValue> {
    if v.is_null() || v.is_undefined() {
        return Ok(None);
    }
    serde_wasm_bindgen::from_value(v)
        .map(Some)
        .map_err(|e| message_error(&format!("{what}: {e}")))
}

/// The schema: `{keys: [{key, kind, default, choices, range, slider, label, quantity,
/// field}], link_keys, text_keys, figures, front, reproduce, tracks, measured, track_sources,
/// slopes: {high, middle}, max_seats, front_points, figure_points, draft_points, criteria,
/// locations, varied, runs, units, speed_slider_mph, default_k, m_per_ft, partners}`.
#[wasm_bindgen]
pub fn state_schema() -> Result<JsValue, JsValue> {
    to_js(&schema())
}

/// The paper's state: every key at its default.
#[wasm_bindgen]
pub fn state_defaults() -> Result<JsValue, JsValue> {
    to_js(&PageState::default())
}

/// Checks `value` (a number for the numeric keys, a string for the others) for `key` against
/// the rest of `state`: the message (naming the key) if it is refused, else null.
#[wasm_bindgen]
pub fn state_check(
    state_: JsValue,
    key: &str,
    value: JsValue,
    fit: JsValue,
) -> Result<Option<String>, JsValue> {
    let s = state(state_)?;
    let fit: Option<ProfileFit> = optional("fit", fit)?;
    let value = match (value.as_f64(), value.as_string()) {
        (Some(v), _) => Value::Number(v),
        (None, Some(t)) => Value::Text(t),
        _ => Value::Number(f64::NAN),
    };
    Ok(s.check(key, &value, fit).err().map(|e| e.message))
}

#[derive(Serialize)]
struct Decoded {
    state: PageState,
    problems: Vec<String>,
}

/// Reads a share link (`location.hash`, with or without `#`): `{state, problems}`, the lines
/// of what was not used.
#[wasm_bindgen]
pub fn state_decode(hash: &str, fit: JsValue) -> Result<JsValue, JsValue> {
    let fit: Option<ProfileFit> = optional("fit", fit)?;
    let d = decode(hash, fit);
    to_js(&Decoded {
        state: d.state,
        problems: d.problems,
    })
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
    profile: JsValue,
    optimum: JsValue,
) -> Result<JsValue, JsValue> {
    let s = state(state_)?;
    let profile: Option<ProfileSpectra> = optional("profile", profile)?;
    let optimum: Option<CarParameters> = optional("optimum", optimum)?;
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
pub fn state_input(state_: JsValue, profile: JsValue) -> Result<JsValue, JsValue> {
    let profile: Option<ProfileSpectra> = optional("profile", profile)?;
    to_js(&state(state_)?.input(profile.as_ref()).map_err(js_error)?)
}

/// The design request of `state`: `{car, objective, free, bounds}`, seats in ft.
#[wasm_bindgen]
pub fn state_request(state_: JsValue, profile: JsValue) -> Result<JsValue, JsValue> {
    let profile: Option<ProfileSpectra> = optional("profile", profile)?;
    to_js(&state(state_)?.request(profile.as_ref()).map_err(js_error)?)
}

/// f_g, n_g, n_s the open result started from (`[fg, ng, ns]`), or null.
#[wasm_bindgen]
pub fn state_run_from(state_: JsValue) -> Result<JsValue, JsValue> {
    to_js(&state(state_)?.run_from())
}
