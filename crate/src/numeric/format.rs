//! Numbers in exponential notation, written once.
//!
//! Rust's `{:.Ne}` (`LowerExp`) brings its own code paths of the float formatter (about 1 KB
//! gzipped of the page's wasm module) beside the fixed-point ones (`{:.N}`) that the page needs
//! anyway; [`exponential`] writes the same text from the fixed-point formatter's digits.

/// `v` in exponential notation with `decimals` digits after the point (at most 17, which is
/// more than a double carries), exactly as Rust's `format!("{v:.decimals$e}")` writes it:
/// `1.2340e-4`, `1e3`, `-2.50e0`, `0.0e0`, `NaN`, `inf`. Its digits are those of the exact
/// binary value (every finite double is a decimal of at most 1074 places, which the
/// fixed-point formatter writes out exactly) rounded to `decimals + 1` significant digits half
/// to even, as Rust rounds them.
pub fn exponential(v: f64, decimals: usize) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    let decimals = decimals.min(17);
    let n = decimals as u32 + 1;
    // The first n significant digits as an integer m, the next digit, whether any digit after
    // that is not 0, and the place of the first: 10^exp.
    let (mut m, mut next, mut beyond) = (0u64, 0u8, false);
    let (mut count, mut int_len, mut lead, mut point) = (0u32, 0i32, 0i32, false);
    for b in format!("{:.1074}", v.abs()).bytes() {
        if b == b'.' {
            point = true;
            continue;
        }
        int_len += i32::from(!point);
        let d = b.wrapping_sub(b'0');
        if count == 0 && d == 0 {
            lead += 1;
            continue;
        }
        if count < n {
            m = 10 * m + u64::from(d);
        } else if count == n {
            next = d;
        } else {
            beyond |= d != 0;
        }
        count += 1;
    }
    let mut exp = if count == 0 { 0 } else { int_len - 1 - lead };
    if count < n {
        m *= 10u64.pow(n - count);
    }
    // Half to even; a carry out of the first digit (9.96 → 10.0) adds a digit: drop it.
    if next > 5 || (next == 5 && (beyond || m % 2 == 1)) {
        m += 1;
        if m == 10u64.pow(n) {
            m /= 10;
            exp += 1;
        }
    }
    let sign = if v.is_sign_negative() { "-" } else { "" };
    let unit = 10u64.pow(n - 1);
    if decimals == 0 {
        format!("{sign}{m}e{exp}")
    } else {
        format!("{sign}{}.{:0decimals$}e{exp}", m / unit, m % unit)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    fn agrees(v: f64) {
        for d in [0, 1, 2, 3, 4, 6, 9, 16, 17] {
            assert_eq!(
                exponential(v, d),
                format!("{v:.d$e}"),
                "{v:e} at {d} decimals"
            );
        }
    }

    #[test]
    fn it_writes_what_rusts_lower_exp_writes() {
        // Ties of the exact value (half to even), carries into a new digit, powers of ten and
        // their neighbours, the extremes, zeros and the non-finite values.
        for v in [
            0.0,
            -0.0,
            1.0,
            -1.0,
            2.5,
            3.5,
            0.125,
            0.375,
            1.25,
            9.5,
            95.0,
            9.96,
            9.99999999,
            999_999.5,
            1e-4,
            1e-3,
            1e-5,
            0.001,
            0.002,
            5e-4,
            1e3,
            1e5,
            1e21,
            1e22,
            1e300,
            1e-300,
            123_456_789.0,
            12_345.5,
            1_234_567.5,
            4.5e15,
            9_007_199_254_740_993.0,
            1.5e-7,
            f64::MAX,
            f64::MIN_POSITIVE,
            5e-324,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            2.07,
            2.64,
            1.2345e-5,
            9.99995e-5,
            0.000_999_95,
        ] {
            agrees(v);
        }
        for e in -30..30 {
            let p = 10f64.powi(e);
            agrees(p);
            agrees(p.next_up());
            agrees(p.next_down());
            agrees(-2.5 * p);
        }
        // Seeded random doubles over the whole range, and decimal-looking ones.
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        for _ in 0..3000 {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let bits = f64::from_bits(seed);
            if bits.is_finite() {
                agrees(bits);
            }
            let decimal = ((seed >> 40) as f64) * 10f64.powi((seed % 40) as i32 - 25);
            agrees(decimal);
        }
    }
}
