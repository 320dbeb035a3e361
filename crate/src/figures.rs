//! The paper's Figures 3–11 drawn with plotters, generic over the backend: the same code draws
//! on a canvas in the page and to SVG natively or in wasm.

use crate::model::{CarParameters, Location};
use crate::optimise::Minimum1d;
use crate::sweeps::{Figures, PeakSweep, RmsSweep};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::ops::Range;

/// The figures this module draws, by the paper's numbers.
pub const FIGURE_IDS: [&str; 10] = ["3", "4", "5", "6", "7", "8", "9", "10a", "10b", "11"];

/// Line colours of the paper's three locations: end, centre, transformer.
const LOCATION_COLOURS: [RGBColor; 3] = [
    RGBColor(200, 60, 30),
    RGBColor(30, 90, 200),
    RGBColor(40, 140, 60),
];
/// Colours of the other curves (spectra, peak curves).
const PALETTE: [RGBColor; 6] = [
    RGBColor(90, 90, 90),
    RGBColor(200, 60, 30),
    RGBColor(30, 90, 200),
    RGBColor(40, 140, 60),
    RGBColor(150, 60, 170),
    RGBColor(190, 130, 20),
];
const FONT: &str = "sans-serif";

/// A drawing failure, as text.
pub type FigureError = String;

fn err<E: std::fmt::Display>(e: E) -> FigureError {
    e.to_string()
}

/// The title of each figure.
pub fn figure_title(id: &str) -> Option<&'static str> {
    Some(match id {
        "3" => "Fig. 3  Acceleration transfer functions",
        "4" => "Fig. 4  Peaks vs transformer frequency (sine)",
        "5" => "Fig. 5  Peaks vs transformer damping (sine)",
        "6" => "Fig. 6  Peaks vs car damping (sine)",
        "7" => "Fig. 7  Roughness spectra K·ν^−n",
        "8" => "Fig. 8  Input spectra",
        "9" => "Fig. 9  Peak output spectral density vs car damping",
        "10a" => "Fig. 10a  rms acceleration vs transformer frequency",
        "10b" => "Fig. 10b  rms acceleration vs transformer damping",
        "11" => "Fig. 11  rms acceleration vs car damping",
        _ => return None,
    })
}

/// Draws figure `id` of `figs` on `root`; `current` is the car whose values are marked on the
/// sweep figures.
pub fn draw_figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    id: &str,
    figs: &Figures,
    current: &CarParameters,
) -> Result<(), FigureError> {
    let title = figure_title(id).ok_or_else(|| format!("no figure {id:?}"))?;
    root.fill(&WHITE).map_err(err)?;
    let (w, _) = root.dim_in_pixel();
    let scale = (w as f64 / 640.0).clamp(0.6, 3.0);
    let title_font = (FONT, (17.0 * scale) as u32);
    let area = root.titled(title, title_font).map_err(err)?;
    match id {
        "3" => draw_transfer(&area, figs, scale),
        "4" | "5" | "6" | "9" => {
            let s = match id {
                "4" => &figs.fig4,
                "5" => &figs.fig5,
                "6" => &figs.fig6,
                _ => &figs.fig9,
            };
            draw_peak_sweep(&area, s, current, scale)
        }
        "7" => draw_roughness(&area, figs, scale),
        "8" => draw_inputs(&area, figs, scale),
        _ => {
            let s = match id {
                "10a" => &figs.fig10a,
                "10b" => &figs.fig10b,
                _ => &figs.fig11,
            };
            draw_rms_sweep(&area, s, current, scale)
        }
    }?;
    root.present().map_err(err)
}

/// Draws every figure to an SVG string of the given size in pixels.
pub fn figure_svg(
    id: &str,
    figs: &Figures,
    current: &CarParameters,
    size: (u32, u32),
) -> Result<String, FigureError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        draw_figure(&root, id, figs, current)?;
    }
    Ok(svg)
}

fn y_range(values: impl Iterator<Item = f64>) -> Range<f64> {
    let hi = values.filter(|v| v.is_finite()).fold(0.0, f64::max);
    0.0..if hi > 0.0 { hi * 1.08 } else { 1.0 }
}

fn log_range(values: impl Iterator<Item = f64>) -> Range<f64> {
    let (lo, hi) = values
        .filter(|v| v.is_finite() && *v > 0.0)
        .fold((f64::INFINITY, 0.0f64), |(l, h), v| (l.min(v), h.max(v)));
    if lo.is_finite() && hi > lo {
        lo..hi
    } else {
        1e-3..1.0
    }
}

/// Contiguous runs of defined points, each drawn as its own line.
fn segments(xs: &[f64], ys: &[Option<f64>]) -> Vec<Vec<(f64, f64)>> {
    let mut out = vec![Vec::new()];
    for (&x, y) in xs.iter().zip(ys) {
        match y {
            Some(v) if v.is_finite() => out.last_mut().expect("non-empty").push((x, *v)),
            _ if out.last().is_some_and(|s| !s.is_empty()) => out.push(Vec::new()),
            _ => {}
        }
    }
    out.retain(|s| !s.is_empty());
    out
}

fn draw_transfer<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    figs: &Figures,
    scale: f64,
) -> Result<(), FigureError> {
    let d = &figs.fig3;
    let x = d.f_hz[0]..*d.f_hz.last().unwrap_or(&1.0);
    let all = d.end.iter().chain(&d.centre).chain(&d.transformer).copied();
    let mut chart = chart(area, x, y_range(all), scale)?;
    mesh(
        &mut chart,
        "frequency (Hz)",
        "acceleration / displacement (g per ft)",
        scale,
    )?;
    for (k, (name, ys)) in [
        ("car end", &d.end),
        ("car centre", &d.centre),
        ("transformer", &d.transformer),
    ]
    .into_iter()
    .enumerate()
    {
        let c = LOCATION_COLOURS[k];
        let pts = d
            .f_hz
            .iter()
            .zip(ys)
            .filter(|(_, y)| y.is_finite())
            .map(|(&f, &y)| (f, y));
        chart
            .draw_series(LineSeries::new(pts, c.stroke_width(stroke(2.0, scale))))
            .map_err(err)?
            .label(name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2)));
    }
    legend(&mut chart, scale)
}

type Chart<'a, DB> = ChartContext<
    'a,
    DB,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

fn chart<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    x: Range<f64>,
    y: Range<f64>,
    scale: f64,
) -> Result<Chart<'a, DB>, FigureError> {
    ChartBuilder::on(area)
        .margin((10.0 * scale) as u32)
        .x_label_area_size((38.0 * scale) as u32)
        .y_label_area_size((56.0 * scale) as u32)
        .build_cartesian_2d(x, y)
        .map_err(err)
}

fn mesh<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    x: &str,
    y: &str,
    scale: f64,
) -> Result<(), FigureError> {
    chart
        .configure_mesh()
        .x_desc(x)
        .y_desc(y)
        .label_style((FONT, (12.0 * scale) as u32))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(err)
}

fn legend<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    scale: f64,
) -> Result<(), FigureError> {
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FONT, (12.0 * scale) as u32))
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(180, 180, 180))
        .draw()
        .map_err(err)
}

fn stroke(px: f64, scale: f64) -> u32 {
    (px * scale).round().max(1.0) as u32
}

/// Marks the current value of the swept parameter (dashed vertical line) and each location's
/// minimiser (a filled circle on its curve).
fn draw_markers<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    current_x: f64,
    minima: &[(usize, Minimum1d)],
    y_top: f64,
    scale: f64,
) -> Result<(), FigureError> {
    let steps = 40;
    let dashes = (0..steps).step_by(2).map(|i| {
        let (a, b) = (i as f64 / steps as f64, (i + 1) as f64 / steps as f64);
        PathElement::new(
            vec![(current_x, a * y_top), (current_x, b * y_top)],
            BLACK.stroke_width(1),
        )
    });
    chart.draw_series(dashes).map_err(err)?;
    for &(k, m) in minima {
        if let Some(v) = m.value {
            let c = LOCATION_COLOURS[k % 3];
            chart
                .draw_series([Circle::new((m.x, v), stroke(5.0, scale), c.filled())])
                .map_err(err)?;
        }
    }
    Ok(())
}

fn location_name(l: Location) -> String {
    match l {
        Location::End => "car end".into(),
        Location::Centre => "car centre".into(),
        Location::Transformer => "transformer".into(),
        Location::Point(x) => format!("x = {x} ft"),
    }
}

fn draw_peak_sweep<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    s: &PeakSweep,
    current: &CarParameters,
    scale: f64,
) -> Result<(), FigureError> {
    let xs = &s.values;
    let x = xs[0]..*xs.last().unwrap_or(&1.0);
    let all = s.locations.iter().flat_map(|l| {
        l.curves
            .iter()
            .flat_map(|c| c.value.iter().flatten().copied())
    });
    let y = y_range(all);
    let y_top = y.end;
    let mut chart = chart(area, x, y, scale)?;
    let y_desc = match s.input {
        crate::spectra::Input::Sine => "peak acceleration / displacement (g per ft)",
        crate::spectra::Input::Random(_) => "peak output spectral density (g²/Hz per unit K)",
    };
    mesh(&mut chart, s.sweep.parameter.label(), y_desc, scale)?;
    let mut minima = Vec::new();
    for (k, l) in s.locations.iter().enumerate() {
        let c = LOCATION_COLOURS[k % 3];
        for curve in l.curves.iter().filter(|c| !c.at_band_edge) {
            for seg in segments(xs, &curve.value) {
                chart
                    .draw_series(LineSeries::new(
                        seg,
                        c.mix(0.45).stroke_width(stroke(1.0, scale)),
                    ))
                    .map_err(err)?;
            }
        }
        let mut first = true;
        for seg in segments(xs, &l.maximum) {
            let series = chart
                .draw_series(LineSeries::new(seg, c.stroke_width(stroke(3.0, scale))))
                .map_err(err)?;
            if first {
                series
                    .label(format!("{} maximum function", location_name(l.location)))
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(3))
                    });
                first = false;
            }
        }
        minima.push((k, l.minimum));
    }
    let current_x = s.sweep.parameter.get(current);
    draw_markers(&mut chart, current_x, &minima, y_top, scale)?;
    legend(&mut chart, scale)
}

fn draw_rms_sweep<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    s: &RmsSweep,
    current: &CarParameters,
    scale: f64,
) -> Result<(), FigureError> {
    let xs = &s.values;
    let x = xs[0]..*xs.last().unwrap_or(&1.0);
    let y = y_range(
        s.locations
            .iter()
            .flat_map(|l| l.rms_g.iter().flatten().copied()),
    );
    let y_top = y.end;
    let mut chart = chart(area, x, y, scale)?;
    mesh(
        &mut chart,
        s.sweep.parameter.label(),
        "rms acceleration (g per unit K^½)",
        scale,
    )?;
    let mut minima = Vec::new();
    for (k, l) in s.locations.iter().enumerate() {
        let c = LOCATION_COLOURS[k % 3];
        let mut first = true;
        for seg in segments(xs, &l.rms_g) {
            let series = chart
                .draw_series(LineSeries::new(seg, c.stroke_width(stroke(2.5, scale))))
                .map_err(err)?;
            if first {
                series
                    .label(location_name(l.location))
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(3))
                    });
                first = false;
            }
        }
        minima.push((k, l.minimum));
    }
    draw_markers(
        &mut chart,
        s.sweep.parameter.get(current),
        &minima,
        y_top,
        scale,
    )?;
    legend(&mut chart, scale)
}

fn draw_log_curves<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    xs: &[f64],
    curves: &[(String, &[f64])],
    x_desc: &str,
    y_desc: &str,
    scale: f64,
) -> Result<(), FigureError> {
    let x = log_range(xs.iter().copied());
    let y = log_range(curves.iter().flat_map(|(_, c)| c.iter().copied()));
    let mut chart = ChartBuilder::on(area)
        .margin((10.0 * scale) as u32)
        .x_label_area_size((38.0 * scale) as u32)
        .y_label_area_size((64.0 * scale) as u32)
        .build_cartesian_2d(x.log_scale(), y.log_scale())
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .label_style((FONT, (12.0 * scale) as u32))
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(err)?;
    for (k, (name, ys)) in curves.iter().enumerate() {
        let c = PALETTE[k % PALETTE.len()];
        let pts = xs
            .iter()
            .zip(ys.iter())
            .filter(|(_, y)| y.is_finite() && **y > 0.0)
            .map(|(&a, &b)| (a, b));
        chart
            .draw_series(LineSeries::new(pts, c.stroke_width(stroke(2.0, scale))))
            .map_err(err)?
            .label(name.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FONT, (12.0 * scale) as u32))
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(180, 180, 180))
        .draw()
        .map_err(err)
}

fn draw_roughness<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    figs: &Figures,
    scale: f64,
) -> Result<(), FigureError> {
    let d = &figs.fig7;
    let curves: Vec<(String, &[f64])> = d
        .slopes
        .iter()
        .zip(&d.psd_ft2_per_cycle_per_ft)
        .map(|(n, c)| (format!("n = {n}"), c.as_slice()))
        .collect();
    draw_log_curves(
        area,
        &d.nu_cycles_per_ft,
        &curves,
        "spatial frequency ν (cycles/ft); wavelength = 1/ν ft",
        "roughness PSD (ft² per cycle/ft, relative)",
        scale,
    )
}

fn draw_inputs<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    figs: &Figures,
    scale: f64,
) -> Result<(), FigureError> {
    let d = &figs.fig8;
    let curves = vec![
        ("high estimate, n = 2.07".to_string(), d.high.as_slice()),
        ("middle estimate, n = 2.64".to_string(), d.middle.as_slice()),
    ];
    draw_log_curves(
        area,
        &d.f_hz,
        &curves,
        "frequency (Hz)",
        "displacement PSD φ (ft²/Hz, K = 1)",
        scale,
    )
}
