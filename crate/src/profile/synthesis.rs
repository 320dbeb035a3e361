//! A random-phase profile with a given spectrum, for tests and examples (deterministic: its own
//! small generator).

use rustfft::num_complex::Complex;
use rustfft::FftPlanner;
use std::f64::consts::PI;

/// SplitMix64 (Steele, Lea & Flood 2014): a tiny, fast, deterministic generator, so that test
/// and example profiles are reproducible from a seed on every platform without pulling a
/// `rand` dependency into the wasm.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A synthetic profile of `points` samples every `spacing_m` with one-sided PSD `psd(ν)`
/// (m²/(cycle/m)), by the random-phase method: y_n = Σ_k A_k cos(2π k n / N + θ_k) with
/// ν_k = k/(NΔx), k = 1 … ⌊N/2⌋, A_k = √(2 φ(ν_k) Δν), θ_k uniform from SplitMix64(`seed`),
/// summed by one inverse FFT. Negative or NaN φ counts as 0; empty unless spacing_m is finite
/// and > 0.
pub fn synthesize_profile(
    psd_m2_per_cycle_per_m: impl Fn(f64) -> f64,
    points: usize,
    spacing_m: f64,
    seed: u64,
) -> Vec<f64> {
    if points == 0 || !(spacing_m.is_finite() && spacing_m > 0.0) {
        return Vec::new();
    }
    let dnu = 1.0 / (points as f64 * spacing_m);
    let mut rng = SplitMix64(seed);
    let mut buf = vec![Complex::new(0.0, 0.0); points];
    for (k, z) in buf.iter_mut().enumerate().take(points / 2 + 1).skip(1) {
        let amplitude = (2.0 * psd_m2_per_cycle_per_m(k as f64 * dnu).max(0.0) * dnu).sqrt();
        *z = Complex::from_polar(amplitude, 2.0 * PI * rng.next_f64());
    }
    FftPlanner::new().plan_fft_inverse(points).process(&mut buf);
    buf.iter().map(|z| z.re).collect()
}
