//! A ride: the car started at rest in its static deflection over the profile under its axles,
//! then stepped by the exact discretisation ([`discretise`]) at a constant speed, every axle
//! reading the profile at its own position. Outputs at each sample t_j = j h: displacement, ft,
//! and acceleration in the paper's g (G = 32.2 ft/s²), the latter from the equations of motion,
//! q̈ = M⁻¹(K_in s + C_in ṡ − K q − C q̇), with ṡ the central difference of the hold (the mean
//! of its two one-sided velocities; the forward one at the first sample).

use super::{discretise, RideFrames, RideProfile, SimCar, MAX_SIM_AXLES, MAX_SIM_DOF};
use crate::car::extended::ResponsePoint;
use crate::car::MAX_SPEED_MPH;
use crate::error::{check_range, InputError};
use crate::units::{FT_S_PER_MPH, GRAVITY_FT_S2};

/// Longest ride, s (one hour).
pub const MAX_DURATION_S: f64 = 3600.0;
/// Shortest step, s.
pub const MIN_DT_S: f64 = 1e-5;
/// Longest step, s.
pub const MAX_DT_S: f64 = 0.1;
/// Most samples in a ride (the histories' memory: 4 points × 2 × 8 bytes each).
pub const MAX_RIDE_SAMPLES: usize = 2_000_000;
/// The default step resolves the highest mode with this many samples per period.
pub const SAMPLES_PER_MODE_PERIOD: f64 = 20.0;
/// The default step is at most this, s (200 Hz: the hold's error at 10 Hz is then
/// (2π·10/200)²/12 = 0.8 %).
pub const MAX_DEFAULT_DT_S: f64 = 1.0 / 200.0;

/// Speed, duration and step of a ride.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RideSettings {
    /// V, mph.
    pub speed_mph: f64,
    /// T, s.
    pub duration_s: f64,
    /// h, s.
    pub dt_s: f64,
}

impl RideSettings {
    /// V in range (0, 300] mph, T in (0, 3600] s, h in [1e-5, 0.1] s, T/h + 1 ≤ 2·10⁶ samples,
    /// each refused naming its flag (`speed`, `duration`, `dt`) and its range.
    pub fn validate(&self) -> Result<(), InputError> {
        check_range(
            "speed",
            "train speed V (mph)",
            self.speed_mph,
            0.0,
            false,
            MAX_SPEED_MPH,
        )?;
        check_range(
            "duration",
            "ride duration (s)",
            self.duration_s,
            0.0,
            false,
            MAX_DURATION_S,
        )?;
        check_range("dt", "time step (s)", self.dt_s, MIN_DT_S, true, MAX_DT_S)?;
        let samples = self.samples();
        if samples > MAX_RIDE_SAMPLES {
            return Err(InputError::new(
                "dt",
                format!(
                    "a ride of {} s every {} s has {samples} samples, more than \
                     {MAX_RIDE_SAMPLES}: lengthen the step (dt ≥ {}) or shorten the ride",
                    self.duration_s,
                    self.dt_s,
                    self.duration_s / (MAX_RIDE_SAMPLES - 1) as f64
                ),
            ));
        }
        Ok(())
    }

    /// V, ft/s.
    pub fn speed_ft_s(&self) -> f64 {
        self.speed_mph * FT_S_PER_MPH
    }

    /// Number of samples, ⌊T/h⌋ + 1 (t = 0 included).
    pub fn samples(&self) -> usize {
        (self.duration_s / self.dt_s + 1e-9).floor() as usize + 1
    }
}

/// The default step, s: h = min(1/200 s, 1/(20 f_max), Δx/V) for the highest mode f_max of
/// the car and a sampled profile's spacing Δx (one step per sample: the profile says nothing
/// between its samples). The hold's error at f is then at most (2πf h)²/12 (docs/model.md
/// §15): 0.8 % at f_max, 0.03 % at 1 Hz.
pub fn default_step_s(car: &SimCar, profile: &RideProfile, speed_ft_s: f64) -> f64 {
    let mut h = MAX_DEFAULT_DT_S;
    let f_max = car.highest_mode_hz();
    if f_max > 0.0 {
        h = h.min(1.0 / (SAMPLES_PER_MODE_PERIOD * f_max));
    }
    if let Some(dx) = profile.spacing_ft() {
        h = h.min(dx / speed_ft_s);
    }
    h.clamp(MIN_DT_S, MAX_DT_S)
}

/// A ride's histories, sampled every `dt_s` from t = 0.
#[derive(Clone, Debug, PartialEq)]
pub struct RideHistory {
    pub dt_s: f64,
    pub points: Vec<ResponsePoint>,
    /// Displacement at each point, ft (index: point, then sample); empty for each point when
    /// the ride was asked for its accelerations only ([`simulate_accelerations`]).
    pub displacement_ft: Vec<Vec<f64>>,
    /// Acceleration at each point, g.
    pub acceleration_g: Vec<Vec<f64>>,
}

impl RideHistory {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.acceleration_g.first().map_or(0, Vec::len)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// t_j = j h, s.
    pub fn time_s(&self, j: usize) -> f64 {
        j as f64 * self.dt_s
    }
}

const NX: usize = 2 * MAX_SIM_DOF;

/// The stepping loop's matrices in fixed-size storage: x_{j+1} = Φ x_j + P s_j + Q s_{j+1}.
#[derive(Clone, Debug)]
pub struct Stepper {
    nx: usize,
    na: usize,
    phi: [[f64; NX]; NX],
    p: [[f64; MAX_SIM_AXLES]; NX],
    q: [[f64; MAX_SIM_AXLES]; NX],
    /// The state x = (q, q̇).
    pub state: [f64; NX],
}

impl Stepper {
    /// The step matrices of `car` for the step `dt_s`, from rest at x = 0.
    pub fn new(car: &SimCar, dt_s: f64) -> Stepper {
        let (b0, b1) = car.input_matrices();
        let d = discretise(&car.state_matrix(), &b0, &b1, dt_s);
        let nx = d.phi.nrows();
        let na = d.p.ncols();
        let mut s = Stepper {
            nx,
            na,
            phi: [[0.0; NX]; NX],
            p: [[0.0; MAX_SIM_AXLES]; NX],
            q: [[0.0; MAX_SIM_AXLES]; NX],
            state: [0.0; NX],
        };
        for i in 0..nx {
            for j in 0..nx {
                s.phi[i][j] = d.phi[(i, j)];
            }
            for k in 0..na {
                s.p[i][k] = d.p[(i, k)];
                s.q[i][k] = d.q[(i, k)];
            }
        }
        s
    }

    /// One step from the inputs `s_now` at its start to `s_next` at its end.
    #[inline]
    pub fn step(&mut self, s_now: &[f64; MAX_SIM_AXLES], s_next: &[f64; MAX_SIM_AXLES]) {
        let mut next = [0.0; NX];
        for (i, out) in next.iter_mut().enumerate().take(self.nx) {
            let nx = self.nx;
            let na = self.na;
            let state: f64 = self.phi[i][..nx]
                .iter()
                .zip(&self.state[..nx])
                .map(|(a, b)| a * b)
                .sum();
            let input: f64 = self.p[i][..na]
                .iter()
                .zip(&self.q[i][..na])
                .zip(s_now[..na].iter().zip(&s_next[..na]))
                .map(|((p, q), (a, b))| p * a + q * b)
                .sum();
            *out = state + input;
        }
        self.state = next;
    }
}

/// One output's rows: displacement c·q; acceleration a·x + b·s + c·ṡ (in g).
struct OutputRows {
    disp: [f64; MAX_SIM_DOF],
    acc_x: [f64; NX],
    acc_s: [f64; MAX_SIM_AXLES],
    acc_v: [f64; MAX_SIM_AXLES],
}

/// Where a ride's kernel writes: each point's displacement, ft (unless `None`: not asked
/// for), and acceleration, g.
struct Outputs<'a> {
    displacement_ft: Option<&'a mut [Vec<f64>]>,
    acceleration_g: &'a mut [Vec<f64>],
}

/// The stepping loop at a fixed state size N (the car's 2n states, zero-padded: sizes known
/// to the compiler, so its products are unrolled and free of bounds checks), in the shifted
/// state x̃ = x − Q s: from x_{j+1} = Φ x_j + P s_j + Q s_{j+1},
/// x̃_{j+1} = Φ x̃_j + G s_j with G = ΦQ + P, one input matrix instead of two; the outputs read
/// x_j = x̃_j + Q s_j through rows with Q folded in (the same history to round-off).
///
/// Every product is stored by columns and summed as y += column_m · x_m, m = 0, 1, …: each
/// element of y gets the same sum in the same order as a row-by-row dot product (the same bits),
/// and the elements are independent, so LLVM does them two at a time where the target has
/// vectors of two f64 (wasm's simd128, x86's SSE2) without reordering a sum.
struct Kernel<const N: usize> {
    /// Φ by columns: `phi_t[m][i]` = Φ_im.
    phi_t: [[f64; N]; N],
    /// G by columns: `g_t[a][i]` = G_ia.
    g_t: [[f64; N]; MAX_SIM_AXLES],
    /// The points' rows, [`OUTPUT_LANES`] points at a time, by columns.
    blocks: Vec<OutputBlock<N>>,
    /// How many points there are (the last block's lanes beyond them are zero).
    points: usize,
    state: [f64; N],
    /// Q's rows of the coordinates (x = x̃ + Q s), for the frames of an animation.
    q: [[f64; MAX_SIM_AXLES]; N],
    /// The car's coordinates (the first half of the state).
    ndof: usize,
}

/// Points whose outputs the kernel forms together, one lane each.
const OUTPUT_LANES: usize = 4;

/// [`OUTPUT_LANES`] points' rows by columns, lane p the point's: displacement
/// d_x·x̃ + d_s·s, acceleration a_x·x̃ + a_s·s + a_v·ṡ.
struct OutputBlock<const N: usize> {
    d_x: [[f64; OUTPUT_LANES]; N],
    d_s: [[f64; OUTPUT_LANES]; MAX_SIM_AXLES],
    a_x: [[f64; OUTPUT_LANES]; N],
    a_s: [[f64; OUTPUT_LANES]; MAX_SIM_AXLES],
    a_v: [[f64; OUTPUT_LANES]; MAX_SIM_AXLES],
}

/// y = Σ_m columns_m · x_m (from 0, in the order of m), lane by lane.
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
#[inline(always)]
fn by_columns<const R: usize, const C: usize>(columns: &[[f64; R]; C], x: &[f64; C]) -> [f64; R] {
    let mut y = [0.0; R];
    for (col, &xm) in columns.iter().zip(x) {
        for (yi, &c) in y.iter_mut().zip(col) {
            *yi += c * xm;
        }
    }
    y
}

/// y = Σ_m columns_m · x_m as above, two lanes to a wasm simd128 vector (each lane the same
/// multiplications and additions in the same order: the same bits). R is even (the state's 8
/// or 16, the 4 output lanes).
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
#[inline(always)]
fn by_columns<const R: usize, const C: usize>(columns: &[[f64; R]; C], x: &[f64; C]) -> [f64; R] {
    use core::arch::wasm32::{f64x2, f64x2_add, f64x2_extract_lane, f64x2_mul, f64x2_splat};
    const { assert!(R.is_multiple_of(2)) };
    let mut y = [0.0; R];
    for i in (0..R).step_by(2) {
        let mut acc = f64x2_splat(0.0);
        for (col, &xm) in columns.iter().zip(x) {
            acc = f64x2_add(acc, f64x2_mul(f64x2(col[i], col[i + 1]), f64x2_splat(xm)));
        }
        y[i] = f64x2_extract_lane::<0>(acc);
        y[i + 1] = f64x2_extract_lane::<1>(acc);
    }
    y
}

impl<const N: usize> Kernel<N> {
    /// From the step matrices of `st`, the output rows `rows`, the start x₀ (`x_start`) and
    /// the first inputs s₀ (`s0`): x̃₀ = x₀ − Q s₀.
    fn new(
        st: &Stepper,
        rows: &[OutputRows],
        x_start: &[f64; NX],
        s0: &[f64; MAX_SIM_AXLES],
    ) -> Kernel<N> {
        let (nx, na) = (st.nx, st.na);
        debug_assert!(nx <= N);
        let mut k = Kernel {
            phi_t: [[0.0; N]; N],
            g_t: [[0.0; N]; MAX_SIM_AXLES],
            blocks: Vec::with_capacity(rows.len().div_ceil(OUTPUT_LANES)),
            points: rows.len(),
            state: [0.0; N],
            q: [[0.0; MAX_SIM_AXLES]; N],
            ndof: nx / 2,
        };
        for (i, &x0) in x_start.iter().enumerate().take(nx) {
            for m in 0..nx {
                k.phi_t[m][i] = st.phi[i][m];
            }
            k.state[i] = x0 - (0..na).map(|a| st.q[i][a] * s0[a]).sum::<f64>();
            k.q[i][..na].copy_from_slice(&st.q[i][..na]);
            for a in 0..na {
                k.g_t[a][i] = st.p[i][a] + (0..nx).map(|m| st.phi[i][m] * st.q[m][a]).sum::<f64>();
            }
        }
        let ndof = nx / 2;
        for chunk in rows.chunks(OUTPUT_LANES) {
            let mut b = OutputBlock {
                d_x: [[0.0; OUTPUT_LANES]; N],
                d_s: [[0.0; OUTPUT_LANES]; MAX_SIM_AXLES],
                a_x: [[0.0; OUTPUT_LANES]; N],
                a_s: [[0.0; OUTPUT_LANES]; MAX_SIM_AXLES],
                a_v: [[0.0; OUTPUT_LANES]; MAX_SIM_AXLES],
            };
            for (p, r) in chunk.iter().enumerate() {
                for m in 0..ndof {
                    b.d_x[m][p] = r.disp[m];
                }
                for m in 0..nx {
                    b.a_x[m][p] = r.acc_x[m];
                }
                for a in 0..MAX_SIM_AXLES {
                    b.a_s[a][p] = r.acc_s[a];
                    b.a_v[a][p] = r.acc_v[a];
                }
                for a in 0..na {
                    b.d_s[a][p] = (0..ndof).map(|m| r.disp[m] * st.q[m][a]).sum();
                    b.a_s[a][p] += (0..nx).map(|m| r.acc_x[m] * st.q[m][a]).sum::<f64>();
                }
            }
            k.blocks.push(b);
        }
        k
    }

    /// `samples` samples every `h` of the inputs `inputs(j)`, written to `out`, the car's
    /// coordinates x = x̃ + Q s every [`RideFrames::stride`]-th step pushed to `frames` if
    /// given; `progress` as [`simulate_with_progress`]'s. `Some(j)` if it asked to stop after
    /// sample j.
    fn run(
        &mut self,
        samples: usize,
        h: f64,
        inputs: &dyn Fn(usize) -> [f64; MAX_SIM_AXLES],
        out: &mut Outputs,
        mut frames: Option<&mut RideFrames>,
        progress: &mut dyn FnMut(f64) -> bool,
    ) -> Option<usize> {
        let stride = frames.as_deref().map_or(1, |f| f.stride(h));
        let dot4 = |a: &[f64; MAX_SIM_AXLES], b: &[f64; MAX_SIM_AXLES]| {
            a.iter().zip(b).map(|(a, b)| a * b).sum::<f64>()
        };
        let mut s_now = inputs(0);
        let mut s_prev = s_now;
        for j in 0..samples {
            let s_next = inputs(j + 1);
            let mut sdot = [0.0; MAX_SIM_AXLES];
            for k in 0..MAX_SIM_AXLES {
                sdot[k] = if j == 0 {
                    (s_next[k] - s_now[k]) / h
                } else {
                    (s_next[k] - s_prev[k]) / (2.0 * h)
                };
            }
            let x = &self.state;
            if let Some(f) = frames.as_deref_mut() {
                if j % stride == 0 {
                    let mut q = [0.0; N];
                    for (i, qi) in q.iter_mut().enumerate().take(self.ndof) {
                        *qi = x[i] + dot4(&self.q[i], &s_now);
                    }
                    f.push(&q[..self.ndof]);
                }
            }
            for (bi, b) in self.blocks.iter().enumerate() {
                let lanes = (self.points - bi * OUTPUT_LANES).min(OUTPUT_LANES);
                let first = bi * OUTPUT_LANES;
                if let Some(d_out) = out.displacement_ft.as_deref_mut() {
                    let (d_x, d_s) = (by_columns(&b.d_x, x), by_columns(&b.d_s, &s_now));
                    for (p, d) in d_out[first..first + lanes].iter_mut().enumerate() {
                        d.push(d_x[p] + d_s[p]);
                    }
                }
                let (a_x, a_s) = (by_columns(&b.a_x, x), by_columns(&b.a_s, &s_now));
                let a_v = by_columns(&b.a_v, &sdot);
                for (p, a) in out.acceleration_g[first..first + lanes]
                    .iter_mut()
                    .enumerate()
                {
                    a.push(a_x[p] + a_s[p] + a_v[p]);
                }
            }
            let (state, input) = (by_columns(&self.phi_t, x), by_columns(&self.g_t, &s_now));
            for (x, (a, b)) in self.state.iter_mut().zip(state.iter().zip(&input)) {
                *x = a + b;
            }
            s_prev = s_now;
            s_now = s_next;
            if (j + 1) % PROGRESS_STEPS == 0 && !progress((j + 1) as f64 / samples as f64) {
                return Some(j + 1);
            }
        }
        None
    }
}

/// What a ride runs: the car, the profile under it, the points it reports and its settings
/// (the four arguments of every `simulate*` function, in one value for those that also take
/// what to record).
#[derive(Clone, Copy, Debug)]
pub struct Ride<'a> {
    pub car: &'a SimCar,
    pub profile: &'a RideProfile,
    pub points: &'a [ResponsePoint],
    pub settings: &'a RideSettings,
}

impl<'a> Ride<'a> {
    pub fn new(
        car: &'a SimCar,
        profile: &'a RideProfile,
        points: &'a [ResponsePoint],
        settings: &'a RideSettings,
    ) -> Self {
        Ride {
            car,
            profile,
            points,
            settings,
        }
    }
}

/// Runs `car` over `profile` with `settings`, reporting every point of `points`. The car's
/// delays are its own ([`SimCar::axle_offset_ft`]); the speed is the ride's. Refused, naming
/// the flag and its range: bad settings, a point off the car, or a ride longer than the
/// profile (`duration`).
pub fn simulate(
    car: &SimCar,
    profile: &RideProfile,
    points: &[ResponsePoint],
    settings: &RideSettings,
) -> Result<RideHistory, InputError> {
    simulate_with_progress(car, profile, points, settings, &mut |_| true)
}

/// Samples between two calls of [`simulate_with_progress`]'s `progress`.
pub const PROGRESS_STEPS: usize = 4096;

/// The field of the error [`simulate_with_progress`] returns when `progress` asks it to stop.
pub const STOPPED: &str = "stopped";

/// [`simulate`] calling `progress(fraction done)` every [`PROGRESS_STEPS`] samples and at the
/// end (1.0); when it returns `false` the ride stops there, refused with the field
/// [`STOPPED`]. The history is the same as [`simulate`]'s (the loop is one; only the calls
/// are added), so a front end can show progress and offer a cancel without the core knowing
/// of it.
pub fn simulate_with_progress(
    car: &SimCar,
    profile: &RideProfile,
    points: &[ResponsePoint],
    settings: &RideSettings,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<RideHistory, InputError> {
    let ride = Ride::new(car, profile, points, settings);
    run(&ride, false, true, progress).map(|(h, _)| h)
}

/// [`simulate_with_progress`] also recording the car's coordinates for an animation
/// ([`RideFrames`]: every [`RideFrames::stride`]-th step's exact state, at most
/// [`super::MAX_FRAME_RATE_HZ`] per simulated second, and the track under the car). The
/// history is the same as [`simulate`]'s (the same loop).
pub fn simulate_with_frames(
    car: &SimCar,
    profile: &RideProfile,
    points: &[ResponsePoint],
    settings: &RideSettings,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<(RideHistory, RideFrames), InputError> {
    let ride = Ride::new(car, profile, points, settings);
    let (h, frames) = simulate_recording(&ride, true, progress)?;
    Ok((h, frames.unwrap_or_default()))
}

/// [`simulate_with_frames`] of `ride` if `record`, else [`simulate_with_progress`] (no frames).
pub fn simulate_recording(
    ride: &Ride,
    record: bool,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<(RideHistory, Option<RideFrames>), InputError> {
    run(ride, record, true, progress)
}

/// [`simulate_recording`] without the displacements (each point's `displacement_ft` empty):
/// the accelerations and frames the same as its own to the bit (the same loop, the
/// displacement rows skipped), for a study that reads nothing else (a sixth of the step's
/// products saved: the 4 points' displacement rows of the 8-coordinate coach, 64 of 416
/// multiply-adds).
pub fn simulate_accelerations(
    ride: &Ride,
    record: bool,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<(RideHistory, Option<RideFrames>), InputError> {
    run(ride, record, false, progress)
}

/// The ride's one set-up and loop, every public entry's: checked, then the frames planned if
/// `record` ([`RideFrames::plan`]), the displacements kept if `displacement`.
fn run(
    ride: &Ride,
    record: bool,
    displacement: bool,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<(RideHistory, Option<RideFrames>), InputError> {
    let &Ride {
        car,
        profile,
        points,
        settings,
    } = ride;
    settings.validate()?;
    if !super::model::check_sizes(car) {
        return Err(InputError::new(
            "model",
            "the car has too many coordinates or axles",
        ));
    }
    let v = settings.speed_ft_s();
    let span = car.axle_span_ft();
    let max_t = profile.max_duration_s(span, v);
    if settings.duration_s > max_t {
        return Err(InputError::new(
            "duration",
            format!(
                "ride duration (s) must be a number with 0 < value ≤ {max_t:.3} (the profile \
                 under every axle at {} mph), got {}",
                settings.speed_mph, settings.duration_s
            ),
        ));
    }
    let (n, na) = (car.dof_count(), car.axle_count());
    let h = settings.dt_s;
    let stepper = Stepper::new(car, h);

    // Output rows from M⁻¹: q̈ = −M⁻¹K q − M⁻¹C q̇ + M⁻¹K_in s + M⁻¹C_in ṡ.
    let a = car.state_matrix();
    let (b0, b1) = car.input_matrices();
    let rows: Vec<OutputRows> = points
        .iter()
        .map(|&p| {
            let c = car.output_row(p)?;
            let mut r = OutputRows {
                disp: [0.0; MAX_SIM_DOF],
                acc_x: [0.0; NX],
                acc_s: [0.0; MAX_SIM_AXLES],
                acc_v: [0.0; MAX_SIM_AXLES],
            };
            for i in 0..n {
                r.disp[i] = c[i];
                for j in 0..2 * n {
                    r.acc_x[j] += c[i] * a[(n + i, j)] / GRAVITY_FT_S2;
                }
                for k in 0..na {
                    r.acc_s[k] += c[i] * b0[(n + i, k)] / GRAVITY_FT_S2;
                    r.acc_v[k] += c[i] * b1[(n + i, k)] / GRAVITY_FT_S2;
                }
            }
            Ok(r)
        })
        .collect::<Result<_, InputError>>()?;

    let x0 = profile.lead_start_ft(span, v);
    let offsets = &car.axle_offset_ft;
    let inputs = |j: usize| {
        let x = x0 + v * (j as f64 * h);
        let mut s = [0.0; MAX_SIM_AXLES];
        profile.elevations_ft(x, &offsets[..na], &mut s[..na]);
        s
    };

    // Start at rest in the static deflection under the first inputs.
    let s0 = inputs(0);
    let mut x_start = [0.0; NX];
    x_start[..n].copy_from_slice(&car.static_deflection(&s0[..na]));

    let samples = settings.samples();
    let mut displacement_ft =
        vec![Vec::with_capacity(if displacement { samples } else { 0 }); points.len()];
    let mut acceleration_g = vec![Vec::with_capacity(samples); points.len()];
    let mut out = Outputs {
        displacement_ft: displacement.then_some(&mut displacement_ft[..]),
        acceleration_g: &mut acceleration_g,
    };
    let mut planned = record.then(|| RideFrames::plan(car, profile, settings));
    let frames = planned.as_mut();
    let stopped = if 2 * n <= 8 {
        Kernel::<8>::new(&stepper, &rows, &x_start, &s0)
            .run(samples, h, &inputs, &mut out, frames, progress)
    } else {
        Kernel::<NX>::new(&stepper, &rows, &x_start, &s0)
            .run(samples, h, &inputs, &mut out, frames, progress)
    };
    if let Some(j) = stopped {
        return Err(InputError::new(
            STOPPED,
            format!("the ride was stopped at t = {} s", j as f64 * h),
        ));
    }
    progress(1.0);
    let history = RideHistory {
        dt_s: h,
        points: points.to_vec(),
        displacement_ft,
        acceleration_g,
    };
    Ok((history, planned))
}
