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

/// The legend: a row for each labelled series (its line sample, then its name) in a box at the
/// upper right of the plotting area, or at its lower left (`lower_left`). It is the layout of
/// plotters' series labels (a 30 px sample column, 10 px margins, rows 1.25 font sizes apart,
/// 5 px from the edges), drawn here because plotters' own names its default font by a string,
/// and parsing it links Unicode case tables: about 10 KB of the page's gzipped wasm.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(&str, ShapeStyle)],
    lower_left: bool,
    font_px: u32,
) -> Result<(), FigureError> {
    const SAMPLE_PX: i32 = 30;
    const MARGIN_PX: i32 = 10;
    const EDGE_PX: i32 = 5;
    if entries.is_empty() {
        return Ok(());
    }
    let font = TextStyle::from((FONT, font_px).into_font());
    let row_px = (f64::from(font_px) * 1.25).round() as i32;
    let mut text_w = 0;
    for (name, _) in entries {
        text_w = text_w.max(area.estimate_text_size(name, &font).map_err(err)?.0 as i32);
    }
    let w = text_w + SAMPLE_PX + 2 * MARGIN_PX;
    let h = row_px * entries.len() as i32 + 2 * MARGIN_PX;
    let (area_w, area_h) = area.dim_in_pixel();
    let (x, y) = if lower_left {
        (EDGE_PX, area_h as i32 - h - EDGE_PX)
    } else {
        (area_w as i32 - w - EDGE_PX, EDGE_PX)
    };
    let corners = [(x, y), (x + w, y + h)];
    area.draw(&Rectangle::new(corners, WHITE.mix(0.85).filled()))
        .map_err(err)?;
    area.draw(&Rectangle::new(corners, RGBColor(180, 180, 180)))
        .map_err(err)?;
    for (i, (name, style)) in entries.iter().enumerate() {
        let top = y + MARGIN_PX + row_px * i as i32;
        let mid = top + row_px / 2;
        area.draw(&PathElement::new(
            vec![(x + MARGIN_PX, mid), (x + MARGIN_PX + 18, mid)],
            *style,
        ))
        .map_err(err)?;
        area.draw(&Text::new(*name, (x + SAMPLE_PX + MARGIN_PX, top), &font))
            .map_err(err)?;
    }
    Ok(())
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
            let mut legend: Vec<(&str, ShapeStyle)> = Vec::new();
            for s in &plot.series {
                let c = rgb(s.colour);
                let style = if s.faint {
                    c.mix(0.55).stroke_width(px(s.width))
                } else {
                    c.stroke_width(px(s.width))
                };
                let mut labelled = s.faint;
                for seg in segments(&s.x, &s.y, plot.log_axes) {
                    chart
                        .draw_series(LineSeries::new(seg, style))
                        .map_err(err)?;
                    if !labelled {
                        legend.push((s.name.as_str(), c.stroke_width(px(s.width))));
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
            // The spectra fall from upper left to lower right: their legend goes below.
            draw_legend(
                &chart.plotting_area().strip_coord_spec(),
                &legend,
                plot.log_axes,
                px(if plot.series.len() > 6 { 10.0 } else { 12.0 }),
            )?;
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
