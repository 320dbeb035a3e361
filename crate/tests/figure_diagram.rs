//! The model drawn (issue 12): the diagram's points follow the parameters (the trucks at x_t
//! and L − x_t, the transformer at L/2 in the paper's model and at x_g in the extended car, the
//! extended car's axles at each bogie centre ± a), in display units and, mapped linearly, in
//! the drawing's pixels; changing a parameter moves its mark; every symbol of each model is
//! labelled with its value in the page's units and the state key of its control; the labels
//! stay inside the drawing and do not cover one another. Runs natively and in wasm (the SVG
//! checks natively: plotters measures text with a canvas in wasm).
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

mod figure;

use railcar::extended::ExtendedCar;
use railcar::figures::{diagram_frame, model_diagram, Diagram, FigureId};
use railcar::state::LINK_KEYS;
use railcar::{CarParameters, Units, M_PER_FT};

const PAPER_SYMBOLS: [&str; 10] = [
    "W", "L", "x_t", "f_s", "n_s", "f_B", "W_g", "f_g", "n_g", "x_g",
];
const EXTENDED_ONLY: [&str; 6] = ["r", "W_t", "2a", "f_p", "n_p", "n_B"];

fn close(a: f64, b: f64, what: &str) {
    assert!(
        (a - b).abs() <= 1e-9 * (1.0 + b.abs()),
        "{what}: {a} against {b}"
    );
}

/// A bogie car: the Manchester coach (2a = 8.5 ft, W_t > 0), the transformer moved off centre.
fn bogie_car() -> ExtendedCar {
    let mut car = ExtendedCar::manchester_benchmark_1(100.0);
    car.transformer_x_ft = 0.3 * car.car.length_ft;
    car
}

fn text_of<'a>(d: &'a Diagram, symbol: &str) -> &'a str {
    &d.labels
        .iter()
        .find(|l| l.symbol == symbol)
        .unwrap_or_else(|| panic!("no label {symbol}"))
        .text
}

#[test]
fn the_papers_model_puts_the_trucks_at_xt_and_the_transformer_at_the_centre() {
    let car = ExtendedCar::paper();
    let d = model_diagram(&car, false, Units::Us);
    assert_eq!(d.id, FigureId::Diagram);
    assert!(!d.extended);
    // The paper's Fig. 2: L = 85 ft, x_t = 12.5 ft.
    assert_eq!(d.marks.body, [0.0, 85.0]);
    assert_eq!(d.marks.trucks, vec![12.5, 72.5]);
    assert_eq!(d.marks.axles, d.marks.trucks, "one input per truck");
    close(d.marks.transformer, 42.5, "x_g = L/2");
    // In pixels: linear in x, the body's ends at the frame's.
    let f = diagram_frame(&d, (1280, 512), 1.0);
    let [b0, b1] = f.marks_px.body;
    assert!(b0 > 0.0 && b1 < 1280.0 && b1 > b0 + 1000.0, "{b0} {b1}");
    for (px, x) in f.marks_px.trucks.iter().zip(&d.marks.trucks) {
        close((px - b0) / (b1 - b0), x / 85.0, "truck in pixels");
    }
    close(
        (f.marks_px.transformer - b0) / (b1 - b0),
        0.5,
        "transformer in pixels",
    );
    // Moving the trucks moves their marks (and nothing else of the body).
    let mut moved = car;
    moved.car.truck_ft = 20.0;
    let m = model_diagram(&moved, false, Units::Us);
    assert_eq!(m.marks.trucks, vec![20.0, 65.0]);
    close(m.marks.transformer, 42.5, "x_g stays at L/2");
    let fm = diagram_frame(&m, (1280, 512), 1.0);
    assert!(fm.marks_px.trucks[0] > f.marks_px.trucks[0] + 50.0);
    assert!(fm.marks_px.trucks[1] < f.marks_px.trucks[1] - 50.0);
    // The paper's model ignores the extended car's transformer position.
    let mut off_centre = car;
    off_centre.transformer_x_ft = 10.0;
    close(
        model_diagram(&off_centre, false, Units::Us)
            .marks
            .transformer,
        42.5,
        "paper x_g",
    );
}

#[test]
fn the_extended_car_puts_its_axles_at_each_bogie_centre_plus_minus_a() {
    let car = bogie_car();
    let d = model_diagram(&car, true, Units::Us);
    assert!(d.extended);
    let (l, xt, a) = (
        car.car.length_ft,
        car.car.truck_ft,
        car.axle_spacing_ft / 2.0,
    );
    assert!(a > 0.0);
    assert_eq!(d.marks.trucks, vec![xt, l - xt]);
    let want = [xt - a, xt + a, l - xt - a, l - xt + a];
    assert_eq!(d.marks.axles.len(), 4);
    for (got, want) in d.marks.axles.iter().zip(want) {
        close(*got, want, "axle");
    }
    close(d.marks.transformer, 0.3 * l, "x_g");
    // Pixels: each axle 2a apart within its bogie, at the scale of the body.
    let f = diagram_frame(&d, (960, 384), 1.0);
    let [b0, b1] = f.marks_px.body;
    let per_ft = (b1 - b0) / l;
    close(
        f.marks_px.axles[1] - f.marks_px.axles[0],
        2.0 * a * per_ft,
        "2a in pixels",
    );
    close(
        f.marks_px.transformer - b0,
        0.3 * l * per_ft,
        "x_g in pixels",
    );
    // Moving x_g moves the transformer; a wider wheelbase moves the axles apart.
    let mut moved = car;
    moved.transformer_x_ft = 0.6 * l;
    moved.axle_spacing_ft = 10.0;
    let m = model_diagram(&moved, true, Units::Us);
    close(m.marks.transformer, 0.6 * l, "moved x_g");
    close(m.marks.axles[3] - m.marks.axles[2], 10.0, "moved 2a");
    // No wheelbase: one axle at each bogie centre.
    let mut one = car;
    one.axle_spacing_ft = 0.0;
    assert_eq!(
        model_diagram(&one, true, Units::Us).marks.axles,
        vec![xt, l - xt]
    );
}

#[test]
fn every_symbol_is_labelled_with_its_control() {
    for (extended, car) in [(false, ExtendedCar::paper()), (true, bogie_car())] {
        let d = model_diagram(&car, extended, Units::Us);
        let symbols: Vec<&str> = d.labels.iter().map(|l| l.symbol).collect();
        let mut want: Vec<&str> = PAPER_SYMBOLS.to_vec();
        if extended {
            want.extend(EXTENDED_ONLY);
        }
        let mut sorted = symbols.clone();
        sorted.sort_unstable();
        want.sort_unstable();
        assert_eq!(sorted, want, "extended {extended}");
        for l in &d.labels {
            assert!(LINK_KEYS.contains(&l.key), "{}: key {}", l.symbol, l.key);
            assert!(
                l.text.starts_with(&format!("{} = ", l.symbol)),
                "{}",
                l.text
            );
            assert!(d.description.contains(&l.text), "{}", l.text);
        }
    }
    let paper = model_diagram(&ExtendedCar::paper(), false, Units::Us);
    let key = |d: &Diagram, s: &str| d.labels.iter().find(|l| l.symbol == s).unwrap().key;
    assert_eq!(key(&paper, "x_t"), "truck_ft");
    assert_eq!(key(&paper, "n_s"), "ns");
    assert_eq!(
        key(&paper, "x_g"),
        "model",
        "the paper's x_g is moved by the model choice"
    );
    assert_eq!(text_of(&paper, "x_t"), "x_t = 12.5 ft");
    assert_eq!(text_of(&paper, "W"), "W = 153600 lb");
    assert_eq!(text_of(&paper, "n_s"), "n_s = 0.085");
    assert_eq!(text_of(&paper, "f_g"), "f_g = 4.65 Hz");
    let ext = model_diagram(&bogie_car(), true, Units::Us);
    assert_eq!(key(&ext, "x_g"), "transformer_x_ft");
    assert_eq!(key(&ext, "2a"), "axle_spacing_ft");
    assert_eq!(text_of(&ext, "2a"), "2a = 8.399 ft");
}

#[test]
fn si_labels_and_positions_are_in_metres() {
    let car = ExtendedCar::paper();
    let us = model_diagram(&car, false, Units::Us);
    let si = model_diagram(&car, false, Units::Si);
    for (a, b) in si.marks.trucks.iter().zip(&us.marks.trucks) {
        close(*a, b * M_PER_FT, "truck in m");
    }
    close(
        si.marks.transformer,
        us.marks.transformer * M_PER_FT,
        "x_g in m",
    );
    // The digits of the value each comes from, at least 3, as the page's fields show them.
    assert_eq!(text_of(&si, "x_t"), "x_t = 3.81 m");
    assert_eq!(text_of(&si, "L"), "L = 25.9 m");
    assert_eq!(text_of(&si, "W"), "W = 69670 kg");
    assert_eq!(text_of(&si, "W_g"), "W_g = 5900 kg");
    assert_eq!(text_of(&si, "f_s"), "f_s = 1 Hz");
    // The drawing is the same in pixels: only the unit changed.
    let (fu, fs) = (
        diagram_frame(&us, (800, 320), 1.0),
        diagram_frame(&si, (800, 320), 1.0),
    );
    for (a, b) in fu.marks_px.trucks.iter().zip(&fs.marks_px.trucks) {
        close(*a, *b, "pixels");
    }
}

#[test]
fn labels_stay_inside_and_apart() {
    let mut near = ExtendedCar::paper();
    near.car.truck_ft = 40.0; // the trucks next to the transformer: labels must make room
    let cases = [
        (ExtendedCar::paper(), false),
        (bogie_car(), true),
        (near, false),
        (near, true),
    ];
    for (car, extended) in cases {
        let d = model_diagram(&car, extended, Units::Si);
        for (size, scale) in [((640, 240), 1.0), ((1600, 600), 1.0), ((780, 439), 1.8)] {
            let f = diagram_frame(&d, size, scale);
            assert_eq!(f.labels.len(), d.labels.len());
            for (i, a) in f.labels.iter().enumerate() {
                let [x, y, w, h] = a.box_px;
                assert!(x >= 0.0 && y >= 0.0, "{}: {:?}", a.symbol, a.box_px);
                assert!(
                    x + w <= f64::from(size.0) + 0.5,
                    "{}: {:?}",
                    a.symbol,
                    a.box_px
                );
                assert!(
                    y + h <= f64::from(size.1) + 0.5,
                    "{}: {:?}",
                    a.symbol,
                    a.box_px
                );
                for b in &f.labels[i + 1..] {
                    let [u, v, bw, bh] = b.box_px;
                    let apart = x + w <= u || u + bw <= x || y + h <= v || v + bh <= y;
                    assert!(
                        apart,
                        "{} {:?} covers {} {:?} ({size:?}, {scale})",
                        a.symbol, a.box_px, b.symbol, b.box_px
                    );
                }
            }
        }
    }
}

#[test]
fn a_car_of_any_allowed_size_lays_out() {
    // The paper's model at a short car with the trucks at its centre.
    let mut car = ExtendedCar::from_paper(CarParameters {
        length_ft: 10.0,
        truck_ft: 5.0,
        ..CarParameters::PAPER
    });
    car.transformer_x_ft = 0.0;
    for extended in [false, true] {
        let d = model_diagram(&car, extended, Units::Us);
        assert!(d.marks.trucks.iter().all(|x| x.is_finite()));
        let f = diagram_frame(&d, (320, 128), 4.0);
        assert!(f
            .labels
            .iter()
            .all(|l| l.box_px.iter().all(|v| v.is_finite())));
    }
}

native_svg_test! {
    fn the_svg_draws_a_wheel_at_every_axle_and_every_label() {
        use railcar::figures::diagram_svg;
        let car = bogie_car();
        let d = model_diagram(&car, true, Units::Us);
        let size = (1280, 512);
        let svg = diagram_svg(&d, size).unwrap();
        let f = diagram_frame(&d, size, 1.0);
        let circles: Vec<f64> = svg
            .split("<circle cx=\"")
            .skip(1)
            .filter_map(|c| c.split('"').next()?.parse().ok())
            .collect();
        for x in &f.marks_px.axles {
            assert!(
                circles.iter().any(|c| (c - x).abs() <= 1.0),
                "no wheel at {x}: {circles:?}"
            );
        }
        for l in &d.labels {
            assert!(svg.contains(&l.text.replace('\'', "&apos;")), "{}", l.text);
        }
        // Moving x_g moves the transformer's box (its fill, at its new x).
        let fill_x = |svg: &str| -> f64 {
            let at = svg
                .find("#C4E2C8")
                .or_else(|| svg.find("#c4e2c8"))
                .expect("transformer fill");
            let rect = &svg[svg[..at].rfind("<rect").unwrap()..at];
            figure::attribute(rect, "x").unwrap().parse().unwrap()
        };
        let mut moved = car;
        moved.transformer_x_ft += 20.0;
        let m = model_diagram(&moved, true, Units::Us);
        let per_ft = (f.marks_px.body[1] - f.marks_px.body[0]) / car.car.length_ft;
        let shift = fill_x(&diagram_svg(&m, size).unwrap()) - fill_x(&svg);
        assert!(
            (shift - 20.0 * per_ft).abs() <= 1.0,
            "moved by {shift}, want {}",
            20.0 * per_ft
        );
    }
}

/// The springs of a diagram (secondaries, the transformer's, and the primaries if drawn).
fn springs(d: &Diagram) -> usize {
    d.shapes
        .iter()
        .filter(|s| matches!(s, railcar::figures::Shape::Spring { .. }))
        .count()
}

#[test]
fn axle_spacing_zero_is_one_input_per_truck_in_words() {
    // No wheelbase: the description says one input at each bogie centre, not "two axles 0 ft
    // either side" (issue 12's review).
    let mut one = bogie_car();
    one.axle_spacing_ft = 0.0;
    let d = model_diagram(&one, true, Units::Us);
    assert_eq!(d.marks.axles.len(), 2, "one axle (input) per truck");
    assert!(
        d.description
            .contains("each with one input, at its centre (axle spacing 0)"),
        "{}",
        d.description
    );
    assert!(!d.description.contains("either side"), "{}", d.description);
    // With a wheelbase it still says two axles at ± a (2a = 8.399 ft: a = 4.199 ft, to 3 decimals).
    let two = model_diagram(&bogie_car(), true, Units::Us);
    assert!(
        two.description.contains(
            "each with two axles 4.199 ft either side of its centre on a primary suspension"
        ),
        "{}",
        two.description
    );
}

#[test]
fn a_massless_bogie_has_no_primary_spring() {
    // W_t = 0 is a massless bogie on a rigid primary (docs/model.md §14): two secondary springs
    // and the transformer's, no primary spring or damper; f_p and n_p labelled unused.
    let mut rigid = bogie_car();
    rigid.bogie_weight_lb = 0.0;
    let d = model_diagram(&rigid, true, Units::Us);
    assert_eq!(springs(&d), 3, "no primary springs for W_t = 0");
    let dampers = |d: &Diagram| {
        d.shapes
            .iter()
            .filter(|s| matches!(s, railcar::figures::Shape::Damper { .. }))
            .count()
    };
    assert_eq!(dampers(&d), 3, "no primary dampers for W_t = 0");
    assert!(text_of(&d, "W_t").starts_with("W_t = 0 lb (massless: rigid primary)"));
    assert!(
        text_of(&d, "f_p").ends_with("(unused)"),
        "{}",
        text_of(&d, "f_p")
    );
    assert!(
        text_of(&d, "n_p").ends_with("(unused)"),
        "{}",
        text_of(&d, "n_p")
    );
    assert!(
        d.description
            .contains("on a rigid primary (massless bogies, W_t = 0)"),
        "{}",
        d.description
    );
    // The Manchester coach's bogies (W_t > 0): a primary spring and damper at each of 4 axles.
    let sprung = model_diagram(&bogie_car(), true, Units::Us);
    assert!(bogie_car().bogie_weight_lb > 0.0);
    assert_eq!(springs(&sprung), 3 + 4);
    assert_eq!(dampers(&sprung), 3 + 4);
    // The default extended car (the paper's, W_t = 0, no wheelbase): neither.
    let paper = model_diagram(
        &ExtendedCar::paper_with_pitch_and_delay(110.0),
        true,
        Units::Us,
    );
    assert_eq!(springs(&paper), 3);
    assert!(
        paper.description.contains("one input, at its centre"),
        "{}",
        paper.description
    );
}
