//! The track a ride runs over: its elevation u(x), ft, at any distance x along the track, ft.
//!
//! * A sampled profile (uniform spacing, linear between the samples, which is what samples
//!   say of the track between them): synthetic from any library spectrum by the random-phase
//!   method ([`crate::profile::synthesize_profile`], seeded, reproducible), or a measured CSV
//!   profile ([`crate::profile::parse_profile_csv`], resampled uniformly).
//! * A discrete defect on level track, starting at `start_ft`, of length ℓ and depth D
//!   (positive D is a dip): a dipped joint u = −D(1 − |2ξ − 1|) (two straight ramps meeting
//!   at the joint, ξ = (x − x₀)/ℓ ∈ [0, 1]); a cosine dip u = −(D/2)(1 − cos 2πξ); a step
//!   down, u = −D ξ over the ramp ℓ and −D beyond it (ℓ = 0: a sharp step).
//! * A sine u = a sin(2πx/λ) (for the checks against the transfer functions).

use crate::error::{check_range, InputError};
use crate::excitation::TrackSpectrum;
use crate::profile::{resample_uniform, synthesize_profile, Profile, MAX_PROFILE_POINTS};
use crate::units::M_PER_FT;
use serde::{Deserialize, Serialize};

/// The three discrete defects.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DefectKind {
    /// A dipped rail joint: straight ramps down to the joint and back up.
    DippedJoint,
    /// A cosine dip (a bump if the depth is negative).
    Cosine,
    /// A step down over a ramp (a sharp step for length 0).
    Step,
}

impl DefectKind {
    pub const ALL: [DefectKind; 3] = [
        DefectKind::DippedJoint,
        DefectKind::Cosine,
        DefectKind::Step,
    ];

    /// The name on the command line: `dip`, `cosine`, `step`.
    pub fn key(self) -> &'static str {
        match self {
            DefectKind::DippedJoint => "dip",
            DefectKind::Cosine => "cosine",
            DefectKind::Step => "step",
        }
    }

    pub fn from_key(key: &str) -> Option<DefectKind> {
        DefectKind::ALL.into_iter().find(|k| k.key() == key)
    }
}

/// Longest defect accepted, ft.
pub const MAX_DEFECT_LENGTH_FT: f64 = 1000.0;
/// Deepest defect accepted, ft (2 ft: far beyond any track).
pub const MAX_DEFECT_DEPTH_FT: f64 = 2.0;

/// A discrete defect on level track (see the module doc).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Defect {
    pub kind: DefectKind,
    /// Length ℓ, ft (> 0, or ≥ 0 for a step).
    pub length_ft: f64,
    /// Depth D, ft (positive: down).
    pub depth_ft: f64,
    /// Where it starts along the track, ft.
    pub start_ft: f64,
}

impl Defect {
    /// Its fields in range: 0 < ℓ ≤ 1000 ft (0 ≤ ℓ for a step), |D| ≤ 2 ft.
    pub fn validate(&self) -> Result<(), InputError> {
        check_range(
            "defect_length",
            "defect length (ft)",
            self.length_ft,
            0.0,
            self.kind == DefectKind::Step,
            MAX_DEFECT_LENGTH_FT,
        )?;
        check_range(
            "defect_depth",
            "defect depth magnitude (ft)",
            self.depth_ft.abs(),
            0.0,
            true,
            MAX_DEFECT_DEPTH_FT,
        )
    }

    /// u(x), ft.
    pub fn elevation_ft(&self, x_ft: f64) -> f64 {
        let d = self.depth_ft;
        let xi = if self.length_ft > 0.0 {
            (x_ft - self.start_ft) / self.length_ft
        } else if x_ft >= self.start_ft {
            1.0
        } else {
            -1.0
        };
        match self.kind {
            DefectKind::Step if xi >= 1.0 => -d,
            _ if !(0.0..=1.0).contains(&xi) => 0.0,
            DefectKind::DippedJoint => -d * (1.0 - (2.0 * xi - 1.0).abs()),
            DefectKind::Cosine => -0.5 * d * (1.0 - (2.0 * std::f64::consts::PI * xi).cos()),
            DefectKind::Step => -d * xi,
        }
    }
}

/// A profile sampled every `spacing_ft` from `start_ft`; linear between the samples, held
/// at its end values beyond them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SampledProfile {
    pub start_ft: f64,
    pub spacing_ft: f64,
    pub elevation_ft: Vec<f64>,
}

impl SampledProfile {
    /// u(x), ft: linear interpolation between the samples.
    #[inline]
    pub fn elevation_ft(&self, x_ft: f64) -> f64 {
        let n = self.elevation_ft.len();
        if n == 0 {
            return 0.0;
        }
        let u = (x_ft - self.start_ft) / self.spacing_ft;
        if u.is_nan() || u <= 0.0 {
            return self.elevation_ft[0];
        }
        let i = u.floor() as usize;
        if i + 1 >= n {
            return self.elevation_ft[n - 1];
        }
        let f = u - i as f64;
        self.elevation_ft[i] * (1.0 - f) + self.elevation_ft[i + 1] * f
    }

    /// Length covered, ft.
    pub fn length_ft(&self) -> f64 {
        self.spacing_ft * self.elevation_ft.len().saturating_sub(1) as f64
    }
}

/// Longest synthetic profile, ft (about 380 miles; with [`MAX_PROFILE_POINTS`] samples).
pub const MAX_SYNTHETIC_LENGTH_FT: f64 = 2.0e6;

/// A profile of at least `length_ft` (the sample count rounded up to a power of two) sampled
/// every `spacing_ft` drawn from `spectrum` by the random-phase method with `seed`
/// (reproducible on every platform), starting at 0. Refused,
/// naming `length`, if it is not in 0 < length ≤ 2·10⁶ ft or needs more than
/// [`MAX_PROFILE_POINTS`] samples.
pub fn synthetic_profile(
    spectrum: &TrackSpectrum,
    length_ft: f64,
    spacing_ft: f64,
    seed: u64,
) -> Result<SampledProfile, InputError> {
    synthetic_profile_in_band(spectrum, length_ft, spacing_ft, seed, 0.0, f64::INFINITY)
}

/// [`synthetic_profile`] with the spectrum kept only between the wavenumbers `lo` and `hi`
/// cycles/ft (for checks against a band-limited frequency-domain rms).
pub fn synthetic_profile_in_band(
    spectrum: &TrackSpectrum,
    length_ft: f64,
    spacing_ft: f64,
    seed: u64,
    lo_cycles_per_ft: f64,
    hi_cycles_per_ft: f64,
) -> Result<SampledProfile, InputError> {
    spectrum.validate()?;
    check_range(
        "length",
        "profile length (ft)",
        length_ft,
        0.0,
        false,
        MAX_SYNTHETIC_LENGTH_FT,
    )?;
    if !(spacing_ft.is_finite() && spacing_ft > 0.0) {
        return Err(InputError::new(
            "dt",
            format!("the profile's spacing must be a positive number of ft, got {spacing_ft}"),
        ));
    }
    // A power of two: the synthesis is one inverse FFT, several times faster at such a size
    // than at an arbitrary one (Bluestein's); the extra track lies beyond the ride.
    let points = ((length_ft / spacing_ft).ceil() as usize + 1).next_power_of_two();
    if points > MAX_PROFILE_POINTS {
        return Err(InputError::new(
            "length",
            format!(
                "a synthetic profile of {length_ft} ft every {spacing_ft:.4} ft needs {points} \
                 samples, more than {MAX_PROFILE_POINTS}: shorten it or lengthen the step"
            ),
        ));
    }
    let psd = |nu_per_m: f64| {
        let nu_per_ft = nu_per_m * M_PER_FT;
        if nu_per_ft < lo_cycles_per_ft || nu_per_ft > hi_cycles_per_ft {
            0.0
        } else {
            spectrum.psd_m2_per_cycle_per_m(nu_per_m)
        }
    };
    let y_m = synthesize_profile(psd, points, spacing_ft * M_PER_FT, seed);
    Ok(SampledProfile {
        start_ft: 0.0,
        spacing_ft,
        elevation_ft: y_m.iter().map(|y| y / M_PER_FT).collect(),
    })
}

/// A measured profile (SI, as read from its CSV) resampled uniformly at its median spacing, in
/// ft, starting at its first distance.
pub fn measured_profile(p: &Profile) -> Result<SampledProfile, crate::error::ProfileError> {
    let u = resample_uniform(p)?;
    Ok(SampledProfile {
        start_ft: p.distance_m.first().copied().unwrap_or(0.0) / M_PER_FT,
        spacing_ft: u.spacing_m / M_PER_FT,
        elevation_ft: u.elevation_m.iter().map(|y| y / M_PER_FT).collect(),
    })
}

/// Where a ride's leading axle is when a defect ride starts: this long before it reaches the
/// defect, s.
pub const DEFECT_LEAD_IN_S: f64 = 1.0;

/// The track of a ride.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum RideProfile {
    Sampled(SampledProfile),
    Defect(Defect),
    /// u = amplitude · sin(2πx/λ).
    Sine {
        amplitude_ft: f64,
        wavelength_ft: f64,
    },
}

impl RideProfile {
    /// u(x), ft.
    pub fn elevation_ft(&self, x_ft: f64) -> f64 {
        match self {
            RideProfile::Sampled(p) => p.elevation_ft(x_ft),
            RideProfile::Defect(d) => d.elevation_ft(x_ft),
            RideProfile::Sine {
                amplitude_ft,
                wavelength_ft,
            } => amplitude_ft * (2.0 * std::f64::consts::PI * x_ft / wavelength_ft).sin(),
        }
    }

    /// u(x − d_k), ft, into `out[k]` for each offset d_k of `offsets_ft` (the axles of a car
    /// whose leading axle is at `x_ft`): [`RideProfile::elevation_ft`] of each, to the bit,
    /// with the kind of profile matched once for all of them (a ride's 120,000 steps × 4
    /// axles: the lookup was 5 % of its time in wasm as one call per axle).
    pub fn elevations_ft(&self, x_ft: f64, offsets_ft: &[f64], out: &mut [f64]) {
        let pairs = out.iter_mut().zip(offsets_ft);
        match self {
            RideProfile::Sampled(p) => pairs.for_each(|(u, d)| *u = p.elevation_ft(x_ft - d)),
            _ => pairs.for_each(|(u, d)| *u = self.elevation_ft(x_ft - d)),
        }
    }

    /// Where the leading axle starts, ft, for a car whose last axle is `span_ft` behind it:
    /// a sampled profile with its last axle on the first sample, a defect
    /// [`DEFECT_LEAD_IN_S`] ahead at `speed_ft_s`, a sine at 0.
    pub fn lead_start_ft(&self, span_ft: f64, speed_ft_s: f64) -> f64 {
        match self {
            RideProfile::Sampled(p) => p.start_ft + span_ft,
            RideProfile::Defect(d) => d.start_ft - DEFECT_LEAD_IN_S * speed_ft_s,
            RideProfile::Sine { .. } => 0.0,
        }
    }

    /// The longest ride the profile allows, s: until the leading axle reaches the last sample
    /// (unlimited for a defect and a sine).
    pub fn max_duration_s(&self, span_ft: f64, speed_ft_s: f64) -> f64 {
        match self {
            RideProfile::Sampled(p) => ((p.length_ft() - span_ft) / speed_ft_s).max(0.0),
            _ => f64::INFINITY,
        }
    }

    /// The spacing of its samples, ft (`None` if it is not sampled).
    pub fn spacing_ft(&self) -> Option<f64> {
        match self {
            RideProfile::Sampled(p) => Some(p.spacing_ft),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn defect_shapes() {
        let d = |kind| Defect {
            kind,
            length_ft: 10.0,
            depth_ft: 0.1,
            start_ft: 5.0,
        };
        let dip = d(DefectKind::DippedJoint);
        assert_eq!(dip.elevation_ft(4.0), 0.0);
        assert!((dip.elevation_ft(10.0) + 0.1).abs() < 1e-15);
        assert!((dip.elevation_ft(7.5) + 0.05).abs() < 1e-15);
        assert_eq!(dip.elevation_ft(16.0), 0.0);
        let cos = d(DefectKind::Cosine);
        assert!((cos.elevation_ft(10.0) + 0.1).abs() < 1e-15);
        assert!((cos.elevation_ft(7.5) + 0.05).abs() < 1e-15);
        let step = d(DefectKind::Step);
        assert!((step.elevation_ft(10.0) + 0.05).abs() < 1e-15);
        assert_eq!(step.elevation_ft(100.0), -0.1);
        let sharp = Defect {
            length_ft: 0.0,
            ..step
        };
        assert!(sharp.validate().is_ok());
        assert_eq!(sharp.elevation_ft(4.999), 0.0);
        assert_eq!(sharp.elevation_ft(5.0), -0.1);
        let bad = Defect {
            length_ft: 0.0,
            ..dip
        };
        let e = bad.validate().unwrap_err();
        assert_eq!(e.field, "defect_length");
    }

    #[test]
    fn the_axles_elevations_are_each_axles_lookup() {
        // A sampled profile (inside, between samples, before and beyond its ends), a defect
        // and a sine: elevations_ft gives elevation_ft(x − d_k) to the bit for every axle.
        let fra4 = TrackSpectrum::Fra { class: 4 };
        let sampled = synthetic_profile(&fra4, 2000.0, 0.8, 3).expect("valid");
        let profiles = [
            RideProfile::Sampled(sampled),
            RideProfile::Defect(Defect {
                kind: DefectKind::Cosine,
                length_ft: 12.0,
                depth_ft: 0.05,
                start_ft: 100.0,
            }),
            RideProfile::Sine {
                amplitude_ft: 0.01,
                wavelength_ft: 39.0,
            },
        ];
        let offsets = [0.0, 8.5, 59.5, 68.0];
        for p in &profiles {
            for x in [-50.0, 0.0, 0.3, 68.0, 104.7, 777.77, 1999.9, 2100.0, 5000.0] {
                let mut got = [0.0; 4];
                p.elevations_ft(x, &offsets, &mut got);
                for (k, d) in offsets.iter().enumerate() {
                    assert_eq!(got[k].to_bits(), p.elevation_ft(x - d).to_bits(), "{x} {d}");
                }
            }
        }
    }

    #[test]
    fn synthetic_profile_has_the_spectrum_variance_and_is_reproducible() {
        let fra4 = TrackSpectrum::Fra { class: 4 };
        let (lo, hi) = (1.0 / 1000.0, 1.0 / 5.0);
        let a = synthetic_profile_in_band(&fra4, 50_000.0, 0.5, 7, lo, hi).expect("valid");
        let b = synthetic_profile_in_band(&fra4, 50_000.0, 0.5, 7, lo, hi).expect("valid");
        assert_eq!(a, b);
        // Random-phase: the variance is Σ A_k²/2 = Σ φ(ν_k) Δν exactly (Parseval), the
        // spectrum's integral over the band to the grid's resolution.
        let n = a.elevation_ft.len() as f64;
        let mean = a.elevation_ft.iter().sum::<f64>() / n;
        let var = a
            .elevation_ft
            .iter()
            .map(|y| (y - mean).powi(2))
            .sum::<f64>()
            / n;
        let dnu = 1.0 / (n * 0.5);
        let want: f64 = (1..(n as usize / 2))
            .map(|k| k as f64 * dnu)
            .filter(|nu| *nu >= lo && *nu <= hi)
            .map(|nu| fra4.psd_ft2_per_cycle_per_ft(nu) * dnu)
            .sum();
        assert!((var - want).abs() < 1e-9 * want, "{var} vs {want}");
    }
}
