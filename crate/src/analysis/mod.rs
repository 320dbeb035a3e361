//! What the response means: peaks and rms of the acceleration (the paper's criteria), and the
//! ISO 2631 and Sperling comfort measures.

mod comfort;
pub mod extended;
mod metrics;

pub use comfort::*;
pub use metrics::*;
