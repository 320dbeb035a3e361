//! The extended car's figures (issue 11): the paper's car with every extension off gives the
//! paper model's figure data, the geometric filters' marks are the zeros of their closed form,
//! the mode figure's labels are the car's modes, the figures with the axles' delay give the
//! extended analysis's values (the issue's independent case), the figures' looser quadrature
//! tolerance agrees with the reproduction's, and `railcar figure --model extended` (native).
//! Runs natively and in wasm (the SVG and command-line tests natively).
#![allow(clippy::needless_range_loop)] // the same index into parallel per-point vectors
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use railcar::extended::{ExtendedCar, ExtendedResponse, ResponsePoint};
use railcar::extended_analysis::{ext_rms_acceleration, ext_weighted_rms_m_s2};
use railcar::figures::{
    extended_all_plots, extended_figure_plot, extended_plot, figure_plot, mode_label, model_plot,
    plot_csv, plot_figure, CarModel, FigureId, MODE_SPACING,
};
use railcar::{
    bounce_filter, comfort_speed_figure, ext_comfort_speed_figure, ext_peak_sweep, ext_rms_sweep,
    ext_seat_profile, ext_speed_figure, ext_transfer_curves, filter_zeros_hz, geometric_filters,
    mode_figure, peak_sweep, pitch_filter, rms_sweep, rms_sweep_at_tol, seat_profile, speed_figure,
    transfer_curves, FigureSettings, SeatQuantity, FIGURE_REL_TOL, RMS_REL_TOL,
};
use railcar::{figure_sweep, Band, CarParameters, Input, Location, RandomInput, Units};
use railcar::{PeakSweep, TrackInput, TrackSpectrum, FT_S_PER_MPH};

fn fra4(speed_mph: f64) -> RandomInput {
    RandomInput::Track(TrackInput {
        spectrum: TrackSpectrum::Fra { class: 4 },
        speed_mph,
    })
}

fn settings(points: usize, spectrum: RandomInput) -> FigureSettings {
    FigureSettings {
        points,
        spectrum,
        ..FigureSettings::default()
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

fn opt_rel(a: Option<f64>, b: Option<f64>) -> f64 {
    rel(a.expect("bounded"), b.expect("bounded"))
}

#[test]
fn the_paper_limit_gives_the_paper_models_transfer_functions() {
    let (car, p) = (ExtendedCar::paper(), CarParameters::PAPER);
    let e = ext_transfer_curves(&car, Band::PEAKS, 301).unwrap();
    let t = transfer_curves(&p, Band::PEAKS, 301);
    assert_eq!(e.f_hz, t.f_hz);
    // To 1e-12 of each curve's largest value (at f = 0 both are 0).
    let top = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
    for (a, b) in [
        (&e.front_end, &t.end),
        (&e.rear_end, &t.end),
        (&e.centre, &t.centre),
        (&e.transformer, &t.transformer),
    ] {
        for i in 0..t.f_hz.len() {
            assert!(
                (a[i] - b[i]).abs() <= 1e-12 * top(b),
                "{}: {} vs {}",
                t.f_hz[i],
                a[i],
                b[i]
            );
        }
    }
}

#[test]
fn the_paper_limit_gives_the_paper_models_sweeps() {
    // Figs. 4 (sine peaks against f_g), 9 (random peaks against n_s) and 10a (rms against f_g)
    // at 21 values, at the reproduction's tolerance: the extended car's front end, centre and
    // transformer equal the paper model's end, centre and transformer; its rear end the end.
    let (car, p) = (ExtendedCar::paper(), CarParameters::PAPER);
    let high = RandomInput::Paper(railcar::PowerLawSpectrum::HIGH);
    for (id, input) in [("4", Input::Sine), ("9", Input::Random(high.clone()))] {
        let sweep = figure_sweep(id, 21).unwrap();
        let e = ext_peak_sweep(&car, &input, Band::PEAKS, &sweep, 0.0).unwrap();
        let w = peak_sweep(&p, &input, Band::PEAKS, &sweep, &Location::PAPER);
        for (ei, wi) in [(0, 0), (1, 1), (2, 0), (3, 2)] {
            let (a, b) = (&e.locations[ei], &w.locations[wi]);
            for (x, y) in a.maximum.iter().zip(&b.maximum) {
                // Each peak is located by Brent's method to a relative 1e-7 in frequency.
                assert!(opt_rel(*x, *y) < 1e-7, "fig {id} {ei}: {x:?} vs {y:?}");
            }
            assert!(rel(a.minimum.x, b.minimum.x) < 1e-6, "fig {id} {ei}");
        }
    }
    let sweep = figure_sweep("10a", 21).unwrap();
    let e = ext_rms_sweep(&car, &high, Band::RMS, &sweep, RMS_REL_TOL).unwrap();
    let w = rms_sweep(&p, &high, Band::RMS, &sweep, &Location::PAPER);
    for (ei, wi) in [(0, 0), (1, 1), (2, 0), (3, 2)] {
        for (x, y) in e.locations[ei].rms_g.iter().zip(&w.locations[wi].rms_g) {
            assert!(opt_rel(*x, *y) < 1e-9, "10a {ei}: {x:?} vs {y:?}");
        }
    }
}

#[test]
fn the_paper_limit_gives_the_paper_models_speed_and_comfort_figures() {
    let (car, p) = (ExtendedCar::paper(), CarParameters::PAPER);
    let s = settings(33, fra4(110.0));
    let e = ext_speed_figure(&car, &s, RMS_REL_TOL).unwrap();
    let w = speed_figure(&p, &s);
    assert_eq!(e.speeds_mph, w.sweep.speeds_mph);
    for (ei, wi) in [(0, 0), (1, 1), (2, 0), (3, 2)] {
        for (x, y) in e.rms_g[ei].iter().zip(&w.sweep.rms_g[wi].1) {
            assert!(opt_rel(*x, *y) < 1e-9, "Fig. 12 {ei}: {x:?} vs {y:?}");
        }
        assert!(opt_rel(e.at_input[ei], w.at_input[wi].rms_g) < 1e-9);
    }
    let e = ext_comfort_speed_figure(&car, &s, RMS_REL_TOL).unwrap();
    let w = comfort_speed_figure(&p, &s);
    assert_eq!(e.speeds_mph, w.speeds_mph);
    for (ei, wi) in [(0, 0), (1, 1), (2, 0)] {
        for (x, y) in e.cars[0].aw_m_s2[ei].iter().zip(&w.cars[0].aw_m_s2[wi]) {
            assert!(opt_rel(*x, *y) < 1e-9, "Fig. 14 {ei}: {x:?} vs {y:?}");
        }
    }
    for q in [SeatQuantity::RmsG, SeatQuantity::AwG, SeatQuantity::Wz] {
        let e = ext_seat_profile(&car, &s, q, RMS_REL_TOL).unwrap();
        let w = seat_profile(&p, &s, q).unwrap();
        assert_eq!(e.x_ft, w.x_ft);
        for (x, y) in e.value.iter().zip(&w.value) {
            assert!(rel(*x, *y) < 1e-8, "Fig. 13 {q:?}: {x} vs {y}");
        }
        let [front, centre, rear, tr] = e.at_points;
        assert!(rel(front, w.at_locations[0]) < 1e-9 && rel(rear, w.at_locations[0]) < 1e-9);
        assert!(rel(centre, w.at_locations[1]) < 1e-9 && rel(tr, w.at_locations[2]) < 1e-9);
    }
}

#[test]
fn the_paper_model_in_the_extended_figures_is_the_paper_models_figure() {
    // The fast 3-DOF path: the same plot to the last digit (and the same CSV).
    let s = FigureSettings {
        draft: true,
        ..settings(21, fra4(110.0))
    };
    let car = ExtendedCar::paper();
    for id in FigureId::ALL {
        let e = extended_plot(id, &car, &s, Units::Us).unwrap();
        let w = plot_figure(id, &car.car, &s, Units::Us).unwrap();
        assert_eq!(e, w, "figure {id}");
        assert_eq!(
            model_plot(id, &CarModel::Extended(car), &s, Units::Us).unwrap(),
            model_plot(id, &CarModel::Paper(car.car), &s, Units::Us).unwrap()
        );
    }
}

#[test]
fn with_the_delay_the_figures_give_the_issues_independent_values() {
    // The paper's car with pitch and the rear truck 60 ft / V behind, FRA 4 at 110 mph,
    // 0–10 Hz: 0.2027 g at the front end, 0.0640 g at the centre, 0.2310 g at the rear end
    // (docs/results.md, `railcar metrics --model extended`).
    let car = ExtendedCar::paper_with_pitch_and_delay(110.0);
    let input = fra4(110.0);
    let s = settings(201, input.clone());
    let r = ExtendedResponse::new(&car).unwrap();
    let direct = ext_rms_acceleration(&r, &input, Band::RMS, &ResponsePoint::MAIN);
    let aw = ext_weighted_rms_m_s2(&r, &input, Band::RMS, &ResponsePoint::MAIN);
    for (d, want) in direct.iter().zip([0.2027, 0.0640, 0.2310]) {
        assert!((d.rms_g.unwrap() - want).abs() < 6e-5, "{direct:?}");
    }
    // Fig. 12 at 110 mph (on its grid) and at the input.
    let f12 = ext_speed_figure(&car, &s, FIGURE_REL_TOL).unwrap();
    let i = f12.speeds_mph.iter().position(|&v| rel(v, 110.0) < 1e-12);
    let i = i.expect("110 mph on Fig. 12's grid");
    for k in 0..4 {
        let want = direct[k].rms_g;
        assert!(opt_rel(f12.rms_g[k][i], want) < 1e-6, "Fig. 12 point {k}");
        assert!(opt_rel(f12.at_input[k], want) < 1e-6);
    }
    // The delay is that of each speed: at 50 mph, the car with its delay at 50 mph.
    let j = 11;
    let v = f12.speeds_mph[j];
    assert!(rel(v, 50.0) < 1e-12);
    let slow = ExtendedResponse::new(&ExtendedCar {
        speed_mph: Some(v),
        ..car
    })
    .unwrap();
    let d = ext_rms_acceleration(&slow, &fra4(v), Band::RMS, &ResponsePoint::MAIN);
    for k in 0..4 {
        assert!(
            opt_rel(f12.rms_g[k][j], d[k].rms_g) < 1e-6,
            "50 mph, point {k}"
        );
    }
    let in_phase = ExtendedResponse::new(&ExtendedCar {
        speed_mph: None,
        ..car
    })
    .unwrap();
    let d = ext_rms_acceleration(&in_phase, &fra4(v), Band::RMS, &ResponsePoint::MAIN);
    assert!(
        opt_rel(f12.rms_g[1][j], d[1].rms_g) > 0.05,
        "the delay changes the centre"
    );
    // Fig. 13a: rms and a_w at the front end, centre, rear end and transformer, and along the
    // car at every seat against a direct integral.
    let rms = ext_seat_profile(&car, &s, SeatQuantity::RmsG, FIGURE_REL_TOL).unwrap();
    let awp = ext_seat_profile(&car, &s, SeatQuantity::AwG, FIGURE_REL_TOL).unwrap();
    for k in 0..4 {
        assert!(
            rel(rms.at_points[k], direct[k].rms_g.unwrap()) < 1e-6,
            "{k}"
        );
        let want = aw[k].unwrap() / railcar::M_S2_PER_G;
        assert!(rel(awp.at_points[k], want) < 1e-6, "a_w {k}");
    }
    for idx in [7, 30, 61] {
        let x = rms.x_ft[idx];
        let d = ext_rms_acceleration(&r, &input, Band::RMS, &[ResponsePoint::Body(x)]);
        assert!(rel(rms.value[idx], d[0].rms_g.unwrap()) < 1e-6, "x = {x}");
    }
    // Fig. 14 at 110 mph: a_w at the front end, centre and rear end.
    let f14 = ext_comfort_speed_figure(&car, &s, FIGURE_REL_TOL).unwrap();
    let i = f14.speeds_mph.iter().position(|&v| rel(v, 110.0) < 1e-12);
    let i = i.expect("110 mph on Fig. 14's grid");
    for k in 0..3 {
        assert!(opt_rel(f14.cars[0].aw_m_s2[k][i], aw[k]) < 1e-6);
    }
    // The laid-out Fig. 12 quotes them.
    let plot = extended_figure_plot("12", &car, &s, Units::Us).unwrap();
    assert!(
        plot.description.contains("front end 0.2027")
            && plot.description.contains("car centre 0.0640")
            && plot.description.contains("rear end 0.2310"),
        "{}",
        plot.description
    );
}

#[test]
fn the_filters_marks_are_the_zeros_of_the_plotted_curves() {
    for (speed, car) in [
        (110.0, ExtendedCar::paper_with_pitch_and_delay(110.0)),
        (160.0, ExtendedCar::manchester_benchmark_1(160.0)),
    ] {
        let s = settings(201, fra4(speed));
        let plot = extended_figure_plot("filters", &car, &s, Units::Us).unwrap();
        let l = car.car.length_ft - 2.0 * car.car.truck_ft;
        let v = speed * FT_S_PER_MPH;
        let tau = l / v;
        let tau_a = car.axle_spacing_ft / v;
        assert_eq!(
            plot.series.len(),
            if car.axle_spacing_ft > 0.0 { 3 } else { 2 }
        );
        // The plotted curves are the closed forms on the plot's grid.
        for (i, &f) in plot.series[0].x.iter().enumerate() {
            let c = (std::f64::consts::PI * f * tau).cos().powi(2);
            assert!((plot.series[0].y[i].unwrap() - c).abs() < 1e-12);
            assert!((plot.series[1].y[i].unwrap() - (1.0 - c)).abs() < 1e-12);
        }
        let (mut bounce, mut pitch, mut axles) = (vec![], vec![], vec![]);
        for m in &plot.markers {
            assert_eq!(m.y, 0.0);
            assert!(
                m.label.contains(&format!("= {} Hz", railcar_tick(m.x))),
                "{}",
                m.label
            );
            if m.label.starts_with("bounce") {
                assert!(bounce_filter(m.x, tau) < 1e-20, "{}", m.label);
                bounce.push(m.x);
            } else if m.label.starts_with("pitch") {
                assert!(pitch_filter(m.x, tau) < 1e-20, "{}", m.label);
                pitch.push(m.x);
            } else {
                assert!(bounce_filter(m.x, tau_a) < 1e-20, "{}", m.label);
                axles.push(m.x);
            }
        }
        // f = (2k + 1)V/(2l) and kV/l over the band, every one of them.
        let hi = Band::PEAKS.hi_hz;
        let odd = |spacing: f64| -> Vec<f64> {
            (0..)
                .map(|k| (2 * k + 1) as f64 * v / (2.0 * spacing))
                .take_while(|&f| f <= hi)
                .collect()
        };
        let close = |a: &[f64], b: &[f64]| {
            a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9)
        };
        assert!(close(&bounce, &odd(l)), "{bounce:?}");
        let multiples: Vec<f64> = (0..)
            .map(|k| k as f64 * v / l)
            .take_while(|&f| f <= hi)
            .collect();
        assert!(close(&pitch, &multiples), "{pitch:?}");
        if car.axle_spacing_ft > 0.0 {
            assert!(close(&axles, &odd(car.axle_spacing_ft)), "{axles:?}");
            assert!(!axles.is_empty());
        }
        let d = geometric_filters(&car, Band::PEAKS, 11).unwrap();
        assert_eq!(d.bounce_zeros_hz, bounce);
        assert_eq!(
            filter_zeros_hz(l, speed, Band::PEAKS, false),
            d.pitch_zeros_hz
        );
    }
}

/// A value as the figures quote it (to a thousandth).
fn railcar_tick(v: f64) -> String {
    format!("{}", (v * 1e3).round() / 1e3)
        .trim_end_matches(".0")
        .to_string()
}

#[test]
fn the_mode_figures_labels_are_the_cars_modes() {
    for car in [
        ExtendedCar::paper(),
        ExtendedCar::paper_with_pitch_and_delay(110.0),
        ExtendedCar::manchester_benchmark_1(110.0),
    ] {
        let modes = ExtendedResponse::new(&car).unwrap().modes();
        let plot =
            extended_figure_plot("modes", &car, &settings(21, fra4(110.0)), Units::Si).unwrap();
        let shapes: Vec<_> = plot.series.iter().filter(|s| !s.faint).collect();
        assert_eq!(shapes.len(), modes.len());
        let d = mode_figure(&car, 41).unwrap();
        for (i, (s, m)) in shapes.iter().zip(&modes).enumerate() {
            assert_eq!(d.modes[i].f_hz, m.f_hz);
            assert_eq!(d.modes[i].damping_ratio, m.damping_ratio);
            let dominant = d.modes[i].dominant;
            assert_eq!(
                s.name,
                mode_label(i, m.f_hz, m.damping_ratio, m.oscillatory, dominant)
            );
            // "mode 2: 1.220 Hz, ζ = 0.067 (body pitch)": the frequency to four digits and
            // the damping ratio to three decimals.
            let f: f64 = s
                .name
                .split(": ")
                .nth(1)
                .unwrap()
                .split(' ')
                .next()
                .unwrap()
                .parse()
                .unwrap_or_else(|_| {
                    // An overdamped root: "overdamped, decay F Hz".
                    s.name
                        .split("decay ")
                        .nth(1)
                        .unwrap()
                        .split(' ')
                        .next()
                        .unwrap()
                        .parse()
                        .unwrap()
                });
            assert!(rel(f, m.f_hz) < 5e-4, "{} vs {}", s.name, m.f_hz);
            if m.oscillatory {
                let z: f64 = s.name.split("ζ = ").nth(1).unwrap()[..5].parse().unwrap();
                assert!((z - m.damping_ratio).abs() <= 5e-4, "{}", s.name);
            }
            // Normalised: the largest drawn displacement is 1 about the mode's rest line.
            let base = MODE_SPACING * i as f64;
            let mut big =
                s.y.iter()
                    .map(|v| (v.unwrap() - base).abs())
                    .fold(0.0, f64::max);
            for mk in plot
                .markers
                .iter()
                .filter(|k| k.label.ends_with(&format!("mode {}", i + 1)))
            {
                big = big.max((mk.y - base).abs());
            }
            assert!((big - 1.0).abs() < 1e-9, "{}: {big}", s.name);
        }
        // The transformer's marker at x_g in every mode when there is one.
        let at_xg: Vec<_> = plot
            .markers
            .iter()
            .filter(|m| m.label.starts_with("transformer"))
            .collect();
        let has = car.car.transformer_weight_lb > 0.0;
        assert_eq!(at_xg.len(), if has { modes.len() } else { 0 });
        assert!(at_xg
            .iter()
            .all(|m| m.x == car.transformer_x_ft * railcar::M_PER_FT));
    }
    // The bogies of the Manchester coach: four bogie modes (bounce and pitch of each) named.
    let car = ExtendedCar::manchester_benchmark_1(110.0);
    let plot = extended_figure_plot("modes", &car, &FigureSettings::default(), Units::Us).unwrap();
    let bogie_modes = plot
        .series
        .iter()
        .filter(|s| s.name.contains("bogie"))
        .count();
    assert_eq!(
        bogie_modes,
        4,
        "{:?}",
        plot.series.iter().map(|s| &s.name).collect::<Vec<_>>()
    );
}

#[test]
fn the_figures_looser_tolerance_agrees_with_the_reproductions() {
    // Figs. 10a, 10b and 11 at the figures' tolerance against the reproduction's 1e-9, for the
    // paper's car, the extended car with the delay and the Manchester coach.
    let p = CarParameters::PAPER;
    for (car, spectrum) in [
        ExtendedCar::paper_with_pitch_and_delay(110.0),
        ExtendedCar::manchester_benchmark_1(110.0),
    ]
    .into_iter()
    .flat_map(|car| {
        [
            RandomInput::Paper(railcar::PowerLawSpectrum::HIGH),
            fra4(110.0),
        ]
        .map(move |s| (car, s))
    }) {
        for id in ["10a", "10b", "11"] {
            let sweep = figure_sweep(id, 21).unwrap();
            let tight = rms_sweep(&p, &spectrum, Band::RMS, &sweep, &Location::PAPER);
            let loose = rms_sweep_at_tol(
                &p,
                &spectrum,
                Band::RMS,
                &sweep,
                &Location::PAPER,
                FIGURE_REL_TOL,
            );
            for (t, l) in tight.locations.iter().zip(&loose.locations) {
                for (a, b) in l.rms_g.iter().zip(&t.rms_g) {
                    if a.is_some() || b.is_some() {
                        assert!(opt_rel(*a, *b) <= 1e-6, "{id}: {a:?} vs {b:?}");
                    }
                }
                assert_eq!(
                    l.minimum.x, t.minimum.x,
                    "{id}: the minimiser is refined tightly"
                );
            }
            let tight = ext_rms_sweep(&car, &spectrum, Band::RMS, &sweep, RMS_REL_TOL).unwrap();
            let loose = ext_rms_sweep(&car, &spectrum, Band::RMS, &sweep, FIGURE_REL_TOL).unwrap();
            for (t, l) in tight.locations.iter().zip(&loose.locations) {
                for (a, b) in l.rms_g.iter().zip(&t.rms_g) {
                    if a.is_some() || b.is_some() {
                        assert!(opt_rel(*a, *b) <= 1e-6, "ext {id}: {a:?} vs {b:?}");
                    }
                }
            }
        }
    }
}

/// Figs. 4, 5, 6 and 9 (11 values per sweep) of the extended car with the delay and of the
/// Manchester coach: (figure id, the analysis's sweep (Brent to PEAK_F_TOL), the sweep with
/// each peak's value refined to `peak_tol`).
fn peak_sweeps_at(peak_tol: f64) -> Vec<(&'static str, PeakSweep, PeakSweep)> {
    let high = RandomInput::Paper(railcar::PowerLawSpectrum::HIGH);
    let mut out = Vec::new();
    for car in [
        ExtendedCar::paper_with_pitch_and_delay(110.0),
        ExtendedCar::manchester_benchmark_1(110.0),
    ] {
        for (id, input) in [
            ("4", Input::Sine),
            ("5", Input::Sine),
            ("6", Input::Sine),
            ("9", Input::Random(high.clone())),
        ] {
            let sweep = figure_sweep(id, 11).unwrap();
            let tight = ext_peak_sweep(&car, &input, Band::PEAKS, &sweep, 0.0).unwrap();
            let loose = ext_peak_sweep(&car, &input, Band::PEAKS, &sweep, peak_tol).unwrap();
            out.push((id, tight, loose));
        }
    }
    out
}

#[test]
fn the_figures_peak_tolerance_agrees_with_the_analysis() {
    // Figs. 4, 5, 6 and 9 with each peak's value refined by parabolas to FIGURE_PEAK_TOL
    // against the analysis's Brent to 1e-7 in frequency: every peak and maximum to 1e-6.
    for (id, tight, loose) in peak_sweeps_at(railcar::FIGURE_PEAK_TOL) {
        for (t, l) in tight.locations.iter().zip(&loose.locations) {
            assert_eq!(t.curves.len(), l.curves.len(), "{id}");
            for (a, b) in l.maximum.iter().zip(&t.maximum) {
                assert!(opt_rel(*a, *b) <= 1e-6, "{id}: {a:?} vs {b:?}");
            }
            for (ct, cl) in t.curves.iter().zip(&l.curves) {
                for (a, b) in cl.value.iter().zip(&ct.value) {
                    if a.is_some() || b.is_some() {
                        assert!(opt_rel(*a, *b) <= 1e-6, "{id} curve: {a:?} vs {b:?}");
                    }
                }
            }
            // Where the maximum function is flat (a peak the swept parameter does not
            // move) the minimiser may move; its value may not.
            assert!(opt_rel(l.minimum.value, t.minimum.value) <= 1e-6, "{id}");
        }
    }
}

#[test]
fn a_drafts_tolerances_keep_it_within_a_pixel() {
    // A draft (drawn while a control moves, redrawn in full when it stops) integrates to
    // DRAFT_REL_TOL and refines peaks to DRAFT_PEAK_TOL: every value
    // of Figs. 4, 5, 6, 9, 10a, 10b and 11 within 1e-4 of the reproduction's (a pixel of a
    // 500-px plot is 2e-3 of its axis), for the extended car with the delay and the
    // Manchester coach on the paper's spectrum and FRA class 4.
    for (id, tight, draft) in peak_sweeps_at(railcar::DRAFT_PEAK_TOL) {
        for (t, l) in tight.locations.iter().zip(&draft.locations) {
            for (a, b) in l.maximum.iter().zip(&t.maximum) {
                assert!(opt_rel(*a, *b) <= 1e-4, "draft {id}: {a:?} vs {b:?}");
            }
        }
    }
    let high = RandomInput::Paper(railcar::PowerLawSpectrum::HIGH);
    for car in [
        ExtendedCar::paper_with_pitch_and_delay(110.0),
        ExtendedCar::manchester_benchmark_1(110.0),
    ] {
        for spectrum in [high.clone(), fra4(110.0)] {
            for id in ["10a", "10b", "11"] {
                let sweep = figure_sweep(id, 21).unwrap();
                let tight = ext_rms_sweep(&car, &spectrum, Band::RMS, &sweep, RMS_REL_TOL).unwrap();
                let draft =
                    ext_rms_sweep(&car, &spectrum, Band::RMS, &sweep, railcar::DRAFT_REL_TOL)
                        .unwrap();
                for (t, l) in tight.locations.iter().zip(&draft.locations) {
                    for (a, b) in l.rms_g.iter().zip(&t.rms_g) {
                        if a.is_some() || b.is_some() {
                            assert!(opt_rel(*a, *b) <= 1e-4, "draft {id}: {a:?} vs {b:?}");
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn every_extended_figure_is_laid_out_and_exports_csv() {
    for car in [
        ExtendedCar::paper_with_pitch_and_delay(110.0),
        ExtendedCar::manchester_benchmark_1(110.0),
    ] {
        let s = FigureSettings {
            draft: true,
            ..settings(21, fra4(110.0))
        };
        let plots = extended_all_plots(&car, &s, Units::Si).unwrap();
        assert_eq!(plots.len(), FigureId::EXTENDED.len());
        for (plot, id) in plots.iter().zip(FigureId::EXTENDED) {
            assert_eq!(plot.id, id);
            assert!(plot.title.starts_with(id.spec().title), "{id}");
            let csv = plot_csv(plot);
            let table = csv.split("\n\n").next().unwrap();
            assert_eq!(table.lines().count(), 1 + plot.series[0].x.len(), "{id}");
            assert!(plot.series.iter().all(|s| s.y.len() == s.x.len()));
        }
        // The sweeps and Fig. 3 name the extended car's four points.
        for p in plots
            .iter()
            .filter(|p| ["3", "10a", "12"].contains(&p.id.as_str()))
        {
            let names: Vec<&str> = p.series.iter().map(|s| s.name.as_str()).collect();
            assert!(
                names.contains(&"rear end") && names.contains(&"front end"),
                "{names:?}"
            );
        }
    }
    // Without a speed there are no filters, and the list leaves them out.
    let s = settings(21, fra4(110.0));
    let e = extended_figure_plot("filters", &ExtendedCar::paper(), &s, Units::Us).unwrap_err();
    assert!(
        e.field == "figure" && e.message.contains("filters"),
        "{e:?}"
    );
    let all = extended_all_plots(&ExtendedCar::paper(), &s, Units::Us).unwrap();
    assert_eq!(all.len(), FigureId::EXTENDED.len() - 1);
}

#[test]
fn figures_of_the_wrong_model_are_refused_naming_the_figure() {
    let s = settings(21, fra4(110.0));
    for id in [FigureId::Filters, FigureId::Modes] {
        let e = plot_figure(id, &CarParameters::PAPER, &s, Units::Us).unwrap_err();
        assert_eq!(e.field, "figure");
        assert!(e.message.contains(&format!("figure {id}")), "{}", e.message);
        assert!(e.message.contains("extended"), "{}", e.message);
        assert_eq!(id.as_str().parse::<FigureId>().unwrap(), id);
        assert_eq!(serde_json::to_string(&id).unwrap(), format!("\"{id}\""));
    }
    // The paper's list of figures is unchanged.
    assert!(figure_plot("modes", &CarParameters::PAPER, &s, Units::Us).is_err());
    let car = ExtendedCar::paper_with_pitch_and_delay(110.0);
    let e = extended_figure_plot("front", &car, &s, Units::Us).unwrap_err();
    assert!(e.message.contains("filters, modes"), "{}", e.message);
    let e = extended_plot(FigureId::Front, &car, &s, Units::Us).unwrap_err();
    assert!(e.message.contains("design search"), "{}", e.message);
}

#[cfg(not(target_arch = "wasm32"))]
mod common;

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use super::*;
    use crate::common::railcar;
    use railcar::figures::plot_svg;

    #[test]
    fn svg_draws_the_new_figures() {
        let car = ExtendedCar::manchester_benchmark_1(110.0);
        let s = settings(21, fra4(110.0));
        for id in ["filters", "modes", "3", "13a"] {
            let plot = extended_figure_plot(id, &car, &s, Units::Us).unwrap();
            let svg = plot_svg(&plot, (640, 400)).unwrap();
            assert!(svg.contains("<polyline"), "{id}");
            assert!(svg.contains("<circle") || id == "3", "{id}: markers drawn");
        }
    }

    fn ok(args: &[&str]) -> String {
        let (code, out, err) = railcar(args);
        assert_eq!(code, 0, "{args:?}: {err}");
        out
    }

    #[test]
    fn the_cli_draws_the_extended_figures() {
        // The modes' frequencies, as `metrics --model extended` lists them.
        let metrics: serde_json::Value = serde_json::from_str(&ok(&[
            "metrics",
            "--input",
            "random",
            "--model",
            "extended",
            "--preset",
            "paper_pitch_delay",
            "--speed",
            "110",
            "--track",
            "fra4",
        ]))
        .unwrap();
        let csv = ok(&[
            "figure",
            "--model",
            "extended",
            "modes",
            "--preset",
            "paper_pitch_delay",
            "--csv",
        ]);
        let header = csv.lines().next().unwrap();
        let modes = metrics["modes"].as_array().unwrap();
        assert_eq!(header.matches("\"mode ").count(), modes.len(), "{header}");
        for m in modes {
            let f = m["f_hz"].as_f64().unwrap();
            let digits = (3 - f.log10().floor() as i32).max(0) as usize;
            assert!(
                header.contains(&format!("{f:.digits$} Hz")),
                "{f}: {header}"
            );
        }
        let svg = ok(&["figure", "--model", "extended", "modes"]);
        assert!(
            svg.starts_with("<svg") && svg.contains("Hz, ζ = "),
            "{}",
            &svg[..200]
        );
        // The paper's car with the delay off: the paper model's Fig. 3, to the character.
        let ext = ok(&[
            "figure",
            "--model",
            "extended",
            "3",
            "--preset",
            "paper",
            "--no-delay",
            "--csv",
        ]);
        assert_eq!(ext, ok(&["figure", "3", "--csv"]));
        // With the delay: the four points, and the filters' marks.
        let tf = ok(&[
            "figure",
            "--model",
            "extended",
            "3",
            "--preset",
            "paper_pitch_delay",
            "--speed",
            "110",
            "--csv",
            "--points",
            "21",
        ]);
        assert!(tf.lines().next().unwrap().contains("rear end"));
        let svg = ok(&[
            "figure",
            "--model",
            "extended",
            "filters",
            "--speed",
            "110",
            "--pitch-radius",
            "24.5",
        ]);
        assert!(svg.contains("<circle"));
        // A figure that needs the delay's speed says so, naming --speed.
        let (code, _, err) = railcar(&["figure", "--model", "extended", "12"]);
        assert_eq!(code, 2);
        assert!(err.contains("--speed"), "{err}");
        let (code, _, err) = railcar(&["figure", "--model", "extended", "front"]);
        assert_eq!(code, 2);
        assert!(err.contains("filters, modes"), "{err}");
        let (code, _, err) = railcar(&["figure", "--model", "extended", "filters", "--no-delay"]);
        assert_eq!(code, 2);
        assert!(err.contains("speed"), "{err}");
    }
}
