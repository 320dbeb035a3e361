//! A plot as a file: an SVG document (drawn by [`draw_plot`]) or its series as CSV.

use crate::figures::draw::draw_plot;
use crate::figures::plot::{FigureError, Plot, Series};
use plotters::prelude::*;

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::car::CarParameters;
    use crate::figures::all_plots;
    use crate::study::FigureSettings;
    use crate::units::Units;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn csv_has_a_row_per_x_value_for_every_figure() {
        let s = FigureSettings {
            points: 21,
            ..FigureSettings::default()
        };
        for plot in all_plots(&CarParameters::PAPER, &s, Units::Si).unwrap() {
            let csv = plot_csv(&plot);
            let first = &plot.series[0];
            let shared = plot.series.iter().take_while(|s| s.x == first.x).count();
            let table = csv.split("\n\n").next().unwrap();
            assert_eq!(table.lines().count(), 1 + first.x.len(), "{}", plot.id);
            let header = table.lines().next().unwrap();
            assert_eq!(
                header.matches("\",\"").count(),
                shared,
                "{}: {header}",
                plot.id
            );
        }
    }

    // Under wasm, plotters measures text with the page's canvas (extra.rs refuses an SVG
    // without a document): the browser test of the SVG export covers it there.
    #[test]
    #[cfg_attr(
        target_arch = "wasm32",
        ignore = "plotters measures text with a canvas: no document under node"
    )]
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
