//! A peak's value by successive parabolic interpolation on the reciprocal of the function,
//! from a bracket already sampled: for a resonance, 1/|H|² is a parabola in frequency near the
//! peak (exactly so for one mode's Lorentzian, 1/(1 + x²) → 1 + x²), so the first vertex is
//! already close and each further one closer (superlinear convergence; Brent, *Algorithms for
//! minimization without derivatives*, 1973, ch. 5). It stops once a step raises the best value
//! by less than a relative tolerance: the value, not the abscissa, is what a figure plots.

use crate::numeric::brent_minimise_bracketed;

/// Most vertices tried before the search hands its bracket to Brent's method.
const MAX_VERTICES: usize = 12;

/// The maximum of a positive `f` on the bracket `a` < `x` < `b` (each (abscissa, value),
/// f(x) ≥ f(a), f(b)) by successive parabolic interpolation on 1/f, stopped when a vertex raises
/// the best value by at most `value_rel_tol` of it or lands within `x_tol` of the best point, or
/// (after a vertex that kept its parabola's promise to `value_rel_tol`) when the next parabola
/// promises at most `value_rel_tol` more than the best value.
/// Where a parabola fails (not convex, its vertex outside the bracket, a value not positive) or
/// [`MAX_VERTICES`] are spent, Brent's method ([`brent_minimise_bracketed`]) finishes on the
/// current bracket to `x_tol`. Returns (x, f(x)); an infinite f(x) (an undamped resonance) is
/// returned as found.
pub fn parabolic_peak(
    mut f: impl FnMut(f64) -> f64,
    a: (f64, f64),
    x: (f64, f64),
    b: (f64, f64),
    value_rel_tol: f64,
    x_tol: f64,
) -> (f64, f64) {
    let (mut lo, mut best, mut hi) = (a, x, b);
    // Whether the last vertex evaluated had the value its parabola promised.
    let mut promise_kept = false;
    for _ in 0..MAX_VERTICES {
        if !best.1.is_finite() {
            return best;
        }
        if [lo.1, best.1, hi.1].iter().any(|v| v.is_nan() || *v <= 0.0) {
            break;
        }
        // The parabola through (t, 1/f(t)) at lo, best, hi: g2 + s (t − x) + c (t − x)².
        let (g1, g2, g3) = (1.0 / lo.1, 1.0 / best.1, 1.0 / hi.1);
        let (right, left) = ((g3 - g2) / (hi.0 - best.0), (g1 - g2) / (lo.0 - best.0));
        let c = (right - left) / (hi.0 - lo.0);
        let slope = right - c * (hi.0 - best.0);
        // Convex (a minimum of 1/f) with its vertex strictly inside the bracket.
        // (NaN from equal abscissae fails too.)
        if c.is_nan() || c <= 0.0 {
            break;
        }
        let u = best.0 - slope / (2.0 * c);
        if u.is_nan() || u <= lo.0 || u >= hi.0 {
            break;
        }
        if (u - best.0).abs() <= x_tol {
            // A vertex on the best point says the peak is there only if the parabola is the
            // function's near it: if the last vertex evaluated kept the parabola's promise, or
            // the bracket is already narrow. Else (a far grid point kept at one side: the
            // extended car's Fig. 9 at n_s = 0.38 stopped 8.7e-4 Hz off its peak, 2.3e-6 below
            // it) Brent's method finishes.
            if promise_kept || hi.0 - lo.0 <= 1e3 * x_tol {
                return best;
            }
            break;
        }
        // The value the parabola promises there.
        let promised = 1.0 / (g2 - slope * slope / (4.0 * c));
        // The last vertex had the value its parabola promised and this parabola (through it)
        // promises at most the tolerance more: the best value is the peak's to about the
        // tolerance, without the evaluation that would confirm it (6 % of the extended car's
        // refinement evaluations).
        if promise_kept && promised - best.1 <= value_rel_tol * best.1 {
            return best;
        }
        let fu = f(u);
        if !fu.is_finite() {
            return (u, fu);
        }
        promise_kept = (promised - fu).abs() <= value_rel_tol * fu;
        if fu >= best.1 {
            let gain = fu - best.1;
            if u < best.0 {
                hi = best;
            } else {
                lo = best;
            }
            best = (u, fu);
            // Both the step's gain and what the parabola promised are within the tolerance.
            if gain <= value_rel_tol * fu && promise_kept {
                return best;
            }
        } else if u < best.0 {
            lo = (u, fu);
        } else {
            hi = (u, fu);
        }
    }
    let (x, v) = brent_minimise_bracketed(
        |t| -f(t),
        (lo.0, -lo.1),
        (best.0, -best.1),
        (hi.0, -hi.1),
        x_tol,
    );
    if -v >= best.1 {
        (x, -v)
    } else {
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    /// [`parabolic_peak`] of `f` from the bracket sampled at `a` < `x` < `b`, and how many
    /// evaluations of `f` it made.
    fn counted_peak(
        f: impl Fn(f64) -> f64,
        [a, x, b]: [f64; 3],
        value_rel_tol: f64,
        x_tol: f64,
    ) -> ((f64, f64), usize) {
        let mut calls = 0;
        let peak = parabolic_peak(
            |t| {
                calls += 1;
                f(t)
            },
            (a, f(a)),
            (x, f(x)),
            (b, f(b)),
            value_rel_tol,
            x_tol,
        );
        (peak, calls)
    }

    #[test]
    fn a_lorentzian_peak_is_found_at_the_first_vertex() {
        // 1/f = (1 + ((x − 0.3)/0.2)²)/2 is a parabola: its vertex is the peak, f = 2 at 0.3.
        let f = |x: f64| 2.0 / (1.0 + ((x - 0.3) / 0.2).powi(2));
        let ((x, v), calls) = counted_peak(f, [0.0, 0.25, 0.5], 1e-12, 1e-12);
        assert!(
            (x - 0.3).abs() < 1e-14 && (v - 2.0).abs() < 1e-14,
            "{x} {v}"
        );
        // The vertex, then a second vertex on the same spot (within x_tol): one evaluation.
        assert_eq!(calls, 1);
    }

    #[test]
    fn a_two_mode_response_peak_agrees_with_brent_in_a_few_steps() {
        // |H|² of two damped modes, 1 Hz (ζ 0.08) and 1.3 Hz (ζ 0.1), bracketed as a grid
        // would (a quarter of the half-power bandwidth either side of a sample near the first):
        // the value to 1e-9 of Brent's to 1e-10 in frequency, in at most five evaluations.
        let h2 = |f: f64| {
            let mode = |fn_: f64, z: f64, c: f64| {
                let r = f / fn_;
                let (re, im) = (1.0 - r * r, 2.0 * z * r);
                (c * re / (re * re + im * im), -c * im / (re * re + im * im))
            };
            let (a, b) = mode(1.0, 0.08, 1.0);
            let (c, d) = mode(1.3, 0.1, 0.6);
            (a + c).powi(2) + (b + d).powi(2)
        };
        let step = 0.02;
        let x0 = 0.985;
        let (bx, bv) = brent_minimise_bracketed(
            |x| -h2(x),
            (x0 - step, -h2(x0 - step)),
            (x0, -h2(x0)),
            (x0 + step, -h2(x0 + step)),
            1e-10,
        );
        let ((x, v), calls) = counted_peak(h2, [x0 - step, x0, x0 + step], 1e-10, 1e-12);
        assert!((v / -bv - 1.0).abs() < 1e-9, "{v} vs {}", -bv);
        assert!((x - bx).abs() < 1e-4, "{x} vs {bx}");
        assert!(calls <= 5, "{calls} evaluations");
    }

    #[test]
    fn the_stop_on_a_kept_promise_keeps_the_peak_value_to_the_tolerance() {
        // A sine-input |H| of one damped mode (1 Hz, ζ 0.05; 1/|H| is not a parabola) from 41
        // brackets as the grid would give them (a quarter of the half-power bandwidth either
        // side of a point anywhere within a spacing of the peak): every value to 3 × 1e-9 of
        // the closed form, the peak |H| = 1/(2ζ√(1 − ζ²)), in at most 7 evaluations, 170 in all.
        let z: f64 = 0.05;
        let h = |f: f64| 1.0 / ((1.0 - f * f).powi(2) + (2.0 * z * f).powi(2)).sqrt();
        let want = 1.0 / (2.0 * z * (1.0 - z * z).sqrt());
        let step = 0.5 * z;
        let mut total = 0;
        for k in 0..=40 {
            let f_peak = (1.0 - 2.0 * z * z).sqrt();
            let x0 = f_peak + step * (k as f64 / 40.0 - 0.5);
            let ((_, v), calls) = counted_peak(h, [x0 - step, x0, x0 + step], 1e-9, 1e-7);
            assert!((v / want - 1.0).abs() <= 3e-9, "from {x0}: {v} vs {want}");
            assert!(calls <= 7, "from {x0}: {calls} evaluations");
            total += calls;
        }
        // 166 with the stop (most brackets 4); each confirming evaluation would add one.
        assert!(total <= 170, "{total} evaluations");
    }

    #[test]
    fn a_failed_parabola_hands_over_to_brent() {
        // A peak with a kink (1/f not smooth at the top): still the maximum to x_tol.
        let f = |x: f64| 1.0 / (1.0 + (x - 0.31).abs());
        let (x, v) = parabolic_peak(f, (0.0, f(0.0)), (0.3, f(0.3)), (0.6, f(0.6)), 1e-12, 1e-9);
        assert!((x - 0.31).abs() < 1e-8, "{x}");
        assert!(v <= 1.0 && v > 1.0 - 1e-8);
    }
}
