//! railcar: the vertical suspension of a railroad car, after Mixson & Steiner (NASA Langley,
//! 1969). A plain numerical core (no web dependency) and, on wasm32, thin binding layers: one
//! for the page, one for what it loads on demand (profile analysis, SVG export).

pub mod absorber;
#[cfg(all(target_arch = "wasm32", feature = "page"))]
pub mod bindings;
pub mod comfort;
pub mod design;
pub mod extended;
#[cfg(all(target_arch = "wasm32", feature = "extra"))]
pub mod extra;
pub mod figures;
#[cfg(all(target_arch = "wasm32", any(feature = "page", feature = "extra")))]
pub mod js;
pub mod metrics;
pub mod model;
pub mod optimise;
pub mod profile;
pub mod quadrature;
pub mod reproduce;
pub mod response;
pub mod spectra;
pub mod sweeps;
pub mod track;
pub mod units;
