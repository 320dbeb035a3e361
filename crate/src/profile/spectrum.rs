//! A profile's analysis as a track input spectrum.

use crate::excitation::{MeasuredSpectrum, SMOOTHING_PER_DECADE};
use crate::profile::{averaged_dof, ProfileAnalysis};

impl MeasuredSpectrum {
    /// The input spectrum of a profile's analysis: its chord-corrected spectrum when there is
    /// one, else Welch's, smoothed at [`SMOOTHING_PER_DECADE`], continued beyond its ends with
    /// the fitted slope (the analysis refuses a slope outside 0 ≤ n < 4).
    pub fn from_analysis(a: &ProfileAnalysis) -> MeasuredSpectrum {
        let psd = a.corrected.as_ref().map_or(&a.psd, |c| &c.psd);
        MeasuredSpectrum {
            k: a.fit.k,
            peaks: a
                .peaks
                .iter()
                .map(|p| [p.nu_cycles_per_m, p.psd_m2_per_cycle_per_m])
                .collect(),
            ..MeasuredSpectrum::smoothed(
                &psd.nu_cycles_per_m,
                &psd.psd_m2_per_cycle_per_m,
                |m| averaged_dof(psd, m),
                a.fit.n,
                SMOOTHING_PER_DECADE,
            )
        }
    }
}
