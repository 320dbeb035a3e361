//! What the track does to the car: a sine or a random input, the paper's power-law spectrum,
//! the FRA and ERRI track library, and spectra measured on a real line.

mod input;
mod measured;
mod power_law;
mod track;

pub use input::*;
pub use measured::*;
pub use power_law::*;
pub use track::*;
