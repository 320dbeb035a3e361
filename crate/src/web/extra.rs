//! What the page loads on demand (wasm32, feature `extra`, built as railcar_extra.wasm): the
//! analysis of a measured profile (FFT and CSV code) and the design optimisations (joint search,
//! Pareto front), both run in a Web Worker so that the page never freezes, and the SVG export of
//! a figure (a second drawing backend). Keeping them out of railcar.wasm keeps the page's first
//! load small.

use crate::analysis::extended::{ext_peaks, ext_rms_acceleration};
use crate::analysis::{Peak, Rms};
use crate::car::extended::{ExtendedCar, ExtendedResponse, ResponsePoint};
use crate::car::vehicle::{write_vehicle_json, VehicleFile, VehicleUnits, FILE_KEY};
use crate::car::{den_hartog, TunedAbsorber};
use crate::car::{CarParameters, Parameter};
use crate::design::{cyclic_optimise_on, validate_request, Bands, Bounds, CarModel, Objective};
use crate::design::{
    joint_optimise_on, pareto_front_on, sensitivity_on, JointResult, ParetoFront, Sensitivity,
    CYCLES, SENSITIVITY_STEP,
};
use crate::excitation::{Band, Input};
use crate::excitation::{MeasuredSpectrum, TrackSpectrum};
use crate::figures::{self, Plot};
use crate::profile::{analyse_profile, ProfileAnalysis, ProfileOptions};
use crate::state::{InputChoice, ModelChoice, PageState};
use crate::study::{self, check_points};
use crate::units::Units;
use crate::web::js::{
    car, draw_on_canvas, drawn, figure_settings, from_js, js_error, message_error,
};
use crate::web::js::{
    plot, profile_spectra, state, state_object, text_scale_percent, to_js, value_of,
};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// What the page needs of an imported profile.
#[derive(Serialize)]
struct Imported {
    analysis: ProfileAnalysis,
    /// The smoothed spectrum, ready to be the input of every figure.
    measured: MeasuredSpectrum,
    /// The fit as the core's power law K ν^(−n) (K in ft²·(cycle/ft)^(n−1)), for share links.
    fit_us: TrackSpectrum,
    /// The 95 % band of each smoothed value, m²/(cycle/m).
    measured_band: Vec<[f64; 2]>,
}

/// Analyses a profile CSV (`bytes`) with `options` (see [`ProfileOptions`]; missing keys take
/// their defaults). Throws a message naming the line or the limit on bad input.
#[wasm_bindgen]
pub fn analyse_profile_csv(bytes: &[u8], options: JsValue) -> Result<JsValue, JsValue> {
    console_error_panic_hook::set_once();
    let options: ProfileOptions = if options.is_undefined() || options.is_null() {
        ProfileOptions::default()
    } else {
        serde_wasm_bindgen::from_value(options)
            .map_err(|e| JsError::new(&format!("profile options: {e}")))?
    };
    let analysis = analyse_profile(bytes, &options).map_err(|e| JsError::new(&e.to_string()))?;
    let measured = MeasuredSpectrum::from_analysis(&analysis);
    measured
        .validate()
        .map_err(|e| JsError::new(&format!("the profile's spectrum: {e}")))?;
    let fit_us = TrackSpectrum::power_law_from_si(analysis.fit.k, measured.n);
    let measured_band = measured.confidence_band();
    let out = Imported {
        analysis,
        measured,
        fit_us,
        measured_band,
    };
    out.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&e.to_string()).into())
}

/// Figure `id` as an SVG document, drawn by the same code as the canvas figures.
#[wasm_bindgen]
pub fn figure_svg(
    id: &str,
    params: JsValue,
    settings: JsValue,
    width: u32,
    height: u32,
) -> Result<String, JsValue> {
    svg_of(&plot(id, params, settings)?, width, height)
}

/// Draws a plot laid out elsewhere (the Pareto front, from the worker) on `canvas`; returns
/// where its plotting area landed.
#[wasm_bindgen]
pub fn draw_plot(canvas: web_sys::HtmlCanvasElement, plot: JsValue) -> Result<JsValue, JsValue> {
    to_js(&draw_on_canvas(canvas, &from_js("plot", plot)?)?)
}

/// A plot laid out elsewhere (the Pareto front from the worker) as an SVG document.
#[wasm_bindgen]
pub fn plot_svg(plot: JsValue, width: u32, height: u32) -> Result<String, JsValue> {
    svg_of(&from_js("plot", plot)?, width, height)
}

fn svg_of(plot: &Plot, width: u32, height: u32) -> Result<String, JsValue> {
    svg_in(plot, width, height, None, &[])
}

/// [`svg_of`] against a fixed range, carrying `notes` ([`crate::figures::plot_svg_in`]).
fn svg_in(
    plot: &Plot,
    width: u32,
    height: u32,
    fixed: Option<[f64; 2]>,
    notes: &[String],
) -> Result<String, JsValue> {
    if !(100..=8000).contains(&width) || !(100..=8000).contains(&height) {
        return Err(message_error(
            "size: width and height must be 100–8000 pixels",
        ));
    }
    // plotters measures text through the page's canvas: without a document it cannot draw.
    let document = js_sys::Reflect::get(&js_sys::global(), &JsValue::from_str("document"))?;
    if document.is_undefined() {
        return Err(message_error(
            "an SVG export needs a browser page (plotters measures text with its canvas)",
        ));
    }
    figures::plot_svg_in(plot, (width, height), fixed, notes).map_err(|e| message_error(&e))
}

/// Reports progress through `callback(fraction)`, at most once per percent.
fn reporter(callback: &js_sys::Function) -> impl FnMut(f64) + '_ {
    let mut last = -1.0;
    move |x: f64| {
        if x - last >= 0.01 || x >= 1.0 {
            last = x;
            // A failing progress callback must not stop the computation.
            let _ = callback.call1(&JsValue::NULL, &JsValue::from_f64(x));
        }
    }
}

/// The car model of a design search: the extended car of the page state `state_` when its
/// model is extended (its extensions held, the axles' delays at the train speed when its
/// delay is on: [`PageState::design_model`]), else (or when `state_` is null or undefined)
/// the paper's 3-DOF car.
fn design_model(state_: JsValue) -> Result<CarModel, JsValue> {
    if state_.is_undefined() || state_.is_null() {
        return Ok(CarModel::Paper);
    }
    let model = state(state_)?.design_model();
    if let CarModel::Extended(e) = &model {
        e.validate().map_err(js_error)?;
    }
    Ok(model)
}

/// A design request: the car, the objective, the free parameters and their bounds, and the
/// car model (the car checked in it).
fn design_request(
    params: JsValue,
    objective: JsValue,
    free: JsValue,
    bounds: JsValue,
    state_: JsValue,
) -> Result<(CarParameters, Objective, Vec<Parameter>, Bounds, CarModel), JsValue> {
    let model = design_model(state_)?;
    let p: CarParameters = from_js("car parameters", params)?;
    model.validate_car(&p).map_err(js_error)?;
    let objective: Objective = from_js("objective", objective)?;
    let free: Vec<Parameter> = from_js("free", free)?;
    let bounds: Bounds = if bounds.is_undefined() || bounds.is_null() {
        Bounds::PAPER
    } else {
        from_js("bounds", bounds)?
    };
    Ok((p, objective, free, bounds, model))
}

/// Den Hartog's absorber for the car `p` of `model` (a reference): for the extended car that
/// of the paper's 3-DOF model of the same body (its bending stiffness as the paper's f_B), as
/// `railcar optimise --model extended --joint` gives it; none without a transformer.
fn absorber_of(model: &CarModel, p: &CarParameters) -> Option<TunedAbsorber> {
    match model {
        CarModel::Paper => Some(den_hartog(p)),
        CarModel::Extended(e) if p.transformer_weight_lb > 0.0 => {
            let body = ExtendedCar { car: *p, ..*e };
            Some(den_hartog(&CarParameters {
                fb_hz: body.paper_fb_hz(),
                ..*p
            }))
        }
        CarModel::Extended(_) => None,
    }
}

/// The joint optimisation of `free` (an array of "fg", "ng", "ns") within `bounds` beside the
/// paper's cyclic one, on `objective` ({input, criterion, location, band, seats}); with the
/// sensitivity of every criterion (each over its band in `bands`, {peak, rms}; the paper's when
/// null) at the joint optimum and Den Hartog's absorber for the car (null for an extended car
/// without a transformer). `state` (optional) is the page state: with its model extended the
/// searches run on its extended car ([`design_model`]; the location End is then the front
/// end, x = 0, and the transformer is refused as a seat). Calls `progress(fraction)` as it
/// goes. Throws naming the field on bad input.
#[wasm_bindgen]
pub fn design_optimise(
    params: JsValue,
    objective: JsValue,
    free: JsValue,
    bounds: JsValue,
    bands: JsValue,
    progress: &js_sys::Function,
    state_: JsValue,
) -> Result<JsValue, JsValue> {
    console_error_panic_hook::set_once();
    let (p, objective, free, bounds, model) =
        design_request(params, objective, free, bounds, state_)?;
    let bands: Bands = if bands.is_undefined() || bands.is_null() {
        Bands::PAPER
    } else {
        from_js("bands", bands)?
    };
    bands.validate().map_err(js_error)?;
    let joint = joint_optimise_on(
        &model,
        &objective,
        &p,
        &free,
        &bounds,
        &mut reporter(progress),
    )
    .map_err(js_error)?;
    #[derive(Serialize)]
    struct Out {
        model: &'static str,
        joint: JointResult,
        sensitivity: Sensitivity,
        absorber: Option<TunedAbsorber>,
    }
    let sensitivity = sensitivity_on(
        &model,
        &objective,
        &bands,
        &joint.optimum,
        &free,
        SENSITIVITY_STEP,
    );
    to_js(&Out {
        model: model.name(),
        sensitivity,
        absorber: absorber_of(&model, &p),
        joint,
    })
}

/// The centre-versus-end Pareto front of `objective.criterion` over `free` within `bounds`,
/// with `points` designs, and its figure and CSV in both unit systems ({model, front, us:
/// {plot, csv}, si: {plot, csv}}). With `state`'s model extended, of its extended car, whose
/// "end" is the worse of the front end and the rear end ([`crate::design::FrontPoint::of`]).
/// Calls `progress(fraction)` as it goes.
#[wasm_bindgen]
pub fn design_front(
    params: JsValue,
    objective: JsValue,
    free: JsValue,
    bounds: JsValue,
    points: usize,
    progress: &js_sys::Function,
    state_: JsValue,
) -> Result<JsValue, JsValue> {
    console_error_panic_hook::set_once();
    let (p, objective, free, bounds, model) =
        design_request(params, objective, free, bounds, state_)?;
    let front = pareto_front_on(
        &model,
        &objective,
        &p,
        &free,
        &bounds,
        points,
        &mut reporter(progress),
    )
    .map_err(js_error)?;
    #[derive(Serialize)]
    struct InUnits {
        plot: Plot,
        csv: String,
    }
    let in_units = |units| {
        let plot = match model {
            CarModel::Paper => figures::front_plot(&front, units),
            CarModel::Extended(_) => figures::extended_front_plot(&front, units),
        };
        InUnits {
            csv: figures::plot_csv(&plot),
            plot,
        }
    };
    #[derive(Serialize)]
    struct Out {
        model: &'static str,
        us: InUnits,
        si: InUnits,
        front: ParetoFront,
    }
    to_js(&Out {
        model: model.name(),
        us: in_units(Units::Us),
        si: in_units(Units::Si),
        front,
    })
}

/// The paper's cyclic optimisation of `order` (an array of "fg", "ng", "ns", searched in that
/// order) within `bounds` on `objective`, with its history: at most as many cycles as the joint
/// search's cyclic one compares with. With `state`'s model extended, of its extended car.
#[wasm_bindgen]
pub fn optimise(
    params: JsValue,
    objective: JsValue,
    order: JsValue,
    bounds: JsValue,
    state_: JsValue,
) -> Result<JsValue, JsValue> {
    let (p, objective, order, bounds, model) =
        design_request(params, objective, order, bounds, state_)?;
    to_js(&cyclic_optimise_on(&model, &objective, &p, &order, &bounds, CYCLES).map_err(js_error)?)
}

/// The paper's whole study: every published value beside the computed one.
#[wasm_bindgen]
pub fn reproduce_paper() -> Result<JsValue, JsValue> {
    to_js(&study::reproduce_paper())
}

/// Checks a design request (the page's `state_request` checks its own the same way before a
/// worker starts): `objective` for the car `params`,
/// `free` (an array of "fg", "ng", "ns") and `bounds` ({fg_hz, ng, ns} as [lo, hi]); throws
/// naming the field and its allowed range.
#[wasm_bindgen]
pub fn validate_design(
    params: JsValue,
    objective: JsValue,
    free: JsValue,
    bounds: JsValue,
) -> Result<(), JsValue> {
    let p = car(params)?;
    let objective: Objective = from_js("objective", objective)?;
    let free: Vec<crate::car::Parameter> = from_js("free", free)?;
    let bounds: Bounds = from_js("bounds", bounds)?;
    validate_request(&objective, &p, &free, &bounds).map_err(js_error)
}

/// Figure `id`'s series as CSV, in the chosen units (with the SVG export: loaded on the first export).
#[wasm_bindgen]
pub fn figure_csv(id: &str, params: JsValue, settings: JsValue) -> Result<String, JsValue> {
    Ok(figures::plot_csv(&plot(id, params, settings)?))
}

// --- the extended car (issue 11), drawn when the page's model is "extended" --------------------

/// The checked extended car of a page state (`{car_lb, …, model, delay, pitch_radius_ft, …}`).
fn extended_car(state_: JsValue) -> Result<(PageState, ExtendedCar), JsValue> {
    let s = state(state_)?;
    let car = s.extended_car();
    car.validate().map_err(js_error)?;
    Ok((s, car))
}

fn extended_plot(id: &str, state_: JsValue, settings: JsValue) -> Result<Plot, JsValue> {
    let (_, car) = extended_car(state_)?;
    let (s, units) = figure_settings(settings)?;
    figures::extended_figure_plot(id, &car, &s, units).map_err(js_error)
}

/// Another design drawn under a figure as a ghost (the state's [`crate::state::Pin`]): its
/// name in the legend, its car and, for an extended car, the rest of it.
type Ghost = crate::state::Pin;

/// At most this many ghost designs on a figure (the page's pins and the paper's car).
const MAX_GHOSTS: usize = 4;

/// The car a ghost is drawn as, its axles' delay (if on) at `speed_mph` (the page's).
fn ghost_model(g: &Ghost, speed_mph: f64) -> figures::CarModel {
    match g.extended_car(speed_mph) {
        Some(e) => figures::CarModel::Extended(e),
        None => figures::CarModel::Paper(g.params),
    }
}

/// `plot` (figure `id` of the `current` design) with the ghosts checked (at most
/// [`MAX_GHOSTS`], each name at most 40 characters, each car valid in its model) under it: each
/// laid out as figure `id` in the same settings and units in its own model, at the page's
/// `speed_mph` ([`figures::with_ghost_designs`]: the filters of a design with the axles' delay,
/// the modes row by row; the description says what is not drawn and why).
fn ghosted(
    plot: Plot,
    id: &str,
    current: &figures::CarModel,
    ghosts: &[Ghost],
    s: &study::FigureSettings,
    units: Units,
    speed_mph: f64,
) -> Result<Plot, JsValue> {
    if ghosts.len() > MAX_GHOSTS {
        return Err(message_error("ghosts: at most 4 designs"));
    }
    let mut models = Vec::with_capacity(ghosts.len());
    for g in ghosts {
        if g.name.chars().count() > 40 {
            return Err(message_error("ghosts: a name of at most 40 characters"));
        }
        g.validate()
            .map_err(|e| message_error(&format!("ghosts: {}: {e}", g.name)))?;
        models.push((g.name.as_str(), ghost_model(g, speed_mph)));
    }
    figures::with_ghost_designs(plot, id, current, &models, s, units).map_err(js_error)
}

/// What the compare adds to a figure (either model's): the ghosts and a fixed vertical
/// range (`null`: the figure's own).
#[derive(serde::Deserialize, Serialize)]
struct CompareView {
    ghosts: Vec<Ghost>,
    y_range: Option<[f64; 2]>,
}

/// A usable fixed range, or an error naming it.
fn checked_range(r: Option<[f64; 2]>) -> Result<Option<[f64; 2]>, JsValue> {
    match r {
        Some([lo, hi]) if !(lo.is_finite() && hi.is_finite() && lo < hi) => Err(message_error(
            "y_range: a range lo < hi of finite numbers expected",
        )),
        r => Ok(r),
    }
}

/// Figure `id` of the page state `state_` (either model) as the compare shows it: with
/// `view`'s ghosts under it (each in its own model; on the filters those with the axles' delay)
/// and against its fixed range. Returns the plot and the range to draw it against.
fn compare_plot(
    id: &str,
    state_: JsValue,
    settings: JsValue,
    view: JsValue,
) -> Result<(PageState, Plot, Option<[f64; 2]>), JsValue> {
    let s = state(state_.clone())?;
    let view: CompareView = if view.is_undefined() || view.is_null() {
        CompareView {
            ghosts: Vec::new(),
            y_range: None,
        }
    } else {
        from_js("compare view", view)?
    };
    let range = checked_range(view.y_range)?;
    let (f, units) = figure_settings(settings.clone())?;
    let (mut plot, current) = if s.model == crate::state::ModelChoice::Extended {
        let car = s.extended_car();
        (
            extended_plot(id, state_, settings)?,
            figures::CarModel::Extended(car),
        )
    } else {
        let car = s.car();
        car.validate().map_err(js_error)?;
        (
            figures::figure_plot(id, &car, &f, units).map_err(js_error)?,
            figures::CarModel::Paper(car),
        )
    };
    if let Some(r) = range {
        plot = figures::with_y_range(plot, r);
    }
    let plot = ghosted(plot, id, &current, &view.ghosts, &f, units, s.speed)?;
    Ok((s, plot, range))
}

/// Draws figure `id` of the page state on `canvas` with the compare's `view`
/// (`{ghosts: [{name, params}], y_range: [lo, hi] | null}`): the ghosts under it and the fixed
/// vertical range, what leaves it cut and marked (▲, ▼) and said in the description. Returns
/// {plot, frame}.
#[wasm_bindgen]
pub fn compare_draw_figure(
    canvas: web_sys::HtmlCanvasElement,
    id: &str,
    state_: JsValue,
    settings: JsValue,
    view: JsValue,
) -> Result<JsValue, JsValue> {
    console_error_panic_hook::set_once();
    let (_, plot, range) = compare_plot(id, state_, settings, view)?;
    let percent = text_scale_percent(&canvas);
    let backend = plotters_canvas::CanvasBackend::with_canvas_object(canvas)
        .ok_or_else(|| message_error("canvas: no 2D context"))?;
    use plotters::prelude::IntoDrawingArea;
    let frame = figures::draw_plot_in(
        &backend.into_drawing_area(),
        &plot,
        f64::from(percent) / 100.0,
        range,
    )
    .map_err(|e| message_error(&e))?;
    #[derive(Serialize)]
    struct Drawn<'a> {
        plot: &'a Plot,
        frame: figures::Frame,
    }
    to_js(&Drawn { plot: &plot, frame })
}

/// The lines every export carries of the page state (the core's [`crate::state::export_notes`]).
#[wasm_bindgen]
pub fn export_notes(state_: JsValue) -> Result<Vec<String>, JsValue> {
    Ok(crate::state::export_notes(&state(state_)?))
}

/// Figure `id` of the page state as the compare shows it ([`compare_draw_figure`]'s `view`),
/// as an SVG document of `width` × `height` pixels carrying the state's parameters (a footer,
/// `<desc>` and `<metadata>`, [`crate::figures::plot_svg_in`]).
#[wasm_bindgen]
pub fn export_figure_svg(
    id: &str,
    state_: JsValue,
    settings: JsValue,
    view: JsValue,
    width: u32,
    height: u32,
) -> Result<String, JsValue> {
    let (s, plot, range) = compare_plot(id, state_, settings, view)?;
    svg_in(&plot, width, height, range, &crate::state::export_notes(&s))
}

/// Figure `id`'s series as CSV ([`export_figure_svg`]'s plot: the ghosts' columns too), the
/// state's parameters above it as `# ` lines ([`crate::figures::csv_with_notes`]).
#[wasm_bindgen]
pub fn export_figure_csv(
    id: &str,
    state_: JsValue,
    settings: JsValue,
    view: JsValue,
) -> Result<String, JsValue> {
    let (s, plot, _) = compare_plot(id, state_, settings, view)?;
    Ok(figures::csv_with_notes(
        &figures::plot_csv(&plot),
        &crate::state::export_notes(&s),
    ))
}

/// A plot laid out elsewhere (the Pareto front from the worker) as an SVG document carrying the
/// page state's parameters.
#[wasm_bindgen]
pub fn export_plot_svg(
    plot: JsValue,
    state_: JsValue,
    width: u32,
    height: u32,
) -> Result<String, JsValue> {
    let plot: Plot = from_js("plot", plot)?;
    svg_in(
        &plot,
        width,
        height,
        None,
        &crate::state::export_notes(&state(state_)?),
    )
}

/// A PNG export (`png`, the canvas's file) with the page state's parameters in an iTXt chunk
/// before its IEND ([`crate::figures::png_with_notes`]); throws for a file that is not a PNG.
#[wasm_bindgen]
pub fn png_with_notes(png: &[u8], state_: JsValue) -> Result<Vec<u8>, JsValue> {
    figures::png_with_notes(png, &crate::state::export_notes(&state(state_)?))
        .map_err(|m| message_error(&m))
}

/// The page state's export notes with the ride's own line (`ride_line`: what it ran over, its
/// step and duration, as the ride panel words it) after them: what a ride figure's export
/// carries.
fn ride_notes(state_: JsValue, ride_line: &str) -> Result<Vec<String>, JsValue> {
    let mut notes = crate::state::export_notes(&state(state_)?);
    notes.push(ride_line.chars().take(400).collect());
    Ok(notes)
}

/// A ride figure's plot (from [`simulate_ride`]) as CSV (its series, [`figures::plot_csv`])
/// with the page state's parameters and `ride_line` above it as `#` lines
/// ([`figures::csv_with_notes`]).
#[wasm_bindgen]
pub fn export_ride_csv(plot: JsValue, state_: JsValue, ride_line: &str) -> Result<String, JsValue> {
    let plot: Plot = from_js("plot", plot)?;
    Ok(figures::csv_with_notes(
        &figures::plot_csv(&plot),
        &ride_notes(state_, ride_line)?,
    ))
}

/// A ride figure's plot as an SVG document of `width` × `height` pixels carrying the page
/// state's parameters and `ride_line` ([`figures::plot_svg_in`]).
#[wasm_bindgen]
pub fn export_ride_svg(
    plot: JsValue,
    state_: JsValue,
    ride_line: &str,
    width: u32,
    height: u32,
) -> Result<String, JsValue> {
    let plot: Plot = from_js("plot", plot)?;
    svg_in(&plot, width, height, None, &ride_notes(state_, ride_line)?)
}

/// A CSV (the Pareto front's, from the worker) with the page state's parameters above it.
#[wasm_bindgen]
pub fn export_csv_with_notes(csv: &str, state_: JsValue) -> Result<String, JsValue> {
    Ok(figures::csv_with_notes(
        csv,
        &crate::state::export_notes(&state(state_)?),
    ))
}

/// The criteria side by side (the core's [`crate::study::criteria_table_on`]): the page
/// state's car in its model (named "current design") first, then `designs` (`[{name, params,
/// extended?}]`: the pins, the paper's car), each with its difference to the current design, in
/// the settings' units; with an extended car among them at the front end, centre, rear end and
/// transformer.
#[wasm_bindgen]
pub fn criteria_table(
    state_: JsValue,
    settings: JsValue,
    designs: JsValue,
) -> Result<JsValue, JsValue> {
    console_error_panic_hook::set_once();
    let s = state(state_)?;
    let others: Vec<Ghost> = from_js("designs", designs)?;
    let (f, units) = figure_settings(settings)?;
    let current = Ghost::of_state(&s, "current design");
    let list: Vec<(String, CarModel, CarParameters)> = std::iter::once(current)
        .chain(others)
        .map(|g| {
            let model = match g.extended_car(s.speed) {
                Some(e) => CarModel::Extended(e),
                None => CarModel::Paper,
            };
            (g.name, model, g.params)
        })
        .collect();
    to_js(&study::criteria_table_on(&list, &f, units).map_err(js_error)?)
}

/// The page state's design as a pin named `name` (sanitised): `{name, params, extended?}`, the
/// extended car's parameters and delay too when that model is chosen.
#[wasm_bindgen]
pub fn compare_pin(state_: JsValue, name: &str) -> Result<JsValue, JsValue> {
    to_js(&Ghost::of_state(&state(state_)?, name))
}

/// The compare's part of a page state, read in full (the page's module checks only the texts'
/// lengths): `{pins: [{name, params}], yaxes: [{figure, lo, hi}], problems}`, a text that does
/// not read giving none of it and a line in `problems` as a link's are written
/// ([`crate::state::read_compare`]).
#[wasm_bindgen]
pub fn compare_of(state_: JsValue) -> Result<JsValue, JsValue> {
    let s = state(state_)?;
    let (pins, yaxes, problems) = crate::state::read_compare(&s);
    #[derive(Serialize)]
    struct Out {
        pins: Vec<crate::state::Pin>,
        yaxes: Vec<crate::state::FixedAxis>,
        problems: Vec<String>,
    }
    to_js(&Out {
        pins,
        yaxes,
        problems,
    })
}

/// The link texts of the compare: `{pins, yaxes}` from `pins` (`[{name, params}]`, each name
/// sanitised, at most three, each car valid) and `yaxes` (`[{figure, lo, hi}]`); throws naming
/// the design or the figure.
#[wasm_bindgen]
pub fn compare_link(pins: JsValue, yaxes: JsValue) -> Result<JsValue, JsValue> {
    let pins: Vec<crate::state::Pin> = from_js("pins", pins)?;
    let yaxes: Vec<crate::state::FixedAxis> = from_js("yaxes", yaxes)?;
    let pins = crate::state::pins_text(&pins);
    let yaxes = crate::state::yaxes_text(&yaxes);
    // Checked as a link's texts are.
    crate::state::parse_pins(&pins).map_err(|m| message_error(&m))?;
    crate::state::parse_yaxes(&yaxes).map_err(|m| message_error(&m))?;
    #[derive(Serialize)]
    struct Out {
        pins: String,
        yaxes: String,
    }
    to_js(&Out { pins, yaxes })
}

/// Draws the extended car's figure `id` (one of the schema's `extended_figures`) of the page
/// state `state` with `settings` (what `state_settings` gives) on `canvas`: `{plot, frame}`.
/// Throws naming the field (or the figure, e.g. the filters with the delay off).
#[wasm_bindgen]
pub fn extended_draw_figure(
    canvas: web_sys::HtmlCanvasElement,
    id: &str,
    state_: JsValue,
    settings: JsValue,
) -> Result<JsValue, JsValue> {
    console_error_panic_hook::set_once();
    drawn(canvas, &extended_plot(id, state_, settings)?)
}

/// The extended car's figure `id` as an SVG document.
#[wasm_bindgen]
pub fn extended_figure_svg(
    id: &str,
    state_: JsValue,
    settings: JsValue,
    width: u32,
    height: u32,
) -> Result<String, JsValue> {
    svg_of(&extended_plot(id, state_, settings)?, width, height)
}

/// The extended car's figure `id`'s series as CSV.
#[wasm_bindgen]
pub fn extended_figure_csv(
    id: &str,
    state_: JsValue,
    settings: JsValue,
) -> Result<String, JsValue> {
    Ok(figures::plot_csv(&extended_plot(id, state_, settings)?))
}

/// The summary line of the page state's extended car: at the front end, centre, rear end and
/// transformer (`[{location, peak, rms}]`, the CLI's names `front_end`, `centre`, `rear_end`,
/// `transformer`) the largest peak over the peak band of the response (|H| in g/ft for sine
/// input, the output PSD for random input, as the paper model's line; `peak` null when there is
/// none) and, for random input, the rms over the rms band (`{rms_g, rel_error}`, `rms_g` null
/// when unbounded; `rms` null for sine input). `settings` as `state_settings` gives them (the
/// bands and the random input, a measured profile's too).
#[wasm_bindgen]
pub fn extended_summary(state_: JsValue, settings: JsValue) -> Result<JsValue, JsValue> {
    console_error_panic_hook::set_once();
    let (s, car) = extended_car(state_)?;
    let (f, _) = figure_settings(settings)?;
    let input = match s.input {
        InputChoice::Sine => Input::Sine,
        InputChoice::Random => Input::Random(f.spectrum.clone()),
    };
    let r = ExtendedResponse::new(&car).map_err(js_error)?;
    let points = ResponsePoint::MAIN;
    let peaks = ext_peaks(&r, &input, f.peak_band, &points);
    let rms = match &input {
        Input::Random(spectrum) => Some(ext_rms_acceleration(&r, spectrum, f.rms_band, &points)),
        Input::Sine => None,
    };
    #[derive(Serialize)]
    struct AtPoint {
        location: String,
        peak: Option<Peak>,
        rms: Option<Rms>,
    }
    let out: Vec<AtPoint> = points
        .iter()
        .zip(&peaks)
        .enumerate()
        .map(|(i, (point, list))| AtPoint {
            location: point.name(),
            // The first of equal maxima, as the paper model's line takes it.
            peak: list.iter().fold(None, |best: Option<Peak>, p| match best {
                Some(b) if b.magnitude() >= p.magnitude() => Some(b),
                _ => Some(*p),
            }),
            rms: rms.as_ref().map(|v| v[i]),
        })
        .collect();
    to_js(&out)
}

/// The page state with the preset `name` (one of the schema's `presets`, the core's
/// [`ExtendedCar::presets`] at the state's speed) applied: the model extended, every car key.
#[wasm_bindgen]
pub fn extended_preset(name: &str, state_: JsValue) -> Result<JsValue, JsValue> {
    let mut s = state(state_)?;
    let presets = ExtendedCar::presets(s.speed);
    let Some((_, car)) = presets.iter().find(|(n, _)| *n == name) else {
        let names: Vec<&str> = presets.iter().map(|p| p.0).collect();
        return Err(message_error(&format!(
            "preset must be one of {}",
            names.join(", ")
        )));
    };
    s.apply_extended(car);
    Ok(state_object(&s))
}

/// The vehicle file (JSON text, the CLI's `--vehicle` format) of the page state's extended car
/// in `units` ("us" or "si"), named `name` (may be empty).
#[wasm_bindgen]
pub fn vehicle_export(state_: JsValue, units: &str, name: &str) -> Result<String, JsValue> {
    let (_, car) = extended_car(state_)?;
    let units = match units {
        "us" => VehicleUnits::Us,
        "si" => VehicleUnits::Si,
        _ => return Err(message_error("units must be us or si")),
    };
    Ok(write_vehicle_json(
        &car,
        units,
        (!name.is_empty()).then_some(name),
    ))
}

/// Reads a vehicle file (the parsed JSON object of the CLI's `--vehicle` format) into the page
/// state `state`: `{state, name, units}`, the model extended and every car key the file's (its
/// speed, if it gives one, the train speed; its measured free-free bending frequency the
/// state's `fb_ff`, 0 when it has none). Throws `key: message` (with the range, in the file's
/// units) for the first bad key.
#[wasm_bindgen]
pub fn vehicle_import(file: JsValue, state_: JsValue) -> Result<JsValue, JsValue> {
    console_error_panic_hook::set_once();
    let mut s = state(state_)?;
    let file: VehicleFile = serde_wasm_bindgen::from_value(file)
        .map_err(|e| message_error(&format!("{FILE_KEY}: {e}")))?;
    let (units, name, car) = file.read().map_err(js_error)?;
    s.apply_extended(&car);
    let o = js_sys::Object::new();
    let _ = js_sys::Reflect::set(&o, &"state".into(), &state_object(&s));
    let _ = js_sys::Reflect::set(
        &o,
        &"name".into(),
        &name.map_or(JsValue::NULL, |n| JsValue::from_str(&n)),
    );
    let _ = js_sys::Reflect::set(&o, &"units".into(), &JsValue::from_str(units.key()));
    Ok(o.into())
}

/// What the page's ride runs over (issue 13): `source` "track" (a profile drawn with `seed`
/// from the state's track spectrum at the train speed), "measured" (the imported measured
/// profile itself, [`simulate_ride`]'s `profile_csv`) or "defect" (`defect_kind` dip, cosine
/// or step, `defect_length_ft` long, `defect_depth_in` deep, on level track); `duration_s` and
/// `dt_s` the core's defaults when absent.
#[derive(serde::Deserialize, Serialize)]
struct RideRequest {
    source: String,
    #[serde(default)]
    seed: u64,
    duration_s: Option<f64>,
    dt_s: Option<f64>,
    defect_kind: Option<String>,
    defect_length_ft: Option<f64>,
    defect_depth_in: Option<f64>,
}

/// Checks the ride's `key` (one of [`crate::state::RIDE_KEYS`]) set to `value` (a number, or a
/// text for `ride` and `defect`) against the rest of `state` in full: the ranges the page's
/// module leaves to this one ([`crate::state::FULL_CHECK`]). The message (naming the key, its
/// range and unit) if it is refused, else null.
#[wasm_bindgen]
pub fn ride_check(state_: JsValue, key: &str, value: JsValue) -> Result<Option<String>, JsValue> {
    let s = state(state_)?;
    Ok(s.check(key, &value_of(&value), None)
        .err()
        .map(|e| e.message))
}

/// The ride's keys of `state` (a link's, which the page's module read without their ranges)
/// that this module refuses: `[{key, message}]`, in [`crate::state::RIDE_KEYS`]'s order,
/// each checked against the state with the keys before it put right (so a defect's length is
/// checked for the kind the state ends with).
#[wasm_bindgen]
pub fn ride_link_problems(state_: JsValue) -> Result<JsValue, JsValue> {
    use crate::state::RIDE_KEYS;
    #[derive(Serialize)]
    struct Problem {
        key: &'static str,
        message: String,
    }
    let mut s = state(state_)?;
    let defaults = PageState::default();
    let mut problems = Vec::new();
    for &key in RIDE_KEYS {
        let Some(value) = s.get(key) else { continue };
        if let Err(e) = s.check(key, &value, None) {
            problems.push(Problem {
                key,
                message: e.message,
            });
            if let Some(v) = defaults.get(key) {
                // The default is valid: assigning it cannot fail.
                let _ = s.assign(key, v);
            }
        }
    }
    to_js(&problems)
}

/// Most buckets of a ride's plotted histories.
const MAX_RIDE_BUCKETS: usize = 4000;

/// A ride of the page state's car (the paper's model, or the extended car at the train speed
/// with its delays) at the state's speed over `ride` ([`RideRequest`]), by the core's
/// [`crate::study::ride_study`] at the front end, centre, rear end and transformer: `{model,
/// speed_mph, duration_s, dt_s, samples, synthetic, points: [{name, comfort, iso2631_reaction,
/// n_mv_z_rating, acceleration_g, cc_z_m_s2, block_rms_m_s2, frequency_rms_g, psd}], figures:
/// {us, si}}`, each history an envelope `{t0_s, bucket_s, values}` of at most `buckets` (≤
/// 4000) [min, max] pairs, and `figures[units][point]` the point's three plots `{history, rms,
/// psd}` (`psd` null for a defect: no spectrum to compare with) for `draw_plot` and `plot_svg`.
/// Calls `progress(fraction)` as it goes (at most once per percent). A "measured" ride reads
/// the profile's CSV `profile_csv` with the import's `profile_options` (the profile panel's,
/// as [`analyse_profile_csv`] takes them: its units), resampled uniformly, and runs it to its
/// end unless `duration_s` is shorter. Throws naming the field and its range on bad input.
#[wasm_bindgen]
pub fn simulate_ride(
    state_: JsValue,
    ride: JsValue,
    buckets: usize,
    progress: Option<js_sys::Function>,
    profile_csv: Option<Vec<u8>>,
    profile_options: JsValue,
) -> Result<JsValue, JsValue> {
    use crate::simulation::{Defect, DefectKind, RideSource};
    use crate::state::ModelChoice;
    use crate::study::{ride_study_with_frames, RideCar, RideRun, RideStudy};
    use crate::units::{M_PER_FT, M_PER_IN};
    console_error_panic_hook::set_once();
    let s = state(state_)?;
    let r: RideRequest = from_js("ride", ride)?;
    if buckets == 0 || buckets > MAX_RIDE_BUCKETS {
        return Err(message_error(&format!(
            "buckets must be an integer with 1 ≤ value ≤ {MAX_RIDE_BUCKETS}, got {buckets}"
        )));
    }
    let paper = s.car();
    let extended = s.extended_car();
    let (model, car) = match s.model {
        ModelChoice::Paper => ("paper", RideCar::Paper(&paper)),
        ModelChoice::Extended => {
            extended.validate().map_err(js_error)?;
            ("extended", RideCar::Extended(&extended))
        }
    };
    let source = match r.source.as_str() {
        "track" => match s.track_spectrum(None) {
            Ok(Some(spectrum)) => RideSource::Synthetic {
                spectrum,
                seed: r.seed,
                length_ft: None,
            },
            Ok(None) => {
                return Err(message_error(
                    "track: the paper's input is per unit K, not a track: choose a track \
                     spectrum (FRA, ERRI or the power law) for a ride",
                ))
            }
            Err(e) => return Err(message_error(&format!("{}: {}", e.key, e.message))),
        },
        "defect" => {
            let kind = r.defect_kind.as_deref().unwrap_or("dip");
            let kind = DefectKind::from_key(kind)
                .ok_or_else(|| message_error("defect_kind must be one of dip, cosine, step"))?;
            let d = Defect {
                kind,
                length_ft: r.defect_length_ft.unwrap_or(f64::NAN),
                depth_ft: r.defect_depth_in.unwrap_or(f64::NAN) * M_PER_IN / M_PER_FT,
                start_ft: 0.0,
            };
            RideSource::Defect(d)
        }
        "measured" => {
            let bytes = profile_csv.ok_or_else(|| {
                message_error(
                    "track: a ride over the measured profile needs an imported profile: import \
                     one in the measured-profile panel",
                )
            })?;
            let options: ProfileOptions =
                if profile_options.is_undefined() || profile_options.is_null() {
                    ProfileOptions::default()
                } else {
                    serde_wasm_bindgen::from_value(profile_options)
                        .map_err(|e| message_error(&format!("profile options: {e}")))?
                };
            let p = crate::profile::parse_profile_csv(&bytes, &options.import)
                .map_err(|e| message_error(&format!("track: the measured profile: {e}")))?;
            let sampled = crate::simulation::measured_profile(&p)
                .map_err(|e| message_error(&format!("track: the measured profile: {e}")))?;
            RideSource::Measured(sampled)
        }
        other => {
            return Err(message_error(&format!(
                "source must be track, measured or defect, got {:?}",
                other.chars().take(40).collect::<String>()
            )))
        }
    };
    let mut report = progress.as_ref().map(reporter);
    let run = RideRun {
        car,
        source: &source,
        speed_mph: s.speed,
        duration_s: r.duration_s,
        dt_s: r.dt_s,
        buckets,
    };
    let (study, frames) = ride_study_with_frames(&run, &mut |f| {
        if let Some(r) = report.as_mut() {
            r(f);
        }
        true
    })
    .map_err(js_error)?;
    #[derive(Serialize)]
    struct Figures {
        history: Option<Plot>,
        rms: Option<Plot>,
        psd: Option<Plot>,
    }
    let figures_in = |study: &RideStudy, units: Units| -> Vec<Figures> {
        (0..study.points.len())
            .map(|i| Figures {
                history: figures::ride_history_plot(study, i, units),
                rms: figures::ride_rms_plot(study, i, units),
                psd: figures::ride_psd_plot(study, i, units),
            })
            .collect()
    };
    #[derive(Serialize)]
    struct InUnits {
        us: Vec<Figures>,
        si: Vec<Figures>,
    }
    #[derive(Serialize)]
    struct Ride {
        model: &'static str,
        #[serde(flatten)]
        study: RideStudy,
        figures: InUnits,
    }
    let figures = InUnits {
        us: figures_in(&study, Units::Us),
        si: figures_in(&study, Units::Si),
    };
    let out = to_js(&Ride {
        model,
        study,
        figures,
    })?;
    js_sys::Reflect::set(
        &out,
        &JsValue::from_str("animation"),
        &frames_to_js(&frames)?,
    )?;
    Ok(out)
}

// --- the car animated (issue 13) ------------------------------------------------------------

/// A ride's frames as JS: its scalars and offsets as the serde fields of
/// [`crate::simulation::RideFrames`], the coordinates and the track as `Float32Array`s (compact
/// to post from the worker).
fn frames_to_js(f: &crate::simulation::RideFrames) -> Result<JsValue, JsValue> {
    let o = to_js(f)?;
    let set = |k: &str, v: &[f32]| {
        js_sys::Reflect::set(&o, &JsValue::from_str(k), &js_sys::Float32Array::from(v))
    };
    set("coordinates", &f.coordinates)?;
    set("track_ft", &f.track_ft)?;
    Ok(o)
}

/// A ride's frames back from JS ([`frames_to_js`]'s shape; any array-like of numbers for the
/// two arrays), checked by the core ([`crate::simulation::RideFrames::validate`]).
fn frames_from_js(v: JsValue) -> Result<crate::simulation::RideFrames, JsValue> {
    use crate::web::js::{absent, field};
    if !v.is_object() {
        return Err(message_error(
            "frames: the ride's animation object expected",
        ));
    }
    use crate::simulation::{MAX_FRAMES, MAX_SIM_DOF, MAX_TRACK_SAMPLES};
    let array = |k: &str, most: usize| -> Result<Vec<f32>, JsValue> {
        let a = field(&v, k)?;
        let length = if absent(&a) || !a.is_object() {
            None
        } else {
            field(&a, "length")?.as_f64()
        };
        match length {
            Some(n) if n >= 0.0 && n <= most as f64 => Ok(js_sys::Float32Array::new(&a).to_vec()),
            _ => Err(message_error(&format!(
                "frames: `{k}` must be an array of at most {most} numbers"
            ))),
        }
    };
    let coordinates = array("coordinates", MAX_FRAMES * MAX_SIM_DOF)?;
    let track_ft = array("track_ft", MAX_TRACK_SAMPLES)?;
    // The scalars alone through serde (the arrays are skipped by it).
    let plain = js_sys::Object::assign(&js_sys::Object::new(), v.unchecked_ref());
    for k in ["coordinates", "track_ft"] {
        js_sys::Reflect::delete_property(&plain, &JsValue::from_str(k))?;
    }
    let mut f: crate::simulation::RideFrames = from_js("frames", plain.into())?;
    f.coordinates = coordinates;
    f.track_ft = track_ft;
    f.validate().map_err(js_error)?;
    Ok(f)
}

/// The car of a page state for an animation: the paper's model or the extended car, and
/// whether it is the paper's.
fn animated_of(s: &PageState) -> Result<(figures::AnimatedCar, ExtendedCar, bool), JsValue> {
    Ok(match s.model {
        ModelChoice::Paper => {
            let p = s.car();
            (
                figures::AnimatedCar::paper(&p).map_err(js_error)?,
                ExtendedCar::from_paper(p),
                true,
            )
        }
        ModelChoice::Extended => {
            let e = s.extended_car();
            (
                figures::AnimatedCar::extended(&e).map_err(js_error)?,
                e,
                false,
            )
        }
    })
}

/// The modes of a page state's car to animate, ascending in frequency: `[{index, label, f_hz,
/// damped_f_hz, damping_ratio, oscillatory, decay_per_cycle, loop_s}]` (the mode figure's; the
/// paper's model without the pitch mode it has no coordinate for). Throws naming the field for
/// a car the model cannot take.
#[wasm_bindgen]
pub fn animation_modes(state_: JsValue) -> Result<JsValue, JsValue> {
    let s = state(state_)?;
    let (_, car, paper) = animated_of(&s)?;
    to_js(&figures::animation_modes(&car, paper).map_err(js_error)?)
}

enum Motion {
    Ride(figures::RideAnimation),
    Mode(figures::ModeAnimation),
}

/// The car animated: a ride's recorded frames or a mode, each frame's geometry from the core's
/// [`figures::AnimatedCar::frame`] (feet: x from the front end, y up from the rail).
#[wasm_bindgen]
pub struct CarAnimation {
    motion: Motion,
}

/// A Float64Array of `v`.
fn f64s(v: &[f64]) -> js_sys::Float64Array {
    js_sys::Float64Array::from(v)
}

#[wasm_bindgen]
impl CarAnimation {
    /// The animation of a ride: `state` the page state the ride ran for (lastRide().state),
    /// `frames` its result's `animation`. Throws naming `frames` if they are not that car's.
    pub fn ride(state_: JsValue, frames: JsValue) -> Result<CarAnimation, JsValue> {
        console_error_panic_hook::set_once();
        let s = state(state_)?;
        let (car, _, _) = animated_of(&s)?;
        let frames = frames_from_js(frames)?;
        let a = figures::RideAnimation::new(car, frames).map_err(js_error)?;
        Ok(CarAnimation {
            motion: Motion::Ride(a),
        })
    }

    /// Mode `index` (0-based, of [`animation_modes`]) of the page state's car. Throws naming
    /// `mode` and the range for an index beyond them.
    pub fn mode(state_: JsValue, index: usize) -> Result<CarAnimation, JsValue> {
        console_error_panic_hook::set_once();
        let s = state(state_)?;
        let (_, car, paper) = animated_of(&s)?;
        let a = figures::ModeAnimation::new(&car, paper, index).map_err(js_error)?;
        Ok(CarAnimation {
            motion: Motion::Mode(a),
        })
    }

    /// What stays the same: `{kind: "ride" | "mode", duration_s (the ride's last frame, or the
    /// mode's loop), frame_s (the ride's frame interval; 0 for a mode), suggested_scale,
    /// speed_mph (the ride's), mode (the mode's entry, or null), layout}`.
    pub fn info(&self) -> Result<JsValue, JsValue> {
        #[derive(Serialize)]
        struct Info<'a> {
            kind: &'static str,
            duration_s: f64,
            frame_s: f64,
            suggested_scale: f64,
            speed_mph: f64,
            mode: Option<&'a figures::ModeEntry>,
            layout: figures::CarLayout,
        }
        let info = match &self.motion {
            Motion::Ride(r) => Info {
                kind: "ride",
                duration_s: r.duration_s(),
                frame_s: r.frames.frame_s,
                suggested_scale: r.suggested_scale(),
                speed_mph: r.frames.speed_ft_s / crate::units::FT_S_PER_MPH,
                mode: None,
                layout: r.car.layout(),
            },
            Motion::Mode(m) => Info {
                kind: "mode",
                duration_s: m.entry.loop_s,
                frame_s: 0.0,
                suggested_scale: 1.0 / figures::MODE_AMPLITUDE_FT,
                speed_mph: 0.0,
                mode: Some(&m.entry),
                layout: m.car.layout(),
            },
        };
        to_js(&info)
    }

    /// The frame at `t_s` (a ride's held within it, a mode's within its loop), every
    /// displacement × `scale` (0 < scale ≤ 10000, refused naming `scale`): `{body_x, floor,
    /// roof, track, wheels, bogies, primary, secondary, transformer, reference}`, each a
    /// Float64Array (points as x, y pairs; springs and bogie frames as x₀, y₀, x₁, y₁), ft.
    pub fn frame(&self, t_s: f64, scale: f64) -> Result<JsValue, JsValue> {
        let f = match &self.motion {
            Motion::Ride(r) => r.frame(t_s, scale),
            Motion::Mode(m) => m.frame(t_s, scale),
        }
        .map_err(js_error)?;
        let o = js_sys::Object::new();
        let flat2 = |v: &[[f64; 2]]| v.iter().flatten().copied().collect::<Vec<f64>>();
        let flat4 = |v: &[[f64; 4]]| v.iter().flatten().copied().collect::<Vec<f64>>();
        let parts: [(&str, Vec<f64>); 10] = [
            ("body_x", f.body_x_ft),
            ("floor", f.floor_ft),
            ("roof", f.roof_ft),
            ("track", flat2(&f.track)),
            ("wheels", flat2(&f.wheels)),
            ("bogies", flat4(&f.bogies)),
            ("primary", flat4(&f.primary)),
            ("secondary", flat4(&f.secondary)),
            (
                "transformer",
                f.transformer.map_or_else(Vec::new, |t| t.to_vec()),
            ),
            ("reference", f.reference.to_vec()),
        ];
        for (k, v) in parts {
            js_sys::Reflect::set(&o, &JsValue::from_str(k), &f64s(&v))?;
        }
        Ok(o.into())
    }
}

// --- the model drawn (issue 12) -----------------------------------------------------------

/// The diagram of a page state's car: the paper's model or the extended car (its `model`), in
/// its `units`; the car checked as the figures check it.
fn diagram_of(s: &crate::state::PageState) -> Result<figures::Diagram, JsValue> {
    let extended = s.model == crate::state::ModelChoice::Extended;
    let car = s.extended_car();
    if extended {
        car.validate().map_err(js_error)?;
    } else {
        car.car.validate().map_err(js_error)?;
    }
    Ok(figures::model_diagram(&car, extended, s.units.core()))
}

/// Draws the model's diagram of the page state `state` on `canvas` (its text scaled by the
/// canvas's `data-text-scale`): `{diagram, frame}`, the frame holding each label's box in the
/// canvas's pixels and its state key, for the page's buttons over it. Throws naming the field
/// for a car the model cannot take.
#[wasm_bindgen]
pub fn draw_model(canvas: web_sys::HtmlCanvasElement, state_: JsValue) -> Result<JsValue, JsValue> {
    console_error_panic_hook::set_once();
    let d = diagram_of(&state(state_)?)?;
    let percent = text_scale_percent(&canvas);
    let backend = plotters_canvas::CanvasBackend::with_canvas_object(canvas)
        .ok_or_else(|| message_error("canvas: no 2D context"))?;
    use plotters::prelude::IntoDrawingArea;
    let frame = figures::draw_diagram(&backend.into_drawing_area(), &d, f64::from(percent) / 100.0)
        .map_err(|e| message_error(&e))?;
    #[derive(Serialize)]
    struct Drawn {
        diagram: figures::Diagram,
        frame: figures::DiagramFrame,
    }
    to_js(&Drawn { diagram: d, frame })
}

/// The model's diagram of the page state `state` as an SVG document of `width` × `height`,
/// carrying the state's parameters in its `<desc>` and `<metadata>` ([`figures::svg_with_notes`]).
#[wasm_bindgen]
pub fn model_svg(state_: JsValue, width: u32, height: u32) -> Result<String, JsValue> {
    if !(100..=8000).contains(&width) || !(100..=8000).contains(&height) {
        return Err(message_error(
            "size: width and height must be 100–8000 pixels",
        ));
    }
    let s = state(state_)?;
    let d = diagram_of(&s)?;
    let document = js_sys::Reflect::get(&js_sys::global(), &JsValue::from_str("document"))?;
    if document.is_undefined() {
        return Err(message_error(
            "an SVG export needs a browser page (plotters measures text with its canvas)",
        ));
    }
    let notes = crate::state::export_notes(&s);
    figures::diagram_svg(&d, (width, height))
        .and_then(|svg| figures::svg_with_notes(svg, &notes))
        .map_err(|e| message_error(&e))
}

// --- moved out of the page's module (session 8: its first load back within 200 KiB) ------------
// The page never calls these before its first picture: the design request (a search needs it,
// and the search runs in this module's worker anyway), and the bindings only the tests and the
// benchmarks call (one figure's data, every figure, the transfer functions, the checks alone).

/// The design request of `state`: `{car, objective, free, bounds}`, seats in ft. With the
/// paper's model checked as the search will check it (`validate_request`), so that a bad field
/// is named before any worker starts; the extended car's request is checked by the worker's
/// search in its model (`validate_request_on`: no transformer allowed, the transformer not a
/// seat). Here, not in the page's module, since only a design search needs it (the page awaits
/// this module before a search; 3.8 KiB gzipped off its first load).
#[wasm_bindgen]
pub fn state_request(state_: JsValue, profile_: JsValue) -> Result<JsValue, JsValue> {
    let profile = profile_spectra(profile_)?;
    let s = state(state_)?;
    let r = s.request(profile.as_ref()).map_err(js_error)?;
    if s.model == ModelChoice::Paper {
        validate_request(&r.objective, &r.car, &r.free, &r.bounds).map_err(js_error)?;
    }
    to_js(&r)
}

/// f_g, n_g, n_s the open result started from (`[fg, ng, ns]`), or null: what a link with a
/// result open runs its search from (here with the search, not in the page's module).
#[wasm_bindgen]
pub fn state_run_from(state_: JsValue) -> Result<JsValue, JsValue> {
    Ok(match state(state_)?.run_from() {
        Some(v) => v
            .iter()
            .map(|&x| JsValue::from_f64(x))
            .collect::<js_sys::Array>()
            .into(),
        None => JsValue::NULL,
    })
}

/// Checks figure settings (`points`, bands, `spectrum`, `units`); throws naming the field.
#[wasm_bindgen]
pub fn validate_settings(settings: JsValue) -> Result<(), JsValue> {
    figure_settings(settings).map(|_| ())
}

/// Checks car parameters; throws with the field and its allowed range.
#[wasm_bindgen]
pub fn validate_parameters(params: JsValue) -> Result<(), JsValue> {
    car(params).map(|_| ())
}

/// A validated car's response for repeated evaluation: its transfer functions (the tests and
/// the benchmarks; the page's summary uses railcar.wasm's `Car`).
#[wasm_bindgen]
pub struct CarResponse {
    params: CarParameters,
    response: crate::car::Response,
}

#[wasm_bindgen]
impl CarResponse {
    #[wasm_bindgen(constructor)]
    pub fn new(params: JsValue) -> Result<CarResponse, JsValue> {
        let params = car(params)?;
        Ok(CarResponse {
            response: crate::car::Response::new(&params),
            params,
        })
    }

    /// Transfer functions (end, centre, transformer) at one frequency, g per ft.
    pub fn transfer_function_at(&self, f_hz: f64) -> Result<Vec<f64>, JsValue> {
        if !(f_hz.is_finite() && f_hz >= 0.0) {
            return Err(message_error("f_hz: frequency must be a number ≥ 0"));
        }
        Ok(self.response.transfer_functions3(f_hz).to_vec())
    }

    /// Transfer functions at many frequencies, flattened: (end, centre, transformer) for each.
    pub fn transfer_functions_at(&self, f_hz: &[f64]) -> Result<Vec<f64>, JsValue> {
        if f_hz.len() > 10 * study::MAX_POINTS {
            return Err(message_error("f_hz: at most 200000 frequencies at once"));
        }
        let mut out = Vec::with_capacity(3 * f_hz.len());
        for &f in f_hz {
            if !(f.is_finite() && f >= 0.0) {
                return Err(message_error("f_hz: every frequency must be a number ≥ 0"));
            }
            out.extend(self.response.transfer_functions3(f));
        }
        Ok(out)
    }

    /// Fig. 3 data: {f_hz, end, centre, transformer} over [fmin, fmax] at `points` frequencies.
    pub fn transfer_functions(
        &self,
        fmin_hz: f64,
        fmax_hz: f64,
        points: usize,
    ) -> Result<JsValue, JsValue> {
        let band = Band::new(fmin_hz, fmax_hz).map_err(js_error)?;
        check_points("points", points).map_err(js_error)?;
        to_js(&study::transfer_curves(&self.params, band, points))
    }
}

/// The ids of the study's figures, in the page's order ("3" … "14", "10a", "13b"): the
/// catalogue's [`figures::FigureId::ALL`], so that the page copies no list of its own.
#[wasm_bindgen]
pub fn figure_ids() -> Vec<String> {
    figures::figure_ids()
        .into_iter()
        .map(String::from)
        .collect()
}

/// Figure `id` (one of [`figure_ids`]) computed and laid out: title, axes, named series,
/// markers and a text description.
#[wasm_bindgen]
pub fn figure(id: &str, params: JsValue, settings: JsValue) -> Result<JsValue, JsValue> {
    to_js(&plot(id, params, settings)?)
}

/// Every figure of the study, computed and laid out (what the page shows).
#[wasm_bindgen]
pub fn all_figures(params: JsValue, settings: JsValue) -> Result<JsValue, JsValue> {
    let p = car(params)?;
    let (s, units) = figure_settings(settings)?;
    to_js(&figures::all_plots(&p, &s, units).map_err(js_error)?)
}
