//! Choosing the suspension (docs/model.md §11): the objective and bounds, the paper's cyclic
//! search, and beyond it the joint search, the centre-versus-end Pareto front and the
//! sensitivity at an optimum; each for the paper's 3-DOF car or the extended car of issue 11
//! ([`CarModel`], the `*_on` variants; the paper's path is unchanged).

mod cyclic;
mod joint;
mod model;
mod objective;
mod pareto;
mod sensitivity;

pub use cyclic::*;
pub use joint::*;
pub use model::*;
pub use objective::*;
pub use pareto::*;
pub use sensitivity::*;
