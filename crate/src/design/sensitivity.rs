//! The sensitivity of every criterion to a ±10 % change of each parameter at an optimum (the
//! question the paper ends on; docs/model.md §11.5).

use crate::car::{CarParameters, Parameter};
use crate::design::{Bands, CarModel, Criterion, Objective};
use serde::{Deserialize, Serialize};

/// The relative change of a parameter in [`sensitivity`] (the paper's question: ±10 %).
pub const SENSITIVITY_STEP: f64 = 0.1;

/// Each criterion at a design and after a relative change of one parameter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sensitivity {
    pub at: CarParameters,
    /// The criteria that apply to the objective's input, in the order of every value list.
    pub criteria: Vec<Criterion>,
    /// Each criterion at `at`, over the objective's location or seats.
    pub base: Vec<f64>,
    pub rows: Vec<SensitivityRow>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SensitivityRow {
    pub parameter: Parameter,
    /// The relative change of the parameter (−0.1 or +0.1).
    pub change: f64,
    /// The relative change of each criterion, (J − J₀)/J₀; `None` if unbounded, or when the
    /// parameter is 0 (a relative change of 0 changes nothing).
    pub relative: Vec<Option<f64>>,
}

/// How much each criterion (at the objective's location or seats, each over its band in
/// `bands`) changes for a relative change of ± `step` of each of `parameters` at the design `at`.
pub fn sensitivity(
    objective: &Objective,
    bands: &Bands,
    at: &CarParameters,
    parameters: &[Parameter],
    step: f64,
) -> Sensitivity {
    sensitivity_on(&CarModel::Paper, objective, bands, at, parameters, step)
}

/// [`sensitivity`] of the car in `model` (the paper's or the extended car).
pub fn sensitivity_on(
    model: &CarModel,
    objective: &Objective,
    bands: &Bands,
    at: &CarParameters,
    parameters: &[Parameter],
    step: f64,
) -> Sensitivity {
    let criteria: Vec<Criterion> = Criterion::ALL
        .into_iter()
        .filter(|c| c.check_input(&objective.input).is_ok())
        .collect();
    let values = |p: &CarParameters| -> Vec<f64> {
        criteria
            .iter()
            .map(|&criterion| {
                Objective {
                    criterion,
                    band: bands.of(criterion),
                    ..objective.clone()
                }
                .evaluate_on(model, p)
            })
            .collect()
    };
    let base = values(at);
    let rows = parameters
        .iter()
        .flat_map(|&parameter| [-step, step].map(|change| (parameter, change)))
        .map(|(parameter, change)| {
            let x = parameter.get(at);
            let p = parameter.with(at, x * (1.0 + change));
            let relative = values(&p)
                .iter()
                .zip(&base)
                .map(|(v, b)| {
                    let r = (v - b) / b;
                    (r.is_finite() && x != 0.0).then_some(r)
                })
                .collect();
            SensitivityRow {
                parameter,
                change,
                relative,
            }
        })
        .collect();
    Sensitivity {
        at: *at,
        criteria,
        base,
        rows,
    }
}
