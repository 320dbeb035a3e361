//! A laid-out figure: named series, markers and axes in display units, with a text
//! description; and where a drawn plot landed.

use crate::figures::FigureId;
use serde::{Deserialize, Serialize};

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
    fn ticks_round_to_a_thousandth_without_a_trailing_zero() {
        assert_eq!(fmt_tick(110.0), "110");
        assert_eq!(fmt_tick(177.02784), "177.028");
        assert_eq!(fmt_tick(0.0004), "0");
        assert_eq!(fmt_tick(2.5), "2.5");
    }
}
