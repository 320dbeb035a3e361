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
use crate::numeric::sin_cos;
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

/// The force K_in,k + iω C_in,k that one or more axles exert on a block's coordinates, each
/// axle k with the sign (±1) its input enters with.
#[derive(Clone, Debug)]
struct Force {
    ks: [f64; MAX_DOF],
    cs: [f64; MAX_DOF],
    axles: [(usize, f64); MAX_AXLES],
    count: usize,
}

/// One group of coordinates coupled to each other and to no other, with the points'
/// weights on them.
#[derive(Clone, Debug)]
struct Block {
    n: usize,
    mass: [f64; MAX_DOF],
    stiffness: [[f64; MAX_DOF]; MAX_DOF],
    damping: [[f64; MAX_DOF]; MAX_DOF],
    /// The distinct force vectors of the axles that force the block.
    forces: Vec<Force>,
    /// Per point: its displacement Σ_i w_i q_i over the block's coordinates.
    weights: Vec<[f64; MAX_DOF]>,
}

impl PointEvaluator {
    /// The evaluator of `r` (assembled from `car`) at `points`.
    pub fn new(r: &ExtendedResponse, car: &ExtendedCar, points: &[ResponsePoint]) -> Self {
        let (na, stiffness, damping) = (r.axle_count(), &r.stiffness, &r.damping);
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
                forces: Vec::new(),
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
                b.mass[a] = r.mass[i];
                for (c, &j) in coords.iter().enumerate() {
                    b.stiffness[a][c] = stiffness[i][j];
                    b.damping[a][c] = damping[i][j];
                }
            }
            for k in 0..na {
                let (mut ks, mut cs) = ([0.0; MAX_DOF], [0.0; MAX_DOF]);
                for (a, &i) in coords.iter().enumerate() {
                    ks[a] = r.input_stiffness[k][i];
                    cs[a] = r.input_damping[k][i];
                }
                if ks.iter().chain(&cs).all(|&v| v == 0.0) {
                    continue;
                }
                // An axle that pushes the block exactly as an earlier one, or exactly
                // oppositely (the two trucks of a symmetric car), shares its force vector:
                // (K_in + iω C_in)(e^(−iωτ₁) ± e^(−iωτ₂)), one product per coordinate.
                let same = |f: &Force, sign: f64| {
                    (0..MAX_DOF).all(|i| f.ks[i] == sign * ks[i] && f.cs[i] == sign * cs[i])
                };
                let shared = b.forces.iter_mut().find_map(|f| {
                    [1.0, -1.0]
                        .into_iter()
                        .find(|&sign| same(f, sign))
                        .map(|sign| (f, sign))
                });
                match shared {
                    Some((f, sign)) => {
                        f.axles[f.count] = (k, sign);
                        f.count += 1;
                    }
                    None => b.forces.push(Force {
                        ks,
                        cs,
                        axles: [(k, 1.0); MAX_AXLES],
                        count: 1,
                    }),
                }
            }
            // A group that moves no point, or that no axle forces, adds nothing.
            if moves_a_point && !b.forces.is_empty() {
                blocks.push(b);
            }
        }
        PointEvaluator {
            blocks,
            n_axles: na,
            delays_s: r.delays_s,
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
                let (s, c) = sin_cos(-w * tau);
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
            b.add_displacements(w, &phases, None, out);
        }
        for o in out.iter_mut() {
            *o *= to_g;
        }
    }

    /// The complex acceleration at point `k` alone.
    pub fn acceleration(&self, f_hz: f64, k: usize) -> Complex64 {
        let w = 2.0 * PI * f_hz;
        let phases = self.phases(w);
        let mut x = [ZERO];
        for b in self
            .blocks
            .iter()
            .filter(|b| b.weights[k][..b.n].iter().any(|&v| v != 0.0))
        {
            b.add_displacements(w, &phases, Some(k), &mut x);
        }
        x[0] * -(w * w / GRAVITY_FT_S2)
    }
}

impl Block {
    /// Adds the block's share Σ_i w_i q_i of every point's displacement to `out` (of point
    /// `only` alone to `out[0]` when given), from the elimination of [`Self::solve`] sized for
    /// the block's n.
    fn add_displacements(
        &self,
        w: f64,
        phases: &[Complex64; MAX_AXLES],
        only: Option<usize>,
        out: &mut [Complex64],
    ) {
        match self.n {
            1 => self.solve1(w, phases, only, out),
            2 => self.solve::<2>(w, phases, only, out),
            3 => self.solve3(w, phases, only, out),
            4 => self.solve::<4>(w, phases, only, out),
            5 => self.solve::<5>(w, phases, only, out),
            6 => self.solve::<6>(w, phases, only, out),
            7 => self.solve::<7>(w, phases, only, out),
            _ => self.solve::<MAX_DOF>(w, phases, only, out),
        }
    }

    /// The phase factor Σ ± e^(−iωτ_k) of each force vector: the axles sharing it.
    #[inline(always)]
    fn force_phases(&self, phases: &[Complex64; MAX_AXLES]) -> [Complex64; MAX_AXLES] {
        let mut out = [ZERO; MAX_AXLES];
        for (o, f) in out.iter_mut().zip(&self.forces) {
            for &(k, sign) in &f.axles[..f.count.min(MAX_AXLES)] {
                o.re += sign * phases[k % MAX_AXLES].re;
                o.im += sign * phases[k % MAX_AXLES].im;
            }
        }
        out
    }

    /// The force Σ_k (K_in,k + iω C_in,k) e^(−iωτ_k) on coordinate i, from the phase factors
    /// of [`Self::force_phases`].
    #[inline(always)]
    fn force(&self, w: f64, s: &[Complex64; MAX_AXLES], i: usize) -> Complex64 {
        let (mut br, mut bi) = (0.0, 0.0);
        for (f, s) in self.forces.iter().zip(s) {
            let (kr, ki) = (f.ks[i], w * f.cs[i]);
            br += kr * s.re - ki * s.im;
            bi += kr * s.im + ki * s.re;
        }
        Complex64::new(br, bi)
    }

    /// D_ij(ω) = K_ij − δ_ij ω² M_i + iω C_ij.
    #[inline(always)]
    fn entry(&self, w: f64, i: usize, j: usize) -> Complex64 {
        let mut re = self.stiffness[i][j];
        if i == j {
            re -= w * w * self.mass[i];
        }
        Complex64::new(re, w * self.damping[i][j])
    }

    /// Adds Σ_i w_i q_i of every point (of point `only`) to `out`.
    #[inline(always)]
    fn add_weighed(&self, q: &[Complex64], only: Option<usize>, out: &mut [Complex64]) {
        let weigh = |wt: &[f64; MAX_DOF], o: &mut Complex64| {
            let (mut re, mut im) = (0.0, 0.0);
            for (x, &v) in q.iter().zip(wt) {
                re += x.re * v;
                im += x.im * v;
            }
            o.re += re;
            o.im += im;
        };
        match only {
            Some(k) => weigh(&self.weights[k], &mut out[0]),
            None => {
                for (o, wt) in out.iter_mut().zip(&self.weights) {
                    weigh(wt, o);
                }
            }
        }
    }

    /// [`Self::solve`] for one coordinate: q = f/D.
    fn solve1(
        &self,
        w: f64,
        phases: &[Complex64; MAX_AXLES],
        only: Option<usize>,
        out: &mut [Complex64],
    ) {
        let d = self.entry(w, 0, 0);
        let q = if d.re == 0.0 && d.im == 0.0 {
            Complex64::new(f64::INFINITY, 0.0)
        } else {
            self.force(w, &self.force_phases(phases), 0) * reciprocal(d)
        };
        self.add_weighed(&[q], only, out);
    }

    /// [`Self::solve`] for three coordinates, written out: the rows in local variables (no
    /// array indexed by a pivot), the same pivots and operations as the general elimination.
    fn solve3(
        &self,
        w: f64,
        phases: &[Complex64; MAX_AXLES],
        only: Option<usize>,
        out: &mut [Complex64],
    ) {
        let s = self.force_phases(phases);
        let row = |i: usize| {
            [
                self.entry(w, i, 0),
                self.entry(w, i, 1),
                self.entry(w, i, 2),
                self.force(w, &s, i),
            ]
        };
        let (mut r0, mut r1, mut r2) = (row(0), row(1), row(2));
        let size = |z: Complex64| z.re.abs() + z.im.abs();
        let infinite = [Complex64::new(f64::INFINITY, 0.0); 3];
        // Column 0: the first largest of the three.
        let (s0, s1, s2) = (size(r0[0]), size(r1[0]), size(r2[0]));
        if s1 > s0 && s2 <= s1 {
            std::mem::swap(&mut r0, &mut r1);
        } else if s2 > s0 && s2 > s1.max(s0) {
            std::mem::swap(&mut r0, &mut r2);
        }
        if s0.max(s1).max(s2) == 0.0 {
            return self.add_weighed(&infinite, only, out);
        }
        let inv0 = reciprocal(r0[0]);
        for r in [&mut r1, &mut r2] {
            let f = r[0] * inv0;
            if f.re != 0.0 || f.im != 0.0 {
                r[1] -= f * r0[1];
                r[2] -= f * r0[2];
                r[3] -= f * r0[3];
            }
        }
        // Column 1.
        if size(r2[1]) > size(r1[1]) {
            std::mem::swap(&mut r1, &mut r2);
        }
        if size(r1[1]) == 0.0 {
            return self.add_weighed(&infinite, only, out);
        }
        let inv1 = reciprocal(r1[1]);
        let f = r2[1] * inv1;
        if f.re != 0.0 || f.im != 0.0 {
            r2[2] -= f * r1[2];
            r2[3] -= f * r1[3];
        }
        if size(r2[2]) == 0.0 {
            return self.add_weighed(&infinite, only, out);
        }
        let q2 = r2[3] * reciprocal(r2[2]);
        let q1 = (r1[3] - r1[2] * q2) * inv1;
        let q0 = (r0[3] - r0[1] * q1 - r0[2] * q2) * inv0;
        self.add_weighed(&[q0, q1, q2], only, out);
    }

    /// D(ω) q = Σ_k (K_in,k + iω C_in,k) e^(−iωτ_k) for an N × N block (N = n), then each
    /// point's Σ_i w_i q_i added to `out`: D built in N × N arrays of real and imaginary parts
    /// (nothing else to clear), Gaussian elimination with partial pivoting on |re| + |im|, each
    /// pivot inverted once (one division) for the back substitution. An exactly singular D (an
    /// undamped resonance) gives q = +∞ (as [`ExtendedResponse::amplitudes`]).
    fn solve<const N: usize>(
        &self,
        w: f64,
        phases: &[Complex64; MAX_AXLES],
        only: Option<usize>,
        out: &mut [Complex64],
    ) {
        let mut ar = [[0.0f64; N]; N];
        let mut ai = [[0.0f64; N]; N];
        let w2 = w * w;
        for i in 0..N {
            for j in 0..N {
                ar[i][j] = self.stiffness[i][j];
                ai[i][j] = w * self.damping[i][j];
            }
            ar[i][i] -= w2 * self.mass[i];
        }
        let (mut br, mut bi) = ([0.0f64; N], [0.0f64; N]);
        let s = self.force_phases(phases);
        for i in 0..N {
            let b = self.force(w, &s, i);
            br[i] = b.re;
            bi[i] = b.im;
        }
        let (mut inv_r, mut inv_i) = ([0.0f64; N], [0.0f64; N]);
        let mut singular = false;
        for col in 0..N {
            let mut p = col;
            let mut best = ar[col][col].abs() + ai[col][col].abs();
            for r in col + 1..N {
                let s = ar[r][col].abs() + ai[r][col].abs();
                if s > best {
                    best = s;
                    p = r;
                }
            }
            if best == 0.0 {
                singular = true;
                break;
            }
            if p != col {
                ar.swap(col, p);
                ai.swap(col, p);
                br.swap(col, p);
                bi.swap(col, p);
            }
            // 1/(pr + i pi) = (pr − i pi)/(pr² + pi²).
            let (pr, pi) = (ar[col][col], ai[col][col]);
            let d = 1.0 / (pr * pr + pi * pi);
            let (ir, ii) = (pr * d, -pi * d);
            inv_r[col] = ir;
            inv_i[col] = ii;
            for row in col + 1..N {
                let (xr, xi) = (ar[row][col], ai[row][col]);
                if xr == 0.0 && xi == 0.0 {
                    continue;
                }
                let (fr, fi) = (xr * ir - xi * ii, xr * ii + xi * ir);
                for j in col + 1..N {
                    let (vr, vi) = (ar[col][j], ai[col][j]);
                    ar[row][j] -= fr * vr - fi * vi;
                    ai[row][j] -= fr * vi + fi * vr;
                }
                let (vr, vi) = (br[col], bi[col]);
                br[row] -= fr * vr - fi * vi;
                bi[row] -= fr * vi + fi * vr;
            }
        }
        let mut q = [Complex64::new(f64::INFINITY, 0.0); N];
        if !singular {
            for col in (0..N).rev() {
                let (mut vr, mut vi) = (br[col], bi[col]);
                for j in col + 1..N {
                    let (ur, ui) = (ar[col][j], ai[col][j]);
                    vr -= ur * q[j].re - ui * q[j].im;
                    vi -= ur * q[j].im + ui * q[j].re;
                }
                q[col] = Complex64::new(
                    vr * inv_r[col] - vi * inv_i[col],
                    vr * inv_i[col] + vi * inv_r[col],
                );
            }
        }
        self.add_weighed(&q, only, out);
    }
}

/// 1/z = z̄/|z|² with one division.
#[inline(always)]
fn reciprocal(z: Complex64) -> Complex64 {
    let d = 1.0 / (z.re * z.re + z.im * z.im);
    Complex64::new(z.re * d, -z.im * d)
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
