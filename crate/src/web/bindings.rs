//! The thin JavaScript layer (wasm32 only): plain objects in and out through
//! serde-wasm-bindgen, every error a JavaScript exception with its message.

use crate::analysis::{peaks, rms_acceleration};
use crate::car::Response;
use crate::car::{CarParameters, Location};
use crate::excitation::{Band, Input};
use crate::units::Units;
use crate::web::js::{car, drawn, from_js, js_error, plot, to_js};
use js_sys::{Object, Reflect};
use serde::Serialize;
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

/// Installs a panic hook once, so that a bug (never user input) still reports its message on
/// the console: the message alone (`PanicHookInfo`'s display: where and what), not
/// console_error_panic_hook's JavaScript stack trace, whose machinery cost the first load
/// 0.8 KiB gzipped (session 8). The on-demand module keeps that crate's hook.
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| console_error(&format!("railcar: {info}"))));
}

#[wasm_bindgen]
extern "C" {
    /// The console's `error`.
    #[wasm_bindgen(js_namespace = console, js_name = error)]
    fn console_error(message: &str);
}

/// The paper's car at its sine optimum (f_g = 4.65 Hz, n_g = 0.18, n_s = 0.085).
#[wasm_bindgen]
pub fn paper_parameters() -> Result<JsValue, JsValue> {
    to_js(&CarParameters::PAPER)
}

/// Display factors and symbols of each quantity in `units` ("us" or "si"): a value in the
/// paper's units times `factor` is the value shown. `{frequency: {factor, symbol}, ratio, …}`,
/// written key by key with `Reflect` (serde's derived code for the twelve entries was 0.1 KiB
/// gzipped of this module).
#[wasm_bindgen]
pub fn units_table(units: JsValue) -> Result<JsValue, JsValue> {
    use crate::units::Quantity as Q;
    let units: Units = from_js("units", units)?;
    let table = Object::new();
    for (key, q) in [
        ("frequency", Q::Frequency),
        ("ratio", Q::Ratio),
        ("weight", Q::Weight),
        ("length", Q::Length),
        ("transfer_function", Q::TransferFunction),
        ("output_psd", Q::OutputPsdPerK),
        ("rms", Q::RmsPerRootK),
        ("speed", Q::Speed),
        ("output_psd_abs", Q::OutputPsd),
        ("rms_abs", Q::Rms),
        ("spatial_frequency", Q::SpatialFrequency),
        ("roughness_psd", Q::RoughnessPsd),
    ] {
        let entry = Object::new();
        // Setting a data property on a fresh plain object cannot fail.
        let _ = Reflect::set(&entry, &"factor".into(), &units.factor(q).into());
        let _ = Reflect::set(&entry, &"symbol".into(), &units.symbol(q).into());
        let _ = Reflect::set(&table, &key.into(), &entry);
    }
    Ok(table.into())
}

/// A validated car, prepared for repeated evaluation: the summary line's peaks and rms. Its
/// transfer functions, one figure's data, every figure and the checks of parameters and settings
/// alone are the on-demand module's (`CarResponse`, `figure`, `all_figures`, `validate_*`): the
/// page does not call them, and they cost its first load 2.6 KiB gzipped.
#[wasm_bindgen]
pub struct Car {
    response: Response,
}

#[wasm_bindgen]
impl Car {
    #[wasm_bindgen(constructor)]
    pub fn new(params: JsValue) -> Result<Car, JsValue> {
        Ok(Car {
            response: Response::new(&car(params)?),
        })
    }

    /// Peaks of the input's response over a band at the three locations (and rms for random).
    pub fn metrics(&self, input: JsValue, band: JsValue) -> Result<JsValue, JsValue> {
        let input: Input = from_js("input", input)?;
        input.validate().map_err(js_error)?;
        let band: Band = from_js("band", band)?;
        band.validate().map_err(js_error)?;
        let peaks = peaks(&self.response, &input, band, &Location::PAPER);
        let rms = match &input {
            Input::Random(s) => Some(rms_acceleration(&self.response, s, band, &Location::PAPER)),
            Input::Sine => None,
        };
        #[derive(Serialize)]
        struct Out<T, U> {
            peaks: T,
            rms: U,
        }
        to_js(&Out { peaks, rms })
    }
}

/// Computes figure `id` and draws it on `canvas` at the canvas's own pixel size (the page sets
/// that from its CSS size and the device pixel ratio). Returns {plot, frame}: the plot's data
/// and where its plotting area landed, for the pointer readout. With pinned designs drawn as
/// ghosts the page draws through the on-demand module instead (`compare_draw_figure`).
#[wasm_bindgen]
pub fn draw_figure(
    canvas: HtmlCanvasElement,
    id: &str,
    params: JsValue,
    settings: JsValue,
) -> Result<JsValue, JsValue> {
    drawn(canvas, &plot(id, params, settings)?)
}
