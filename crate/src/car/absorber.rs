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
}
