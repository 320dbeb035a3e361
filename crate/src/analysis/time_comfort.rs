//! Comfort from a time history (issue 13): ISO 2631-1's W_k and EN 12299's W_b as time-domain
//! filters, the weighted rms a_w, the 1-s running rms and its maximum (MTVV), the fourth-power
//! vibration dose value (VDV), the crest factor, EN 12299's continuous comfort C_Cz(t) (the 5-s
//! running rms of the W_b-weighted vertical acceleration) and the vertical term 6·a_ZP95 of its
//! mean comfort index N_MV (docs/model.md §15.4).
//!
//! The filters are the analog Annex A forms of [`AnnexAWeighting`] (the same the
//! frequency-domain weighting uses), expanded in partial fractions over their eight poles and
//! each mode discretised exactly with a first-order hold on the acceleration samples (the same
//! hold as [`crate::simulation::discretise`]): a sine of frequency f comes out scaled by W(f)
//! to the hold's error (2πf h)²/12, with no frequency warping (which the bilinear transform
//! would add).

//! EN 12299's mean comfort N_MV = 6·√((a_XP95^Wd)² + (a_YP95^Wd)² + (a_ZP95^Wb)²) also needs the
//! longitudinal and lateral accelerations (W_d-weighted), which a vertical model of the car does
//! not have: only its vertical term N_MV,z = 6·a_ZP95^Wb is computed here, a lower bound of N_MV.

use super::comfort::AnnexAWeighting;
use crate::numeric::{running_max, sort_f64};
use crate::units::M_S2_PER_G;
use num_complex::Complex64;

/// ISO 2631-1 §6.3.1: the running rms's integration time, s.
pub const RUNNING_RMS_S: f64 = 1.0;
/// EN 12299: the continuous comfort's (and the mean comfort's blocks') integration time, s.
pub const COMFORT_WINDOW_S: f64 = 5.0;
/// EN 12299: the percentile of the 5-s rms values in the mean comfort index.
pub const COMFORT_PERCENTILE: f64 = 95.0;

/// One mode of a weighting filter: ż = p z + u, exact for u linear over a step h:
/// z_{j+1} = E z_j + β₀ u_j + β₁ u_{j+1} with E = e^{ph}, β₀ + β₁ = (E − 1)/p (the integral of
/// e^{p(h−τ)}) and β₁ = (E − 1 − ph)/(p²h) (of e^{p(h−τ)} τ/h); its share of the output is
/// Re(ρ z), ρ = 2r for one of a conjugate pair of poles (the other's state is z̄), r for a
/// real pole, r the residue.
#[derive(Clone, Copy, Debug)]
struct FilterMode {
    e: Complex64,
    beta0: Complex64,
    beta1: Complex64,
    rho: Complex64,
}

/// A weighting filter discretised for a step h in modal form: W(s) = d + Σᵢ rᵢ/(s − pᵢ) over
/// its eight poles (the four sections' s² + a₁s + a₀ = 0), rᵢ = N(pᵢ)/D′(pᵢ), N and D the
/// products of the sections' numerators and denominators (distinct poles: the Annex A
/// weightings' sections have Q ≠ ½ and poles apart), each mode stepped by [`FilterMode`]:
/// 4 complex recursions a sample (about 40 multiplications) instead of the 8-state system's
/// 88. The same history as the 8-state system discretised by
/// [`crate::simulation::discretise`] to round-off (tested).
#[derive(Clone, Debug)]
pub struct WeightingFilter {
    modes: Vec<FilterMode>,
    d: f64,
}

impl WeightingFilter {
    /// The modes of `w` discretised exactly for the step `dt_s` with a first-order hold.
    pub fn new(w: &AnnexAWeighting, dt_s: f64) -> WeightingFilter {
        let sections = w.sections();
        let quad = |c: &[f64; 5], s: Complex64, num: bool| {
            let [b2, b1, b0, a1, a0] = *c;
            if num {
                s * s * b2 + s * b1 + b0
            } else {
                s * s + s * a1 + a0
            }
        };
        let h = dt_s;
        let mut modes = Vec::with_capacity(8);
        for (i, sec) in sections.iter().enumerate() {
            let (a1, a0) = (sec[3], sec[4]);
            let disc = a1 * a1 - 4.0 * a0;
            // The upper pole of a complex pair (weight 2) or both real poles (weight 1).
            let roots: Vec<(Complex64, f64)> = if disc < 0.0 {
                vec![(Complex64::new(-a1 / 2.0, (-disc).sqrt() / 2.0), 2.0)]
            } else {
                let r = disc.sqrt();
                vec![
                    (Complex64::new((-a1 - r) / 2.0, 0.0), 1.0),
                    (Complex64::new((-a1 + r) / 2.0, 0.0), 1.0),
                ]
            };
            for (p, weight) in roots {
                let mut num = Complex64::new(1.0, 0.0);
                let mut den = 2.0 * p + a1;
                for (k, other) in sections.iter().enumerate() {
                    num *= quad(other, p, true);
                    if k != i {
                        den *= quad(other, p, false);
                    }
                }
                let r = num / den;
                let ph = p * h;
                let e = ph.exp();
                // β₁ = (E − 1 − ph)/(p²h) by its series where ph is small (cancellation).
                let beta1 = if ph.norm() < 1e-3 {
                    h * (0.5 + ph / 6.0 + ph * ph / 24.0 + ph * ph * ph / 120.0)
                } else {
                    (e - 1.0 - ph) / (p * ph)
                };
                let beta_sum = if ph.norm() < 1e-3 {
                    h * (1.0 + ph / 2.0 + ph * ph / 6.0 + ph * ph * ph / 24.0)
                } else {
                    (e - 1.0) / p
                };
                modes.push(FilterMode {
                    e,
                    beta0: beta_sum - beta1,
                    beta1,
                    rho: r * weight,
                });
            }
        }
        // d = lim W(s), s → ∞: the product of the numerators' s² coefficients.
        let d = sections.iter().map(|c| c[0]).product();
        WeightingFilter { modes, d }
    }

    /// The weighted history of `u` (from rest). Each mode in the shifted state
    /// w_j = z_j − β₁u_j: w_{j+1} = E w_j + (Eβ₁ + β₀) u_j, one input term instead of two, and
    /// Re(ρ z_j) = Re(ρ w_j) + Re(ρβ₁) u_j, the latter folded into the direct term. The modes
    /// go four at a time through one pass over the history (the Annex A weightings: one pass).
    pub fn apply(&self, u: &[f64]) -> Vec<f64> {
        let mut direct = self.d;
        let mut out = vec![0.0; u.len()];
        let u0 = u.first().copied().unwrap_or(0.0);
        for chunk in self.modes.chunks(LANES) {
            // Per lane: E, γ = Eβ₁ + β₀, ρ and the state w (from rest, z₀ = 0: w₀ = −β₁u₀),
            // real and imaginary parts in arrays of their own; a missing lane is zero
            // throughout.
            let mut l = ModeLanes::default();
            for (k, m) in chunk.iter().enumerate() {
                let gamma = m.e * m.beta1 + m.beta0;
                let w0 = -m.beta1 * u0;
                (l.er[k], l.ei[k]) = (m.e.re, m.e.im);
                (l.gr[k], l.gi[k]) = (gamma.re, gamma.im);
                (l.rr[k], l.ri[k]) = (m.rho.re, m.rho.im);
                (l.wr[k], l.wi[k]) = (w0.re, w0.im);
                direct += (m.rho * m.beta1).re;
            }
            l.pass(&mut out, u);
        }
        for (o, &uj) in out.iter_mut().zip(u) {
            *o += direct * uj;
        }
        out
    }
}

/// Modes stepped together in one pass over a history.
const LANES: usize = 4;

/// [`LANES`] modes of a [`WeightingFilter`] by parts: E = er + i·ei, γ = gr + i·gi,
/// ρ = rr + i·ri and the state w = wr + i·wi (see [`WeightingFilter::apply`]).
#[derive(Default)]
struct ModeLanes {
    er: [f64; LANES],
    ei: [f64; LANES],
    gr: [f64; LANES],
    gi: [f64; LANES],
    rr: [f64; LANES],
    ri: [f64; LANES],
    wr: [f64; LANES],
    wi: [f64; LANES],
}

impl ModeLanes {
    /// Adds Σ_l Re(ρ_l w_l) (summed lane by lane in order) to each `out[j]` while stepping
    /// w_l ← E_l w_l + γ_l u_j: Re = rr·wr − ri·wi, wr ← (er·wr − ei·wi) + gr·u,
    /// wi ← (er·wi + ei·wr) + gi·u.
    #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
    fn pass(&mut self, out: &mut [f64], u: &[f64]) {
        let ModeLanes {
            er,
            ei,
            gr,
            gi,
            rr,
            ri,
            wr,
            wi,
        } = self;
        for (o, &uj) in out.iter_mut().zip(u) {
            let mut share = [0.0; LANES];
            for l in 0..LANES {
                share[l] = rr[l] * wr[l] - ri[l] * wi[l];
                (wr[l], wi[l]) = (
                    er[l] * wr[l] - ei[l] * wi[l] + gr[l] * uj,
                    er[l] * wi[l] + ei[l] * wr[l] + gi[l] * uj,
                );
            }
            *o += share.iter().fold(0.0, |y, v| y + v);
        }
    }

    /// The same arithmetic two lanes to a wasm simd128 vector (each lane's operations the
    /// same IEEE 754 ones in the same order: the same bits as the portable pass).
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    fn pass(&mut self, out: &mut [f64], u: &[f64]) {
        use core::arch::wasm32::{
            f64x2, f64x2_add, f64x2_extract_lane, f64x2_mul, f64x2_splat, f64x2_sub, v128,
        };
        let pair = |a: &[f64; LANES]| [f64x2(a[0], a[1]), f64x2(a[2], a[3])];
        let (er, ei, gr, gi) = (
            pair(&self.er),
            pair(&self.ei),
            pair(&self.gr),
            pair(&self.gi),
        );
        let (rr, ri) = (pair(&self.rr), pair(&self.ri));
        let (mut wr, mut wi) = (pair(&self.wr), pair(&self.wi));
        for (o, &uj) in out.iter_mut().zip(u) {
            let us = f64x2_splat(uj);
            let mut share: [v128; 2] = [us; 2];
            for k in 0..2 {
                share[k] = f64x2_sub(f64x2_mul(rr[k], wr[k]), f64x2_mul(ri[k], wi[k]));
                let re = f64x2_sub(f64x2_mul(er[k], wr[k]), f64x2_mul(ei[k], wi[k]));
                let im = f64x2_add(f64x2_mul(er[k], wi[k]), f64x2_mul(ei[k], wr[k]));
                wr[k] = f64x2_add(re, f64x2_mul(gr[k], us));
                wi[k] = f64x2_add(im, f64x2_mul(gi[k], us));
            }
            *o += 0.0
                + f64x2_extract_lane::<0>(share[0])
                + f64x2_extract_lane::<1>(share[0])
                + f64x2_extract_lane::<0>(share[1])
                + f64x2_extract_lane::<1>(share[1]);
        }
    }
}

/// The history `u` weighted by `w` at the step `dt_s`.
pub fn weighted_history(u: &[f64], dt_s: f64, w: &AnnexAWeighting) -> Vec<f64> {
    WeightingFilter::new(w, dt_s).apply(u)
}

/// The rms of `x`.
pub fn rms_of(x: &[f64]) -> f64 {
    if x.is_empty() {
        return 0.0;
    }
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

/// The running rms [1/τ ∫_{t−τ}^{t} x² dt]^½ (ISO 2631-1:1997 eq. 2, linear integration) at
/// each sample once a whole window `window_s` lies behind it (⌊τ/h⌋ samples; empty if the
/// record is shorter).
pub fn running_rms(x: &[f64], dt_s: f64, window_s: f64) -> Vec<f64> {
    let m = window_samples(dt_s, window_s);
    let mut out = Vec::with_capacity((x.len() + 1).saturating_sub(m));
    for_each_running_mean_square(x, m, |ms| out.push(ms.sqrt()));
    out
}

/// The largest value of [`running_rms`] (ISO 2631-1's MTVV for a 1-s window), 0 if the record
/// is shorter than a window.
pub fn max_running_rms(x: &[f64], dt_s: f64, window_s: f64) -> f64 {
    let mut top = 0.0f64;
    for_each_running_mean_square(x, window_samples(dt_s, window_s), |ms| {
        top = running_max(top, ms);
    });
    top.sqrt()
}

/// A window of `window_s` in samples of `dt_s` (at least one).
fn window_samples(dt_s: f64, window_s: f64) -> usize {
    ((window_s / dt_s).round() as usize).max(1)
}

/// Calls `f` with the mean square of every window of `m` consecutive samples of `x`, in
/// order. Each window ending in the block [b + m, b + 2m) is the tail of the block [b, b + m)
/// (its suffix sums, summed once per block) plus the head of the next (a running prefix sum):
/// sums of positive terms only, so no round-off builds up along the record (a running sum
/// updated by subtraction would have to be re-summed), at about two additions a sample.
fn for_each_running_mean_square(x: &[f64], m: usize, mut f: impl FnMut(f64)) {
    let n = x.len();
    if m == 0 || n < m {
        return;
    }
    let inv_m = 1.0 / m as f64;
    let mut suffix = vec![0.0; m];
    let mut b = 0;
    while b + m <= n {
        let mut acc = 0.0;
        for (s, v) in suffix.iter_mut().zip(&x[b..b + m]).rev() {
            acc += v * v;
            *s = acc;
        }
        // Windows [b + r, b + m − 1 + r] for r = 0 … while they end inside the record.
        let last = (n - (b + m)).min(m - 1);
        f(suffix[0] * inv_m);
        let mut prefix = 0.0;
        for (s, v) in suffix[1..=last].iter().zip(&x[b + m..b + m + last]) {
            prefix += v * v;
            f(running_max(0.0, (s + prefix) * inv_m));
        }
        b += m;
    }
}

/// The rms of each consecutive whole block of `block_s` (EN 12299's 5-s values).
pub fn block_rms(x: &[f64], dt_s: f64, block_s: f64) -> Vec<f64> {
    let m = window_samples(dt_s, block_s);
    x.chunks_exact(m).map(rms_of).collect()
}

/// The p-th percentile (0–100) of `values`, linear between the order statistics at
/// p/100·(N − 1) (EN 12299 does not fix the interpolation); NaN if empty.
pub fn percentile(values: &[f64], p: f64) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    let mut v = values.to_vec();
    sort_f64(&mut v);
    let pos = (p / 100.0).clamp(0.0, 1.0) * (v.len() - 1) as f64;
    let i = pos.floor() as usize;
    let f = pos - i as f64;
    if i + 1 < v.len() {
        v[i] * (1.0 - f) + v[i + 1] * f
    } else {
        v[i]
    }
}

/// VDV = (∫ x⁴ dt)^¼, m/s^1.75 for x in m/s² (ISO 2631-1:1997 eq. 5).
pub fn vdv(x: &[f64], dt_s: f64) -> f64 {
    (x.iter().map(|v| v.powi(4)).sum::<f64>() * dt_s).powf(0.25)
}

/// Every index of one point's vertical acceleration history.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct TimeComfort {
    /// The unweighted rms, g.
    pub rms_g: f64,
    /// ISO 2631-1 a_w (W_k), m/s².
    pub a_w_m_s2: f64,
    /// The maximum of the 1-s running rms of the W_k-weighted acceleration, m/s².
    pub mtvv_m_s2: f64,
    /// VDV of the W_k-weighted acceleration, m/s^1.75.
    pub vdv_m_s1_75: f64,
    /// Peak |a_w(t)| over a_w.
    pub crest_factor: f64,
    /// EN 12299 a_ZP95: the 95th percentile of the consecutive 5-s rms values of the
    /// W_b-weighted acceleration, m/s².
    pub cc_z_p95_m_s2: f64,
    /// The vertical term of EN 12299's N_MV, 6·a_ZP95 (see the module doc).
    pub n_mv_z: f64,
}

/// A history's W_k- and W_b-weighted accelerations, m/s² (ISO 2631-1's and EN 12299's), each
/// filtered once for every index that needs it.
#[derive(Clone, Debug, PartialEq)]
pub struct WeightedHistories {
    pub wk_m_s2: Vec<f64>,
    pub wb_m_s2: Vec<f64>,
}

/// The weighted histories of `acc_g` (in the paper's g) sampled every `dt_s`.
pub fn weighted_histories(acc_g: &[f64], dt_s: f64) -> WeightedHistories {
    let a: Vec<f64> = acc_g.iter().map(|g| g * M_S2_PER_G).collect();
    WeightedHistories {
        wk_m_s2: weighted_history(&a, dt_s, &super::comfort::WK),
        wb_m_s2: weighted_history(&a, dt_s, &super::comfort::WB),
    }
}

/// The indices of an acceleration history `acc_g` (in the paper's g) sampled every `dt_s`.
pub fn time_comfort(acc_g: &[f64], dt_s: f64) -> TimeComfort {
    time_comfort_of(acc_g, &weighted_histories(acc_g, dt_s), dt_s)
}

/// [`time_comfort`] from the history's weighted histories `w` ([`weighted_histories`]).
pub fn time_comfort_of(acc_g: &[f64], w: &WeightedHistories, dt_s: f64) -> TimeComfort {
    let (wk, wb) = (&w.wk_m_s2, &w.wb_m_s2);
    let a_w = rms_of(wk);
    let peak = wk.iter().fold(0.0f64, |m, v| running_max(m, v.abs()));
    let mtvv = max_running_rms(wk, dt_s, RUNNING_RMS_S);
    let p95 = percentile(&block_rms(wb, dt_s, COMFORT_WINDOW_S), COMFORT_PERCENTILE);
    TimeComfort {
        rms_g: rms_of(acc_g),
        a_w_m_s2: a_w,
        mtvv_m_s2: mtvv,
        vdv_m_s1_75: vdv(wk, dt_s),
        crest_factor: if a_w > 0.0 { peak / a_w } else { 0.0 },
        cc_z_p95_m_s2: p95,
        n_mv_z: 6.0 * p95,
    }
}

/// EN 12299's continuous comfort C_Cz(t): the 5-s running rms of the W_b-weighted vertical
/// acceleration, m/s², at each sample from t = 5 s, from a history's weighted histories `w`
/// ([`weighted_histories`]).
pub fn continuous_comfort_z(w: &WeightedHistories, dt_s: f64) -> Vec<f64> {
    running_rms(&w.wb_m_s2, dt_s, COMFORT_WINDOW_S)
}

/// EN 12299:2009's scale of the mean comfort index N_MV: each rating below its upper limit
/// (< 1 very comfortable, 1–2 comfortable, 2–4 medium, 4–5 uncomfortable), and
/// [`MEAN_COMFORT_WORST`] from 5 up.
pub const MEAN_COMFORT_SCALE: [(f64, &str); 4] = [
    (1.0, "very comfortable"),
    (2.0, "comfortable"),
    (4.0, "medium"),
    (5.0, "uncomfortable"),
];
/// The rating of N_MV ≥ 5 on EN 12299:2009's scale.
pub const MEAN_COMFORT_WORST: &str = "very uncomfortable";

/// The rating of the mean comfort index `n_mv` on EN 12299:2009's scale
/// ([`MEAN_COMFORT_SCALE`]).
pub fn mean_comfort_rating(n_mv: f64) -> &'static str {
    MEAN_COMFORT_SCALE
        .iter()
        .find(|(limit, _)| n_mv < *limit)
        .map_or(MEAN_COMFORT_WORST, |(_, l)| l)
}

/// EN 12299:2009's scale of the continuous comfort C_C (m/s²): < 0.2 very comfortable,
/// 0.2–0.3 comfortable, 0.3–0.4 medium, ≥ 0.4 less comfortable.
pub fn continuous_comfort_rating(cc_m_s2: f64) -> &'static str {
    [
        (0.2, "very comfortable"),
        (0.3, "comfortable"),
        (0.4, "medium"),
    ]
    .iter()
    .find(|(limit, _)| cc_m_s2 < *limit)
    .map_or("less comfortable", |(_, l)| l)
}

#[cfg(test)]
mod tests {
    use super::super::comfort::{wb_weighting, wk_weighting, WB, WK};
    use super::*;
    use std::f64::consts::PI;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    /// The steady-state amplitude and phase of the filtered unit sine at f over whole periods.
    fn filtered_sine(w: &AnnexAWeighting, f: f64, spp: usize) -> num_complex::Complex64 {
        let h = 1.0 / (f * spp as f64);
        // Settle for 40 time constants of the 0.4 Hz high pass, then 10 periods.
        let settle =
            ((40.0 / (2.0 * PI * 0.4 * std::f64::consts::FRAC_1_SQRT_2)) * f).ceil() as usize * spp;
        let n = settle + 10 * spp;
        let u: Vec<f64> = (0..n)
            .map(|j| (2.0 * PI * f * j as f64 * h).sin())
            .collect();
        let y = weighted_history(&u, h, w);
        let sum: num_complex::Complex64 = (settle..n)
            .map(|j| y[j] * num_complex::Complex64::from_polar(1.0, -2.0 * PI * f * j as f64 * h))
            .sum();
        num_complex::Complex64::new(0.0, 1.0) * sum * (2.0 / (10 * spp) as f64)
    }

    /// The second method: the four sections as one 8-state system in controllable canonical
    /// form, ξ̇₁ = ξ₂, ξ̇₂ = −a₀ξ₁ − a₁ξ₂ + u_i, y_i = (b₀ − b₂a₀)ξ₁ + (b₁ − b₂a₁)ξ₂ + b₂u_i,
    /// u_{i+1} = y_i, discretised by [`crate::simulation::discretise`] (one matrix exponential)
    /// and stepped densely: the weighted history of `u`.
    fn dense_weighted_history(w: &AnnexAWeighting, dt_s: f64, u: &[f64]) -> Vec<f64> {
        use nalgebra::DMatrix;
        let mut a = DMatrix::zeros(8, 8);
        let mut b = DMatrix::zeros(8, 1);
        let mut sig_c = [0.0; 8];
        let mut sig_d = 1.0;
        for (i, [b2, b1, b0, a1, a0]) in w.sections().into_iter().enumerate() {
            let (r1, r2) = (2 * i, 2 * i + 1);
            a[(r1, r2)] = 1.0;
            a[(r2, r1)] -= a0;
            a[(r2, r2)] -= a1;
            for (j, &cj) in sig_c.iter().enumerate() {
                a[(r2, j)] += cj;
            }
            b[(r2, 0)] += sig_d;
            let mut next_c = [0.0; 8];
            for (j, &cj) in sig_c.iter().enumerate() {
                next_c[j] = b2 * cj;
            }
            next_c[r1] += b0 - b2 * a0;
            next_c[r2] += b1 - b2 * a1;
            sig_c = next_c;
            sig_d *= b2;
        }
        let dd = crate::simulation::discretise(&a, &b, &DMatrix::zeros(8, 1), dt_s);
        let mut x = DMatrix::zeros(8, 1);
        let mut out = Vec::with_capacity(u.len());
        for (j, &uj) in u.iter().enumerate() {
            let y: f64 = (0..8).map(|k| sig_c[k] * x[(k, 0)]).sum::<f64>() + sig_d * uj;
            out.push(y);
            let un = u.get(j + 1).copied().unwrap_or(uj);
            x = &dd.phi * &x + &dd.p * uj + &dd.q * un;
        }
        out
    }

    #[test]
    fn modal_filters_give_the_dense_8_state_systems_history() {
        // A broadband history (a sum of 40 sines 0.1–90 Hz with a step and an impulse in it)
        // at 200 Hz, 20 s: the modal form and the 8-state system stepped by its matrix
        // exponential agree to 1e-11 of the history's largest value, for W_k and W_b.
        let h = 0.005;
        let u: Vec<f64> = (0..4000)
            .map(|j| {
                let t = j as f64 * h;
                let sines: f64 = (0..40)
                    .map(|k| {
                        let f = 0.1 * 1.2f64.powi(k);
                        (2.0 * PI * f * t + k as f64).sin() / (1.0 + k as f64)
                    })
                    .sum();
                sines + if j >= 1000 { 0.5 } else { 0.0 } + if j == 2000 { 3.0 } else { 0.0 }
            })
            .collect();
        for w in [&WK, &WB] {
            let modal = weighted_history(&u, h, w);
            let dense = dense_weighted_history(w, h, &u);
            let scale = dense.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let err = modal
                .iter()
                .zip(&dense)
                .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            assert!(err < 1e-11 * scale, "{}: {err:e} of {scale}", w.name);
        }
    }

    #[test]
    fn time_domain_filters_give_the_frequency_domain_weightings() {
        // Amplitude and phase of a filtered sine against W(i2πf), to 1e-4 at 400 samples a
        // period (the hold's error (2π/400)²/12 = 2e-5).
        for w in [&WK, &WB] {
            for f in [0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 31.5] {
                let got = filtered_sine(w, f, 400);
                let want = w.response(f);
                let err = (got - want).norm() / want.norm();
                assert!(
                    err < 1e-4,
                    "{} at {f} Hz: {got} vs {want} ({err:e})",
                    w.name
                );
            }
        }
        // The cascade's form is the one the frequency-domain weighting's values are tested by.
        assert!((WK.magnitude(4.0) - wk_weighting(4.0)).abs() < 1e-15);
        assert!((WB.magnitude(4.0) - wb_weighting(4.0)).abs() < 1e-15);
    }

    #[test]
    fn time_domain_filters_match_iso_8041_1_annex_b() {
        // The W_b and W_k filters against ISO 8041-1:2017 Tables B.1 and B.8 (see
        // `comfort::iso_8041_tables`) at the exact band centres 0.1–100 Hz (n = −10…20, the
        // band a ride's 200 Hz sampling covers): a filtered sine's amplitude within the tables'
        // rounding (half a unit in the 4th significant figure) plus the first-order hold's
        // error at 400 samples a period, (2π/400)²/12 = 2.1e-5 relative; its phase within the
        // rounding plus 0.01°.
        use super::super::comfort::iso_8041_tables::*;
        for (w, table) in [(&WB, &TABLE_B1_WB), (&WK, &TABLE_B8_WK)] {
            for &(n, mag, phase_deg) in table.iter().filter(|r| r.0 <= 20) {
                let f = band_centre_hz(n);
                let got = filtered_sine(w, f, 400);
                let tol = half_unit_4sf(mag) + 3e-5 * mag;
                assert!(
                    (got.norm() - mag).abs() <= tol,
                    "{} band {n} ({f} Hz): {} vs {mag}",
                    w.name,
                    got.norm()
                );
                let got_deg = on_branch_deg(got.arg().to_degrees(), phase_deg);
                assert!(
                    (got_deg - phase_deg).abs() <= half_unit_4sf(phase_deg) + 0.01,
                    "{} band {n} ({f} Hz): {got_deg}° vs {phase_deg}°",
                    w.name
                );
            }
        }
    }

    #[test]
    fn running_rms_block_rms_percentile_vdv() {
        // A sine of amplitude 1 at 2 Hz: every whole-period window has rms 1/√2.
        let h = 0.01;
        let x: Vec<f64> = (0..1000)
            .map(|j| (2.0 * PI * 2.0 * j as f64 * h).sin())
            .collect();
        for v in running_rms(&x, h, 1.0) {
            assert!((v - 0.5f64.sqrt()).abs() < 1e-12, "{v}");
        }
        assert_eq!(running_rms(&x, h, 1.0).len(), 901);
        assert_eq!(block_rms(&x, h, 5.0).len(), 2);
        // VDV of a sine over T: (3T/8)^¼ for unit amplitude (mean of sin⁴ is 3/8).
        assert!((vdv(&x, h) - (3.0 * 10.0 / 8.0f64).powf(0.25)).abs() < 1e-9);
        let v = [3.0, 1.0, 2.0, 5.0, 4.0];
        assert_eq!(percentile(&v, 50.0), 3.0);
        assert!((percentile(&v, 95.0) - 4.8).abs() < 1e-12);
        assert_eq!(percentile(&v, 100.0), 5.0);
    }

    #[test]
    fn en_12299_rating_scales() {
        for (n, want) in [
            (0.5, "very comfortable"),
            (1.0, "comfortable"),
            (1.99, "comfortable"),
            (2.0, "medium"),
            (4.0, "uncomfortable"),
            (5.0, "very uncomfortable"),
        ] {
            assert_eq!(mean_comfort_rating(n), want, "{n}");
        }
        for (c, want) in [
            (0.1, "very comfortable"),
            (0.2, "comfortable"),
            (0.3, "medium"),
            (0.4, "less comfortable"),
        ] {
            assert_eq!(continuous_comfort_rating(c), want, "{c}");
        }
    }

    #[test]
    fn a_sines_indices() {
        // A 4 Hz sine of 0.1 g for 60 s at 500 Hz: a_w = W_k(4)·0.1 g/√2 and MTVV = a_w within
        // 0.5 %, the crest factor √2 within 3 % (the filters' start transient adds to the
        // peak), a_ZP95 = W_b(4)·0.1 g/√2.
        let h = 1.0 / 500.0;
        let amp = 0.1;
        let g: Vec<f64> = (0..30_000)
            .map(|j| amp * (2.0 * PI * 4.0 * j as f64 * h).sin())
            .collect();
        let c = time_comfort(&g, h);
        let rms = amp * M_S2_PER_G / 2f64.sqrt();
        assert!((c.rms_g - amp / 2f64.sqrt()).abs() < 1e-6);
        assert!(
            (c.a_w_m_s2 / (wk_weighting(4.0) * rms) - 1.0).abs() < 5e-3,
            "{c:?}"
        );
        assert!(
            (c.mtvv_m_s2 / (wk_weighting(4.0) * rms) - 1.0).abs() < 5e-3,
            "{c:?}"
        );
        assert!((c.crest_factor / 2f64.sqrt() - 1.0).abs() < 3e-2, "{c:?}");
        assert!(
            (c.cc_z_p95_m_s2 / (wb_weighting(4.0) * rms) - 1.0).abs() < 1e-3,
            "{c:?}"
        );
        assert!((c.n_mv_z - 6.0 * c.cc_z_p95_m_s2).abs() < 1e-15);
    }
}
