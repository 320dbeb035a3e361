//! A ride in the time domain (issue 13) against the frequency domain: a sine's steady state
//! against the transfer functions, the impulse response's Fourier transform, energy without
//! damping, the paper model against the extended car's paper limit, and a long ride's rms
//! against the frequency-domain rms within its statistical confidence interval. Runs natively
//! and in wasm.
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use num_complex::Complex64;
use railcar::extended::{acceleration_g, ExtendedCar, ExtendedResponse, ResponsePoint};
use railcar::extended_analysis::ext_rms_acceleration;
use railcar::simulation::{
    simulate, simulate_accelerations, simulate_recording, synthetic_profile,
    synthetic_profile_in_band, Defect, DefectKind, Ride, RideHistory, RideProfile, RideSettings,
    SimCar, Stepper, MAX_SIM_AXLES,
};
use railcar::{
    Band, CarParameters, Location, RandomInput, Response, TrackInput, TrackSpectrum, FT_S_PER_MPH,
};
use std::f64::consts::PI;

const SPEED_MPH: f64 = 110.0;

fn v_ft_s() -> f64 {
    SPEED_MPH * FT_S_PER_MPH
}

/// The slowest decay rate min |Re λ| of the car's modes, 1/s.
fn slowest_decay(car: &SimCar) -> f64 {
    let s = nalgebra::Schur::new(car.state_matrix());
    s.complex_eigenvalues()
        .iter()
        .map(|l| -l.re)
        .fold(f64::INFINITY, f64::min)
}

/// The complex amplitude H with a(t) = Im(H e^{iωt}) per unit input amplitude, from the last
/// `periods` whole periods of `a` (a DFT at ω; samples_per_period an integer).
fn fitted_amplitude(
    a: &[f64],
    samples_per_period: usize,
    periods: usize,
    dt: f64,
    f: f64,
) -> Complex64 {
    let n = samples_per_period * periods;
    let start = a.len() - n;
    let w = 2.0 * PI * f;
    let sum: Complex64 = (start..a.len())
        .map(|j| a[j] * Complex64::from_polar(1.0, -w * j as f64 * dt))
        .sum();
    // (2/N) Σ a e^{−iωt} = H / i for a = Im(H e^{iωt}).
    Complex64::new(0.0, 1.0) * sum * (2.0 / n as f64)
}

fn sine_ride(
    car: &SimCar,
    points: &[ResponsePoint],
    f: f64,
    samples_per_period: usize,
) -> RideHistory {
    let periods = 10;
    let settle = 32.0 / slowest_decay(car);
    let duration = ((settle * f).ceil() + periods as f64) / f;
    let profile = RideProfile::Sine {
        amplitude_ft: 1.0,
        wavelength_ft: v_ft_s() / f,
    };
    let settings = RideSettings {
        speed_mph: SPEED_MPH,
        duration_s: duration,
        dt_s: 1.0 / (f * samples_per_period as f64),
    };
    simulate(car, &profile, points, &settings).expect("a valid ride")
}

/// The largest relative error |H_sim − H|/|H| over `points` at `f`.
fn sine_error(
    car: &SimCar,
    points: &[ResponsePoint],
    f: f64,
    spp: usize,
    want: &dyn Fn(ResponsePoint) -> Complex64,
) -> f64 {
    let h = sine_ride(car, points, f, spp);
    points
        .iter()
        .enumerate()
        .map(|(i, &p)| {
            let got = fitted_amplitude(&h.acceleration_g[i], spp, 10, h.dt_s, f);
            let w = want(p);
            (got - w).norm() / w.norm()
        })
        .fold(0.0, f64::max)
}

#[test]
fn paper_car_sine_steady_state_gives_the_transfer_function_to_1e_4() {
    let car = SimCar::paper(&CarParameters::PAPER).expect("valid");
    let r = Response::new(&CarParameters::PAPER);
    let points = [
        ResponsePoint::FrontEnd,
        ResponsePoint::Centre,
        ResponsePoint::Transformer,
    ];
    let loc = |p: ResponsePoint| match p {
        ResponsePoint::FrontEnd => Location::End,
        ResponsePoint::Centre => Location::Centre,
        _ => Location::Transformer,
    };
    for f in [0.7, 1.0, 2.0, 4.65, 8.0] {
        let q = r.amplitudes(f);
        let want = |p| acceleration_g(f, r.displacement(&q, loc(p)));
        // 400 samples a period: the hold's error (ωh)²/6 = 4.1e-5 (docs/model.md §15).
        let err = sine_error(&car, &points, f, 400, &want);
        assert!(err < 1e-4, "{f} Hz: relative error {err:e}");
    }
}

#[test]
fn extended_car_sine_steady_state_gives_the_transfer_function_to_1e_4() {
    // The Manchester coach with bogies and the axles' delays at 110 mph, every main point.
    let ext = ExtendedCar::manchester_benchmark_1(SPEED_MPH);
    let car = SimCar::extended(&ext).expect("valid");
    let r = ExtendedResponse::new(&ext).expect("valid");
    for f in [0.8, 1.5, 3.0, 6.0, 9.5] {
        let want = |p| r.acceleration(f, p);
        let err = sine_error(&car, &ResponsePoint::MAIN, f, 400, &want);
        assert!(err < 1e-4, "{f} Hz: relative error {err:e}");
    }
}

#[test]
fn the_holds_error_is_second_order_in_the_step() {
    // Halving the step quarters the error: err(h)/err(h/2) = 4 within 10 %, and the error at
    // 20 samples a period is below the stated bound (ωh)²/6 = 0.0165.
    let ext = ExtendedCar::paper_with_pitch_and_delay(SPEED_MPH);
    let car = SimCar::extended(&ext).expect("valid");
    let r = ExtendedResponse::new(&ext).expect("valid");
    let f = 2.0;
    let want = |p| r.acceleration(f, p);
    let points = [ResponsePoint::FrontEnd, ResponsePoint::Centre];
    let coarse = sine_error(&car, &points, f, 20, &want);
    let fine = sine_error(&car, &points, f, 40, &want);
    let ratio = coarse / fine;
    assert!((ratio - 4.0).abs() < 0.4, "{coarse:e} / {fine:e} = {ratio}");
    assert!(coarse < (2.0 * PI / 20.0f64).powi(2) / 6.0, "{coarse}");
}

/// The discrete-time Fourier transform h Σ x_j e^{−iω t_j}.
fn dtft(x: &[f64], dt: f64, f: f64) -> Complex64 {
    let w = 2.0 * PI * f * dt;
    let step = Complex64::from_polar(1.0, -w);
    let mut z = Complex64::new(1.0, 0.0);
    let mut sum = Complex64::new(0.0, 0.0);
    for (j, &v) in x.iter().enumerate() {
        if j % 4096 == 0 {
            z = Complex64::from_polar(1.0, -w * j as f64);
        }
        sum += v * z;
        z *= step;
    }
    sum * dt
}

#[test]
fn the_impulse_responses_fourier_transform_gives_the_transfer_function() {
    // A short cosine dip (4 ft at 110 mph: 25 ms) is an impulse for the car: the acceleration's
    // transform over the leading axle input's transform is H(ω) = Σ_k H_k e^{−iωτ_k}, every
    // axle's delay included, to 2e-4 of the larger axle term |H_k|, at 0.5–8.5 Hz. (Near 10 Hz
    // the centre of this car has a notch, |H| ≈ 5e-4 g/ft, the difference of far larger damper
    // and spring terms, where the hold's (ωh)² error, ~1e-3 at h = 0.5 ms, is no longer small
    // against it: 8 % there.)
    let ext = ExtendedCar::paper_with_pitch_and_delay(SPEED_MPH);
    let car = SimCar::extended(&ext).expect("valid");
    let r = ExtendedResponse::new(&ext).expect("valid");
    let defect = Defect {
        kind: DefectKind::Cosine,
        length_ft: 4.0,
        depth_ft: 0.01,
        start_ft: 0.0,
    };
    let profile = RideProfile::Defect(defect);
    let dt = 1.0 / 2000.0;
    let duration = 34.0 / slowest_decay(&car);
    let settings = RideSettings {
        speed_mph: SPEED_MPH,
        duration_s: duration,
        dt_s: dt,
    };
    let h = simulate(&car, &profile, &ResponsePoint::MAIN, &settings).expect("valid");
    let x0 = profile.lead_start_ft(car.axle_span_ft(), v_ft_s());
    let input: Vec<f64> = (0..h.len())
        .map(|j| defect.elevation_ft(x0 + v_ft_s() * h.time_s(j)))
        .collect();
    for f in [0.5, 1.0, 1.22, 2.0, 4.0, 7.0, 8.5] {
        let u = dtft(&input, dt, f);
        for (i, &p) in ResponsePoint::MAIN.iter().enumerate() {
            let got = dtft(&h.acceleration_g[i], dt, f) / u;
            let want = r.acceleration(f, p);
            let scale = r
                .axle_accelerations(f, p)
                .iter()
                .map(|h| h.norm())
                .fold(0.0, f64::max);
            let err = (got - want).norm() / scale;
            assert!(err < 2e-4, "{f} Hz {p:?}: {got} vs {want}, {err:e}");
        }
    }
}

#[test]
fn zero_damping_conserves_energy_to_round_off() {
    // The exact discretisation of an undamped car is exact for the free motion: its energy
    // stays constant to the round-off of Φ (about 1e-15 a step), here within 2e-9 over 200,000
    // steps, for the extended car with bogies (8 coordinates) and the paper's car.
    let mut ext = ExtendedCar::manchester_benchmark_1(SPEED_MPH);
    ext.car.ns = 0.0;
    ext.nb = 0.0;
    ext.np = 0.0;
    let paper = CarParameters {
        ns: 0.0,
        ng: 0.0,
        ..CarParameters::PAPER
    };
    for car in [
        SimCar::extended(&ext).expect("valid"),
        SimCar::paper(&paper).expect("valid"),
    ] {
        let n = car.dof_count();
        let mut stepper = Stepper::new(&car, 1.0 / 200.0);
        for i in 0..n {
            stepper.state[i] = 0.01 * (1.0 + i as f64);
            stepper.state[n + i] = 0.02 * (i as f64 - 1.5);
        }
        let energy = |s: &Stepper| car.energy_at_rest_track(&s.state[..n], &s.state[n..2 * n]);
        let e0 = energy(&stepper);
        let zero = [0.0; MAX_SIM_AXLES];
        let mut worst = 0.0f64;
        for j in 0..200_000 {
            stepper.step(&zero, &zero);
            if j % 1000 == 0 {
                worst = worst.max((energy(&stepper) - e0).abs() / e0);
            }
        }
        assert!(worst < 2e-9, "n = {n}: energy drift {worst:e}");
    }
}

#[test]
fn paper_model_and_extended_paper_limit_give_the_same_history() {
    let paper = SimCar::paper(&CarParameters::PAPER).expect("valid");
    let ext = SimCar::extended(&ExtendedCar::paper()).expect("valid");
    let profile = RideProfile::Sampled(
        synthetic_profile_in_band(
            &TrackSpectrum::Fra { class: 4 },
            5000.0,
            v_ft_s() / 200.0,
            11,
            0.0,
            f64::INFINITY,
        )
        .expect("valid"),
    );
    let settings = RideSettings {
        speed_mph: SPEED_MPH,
        duration_s: 25.0,
        dt_s: 1.0 / 200.0,
    };
    let points = [
        ResponsePoint::FrontEnd,
        ResponsePoint::Centre,
        ResponsePoint::RearEnd,
        ResponsePoint::Transformer,
        ResponsePoint::Body(17.0),
    ];
    let a = simulate(&paper, &profile, &points, &settings).expect("valid");
    let b = simulate(&ext, &profile, &points, &settings).expect("valid");
    for (i, point) in points.iter().enumerate() {
        let scale = a.acceleration_g[i]
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()));
        let dscale = a.displacement_ft[i]
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()));
        for j in 0..a.len() {
            let (x, y) = (a.acceleration_g[i][j], b.acceleration_g[i][j]);
            assert!(
                (x - y).abs() < 1e-10 * scale,
                "{point:?} at {j}: {x} vs {y}"
            );
            let (x, y) = (a.displacement_ft[i][j], b.displacement_ft[i][j]);
            assert!(
                (x - y).abs() < 1e-10 * dscale,
                "{point:?} at {j}: {x} vs {y}"
            );
        }
    }
}

/// The rms over samples `skip..`.
fn rms(x: &[f64], skip: usize) -> f64 {
    let tail = &x[skip..];
    (tail.iter().map(|v| v * v).sum::<f64>() / tail.len() as f64).sqrt()
}

#[test]
fn a_long_rides_rms_agrees_with_the_frequency_domain_within_its_confidence_interval() {
    // FRA class 4 at 110 mph, the profile's spectrum kept over 0.3–10 Hz (at V), the paper's
    // car with pitch and delay: 600 s recorded after 20 s of settling. A Gaussian record of
    // length T of a response whose one-sided PSD G has the statistical bandwidth
    // B_s = (∫G df)²/∫G² df estimates the mean square with relative standard deviation
    // 1/√(B_s T) (Bendat & Piersol, "Random Data", 4th ed., §8.2.2), so the rms with 1/(2√(B_s T));
    // the 95 % interval is ±1.96 of that. (The random-phase profile has exact amplitudes, so its
    // scatter is smaller still: the interval is conservative.)
    let ext = ExtendedCar::paper_with_pitch_and_delay(SPEED_MPH);
    let car = SimCar::extended(&ext).expect("valid");
    let r = ExtendedResponse::new(&ext).expect("valid");
    let spectrum = TrackSpectrum::Fra { class: 4 };
    let (lo_hz, hi_hz) = (0.3, 10.0);
    let (settle, record, dt) = (20.0, 600.0, 1.0 / 200.0);
    let v = v_ft_s();
    let profile = RideProfile::Sampled(
        synthetic_profile_in_band(
            &spectrum,
            v * (settle + record) + car.axle_span_ft() + 10.0,
            v * dt,
            2026,
            lo_hz / v,
            hi_hz / v,
        )
        .expect("valid"),
    );
    let settings = RideSettings {
        speed_mph: SPEED_MPH,
        duration_s: settle + record,
        dt_s: dt,
    };
    let points = [
        ResponsePoint::FrontEnd,
        ResponsePoint::Centre,
        ResponsePoint::RearEnd,
    ];
    let h = simulate(&car, &profile, &points, &settings).expect("valid");
    let input = RandomInput::Track(TrackInput {
        spectrum,
        speed_mph: SPEED_MPH,
    });
    let band = Band::new(lo_hz, hi_hz).expect("valid");
    let freq = ext_rms_acceleration(&r, &input, band, &points);
    let skip = (settle / dt) as usize;
    for (i, &p) in points.iter().enumerate() {
        // B_s from G on a fine grid.
        let n = 20_000;
        let df = (hi_hz - lo_hz) / n as f64;
        let (mut s1, mut s2) = (0.0, 0.0);
        for k in 0..=n {
            let f = lo_hz + k as f64 * df;
            let g = r.output_psd(f, p, input.psd_ft2_per_hz(f));
            let wgt = if k == 0 || k == n { 0.5 } else { 1.0 };
            s1 += wgt * g * df;
            s2 += wgt * g * g * df;
        }
        let bandwidth = s1 * s1 / s2;
        let sigma = 1.0 / (2.0 * (bandwidth * record).sqrt());
        let want = freq[i].rms_g.expect("damped");
        let got = rms(&h.acceleration_g[i], skip);
        let rel = got / want - 1.0;
        assert!(
            rel.abs() < 1.96 * sigma,
            "{p:?}: time {got} g vs frequency {want} g ({rel:+.4}; B_s = {bandwidth:.3} Hz, \
             95 % interval ±{:.4})",
            1.96 * sigma
        );
    }
}

/// Whether two histories (index: point, then sample) hold the same samples to the bit.
fn same_bits(a: &[Vec<f64>], b: &[Vec<f64>]) -> bool {
    a.len() == b.len()
        && a.iter().zip(b).all(|(a, b)| {
            a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
        })
}

#[test]
fn the_kernel_gives_the_steppers_history_and_the_accelerations_alone_the_same_bits() {
    // The Manchester coach (16 states) and the paper's car (6, zero-padded to 8) over FRA
    // class 4 at five points (two blocks of output lanes, the second one lane full), 20 s at
    // 200 Hz. A second method: the state stepped by Stepper::step (row by row, x = (q, q̇),
    // the inputs' two matrices) from the same start, its displacement c·q at each point; the
    // kernel's (by columns, in the shifted state) agrees to 1e-12 of the largest. And the
    // accelerations without the displacements are the full ride's to the bit.
    let fra4 = TrackSpectrum::Fra { class: 4 };
    let points = [
        ResponsePoint::FrontEnd,
        ResponsePoint::Centre,
        ResponsePoint::RearEnd,
        ResponsePoint::Transformer,
        ResponsePoint::Body(20.0),
    ];
    let settings = RideSettings {
        speed_mph: SPEED_MPH,
        duration_s: 20.0,
        dt_s: 0.005,
    };
    let ext = ExtendedCar::manchester_benchmark_1(SPEED_MPH);
    let cars = [
        SimCar::extended(&ext).expect("valid"),
        SimCar::paper(&CarParameters::PAPER).expect("valid"),
    ];
    for car in &cars {
        let length = 60.0 * v_ft_s() + car.axle_span_ft();
        let sampled = synthetic_profile(&fra4, length, v_ft_s() * settings.dt_s, 5).expect("ok");
        let profile = RideProfile::Sampled(sampled);
        let full = simulate(car, &profile, &points, &settings).expect("a valid ride");
        let ride = Ride {
            car,
            profile: &profile,
            points: &points,
            settings: &settings,
        };
        let (acc, frames) =
            simulate_accelerations(&ride, false, &mut |_| true).expect("a valid ride");
        assert!(frames.is_none());
        assert!(acc.displacement_ft.iter().all(Vec::is_empty));
        assert_eq!(acc.acceleration_g.len(), points.len());
        assert!(same_bits(&acc.acceleration_g, &full.acceleration_g));
        // Both recording the same ride's frames: the recording's history is the full one's,
        // the accelerations alone the recording's, and their frames are one another's, to the
        // bit (the one set-up and loop).
        let (rec, rec_frames) =
            simulate_recording(&ride, true, &mut |_| true).expect("a valid ride");
        let (acc, acc_frames) =
            simulate_accelerations(&ride, true, &mut |_| true).expect("a valid ride");
        assert!(same_bits(&rec.displacement_ft, &full.displacement_ft));
        assert!(same_bits(&rec.acceleration_g, &full.acceleration_g));
        assert!(acc.displacement_ft.iter().all(Vec::is_empty));
        assert!(same_bits(&acc.acceleration_g, &rec.acceleration_g));
        let (rec_frames, acc_frames) = (rec_frames.expect("asked"), acc_frames.expect("asked"));
        assert!(!rec_frames.is_empty());
        assert_eq!(rec_frames, acc_frames);

        let (n, na) = (car.dof_count(), car.axle_count());
        let v = settings.speed_ft_s();
        let x0 = profile.lead_start_ft(car.axle_span_ft(), v);
        let inputs = |j: usize| {
            let mut s = [0.0; MAX_SIM_AXLES];
            let x = x0 + v * (j as f64 * settings.dt_s);
            for (sk, d) in s.iter_mut().zip(&car.axle_offset_ft) {
                *sk = profile.elevation_ft(x - d);
            }
            s
        };
        let rows: Vec<Vec<f64>> = points
            .iter()
            .map(|&p| car.output_row(p).expect("on the car"))
            .collect();
        let mut st = Stepper::new(car, settings.dt_s);
        st.state[..n].copy_from_slice(&car.static_deflection(&inputs(0)[..na]));
        let scale = full
            .displacement_ft
            .iter()
            .flatten()
            .fold(0.0f64, |m, d| m.max(d.abs()));
        let mut worst = 0.0f64;
        for j in 0..full.len() {
            for (row, d) in rows.iter().zip(&full.displacement_ft) {
                let want: f64 = (0..n).map(|i| row[i] * st.state[i]).sum();
                worst = worst.max((d[j] - want).abs());
            }
            st.step(&inputs(j), &inputs(j + 1));
        }
        assert!(
            scale > 0.0 && worst < 1e-12 * scale,
            "{worst:e} of {scale:e}"
        );
    }
}
