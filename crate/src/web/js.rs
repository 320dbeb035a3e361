//! Plumbing shared by the page's bindings and the on-demand module: plain objects to the core's
//! types and back through serde-wasm-bindgen, every error a JavaScript exception.

use crate::car::CarParameters;
use crate::excitation::TrackSpectrum;
use crate::excitation::{Band, RandomInput};
use crate::figures::{self, Frame, Plot};
use crate::state::{PageState, ProfileSpectra, Value, LINK_KEYS, TEXT_KEYS};
use crate::study::FigureSettings;
use crate::units::Units;
use js_sys::{Object, Reflect};
use plotters::prelude::IntoDrawingArea;
use plotters_canvas::CanvasBackend;
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::HtmlCanvasElement;

pub fn js_error(e: impl std::fmt::Display) -> JsValue {
    message_error(&e.to_string())
}

pub fn message_error(message: &str) -> JsValue {
    JsError::new(message).into()
}

/// A plain object to `T`, refusing unknown keys at any depth (serde-wasm-bindgen reads only the
/// fields it knows, so the keys are compared with those of the value read, written back).
pub fn from_js<T: DeserializeOwned + Serialize>(what: &str, v: JsValue) -> Result<T, JsValue> {
    let t: T = serde_wasm_bindgen::from_value(v.clone())
        .map_err(|e| message_error(&format!("{what}: {e}")))?;
    if let Some(key) = unknown_key(&v, &to_js(&t)?) {
        return Err(message_error(&format!("{what}: unknown field `{key}`")));
    }
    Ok(t)
}

/// The first key of `input` (an object, searched depth first, into the elements of its arrays
/// too) that `known` lacks.
fn unknown_key(input: &JsValue, known: &JsValue) -> Option<String> {
    if js_sys::Array::is_array(input) && js_sys::Array::is_array(known) {
        let (a, b) = (
            input.unchecked_ref::<js_sys::Array>(),
            known.unchecked_ref::<js_sys::Array>(),
        );
        for i in 0..a.length().min(b.length()) {
            if let Some(inner) = unknown_key(&a.get(i), &b.get(i)) {
                return Some(format!("[{i}].{inner}"));
            }
        }
        return None;
    }
    if !input.is_object() || js_sys::Array::is_array(input) || !known.is_object() {
        return None;
    }
    for key in js_sys::Object::keys(input.unchecked_ref::<js_sys::Object>()).iter() {
        let name = key.as_string().unwrap_or_default();
        if !js_sys::Reflect::has(known, &key).unwrap_or(false) {
            return Some(name);
        }
        let (a, b) = (
            js_sys::Reflect::get(input, &key).ok()?,
            js_sys::Reflect::get(known, &key).ok()?,
        );
        if let Some(inner) = unknown_key(&a, &b) {
            let dot = if inner.starts_with('[') { "" } else { "." };
            return Some(format!("{name}{dot}{inner}"));
        }
    }
    None
}

pub fn to_js<T: Serialize>(v: &T) -> Result<JsValue, JsValue> {
    v.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(js_error)
}

pub fn car(params: JsValue) -> Result<CarParameters, JsValue> {
    let p: CarParameters = from_js("car parameters", params)?;
    p.validate().map_err(js_error)?;
    Ok(p)
}

#[derive(Deserialize, Serialize)]
struct PartialSettings {
    points: Option<usize>,
    peak_band: Option<Band>,
    rms_band: Option<Band>,
    spectrum: Option<RandomInput>,
    units: Option<Units>,
    draft: Option<bool>,
    optimum: Option<CarParameters>,
}

/// Figure settings from a plain object: `points`, `peak_band`, `rms_band`, `spectrum`, `units`
/// (`"us"` or `"si"`), `draft` and `optimum` (a car for Fig. 14); missing keys take the paper's
/// values.
pub fn figure_settings(settings: JsValue) -> Result<(FigureSettings, Units), JsValue> {
    let d = FigureSettings::default();
    if settings.is_undefined() || settings.is_null() {
        return Ok((d, Units::Us));
    }
    let s: PartialSettings = from_js("figure settings", settings)?;
    let out = FigureSettings {
        points: s.points.unwrap_or(d.points),
        peak_band: s.peak_band.unwrap_or(d.peak_band),
        rms_band: s.rms_band.unwrap_or(d.rms_band),
        spectrum: s.spectrum.unwrap_or(d.spectrum),
        draft: s.draft.unwrap_or(d.draft),
        optimum: s.optimum,
    };
    out.validate().map_err(js_error)?;
    Ok((out, s.units.unwrap_or_default()))
}

pub fn plot(id: &str, params: JsValue, settings: JsValue) -> Result<Plot, JsValue> {
    let p = car(params)?;
    let (s, units) = figure_settings(settings)?;
    figures::figure_plot(id, &p, &s, units).map_err(js_error)
}

/// Draws `plot` on `canvas` at the canvas's pixel size, its text scaled by the canvas's
/// `data-text-scale` attribute (a whole percentage, 100 when absent or not a whole number; the
/// page sets it from the viewport and presentation mode); returns where its plotting area
/// landed. A percentage, so that no float parser is linked into the page's module.
pub fn draw_on_canvas(canvas: HtmlCanvasElement, plot: &Plot) -> Result<Frame, JsValue> {
    let percent = text_scale_percent(&canvas);
    let backend = CanvasBackend::with_canvas_object(canvas)
        .ok_or_else(|| message_error("canvas: no 2D context"))?;
    figures::draw_plot_scaled(
        &backend.into_drawing_area(),
        plot,
        f64::from(percent) / 100.0,
    )
    .map_err(|e| message_error(&e))
}

/// Draws `plot` on `canvas` ([`draw_on_canvas`]) and returns what every drawing binding gives
/// the page: `{plot, frame}`, the plot's data and where its plotting area landed.
pub fn drawn(canvas: HtmlCanvasElement, plot: &Plot) -> Result<JsValue, JsValue> {
    let frame = draw_on_canvas(canvas, plot)?;
    #[derive(serde::Serialize)]
    struct Drawn<'a> {
        plot: &'a Plot,
        frame: Frame,
    }
    to_js(&Drawn { plot, frame })
}

/// A canvas's `data-text-scale` (a whole percentage; 100 when absent or not a whole number).
pub fn text_scale_percent(canvas: &HtmlCanvasElement) -> u16 {
    canvas
        .get_attribute("data-text-scale")
        .and_then(|t| t.trim().parse::<u16>().ok())
        .unwrap_or(100)
}

// --- the page's state object (both modules read it) --------------------------------------

/// `what: message`, as an exception.
#[inline(never)]
pub fn refused(what: &str, message: &str) -> JsValue {
    message_error(&format!("{what}: {message}"))
}

/// `object[key]` (undefined when absent; a getter that throws, or a non-object, throws).
pub fn field(object: &JsValue, key: &str) -> Result<JsValue, JsValue> {
    Reflect::get(object, &JsValue::from_str(key))
}

/// A state object: every link key, no other, each a number or a text as its kind is.
pub fn state(v: JsValue) -> Result<PageState, JsValue> {
    let error = |m: &str| refused("state", m);
    if !v.is_object() {
        return Err(error("an object of the link's keys expected"));
    }
    for key in Object::keys(v.unchecked_ref::<Object>()).iter() {
        let name = key.as_string().unwrap_or_default();
        if !LINK_KEYS.contains(&name.as_str()) {
            return Err(error(&format!("unknown field `{name}`")));
        }
    }
    let mut s = PageState::default();
    for key in LINK_KEYS {
        let x = field(&v, key)?;
        let value = match (x.as_f64(), x.as_string()) {
            (Some(n), _) => Value::Number(n),
            (None, Some(t)) => Value::Text(t),
            _ if x.is_undefined() => return Err(error(&format!("missing field `{key}`"))),
            // Neither: the other kind, which `assign` refuses with the message of this key's.
            _ if TEXT_KEYS.contains(&key) => Value::Number(f64::NAN),
            _ => Value::Text(String::new()),
        };
        s.assign(key, value).map_err(|m| error(&m))?;
    }
    Ok(s)
}

/// The state as the page holds it: `{car_lb, …, run_from}`.
pub fn state_object(s: &PageState) -> JsValue {
    let o = Object::new();
    for key in LINK_KEYS {
        let v = match s.get(key) {
            Some(Value::Number(x)) => JsValue::from_f64(x),
            Some(Value::Text(t)) => JsValue::from_str(&t),
            None => continue,
        };
        // Setting a data property on a fresh plain object cannot fail.
        let _ = Reflect::set(&o, &JsValue::from_str(key), &v);
    }
    o.into()
}

/// A JavaScript value as a state value: a number, a text, or (neither) NaN, which every
/// check refuses.
pub fn value_of(v: &JsValue) -> crate::state::Value {
    use crate::state::Value;
    match (v.as_f64(), v.as_string()) {
        (Some(n), _) => Value::Number(n),
        (None, Some(t)) => Value::Text(t),
        _ => Value::Number(f64::NAN),
    }
}

/// Null or undefined.
pub fn absent(v: &JsValue) -> bool {
    v.is_null() || v.is_undefined()
}

/// The profile's `fit_us` (a track spectrum) and `measured` (its smoothed spectrum), other
/// fields ignored, or None for null or undefined. `measured` is read as the core's measured
/// track spectrum (`{kind: 'measured', …}`), whose reader the page's module holds anyway.
pub fn profile_spectra(v: JsValue) -> Result<Option<ProfileSpectra>, JsValue> {
    if absent(&v) {
        return Ok(None);
    }
    let spectrum = |key: &str, x: JsValue| -> Result<TrackSpectrum, JsValue> {
        if x.is_undefined() {
            return Err(refused("profile", &format!("missing field `{key}`")));
        }
        serde_wasm_bindgen::from_value(x).map_err(|e| refused("profile", &format!("{key}: {e}")))
    };
    let fit_us = spectrum("fit_us", field(&v, "fit_us")?)?;
    let measured = field(&v, "measured")?;
    let measured = if measured.is_object() {
        let flat = Object::assign(&Object::new(), measured.unchecked_ref());
        let _ = Reflect::set(&flat, &"kind".into(), &"measured".into());
        flat.into()
    } else {
        measured
    };
    let TrackSpectrum::Measured(measured) = spectrum("measured", measured)? else {
        return Err(refused("profile", "measured: a measured spectrum expected"));
    };
    Ok(Some(ProfileSpectra { fit_us, measured }))
}
