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
use crate::study::lanes::{C2, F2};
use crate::units::GRAVITY_FT_S2;
use num_complex::Complex64;
use std::f64::consts::PI;

const ZERO: Complex64 = Complex64::new(0.0, 0.0);

/// Most points [`PointEvaluator::accelerations_lanes`] takes in lanes (the figures' rms
/// integrals solve 8 together, their peak sweeps 4); more go one frequency at a time.
const LANE_POINTS: usize = 8;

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

    /// The complex accelerations at every frequency of `f_hz` into `out`, point k of
    /// frequency i at `out[i * self.len() + k]`: the same values as [`Self::accelerations`] at
    /// each frequency, to the bit (a test). In the on-demand wasm module (simd128) two
    /// frequencies at a time in the lanes of a simd128 vector ([`Self::accelerations_lanes`]),
    /// elsewhere one at a time (the lanes as two scalars cost more than they share).
    pub fn accelerations_many(&self, f_hz: &[f64], out: &mut [Complex64]) {
        if cfg!(all(target_arch = "wasm32", target_feature = "simd128")) && self.lanes_apply() {
            return self.accelerations_lanes(f_hz, out);
        }
        let n = self.points;
        assert_eq!(out.len(), f_hz.len() * n, "one row of points per frequency");
        for (&f, o) in f_hz.iter().zip(out.chunks_exact_mut(n.max(1))) {
            self.accelerations(f, o);
        }
    }

    /// Whether [`Self::accelerations_lanes`] takes every block in lanes: at most
    /// [`LANE_POINTS`] points, blocks of 1 or 3 coordinates only (the extended car without
    /// bogies: the paper's car with pitch and delay, a transformer at the centre).
    fn lanes_apply(&self) -> bool {
        self.points <= LANE_POINTS && self.blocks.iter().all(|b| b.n == 1 || b.n == 3)
    }

    /// [`Self::accelerations_many`] two frequencies at a time in the lanes of [`F2`] (a wasm
    /// simd128 vector in the on-demand module, two scalars elsewhere), where
    /// [`Self::lanes_apply`]; else one at a time.
    ///
    /// The 1- and 3-coordinate blocks are eliminated in both lanes at once with the scalar
    /// path's partial pivoting on |re| + |im|, its row exchanges made by lane-wise selects
    /// (each lane takes the rows the scalar elimination takes at its frequency, then the same
    /// operations in the same order, so the same bits); a frequency whose elimination meets a
    /// zero pivot or gives a non-finite amplitude (an undamped resonance hit exactly, where the
    /// scalar path returns +∞), or whose ω is not below 1e100, is solved by the scalar path.
    pub fn accelerations_lanes(&self, f_hz: &[f64], out: &mut [Complex64]) {
        let n = self.points;
        assert_eq!(out.len(), f_hz.len() * n, "one row of points per frequency");
        if n == 0 {
            return;
        }
        let lanes = self.lanes_apply();
        let mut pairs = f_hz.chunks_exact(2);
        let mut rows = out.chunks_exact_mut(2 * n);
        for (f, o) in (&mut pairs).zip(&mut rows) {
            let (o0, o1) = o.split_at_mut(n);
            if lanes {
                self.accelerations2([f[0], f[1]], [o0, o1]);
            } else {
                self.accelerations(f[0], o0);
                self.accelerations(f[1], o1);
            }
        }
        if let [f] = pairs.remainder() {
            self.accelerations(*f, rows.into_remainder());
        }
    }

    /// [`Self::accelerations`] at two frequencies, lane j into `out[j]`.
    fn accelerations2(&self, f_hz: [f64; 2], out: [&mut [Complex64]; 2]) {
        let w = f_hz.map(|f| 2.0 * PI * f);
        // |ω| below 1e100: ω² m far from overflow, and no NaN or ∞ to meet in the lanes'
        // comparisons (their selects agree with the scalar branches for finite values only).
        let mut ok = if w.iter().all(|w| w.abs() < 1e100) {
            0b11
        } else {
            0
        };
        let mut acc = [C2::ZERO; LANE_POINTS];
        if ok != 0 {
            let phases = w.map(|w| self.phases(w));
            let wl = F2::new(w[0], w[1]);
            for b in &self.blocks {
                ok &= if b.n == 1 {
                    b.solve1_lanes(wl, &phases, &mut acc)
                } else {
                    b.solve3_lanes(wl, &phases, &mut acc)
                };
            }
            // −ω²/G, as the scalar path.
            let to_g = wl.mul(wl).div(F2::splat(GRAVITY_FT_S2)).neg();
            for a in &mut acc {
                *a = C2 {
                    re: a.re.mul(to_g),
                    im: a.im.mul(to_g),
                };
            }
        }
        for (j, o) in out.into_iter().enumerate() {
            if ok & (1 << j) == 0 {
                self.accelerations(f_hz[j], o);
                continue;
            }
            for (v, a) in o.iter_mut().zip(&acc) {
                *v = Complex64::new(a.re.lane(j), a.im.lane(j));
            }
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

/// Two values as the lanes of one [`C2`].
#[inline(always)]
fn lanes(v: [Complex64; 2]) -> C2 {
    C2 {
        re: F2::new(v[0].re, v[1].re),
        im: F2::new(v[0].im, v[1].im),
    }
}

impl Block {
    /// [`Self::force_phases`] at both lanes' frequencies.
    #[inline(always)]
    fn force_phases_lanes(&self, phases: &[[Complex64; MAX_AXLES]; 2]) -> [C2; MAX_AXLES] {
        let (s0, s1) = (self.force_phases(&phases[0]), self.force_phases(&phases[1]));
        std::array::from_fn(|k| lanes([s0[k], s1[k]]))
    }

    /// [`Self::force`] in two lanes (ω per lane): the same products and sums in the same order.
    #[inline(always)]
    fn force_lanes(&self, w: F2, s: &[C2; MAX_AXLES], i: usize) -> C2 {
        let (mut br, mut bi) = (F2::splat(0.0), F2::splat(0.0));
        for (f, s) in self.forces.iter().zip(s) {
            let (kr, ki) = (F2::splat(f.ks[i]), w.mul(F2::splat(f.cs[i])));
            br = br.add(kr.mul(s.re).sub(ki.mul(s.im)));
            bi = bi.add(kr.mul(s.im).add(ki.mul(s.re)));
        }
        C2 { re: br, im: bi }
    }

    /// [`Self::entry`] in two lanes: D_ij = K_ij − δ_ij ω² M_i + iω C_ij.
    #[inline(always)]
    fn entry_lanes(&self, w: F2, i: usize, j: usize) -> C2 {
        let mut re = F2::splat(self.stiffness[i][j]);
        if i == j {
            re = re.sub(w.mul(w).mul(F2::splat(self.mass[i])));
        }
        C2 {
            re,
            im: w.mul(F2::splat(self.damping[i][j])),
        }
    }

    /// Adds each point's Σ_i w_i q_i to `acc` in both lanes (as [`Self::add_weighed`]: from 0,
    /// in the order of i).
    #[inline(always)]
    fn add_weighed_lanes(&self, q: &[C2], acc: &mut [C2; LANE_POINTS]) {
        for (a, wt) in acc.iter_mut().zip(&self.weights) {
            let (mut re, mut im) = (F2::splat(0.0), F2::splat(0.0));
            for (x, &v) in q.iter().zip(wt) {
                let v = F2::splat(v);
                re = re.add(x.re.mul(v));
                im = im.add(x.im.mul(v));
            }
            a.re = a.re.add(re);
            a.im = a.im.add(im);
        }
    }

    /// [`Self::solve1`] in two lanes: q = f/D. Bit j of the result is set where lane j's D is
    /// not zero and its q finite.
    fn solve1_lanes(
        &self,
        w: F2,
        phases: &[[Complex64; MAX_AXLES]; 2],
        acc: &mut [C2; LANE_POINTS],
    ) -> u8 {
        let d = self.entry_lanes(w, 0, 0);
        let q = self
            .force_lanes(w, &self.force_phases_lanes(phases), 0)
            .mul(d.recip());
        self.add_weighed_lanes(&[q], acc);
        let zero = F2::splat(0.0);
        d.size().gt(zero).and(q.re.add(q.im).finite()).bits()
    }

    /// [`Self::solve3`] in two lanes. Each lane makes the scalar elimination's row exchanges:
    /// in column 0 row 1 comes up where s₁ > s₀ and s₂ ≤ s₁, else row 2 where s₂ > s₀ and
    /// s₂ > s₁ (s_i = |re| + |im| of row i's entry; for finite sizes the scalar test
    /// s₂ > max(s₁, s₀)), in column 1 row 2 where its size exceeds row 1's; the exchanges by
    /// selects, then the same products in the same order. The elimination of a row by a zero
    /// factor, which the scalar path skips, subtracts zeros here: the same values. Bit j of the
    /// result is set where lane j's pivots are not zero (the scalar path's +∞) and its q finite.
    fn solve3_lanes(
        &self,
        w: F2,
        phases: &[[Complex64; MAX_AXLES]; 2],
        acc: &mut [C2; LANE_POINTS],
    ) -> u8 {
        let s = self.force_phases_lanes(phases);
        let row = |i: usize| {
            [
                self.entry_lanes(w, i, 0),
                self.entry_lanes(w, i, 1),
                self.entry_lanes(w, i, 2),
                self.force_lanes(w, &s, i),
            ]
        };
        let (r0, r1, r2) = (row(0), row(1), row(2));
        let pick = |m, a: &[C2; 4], b: &[C2; 4]| -> [C2; 4] {
            std::array::from_fn(|c| C2::select(m, a[c], b[c]))
        };
        // Column 0.
        let (s0, s1, s2) = (r0[0].size(), r1[0].size(), r2[0].size());
        let up1 = s1.gt(s0).and(s2.le(s1));
        let up2 = s2.gt(s0).and(s2.gt(s1)).and_not(up1);
        // Both lanes alike (the common case: neighbouring frequencies) by renaming the rows.
        let (r0, r1, r2) = match (up1.bits(), up2.bits()) {
            (0, 0) => (r0, r1, r2),
            (0b11, _) => (r1, r0, r2),
            (_, 0b11) => (r2, r1, r0),
            _ => (
                pick(up1, &r1, &pick(up2, &r2, &r0)),
                pick(up1, &r0, &r1),
                pick(up2, &r0, &r2),
            ),
        };
        let inv0 = r0[0].recip();
        let eliminate = |r: [C2; 4]| {
            let f = r[0].mul(inv0);
            [
                r[0],
                r[1].sub(f.mul(r0[1])),
                r[2].sub(f.mul(r0[2])),
                r[3].sub(f.mul(r0[3])),
            ]
        };
        let (r1, r2) = (eliminate(r1), eliminate(r2));
        // Column 1.
        let swap = r2[1].size().gt(r1[1].size());
        let (r1, r2) = match swap.bits() {
            0 => (r1, r2),
            0b11 => (r2, r1),
            _ => (pick(swap, &r2, &r1), pick(swap, &r1, &r2)),
        };
        let inv1 = r1[1].recip();
        let f = r2[1].mul(inv1);
        let (r22, r23) = (r2[2].sub(f.mul(r1[2])), r2[3].sub(f.mul(r1[3])));
        let q2 = r23.mul(r22.recip());
        let q1 = r1[3].sub(r1[2].mul(q2)).mul(inv1);
        let q0 = r0[3].sub(r0[1].mul(q1)).sub(r0[2].mul(q2)).mul(inv0);
        let q = [q0, q1, q2];
        self.add_weighed_lanes(&q, acc);
        let zero = F2::splat(0.0);
        // Σ of q's parts: finite only if every part is (an overflow of the sum to ∞ only
        // sends the lane to the scalar path).
        let sum = q0.re.add(q0.im).add(q1.re).add(q1.im).add(q2.re).add(q2.im);
        r0[0]
            .size()
            .gt(zero)
            .and(r1[1].size().gt(zero))
            .and(r22.size().gt(zero))
            .and(sum.finite())
            .bits()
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
    fn two_frequencies_at_a_time_give_the_scalar_values_to_the_bit() {
        // Every preset, every block size (the 1- and 3-coordinate blocks in lanes, the others
        // lane by lane), the delay on and off, the car of tests/browser/plausible.test.mjs
        // (a 10 lb car on a 13,000 lb transformer at 99 Hz, n_s = 5: pivots far from the
        // diagonal) and an undamped car at its modes' frequencies; odd and even counts of
        // frequencies, 0 Hz and frequencies whose ω² M overflows (the scalar path).
        let implausible = ExtendedCar::from_paper(crate::CarParameters {
            fg_hz: 99.0,
            ns: 5.0,
            car_weight_lb: 10.0,
            ..crate::CarParameters::PAPER
        });
        let mut undamped = ExtendedCar::paper_with_pitch_and_delay(110.0);
        undamped.car.ns = 0.0;
        undamped.car.ng = 0.0;
        let mut cars: Vec<ExtendedCar> = ExtendedCar::presets(110.0).map(|(_, c)| c).to_vec();
        cars.extend(every_size(ExtendedCar::paper_with_pitch_and_delay(63.0)));
        cars.extend(every_size(ExtendedCar::manchester_benchmark_1(160.0)));
        cars.extend([
            implausible,
            ExtendedCar::from_paper(implausible.car),
            undamped,
        ]);
        // A light transformer: the bending row's entry the largest of column 0 near the
        // bounce's K₀₀ = ω² M₀ (row 1 exchanged in).
        for light_lb in [300.0, 1_000.0] {
            let mut c = ExtendedCar::paper_with_pitch_and_delay(110.0);
            c.car.transformer_weight_lb = light_lb;
            cars.push(c);
        }
        let (mut lanes_used, mut redone) = (0, 0);
        for car in cars {
            let r = ExtendedResponse::new(&car).unwrap();
            let l = car.car.length_ft;
            let mut points: Vec<ResponsePoint> = (0..=4)
                .map(|i| ResponsePoint::Body(l * i as f64 / 4.0))
                .collect();
            points.push(ResponsePoint::Transformer);
            let e = PointEvaluator::new(&r, &car, &points);
            lanes_used += e
                .block_sizes()
                .iter()
                .filter(|&&n| n == 1 || n == 3)
                .count();
            let mut f_hz: Vec<f64> = (0..=301).map(|i| 0.0331 * i as f64).collect();
            for m in r.modes() {
                f_hz.extend([m.f_hz, m.f_hz * (1.0 + 1e-12), m.f_hz * m.damping_ratio]);
            }
            // Where a block's first diagonal entry K₀₀ − ω² M₀ vanishes (a row exchange in
            // column 0 in both lanes, or in one), then pairs far apart, whose lanes take
            // different pivots (the selects), then 0 Hz
            // beside the overflowing frequencies.
            for b in &e.blocks {
                let f0 = (b.stiffness[0][0] / b.mass[0]).sqrt() / (2.0 * PI);
                f_hz.extend([f0, f0 * (1.0 + 1e-3), f0 * (1.0 - 1e-3), f0, f0, 3.0 * f0]);
            }
            f_hz.extend([0.05, 60.0, 0.5, 25.0, 2.0, 400.0, 9.0, 0.01]);
            f_hz.extend([1e3, 1e99, 1e300, 7.5]);
            for count in [f_hz.len(), f_hz.len() - 1] {
                let f_hz = &f_hz[..count];
                let n = points.len();
                let mut got = vec![ZERO; count * n];
                e.accelerations_lanes(f_hz, &mut got);
                let mut many = vec![ZERO; count * n];
                e.accelerations_many(f_hz, &mut many);
                let mut want = vec![ZERO; n];
                for (i, &f) in f_hz.iter().enumerate() {
                    e.accelerations(f, &mut want);
                    for k in 0..n {
                        let w = want[k];
                        let same = |a: f64, b: f64| a == b || (a.is_nan() && b.is_nan());
                        for g in [got[i * n + k], many[i * n + k]] {
                            assert!(
                                same(g.re, w.re) && same(g.im, w.im),
                                "{car:?} at {f} Hz, point {k}: {g} vs {w}"
                            );
                        }
                        redone += usize::from(!w.re.is_finite());
                    }
                }
            }
        }
        assert!(lanes_used > 10, "{lanes_used}");
        assert!(redone > 0, "no lane taken by the scalar path");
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
