//! The data of the extended car's figures (issue 11): transfer functions at the front end,
//! centre, rear end and transformer (Fig. 3), the geometric filters of the trucks' delay, the
//! modes, the sweeps of one parameter (Figs. 4–6, 9–11), rms and comfort against train speed
//! (Figs. 12, 14) and along the car (Figs. 13a–b).
//!
//! The axles' delays: a car with a speed ([`ExtendedCar::speed_mph`] set) is run with the
//! delay of the speed it is shown at: its own speed for sine input and the paper's per-unit-K
//! input, the track's speed for a track input, each speed of a speed sweep. A car without a
//! speed has the delay off everywhere (the paper's in-phase input), so that the paper's car
//! with the delay off gives the paper model's figures.
//!
//! The rms integrals of the figures are taken to [`FIGURE_REL_TOL`] (a figure needs 1e-6 on
//! the rms), the same adaptive Gauss–Kronrod quadrature as [`crate::rms_acceleration`] started
//! from pieces cut at f_k (1 ± 3ζ_k) around every mode.

use crate::analysis::extended::{peak_grid, peaks_of_samples};
use crate::analysis::{
    integrate_pieces_values, sperling_from_weighted_ms, sperling_weighting, wk_weighting, Peak,
    PEAK_F_TOL,
};
use crate::car::extended::{
    bounce_input_factor, pitch_input_factor, quadrature_breaks_of, Dof, ExtMode, ExtendedCar,
    ExtendedResponse, ResponsePoint,
};
use crate::car::{mode_shape, Location};
use crate::error::InputError;
use crate::excitation::{Band, Input, RandomInput, TrackInput};
use crate::numeric::{lin_space, Batched, MAX_NODES_PER_CALL};
use crate::study::fast::PointEvaluator;
use crate::study::figure_data::comfort_speeds_mph;
use crate::study::sweeps::{peak_sweep_of, rms_sweep_of};
use crate::study::{
    CarComfort, ComfortSpeedFigure, FigureSettings, PeakSweep, RmsSweep, SeatQuantity, Sweep,
    SPEED_RANGE_MPH,
};
use crate::units::{FT_S_PER_MPH, M_S2_PER_G};
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// Relative tolerance of the figures' mean-square integrals, on the quadrature's error
/// *estimate*. A figure needs its values to 1e-6, not the reproduction's
/// [`crate::RMS_REL_TOL`] = 1e-9; QUADPACK's estimate ((200 |K − G| / s)^1.5, see
/// [`crate::integrate`]) is conservative by orders of magnitude on these smooth integrands: at
/// 1e-2 the rms values of Figs. 10a, 10b and 11 (41 values each) agree with the 1e-9 ones to
/// 3.0e-7 or better for the paper's car (in the extended model), the extended car with the
/// delay and the Manchester coach on the paper's spectrum and FRA class 4 (1.4e-7 at 3e-3,
/// 1.2e-8 at 1e-3, which took 5 % more work for the extended car's figures, session 9).
/// `the_figures_looser_tolerance_agrees_with_the_reproductions` in tests/extended_figures.rs
/// asserts 1e-6 for the paper's car and those two.
pub const FIGURE_REL_TOL: f64 = 1e-2;

/// Relative tolerance of a draft's mean-square integrals (a figure drawn while a control moves
/// and redrawn at [`FIGURE_REL_TOL`] when it stops), on the error estimate: a draft needs its
/// values to a fraction of a pixel, 1e-4 of the axis (a pixel of a 500-px plot is 2e-3). At
/// this estimate the values of those sweeps agree with the 1e-9 ones to 2.2e-5 or better (3.2e-6
/// at 3e-2; `a_drafts_tolerances_keep_it_within_a_pixel` in tests/extended_figures.rs asserts
/// 1e-4).
pub const DRAFT_REL_TOL: f64 = 1e-1;

/// The paper's [`Location`]s standing for the extended car's [`ResponsePoint::MAIN`] in the
/// sweep figures' data: the car end for the front end, a point at x = L for the rear end.
pub fn ext_locations(car: &ExtendedCar) -> [Location; 4] {
    [
        Location::End,
        Location::Centre,
        Location::Point(car.car.length_ft),
        Location::Transformer,
    ]
}

/// `car` at `speed_mph` when its delay is on (a speed set), else unchanged (delay off).
pub fn ext_car_at_speed(car: &ExtendedCar, speed_mph: f64) -> ExtendedCar {
    ExtendedCar {
        speed_mph: car.speed_mph.map(|_| speed_mph),
        ..*car
    }
}

/// `car` at the speed of a track input when its delay is on; unchanged for the paper's
/// per-unit-K input (the car's own speed) or with the delay off.
pub fn ext_car_for_input(car: &ExtendedCar, input: &RandomInput) -> ExtendedCar {
    match input {
        RandomInput::Track(t) => ext_car_at_speed(car, t.speed_mph),
        RandomInput::Paper(_) => *car,
    }
}

/// Fig. 3 of the extended car: |H| in g per ft of track at the car's speed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExtTransferCurves {
    pub f_hz: Vec<f64>,
    pub front_end: Vec<f64>,
    pub centre: Vec<f64>,
    pub rear_end: Vec<f64>,
    pub transformer: Vec<f64>,
}

/// The transfer functions at [`ResponsePoint::MAIN`] at `points` frequencies over `band`.
pub fn ext_transfer_curves(
    car: &ExtendedCar,
    band: Band,
    points: usize,
) -> Result<ExtTransferCurves, InputError> {
    let r = ExtendedResponse::new(car)?;
    let f_hz = lin_space(band.lo_hz, band.hi_hz, points);
    let mut out = ExtTransferCurves {
        f_hz: Vec::new(),
        front_end: Vec::with_capacity(points),
        centre: Vec::with_capacity(points),
        rear_end: Vec::with_capacity(points),
        transformer: Vec::with_capacity(points),
    };
    for &f in &f_hz {
        let [a, b, c, d] = r.transfer_functions4(f);
        out.front_end.push(a);
        out.centre.push(b);
        out.rear_end.push(c);
        out.transformer.push(d);
    }
    out.f_hz = f_hz;
    Ok(out)
}

/// Fig. 3's transfer functions of the extended car at [`figure_curve_points`] frequencies over
/// the peak band.
pub fn ext_figure_transfer_curves(
    car: &ExtendedCar,
    s: &FigureSettings,
) -> Result<ExtTransferCurves, InputError> {
    ext_transfer_curves(car, s.peak_band, figure_curve_points(s))
}

/// Frequencies of a figure's transfer-function curve: as for the paper's Fig. 3.
pub fn figure_curve_points(s: &FigureSettings) -> usize {
    (s.points * 15 / 2).clamp(301, 1501)
}

/// The bounce filter |(1 + e^(−iωτ))/2|² = cos²(ωτ/2) of two inputs τ apart.
pub fn bounce_filter(f_hz: f64, delay_s: f64) -> f64 {
    bounce_input_factor(f_hz, delay_s).norm_sqr()
}

/// The pitch filter |(1 − e^(−iωτ))/2|² = sin²(ωτ/2) of two inputs τ apart.
pub fn pitch_filter(f_hz: f64, delay_s: f64) -> f64 {
    pitch_input_factor(f_hz, delay_s).norm_sqr()
}

/// The frequencies in `band` where two inputs `spacing_ft` apart at `speed_mph` cancel in
/// bounce, f = (2k + 1) V/(2l) (`bounce`), or in pitch, f = k V/l (k ≥ 0), Hz.
pub fn filter_zeros_hz(spacing_ft: f64, speed_mph: f64, band: Band, bounce: bool) -> Vec<f64> {
    let base = speed_mph * FT_S_PER_MPH / spacing_ft;
    (0..)
        .map(|k| {
            if bounce {
                (k as f64 + 0.5) * base
            } else {
                k as f64 * base
            }
        })
        .take_while(|&f| f <= band.hi_hz)
        .filter(|&f| f >= band.lo_hz)
        .collect()
}

/// The geometric filters of the trucks' (and a bogie's axles') delay at the car's speed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GeometricFilters {
    pub speed_mph: f64,
    /// Truck-centre distance l = L − 2x_t, ft; τ = l/V.
    pub truck_spacing_ft: f64,
    /// Axle spacing 2a, ft (0: one input per truck, no wheelbase filter).
    pub axle_spacing_ft: f64,
    pub f_hz: Vec<f64>,
    /// cos²(ωτ/2): what reaches the car's bounce (and bending, and a central transformer).
    pub bounce: Vec<f64>,
    /// sin²(ωτ/2): what reaches the car's pitch.
    pub pitch: Vec<f64>,
    /// cos²(ωτ_a/2), τ_a = 2a/V: a bogie's mean of its two axles (with an axle spacing).
    pub wheelbase: Option<Vec<f64>>,
    /// Where the bounce input vanishes, f = (2k + 1)V/(2l), Hz.
    pub bounce_zeros_hz: Vec<f64>,
    /// Where the pitch input vanishes, f = kV/l, Hz.
    pub pitch_zeros_hz: Vec<f64>,
    /// Where a bogie's axles cancel, f = (2k + 1)V/(2·2a), Hz.
    pub wheelbase_zeros_hz: Vec<f64>,
}

/// The geometric filters over `band` at `points` frequencies; refused (naming the figure)
/// when the car has no speed (the delay off: no filter).
pub fn geometric_filters(
    car: &ExtendedCar,
    band: Band,
    points: usize,
) -> Result<GeometricFilters, InputError> {
    car.validate()?;
    let Some(v) = car.speed_mph else {
        return Err(InputError::new(
            "figure",
            "figure filters needs the car's speed (the trucks' delay l/V): with the delay off \
             every axle is in phase, the bounce filter is 1 and the pitch filter 0",
        ));
    };
    let l = car.car.length_ft - 2.0 * car.car.truck_ft;
    let tau = car.truck_delay_s();
    let f_hz = lin_space(band.lo_hz, band.hi_hz, points);
    let two_a = car.axle_spacing_ft;
    let tau_a = two_a / (v * FT_S_PER_MPH);
    Ok(GeometricFilters {
        speed_mph: v,
        truck_spacing_ft: l,
        axle_spacing_ft: two_a,
        bounce: f_hz.iter().map(|&f| bounce_filter(f, tau)).collect(),
        pitch: f_hz.iter().map(|&f| pitch_filter(f, tau)).collect(),
        wheelbase: (two_a > 0.0).then(|| f_hz.iter().map(|&f| bounce_filter(f, tau_a)).collect()),
        bounce_zeros_hz: filter_zeros_hz(l, v, band, true),
        pitch_zeros_hz: filter_zeros_hz(l, v, band, false),
        wheelbase_zeros_hz: if two_a > 0.0 {
            filter_zeros_hz(two_a, v, band, true)
        } else {
            Vec::new()
        },
        f_hz,
    })
}

/// One mode of the car drawn along x: the body's deflection and the masses under it, scaled
/// so that the largest drawn displacement is 1, at the phase where it peaks.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModeLine {
    /// Natural frequency |λ|/2π, Hz (as [`ExtMode::f_hz`]).
    pub f_hz: f64,
    pub damping_ratio: f64,
    pub oscillatory: bool,
    /// The coordinate with the largest share of the mode's kinetic energy m_i |q_i|².
    pub dominant: Dof,
    /// The body's deflection z(x) = z + (x − L/2)θ + φ(x) q_B at [`ModeFigure::x_ft`].
    pub body: Vec<f64>,
    /// The transformer's displacement at its x_g: (x_g ft, value).
    pub transformer: Option<(f64, f64)>,
    /// The bogies' displacement under each axle (at the truck centre for one axle per truck):
    /// (x ft, value).
    pub bogies: Vec<(f64, f64)>,
}

/// The mode-shape figure's data.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModeFigure {
    pub length_ft: f64,
    pub x_ft: Vec<f64>,
    /// Ascending in natural frequency, one per [`ExtendedResponse::modes`].
    pub modes: Vec<ModeLine>,
}

/// The body's deflection at `x_ft`, the transformer's (x_g, value) and the bogies' (x, value)
/// under each axle (at the truck centre for one axle per truck) in mode `m` of `car` (`r` its
/// response), complex.
#[allow(clippy::type_complexity)] // the three parts of a drawn mode, as ModeLine has them
fn mode_points(
    car: &ExtendedCar,
    r: &ExtendedResponse,
    m: &ExtMode,
    x_ft: &[f64],
) -> (
    Vec<Complex64>,
    Option<(f64, Complex64)>,
    Vec<(f64, Complex64)>,
) {
    let l = car.car.length_ft;
    let axles = car.axle_positions_ft();
    let centres = [car.car.truck_ft, l - car.car.truck_ft];
    let body: Vec<Complex64> = x_ft.iter().map(|&x| r.mode_deflection(m, x)).collect();
    let transformer = r
        .dof_index(Dof::Transformer)
        .map(|i| (car.transformer_x_ft, m.shape[i]));
    let mut bogies = Vec::new();
    for (j, &xc) in centres.iter().enumerate() {
        let Some(ib) = r.dof_index(Dof::BogieBounce(j)) else {
            continue;
        };
        match r.dof_index(Dof::BogiePitch(j)) {
            Some(ip) => {
                let per = axles.len() / 2;
                for &xa in &axles[j * per..(j + 1) * per] {
                    bogies.push((xa, m.shape[ib] + (xa - xc) * m.shape[ip]));
                }
            }
            None => bogies.push((xc, m.shape[ib])),
        }
    }
    (body, transformer, bogies)
}

/// The largest of a mode's drawn displacements (1 if all vanish): dividing the shape by it
/// makes the largest 1, at the phase where it peaks.
fn largest_drawn(
    body: &[Complex64],
    transformer: &Option<(f64, Complex64)>,
    bogies: &[(f64, Complex64)],
) -> Complex64 {
    body.iter()
        .chain(transformer.iter().map(|t| &t.1))
        .chain(bogies.iter().map(|b| &b.1))
        .copied()
        .max_by(|a, b| a.norm().total_cmp(&b.norm()))
        .filter(|b| b.norm() > 0.0)
        .unwrap_or(Complex64::new(1.0, 0.0))
}

/// Mode `m`'s shape scaled as the mode figure draws it (its largest displacement along the
/// body at `x_ft`, the transformer and the bogies 1, at the phase where it peaks).
pub fn normalised_mode_shape(
    car: &ExtendedCar,
    r: &ExtendedResponse,
    m: &ExtMode,
    x_ft: &[f64],
) -> Vec<Complex64> {
    let (body, transformer, bogies) = mode_points(car, r, m, x_ft);
    let big = largest_drawn(&body, &transformer, &bogies);
    m.shape.iter().map(|v| v / big).collect()
}

/// Every mode of `car` drawn along the car at `points` positions.
pub fn mode_figure(car: &ExtendedCar, points: usize) -> Result<ModeFigure, InputError> {
    let r = ExtendedResponse::new(car)?;
    let l = car.car.length_ft;
    let x_ft = lin_space(0.0, l, points);
    let mass = r.matrices().mass;
    let modes = r
        .modes()
        .iter()
        .map(|m| {
            let (body, transformer, bogies) = mode_points(car, &r, m, &x_ft);
            let big = largest_drawn(&body, &transformer, &bogies);
            let real = |v: Complex64| (v / big).re;
            let dominant = (0..r.dof_count())
                .max_by(|&a, &b| {
                    let e = |i: usize| mass[(i, i)] * m.shape[i].norm_sqr();
                    e(a).total_cmp(&e(b))
                })
                .map_or(Dof::BodyBounce, |i| r.dofs()[i]);
            ModeLine {
                f_hz: m.f_hz,
                damping_ratio: m.damping_ratio,
                oscillatory: m.oscillatory,
                dominant,
                body: body.into_iter().map(real).collect(),
                transformer: transformer.map(|(x, v)| (x, real(v))),
                bogies: bogies.into_iter().map(|(x, v)| (x, real(v))).collect(),
            }
        })
        .collect();
    Ok(ModeFigure {
        length_ft: l,
        x_ft,
        modes,
    })
}

/// Points integrated together (one solve of the car per frequency serves them all).
const CHUNK: usize = 8;

/// Mean squares ∫_band w(f)² |H(f)|² φ(f) df at each point, g² (per unit K for the paper's
/// input), to the relative tolerance `rel_tol`, from the car's `modes` (computed once: they do
/// not depend on the delay); `None` where an undamped mode in the band moves the point.
#[allow(clippy::too_many_arguments)] // the car, its response and modes, and the integral's five
pub fn ext_mean_squares(
    r: &ExtendedResponse,
    car: &ExtendedCar,
    modes: &[ExtMode],
    spectrum: &RandomInput,
    band: Band,
    points: &[ResponsePoint],
    weighting: &dyn Fn(f64) -> f64,
    rel_tol: f64,
) -> Vec<Option<f64>> {
    let breaks = quadrature_breaks_of(modes, band.lo_hz, band.hi_hz);
    let unbounded = r.unbounded_points(modes, band.lo_hz, band.hi_hz, points);
    points
        .chunks(CHUNK)
        .zip(unbounded.chunks(CHUNK))
        .flat_map(|(chunk, moved)| {
            if moved.iter().all(|&m| m) {
                // Every point unbounded: no integral to take (it would not converge).
                return vec![None; chunk.len()];
            }
            let e = PointEvaluator::new(r, car, chunk);
            let n = chunk.len();
            // A rule's 15 frequencies solved together, two at a time
            // (`PointEvaluator::accelerations_many`): the same values as one at a time.
            let integrand = |f_hz: &[f64], out: &mut [[f64; CHUNK]]| {
                let mut all = [Complex64::new(0.0, 0.0); MAX_NODES_PER_CALL * CHUNK];
                let all = &mut all[..f_hz.len() * n];
                e.accelerations_many(f_hz, all);
                for ((o, &f), h_n) in out.iter_mut().zip(f_hz).zip(all.chunks_exact(n)) {
                    let mut h = [Complex64::new(0.0, 0.0); CHUNK];
                    h[..n].copy_from_slice(h_n);
                    let w = spectrum.spectral_weight(f) * weighting(f).powi(2);
                    *o = h.map(|v| v.norm_sqr() * w);
                    // An unbounded point's pole must not drive the refinement of the others.
                    for (o, _) in o.iter_mut().zip(moved).filter(|(_, &m)| m) {
                        *o = 0.0;
                    }
                }
            };
            let res = integrate_pieces_values(Batched(integrand), &breaks, rel_tol);
            moved
                .iter()
                .enumerate()
                .map(|(c, &m)| {
                    let ms = res.value[c];
                    (!m && ms.is_finite()).then_some(ms.max(0.0))
                })
                .collect::<Vec<_>>()
        })
        .collect()
}

/// A_rms (g) at each point to `rel_tol`: √ of [`ext_mean_squares`] with unit weighting.
pub fn ext_rms_at_tol(
    r: &ExtendedResponse,
    car: &ExtendedCar,
    spectrum: &RandomInput,
    band: Band,
    points: &[ResponsePoint],
    rel_tol: f64,
) -> Vec<Option<f64>> {
    ext_mean_squares(
        r,
        car,
        &r.sweep_modes(),
        spectrum,
        band,
        points,
        &|_| 1.0,
        rel_tol,
    )
    .into_iter()
    .map(|v| v.map(f64::sqrt))
    .collect()
}

/// The response quantity of `input` at `f_hz` from the acceleration `h`: |H| (g/ft) for sine
/// input, |H|² φ (g²/Hz) for random input.
fn quantity_of(h: Complex64, phi: Option<f64>) -> f64 {
    match phi {
        // √(re² + im²): no overflow to guard against here, and much cheaper than hypot.
        None => h.norm_sqr().sqrt(),
        Some(phi) => h.norm_sqr() * phi,
    }
}

/// How finely the figures find a peak's value: each is refined from its grid bracket by
/// successive parabolic interpolation on 1/|H| ([`crate::numeric::parabolic_peak`]) until a
/// step raises it by at most this fraction of it (a figure needs 1e-6). Figs. 4, 5, 6 and 9
/// then agree with the analysis's peaks (Brent's method to [`PEAK_F_TOL`] in frequency) to
/// 1e-6 or better (`the_figures_peak_tolerance_agrees_with_the_analysis`).
pub const FIGURE_PEAK_TOL: f64 = 1e-9;

/// How finely a draft finds a peak's value (see [`DRAFT_REL_TOL`]: a draft needs 1e-4).
pub const DRAFT_PEAK_TOL: f64 = 1e-5;

/// Every local maximum of `input`'s response quantity over `band` at each point (at most
/// [`MAX_POINTS_PER_SOLVE`]), as [`crate::extended_analysis::ext_peaks`] finds them (the same
/// grid, the same refinement, the same values when `peak_tol` is 0) but with one solve of the
/// car per grid frequency for all the points, from `modes` computed once. With `peak_tol` > 0
/// each maximum's value is refined to that relative tolerance by successive parabolic
/// interpolation ([`FIGURE_PEAK_TOL`] for the figures; see
/// [`crate::analysis::extended::peaks_of_samples`]), else by Brent's method to [`PEAK_F_TOL`].
pub fn ext_sweep_peaks(
    r: &ExtendedResponse,
    car: &ExtendedCar,
    modes: &[ExtMode],
    input: &Input,
    band: Band,
    points: &[ResponsePoint],
    peak_tol: f64,
) -> Vec<Vec<Peak>> {
    assert!(points.len() <= MAX_POINTS_PER_SOLVE);
    let grid = peak_grid(modes, band);
    let e = PointEvaluator::new(r, car, points);
    // (Not `vec![Vec::with_capacity(..); n]`: its clones would not keep the capacity.)
    let mut ys: Vec<Vec<f64>> = points
        .iter()
        .map(|_| Vec::with_capacity(grid.len()))
        .collect();
    // The grid's frequencies solved together, two at a time (the same values as one at a
    // time: `PointEvaluator::accelerations_many`).
    let n = points.len();
    let mut h = vec![Complex64::new(0.0, 0.0); grid.len() * n];
    e.accelerations_many(&grid, &mut h);
    for (&f, h) in grid.iter().zip(h.chunks_exact(n.max(1))) {
        let phi = input.spectral_weight(f);
        for (y, v) in ys.iter_mut().zip(h) {
            y.push(quantity_of(*v, phi));
        }
    }
    let q = |f: f64, k: usize| quantity_of(e.acceleration(f, k), input.spectral_weight(f));
    ys.iter()
        .enumerate()
        .map(|(p, y)| peaks_of_samples(&grid, y, |i| PEAK_F_TOL * grid[i], peak_tol, |f| q(f, p)))
        .collect()
}

/// Most points [`ext_sweep_peaks`] solves for together.
pub const MAX_POINTS_PER_SOLVE: usize = 4;

/// The car of a sweep value: `car` with the swept paper parameter set to `x`.
fn swept(car: &ExtendedCar, sweep: &Sweep, x: f64) -> ExtendedCar {
    ExtendedCar {
        car: sweep.parameter.with(&car.car, x),
        ..*car
    }
}

/// Figs. 4–6 and 9 for the extended car: every peak of `input`'s response at
/// [`ResponsePoint::MAIN`] (as [`ext_locations`]) as `sweep` varies, at the input's speed, each
/// peak's value refined to `peak_tol` (see [`ext_sweep_peaks`]; the minimisers
/// are refined at the full [`PEAK_F_TOL`]).
pub fn ext_peak_sweep(
    car: &ExtendedCar,
    input: &Input,
    band: Band,
    sweep: &Sweep,
    peak_tol: f64,
) -> Result<PeakSweep, InputError> {
    let car = match input {
        Input::Random(r) => ext_car_for_input(car, r),
        Input::Sine => *car,
    };
    let values = sweep.values();
    let points = ResponsePoint::MAIN;
    let all: Vec<Vec<Vec<Peak>>> = values
        .iter()
        .map(|&x| {
            let c = swept(&car, sweep, x);
            let r = ExtendedResponse::new(&c)?;
            Ok(ext_sweep_peaks(
                &r,
                &c,
                &r.sweep_modes(),
                input,
                band,
                &points,
                peak_tol,
            ))
        })
        .collect::<Result<_, InputError>>()?;
    Ok(peak_sweep_of(
        input,
        band,
        sweep,
        values,
        &ext_locations(&car),
        &all,
        |li, _| {
            move |x: f64| {
                let c = swept(&car, sweep, x);
                ExtendedResponse::new(&c).map_or(f64::INFINITY, |r| {
                    ext_sweep_peaks(&r, &c, &r.sweep_modes(), input, band, &points[li..=li], 0.0)[0]
                        .iter()
                        .map(Peak::magnitude)
                        .fold(0.0, f64::max)
                })
            }
        },
    ))
}

/// Figs. 10a, 10b and 11 for the extended car: A_rms at [`ResponsePoint::MAIN`] (as
/// [`ext_locations`]) as `sweep` varies, at the input's speed, each integral to `rel_tol`.
pub fn ext_rms_sweep(
    car: &ExtendedCar,
    spectrum: &RandomInput,
    band: Band,
    sweep: &Sweep,
    rel_tol: f64,
) -> Result<RmsSweep, InputError> {
    let car = ext_car_for_input(car, spectrum);
    let values = sweep.values();
    let points = ResponsePoint::MAIN;
    let rms_of = |x: f64, pts: &[ResponsePoint]| -> Result<Vec<Option<f64>>, InputError> {
        let c = swept(&car, sweep, x);
        let r = ExtendedResponse::new(&c)?;
        Ok(ext_rms_at_tol(&r, &c, spectrum, band, pts, rel_tol))
    };
    let all: Vec<Vec<Option<f64>>> = values
        .iter()
        .map(|&x| rms_of(x, &points))
        .collect::<Result<_, _>>()?;
    Ok(rms_sweep_of(
        spectrum,
        band,
        sweep,
        values,
        &ext_locations(&car),
        &all,
        |li, _| {
            move |x: f64| {
                rms_of(x, &points[li..=li])
                    .ok()
                    .and_then(|v| v[0])
                    .unwrap_or(f64::INFINITY)
            }
        },
    ))
}

/// Fig. 12 of the extended car: A_rms at [`ResponsePoint::MAIN`] against train speed, the
/// axles' delay re-evaluated at each speed.
#[derive(Clone, Debug, PartialEq)]
pub struct ExtSpeedFigure {
    pub speeds_mph: Vec<f64>,
    /// Per point of [`ResponsePoint::MAIN`], A_rms in g at each speed (`None` if unbounded).
    pub rms_g: Vec<Vec<Option<f64>>>,
    /// A_rms at [`ResponsePoint::MAIN`] for the chosen input.
    pub at_input: Vec<Option<f64>>,
}

/// What a speed sweep evaluates at one speed: one value per point (`None` if unbounded), from
/// the car at that speed, its modes and the track input at that speed.
type PerSpeed<'a> =
    dyn Fn(&ExtendedResponse, &ExtendedCar, &[ExtMode], &RandomInput) -> Vec<Option<f64>> + 'a;

/// `value` of the car at each speed on `track` (the delay of that speed when on), one
/// number per point, regrouped per point. The modes are computed once.
fn ext_across_speeds(
    car: &ExtendedCar,
    track: &crate::excitation::TrackSpectrum,
    speeds_mph: &[f64],
    value: &PerSpeed<'_>,
) -> Result<Vec<Vec<Option<f64>>>, InputError> {
    let modes = ExtendedResponse::new(car)?.modes();
    let per_speed: Vec<Vec<Option<f64>>> = speeds_mph
        .iter()
        .map(|&v| {
            let input = RandomInput::Track(TrackInput {
                spectrum: track.clone(),
                speed_mph: v,
            });
            let c = ext_car_at_speed(car, v);
            let r = ExtendedResponse::new(&c)?;
            Ok(value(&r, &c, &modes, &input))
        })
        .collect::<Result<_, InputError>>()?;
    let n = per_speed.first().map_or(0, Vec::len);
    Ok((0..n)
        .map(|i| per_speed.iter().map(|v| v[i]).collect())
        .collect())
}

/// Fig. 12: the speed sweep on [`FigureSettings::speed_track`] over [`SPEED_RANGE_MPH`] at as
/// many speeds as the paper model's, each integral to `rel_tol`.
pub fn ext_speed_figure(
    car: &ExtendedCar,
    s: &FigureSettings,
    rel_tol: f64,
) -> Result<ExtSpeedFigure, InputError> {
    let count = (s.points / 3).max(11);
    let speeds = lin_space(SPEED_RANGE_MPH[0], SPEED_RANGE_MPH[1], count);
    let band = s.rms_band;
    let rms = |r: &ExtendedResponse, c: &ExtendedCar, modes: &[ExtMode], input: &RandomInput| {
        ext_mean_squares(
            r,
            c,
            modes,
            input,
            band,
            &ResponsePoint::MAIN,
            &|_| 1.0,
            rel_tol,
        )
        .into_iter()
        .map(|v| v.map(f64::sqrt))
        .collect()
    };
    let rms_g = ext_across_speeds(car, &s.speed_track(), &speeds, &rms)?;
    let at = ext_car_for_input(car, &s.spectrum);
    let r = ExtendedResponse::new(&at)?;
    Ok(ExtSpeedFigure {
        speeds_mph: speeds,
        rms_g,
        at_input: rms(&r, &at, &r.modes(), &s.spectrum),
    })
}

/// The positions (fractions of L) whose mean squares fix the quadratic form along the car:
/// the front end, centre and rear end first (their values are then the integrals).
const FIT_AT: [f64; 6] = [0.0, 0.5, 1.0, 0.25, 0.75, 0.125];

/// One comfort quantity along the extended car and at its four points.
#[derive(Clone, Debug, PartialEq)]
pub struct ExtSeatProfile {
    pub x_ft: Vec<f64>,
    pub value: Vec<f64>,
    /// At the front end, centre, rear end and transformer ([`ResponsePoint::MAIN`]).
    pub at_points: [f64; 4],
    /// The transformer's position x_g, ft.
    pub transformer_x_ft: f64,
}

/// Figs. 13a–b of the extended car: `quantity` at every seat on the comfort input (the delay of
/// its speed when on), each integral to `rel_tol`. The body's acceleration at x is
/// v(x)·(z̈, θ̈, q̈_B) with v(x) = (1, x − L/2, φ(x)), so its mean square is a quadratic form
/// v(x)ᵀ S v(x): six integrals (at [`FIT_AT`]) fix S, and with it every seat exactly.
pub fn ext_seat_profile(
    car: &ExtendedCar,
    s: &FigureSettings,
    quantity: SeatQuantity,
    rel_tol: f64,
) -> Result<ExtSeatProfile, InputError> {
    let input = RandomInput::Track(s.comfort_input());
    let car = ext_car_for_input(car, &input);
    let r = ExtendedResponse::new(&car)?;
    let l = car.car.length_ft;
    let n = (s.points / 2).clamp(21, 201) | 1;
    let weighting: &dyn Fn(f64) -> f64 = match quantity {
        SeatQuantity::RmsG => &|_| 1.0,
        SeatQuantity::AwG => &wk_weighting,
        SeatQuantity::Wz => &sperling_weighting,
    };
    let mut points: Vec<ResponsePoint> =
        FIT_AT.iter().map(|&u| ResponsePoint::Body(u * l)).collect();
    points.push(ResponsePoint::Transformer);
    let ms: Vec<f64> = ext_mean_squares(
        &r,
        &car,
        &r.modes(),
        &input,
        s.rms_band,
        &points,
        weighting,
        rel_tol,
    )
    .into_iter()
    .collect::<Option<_>>()
    .ok_or_else(|| {
        InputError::new(
            "figure",
            "the response is unbounded (an undamped resonance in the rms band): no comfort values",
        )
    })?;
    // Monomials of v(x): 1, u, φ, u², uφ, φ² (u = x − L/2) with the coefficients of S
    // (S_11, 2S_1u, 2S_1φ, S_uu, 2S_uφ, S_φφ).
    let monomials = |x: f64| {
        let (u, phi) = (x - 0.5 * l, mode_shape(x / l));
        [1.0, u, phi, u * u, u * phi, phi * phi]
    };
    let a = nalgebra::SMatrix::<f64, 6, 6>::from_fn(|i, j| monomials(FIT_AT[i] * l)[j]);
    let b = nalgebra::SVector::<f64, 6>::from_fn(|i, _| ms[i]);
    let coef = a
        .lu()
        .solve(&b)
        .ok_or_else(|| InputError::new("figure", "the seat fit is singular"))?;
    let value_of = |g2: f64| match quantity {
        SeatQuantity::RmsG | SeatQuantity::AwG => g2.max(0.0).sqrt(),
        SeatQuantity::Wz => sperling_from_weighted_ms(g2.max(0.0) * M_S2_PER_G * M_S2_PER_G),
    };
    let x_ft = lin_space(0.0, l, n);
    let value = x_ft
        .iter()
        .map(|&x| {
            let m = monomials(x);
            value_of((0..6).map(|j| coef[j] * m[j]).sum())
        })
        .collect();
    Ok(ExtSeatProfile {
        x_ft,
        value,
        at_points: [ms[0], ms[1], ms[2], ms[6]].map(value_of),
        transformer_x_ft: car.transformer_x_ft,
    })
}

/// The points of the extended car's Fig. 14: the front end, the centre and the rear end.
pub const EXT_COMFORT_POINTS: [ResponsePoint; 3] = [
    ResponsePoint::FrontEnd,
    ResponsePoint::Centre,
    ResponsePoint::RearEnd,
];

/// One car's a_w on the extended car's Fig. 14.
pub type ExtCarComfort = CarComfort<ExtendedCar>;

/// Fig. 14's data for the extended car.
pub type ExtComfortSpeedFigure = ComfortSpeedFigure<ExtendedCar>;

/// Fig. 14: a_w at [`EXT_COMFORT_POINTS`] against speed over [`SPEED_RANGE_MPH`] on the
/// comfort input's track (the delay re-evaluated at each speed), each integral to `rel_tol`.
pub fn ext_comfort_speed_figure(
    car: &ExtendedCar,
    s: &FigureSettings,
    rel_tol: f64,
) -> Result<ExtComfortSpeedFigure, InputError> {
    let input = s.comfort_input();
    let speeds = comfort_speeds_mph(s);
    let band = s.rms_band;
    let aw = |r: &ExtendedResponse, c: &ExtendedCar, modes: &[ExtMode], i: &RandomInput| {
        ext_mean_squares(
            r,
            c,
            modes,
            i,
            band,
            &EXT_COMFORT_POINTS,
            &wk_weighting,
            rel_tol,
        )
        .into_iter()
        .map(|v| v.map(|g2| g2.sqrt() * M_S2_PER_G))
        .collect()
    };
    let random = RandomInput::Track(input.clone());
    let cars = std::iter::once(*car)
        .chain(s.optimum.map(|o| ExtendedCar { car: o, ..*car }))
        .map(|c| {
            let at = ext_car_for_input(&c, &random);
            let r = ExtendedResponse::new(&at)?;
            Ok(ExtCarComfort {
                car: c,
                aw_m_s2: ext_across_speeds(&c, &input.spectrum, &speeds, &aw)?,
                at_input_m_s2: aw(&r, &at, &r.modes(), &random),
            })
        })
        .collect::<Result<_, InputError>>()?;
    Ok(ExtComfortSpeedFigure {
        input,
        speeds_mph: speeds,
        cars,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::excitation::TrackSpectrum;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn filter_zeros_follow_the_closed_form() {
        // l = 60 ft at 110 mph (161.33 ft/s): bounce zeros at (k + ½)·2.689 Hz (1.34 … 14.79),
        // pitch at k·2.689 (0 … 13.44).
        let band = Band::new(0.0, 15.0).unwrap();
        let base = 110.0 * FT_S_PER_MPH / 60.0;
        let b = filter_zeros_hz(60.0, 110.0, band, true);
        let p = filter_zeros_hz(60.0, 110.0, band, false);
        assert_eq!(b.len(), 6);
        assert_eq!(p.len(), 6);
        for (k, f) in b.iter().enumerate() {
            assert!((f - (2 * k + 1) as f64 * base / 2.0).abs() < 1e-12);
            assert!(bounce_filter(*f, 60.0 / (110.0 * FT_S_PER_MPH)) < 1e-20);
        }
        for f in &p {
            assert!(pitch_filter(*f, 60.0 / (110.0 * FT_S_PER_MPH)) < 1e-20);
        }
    }

    #[test]
    fn the_shared_solve_finds_the_analysis_peaks() {
        use crate::analysis::extended::ext_peaks;
        use crate::excitation::PowerLawSpectrum;
        for car in [
            ExtendedCar::paper_with_pitch_and_delay(110.0),
            ExtendedCar::manchester_benchmark_1(110.0),
        ] {
            let r = ExtendedResponse::new(&car).unwrap();
            for input in [Input::Sine, Input::Random(PowerLawSpectrum::HIGH.into())] {
                let want = ext_peaks(&r, &input, Band::PEAKS, &ResponsePoint::MAIN);
                let points = ResponsePoint::MAIN;
                let got = ext_sweep_peaks(&r, &car, &r.modes(), &input, Band::PEAKS, &points, 0.0);
                // The fast evaluator agrees to rounding: the same peaks, to 1e-9.
                assert_eq!(got.len(), want.len());
                for (g, w) in got.iter().zip(&want) {
                    assert_eq!(g.len(), w.len());
                    for (a, b) in g.iter().zip(w) {
                        assert_eq!(a.at_band_edge, b.at_band_edge);
                        assert!(
                            (a.f_hz - b.f_hz).abs() <= 1e-6 * b.f_hz.max(1.0),
                            "{a:?} {b:?}"
                        );
                        let (x, y) = (a.value.unwrap(), b.value.unwrap());
                        assert!((x - y).abs() <= 1e-9 * y.abs(), "{a:?} vs {b:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn the_figures_refinement_reaches_a_peak_bracketed_by_a_far_grid_point() {
        // Fig. 9 of the car with the delay at n_s = 0.38 (the paper's high spectrum): the
        // front end's peak near 5.67 Hz lies between grid points 0.16 Hz apart, and a parabola
        // through them once put its vertex on the best point 8.7e-4 Hz off the peak (2.3e-6
        // below it). Every peak by parabolas to FIGURE_PEAK_TOL against Brent's method.
        use crate::excitation::PowerLawSpectrum;
        let mut car = ExtendedCar::paper_with_pitch_and_delay(110.0);
        car.car.ns = 0.38;
        let r = ExtendedResponse::new(&car).unwrap();
        let input = Input::Random(PowerLawSpectrum::HIGH.into());
        let points = [ResponsePoint::FrontEnd];
        let modes = r.sweep_modes();
        let peaks = |tol: f64| ext_sweep_peaks(&r, &car, &modes, &input, Band::PEAKS, &points, tol);
        let (loose, tight) = (peaks(FIGURE_PEAK_TOL), peaks(0.0));
        assert_eq!(loose[0].len(), tight[0].len());
        assert!(tight[0].iter().any(|p| (p.f_hz - 5.6718).abs() < 1e-3));
        for (a, b) in loose[0].iter().zip(&tight[0]) {
            let (x, y) = (a.value.unwrap(), b.value.unwrap());
            assert!((x / y - 1.0).abs() <= 1e-7, "{a:?} vs {b:?}");
        }
    }

    #[test]
    fn a_repeated_eigenvalue_puts_one_cluster_in_the_peak_grid() {
        // The Manchester coach's two bogies are identical and decoupled: their modes repeat to
        // rounding. The grid of every mode has points 1e-15 apart; the peak grid does not.
        use crate::analysis::extended::peak_grid;
        let r = ExtendedResponse::new(&ExtendedCar::manchester_benchmark_1(110.0)).unwrap();
        let modes = r.sweep_modes();
        let close = |g: &[f64]| {
            g.windows(2)
                .map(|w| (w[1] - w[0]) / w[1])
                .fold(f64::INFINITY, f64::min)
        };
        let every = crate::analysis::search_grid(
            modes
                .iter()
                .filter(|m| m.oscillatory)
                .map(|m| (m.f_hz, m.damping_ratio)),
            Band::PEAKS,
        );
        let grid = peak_grid(&modes, Band::PEAKS);
        assert!(close(&every) < 1e-12, "{}", close(&every));
        assert!(close(&grid) > 1e-6, "{}", close(&grid));
        assert_eq!(
            every.len() - grid.len(),
            9,
            "one mode's cluster of nine points fewer"
        );
    }

    #[test]
    fn a_car_without_speed_has_no_filter_figure() {
        let e = geometric_filters(&ExtendedCar::paper(), Band::PEAKS, 11).unwrap_err();
        assert_eq!(e.field, "figure");
        assert!(e.message.contains("filters"), "{}", e.message);
        let fra = RandomInput::Track(TrackInput {
            spectrum: TrackSpectrum::Fra { class: 4 },
            speed_mph: 110.0,
        });
        assert_eq!(
            ext_car_for_input(&ExtendedCar::paper(), &fra).speed_mph,
            None
        );
    }
}
