//! A profile on a uniform grid: resampling at the median spacing (linear interpolation between
//! the samples) and the removal of a least-squares straight line.

use super::{Profile, MAX_PROFILE_POINTS};
use crate::error::ProfileError;
use serde::{Deserialize, Serialize};

/// A profile sampled every `spacing_m`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct UniformProfile {
    pub spacing_m: f64,
    pub elevation_m: Vec<f64>,
    /// Whether the samples were interpolated (false: the file's own samples).
    pub resampled: bool,
}

/// Samples `p` uniformly. h = median spacing; when every spacing is within 1e-6·h of h the
/// samples are kept (spacing (x_last − x_first)/(N − 1)), otherwise they are linearly
/// interpolated onto x_first + i·Δ, Δ = (x_last − x_first)/round((x_last − x_first)/h), which
/// ends on x_last.
pub fn resample_uniform(p: &Profile) -> Result<UniformProfile, ProfileError> {
    let (xs, ys) = (&p.distance_m, &p.elevation_m);
    let n = xs.len();
    if ys.len() != n {
        return Err(ProfileError::new(format!(
            "the profile has {n} distances but {} elevations",
            ys.len()
        )));
    }
    let (Some(&first), Some(&last)) = (xs.first(), xs.last()) else {
        return Err(ProfileError::new("the profile has no points"));
    };
    let length_m = last - first;
    // Every spacing within 0.49e-6 of the first implies every spacing within 1e-6 of the
    // median: the common case needs no sort.
    let h0 = xs.get(1).map_or(0.0, |x| x - first);
    let near_first = |w: &[f64]| ((w[1] - w[0]) - h0).abs() <= 0.49e-6 * h0;
    let irregular = if h0.is_finite() && h0 > 0.0 && xs.windows(2).all(near_first) {
        None
    } else {
        let mut spacings: Vec<f64> = xs.windows(2).map(|w| w[1] - w[0]).collect();
        if let Some(i) = spacings.iter().position(|d| !(d.is_finite() && *d > 0.0)) {
            return Err(ProfileError::new(format!(
                "distances must increase strictly: point {} is at {} m after {} m",
                i + 1,
                xs[i + 1],
                xs[i]
            )));
        }
        let Some(h) = median(&mut spacings) else {
            return Err(ProfileError::new(format!(
                "the profile has {n} point, at least 2 are needed"
            )));
        };
        (!spacings.iter().all(|d| (d - h).abs() <= 1e-6 * h)).then_some(h)
    };
    let Some(h) = irregular else {
        return Ok(UniformProfile {
            spacing_m: length_m / (n - 1) as f64,
            elevation_m: ys.clone(),
            resampled: false,
        });
    };
    let intervals = (length_m / h).round();
    if !intervals.is_finite() || intervals >= MAX_PROFILE_POINTS as f64 {
        return Err(ProfileError::new(format!(
            "resampling {length_m} m at the median spacing {h} m would need {intervals} points, \
             at most {MAX_PROFILE_POINTS} are accepted (the spacing is too irregular)"
        )));
    }
    let intervals = intervals as usize;
    let spacing_m = length_m / intervals as f64;
    let mut j = 0;
    let elevation_m = (0..=intervals)
        .map(|i| {
            let x = first + i as f64 * spacing_m;
            while j + 2 < n && xs[j + 1] < x {
                j += 1;
            }
            let t = ((x - xs[j]) / (xs[j + 1] - xs[j])).clamp(0.0, 1.0);
            ys[j] + t * (ys[j + 1] - ys[j])
        })
        .collect();
    Ok(UniformProfile {
        spacing_m,
        elevation_m,
        resampled: true,
    })
}

/// The median of `v` (reordered); the mean of the two middle values for an even count.
pub(super) fn median(v: &mut [f64]) -> Option<f64> {
    let even = v.len().is_multiple_of(2);
    let mid = v.len() / 2;
    if v.is_empty() {
        return None;
    }
    let (below, &mut upper, _) = v.select_nth_unstable_by(mid, f64::total_cmp);
    if even {
        let lower = below.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        Some(0.5 * (lower + upper))
    } else {
        Some(upper)
    }
}

/// Subtracts the least-squares straight line a + b·i (sample index i) from `y`:
/// b = Σ (i − ī) y_i / Σ (i − ī)², a = ȳ − b ī.
pub fn detrend_linear(y: &mut [f64]) {
    if y.is_empty() {
        return;
    }
    let n = y.len() as f64;
    let centre = (n - 1.0) / 2.0;
    let mean = y.iter().sum::<f64>() / n;
    let sxx = n * (n * n - 1.0) / 12.0;
    let sxy: f64 = y
        .iter()
        .enumerate()
        .map(|(i, v)| (i as f64 - centre) * v)
        .sum();
    let slope = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    for (i, v) in y.iter_mut().enumerate() {
        *v -= mean + slope * (i as f64 - centre);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn median_of_odd_and_even_counts() {
        assert_eq!(median(&mut [3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(&mut [4.0, 1.0, 3.0, 2.0]), Some(2.5));
        assert_eq!(median(&mut []), None);
    }
}
