//! The paper's studies: sweeps of one parameter, the figures' data, and the reproduction of
//! its published optima.

mod extended;
mod figure_data;
mod reproduce;
mod sweeps;

pub use extended::*;
pub use figure_data::*;
pub use reproduce::*;
pub use sweeps::*;
