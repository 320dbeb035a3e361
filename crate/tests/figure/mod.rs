//! What the figure tests share: the draft they draw most figures in ([`draft`], [`plot`]); and,
//! for the tests that read a drawn SVG, [`native_svg_test!`] (the one cfg/ignore prologue:
//! such a test runs natively only, since plotters measures SVG text with a canvas and under
//! node there is no document; tools/test-counts.mjs lists each as native only), [`draw_svg`]
//! (a plot drawn as the page's export draws it) and the readers of the drawn document
//! ([`attribute`], [`points`], [`polylines`], [`font_sizes`]). Everything here compiles on both
//! targets, so that a test's helpers need no cfg of their own. (Not every test file that shares
//! this module uses every helper.)
#![allow(dead_code)]

use railcar::figures::{figure_plot, Frame, Plot};
use railcar::{CarParameters, FigureSettings, Units};

/// A `#[test]` that reads a drawn SVG: it runs natively, and in wasm it is compiled but ignored
/// with the reason.
#[macro_export]
macro_rules! native_svg_test {
    ($(#[$meta:meta])* fn $name:ident() $body:block) => {
        $(#[$meta])*
        #[test]
        #[cfg_attr(
            target_arch = "wasm32",
            ignore = "plotters measures text with a canvas: no document under node"
        )]
        fn $name() $body
    };
}

/// The settings the tests draw their figures in: a draft of 41 points.
pub fn draft() -> FigureSettings {
    FigureSettings {
        points: 41,
        draft: true,
        ..FigureSettings::default()
    }
}

/// The paper model's figure `id` of `p` in the [`draft`], US units.
pub fn plot(id: &str, p: &CarParameters) -> Plot {
    figure_plot(id, p, &draft(), Units::Us).unwrap()
}

/// `plot` drawn as an SVG document of 1280 × 794 pixels (the page's export size) with its text
/// `text_scale` times larger: the document and where the plotting area landed.
pub fn draw_svg(plot: &Plot, text_scale: f64) -> (String, Frame) {
    draw_svg_sized(plot, (1280, 794), text_scale)
}

/// [`draw_svg`] on a document of `size` pixels (a phone's canvas: 720 wide at its text scale).
pub fn draw_svg_sized(plot: &Plot, size: (u32, u32), text_scale: f64) -> (String, Frame) {
    use plotters::prelude::*;
    let mut svg = String::new();
    let frame = {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        railcar::figures::draw_plot_scaled(&root, plot, text_scale).unwrap()
    };
    (svg, frame)
}

/// The value of attribute `name` in `element` (an element's text from its name on, e.g. what
/// follows a `<rect`), if it has one.
pub fn attribute<'a>(element: &'a str, name: &str) -> Option<&'a str> {
    let at = element.find(&format!(" {name}=\""))? + name.len() + 3;
    element[at..].split('"').next()
}

/// The (x, y) pairs of a `<polyline>`'s or `<polygon>`'s `points`, pixels.
pub fn points(element: &str) -> Vec<(f64, f64)> {
    attribute(element, "points")
        .unwrap()
        .split_whitespace()
        .map(|xy| {
            let (x, y) = xy.split_once(',').unwrap();
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect()
}

/// Each `<tag …>` element of `svg` whose opening tag has attribute `name` = `value` (the text
/// from the tag's name on).
pub fn elements_with<'a>(svg: &'a str, tag: &str, name: &str, value: &str) -> Vec<&'a str> {
    svg.split(&format!("<{tag}"))
        .skip(1)
        .filter(|e| attribute(e.split('>').next().unwrap(), name) == Some(value))
        .collect()
}

/// The points of each `<polyline>` stroked in `colour` (e.g. "#C83C1E").
pub fn polylines(svg: &str, colour: &str) -> Vec<Vec<(f64, f64)>> {
    elements_with(svg, "polyline", "stroke", colour)
        .into_iter()
        .map(points)
        .collect()
}

/// The font sizes of the `<text>` elements whose content is `text`.
pub fn font_sizes(svg: &str, text: &str) -> Vec<f64> {
    svg.split("<text")
        .skip(1)
        .filter(|t| {
            t.split('>')
                .nth(1)
                .is_some_and(|c| c.trim_start().starts_with(text))
        })
        .filter_map(|t| attribute(t, "font-size")?.parse().ok())
        .collect()
}
