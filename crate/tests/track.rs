//! The track spectra against published values and closed forms, the speed conversion, and a
//! measured (synthetic) profile end to end. Runs natively and in wasm.
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use railcar::profile::{analyse_profile, synthesize_profile, ProfileOptions};
use railcar::rms_acceleration;
use railcar::Response;
use railcar::{Band, RandomInput};
use railcar::{CarParameters, Location};
use railcar::{
    Disturbance, MeasuredSpectrum, TrackInput, TrackSpectrum, FRA_AV_CM2_RAD_PER_M, FRA_K,
    FRA_OMEGA_C, FT_S_PER_MPH,
};
use std::f64::consts::PI;
use std::sync::Arc;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// ∫ f over [a, b] by composite Simpson in ln x (the spectra span decades).
fn integrate_log(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let (la, lb) = (a.ln(), b.ln());
    let h = (lb - la) / n as f64;
    let g = |u: f64| {
        let x = u.exp();
        f(x) * x
    };
    let mut s = g(la) + g(lb);
    for i in 1..n {
        s += g(la + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

#[test]
fn erri_high_matches_the_gensys_table() {
    // GENSYS TRC_IPSD manual, "ORE B176 high level", one-sided, m²/(1/m).
    let high = TrackSpectrum::Erri {
        level: Disturbance::High,
    };
    for (nu, want) in [(0.02, 4.0897e-4), (0.1, 1.0863e-5), (0.2, 1.2931e-6)] {
        let got = high.psd_m2_per_cycle_per_m(nu);
        assert!(rel(got, want) < 2e-4, "{nu} cycle/m: {got} vs {want}");
    }
}

#[test]
fn erri_levels_match_simpack_coefficients() {
    // SIMPACK's predefined ERRI spectra: S(Ω) = b0 / (a0 + a2 Ω² + a4 Ω⁴), m²/(rad/m), with
    // b0 = 2.741619e-7 (low) and 7.343623e-7 (high), a0 = 2.8855e-4, a2 = 0.6803895, a4 = 1.
    for (level, b0) in [
        (Disturbance::Low, 2.741619e-7),
        (Disturbance::High, 7.343623e-7),
    ] {
        let s = TrackSpectrum::Erri { level };
        for omega in [0.01f64, 0.1, 0.5, 1.0, 3.0, 10.0] {
            let want = b0 / (2.8855e-4 + 0.6803895 * omega * omega + omega.powi(4));
            let got = s.psd_m2_per_cycle_per_m(omega / (2.0 * PI)) / (2.0 * PI);
            assert!(rel(got, want) < 1e-5, "Ω = {omega}: {got} vs {want}");
        }
    }
}

#[test]
fn fra_classes_agree_with_their_closed_form_variance() {
    // ∫ k A_v Ω_c² / (Ω²(Ω² + Ω_c²)) dΩ = k A_v [1/Ω₁ − 1/Ω₂ − (atan(Ω₂/Ω_c) − atan(Ω₁/Ω_c))/Ω_c]
    // over the FRA band 1.524–304.8 m, in rad/m; the per-cycle/m function must give the same
    // variance when integrated over ν (the 2π of φ(ν) = 2π S(2πν) and the cm² → m²).
    let (w1, w2) = (2.0 * PI / 304.8, 2.0 * PI / 1.524);
    for class in 1..=6u8 {
        let av = FRA_AV_CM2_RAD_PER_M[class as usize - 1];
        let c = FRA_OMEGA_C;
        let closed_cm2 =
            FRA_K * av * (1.0 / w1 - 1.0 / w2 - ((w2 / c).atan() - (w1 / c).atan()) / c);
        let s = TrackSpectrum::Fra { class };
        let numeric_m2 = integrate_log(
            |nu| s.psd_m2_per_cycle_per_m(nu),
            1.0 / 304.8,
            1.0 / 1.524,
            4000,
        );
        assert!(rel(numeric_m2, closed_cm2 * 1e-4) < 1e-9, "class {class}");
    }
    // Class 4: σ = 25.0 mm over the band; class 6: 6.29 mm.
    let sigma_mm = |class: u8| {
        let s = TrackSpectrum::Fra { class };
        integrate_log(
            |nu| s.psd_m2_per_cycle_per_m(nu),
            1.0 / 304.8,
            1.0 / 1.524,
            4000,
        )
        .sqrt()
            * 1e3
    };
    assert!((sigma_mm(4) - 25.0).abs() < 0.05, "{}", sigma_mm(4));
    assert!((sigma_mm(6) - 6.29).abs() < 0.01, "{}", sigma_mm(6));
}

#[test]
fn fra_class_4_at_ten_metres() {
    // S(Ω) at Ω = 2π·0.1 rad/m: 0.25·0.5376·Ω_c² / (Ω²(Ω² + Ω_c²)) cm²/(rad/m), computed by
    // hand: 2.1537e-5 m²/(rad/m), so 1.3532e-4 m²/(cycle/m); in US units ÷ 0.3048³.
    let s = TrackSpectrum::Fra { class: 4 };
    assert!(rel(s.psd_m2_per_cycle_per_m(0.1), 1.3532e-4) < 1e-4);
    let us = s.psd_ft2_per_cycle_per_ft(0.1 * 0.3048);
    assert!(rel(us, 1.3532e-4 / 0.3048f64.powi(3)) < 1e-4);
}

#[test]
fn speed_turns_the_spatial_spectrum_into_a_temporal_one_keeping_the_variance() {
    let t = TrackInput {
        spectrum: TrackSpectrum::Fra { class: 5 },
        speed_mph: 114.0,
    };
    let v = t.speed_ft_s();
    assert!(rel(v, 114.0 * 5280.0 / 3600.0) < 1e-15 && FT_S_PER_MPH > 1.466);
    // φ_t df = φ_x dν: the variance between two wavelengths is the same in time and space.
    let (nu1, nu2) = (0.005, 0.5); // cycles/ft
    let space = integrate_log(|nu| t.spectrum.psd_ft2_per_cycle_per_ft(nu), nu1, nu2, 2000);
    let time = integrate_log(|f| t.psd_ft2_per_hz(f), nu1 * v, nu2 * v, 2000);
    assert!(rel(time, space) < 1e-10, "{time} vs {space}");
    // The paper's form: K ν^−n at V is K V^(n−1) f^−n.
    let (k, n) = (3.5e-6, 2.07);
    let p = TrackInput {
        spectrum: TrackSpectrum::PowerLaw { k, n },
        speed_mph: 160.0,
    };
    let vp = p.speed_ft_s();
    for f in [0.3, 2.0, 9.0] {
        assert!(rel(p.psd_ft2_per_hz(f), k * vp.powf(n - 1.0) * f.powf(-n)) < 1e-12);
    }
}

fn rms_end(spectrum: TrackSpectrum, speed_mph: f64) -> f64 {
    let r = Response::new(&CarParameters::PAPER);
    let input = RandomInput::Track(TrackInput {
        spectrum,
        speed_mph,
    });
    rms_acceleration(&r, &input, Band::RMS, &[Location::End])[0]
        .rms_g
        .expect("damped")
}

#[test]
fn rms_scales_with_the_root_of_the_roughness_level() {
    // The FRA classes share one shape, so rms ∝ √A_v at any speed.
    for v in [60.0, 110.0, 160.0] {
        let ratio = rms_end(TrackSpectrum::Fra { class: 4 }, v)
            / rms_end(TrackSpectrum::Fra { class: 6 }, v);
        assert!(
            rel(ratio, (0.5376f64 / 0.0339).sqrt()) < 1e-7,
            "{v} mph: {ratio}"
        );
    }
}

#[test]
fn a_measured_fra_4_profile_gives_the_fra_4_rms() {
    // A profile drawn from FRA class 4 (wavelengths up to 1000 ft, 2^17 samples every 1 ft),
    // written as CSV in ft and inches, imported, estimated, smoothed: the car's rms at 110 mph
    // on it is the library spectrum's within a few per cent (the estimate's scatter).
    let fra4 = TrackSpectrum::Fra { class: 4 };
    let dx = 0.3048;
    let y = synthesize_profile(
        |nu| {
            if nu < 1.0 / 304.8 {
                0.0
            } else {
                fra4.psd_m2_per_cycle_per_m(nu)
            }
        },
        1 << 17,
        dx,
        3,
    );
    let mut csv = String::from("distance_ft,elevation_in\n");
    for (i, v) in y.iter().enumerate() {
        csv += &format!("{i},{:.6}\n", v / 0.0254);
    }
    let a = analyse_profile(csv.as_bytes(), &ProfileOptions::default()).expect("valid profile");
    let measured = MeasuredSpectrum::from_analysis(&a);
    measured.validate().expect("a valid input");
    let got = rms_end(TrackSpectrum::Measured(Arc::new(measured)), 110.0);
    let want = rms_end(fra4, 110.0);
    assert!(
        rel(got, want) < 0.03,
        "measured {got} g vs library {want} g"
    );
}
