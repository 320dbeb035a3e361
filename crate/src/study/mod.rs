//! The paper's studies: sweeps of one parameter, the figures' data, and the reproduction of
//! its published optima.

mod reproduce;
mod sweeps;

pub use reproduce::*;
pub use sweeps::*;
