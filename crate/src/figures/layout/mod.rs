//! Each figure's layout: its series, markers, axis labels and description in display units,
//! from data computed in `crate::study`. Nothing here computes physics: it scales, names and
//! describes.

mod comfort;
mod extended;
mod front;
#[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
mod paper_comfort;
#[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
mod ride;
mod spectra;
mod sweeps;

pub use extended::{
    extended_all_plots, extended_figure_plot, extended_plot, ghost_plot, match_mode_signs,
    mode_label, mode_rows, model_plot, with_ghost_designs, CarModel, GhostLayout, MODES_GHOSTS,
    MODE_SPACING, NO_DELAY_FILTERS,
};
pub use front::{criterion_axis, extended_front_plot, front_plot};
#[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
pub use ride::{ride_history_plot, ride_psd_plot, ride_rms_plot, RIDE_FIGURES};

use crate::car::{CarParameters, Location, Parameter};
use crate::error::InputError;
use crate::excitation::{Input, RandomInput};
use crate::figures::catalogue::{FigureId, FigureInput, FigureSpec, Layout, XAxis};
use crate::figures::plot::{fmt_tick, note_off_scale, Marker, Plot, Series, Style};
use crate::numeric::Minimum1d;
use crate::study::{figure_transfer_curves, peak_sweep, rms_sweep_at_tol, FigureSettings, Sweep};
use crate::units::{Quantity, Units};

/// Line colours of the paper's three locations: end, centre, transformer.
const LOCATION_COLOURS: [[u8; 3]; 3] = [[200, 60, 30], [30, 90, 200], [40, 140, 60]];
/// Line colours of the extended car's four points: front end, centre, rear end, transformer.
const EXT_COLOURS: [[u8; 3]; 4] = [[200, 60, 30], [30, 90, 200], [150, 60, 170], [40, 140, 60]];

/// Line styles of the paper's three locations beside their colours: end, centre, transformer.
const LOCATION_STYLES: [Style; 3] = [Style::END, Style::CENTRE, Style::TRANSFORMER];
/// Line styles of the extended car's four points: front end, centre, rear end, transformer.
const EXT_STYLES: [Style; 4] = [Style::END, Style::CENTRE, Style::REAR, Style::TRANSFORMER];

/// How a model's locations are named, coloured and styled in the sweep figures.
pub(super) struct Looks {
    pub name: fn(Location) -> String,
    pub colours: &'static [[u8; 3]],
    /// The same locations' line styles (pattern and symbol).
    pub styles: &'static [Style],
    /// The locations in words, for the descriptions.
    pub places: &'static str,
}

/// The paper's car: its end, centre and transformer.
pub(super) const PAPER_LOOKS: Looks = Looks {
    name: location_name,
    colours: &LOCATION_COLOURS,
    styles: &LOCATION_STYLES,
    places: "the car end, centre and transformer",
};

/// The extended car: [`crate::study::ext_locations`] (its front end as the paper's end, its rear
/// end as the point at x = L).
pub(super) const EXT_LOOKS: Looks = Looks {
    name: ext_location_name,
    colours: &EXT_COLOURS,
    styles: &EXT_STYLES,
    places: "the front end, centre, rear end and transformer",
};

fn ext_location_name(l: Location) -> String {
    match l {
        Location::End => "front end".into(),
        Location::Centre => "car centre".into(),
        Location::Transformer => "transformer".into(),
        Location::Point(_) => "rear end".into(),
    }
}
/// The units a_w (and the rms beside it on Fig. 13a) is shown in, whatever the page's system:
/// m/s², those of ISO 2631-1 and of its comfort boundaries, so that the axis and the text that
/// quotes the standard agree.
pub(super) const AW_UNITS: Units = Units::Si;

/// Colours of the spectra families (the standard spectra of Fig. 7 take eight, the chosen one
/// the last).
const PALETTE: [[u8; 3]; 10] = [
    [90, 90, 90],
    [200, 60, 30],
    [30, 90, 200],
    [40, 140, 60],
    [150, 60, 170],
    [190, 130, 20],
    [0, 150, 160],
    [230, 120, 170],
    [120, 80, 40],
    [20, 20, 20],
];

/// Computes figure `id` ("3" … "14", "10a") for the car `p` and lays it out in `units`
/// ([`plot_figure`] validates the car and the settings).
pub fn figure_plot(
    id: &str,
    p: &CarParameters,
    s: &FigureSettings,
    units: Units,
) -> Result<Plot, InputError> {
    plot_figure(FigureId::study(id)?, p, s, units)
}

/// Computes figure `id` of the study for the car `p` and lays it out in `units`; refuses the
/// Pareto front (laid out from a search's result by [`front_plot`]).
pub fn plot_figure(
    id: FigureId,
    p: &CarParameters,
    s: &FigureSettings,
    units: Units,
) -> Result<Plot, InputError> {
    p.validate()?;
    s.validate()?;
    let spec = id.spec();
    let locs = &Location::PAPER;
    let plot = match spec.layout {
        Layout::Transfer => transfer_plot(spec, p, s, units),
        Layout::Peaks => {
            let input = peak_input(spec, s);
            let d = peak_sweep(
                p,
                &input,
                s.peak_band,
                &figure_settings_sweep(spec, s),
                locs,
            );
            sweeps::peak_plot(spec, &d, p, units, &PAPER_LOOKS)
        }
        Layout::Rms => {
            // A figure needs 1e-6 on the rms (a draft 1e-4), not the reproduction's 1e-9.
            let d = rms_sweep_at_tol(
                p,
                &s.spectrum,
                s.rms_band,
                &figure_settings_sweep(spec, s),
                locs,
                s.rms_rel_tol(),
            );
            sweeps::rms_plot(spec, &d, p, units, &PAPER_LOOKS)
        }
        Layout::Roughness => spectra::roughness_plot(spec, s, units),
        Layout::InputSpectra => spectra::input_plot(spec, s, units),
        #[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
        Layout::Speed => paper_comfort::speed_plot(spec, p, s, units),
        #[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
        Layout::SeatsAw | Layout::SeatsWz => paper_comfort::seat_plot(spec, p, s, units)?,
        #[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
        Layout::ComfortSpeed => paper_comfort::comfort_speed_plot(spec, p, s, units),
        // The page's module: Layout::drawn_on_demand.
        #[cfg(all(target_arch = "wasm32", not(feature = "extra")))]
        Layout::Speed | Layout::SeatsAw | Layout::SeatsWz | Layout::ComfortSpeed => {
            return Err(InputError::new(
                "figure",
                format!(
                    "figure {id} is drawn by the on-demand module (railcar_extra), not the page's"
                ),
            ))
        }
        Layout::Front => return Err(front_refused()),
        Layout::Diagram => return Err(diagram_refused()),
        #[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
        Layout::Ride => return Err(ride_refused()),
        Layout::Filters | Layout::Modes => {
            return Err(InputError::new(
                "figure",
                format!(
                    "figure {id} is of the extended car (model extended): the paper's model has \
                     no trucks' delay, no pitch and no bogies"
                ),
            ))
        }
    };
    Ok(note_off_scale(plot))
}

/// A sweep figure's sweep, of either car model: the catalogue's range at the settings' points,
/// the minimisers refined unless the settings ask for a draft.
fn figure_settings_sweep(spec: &FigureSpec, s: &FigureSettings) -> Sweep {
    Sweep {
        refine_minimum: !s.draft,
        ..spec
            .sweep_at(s.points)
            .expect("a sweep figure has its range in the catalogue")
    }
}

/// A peak figure's input: the sine of Figs. 4–6, or the settings' random input (Fig. 9).
fn peak_input(spec: &FigureSpec, s: &FigureSettings) -> Input {
    match spec.input {
        FigureInput::Sine => Input::Sine,
        _ => Input::Random(s.spectrum.clone()),
    }
}

/// Why the Pareto front is not computed from a car, of either car model.
/// The model's diagram is no plot: [`crate::figures::model_diagram`] lays it out.
pub(super) fn diagram_refused() -> InputError {
    InputError::new(
        "figure",
        "the model's diagram is drawn by figures::draw_diagram (model_diagram), not as a plot",
    )
}

#[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
pub(super) fn ride_refused() -> InputError {
    InputError::new(
        "figure",
        "a ride's figures are laid out from its simulation (railcar simulate --figure), not from a car",
    )
}

fn front_refused() -> InputError {
    InputError::new(
        "figure",
        "the Pareto front is laid out from a design search's result, not from a car",
    )
}

/// Every figure of the study for one car, laid out in `units`.
pub fn all_plots(
    p: &CarParameters,
    s: &FigureSettings,
    units: Units,
) -> Result<Vec<Plot>, InputError> {
    FigureId::ALL
        .iter()
        .map(|&id| plot_figure(id, p, s, units))
        .collect()
}

/// Fig. 3: the transfer functions at the end, the centre and the transformer.
fn transfer_plot(spec: &FigureSpec, p: &CarParameters, s: &FigureSettings, units: Units) -> Plot {
    let d = figure_transfer_curves(p, s);
    transfer_layout(
        spec,
        s,
        units,
        &d.f_hz,
        &[
            ("car end", &d.end),
            ("car centre", &d.centre),
            ("transformer", &d.transformer),
        ],
        &LOCATION_COLOURS,
        &LOCATION_STYLES,
        "the car end, car centre and transformer",
    )
}

/// Fig. 3's plot, of either car model: |H(f)|, acceleration per unit track displacement, of
/// each named curve against frequency over the peak band, coloured and styled in turn from
/// `colours` and `styles`;
/// `places` ends the description's sentence.
// The figure's spec, settings and units, and the car's curves with their names and styles.
#[allow(clippy::too_many_arguments)]
fn transfer_layout(
    spec: &FigureSpec,
    s: &FigureSettings,
    units: Units,
    f_hz: &[f64],
    curves: &[(&str, &[f64])],
    colours: &[[u8; 3]],
    styles: &[Style],
    places: &str,
) -> Plot {
    let k = units.factor(Quantity::TransferFunction);
    let series = curves
        .iter()
        .zip(colours)
        .zip(styles)
        .map(|((&(name, y), &colour), &style)| Series {
            name: name.into(),
            colour,
            width: 2.0,
            faint: false,
            ghost: false,
            style,
            x: f_hz.to_vec(),
            y: scaled(y, k),
        })
        .collect();
    let description = format!(
        "Acceleration per unit track displacement against frequency, {}–{} Hz, at {places}.",
        s.peak_band.lo_hz, s.peak_band.hi_hz
    );
    linear_plot(
        spec,
        x_label(spec, None, units),
        y_axis(spec, true, units).0,
        series,
        vec![],
        None,
        description,
    )
}

/// The horizontal axis's label of a figure (`swept` for a sweep figure).
fn x_label(spec: &FigureSpec, swept: Option<Parameter>, units: Units) -> String {
    match (spec.x_axis, swept) {
        (XAxis::Of(label, q), _) => axis(label, units, q),
        (XAxis::Swept, Some(p)) => parameter_axis(p, units),
        (XAxis::Swept | XAxis::Criterion, _) => {
            unreachable!("figure {}: no label for its x axis", spec.id)
        }
    }
}

/// The vertical axis's label of a figure and its quantity, for an absolute input or one per
/// unit K.
fn y_axis(spec: &FigureSpec, absolute: bool, units: Units) -> (String, Quantity) {
    let (label, q) = spec
        .y_axis
        .of(absolute)
        .unwrap_or_else(|| unreachable!("figure {}: no label for its y axis", spec.id));
    (axis(label, units, q), q)
}

/// A figure of the catalogue entry `spec` on linear axes, its axes' labels from [`x_label`] and
/// [`y_axis`], with no wavelength axis.
fn linear_plot(
    spec: &FigureSpec,
    x_label: String,
    y_label: String,
    series: Vec<Series>,
    markers: Vec<Marker>,
    current_x: Option<f64>,
    description: String,
) -> Plot {
    Plot {
        id: spec.id,
        title: spec.title.into(),
        x_label,
        y_label,
        log_axes: false,
        series,
        markers,
        current_x,
        description,
        reciprocal_x_label: None,
    }
}

fn location_name(l: Location) -> String {
    match l {
        Location::End => "car end".into(),
        Location::Centre => "car centre".into(),
        Location::Transformer => "transformer".into(),
        Location::Point(x) => format!("x = {x} ft"),
    }
}

fn axis(label: &str, units: Units, q: Quantity) -> String {
    match units.symbol(q) {
        "" => label.to_string(),
        s => format!("{label} ({s})"),
    }
}

fn parameter_axis(p: Parameter, units: Units) -> String {
    match p {
        Parameter::Fg => axis("transformer frequency f_g", units, Quantity::Frequency),
        Parameter::Ng => "transformer damping n_g".into(),
        Parameter::Ns => "car damping n_s".into(),
        other => other.label().into(),
    }
}

fn scaled(v: &[f64], k: f64) -> Vec<Option<f64>> {
    v.iter().map(|&y| y.is_finite().then_some(y * k)).collect()
}

fn fmt(v: Option<f64>) -> String {
    v.map_or("unbounded".into(), |v| format!("{v:.4}"))
}

/// A location's minimiser: its marker (unless unbounded) and a sentence for the description.
fn minimiser(
    name: &str,
    m: &Minimum1d,
    k: f64,
    colour: [u8; 3],
    key: &str,
) -> (Option<Marker>, String) {
    let marker = m.value.map(|v| Marker {
        label: format!("{name} minimum"),
        colour,
        x: m.x,
        y: v * k,
    });
    let text = format!(
        "{name}: minimum {} at {key} = {:.4}",
        fmt(m.value.map(|v| v * k)),
        m.x
    );
    (marker, text)
}

/// A speed in mph as shown in `units`: "110 mph" or "177.03 km/h".
fn speed_text(mph: f64, units: Units) -> String {
    format!(
        "{} {}",
        fmt_tick(mph * units.factor(Quantity::Speed)),
        units.symbol(Quantity::Speed)
    )
}

/// A random input in words: "n = 2.07" or the track and speed.
fn random_label(r: &RandomInput, units: Units) -> String {
    match r {
        RandomInput::Paper(s) => format!("n = {}", s.n),
        RandomInput::Track(t) => format!(
            "{} at {}",
            t.spectrum.label(),
            speed_text(t.speed_mph, units)
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::excitation::{MeasuredSpectrum, TrackInput, TrackSpectrum};
    use crate::figures::plot_csv;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn csv_and_units_follow_the_plot() {
        let s = FigureSettings {
            points: 21,
            ..FigureSettings::default()
        };
        let us = figure_plot("3", &CarParameters::PAPER, &s, Units::Us).unwrap();
        let si = figure_plot("3", &CarParameters::PAPER, &s, Units::Si).unwrap();
        assert!(us.y_label.contains("g per ft") && si.y_label.contains("g per m"));
        let (a, b) = (us.series[0].y[100].unwrap(), si.series[0].y[100].unwrap());
        assert!((b * crate::units::M_PER_FT - a).abs() < 1e-12);
        let csv = plot_csv(&us);
        assert_eq!(csv.lines().count(), 1 + us.series[0].x.len());
        assert!(csv.starts_with("\"frequency (Hz)\",\"car end [acceleration"));
        assert!(figure_plot("13", &CarParameters::PAPER, &s, Units::Us).is_err());
    }

    #[test]
    fn every_figure_is_laid_out_under_its_catalogue_row() {
        let s = FigureSettings {
            points: 21,
            draft: true,
            ..FigureSettings::default()
        };
        let plots = all_plots(&CarParameters::PAPER, &s, Units::Si).unwrap();
        assert_eq!(plots.len(), FigureId::ALL.len());
        for (plot, id) in plots.iter().zip(FigureId::ALL) {
            assert_eq!(plot.id, id);
            assert_eq!(plot.title, id.spec().title);
            assert_eq!(
                plot.current_x.is_some(),
                id.spec().sweep.is_some() || matches!(id, FigureId::Fig14),
                "{id}"
            );
        }
        let e = plot_figure(FigureId::Front, &CarParameters::PAPER, &s, Units::Us).unwrap_err();
        assert!(
            e.field == "figure" && e.message.contains("design search"),
            "{e:?}"
        );
        let e = figure_plot("front", &CarParameters::PAPER, &s, Units::Us).unwrap_err();
        assert!(e.message.starts_with("no figure \"front\""), "{e:?}");
    }

    #[test]
    fn csv_writes_one_table_per_x_grid() {
        // Fig. 7 with a measured spectrum: the library curves on the figure's grid, the
        // measured band on the measurement's own ν.
        let m = MeasuredSpectrum {
            nu_cycles_per_m: vec![0.01, 0.1, 1.0, 10.0],
            psd_m2_per_cycle_per_m: vec![1e-2, 1e-4, 1e-6, 1e-8],
            n: 2.0,
            dof: vec![20.0; 4],
            k: 1e-6,
            peaks: vec![],
        };
        let s = FigureSettings {
            points: 21,
            spectrum: RandomInput::Track(TrackInput {
                spectrum: TrackSpectrum::Measured(std::sync::Arc::new(m)),
                speed_mph: 110.0,
            }),
            ..FigureSettings::default()
        };
        let plot = figure_plot("7", &CarParameters::PAPER, &s, Units::Si).unwrap();
        let csv = plot_csv(&plot);
        let tables: Vec<&str> = csv.split("\n\n").collect();
        assert_eq!(tables.len(), 2, "{csv}");
        assert_eq!(tables[0].lines().count(), 1 + 21);
        // The measured values inside the figure's range (1e-3 … 1 cycle/ft, up to 3.3 cycles/m).
        let band: Vec<&str> = tables[1].lines().collect();
        assert_eq!(band.len(), 1 + 3, "{}", tables[1]);
        assert!((band[1].split(',').next().unwrap().parse::<f64>().unwrap() - 0.01).abs() < 1e-12);
    }
}
