//! A laid-out figure: named series, markers and axes in display units, with a text
//! description; and where a drawn plot landed.

use crate::figures::FigureId;
use serde::{Deserialize, Serialize};

/// A curve's line pattern.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Dash {
    #[default]
    Solid,
    /// Long dashes (12 px on, 6 off at a 640-pixel-wide figure).
    Dashed,
    /// Short dashes (3 on, 4 off).
    Dotted,
    /// Medium dashes (7 on, 3 off).
    Medium,
}

/// A point symbol drawn along a curve, in its legend and at its marked points.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mark {
    Circle,
    Square,
    Diamond,
    Cross,
}

/// How a curve is drawn beside its colour, so that the locations read apart in grey print, on
/// a projector and to a colour-blind eye: its pattern, its symbol (every few points), and
/// whether its name is written on the line itself (the comfort boundaries of Fig. 14).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Style {
    pub dash: Dash,
    pub mark: Option<Mark>,
    #[serde(default)]
    pub label_on_line: bool,
}

impl Style {
    /// A solid line without symbols.
    pub const PLAIN: Style = Style {
        dash: Dash::Solid,
        mark: None,
        label_on_line: false,
    };
    /// The car end (the extended car's front end): solid, circles.
    pub const END: Style = Style {
        dash: Dash::Solid,
        mark: Some(Mark::Circle),
        label_on_line: false,
    };
    /// The car centre: long dashes, squares.
    pub const CENTRE: Style = Style {
        dash: Dash::Dashed,
        mark: Some(Mark::Square),
        label_on_line: false,
    };
    /// The transformer: short dashes, diamonds.
    pub const TRANSFORMER: Style = Style {
        dash: Dash::Dotted,
        mark: Some(Mark::Diamond),
        label_on_line: false,
    };
    /// The extended car's rear end: medium dashes, crosses.
    pub const REAR: Style = Style {
        dash: Dash::Medium,
        mark: Some(Mark::Cross),
        label_on_line: false,
    };
}

/// One named curve; `None` leaves a gap (a peak that does not exist there, or is unbounded).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Series {
    pub name: String,
    pub colour: [u8; 3],
    /// Line width in pixels at a 640-pixel-wide figure.
    pub width: f64,
    /// A thin peak curve drawn under its maximum function.
    pub faint: bool,
    /// Its pattern and symbol (a solid line without symbols when absent).
    #[serde(default)]
    pub style: Style,
    /// A reference curve of another design (a pinned one, the paper's car), drawn thin and
    /// grey under the current design's: its name is "design: curve", and the legend names the
    /// design once.
    #[serde(default)]
    pub ghost: bool,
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
    pub id: FigureId,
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

/// The values' range, finite ones only (positive ones only on log axes); a unit range when
/// there are none.
pub(crate) fn data_range(values: impl Iterator<Item = f64>, log: bool) -> [f64; 2] {
    let (lo, hi) = values
        .filter(|v| v.is_finite() && (!log || *v > 0.0))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
            (l.min(v), h.max(v))
        });
    match (lo.is_finite() && hi > lo, log) {
        (true, _) => [lo, hi],
        (false, true) => [1e-3, 1.0],
        (false, false) => [0.0, 1.0],
    }
}

/// The vertical range a plot shows, before the mode figure's room for its legend: on log axes
/// the data's; on linear axes from zero (or the lowest value, if below) to the highest value or
/// three times the highest marked minimum, whichever is lower, plus 6 % headroom. Near zero
/// damping a peak grows without bound (Fig. 9's transformer reaches 2·10⁷ g²/Hz per unit K at
/// n_s → 0): the cap keeps the minima readable, and what rises above it is cut at the frame
/// and marked ([`off_scale`]).
pub fn y_view(plot: &Plot) -> [f64; 2] {
    y_view_in(plot, None)
}

/// [`y_view`], or `fixed` when it is a usable range (finite, `lo < hi`, and `lo > 0` on log
/// axes): the axes a user froze (the page's "fixed axes", issue 12), so that a change is seen
/// against the same axes; what then leaves the plot is cut and marked as any curve above the
/// top is ([`off_scale_in`]).
pub fn y_view_in(plot: &Plot, fixed: Option<[f64; 2]>) -> [f64; 2] {
    if let Some([lo, hi]) = fixed {
        if lo.is_finite() && hi.is_finite() && lo < hi && (!plot.log_axes || lo > 0.0) {
            return [lo, hi];
        }
    }
    let values = plot
        .series
        .iter()
        .flat_map(|s| s.y.iter().flatten().copied())
        .chain(plot.markers.iter().map(|m| m.y));
    let [lo, hi] = data_range(values, plot.log_axes);
    if plot.log_axes {
        return [lo, hi];
    }
    if plot.id == FigureId::Front {
        // Around the front, not from zero: the compromise is in the differences.
        let pad = 0.06 * (hi - lo);
        return [lo - pad, hi + pad];
    }
    // Not on the mode figure, whose markers are masses on stacked shapes.
    let marked = if plot.id == FigureId::Modes {
        0.0
    } else {
        plot.markers.iter().map(|m| m.y).fold(0.0, f64::max)
    };
    let top = if marked > 0.0 {
        hi.min(3.0 * marked)
    } else {
        hi
    };
    let bottom = lo.min(0.0);
    [bottom, top + 0.06 * (top - bottom)]
}

/// A curve that rises above its plot's vertical range: drawn up to the frame and marked there.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OffScale {
    /// The series' name.
    pub series: String,
    /// Its highest value and where (the first such x).
    pub x: f64,
    pub y: f64,
    /// A thin peak curve (under its maximum function).
    pub faint: bool,
}

/// Every series of `plot` that leaves its vertical range ([`y_view`]) at the top, with its
/// true maximum.
pub fn off_scale(plot: &Plot) -> Vec<OffScale> {
    off_scale_in(plot, None)
}

/// [`off_scale`] against the vertical range [`y_view_in`]`(plot, fixed)`.
pub fn off_scale_in(plot: &Plot, fixed: Option<[f64; 2]>) -> Vec<OffScale> {
    let top = y_view_in(plot, fixed)[1];
    plot.series
        .iter()
        .filter(|s| !s.ghost)
        .filter_map(|s| {
            let (x, y) =
                s.x.iter()
                    .zip(&s.y)
                    .filter_map(|(&x, y)| y.filter(|v| v.is_finite()).map(|v| (x, v)))
                    .fold(None, |best: Option<(f64, f64)>, (x, v)| match best {
                        Some((_, b)) if b >= v => best,
                        _ => Some((x, v)),
                    })?;
            (y > top).then(|| OffScale {
                series: s.name.clone(),
                x,
                y,
                faint: s.faint,
            })
        })
        .collect()
}

/// `plot`'s description begun with what to look for ([`FigureId::look_for`]) and ended with
/// the curves that leave it at the top: each thick curve's true maximum and where, the number
/// of thin ones, and the axis top.
pub(crate) fn note_off_scale(mut plot: Plot) -> Plot {
    plot.description = format!(
        "What to look for: {} {}",
        plot.id.look_for(),
        plot.description
    );
    let sentence = off_scale_sentence(&plot, None);
    plot.description = format!("{}{sentence}", plot.description.trim_end());
    plot
}

/// The start of the sentence [`off_scale_sentence`] writes.
const OFF_SCALE_OPENING: &str = " Off scale (cut at the axis ";

/// The sentence that ends a description when curves leave the vertical range
/// [`y_view_in`]`(plot, fixed)`: each thick curve's true maximum and where, the number of thin
/// ones, and the axis top (empty when none leaves it).
fn off_scale_sentence(plot: &Plot, fixed: Option<[f64; 2]>) -> String {
    let off = off_scale_in(plot, fixed);
    if off.is_empty() {
        return String::new();
    }
    let top = y_view_in(plot, fixed)[1];
    let x_name = plot
        .x_label
        .split(" (")
        .next()
        .unwrap_or_default()
        .to_string();
    let mut parts: Vec<String> = off
        .iter()
        .filter(|o| !o.faint)
        .map(|o| {
            format!(
                "{} rises to {} at {x_name} = {}",
                o.series,
                fmt_sig(o.y),
                fmt_sig(o.x)
            )
        })
        .collect();
    let thin = off.iter().filter(|o| o.faint).count();
    if thin > 0 {
        let highest = off
            .iter()
            .filter(|o| o.faint)
            .map(|o| o.y)
            .fold(f64::NEG_INFINITY, f64::max);
        parts.push(format!(
            "{thin} thin peak curve{} up to {}",
            if thin == 1 { "" } else { "s" },
            fmt_sig(highest)
        ));
    }
    format!(
        "{OFF_SCALE_OPENING}top, {}, and marked ▲ where they leave it): {}.",
        fmt_sig(top),
        parts.join("; ")
    )
}

/// `plot` described against the fixed vertical range `range` (the page's "fixed axes"): the
/// off-scale sentence of its own axes replaced by that of `range` ([`off_scale_in`]), and a
/// sentence saying the axes are fixed. Draw it with the same range
/// ([`crate::figures::draw_plot_in`], [`crate::figures::plot_svg_in`]). A range
/// [`y_view_in`] would not use leaves the plot as it is.
pub fn with_y_range(mut plot: Plot, range: [f64; 2]) -> Plot {
    if y_view_in(&plot, Some(range)) != range {
        return plot;
    }
    if let Some(at) = plot.description.find(OFF_SCALE_OPENING) {
        plot.description.truncate(at);
    }
    let sentence = off_scale_sentence(&plot, Some(range));
    plot.description = format!(
        "{}{sentence} Axes fixed: vertical axis from {} to {}.",
        plot.description.trim_end(),
        fmt_sig(range[0]),
        fmt_sig(range[1])
    );
    plot
}

/// A value to four significant digits: 55.21, 0.004652, 2.013e7.
pub(crate) fn fmt_sig(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let e = v.abs().log10().floor() as i32;
    if !(-4..6).contains(&e) {
        let m = v / 10f64.powi(e);
        let m = format!("{:.3}", m);
        let m = m.trim_end_matches('0').trim_end_matches('.');
        return format!("{m}e{e}");
    }
    let decimals = (3 - e).max(0) as usize;
    let t = format!("{v:.decimals$}");
    if t.contains('.') {
        t.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        t
    }
}

/// Grey shades of the ghost designs, in turn.
const GHOST_GREYS: [[u8; 3]; 4] = [
    [120, 120, 120],
    [160, 160, 160],
    [95, 95, 95],
    [185, 185, 185],
];

/// `plot` with the curves of other designs drawn under it as ghosts: of each `(name, plot)` (the
/// same figure for another car, laid out in the same units), every thick curve, thin and grey
/// in its own pattern without symbols, named "name: curve". The current design's curves are
/// drawn over them (ghosts first), and the description names the ghosts.
pub fn with_ghosts(mut plot: Plot, ghosts: &[(&str, &Plot)]) -> Plot {
    if ghosts.is_empty() {
        return plot;
    }
    let mut series = Vec::new();
    for (i, (name, other)) in ghosts.iter().enumerate() {
        for s in other
            .series
            .iter()
            .filter(|s| !s.faint && !s.ghost && !s.style.label_on_line)
        {
            series.push(Series {
                name: format!("{name}: {}", s.name),
                colour: GHOST_GREYS[i % GHOST_GREYS.len()],
                width: 1.25,
                faint: false,
                style: Style {
                    mark: None,
                    ..s.style
                },
                ghost: true,
                x: s.x.clone(),
                y: s.y.clone(),
            });
        }
    }
    series.append(&mut plot.series);
    plot.series = series;
    let names: Vec<&str> = ghosts.iter().map(|g| g.0).collect();
    plot.description = format!(
        "{} Thin grey: the same curves for {}.",
        plot.description.trim_end(),
        names.join(", ")
    );
    plot
}

/// A tick value rounded to a thousandth (wavelengths of 1 ft and up on Fig. 7); also how the
/// descriptions quote a value.
pub(crate) fn fmt_tick(v: f64) -> String {
    format!("{}", (v * 1e3).round() / 1e3)
        .trim_end_matches(".0")
        .to_string()
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn a_plot_keeps_its_id_string_through_json() {
        // The worker sends the Pareto front's plot to the page as JSON, and the page sends it
        // back to be drawn: the id stays the string the page matches ("front", "10a").
        let json = r#"{"id":"front","title":"t","x_label":"x","y_label":"y","log_axes":false,
            "series":[{"name":"s","colour":[1,2,3],"width":1.0,"faint":false,"x":[0.0,1.0],
            "y":[null,2.0]}],"markers":[],"current_x":null,"description":"d",
            "reciprocal_x_label":null}"#;
        let plot: Plot = serde_json::from_str(json).unwrap();
        assert_eq!(plot.id, FigureId::Front);
        assert_eq!(plot.series[0].y, vec![None, Some(2.0)]);
        let back = serde_json::to_string(&Plot {
            id: FigureId::Fig10a,
            ..plot
        })
        .unwrap();
        assert!(back.starts_with(r#"{"id":"10a","title":"t""#), "{back}");
        let bad = json.replace("\"front\"", "\"13\"");
        assert!(serde_json::from_str::<Plot>(&bad).is_err());
    }

    #[test]
    fn four_significant_digits() {
        assert_eq!(fmt_sig(55.2149), "55.21");
        assert_eq!(fmt_sig(0.0046521), "0.004652");
        assert_eq!(fmt_sig(20_130_000.0), "2.013e7");
        assert_eq!(fmt_sig(-3.0), "-3");
        assert_eq!(fmt_sig(1234.56), "1235");
    }

    #[test]
    fn ticks_round_to_a_thousandth_without_a_trailing_zero() {
        assert_eq!(fmt_tick(110.0), "110");
        assert_eq!(fmt_tick(177.02784), "177.028");
        assert_eq!(fmt_tick(0.0004), "0");
        assert_eq!(fmt_tick(2.5), "2.5");
    }
}
