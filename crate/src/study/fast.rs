//! A fast evaluator of the extended car's accelerations at fixed points, for the figures'
//! sweeps: the matrices of [`ExtendedResponse`] copied once, each point's displacement as fixed
//! weights on the coordinates (no sine per call), and one small complex elimination per
//! frequency with partial pivoting on |re| + |im| (no square roots). It gives
//! [`ExtendedResponse::accelerations`] to rounding (a test).
#![allow(clippy::needless_range_loop)] // dense n × n elimination on fixed-size arrays

use crate::car::extended::{Dof, ExtendedCar, ExtendedResponse, ResponsePoint, MAX_AXLES, MAX_DOF};
use crate::car::mode_shape;
use crate::units::GRAVITY_FT_S2;
use num_complex::Complex64;
use std::f64::consts::PI;

const ZERO: Complex64 = Complex64::new(0.0, 0.0);

/// The extended car's accelerations at a fixed list of points.
#[derive(Clone, Debug)]
pub struct PointEvaluator {
    n: usize,
    n_axles: usize,
    mass: [f64; MAX_DOF],
    stiffness: [[f64; MAX_DOF]; MAX_DOF],
    damping: [[f64; MAX_DOF]; MAX_DOF],
    input_stiffness: [[f64; MAX_DOF]; MAX_AXLES],
    input_damping: [[f64; MAX_DOF]; MAX_AXLES],
    delays_s: [f64; MAX_AXLES],
    /// Per point: its displacement Σ_i w_i q_i.
    weights: Vec<[f64; MAX_DOF]>,
}

impl PointEvaluator {
    /// The evaluator of `r` (assembled from `car`) at `points`.
    pub fn new(r: &ExtendedResponse, car: &ExtendedCar, points: &[ResponsePoint]) -> Self {
        let m = r.matrices();
        let (n, na) = (m.dofs.len(), m.delays_s.len());
        let mut e = PointEvaluator {
            n,
            n_axles: na,
            mass: [0.0; MAX_DOF],
            stiffness: [[0.0; MAX_DOF]; MAX_DOF],
            damping: [[0.0; MAX_DOF]; MAX_DOF],
            input_stiffness: [[0.0; MAX_DOF]; MAX_AXLES],
            input_damping: [[0.0; MAX_DOF]; MAX_AXLES],
            delays_s: [0.0; MAX_AXLES],
            weights: Vec::with_capacity(points.len()),
        };
        for i in 0..n {
            e.mass[i] = m.mass[(i, i)];
            for j in 0..n {
                e.stiffness[i][j] = m.stiffness[(i, j)];
                e.damping[i][j] = m.damping[(i, j)];
            }
            for k in 0..na {
                e.input_stiffness[k][i] = m.input_stiffness[(i, k)];
                e.input_damping[k][i] = m.input_damping[(i, k)];
            }
        }
        e.delays_s[..na].copy_from_slice(&m.delays_s);
        let l = car.car.length_ft;
        let body = |x: f64| {
            let mut w = [0.0; MAX_DOF];
            w[0] = 1.0;
            w[1] = x - 0.5 * l;
            w[2] = mode_shape(x / l);
            w
        };
        for &p in points {
            e.weights.push(match p {
                ResponsePoint::FrontEnd => body(0.0),
                ResponsePoint::Centre => body(0.5 * l),
                ResponsePoint::RearEnd => body(l),
                ResponsePoint::Body(x) => body(x),
                ResponsePoint::Transformer => match r.dof_index(Dof::Transformer) {
                    Some(i) => {
                        let mut w = [0.0; MAX_DOF];
                        w[i] = 1.0;
                        w
                    }
                    None => body(car.transformer_x_ft),
                },
            });
        }
        e
    }

    /// The number of points.
    pub fn len(&self) -> usize {
        self.weights.len()
    }

    /// Whether there are no points.
    pub fn is_empty(&self) -> bool {
        self.weights.is_empty()
    }

    /// The coordinates' complex amplitudes per ft of track at `f_hz` (infinite at an undamped
    /// resonance).
    fn amplitudes(&self, f_hz: f64) -> [Complex64; MAX_DOF] {
        let n = self.n;
        let w = 2.0 * PI * f_hz;
        let mut a = [[ZERO; MAX_DOF]; MAX_DOF];
        let mut b = [ZERO; MAX_DOF];
        for i in 0..n {
            for j in 0..n {
                a[i][j] = Complex64::new(self.stiffness[i][j], w * self.damping[i][j]);
            }
            a[i][i].re -= w * w * self.mass[i];
        }
        for k in 0..self.n_axles {
            let (s, c) = (-w * self.delays_s[k]).sin_cos();
            let phase = Complex64::new(c, s);
            for (i, bi) in b.iter_mut().enumerate().take(n) {
                *bi += Complex64::new(self.input_stiffness[k][i], w * self.input_damping[k][i])
                    * phase;
            }
        }
        let size = |z: Complex64| z.re.abs() + z.im.abs();
        for col in 0..n {
            let p = (col..n)
                .max_by(|&x, &y| size(a[x][col]).total_cmp(&size(a[y][col])))
                .unwrap_or(col);
            if size(a[p][col]) == 0.0 {
                return [Complex64::new(f64::INFINITY, 0.0); MAX_DOF];
            }
            a.swap(col, p);
            b.swap(col, p);
            let inv = a[col][col].inv();
            for row in col + 1..n {
                let factor = a[row][col] * inv;
                if factor == ZERO {
                    continue;
                }
                for j in col + 1..n {
                    let v = a[col][j];
                    a[row][j] -= factor * v;
                }
                let v = b[col];
                b[row] -= factor * v;
            }
        }
        for col in (0..n).rev() {
            let mut v = b[col];
            for j in col + 1..n {
                v -= a[col][j] * b[j];
            }
            b[col] = v / a[col][col];
        }
        b
    }

    /// The complex accelerations H(ω) in g per ft of track at every point into `out`.
    pub fn accelerations(&self, f_hz: f64, out: &mut [Complex64]) {
        let q = self.amplitudes(f_hz);
        let w = 2.0 * PI * f_hz;
        let to_g = -(w * w / GRAVITY_FT_S2);
        for (o, wt) in out.iter_mut().zip(&self.weights) {
            let mut x = ZERO;
            for i in 0..self.n {
                if wt[i] != 0.0 {
                    x += q[i] * wt[i];
                }
            }
            *o = x * to_g;
        }
    }

    /// The complex acceleration at point `k` alone.
    pub fn acceleration(&self, f_hz: f64, k: usize) -> Complex64 {
        let q = self.amplitudes(f_hz);
        let w = 2.0 * PI * f_hz;
        let wt = &self.weights[k];
        let x: Complex64 = (0..self.n).map(|i| q[i] * wt[i]).sum();
        x * -(w * w / GRAVITY_FT_S2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn the_fast_evaluator_gives_the_responses_accelerations() {
        let points = [
            ResponsePoint::FrontEnd,
            ResponsePoint::Centre,
            ResponsePoint::RearEnd,
            ResponsePoint::Transformer,
            ResponsePoint::Body(13.0),
        ];
        let mut no_transformer = ExtendedCar::paper_with_pitch_and_delay(60.0);
        no_transformer.car.transformer_weight_lb = 0.0;
        no_transformer.transformer_x_ft = 30.0;
        for car in [
            ExtendedCar::paper(),
            ExtendedCar::paper_with_pitch_and_delay(110.0),
            ExtendedCar::manchester_benchmark_1(160.0),
            no_transformer,
        ] {
            let r = ExtendedResponse::new(&car).unwrap();
            let e = PointEvaluator::new(&r, &car, &points);
            let mut want = [ZERO; 5];
            let mut got = [ZERO; 5];
            for i in 0..=300 {
                let f = 0.05 * i as f64;
                r.accelerations(f, &points, &mut want);
                e.accelerations(f, &mut got);
                let top = want.iter().map(|v| v.norm()).fold(0.0, f64::max);
                for k in 0..5 {
                    assert!(
                        (got[k] - want[k]).norm() <= 1e-12 * top,
                        "{f} Hz, point {k}"
                    );
                    assert!((e.acceleration(f, k) - want[k]).norm() <= 1e-12 * top);
                }
            }
        }
    }
}
