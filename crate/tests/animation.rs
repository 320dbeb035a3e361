//! The car animated (issue 13): a frame's geometry against the closed form (a pure pitch is a
//! straight line through the centre with slope θ, the bending shape's nodes where
//! sin(πx/L) = 2/π), every axle on the track at its own position, a ride's frames equal to the
//! simulation's own state, the Catmull-Rom interpolation's mid-frame error against its closed
//! form, the view's line, the modes' loop, decay and frequencies (against the paper model's own
//! modes), and bad input refused naming its field. Runs natively and in wasm.
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use railcar::extended::{ExtendedCar, ExtendedResponse, ResponsePoint};
use railcar::figures::{
    animation_modes, AnimatedCar, CarFrame, ModeAnimation, RideAnimation, FLOOR_Y_FT,
    MODE_AMPLITUDE_FT, WHEEL_RADIUS_FT,
};
use railcar::simulation::{
    simulate_with_frames, synthetic_profile, Defect, DefectKind, RideFrames, RideProfile,
    RideSettings, SimCar, MAX_FRAMES, MAX_FRAME_RATE_HZ, MAX_TRACK_SAMPLES,
};
use railcar::{mode_shape, CarParameters, Response, TrackSpectrum};
use std::f64::consts::PI;

const SPEED_MPH: f64 = 110.0;

/// A frame of `car` in `pose`-coordinates `q` over level track, × `scale`.
fn level_frame(car: &AnimatedCar, q: &[f64], scale: f64) -> CarFrame {
    let pose = car.pose(q, &[]);
    car.frame(&pose, &[[-10.0, 0.0], [100.0, 0.0]], scale)
        .expect("a valid frame")
}

/// The drawn track's height at `x` (linear between its points).
fn track_at(f: &CarFrame, x: f64) -> f64 {
    let t = &f.track;
    let i = t
        .windows(2)
        .position(|w| w[0][0] <= x && x <= w[1][0])
        .expect("x within the track");
    let (a, b) = (t[i], t[i + 1]);
    if b[0] == a[0] {
        return a[1];
    }
    a[1] + (b[1] - a[1]) * (x - a[0]) / (b[0] - a[0])
}

#[test]
fn a_pure_pitch_is_a_straight_line_through_the_centre_with_slope_theta() {
    let e = ExtendedCar::manchester_benchmark_1(SPEED_MPH);
    let car = AnimatedCar::extended(&e).expect("valid");
    let l = e.car.length_ft;
    let theta = 0.002;
    let scale = 50.0;
    let mut q = vec![0.0; car.dof_count()];
    q[1] = theta; // body pitch
    let f = level_frame(&car, &q, scale);
    for (x, y) in f.body_x_ft.iter().zip(&f.floor_ft) {
        let want = FLOOR_Y_FT + scale * theta * (x - 0.5 * l);
        assert!((y - want).abs() < 1e-12, "x = {x}: {y} vs {want}");
    }
    // Through the centre: the floor at L/2 is at rest; the rear end up (θ > 0).
    let centre = f.body_x_ft.iter().position(|x| (x - 0.5 * l).abs() < 1e-12);
    assert_eq!(f.floor_ft[centre.expect("L/2 drawn")], FLOOR_Y_FT);
    assert!(f.floor_ft.last() > f.floor_ft.first());
    // The roof follows the floor, the wheels stay on the level rail.
    for (r, fl) in f.roof_ft.iter().zip(&f.floor_ft) {
        assert!((r - fl - railcar::figures::BODY_HEIGHT_FT).abs() < 1e-12);
    }
    for w in &f.wheels {
        assert_eq!(w[1], WHEEL_RADIUS_FT);
    }
    // The secondary springs' tops are on the floor line at the truck centres.
    for s in &f.secondary {
        let want = FLOOR_Y_FT + scale * theta * (s[2] - 0.5 * l);
        assert!((s[3] - want).abs() < 1e-12);
    }
}

#[test]
fn the_bending_shape_has_its_nodes_where_sin_pi_x_over_l_is_2_over_pi() {
    let p = CarParameters::PAPER;
    let car = AnimatedCar::paper(&p).expect("valid");
    let l = p.length_ft;
    let qb = 0.01;
    let scale = 20.0;
    // The paper's q = (A, B, g): bending alone.
    let f = level_frame(&car, &[0.0, qb, 0.0], scale);
    for (x, y) in f.body_x_ft.iter().zip(&f.floor_ft) {
        let phi = 1.0 - 0.5 * PI * (PI * x / l).sin();
        assert!((y - FLOOR_Y_FT - scale * phi * qb).abs() < 1e-12, "x = {x}");
    }
    let pose = car.pose(&[0.0, qb, 0.0], &[]);
    let node = l / PI * (2.0 / PI).asin();
    for x in [node, l - node] {
        assert!(car.body_ft(&pose, x).abs() < 1e-15, "node at {x}");
        // Either side of a node the body moves the other way.
        let (a, b) = (car.body_ft(&pose, x - 0.5), car.body_ft(&pose, x + 0.5));
        assert!(a * b < 0.0, "{a} {b}");
    }
    // Ends up by q_B, centre down by (π/2 − 1) q_B.
    assert!((car.body_ft(&pose, 0.0) - qb).abs() < 1e-15);
    assert!((car.body_ft(&pose, 0.5 * l) - (1.0 - 0.5 * PI) * qb).abs() < 1e-15);
    assert!((mode_shape(0.5) - (1.0 - 0.5 * PI)).abs() < 1e-15);
}

fn manchester_ride(duration_s: f64) -> (SimCar, AnimatedCar, RideProfile, RideSettings) {
    let e = ExtendedCar::manchester_benchmark_1(SPEED_MPH);
    let sim = SimCar::extended(&e).expect("valid");
    let settings = RideSettings {
        speed_mph: SPEED_MPH,
        duration_s,
        dt_s: 0.002,
    };
    let v = settings.speed_ft_s();
    let length = v * (duration_s + 1.0) + sim.axle_span_ft();
    let profile = RideProfile::Sampled(
        synthetic_profile(&TrackSpectrum::Fra { class: 4 }, length, v * 0.002, 5).expect("ok"),
    );
    (
        sim,
        AnimatedCar::extended(&e).expect("valid"),
        profile,
        settings,
    )
}

#[test]
fn a_rides_frames_are_the_simulations_own_state_and_every_axle_sits_on_the_track() {
    let (sim, car, profile, settings) = manchester_ride(4.0);
    let points = [ResponsePoint::FrontEnd, ResponsePoint::Centre];
    let (history, frames) =
        simulate_with_frames(&sim, &profile, &points, &settings, &mut |_| true).expect("ok");
    // At most 60 frames per simulated second, each a whole number of steps.
    let stride = frames.stride(settings.dt_s);
    assert_eq!(stride, 9); // ⌈1/(60 · 0.002)⌉
    assert!(1.0 / frames.frame_s <= MAX_FRAME_RATE_HZ + 1e-9);
    assert_eq!(frames.len(), history.len().div_ceil(stride));
    let anim = RideAnimation::new(car.clone(), frames).expect("the ride's car");
    let big = history.displacement_ft[1]
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    for j in (0..anim.frames.len()).step_by(7) {
        let t = j as f64 * anim.frames.frame_s;
        let (pose, _) = anim.pose_at(t);
        for (i, x) in [0.0, 0.5 * sim.length_ft].into_iter().enumerate() {
            let want = history.displacement_ft[i][j * stride];
            // f32 storage: 6e-8 relative.
            assert!(
                (car.body_ft(&pose, x) - want).abs() <= 1e-6 * big,
                "t = {t}: {} vs {want}",
                car.body_ft(&pose, x)
            );
        }
        // Each wheel sits on the drawn track at its own axle's place (between frames too).
        for dt in [0.0, 0.37 * anim.frames.frame_s] {
            let f = anim.frame(t + dt, 80.0).expect("a frame");
            for w in &f.wheels {
                let touch = w[1] - WHEEL_RADIUS_FT;
                assert!((touch - track_at(&f, w[0])).abs() < 1e-9, "t = {t}");
            }
        }
    }
    // The axles read different places: the delays are in the drawing.
    let (pose, _) = anim.pose_at(1.0);
    assert!(pose.inputs_ft[0] != pose.inputs_ft[3]);
    // A ride's frames refused for a car with other coordinates, naming `frames`.
    let paper = AnimatedCar::paper(&CarParameters::PAPER).expect("valid");
    let e = RideAnimation::new(paper, anim.frames.clone()).expect_err("not its car");
    assert_eq!(e.field, "frames");
}

#[test]
fn the_paper_models_ride_puts_every_axle_on_one_level_input() {
    let p = CarParameters::PAPER;
    let sim = SimCar::paper(&p).expect("valid");
    let d = Defect {
        kind: DefectKind::Cosine,
        length_ft: 30.0,
        depth_ft: 0.05,
        start_ft: 0.0,
    };
    let settings = RideSettings {
        speed_mph: SPEED_MPH,
        duration_s: 3.0,
        dt_s: 0.005,
    };
    let (_, frames) = simulate_with_frames(
        &sim,
        &RideProfile::Defect(d),
        &[ResponsePoint::Centre],
        &settings,
        &mut |_| true,
    )
    .expect("ok");
    let anim = RideAnimation::new(AnimatedCar::paper(&p).expect("ok"), frames).expect("ok");
    assert!(anim.car.in_phase());
    // On the dip (1 s after the start the axle reaches it): every wheel at the same height,
    // the track drawn level, the view following it.
    let f = anim.frame(1.1, 40.0).expect("a frame");
    assert_eq!(f.track.len(), 2);
    assert!(f
        .wheels
        .iter()
        .all(|w| (w[1] - f.wheels[0][1]).abs() < 1e-12));
    assert!(f.track.iter().all(|t| t[1].abs() < 1e-12));
    let (pose, _) = anim.pose_at(1.1);
    assert!(
        pose.inputs_ft[0] < -0.01,
        "on the dip: {}",
        pose.inputs_ft[0]
    );
    assert!((f.reference[0] - pose.inputs_ft[0]).abs() < 1e-12 && f.reference[1] == 0.0);
    assert!(anim.suggested_scale() >= 1.0);
}

#[test]
fn catmull_rom_between_frames_is_off_by_its_closed_form_at_mid_frame() {
    // A cosine recorded every Δ: at mid-frame the cubic is off by 3a⁴/8 (a = ωΔ/2) to leading
    // order ((18 cos a − 2 cos 3a)/16 exactly, for a cosine peaking there).
    let (f_hz, frame_s) = (5.0, 0.02);
    let w = 2.0 * PI * f_hz;
    let t_mid = 10.5 * frame_s;
    let frames = RideFrames {
        frame_s,
        dof_count: 1,
        speed_ft_s: 0.0,
        lead_start_ft: 0.0,
        axle_offset_ft: vec![0.0],
        track_start_ft: 0.0,
        track_spacing_ft: 1.0,
        coordinates: (0..40)
            .map(|j| (w * (j as f64 * frame_s - t_mid)).cos() as f32)
            .collect(),
        track_ft: vec![0.0; 2],
    };
    frames.validate().expect("consistent");
    let mut out = [0.0];
    frames.coordinates_at(t_mid, &mut out);
    let a = 0.5 * w * frame_s;
    let exact = (18.0 * a.cos() - 2.0 * (3.0 * a).cos()) / 16.0;
    assert!((out[0] - exact).abs() < 1e-6, "{} vs {exact}", out[0]);
    let leading = 3.0 * a.powi(4) / 8.0;
    assert!(((1.0 - out[0]) - leading).abs() < 0.05 * leading);
    // At the frames it is the frames' values.
    frames.coordinates_at(10.0 * frame_s, &mut out);
    assert_eq!(out[0], f64::from(frames.coordinates[10]));
    // A quadratic is reproduced exactly (within f32).
    let quad = RideFrames {
        coordinates: (0..10).map(|j| (j * j) as f32).collect(),
        ..frames.clone()
    };
    quad.coordinates_at(4.25 * frame_s, &mut out);
    assert!((out[0] - 4.25 * 4.25).abs() < 1e-9);
}

#[test]
fn the_view_follows_the_tracks_straight_line() {
    let e = ExtendedCar::manchester_benchmark_1(SPEED_MPH);
    let car = AnimatedCar::extended(&e).expect("valid");
    let l = e.car.length_ft;
    // The car resting on a track that rises 1 in 100 (every spring at rest: everything on the
    // line): drawn, the track is at the rail and the car at rest.
    let (a, b) = (0.3, 0.01);
    let line = |x: f64| a + b * (x - 0.5 * l);
    let track: Vec<[f64; 2]> = (0..=20)
        .map(|i| {
            let x = -8.5 + i as f64 * (l + 17.0) / 20.0;
            [x, line(x)]
        })
        .collect();
    let inputs: Vec<f64> = car.axle_x_ft().iter().map(|&x| line(x)).collect();
    let mut q = vec![0.0; car.dof_count()];
    q[0] = a; // bounce
    q[1] = b; // pitch
    let r = ExtendedResponse::new(&e).expect("ok");
    for (i, d) in r.dofs().iter().enumerate() {
        use railcar::extended::Dof;
        let xc = [e.car.truck_ft, l - e.car.truck_ft];
        match d {
            Dof::BogieBounce(j) => q[i] = line(xc[*j]),
            Dof::BogiePitch(_) => q[i] = b,
            Dof::Transformer => q[i] = line(e.transformer_x_ft),
            _ => {}
        }
    }
    let pose = car.pose(&q, &inputs);
    let f = car.frame(&pose, &track, 100.0).expect("a frame");
    let rest = level_frame(&car, &vec![0.0; car.dof_count()], 100.0);
    assert!((f.reference[0] - a).abs() < 1e-12 && (f.reference[1] - b).abs() < 1e-12);
    assert!(f.track.iter().all(|p| p[1].abs() < 1e-9));
    for (x, y) in f.floor_ft.iter().zip(&rest.floor_ft) {
        assert!((x - y).abs() < 1e-9);
    }
    for (x, y) in f.primary.iter().zip(&rest.primary) {
        assert!((x[1] - y[1]).abs() < 1e-9 && (x[3] - y[3]).abs() < 1e-9);
    }
    assert_eq!(f.transformer.is_some(), e.car.transformer_weight_lb > 0.0);
    if let (Some(t), Some(r)) = (f.transformer, rest.transformer) {
        assert!((t[3] - r[3]).abs() < 1e-9);
    }
}

#[test]
fn a_mode_loops_at_its_damped_frequency_and_states_its_decay() {
    let e = ExtendedCar::manchester_benchmark_1(SPEED_MPH);
    let modes = animation_modes(&e, false).expect("valid");
    let r = ExtendedResponse::new(&e).expect("ok");
    let all = r.modes();
    assert_eq!(modes.len(), all.len());
    for (m, x) in modes.iter().zip(&all) {
        assert_eq!(m.f_hz, x.f_hz);
        if x.oscillatory {
            // Successive peaks: e^(Re λ · 2π/Im λ).
            let ratio = (x.eigenvalue.re * 2.0 * PI / x.eigenvalue.im).exp();
            let decay = m.decay_per_cycle.expect("oscillatory");
            assert!(
                (decay - (1.0 - ratio)).abs() < 1e-12,
                "{decay} vs {}",
                1.0 - ratio
            );
            assert!((m.loop_s - 1.0 / x.damped_f_hz).abs() < 1e-12);
        }
    }
    for (i, m) in modes.iter().enumerate().filter(|(_, m)| m.oscillatory) {
        let anim = ModeAnimation::new(&e, false, i).expect("a mode");
        let scale = 12.0;
        let a = anim.frame(0.3 * m.loop_s, scale).expect("frame");
        let b = anim.frame(1.3 * m.loop_s, scale).expect("frame");
        for (p, q) in a.floor_ft.iter().zip(&b.floor_ft) {
            assert!((p - q).abs() < 1e-9, "mode {i} loops");
        }
        // Half a period later every displacement is reversed.
        let c = anim.frame(0.8 * m.loop_s, scale).expect("frame");
        for (p, q) in a.floor_ft.iter().zip(&c.floor_ft) {
            assert!(((p - FLOOR_Y_FT) + (q - FLOOR_Y_FT)).abs() < 1e-9);
        }
        // At t = 0 the largest drawn displacement is the mode amplitude × scale.
        let coords = anim.coordinates_at(0.0);
        let pose = anim.car.pose(&coords, &[]);
        let biggest = (0..=48)
            .map(|k| {
                anim.car
                    .body_ft(&pose, k as f64 * e.car.length_ft / 48.0)
                    .abs()
            })
            .chain(pose.transformer_ft.map(f64::abs))
            .fold(0.0, f64::max);
        assert!(
            biggest <= MODE_AMPLITUDE_FT * (1.0 + 1e-9),
            "mode {i}: {biggest}"
        );
    }
    let e2 = ModeAnimation::new(&e, false, modes.len()).expect_err("beyond the modes");
    assert_eq!(e2.field, "mode");
}

#[test]
fn the_paper_models_modes_are_its_three_without_pitch() {
    // Undamped, |λ|/2π is the undamped natural frequency: the paper model's own modes (from
    // its symmetric eigenproblem) to rounding.
    let p = CarParameters {
        ns: 0.0,
        ng: 0.0,
        ..CarParameters::PAPER
    };
    let modes = animation_modes(&ExtendedCar::from_paper(p), true).expect("valid");
    let own = Response::new(&p).modes();
    assert_eq!(modes.len(), 3);
    for (m, o) in modes.iter().zip(&own) {
        assert!(
            (m.f_hz - o.f_hz).abs() < 1e-9 * o.f_hz,
            "{} vs {}",
            m.f_hz,
            o.f_hz
        );
        assert!(!m.label.contains("pitch"), "{}", m.label);
        assert!(m.decay_per_cycle.expect("oscillatory").abs() < 1e-12);
    }
    // With the paper's damping: still three, the extended car's four less its pitch mode.
    let damped = ExtendedCar::from_paper(CarParameters::PAPER);
    assert_eq!(animation_modes(&damped, true).expect("ok").len(), 3);
    assert_eq!(animation_modes(&damped, false).expect("ok").len(), 4);
}

#[test]
fn bad_input_is_refused_naming_its_field() {
    let car = AnimatedCar::paper(&CarParameters::PAPER).expect("valid");
    let pose = car.pose(&[0.0, 0.0, 0.0], &[]);
    for scale in [0.0, -1.0, f64::NAN, f64::INFINITY, 1e5] {
        let e = car.frame(&pose, &[], scale).expect_err("refused");
        assert_eq!(e.field, "scale", "{scale}");
    }
    let bad = CarParameters {
        length_ft: -1.0,
        ..CarParameters::PAPER
    };
    assert!(AnimatedCar::paper(&bad).is_err());
    // Frames that are not whole frames, or not finite, are refused naming `frames`.
    let good = RideFrames {
        frame_s: 0.02,
        dof_count: 3,
        speed_ft_s: 100.0,
        lead_start_ft: 0.0,
        axle_offset_ft: vec![0.0],
        track_start_ft: 0.0,
        track_spacing_ft: 1.0,
        coordinates: vec![0.0; 30],
        track_ft: vec![0.0; 10],
    };
    assert!(good.validate().is_ok());
    for f in [
        RideFrames {
            coordinates: vec![0.0; 31],
            ..good.clone()
        },
        RideFrames {
            frame_s: 0.0,
            ..good.clone()
        },
        RideFrames {
            track_ft: vec![f32::NAN; 10],
            ..good.clone()
        },
        RideFrames {
            dof_count: 0,
            ..good.clone()
        },
    ] {
        assert_eq!(f.validate().expect_err("refused").field, "frames");
    }
    // A time outside the ride is held within it (no panic, the end frames).
    let anim = RideAnimation::new(car, good).expect("ok");
    for t in [f64::NAN, -5.0, 1e9, f64::INFINITY] {
        assert!(anim.frame(t, 10.0).is_ok());
    }
}

#[test]
fn a_long_ride_is_recorded_within_the_frame_and_track_budgets() {
    let e = ExtendedCar::manchester_benchmark_1(SPEED_MPH);
    let sim = SimCar::extended(&e).expect("valid");
    let settings = RideSettings {
        speed_mph: SPEED_MPH,
        duration_s: 3600.0,
        dt_s: 0.005,
    };
    let profile = RideProfile::Sine {
        amplitude_ft: 0.01,
        wavelength_ft: 60.0,
    };
    let f = RideFrames::plan(&sim, &profile, &settings);
    let frames = settings.samples().div_ceil(f.stride(settings.dt_s));
    assert!(frames <= MAX_FRAMES, "{frames}");
    assert!(f.track_ft.len() <= MAX_TRACK_SAMPLES);
    // The track reaches past everything the car passes over.
    let v = settings.speed_ft_s();
    let end = f.track_start_ft + f.track_spacing_ft * (f.track_ft.len() - 1) as f64;
    assert!(end >= f.lead_start_ft + v * settings.duration_s + sim.length_ft);
    assert!(f.track_start_ft <= f.lead_start_ft - sim.length_ft);
}
