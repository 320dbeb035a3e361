//! The measured-profile pipeline: a CSV of (distance, elevation) to a spatial spectrum, its
//! power-law fit and peaks, and from there a track input.

mod pipeline;
mod spectrum;

pub use pipeline::*;

// The χ² quantile and the confidence level of every spectrum's band, from `numeric`.
pub use crate::numeric::{chi_square_quantile, CONFIDENCE};
