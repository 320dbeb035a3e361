//! Choosing the suspension: the objective and bounds, the paper's cyclic search, and the joint
//! search, Pareto front and sensitivity beyond it.

mod cyclic;
mod objective;
mod search;

pub use cyclic::*;
pub use objective::*;
pub use search::*;
