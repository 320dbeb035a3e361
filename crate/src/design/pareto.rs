//! The centre-versus-end compromise as a Pareto front: the designs no other design beats at both
//! the car centre and the car end, by the augmented Chebyshev scalarisation, with the paper's own
//! choices of n_s beside it (docs/model.md §11.4).

use super::joint::{design_space, multi_start, FRONT_X_TOL, NM_EVALS_PER_DIM, NM_STEP};
use super::joint::{Progress, SPREAD_STARTS};
use crate::car::{CarParameters, Location, Parameter};
use crate::design::{Bounds, CarModel, Objective};
use crate::error::InputError;
use crate::numeric::{lin_space, nelder_mead, NM_RESTARTS};
use serde::{Deserialize, Serialize};

/// One design of the centre-versus-end compromise and its two criterion values.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FrontPoint {
    pub car: CarParameters,
    pub centre: f64,
    pub end: f64,
}

impl FrontPoint {
    /// The design `car` of `model` at the centre and the end. The paper's car is symmetric
    /// (its end is x = 0); on the extended car "the end" is the worse of the front end and the
    /// rear end, max(J(0), J(L)), since pitch and the delay make them differ.
    pub fn of(model: &CarModel, objective: &Objective, car: CarParameters) -> FrontPoint {
        let v = match model {
            CarModel::Paper => model.values(
                objective.criterion,
                &car,
                &objective.input,
                objective.band,
                &[Location::Centre, Location::End],
            ),
            CarModel::Extended(_) => {
                let v = model.values(
                    objective.criterion,
                    &car,
                    &objective.input,
                    objective.band,
                    &[Location::Centre, Location::End, CarModel::rear_end(&car)],
                );
                vec![v[0], v[1].max(v[2])]
            }
        };
        FrontPoint {
            car,
            centre: v[0],
            end: v[1],
        }
    }

    /// True when `self` is at least as good on both and better on one (beyond `rel`).
    pub fn dominates(&self, other: &FrontPoint, rel: f64) -> bool {
        let le = |a: f64, b: f64| a <= b + rel * b.abs();
        let lt = |a: f64, b: f64| a < b - rel * b.abs();
        le(self.centre, other.centre)
            && le(self.end, other.end)
            && (lt(self.centre, other.centre) || lt(self.end, other.end))
    }
}

/// The paper's car dampings for the centre, the compromise and the end (sine input, f_g =
/// 4.65 Hz, n_g = 0.18): n_s = 0.114, 0.085, 0.057.
pub const PAPER_CHOICES_NS: [f64; 3] = [0.114, 0.085, 0.057];

/// The centre-versus-end Pareto front of one criterion.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ParetoFront {
    pub objective: Objective,
    pub free: Vec<Parameter>,
    pub bounds: Bounds,
    /// Mutually non-dominated designs, from the centre's optimum to the end's.
    pub points: Vec<FrontPoint>,
    /// The paper's three choices of n_s (at f_g = 4.65 Hz, n_g = 0.18 on the same car).
    pub paper_choices: Vec<FrontPoint>,
    /// The paper's own compromise: that car with n_s from 0.045 to 0.135.
    pub paper_curve: Vec<FrontPoint>,
    /// The car the search started from.
    pub current: FrontPoint,
}

/// Relative margin below which two criterion values count as equal for dominance.
pub const DOMINANCE_TOL: f64 = 1e-6;
/// Weight of the sum in the augmented Chebyshev scalarisation (it breaks ties on flat ground,
/// so that each point is Pareto-optimal, not only weakly).
const CHEBYSHEV_RHO: f64 = 1e-3;

/// The front of `objective.criterion` between the car centre and the car end over the `free`
/// parameters: the two single-location optima (each by [`joint_optimise`]'s multi-start search,
/// ties broken towards the other location), then `points − 2` designs between them, each the
/// minimiser of the augmented Chebyshev scalarisation max(w ĵ_c, (1−w) ĵ_e) + ρ(ĵ_c + ĵ_e) of
/// the normalised values (Steuer & Choo 1983; it reaches non-convex parts of a front, which a
/// weighted sum cannot), warm-started from its neighbour. Dominated designs are dropped.
pub fn pareto_front(
    objective: &Objective,
    start: &CarParameters,
    free: &[Parameter],
    bounds: &Bounds,
    points: usize,
    progress: Progress,
) -> Result<ParetoFront, InputError> {
    pareto_front_on(
        &CarModel::Paper,
        objective,
        start,
        free,
        bounds,
        points,
        progress,
    )
}

/// [`pareto_front`] of the car in `model` (the paper's or the extended car; see
/// [`FrontPoint::of`] for the extended car's end).
pub fn pareto_front_on(
    model: &CarModel,
    objective: &Objective,
    start: &CarParameters,
    free: &[Parameter],
    bounds: &Bounds,
    points: usize,
    progress: Progress,
) -> Result<ParetoFront, InputError> {
    if !(3..=101).contains(&points) {
        return Err(InputError::new(
            "points",
            format!("a front needs 3–101 points, got {points}"),
        ));
    }
    let space = design_space(model, &objective.at(Location::Centre), start, free, bounds)?;
    let budget = NM_EVALS_PER_DIM * free.len() * (NM_RESTARTS + 1);
    let steps = points + 2 * (SPREAD_STARTS + 1);
    let mut done = 0;
    let mut tick = |progress: &mut dyn FnMut(f64)| {
        done += 1;
        progress(done as f64 / steps as f64);
    };
    let value = |u: &[f64]| FrontPoint::of(model, objective, space.car(u));
    // The two ends: each location's optimum, ties broken by a little of the other's value.
    let mut starts = vec![space.unit(start)];
    starts.extend(space.spread_starts(SPREAD_STARTS));
    let mut anchor = |centre: bool, progress: &mut dyn FnMut(f64)| {
        let mut f = |u: &[f64]| {
            let p = value(u);
            let (own, other) = if centre {
                (p.centre, p.end)
            } else {
                (p.end, p.centre)
            };
            own + CHEBYSHEV_RHO * other
        };
        multi_start(&mut f, &starts, budget, |_, _, _| tick(progress)).0
    };
    let u_centre = anchor(true, progress);
    let u_end = anchor(false, progress);
    let (c_opt, e_opt) = (value(&u_centre), value(&u_end));
    let ideal = [c_opt.centre, e_opt.end];
    let scale = [
        (e_opt.centre - ideal[0]).abs().max(1e-12 * ideal[0].abs()),
        (c_opt.end - ideal[1]).abs().max(1e-12 * ideal[1].abs()),
    ];
    let mut front = vec![c_opt];
    let mut u = u_centre.clone();
    for k in 1..points - 1 {
        let w = 1.0 - k as f64 / (points - 1) as f64;
        let mut f = |u: &[f64]| {
            let p = value(u);
            let jc = (p.centre - ideal[0]) / scale[0];
            let je = (p.end - ideal[1]) / scale[1];
            (w * jc).max((1.0 - w) * je) + CHEBYSHEV_RHO * (jc + je)
        };
        // Warm start from the neighbour or from the straight line between the two ends,
        // whichever is lower.
        let line: Vec<f64> = u_centre
            .iter()
            .zip(&u_end)
            .map(|(a, b)| a + (1.0 - w) * (b - a))
            .collect();
        let start = if f(&line) < f(&u) { line } else { u };
        u = nelder_mead(&mut f, &start, NM_STEP / 2.0, FRONT_X_TOL, budget).0;
        front.push(value(&u));
        tick(progress);
    }
    front.push(e_opt);
    let mut kept: Vec<FrontPoint> = front
        .iter()
        .filter(|p| !front.iter().any(|q| q.dominates(p, DOMINANCE_TOL)))
        .copied()
        .collect();
    // A front with no conflict (one design best at both) is that one design.
    kept.dedup_by(|a, b| {
        let same = |x: f64, y: f64| (x - y).abs() <= DOMINANCE_TOL * y.abs();
        same(a.centre, b.centre) && same(a.end, b.end)
    });
    let paper_car = |ns: f64| {
        let car = CarParameters {
            fg_hz: 4.65,
            ng: 0.18,
            ns,
            ..*start
        };
        FrontPoint::of(model, objective, car)
    };
    progress(1.0);
    Ok(ParetoFront {
        objective: objective.clone(),
        free: free.to_vec(),
        bounds: *bounds,
        points: kept,
        paper_choices: PAPER_CHOICES_NS.map(paper_car).to_vec(),
        paper_curve: lin_space(0.045, 0.135, 31)
            .into_iter()
            .map(paper_car)
            .collect(),
        current: FrontPoint::of(model, objective, *start),
    })
}
