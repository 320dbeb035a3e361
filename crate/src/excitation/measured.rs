//! A track spectrum measured on a real line (see [`crate::profile`] for where it comes from).

use crate::error::InputError;
use crate::excitation::check_slope;
use crate::numeric::{chi_square_quantile, CONFIDENCE};
use serde::{Deserialize, Serialize};

/// A spectrum estimated from a measured profile (see [`crate::profile`]), smoothed, in SI:
/// log–log interpolation inside the table, and beyond its ends the fitted slope `n` continued
/// from the end values (φ ∝ ν^(−n)), so that long and short wavelengths the record cannot
/// resolve still get a roughness of the measured trend.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeasuredSpectrum {
    /// Spatial frequencies, cycles/m, strictly increasing.
    pub nu_cycles_per_m: Vec<f64>,
    /// One-sided PSD, m²/(cycle/m).
    pub psd_m2_per_cycle_per_m: Vec<f64>,
    /// Slope used beyond the table's ends (the fitted n).
    pub n: f64,
    /// Equivalent degrees of freedom of each value (empty when unknown), for its confidence
    /// band.
    #[serde(default)]
    pub dof: Vec<f64>,
    /// The fitted level K of φ = K ν^(−n) over the fit band, m²·(cycle/m)^(n−1) (0 if none).
    #[serde(default)]
    pub k: f64,
    /// Spectral peaks found in the measurement (ν cycles/m, φ m²/(cycle/m)), marked on Fig. 7.
    #[serde(default)]
    pub peaks: Vec<[f64; 2]>,
}

/// Most points a measured table may hold (the app sends a smoothed one of about 100).
pub const MAX_MEASURED_POINTS: usize = 20_000;
/// Bands per decade of spatial frequency of a measured input spectrum.
pub const SMOOTHING_PER_DECADE: usize = 20;

impl MeasuredSpectrum {
    /// Averages a raw estimate over bands of equal width in ln ν (`per_decade` bands per
    /// decade): each band's value is the mean of its m bins, at the mean of their ν, with
    /// `dof(m)` degrees of freedom (adjacent windowed bins are correlated, see
    /// [`crate::profile::averaged_dof`]). Bands with no bin are skipped. This is the usual
    /// smoothing of a roughness spectrum for display and for use as an input.
    pub fn smoothed(
        nu: &[f64],
        psd: &[f64],
        dof: impl Fn(usize) -> f64,
        n: f64,
        per_decade: usize,
    ) -> MeasuredSpectrum {
        let mut out = MeasuredSpectrum {
            nu_cycles_per_m: Vec::new(),
            psd_m2_per_cycle_per_m: Vec::new(),
            n,
            dof: Vec::new(),
            k: 0.0,
            peaks: Vec::new(),
        };
        let (mut band, mut sum_nu, mut sum_psd, mut count) = (i64::MIN, 0.0, 0.0, 0.0);
        let flush = |out: &mut MeasuredSpectrum, s_nu, s_psd, c: f64| {
            if c > 0.0 {
                out.nu_cycles_per_m.push(s_nu / c);
                out.psd_m2_per_cycle_per_m.push(s_psd / c);
                out.dof.push(dof(c as usize));
            }
        };
        for (&v, &p) in nu.iter().zip(psd) {
            if !(v > 0.0 && p.is_finite() && p > 0.0) {
                continue;
            }
            let b = (v.log10() * per_decade as f64).floor() as i64;
            if b != band {
                flush(&mut out, sum_nu, sum_psd, count);
                (band, sum_nu, sum_psd, count) = (b, 0.0, 0.0, 0.0);
            }
            sum_nu += v;
            sum_psd += p;
            count += 1.0;
        }
        flush(&mut out, sum_nu, sum_psd, count);
        out
    }
    /// The pointwise 95 % confidence band of each value, [lower, upper] m²/(cycle/m), from its
    /// degrees of freedom (χ² quantiles); empty when the degrees of freedom are unknown.
    pub fn confidence_band(&self) -> Vec<[f64; 2]> {
        let c = CONFIDENCE;
        self.psd_m2_per_cycle_per_m
            .iter()
            .zip(&self.dof)
            .map(|(&p, &d)| {
                [
                    p * d / chi_square_quantile((1.0 + c) / 2.0, d),
                    p * d / chi_square_quantile((1.0 - c) / 2.0, d),
                ]
            })
            .collect()
    }

    pub fn validate(&self) -> Result<(), InputError> {
        let (nu, psd) = (&self.nu_cycles_per_m, &self.psd_m2_per_cycle_per_m);
        if nu.len() != psd.len() || nu.len() < 2 || nu.len() > MAX_MEASURED_POINTS {
            return Err(InputError::new(
                "measured",
                format!(
                    "a measured spectrum needs 2 to {MAX_MEASURED_POINTS} pairs of spatial \
                     frequency and PSD, got {} and {}",
                    nu.len(),
                    psd.len()
                ),
            ));
        }
        let increasing = nu
            .windows(2)
            .all(|w| w[0] > 0.0 && w[1] > w[0] && w[1].is_finite());
        let positive = psd.iter().all(|p| p.is_finite() && *p > 0.0);
        let dof_ok = self.dof.is_empty()
            || (self.dof.len() == nu.len() && self.dof.iter().all(|d| d.is_finite() && *d >= 1.0));
        let extras_ok = self.k.is_finite()
            && self.k >= 0.0
            && self.peaks.len() <= 100
            && self
                .peaks
                .iter()
                .flatten()
                .all(|v| v.is_finite() && *v > 0.0);
        if !(increasing && positive && dof_ok && extras_ok) {
            return Err(InputError::new(
                "measured",
                "a measured spectrum needs increasing positive spatial frequencies, positive \
                 finite PSD values and, if given, one number ≥ 1 of degrees of freedom for each, \
                 a level K ≥ 0 and at most 100 positive peaks",
            ));
        }
        check_slope("n", self.n)
    }

    /// φ_x(ν), m²/(cycle/m).
    pub fn psd_m2_per_cycle_per_m(&self, nu: f64) -> f64 {
        let (xs, ys) = (&self.nu_cycles_per_m, &self.psd_m2_per_cycle_per_m);
        let last = xs.len() - 1;
        if nu <= xs[0] {
            return ys[0] * (nu / xs[0]).powf(-self.n);
        }
        if nu >= xs[last] {
            return ys[last] * (nu / xs[last]).powf(-self.n);
        }
        let i = xs.partition_point(|&x| x <= nu).clamp(1, last);
        let t = (nu / xs[i - 1]).ln() / (xs[i] / xs[i - 1]).ln();
        (ys[i - 1].ln() * (1.0 - t) + ys[i].ln() * t).exp()
    }
}
