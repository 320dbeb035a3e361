//! The paper's random input: the power-law displacement spectral density φ(f) = K f^(−n)
//! (docs/model.md §7.1).

use crate::error::{check_range, InputError};
use serde::{Deserialize, Serialize};

/// φ(f) = K f^(−n): f in Hz, φ in ft²/Hz, K in ft²·Hz^(n−1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PowerLawSpectrum {
    /// Roughness level K, ft²·Hz^(n−1).
    pub k: f64,
    /// Slope n.
    pub n: f64,
}

/// Largest slope accepted for a random input: above 4 the output spectral density of an
/// acceleration (∝ f⁴ φ at low frequency) is unbounded at 0 Hz.
pub const MAX_RANDOM_SLOPE: f64 = 4.0;

impl PowerLawSpectrum {
    /// The paper's "high estimate", n = 2.07 (Fig. 8), with K = 1.
    pub const HIGH: PowerLawSpectrum = PowerLawSpectrum { k: 1.0, n: 2.07 };
    /// The paper's "middle estimate", n = 2.64 (Fig. 8), with K = 1.
    pub const MIDDLE: PowerLawSpectrum = PowerLawSpectrum { k: 1.0, n: 2.64 };

    /// A slope-`n` spectrum with K = 1, validated as a random input.
    pub fn with_slope(n: f64) -> Result<PowerLawSpectrum, InputError> {
        let s = PowerLawSpectrum { k: 1.0, n };
        s.validate()?;
        Ok(s)
    }

    pub fn validate(&self) -> Result<(), InputError> {
        check_range(
            "k",
            "roughness level K (ft²·Hz^(n−1))",
            self.k,
            0.0,
            false,
            1.0e6,
        )?;
        if !(self.n.is_finite() && self.n >= 0.0 && self.n < MAX_RANDOM_SLOPE) {
            return Err(InputError::new(
                "n",
                format!(
                    "spectrum slope n must be a number with 0 ≤ n < {MAX_RANDOM_SLOPE} \
                     (the output acceleration spectrum is unbounded at 0 Hz beyond), got {}",
                    self.n
                ),
            ));
        }
        Ok(())
    }

    /// Displacement spectral density φ(f) = K f^(−n), ft²/Hz. Written as K exp(−n ln f): in wasm
    /// that is a fifth faster than `powf` for the whole figure set, the same to 1e-15.
    pub fn psd_ft2_per_hz(&self, f_hz: f64) -> f64 {
        self.k * (-self.n * f_hz.ln()).exp()
    }
}

/// Figure 7: K ν^(−n) against spatial frequency ν (cycles/ft) for a family of slopes, every
/// curve through the same value at ν_ref so that only the slope differs.
pub fn roughness_family(
    slopes: &[f64],
    nu_cycles_per_ft: &[f64],
    nu_ref: f64,
    psd_ref_ft2_per_cycle_per_ft: f64,
) -> Vec<Vec<f64>> {
    slopes
        .iter()
        .map(|&n| {
            nu_cycles_per_ft
                .iter()
                .map(|&nu| psd_ref_ft2_per_cycle_per_ft * (nu / nu_ref).powf(-n))
                .collect()
        })
        .collect()
}

/// Checks a spectrum slope `field` against 0 ≤ n < [`MAX_RANDOM_SLOPE`].
pub(crate) fn check_slope(field: &str, n: f64) -> Result<(), InputError> {
    if n.is_finite() && (0.0..MAX_RANDOM_SLOPE).contains(&n) {
        return Ok(());
    }
    Err(InputError::new(
        field,
        format!(
            "spectrum slope n must be a number with 0 ≤ n < {MAX_RANDOM_SLOPE} (the output \
             acceleration spectrum is unbounded at 0 Hz beyond), got {n}"
        ),
    ))
}
