//! The mid-chord measurement of a track recording car and its correction: the chord's gain
//! H(ν) and the spectrum divided by H² over the bands where H is trusted.

use super::SpatialPsd;
use crate::error::ProfileError;
use crate::units::M_PER_FT;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Gain of the mid-chord measurement m(x) = y(x) − [y(x − b/2) + y(x + b/2)]/2:
/// H(ν) = 1 − cos(π ν b), zero at ν = 2j/b, 2 at ν = (2j + 1)/b.
pub fn chord_gain(nu_cycles_per_m: f64, chord_m: f64) -> f64 {
    1.0 - (PI * nu_cycles_per_m * chord_m).cos()
}

/// The mid-chord measurement to undo: chord b and the least gain still trusted.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ChordCorrection {
    /// Chord b, m (the paper's rod: 14 ft = 4.2672 m).
    pub chord_m: f64,
    /// Bins with H(ν) < min_gain (a correction 1/H² above 1/min_gain²) are not trusted.
    pub min_gain: f64,
}

impl Default for ChordCorrection {
    /// The paper's 14 ft chord, bins trusted down to a gain of 1/4 (a correction ≤ 16).
    fn default() -> Self {
        ChordCorrection {
            chord_m: 14.0 * M_PER_FT,
            min_gain: 0.25,
        }
    }
}

impl ChordCorrection {
    /// 0 < chord_m ≤ 1000 m, 0 < min_gain < 1.
    pub fn validate(&self) -> Result<(), ProfileError> {
        if !(self.chord_m > 0.0 && self.chord_m <= 1000.0) {
            return Err(ProfileError::new(format!(
                "chord_m must be a number with 0 < value ≤ 1000 (m), got {}",
                self.chord_m
            )));
        }
        if !(self.min_gain > 0.0 && self.min_gain < 1.0) {
            return Err(ProfileError::new(format!(
                "min_gain must be a number with 0 < value < 1, got {}",
                self.min_gain
            )));
        }
        Ok(())
    }
}

/// A chord-corrected spectrum: only trusted bins, and where they are.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CorrectedPsd {
    pub chord: ChordCorrection,
    /// φ_k / H(ν_k)² at the trusted bins only (the others are dropped); the other fields are
    /// those of the measured spectrum.
    pub psd: SpatialPsd,
    /// For each bin of the measured spectrum, whether H(ν_k) ≥ min_gain.
    pub trusted: Vec<bool>,
    /// The ν bands where H ≥ min_gain that hold trusted bins, clipped to the spectrum's range:
    /// with a = arccos(1 − min_gain)/π, lobe j is [(2j + a)/b, (2j + 2 − a)/b], between the
    /// zeros ν = 2j/b, the first starting at the low-ν cut a/b. Draw the corrected spectrum band
    /// by band, never across a zero. At most one band per bin.
    pub trusted_bands_cycles_per_m: Vec<[f64; 2]>,
}

/// Undoes the mid-chord measurement: φ_true = φ_measured / H(ν)², kept where H ≥ min_gain.
pub fn correct_chord(psd: &SpatialPsd, c: &ChordCorrection) -> Result<CorrectedPsd, ProfileError> {
    c.validate()?;
    let nu = &psd.nu_cycles_per_m;
    let gains: Vec<f64> = nu.iter().map(|&v| chord_gain(v, c.chord_m)).collect();
    let trusted: Vec<bool> = gains.iter().map(|&g| g >= c.min_gain).collect();
    let mut nu_cycles_per_m = Vec::new();
    let mut psd_m2_per_cycle_per_m = Vec::new();
    for (((&v, &p), &g), &t) in nu
        .iter()
        .zip(&psd.psd_m2_per_cycle_per_m)
        .zip(&gains)
        .zip(&trusted)
    {
        if t {
            nu_cycles_per_m.push(v);
            psd_m2_per_cycle_per_m.push(p / (g * g));
        }
    }
    let nu_min = nu.first().copied().unwrap_or(0.0);
    let nu_max = nu.last().copied().unwrap_or(0.0);
    let a = (1.0 - c.min_gain).acos() / PI;
    let b = c.chord_m;
    let mut trusted_bands_cycles_per_m: Vec<[f64; 2]> = Vec::new();
    let mut last_lobe = None;
    for (&v, &t) in nu.iter().zip(&trusted) {
        let lobe = (0.5 * v * b).floor();
        if !t {
            last_lobe = None;
        } else if last_lobe != Some(lobe as u64) {
            last_lobe = Some(lobe as u64);
            let lo = (2.0 * lobe + a) / b;
            let hi = (2.0 * lobe + 2.0 - a) / b;
            trusted_bands_cycles_per_m.push([lo.max(nu_min), hi.min(nu_max)]);
        }
    }
    Ok(CorrectedPsd {
        chord: *c,
        psd: SpatialPsd {
            nu_cycles_per_m,
            psd_m2_per_cycle_per_m,
            ..*psd
        },
        trusted,
        trusted_bands_cycles_per_m,
    })
}

/// Applies the mid-chord operator m_i = y_i − (y_{i−h} + y_{i+h})/2, h = b/(2Δx) samples (must
/// be a whole number); the h points at each end, which it cannot compute, are dropped.
pub fn chord_measure(y: &[f64], spacing_m: f64, chord_m: f64) -> Result<Vec<f64>, ProfileError> {
    if !(spacing_m.is_finite() && spacing_m > 0.0) {
        return Err(ProfileError::new(format!(
            "the spacing must be a positive number of metres, got {spacing_m}"
        )));
    }
    ChordCorrection {
        chord_m,
        ..ChordCorrection::default()
    }
    .validate()?;
    let half = chord_m / (2.0 * spacing_m);
    let h = half.round();
    if h < 1.0 || (half - h).abs() > 1e-6 * half {
        return Err(ProfileError::new(format!(
            "chord_m/2 must be a whole number of samples: a {chord_m} m chord at {spacing_m} m \
             spacing gives {half} samples"
        )));
    }
    if 2.0 * h >= y.len() as f64 {
        return Err(ProfileError::new(format!(
            "too few points for the chord: {} points, the chord spans {}",
            y.len(),
            2.0 * h + 1.0
        )));
    }
    let h = h as usize;
    Ok(y.windows(2 * h + 1)
        .map(|w| w[h] - 0.5 * (w[0] + w[2 * h]))
        .collect())
}
