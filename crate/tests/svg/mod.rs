//! What the figure tests that read a drawn SVG share: those tests run natively only (plotters
//! measures SVG text with a canvas, and under node there is no document), so each is declared
//! through [`native_svg_test!`], which ignores it in wasm with that reason (tools/test-counts.mjs
//! lists them as native only); and [`draw_svg`] draws a plot as the page's export does.
//! (Not every test file that shares this module uses every helper.)

/// A `#[test]` that reads a drawn SVG: its body runs natively, and in wasm the test is ignored
/// with the reason (the one prologue every such test had).
#[macro_export]
macro_rules! native_svg_test {
    ($(#[$meta:meta])* fn $name:ident() $body:block) => {
        $(#[$meta])*
        #[test]
        #[cfg_attr(
            target_arch = "wasm32",
            ignore = "plotters measures text with a canvas: no document under node"
        )]
        fn $name() {
            #[cfg(not(target_arch = "wasm32"))]
            $body
        }
    };
}

/// `plot` drawn as an SVG document of 1280 × 794 pixels (the page's export size) with its text
/// `text_scale` times larger: the document and where the plotting area landed.
#[cfg(not(target_arch = "wasm32"))]
#[allow(dead_code)]
pub fn draw_svg(
    plot: &railcar::figures::Plot,
    text_scale: f64,
) -> (String, railcar::figures::Frame) {
    use plotters::prelude::*;
    let mut svg = String::new();
    let frame = {
        let root = SVGBackend::with_string(&mut svg, (1280, 794)).into_drawing_area();
        railcar::figures::draw_plot_scaled(&root, plot, text_scale).unwrap()
    };
    (svg, frame)
}
