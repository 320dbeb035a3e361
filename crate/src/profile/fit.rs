//! The power law φ(ν) = K ν^(−n) fitted to a spectrum by least squares in log–log, each decade
//! weighted equally, with the log-bias correction of averaged periodograms (the paper's slope and
//! level, docs/model.md §7.1–7.2).

use super::SpatialPsd;
use crate::error::ProfileError;
use crate::numeric::digamma;
use serde::{Deserialize, Serialize};

/// φ(ν) = K ν^(−n), ν in cycles/m, φ in m²/(cycle/m) (K in m²·(cycle/m)^(n−1)).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PowerLawFit {
    pub k: f64,
    pub n: f64,
    /// The fitted band [1/λ_high, 1/λ_low], cycles/m.
    pub nu_band_cycles_per_m: [f64; 2],
    /// Bins used.
    pub points: usize,
    /// Weighted coefficient of determination of ln φ on ln ν.
    pub r_squared: f64,
}

impl PowerLawFit {
    /// K ν^(−n), m²/(cycle/m).
    pub fn psd_m2_per_cycle_per_m(&self, nu_cycles_per_m: f64) -> f64 {
        self.k * nu_cycles_per_m.powf(-self.n)
    }
}

/// Checks a fit band of wavelengths [low, high], m.
pub(super) fn check_fit_band(band: [f64; 2]) -> Result<(), ProfileError> {
    let [lo, hi] = band;
    if lo.is_finite() && hi.is_finite() && lo > 0.0 && lo < hi {
        Ok(())
    } else {
        Err(ProfileError::new(format!(
            "fit_band must be two wavelengths in m with 0 < low < high, got [{lo}, {hi}]"
        )))
    }
}

/// Whether ν is the Nyquist bin (half a bin wide, it holds φ/2): left out of fits and peaks.
pub(super) fn is_nyquist(psd: &SpatialPsd, nu: f64) -> bool {
    psd.segment_points.is_multiple_of(2) && (nu * 2.0 * psd.spacing_m - 1.0).abs() < 1e-9
}

/// Fits φ = K ν^(−n) over the bins whose wavelength 1/ν is in `wavelength_band_m` (m,
/// inclusive; the Nyquist bin and bins with φ ≤ 0 left out).
///
/// Weighted least squares of ln φ on ln ν with weights ∝ Δ ln ν = 1/ν per (linearly spaced)
/// bin, so that each decade counts the same instead of the many short-wavelength bins
/// dominating. Each ln φ̂_k is biased by E[ln(χ²_ν/ν)] = ψ(ν/2) − ln(ν/2) (ψ the digamma
/// function, ν = dof); it is subtracted from the intercept so that ln K is unbiased.
pub fn fit_power_law(
    psd: &SpatialPsd,
    wavelength_band_m: [f64; 2],
) -> Result<PowerLawFit, ProfileError> {
    check_fit_band(wavelength_band_m)?;
    let [lo, hi] = wavelength_band_m;
    let band = [1.0 / hi, 1.0 / lo];
    let points: Vec<(f64, f64, f64)> = psd
        .nu_cycles_per_m
        .iter()
        .zip(&psd.psd_m2_per_cycle_per_m)
        .filter(|&(&v, &p)| {
            v >= band[0] && v <= band[1] && p > 0.0 && p.is_finite() && !is_nyquist(psd, v)
        })
        .map(|(&v, &p)| (v.ln(), p.ln(), 1.0 / v))
        .collect();
    if points.len() < 3 {
        let range = match (psd.nu_cycles_per_m.first(), psd.nu_cycles_per_m.last()) {
            (Some(&a), Some(&b)) => format!(
                "this spectrum resolves wavelengths from {:.3} m to {:.1} m",
                1.0 / b,
                1.0 / a
            ),
            _ => "this spectrum has no bins".to_owned(),
        };
        return Err(ProfileError::new(format!(
            "fit_band [{lo}, {hi}] m holds {} bins of the spectrum, at least 3 are needed; {range}",
            points.len()
        )));
    }
    let sw: f64 = points.iter().map(|p| p.2).sum();
    let xm = points.iter().map(|p| p.2 * p.0).sum::<f64>() / sw;
    let ym = points.iter().map(|p| p.2 * p.1).sum::<f64>() / sw;
    let sxx: f64 = points.iter().map(|p| p.2 * (p.0 - xm).powi(2)).sum();
    let sxy: f64 = points.iter().map(|p| p.2 * (p.0 - xm) * (p.1 - ym)).sum();
    let slope = sxy / sxx;
    let intercept = ym - slope * xm;
    let ss_res: f64 = points
        .iter()
        .map(|p| p.2 * (p.1 - intercept - slope * p.0).powi(2))
        .sum();
    let ss_tot: f64 = points.iter().map(|p| p.2 * (p.1 - ym).powi(2)).sum();
    let half_dof = 0.5 * psd.dof;
    let bias = digamma(half_dof) - half_dof.ln();
    Ok(PowerLawFit {
        k: (intercept - bias).exp(),
        n: -slope,
        nu_band_cycles_per_m: band,
        points: points.len(),
        r_squared: if ss_tot > 0.0 {
            1.0 - ss_res / ss_tot
        } else {
            1.0
        },
    })
}
