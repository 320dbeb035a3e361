//! Honest axes (issue 12): a curve that rises above a figure's vertical range is cut at the
//! frame, never drawn along it; a ▲ marks where it leaves; and the figure's description states
//! its true maximum, the one its CSV holds. Known cases: the paper's car on Fig. 4 (the car
//! end's maximum function against f_g reaches about 55 g/ft against an axis top near 35) and
//! Fig. 9 (the transformer's rms-band peak reaches about 2·10⁷ per unit K at n_s → 0).
//! Runs natively and in wasm (the SVG checks natively: plotters measures text with a canvas
//! in wasm).
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

mod figure;

use railcar::figures::{figure_plot, off_scale, plot_csv, y_view, Plot};
use railcar::{CarParameters, FigureSettings, Units};

fn paper_figure(id: &str) -> Plot {
    figure_plot(
        id,
        &CarParameters::PAPER,
        &FigureSettings::default(),
        Units::Us,
    )
    .unwrap()
}

/// The highest value of the CSV column whose header starts with `name`.
fn csv_max(plot: &Plot, name: &str) -> f64 {
    let csv = plot_csv(plot);
    let table = csv.split("\n\n").next().unwrap();
    let mut lines = table.lines();
    let header: Vec<&str> = lines.next().unwrap().split("\",\"").collect();
    let col = header
        .iter()
        .position(|h| h.trim_start_matches('"').starts_with(name))
        .unwrap_or_else(|| panic!("no column {name}: {header:?}"));
    lines
        .filter_map(|l| l.split(',').nth(col).and_then(|v| v.parse::<f64>().ok()))
        .fold(f64::NEG_INFINITY, f64::max)
}

/// The number the description gives after "`name` rises to ".
fn stated_max(plot: &Plot, name: &str) -> f64 {
    let key = format!("{name} rises to ");
    let at = plot
        .description
        .find(&key)
        .unwrap_or_else(|| panic!("{}: no \"{key}\" in {}", plot.id, plot.description));
    let rest = &plot.description[at + key.len()..];
    rest.split(' ').next().unwrap().parse().unwrap()
}

fn check_stated(id: &str, name: &str, at_least: f64, axis_top_below: f64) {
    let plot = paper_figure(id);
    let top = y_view(&plot)[1];
    assert!(top < axis_top_below, "Fig. {id}: axis top {top}");
    let truth = csv_max(&plot, name);
    assert!(truth > at_least, "Fig. {id}: {name} maximum {truth}");
    let stated = stated_max(&plot, name);
    assert!(
        ((stated - truth) / truth).abs() < 5e-4,
        "Fig. {id}: stated {stated}, CSV {truth}"
    );
    let off = off_scale(&plot);
    let o = off.iter().find(|o| o.series == name).expect("listed");
    assert_eq!(o.y, truth);
    assert!(plot.description.contains("Off scale (cut at the axis top"));
    // Every series listed off scale is above the top, and every one above it is listed.
    for s in &plot.series {
        let above = s.y.iter().flatten().any(|&v| v > top);
        assert_eq!(above, off.iter().any(|o| o.series == s.name), "{}", s.name);
    }
}

#[test]
fn fig4_states_the_car_ends_true_maximum() {
    check_stated("4", "car end maximum function", 50.0, 40.0);
}

#[test]
fn fig9_states_the_transformers_true_maximum() {
    check_stated("9", "transformer maximum function", 1e7, 100.0);
}

#[test]
fn a_figure_inside_its_range_says_nothing_of_scale() {
    // Fig. 3's transfer functions have no marked minimum: the axis follows the data.
    let plot = paper_figure("3");
    assert!(off_scale(&plot).is_empty());
    assert!(
        !plot.description.contains("Off scale"),
        "{}",
        plot.description
    );
}

/// Draws `plot` to SVG and checks the curves in `colour`: none runs along the top of the
/// plotting area, and a ▲ (a polygon filled in that colour, its tip on the frame) marks each
/// exit. Returns the number of marks.
fn check_cut(plot: &Plot, colour: &str) -> usize {
    let (svg, frame) = figure::draw_svg(plot, 1.0);
    let top_px = f64::from(frame.area_px[1]);
    let lines = figure::polylines(&svg, colour);
    assert!(!lines.is_empty(), "{}: no curve in {colour}", plot.id);
    for line in &lines {
        for w in line.windows(2) {
            assert!(
                !(w[0].1 <= top_px + 0.5 && w[1].1 <= top_px + 0.5),
                "{}: a segment along the top edge ({top_px} px): {w:?}",
                plot.id
            );
        }
    }
    // The ▲s: triangles (the transformer's diamonds, its symbol, have four corners).
    let marks: Vec<Vec<(f64, f64)>> = figure::elements_with(&svg, "polygon", "fill", colour)
        .into_iter()
        .map(figure::points)
        .filter(|m| m.len() == 3)
        .collect();
    for m in &marks {
        let tip_y = m[0].1;
        assert!(
            (tip_y - top_px).abs() <= 1.0,
            "{}: mark's tip at {tip_y}, top {top_px}",
            plot.id
        );
    }
    marks.len()
}

native_svg_test! {
    fn fig4_and_fig9_cut_their_curves_at_the_frame_and_mark_them() {
        // The car end (red) leaves Fig. 4's top; the transformer (green) Fig. 9's.
        assert!(check_cut(&paper_figure("4"), "#C83C1E") >= 1);
        assert!(check_cut(&paper_figure("9"), "#288C3C") >= 1);
    }
}
