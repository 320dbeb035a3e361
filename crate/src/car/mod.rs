//! The car: its parameters and equations of motion (the paper's Fig. 2 and Appendix B), its
//! steady-state response, and the tuned-absorber view of the transformer.

mod absorber;
pub mod extended;
mod model;
mod response;

pub use absorber::*;
pub use model::*;
pub use response::*;
