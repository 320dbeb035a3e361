//! A ride's study (issue 13): the car run over a ride's source by [`plan_ride`] and
//! [`simulate_with_progress`], and at each point what the page's ride panel and its figures
//! show: EN 12299's and ISO 2631-1's indices, the histories as min/max envelopes for plotting,
//! the 5-s rms values whose 95th percentile is a_ZP95, and for a synthetic track the simulated
//! acceleration PSD (Welch) beside the frequency-domain one of the same car, speed and spectrum
//! and the frequency-domain rms beside the simulated rms.

use crate::analysis::comfort_reaction;
use crate::analysis::extended::ext_rms_acceleration;
use crate::analysis::time_comfort::{
    block_rms, continuous_comfort_z, mean_comfort_rating, time_comfort_of, weighted_histories,
    TimeComfort, COMFORT_WINDOW_S,
};
use crate::car::extended::{ExtendedCar, ExtendedResponse, ResponsePoint};
use crate::car::CarParameters;
use crate::error::InputError;
use crate::excitation::{Band, RandomInput, TrackInput, MAX_BAND_HZ};
use crate::numeric::min_max_envelope;
use crate::profile::{welch_psd, WelchOptions, Window};
use crate::simulation::{
    plan_ride, simulate_accelerations, Ride, RideFrames, RideSource, SimCar, RIDE_POINTS,
};
use serde::Serialize;

/// The car of a ride: the paper's 3-DOF model or the extended car (its delays at its speed).
#[derive(Clone, Copy, Debug)]
pub enum RideCar<'a> {
    Paper(&'a CarParameters),
    Extended(&'a ExtendedCar),
}

/// The length of a Welch segment of the ride's PSD, s, at most (the largest power of two of
/// samples within it and within a quarter of the record): 10.24 s at 200 Hz, a resolution of
/// 0.1 Hz, fine enough that the leakage of the bounce peak and of the delay's notches stays
/// within neighbouring bins.
pub const RIDE_PSD_SEGMENT_S: f64 = 20.0;
/// The highest frequency of the ride's PSD figure, Hz (or the Nyquist frequency, if lower).
pub const RIDE_PSD_MAX_HZ: f64 = 40.0;
/// The share of the progress the simulation takes; the weightings and the PSDs the rest.
const SIMULATION_SHARE: f64 = 0.8;

/// A history reduced for plotting: [min, max] of each bucket of `bucket_s`, the first starting
/// at `t0_s`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Envelope {
    pub t0_s: f64,
    pub bucket_s: f64,
    pub values: Vec<[f64; 2]>,
}

impl Envelope {
    /// The envelope of `x` sampled every `dt_s` from `t0_s` in at most `buckets` buckets.
    fn of(x: &[f64], dt_s: f64, t0_s: f64, buckets: usize) -> Envelope {
        let per = x.len().div_ceil(buckets.max(1)).max(1);
        Envelope {
            t0_s,
            bucket_s: per as f64 * dt_s,
            values: min_max_envelope(x, buckets),
        }
    }
}

/// The simulated acceleration PSD of a ride (Welch, Hann, half-overlapping segments) and the
/// frequency-domain PSD |H(f)|² φ(f) of the same car, speed and spectrum, g²/Hz, at the
/// frequencies `f_hz` (the Welch bins from the first to [`RIDE_PSD_MAX_HZ`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RidePsd {
    pub f_hz: Vec<f64>,
    pub simulated_g2_per_hz: Vec<f64>,
    pub frequency_g2_per_hz: Vec<f64>,
    /// The simulated value's 95 % band: lower_factor·G … upper_factor·G holds the true PSD
    /// with probability 0.95 at each bin (χ² with `dof` degrees of freedom).
    pub lower_factor: f64,
    pub upper_factor: f64,
    pub dof: f64,
    /// ρ_j², j = 1, 2, 3: the squared correlation of bins j apart (the window's; see
    /// [`crate::profile::SpatialPsd::bin_correlation`]), for the degrees of freedom of an
    /// average over neighbouring bins ([`crate::profile::averaged_dof`]).
    pub bin_correlation: [f64; 3],
    pub segment_s: f64,
}

/// One point of a ride.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RidePointStudy {
    pub point: ResponsePoint,
    pub name: String,
    pub comfort: TimeComfort,
    /// ISO 2631-1 Annex C's likely reaction to a_w.
    pub iso2631_reaction: &'static str,
    /// N_MV,z on EN 12299's scale of N_MV.
    pub n_mv_z_rating: &'static str,
    /// The acceleration, g.
    pub acceleration_g: Envelope,
    /// EN 12299's C_Cz(t), m/s², from t = 5 s.
    pub cc_z_m_s2: Envelope,
    /// The consecutive 5-s rms values of the W_b-weighted acceleration, m/s², whose 95th
    /// percentile is `comfort.cc_z_p95_m_s2`.
    pub block_rms_m_s2: Vec<f64>,
    /// For a synthetic track: the frequency-domain rms over 0 … the Nyquist frequency (or
    /// [`MAX_BAND_HZ`]), g, beside `comfort.rms_g`.
    pub frequency_rms_g: Option<f64>,
    /// For a synthetic track: the PSDs.
    pub psd: Option<RidePsd>,
}

/// A ride and what is shown of it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RideStudy {
    pub speed_mph: f64,
    pub duration_s: f64,
    pub dt_s: f64,
    pub samples: usize,
    /// Whether the ride ran over a synthetic track (and so has a spectrum to compare with).
    pub synthetic: bool,
    pub points: Vec<RidePointStudy>,
}

/// What a ride runs: the car at `speed_mph` over `source` for `duration_s` every `dt_s`
/// ([`plan_ride`]'s defaults when `None`), its histories reduced to at most `buckets` buckets.
#[derive(Clone, Copy, Debug)]
pub struct RideRun<'a> {
    pub car: RideCar<'a>,
    pub source: &'a RideSource,
    pub speed_mph: f64,
    pub duration_s: Option<f64>,
    pub dt_s: Option<f64>,
    pub buckets: usize,
}

/// Runs `car` at `speed_mph` over `source` ([`plan_ride`]'s `duration_s`, `dt_s`) at the
/// front end, centre, rear end and transformer, with the histories reduced to at most
/// `buckets` buckets; `progress(fraction)` is called as it goes and may stop the ride by
/// returning `false` (then refused with the field [`crate::simulation::STOPPED`]). Refused
/// naming the field and its range on bad input.
pub fn ride_study(
    car: RideCar,
    source: &RideSource,
    speed_mph: f64,
    duration_s: Option<f64>,
    dt_s: Option<f64>,
    buckets: usize,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<RideStudy, InputError> {
    let run = RideRun {
        car,
        source,
        speed_mph,
        duration_s,
        dt_s,
        buckets,
    };
    study_of(&run, false, progress).map(|(s, _)| s)
}

/// [`ride_study`] of `run` with the car's coordinates recorded for an animation
/// ([`crate::simulation::simulate_with_frames`]).
pub fn ride_study_with_frames(
    run: &RideRun,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<(RideStudy, RideFrames), InputError> {
    let (s, f) = study_of(run, true, progress)?;
    Ok((s, f.unwrap_or_default()))
}

fn study_of(
    run: &RideRun,
    with_frames: bool,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<(RideStudy, Option<RideFrames>), InputError> {
    let (sim, ext) = match run.car {
        RideCar::Paper(p) => (SimCar::paper(p)?, ExtendedCar::from_paper(*p)),
        RideCar::Extended(e) => (SimCar::extended(e)?, *e),
    };
    let plan = plan_ride(&sim, run.source, run.speed_mph, run.duration_s, run.dt_s)?;
    let ride = Ride {
        car: &sim,
        profile: &plan.profile,
        points: &RIDE_POINTS,
        settings: &plan.settings,
    };
    let (h, frames) =
        simulate_accelerations(&ride, with_frames, &mut |f| progress(SIMULATION_SHARE * f))?;
    let dt = h.dt_s;
    let spectrum = match run.source {
        RideSource::Synthetic { spectrum, .. } => Some(RandomInput::Track(TrackInput {
            spectrum: spectrum.clone(),
            speed_mph: run.speed_mph,
        })),
        _ => None,
    };
    let response = match spectrum {
        Some(_) => Some(ExtendedResponse::new(&ext)?),
        None => None,
    };
    let nyquist_hz = 0.5 / dt;
    let frequency_rms: Vec<Option<f64>> = match (&response, &spectrum) {
        (Some(r), Some(input)) => {
            let band = Band::new(0.0, nyquist_hz.min(MAX_BAND_HZ))?;
            ext_rms_acceleration(r, input, band, &RIDE_POINTS)
                .into_iter()
                .map(|r| r.rms_g)
                .collect()
        }
        _ => vec![None; RIDE_POINTS.len()],
    };
    let count = RIDE_POINTS.len() as f64;
    let mut points = Vec::with_capacity(RIDE_POINTS.len());
    for (i, (&p, acc)) in RIDE_POINTS.iter().zip(&h.acceleration_g).enumerate() {
        // Each weighting filtered once, for the indices and for C_Cz(t) alike.
        let w = weighted_histories(acc, dt);
        let comfort = time_comfort_of(acc, &w, dt);
        let cc = continuous_comfort_z(&w, dt);
        let cc_t0 = (acc.len() - cc.len()) as f64 * dt;
        let psd = match (&response, &spectrum) {
            (Some(r), Some(input)) => Some(ride_psd(acc, dt, |f| {
                r.output_psd(f, p, input.psd_ft2_per_hz(f))
            })?),
            _ => None,
        };
        points.push(RidePointStudy {
            point: p,
            name: p.name(),
            iso2631_reaction: comfort_reaction(comfort.a_w_m_s2),
            n_mv_z_rating: mean_comfort_rating(comfort.n_mv_z),
            comfort,
            acceleration_g: Envelope::of(acc, dt, 0.0, run.buckets),
            cc_z_m_s2: Envelope::of(&cc, dt, cc_t0, run.buckets),
            block_rms_m_s2: block_rms(&w.wb_m_s2, dt, COMFORT_WINDOW_S),
            frequency_rms_g: frequency_rms[i],
            psd,
        });
        let f = SIMULATION_SHARE + (1.0 - SIMULATION_SHARE) * (i + 1) as f64 / count;
        if i + 1 < RIDE_POINTS.len() && !progress(f) {
            return Err(InputError::new(
                crate::simulation::STOPPED,
                "the ride was stopped",
            ));
        }
    }
    progress(1.0);
    let study = RideStudy {
        speed_mph: plan.settings.speed_mph,
        duration_s: plan.settings.duration_s,
        dt_s: dt,
        samples: h.len(),
        synthetic: spectrum.is_some(),
        points,
    };
    Ok((study, frames))
}

/// The Welch PSD of `acc_g` sampled every `dt_s` beside `frequency(f)`, g²/Hz, from the first
/// bin to [`RIDE_PSD_MAX_HZ`] (or the Nyquist frequency). Segments of the largest power of two
/// of samples within [`RIDE_PSD_SEGMENT_S`] and a quarter of the record (at least 16).
pub fn ride_psd(
    acc_g: &[f64],
    dt_s: f64,
    frequency: impl Fn(f64) -> f64,
) -> Result<RidePsd, InputError> {
    let within = ((RIDE_PSD_SEGMENT_S / dt_s) as usize).min(acc_g.len() / 4);
    let segment = 1usize << within.max(16).ilog2();
    let opts = WelchOptions {
        segment_points: Some(segment),
        overlap: 0.5,
        window: Window::Hann,
    };
    // Welch's estimate takes a spacing in any unit: here the step in s, so its "cycles per m"
    // are Hz and its PSD g²/Hz.
    let w = welch_psd(acc_g, dt_s, &opts).map_err(|e| {
        InputError::new("duration", format!("the ride is too short for a PSD: {e}"))
    })?;
    let top = RIDE_PSD_MAX_HZ.min(0.5 / dt_s);
    let keep: Vec<usize> = (0..w.nu_cycles_per_m.len())
        .filter(|&k| w.nu_cycles_per_m[k] <= top)
        .collect();
    let f_hz: Vec<f64> = keep.iter().map(|&k| w.nu_cycles_per_m[k]).collect();
    Ok(RidePsd {
        simulated_g2_per_hz: keep.iter().map(|&k| w.psd_m2_per_cycle_per_m[k]).collect(),
        frequency_g2_per_hz: f_hz.iter().map(|&f| frequency(f)).collect(),
        f_hz,
        lower_factor: w.lower_factor,
        upper_factor: w.upper_factor,
        dof: w.dof,
        bin_correlation: w.bin_correlation,
        segment_s: segment as f64 * dt_s,
    })
}
