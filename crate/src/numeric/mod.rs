//! Numerical methods with no knowledge of cars or track: grids, quadrature, one-dimensional
//! and simplex minimisation, the symmetric 3×3 eigenproblem, and the special functions of
//! statistics.

mod brent;
mod eigen;
mod grid;
mod nelder_mead;
mod parabolic;
mod quadrature;
mod sort;
mod special;
mod trig;

pub use brent::*;
pub use eigen::*;
pub use grid::*;
pub use nelder_mead::*;
pub use parabolic::*;
pub use quadrature::*;
pub use sort::*;
pub use special::*;
pub use trig::sin_cos;
