//! One drawing routine for every plot, generic over plotters' backends: a canvas in the page,
//! SVG natively or in wasm.

use crate::figures::plot::{
    self, fmt_tick, y_view_in, Dash, FigureError, Frame, Mark, Plot, Style,
};
use crate::figures::FigureId;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::ops::Range;

/// The named family, not the string "sans-serif": parsing a name lower-cases it, which links
/// Unicode case tables into the wasm.
const FONT: FontFamily = FontFamily::SansSerif;

fn err<E: std::fmt::Display>(e: E) -> FigureError {
    e.to_string()
}

fn data_range(values: impl Iterator<Item = f64>, log: bool) -> Range<f64> {
    let [lo, hi] = plot::data_range(values, log);
    lo..hi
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

/// Points of a line in data coordinates.
type Points = Vec<(f64, f64)>;

/// A run of points cut where it crosses `top`: the parts below it (each crossing point,
/// interpolated linearly as the line is drawn, ends or starts a part), and the crossings. No
/// part runs along the frame, so a curve that leaves the plot never reads as a plateau.
fn cut_at_top(run: &[(f64, f64)], top: f64) -> (Vec<Points>, Points) {
    let mut parts: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut crossings = Vec::new();
    let mut current: Vec<(f64, f64)> = Vec::new();
    for (i, &(x, y)) in run.iter().enumerate() {
        let inside = y <= top;
        if i > 0 {
            let (x0, y0) = run[i - 1];
            if (y0 <= top) != inside {
                let at = (x0 + (top - y0) / (y - y0) * (x - x0), top);
                crossings.push(at);
                current.push(at);
                if !inside {
                    parts.push(std::mem::take(&mut current));
                }
            }
        }
        if inside {
            current.push((x, y));
        }
    }
    parts.push(current);
    parts.retain(|p| p.len() > 1);
    (parts, crossings)
}

/// Whether this build draws what only the on-demand module draws in the page: the extended
/// car's figures (the modes among them) and the compare's fixed axes; the page's module is left
/// without their code.
const ON_DEMAND_DRAWING: bool = cfg!(any(not(target_arch = "wasm32"), feature = "extra"));

/// Whether this build cuts curves at the bottom of the plot: only a fixed vertical range
/// ([`draw_plot_in`]) can be above a curve, and the page's module never draws one.
const CUT_AT_BOTTOM: bool = ON_DEMAND_DRAWING;

/// Whether this build draws the mode figure (an extended car's, [`ON_DEMAND_DRAWING`]).
const MODES_DRAWN: bool = ON_DEMAND_DRAWING;

/// [`cut_at_top`] at the bottom: the parts of a run above `bottom`, and where it crosses it
/// (a fixed vertical range can leave a curve below the plot).
fn cut_at_bottom(run: &[(f64, f64)], bottom: f64) -> (Vec<Points>, Points) {
    let flip = |p: &[(f64, f64)]| p.iter().map(|&(x, y)| (x, -y)).collect::<Points>();
    let (parts, crossings) = cut_at_top(&flip(run), -bottom);
    (parts.iter().map(|p| flip(p)).collect(), flip(&crossings))
}

/// A dash and its gap, in pixels at a 640-pixel-wide figure (none for a solid line).
fn dash_px(d: Dash) -> Option<(f64, f64)> {
    match d {
        Dash::Solid => None,
        Dash::Dashed => Some((12.0, 6.0)),
        Dash::Dotted => Some((3.0, 4.0)),
        Dash::Medium => Some((7.0, 3.0)),
    }
}

/// A line through `points` on `area` in `dash`'s pattern, `scale` pixels per pixel at 640 wide.
fn draw_line<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    points: Vec<(i32, i32)>,
    dash: Dash,
    style: ShapeStyle,
    scale: f64,
) -> Result<(), FigureError> {
    match dash_px(dash) {
        None => area.draw(&PathElement::new(points, style)).map_err(err),
        Some((on, off)) => {
            let px = |v: f64| (v * scale).round().max(1.0) as u32;
            area.draw(&DashedPathElement::new(points, px(on), px(off), style))
                .map_err(err)
        }
    }
}

/// A symbol of half-size `r` pixels centred on `at`.
fn draw_mark<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    at: (i32, i32),
    mark: Mark,
    r: i32,
    colour: RGBColor,
) -> Result<(), FigureError> {
    let fill = colour.filled();
    let at = EmptyElement::at(at);
    match mark {
        Mark::Circle => area.draw(&(at + Circle::new((0, 0), r, fill))),
        Mark::Square => area.draw(&(at + Rectangle::new([(-r, -r), (r, r)], fill))),
        Mark::Diamond => {
            let d = r + r / 3 + 1;
            area.draw(&(at + Polygon::new(vec![(0, -d), (d, 0), (0, d), (-d, 0)], fill)))
        }
        Mark::Cross => {
            let pen = colour.stroke_width((r / 2).max(2) as u32);
            area.draw(
                &(at + PathElement::new(vec![(-r, -r), (r, r)], pen)
                    + PathElement::new(vec![(-r, r), (r, -r)], pen)),
            )
        }
    }
    .map_err(err)
}

/// The series the legend names, in order, each with its name there: every thick series with a
/// point drawn, but not those named on their line; a ghost design once, by the part of its
/// name before ": ".
fn legend_entries(plot: &Plot) -> Vec<(usize, &str)> {
    let mut out: Vec<(usize, &str)> = Vec::new();
    for (i, s) in plot.series.iter().enumerate() {
        // Ghosts are the compare's, drawn by the on-demand module only.
        let ghost = ON_DEMAND_DRAWING && s.ghost;
        let name = if ghost {
            s.name.split(": ").next().unwrap_or_default()
        } else {
            s.name.as_str()
        };
        let drawn =
            s.y.iter()
                .flatten()
                .any(|v| v.is_finite() && (!plot.log_axes || *v > 0.0));
        let named = ghost && out.iter().any(|e| e.1 == name);
        if drawn && !s.faint && !s.style.label_on_line && !named {
            out.push((i, name));
        }
    }
    out
}

/// Where the legend's parts go, in pixels at a 640-pixel-wide figure (times the text's scale):
/// the line sample's column, the margins inside the box, the box's distance from the edges.
const LEGEND_SAMPLE_PX: f64 = 44.0;
const LEGEND_MARGIN_PX: f64 = 8.0;
const LEGEND_EDGE_PX: f64 = 5.0;

/// A legend laid out to fit a plotting area `room_w` pixels wide: its font, its entries and the
/// box's size. In wasm plotters measures a text with a span in the page's body; www/style.css
/// keeps that span on one line (`white-space: pre`): it wrapped at the viewport's width, so on
/// a phone an entry wider in device pixels than the screen is in CSS pixels came out as wide as
/// the screen (the modes' box too narrow, "(body bounce)" cut at the canvas's edge) and a title
/// two lines tall.
struct LegendLayout<'a> {
    /// The series named, by index ([`legend_entries`]).
    series: Vec<usize>,
    font_px: u32,
    /// Each entry's name, as the lines it is drawn on (one unless it wraps).
    names: Vec<Vec<&'a str>>,
    w: i32,
    h: i32,
}

/// The width of the widest of `names` at `size_px` (one call site of plotters' measure, which
/// in wasm is a span in the page: inlined twice it cost the page's module 1 KB).
#[inline(never)]
fn widest_px<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    names: &[&str],
    size_px: u32,
) -> Result<i32, FigureError> {
    let font = TextStyle::from((FONT, size_px).into_font());
    let mut w = 0;
    for name in names {
        w = w.max(area.estimate_text_size(name, &font).map_err(err)?.0 as i32);
    }
    Ok(w)
}

/// Where `name` may wrap: the byte offsets of its spaces outside parentheses ("(body bounce)"
/// stays whole), then its end.
fn wrap_points(name: &str) -> Vec<usize> {
    let mut depth = 0i32;
    let mut at = Vec::new();
    for (i, c) in name.char_indices() {
        match c {
            '(' => depth += 1,
            ')' => depth -= 1,
            ' ' if depth <= 0 => at.push(i),
            _ => {}
        }
    }
    at.push(name.len());
    at
}

/// The legend of `plot`'s entries ([`legend_entries`]) at `font_px` within `room_w` pixels
/// (`tscale` the text's pixels per pixel at 640 wide): the font shrunk in proportion where the
/// widest entry would run past the plotting area (a phone at its text scale: "mode 1: 0.9494
/// Hz, ζ = 0.079 (body bounce)"), never below `min_px` (the page's smallest plot text); an entry
/// still too wide then wraps at its spaces ([`wrap_points`]: on the phone's list canvas, 362 CSS
/// px, the modes' legend needed 568 px of a 552-px plotting area at the smallest font, and its
/// box, clipped to the area, left the text past its edge). Rows 1.25 font sizes apart, as
/// plotters' own legend. Shrinking and wrapping only where the extended car's figures are drawn
/// ([`ON_DEMAND_DRAWING`]): the paper's entries fit a phone's canvas as they are.
fn legend_layout<'a, DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    plot: &'a Plot,
    [font_px, min_px]: [u32; 2],
    tscale: f64,
    room_w: i32,
) -> Result<LegendLayout<'a>, FigureError> {
    let px = |v: f64| (v * tscale).round() as i32;
    let entries = legend_entries(plot);
    let mut names: Vec<Vec<&str>> = entries.iter().map(|e| vec![e.1]).collect();
    let widest = |names: &[Vec<&str>], size: u32| -> Result<i32, FigureError> {
        let mut w = 0;
        for lines in names {
            w = w.max(widest_px(area, lines, size)?);
        }
        Ok(w)
    };
    let text_room =
        room_w - px(LEGEND_SAMPLE_PX) - 2 * px(LEGEND_MARGIN_PX) - 2 * px(LEGEND_EDGE_PX);
    let (mut size, mut text_w) = (font_px, widest(&names, font_px)?);
    if ON_DEMAND_DRAWING && text_w > text_room && text_room > 0 {
        size = ((f64::from(size) * f64::from(text_room) / f64::from(text_w)).floor() as u32)
            .max(min_px)
            .min(font_px);
        text_w = widest(&names, size)?;
        if text_w > text_room {
            for lines in &mut names {
                let name = lines[0];
                let mut rows = Vec::new();
                let (mut start, mut end) = (0, None);
                for b in wrap_points(name) {
                    if let Some(e) = end {
                        if widest_px(area, &[&name[start..b]], size)? > text_room {
                            rows.push(&name[start..e]);
                            start = e + 1;
                        }
                    }
                    end = Some(b);
                }
                rows.push(&name[start..]);
                *lines = rows;
            }
            text_w = widest(&names, size)?;
        }
    }
    let row_px = (f64::from(size) * 1.25).round() as i32;
    let rows: usize = names.iter().map(Vec::len).sum();
    Ok(LegendLayout {
        series: entries.iter().map(|e| e.0).collect(),
        font_px: size,
        w: text_w + px(LEGEND_SAMPLE_PX) + 2 * px(LEGEND_MARGIN_PX),
        h: row_px * rows as i32 + 2 * px(LEGEND_MARGIN_PX),
        names,
    })
}

/// Where the legend's box lies in the plotting area `area`, its corners in pixels: at the upper
/// right, or at the lower left (`lower_left`), [`LEGEND_EDGE_PX`] in from the edges.
fn legend_box<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    legend: &LegendLayout,
    lower_left: bool,
    scale: f64,
) -> [(i32, i32); 2] {
    let edge_px = (LEGEND_EDGE_PX * scale).round() as i32;
    let (w, h) = (legend.w, legend.h);
    let (area_w, area_h) = area.dim_in_pixel();
    let (x, y) = if lower_left {
        (edge_px, area_h as i32 - h - edge_px)
    } else {
        ((area_w as i32 - w - edge_px).max(edge_px), edge_px)
    };
    [(x, y), (x + w, y + h)]
}

/// Whether the rectangles `a` and `b` (corners in pixels) overlap.
fn overlaps(a: [(i32, i32); 2], b: [(i32, i32); 2]) -> bool {
    a[0].0 < b[1].0 && b[0].0 < a[1].0 && a[0].1 < b[1].1 && b[0].1 < a[1].1
}

/// The legend laid out by [`legend_layout`]: a row for each entry (its line sample and symbol,
/// then its name, on further rows where it wraps) in a box at the upper right of the plotting area, or at its lower left
/// (`lower_left`). The layout of plotters' series labels, drawn here because plotters' own
/// names its default font by a string, and parsing it links Unicode case tables: about 10 KB
/// of the page's gzipped wasm.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(ShapeStyle, Style)],
    legend: &LegendLayout,
    lower_left: bool,
    scale: f64,
) -> Result<(), FigureError> {
    let px = |v: f64| (v * scale).round() as i32;
    let (sample_px, margin_px) = (px(LEGEND_SAMPLE_PX), px(LEGEND_MARGIN_PX));
    if entries.is_empty() {
        return Ok(());
    }
    let font = TextStyle::from((FONT, legend.font_px).into_font());
    let row_px = (f64::from(legend.font_px) * 1.25).round() as i32;
    let corners = legend_box(area, legend, lower_left, scale);
    let [(x, y), _] = corners;
    area.draw(&Rectangle::new(corners, WHITE.mix(0.85).filled()))
        .map_err(err)?;
    area.draw(&Rectangle::new(corners, RGBColor(180, 180, 180)))
        .map_err(err)?;
    let mut row = 0;
    for ((pen, look), lines) in entries.iter().zip(&legend.names) {
        let top = y + margin_px + row_px * row;
        let mid = top + row_px / 2;
        let (x0, x1) = (x + margin_px, x + margin_px + sample_px - px(8.0));
        draw_line(area, vec![(x0, mid), (x1, mid)], look.dash, *pen, scale)?;
        if let Some(mark) = look.mark {
            draw_mark(
                area,
                ((x0 + x1) / 2, mid),
                mark,
                px(3.5),
                RGBColor(pen.color.0, pen.color.1, pen.color.2),
            )?;
        }
        for line in lines {
            let at = (x + sample_px + margin_px, y + margin_px + row_px * row);
            area.draw(&Text::new(*line, at, &font)).map_err(err)?;
            row += 1;
        }
    }
    Ok(())
}

/// Everything inside the plotting area `area` (its pixel coordinates from `to_px`): each
/// series, cut at the top with its "off scale" marks, its symbols and its label on the line,
/// the current value's dashed line, the markers and the legend. One function for the linear and
/// the log charts (not a copy per coordinate type), so the page's wasm carries it once.
fn draw_content<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    to_px: &dyn Fn((f64, f64)) -> (i32, i32),
    plot: &Plot,
    frame: &Frame,
    legend: &LegendLayout,
    scale: f64,
    text_scale: f64,
) -> Result<(), FigureError> {
    let px = |v: f64| (v * scale).round().max(1.0) as u32;
    let tscale = scale * text_scale;
    let tpx = |v: f64| (v * tscale).round().max(1.0) as u32;
    let pixels = |pts: Vec<(f64, f64)>| pts.into_iter().map(to_px).collect::<Vec<_>>();
    // The spectra fall from upper left to lower right: their legend goes below; so does the
    // ride's histogram's, whose values lie away from the scale's start at 0.
    let legend_lower_left = plot.log_axes || plot.id.as_str() == "ride_rms";
    for s in &plot.series {
        let c = rgb(s.colour);
        let style = if s.faint {
            c.mix(0.55).stroke_width(px(s.width))
        } else {
            c.stroke_width(px(s.width))
        };
        let [bottom, top] = frame.y_range;
        for run in segments(&s.x, &s.y, plot.log_axes) {
            let (parts, crossings) = cut_at_top(&run, top);
            let mut below = Vec::new();
            for part in parts {
                let (inside, under) = if CUT_AT_BOTTOM {
                    cut_at_bottom(&part, bottom)
                } else {
                    (vec![part], Vec::new())
                };
                below.extend(under);
                for part in inside {
                    draw_line(area, pixels(part), s.style.dash, style, scale)?;
                }
            }
            // ▲ at each crossing of the top, its tip on the frame: "off scale".
            let size = px(if s.faint { 3.5 } else { 6.0 }) as i32;
            let mark = if s.faint {
                c.mix(0.55).filled()
            } else {
                c.filled()
            };
            for at in crossings {
                area.draw(
                    &(EmptyElement::at(to_px(at))
                        + Polygon::new(vec![(0, 0), (-size, 2 * size), (size, 2 * size)], mark)),
                )
                .map_err(err)?;
            }
            // ▼ where it leaves at the bottom (only a fixed range can be above a curve).
            for at in below {
                area.draw(
                    &(EmptyElement::at(to_px(at))
                        + Polygon::new(vec![(0, 0), (-size, -2 * size), (size, -2 * size)], mark)),
                )
                .map_err(err)?;
            }
        }
        // The symbol every few points (staggered by symbol, so that curves which
        // coincide still show theirs), below the top only.
        if let (Some(mark), false) = (s.style.mark, s.faint) {
            let n = s.x.len();
            let step = (n / 8).max(1);
            let phase = (mark as usize) * step / 4;
            for (i, (&x, y)) in s.x.iter().zip(&s.y).enumerate() {
                match y {
                    Some(y)
                        if (i + phase) % step == step / 2
                            && *y <= top
                            && *y >= bottom
                            && y.is_finite() =>
                    {
                        draw_mark(area, to_px((x, *y)), mark, px(3.5) as i32, c)?;
                    }
                    _ => {}
                }
            }
        }
        // A boundary's name on its line: above it at the right end, or where the legend's box
        // does not cover it (above at the left end, then below at either end); above at the
        // right end when it covers every place.
        if s.style.label_on_line {
            if let (Some(&x1), Some(Some(y1)), Some(&x0), Some(Some(y0))) =
                (s.x.last(), s.y.last(), s.x.first(), s.y.first())
            {
                if *y1 <= top {
                    let font = TextStyle::from((FONT, tpx(12.0)).into_font()).color(&c);
                    let (w, h) = area.estimate_text_size(&s.name, &font).map_err(err)?;
                    let (w, h) = (w as i32, h as i32);
                    let (gx, gy) = (px(6.0) as i32, px(2.0) as i32);
                    let (right, left) = (to_px((x1, *y1)), to_px((x0, *y0)));
                    let legend_at = legend_box(area, legend, legend_lower_left, tscale);
                    // (anchor, offset, horizontal and vertical alignment, the text's box)
                    let places = [
                        (right, (-gx, -gy), HPos::Right, VPos::Bottom),
                        (left, (gx, -gy), HPos::Left, VPos::Bottom),
                        (right, (-gx, gy), HPos::Right, VPos::Top),
                        (left, (gx, gy), HPos::Left, VPos::Top),
                    ];
                    let boxed = |&((ax, ay), (dx, dy), hp, vp): &(_, (i32, i32), HPos, VPos)| {
                        let (tx, ty) = (ax + dx, ay + dy);
                        let x = if matches!(hp, HPos::Right) {
                            tx - w
                        } else {
                            tx
                        };
                        let y = if matches!(vp, VPos::Bottom) {
                            ty - h
                        } else {
                            ty
                        };
                        [(x, y), (x + w, y + h)]
                    };
                    let (at, offset, hp, vp) = places
                        .iter()
                        .find(|p| legend.series.is_empty() || !overlaps(boxed(p), legend_at))
                        .copied()
                        .unwrap_or(places[0]);
                    let font = font.pos(Pos::new(hp, vp));
                    area.draw(&(EmptyElement::at(at) + Text::new(s.name.clone(), offset, font)))
                        .map_err(err)?;
                }
            }
        }
    }
    if let Some(cx) = plot.current_x {
        let (y0, y1) = (frame.y_range[0], frame.y_range[1]);
        for i in (0..40).step_by(2) {
            let (a, b) = (i as f64 / 40.0, (i + 1) as f64 / 40.0);
            area.draw(&PathElement::new(
                pixels(vec![(cx, y0 + a * (y1 - y0)), (cx, y0 + b * (y1 - y0))]),
                BLACK.stroke_width(px(1.0)),
            ))
            .map_err(err)?;
        }
    }
    for m in &plot.markers {
        area.draw(&Circle::new(
            to_px((m.x, m.y)),
            px(5.0),
            rgb(m.colour).filled(),
        ))
        .map_err(err)?;
    }
    let entries: Vec<(ShapeStyle, Style)> = legend
        .series
        .iter()
        .map(|&i| {
            let s = &plot.series[i];
            (rgb(s.colour).stroke_width(px(s.width)), s.style)
        })
        .collect();
    draw_legend(area, &entries, legend, legend_lower_left, tscale)
}

/// Draws `plot` on `root` and tells where its plotting area landed.
pub fn draw_plot<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    plot: &Plot,
) -> Result<Frame, FigureError> {
    draw_plot_scaled(root, plot, 1.0)
}

/// [`draw_plot`] with its text (title, tick and axis labels, legend, the labels on lines) and
/// the room kept for it `text_scale` times larger (0.5–4): the page passes what keeps plot
/// text at least 11 CSS pixels on a phone, and larger legends for a projector. Lines and
/// symbols keep their size.
pub fn draw_plot_scaled<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    plot: &Plot,
    text_scale: f64,
) -> Result<Frame, FigureError> {
    draw_plot_in(root, plot, text_scale, None)
}

/// [`draw_plot_scaled`] against the vertical range `fixed` when it is given and usable
/// ([`y_view_in`]): the page's fixed axes. A curve that leaves it is cut at the frame and marked
/// (▲ at the top, ▼ at the bottom); describe the plot with [`crate::figures::with_y_range`].
pub fn draw_plot_in<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    plot: &Plot,
    text_scale: f64,
    fixed: Option<[f64; 2]>,
) -> Result<Frame, FigureError> {
    root.fill(&WHITE).map_err(err)?;
    let (w, _) = root.dim_in_pixel();
    let scale = (w as f64 / 640.0).clamp(0.5, 4.0);
    let px = |v: f64| (v * scale).round().max(1.0) as u32;
    let text_scale = if text_scale.is_finite() {
        text_scale.clamp(0.5, 4.0)
    } else {
        1.0
    };
    let tscale = scale * text_scale;
    let tpx = |v: f64| (v * tscale).round().max(1.0) as u32;
    // The title 16 px scaled, shrunk to the canvas's width where it would run past it (a phone at
    // its text scale): the same estimate as the axis label's below (0.6 em a character), never
    // below the legend's 10 px scaled.
    let title_chars = plot.title.chars().count().max(1) as f64;
    let title_px = tpx((16.0f64)
        .min(0.95 * w as f64 / (0.6 * title_chars * tscale))
        .max(10.0));
    let area = root.titled(&plot.title, (FONT, title_px)).map_err(err)?;
    let x = data_range(
        plot.series.iter().flat_map(|s| s.x.iter().copied()),
        plot.log_axes,
    );
    // The plotting area's size: the area under the title less the chart's margins and the
    // axes' rooms (as the chart builder below splits it).
    let (margin_px, x_axis_px, y_axis_px) = (
        px(10.0),
        tpx(40.0),
        tpx(if plot.log_axes { 66.0 } else { 58.0 }),
    );
    let top_axis_px = if plot.reciprocal_x_label.is_some() {
        tpx(40.0)
    } else {
        0
    };
    let (area_w, area_h) = area.dim_in_pixel();
    let plot_w = area_w as i32 - (margin_px + margin_px.max(tpx(15.0)) + y_axis_px) as i32;
    let plot_h = area_h as i32 - (2 * margin_px + x_axis_px + top_axis_px) as i32;
    let legend_font = [
        tpx(if plot.series.len() > 6 { 10.0 } else { 12.0 }),
        tpx(10.0),
    ];
    let legend = legend_layout(&area, plot, legend_font, tscale, plot_w)?;
    let [y0, y1] = y_view_in(plot, fixed);
    let mut y = y0..y1;
    if MODES_DRAWN && !plot.log_axes && plot.id == FigureId::Modes && fixed.is_none() {
        // Room above the stacked shapes for the legend: the data's top (a marker's dot, 5 px
        // scaled, on it) below the legend's box and its edge's gap, the shapes kept on at least
        // 40 % of the height.
        let room_px = legend.h + (2.0 * LEGEND_EDGE_PX * tscale + 5.0 * scale).round() as i32;
        let free = (1.0 - f64::from(room_px) / f64::from(plot_h.max(1))).clamp(0.4, 1.0);
        y = y.start..y.start + (y.end - y.start) / free;
    }
    let frame = Frame {
        area_px: [0; 4],
        x_range: [x.start, x.end],
        y_range: [y.start, y.end],
        log_axes: plot.log_axes,
    };
    let mut builder = ChartBuilder::on(&area);
    // On the right, room for half the last tick label, centred on the frame's edge (four
    // characters at 0.6 em of the ticks' 12 px scaled): "200" ran past a phone's canvas.
    builder
        .margin(margin_px)
        .margin_right(margin_px.max(tpx(15.0)))
        .top_x_label_area_size(top_axis_px)
        .x_label_area_size(x_axis_px)
        .y_label_area_size(y_axis_px);
    let label_style = (FONT, tpx(12.0));
    // The axis labels' font, 13 px scaled, shrunk where the vertical one would not fit the
    // plot's height: at a large text scale on a narrow canvas (a phone, the walkthrough's panel
    // beside the figures) "peak acceleration / track displacement (g per ft)" would otherwise
    // run past the frame and be cut. An estimate (0.6 em a character of the sans-serif font
    // against the plotting area's height), never below the legend's 10 px scaled, so the
    // smallest plot text stays what the page asks for.
    // Bytes, not characters: a few non-ASCII ones (², ·) count double, which errs on the side of fitting.
    let y_chars = plot.y_label.len().max(1) as f64;
    let desc_px = tpx((13.0f64)
        .min(f64::from(plot_h) / (0.6 * y_chars * tscale))
        .max(10.0));
    macro_rules! draw_on {
        ($chart:expr) => {{
            let mut chart = $chart;
            let mut mesh = chart.configure_mesh();
            mesh.x_desc(plot.x_label.as_str())
                .y_desc(plot.y_label.as_str())
                .label_style(label_style)
                .axis_desc_style((FONT, desc_px))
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
            let (xr, yr) = chart.plotting_area().get_pixel_range();
            let to_px = |p: (f64, f64)| {
                let (a, b) = chart.backend_coord(&p);
                (a - xr.start, b - yr.start)
            };
            draw_content(
                &chart.plotting_area().strip_coord_spec(),
                &to_px,
                plot,
                &frame,
                &legend,
                scale,
                text_scale,
            )?;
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
                .axis_desc_style((FONT, tpx(13.0)))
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
