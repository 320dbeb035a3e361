//! The extended car's criteria (issue 11, docs/model.md §14): the rms acceleration
//! A_rms = [∫_band |H(f)|² φ(f) df]^½ at any response point for one profile reaching every axle
//! with its delay (H = Σ_k H_k e^(−iωτ_k), exact), the ISO 2631-1 weighted rms a_w and
//! Sperling's W_z through the weightings of [`crate::analysis`]'s comfort module, and the peaks
//! of the response over a band. The same adaptive Gauss–Kronrod quadrature as the paper's
//! [`crate::rms_acceleration`], started from pieces cut at the modes
//! ([`ExtendedResponse::quadrature_breaks`]). For the paper's special case these equal the
//! 3-DOF core's results.
//!
//! The axles' delays use the car's own speed ([`ExtendedCar::speed_mph`]): for a track run over
//! at a speed it must be the track's speed, which [`car_at_input_speed`] sets.

use crate::analysis::metrics::integrate_pieces;
use crate::analysis::{
    sperling_from_weighted_ms, sperling_weighting, wk_weighting, Peak, Rms, PEAK_F_TOL,
};
use crate::car::extended::{
    quadrature_breaks_of, ExtMode, ExtendedCar, ExtendedResponse, ResponsePoint,
    REPEATED_EIGENVALUE_REL,
};
use crate::excitation::{Band, Input, RandomInput};
use crate::numeric::{brent_minimise_bracketed, parabolic_peak, Integral};
use crate::units::M_S2_PER_G;
use num_complex::Complex64;

/// Points integrated together (one solve of the car per frequency serves them all).
const CHUNK: usize = 4;

/// `car` with its speed set to the speed of a track input (the axles' delays and the track's
/// time-domain spectrum then use the same V); unchanged for the paper's per-unit-K input.
pub fn car_at_input_speed(car: &ExtendedCar, input: &RandomInput) -> ExtendedCar {
    match input {
        RandomInput::Track(t) => ExtendedCar {
            speed_mph: Some(t.speed_mph),
            ..*car
        },
        RandomInput::Paper(_) => *car,
    }
}

/// [∫_band w(f)² |H(f)|² φ(f) df]^½ at each point, g (per unit K^½ for the paper's input),
/// `None` where an undamped mode in the band moves the point (the integral is unbounded).
pub fn ext_weighted_rms(
    r: &ExtendedResponse,
    spectrum: &RandomInput,
    band: Band,
    points: &[ResponsePoint],
    weighting: &dyn Fn(f64) -> f64,
) -> Vec<Rms> {
    let modes = r.modes();
    let breaks = quadrature_breaks_of(&modes, band.lo_hz, band.hi_hz);
    let unbounded = r.unbounded_points(&modes, band.lo_hz, band.hi_hz, points);
    points
        .chunks(CHUNK)
        .zip(unbounded.chunks(CHUNK))
        .flat_map(|(chunk, unbounded)| {
            let integrand = |f: f64| {
                let mut h = [Complex64::new(0.0, 0.0); CHUNK];
                r.accelerations(f, chunk, &mut h[..chunk.len()]);
                let w = spectrum.spectral_weight(f) * weighting(f).powi(2);
                h.map(|v| v.norm_sqr() * w)
            };
            let res = mean_square(integrand, &breaks);
            chunk
                .iter()
                .enumerate()
                .map(|(c, _)| {
                    let ms = res.value[c];
                    if unbounded[c] || !ms.is_finite() {
                        return Rms {
                            rms_g: None,
                            rel_error: 0.0,
                        };
                    }
                    Rms {
                        rms_g: Some(ms.max(0.0).sqrt()),
                        rel_error: res.error[c] / ms.abs().max(f64::MIN_POSITIVE),
                    }
                })
                .collect::<Vec<_>>()
        })
        .collect()
}

/// ∫ over the pieces `breaks` (sorted, the band's ends first and last); when the band starts at
/// 0 Hz the first piece is taken in u = √f, as for the paper's car (the integrand ∝ f^(4−n)).
fn mean_square(integrand: impl FnMut(f64) -> [f64; CHUNK], breaks: &[f64]) -> Integral<CHUNK> {
    integrate_pieces(integrand, breaks)
}

/// A_rms at each point, g (eq. B7 for the extended car).
pub fn ext_rms_acceleration(
    r: &ExtendedResponse,
    spectrum: &RandomInput,
    band: Band,
    points: &[ResponsePoint],
) -> Vec<Rms> {
    ext_weighted_rms(r, spectrum, band, points, &|_| 1.0)
}

/// ISO 2631-1 a_w = [∫_band W_k² S df]^½ at each point, m/s² (`None` where unbounded).
pub fn ext_weighted_rms_m_s2(
    r: &ExtendedResponse,
    spectrum: &RandomInput,
    band: Band,
    points: &[ResponsePoint],
) -> Vec<Option<f64>> {
    ext_weighted_rms(r, spectrum, band, points, &wk_weighting)
        .into_iter()
        .map(|a| a.rms_g.map(|g| g * M_S2_PER_G))
        .collect()
}

/// Sperling's W_z at each point from ∫_band B_z² S df (`None` where unbounded).
pub fn ext_sperling_wz(
    r: &ExtendedResponse,
    spectrum: &RandomInput,
    band: Band,
    points: &[ResponsePoint],
) -> Vec<Option<f64>> {
    ext_weighted_rms(r, spectrum, band, points, &sperling_weighting)
        .into_iter()
        .map(|a| {
            a.rms_g
                .map(|g| sperling_from_weighted_ms((g * M_S2_PER_G).powi(2)))
        })
        .collect()
}

/// The response quantity of `input` at `f_hz` and `point`: |H| (g/ft) for sine input, |H|² φ
/// (g²/Hz) for random input.
fn quantity(r: &ExtendedResponse, input: &Input, f_hz: f64, point: ResponsePoint) -> f64 {
    let h = r.acceleration(f_hz, point);
    match input.spectral_weight(f_hz) {
        None => h.norm(),
        Some(phi) => h.norm_sqr() * phi,
    }
}

/// Every local maximum over `band` of the response quantity of `input` (transfer function for
/// sine, output PSD for random) at each point, ascending in frequency: a uniform grid plus a
/// cluster around every mode, interior maxima refined by Brent's method; an end of the band
/// counts when the response rises towards it; an undamped mode gives `value: None`.
pub fn ext_peaks(
    r: &ExtendedResponse,
    input: &Input,
    band: Band,
    points: &[ResponsePoint],
) -> Vec<Vec<Peak>> {
    let grid = peak_grid(&r.modes(), band);
    points
        .iter()
        .map(|&p| {
            let y: Vec<f64> = grid.iter().map(|&f| quantity(r, input, f, p)).collect();
            peaks_of_samples(
                &grid,
                &y,
                |i| PEAK_F_TOL * grid[i],
                0.0,
                |f| quantity(r, input, f, p),
            )
        })
        .collect()
}

/// The extended car's peak-search grid ([`crate::analysis::metrics::search_grid`], built in order
/// outside the page's module) over `band` from its oscillatory `modes`, a repeated eigenvalue
/// ([`REPEATED_EIGENVALUE_REL`]: two identical bogies) counted once: its cluster of grid points
/// twice would put points 1e-15 Hz apart, and a peak bracketed by two of them is refined from a
/// degenerate parabola (the Manchester coach's front end at n_s = 0.21, Fig. 6: 2.3e-5 below its
/// peak). Shared by [`ext_peaks`] and the sweeps.
pub(crate) fn peak_grid(modes: &[ExtMode], band: Band) -> Vec<f64> {
    let mut distinct: Vec<&ExtMode> = Vec::with_capacity(modes.len());
    for m in modes.iter().filter(|m| m.oscillatory) {
        let size = m.eigenvalue.norm();
        if !distinct
            .iter()
            .any(|d| (d.eigenvalue - m.eigenvalue).norm() <= REPEATED_EIGENVALUE_REL * size)
        {
            distinct.push(m);
        }
    }
    #[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
    {
        let pairs: Vec<(f64, f64)> = distinct.iter().map(|m| (m.f_hz, m.damping_ratio)).collect();
        crate::analysis::metrics::search_grid_in_order(&pairs, band)
    }
    #[cfg(not(any(not(target_arch = "wasm32"), feature = "extra")))]
    crate::analysis::metrics::search_grid(distinct.iter().map(|m| (m.f_hz, m.damping_ratio)), band)
}

/// The peaks of a response sampled at `y[i]` on `grid` (ascending frequencies, at least two):
/// an end of the band when the response rises towards it, and every interior local maximum
/// refined on `quantity` within its grid bracket, started from the three samples: with
/// `value_tol` 0 by Brent's method ([`brent_minimise_bracketed`]) to the frequency tolerance
/// `tol(i)`, else by successive parabolic interpolation ([`parabolic_peak`]) until a step
/// raises the value by at most `value_tol` of it (Brent's method to `tol(i)` where a parabola
/// fails). The refined value is kept only if it is not below the sample's; a value that is not
/// finite (an undamped mode) becomes `None`. Shared by [`ext_peaks`] and the extended car's
/// peak sweeps (`study::extended`).
pub(crate) fn peaks_of_samples(
    grid: &[f64],
    y: &[f64],
    tol: impl Fn(usize) -> f64,
    value_tol: f64,
    quantity: impl Fn(f64) -> f64,
) -> Vec<Peak> {
    let last = grid.len() - 1;
    let mut out = Vec::new();
    let edge = |i: usize| Peak {
        f_hz: grid[i],
        value: Some(y[i]),
        at_band_edge: true,
    };
    if y[0] > y[1] {
        out.push(edge(0));
    }
    for i in 1..last {
        if y[i] > y[i - 1] && y[i] >= y[i + 1] {
            let (f, v) = if value_tol > 0.0 {
                parabolic_peak(
                    &quantity,
                    (grid[i - 1], y[i - 1]),
                    (grid[i], y[i]),
                    (grid[i + 1], y[i + 1]),
                    value_tol,
                    tol(i),
                )
            } else {
                let (f, v) = brent_minimise_bracketed(
                    |f| -quantity(f),
                    (grid[i - 1], -y[i - 1]),
                    (grid[i], -y[i]),
                    (grid[i + 1], -y[i + 1]),
                    tol(i),
                );
                (f, -v)
            };
            let (f, v) = if v >= y[i] { (f, v) } else { (grid[i], y[i]) };
            out.push(Peak {
                f_hz: f,
                value: v.is_finite().then_some(v),
                at_band_edge: false,
            });
        }
    }
    if y[last] > y[last - 1] {
        out.push(edge(last));
    }
    out
}

/// The largest peak over `band` at each point (+∞ when unbounded).
pub fn ext_largest_peaks(
    r: &ExtendedResponse,
    input: &Input,
    band: Band,
    points: &[ResponsePoint],
) -> Vec<f64> {
    ext_peaks(r, input, band, points)
        .iter()
        .map(|l| l.iter().map(Peak::magnitude).fold(0.0, f64::max))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::{largest_peaks, rms_acceleration, sperling_wz, weighted_rms_m_s2};
    use crate::car::extended::UNDAMPED_RATIO;
    use crate::car::{CarParameters, Location, Response};
    use crate::excitation::{PowerLawSpectrum, TrackInput, TrackSpectrum};
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    const PAPER_POINTS: [ResponsePoint; 3] = [
        ResponsePoint::FrontEnd,
        ResponsePoint::Centre,
        ResponsePoint::Transformer,
    ];

    fn fra(class: u8, speed_mph: f64) -> RandomInput {
        RandomInput::Track(TrackInput {
            spectrum: TrackSpectrum::Fra { class },
            speed_mph,
        })
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a / b - 1.0).abs()
    }

    #[test]
    fn the_paper_limit_reproduces_the_3dof_rms_and_comfort() {
        let core = Response::new(&CarParameters::PAPER);
        let ext = ExtendedResponse::new(&ExtendedCar::paper()).unwrap();
        for input in [
            RandomInput::Paper(PowerLawSpectrum::HIGH),
            RandomInput::Paper(PowerLawSpectrum::MIDDLE),
            fra(4, 110.0),
        ] {
            // The paper's model has no delay whatever the track's speed.
            for band in [Band::RMS, Band::new(0.5, 15.0).unwrap()] {
                let want = rms_acceleration(&core, &input, band, &Location::PAPER);
                let got = ext_rms_acceleration(&ext, &input, band, &PAPER_POINTS);
                for (w, g) in want.iter().zip(&got) {
                    let (w, g) = (w.rms_g.unwrap(), g.rms_g.unwrap());
                    assert!(rel(g, w) < 1e-9, "{} {band:?}: {g} vs {w}", input.name());
                }
                let aw = weighted_rms_m_s2(&core, &input, band, &Location::PAPER);
                let wz = sperling_wz(&core, &input, band, &Location::PAPER);
                let ext_aw = ext_weighted_rms_m_s2(&ext, &input, band, &PAPER_POINTS);
                let ext_wz = ext_sperling_wz(&ext, &input, band, &PAPER_POINTS);
                for i in 0..3 {
                    assert!(rel(ext_aw[i].unwrap(), aw[i].unwrap()) < 1e-9);
                    assert!(rel(ext_wz[i].unwrap(), wz[i].unwrap()) < 1e-9);
                }
            }
        }
    }

    #[test]
    fn the_paper_limit_reproduces_the_3dof_peaks() {
        let core = Response::new(&CarParameters::PAPER);
        let ext = ExtendedResponse::new(&ExtendedCar::paper()).unwrap();
        for input in [Input::Sine, Input::Random(PowerLawSpectrum::HIGH.into())] {
            let want = largest_peaks(&core, &input, Band::PEAKS, &Location::PAPER);
            let got = ext_largest_peaks(&ext, &input, Band::PEAKS, &PAPER_POINTS);
            for (w, g) in want.iter().zip(&got) {
                assert!(rel(*g, *w) < 1e-9, "{}: {got:?} vs {want:?}", input.name());
            }
        }
    }

    #[test]
    fn the_issues_independent_case_through_the_api() {
        // Paper's car with pitch and the rear truck delayed by 60 ft / V, FRA 4 at 110 mph,
        // 0–10 Hz: 0.203 g (front end), 0.064 g (centre), 0.231 g (rear end).
        let input = fra(4, 110.0);
        let car = car_at_input_speed(&ExtendedCar::paper_with_pitch_and_delay(20.0), &input);
        assert_eq!(car.speed_mph, Some(110.0));
        let r = ExtendedResponse::new(&car).unwrap();
        let got = ext_rms_acceleration(&r, &input, Band::RMS, &ResponsePoint::MAIN);
        for (g, want) in got.iter().zip([0.203, 0.064, 0.231]) {
            assert!((g.rms_g.unwrap() - want).abs() <= 0.0006, "{got:?}");
            assert!(g.rel_error < 1e-6);
        }
        // The body at x = 0 and x = L is the front and rear end.
        let ends = ext_rms_acceleration(
            &r,
            &input,
            Band::RMS,
            &[ResponsePoint::Body(0.0), ResponsePoint::Body(85.0)],
        );
        assert!(rel(ends[0].rms_g.unwrap(), got[0].rms_g.unwrap()) < 1e-12);
        assert!(rel(ends[1].rms_g.unwrap(), got[2].rms_g.unwrap()) < 1e-12);
    }

    /// The paper's car without secondary or transformer damping.
    fn undamped_paper() -> ExtendedCar {
        ExtendedCar {
            car: CarParameters {
                ng: 0.0,
                ns: 0.0,
                ..CarParameters::PAPER
            },
            ..ExtendedCar::paper()
        }
    }

    #[test]
    fn an_undamped_mode_in_the_band_is_unbounded() {
        let car = undamped_paper();
        let r = ExtendedResponse::new(&car).unwrap();
        let input = RandomInput::Paper(PowerLawSpectrum::HIGH);
        let got = ext_rms_acceleration(&r, &input, Band::RMS, &[ResponsePoint::Transformer]);
        assert_eq!(got[0].rms_g, None);
        let core = rms_acceleration(
            &Response::new(&car.car),
            &input,
            Band::RMS,
            &[Location::Transformer],
        );
        assert_eq!(core[0].rms_g, None);
    }

    #[test]
    fn an_undamped_mode_is_unbounded_only_where_it_moves() {
        // Without secondary or transformer damping the paper's car's rigid pitch, at the
        // closed form f_θ = f_s (L/2 − x_t)/r, is undamped and the only mode within 2 % of it.
        // In that band the ends are unbounded and the centre and the transformer above it (the
        // pitch's node) are not; outside every mode's band nothing is.
        let car = undamped_paper();
        let p = car.car;
        let f_pitch = p.fs_hz * (0.5 * p.length_ft - p.truck_ft) / car.pitch_radius_ft;
        let r = ExtendedResponse::new(&car).unwrap();
        let modes = r.modes();
        let (lo, hi) = (0.98 * f_pitch, 1.02 * f_pitch);
        let within: Vec<&ExtMode> = modes
            .iter()
            .filter(|m| m.oscillatory && m.f_hz >= lo && m.f_hz <= hi)
            .collect();
        assert_eq!(within.len(), 1, "{modes:?}");
        assert!(within[0].damping_ratio <= UNDAMPED_RATIO);
        assert!((within[0].f_hz / f_pitch - 1.0).abs() < 1e-9);
        let points = [
            ResponsePoint::FrontEnd,
            ResponsePoint::Centre,
            ResponsePoint::RearEnd,
            ResponsePoint::Transformer,
        ];
        assert_eq!(
            r.unbounded_points(&modes, lo, hi, &points),
            [true, false, true, false]
        );
        let highest = modes.iter().map(|m| m.f_hz).fold(0.0, f64::max);
        assert_eq!(
            r.unbounded_points(&modes, 1.1 * highest, 2.0 * highest, &points),
            [false; 4]
        );
        // The rms there: unbounded at the ends alone.
        let input = RandomInput::Paper(PowerLawSpectrum::HIGH);
        let got = ext_rms_acceleration(&r, &input, Band::new(lo, hi).unwrap(), &points);
        assert_eq!(got[0].rms_g, None);
        assert_eq!(got[2].rms_g, None);
    }
}
