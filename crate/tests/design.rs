//! The design search (issue 5): the joint optimum against the paper's cyclic one, several
//! starts reaching one optimum, the Pareto front's dominance and ends, the sensitivity at an
//! optimum, combined seats, and the comfort indices along the car by a second method.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use railcar::seat_curve;
use railcar::weighted_rms;
use railcar::Response;
use railcar::{joint_optimise, pareto_front, sensitivity, FrontPoint, SENSITIVITY_STEP};
use railcar::{Bands, Bounds, Criterion, Objective, Seat};
use railcar::{CarParameters, Location, Parameter};
use railcar::{Input, PowerLawSpectrum, RandomInput};
use railcar::{TrackInput, TrackSpectrum};

const FREE: [Parameter; 3] = [Parameter::Fg, Parameter::Ng, Parameter::Ns];

fn high() -> Input {
    Input::paper(PowerLawSpectrum::HIGH)
}

fn fra4(speed_mph: f64) -> RandomInput {
    RandomInput::Track(TrackInput {
        spectrum: TrackSpectrum::Fra { class: 4 },
        speed_mph,
    })
}

#[test]
fn joint_optimum_reproduces_or_beats_the_cyclic_one_on_the_papers_objectives() {
    let p = CarParameters::PAPER;
    for (input, criterion, location) in [
        (Input::Sine, Criterion::Peak, Location::End),
        (Input::Sine, Criterion::Peak, Location::Transformer),
        (high(), Criterion::Peak, Location::End),
        (high(), Criterion::Rms, Location::End),
        (high(), Criterion::Rms, Location::Centre),
    ] {
        let obj = Objective::paper(input, criterion, location);
        let r = joint_optimise(&obj, &p, &FREE, &Bounds::PAPER, &mut |_| {}).unwrap();
        let (joint, cyclic) = (r.value.unwrap(), r.cyclic.value.unwrap());
        assert!(
            joint <= cyclic,
            "{criterion:?} {location:?}: {joint} > {cyclic}"
        );
        assert!((r.improvement - (cyclic - joint) / cyclic).abs() < 1e-12);
        // The reported value is the objective at the reported optimum.
        assert!((obj.evaluate(&r.optimum) - joint).abs() <= 1e-12 * joint);
    }
}

#[test]
fn joint_optimum_is_the_same_from_several_starts() {
    let obj = Objective::paper(high(), Criterion::Rms, Location::Centre);
    let starts = [
        CarParameters::PAPER,
        CarParameters {
            fg_hz: 3.5,
            ng: 0.05,
            ns: 0.6,
            ..CarParameters::PAPER
        },
        CarParameters {
            fg_hz: 6.5,
            ng: 0.5,
            ns: 0.05,
            ..CarParameters::PAPER
        },
    ];
    let results: Vec<_> = starts
        .iter()
        .map(|s| joint_optimise(&obj, s, &FREE, &Bounds::PAPER, &mut |_| {}).unwrap())
        .collect();
    let a = &results[0];
    for b in &results[1..] {
        let (va, vb) = (a.value.unwrap(), b.value.unwrap());
        assert!((va - vb).abs() < 1e-6 * va, "{va} vs {vb}");
        for par in FREE {
            let (x, y) = (par.get(&a.optimum), par.get(&b.optimum));
            assert!(
                (x - y).abs() < 2e-3 * x.abs().max(0.05),
                "{par:?}: {x} vs {y}"
            );
        }
    }
    // Every start of one search that ends inside the box ends at the same value, too.
    let best = a.value.unwrap();
    let agreeing = a
        .starts
        .iter()
        .filter(|s| (s.value.unwrap() - best).abs() < 1e-5 * best)
        .count();
    assert!(agreeing >= 3, "{:?}", a.starts);
}

#[test]
fn pareto_front_is_non_dominated_and_ends_at_the_single_location_optima() {
    let obj = Objective::paper(high(), Criterion::Rms, Location::Centre);
    let p = CarParameters::PAPER;
    let free = [Parameter::Ng, Parameter::Ns];
    let front = pareto_front(&obj, &p, &free, &Bounds::PAPER, 21, &mut |_| {}).unwrap();
    let pts = &front.points;
    assert!(pts.len() >= 15, "only {} points kept", pts.len());
    for a in pts {
        for b in pts {
            assert!(!a.dominates(b, 1e-9), "{a:?} dominates {b:?}");
        }
    }
    // Ordered from the centre's optimum to the end's.
    assert!(pts
        .windows(2)
        .all(|w| w[0].centre <= w[1].centre && w[0].end >= w[1].end));
    let single = |l| {
        joint_optimise(&obj.at(l), &p, &free, &Bounds::PAPER, &mut |_| {})
            .unwrap()
            .value
            .unwrap()
    };
    let (c, e) = (single(Location::Centre), single(Location::End));
    let (first, last) = (pts[0], pts[pts.len() - 1]);
    assert!(
        (first.centre - c).abs() < 1e-4 * c,
        "{} vs {c}",
        first.centre
    );
    assert!((last.end - e).abs() < 1e-4 * e, "{} vs {e}", last.end);
    // A second method: no design of a grid over the box dominates a point of the front.
    for i in 0..=12 {
        for j in 0..=12 {
            let car = CarParameters {
                ng: 0.6 * i as f64 / 12.0,
                ns: j as f64 / 12.0,
                ..p
            };
            let r = Response::new(&car);
            let v =
                Criterion::Rms.values(&r, &obj.input, obj.band, &[Location::Centre, Location::End]);
            let q = FrontPoint {
                car,
                centre: v[0],
                end: v[1],
            };
            assert!(
                pts.iter().all(|f| !q.dominates(f, 1e-4)),
                "{q:?} dominates the front"
            );
        }
    }
    // The paper's choices on its own n_s-only compromise curve.
    assert_eq!(front.paper_choices.len(), 3);
    assert!(front
        .paper_choices
        .iter()
        .all(|c| c.car.fg_hz == 4.65 && c.car.ng == 0.18));
}

#[test]
fn sensitivity_at_an_interior_optimum_never_goes_down() {
    let obj = Objective::paper(high(), Criterion::Rms, Location::End);
    let r = joint_optimise(
        &obj,
        &CarParameters::PAPER,
        &FREE,
        &Bounds::PAPER,
        &mut |_| {},
    )
    .unwrap();
    assert!(r.at_bound.is_empty(), "{:?}", r.at_bound);
    let s = sensitivity(&obj, &Bands::PAPER, &r.optimum, &FREE, SENSITIVITY_STEP);
    // Peak and rms apply to the paper's input; the comfort indices need a track.
    assert_eq!(s.criteria, vec![Criterion::Peak, Criterion::Rms]);
    assert_eq!(s.rows.len(), 6);
    for row in &s.rows {
        let rms = row.relative[1].unwrap();
        assert!(
            rms >= -1e-9,
            "{:?} {}: rms fell by {rms}",
            row.parameter,
            row.change
        );
        // The change is what the criterion gives at the changed design.
        let changed = row.parameter.with(
            &r.optimum,
            row.parameter.get(&r.optimum) * (1.0 + row.change),
        );
        let want = obj.evaluate(&changed) / s.base[1] - 1.0;
        assert!((rms - want).abs() < 1e-12);
    }
    assert!((s.base[1] - r.value.unwrap()).abs() < 1e-12 * s.base[1]);
}

#[test]
fn seats_combine_as_the_weighted_mean() {
    let input = Input::Random(fra4(110.0));
    let p = CarParameters::PAPER;
    for criterion in Criterion::ALL {
        let mut obj = Objective::paper(input.clone(), criterion, Location::End);
        obj.seats = vec![
            Seat {
                location: Location::Point(20.0),
                weight: 1.0,
            },
            Seat {
                location: Location::Centre,
                weight: 3.0,
            },
        ];
        let one = |l| obj.at(l).evaluate(&p);
        let want = (one(Location::Point(20.0)) + 3.0 * one(Location::Centre)) / 4.0;
        let got = obj.evaluate(&p);
        assert!(
            (got - want).abs() < 1e-12 * want,
            "{criterion:?}: {got} vs {want}"
        );
    }
}

#[test]
fn comfort_needs_a_track_and_names_the_field() {
    let obj = Objective::paper(high(), Criterion::Aw, Location::End);
    let e = obj.validate(&CarParameters::PAPER).unwrap_err();
    assert_eq!(e.field, "criterion");
    let mut obj = Objective::paper(Input::Random(fra4(110.0)), Criterion::Wz, Location::End);
    obj.seats = vec![Seat {
        location: Location::Point(200.0),
        weight: 1.0,
    }];
    assert_eq!(
        obj.validate(&CarParameters::PAPER).unwrap_err().field,
        "seats"
    );
}

#[test]
fn seat_curves_match_a_direct_integral_at_every_seat() {
    use railcar::{sperling_weighting, wk_weighting};
    let p = CarParameters::PAPER;
    let input = fra4(110.0);
    let band = railcar::Band::RMS;
    let r = Response::new(&p);
    let weightings: [&dyn Fn(f64) -> f64; 3] = [&|_| 1.0, &wk_weighting, &sperling_weighting];
    for w in weightings {
        let d = seat_curve(&p, &input, band, 11, w).unwrap();
        let mut locations: Vec<Location> = d.x_ft.iter().map(|&x| Location::Point(x)).collect();
        locations.push(Location::Transformer);
        let direct = weighted_rms(&r, &input, band, &locations, w);
        for (i, ms) in d
            .mean_square_g2
            .iter()
            .chain([&d.transformer_g2])
            .enumerate()
        {
            let g2 = direct[i].rms_g.unwrap().powi(2);
            assert!(
                (ms - g2).abs() < 1e-7 * g2,
                "{:?}: {ms} vs {g2}",
                locations[i]
            );
        }
    }
}
