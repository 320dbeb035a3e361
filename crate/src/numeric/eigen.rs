//! The eigenvalues and eigenvectors of a real symmetric 3×3 matrix, written once.
//!
//! nalgebra's `symmetric_eigen` (Householder tridiagonalisation, then implicit QR steps, for
//! any dimension) was 7.6 KB of the page's wasm module for the car's three modes; the cyclic
//! Jacobi method below is about a tenth of that and at least as accurate (Demmel & Veselić,
//! "Jacobi's method is more accurate than QR", SIAM J. Matrix Anal. Appl. 13 (1992)).

use nalgebra::{Matrix3, Vector3};

/// The eigenvalues λ_k and orthonormal eigenvectors (the columns of V, A V = V diag(λ)) of the
/// symmetric matrix `a` (its upper triangle is read), unordered, by cyclic Jacobi rotations
/// (Golub & Van Loan, *Matrix Computations*, 4th ed., §8.5, Algorithms 8.5.1–8.5.3): each
/// rotation J(p, q, θ) in the plane (p, q), with t = tan θ the smaller root of
/// t² + 2τt − 1 = 0, τ = (a_qq − a_pp) / (2 a_pq), zeroes a_pq in Jᵀ A J; the off-diagonal norm
/// falls quadratically, so that a few sweeps (4–6 for the car's matrices) bring it below
/// ε·10⁻³‖A‖_F, where the eigenvalues are exact to rounding. A matrix of NaNs or infinities
/// stops after 50 sweeps with what it has.
pub fn symmetric_eigen3(a: &Matrix3<f64>) -> (Vector3<f64>, Matrix3<f64>) {
    let mut a = Matrix3::from_fn(|i, j| if i <= j { a[(i, j)] } else { a[(j, i)] });
    let mut v = Matrix3::<f64>::identity();
    let tol = f64::EPSILON * 1e-3 * a.norm();
    for _ in 0..50 {
        let off = (a[(0, 1)].powi(2) + a[(0, 2)].powi(2) + a[(1, 2)].powi(2)).sqrt();
        if off.is_nan() || off <= tol {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            let apq = a[(p, q)];
            if apq == 0.0 {
                continue;
            }
            let tau = (a[(q, q)] - a[(p, p)]) / (2.0 * apq);
            // The smaller root; for a huge τ, 1/(2τ) (τ² would overflow).
            let t = if tau.abs() > 1e150 {
                0.5 / tau
            } else {
                let s = if tau >= 0.0 { 1.0 } else { -1.0 };
                s / (tau.abs() + (1.0 + tau * tau).sqrt())
            };
            let c = 1.0 / (1.0 + t * t).sqrt();
            let s = t * c;
            // A ← A J (columns p, q), then A ← Jᵀ A (rows p, q); V ← V J.
            for k in 0..3 {
                let (kp, kq) = (a[(k, p)], a[(k, q)]);
                a[(k, p)] = c * kp - s * kq;
                a[(k, q)] = s * kp + c * kq;
            }
            for k in 0..3 {
                let (pk, qk) = (a[(p, k)], a[(q, k)]);
                a[(p, k)] = c * pk - s * qk;
                a[(q, k)] = s * pk + c * qk;
            }
            a[(p, q)] = 0.0;
            a[(q, p)] = 0.0;
            for k in 0..3 {
                let (kp, kq) = (v[(k, p)], v[(k, q)]);
                v[(k, p)] = c * kp - s * kq;
                v[(k, q)] = s * kp + c * kq;
            }
        }
    }
    (Vector3::new(a[(0, 0)], a[(1, 1)], a[(2, 2)]), v)
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    /// A V = V diag(λ) and Vᵀ V = I to rounding, relative to ‖A‖.
    fn assert_decomposes(a: &Matrix3<f64>) {
        let (l, v) = symmetric_eigen3(a);
        let scale = a.norm().max(f64::MIN_POSITIVE);
        let residual = (a * v - v * Matrix3::from_diagonal(&l)).norm() / scale;
        assert!(residual < 1e-14, "{a}: residual {residual}");
        let orth = (v.transpose() * v - Matrix3::identity()).norm();
        assert!(orth < 1e-14, "{a}: VᵀV − I {orth}");
    }

    #[test]
    fn a_diagonal_matrix_is_its_own_decomposition() {
        let a = Matrix3::from_diagonal(&Vector3::new(3.0, -1.0, 2.0));
        let (l, v) = symmetric_eigen3(&a);
        assert_eq!(l, Vector3::new(3.0, -1.0, 2.0));
        assert_eq!(v, Matrix3::identity());
    }

    #[test]
    fn the_eigenvalues_of_a_known_matrix() {
        // [[2, 1, 0], [1, 2, 1], [0, 1, 2]]: 2 − √2, 2, 2 + √2 (the second-difference matrix,
        // λ_k = 2 − 2 cos(kπ/4)), eigenvectors (1, ∓√2, 1)/2 and (1, 0, −1)/√2.
        let a = Matrix3::new(2.0, 1.0, 0.0, 1.0, 2.0, 1.0, 0.0, 1.0, 2.0);
        let (l, v) = symmetric_eigen3(&a);
        let mut got: Vec<f64> = l.iter().copied().collect();
        got.sort_by(f64::total_cmp);
        let want = [2.0 - 2f64.sqrt(), 2.0, 2.0 + 2f64.sqrt()];
        for (g, w) in got.iter().zip(want) {
            assert!(
                (g - w).abs() < 4.0 * f64::EPSILON * 4.0,
                "{got:?} vs {want:?}"
            );
        }
        let k = (0..3).find(|&k| (l[k] - 2.0).abs() < 1e-12).unwrap();
        let x = v.column(k);
        let r = std::f64::consts::FRAC_1_SQRT_2;
        assert!(
            (x[0].abs() - r).abs() < 1e-15 && x[1].abs() < 1e-15 && (x[0] + x[2]).abs() < 1e-15
        );
        assert_decomposes(&a);
    }

    #[test]
    fn it_agrees_with_nalgebras_symmetric_eigen() {
        // The car's matrices (stiffnesses of 10⁵–10⁷ beside 1) and seeded random ones, some with
        // repeated and zero eigenvalues: the same eigenvalues to rounding.
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut rand = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let mut cases = vec![
            Matrix3::new(
                3.3e5, -1.2e5, 4.0e3, -1.2e5, 9.9e6, -2.0e2, 4.0e3, -2.0e2, 7.5e4,
            ),
            Matrix3::new(1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0),
            Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
            Matrix3::new(1.0, 1e-300, 0.0, 1e-300, 1.0, 0.0, 0.0, 0.0, 1.0),
        ];
        for _ in 0..200 {
            let m = Matrix3::from_fn(|_, _| rand() * 10f64.powf(3.0 * rand()));
            cases.push(m + m.transpose());
        }
        for a in &cases {
            let (l, _) = symmetric_eigen3(a);
            let mut got: Vec<f64> = l.iter().copied().collect();
            let mut want: Vec<f64> = a.symmetric_eigen().eigenvalues.iter().copied().collect();
            got.sort_by(f64::total_cmp);
            want.sort_by(f64::total_cmp);
            let scale = a.norm().max(f64::MIN_POSITIVE);
            for (g, w) in got.iter().zip(&want) {
                assert!((g - w).abs() <= 1e-14 * scale, "{a}: {got:?} vs {want:?}");
            }
            assert_decomposes(a);
        }
    }
}
