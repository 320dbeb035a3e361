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
