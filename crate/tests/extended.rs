//! The extended car (issue 11) against the paper's 3-DOF core, closed forms, energy balance,
//! second methods for its eigenvalues and responses, hand calculations of the presets' modes,
//! and the issue's independent rms numbers. Runs natively and in wasm.
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use railcar::extended::{
    acceleration_g, bounce_input_factor, pitch_input_factor, Dof, ExtParameter, ExtendedCar,
    ExtendedResponse, ManchesterVehicle1, ResponsePoint,
};
use railcar::integrate;
use railcar::rms_acceleration;
use railcar::Response;
use railcar::{mode_shape, CarParameters, Location, CENTRE_SHAPE, FT_S_PER_MPH, GRAVITY_FT_S2};
use railcar::{Band, RandomInput};
use railcar::{TrackInput, TrackSpectrum};
use std::f64::consts::PI;

const I: Complex64 = Complex64::new(0.0, 1.0);

fn grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
        .collect()
}

fn response(car: &ExtendedCar) -> ExtendedResponse {
    ExtendedResponse::new(car).expect("a valid car")
}

/// |a − b| ≤ tol · scale.
fn close(a: Complex64, b: Complex64, scale: f64, tol: f64) -> bool {
    (a - b).norm() <= tol * scale
}

#[test]
fn the_paper_limit_equals_the_3_dof_core() {
    // No delay, massless rigid bogies, n_B = 0, x_g = L/2: the paper's model at every x and at
    // the transformer, whatever the (unexcited) pitch radius and the axle spacing.
    let base = CarParameters::PAPER;
    let cars = [
        base,
        CarParameters {
            fg_hz: 3.7,
            ng: 0.05,
            ns: 0.3,
            ..base
        },
        CarParameters {
            length_ft: 70.0,
            truck_ft: 9.0,
            fb_hz: 8.0,
            ..base
        },
    ];
    for (c, p) in cars.iter().enumerate() {
        let paper = Response::new(p);
        for ext in [
            ExtendedCar::from_paper(*p),
            ExtendedCar {
                pitch_radius_ft: 20.0,
                axle_spacing_ft: 8.5,
                ..ExtendedCar::from_paper(*p)
            },
        ] {
            assert!(ext.is_paper_model());
            let r = response(&ext);
            let l = p.length_ft;
            let mut locations = vec![Location::End, Location::Centre, Location::Transformer];
            locations.extend([0.0, 7.3, p.truck_ft, 30.0, 0.5 * l, 60.0, l].map(Location::Point));
            for f in grid(0.02, 20.0, 500) {
                let qp = paper.amplitudes(f);
                let qe = r.amplitudes(f);
                // Relative to the terms summed at the point, |Q_A| + |φ(x) Q_B| (|Q_g| at the
                // transformer): a point's own value may be a near-cancellation of the two.
                let size_at = |loc: Location| {
                    let phi = match loc {
                        Location::End => 1.0,
                        Location::Centre => CENTRE_SHAPE,
                        // the transformer's own motion is small above its resonance: relative
                        // to the response vector
                        Location::Transformer => return qp.norm(),
                        Location::Point(x) => mode_shape(x / l),
                    };
                    qp[0].norm() + phi.abs() * qp[1].norm()
                };
                for &loc in &locations {
                    let want = paper.displacement(&qp, loc);
                    let size = size_at(loc);
                    let got = r.displacement(&qe, loc.into());
                    assert!(
                        close(got, want, size, 1e-12),
                        "car {c} {loc:?} at {f} Hz: {got} vs {want}"
                    );
                }
                // The rear end is the front end's mirror.
                let end = paper.displacement(&qp, Location::End);
                let rear = r.displacement(&qe, ResponsePoint::RearEnd);
                assert!(close(rear, end, size_at(Location::End), 1e-12), "{f} Hz");
                // and the acceleration is the paper's transfer function.
                let tf = paper.transfer_function(f, Location::Centre);
                let got = r.transfer_function(f, ResponsePoint::Centre);
                let size = size_at(Location::Centre) * (2.0 * PI * f).powi(2) / GRAVITY_FT_S2;
                assert!((got - tf).abs() <= 1e-12 * size, "{f} Hz: {got} vs {tf}");
            }
        }
    }
}

/// The pitch per ft of antisymmetric input (front +1, rear −1) of a body on two secondaries
/// ±d from its centre: J θ̈ + 2c_s d² θ̇ + 2k_s d² θ = −2d (k_s u + c_s u̇), per unit mass
/// (k_s/M = ω_s²/2, c_s/M = n_s ω_s, J/M = r²).
fn pitch_per_antisymmetric_input(p: &CarParameters, r_ft: f64, f_hz: f64) -> Complex64 {
    let w = 2.0 * PI * f_hz;
    let ws = 2.0 * PI * p.fs_hz;
    let d = 0.5 * p.length_ft - p.truck_ft;
    let spring = 0.5 * ws * ws + I * w * p.ns * ws;
    -2.0 * d * spring / (2.0 * d * d * spring - w * w * r_ft * r_ft)
}

#[test]
fn a_symmetric_car_splits_into_delayed_bounce_and_pitch() {
    // The issue's closed form: with the rear truck's input delayed by τ, the centre, bending
    // and transformer respond to (1 + e^(−iωτ))/2 times the paper's in-phase response, the
    // pitch to (1 − e^(−iωτ))/2 times the one-degree-of-freedom pitch response, and the ends
    // are their sums ∓ (L/2) θ.
    let p = CarParameters::PAPER;
    let paper = Response::new(&p);
    for speed in [40.0, 110.0, 160.0] {
        let ext = ExtendedCar::paper_with_pitch_and_delay(speed);
        let r = response(&ext);
        let tau = 60.0 / (speed * FT_S_PER_MPH);
        assert!((ext.truck_delay_s() - tau).abs() < 1e-15);
        assert!((r.delays_s()[1] - tau).abs() < 1e-15);
        let (iz, ith, ib, ig) = (
            r.dof_index(Dof::BodyBounce).unwrap(),
            r.dof_index(Dof::BodyPitch).unwrap(),
            r.dof_index(Dof::Bending).unwrap(),
            r.dof_index(Dof::Transformer).unwrap(),
        );
        for f in grid(0.02, 15.0, 400) {
            let qp = paper.amplitudes(f);
            let q = r.amplitudes(f);
            let bounce = bounce_input_factor(f, tau);
            let pitch = pitch_input_factor(f, tau)
                * pitch_per_antisymmetric_input(&p, ext.pitch_radius_ft, f);
            let scale = qp.norm() + pitch.norm();
            assert!(
                close(q[iz], bounce * qp[0], scale, 1e-12),
                "{speed} mph {f} Hz z"
            );
            assert!(close(q[ib], bounce * qp[1], scale, 1e-12), "{f} Hz q_B");
            assert!(close(q[ig], bounce * qp[2], scale, 1e-12), "{f} Hz g");
            assert!(
                close(q[ith], pitch, scale, 1e-12),
                "{f} Hz θ: {} vs {pitch}",
                q[ith]
            );
            let end = bounce * paper.displacement(&qp, Location::End);
            let centre = bounce * paper.displacement(&qp, Location::Centre);
            let half = 0.5 * p.length_ft;
            let scale = scale * half;
            for (point, want) in [
                (ResponsePoint::Centre, centre),
                (ResponsePoint::FrontEnd, end - half * pitch),
                (ResponsePoint::RearEnd, end + half * pitch),
            ] {
                let got = r.displacement(&q, point);
                assert!(close(got, want, scale, 1e-12), "{point:?} {f} Hz");
            }
        }
    }
}

#[test]
fn a_rigid_car_on_massless_bogies_has_the_closed_form_bounce() {
    // No transformer and the trucks at the nodes of the bending shape (φ(x_t) = 0): the body
    // is a rigid mass on two springs, z = (1 + e^(−iωτ))/2 · (k + iωc)/(k + iωc − ω²M),
    // k = M ω_s², c = 2 n_s M ω_s, and the centre's acceleration is −ω² z / G.
    let l = 85.0;
    let car = CarParameters {
        transformer_weight_lb: 0.0,
        truck_ft: l * (2.0 / PI).asin() / PI,
        ..CarParameters::PAPER
    };
    // (A little bending damping keeps the rounding-level φ(x_t) ≈ 1e-16 from resonating.)
    let ext = ExtendedCar {
        speed_mph: Some(110.0),
        nb: 0.02,
        ..ExtendedCar::from_paper(car)
    };
    let r = response(&ext);
    assert_eq!(r.dof_count(), 3);
    let tau = ext.truck_delay_s();
    let ws = 2.0 * PI * car.fs_hz;
    let (iz, ith, ib) = (
        r.dof_index(Dof::BodyBounce).unwrap(),
        r.dof_index(Dof::BodyPitch).unwrap(),
        r.dof_index(Dof::Bending).unwrap(),
    );
    for f in grid(0.02, 15.0, 300) {
        let w = 2.0 * PI * f;
        let spring = ws * ws + I * w * 2.0 * car.ns * ws;
        let z = bounce_input_factor(f, tau) * spring / (spring - w * w);
        let theta = pitch_input_factor(f, tau)
            * pitch_per_antisymmetric_input(&car, ext.pitch_radius_ft, f);
        let q = r.amplitudes(f);
        assert!(close(q[iz], z, z.norm(), 1e-12), "{f} Hz: {} vs {z}", q[iz]);
        assert!(close(q[ith], theta, theta.norm(), 1e-12), "{f} Hz θ");
        // The bending is excited only through the rounding-level φ(x_t).
        assert!(q[ib].norm() < 1e-9 * z.norm(), "{f} Hz: q_B {}", q[ib]);
        let want = acceleration_g(f, z);
        let got = r.acceleration(f, ResponsePoint::Centre);
        assert!(
            close(got, want, want.norm(), 1e-10),
            "{f} Hz: {got} vs {want}"
        );
        // the transformer output without a transformer is the body at x_g = L/2.
        let tr = r.acceleration(f, ResponsePoint::Transformer);
        assert!(close(tr, got, got.norm(), 1e-15));
        let front = acceleration_g(f, z - 0.5 * l * theta);
        let scale = acceleration_g(f, z).norm() + acceleration_g(f, 0.5 * l * theta).norm();
        let got = r.acceleration(f, ResponsePoint::FrontEnd);
        assert!(close(got, front, scale, 1e-10), "{f} Hz front");
    }
}

#[test]
fn the_response_is_the_sum_of_the_delayed_axle_responses() {
    let ext = ExtendedCar::manchester_benchmark_1(110.0);
    let r = response(&ext);
    assert_eq!(r.axle_count(), 4);
    for f in [0.3, 1.1, 4.0, 7.4, 9.6, 14.0] {
        for point in ResponsePoint::MAIN
            .into_iter()
            .chain([ResponsePoint::Body(20.0)])
        {
            let hk = r.axle_accelerations(f, point);
            let sum: Complex64 = (0..4)
                .map(|k| hk[k] * Complex64::from_polar(1.0, -2.0 * PI * f * r.delays_s()[k]))
                .sum();
            let h = r.acceleration(f, point);
            assert!(
                close(h, sum, hk.iter().map(|v| v.norm()).sum(), 1e-12),
                "{point:?} {f} Hz"
            );
        }
    }
}

/// Cars that exercise every branch: the presets and bogies with and without pitch or delay.
fn test_cars() -> Vec<ExtendedCar> {
    let mut cars: Vec<ExtendedCar> = ExtendedCar::presets(110.0).map(|(_, c)| c).to_vec();
    let m = ExtendedCar::manchester_benchmark_1(60.0);
    cars.push(ExtendedCar {
        speed_mph: None,
        axle_spacing_ft: 0.0,
        ..m
    });
    cars.push(ExtendedCar {
        car: CarParameters::PAPER,
        bogie_weight_lb: 12_000.0,
        bogie_radius_ft: 3.0,
        axle_spacing_ft: 8.5,
        fp_hz: 5.0,
        np: 0.2,
        nb: 0.02,
        transformer_x_ft: 30.0,
        ..ExtendedCar::paper_with_pitch_and_delay(110.0)
    });
    cars.push(ExtendedCar {
        axle_spacing_ft: 8.5,
        transformer_x_ft: 60.0,
        ..ExtendedCar::paper_with_pitch_and_delay(80.0)
    });
    cars
}

/// The full damping and stiffness matrices on y = (q, s).
fn full(r: &ExtendedResponse) -> (DMatrix<f64>, DMatrix<f64>) {
    let m = r.matrices();
    let (n, na) = (m.mass.nrows(), m.axle_x_ft.len());
    let build = |qq: &DMatrix<f64>, qs: &DMatrix<f64>, ss: &DMatrix<f64>| {
        DMatrix::from_fn(n + na, n + na, |i, j| match (i < n, j < n) {
            (true, true) => qq[(i, j)],
            (true, false) => -qs[(i, j - n)],
            (false, true) => -qs[(j, i - n)],
            (false, false) => ss[(i - n, j - n)],
        })
    };
    (
        build(&m.damping, &m.input_damping, &m.ground_damping),
        build(&m.stiffness, &m.input_stiffness, &m.ground_stiffness),
    )
}

#[test]
fn the_track_puts_in_the_power_the_dampers_dissipate() {
    // Passivity: the mean power the dampers dissipate, ½ ω² yᴴ C_f y over y = (Q, s), is
    // non-negative, and it equals the mean power the track puts in through the axles,
    // ½ Re(F_s · conj(iω s)) with F_s = (K_f + iω C_f)[s, :] y (energy balance over a cycle).
    for car in test_cars() {
        let r = response(&car);
        let (cf, kf) = full(&r);
        let eig = cf.clone().symmetric_eigen().eigenvalues;
        assert!(
            eig.min() >= -1e-9 * eig.max(),
            "C_f is not semi-definite: {eig}"
        );
        let (n, na) = (r.dof_count(), r.axle_count());
        for i in 0..=80 {
            let f = 0.01 * 10f64.powf(i as f64 / 20.0);
            let w = 2.0 * PI * f;
            let q = r.amplitudes(f);
            let y = DVector::from_fn(n + na, |i, _| {
                if i < n {
                    q[i]
                } else {
                    Complex64::from_polar(1.0, -w * r.delays_s()[i - n])
                }
            });
            let cfc = cf.map(Complex64::from);
            let dissipated = 0.5 * w * w * (y.adjoint() * &cfc * &y)[(0, 0)].re;
            let force = (kf.map(Complex64::from) + cfc * Complex64::new(0.0, w)) * &y;
            let input: f64 = (n..n + na)
                .map(|k| 0.5 * (force[k] * (I * w * y[k]).conj()).re)
                .sum();
            // The track's power is the real part of a sum dominated by the springs' reactive
            // power at low frequency: compare to within rounding of that sum.
            let reactive: f64 = (n..n + na)
                .map(|k| 0.5 * force[k].norm() * w * y[k].norm())
                .sum();
            assert!(dissipated >= 0.0, "{f} Hz: {dissipated}");
            assert!(
                (input - dissipated).abs() <= 1e-9 * dissipated + 1e-12 * reactive,
                "{f} Hz: track {input} vs dampers {dissipated} (reactive {reactive})"
            );
        }
    }
}

/// det D(λ) = 0 for D = λ²M + λC + K, by Newton's method on ln det: λ ← λ − 1/tr(D⁻¹ D').
fn newton_root(
    m: &DMatrix<f64>,
    c: &DMatrix<f64>,
    k: &DMatrix<f64>,
    start: Complex64,
) -> Complex64 {
    let (m, c, k) = (
        m.map(Complex64::from),
        c.map(Complex64::from),
        k.map(Complex64::from),
    );
    let mut lam = start;
    for _ in 0..50 {
        let d = &m * (lam * lam) + &c * lam + &k;
        let dd = &m * (2.0 * lam) + &c;
        let Some(inv) = d.try_inverse() else {
            return lam;
        };
        let step = 1.0 / (inv * dd).trace();
        lam -= step;
        if step.norm() < 1e-15 * lam.norm() {
            break;
        }
    }
    lam
}

#[test]
fn the_complex_eigenvalues_solve_the_quadratic_eigenproblem() {
    for car in test_cars() {
        let r = response(&car);
        let mat = r.matrices();
        let n = r.dof_count();
        let lambdas = r.eigenvalues().expect("converged");
        assert_eq!(lambdas.len(), 2 * n);
        // Σλ = trace A = −tr(M⁻¹C), Πλ = det A = det(M⁻¹K).
        let minv = mat.mass.map_diagonal(|v| 1.0 / v);
        let trace: f64 = (0..n).map(|i| -mat.damping[(i, i)] * minv[i]).sum();
        let sum: Complex64 = lambdas.iter().sum();
        let size: f64 = lambdas.iter().map(|l| l.norm()).sum();
        assert!((sum.re - trace).abs() < 1e-10 * size && sum.im.abs() < 1e-10 * size);
        let det_mk = (DMatrix::from_diagonal(&minv) * &mat.stiffness).determinant();
        let ln_prod: f64 = lambdas.iter().map(|l| l.norm().ln()).sum();
        assert!(
            (ln_prod - det_mk.ln()).abs() < 1e-9,
            "{ln_prod} vs {}",
            det_mk.ln()
        );
        // Each is a root of det(λ²M + λC + K) that Newton's method, started nearby, returns
        // to; and each mode's shape is its null vector.
        for l in &lambdas {
            let root = newton_root(
                &mat.mass,
                &mat.damping,
                &mat.stiffness,
                *l * Complex64::new(1.0 + 1e-4, 1e-4),
            );
            assert!((root - l).norm() < 1e-9 * l.norm(), "{l} vs Newton {root}");
        }
        let modes = r.modes();
        let count: usize = modes
            .iter()
            .map(|m| if m.oscillatory { 2 } else { 1 })
            .sum();
        assert_eq!(count, 2 * n);
        for m in &modes {
            let lam = m.eigenvalue;
            let d = mat.mass.map(Complex64::from) * (lam * lam)
                + mat.damping.map(Complex64::from) * lam
                + mat.stiffness.map(Complex64::from);
            let v = DVector::from_vec(m.shape.clone());
            let residual = (&d * &v).norm() / (d.norm() * v.norm());
            assert!(residual < 1e-12, "mode {} Hz residual {residual}", m.f_hz);
            assert!((m.f_hz - lam.norm() / (2.0 * PI)).abs() < 1e-12 * m.f_hz);
            assert!(m.damping_ratio > 0.0 && m.damping_ratio <= 1.0, "{m:?}");
        }
    }
}

fn undamped(car: &ExtendedCar) -> ExtendedCar {
    ExtendedCar {
        car: CarParameters {
            ns: 0.0,
            ng: 0.0,
            ..car.car
        },
        nb: 0.0,
        np: 0.0,
        ..*car
    }
}

#[test]
fn undamped_modes_match_the_symmetric_eigenproblem() {
    // Without damping, the state matrix's eigenvalues are ±iω_k with ω_k² the eigenvalues of
    // M^(−1/2) K M^(−1/2) (a symmetric problem, another algorithm).
    for car in test_cars() {
        let r = response(&undamped(&car));
        let mat = r.matrices();
        let s = DMatrix::from_diagonal(&mat.mass.map_diagonal(|v| 1.0 / v.sqrt()));
        let mut want: Vec<f64> = (&s * &mat.stiffness * &s)
            .symmetric_eigen()
            .eigenvalues
            .iter()
            .map(|v| v.sqrt() / (2.0 * PI))
            .collect();
        want.sort_by(f64::total_cmp);
        let modes = r.modes();
        assert_eq!(modes.len(), want.len());
        for (m, w) in modes.iter().zip(&want) {
            assert!(m.oscillatory && m.damping_ratio.abs() < 1e-9, "{m:?}");
            assert!((m.f_hz - w).abs() < 1e-9 * w, "{} vs {w}", m.f_hz);
        }
    }
    // and the paper's car: the 3-DOF core's undamped frequencies plus the pitch
    // f_θ = f_s (L/2 − x_t)/r.
    let p = CarParameters::PAPER;
    let r = response(&undamped(&ExtendedCar::paper()));
    let mut want = Response::new(&p).natural_frequencies_hz().to_vec();
    want.push(p.fs_hz * 30.0 / (85.0 / 12f64.sqrt()));
    want.sort_by(f64::total_cmp);
    for (m, w) in r.modes().iter().zip(&want) {
        assert!((m.f_hz - w).abs() < 1e-9 * w, "{} vs {w}", m.f_hz);
    }
}

#[test]
fn modal_superposition_and_the_first_order_system_give_the_response() {
    // Second and third methods: X(ω) = Φ diag(1/(iω − λ_j)) Φ⁻¹ u with the 2n complex modes
    // φ_j = (v_j, λ_j v_j), and the direct solve of (iω − A) X = u, u = (0, M⁻¹ F(ω)).
    for car in test_cars() {
        let r = response(&car);
        let n = r.dof_count();
        let mat = r.matrices();
        let mut lambdas = Vec::new();
        let mut vectors = Vec::new();
        for m in r.modes() {
            let v = DVector::from_vec(m.shape.clone());
            lambdas.push(m.eigenvalue);
            vectors.push(v.clone());
            if m.oscillatory {
                lambdas.push(m.eigenvalue.conj());
                vectors.push(v.map(|x| x.conj()));
            }
        }
        let phi = DMatrix::from_fn(2 * n, 2 * n, |i, j| {
            if i < n {
                vectors[j][i]
            } else {
                lambdas[j] * vectors[j][i - n]
            }
        });
        let phi_inv = phi.clone().try_inverse().expect("independent modes");
        let a = r.state_matrix().map(Complex64::from);
        for f in [0.2, 0.9, 1.2, 2.5, 4.6, 5.5, 7.0, 9.5, 12.0] {
            let w = 2.0 * PI * f;
            let force = r.excitation(f);
            let u = DVector::from_fn(2 * n, |i, _| {
                if i < n {
                    Complex64::new(0.0, 0.0)
                } else {
                    force[i - n] / mat.mass[(i - n, i - n)]
                }
            });
            let modal = phi_inv.clone() * &u;
            let modal = DVector::from_fn(2 * n, |j, _| modal[j] / (I * w - lambdas[j]));
            let x_modal = &phi * modal;
            let x_direct = (DMatrix::identity(2 * n, 2 * n) * (I * w) - &a)
                .lu()
                .solve(&u)
                .expect("not at a pole");
            let q = r.amplitudes(f);
            let q = DVector::from_fn(n, |i, _| q[i]);
            let scale = q.norm();
            for i in 0..n {
                assert!(close(x_modal[i], q[i], scale, 1e-8), "modal {f} Hz dof {i}");
                assert!(
                    close(x_direct[i], q[i], scale, 1e-11),
                    "direct {f} Hz dof {i}"
                );
                // the velocities are iω times the displacements.
                assert!(close(x_direct[i + n], I * w * q[i], w * scale, 1e-11));
            }
        }
    }
}

#[test]
fn entering_the_free_free_bending_frequency_is_the_same_car() {
    let p = ExtendedCar::paper_with_pitch_and_delay(110.0);
    let measured = ExtendedCar {
        fb_free_free_hz: Some(p.car.fb_hz * 0.25f64.sqrt() / (PI * PI / 8.0 - 1.0).sqrt()),
        car: CarParameters {
            fb_hz: 77.0,
            ..p.car
        },
        ..p
    };
    assert!((measured.free_free_bending_hz() - 5.171424).abs() < 1e-6);
    assert!((measured.paper_fb_hz() - 5.0).abs() < 1e-12);
    let (a, b) = (response(&p), response(&measured));
    for f in grid(0.1, 15.0, 50) {
        for point in ResponsePoint::MAIN {
            let (x, y) = (a.acceleration(f, point), b.acceleration(f, point));
            assert!(close(x, y, x.norm(), 1e-12), "{f} Hz");
        }
    }
}

/// rms acceleration over 0–10 Hz, g, on FRA class `class` at `speed_mph`.
fn rms_fra(car: &ExtendedCar, class: u8, speed_mph: f64, points: [ResponsePoint; 3]) -> [f64; 3] {
    let r = response(car);
    let track = TrackInput {
        spectrum: TrackSpectrum::Fra { class },
        speed_mph,
    };
    let breaks = r.quadrature_breaks(0.0, 10.0);
    let res = integrate(
        |f| {
            let phi = if f > 0.0 {
                track.psd_ft2_per_hz(f)
            } else {
                0.0
            };
            let mut h = [Complex64::new(0.0, 0.0); 3];
            r.accelerations(f, &points, &mut h);
            h.map(|v| v.norm_sqr() * phi)
        },
        &breaks,
        1e-10,
        4000,
    );
    assert!(res.converged);
    res.value.map(f64::sqrt)
}

#[test]
fn the_issues_independent_case_fra4_at_110_mph() {
    // Trucks 60 ft apart, the rear one delayed by 60 ft / V, rigid pitch r = L/√12: 0.203 g at
    // the front end, 0.064 g at the centre, 0.231 g at the rear end over 0–10 Hz (the issue's
    // independent calculation, given to three decimals).
    let points = [
        ResponsePoint::FrontEnd,
        ResponsePoint::Centre,
        ResponsePoint::RearEnd,
    ];
    let got = rms_fra(
        &ExtendedCar::paper_with_pitch_and_delay(110.0),
        4,
        110.0,
        points,
    );
    for (g, want) in got.iter().zip([0.203, 0.064, 0.231]) {
        assert!((g - want).abs() <= 0.0006, "{got:?}");
    }
    // The paper's model for the same input: 0.140 g at both ends and 0.130 g at the centre
    // (README: 0.1397 and 0.1298 on the library spectrum), as the 3-DOF core's own rms
    // quadrature gives.
    let paper = rms_fra(&ExtendedCar::paper(), 4, 110.0, points);
    let core = rms_acceleration(
        &Response::new(&CarParameters::PAPER),
        &RandomInput::Track(TrackInput {
            spectrum: TrackSpectrum::Fra { class: 4 },
            speed_mph: 110.0,
        }),
        Band::RMS,
        &[Location::End, Location::Centre],
    );
    let (end, centre) = (core[0].rms_g.unwrap(), core[1].rms_g.unwrap());
    assert!(
        (end - 0.1397).abs() < 5e-5 && (centre - 0.1298).abs() < 5e-5,
        "{end} {centre}"
    );
    eprintln!("FRA 4, 110 mph, 0-10 Hz: extended {got:?}, paper model {paper:?}");
    for (g, want) in paper.iter().zip([end, centre, end]) {
        assert!(
            (g / want - 1.0).abs() < 1e-7,
            "{paper:?} vs {end}, {centre}"
        );
    }
}

/// The mode whose kinetic energy m_i |v_i|² is largest in `dof`, among `modes`.
fn dominated_by<'a>(
    r: &ExtendedResponse,
    modes: &'a [railcar::extended::ExtMode],
    dof: Dof,
) -> Vec<&'a railcar::extended::ExtMode> {
    let mat = r.matrices();
    let i = r.dof_index(dof).expect("the car has it");
    modes
        .iter()
        .filter(|m| {
            // Near ties count for both: a symmetric car's bogie-bounce modes share their energy
            // equally between the two bogies (to 2e-8 in the computed shapes of the Manchester
            // coach, whose two bogie-bounce modes are 0.3 % apart).
            let energy = |k: usize| mat.mass[(k, k)] * m.shape[k].norm_sqr();
            (0..r.dof_count()).all(|k| energy(k) <= energy(i) * (1.0 + 1e-6))
        })
        .collect()
}

#[test]
fn the_presets_modes_match_hand_calculations() {
    // The paper's car with pitch: the pitch is a one-degree-of-freedom mode,
    // f_θ = f_s d/r = 1.2226 Hz with d = L/2 − x_t = 30 ft, r = L/√12, and ζ_θ = n_s d/r.
    let car = ExtendedCar::paper_with_pitch_and_delay(110.0);
    let r = response(&car);
    let modes = r.modes();
    let pitch = dominated_by(&r, &modes, Dof::BodyPitch);
    assert_eq!(pitch.len(), 1);
    let ratio = 30.0 / car.pitch_radius_ft;
    assert!((pitch[0].f_hz - ratio).abs() < 1e-10, "{pitch:?}");
    assert!((pitch[0].f_hz - 1.2226).abs() < 1e-4);
    assert!((pitch[0].damping_ratio - 0.085 * ratio).abs() < 1e-10);

    // The Manchester vehicle 1 (undamped, SI): body bounce on the secondary in series with
    // the two axles' primaries, k_e = k_s·2k_p/(k_s + 2k_p) per truck, f = √(2k_e/M)/2π;
    // pitch √(2k_e d²/I)/2π, d = 9.5 m; bogie bounce on primary + secondary with the body
    // fixed, √((2k_p + k_s)/m_t)/2π; bogie pitch √(2k_p a²/I_t)/2π, a = 1.28 m; bending
    // √(ω_ff² + 2k_e φ(x_t)²/m_B) with the free-free 9.5 Hz.
    let v = ManchesterVehicle1::VALUES;
    let d = ManchesterVehicle1::derived();
    assert!((d.fs_hz - 1.166835).abs() < 1e-6, "{d:?}");
    assert!((d.ns - 0.1704986).abs() < 1e-7);
    assert!((d.fp_hz - 6.818752).abs() < 1e-6);
    assert!((d.np - 0.0714058).abs() < 1e-7);
    assert!((d.truck_ft - 3.0 / 0.3048).abs() < 1e-12);
    let (ks, kp) = (2.0 * v.secondary_n_m_per_side, 2.0 * v.primary_n_m_per_box);
    let ke = ks * 2.0 * kp / (ks + 2.0 * kp);
    let hz = |w2: f64| w2.sqrt() / (2.0 * PI);
    let bounce = hz(2.0 * ke / v.body_kg);
    let pitch = hz(2.0 * ke * 9.5 * 9.5 / v.body_pitch_kg_m2);
    let bogie_bounce = hz((2.0 * kp + ks) / v.bogie_kg);
    let bogie_pitch = hz(2.0 * kp * 1.28 * 1.28 / v.bogie_pitch_kg_m2);
    let phi_t = 1.0 - 0.5 * PI * (PI * 3.0 / 25.0).sin();
    let mb = (PI * PI / 8.0 - 1.0) * v.body_kg;
    let bending = hz((2.0 * PI * 9.5f64).powi(2) + 2.0 * ke * phi_t * phi_t / mb);
    let car = undamped(&ExtendedCar::manchester_benchmark_1(110.0));
    let r = response(&car);
    assert_eq!(r.dof_count(), 7);
    let modes = r.modes();
    let check = |dof: Dof, want: f64, tol: f64| {
        let found = dominated_by(&r, &modes, dof);
        assert!(!found.is_empty(), "{dof:?}");
        for m in found {
            assert!(
                (m.f_hz / want - 1.0).abs() < tol,
                "{dof:?}: {} Hz vs {want} Hz",
                m.f_hz
            );
        }
    };
    check(Dof::BodyBounce, bounce, 0.01);
    check(Dof::BodyPitch, pitch, 0.01);
    check(Dof::Bending, bending, 0.01);
    check(Dof::BogieBounce(0), bogie_bounce, 0.02);
    check(Dof::BogieBounce(1), bogie_bounce, 0.02);
    check(Dof::BogiePitch(0), bogie_pitch, 1e-9);
    check(Dof::BogiePitch(1), bogie_pitch, 1e-9);
    // The damped preset: the bending mode's damping is its structural 1.5 % (scaled by
    // ω_ff/ω) plus what the two secondary dampers at φ(x_t) add,
    // ζ ≈ [2 n_B √(k_B m_B) + 2 c_s φ(x_t)²] / (2 m_B ω).
    let damped = response(&ExtendedCar::manchester_benchmark_1(110.0));
    let modes = damped.modes();
    for m in &modes {
        eprintln!(
            "Manchester 1: {:.4} Hz, damping {:.4}",
            m.f_hz, m.damping_ratio
        );
    }
    let bend = dominated_by(&damped, &modes, Dof::Bending);
    assert_eq!(bend.len(), 1);
    let w = 2.0 * PI * bend[0].f_hz;
    let wff = 2.0 * PI * 9.5;
    let cs = 2.0 * v.secondary_n_s_m_per_side;
    let zeta = (2.0 * 0.015 * mb * wff + 2.0 * cs * phi_t * phi_t) / (2.0 * mb * w);
    assert!(
        (bend[0].damping_ratio / zeta - 1.0).abs() < 0.05,
        "{:?} vs {zeta}",
        bend[0]
    );
    assert!(bend[0].f_hz > 9.0 && bend[0].f_hz < 10.0);
}

#[test]
fn validation_names_the_field_and_its_range() {
    let p = ExtendedCar::paper_with_pitch_and_delay(110.0);
    let err = |c: ExtendedCar| ExtendedResponse::new(&c).unwrap_err();
    let e = err(ExtParameter::Nb.with(&p, -0.1));
    assert_eq!(e.field, "nb");
    assert!(e.message.contains("0 ≤ value ≤ 10"), "{e}");
    let e = err(ExtParameter::AxleSpacing.with(&p, 30.0));
    assert_eq!(e.field, "axle_spacing_ft");
    assert!(e.message.contains("≤ 25"), "{e}");
    let e = err(ExtParameter::TransformerX.with(&p, 90.0));
    assert_eq!(e.field, "transformer_x_ft");
    assert!(e.message.contains("85"), "{e}");
    assert_eq!(
        err(ExtParameter::PitchRadius.with(&p, 0.0)).field,
        "pitch_radius_ft"
    );
    assert_eq!(err(ExtParameter::Fp.with(&p, f64::NAN)).field, "fp");
    let e = err(ExtendedCar {
        speed_mph: Some(0.0),
        ..p
    });
    assert_eq!(e.field, "speed");
    assert!(e.message.contains("300"), "{e}");
    assert_eq!(
        err(ExtendedCar {
            fb_free_free_hz: Some(-1.0),
            ..p
        })
        .field,
        "fb_free_free"
    );
    let e = err(ExtendedCar {
        bogie_weight_lb: 5000.0,
        axle_spacing_ft: 8.0,
        bogie_radius_ft: 0.0,
        ..p
    });
    assert_eq!(e.field, "bogie_radius_ft");
    let e = err(ExtendedCar {
        car: CarParameters {
            truck_ft: 50.0,
            ..p.car
        },
        ..p
    });
    assert_eq!(e.field, "truck_ft");
    // No transformer is allowed here (not in the paper's model), a negative weight is not.
    let mut none = p;
    none.car.transformer_weight_lb = 0.0;
    assert!(none.validate().is_ok());
    none.car.transformer_weight_lb = -1.0;
    assert_eq!(none.validate().unwrap_err().field, "tr_lb");
    assert_eq!(
        ExtParameter::from_key("bogie_lb"),
        Some(ExtParameter::BogieWeight)
    );
    for (_, c) in ExtendedCar::presets(110.0) {
        c.validate().expect("presets are valid");
    }
}

#[test]
fn the_defaults_and_the_geometry() {
    let e = ExtendedCar::from_paper(CarParameters::PAPER);
    assert!((e.pitch_radius_ft - 85.0 / 12f64.sqrt()).abs() < 1e-12);
    assert_eq!(
        (
            e.nb,
            e.transformer_x_ft,
            e.bogie_weight_lb,
            e.axle_spacing_ft
        ),
        (0.0, 42.5, 0.0, 0.0)
    );
    assert_eq!(e.speed_mph, None);
    assert_eq!(e.axle_positions_ft(), vec![12.5, 72.5]);
    assert_eq!(e.axle_delays_s(), vec![0.0, 0.0]);
    let m = ExtendedCar::manchester_benchmark_1(100.0);
    let x = m.axle_positions_ft();
    let ft = |v: f64| v / 0.3048;
    let want = [3.0 - 1.28, 3.0 + 1.28, 22.0 - 1.28, 22.0 + 1.28].map(ft);
    for (a, b) in x.iter().zip(want) {
        assert!((a - b).abs() < 1e-12, "{x:?}");
    }
    let v = 100.0 * FT_S_PER_MPH;
    for (t, xk) in m.axle_delays_s().iter().zip(&x) {
        assert!((t - (xk - x[0]) / v).abs() < 1e-15);
    }
    let r = response(&m);
    assert_eq!(
        r.dofs(),
        &[
            Dof::BodyBounce,
            Dof::BodyPitch,
            Dof::Bending,
            Dof::BogieBounce(0),
            Dof::BogiePitch(0),
            Dof::BogieBounce(1),
            Dof::BogiePitch(1)
        ]
    );
    // The acceleration is −ω² X / G.
    let a = acceleration_g(2.0, Complex64::new(1.0, 0.0));
    assert!((a.re + (4.0 * PI).powi(2) / GRAVITY_FT_S2).abs() < 1e-12);
}
