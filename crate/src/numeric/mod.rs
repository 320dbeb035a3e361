//! Numerical methods with no knowledge of cars or track: grids, quadrature, one-dimensional
//! and simplex minimisation, and the special functions of statistics.

mod brent;
mod grid;
mod nelder_mead;
mod parabolic;
mod quadrature;
mod sort;
mod special;
mod trig;

pub use brent::*;
pub use grid::*;
pub use nelder_mead::*;
pub use parabolic::*;
pub use quadrature::*;
pub use sort::*;
pub use special::*;
pub use trig::sin_cos;
