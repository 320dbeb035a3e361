//! The paper's cyclic optimisation: one parameter at a time, cycling until they settle
//! (docs/model.md §11.2).

use crate::car::{CarParameters, Parameter};
use crate::design::{Bounds, CarModel, Objective};
use crate::error::InputError;
use serde::{Deserialize, Serialize};

/// One one-parameter search of the cyclic procedure.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Step {
    /// 1-based cycle number.
    pub cycle: usize,
    pub parameter: Parameter,
    /// The parameter's value before and after the search.
    pub from: f64,
    pub to: f64,
    /// The objective after the search (`None` if unbounded).
    pub objective: Option<f64>,
    pub flat_range: [f64; 2],
}

/// The outcome of [`cyclic_optimise`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CyclicResult {
    pub objective: Objective,
    pub start: CarParameters,
    pub optimum: CarParameters,
    /// The objective at the optimum (`None` if unbounded).
    pub value: Option<f64>,
    pub history: Vec<Step>,
    /// True when a whole cycle moved no parameter by more than the tolerance.
    pub converged: bool,
    /// Varied parameters that end on a bound (see [`Bounds::at_bound`]).
    pub at_bound: Vec<Parameter>,
}

/// Tolerance on a parameter's change between cycles for [`cyclic_optimise`] to stop.
pub const CYCLE_TOL: f64 = 1e-4;

/// The paper's procedure: minimise over each of `order` in turn, the others fixed, and cycle
/// until no parameter moves by more than [`CYCLE_TOL`] or `max_cycles` cycles have run.
pub fn cyclic_optimise(
    objective: &Objective,
    start: &CarParameters,
    order: &[Parameter],
    bounds: &Bounds,
    max_cycles: usize,
) -> Result<CyclicResult, InputError> {
    cyclic_optimise_on(
        &CarModel::Paper,
        objective,
        start,
        order,
        bounds,
        max_cycles,
    )
}

/// [`cyclic_optimise`] of the car in `model` (the paper's or the extended car).
pub fn cyclic_optimise_on(
    model: &CarModel,
    objective: &Objective,
    start: &CarParameters,
    order: &[Parameter],
    bounds: &Bounds,
    max_cycles: usize,
) -> Result<CyclicResult, InputError> {
    model.validate_car(start)?;
    objective.validate_on(model, start)?;
    bounds.validate()?;
    let mut p = *start;
    let mut history = Vec::new();
    let mut converged = false;
    let mut value = objective.evaluate_on(model, &p);
    for cycle in 1..=max_cycles.max(1) {
        let mut moved = 0.0f64;
        for &parameter in order {
            let range = bounds.of(parameter).ok_or_else(|| {
                InputError::new(
                    parameter.key(),
                    "only fg, ng and ns can be optimised".to_string(),
                )
            })?;
            let from = parameter.get(&p);
            let m = objective.minimise_over_on(model, &p, parameter, range);
            let keep = m.value.is_none_or(|v| v >= value) && value.is_finite();
            let to = if keep { from } else { m.x };
            p = parameter.with(&p, to);
            value = if keep {
                value
            } else {
                m.value.unwrap_or(f64::INFINITY)
            };
            moved = moved.max((to - from).abs());
            history.push(Step {
                cycle,
                parameter,
                from,
                to,
                objective: value.is_finite().then_some(value),
                flat_range: m.flat_range,
            });
        }
        if moved <= CYCLE_TOL {
            converged = true;
            break;
        }
    }
    Ok(CyclicResult {
        objective: objective.clone(),
        start: *start,
        optimum: p,
        value: value.is_finite().then_some(value),
        history,
        converged,
        at_bound: bounds.at_bound(&p, order),
    })
}
