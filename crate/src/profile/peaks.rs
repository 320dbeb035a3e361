//! Significant lines of a spectrum above its fitted background (rail length, joint spacing).

use super::{is_nyquist, median, PowerLawFit, SpatialPsd};
use crate::numeric::chi_square_quantile;
use serde::{Deserialize, Serialize};

/// A significant line of the spectrum (rail length, joint spacing).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpectralPeak {
    /// 1/ν of the interpolated peak, m.
    pub wavelength_m: f64,
    /// The interpolated peak's ν, cycles/m.
    pub nu_cycles_per_m: f64,
    /// The estimate at the peak's bin, m²/(cycle/m).
    pub psd_m2_per_cycle_per_m: f64,
    /// That estimate over the local background at the bin.
    pub ratio_to_background: f64,
}

/// Half-width of the running median that estimates a spectrum's smooth background, as a
/// factor in ν (a sixth of a decade each side): wide against one line (a few bins), narrow
/// against the bends of a track spectrum (the FRA knee spans about a decade).
const BACKGROUND_HALF_WIDTH: f64 = 1.467_799_267_622_069; // 10^(1/6)

/// Probability that any bin of a featureless spectrum inside the band is taken for a peak.
pub const PEAK_FALSE_ALARM: f64 = 0.05;

/// Lines standing above a spectrum's smooth background: spectral peaks at fixed wavelengths
/// (rail length, joint spacing; the paper found peaks at 40, 20 and 14 ft).
///
/// The background at each bin is the running median of the estimate over ν/w … ν·w
/// ([`BACKGROUND_HALF_WIDTH`]), divided by the median of χ²_ν/ν so that it estimates the mean;
/// it follows a curved spectrum (which a single K ν^(−n) fit does not) and ignores a narrow
/// line. A local maximum inside the fit's band is a peak when it exceeds the background by
/// the factor that a χ²_ν/ν bin exceeds with probability [`PEAK_FALSE_ALARM`]/M, M the bins in
/// the band (a Bonferroni bound: a featureless spectrum shows no peak at all with probability
/// ≥ 95 %). Strongest ratio first, at most `max_peaks`. A peak needs both neighbouring bins
/// (contiguous, which excludes the edges of chord-trusted bands); its ν is refined by the
/// vertex of the parabola through ln φ at the three bins, ν = ν_i + Δν (a − c) / (2 (a − 2b + c)).
pub fn spectral_peaks(psd: &SpatialPsd, fit: &PowerLawFit, max_peaks: usize) -> Vec<SpectralPeak> {
    let nu = &psd.nu_cycles_per_m;
    let phi = &psd.psd_m2_per_cycle_per_m;
    let [band_lo, band_hi] = fit.nu_band_cycles_per_m;
    let in_band = |v: f64| v >= band_lo && v <= band_hi;
    let bins = nu.iter().filter(|&&v| in_band(v)).count().max(1);
    let threshold = psd.dof / chi_square_quantile(PEAK_FALSE_ALARM / bins as f64, psd.dof);
    let median_of_chi2 = chi_square_quantile(0.5, psd.dof) / psd.dof;
    let (mut lo, mut hi) = (0, 0);
    let mut window: Vec<f64> = Vec::new();
    let mut peaks = Vec::new();
    for i in 1..nu.len().saturating_sub(1) {
        let (v, p) = (&nu[i - 1..=i + 1], &phi[i - 1..=i + 1]);
        let dnu = v[1] - v[0];
        let contiguous = ((v[2] - v[1]) - dnu).abs() <= 1e-6 * dnu;
        let local_max = p[1] > p[0] && p[1] >= p[2];
        if !(local_max && contiguous && in_band(v[1])) || is_nyquist(psd, v[2]) {
            continue;
        }
        while nu[lo] < v[1] / BACKGROUND_HALF_WIDTH {
            lo += 1;
        }
        while hi < nu.len() && nu[hi] <= v[1] * BACKGROUND_HALF_WIDTH {
            hi += 1;
        }
        window.clear();
        window.extend_from_slice(&phi[lo..hi]);
        let background = median(&mut window).unwrap_or(p[1]) / median_of_chi2;
        let ratio = p[1] / background;
        if ratio.is_nan() || ratio <= threshold {
            continue;
        }
        let (a, b, c) = (p[0].ln(), p[1].ln(), p[2].ln());
        let delta = 0.5 * (a - c) / (a - 2.0 * b + c);
        let delta = if delta.is_finite() {
            delta.clamp(-0.5, 0.5)
        } else {
            0.0
        };
        let nu_peak = v[1] + delta * dnu;
        peaks.push(SpectralPeak {
            wavelength_m: 1.0 / nu_peak,
            nu_cycles_per_m: nu_peak,
            psd_m2_per_cycle_per_m: p[1],
            ratio_to_background: ratio,
        });
    }
    peaks.sort_by(|a, b| b.ratio_to_background.total_cmp(&a.ratio_to_background));
    peaks.truncate(max_peaks);
    peaks
}
