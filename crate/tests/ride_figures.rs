//! A ride's study and figures (issue 13): the progress and stop of a simulation, the 5-s rms
//! distribution's 95th percentile against the comfort indices', the simulated PSD of a long
//! ride on a synthetic track within its confidence band of the frequency-domain PSD, and the
//! history figure's band holding the history's extremes. Runs natively and in wasm.
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use railcar::extended::{ExtendedCar, ResponsePoint};
use railcar::figures::{ride_history_plot, ride_psd_plot, ride_rms_plot, FigureId};
use railcar::profile::chi_square_quantile;
use railcar::simulation::{
    plan_ride, simulate, simulate_with_progress, Defect, DefectKind, RideSource, SimCar,
    PROGRESS_STEPS, RIDE_POINTS, STOPPED,
};
use railcar::time_comfort::{block_rms, percentile, time_comfort, COMFORT_WINDOW_S};
use railcar::{ride_study, CarParameters, RideCar, TrackSpectrum, Units, M_S2_PER_G};

const SPEED_MPH: f64 = 110.0;

/// The study of a ride of the paper's car with pitch and delay over FRA class 4 at
/// [`SPEED_MPH`] (seed `seed`, `duration_s`, plots of `buckets` buckets).
fn paper_pitch_fra4_study(seed: u64, duration_s: f64, buckets: usize) -> railcar::RideStudy {
    let ext = ExtendedCar::paper_with_pitch_and_delay(SPEED_MPH);
    ride_study(
        RideCar::Extended(&ext),
        &fra4(seed),
        SPEED_MPH,
        Some(duration_s),
        None,
        buckets,
        &mut |_| true,
    )
    .expect("valid")
}

fn fra4(seed: u64) -> RideSource {
    RideSource::Synthetic {
        spectrum: TrackSpectrum::Fra { class: 4 },
        seed,
        length_ft: None,
    }
}

#[test]
fn progress_is_reported_in_chunks_and_can_stop_the_ride() {
    let car = SimCar::paper(&CarParameters::PAPER).expect("valid");
    let plan = plan_ride(&car, &fra4(5), SPEED_MPH, Some(60.0), None).expect("valid");
    let mut seen = Vec::new();
    let with = simulate_with_progress(
        &car,
        &plan.profile,
        &RIDE_POINTS,
        &plan.settings,
        &mut |f| {
            seen.push(f);
            true
        },
    )
    .expect("valid");
    // The same history as without progress; one call per chunk and one at the end.
    let without = simulate(&car, &plan.profile, &RIDE_POINTS, &plan.settings).expect("valid");
    assert_eq!(with, without);
    let samples = plan.settings.samples();
    assert_eq!(seen.len(), samples / PROGRESS_STEPS + 1, "{seen:?}");
    assert!(seen.windows(2).all(|w| w[0] < w[1]), "{seen:?}");
    assert_eq!(*seen.last().unwrap(), 1.0);
    assert!((seen[0] - PROGRESS_STEPS as f64 / samples as f64).abs() < 1e-15);
    // Asked to stop after the second chunk: refused with the field STOPPED, no more calls.
    let mut calls = 0;
    let e = simulate_with_progress(
        &car,
        &plan.profile,
        &RIDE_POINTS,
        &plan.settings,
        &mut |_| {
            calls += 1;
            calls < 2
        },
    )
    .expect_err("stopped");
    assert_eq!(e.field, STOPPED, "{e}");
    assert_eq!(calls, 2);
    // The study stops the same way, and reports its own progress up to 1.
    let mut last = 0.0;
    let r = ride_study(
        RideCar::Paper(&CarParameters::PAPER),
        &fra4(5),
        SPEED_MPH,
        Some(30.0),
        None,
        400,
        &mut |f| {
            assert!(f >= last, "{f} after {last}");
            last = f;
            true
        },
    );
    assert!(r.is_ok());
    assert_eq!(last, 1.0);
    let e = ride_study(
        RideCar::Paper(&CarParameters::PAPER),
        &fra4(5),
        SPEED_MPH,
        Some(30.0),
        None,
        400,
        &mut |_| false,
    )
    .expect_err("stopped");
    assert_eq!(e.field, STOPPED);
}

#[test]
fn the_distributions_percentile_is_the_comfort_indices_and_the_history_band_holds_the_extremes() {
    let study = paper_pitch_fra4_study(11, 120.0, 600);
    // The same ride run directly.
    let ext = ExtendedCar::paper_with_pitch_and_delay(SPEED_MPH);
    let car = SimCar::extended(&ext).expect("valid");
    let plan = plan_ride(&car, &fra4(11), SPEED_MPH, Some(120.0), None).expect("valid");
    let h = simulate(&car, &plan.profile, &RIDE_POINTS, &plan.settings).expect("valid");
    assert_eq!(study.samples, h.len());
    for (i, p) in study.points.iter().enumerate() {
        let want = time_comfort(&h.acceleration_g[i], h.dt_s);
        assert_eq!(p.comfort, want);
        // The histogram's dashed line is a_ZP95, the 95th percentile of its 5-s values, and its
        // counts add up to the number of blocks.
        let plot = ride_rms_plot(&study, i, Units::Us).expect("a point");
        assert_eq!(plot.id, FigureId::RideRms);
        let p95 = plot
            .series
            .iter()
            .find(|s| s.name.starts_with("a_ZP95"))
            .expect("the percentile's line");
        assert_eq!(p95.x[0], want.cc_z_p95_m_s2);
        assert_eq!(percentile(&p.block_rms_m_s2, 95.0), want.cc_z_p95_m_s2);
        assert_eq!(p.block_rms_m_s2.len(), (120.0 / COMFORT_WINDOW_S) as usize);
        let hist = &plot.series[0];
        let total: f64 = hist.y.iter().skip(1).step_by(2).flatten().sum();
        assert_eq!(total as usize, p.block_rms_m_s2.len(), "{:?}", hist.y);
        // EN 12299's boundaries as 5-s values N_MV/6, up to the first above every value.
        let lines: Vec<f64> = plot
            .series
            .iter()
            .filter(|s| s.name.starts_with("N_MV,z ="))
            .map(|s| s.x[0])
            .collect();
        assert!((lines[0] - 1.0 / 6.0).abs() < 1e-15, "{lines:?}");
        let top = p.block_rms_m_s2.iter().copied().fold(0.0, f64::max);
        let scale_top = 5.0 / 6.0;
        assert!(*lines.last().unwrap() > top.max(want.cc_z_p95_m_s2) || lines.len() == 4);
        assert!(lines.len() < 4 || *lines.last().unwrap() == scale_top || top >= scale_top);
        assert!(lines.len() == 1 || lines[lines.len() - 2] <= top.max(want.cc_z_p95_m_s2));
        assert!(
            plot.description.contains(p.n_mv_z_rating),
            "{}",
            plot.description
        );
        assert!(plot.description.contains("lower bound of N_MV"));
        // The history's band reaches the history's extremes (in m/s²).
        let plot = ride_history_plot(&study, i, Units::Us).expect("a point");
        let band = &plot.series[0];
        let hi = band.y.iter().flatten().copied().fold(f64::MIN, f64::max);
        let lo = band.y.iter().flatten().copied().fold(f64::MAX, f64::min);
        let max = h.acceleration_g[i].iter().copied().fold(f64::MIN, f64::max);
        let min = h.acceleration_g[i].iter().copied().fold(f64::MAX, f64::min);
        assert_eq!(hi, max * M_S2_PER_G);
        assert_eq!(lo, min * M_S2_PER_G);
        assert!(band.x.len() <= 2 * 600);
        assert_eq!(
            block_rms(
                &railcar::time_comfort::weighted_histories(&h.acceleration_g[i], h.dt_s).wb_m_s2,
                h.dt_s,
                COMFORT_WINDOW_S
            ),
            p.block_rms_m_s2
        );
    }
}

#[test]
fn a_long_rides_simulated_psd_lies_within_its_band_of_the_frequency_domain_psd() {
    // FRA class 4 at 110 mph, the paper's car with pitch and delay, a 300-s ride. Welch's
    // estimate Ĝ with ν degrees of freedom has νĜ/G ~ χ²(ν) at each bin (Bendat & Piersol,
    // "Random Data", §8.5.4); the sum over M = 11 neighbouring bins has
    // ν_M = Mν / (1 + 2 Σ_j (1 − j/M) ρ_j²) (the window's bin correlation; `averaged_dof`).
    // Summed over 11 bins around 1, 2, 4, 6, 8 and 10 Hz, the frequency-domain PSD over the
    // simulated one lies within the 99 % band [ν_M/χ²_0.995, ν_M/χ²_0.005] (about ±15 % with 10-s segments) at every
    // point (one sum misses it with probability 1 %; the random-phase profile has exact
    // amplitudes, so it scatters less than a Gaussian record). The sums also hold across the
    // deep notches of the trucks' delay, where Welch's leakage fills a single bin. Below
    // 10 Hz the step's error (of order (2πf h)²/3 in power at h = 5 ms: 3 % at 10 Hz) stays
    // inside the band; a wrong scale (a factor 2, Hz against rad/s) falls far outside it.
    let study = paper_pitch_fra4_study(2026, 300.0, 400);
    assert!(study.synthetic);
    let m = 11usize;
    for p in study.points.iter() {
        let psd = p.psd.as_ref().expect("a synthetic track has a PSD");
        let mf = m as f64;
        let r: f64 = psd
            .bin_correlation
            .iter()
            .enumerate()
            .map(|(j, rho2)| 2.0 * (1.0 - (j + 1) as f64 / mf) * rho2)
            .sum();
        let nu = mf * psd.dof / (1.0 + r);
        let lo = nu / chi_square_quantile(0.995, nu);
        let hi = nu / chi_square_quantile(0.005, nu);
        assert!(hi / lo < 1.4, "{lo} … {hi} (ν = {nu})");
        for f0 in [1.0, 2.0, 4.0, 6.0, 8.0, 10.0] {
            let k0 = psd.f_hz.iter().position(|&f| f >= f0).expect("in range");
            let (s, f): (f64, f64) = (k0 - m / 2..=k0 + m / 2).fold((0.0, 0.0), |(s, f), k| {
                (
                    s + psd.simulated_g2_per_hz[k],
                    f + psd.frequency_g2_per_hz[k],
                )
            });
            let ratio = f / s;
            assert!(
                (lo..=hi).contains(&ratio),
                "{} at {f0} Hz: frequency/simulated {ratio} outside [{lo}, {hi}]",
                p.name
            );
        }
        // The rms: within 5 % of the frequency domain's (simulation.rs's test holds a 600-s
        // ride to its interval of a few per cent).
        let fd = p.frequency_rms_g.expect("bounded");
        assert!(
            (p.comfort.rms_g / fd - 1.0).abs() < 0.05,
            "{} vs {fd}",
            p.comfort.rms_g
        );
    }
    let plot = ride_psd_plot(&study, 0, Units::Si).expect("a PSD");
    assert!(plot.log_axes);
    assert!(plot.y_label.contains("(m/s²)²/Hz"), "{}", plot.y_label);
    // The SI plot is the US one times (M_S2_PER_G)².
    let us = ride_psd_plot(&study, 0, Units::Us).expect("a PSD");
    let (a, b) = (plot.series[3].y[5].unwrap(), us.series[3].y[5].unwrap());
    assert!((a / b / (M_S2_PER_G * M_S2_PER_G) - 1.0).abs() < 1e-12);
}

#[test]
fn a_defect_ride_has_no_spectrum_to_compare_with() {
    let d = Defect {
        kind: DefectKind::DippedJoint,
        length_ft: 20.0,
        depth_ft: 0.5 / 12.0,
        start_ft: 0.0,
    };
    let study = ride_study(
        RideCar::Paper(&CarParameters::PAPER),
        &RideSource::Defect(d),
        80.0,
        None,
        None,
        300,
        &mut |_| true,
    )
    .expect("valid");
    assert!(!study.synthetic);
    assert!(study
        .points
        .iter()
        .all(|p| p.psd.is_none() && p.frequency_rms_g.is_none()));
    assert!(ride_psd_plot(&study, 0, Units::Us).is_none());
    // A dip is felt: the front end's largest |a| is not zero, and the history plot says it.
    let plot = ride_history_plot(&study, 0, Units::Us).expect("a point");
    assert!(
        plot.description.contains("largest |a|"),
        "{}",
        plot.description
    );
    assert!(study.points[0].comfort.rms_g > 0.0);
    assert_eq!(study.points[0].point, ResponsePoint::FrontEnd);
    // Bad input is refused naming its field, as plan_ride names it.
    let e = ride_study(
        RideCar::Paper(&CarParameters::PAPER),
        &RideSource::Defect(Defect {
            depth_ft: 10.0,
            ..d
        }),
        80.0,
        None,
        None,
        300,
        &mut |_| true,
    )
    .expect_err("too deep");
    assert_eq!(e.field, "defect_depth", "{e}");
}
