//! Grids of evaluation points.

/// `count` points spaced evenly in log between `lo` and `hi` (both > 0).
pub fn log_space(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    let (a, b) = (lo.ln(), hi.ln());
    let last = count.saturating_sub(1).max(1) as f64;
    (0..count)
        .map(|i| (a + (b - a) * i as f64 / last).exp())
        .collect()
}

/// `count` points spaced evenly between `lo` and `hi`.
pub fn lin_space(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    let last = count.saturating_sub(1).max(1) as f64;
    (0..count)
        .map(|i| lo + (hi - lo) * i as f64 / last)
        .collect()
}

/// `acc.max(v)` for an `acc` that is not NaN (a running maximum), by one comparison: `v` if
/// `v > acc`, else `acc` (so a NaN `v` is skipped, as `f64::max` skips it). In wasm
/// `f64::max` is a call of compiler-builtins' `fmax` (wasm's `f64.max` propagates NaN where
/// IEEE 754's maxNum ignores it): 3 % of a ride's time under node in session 10, in its
/// running rms and envelopes; this is one `f64.gt` and a `select`.
#[inline]
pub fn running_max(acc: f64, v: f64) -> f64 {
    if v > acc {
        v
    } else {
        acc
    }
}

/// `acc.min(v)` for an `acc` that is not NaN, by one comparison (see [`running_max`]).
#[inline]
pub fn running_min(acc: f64, v: f64) -> f64 {
    if v < acc {
        v
    } else {
        acc
    }
}

/// The range [min, max] of `x` in each of `buckets` consecutive runs of equal length (the
/// last may be shorter; fewer buckets when `x` is shorter): what a plot of a long history
/// draws so that no peak between the drawn samples is lost.
pub fn min_max_envelope(x: &[f64], buckets: usize) -> Vec<[f64; 2]> {
    if x.is_empty() || buckets == 0 {
        return Vec::new();
    }
    let per = x.len().div_ceil(buckets);
    x.chunks(per)
        .map(|c| {
            c.iter()
                .fold([f64::INFINITY, f64::NEG_INFINITY], |[lo, hi], &v| {
                    [running_min(lo, v), running_max(hi, v)]
                })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn the_envelope_keeps_every_extreme_of_each_run() {
        // 10 samples in 4 runs of ⌈10/4⌉ = 3: [0, 5, −2], [1, 1, 9], [−7, 3, 0], [4].
        let x = [0.0, 5.0, -2.0, 1.0, 1.0, 9.0, -7.0, 3.0, 0.0, 4.0];
        assert_eq!(
            min_max_envelope(&x, 4),
            vec![[-2.0, 5.0], [1.0, 9.0], [-7.0, 3.0], [4.0, 4.0]]
        );
        // More buckets than samples: one per sample; none for nothing.
        assert_eq!(min_max_envelope(&x[..2], 10), vec![[0.0, 0.0], [5.0, 5.0]]);
        assert!(min_max_envelope(&[], 10).is_empty());
        assert!(min_max_envelope(&x, 0).is_empty());
    }

    #[test]
    fn the_running_extremes_are_f64_max_and_min_of_a_number() {
        // f64::max and f64::min of a non-NaN running value, NaN and infinities included.
        let vals = [
            -3.5,
            0.0,
            2.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1e300,
        ];
        for &acc in vals.iter().filter(|a| !a.is_nan()) {
            for &v in &vals {
                assert_eq!(running_max(acc, v), acc.max(v), "max({acc}, {v})");
                assert_eq!(running_min(acc, v), acc.min(v), "min({acc}, {v})");
            }
        }
    }
}
