//! Measured track profiles turned into spatial spectra, and from there a track input.
//!
//! A profile is a CSV of (distance, elevation) pairs. [`analyse_profile`] runs the whole chain:
//! [`parse_profile_csv`] (csv) → [`resample_uniform`] → [`detrend_linear`] (resample) →
//! [`welch_psd`] (welch) → [`correct_chord`] (chord, when the file holds mid-chord offsets) →
//! [`fit_power_law`] (fit) → [`spectral_peaks`] (peaks); [`synthesize_profile`] (synthesis) makes
//! a profile of a given spectrum. The analysis becomes a track input in `spectrum`.
//!
//! Units inside are SI: distance and elevation in m, spatial frequency ν in cycles/m, one-sided
//! PSD φ(ν) in m²/(cycle/m), so that Σ φ_k Δν is the variance of the profile (Parseval).
//! Every error on user input is a [`ProfileError`], never a panic: this runs in wasm on user
//! files.

mod analyse;
mod chord;
mod csv;
mod fit;
mod peaks;
mod resample;
mod spectrum;
mod synthesis;
mod welch;

pub use analyse::*;
pub use chord::*;
pub use csv::*;
pub use fit::*;
pub use peaks::*;
pub use resample::*;
pub use synthesis::*;
pub use welch::*;

// The χ² quantile and the confidence level of every spectrum's band, from `numeric`.
pub use crate::numeric::{chi_square_quantile, CONFIDENCE};
