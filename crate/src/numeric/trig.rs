//! sin x and cos x together from one argument reduction, for the phases e^(−iωτ) of the
//! extended car's axles that the figures' sweeps evaluate at every frequency. The standard
//! library's `sin_cos` is two calls on wasm (`sin` and `cos`, each reducing its argument); this
//! is the same method as theirs (FreeBSD's msun, as musl and Rust's libm port it): x = n π/2 + r
//! with |r| ≤ π/4 by Cody and Waite's reduction on a 33-bit leading part of π/2, and the two
//! kernel polynomials on r. Accurate to about one unit in the last place of the result for the
//! arguments the sweeps meet (|x| ≤ [`FAST_TRIG_LIMIT`]); larger or non-finite arguments go to
//! the standard library.

// msun's constants as it publishes them (more digits than an f64 holds; the nearest f64 is meant).
#![allow(clippy::excessive_precision)]

/// The largest |x| reduced here: n ≤ 2^20 keeps n · PIO2_HI exact (PIO2_HI has 33 significant
/// bits), as in msun's medium-size path.
pub const FAST_TRIG_LIMIT: f64 = 1.0e6;

/// π/2 split for the reduction: its first 33 bits and the rest (msun's pio2_1, pio2_1t).
const PIO2_HI: f64 = 1.570_796_326_734_125_614_17;
const PIO2_LO: f64 = 6.077_100_506_506_192_249_32e-11;
const TWO_OVER_PI: f64 = std::f64::consts::FRAC_2_PI;
/// 1.5 · 2^52: a sum with it rounds to an integer (|x| < 2^51).
const TO_INTEGER: f64 = 1.5 / f64::EPSILON;

/// sin r / r − 1 over r² on |r| ≤ π/4: msun's k_sin.c S1–S6.
const S: [f64; 6] = [
    -1.666_666_666_666_663_243_48e-1,
    8.333_333_333_322_489_461_24e-3,
    -1.984_126_982_985_794_931_34e-4,
    2.755_731_370_707_006_767_89e-6,
    -2.505_076_025_340_686_341_95e-8,
    1.589_690_995_211_550_102_21e-10,
];

/// (cos r − 1 + r²/2)/r⁴ on |r| ≤ π/4: msun's k_cos.c C1–C6.
const C: [f64; 6] = [
    4.166_666_666_666_660_190_37e-2,
    -1.388_888_888_887_410_957_49e-3,
    2.480_158_728_947_672_941_78e-5,
    -2.755_731_435_139_066_330_35e-7,
    2.087_572_321_298_174_827_90e-9,
    -1.135_964_755_778_819_482_65e-11,
];

/// (sin x, cos x).
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.is_nan() || x.abs() > FAST_TRIG_LIMIT {
        return x.sin_cos();
    }
    // The nearest integer, ties to even (1.5 · 2^52 added and taken away: no call to rint).
    let n = (x * TWO_OVER_PI + TO_INTEGER) - TO_INTEGER;
    let r = (x - n * PIO2_HI) - n * PIO2_LO;
    let z = r * r;
    let s = r + r * z * (S[0] + z * (S[1] + z * (S[2] + z * (S[3] + z * (S[4] + z * S[5])))));
    let tail = z * z * (C[0] + z * (C[1] + z * (C[2] + z * (C[3] + z * (C[4] + z * C[5])))));
    // 1 − z/2 + tail with the rounding of 1 − z/2 recovered (msun's __cos).
    let half = 0.5 * z;
    let w = 1.0 - half;
    let c = w + (((1.0 - w) - half) + tail);
    match (n as i64).rem_euclid(4) {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn sin_cos_agrees_with_the_standard_library_to_rounding() {
        // Every quadrant, near the multiples of π/4 and π/2 where the reduction cancels, and
        // the phases of the sweeps (ωτ up to 2π · 100 Hz · 2 s); beyond the limit, the standard
        // library's own values.
        let check = |x: f64| {
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            // Two units in the last place of 1: both are within about one of the true value.
            assert!(
                (s - s0).abs() <= 4.5e-16 && (c - c0).abs() <= 4.5e-16,
                "{x}: ({s}, {c}) vs ({s0}, {c0})"
            );
        };
        for i in -20_000..=20_000 {
            check(i as f64 * 1.0e-3 * std::f64::consts::PI);
            check(i as f64 * 0.0627);
            check(i as f64 * 0.25 * std::f64::consts::FRAC_PI_2 + 1e-12);
        }
        for x in [0.0, -0.0, 1e-300, 1256.6370614359173, 1.0e6, -1.0e6] {
            check(x);
        }
        assert_eq!(sin_cos(2.0e6), 2.0e6f64.sin_cos());
        assert!(sin_cos(f64::NAN).0.is_nan() && sin_cos(f64::INFINITY).1.is_nan());
    }
}
