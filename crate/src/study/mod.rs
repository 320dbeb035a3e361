//! The paper's studies: sweeps of one parameter, the figures' data, and the reproduction of
//! its published optima.

mod compare;
mod extended;
mod fast;
mod figure_data;
mod lanes;
mod reproduce;
mod ride;
mod sweeps;

pub use compare::{criteria_table, criteria_table_on, CriteriaRow, CriteriaTable, MAX_COMPARED};
pub use extended::*;
pub use fast::PointEvaluator;
pub use figure_data::*;
pub use reproduce::*;
pub use ride::*;
pub use sweeps::*;
