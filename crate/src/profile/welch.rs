//! Welch's averaged periodogram of a uniform profile (P. D. Welch, IEEE Trans. Audio
//! Electroacoust. 15, 1967): the one-sided spatial PSD φ(ν) in m²/(cycle/m), so that Σ φ_k Δν
//! is the variance (Parseval), with its equivalent degrees of freedom and χ² confidence band.

use crate::error::ProfileError;
use crate::numeric::{chi_square_quantile, CONFIDENCE};
use rustfft::num_complex::Complex;
use rustfft::FftPlanner;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Most points per Welch segment (the peak search's running median grows with the bins).
pub const MAX_SEGMENT_POINTS: usize = 65_536;

/// The data window of each Welch segment.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Window {
    Hann,
    Hamming,
    Rectangular,
}

impl Window {
    /// The periodic ("DFT-even") window of `len` points, n = 0 … len − 1:
    /// Hann w = 0.5 − 0.5 cos(2πn/len), Hamming w = 0.54 − 0.46 cos(2πn/len), rectangular 1.
    pub fn values(self, len: usize) -> Vec<f64> {
        let a = match self {
            Window::Hann => 0.5,
            Window::Hamming => 0.54,
            Window::Rectangular => 1.0,
        };
        (0..len)
            .map(|n| a - (1.0 - a) * (2.0 * PI * n as f64 / len as f64).cos())
            .collect()
    }
}

/// Welch's averaged periodogram.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WelchOptions {
    /// Points per segment S; `None`: [`default_segment_points`].
    pub segment_points: Option<usize>,
    /// Fraction of a segment shared with the next, 0 … 0.9.
    pub overlap: f64,
    pub window: Window,
}

impl Default for WelchOptions {
    fn default() -> Self {
        WelchOptions {
            segment_points: None,
            overlap: 0.5,
            window: Window::Hann,
        }
    }
}

impl WelchOptions {
    /// Checks the overlap (the segment is checked against the profile by [`welch_psd`]).
    pub fn validate(&self) -> Result<(), ProfileError> {
        if (0.0..=0.9).contains(&self.overlap) {
            Ok(())
        } else {
            Err(ProfileError::new(format!(
                "overlap must be a number with 0 ≤ value ≤ 0.9, got {}",
                self.overlap
            )))
        }
    }
}

/// The default segment for `n` points: the largest power of two ≤ n/8, kept within 64 … 8192
/// (so at least ~15 half-overlapping segments when n ≥ 512).
pub fn default_segment_points(n: usize) -> usize {
    1 << (n / 8).clamp(64, 8192).ilog2()
}

/// A one-sided spatial PSD with its pointwise confidence band.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpatialPsd {
    /// ν_k = k/(S·Δx), k = 1 … ⌊S/2⌋ (DC dropped), cycles/m.
    pub nu_cycles_per_m: Vec<f64>,
    /// φ(ν_k), m²/(cycle/m). The Nyquist bin (k = S/2, S even) covers half a bin: it holds
    /// φ/2, so that Σ φ_k Δν is the variance.
    pub psd_m2_per_cycle_per_m: Vec<f64>,
    /// Number K of segments averaged.
    pub segments: usize,
    /// Points S per segment.
    pub segment_points: usize,
    /// Equivalent degrees of freedom ν of each bin's estimate.
    pub dof: f64,
    /// Confidence level c of the band.
    pub confidence: f64,
    /// φ·lower_factor … φ·upper_factor holds the true value with probability c, bin by bin.
    pub lower_factor: f64,
    pub upper_factor: f64,
    /// Sample spacing Δx, m.
    pub spacing_m: f64,
    /// Variance of the samples analysed (about their mean), m².
    pub variance_m2: f64,
    /// ρ_j², j = 1, 2, 3: the squared correlation of bins j apart, from the window's spectrum,
    /// ρ_j = Σ w_n² e^(−2πijn/S) / Σ w_n² (Hann: 4/9, 1/36, 0; rectangular: 0). Averaging m
    /// adjacent bins gives m·ν / (1 + 2 Σ_j (1 − j/m) ρ_j²) degrees of freedom, not m·ν.
    pub bin_correlation: [f64; 3],
}

/// Welch's PSD estimate of `y` sampled every `spacing_m`.
///
/// Segments of S points start every D = max(1, round(S(1 − overlap))) points (a tail shorter
/// than D is left out). Each has its mean removed and is windowed (w); two real segments share
/// one complex FFT (z = a + ib gives |A_k|² + |B_k|² = (|Z_k|² + |Z_{S−k}|²)/2). Then
/// φ_k = 2 ⟨|X_k|²⟩ Δx / Σw² (factor 1 instead of 2 at the Nyquist bin), so that with a
/// rectangular window Σ φ_k Δν = the mean variance of the segments (DC is zero after the mean
/// removal). Degrees of freedom, for overlapping segments (Welch 1967; Percival & Walden 1993,
/// eq. 292b): ν = 2K / (1 + 2 Σ_{m=1}^{K−1} (1 − m/K) ρ(m)²), ρ(m) = Σ_n w_n w_{n+mD} / Σ_n w_n².
/// Band: lower_factor = ν/χ²_{(1+c)/2}(ν), upper_factor = ν/χ²_{(1−c)/2}(ν).
pub fn welch_psd(
    y: &[f64],
    spacing_m: f64,
    opts: &WelchOptions,
) -> Result<SpatialPsd, ProfileError> {
    if !(spacing_m.is_finite() && spacing_m > 0.0) {
        return Err(ProfileError::new(format!(
            "the spacing must be a positive number of metres, got {spacing_m}"
        )));
    }
    opts.validate()?;
    let n = y.len();
    let s = opts
        .segment_points
        .unwrap_or_else(|| default_segment_points(n));
    if s > n {
        return Err(ProfileError::new(format!(
            "too few points for the chosen segment: {n} points, segment {s}"
        )));
    }
    if !(16..=MAX_SEGMENT_POINTS).contains(&s) {
        return Err(ProfileError::new(format!(
            "segment points must be 16 … {}, got {s}",
            n.min(MAX_SEGMENT_POINTS)
        )));
    }
    let hop = ((s as f64 * (1.0 - opts.overlap)).round() as usize).max(1);
    let w = opts.window.values(s);
    let sum_w2: f64 = w.iter().map(|v| v * v).sum();
    let fft = FftPlanner::new().plan_fft_forward(s);
    let mut buf = vec![Complex::new(0.0, 0.0); s];
    let mut scratch = vec![Complex::new(0.0, 0.0); fft.get_inplace_scratch_len()];
    let bins = s / 2;
    let mut power = vec![0.0; bins];
    let mut segments = y.windows(s).step_by(hop);
    let mut count = 0usize;
    while let Some(a) = segments.next() {
        let b = segments.next();
        let ma = mean(a);
        match b {
            Some(b) => {
                let mb = mean(b);
                for (((z, wi), ai), bi) in buf.iter_mut().zip(&w).zip(a).zip(b) {
                    *z = Complex::new((ai - ma) * wi, (bi - mb) * wi);
                }
                count += 2;
            }
            None => {
                for ((z, wi), ai) in buf.iter_mut().zip(&w).zip(a) {
                    *z = Complex::new((ai - ma) * wi, 0.0);
                }
                count += 1;
            }
        }
        fft.process_with_scratch(&mut buf, &mut scratch);
        let up = buf[1..=bins].iter();
        let down = buf[s - bins..].iter().rev();
        for ((p, zk), zmk) in power.iter_mut().zip(up).zip(down) {
            *p += 0.5 * (zk.norm_sqr() + zmk.norm_sqr());
        }
    }
    let dnu = 1.0 / (s as f64 * spacing_m);
    let scale = spacing_m / (count as f64 * sum_w2);
    let nu_cycles_per_m = (1..=bins).map(|k| k as f64 * dnu).collect();
    let psd_m2_per_cycle_per_m = power
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let one_sided = if s.is_multiple_of(2) && i + 1 == bins {
                1.0
            } else {
                2.0
            };
            one_sided * p * scale
        })
        .collect();
    let dof = welch_dof(&w, hop, count);
    let (lower_factor, upper_factor) = confidence_factors(dof);
    let bin_correlation = [1.0, 2.0, 3.0].map(|j: f64| {
        let (mut re, mut im) = (0.0, 0.0);
        for (i, v) in w.iter().enumerate() {
            let a = -2.0 * PI * j * i as f64 / s as f64;
            re += v * v * a.cos();
            im += v * v * a.sin();
        }
        (re * re + im * im) / (sum_w2 * sum_w2)
    });
    let m = mean(y);
    let variance_m2 = y.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / n as f64;
    Ok(SpatialPsd {
        nu_cycles_per_m,
        psd_m2_per_cycle_per_m,
        segments: count,
        segment_points: s,
        dof,
        confidence: CONFIDENCE,
        lower_factor,
        upper_factor,
        spacing_m,
        variance_m2,
        bin_correlation,
    })
}

/// Degrees of freedom of the mean of `m` adjacent bins of `psd` (see
/// [`SpatialPsd::bin_correlation`]).
pub fn averaged_dof(psd: &SpatialPsd, m: usize) -> f64 {
    let mf = m as f64;
    let r: f64 = psd
        .bin_correlation
        .iter()
        .enumerate()
        .filter(|(j, _)| j + 1 < m)
        .map(|(j, rho2)| 2.0 * (1.0 - (j + 1) as f64 / mf) * rho2)
        .sum();
    mf * psd.dof / (1.0 + r)
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

/// ν = 2K / (1 + 2 Σ_{m=1}^{K−1} (1 − m/K) ρ(m)²), ρ(m) = Σ_n w_n w_{n+mD} / Σ_n w_n²
/// (ρ = 0 once mD ≥ S).
fn welch_dof(w: &[f64], hop: usize, segments: usize) -> f64 {
    let sum_w2: f64 = w.iter().map(|v| v * v).sum();
    let k = segments as f64;
    let mut sum = 0.0;
    for m in 1..segments {
        let shift = m * hop;
        if shift >= w.len() {
            break;
        }
        let rho = w.iter().zip(&w[shift..]).map(|(a, b)| a * b).sum::<f64>() / sum_w2;
        sum += (1.0 - m as f64 / k) * rho * rho;
    }
    2.0 * k / (1.0 + 2.0 * sum)
}

/// (lower, upper) factors of the [`CONFIDENCE`] band for `dof` degrees of freedom.
fn confidence_factors(dof: f64) -> (f64, f64) {
    let tail = 0.5 * (1.0 - CONFIDENCE);
    (
        dof / chi_square_quantile(1.0 - tail, dof),
        dof / chi_square_quantile(tail, dof),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn welch_dof_is_2k_without_overlap_and_1_9k_for_hann_at_half() {
        let rect = Window::Rectangular.values(256);
        assert!((welch_dof(&rect, 256, 10) - 20.0).abs() < 1e-12);
        let hann = Window::Hann.values(256);
        // ρ(1) = 1/6 for periodic Hann at 50 %: ν = 2K / (1 + 2 (1 − 1/K) / 36).
        let k = 100.0;
        let want = 2.0 * k / (1.0 + 2.0 * (1.0 - 1.0 / k) / 36.0);
        assert!((welch_dof(&hann, 128, 100) - want).abs() < 1e-9);
    }
}
