//! Design optimisation beyond the paper's one-at-a-time search: f_g, n_g and n_s minimised
//! jointly (Nelder–Mead with restarts from several starts), the centre-versus-end compromise as
//! a Pareto front, and the sensitivity of every criterion to a ±10 % change of each parameter
//! at an optimum (the question the paper ends on).

use crate::car::{CarParameters, Location, Parameter};

use crate::car::Response;
use crate::design::{cyclic_optimise, Bands, Bounds, Criterion, CyclicResult, Objective};
use crate::error::InputError;
use crate::numeric::{lin_space, nelder_mead, NM_RESTARTS};
use serde::{Deserialize, Serialize};

/// Stopping rule of one Nelder–Mead run, in the unit box: simplex diameter (for an optimum, and
/// for a point of a front, which is drawn, not reported to many digits); the relative spread is
/// [`crate::numeric::nelder_mead`]'s own.
const NM_X_TOL: f64 = 1e-6;
const FRONT_X_TOL: f64 = 1e-4;
/// Evaluations of one Nelder–Mead run at most, per free parameter.
const NM_EVALS_PER_DIM: usize = 150;
/// First simplex edge, as a fraction of each parameter's range.
const NM_STEP: f64 = 0.12;

/// Nelder–Mead from each of `starts` (in the unit box); `after(start, end, value)` hears each
/// run. Returns the lowest end and its value.
fn multi_start(
    f: &mut dyn FnMut(&[f64]) -> f64,
    starts: &[Vec<f64>],
    budget: usize,
    mut after: impl FnMut(&[f64], &[f64], f64),
) -> (Vec<f64>, f64) {
    let mut best = (starts[0].clone(), f64::INFINITY);
    for u0 in starts {
        let (u, v) = nelder_mead(f, u0, NM_STEP, NM_X_TOL, budget);
        after(u0, &u, v);
        if v < best.1 {
            best = (u, v);
        }
    }
    best
}

/// The free parameters of a design search and their ranges: maps the unit box to a car.
#[derive(Clone, Debug, PartialEq)]
struct DesignSpace {
    base: CarParameters,
    free: Vec<(Parameter, [f64; 2])>,
}

impl DesignSpace {
    fn new(base: &CarParameters, free: &[Parameter], bounds: &Bounds) -> Result<Self, InputError> {
        bounds.validate()?;
        if free.is_empty() {
            return Err(InputError::new(
                "free",
                "choose at least one of fg, ng, ns to optimise",
            ));
        }
        let mut out = Vec::new();
        for &p in free {
            let range = bounds.of(p).ok_or_else(|| {
                InputError::new("free", "only fg, ng and ns can be optimised".to_string())
            })?;
            if out.iter().any(|(q, _)| *q == p) {
                return Err(InputError::new(
                    "free",
                    format!("{} is listed twice", p.key()),
                ));
            }
            out.push((p, range));
        }
        Ok(DesignSpace {
            base: *base,
            free: out,
        })
    }

    fn car(&self, u: &[f64]) -> CarParameters {
        self.free
            .iter()
            .zip(u)
            .fold(self.base, |p, ((q, [lo, hi]), t)| {
                q.with(&p, lo + (hi - lo) * t)
            })
    }

    fn unit(&self, p: &CarParameters) -> Vec<f64> {
        self.free
            .iter()
            .map(|(q, [lo, hi])| ((q.get(p) - lo) / (hi - lo)).clamp(0.0, 1.0))
            .collect()
    }

    /// Deterministic, well-spread starts: the box centre and Halton points (bases 2, 3, 5).
    fn spread_starts(&self, count: usize) -> Vec<Vec<f64>> {
        let halton = |mut i: usize, b: usize| {
            let (mut f, mut r) = (1.0, 0.0);
            while i > 0 {
                f /= b as f64;
                r += f * (i % b) as f64;
                i /= b;
            }
            r
        };
        let d = self.free.len();
        std::iter::once(vec![0.5; d])
            .chain((1..count).map(|k| (0..d).map(|j| halton(k, [2, 3, 5][j])).collect()))
            .collect()
    }
}

/// Checks a design request: the car, the objective for it, the free parameters (fg, ng, ns, each
/// once) and their bounds; an error names the field.
pub fn validate_request(
    objective: &Objective,
    start: &CarParameters,
    free: &[Parameter],
    bounds: &Bounds,
) -> Result<(), InputError> {
    design_space(objective, start, free, bounds).map(|_| ())
}

/// The design space of a request, once it is checked.
fn design_space(
    objective: &Objective,
    start: &CarParameters,
    free: &[Parameter],
    bounds: &Bounds,
) -> Result<DesignSpace, InputError> {
    start.validate()?;
    objective.validate(start)?;
    DesignSpace::new(start, free, bounds)
}

/// Starts of the joint search besides the cyclic optimum and the current design.
const SPREAD_STARTS: usize = 4;
/// Cycles of the cyclic search the joint one is compared with.
pub const CYCLES: usize = 10;

/// Reports progress (0–1) of a long computation.
pub type Progress<'a> = &'a mut dyn FnMut(f64);

/// One start of the joint search and where it ended.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct JointStart {
    pub from: CarParameters,
    pub to: CarParameters,
    pub value: Option<f64>,
}

/// The joint optimum beside the paper's cyclic one on the same objective.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct JointResult {
    pub objective: Objective,
    pub free: Vec<Parameter>,
    pub bounds: Bounds,
    pub cyclic: CyclicResult,
    pub optimum: CarParameters,
    pub value: Option<f64>,
    /// How much lower the joint optimum is than the cyclic one, relative: (J_c − J_j)/J_c ≥ 0.
    pub improvement: f64,
    pub starts: Vec<JointStart>,
    /// Free parameters that end on a bound (the optimum may lie beyond it).
    pub at_bound: Vec<Parameter>,
    pub evaluations: usize,
}

/// Minimises `objective` over the `free` parameters of `start` within `bounds`, jointly: the
/// paper's cyclic search first (in the order of `free`), then Nelder–Mead with restarts from
/// its result, from `start` and from spread points of the box; the best wins, so the joint
/// optimum is never worse than the cyclic one.
pub fn joint_optimise(
    objective: &Objective,
    start: &CarParameters,
    free: &[Parameter],
    bounds: &Bounds,
    progress: Progress,
) -> Result<JointResult, InputError> {
    let space = design_space(objective, start, free, bounds)?;
    let cyclic = cyclic_optimise(objective, start, free, bounds, CYCLES)?;
    let cyclic_value = cyclic.value.unwrap_or(f64::INFINITY);
    let mut starts_u = vec![space.unit(&cyclic.optimum), space.unit(start)];
    starts_u.extend(space.spread_starts(SPREAD_STARTS));
    let budget = NM_EVALS_PER_DIM * free.len() * (NM_RESTARTS + 1);
    let total = starts_u.len();
    let mut evaluations = 0;
    let mut starts = Vec::new();
    progress(1.0 / (total + 1) as f64);
    let mut f = |u: &[f64]| {
        evaluations += 1;
        objective.evaluate(&space.car(u))
    };
    let (u, v) = multi_start(&mut f, &starts_u, budget, |u0, u, v| {
        starts.push(JointStart {
            from: space.car(u0),
            to: space.car(u),
            value: v.is_finite().then_some(v),
        });
        progress((starts.len() + 1) as f64 / (total + 1) as f64);
    });
    // The cyclic optimum unless a search went lower (its round trip through the box may not).
    let (best, best_value) = if v < cyclic_value {
        (space.car(&u), v)
    } else {
        (cyclic.optimum, cyclic_value)
    };
    let improvement = if cyclic_value.is_finite() && best_value.is_finite() {
        ((cyclic_value - best_value) / cyclic_value.abs().max(f64::MIN_POSITIVE)).max(0.0)
    } else {
        0.0
    };
    Ok(JointResult {
        objective: objective.clone(),
        free: free.to_vec(),
        bounds: *bounds,
        at_bound: bounds.at_bound(&best, free),
        cyclic,
        optimum: best,
        value: best_value.is_finite().then_some(best_value),
        improvement,
        starts,
        evaluations,
    })
}

/// One design of the centre-versus-end compromise and its two criterion values.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FrontPoint {
    pub car: CarParameters,
    pub centre: f64,
    pub end: f64,
}

impl FrontPoint {
    fn of(objective: &Objective, car: CarParameters) -> FrontPoint {
        let v = objective.criterion.values(
            &Response::new(&car),
            &objective.input,
            objective.band,
            &[Location::Centre, Location::End],
        );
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
    if !(3..=101).contains(&points) {
        return Err(InputError::new(
            "points",
            format!("a front needs 3–101 points, got {points}"),
        ));
    }
    let space = design_space(&objective.at(Location::Centre), start, free, bounds)?;
    let budget = NM_EVALS_PER_DIM * free.len() * (NM_RESTARTS + 1);
    let steps = points + 2 * (SPREAD_STARTS + 1);
    let mut done = 0;
    let mut tick = |progress: &mut dyn FnMut(f64)| {
        done += 1;
        progress(done as f64 / steps as f64);
    };
    let value = |u: &[f64]| FrontPoint::of(objective, space.car(u));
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
        FrontPoint::of(objective, car)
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
        current: FrontPoint::of(objective, *start),
    })
}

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
                .evaluate(p)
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
