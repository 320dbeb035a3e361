//! Compare (issue 12): another design's curves drawn under a figure as ghosts: the same thick
//! curves as that design's own figure, thin, grey, without symbols, named after the design;
//! the current design's curves unchanged and drawn over them; the legend names each design
//! once. On the extended car's geometric filters a design's own trucks and axles (a closed
//! form), none for a car without the delay (said why); on its mode shapes each design's modes on
//! the rows of the modes led by the same coordinate, at the signs of those modes. Runs natively and in wasm (the SVG check
//! natively).
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

mod figure;

use railcar::extended::{Dof, ExtendedCar};
use railcar::figures::{
    extended_figure_plot, match_mode_signs, mode_rows, off_scale, with_ghost_designs, with_ghosts,
    CarModel, Plot, Series, MODES_GHOSTS, MODE_SPACING, NO_DELAY_FILTERS,
};
use railcar::{mode_figure, CarParameters, ModeLine, Units, FT_S_PER_MPH};

fn softer() -> CarParameters {
    CarParameters {
        ns: 0.12,
        fg_hz: 5.0,
        ..CarParameters::PAPER
    }
}

#[test]
fn ghosts_are_the_other_designs_thick_curves_in_grey() {
    let current = figure::plot("10a", &softer());
    let paper = figure::plot("10a", &CarParameters::PAPER);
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
        figure::plot("9", &softer()),
        &[("paper’s car", &figure::plot("9", &CarParameters::PAPER))],
    );
    assert!(off_scale(&fig9)
        .iter()
        .all(|o| !o.series.starts_with("paper’s car")));
    // No ghost, no change.
    assert_eq!(with_ghosts(current.clone(), &[]), current);
}

native_svg_test! {
    fn the_legend_names_each_ghost_design_once() {
        let a = figure::plot("10a", &CarParameters::PAPER);
        let b = figure::plot(
            "10a",
            &CarParameters {
                ns: 0.05,
                ..CarParameters::PAPER
            },
        );
        let plot = with_ghosts(figure::plot("10a", &softer()), &[("design A", &a), ("design B", &b)]);
        let (svg, _) = figure::draw_svg(&plot, 1.0);
        for name in ["design A", "design B"] {
            assert_eq!(svg.matches(&format!(">\n{name}\n<")).count(), 1, "{name}");
        }
        // The grey of the first ghost is drawn (#787878).
        assert!(svg.contains("stroke=\"#787878\""));
    }
}

// --- the extended car's geometric filters and mode shapes (issue 12: ghosts on every figure) ---

/// Figure `id` of an extended car.
fn ext_fig(id: &str, car: &ExtendedCar) -> Plot {
    extended_figure_plot(id, car, &figure::draft(), Units::Us).unwrap()
}

/// `ghosts` (name, car) under figure `id` of the extended car `current`.
fn ext_ghosted(id: &str, current: &ExtendedCar, ghosts: &[(&str, CarModel)]) -> Plot {
    let (plot, model) = (ext_fig(id, current), CarModel::Extended(*current));
    with_ghost_designs(plot, id, &model, ghosts, &figure::draft(), Units::Us).unwrap()
}

fn thick(p: &Plot) -> Vec<&Series> {
    p.series.iter().filter(|s| !s.faint && !s.ghost).collect()
}

/// Figure `id` of `current` with `other` as the ghost "design A", and `other`'s own figure: the
/// ghosts are, in order, that figure's thick curves, named after the design (asserted here).
fn ghosted_as_own(id: &str, current: &ExtendedCar, other: &ExtendedCar) -> (Plot, Plot) {
    let plot = ext_ghosted(id, current, &[("design A", CarModel::Extended(*other))]);
    let own = ext_fig(id, other);
    let ghosts: Vec<&Series> = plot.series.iter().filter(|s| s.ghost).collect();
    assert_eq!(ghosts.len(), thick(&own).len(), "{id}");
    for (g, s) in ghosts.iter().zip(thick(&own)) {
        assert_eq!(g.name, format!("design A: {}", s.name));
        assert_eq!((&g.x, &g.y), (&s.x, &s.y), "{}", g.name);
    }
    (plot, own)
}

/// The paper's car with its pitch and the trucks' delay at 110 mph, and another design: its
/// trucks 20 ft from the ends (a spacing of 45 ft, not 60) on bogies with axles 8.5 ft apart.
fn two_delayed_cars() -> (ExtendedCar, ExtendedCar) {
    let current = ExtendedCar::paper_with_pitch_and_delay(110.0);
    let other = ExtendedCar {
        car: CarParameters {
            truck_ft: 20.0,
            ..CarParameters::PAPER
        },
        axle_spacing_ft: 8.5,
        ..current
    };
    (current, other)
}

#[test]
fn a_pinned_designs_filters_are_its_own_trucks_and_axles_in_grey() {
    let (current, other) = two_delayed_cars();
    // Its bounce, pitch and bogie-axle filters: its own figure's curves, named after it.
    let (plot, _) = ghosted_as_own("filters", &current, &other);
    let ghosts: Vec<&Series> = plot.series.iter().filter(|s| s.ghost).collect();
    assert_eq!(ghosts.len(), 3);
    // Its geometry, not the current car's: the bounce filter cos²(πfτ) with τ = l/V of its
    // own spacing l = L − 2x_t = 45 ft (a closed form, not the layout's function).
    let tau_s = 45.0 / (110.0 * FT_S_PER_MPH);
    let bounce = ghosts[0];
    for (f, y) in bounce.x.iter().zip(&bounce.y) {
        let expected = (std::f64::consts::PI * f * tau_s).cos().powi(2);
        assert!(
            (y.unwrap() - expected).abs() < 1e-12,
            "f = {f}: {y:?} vs {expected}"
        );
    }
    // The current car's curves follow, unchanged, and the description names the ghost.
    assert_eq!(
        &plot.series[ghosts.len()..],
        &ext_fig("filters", &current).series[..]
    );
    assert!(plot
        .description
        .ends_with("Thin grey: the same curves for design A."));
}

#[test]
fn a_design_without_the_delay_is_not_drawn_on_the_filters_and_the_description_says_why() {
    let (current, other) = two_delayed_cars();
    let in_phase = ExtendedCar {
        speed_mph: None,
        ..other
    };
    let plot = ext_ghosted(
        "filters",
        &current,
        &[
            ("paper’s car", CarModel::Paper(CarParameters::PAPER)),
            ("design B", CarModel::Extended(in_phase)),
        ],
    );
    assert!(plot.series.iter().all(|s| !s.ghost));
    assert_eq!(plot.series, ext_fig("filters", &current).series);
    for name in ["Paper’s car", "Design B"] {
        assert!(
            plot.description
                .contains(&format!("{name} {NO_DELAY_FILTERS}.")),
            "{}",
            plot.description
        );
    }
    assert!(NO_DELAY_FILTERS.contains("1 at every frequency") && NO_DELAY_FILTERS.contains("(0)"));
}

/// The label's dominant coordinate: "mode 2: 1.223 Hz, ζ = 0.049 (body pitch)" → "body pitch".
fn led_by(name: &str) -> &str {
    let open = name.rfind('(').unwrap();
    &name[open + 1..name.len() - 1]
}

#[test]
fn a_pinned_designs_modes_are_its_own_shapes_on_the_rows_of_the_same_modes() {
    // A design with more damping: its modes lead in the same order, so each is drawn on its own
    // row, exactly its own figure's line, named with its own frequency and damping.
    let current = ExtendedCar::manchester_benchmark_1(110.0);
    let damped = ExtendedCar {
        car: CarParameters {
            ns: 2.0 * current.car.ns,
            ..current.car
        },
        ..current
    };
    let (plot, own) = ghosted_as_own("modes", &current, &damped);
    let ghosts: Vec<&Series> = plot.series.iter().filter(|s| s.ghost).collect();
    // Its frequencies are not the current car's (the legend tells them apart).
    let current_plot = ext_fig("modes", &current);
    let current_names: Vec<&str> = thick(&current_plot)
        .iter()
        .map(|s| s.name.as_str())
        .collect();
    assert!(ghosts
        .iter()
        .any(|g| !current_names.contains(&&g.name["design A: ".len()..])));
    assert!(
        plot.description.contains(MODES_GHOSTS),
        "{}",
        plot.description
    );
    assert!(!plot.description.contains("Not drawn for"));
    // The description lists its modes, as the legend's names (the legend names the design once).
    let said: Vec<&str> = thick(&own).iter().map(|s| s.name.as_str()).collect();
    assert!(
        plot.description
            .contains(&format!("design A: {}.", said.join("; "))),
        "{}",
        plot.description
    );
}

#[test]
fn the_paper_cars_modes_sit_on_the_rows_of_the_modes_led_by_the_same_coordinate() {
    // The Manchester coach (pitch, bending, bogies) against the paper's car (bounce, pitch,
    // bending and the transformer): each of the paper car's modes on the row of the coach's mode
    // led by the same coordinate, its shape shifted there unchanged, its transformer's mode not
    // drawn (the coach has none); the other way round the coach's bogie modes are not drawn on
    // the paper car's figure, and the description names them.
    let coach = ExtendedCar::manchester_benchmark_1(110.0);
    let paper = ExtendedCar::paper();
    let plot = ext_ghosted(
        "modes",
        &coach,
        &[("paper’s car", CarModel::Paper(CarParameters::PAPER))],
    );
    let rows = |p: &Plot| -> Vec<(String, f64)> {
        thick(p)
            .iter()
            .map(|s| (s.name.clone(), s.y[0].unwrap()))
            .collect()
    };
    let coach_modes = rows(&ext_fig("modes", &coach));
    let paper_own = thick(&ext_fig("modes", &paper))
        .into_iter()
        .cloned()
        .collect::<Vec<_>>();
    let ghosts: Vec<&Series> = plot.series.iter().filter(|s| s.ghost).collect();
    assert!(!ghosts.is_empty());
    for g in &ghosts {
        let label = &g.name["paper’s car: ".len()..];
        let own_i = paper_own.iter().position(|s| s.name == label).unwrap();
        let row = ((g.y[0].unwrap() - paper_own[own_i].y[0].unwrap()) / MODE_SPACING + own_i as f64)
            .round() as usize;
        // The shape is the paper car's own, moved by whole rows.
        for (a, b) in g.y.iter().zip(&paper_own[own_i].y) {
            let shift = MODE_SPACING * (row as f64 - own_i as f64);
            assert!((a.unwrap() - b.unwrap() - shift).abs() < 1e-12, "{label}");
        }
        // On that row: the coach's mode led by the same coordinate.
        assert_eq!(
            led_by(&coach_modes[row].0),
            led_by(label),
            "{label} on row {row}"
        );
    }
    // Every paper mode found a row but its transformer's: the coach carries none, and the
    // description says so.
    assert_eq!(ghosts.len(), paper_own.len() - 1);
    assert!(
        plot.description.contains(
            "Not drawn for paper’s car (the current car has no mode led by the same coordinate): mode 3: 4.427 Hz, ζ = 0.094 (transformer)."
        ),
        "{}",
        plot.description
    );
    // The other way round: the coach's bogie modes have no row on the paper car's figure.
    let back = ext_ghosted("modes", &paper, &[("coach", CarModel::Extended(coach))]);
    let bogie_modes = coach_modes
        .iter()
        .filter(|(n, _)| n.contains("bogie"))
        .count();
    assert!(bogie_modes >= 2);
    assert_eq!(
        back.series.iter().filter(|s| s.ghost).count(),
        coach_modes.len() - bogie_modes
    );
    let note = back
        .description
        .split("Not drawn for coach (the current car has no mode led by the same coordinate): ")
        .nth(1)
        .unwrap_or_else(|| panic!("{}", back.description));
    assert_eq!(note.matches("bogie").count(), bogie_modes, "{note}");
}

#[test]
fn mode_rows_pair_the_kth_mode_led_by_each_coordinate() {
    let line = |dominant: Dof| ModeLine {
        f_hz: 1.0,
        damping_ratio: 0.1,
        oscillatory: true,
        dominant,
        body: vec![],
        transformer: None,
        bogies: vec![],
    };
    let own = [
        line(Dof::BodyBounce),
        line(Dof::BodyPitch),
        line(Dof::Transformer),
        line(Dof::Bending),
        line(Dof::Transformer),
    ];
    let other = [
        line(Dof::BodyBounce),
        line(Dof::Transformer),
        line(Dof::Transformer),
        line(Dof::Transformer),
        line(Dof::BogieBounce(0)),
        line(Dof::BodyPitch),
    ];
    assert_eq!(
        mode_rows(&own, &other),
        [Some(0), Some(2), Some(4), None, None, Some(1)]
    );
    // A bogie's mode is paired with a bogie's mode of the same kind, front or rear (a pair of
    // bogies' modes is their sum and difference; which bogie leads is chance).
    let own = [
        line(Dof::BogieBounce(0)),
        line(Dof::BogieBounce(0)),
        line(Dof::BogiePitch(1)),
    ];
    let other = [
        line(Dof::BogieBounce(1)),
        line(Dof::BogiePitch(0)),
        line(Dof::BogieBounce(0)),
    ];
    assert_eq!(mode_rows(&own, &other), [Some(0), Some(2), Some(1)]);
}

/// A mode's drawn body on `row` of the mode figure, the row's base taken off.
fn on_row(s: &Series, row: usize) -> Vec<f64> {
    let base = MODE_SPACING * row as f64;
    s.y.iter().map(|v| v.unwrap() - base).collect()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(p, q)| p * q).sum()
}

#[test]
fn a_pinned_designs_mode_is_drawn_with_the_sign_of_the_current_mode_on_its_row() {
    // The review's case: the paper's car with pitch and the trucks' delay, a design pinned at
    // f_g = 4.65 Hz, the current car's f_g moved (3.5 Hz as reported, and stiffer mounts). An
    // eigenvector's sign is the solver's chance: natively the pinned car's transformer and
    // bending modes come out mirrored against the current car's at f_g = 5.5 and 6.5 Hz (the
    // pitch, reported from the page, at 3.5 Hz). Every ghost is the pinned car's own shape at
    // one sign or the other, its body overlapping the current mode on its row positively; at
    // least one had to be turned (so the test fails without the turn).
    let pinned = ExtendedCar::paper_with_pitch_and_delay(110.0);
    let own_plot = ext_fig("modes", &pinned);
    let own = thick(&own_plot);
    let mut turned = Vec::new();
    for fg_hz in [3.5, 5.5, 6.5] {
        let current = ExtendedCar {
            car: CarParameters {
                fg_hz,
                ..pinned.car
            },
            ..pinned
        };
        let plot = ext_ghosted(
            "modes",
            &current,
            &[("design A", CarModel::Extended(pinned))],
        );
        let current_plot = ext_fig("modes", &current);
        let current_modes = thick(&current_plot);
        let ghosts: Vec<&Series> = plot.series.iter().filter(|s| s.ghost).collect();
        assert_eq!(ghosts.len(), own.len());
        for g in &ghosts {
            let label = &g.name["design A: ".len()..];
            let i = own.iter().position(|s| s.name == label).unwrap();
            // Each shape lies within ±1 of its row's base, the rows MODE_SPACING apart.
            let row = (g.y[0].unwrap() / MODE_SPACING).round() as usize;
            let (shape, mine) = (on_row(g, row), on_row(own[i], i));
            let current_shape = on_row(current_modes[row], row);
            assert!(
                dot(&shape, &current_shape) > 0.0,
                "f_g {fg_hz} Hz: {label} on row {row} mirrored against {}",
                current_modes[row].name
            );
            let same = shape.iter().zip(&mine).all(|(a, b)| (a - b).abs() < 1e-12);
            let negated = shape.iter().zip(&mine).all(|(a, b)| (a + b).abs() < 1e-12);
            assert!(same || negated, "{label}: its own shape at either sign");
            if negated && !same {
                // Drawn as its own figure has it, it would be mirrored.
                assert!(dot(&mine, &current_shape) < 0.0, "{label}");
                turned.push(format!("f_g {fg_hz} Hz: {label}"));
            }
        }
    }
    assert!(!turned.is_empty(), "no ghost was turned");
}

#[test]
fn match_mode_signs_turns_a_negated_mode_back_and_leaves_the_rest() {
    // A car's modes against themselves with one negated (body, transformer, bogies): that one
    // comes back to the current sign, the others are untouched, and a mode with no row stays
    // negated.
    let car = ExtendedCar::manchester_benchmark_1(110.0);
    let own = mode_figure(&car, 41).unwrap().modes;
    let negate = |m: &ModeLine| ModeLine {
        body: m.body.iter().map(|v| -v).collect(),
        transformer: m.transformer.map(|(x, v)| (x, -v)),
        bogies: m.bogies.iter().map(|&(x, v)| (x, -v)).collect(),
        ..m.clone()
    };
    assert!(own.len() >= 3 && !own[1].bogies.is_empty());
    let mut other = own.clone();
    other[1] = negate(&own[1]);
    other[2] = negate(&own[2]);
    let rows: Vec<Option<usize>> = (0..own.len())
        .map(|i| if i == 2 { None } else { Some(i) })
        .collect();
    match_mode_signs(&own, &mut other, &rows);
    assert_eq!(other[0], own[0]);
    assert_eq!(other[1], own[1]);
    assert_eq!(other[2], negate(&own[2]));
    assert_eq!(&other[3..], &own[3..]);
}
