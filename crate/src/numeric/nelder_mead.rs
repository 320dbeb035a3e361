//! Nelder–Mead's simplex search in the unit box, with restarts.

use super::sort_by_f64_key;

/// Nelder–Mead's reflection, expansion, contraction and shrink coefficients (Nelder & Mead,
/// *Computer Journal* 7, 1965; the standard 1, 2, ½, ½).
const NM_REFLECT: f64 = 1.0;
const NM_EXPAND: f64 = 2.0;
const NM_CONTRACT: f64 = 0.5;
const NM_SHRINK: f64 = 0.5;

/// Stopping rule of one Nelder–Mead run on the objective: relative spread of the simplex's values.
const NM_F_TOL: f64 = 1e-10;
/// Restarts from the best point with a fresh simplex, until one gains nothing.
pub const NM_RESTARTS: usize = 4;

/// Minimises `f` over the unit box [0, 1]^d from `x0` by Nelder–Mead; every trial point is
/// clamped into the box. Restarts with a fresh simplex from the best point (which escapes a
/// simplex collapsed on a kink or a face) until a restart improves by less than the tolerance,
/// or the simplex is smaller than `x_tol`. Returns (x, f(x)); f(x) ≤ f(x0) always.
pub fn nelder_mead(
    f: &mut dyn FnMut(&[f64]) -> f64,
    x0: &[f64],
    step: f64,
    x_tol: f64,
    max_evals: usize,
) -> (Vec<f64>, f64) {
    let d = x0.len();
    let clamp = |x: Vec<f64>| -> Vec<f64> { x.into_iter().map(|v| v.clamp(0.0, 1.0)).collect() };
    let mut best = clamp(x0.to_vec());
    let mut best_f = f(&best);
    let mut evals = 1;
    for _ in 0..=NM_RESTARTS {
        // A fresh simplex: the best point and one step along each axis (inwards at a face).
        let mut simplex: Vec<(Vec<f64>, f64)> = vec![(best.clone(), best_f)];
        for i in 0..d {
            let mut x = best.clone();
            x[i] = if x[i] + step <= 1.0 {
                x[i] + step
            } else {
                x[i] - step
            };
            let fx = f(&x);
            simplex.push((x, fx));
        }
        evals += d;
        let start_f = best_f;
        while evals < max_evals {
            sort_by_f64_key(&mut simplex, |v| v.1);
            let (lo, hi) = (simplex[0].1, simplex[d].1);
            let diameter = simplex
                .iter()
                .flat_map(|(x, _)| x.iter().zip(&simplex[0].0).map(|(a, b)| (a - b).abs()))
                .fold(0.0, f64::max);
            let spread_small = hi.is_finite() && hi - lo <= NM_F_TOL * lo.abs().max(1e-300);
            if diameter <= x_tol || (spread_small && diameter <= 100.0 * x_tol) {
                break;
            }
            let centroid: Vec<f64> = (0..d)
                .map(|i| simplex[..d].iter().map(|(x, _)| x[i]).sum::<f64>() / d as f64)
                .collect();
            let along = |t: f64| -> Vec<f64> {
                clamp(
                    centroid
                        .iter()
                        .zip(&simplex[d].0)
                        .map(|(c, w)| c + t * (c - w))
                        .collect(),
                )
            };
            let xr = along(NM_REFLECT);
            let fr = f(&xr);
            evals += 1;
            if fr < simplex[0].1 {
                let xe = along(NM_EXPAND);
                let fe = f(&xe);
                evals += 1;
                simplex[d] = if fe < fr { (xe, fe) } else { (xr, fr) };
            } else if fr < simplex[d - 1].1 {
                simplex[d] = (xr, fr);
            } else {
                let (xc, fc) = if fr < simplex[d].1 {
                    let xc = along(NM_CONTRACT);
                    let fc = f(&xc);
                    (xc, fc)
                } else {
                    let xc = along(-NM_CONTRACT);
                    let fc = f(&xc);
                    (xc, fc)
                };
                evals += 1;
                if fc < simplex[d].1.min(fr) {
                    simplex[d] = (xc, fc);
                } else {
                    let x0 = simplex[0].0.clone();
                    for (x, fx) in simplex.iter_mut().skip(1) {
                        *x = x0
                            .iter()
                            .zip(x.iter())
                            .map(|(a, b)| a + NM_SHRINK * (b - a))
                            .collect();
                        *fx = f(x);
                    }
                    evals += d;
                }
            }
        }
        sort_by_f64_key(&mut simplex, |v| v.1);
        if simplex[0].1 < best_f {
            (best, best_f) = simplex[0].clone();
        }
        // A restart that gains nothing (or finds nothing finite) ends the search.
        let improved = start_f - best_f > NM_F_TOL * best_f.abs().max(1e-300);
        if evals >= max_evals || !improved {
            break;
        }
    }
    (best, best_f)
}

#[cfg(test)]
#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn nelder_mead_finds_the_minimum_of_a_quadratic_and_of_rosenbrock() {
        let mut q = |x: &[f64]| (x[0] - 0.3).powi(2) + 10.0 * (x[1] - 0.7).powi(2);
        let (x, _) = nelder_mead(&mut q, &[0.9, 0.1], 0.1, 1e-6, 2000);
        assert!(
            (x[0] - 0.3).abs() < 1e-5 && (x[1] - 0.7).abs() < 1e-5,
            "{x:?}"
        );
        // Rosenbrock scaled into the box: minimum at u = (0.75, 0.75) (x = y = 1 on [−2, 2]).
        let mut r = |u: &[f64]| {
            let (x, y) = (4.0 * u[0] - 2.0, 4.0 * u[1] - 2.0);
            (1.0 - x).powi(2) + 100.0 * (y - x * x).powi(2)
        };
        let (x, v) = nelder_mead(&mut r, &[0.2, 0.8], 0.1, 1e-6, 5000);
        assert!(v < 1e-8 && (x[0] - 0.75).abs() < 1e-4, "{x:?} {v}");
    }

    #[test]
    fn nelder_mead_stays_in_the_box_and_finds_a_minimum_on_its_face() {
        let mut f = |x: &[f64]| (x[0] + 0.5).powi(2) + (x[1] - 0.4).powi(2);
        let (x, _) = nelder_mead(&mut f, &[0.8, 0.8], 0.1, 1e-6, 2000);
        assert!(x[0].abs() < 1e-6 && (x[1] - 0.4).abs() < 1e-5, "{x:?}");
    }
}
