//! Sperling's W_z of the car on a track against an independent quadrature of its definition,
//! its unbounded cases, and its trend with speed and roughness. Runs natively and in wasm.
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use railcar::output_psd;
use railcar::Response;
use railcar::M_S2_PER_G;
use railcar::{sperling_weighting, sperling_wz};
use railcar::{Band, RandomInput};
use railcar::{CarParameters, Location};
use railcar::{TrackInput, TrackSpectrum};

fn fra(class: u8, speed_mph: f64) -> RandomInput {
    RandomInput::Track(TrackInput {
        spectrum: TrackSpectrum::Fra { class },
        speed_mph,
    })
}

/// Sperling's evaluation band, 0.5–30 Hz.
const SPERLING_BAND: Band = Band {
    lo_hz: 0.5,
    hi_hz: 30.0,
};

#[test]
fn sperling_comfort_index_matches_a_fine_composite_rule() {
    let r = Response::new(&CarParameters::PAPER);
    let input = fra(4, 110.0);
    let got = sperling_wz(&r, &input, SPERLING_BAND, &Location::PAPER);
    for (i, loc) in Location::PAPER.into_iter().enumerate() {
        // Composite Simpson over the band on 200,000 intervals of ∫ B² S df, S in (m/s²)²/Hz,
        // then W_z = (√2 · a_B in cm/s²)^0.3.
        let n = 200_000;
        let (a, b) = (SPERLING_BAND.lo_hz, SPERLING_BAND.hi_hz);
        let h = (b - a) / n as f64;
        let g = |f: f64| sperling_weighting(f).powi(2) * output_psd(&r, &input, f, loc);
        let mut sum = g(a) + g(b);
        for k in 1..n {
            sum += g(a + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
        }
        let a_b_cm_s2 = (sum * h / 3.0).sqrt() * M_S2_PER_G * 100.0;
        let want = (2f64.sqrt() * a_b_cm_s2).powf(0.3);
        let wz = got[i].expect("damped");
        assert!((wz - want).abs() < 1e-7 * want, "{loc:?}: {wz} vs {want}");
    }
}

#[test]
fn sperling_comfort_index_is_none_at_an_undamped_resonance() {
    let p = CarParameters {
        ng: 0.0,
        ns: 0.0,
        ..CarParameters::PAPER
    };
    let got = sperling_wz(
        &Response::new(&p),
        &fra(4, 80.0),
        SPERLING_BAND,
        &Location::PAPER,
    );
    assert!(got.iter().all(Option::is_none), "{got:?}");
}

#[test]
fn sperling_comfort_index_rises_with_speed_and_rougher_track() {
    let r = Response::new(&CarParameters::PAPER);
    let wz = |class: u8, mph: f64| {
        sperling_wz(&r, &fra(class, mph), SPERLING_BAND, &[Location::Centre])[0].expect("damped")
    };
    // FRA class 6 is the smoothest track, class 2 the roughest of the three.
    assert!(wz(6, 80.0) < wz(4, 80.0) && wz(4, 80.0) < wz(2, 80.0));
    assert!(wz(4, 50.0) < wz(4, 80.0) && wz(4, 80.0) < wz(4, 110.0));
}
