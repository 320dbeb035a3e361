//! Figure looks (issue 12): each location is told apart by its line pattern and symbol as
//! well as its colour, the same in every figure and legend; Fig. 14's comfort boundaries are
//! labelled on their lines and not faint; a_w is in m/s² on its axes in US units too (the
//! unit of the text that quotes it and of ISO 2631-1); the Pareto plot's axes lie around its
//! front, not from zero; the text scale enlarges the plot text. Runs natively and in wasm (the
//! SVG checks natively: plotters measures text with a canvas in wasm).
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

mod figure;

use railcar::figures::{all_plots, figure_plot, y_view, Dash, Mark, Plot, Series, Style};
use railcar::{comfort_speed_figure, CarParameters, Units};

/// The paper's locations by the start of a series' name, with their line style.
const LOCATIONS: [(&str, Dash, Mark); 3] = [
    ("car end", Dash::Solid, Mark::Circle),
    ("car centre", Dash::Dashed, Mark::Square),
    ("transformer", Dash::Dotted, Mark::Diamond),
];

#[test]
fn every_location_curve_has_its_pattern_and_symbol_in_every_figure() {
    let mut seen = [0usize; 3];
    for units in [Units::Us, Units::Si] {
        for plot in all_plots(&CarParameters::PAPER, &figure::draft(), units).unwrap() {
            for s in &plot.series {
                for (i, (name, dash, mark)) in LOCATIONS.iter().enumerate() {
                    if s.name.starts_with(name) {
                        assert_eq!(s.style.dash, *dash, "Fig. {}: {}", plot.id, s.name);
                        // A thin peak curve under its maximum function has the pattern only.
                        let symbol = if s.faint { None } else { Some(*mark) };
                        assert_eq!(s.style.mark, symbol, "Fig. {}: {}", plot.id, s.name);
                        seen[i] += 1;
                    }
                }
            }
        }
    }
    // Figs. 3–6, 9–12 show all three; Fig. 14 the end and centre (current car).
    assert!(seen.iter().all(|&n| n >= 2 * 9), "{seen:?}");
    // Three distinct looks.
    let looks: Vec<(Dash, Mark)> = LOCATIONS.iter().map(|l| (l.1, l.2)).collect();
    assert!(looks[0] != looks[1] && looks[1] != looks[2] && looks[0] != looks[2]);
}

fn fig14(units: Units) -> Plot {
    figure_plot("14", &CarParameters::PAPER, &figure::draft(), units).unwrap()
}

fn boundaries(plot: &Plot) -> Vec<&Series> {
    plot.series
        .iter()
        .filter(|s| s.name.starts_with("ISO 2631"))
        .collect()
}

#[test]
fn fig14s_comfort_boundaries_are_labelled_dark_lines() {
    let plot = fig14(Units::Us);
    let lines = boundaries(&plot);
    assert!(
        !lines.is_empty(),
        "no boundary in range: {:?}",
        plot.series.iter().map(|s| &s.name).collect::<Vec<_>>()
    );
    for s in lines {
        assert!(s.style.label_on_line, "{}", s.name);
        assert!(!s.faint && s.width >= 1.5, "{}", s.name);
        // Dark grey: each channel at most 100 of 255 (it was 150, faint on a projector).
        assert!(
            s.colour.iter().all(|&c| c <= 100),
            "{}: {:?}",
            s.name,
            s.colour
        );
        // Drawn at the standard's value in m/s² on the m/s² axis.
        let v: f64 = s
            .name
            .trim_start_matches("ISO 2631: ")
            .trim_end_matches(" m/s²")
            .parse()
            .unwrap();
        assert!(
            s.y.iter().all(|y| (y.unwrap() - v).abs() < 1e-12),
            "{}",
            s.name
        );
    }
}

#[test]
fn a_w_is_in_m_s2_on_its_axes_in_either_system() {
    let s = figure::draft();
    let truth = comfort_speed_figure(&CarParameters::PAPER, &s);
    for units in [Units::Us, Units::Si] {
        let plot = fig14(units);
        assert!(
            plot.y_label.ends_with("(m/s²)"),
            "{units:?}: {}",
            plot.y_label
        );
        // The car end's curve is the study's a_w in m/s², unconverted.
        let end = plot
            .series
            .iter()
            .find(|s| s.name.starts_with("car end"))
            .unwrap();
        for (y, t) in end.y.iter().zip(&truth.cars[0].aw_m_s2[0]) {
            let (y, t) = (y.unwrap(), t.unwrap());
            assert!((y - t).abs() <= 1e-12 * t, "{units:?}: {y} against {t}");
        }
        let seats = figure_plot("13a", &CarParameters::PAPER, &s, units).unwrap();
        assert!(
            seats.y_label.ends_with("(m/s²)"),
            "{units:?}: {}",
            seats.y_label
        );
    }
}

#[test]
fn the_pareto_plots_axes_lie_around_its_front() {
    // A front between 9 and 12 (g/ft): the vertical axis starts near 9, not at 0.
    let json = r#"{"id":"front","title":"t","x_label":"x","y_label":"y","log_axes":false,
        "series":[{"name":"Pareto front","colour":[1,2,3],"width":1.0,"faint":false,
        "x":[10.0,10.5,11.0],"y":[12.0,10.0,9.0]}],"markers":[],"current_x":null,
        "description":"d","reciprocal_x_label":null}"#;
    let plot: Plot = serde_json::from_str(json).unwrap();
    let [lo, hi] = y_view(&plot);
    assert!(
        (lo - (9.0 - 0.18)).abs() < 1e-12 && (hi - (12.0 + 0.18)).abs() < 1e-12,
        "{lo}…{hi}"
    );
    // Every other linear figure keeps zero in view.
    let fig4 = figure::plot("4", &CarParameters::PAPER);
    assert_eq!(y_view(&fig4)[0], 0.0);
    // A plot sent without styles (an older worker's) reads as plain lines.
    assert_eq!(plot.series[0].style, Style::PLAIN);
}

/// `plot` drawn as the page's SVG export, its text `text_scale` times larger.
fn svg(plot: &Plot, text_scale: f64) -> String {
    figure::draw_svg(plot, text_scale).0
}

native_svg_test! {
    fn drawn_symbols_labels_and_text_scale() {
        let fig4 = figure::plot("4", &CarParameters::PAPER);
        let one = svg(&fig4, 1.0);
        // Circles for the end (red), squares for the centre (blue), diamonds for the
        // transformer (green), along the curves and in the legend.
        assert!(one.contains("<circle") && one.contains("fill=\"#C83C1E\""));
        assert!(!figure::elements_with(&one, "rect", "fill", "#1E5AC8").is_empty());
        assert!(!figure::elements_with(&one, "polygon", "fill", "#288C3C").is_empty());
        // The centre's dashes: many short blue lines.
        let dashes = figure::polylines(&one, "#1E5AC8").len();
        assert!(dashes > 20, "{dashes} blue lines");
        // Twice the text scale, twice the legend's font.
        let name = "car end maximum function";
        let (a, b) = (figure::font_sizes(&one, name), figure::font_sizes(&svg(&fig4, 2.0), name));
        assert!(!a.is_empty() && !b.is_empty(), "{a:?} {b:?}");
        assert!((b[0] / a[0] - 2.0).abs() < 0.1, "{a:?} → {b:?}");
        // Fig. 14's boundary names are written on the plot.
        let f14 = svg(&fig14(Units::Us), 1.0);
        for s in boundaries(&fig14(Units::Us)) {
            assert!(f14.contains(&s.name), "{} not on the plot", s.name);
        }
    }
}

/// The number that follows `label ` in the part of `text` after `from` (a figure's description
/// quoting a value at a marked place).
fn quoted(text: &str, from: &str, label: &str) -> f64 {
    let part = &text[text
        .find(from)
        .unwrap_or_else(|| panic!("no {from:?} in {text}"))..];
    let at = part
        .find(&format!("{label} "))
        .unwrap_or_else(|| panic!("no {label:?} after {from:?} in {text}"))
        + label.len()
        + 1;
    let number: String = part[at..]
        .chars()
        .take_while(|c| c.is_ascii_digit() || *c == '.' || *c == 'e' || *c == '-')
        .collect();
    number
        .parse()
        .unwrap_or_else(|_| panic!("{number:?} after {label:?} in {text}"))
}

#[test]
fn the_seat_figures_mark_and_quote_their_places_for_both_models() {
    use railcar::extended::ExtendedCar;
    use railcar::figures::extended_figure_plot;
    let s = figure::draft();
    // The paper's car and the coach (pitch, bogies, delay): the curves' seats at the ends and
    // the centre are the marked points; the text quotes the a_w and the rms at every point.
    let paper = |id: &str| figure_plot(id, &CarParameters::PAPER, &s, Units::Si).unwrap();
    let coach = ExtendedCar::manchester_benchmark_1(110.0);
    let extended = |id: &str| extended_figure_plot(id, &coach, &s, Units::Si).unwrap();
    type FigureOf<'a> = &'a dyn Fn(&str) -> Plot;
    let cases: [(&str, FigureOf, &[&str]); 2] = [
        ("paper", &paper, &["car end", "car centre", "transformer"]),
        (
            "extended",
            &extended,
            &["front end", "car centre", "rear end", "transformer"],
        ),
    ];
    for (model, plot_of, labels) in cases {
        let aw = plot_of("13a");
        let labels_drawn: Vec<&str> = aw.markers.iter().map(|m| m.label.as_str()).collect();
        assert_eq!(labels_drawn, labels.to_vec(), "{model}");
        let [rms, weighted] = [0, 1].map(|i| &aw.series[i]);
        assert!(weighted.name.contains("a_w"), "{model}: {}", weighted.name);
        let n = weighted.y.len();
        // The ends and the centre lie on the curve (an odd number of seats, one at L/2).
        let on_curve = [(0, 0), (1, n / 2)]
            .into_iter()
            .chain((labels.len() == 4).then_some((2, n - 1)));
        for (k, seat) in on_curve {
            let m = &aw.markers[k];
            assert!((m.x - weighted.x[seat]).abs() < 1e-9, "{model} {}", m.label);
            assert!(
                (m.y - weighted.y[seat].unwrap()).abs() <= 1e-12 * m.y,
                "{model}"
            );
            // Quoted to the display's few digits.
            let rms_quoted = quoted(&aw.description, "rms (m/s²): ", &m.label);
            let rms_drawn = rms.y[seat].unwrap();
            assert!(
                (rms_quoted - rms_drawn).abs() <= 0.01 * rms_drawn,
                "{model} {}: rms {rms_quoted} against {rms_drawn}",
                m.label
            );
        }
        for m in &aw.markers {
            let said = quoted(&aw.description, "a_w: ", &m.label);
            assert!(
                (said - m.y).abs() <= 0.01 * m.y,
                "{model} {}: a_w {said} against {}",
                m.label,
                m.y
            );
        }
        let wz = plot_of("13b");
        assert_eq!(wz.markers.len(), labels.len(), "{model}");
        for m in &wz.markers {
            let said = quoted(&wz.description, "along the car", &m.label);
            assert!((said - m.y).abs() <= 0.01 * m.y, "{model} {}", m.label);
        }
    }
}

/// A number attribute of an SVG element's text (`name="…"`).
fn attr(element: &str, name: &str) -> Option<f64> {
    let at = element.find(&format!(" {name}=\""))? + name.len() + 3;
    element[at..].split('"').next()?.parse().ok()
}

/// The legend's box in a drawn SVG, [x0, y0, x1, y1] pixels: its white, 85 % opaque rectangle.
fn legend_box(svg: &str) -> Option<[f64; 4]> {
    let r = svg
        .split("<rect")
        .skip(1)
        .find(|r| r.contains("opacity=\"0.85\""))?;
    let (x, y) = (attr(r, "x")?, attr(r, "y")?);
    Some([x, y, x + attr(r, "width")?, y + attr(r, "height")?])
}

/// The phone's canvas (390 CSS px wide at a 2× pixel ratio: 720 device px in the list) and its
/// text scale there (www/figures.js textScalePercent: 11 CSS px of the smallest text).
const PHONE_PX: u32 = 720;
const PHONE_TEXT_SCALE: f64 = 1.96;

native_svg_test! {
    fn legends_fit_their_plotting_area_on_a_phone_and_the_modes_legend_covers_no_mode() {
        use railcar::extended::ExtendedCar;
        use railcar::figures::extended_figure_plot;
        // The modes' entries ("mode 1: 0.9494 Hz, ζ = 0.079 (body bounce)") ran past the
        // plotting area at the phone's text scale, and its box covered mode 4's transformer.
        // Drawn at the phone's list shape (0.62) and at the taller one the page gives a figure
        // whose vertical label needs it (www/phone.js: 0.791 for the modes'), where the shapes
        // lie below the legend.
        let modes = extended_figure_plot("modes", &ExtendedCar::paper(), &figure::draft(), Units::Us).unwrap();
        let mut plots: Vec<(Plot, (u32, u32))> = all_plots(&CarParameters::PAPER, &figure::draft(), Units::Us)
            .unwrap()
            .into_iter()
            .map(|p| (p, (PHONE_PX, 446)))
            .collect();
        plots.push((modes.clone(), (PHONE_PX, 446)));
        plots.push((modes, (PHONE_PX, 570)));
        for (plot, size) in &plots {
            for (size, text_scale) in [(*size, PHONE_TEXT_SCALE), ((1280, 794), 1.0), ((1280, 794), 2.0)] {
                let (svg, frame) = figure::draw_svg_sized(plot, size, text_scale);
                let Some([x0, y0, x1, y1]) = legend_box(&svg) else {
                    continue;
                };
                let [l, t, r, b] = frame.area_px.map(f64::from);
                let at = format!("{} at {size:?}, text ×{text_scale}", plot.title);
                assert!(x0 >= l && y0 >= t && x1 <= r && y1 <= b, "{at}: legend {:?} outside the plotting area {:?}", [x0, y0, x1, y1], frame.area_px);
                // (Not at the list's shape, nor at twice the text on 1280 px, where the entries
                // wrap: there the shapes keep 40 % of the height under the legend.)
                if plot.title != "Modes of the car" || size.1 == 446 || text_scale == 2.0 {
                    continue;
                }
                // Where the legend takes more than 60 % of the plotting area's height (natively the
                // text is estimated wider than a browser draws it, and the entries wrap), the shapes
                // keep the lower 40 % and may reach under it: the page's canvases are checked by
                // tests/browser/phone.test.mjs p11.
                if y1 - t > 0.6 * (b - t) {
                    continue;
                }
                // Each mode's shape and its dots (5 px scaled) below the box.
                let [v0, v1] = frame.y_range;
                let y_px = |v: f64| t + (v1 - v) / (v1 - v0) * (b - t);
                let dot_px = 5.0 * f64::from(size.0) / 640.0;
                let top = plot
                    .series
                    .iter()
                    .filter(|s| !s.faint)
                    .flat_map(|s| s.y.iter().flatten().map(|&v| y_px(v)))
                    .chain(plot.markers.iter().map(|m| y_px(m.y) - dot_px))
                    .fold(f64::INFINITY, f64::min);
                assert!(top >= y1, "{at}: the legend's box (bottom {y1}) over a mode (top {top})");
            }
        }
    }
}

native_svg_test! {
    fn fig14s_boundary_labels_stay_clear_of_the_legend() {
        // On a phone's canvas the legend (upper right) covered "ISO 2631: 1 m/s²" at the right
        // end of its line: such a label goes to the line's left end, or below the line. Each
        // label's box is taken
        // at its least (half a font size a character, a font size high), so an overlap found is
        // a real one.
        let plot = fig14(Units::Us);
        let mut moved = 0;
        for (size, text_scale) in [((PHONE_PX, 446), PHONE_TEXT_SCALE), ((1280, 794), 1.0), ((1280, 794), 2.0)] {
            let (svg, frame) = figure::draw_svg_sized(&plot, size, text_scale);
            let [lx0, ly0, lx1, ly1] = legend_box(&svg).expect("Fig. 14 has a legend");
            let labels: Vec<&str> = svg
                .split("<text")
                .skip(1)
                .filter(|t| t.contains(">\nISO 2631: "))
                .collect();
            assert!(!labels.is_empty(), "{size:?}: no boundary label");
            for t in labels {
                let name = t.split('\n').nth(1).unwrap_or("");
                let (x, y, fs) = (attr(t, "x").unwrap(), attr(t, "y").unwrap(), attr(t, "font-size").unwrap());
                let w = 0.5 * fs * name.chars().count() as f64;
                let start = t.contains("text-anchor=\"start\"");
                let [bx0, bx1] = if start { [x, x + w] } else { [x - w, x] };
                // Above its line the text ends at y; below it, it begins there.
                let below = !t.contains("dy=\"-0.5ex\"");
                let [by0, by1] = if below { [y, y + fs] } else { [y - fs, y] };
                let clear = bx1 <= lx0 || lx1 <= bx0 || by1 <= ly0 || ly1 <= by0;
                assert!(clear, "{size:?} ×{text_scale}: {name} at [{bx0}, {bx1}] × [{by0}, {by1}] under the legend [{lx0}, {ly0}, {lx1}, {ly1}]");
                if start {
                    // At the left end: by the frame's left edge.
                    assert!(x - f64::from(frame.area_px[0]) <= 3.0 * fs, "{name} at x {x}");
                }
                if start || below {
                    moved += 1;
                }
            }
        }
        // The phone's case is one where a label had to move.
        assert!(moved > 0, "no label moved: the case no longer arises");
    }
}
