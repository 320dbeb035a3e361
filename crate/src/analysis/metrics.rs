//! What the paper minimises: the peaks of a response over a band (every local maximum, located
//! by refinement), and the rms acceleration A_rms = [∫ |TF|² φ df]^½ (eq. B7).
//! Derivation: docs/model.md §5.2 (output spectral density and rms), §8 (the bands), §9.1–9.2
//! (the criteria).

use crate::car::Location;
use crate::car::{Mode, Response};
use crate::excitation::{Band, Input, RandomInput};
use crate::numeric::brent_minimise;
use crate::numeric::{
    integrate_values, resonance_breaks, sort_by_f64_key, sort_f64, Integral, Integrand, OneAtATime,
    MAX_NODES_PER_CALL,
};
use crate::units::GRAVITY_FT_S2;
use serde::{Deserialize, Serialize};

/// A local maximum of a response over a band.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Peak {
    /// Its frequency, Hz, located to 1e-6 relative.
    pub f_hz: f64,
    /// Its value: g/ft for sine input, g²/Hz per unit K for random input; `None` when the
    /// response is unbounded there (an undamped resonance).
    pub value: Option<f64>,
    /// True when the maximum is at an end of the band (the response still rising there).
    pub at_band_edge: bool,
}

impl Peak {
    /// The value for comparisons: +∞ when unbounded.
    pub fn magnitude(&self) -> f64 {
        self.value.unwrap_or(f64::INFINITY)
    }
}

/// Relative frequency tolerance of each located peak.
pub const PEAK_F_TOL: f64 = 1e-7;
/// Intervals of the uniform part of the peak-search grid over a band.
const GRID_INTERVALS: usize = 60;
/// Points of the grid on each side of a mode, spaced by a quarter of its half-power bandwidth.
const MODE_POINTS: i32 = 4;

/// Frequencies at which to look for peaks: a uniform grid over the band (it finds the broad
/// peaks of heavily damped motion) plus a fine cluster around every mode, given as its
/// (frequency in Hz, damping ratio), spaced by a fraction of the mode's bandwidth, so that a
/// lightly damped peak is never stepped over. Shared by the paper's car and the extended one.
pub(crate) fn search_grid(modes: impl IntoIterator<Item = (f64, f64)>, band: Band) -> Vec<f64> {
    let mut grid: Vec<f64> = (0..=GRID_INTERVALS).map(|i| grid_point(band, i)).collect();
    for (f_hz, damping_ratio) in modes {
        push_mode_cluster(&mut grid, f_hz, damping_ratio, band);
    }
    sort_f64(&mut grid);
    grid.dedup();
    grid
}

/// The uniform part's point `i` of [`search_grid`] (0 ..= `GRID_INTERVALS`).
#[inline]
fn grid_point(band: Band, i: usize) -> f64 {
    band.lo_hz + (band.hi_hz - band.lo_hz) * i as f64 / GRID_INTERVALS as f64
}

/// Pushes [`search_grid`]'s cluster around a mode at `f_hz` with `damping_ratio` onto `grid`:
/// `MODE_POINTS` either side, spaced by f ζ/2 (clamped to [1e-5, 0.03] of f), ascending,
/// strictly inside `band`.
#[inline]
fn push_mode_cluster(grid: &mut Vec<f64>, f_hz: f64, damping_ratio: f64, band: Band) {
    let step = f_hz * (0.5 * damping_ratio).clamp(1e-5, 0.03);
    for j in -MODE_POINTS..=MODE_POINTS {
        let x = f_hz + j as f64 * step;
        if x > band.lo_hz && x < band.hi_hz {
            grid.push(x);
        }
    }
}

/// [`search_grid`] built in order (the same values, bit for bit): the modes by frequency, their
/// clusters (each ascending, so only neighbouring clusters overlap) by insertion sort, merged
/// with the uniform part; no sort of the whole grid (the heapsort was 3.6 % of the extended
/// car's figures). Kept out of the page's module (which keeps [`search_grid`]).
#[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
pub(crate) fn search_grid_in_order(modes: &[(f64, f64)], band: Band) -> Vec<f64> {
    // `sort_by_f64_key` is an insertion sort: linear on a sequence that is almost in order.
    let mut by_f = modes.to_vec();
    sort_by_f64_key(&mut by_f, |m| m.0);
    let mut cluster = Vec::with_capacity(modes.len() * (2 * MODE_POINTS as usize + 1));
    for &(f_hz, damping_ratio) in &by_f {
        push_mode_cluster(&mut cluster, f_hz, damping_ratio, band);
    }
    sort_by_f64_key(&mut cluster, |&x| x);
    let mut grid = Vec::with_capacity(GRID_INTERVALS + 1 + cluster.len());
    let mut rest = cluster.iter().copied().peekable();
    for i in 0..=GRID_INTERVALS {
        let u = grid_point(band, i);
        while let Some(x) = rest.next_if(|x| x.total_cmp(&u).is_lt()) {
            grid.push(x);
        }
        grid.push(u);
    }
    grid.extend(rest);
    grid.dedup();
    grid
}

/// Every peak of the response quantity of `input` (transfer function for sine, output spectral
/// density for random) over `band`, at each of `locations`: one list per location, ascending
/// in frequency. Interior maxima are refined by Brent's method from the grid bracket; an end of
/// the band counts when the response rises towards it; undamped resonances give `value: None`.
pub fn peaks(r: &Response, input: &Input, band: Band, locations: &[Location]) -> Vec<Vec<Peak>> {
    let modes = r.modes();
    let grid = search_grid(modes.iter().map(|m| (m.f_hz, m.damping_ratio)), band);
    let nl = locations.len();
    let mut values = vec![0.0; grid.len() * nl];
    for (i, &f) in grid.iter().enumerate() {
        response_quantities(r, input, f, locations, &mut values[i * nl..(i + 1) * nl]);
    }
    let unbounded = r.undamped_resonances(&modes);
    locations
        .iter()
        .enumerate()
        .map(|(li, &loc)| {
            let y = |i: usize| values[i * nl + li];
            let q = |f: f64| {
                let mut v = [0.0];
                response_quantities(r, input, f, &[loc], &mut v);
                v[0]
            };
            let last = grid.len() - 1;
            let mut out = Vec::new();
            if y(0) > y(1) {
                out.push(Peak {
                    f_hz: grid[0],
                    value: Some(y(0)),
                    at_band_edge: true,
                });
            }
            for i in 1..last {
                if y(i) > y(i - 1) && y(i) >= y(i + 1) {
                    let tol = PEAK_F_TOL * grid[i];
                    let (f, v) = brent_minimise(|f| -q(f), grid[i - 1], grid[i + 1], tol);
                    let (f, v) = if -v >= y(i) { (f, -v) } else { (grid[i], y(i)) };
                    out.push(Peak {
                        f_hz: f,
                        value: Some(v),
                        at_band_edge: false,
                    });
                }
            }
            if y(last) > y(last - 1) {
                out.push(Peak {
                    f_hz: grid[last],
                    value: Some(y(last)),
                    at_band_edge: true,
                });
            }
            for mode in &unbounded {
                let fu = mode.f_hz;
                if fu < band.lo_hz || fu > band.hi_hz || !r.mode_moves(mode, loc) {
                    continue;
                }
                out.retain(|p| (p.f_hz - fu).abs() > 1e-3 * fu);
                out.push(Peak {
                    f_hz: fu,
                    value: None,
                    at_band_edge: false,
                });
            }
            sort_by_f64_key(&mut out, |p| p.f_hz);
            out
        })
        .collect()
}

/// The largest value over the band of the response quantity at one location (the paper's
/// "maximum function" at one parameter value); +∞ when unbounded.
pub fn largest_peak(r: &Response, input: &Input, band: Band, loc: Location) -> f64 {
    largest_peaks(r, input, band, &[loc])[0]
}

/// [`largest_peak`] at each of `locations`, from one peak search.
pub fn largest_peaks(r: &Response, input: &Input, band: Band, locations: &[Location]) -> Vec<f64> {
    peaks(r, input, band, locations)
        .iter()
        .map(|l| l.iter().map(Peak::magnitude).fold(0.0, f64::max))
        .collect()
}

/// The rms acceleration at one location.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Rms {
    /// A_rms in g (per unit K^½, K in ft²·Hz^(n−1), for the paper's input); `None` when
    /// unbounded (an undamped resonance in the band).
    pub rms_g: Option<f64>,
    /// Estimated relative error of the mean square.
    pub rel_error: f64,
}

/// Relative tolerance of the mean-square integral (half of it on the rms).
pub const RMS_REL_TOL: f64 = 1e-9;

/// A_rms = [∫_band |TF(f)|² φ(f) df]^½ at each location (eq. B7 with f in Hz), by adaptive
/// Gauss–Kronrod quadrature started from pieces split at the modes.
pub fn rms_acceleration(
    r: &Response,
    spectrum: &RandomInput,
    band: Band,
    locations: &[Location],
) -> Vec<Rms> {
    weighted_rms(r, spectrum, band, locations, |_| 1.0)
}

/// [∫_band w(f)² |TF(f)|² φ(f) df]^½ at each location, in g: the rms of the acceleration seen
/// through a frequency weighting |w(f)| (1 for [`rms_acceleration`], W_k for ISO 2631-1).
pub fn weighted_rms(
    r: &Response,
    spectrum: &RandomInput,
    band: Band,
    locations: &[Location],
    weighting: impl Fn(f64) -> f64,
) -> Vec<Rms> {
    // One copy of the integration for every weighting (it is large in wasm).
    weighted_rms_dyn(r, spectrum, band, locations, &weighting, RMS_REL_TOL)
}

/// [`rms_acceleration`] with the mean square's relative tolerance `rel_tol` instead of
/// [`RMS_REL_TOL`]: for the figures' sweeps, which need 1e-6, never for the reproduction.
pub(crate) fn rms_acceleration_at_tol(
    r: &Response,
    spectrum: &RandomInput,
    band: Band,
    locations: &[Location],
    rel_tol: f64,
) -> Vec<Rms> {
    weighted_rms_dyn(r, spectrum, band, locations, &|_| 1.0, rel_tol)
}

fn weighted_rms_dyn(
    r: &Response,
    spectrum: &RandomInput,
    band: Band,
    locations: &[Location],
    weighting: &dyn Fn(f64) -> f64,
    rel_tol: f64,
) -> Vec<Rms> {
    let input = Input::Random(spectrum.clone());
    let modes = r.modes();
    let unbounded: Vec<Mode> = r
        .undamped_resonances(&modes)
        .into_iter()
        .filter(|m| m.f_hz >= band.lo_hz && m.f_hz <= band.hi_hz)
        .collect();
    // Integrate one component per location (the const-size integrator takes three at a time).
    locations
        .chunks(3)
        .flat_map(|chunk| {
            let integrand = |f: f64| {
                let mut out = [0.0; 3];
                response_quantities(r, &input, f, chunk, &mut out[..chunk.len()]);
                let w2 = weighting(f).powi(2);
                out.map(|v| v * w2)
            };
            let res = mean_square(integrand, band, &modes, rel_tol);
            chunk
                .iter()
                .enumerate()
                .map(|(c, &loc)| {
                    if unbounded.iter().any(|m| r.mode_moves(m, loc)) {
                        return Rms {
                            rms_g: None,
                            rel_error: 0.0,
                        };
                    }
                    let ms = res.value[c];
                    Rms {
                        rms_g: Some(ms.max(0.0).sqrt()),
                        rel_error: res.error[c] / ms.abs().max(f64::MIN_POSITIVE),
                    }
                })
                .collect::<Vec<_>>()
        })
        .collect()
}

/// ∫_band of a spectral density with resonance peaks, by pieces cut at f_k (1 ± 3ζ_k) around
/// every mode ([`resonance_breaks`]), so that each resonance gets pieces matched to its width. When the band starts at
/// 0 Hz the first piece is taken in u = √f (df = 2u du): the integrand ∝ f^(4−n) there has a
/// non-integer power that Gauss–Kronrod converges on slowly, while u^(9−2n) is smooth enough.
fn mean_square(
    integrand: impl FnMut(f64) -> [f64; 3],
    band: Band,
    modes: &[Mode],
    rel_tol: f64,
) -> Integral<3> {
    let breaks = resonance_breaks(
        modes.iter().map(|m| (m.f_hz, m.damping_ratio)),
        band.lo_hz,
        band.hi_hz,
    );
    integrate_pieces_at_tol(integrand, &breaks, rel_tol)
}

/// ∫ over the pieces `breaks` (sorted, the band's ends first and last) at RMS_REL_TOL; when the
/// band starts at 0 Hz the first piece is taken in u = √f (the integrand ∝ f^(4−n) there). Shared
/// by the paper's car and the extended one.
pub(crate) fn integrate_pieces<const N: usize>(
    integrand: impl FnMut(f64) -> [f64; N],
    breaks: &[f64],
) -> Integral<N> {
    integrate_pieces_at_tol(integrand, breaks, RMS_REL_TOL)
}

/// [`integrate_pieces`] to the relative tolerance `rel_tol` (the figures' looser one).
pub(crate) fn integrate_pieces_at_tol<const N: usize>(
    integrand: impl FnMut(f64) -> [f64; N],
    breaks: &[f64],
    rel_tol: f64,
) -> Integral<N> {
    integrate_pieces_values(OneAtATime(integrand), breaks, rel_tol)
}

/// [`integrate_pieces_at_tol`] of an [`Integrand`] asked for a rule's 15
/// frequencies at once: the same integral to the bit when its values are the same.
pub(crate) fn integrate_pieces_values<const N: usize>(
    mut integrand: impl Integrand<N>,
    breaks: &[f64],
    rel_tol: f64,
) -> Integral<N> {
    if breaks[0] > 0.0 || breaks.len() < 3 {
        return integrate_values(integrand, breaks, rel_tol, MAX_PIECES);
    }
    let head = integrate_values(
        InSqrt(&mut integrand),
        &[0.0, breaks[1].sqrt()],
        rel_tol,
        MAX_PIECES,
    );
    let mut total = integrate_values(&mut integrand, &breaks[1..], rel_tol, MAX_PIECES);
    for c in 0..N {
        total.value[c] += head.value[c];
        total.error[c] += head.error[c];
    }
    total.converged &= head.converged;
    total
}

/// An integrand over f taken in u = √f: f(u²) 2u (df = 2u du).
struct InSqrt<I>(I);

impl<const N: usize, I: Integrand<N>> Integrand<N> for InSqrt<I> {
    fn values(&mut self, u: &[f64], out: &mut [[f64; N]]) {
        let mut x = [0.0; MAX_NODES_PER_CALL];
        for (x, &u) in x.iter_mut().zip(u) {
            *x = u * u;
        }
        self.0.values(&x[..u.len()], out);
        for (o, &u) in out.iter_mut().zip(u) {
            *o = o.map(|v| 2.0 * u * v);
        }
    }
}

/// Most pieces the rms quadrature may split the band into.
const MAX_PIECES: usize = 4000;

/// The response quantity of `input` at `f_hz` (see [`Input::response_quantity`]) at each of
/// `locations`, into `out`, from one solve and one evaluation of the input spectrum.
fn response_quantities(
    r: &Response,
    input: &Input,
    f_hz: f64,
    locations: &[Location],
    out: &mut [f64],
) {
    let q = r.amplitudes(f_hz);
    let w2 = (2.0 * std::f64::consts::PI * f_hz).powi(2) / GRAVITY_FT_S2;
    let phi = input.spectral_weight(f_hz);
    for (o, &loc) in out.iter_mut().zip(locations) {
        let gain2 = r.displacement(&q, loc).norm_sqr() * w2 * w2;
        *o = match phi {
            None => gain2.sqrt(),
            Some(phi) => gain2 * phi,
        };
    }
}

/// The output spectral density S(f) = |TF(f)|² φ(f), g²/Hz (per unit K for the paper's
/// input), at `f_hz`.
pub fn output_psd(r: &Response, spectrum: &RandomInput, f_hz: f64, loc: Location) -> f64 {
    spectrum.spectral_weight(f_hz) * r.transfer_function(f_hz, loc).powi(2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::car::extended::{ExtendedCar, ExtendedResponse, ResponsePoint};
    use crate::car::CarParameters;
    use crate::excitation::PowerLawSpectrum;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
    #[test]
    fn the_grid_built_in_order_is_the_sorted_grid_bit_for_bit() {
        // Every preset's modes (in their own order and reversed, so that the modes' sort does
        // something), over the peak band and a narrow one that cuts clusters off; and
        // overlapping clusters (two modes 1 % apart, one nearly undamped, one on a uniform
        // point) whose points interleave.
        let mut cases: Vec<Vec<(f64, f64)>> = ExtendedCar::presets(110.0)
            .iter()
            .map(|(_, car)| {
                ExtendedResponse::new(car)
                    .unwrap()
                    .sweep_modes()
                    .iter()
                    .filter(|m| m.oscillatory)
                    .map(|m| (m.f_hz, m.damping_ratio))
                    .collect()
            })
            .collect();
        assert!(cases.iter().all(|c| c.len() >= 4), "{cases:?}");
        cases.extend(cases.clone().into_iter().map(|mut c| {
            c.reverse();
            c
        }));
        cases.push(vec![
            (1.01, 0.05),
            (1.0, 0.08),
            (2.0, 1e-7),
            (2.5, 0.3),
            (0.0, 0.1),
        ]);
        cases.push(Vec::new());
        let narrow = Band::new(0.9, 2.2).unwrap();
        for modes in &cases {
            for band in [Band::PEAKS, Band::RMS, narrow] {
                let sorted = search_grid(modes.iter().copied(), band);
                let merged = search_grid_in_order(modes, band);
                let bits = |g: &[f64]| g.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&merged), bits(&sorted), "{modes:?} on {band:?}");
                assert!(sorted.windows(2).all(|w| w[0] < w[1]));
            }
        }
    }

    #[test]
    fn the_implausible_cars_rms_sweeps_converge_quickly_to_the_extended_models_values() {
        // The car of tests/browser/plausible.test.mjs (10 lb car, 13,000 lb transformer at
        // 99 Hz, n_s = 5) along Figs. 10b (n_g) and 11 (n_s) at the figures' tolerance 1e-3:
        // once 120,000 integrand evaluations per value (30 s for Fig. 10b), now a few hundred,
        // and A_rms equal to the extended model's (its own assembly and pivoted solve, at the
        // reproduction's 1e-9) to 1e-6. At n_s = 0 the car has a mode damped 4e-9 whose peak
        // (8e-9 of its frequency wide) is narrower than what either solve resolves in these
        // coordinates: that value is not accurate (the two models differ there), only quick.
        let base = CarParameters {
            fg_hz: 99.0,
            ns: 5.0,
            car_weight_lb: 10.0,
            ..CarParameters::PAPER
        };
        let spectrum: RandomInput = PowerLawSpectrum::HIGH.into();
        let input = Input::Random(spectrum.clone());
        let band = Band::RMS;
        let mut worst_calls = 0;
        for i in 0..=10 {
            let x = 0.05 * i as f64;
            for p in [
                CarParameters { ng: x, ..base },
                CarParameters { ns: x, ..base },
            ] {
                let r = Response::new(&p);
                let mut calls = 0;
                let res = mean_square(
                    |f| {
                        calls += 1;
                        let mut out = [0.0; 3];
                        response_quantities(&r, &input, f, &Location::PAPER, &mut out);
                        out
                    },
                    band,
                    &r.modes(),
                    1e-3,
                );
                worst_calls = worst_calls.max(calls);
                let e = ExtendedResponse::new(&ExtendedCar::from_paper(p)).unwrap();
                let want = crate::analysis::extended::ext_rms_acceleration(
                    &e,
                    &spectrum,
                    band,
                    &[ResponsePoint::Centre, ResponsePoint::Transformer],
                );
                // The centre and the transformer (the extended car's pitch, undamped and not
                // excited without the delay, counts as unbounded at the ends).
                if p.ns == 0.0 {
                    continue;
                }
                for c in 1..3 {
                    let (got, want) = (res.value[c].sqrt(), want[c - 1].rms_g.unwrap());
                    assert!(res.converged, "{p:?}");
                    assert!(
                        (got / want - 1.0).abs() < 1e-6,
                        "{p:?} point {c}: {got} vs {want}"
                    );
                }
            }
        }
        assert!(worst_calls < 10_000, "{worst_calls} evaluations");
    }
}
