//! The classical tuned-absorber optimum (Den Hartog) for the transformer, a reference beside the
//! optimum this crate computes (docs/model.md §11.6).
//!
//! The transformer on its spring and damper is a damped vibration absorber on the car's first
//! bending mode. For an undamped primary (mass M₁, natural frequency Ω_n) under a harmonic force,
//! with an absorber of mass m = μ M₁, Den Hartog (Mechanical Vibrations, 4th ed. 1956, §3.3) tunes
//! the absorber so that the two fixed points P and Q of the primary's amplitude curve (points
//! every damping passes through) are equally high, and Brock (J. Appl. Mech. 13, 1946, A-284)
//! chooses the damping that makes the curve nearly horizontal at both:
//!
//! ```text
//! ω_a / Ω_n = 1/(1 + μ),    (c/c_c)² = 3μ / (8 (1 + μ)³),  c_c = 2 m Ω_n,
//! |x₁/x_st| at P and Q = √(1 + 2/μ).
//! ```
//!
//! Den Hartog's c_c uses the primary's frequency Ω_n; this crate's n_g = c_g/(2 M_g ω_g) uses the
//! absorber's own, ω_g = Ω_n/(1 + μ), so n_g = (1 + μ)·c/c_c = √(3μ / (8 (1 + μ))).
//!
//! Track input through the suspension of an undamped primary gives the same equations for its
//! absolute motion (the spring's force k s acts like an applied force), but this car is not that
//! primary: its suspension is damped (n_s), its bounce mode moves the centre too, and the track
//! drives bounce and bending together. So the result is a reference, not this model's optimum.

use crate::car::{CarParameters, CENTRE_SHAPE};
use crate::car::{Mode, Response};
use crate::numeric::{brent_minimise, nelder_mead};
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// Den Hartog's tuned absorber for a car's transformer.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TunedAbsorber {
    /// Natural frequency of the primary mode the transformer absorbs, Hz: the bending mode of the
    /// car without the transformer (its spring removed, so its mass is not on the car). Den
    /// Hartog's Ω_n is the primary's alone; the absorber's mass enters only through μ and the
    /// 1/(1 + μ) tuning, so counting it also in the primary (a rigid transformer) would count it
    /// twice.
    pub primary_f_hz: f64,
    /// Effective (modal) mass of that mode at the car centre, as a fraction of the car mass M:
    /// m_eff = (ψᵀ M̄ ψ)/u_c², u_c = ψ_A + (1 − π/2) ψ_B. The transformer pushes on one point,
    /// so it "sees" only the part of the car mass that moves with the bending mode there: m_eff
    /// is the single mass at the centre with the mode's kinetic energy.
    pub effective_mass_ratio: f64,
    /// μ = m_g / m_eff.
    pub mass_ratio: f64,
    /// Optimum tuning f_g = f_primary/(1 + μ), Hz.
    pub fg_hz: f64,
    /// Optimum damping as this crate's n_g = c_g/(2 M_g ω_g): √(3μ / (8 (1 + μ))), which is
    /// (1 + μ) times Den Hartog's c/c_c = √(3μ / (8 (1 + μ)³)) (module doc).
    pub ng: f64,
}

/// Den Hartog's tuning ω_a/Ω_n = 1/(1 + μ) and Brock's damping, as the absorber's own damping
/// ratio c/(2 m ω_a) = √(3μ / (8 (1 + μ))).
fn classical_optimum(mu: f64) -> (f64, f64) {
    (1.0 / (1.0 + mu), (3.0 * mu / (8.0 * (1.0 + mu))).sqrt())
}

/// The car's bending mode without the transformer: with f_g = 0 the transformer is decoupled,
/// and the bending mode is the one with the largest mass-normalised ψ_B.
fn primary_mode(p: &CarParameters) -> Mode {
    let bare = CarParameters {
        fg_hz: 0.0,
        ng: 0.0,
        ..*p
    };
    Response::new(&bare)
        .modes()
        .into_iter()
        .max_by(|a, b| a.shape[1].abs().total_cmp(&b.shape[1].abs()))
        .expect("the car has three modes")
}

/// Den Hartog's optimum transformer for the car `p` (its f_g and n_g are not used; W_g > 0).
pub fn den_hartog(p: &CarParameters) -> TunedAbsorber {
    let mode = primary_mode(p);
    let s = mode.shape;
    let uc = s[0] + CENTRE_SHAPE * s[1];
    let modal_mass = (s.transpose() * p.matrices().mass * s)[(0, 0)];
    let effective_mass_ratio = modal_mass / (uc * uc);
    let mass_ratio = p.mass_ratio() / effective_mass_ratio;
    let (tuning, ng) = classical_optimum(mass_ratio);
    TunedAbsorber {
        primary_f_hz: mode.f_hz,
        effective_mass_ratio,
        mass_ratio,
        fg_hz: tuning * mode.f_hz,
        ng,
    }
}

/// What a minimax absorber holds down over frequency: the primary's displacement (Den Hartog's
/// criterion) or its acceleration (the paper's).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PrimaryResponse {
    /// |x₁/x_st|.
    Displacement,
    /// ω²|x₁|/(Ω_n² x_st) = g² |x₁/x_st|.
    Acceleration,
}

/// The gain of Den Hartog's undamped primary (mass 1, stiffness 1, Ω_n = 1) under a harmonic
/// force, with an absorber of mass ratio `mu`, frequency ratio `f` = ω_a/Ω_n and own damping
/// ratio `n` = c/(2 m ω_a), at the frequency ratio `g` = ω/Ω_n. With a = μ f² + 2iμ f n g
/// (the absorber's spring and damper),
///
/// ```text
/// x₁/x_st = (a − μ g²) / [(1 + a − g²)(a − μ g²) − a²]
/// ```
///
/// and the acceleration gain is g² |x₁/x_st|. Not finite (an undamped resonance hit exactly)
/// counts as +∞.
pub fn primary_gain(mu: f64, f: f64, n: f64, g: f64, response: PrimaryResponse) -> f64 {
    let a = Complex64::new(mu * f * f, 2.0 * n * mu * f * g);
    let d22 = a - mu * g * g;
    let d11 = 1.0 + a - g * g;
    let x = (d22 / (d11 * d22 - a * a)).norm();
    let y = match response {
        PrimaryResponse::Displacement => x,
        PrimaryResponse::Acceleration => g * g * x,
    };
    if y.is_nan() {
        f64::INFINITY
    } else {
        y
    }
}

/// Frequency ratios g = ω/Ω_n over which [`absorber_peak_gain`] scans, and its scan points:
/// both peaks lie near g = 1 for any μ ≤ 1; beyond g = 3 the displacement gain falls as 1/g²
/// and the acceleration gain tends to 1, below its peaks.
const GAIN_SCAN_MAX: f64 = 3.0;
const GAIN_SCAN_POINTS: usize = 1500;

/// The largest gain over frequency, max_g [`primary_gain`]: a scan of 0 ≤ g ≤ 3, each interior
/// local maximum refined by Brent's method (to 1e-10 in g), the scan's ends included.
pub fn absorber_peak_gain(mu: f64, f: f64, n: f64, response: PrimaryResponse) -> f64 {
    let gain = |g: f64| primary_gain(mu, f, n, g, response);
    let step = GAIN_SCAN_MAX / GAIN_SCAN_POINTS as f64;
    let y: Vec<f64> = (0..=GAIN_SCAN_POINTS)
        .map(|i| gain(i as f64 * step))
        .collect();
    let mut top = y[0].max(y[GAIN_SCAN_POINTS]);
    for i in 1..GAIN_SCAN_POINTS {
        if y[i] > y[i - 1] && y[i] >= y[i + 1] {
            let g = i as f64 * step;
            let (_, v) = brent_minimise(|g| -gain(g), g - step, g + step, 1e-10);
            top = top.max(y[i]).max(-v);
        }
    }
    top
}

/// The search box of [`minimax_absorber`]: tuning f = ω_a/Ω_n and damping n.
const MINIMAX_F: [f64; 2] = [0.5, 1.5];
const MINIMAX_N: [f64; 2] = [0.0, 0.6];

/// The minimax absorber of Den Hartog's primary: the tuning f and damping n (the absorber's
/// own ratio, as [`primary_gain`]) that minimise the largest gain over frequency,
/// min_(f,n) max_g gain (H∞ optimum), by Nelder–Mead from Den Hartog's tuning and Brock's
/// damping. Returns (f, n, the largest gain there).
///
/// For the displacement the exact optimum is known in closed form (Nishihara & Asami, J. Vib.
/// Acoust. 124, 2002, 576–582): f = 2/(1 + μ) √(2(16 + 23μ + 9μ² + 2(2 + μ)√(4 + 3μ)) /
/// (3(64 + 80μ + 27μ²))), n = ¼ √((8 + 9μ − 4√(4 + 3μ))/(1 + μ)); Den Hartog's f = 1/(1 + μ)
/// is within 5e-5 of it for μ = 0.113 and Brock's damping, from the fixed-point
/// approximation, 0.5 % below it. For the acceleration there is no such classical form.
pub fn minimax_absorber(mu: f64, response: PrimaryResponse) -> (f64, f64, f64) {
    let (f0, n0) = classical_optimum(mu);
    let to_unit = |v: f64, [lo, hi]: [f64; 2]| (v - lo) / (hi - lo);
    let from_unit = |u: f64, [lo, hi]: [f64; 2]| lo + (hi - lo) * u;
    let mut peak = |u: &[f64]| {
        absorber_peak_gain(
            mu,
            from_unit(u[0], MINIMAX_F),
            from_unit(u[1], MINIMAX_N),
            response,
        )
    };
    let start = [to_unit(f0, MINIMAX_F), to_unit(n0, MINIMAX_N)];
    let (u, v) = nelder_mead(&mut peak, &start, 0.02, 1e-10, 4000);
    (from_unit(u[0], MINIMAX_F), from_unit(u[1], MINIMAX_N), v)
}

/// A minimax absorber for a car's transformer: the numerical optimum of [`minimax_absorber`]
/// on the primary (the bare car's bending mode) and mass ratio of [`den_hartog`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MinimaxAbsorber {
    /// What is minimised over frequency.
    pub minimises: PrimaryResponse,
    /// The primary's natural frequency, Hz (as [`TunedAbsorber::primary_f_hz`]).
    pub primary_f_hz: f64,
    /// μ = m_g / m_eff (as [`TunedAbsorber::mass_ratio`]).
    pub mass_ratio: f64,
    /// The optimum f_g, Hz.
    pub fg_hz: f64,
    /// The optimum n_g = c_g/(2 M_g ω_g), this crate's (the absorber's own) damping ratio.
    pub ng: f64,
    /// The largest gain over frequency there: |x₁/x_st|, or ω²|x₁|/(Ω_n² x_st).
    pub peak_gain: f64,
}

/// The minimax optimum of the transformer on the car `p` for `response`: for the displacement
/// the exact form of Den Hartog's optimum, for the acceleration the one the paper's criterion
/// corresponds to (f_g ≈ 4.93 Hz, n_g ≈ 0.20 for the paper's car, against Den Hartog's
/// 4.68 Hz; docs/model.md §11.6).
pub fn den_hartog_minimax(p: &CarParameters, response: PrimaryResponse) -> MinimaxAbsorber {
    let a = den_hartog(p);
    let (f, ng, peak_gain) = minimax_absorber(a.mass_ratio, response);
    MinimaxAbsorber {
        minimises: response,
        primary_f_hz: a.primary_f_hz,
        mass_ratio: a.mass_ratio,
        fg_hz: f * a.primary_f_hz,
        ng,
        peak_gain,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::car::Location;
    use nalgebra::Matrix3;
    use num_complex::Complex64;
    use std::f64::consts::PI;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    /// |x₁/x_st| of an undamped primary (mass 1, stiffness 1) under a harmonic force, with an
    /// absorber of mass μ, frequency ratio f and own damping ratio n, at frequency ratio g.
    fn primary_gain(mu: f64, f: f64, n: f64, g: f64) -> f64 {
        let absorber = Complex64::new(mu * f * f, 2.0 * n * mu * f * g);
        let d11 = 1.0 + absorber - g * g;
        let d22 = absorber - mu * g * g;
        (d22 / (d11 * d22 - absorber * absorber)).norm()
    }

    /// Local maxima (x, y) of `y(x)` sampled at `n` + 1 points over [lo, hi].
    fn maxima(y: impl Fn(f64) -> f64, lo: f64, hi: f64, n: usize) -> Vec<(f64, f64)> {
        let xs: Vec<f64> = (0..=n)
            .map(|i| lo + (hi - lo) * i as f64 / n as f64)
            .collect();
        let ys: Vec<f64> = xs.iter().map(|&x| y(x)).collect();
        (1..n)
            .filter(|&i| ys[i] > ys[i - 1] && ys[i] >= ys[i + 1])
            .map(|i| (xs[i], ys[i]))
            .collect()
    }

    /// Where two gain curves (dampings n1, n2) cross over 0.5 ≤ g ≤ 1.5, by bisection.
    fn crossings(mu: f64, f: f64, n1: f64, n2: f64) -> Vec<f64> {
        let d = |g: f64| primary_gain(mu, f, n1, g) - primary_gain(mu, f, n2, g);
        let grid: Vec<f64> = (0..=1000).map(|i| 0.5 + i as f64 * 1e-3).collect();
        grid.windows(2)
            .filter(|w| d(w[0]) * d(w[1]) < 0.0)
            .map(|w| {
                let (mut a, mut b) = (w[0], w[1]);
                for _ in 0..60 {
                    let m = 0.5 * (a + b);
                    if d(a) * d(m) <= 0.0 {
                        b = m;
                    } else {
                        a = m;
                    }
                }
                0.5 * (a + b)
            })
            .collect()
    }

    #[test]
    fn two_dof_absorber_has_equal_fixed_points_and_nearly_equal_peaks() {
        for mu in [0.05, 0.1, 0.2] {
            let (f, n) = classical_optimum(mu);
            let height = (1.0 + 2.0 / mu).sqrt();
            // The fixed points: curves at any two dampings cross at the same two g, equally high
            // (Brock's abscissas g² = (1 ∓ √(μ/(2+μ)))/(1 + μ)).
            let pq = crossings(mu, f, 0.5 * n, 2.0 * n);
            assert_eq!(pq.len(), 2, "μ = {mu}: {pq:?}");
            let pq_other = crossings(mu, f, 0.1 * n, 5.0 * n);
            let root = (mu / (2.0 + mu)).sqrt();
            for (k, (&g, sign)) in pq.iter().zip([-1.0, 1.0]).enumerate() {
                assert!(
                    (g - pq_other[k]).abs() < 1e-9,
                    "μ = {mu}: {pq:?} {pq_other:?}"
                );
                assert!((g * g - (1.0 + sign * root) / (1.0 + mu)).abs() < 1e-9);
                let y = primary_gain(mu, f, n, g);
                assert!((y / height - 1.0).abs() < 1e-9, "μ = {mu}: {y} vs {height}");
            }
            // At Brock's damping the two maxima are nearly equal and just above P and Q. The
            // tolerances reject n_g = c/c_c taken literally (a (1 + μ) error in the damping).
            let peaks = maxima(|g| primary_gain(mu, f, n, g), 0.5, 1.5, 100_000);
            assert_eq!(peaks.len(), 2, "μ = {mu}: {peaks:?}");
            let (y1, y2) = (peaks[0].1, peaks[1].1);
            assert!((y1 / y2 - 1.0).abs() < 2.5e-3, "μ = {mu}: {peaks:?}");
            for y in [y1, y2] {
                assert!(
                    y >= height && y / height - 1.0 < 5e-3,
                    "μ = {mu}: {y} vs {height}"
                );
            }
        }
    }

    #[test]
    fn paper_car_reference_is_near_the_paper_optimum() {
        let p = CarParameters::PAPER;
        let a = den_hartog(&p);
        println!("Den Hartog reference for the paper's car: {a:?}");
        assert!((a.fg_hz - 4.65).abs() < 0.3, "{a:?}");
        assert!((a.ng - 0.18).abs() < 0.05, "{a:?}");
        // Den Hartog's own form of the damping, c/c_c = √(3μ/(8(1+μ)³)), times ω_a/Ω_n.
        let mu = a.mass_ratio;
        let c_over_cc = (3.0 * mu / (8.0 * (1.0 + mu).powi(3))).sqrt();
        assert!((a.ng - c_over_cc * a.primary_f_hz / a.fg_hz).abs() < 1e-12);
        assert!((mu - p.mass_ratio() / a.effective_mass_ratio).abs() < 1e-15);

        // By hand: the bare car's 2×2 problem det(K − λM) = 0, K = [ω_s², ζω_s²; ζω_s²,
        // ζ²ω_s² + ω_B²/4], M = diag(1, m_B), its upper root and ψ = (−K₁₂/(K₁₁ − λ), 1).
        let (ws2, wb2, z, mb) = (
            (2.0 * PI * p.fs_hz).powi(2),
            (2.0 * PI * p.fb_hz).powi(2),
            p.zeta(),
            PI * PI / 8.0 - 1.0,
        );
        let (k11, k12, k22) = (ws2, z * ws2, z * z * ws2 + wb2 / 4.0);
        let (qa, qb, qc) = (mb, -(k11 * mb + k22), k11 * k22 - k12 * k12);
        let lambda = (-qb + (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);
        let psi_a = -k12 / (k11 - lambda);
        let uc = psi_a + CENTRE_SHAPE;
        let m_eff = (psi_a * psi_a + mb) / (uc * uc);
        assert!(
            (a.effective_mass_ratio - m_eff).abs() < 1e-9,
            "{a:?} vs {m_eff}"
        );
        assert!((a.primary_f_hz - lambda.sqrt() / (2.0 * PI)).abs() < 1e-9);

        // Without suspension stiffness the mode is pure bending: m_eff/M = m_B/(1 − π/2)².
        let free = den_hartog(&CarParameters { fs_hz: 1e-6, ..p });
        let pure = mb / (CENTRE_SHAPE * CENTRE_SHAPE);
        assert!((free.effective_mass_ratio - pure).abs() < 1e-9, "{free:?}");
        let f_free = (wb2 / (4.0 * mb)).sqrt() / (2.0 * PI);
        assert!((free.primary_f_hz - f_free).abs() < 1e-9, "{free:?}");
    }

    #[test]
    fn three_dof_car_with_the_reference_absorber() {
        let p = CarParameters::PAPER;
        let a = den_hartog(&p);
        let tuned = |ns| CarParameters {
            fg_hz: a.fg_hz,
            ng: a.ng,
            ns,
            ..p
        };

        // Den Hartog's setting inside the 3-DOF model: n_s = 0, a harmonic force M̄ψ that drives
        // only the bare car's bending mode ψ, the centre's displacement. Two peaks, but not equal:
        // the transformer also drives the bounce mode, which the classical primary lacks.
        let m = tuned(0.0).matrices();
        let psi = primary_mode(&p).shape;
        let force = (m.mass * psi).map(Complex64::from);
        let centre = |f_hz: f64| {
            let w = 2.0 * PI * f_hz;
            let d: Matrix3<Complex64> = m.stiffness.zip_zip_map(&m.mass, &m.damping, |k, ms, c| {
                Complex64::new(k - w * w * ms, w * c)
            });
            let x = d.lu().solve(&force).expect("damped, so regular");
            (x[0] + CENTRE_SHAPE * x[1]).norm()
        };
        let peaks = maxima(centre, 3.0, 7.0, 40_000);
        assert_eq!(peaks.len(), 2, "{peaks:?}");
        let ratio = peaks[1].1 / peaks[0].1;
        println!("force on the bending mode, n_s = 0: peaks {peaks:?}, upper/lower {ratio:.3}");
        assert!((ratio - 1.0).abs() < 0.15, "{peaks:?}");

        // Track input, the centre's acceleration (Fig. 3). At the paper's n_s = 0.085 two peaks
        // within 15 %; as n_s → 0 the upper one vanishes: above the bending frequency the bounce
        // mode's response at the centre is in antiphase with the bending mode's and partly
        // cancels it.
        let scan = |ns| {
            let r = Response::new(&tuned(ns));
            maxima(
                |f| r.transfer_function(f, Location::Centre),
                3.0,
                7.0,
                40_000,
            )
        };
        let peaks = scan(0.085);
        assert_eq!(peaks.len(), 2, "{peaks:?}");
        let ratio = peaks[1].1 / peaks[0].1;
        println!("track input, n_s = 0.085: peaks {peaks:?}, upper/lower {ratio:.3}");
        assert!((ratio - 1.0).abs() < 0.15, "{peaks:?}");
        let peaks = scan(0.0);
        println!("track input, n_s = 0: peaks {peaks:?}");
        assert_eq!(peaks.len(), 1, "{peaks:?}");
    }

    /// Nishihara & Asami's exact minimax (H∞) optimum of the primary's displacement: (f, n).
    fn nishihara_asami(mu: f64) -> (f64, f64) {
        let r = (4.0 + 3.0 * mu).sqrt();
        let f = 2.0 / (1.0 + mu)
            * (2.0 * (16.0 + 23.0 * mu + 9.0 * mu * mu + 2.0 * (2.0 + mu) * r)
                / (3.0 * (64.0 + 80.0 * mu + 27.0 * mu * mu)))
                .sqrt();
        let n = 0.25 * ((8.0 + 9.0 * mu - 4.0 * r) / (1.0 + mu)).sqrt();
        (f, n)
    }

    /// The primary's gain from the assembled 2×2 system (a second method for
    /// [`primary_gain`]): M = diag(1, μ), K and C of the primary's spring and the absorber.
    fn gain_by_solve(mu: f64, f: f64, n: f64, g: f64, response: PrimaryResponse) -> f64 {
        let (ka, ca) = (mu * f * f, 2.0 * n * mu * f);
        let m = nalgebra::Matrix2::new(1.0, 0.0, 0.0, mu);
        let k = nalgebra::Matrix2::new(1.0 + ka, -ka, -ka, ka);
        let c = nalgebra::Matrix2::new(ca, -ca, -ca, ca);
        let d = k.zip_zip_map(&m, &c, |k, m, c| Complex64::new(k - g * g * m, g * c));
        let x = d
            .lu()
            .solve(&nalgebra::Vector2::new(
                Complex64::new(1.0, 0.0),
                0.0.into(),
            ))
            .expect("damped, so regular")[0]
            .norm();
        match response {
            PrimaryResponse::Displacement => x,
            PrimaryResponse::Acceleration => g * g * x,
        }
    }

    #[test]
    fn the_minimax_routine_reproduces_den_hartogs_closed_form_for_the_displacement() {
        for mu in [0.05, 0.113, 0.2] {
            let (f, n, peak) = minimax_absorber(mu, PrimaryResponse::Displacement);
            let (f_dh, n_brock) = classical_optimum(mu);
            let (f_na, n_na) = nishihara_asami(mu);
            println!("μ = {mu}: minimax f = {f:.6}, n = {n:.6}, peak {peak:.5}; Den Hartog f = {f_dh:.6}, Brock n = {n_brock:.6}; exact f = {f_na:.6}, n = {n_na:.6}");
            // Den Hartog's tuning to 1e-3, and the exact H∞ optimum (of which his is the
            // fixed-point approximation) to 1e-5 and 1e-4.
            assert!((f / f_dh - 1.0).abs() < 1e-3, "μ = {mu}: {f} vs {f_dh}");
            assert!((f / f_na - 1.0).abs() < 1e-5, "μ = {mu}: {f} vs {f_na}");
            assert!((n / n_na - 1.0).abs() < 1e-4, "μ = {mu}: {n} vs {n_na}");
            // Brock's damping is the approximation's: within 1 %, but below the exact one.
            assert!(
                n > n_brock && n / n_brock - 1.0 < 1e-2,
                "μ = {mu}: {n} vs {n_brock}"
            );
            // The fixed points' height √(1 + 2/μ) bounds any tuning's peak from below; the
            // optimum is just above it.
            let height = (1.0 + 2.0 / mu).sqrt();
            assert!(
                peak >= height && peak / height - 1.0 < 5e-3,
                "{peak} vs {height}"
            );
        }
        // On the paper's car: the same as den_hartog's tuning to 1e-3.
        let p = CarParameters::PAPER;
        let d = den_hartog_minimax(&p, PrimaryResponse::Displacement);
        assert!((d.fg_hz / den_hartog(&p).fg_hz - 1.0).abs() < 1e-3, "{d:?}");
        assert!((d.ng / den_hartog(&p).ng - 1.0).abs() < 1e-2, "{d:?}");
    }

    #[test]
    fn the_acceleration_minimax_of_the_paper_car_and_a_brute_grid() {
        let p = CarParameters::PAPER;
        let a = den_hartog_minimax(&p, PrimaryResponse::Acceleration);
        println!("acceleration minimax for the paper's car: {a:?}");
        assert_eq!(a.minimises, PrimaryResponse::Acceleration);
        assert!((a.primary_f_hz - 5.21).abs() < 0.005, "{a:?}");
        assert!((a.mass_ratio - 0.113).abs() < 0.0005, "{a:?}");
        assert!((a.fg_hz - 4.93).abs() < 0.01, "{a:?}");
        assert!((a.ng - 0.20).abs() < 0.01, "{a:?}");
        let (mu, acc) = (a.mass_ratio, PrimaryResponse::Acceleration);
        let (f, n) = (a.fg_hz / a.primary_f_hz, a.ng);

        // The gain formula against the assembled 2×2 solve.
        for g in [0.3, 0.9, 1.0, 1.1, 2.0] {
            let (x, y) = (
                super::primary_gain(mu, f, n, g, acc),
                gain_by_solve(mu, f, n, g, acc),
            );
            assert!((x / y - 1.0).abs() < 1e-12, "g = {g}: {x} vs {y}");
        }
        // At a two-peak minimax optimum the two peaks are equally high (found here by a fine
        // scan of the 2×2 solve, not by the routine's own peak search).
        let peaks = maxima(|g| gain_by_solve(mu, f, n, g, acc), 0.5, 1.5, 100_000);
        assert_eq!(peaks.len(), 2, "{peaks:?}");
        assert!((peaks[0].1 / peaks[1].1 - 1.0).abs() < 1e-4, "{peaks:?}");
        assert!((peaks[0].1.max(peaks[1].1) / a.peak_gain - 1.0).abs() < 1e-6);

        // A brute grid of (f, n) around it: nothing lower, and its best cell next to it.
        let (df, dn) = (5e-4, 1e-3);
        let mut best = (f64::INFINITY, 0.0, 0.0);
        for i in -20..=20 {
            for j in -20..=20 {
                let (fi, nj) = (f + i as f64 * df, n + j as f64 * dn);
                let v = absorber_peak_gain(mu, fi, nj, acc);
                if v < best.0 {
                    best = (v, fi, nj);
                }
            }
        }
        assert!(best.0 >= a.peak_gain * (1.0 - 1e-9), "{best:?} vs {a:?}");
        assert!((best.1 - f).abs() <= 1.5 * df && (best.2 - n).abs() <= 1.5 * dn);
        // The displacement optimum's tuning is not the acceleration's: 0.25 Hz apart.
        let d = den_hartog_minimax(&p, PrimaryResponse::Displacement);
        assert!(a.fg_hz - d.fg_hz > 0.2, "{a:?} vs {d:?}");
    }
}
