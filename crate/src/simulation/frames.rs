//! A ride's coordinates for an animation (issue 13): the car's state q(t) recorded at no more
//! than [`MAX_FRAME_RATE_HZ`] frames per simulated second (every `stride`-th step of the ride,
//! so each frame is a step's exact state), and the track under the car sampled along the whole
//! ride, both in `f32` (a 10-minute ride of the extended car: 36,000 frames × 8 coordinates,
//! 1.15 MB). Between frames the coordinates are interpolated by a Catmull-Rom cubic, which
//! reproduces a quadratic exactly; a component of frequency f is off at mid-frame by
//! 3(2πfΔ)⁴/128 of its amplitude at most (Δ the frame interval): 6·10⁻⁶ at 1 Hz and 0.58 % at
//! 5 Hz for Δ = 1/50 s. The track between its samples is linear, as the ride's own sampled
//! profile is.

use super::{RideProfile, RideSettings, SimCar};
use crate::error::InputError;
use serde::{Deserialize, Serialize};

/// Most frames per simulated second (the display's rate).
pub const MAX_FRAME_RATE_HZ: f64 = 60.0;
/// Most frames recorded: a ride longer than 10 minutes is recorded less often.
pub const MAX_FRAMES: usize = 36_000;
/// Most track samples shipped with the frames.
pub const MAX_TRACK_SAMPLES: usize = 1 << 20;
/// The track is sampled at least this many times per car length (or at its own spacing, if
/// coarser).
pub const TRACK_SAMPLES_PER_CAR: f64 = 400.0;
/// How far the drawn track reaches beyond each end of the car, in car lengths.
pub const TRACK_MARGIN_CARS: f64 = 0.1;

/// A ride's frames (see the module doc). `x` is the distance along the track, ft; the leading
/// axle is at `lead_start_ft + V t` and axle k reads the track `axle_offset_ft[k]` behind it.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RideFrames {
    /// Δ, s: frame j is the state at t = j Δ.
    pub frame_s: f64,
    /// n, the coordinates per frame (the car's, in its [`SimCar`] order).
    pub dof_count: usize,
    /// V, ft/s.
    pub speed_ft_s: f64,
    /// The leading axle's position at t = 0, ft.
    pub lead_start_ft: f64,
    /// d_k, ft.
    pub axle_offset_ft: Vec<f64>,
    /// The first track sample's position, ft.
    pub track_start_ft: f64,
    /// The track samples' spacing, ft.
    pub track_spacing_ft: f64,
    /// q at every frame, ft or rad (frames × n).
    #[serde(skip)]
    pub coordinates: Vec<f32>,
    /// The track's elevation at every sample, ft.
    #[serde(skip)]
    pub track_ft: Vec<f32>,
}

impl RideFrames {
    /// The frames of a ride of `car` over `profile` with `settings` (before any is recorded):
    /// the stride, the track sampled over everything the car and its margins pass over.
    pub fn plan(car: &SimCar, profile: &RideProfile, settings: &RideSettings) -> RideFrames {
        let h = settings.dt_s;
        let samples = settings.samples();
        let mut stride = ((1.0 / (MAX_FRAME_RATE_HZ * h)) - 1e-9).ceil().max(1.0) as usize;
        stride = stride.max(samples.div_ceil(MAX_FRAMES));
        let v = settings.speed_ft_s();
        let span = car.axle_span_ft();
        let lead = profile.lead_start_ft(span, v);
        let l = car.length_ft;
        let margin = TRACK_MARGIN_CARS * l;
        // Every car point is within L of the leading axle.
        let lo = lead - l - margin;
        let hi = lead + v * settings.duration_s + l + margin;
        let target = l / TRACK_SAMPLES_PER_CAR;
        let (mut spacing, grid_start) = match profile {
            RideProfile::Sampled(p) => {
                let k = (target / p.spacing_ft).floor().max(1.0);
                (k * p.spacing_ft, Some((p.start_ft, p.spacing_ft)))
            }
            RideProfile::Defect(d) if d.length_ft > 0.0 => (target.min(d.length_ft / 20.0), None),
            _ => (target, None),
        };
        let needed = |s: f64| ((hi - lo) / s).ceil() + 2.0;
        if needed(spacing) > MAX_TRACK_SAMPLES as f64 {
            let factor = (needed(spacing) / MAX_TRACK_SAMPLES as f64).ceil();
            spacing *= factor;
        }
        let start = match grid_start {
            // On the profile's own grid, so that the samples are the ride's.
            Some((s0, _)) => s0 + ((lo - s0) / spacing).floor() * spacing,
            None => lo,
        };
        let count = (((hi - start) / spacing).ceil() as usize + 2).min(MAX_TRACK_SAMPLES);
        let track_ft = (0..count)
            .map(|i| profile.elevation_ft(start + i as f64 * spacing) as f32)
            .collect();
        RideFrames {
            frame_s: stride as f64 * h,
            dof_count: car.dof_count(),
            speed_ft_s: v,
            lead_start_ft: lead,
            axle_offset_ft: car.axle_offset_ft.clone(),
            track_start_ft: start,
            track_spacing_ft: spacing,
            coordinates: Vec::with_capacity(samples.div_ceil(stride) * car.dof_count()),
            track_ft,
        }
    }

    /// The ride's steps between two frames.
    pub fn stride(&self, dt_s: f64) -> usize {
        (self.frame_s / dt_s).round().max(1.0) as usize
    }

    /// Number of frames.
    pub fn len(&self) -> usize {
        self.coordinates
            .len()
            .checked_div(self.dof_count)
            .unwrap_or(0)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The time of the last frame, s.
    pub fn duration_s(&self) -> f64 {
        self.len().saturating_sub(1) as f64 * self.frame_s
    }

    /// Every field consistent and finite (frames that crossed from a worker and back), or the
    /// first that is not, named `frames`.
    pub fn validate(&self) -> Result<(), InputError> {
        let bad = |what: &str| Err(InputError::new("frames", what.to_string()));
        let positive = |v: f64| v.is_finite() && v > 0.0;
        if !positive(self.frame_s) || !positive(self.track_spacing_ft) {
            return bad("the frame interval and the track spacing must be positive");
        }
        if !(self.speed_ft_s.is_finite()
            && self.lead_start_ft.is_finite()
            && self.track_start_ft.is_finite())
        {
            return bad("the speed and the positions must be finite");
        }
        if self.dof_count == 0
            || self.dof_count > super::MAX_SIM_DOF
            || self.coordinates.is_empty()
            || !self.coordinates.len().is_multiple_of(self.dof_count)
        {
            return bad("the coordinates must be whole frames of 1 to 8 coordinates");
        }
        if self.len() > MAX_FRAMES || self.track_ft.len() > MAX_TRACK_SAMPLES {
            return bad("too many frames or track samples");
        }
        if self.track_ft.is_empty() || self.axle_offset_ft.iter().any(|d| !d.is_finite()) {
            return bad("the track must have samples and the axles finite offsets");
        }
        if self
            .coordinates
            .iter()
            .chain(&self.track_ft)
            .any(|v| !v.is_finite())
        {
            return bad("every coordinate and elevation must be finite");
        }
        Ok(())
    }

    /// Records frame `j`'s coordinates (the first `dof_count` of `q`).
    pub fn push(&mut self, q: &[f64]) {
        self.coordinates
            .extend(q[..self.dof_count].iter().map(|&v| v as f32));
    }

    /// The coordinates at `t_s` into `out` (n values): frame values at the frames, a
    /// Catmull-Rom cubic between them (the end frames repeated beyond the ends), `t_s` held
    /// within [0, the last frame].
    pub fn coordinates_at(&self, t_s: f64, out: &mut [f64]) {
        let n = self.dof_count;
        let frames = self.len();
        if frames == 0 {
            out[..n].fill(0.0);
            return;
        }
        let u = (t_s / self.frame_s).clamp(0.0, (frames - 1) as f64);
        let u = if u.is_nan() { 0.0 } else { u };
        let i = (u.floor() as usize).min(frames - 1);
        let f = u - i as f64;
        let at = |j: isize| {
            let j = j.clamp(0, frames as isize - 1) as usize;
            &self.coordinates[j * n..(j + 1) * n]
        };
        let i = i as isize;
        let (p0, p1, p2, p3) = (at(i - 1), at(i), at(i + 1), at(i + 2));
        let (f2, f3) = (f * f, f * f * f);
        for c in 0..n {
            let (a, b, cc, d) = (
                f64::from(p0[c]),
                f64::from(p1[c]),
                f64::from(p2[c]),
                f64::from(p3[c]),
            );
            out[c] = 0.5
                * (2.0 * b
                    + (cc - a) * f
                    + (2.0 * a - 5.0 * b + 4.0 * cc - d) * f2
                    + (3.0 * (b - cc) + d - a) * f3);
        }
    }

    /// The leading axle's position at `t_s`, ft.
    pub fn lead_ft(&self, t_s: f64) -> f64 {
        self.lead_start_ft + self.speed_ft_s * t_s
    }

    /// The track's elevation at `x_ft`, ft: linear between the samples, held beyond them.
    pub fn elevation_ft(&self, x_ft: f64) -> f64 {
        let n = self.track_ft.len();
        if n == 0 {
            return 0.0;
        }
        let u = (x_ft - self.track_start_ft) / self.track_spacing_ft;
        if u.is_nan() || u <= 0.0 {
            return f64::from(self.track_ft[0]);
        }
        let i = u.floor() as usize;
        if i + 1 >= n {
            return f64::from(self.track_ft[n - 1]);
        }
        let f = u - i as f64;
        f64::from(self.track_ft[i]) * (1.0 - f) + f64::from(self.track_ft[i + 1]) * f
    }

    /// The track samples between `lo_ft` and `hi_ft` (exclusive) and the two ends, as
    /// (position, elevation), descending in position: a polyline whose linear interpolation is
    /// [`Self::elevation_ft`] everywhere between the ends.
    pub fn track_between(&self, lo_ft: f64, hi_ft: f64, out: &mut Vec<[f64; 2]>) {
        out.clear();
        out.push([hi_ft, self.elevation_ft(hi_ft)]);
        let s = self.track_spacing_ft;
        let last = self.track_ft.len() as f64 - 1.0;
        let first = ((lo_ft - self.track_start_ft) / s).floor() + 1.0;
        let top = ((hi_ft - self.track_start_ft) / s).ceil() - 1.0;
        let (first, top) = (first.max(0.0), top.min(last));
        let mut i = top;
        while i >= first {
            let x = self.track_start_ft + i * s;
            if x > lo_ft && x < hi_ft {
                out.push([x, f64::from(self.track_ft[i as usize])]);
            }
            i -= 1.0;
        }
        out.push([lo_ft, self.elevation_ft(lo_ft)]);
    }
}
