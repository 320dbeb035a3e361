//! A fast evaluator of the extended car's accelerations at fixed points, for the figures'
//! sweeps: the matrices of [`ExtendedResponse`] copied once and split into the groups of
//! coordinates that do not couple (a symmetric car's pitch apart from its bounce, bending and
//! transformer; a bogie's pitch apart from the body when the secondary acts at the bogie
//! centre), the groups that move no point dropped, each point's displacement as fixed weights
//! on the coordinates (no sine per call), the axles' phases computed once per frequency, and
//! one small complex elimination per group and frequency with partial pivoting on |re| + |im|
//! (no square roots). It gives [`ExtendedResponse::accelerations`] to rounding (a test).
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
    /// The uncoupled groups of coordinates that move some point, each solved on its own.
    blocks: Vec<Block>,
    n_axles: usize,
    delays_s: [f64; MAX_AXLES],
    points: usize,
}

/// One group of coordinates coupled to each other and to no other, with the points'
/// weights on them.
#[derive(Clone, Debug)]
struct Block {
    n: usize,
    mass: [f64; MAX_DOF],
    stiffness: [[f64; MAX_DOF]; MAX_DOF],
    damping: [[f64; MAX_DOF]; MAX_DOF],
    /// The axles that force the block, with their K_in,k and C_in,k on its coordinates.
    axles: Vec<(usize, [f64; MAX_DOF], [f64; MAX_DOF])>,
    /// Per point: its displacement Σ_i w_i q_i over the block's coordinates.
    weights: Vec<[f64; MAX_DOF]>,
}

impl PointEvaluator {
    /// The evaluator of `r` (assembled from `car`) at `points`.
    pub fn new(r: &ExtendedResponse, car: &ExtendedCar, points: &[ResponsePoint]) -> Self {
        let m = r.matrices();
        let (n, na) = (m.dofs.len(), m.delays_s.len());
        let mut stiffness = [[0.0; MAX_DOF]; MAX_DOF];
        let mut damping = [[0.0; MAX_DOF]; MAX_DOF];
        for i in 0..n {
            for j in 0..n {
                stiffness[i][j] = m.stiffness[(i, j)];
                damping[i][j] = m.damping[(i, j)];
            }
        }
        let l = car.car.length_ft;
        let body = |x: f64| {
            let mut w = [0.0; MAX_DOF];
            w[0] = 1.0;
            w[1] = x - 0.5 * l;
            w[2] = mode_shape(x / l);
            w
        };
        let weights: Vec<[f64; MAX_DOF]> = points
            .iter()
            .map(|&p| match p {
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
            })
            .collect();
        let mut blocks = Vec::new();
        for coords in r.coupled_groups() {
            let moves_a_point = weights.iter().any(|w| coords.iter().any(|&i| w[i] != 0.0));
            let mut b = Block {
                n: coords.len(),
                mass: [0.0; MAX_DOF],
                stiffness: [[0.0; MAX_DOF]; MAX_DOF],
                damping: [[0.0; MAX_DOF]; MAX_DOF],
                axles: Vec::new(),
                weights: weights
                    .iter()
                    .map(|w| {
                        let mut v = [0.0; MAX_DOF];
                        for (a, &i) in coords.iter().enumerate() {
                            v[a] = w[i];
                        }
                        v
                    })
                    .collect(),
            };
            for (a, &i) in coords.iter().enumerate() {
                b.mass[a] = m.mass[(i, i)];
                for (c, &j) in coords.iter().enumerate() {
                    b.stiffness[a][c] = stiffness[i][j];
                    b.damping[a][c] = damping[i][j];
                }
            }
            for k in 0..na {
                let (mut ks, mut cs) = ([0.0; MAX_DOF], [0.0; MAX_DOF]);
                for (a, &i) in coords.iter().enumerate() {
                    ks[a] = m.input_stiffness[(i, k)];
                    cs[a] = m.input_damping[(i, k)];
                }
                if ks.iter().chain(&cs).any(|&v| v != 0.0) {
                    b.axles.push((k, ks, cs));
                }
            }
            // A group that moves no point, or that no axle forces, adds nothing.
            if moves_a_point && !b.axles.is_empty() {
                blocks.push(b);
            }
        }
        let mut delays_s = [0.0; MAX_AXLES];
        delays_s[..na].copy_from_slice(&m.delays_s);
        PointEvaluator {
            blocks,
            n_axles: na,
            delays_s,
            points: points.len(),
        }
    }

    /// The number of points.
    pub fn len(&self) -> usize {
        self.points
    }

    /// Whether there are no points.
    pub fn is_empty(&self) -> bool {
        self.points == 0
    }

    /// The sizes of the uncoupled groups of coordinates solved per frequency.
    pub fn block_sizes(&self) -> Vec<usize> {
        self.blocks.iter().map(|b| b.n).collect()
    }

    /// Each axle's phase e^(−iωτ_k) at ω (1 for an axle without delay: no sine computed).
    fn phases(&self, w: f64) -> [Complex64; MAX_AXLES] {
        let mut out = [Complex64::new(1.0, 0.0); MAX_AXLES];
        for (o, &tau) in out.iter_mut().zip(&self.delays_s[..self.n_axles]) {
            if tau != 0.0 {
                let (s, c) = (-w * tau).sin_cos();
                *o = Complex64::new(c, s);
            }
        }
        out
    }

    /// The complex accelerations H(ω) in g per ft of track at every point into `out`.
    pub fn accelerations(&self, f_hz: f64, out: &mut [Complex64]) {
        let w = 2.0 * PI * f_hz;
        let to_g = -(w * w / GRAVITY_FT_S2);
        let phases = self.phases(w);
        for o in out.iter_mut() {
            *o = ZERO;
        }
        for b in &self.blocks {
            let q = b.amplitudes(w, &phases);
            for (o, wt) in out.iter_mut().zip(&b.weights) {
                *o += b.weigh(&q, wt);
            }
        }
        for o in out.iter_mut() {
            *o *= to_g;
        }
    }

    /// The complex acceleration at point `k` alone.
    pub fn acceleration(&self, f_hz: f64, k: usize) -> Complex64 {
        let w = 2.0 * PI * f_hz;
        let phases = self.phases(w);
        let x: Complex64 = self
            .blocks
            .iter()
            .filter(|b| b.weights[k][..b.n].iter().any(|&v| v != 0.0))
            .map(|b| b.weigh(&b.amplitudes(w, &phases), &b.weights[k]))
            .sum();
        x * -(w * w / GRAVITY_FT_S2)
    }
}

impl Block {
    /// Σ_i w_i q_i.
    fn weigh(&self, q: &[Complex64; MAX_DOF], wt: &[f64; MAX_DOF]) -> Complex64 {
        let (mut re, mut im) = (0.0, 0.0);
        for i in 0..self.n {
            re += q[i].re * wt[i];
            im += q[i].im * wt[i];
        }
        Complex64::new(re, im)
    }

    /// The coordinates' complex amplitudes per ft of track at ω (infinite at an undamped
    /// resonance), by the elimination of [`Self::solve`] sized for the block's n.
    fn amplitudes(&self, w: f64, phases: &[Complex64; MAX_AXLES]) -> [Complex64; MAX_DOF] {
        match self.n {
            1 => self.solve::<1>(w, phases),
            2 => self.solve::<2>(w, phases),
            3 => self.solve::<3>(w, phases),
            4 => self.solve::<4>(w, phases),
            5 => self.solve::<5>(w, phases),
            6 => self.solve::<6>(w, phases),
            7 => self.solve::<7>(w, phases),
            _ => self.solve::<MAX_DOF>(w, phases),
        }
    }

    /// D(ω) q = Σ_k (K_in,k + iω C_in,k) e^(−iωτ_k) for an N × N block (N = n): D built in an
    /// N × N array (nothing else to clear), Gaussian elimination with partial pivoting on
    /// |re| + |im|.
    fn solve<const N: usize>(
        &self,
        w: f64,
        phases: &[Complex64; MAX_AXLES],
    ) -> [Complex64; MAX_DOF] {
        let mut a = [[ZERO; N]; N];
        let mut b = [ZERO; N];
        for i in 0..N {
            for j in 0..N {
                a[i][j] = Complex64::new(self.stiffness[i][j], w * self.damping[i][j]);
            }
            a[i][i].re -= w * w * self.mass[i];
        }
        for (k, ks, cs) in &self.axles {
            let ph = phases[*k];
            for i in 0..N {
                // (k + iωc)(cos + i sin)
                b[i] += Complex64::new(ks[i], w * cs[i]) * ph;
            }
        }
        let size = |z: Complex64| z.re.abs() + z.im.abs();
        // 1/pivot of each column, kept for the back substitution (a product, not a division).
        let mut inverse = [ZERO; N];
        for col in 0..N {
            let mut p = col;
            for r in col + 1..N {
                if size(a[r][col]) > size(a[p][col]) {
                    p = r;
                }
            }
            if size(a[p][col]) == 0.0 {
                return [Complex64::new(f64::INFINITY, 0.0); MAX_DOF];
            }
            if p != col {
                a.swap(col, p);
                b.swap(col, p);
            }
            let inv = a[col][col].inv();
            inverse[col] = inv;
            for row in col + 1..N {
                let factor = a[row][col] * inv;
                if factor == ZERO {
                    continue;
                }
                for j in col + 1..N {
                    let v = a[col][j];
                    a[row][j] -= factor * v;
                }
                let v = b[col];
                b[row] -= factor * v;
            }
        }
        let mut q = [ZERO; MAX_DOF];
        for col in (0..N).rev() {
            let mut v = b[col];
            for j in col + 1..N {
                v -= a[col][j] * q[j];
            }
            q[col] = v * inverse[col];
        }
        q
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    /// The car `base` with its underfloor mass on or off and its bogies massless, massive with
    /// one axle each, or massive with two: every size n = 3 … 8 of the elimination.
    fn every_size(base: ExtendedCar) -> Vec<ExtendedCar> {
        let mut out = Vec::new();
        for transformer_lb in [0.0, 13_000.0] {
            for (bogie_lb, spacing_ft) in [(0.0, 0.0), (0.0, 8.4), (5_765.0, 0.0), (5_765.0, 8.4)] {
                let mut c = base;
                c.car.transformer_weight_lb = transformer_lb;
                c.bogie_weight_lb = bogie_lb;
                c.axle_spacing_ft = spacing_ft;
                out.push(c);
            }
        }
        out
    }

    #[test]
    fn the_sized_elimination_gives_the_direct_solve_at_every_size_speed_and_position() {
        let mut sizes = std::collections::BTreeSet::new();
        for base in [
            ExtendedCar::paper_with_pitch_and_delay(110.0),
            ExtendedCar::manchester_benchmark_1(110.0),
        ] {
            for car0 in every_size(base) {
                for speed in [None, Some(20.0), Some(63.0), Some(110.0), Some(200.0)] {
                    let car = ExtendedCar {
                        speed_mph: speed,
                        ..car0
                    };
                    let r = ExtendedResponse::new(&car).unwrap();
                    sizes.insert(r.dof_count());
                    let l = car.car.length_ft;
                    let mut points: Vec<ResponsePoint> = (0..=8)
                        .map(|i| ResponsePoint::Body(l * i as f64 / 8.0))
                        .collect();
                    points.push(ResponsePoint::Transformer);
                    let e = PointEvaluator::new(&r, &car, &points);
                    let mut got = vec![ZERO; points.len()];
                    for i in 0..=150 {
                        let f = 0.1 * i as f64 + 0.013;
                        e.accelerations(f, &mut got);
                        let q = r.amplitudes(f);
                        let top = points
                            .iter()
                            .map(|&p| r.displacement(&q, p).norm())
                            .fold(0.0, f64::max);
                        for (k, &p) in points.iter().enumerate() {
                            let want = r.acceleration(f, p);
                            let scale = top * (2.0 * PI * f).powi(2) / GRAVITY_FT_S2;
                            assert!(
                                (got[k] - want).norm() <= 1e-9 * scale,
                                "n = {}, V = {speed:?}, {f} Hz, {p:?}: {} vs {want}",
                                r.dof_count(),
                                got[k]
                            );
                        }
                    }
                }
            }
        }
        assert_eq!(
            sizes.into_iter().collect::<Vec<_>>(),
            vec![3, 4, 5, 6, 7, 8]
        );
    }

    #[test]
    fn the_uncoupled_groups_are_those_of_the_cars_symmetry() {
        // The paper's car with pitch: the body's pitch alone (the trucks and the transformer
        // placed symmetrically), bounce, bending and transformer together; the Manchester coach:
        // body and bogie bounce together, each bogie's pitch alone (its secondary acts at the
        // bogie centre) and dropped, as it moves no point; the transformer moved off the
        // centre couples the pitch in.
        let sizes = |car: &ExtendedCar| {
            let r = ExtendedResponse::new(car).unwrap();
            let groups = r.coupled_groups();
            let e = PointEvaluator::new(&r, car, &ResponsePoint::MAIN);
            (groups, e.block_sizes())
        };
        let paper = ExtendedCar::paper_with_pitch_and_delay(110.0);
        assert_eq!(sizes(&paper), (vec![vec![0, 2, 3], vec![1]], vec![3, 1]));
        let (groups, blocks) = sizes(&ExtendedCar::manchester_benchmark_1(110.0));
        assert_eq!(
            groups.iter().map(Vec::len).collect::<Vec<_>>(),
            vec![5, 1, 1]
        );
        assert_eq!(blocks, vec![5]);
        let off_centre = ExtendedCar {
            transformer_x_ft: 24.0,
            ..paper
        };
        assert_eq!(sizes(&off_centre).1, vec![4]);
    }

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
