//! The whole chain of a profile's analysis: [`parse_profile_csv`] → [`resample_uniform`] →
//! [`detrend_linear`] → [`welch_psd`] → [`correct_chord`] → [`fit_power_law`] →
//! [`spectral_peaks`], and its options.

use super::{
    check_fit_band, correct_chord, detrend_linear, fit_power_law, parse_profile_csv,
    resample_uniform, spectral_peaks, welch_psd, ChordCorrection, CorrectedPsd, ImportOptions,
    PowerLawFit, SpatialPsd, SpectralPeak, WelchOptions,
};
use crate::error::ProfileError;
use serde::{Deserialize, Serialize};

/// Most peaks [`analyse_profile`] reports.
pub const MAX_PEAKS: usize = 10;

/// Everything [`analyse_profile`] needs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ProfileOptions {
    pub import: ImportOptions,
    pub welch: WelchOptions,
    /// The file holds mid-chord offsets of this chord: undo it.
    pub chord: Option<ChordCorrection>,
    /// Wavelengths [low, high] of the power-law fit, m.
    pub fit_band_m: [f64; 2],
}

impl Default for ProfileOptions {
    /// ft/in, Welch's defaults, no chord, fit over 1.5 … 100 m: inside the ~1.5 … 300 m where
    /// the FRA class spectra apply, and at 100 mph (44.7 m/s) the band is 0.45 … 30 Hz, which
    /// holds the car's bounce (1 Hz), bending (5 Hz) and transformer (≈ 4.7 Hz) modes; stopping
    /// at 100 m keeps the fit off the few lowest bins of shorter records.
    fn default() -> Self {
        ProfileOptions {
            import: ImportOptions::default(),
            welch: WelchOptions::default(),
            chord: None,
            fit_band_m: [1.5, 100.0],
        }
    }
}

impl ProfileOptions {
    /// The checks that need no profile: overlap, chord and fit band.
    pub fn validate(&self) -> Result<(), ProfileError> {
        self.welch.validate()?;
        if let Some(c) = &self.chord {
            c.validate()?;
        }
        check_fit_band(self.fit_band_m)
    }
}

/// A profile's analysis, as the page reads it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ProfileAnalysis {
    /// Points read from the file.
    pub points: usize,
    /// Last minus first distance, m.
    pub length_m: f64,
    /// Spacing of the (possibly resampled) profile, m.
    pub spacing_m: f64,
    pub resampled: bool,
    /// Welch's PSD of the detrended profile (the measured one when a chord is given).
    pub psd: SpatialPsd,
    pub corrected: Option<CorrectedPsd>,
    /// Fitted on `corrected` when given, else on `psd`.
    pub fit: PowerLawFit,
    /// Peaks of the fitted spectrum, at most [`MAX_PEAKS`].
    pub peaks: Vec<SpectralPeak>,
}

/// Parses, resamples, detrends, estimates, corrects, fits and finds the peaks of a profile CSV.
pub fn analyse_profile(
    bytes: &[u8],
    opts: &ProfileOptions,
) -> Result<ProfileAnalysis, ProfileError> {
    opts.validate()?;
    let profile = parse_profile_csv(bytes, &opts.import)?;
    let mut uniform = resample_uniform(&profile)?;
    detrend_linear(&mut uniform.elevation_m);
    let psd = welch_psd(&uniform.elevation_m, uniform.spacing_m, &opts.welch)?;
    let corrected = opts
        .chord
        .as_ref()
        .map(|c| correct_chord(&psd, c))
        .transpose()?;
    let fitted = corrected.as_ref().map_or(&psd, |c| &c.psd);
    let fit = fit_power_law(fitted, opts.fit_band_m)?;
    // A track input needs 0 ≤ n < 4 (spectra::MAX_RANDOM_SLOPE); outside, say why it may be.
    if !(0.0..4.0).contains(&fit.n) {
        return Err(ProfileError::new(format!(
            "fit_band: the fitted slope n = {:.2} is outside 0 ≤ n < 4, which a track input needs \
             (mid-chord offsets not undone give n < 0; a band at the record's ends can give n ≥ 4)",
            fit.n
        )));
    }
    let peaks = spectral_peaks(fitted, &fit, MAX_PEAKS);
    let length_m = match (profile.distance_m.first(), profile.distance_m.last()) {
        (Some(a), Some(b)) => b - a,
        _ => 0.0,
    };
    Ok(ProfileAnalysis {
        points: profile.distance_m.len(),
        length_m,
        spacing_m: uniform.spacing_m,
        resampled: uniform.resampled,
        psd,
        corrected,
        fit,
        peaks,
    })
}
