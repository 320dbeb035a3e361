//! The paper's Figures 3–11: each figure's data turned into a [`Plot`] (named series, markers,
//! axes with units), and one drawing routine for every plot, generic over plotters' backends,
//! so that the same code draws on a canvas in the page and to SVG natively or in wasm. The
//! plot's series are also what the page reads out on hover and exports as CSV.

use crate::analysis::rms_acceleration;
use crate::analysis::{
    comfort_reaction, sperling_from_weighted_ms, sperling_scale, sperling_weighting,
    weighted_rms_m_s2, wk_weighting,
};
use crate::car::Response;
use crate::car::{CarParameters, Location, Parameter};
use crate::design::Criterion;
use crate::design::{FrontPoint, ParetoFront};
use crate::error::InputError;
use crate::excitation::{Input, RandomInput};
use crate::excitation::{MeasuredSpectrum, TrackInput, TrackSpectrum};
use crate::numeric::lin_space;
use crate::numeric::Minimum1d;
use crate::study::{
    comfort_speed_sweep, figure_sweep, input_spectra, peak_sweep, rms_sweep, roughness_curves,
    seat_curve, speed_sweep, transfer_curves, FigureSettings, PeakSweep, RmsSweep, SeatCurve,
    Sweep, PAPER_SPEEDS_MPH, SPEED_RANGE_MPH,
};
use crate::units::{Quantity, Units, M_PER_FT, M_S2_PER_G};
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::{Deserialize, Serialize};
use std::ops::Range;

/// The figures of the paper, by number.
pub const FIGURE_IDS: [&str; 14] = [
    "3", "4", "5", "6", "7", "8", "9", "10a", "10b", "11", "12", "13a", "13b", "14",
];

/// Line colours of the paper's three locations: end, centre, transformer.
const LOCATION_COLOURS: [[u8; 3]; 3] = [[200, 60, 30], [30, 90, 200], [40, 140, 60]];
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
/// The named family, not the string "sans-serif": parsing a name lower-cases it, which links
/// Unicode case tables into the wasm.
const FONT: FontFamily = FontFamily::SansSerif;

/// One named curve; `None` leaves a gap (a peak that does not exist there, or is unbounded).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Series {
    pub name: String,
    pub colour: [u8; 3],
    /// Line width in pixels at a 640-pixel-wide figure.
    pub width: f64,
    /// A thin peak curve drawn under its maximum function.
    pub faint: bool,
    pub x: Vec<f64>,
    pub y: Vec<Option<f64>>,
}

/// A point marked on a plot (a minimiser).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Marker {
    pub label: String,
    pub colour: [u8; 3],
    pub x: f64,
    pub y: f64,
}

/// Everything one figure shows, in display units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Plot {
    pub id: String,
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    /// Both axes logarithmic (the spectra of Figs. 7–8); otherwise both linear.
    pub log_axes: bool,
    pub series: Vec<Series>,
    pub markers: Vec<Marker>,
    /// The current value of the swept parameter, drawn as a dashed line.
    pub current_x: Option<f64>,
    /// A text alternative: what the figure shows and its main values.
    pub description: String,
    /// When set, a top axis labelled with 1/x under this title (wavelength over spatial
    /// frequency, Fig. 7).
    pub reciprocal_x_label: Option<String>,
}

/// Where a plot landed on its drawing area, for mapping the pointer to data coordinates.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Frame {
    /// Plotting area in pixels: left, top, right, bottom.
    pub area_px: [i32; 4],
    pub x_range: [f64; 2],
    pub y_range: [f64; 2],
    pub log_axes: bool,
}

/// A drawing failure, as text.
pub type FigureError = String;

fn err<E: std::fmt::Display>(e: E) -> FigureError {
    e.to_string()
}

/// The title of each figure.
pub fn figure_title(id: &str) -> Option<&'static str> {
    Some(match id {
        "3" => "Fig. 3  Acceleration transfer functions",
        "4" => "Fig. 4  Peaks vs transformer frequency (sine input)",
        "5" => "Fig. 5  Peaks vs transformer damping (sine input)",
        "6" => "Fig. 6  Peaks vs car damping (sine input)",
        "7" => "Fig. 7  Track roughness spectra",
        "8" => "Fig. 8  Input spectra in time",
        "9" => "Fig. 9  Peak output spectral density vs car damping (random input)",
        "10a" => "Fig. 10a  rms acceleration vs transformer frequency",
        "10b" => "Fig. 10b  rms acceleration vs transformer damping",
        "11" => "Fig. 11  rms acceleration vs car damping",
        "12" => "Fig. 12  rms acceleration vs train speed",
        "13a" => "Fig. 13a  rms and ISO 2631 weighted acceleration along the car",
        "13b" => "Fig. 13b  Sperling ride index along the car",
        "14" => "Fig. 14  Ride comfort a_w vs train speed",
        _ => return None,
    })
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

/// Computes figure `id` for the car `p` and lays it out in `units`.
pub fn figure_plot(
    id: &str,
    p: &CarParameters,
    s: &FigureSettings,
    units: Units,
) -> Result<Plot, InputError> {
    p.validate()?;
    s.validate()?;
    let title = figure_title(id)
        .ok_or_else(|| {
            InputError::new(
                "figure",
                format!(
                    "no figure {id:?}; the figures are {}",
                    FIGURE_IDS.join(", ")
                ),
            )
        })?
        .to_string();
    let locs = &Location::PAPER;
    let sweep = |fig: &str| Sweep {
        refine_minimum: !s.draft,
        ..figure_sweep(fig, s.points).expect("a sweep figure")
    };
    let plot = match id {
        "3" => {
            // 1,501 frequencies at the default 201 sweep values, fewer for a draft.
            let d = transfer_curves(p, s.peak_band, (s.points * 15 / 2).clamp(301, 1501));
            let k = units.factor(Quantity::TransferFunction);
            let series = [
                ("car end", &d.end),
                ("car centre", &d.centre),
                ("transformer", &d.transformer),
            ]
            .into_iter()
            .enumerate()
            .map(|(i, (name, y))| Series {
                name: name.into(),
                colour: LOCATION_COLOURS[i],
                width: 2.0,
                faint: false,
                x: d.f_hz.clone(),
                y: scaled(y, k),
            })
            .collect();
            let description = format!(
                "Acceleration per unit track displacement against frequency, {}–{} Hz, at the car end, car centre and transformer.",
                s.peak_band.lo_hz, s.peak_band.hi_hz
            );
            Plot {
                id: id.into(),
                title,
                x_label: axis("frequency", units, Quantity::Frequency),
                y_label: axis(
                    "acceleration / track displacement",
                    units,
                    Quantity::TransferFunction,
                ),
                log_axes: false,
                series,
                markers: vec![],
                current_x: None,
                description,
                reciprocal_x_label: None,
            }
        }
        "4" | "5" | "6" | "9" => {
            let input = if id == "9" {
                Input::Random(s.spectrum.clone())
            } else {
                Input::Sine
            };
            let d = peak_sweep(p, &input, s.peak_band, &sweep(id), locs);
            peak_plot(id, title, &d, p, units)
        }
        "7" => {
            let d = roughness_curves(&s.spectrum, s.points);
            let (kx, ky) = (
                units.factor(Quantity::SpatialFrequency),
                units.factor(Quantity::RoughnessPsd),
            );
            let x: Vec<f64> = d.nu_cycles_per_ft.iter().map(|v| v * kx).collect();
            let mut series = spectrum_series(&d.curves, d.chosen, &x, ky);
            let mut markers = vec![];
            let mut description_extra = String::new();
            if let RandomInput::Track(TrackInput {
                spectrum: TrackSpectrum::Measured(m),
                ..
            }) = &s.spectrum
            {
                let range = [x[0], x[x.len() - 1]];
                measured_overlay(m, units, range, &mut series, &mut markers);
                description_extra = format!(
                    " The measured spectrum is Welch's estimate smoothed to {} values, with its 95 % band and its fit K·ν^−n (n = {:.2}, also its slope beyond the measured range){}.",
                    m.nu_cycles_per_m.len(),
                    m.n,
                    if m.peaks.is_empty() { String::new() } else { format!("; spectral peaks marked at λ = {}", m.peaks.iter().map(|p| format!("{:.1} m", 1.0 / p[0])).collect::<Vec<_>>().join(", ")) }
                );
            }
            let wl = units.symbol(Quantity::Length);
            let (y_label, description) = match &s.spectrum {
                RandomInput::Paper(_) => (
                    axis("roughness PSD, relative", units, Quantity::RoughnessPsd),
                    "Roughness spectral density against spatial frequency for slopes n from 2.0 to 4.1 (the range of measured surfaces) and the paper's two inputs, 2.07 and 2.64, all through one point.".to_string(),
                ),
                RandomInput::Track(t) => (
                    axis("roughness PSD φ_x", units, Quantity::RoughnessPsd),
                    format!(
                        "Vertical track roughness spectral density (one-sided) against spatial frequency: the US FRA classes 1–6 and the ERRI B176 low and high levels at their published levels, and the chosen {} in bold.{description_extra}",
                        t.spectrum.label()
                    ),
                ),
            };
            Plot {
                id: id.into(),
                title,
                x_label: format!(
                    "spatial frequency ν ({})",
                    units.symbol(Quantity::SpatialFrequency)
                ),
                y_label,
                log_axes: true,
                series,
                markers,
                current_x: None,
                description,
                reciprocal_x_label: Some(format!("wavelength 1/ν ({wl})")),
            }
        }
        "8" => {
            let d = input_spectra(&s.spectrum, s.peak_band, s.points, |v| speed_text(v, units));
            let k = units.factor(Quantity::DisplacementPsd);
            let series = spectrum_series(&d.curves, Some(d.chosen), &d.f_hz, k);
            let (what, description) = match &s.spectrum {
                RandomInput::Paper(_) => ("displacement PSD φ, K = 1", "Random inputs φ(f) = K f^−n against frequency: the paper's high estimate n = 2.07 and middle estimate n = 2.64, and the chosen slope when it differs.".to_string()),
                RandomInput::Track(t) => ("displacement PSD φ_t", format!(
                    "The chosen track as the wheels feel it in time, φ_t(f) = φ_x(f/V)/V, at {}, and at the paper's {} and {} for comparison: a faster train moves the roughness to higher frequencies and raises its level.",
                    speed_text(t.speed_mph, units),
                    speed_text(PAPER_SPEEDS_MPH[0], units),
                    speed_text(PAPER_SPEEDS_MPH[1], units)
                )),
            };
            Plot {
                id: id.into(),
                title,
                x_label: axis("frequency", units, Quantity::Frequency),
                y_label: axis(what, units, Quantity::DisplacementPsd),
                log_axes: true,
                series,
                markers: vec![],
                current_x: None,
                description,
                reciprocal_x_label: None,
            }
        }
        "12" => speed_plot(id, title, p, s, units),
        "13a" | "13b" => seat_plot(id, title, p, s, units)?,
        "14" => comfort_speed_plot(id, title, p, s, units),
        _ => {
            let d = rms_sweep(p, &s.spectrum, s.rms_band, &sweep(id), locs);
            rms_plot(id, title, &d, p, units)
        }
    };
    Ok(plot)
}

/// A location's minimiser: its marker (unless unbounded) and a sentence for the description.
fn minimiser(
    l: Location,
    m: &Minimum1d,
    k: f64,
    colour: [u8; 3],
    key: &str,
) -> (Option<Marker>, String) {
    let marker = m.value.map(|v| Marker {
        label: format!("{} minimum", location_name(l)),
        colour,
        x: m.x,
        y: v * k,
    });
    let text = format!(
        "{}: minimum {} at {key} = {:.4}",
        location_name(l),
        fmt(m.value.map(|v| v * k)),
        m.x
    );
    (marker, text)
}

fn peak_plot(id: &str, title: String, d: &PeakSweep, p: &CarParameters, units: Units) -> Plot {
    let (q, what) = match &d.input {
        Input::Sine => (
            Quantity::TransferFunction,
            "peak acceleration / track displacement",
        ),
        Input::Random(r) if r.is_absolute() => {
            (Quantity::OutputPsd, "peak output spectral density")
        }
        Input::Random(_) => (Quantity::OutputPsdPerK, "peak output spectral density"),
    };
    let k = units.factor(q);
    let mut series = Vec::new();
    let mut markers = Vec::new();
    let mut summary = Vec::new();
    for (i, l) in d.locations.iter().enumerate() {
        let colour = LOCATION_COLOURS[i % 3];
        for c in l.curves.iter().filter(|c| !c.at_band_edge) {
            series.push(Series {
                name: format!(
                    "{} peak near {:.1} Hz",
                    location_name(l.location),
                    c.near_hz
                ),
                colour,
                width: 1.0,
                faint: true,
                x: d.values.clone(),
                y: c.value.iter().map(|v| v.map(|v| v * k)).collect(),
            });
        }
        series.push(Series {
            name: format!("{} maximum function", location_name(l.location)),
            colour,
            width: 3.0,
            faint: false,
            x: d.values.clone(),
            y: l.maximum.iter().map(|v| v.map(|v| v * k)).collect(),
        });
        let (marker, text) = minimiser(l.location, &l.minimum, k, colour, d.sweep.parameter.key());
        markers.extend(marker);
        summary.push(text);
    }
    Plot {
        id: id.into(),
        title,
        x_label: parameter_axis(d.sweep.parameter, units),
        y_label: axis(what, units, q),
        log_axes: false,
        series,
        markers,
        current_x: Some(d.sweep.parameter.get(p)),
        description: format!(
            "Every peak of the response (thin) and the maximum function (thick) at the car end, centre and transformer against {}. {}.",
            d.sweep.parameter.label(),
            summary.join("; ")
        ),
        reciprocal_x_label: None,
    }
}

/// The rms quantity of a random input: absolute, or per unit K^½ for the paper's.
fn rms_quantity(r: &RandomInput) -> Quantity {
    if r.is_absolute() {
        Quantity::Rms
    } else {
        Quantity::RmsPerRootK
    }
}

/// Figure 12: rms acceleration against train speed at the three locations, for the chosen
/// track (or, for the paper's K f^(−n), the spatial K ν^(−n) with the same K and n).
fn speed_plot(
    id: &str,
    title: String,
    p: &CarParameters,
    s: &FigureSettings,
    units: Units,
) -> Plot {
    let track = s.speed_track();
    // A smooth curve needs fewer speeds than a sweep has values (each is three rms integrals).
    let count = (s.points / 3).max(11);
    let speeds = lin_space(SPEED_RANGE_MPH[0], SPEED_RANGE_MPH[1], count);
    let d = speed_sweep(p, &track, s.rms_band, &speeds, &Location::PAPER);
    let absolute = s.spectrum.is_absolute();
    let q = if absolute {
        Quantity::Rms
    } else {
        Quantity::RmsPerRootK
    };
    let (kx, ky) = (units.factor(Quantity::Speed), units.factor(q));
    let x: Vec<f64> = d.speeds_mph.iter().map(|v| v * kx).collect();
    let current = match &s.spectrum {
        RandomInput::Track(t) => Some(t.speed_mph),
        RandomInput::Paper(_) => None,
    };
    let series = d
        .rms_g
        .iter()
        .enumerate()
        .map(|(i, (l, v))| Series {
            name: location_name(*l),
            colour: LOCATION_COLOURS[i % 3],
            width: 2.5,
            faint: false,
            x: x.clone(),
            y: v.iter().map(|v| v.map(|v| v * ky)).collect(),
        })
        .collect();
    let at_speed = rms_acceleration(&Response::new(p), &s.spectrum, s.rms_band, &Location::PAPER);
    let summary: Vec<String> = Location::PAPER
        .iter()
        .zip(&at_speed)
        .map(|(l, a)| {
            format!(
                "{} {} {}",
                location_name(*l),
                fmt(a.rms_g.map(|v| v * ky)),
                units.symbol(q)
            )
        })
        .collect();
    let speed_unit = units.symbol(Quantity::Speed);
    let head = match &s.spectrum {
        RandomInput::Track(t) => format!(
            "rms acceleration over {}–{} Hz at the car end, centre and transformer against train speed on {}. At {} {speed_unit}: {}.",
            s.rms_band.lo_hz, s.rms_band.hi_hz, t.spectrum.label(), fmt_tick(t.speed_mph * kx), summary.join(", ")
        ),
        RandomInput::Paper(_) => format!(
            "rms acceleration over {}–{} Hz per unit K^½ against train speed for the spatial roughness K·ν^−n with the chosen n; choose a track spectrum for absolute values.",
            s.rms_band.lo_hz, s.rms_band.hi_hz
        ),
    };
    Plot {
        id: id.into(),
        title,
        x_label: axis("train speed V", units, Quantity::Speed),
        y_label: axis("rms acceleration", units, q),
        log_axes: false,
        series,
        markers: vec![],
        current_x: current.map(|v| v * kx),
        description: head,
        reciprocal_x_label: None,
    }
}

/// The comfort figures' input named for a description, with why it was chosen.
fn comfort_input_text(s: &FigureSettings, units: Units) -> String {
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

/// Figs. 13a (rms and a_w) and 13b (W_z) along the car, the paper's three locations marked
/// (the transformer's value at its place under the centre).
fn seat_plot(
    id: &str,
    title: String,
    p: &CarParameters,
    s: &FigureSettings,
    units: Units,
) -> Result<Plot, InputError> {
    let input = RandomInput::Track(s.comfort_input());
    // An odd count puts a seat at the centre, x = L/2.
    let points = (s.points / 2).clamp(21, 201) | 1;
    let curve = |w: &dyn Fn(f64) -> f64| {
        seat_curve(p, &input, s.rms_band, points, w).ok_or_else(|| {
            InputError::new(
                "figure",
                "the response is unbounded (an undamped resonance in the rms band): no comfort values",
            )
        })
    };
    let kx = units.factor(Quantity::Length);
    let ka = units.factor(Quantity::Rms);
    let at = format!(
        "{} over {}–{} Hz",
        comfort_input_text(s, units),
        s.rms_band.lo_hz,
        s.rms_band.hi_hz
    );
    // The paper's three locations: the end, the centre and the transformer under it.
    let marked = |c: &SeatCurve, to: &dyn Fn(f64) -> f64| {
        let half = 0.5 * p.length_ft * kx;
        let centre = c.mean_square_g2.len() / 2;
        [
            ("car end", 0.0, c.mean_square_g2[0]),
            ("car centre", half, c.mean_square_g2[centre]),
            ("transformer", half, c.transformer_g2),
        ]
        .into_iter()
        .zip(LOCATION_COLOURS)
        .map(|((label, x, ms), colour)| Marker {
            label: label.into(),
            colour,
            x,
            y: to(ms),
        })
        .collect::<Vec<_>>()
    };
    let series = |name: &str, colour: [u8; 3], c: &SeatCurve, to: &dyn Fn(f64) -> f64| Series {
        name: name.into(),
        colour,
        width: 2.5,
        faint: false,
        x: c.x_ft.iter().map(|v| v * kx).collect(),
        y: c.mean_square_g2.iter().map(|&v| Some(to(v))).collect(),
    };
    let (y_label, series, markers, description) = if id == "13a" {
        let rms = curve(&|_| 1.0)?;
        let aw = curve(&wk_weighting)?;
        let display = |g2: f64| g2.sqrt() * ka;
        let markers = marked(&aw, &display);
        let said: Vec<String> = marked(&aw, &|g2| g2.sqrt() * M_S2_PER_G)
            .iter()
            .map(|m| {
                format!(
                    "{} {} m/s² ({})",
                    m.label,
                    fmt_tick(m.y),
                    comfort_reaction(m.y)
                )
            })
            .collect();
        (
            axis("acceleration", units, Quantity::Rms),
            vec![
                series("rms acceleration", PALETTE[0], &rms, &display),
                series("ISO 2631-1 a_w (W_k)", PALETTE[4], &aw, &display),
            ],
            markers,
            format!(
                "rms acceleration and the ISO 2631-1 frequency-weighted a_w (W_k; dots: a_w at the paper's three locations) at every seat along the car, {at}. a_w: {}.",
                said.join(", ")
            ),
        )
    } else {
        let wz = curve(&sperling_weighting)?;
        let to_wz = |g2: f64| sperling_from_weighted_ms(g2 * M_S2_PER_G * M_S2_PER_G);
        let markers = marked(&wz, &to_wz);
        let said: Vec<String> = markers
            .iter()
            .map(|m| format!("{} {} ({})", m.label, fmt_tick(m.y), sperling_scale(m.y)))
            .collect();
        (
            "Sperling ride index W_z".into(),
            vec![series("W_z", PALETTE[5], &wz, &to_wz)],
            markers,
            format!(
                "Sperling's ride index W_z (vertical weighting) at every seat along the car, {at}: {}.",
                said.join(", ")
            ),
        )
    };
    Ok(Plot {
        id: id.into(),
        title,
        x_label: axis("position along the car x", units, Quantity::Length),
        y_label,
        log_axes: false,
        series,
        markers,
        current_x: None,
        description,
        reciprocal_x_label: None,
    })
}

/// How a criterion's values are shown: its axis label and the factor from the core's units
/// (g/ft, g²/Hz, g, m/s² for a_w, none for W_z) to the display units.
pub fn criterion_axis(criterion: Criterion, input: &Input, units: Units) -> (String, f64) {
    let absolute = matches!(input, Input::Random(r) if r.is_absolute());
    let (what, q, k) = match (criterion, input) {
        (Criterion::Peak, Input::Sine) => (
            "largest peak of the transfer function",
            Quantity::TransferFunction,
            1.0,
        ),
        (Criterion::Peak, _) if absolute => {
            ("largest peak of the output PSD", Quantity::OutputPsd, 1.0)
        }
        (Criterion::Peak, _) => (
            "largest peak of the output PSD",
            Quantity::OutputPsdPerK,
            1.0,
        ),
        (Criterion::Rms, _) if absolute => ("rms acceleration", Quantity::Rms, 1.0),
        (Criterion::Rms, _) => ("rms acceleration", Quantity::RmsPerRootK, 1.0),
        (Criterion::Aw, _) => ("a_w", Quantity::Rms, 1.0 / M_S2_PER_G),
        (Criterion::Wz, _) => return ("W_z".into(), 1.0),
    };
    (axis(what, units, q), k * units.factor(q))
}

/// The centre-versus-end Pareto front of a criterion, with the paper's n_s-only compromise,
/// its three choices, and the current car marked.
pub fn front_plot(front: &ParetoFront, units: Units) -> Plot {
    let (label, k) = criterion_axis(front.objective.criterion, &front.objective.input, units);
    let xy = |ps: &[FrontPoint]| -> (Vec<f64>, Vec<Option<f64>>) {
        (
            ps.iter().map(|p| p.centre * k).collect(),
            ps.iter()
                .map(|p| (p.end.is_finite()).then_some(p.end * k))
                .collect(),
        )
    };
    let (fx, fy) = xy(&front.points);
    let (px, py) = xy(&front.paper_curve);
    let free: Vec<&str> = front.free.iter().map(|p| p.key()).collect();
    // The current car first, so that a paper choice it coincides with is drawn over it; a car
    // with an unbounded response has no place on the plot.
    let markers: Vec<Marker> = std::iter::once(Marker {
        label: "current car".into(),
        colour: PALETTE[4],
        x: front.current.centre * k,
        y: front.current.end * k,
    })
    .chain(
        front
            .paper_choices
            .iter()
            .zip(["paper: centre", "paper: compromise", "paper: end"])
            .map(|(p, what)| Marker {
                label: format!("{what} (n_s = {})", p.car.ns),
                colour: [20, 20, 20],
                x: p.centre * k,
                y: p.end * k,
            }),
    )
    .filter(|m| m.x.is_finite() && m.y.is_finite())
    .collect();
    let ends = [front.points.first(), front.points.last()];
    let describe = |p: Option<&FrontPoint>| {
        p.map_or(String::new(), |p| {
            format!(
                "f_g {} Hz, n_g {}, n_s {} (centre {}, end {})",
                fmt_tick(p.car.fg_hz),
                fmt_tick(p.car.ng),
                fmt_tick(p.car.ns),
                fmt(Some(p.centre * k)),
                fmt(Some(p.end * k))
            )
        })
    };
    let description = format!(
        "{} designs that trade the car centre against the car end on {} (varying {}), none better than another at both. From the centre's optimum, {}, to the end's, {}. The grey curve is the paper's car (f_g 4.65 Hz, n_g 0.18) with n_s alone varied from 0.045 to 0.135; black dots mark its choices n_s = 0.114, 0.085 and 0.057, the purple dot the current car.",
        front.points.len(),
        front.objective.criterion.name(),
        free.join(", "),
        describe(ends[0]),
        describe(ends[1])
    );
    Plot {
        id: "front".into(),
        title: format!(
            "Pareto front: car centre vs car end ({})",
            front.objective.criterion.name()
        ),
        x_label: format!("car centre: {label}"),
        y_label: format!("car end: {label}"),
        log_axes: false,
        series: vec![
            Series {
                name: "Pareto front".into(),
                colour: PALETTE[2],
                width: 2.5,
                faint: false,
                x: fx,
                y: fy,
            },
            Series {
                name: "paper's car, n_s varied".into(),
                colour: PALETTE[0],
                width: 1.5,
                faint: false,
                x: px,
                y: py,
            },
        ],
        markers,
        current_x: None,
        description,
        reciprocal_x_label: None,
    }
}

/// ISO 2631-1 Annex C's first comfort boundaries, m/s², drawn on Fig. 14 when in range.
const COMFORT_LINES_M_S2: [f64; 3] = [0.315, 0.63, 1.0];

/// Fig. 14: a_w at the car end and centre against train speed on the comfort input's track,
/// for the current car and, when there is one, the optimised car.
fn comfort_speed_plot(
    id: &str,
    title: String,
    p: &CarParameters,
    s: &FigureSettings,
    units: Units,
) -> Plot {
    let input = s.comfort_input();
    // a_w is smooth in the speed: a curve needs few speeds (each is an integral per car).
    let count = (s.points / 8).max(11);
    let speeds = lin_space(SPEED_RANGE_MPH[0], SPEED_RANGE_MPH[1], count);
    let (kx, ka) = (units.factor(Quantity::Speed), units.factor(Quantity::Rms));
    let x: Vec<f64> = speeds.iter().map(|v| v * kx).collect();
    let locations = [Location::End, Location::Centre];
    let to_display = |v: &Option<f64>| v.map(|v| v / M_S2_PER_G * ka);
    let mut series = Vec::new();
    let mut cars = vec![(
        "current",
        *p,
        2.5,
        [LOCATION_COLOURS[0], LOCATION_COLOURS[1]],
    )];
    if let Some(o) = s.optimum {
        cars.push(("optimised", o, 2.0, [[120, 30, 10], [10, 40, 120]]));
    }
    let mut top = 0.0f64;
    for (what, car, width, colours) in &cars {
        let d = comfort_speed_sweep(car, &input.spectrum, s.rms_band, &speeds, &locations);
        for (i, v) in d.iter().enumerate() {
            let y: Vec<Option<f64>> = v.iter().map(to_display).collect();
            top = y.iter().flatten().fold(top, |a, b| a.max(*b));
            series.push(Series {
                name: format!("{}, {what}", location_name(locations[i])),
                colour: colours[i],
                width: *width,
                faint: false,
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
                colour: [150, 150, 150],
                width: 1.0,
                faint: false,
                x: vec![x[0], x[x.len() - 1]],
                y: vec![Some(y), Some(y)],
            });
        }
    }
    let at_speed = |car: &CarParameters| {
        let v = weighted_rms_m_s2(
            &Response::new(car),
            &RandomInput::Track(input.clone()),
            s.rms_band,
            &locations,
        );
        let one = |a: Option<f64>| {
            a.map_or("unbounded".to_string(), |a| {
                format!("{} m/s² ({})", fmt_tick(a), comfort_reaction(a))
            })
        };
        format!("end {}, centre {}", one(v[0]), one(v[1]))
    };
    let mut description = format!(
        "ISO 2631-1 weighted acceleration a_w at the car end and centre against train speed on {} over {}–{} Hz. At {}: current car {}",
        input.spectrum.label(),
        s.rms_band.lo_hz,
        s.rms_band.hi_hz,
        speed_text(input.speed_mph, units),
        at_speed(p)
    );
    match &s.optimum {
        Some(o) => description += &format!("; optimised car {}.", at_speed(o)),
        None => description += ". Run the joint optimisation to compare the optimised car.",
    }
    Plot {
        id: id.into(),
        title,
        x_label: axis("train speed V", units, Quantity::Speed),
        y_label: axis("weighted acceleration a_w", units, Quantity::Rms),
        log_axes: false,
        series,
        markers: vec![],
        current_x: Some(input.speed_mph * kx),
        description,
        reciprocal_x_label: None,
    }
}

/// On Fig. 7, a measured spectrum's 95 % band and fit over its own range within the figure's
/// (`nu_range` in display units), and its peaks.
fn measured_overlay(
    m: &MeasuredSpectrum,
    units: Units,
    nu_range: [f64; 2],
    series: &mut Vec<Series>,
    markers: &mut Vec<Marker>,
) {
    // The measured table is in cycles/m and m²/(cycle/m): into the display units.
    let kx = units.factor(Quantity::SpatialFrequency) * M_PER_FT;
    let ky = units.factor(Quantity::RoughnessPsd) / M_PER_FT.powi(3);
    let inside = |nu: f64| (nu_range[0]..=nu_range[1]).contains(&(nu * kx));
    let keep: Vec<usize> = (0..m.nu_cycles_per_m.len())
        .filter(|&i| inside(m.nu_cycles_per_m[i]))
        .collect();
    let x: Vec<f64> = keep.iter().map(|&i| m.nu_cycles_per_m[i] * kx).collect();
    let full_band = m.confidence_band();
    let band: Vec<[f64; 2]> = if full_band.is_empty() {
        vec![]
    } else {
        keep.iter().map(|&i| full_band[i]).collect()
    };
    for (i, name) in ["95 % band, lower", "95 % band, upper"]
        .into_iter()
        .enumerate()
    {
        if band.is_empty() {
            break;
        }
        series.push(Series {
            name: name.into(),
            colour: [120, 120, 120],
            width: 1.0,
            faint: true,
            x: x.clone(),
            y: band.iter().map(|b| Some(b[i] * ky)).collect(),
        });
    }
    if m.k > 0.0 {
        series.push(Series {
            name: format!("fit K·ν^−n, n = {:.2}", m.n),
            colour: [0, 0, 0],
            width: 1.0,
            faint: true,
            x: x.clone(),
            y: keep
                .iter()
                .map(|&i| Some(m.k * m.nu_cycles_per_m[i].powf(-m.n) * ky))
                .collect(),
        });
    }
    let wl = units.symbol(Quantity::Length);
    markers.extend(
        m.peaks
            .iter()
            .filter(|p| inside(p[0]))
            .map(|&[nu, psd]| Marker {
                label: format!("peak at λ = {:.1} {wl}", 1.0 / (nu * kx)),
                colour: [150, 60, 170],
                x: nu * kx,
                y: psd * ky,
            }),
    );
}

/// Named spectra as series: the chosen one bold and black, the others thin.
fn spectrum_series(
    curves: &[(String, Vec<f64>)],
    chosen: Option<usize>,
    x: &[f64],
    k: f64,
) -> Vec<Series> {
    curves
        .iter()
        .enumerate()
        .map(|(i, (name, y))| Series {
            name: name.clone(),
            colour: match chosen {
                Some(c) if c == i => PALETTE[PALETTE.len() - 1],
                _ => PALETTE[i % (PALETTE.len() - 1)],
            },
            width: if chosen == Some(i) || chosen.is_none() {
                2.5
            } else {
                1.2
            },
            faint: false,
            x: x.to_vec(),
            y: scaled(y, k),
        })
        .collect()
}

fn rms_plot(id: &str, title: String, d: &RmsSweep, p: &CarParameters, units: Units) -> Plot {
    let q = rms_quantity(&d.spectrum);
    let k = units.factor(q);
    let mut series = Vec::new();
    let mut markers = Vec::new();
    let mut summary = Vec::new();
    for (i, l) in d.locations.iter().enumerate() {
        let colour = LOCATION_COLOURS[i % 3];
        series.push(Series {
            name: location_name(l.location),
            colour,
            width: 2.5,
            faint: false,
            x: d.values.clone(),
            y: l.rms_g.iter().map(|v| v.map(|v| v * k)).collect(),
        });
        let (marker, text) = minimiser(l.location, &l.minimum, k, colour, d.sweep.parameter.key());
        markers.extend(marker);
        summary.push(text);
    }
    Plot {
        id: id.into(),
        title,
        x_label: parameter_axis(d.sweep.parameter, units),
        y_label: axis("rms acceleration", units, q),
        log_axes: false,
        series,
        markers,
        current_x: Some(d.sweep.parameter.get(p)),
        description: format!(
            "rms acceleration over {}–{} Hz for random input {} at the car end, centre and transformer against {}. {}.",
            d.band.lo_hz,
            d.band.hi_hz,
            random_label(&d.spectrum, units),
            d.sweep.parameter.label(),
            summary.join("; ")
        ),
        reciprocal_x_label: None,
    }
}

fn data_range(values: impl Iterator<Item = f64>, log: bool) -> Range<f64> {
    let (lo, hi) = values
        .filter(|v| v.is_finite() && (!log || *v > 0.0))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
            (l.min(v), h.max(v))
        });
    match (lo.is_finite() && hi > lo, log) {
        (true, true) => lo..hi,
        (true, false) => lo..hi,
        (false, true) => 1e-3..1.0,
        (false, false) => 0.0..1.0,
    }
}

/// A tick value rounded to a thousandth (wavelengths of 1 ft and up on Fig. 7).
fn fmt_tick(v: f64) -> String {
    format!("{}", (v * 1e3).round() / 1e3)
        .trim_end_matches(".0")
        .to_string()
}

fn rgb(c: [u8; 3]) -> RGBColor {
    RGBColor(c[0], c[1], c[2])
}

/// Contiguous runs of defined points, each drawn as its own line.
fn segments(xs: &[f64], ys: &[Option<f64>], log_y: bool) -> Vec<Vec<(f64, f64)>> {
    let mut out = vec![Vec::new()];
    for (&x, y) in xs.iter().zip(ys) {
        match y {
            Some(v) if v.is_finite() && (!log_y || *v > 0.0) => {
                out.last_mut().expect("non-empty").push((x, *v))
            }
            _ if out.last().is_some_and(|s| !s.is_empty()) => out.push(Vec::new()),
            _ => {}
        }
    }
    out.retain(|s| !s.is_empty());
    out
}

/// Draws `plot` on `root` and tells where its plotting area landed.
pub fn draw_plot<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    plot: &Plot,
) -> Result<Frame, FigureError> {
    root.fill(&WHITE).map_err(err)?;
    let (w, _) = root.dim_in_pixel();
    let scale = (w as f64 / 640.0).clamp(0.5, 4.0);
    let px = |v: f64| (v * scale).round().max(1.0) as u32;
    let area = root.titled(&plot.title, (FONT, px(16.0))).map_err(err)?;
    let x = data_range(
        plot.series.iter().flat_map(|s| s.x.iter().copied()),
        plot.log_axes,
    );
    let y_values = plot
        .series
        .iter()
        .flat_map(|s| s.y.iter().flatten().copied());
    let mut y = data_range(
        y_values.chain(plot.markers.iter().map(|m| m.y)),
        plot.log_axes,
    );
    if !plot.log_axes {
        // Near zero damping a peak grows without bound: keep the minima readable by showing up
        // to three times the highest marked minimum (curves above are clipped).
        let marked = plot.markers.iter().map(|m| m.y).fold(0.0, f64::max);
        let top = if marked > 0.0 {
            y.end.min(3.0 * marked)
        } else {
            y.end
        };
        let bottom = y.start.min(0.0);
        y = bottom..top + 0.06 * (top - bottom);
    }
    let frame = Frame {
        area_px: [0; 4],
        x_range: [x.start, x.end],
        y_range: [y.start, y.end],
        log_axes: plot.log_axes,
    };
    let mut builder = ChartBuilder::on(&area);
    if plot.reciprocal_x_label.is_some() {
        builder.top_x_label_area_size(px(40.0));
    }
    builder
        .margin(px(10.0))
        .x_label_area_size(px(40.0))
        .y_label_area_size(px(if plot.log_axes { 66.0 } else { 58.0 }));
    let label_style = (FONT, px(12.0));
    macro_rules! draw_on {
        ($chart:expr) => {{
            let mut chart = $chart;
            let mut mesh = chart.configure_mesh();
            mesh.x_desc(plot.x_label.as_str())
                .y_desc(plot.y_label.as_str())
                .label_style(label_style)
                .axis_desc_style((FONT, px(13.0)))
                .light_line_style(RGBColor(236, 236, 236));
            if plot.log_axes {
                mesh.y_label_formatter(&|v| format!("{v:.0e}"));
            }
            if plot.log_axes {
                mesh.x_label_formatter(&|v| format!("{v}"));
            } else {
                mesh.x_label_formatter(&|v| fmt_tick(*v));
            }
            mesh.draw().map_err(err)?;
            for s in &plot.series {
                let c = rgb(s.colour);
                let style = if s.faint {
                    c.mix(0.55).stroke_width(px(s.width))
                } else {
                    c.stroke_width(px(s.width))
                };
                let mut labelled = s.faint;
                for seg in segments(&s.x, &s.y, plot.log_axes) {
                    let drawn = chart
                        .draw_series(LineSeries::new(seg, style))
                        .map_err(err)?;
                    if !labelled {
                        let legend_style = c.stroke_width(px(s.width));
                        drawn.label(s.name.clone()).legend(move |(x, y)| {
                            PathElement::new(vec![(x, y), (x + 18, y)], legend_style)
                        });
                        labelled = true;
                    }
                }
            }
            if let Some(cx) = plot.current_x {
                let (y0, y1) = (frame.y_range[0], frame.y_range[1]);
                let dashes = (0..40).step_by(2).map(|i| {
                    let (a, b) = (i as f64 / 40.0, (i + 1) as f64 / 40.0);
                    PathElement::new(
                        vec![(cx, y0 + a * (y1 - y0)), (cx, y0 + b * (y1 - y0))],
                        BLACK.stroke_width(px(1.0)),
                    )
                });
                chart.draw_series(dashes).map_err(err)?;
            }
            for m in &plot.markers {
                chart
                    .draw_series([Circle::new((m.x, m.y), px(5.0), rgb(m.colour).filled())])
                    .map_err(err)?;
            }
            chart
                .configure_series_labels()
                // The spectra fall from upper left to lower right: their legend goes below.
                .position(if plot.log_axes {
                    SeriesLabelPosition::LowerLeft
                } else {
                    SeriesLabelPosition::UpperRight
                })
                .label_font((FONT, px(if plot.series.len() > 6 { 10.0 } else { 12.0 })))
                .background_style(WHITE.mix(0.85))
                .border_style(RGBColor(180, 180, 180))
                .draw()
                .map_err(err)?;
            let (xr, yr) = chart.plotting_area().get_pixel_range();
            Frame {
                area_px: [xr.start, yr.start, xr.end, yr.end],
                ..frame
            }
        }};
    }
    let frame = if plot.log_axes {
        let chart = builder
            .build_cartesian_2d(x.clone().log_scale(), y.clone().log_scale())
            .map_err(err)?;
        let mut dual = chart.set_secondary_coord(x.log_scale(), y.log_scale());
        if let Some(label) = &plot.reciprocal_x_label {
            dual.configure_secondary_axes()
                .x_desc(label.as_str())
                .label_style(label_style)
                .axis_desc_style((FONT, px(13.0)))
                .x_label_formatter(&|v| fmt_tick(1.0 / v))
                .draw()
                .map_err(err)?;
        }
        draw_on!(dual)
    } else {
        draw_on!(builder.build_cartesian_2d(x, y).map_err(err)?)
    };
    root.present().map_err(err)?;
    Ok(frame)
}

/// A plot as an SVG document of the given size in pixels.
pub fn plot_svg(plot: &Plot, size: (u32, u32)) -> Result<String, FigureError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        draw_plot(&root, plot)?;
    }
    Ok(svg)
}

/// A plot's series as CSV: the x column, then one column per series (empty where undefined).
/// Every series of a plot shares its x values.
pub fn plot_csv(plot: &Plot) -> String {
    let quote = |s: &str| format!("\"{}\"", s.replace('"', "\"\""));
    let mut out = String::new();
    // One table per run of series sharing their x values (a measured spectrum on Fig. 7 has
    // its own), separated by an empty line.
    let mut rest: &[Series] = &plot.series;
    while let Some(first) = rest.first() {
        let count = rest.iter().take_while(|s| s.x == first.x).count();
        let (block, tail) = rest.split_at(count);
        if !out.is_empty() {
            out.push('\n');
        }
        out += &quote(&plot.x_label);
        for s in block {
            out.push(',');
            out += &quote(&format!("{} [{}]", s.name, plot.y_label));
        }
        out.push('\n');
        for (i, x) in first.x.iter().enumerate() {
            out += &format!("{x}");
            for s in block {
                out.push(',');
                if let Some(v) = s.y.get(i).copied().flatten() {
                    out += &format!("{v}");
                }
            }
            out.push('\n');
        }
        rest = tail;
    }
    out
}

/// Every figure of the study for one car, laid out in `units`.
pub fn all_plots(
    p: &CarParameters,
    s: &FigureSettings,
    units: Units,
) -> Result<Vec<Plot>, InputError> {
    FIGURE_IDS
        .iter()
        .map(|id| figure_plot(id, p, s, units))
        .collect()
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

    #[test]
    fn svg_draws_every_figure() {
        let s = FigureSettings {
            points: 21,
            ..FigureSettings::default()
        };
        for plot in all_plots(&CarParameters::PAPER, &s, Units::Us).unwrap() {
            let svg = plot_svg(&plot, (640, 400)).unwrap();
            assert!(
                svg.contains(&plot.title.replace('&', "&amp;")[..8]) && svg.contains("<polyline"),
                "{}",
                plot.id
            );
        }
    }
}
