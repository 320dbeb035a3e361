//! A ride in the time domain (issue 13): the car (the paper's 3-DOF model or the extended car)
//! run at a speed over a track profile, integrated by the exact discretisation of its linear
//! state-space model with a first-order hold on the track input (docs/model.md §15).
//!
//! * [`SimCar`] (model): the car as M q̈ + C q̇ + K q = K_in s + C_in ṡ, one input s_k per axle,
//!   axle k reading the profile d_k behind the leading axle; its output rows (front end, centre,
//!   rear end, any x, transformer).
//! * [`Discretisation`] (discretise): x_{j+1} = Φ x_j + P s_j + Q s_{j+1}, exact for an input
//!   linear between the samples, from one matrix exponential per run.
//! * [`RideProfile`] (profile): a sampled profile (synthetic from a library spectrum, or a
//!   measured CSV), a discrete defect (dipped joint, cosine dip, step) or a sine.
//! * [`simulate`] (ride): the history at every output: displacement, ft, and acceleration, g.
//! * [`RideFrames`] (frames): the car's coordinates recorded for an animation, at most 60
//!   frames per simulated second, and the track under it ([`simulate_with_frames`]).
//! * [`plan_ride`] (plan): a ride's profile, duration and step from what it runs over (a
//!   synthetic profile, a measured one, a defect), for the CLI and the page alike.

mod discretise;
mod frames;
mod model;
mod plan;
mod profile;
mod ride;

pub use discretise::*;
pub use frames::*;
pub use model::*;
pub use plan::*;
pub use profile::*;
pub use ride::*;
