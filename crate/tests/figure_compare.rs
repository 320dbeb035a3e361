//! Compare (issue 12): another design's curves drawn under a figure as ghosts: the same thick
//! curves as that design's own figure, thin, grey, without symbols, named after the design;
//! the current design's curves unchanged and drawn over them; the legend names each design
//! once. Runs natively and in wasm (the SVG check natively).
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

mod svg;

use railcar::figures::{figure_plot, off_scale, with_ghosts, Plot};
use railcar::{CarParameters, FigureSettings, Units};

fn fig(id: &str, p: &CarParameters) -> Plot {
    let s = FigureSettings {
        points: 41,
        draft: true,
        ..FigureSettings::default()
    };
    figure_plot(id, p, &s, Units::Us).unwrap()
}

fn softer() -> CarParameters {
    CarParameters {
        ns: 0.12,
        fg_hz: 5.0,
        ..CarParameters::PAPER
    }
}

#[test]
fn ghosts_are_the_other_designs_thick_curves_in_grey() {
    let current = fig("10a", &softer());
    let paper = fig("10a", &CarParameters::PAPER);
    let both = with_ghosts(current.clone(), &[("paper’s car", &paper)]);
    let ghosts: Vec<_> = both.series.iter().filter(|s| s.ghost).collect();
    let thick: Vec<_> = paper.series.iter().filter(|s| !s.faint).collect();
    assert_eq!(ghosts.len(), thick.len());
    for (g, s) in ghosts.iter().zip(&thick) {
        assert_eq!(g.name, format!("paper’s car: {}", s.name));
        assert_eq!((&g.x, &g.y), (&s.x, &s.y), "{}", g.name);
        assert!(
            g.style.mark.is_none() && g.style.dash == s.style.dash,
            "{}",
            g.name
        );
        assert!(
            g.colour[0] == g.colour[1] && g.colour[1] == g.colour[2],
            "grey: {:?}",
            g.colour
        );
        assert!(g.width < s.width);
    }
    // The current design's own curves follow, unchanged, so they are drawn over the ghosts.
    assert_eq!(&both.series[ghosts.len()..], &current.series[..]);
    assert!(both
        .description
        .ends_with("Thin grey: the same curves for paper’s car."));
    // Ghosts are references: they never count as the figure's curves off scale.
    let fig9 = with_ghosts(
        fig("9", &softer()),
        &[("paper’s car", &fig("9", &CarParameters::PAPER))],
    );
    assert!(off_scale(&fig9)
        .iter()
        .all(|o| !o.series.starts_with("paper’s car")));
    // No ghost, no change.
    assert_eq!(with_ghosts(current.clone(), &[]), current);
}

native_svg_test! {
    fn the_legend_names_each_ghost_design_once() {
        let a = fig("10a", &CarParameters::PAPER);
        let b = fig(
            "10a",
            &CarParameters {
                ns: 0.05,
                ..CarParameters::PAPER
            },
        );
        let plot = with_ghosts(fig("10a", &softer()), &[("design A", &a), ("design B", &b)]);
        let (svg, _) = svg::draw_svg(&plot, 1.0);
        for name in ["design A", "design B"] {
            assert_eq!(svg.matches(&format!(">\n{name}\n<")).count(), 1, "{name}");
        }
        // The grey of the first ghost is drawn (#787878).
        assert!(svg.contains("stroke=\"#787878\""));
    }
}
