//! Steady-state response to a harmonic track displacement s(t) = S₀ e^{iωt} (Appendix B).
//!
//! Q(ω) = [K̄ − ω² M̄ + iω C̄]⁻¹ (k̄_b + iω c̄_b), displacement per unit S₀; the acceleration
//! transfer function at a point x is |Q_A + φ(x) Q_B| ω² / G, in g per ft of track displacement
//! (eqs. B3–B5).
//! Derivation: docs/model.md §4.1 (the complex solution), §4.3 (modes), §5.1 (transfer
//! functions).

use crate::car::{mode_shape, CarParameters, Location, SystemMatrices, CENTRE_SHAPE};

use crate::numeric::{sort_by_f64_key, symmetric_eigen3};
use crate::units::GRAVITY_FT_S2;
use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};
use num_complex::Complex64;
use std::f64::consts::PI;

/// The model prepared for repeated evaluation at many frequencies.
#[derive(Clone, Copy, Debug)]
pub struct Response {
    m: SystemMatrices,
    /// The six distinct entries (00, 01, 02, 11, 12, 22) of K̄, M̄ and C̄, packed for the solve.
    k: [f64; 6],
    mass: [f64; 6],
    c: [f64; 6],
    /// Car length, to turn a [`Location::Point`] x into x/L.
    length_ft: f64,
    /// Solve by pivoted elimination instead of Cramer's rule: the car's K̄ is too ill-conditioned
    /// for the cofactors ([`CRAMER_MAX_CANCELLATION`]).
    pivoted: bool,
}

/// Largest cancellation perm(|K̄|)/|det K̄| for which [`Response::amplitudes`] uses Cramer's
/// rule. Cramer's cofactors are sums of products of D(ω)'s entries, and a stiff mount on a light
/// car (a large k_g/k_s) makes them cancel: evaluated term by term, det D loses the digits of
/// perm(|D|)/|det D| (the permanent of the moduli over the determinant; for a 10 lb car on a
/// 13,000 lb transformer at f_g = 99 Hz it is 5e13 at 0 Hz, and the amplitudes scatter by 4e-4
/// between frequencies 1e-9 apart, so that no quadrature converges on them). Its largest value
/// over the band is at 0 Hz (K̄ alone) for every car tried, 3–6 for the paper's car and its
/// figures' sweeps; above this bound (at most 1e4 ε ≈ 2e-12 lost) the car is solved by
/// Gaussian elimination with partial pivoting, which does not cancel so.
pub const CRAMER_MAX_CANCELLATION: f64 = 1e4;

/// Row and column of each packed entry of a symmetric 3×3 matrix.
const PACKED: [(usize, usize); 6] = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)];

/// Complex displacement amplitudes (A, B, g) per unit track displacement.
pub type Amplitudes = Vector3<Complex64>;

impl Response {
    pub fn new(p: &CarParameters) -> Self {
        let m = p.matrices();
        let pack = |a: &Matrix3<f64>| PACKED.map(|(r, c)| a[(r, c)]);
        let kappa = cancellation(&m.stiffness);
        Response {
            k: pack(&m.stiffness),
            mass: pack(&m.mass),
            c: pack(&m.damping),
            // A singular K̄ (0/0 for a zero row) pivots too.
            pivoted: kappa.is_nan() || kappa > CRAMER_MAX_CANCELLATION,
            m,
            length_ft: p.length_ft,
        }
    }

    /// Whether this car is solved by pivoted elimination rather than Cramer's rule (see
    /// [`CRAMER_MAX_CANCELLATION`]).
    pub fn is_pivoted(&self) -> bool {
        self.pivoted
    }

    /// The bending shape φ that multiplies B at a location (0 for the transformer, which has
    /// its own coordinate).
    fn shape(&self, loc: Location) -> f64 {
        match loc {
            Location::End => 1.0,
            Location::Centre => CENTRE_SHAPE,
            Location::Transformer => 0.0,
            Location::Point(x) => mode_shape(x / self.length_ft),
        }
    }

    /// Q(ω) = [K̄ − ω² M̄ + iω C̄]⁻¹ (k̄_b + iω c̄_b) at `f_hz`. At an undamped resonance the
    /// system is singular and the amplitudes are infinite.
    ///
    /// The dynamic stiffness is complex symmetric and the excitation has no transformer
    /// component, so Cramer's rule with the six distinct cofactors is written out: about four
    /// times faster than a general 3×3 inverse, and this is the innermost loop of every sweep.
    pub fn amplitudes(&self, f_hz: f64) -> Amplitudes {
        if self.pivoted {
            return self.amplitudes_pivoted(f_hz);
        }
        let w = 2.0 * PI * f_hz;
        let w2 = w * w;
        let d = |i: usize| Complex64::new(self.k[i] - w2 * self.mass[i], w * self.c[i]);
        let (d00, d01, d02, d11, d12, d22) = (d(0), d(1), d(2), d(3), d(4), d(5));
        let c00 = d11 * d22 - d12 * d12;
        let c01 = d02 * d12 - d01 * d22;
        let c02 = d01 * d12 - d02 * d11;
        let c11 = d00 * d22 - d02 * d02;
        let c12 = d01 * d02 - d00 * d12;
        let det = d00 * c00 + d01 * c01 + d02 * c02;
        if det == Complex64::new(0.0, 0.0) {
            return Vector3::repeat(Complex64::new(f64::INFINITY, 0.0));
        }
        let b0 = Complex64::new(self.m.base_stiffness[0], w * self.m.base_damping[0]);
        let b1 = Complex64::new(self.m.base_stiffness[1], w * self.m.base_damping[1]);
        let inv_det = det.inv();
        Vector3::new(
            (c00 * b0 + c01 * b1) * inv_det,
            (c01 * b0 + c11 * b1) * inv_det,
            (c02 * b0 + c12 * b1) * inv_det,
        )
    }

    /// [`Self::amplitudes`] by Gaussian elimination with partial pivoting (on |re| + |im|), for a
    /// car whose cofactors cancel ([`CRAMER_MAX_CANCELLATION`]).
    fn amplitudes_pivoted(&self, f_hz: f64) -> Amplitudes {
        let w = 2.0 * PI * f_hz;
        let w2 = w * w;
        let mut a = [[Complex64::new(0.0, 0.0); 3]; 3];
        for (i, &(r, c)) in PACKED.iter().enumerate() {
            let v = Complex64::new(self.k[i] - w2 * self.mass[i], w * self.c[i]);
            a[r][c] = v;
            a[c][r] = v;
        }
        let mut b = [
            Complex64::new(self.m.base_stiffness[0], w * self.m.base_damping[0]),
            Complex64::new(self.m.base_stiffness[1], w * self.m.base_damping[1]),
            Complex64::new(self.m.base_stiffness[2], w * self.m.base_damping[2]),
        ];
        let size = |z: Complex64| z.re.abs() + z.im.abs();
        for col in 0..3 {
            let p = (col..3)
                .max_by(|&i, &j| size(a[i][col]).total_cmp(&size(a[j][col])))
                .unwrap_or(col);
            if size(a[p][col]) == 0.0 {
                return Vector3::repeat(Complex64::new(f64::INFINITY, 0.0));
            }
            a.swap(col, p);
            b.swap(col, p);
            let (top, below) = a.split_at_mut(col + 1);
            let pivot = top[col];
            for (k, row) in below.iter_mut().enumerate() {
                let factor = row[col] / pivot[col];
                for (x, &v) in row.iter_mut().zip(&pivot).skip(col + 1) {
                    *x -= factor * v;
                }
                let v = b[col];
                b[col + 1 + k] -= factor * v;
            }
        }
        let mut q = [Complex64::new(0.0, 0.0); 3];
        for col in (0..3).rev() {
            let v = (col + 1..3).fold(b[col], |v, j| v - a[col][j] * q[j]);
            q[col] = v / a[col][col];
        }
        Vector3::new(q[0], q[1], q[2])
    }

    /// Complex displacement at a location per unit track displacement.
    pub fn displacement(&self, q: &Amplitudes, loc: Location) -> Complex64 {
        match loc {
            Location::Transformer => q[2],
            _ => q[0] + self.shape(loc) * q[1],
        }
    }

    /// Acceleration transfer function |a / (G S₀)| at `loc`, g per ft of track displacement.
    pub fn transfer_function(&self, f_hz: f64, loc: Location) -> f64 {
        let q = self.amplitudes(f_hz);
        acceleration_gain(f_hz, self.displacement(&q, loc))
    }

    /// The transfer functions at the car end, centre and transformer from one solve.
    pub fn transfer_functions3(&self, f_hz: f64) -> [f64; 3] {
        let q = self.amplitudes(f_hz);
        Location::PAPER.map(|loc| acceleration_gain(f_hz, self.displacement(&q, loc)))
    }

    /// The same transfer function from the paper's own form: six real equations for the sine
    /// and cosine parts q₁, q₂ of q = q₁ sin ωt + q₂ cos ωt (eq. B2),
    /// [K̄ − ω²M̄, −ωC̄; ωC̄, K̄ − ω²M̄] (q₁, q₂) = (k̄_b, ω c̄_b).
    pub fn transfer_function_b2(&self, f_hz: f64, loc: Location) -> f64 {
        let w = 2.0 * PI * f_hz;
        let dyn_stiffness = self.m.stiffness - w * w * self.m.mass;
        let wc = w * self.m.damping;
        let mut a = Matrix6::<f64>::zeros();
        a.fixed_view_mut::<3, 3>(0, 0).copy_from(&dyn_stiffness);
        a.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-wc));
        a.fixed_view_mut::<3, 3>(3, 0).copy_from(&wc);
        a.fixed_view_mut::<3, 3>(3, 3).copy_from(&dyn_stiffness);
        let mut b = Vector6::<f64>::zeros();
        b.fixed_rows_mut::<3>(0).copy_from(&self.m.base_stiffness);
        b.fixed_rows_mut::<3>(3)
            .copy_from(&(w * self.m.base_damping));
        let Some(q) = a.lu().solve(&b) else {
            return f64::INFINITY;
        };
        let (sin_part, cos_part) = match loc {
            Location::Transformer => (q[2], q[5]),
            _ => {
                let s = self.shape(loc);
                (q[0] + s * q[1], q[3] + s * q[4])
            }
        };
        sin_part.hypot(cos_part) * w * w / GRAVITY_FT_S2
    }

    /// Undamped natural frequencies of the car, Hz, ascending: the roots of det(K̄ − ω² M̄) = 0.
    pub fn natural_frequencies_hz(&self) -> [f64; 3] {
        self.modes().map(|m| m.f_hz)
    }

    /// Undamped modes, ascending in frequency, with mass-normalised shapes and modal damping
    /// ratios ζ_k = φ_kᵀ C̄ φ_k / (2 ω_k) (φ_kᵀ M̄ φ_k = 1).
    pub fn modes(&self) -> [Mode; 3] {
        // M̄ is diagonal: solve the symmetric problem M̄^{-1/2} K̄ M̄^{-1/2}.
        let scale = Matrix3::from_diagonal(&self.m.mass.map_diagonal(|m| 1.0 / m.sqrt()));
        let (eigenvalues, eigenvectors) = symmetric_eigen3(&(scale * self.m.stiffness * scale));
        let mut out = [0, 1, 2].map(|k| {
            let w = eigenvalues[k].max(0.0).sqrt();
            let shape: Vector3<f64> = scale * eigenvectors.column(k);
            let c = (shape.transpose() * self.m.damping * shape)[(0, 0)];
            Mode {
                f_hz: w / (2.0 * PI),
                damping_ratio: if w > 0.0 { c / (2.0 * w) } else { 0.0 },
                shape,
            }
        });
        sort_by_f64_key(&mut out, |m| m.f_hz);
        out
    }

    /// The undamped modes that no damper touches (C̄ φ = 0) and that the track excites: at their
    /// frequencies the response is unbounded.
    pub fn undamped_resonances(&self, modes: &[Mode]) -> Vec<Mode> {
        let c_norm = self.m.damping.norm() + f64::MIN_POSITIVE;
        let kb = self.m.base_stiffness;
        modes
            .iter()
            .copied()
            .filter(|m| {
                let n = m.shape.norm();
                let damped = (self.m.damping * m.shape).norm() / (c_norm * n);
                let forced = kb.dot(&m.shape).abs() / (kb.norm() * n);
                damped < 1e-12 && forced > 1e-12
            })
            .collect()
    }

    /// Whether a mode moves the point `loc` (it does not at a node of the mode shape).
    pub fn mode_moves(&self, mode: &Mode, loc: Location) -> bool {
        let s = mode.shape.map(Complex64::from);
        self.displacement(&s, loc).norm() > 1e-9 * mode.shape.norm()
    }
}

/// perm(|A|)/|det A| of a 3×3 matrix: how many times larger the terms of its determinant's
/// expansion are than the determinant (∞ for a singular A).
fn cancellation(a: &Matrix3<f64>) -> f64 {
    let m = |i: usize, j: usize| a[(i, j)].abs();
    let perm = m(0, 0) * (m(1, 1) * m(2, 2) + m(1, 2) * m(2, 1))
        + m(0, 1) * (m(1, 0) * m(2, 2) + m(1, 2) * m(2, 0))
        + m(0, 2) * (m(1, 0) * m(2, 1) + m(1, 1) * m(2, 0));
    perm / a.determinant().abs()
}

/// An undamped mode of the car.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mode {
    pub f_hz: f64,
    /// Modal damping ratio from the diagonal of the modal damping matrix.
    pub damping_ratio: f64,
    /// Mass-normalised shape (A, B, g).
    pub shape: Vector3<f64>,
}

/// |displacement| ω² / G: acceleration in g per ft of track displacement.
pub fn acceleration_gain(f_hz: f64, displacement: Complex64) -> f64 {
    let w = 2.0 * PI * f_hz;
    displacement.norm_sqr().sqrt() * w * w / GRAVITY_FT_S2
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn natural_frequencies_are_ordered_and_near_the_paper_peaks() {
        let r = Response::new(&CarParameters::PAPER);
        let f = r.natural_frequencies_hz();
        assert!(f[0] < f[1] && f[1] < f[2]);
        assert!((f[0] - 1.0).abs() < 0.2, "{f:?}");
        assert!(f[1] > 4.0 && f[2] < 6.5, "{f:?}");
        assert!(r.undamped_resonances(&r.modes()).is_empty());
    }

    #[test]
    fn zero_damping_makes_every_mode_undamped() {
        let p = CarParameters {
            ng: 0.0,
            ns: 0.0,
            ..CarParameters::PAPER
        };
        let r = Response::new(&p);
        assert_eq!(r.undamped_resonances(&r.modes()).len(), 3);
    }

    /// The car of tests/browser/plausible.test.mjs: a 10 lb car on the paper's 13,000 lb
    /// transformer mounted at 99 Hz, n_s = 5.
    const IMPLAUSIBLE: CarParameters = CarParameters {
        fg_hz: 99.0,
        ns: 5.0,
        car_weight_lb: 10.0,
        ..CarParameters::PAPER
    };

    #[test]
    fn cramers_rule_is_kept_for_plausible_cars_and_replaced_where_it_cancels() {
        // Over the realistic ranges of state/plausible.rs (f_g 1–20 Hz, W_g/W ≤ 0.2, n_s and
        // n_g 0–1), the sweeps' cars included, Cramer's rule is kept (the reproduction's
        // numbers unchanged to the bit); the implausible car is solved by pivoting.
        let mut worst = 0.0f64;
        for fg_hz in [1.0, 3.0, 4.65, 7.0, 20.0] {
            for ratio in [0.02, 0.13, 0.2] {
                for (ns, ng) in [(0.0, 0.0), (0.1, 0.1), (0.5, 0.5), (1.0, 1.0)] {
                    let p = CarParameters {
                        fg_hz,
                        ns,
                        ng,
                        transformer_weight_lb: ratio * CarParameters::PAPER.car_weight_lb,
                        ..CarParameters::PAPER
                    };
                    let m = p.matrices();
                    worst = worst.max(cancellation(&m.stiffness));
                    assert!(!Response::new(&p).is_pivoted());
                }
            }
        }
        // The largest, 2.2e3, at f_g = 20 Hz with W_g/W = 0.2 (Cramer's rule loses 5e-13).
        assert!(worst < 0.25 * CRAMER_MAX_CANCELLATION, "{worst}");
        assert!(cancellation(&IMPLAUSIBLE.matrices().stiffness) > 1e13);
        assert!(Response::new(&IMPLAUSIBLE).is_pivoted());
        // Both ways agree on the paper's car to rounding.
        let r = Response::new(&CarParameters::PAPER);
        for i in 0..=150 {
            let f = 0.1 * i as f64 + 0.013;
            let (a, b) = (r.amplitudes(f), r.amplitudes_pivoted(f));
            assert!((a - b).norm() <= 1e-13 * a.norm(), "{f} Hz: {a} vs {b}");
        }
    }

    #[test]
    fn the_implausible_car_gives_the_extended_models_smooth_response() {
        // Cramer's rule on this car scattered by 4e-4 between frequencies 1e-9 Hz apart (at
        // 0.03 Hz), and the rms quadrature subdivided to its limit on that noise (30 s for
        // Fig. 10b): the pivoted solve gives the extended model's response (its own
        // assembly, elimination with pivoting) to 1e-7 (both lose digits to the coordinates'
        // conditioning, perm(|K̄|)/|det K̄| = 5e13), and is smooth to 1e-7 on that scale.
        use crate::car::extended::{ExtendedCar, ExtendedResponse, ResponsePoint};
        let r = Response::new(&IMPLAUSIBLE);
        let e = ExtendedResponse::new(&ExtendedCar::from_paper(IMPLAUSIBLE)).unwrap();
        let points = [
            (Location::End, ResponsePoint::FrontEnd),
            (Location::Centre, ResponsePoint::Centre),
            (Location::Transformer, ResponsePoint::Transformer),
        ];
        for i in 0..=400 {
            let f = 0.001 * 1.02f64.powi(i);
            // Relative to the largest of the three (the end has an antiresonance near 0.06 Hz).
            let top = r.transfer_functions3(f).into_iter().fold(0.0, f64::max);
            for (loc, point) in points {
                let a = r.transfer_function(f, loc);
                let b = e.transfer_function(f, point);
                assert!((a - b).abs() <= 1e-7 * top, "{f} Hz, {loc:?}: {a} vs {b}");
                let c = r.transfer_function(f * (1.0 + 1e-9), loc);
                assert!((a - c).abs() <= 1e-7 * top, "{f} Hz, {loc:?}: {a} vs {c}");
            }
        }
    }
}
