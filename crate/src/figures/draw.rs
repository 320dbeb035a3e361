//! One drawing routine for every plot, generic over plotters' backends: a canvas in the page,
//! SVG natively or in wasm.

use crate::figures::plot::{fmt_tick, FigureError, Frame, Plot};
use crate::figures::FigureId;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::ops::Range;

/// The named family, not the string "sans-serif": parsing a name lower-cases it, which links
/// Unicode case tables into the wasm.
const FONT: FontFamily = FontFamily::SansSerif;

fn err<E: std::fmt::Display>(e: E) -> FigureError {
    e.to_string()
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
    let (w, h) = root.dim_in_pixel();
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
        // (Not on the mode figure, whose markers are masses on stacked shapes.)
        let marked = if plot.id == FigureId::Modes {
            0.0
        } else {
            plot.markers.iter().map(|m| m.y).fold(0.0, f64::max)
        };
        let top = if marked > 0.0 {
            y.end.min(3.0 * marked)
        } else {
            y.end
        };
        let bottom = y.start.min(0.0);
        y = bottom..top + 0.06 * (top - bottom);
        if plot.id == FigureId::Modes {
            // Room above the stacked shapes for the legend (one line per mode).
            let lines = plot.series.iter().filter(|s| !s.faint).count() as f64;
            let legend_px = (14.0 * lines + 12.0) * scale;
            let plot_px = (h as f64 - 90.0 * scale).max(1.0);
            let free = (1.0 - legend_px / plot_px).clamp(0.4, 1.0);
            y = y.start..y.start + (y.end - y.start) / free;
        }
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
