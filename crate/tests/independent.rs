//! Independent checks of the model, beside the paper: docs/model.md §5.1's values, the paper's own
//! six-real-equation form, closed-form limits and a second quadrature. Run natively and, under
//! wasm-bindgen-test, inside wasm.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use railcar::Response;
use railcar::{largest_peak, output_psd, peaks, rms_acceleration};
use railcar::{Band, Input, PowerLawSpectrum};
use railcar::{CarParameters, Location, Parameter, GRAVITY_FT_S2};
use railcar::{Criterion, Objective};
use std::f64::consts::PI;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

#[test]
fn model_md_independent_values_to_1e_5() {
    let r = Response::new(&CarParameters::PAPER);
    let table = [
        (1.0, [5.80939, 6.42437, 6.73390]),
        (4.5, [10.1823, 5.04058, 15.0731]),
        (5.5, [10.6780, 4.74768, 8.84290]),
    ];
    for (f, want) in table {
        let got = r.transfer_functions3(f);
        for k in 0..3 {
            assert!(rel(got[k], want[k]) < 1e-5, "f = {f}: {got:?} vs {want:?}");
        }
    }
}

#[test]
fn six_real_equations_agree_with_the_complex_solution() {
    let cars = [
        CarParameters::PAPER,
        CarParameters {
            fg_hz: 3.3,
            ng: 0.02,
            ns: 0.4,
            ..CarParameters::PAPER
        },
        CarParameters {
            truck_ft: 20.0,
            length_ft: 70.0,
            fb_hz: 8.0,
            ..CarParameters::PAPER
        },
    ];
    for p in cars {
        let r = Response::new(&p);
        for i in 1..300 {
            let f = i as f64 * 0.05;
            for loc in [
                Location::End,
                Location::Centre,
                Location::Transformer,
                Location::Point(30.0),
            ] {
                let a = r.transfer_function(f, loc);
                let b = r.transfer_function_b2(f, loc);
                assert!(rel(a, b) < 1e-9, "{p:?} f={f} {loc:?}: {a} vs {b}");
            }
        }
    }
}

#[test]
fn tiny_transformer_and_stiff_body_give_the_base_excited_oscillator() {
    // |a/(G s)| = ω²/G · |ω_s² + 2iζω_sω| / |ω_s² − ω² + 2iζω_sω| with ζ = n_s.
    let p = CarParameters {
        transformer_weight_lb: 1e-3,
        fb_hz: 1000.0,
        ns: 0.2,
        ..CarParameters::PAPER
    };
    let r = Response::new(&p);
    let ws = 2.0 * PI * p.fs_hz;
    for i in 1..100 {
        let f = i as f64 * 0.1;
        let w = 2.0 * PI * f;
        let num = (ws.powi(4) + (2.0 * p.ns * ws * w).powi(2)).sqrt();
        let den = ((ws * ws - w * w).powi(2) + (2.0 * p.ns * ws * w).powi(2)).sqrt();
        let sdof = w * w / GRAVITY_FT_S2 * num / den;
        for loc in [Location::End, Location::Centre] {
            let got = r.transfer_function(f, loc);
            assert!(rel(got, sdof) < 1e-3, "f={f} {loc:?}: {got} vs {sdof}");
        }
    }
}

#[test]
fn low_frequency_limits() {
    let r = Response::new(&CarParameters::PAPER);
    let q = r.amplitudes(1e-4);
    for loc in [
        Location::End,
        Location::Centre,
        Location::Transformer,
        Location::Point(7.0),
    ] {
        // Displacement transmissibility → 1: the car follows the track.
        let t = r.displacement(&q, loc).norm();
        assert!((t - 1.0).abs() < 1e-6, "{loc:?}: {t}");
        // Acceleration → 0 like ω²/G.
        let w = 2.0 * PI * 1e-4;
        assert!(rel(r.transfer_function(1e-4, loc), w * w / GRAVITY_FT_S2) < 1e-6);
    }
    assert_eq!(r.transfer_function(0.0, Location::End), 0.0);
}

/// Composite Simpson's rule on n (even) intervals.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for i in 1..n {
        s += f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

#[test]
fn rms_by_adaptive_quadrature_matches_a_fine_composite_rule() {
    for (p, spectrum) in [
        (CarParameters::PAPER, PowerLawSpectrum::HIGH.into()),
        (
            CarParameters {
                ns: 0.03,
                ng: 0.05,
                ..CarParameters::PAPER
            },
            PowerLawSpectrum::MIDDLE.into(),
        ),
    ] {
        let r = Response::new(&p);
        let band = Band::RMS;
        let adaptive = rms_acceleration(&r, &spectrum, band, &Location::PAPER);
        for (k, loc) in Location::PAPER.into_iter().enumerate() {
            let ms = simpson(|f| output_psd(&r, &spectrum, f, loc), 0.0, 10.0, 400_000);
            let got = adaptive[k].rms_g.expect("bounded");
            assert!(
                rel(got, ms.sqrt()) < 1e-8,
                "{loc:?}: {got} vs {}",
                ms.sqrt()
            );
            assert!(adaptive[k].rel_error < 2e-9);
        }
    }
}

#[test]
fn peaks_are_refined_local_maxima() {
    let p = CarParameters {
        ns: 0.02,
        ng: 0.05,
        ..CarParameters::PAPER
    };
    let r = Response::new(&p);
    for input in [Input::Sine, Input::paper(PowerLawSpectrum::HIGH)] {
        let all = peaks(&r, &input, Band::PEAKS, &Location::PAPER);
        for (k, loc) in Location::PAPER.into_iter().enumerate() {
            let q = |f: f64| input.response_quantity(f, r.transfer_function(f, loc));
            let interior: Vec<_> = all[k].iter().filter(|p| !p.at_band_edge).collect();
            assert!(interior.len() >= 2, "{loc:?}: {:?}", all[k]);
            for pk in interior {
                let (f, v) = (pk.f_hz, pk.value.expect("damped"));
                // A dense scan of ±1 % around the peak finds nothing higher, and the located
                // frequency is within 1e-6 relative of the scan's best.
                let (mut best_f, mut best_v) = (f, v);
                for i in -2000..=2000 {
                    let x = f * (1.0 + i as f64 * 5e-6);
                    if q(x) > best_v {
                        (best_f, best_v) = (x, q(x));
                    }
                }
                assert!(rel(best_v, v) < 1e-9, "{loc:?} {f}: {v} vs scan {best_v}");
                assert!(rel(best_f, f) < 1e-6, "{loc:?}: {f} vs scan {best_f}");
            }
        }
    }
}

#[test]
fn zero_damping_is_reported_unbounded_never_as_a_number() {
    let p = CarParameters {
        ns: 0.0,
        ng: 0.0,
        ..CarParameters::PAPER
    };
    let r = Response::new(&p);
    let all = peaks(&r, &Input::Sine, Band::PEAKS, &Location::PAPER);
    for list in &all {
        assert!(list.iter().any(|pk| pk.value.is_none()), "{list:?}");
        assert!(list.iter().all(|pk| pk.value.is_none_or(f64::is_finite)));
    }
    let rms = rms_acceleration(
        &r,
        &PowerLawSpectrum::HIGH.into(),
        Band::RMS,
        &Location::PAPER,
    );
    assert!(rms.iter().all(|v| v.rms_g.is_none()));
    assert_eq!(
        largest_peak(&r, &Input::Sine, Band::PEAKS, Location::End),
        f64::INFINITY
    );
    // A band that holds no resonance stays finite.
    let quiet = Band::new(7.0, 9.0).unwrap();
    assert!(largest_peak(&r, &Input::Sine, quiet, Location::End).is_finite());
    // The optimiser steers away from the unbounded corner: n_s from 0 gives a finite optimum.
    let obj = Objective::paper(Input::Sine, Criterion::Peak, Location::End);
    let m = obj.minimise_over(&p, Parameter::Ns, [0.0, 0.3]);
    assert!(m.value.is_some_and(f64::is_finite) && m.x > 0.0);
}
