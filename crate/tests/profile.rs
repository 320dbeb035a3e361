//! Measured track profiles: CSV import, resampling, Welch spectra against synthetic profiles of
//! known spectrum, the mid-chord correction, the power-law fit and its peaks. Native and wasm.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use railcar::profile::{
    analyse_profile, averaged_dof, chi_square_quantile, chord_gain, chord_measure, correct_chord,
    detrend_linear, fit_power_law, parse_profile_csv, resample_uniform, spectral_peaks,
    synthesize_profile, welch_psd, ChordCorrection, ImportOptions, LengthUnit, Profile,
    ProfileOptions, SpatialPsd, WelchOptions, Window, MIN_PROFILE_POINTS,
};
use railcar::ProfileError;
use std::f64::consts::PI;

/// A Gaussian profile of one-sided PSD `truth`: the sum of 8 independent random-phase profiles
/// of PSD truth/8, so that each line's amplitude is (nearly) Rayleigh. One random-phase profile
/// has fixed amplitudes and scatters less than the χ² statistics assume (at ν = 8 its mean
/// ln(φ̂/φ) is −0.07, not ψ(4) − ln 4 = −0.13).
fn gaussian(truth: impl Fn(f64) -> f64, points: usize, spacing_m: f64, seed: u64) -> Vec<f64> {
    let mut y = vec![0.0; points];
    for j in 0..8 {
        let part = synthesize_profile(|nu| truth(nu) / 8.0, points, spacing_m, seed * 8 + j);
        for (a, b) in y.iter_mut().zip(part) {
            *a += b;
        }
    }
    y
}

/// The detrended profile's Welch spectrum.
fn spectrum(y: &[f64], spacing_m: f64, opts: &WelchOptions) -> SpatialPsd {
    let mut y = y.to_vec();
    detrend_linear(&mut y);
    welch_psd(&y, spacing_m, opts).expect("valid Welch options")
}

/// Over the bins with lo ≤ ν ≤ hi: the fraction whose band holds `truth`, and the mean ratio
/// estimate / truth.
fn coverage(psd: &SpatialPsd, truth: impl Fn(f64) -> f64, lo: f64, hi: f64) -> (f64, f64, usize) {
    let (mut inside, mut ratio, mut count) = (0usize, 0.0, 0usize);
    for (&nu, &p) in psd.nu_cycles_per_m.iter().zip(&psd.psd_m2_per_cycle_per_m) {
        if nu < lo || nu > hi {
            continue;
        }
        let t = truth(nu);
        if p * psd.lower_factor <= t && t <= p * psd.upper_factor {
            inside += 1;
        }
        ratio += p / t;
        count += 1;
    }
    (inside as f64 / count as f64, ratio / count as f64, count)
}

fn variance(y: &[f64]) -> f64 {
    let m = y.iter().sum::<f64>() / y.len() as f64;
    y.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / y.len() as f64
}

fn integral(psd: &SpatialPsd) -> f64 {
    let dnu = 1.0 / (psd.segment_points as f64 * psd.spacing_m);
    psd.psd_m2_per_cycle_per_m.iter().sum::<f64>() * dnu
}

/// `rows` as CSV text, one "distance,elevation" per line.
fn csv(rows: impl IntoIterator<Item = (f64, f64)>) -> String {
    rows.into_iter()
        .map(|(x, y)| format!("{x},{y}\n"))
        .collect()
}

/// n rows 0,0 … n−1,n−1.
fn ramp(n: usize) -> String {
    csv((0..n).map(|i| (i as f64, i as f64)))
}

fn parse_err(text: &str) -> ProfileError {
    parse_profile_csv(text.as_bytes(), &ImportOptions::default()).expect_err("a bad file")
}

fn assert_error(e: &ProfileError, line: Option<usize>, words: &[&str]) {
    assert_eq!(e.line, line, "{e}");
    for w in words {
        assert!(e.message.contains(w), "{w:?} not in {e}");
    }
}

#[test]
fn welch_recovers_a_known_spectrum_within_its_band() {
    // φ = A/ν² + B (roughness plus a measurement floor), 2^18 points at 0.25 m (65 km).
    let truth = |nu: f64| 1e-6 / (nu * nu) + 1e-6;
    let y = gaussian(truth, 1 << 18, 0.25, 1);
    let psd = spectrum(&y, 0.25, &WelchOptions::default());
    assert_eq!(psd.segment_points, 8192);
    assert_eq!(psd.segments, 63);
    // Hann at 50 %: ν ≈ 1.89 K.
    assert!(
        (psd.dof / psd.segments as f64 - 1.89).abs() < 0.02,
        "{}",
        psd.dof
    );
    let (inside, ratio, bins) = coverage(&psd, truth, 0.02, 1.5);
    assert!(bins > 2500);
    assert!(
        inside >= 0.9,
        "only {inside} of the bins inside their 95 % band"
    );
    assert!((ratio - 1.0).abs() < 0.03, "mean ratio {ratio}");
    // Frequencies k/(SΔx), DC dropped, Nyquist last.
    assert_eq!(psd.nu_cycles_per_m.len(), 4096);
    assert!((psd.nu_cycles_per_m[0] - 1.0 / 2048.0).abs() < 1e-15);
    assert!((psd.nu_cycles_per_m[4095] - 2.0).abs() < 1e-12);
}

#[test]
fn parseval_holds_for_hann_with_overlap() {
    // Flat below 0.1 cycle/m, so that little variance is below the first bin.
    let truth = |nu: f64| 1e-5 / (nu * nu + 0.01) + 1e-6;
    let mut y = synthesize_profile(truth, 1 << 17, 0.25, 2);
    detrend_linear(&mut y);
    let psd = welch_psd(&y, 0.25, &WelchOptions::default()).unwrap();
    assert!((psd.variance_m2 / variance(&y) - 1.0).abs() < 1e-12);
    let r = integral(&psd) / variance(&y);
    assert!((r - 1.0).abs() < 1e-2, "Σ φ Δν / variance = {r}");
}

#[test]
fn parseval_is_exact_for_rectangular_segments_tiling_the_record() {
    let truth = |nu: f64| 1e-6 / (nu * nu) + 1e-6;
    let mut y = synthesize_profile(truth, 1 << 14, 0.3, 3);
    detrend_linear(&mut y);
    // One segment: the variance of the detrended profile.
    let whole = WelchOptions {
        segment_points: Some(1 << 14),
        overlap: 0.0,
        window: Window::Rectangular,
    };
    let psd = welch_psd(&y, 0.3, &whole).unwrap();
    assert_eq!(psd.segments, 1);
    assert!((psd.dof - 2.0).abs() < 1e-12);
    assert!((integral(&psd) / variance(&y) - 1.0).abs() < 1e-9);
    // Eight segments tiling it: the mean of their variances (each about its own mean).
    let tiles = WelchOptions {
        segment_points: Some(1 << 11),
        ..whole
    };
    let psd = welch_psd(&y, 0.3, &tiles).unwrap();
    assert_eq!(psd.segments, 8);
    assert!((psd.dof - 16.0).abs() < 1e-12);
    let mean_var = y.chunks(1 << 11).map(variance).sum::<f64>() / 8.0;
    assert!((integral(&psd) / mean_var - 1.0).abs() < 1e-9);
    // ... which misses the variance of the segment means, so it is below the whole's.
    assert!(mean_var < 0.99 * variance(&y));
}

#[test]
fn a_sine_on_a_bin_is_a_line_whose_integral_is_half_its_amplitude_squared() {
    let (s, dx, k0, a) = (1024usize, 0.25, 37usize, 0.003);
    let wavelength = s as f64 * dx / k0 as f64;
    let y: Vec<f64> = (0..16 * s)
        .map(|i| a * (2.0 * PI * i as f64 * dx / wavelength + 0.3).sin())
        .collect();
    let opts = WelchOptions {
        segment_points: Some(s),
        ..WelchOptions::default()
    };
    let psd = welch_psd(&y, dx, &opts).unwrap();
    let phi = &psd.psd_m2_per_cycle_per_m;
    let peak = (0..phi.len())
        .max_by(|&i, &j| phi[i].total_cmp(&phi[j]))
        .unwrap();
    assert_eq!(peak + 1, k0, "the line is at bin k0");
    let dnu = 1.0 / (s as f64 * dx);
    let line: f64 = phi[k0 - 2..=k0].iter().sum::<f64>() * dnu;
    assert!((line / (a * a / 2.0) - 1.0).abs() < 1e-9, "{line}");
    assert!((integral(&psd) / (a * a / 2.0) - 1.0).abs() < 1e-9);
}

#[test]
fn chord_measurement_is_undone_over_the_trusted_bands() {
    // The paper's 14 ft rod; b/2 = 8 samples.
    let b = 14.0 * 0.3048;
    let dx = b / 16.0;
    let truth = |nu: f64| 2e-7 / (nu * nu) + 1e-7;
    let y = gaussian(truth, 1 << 18, dx, 4);
    assert!(chord_measure(&y, dx * 1.01, b).is_err(), "b/2 not whole");
    let measured = chord_measure(&y, dx, b).unwrap();
    assert_eq!(measured.len(), (1 << 18) - 16);
    assert!((measured[0] - (y[8] - 0.5 * (y[0] + y[16]))).abs() < 1e-18);
    let raw = spectrum(&measured, dx, &WelchOptions::default());
    let c = ChordCorrection::default();
    assert!((c.chord_m - b).abs() < 1e-12);
    let corrected = correct_chord(&raw, &c).unwrap();
    let (inside, ratio, bins) = coverage(&corrected.psd, truth, 0.0, 1.5);
    assert!(bins > 1000);
    assert!(inside >= 0.9, "only {inside} inside their band");
    assert!((ratio - 1.0).abs() < 0.05, "mean ratio {ratio}");
    // Uncorrected, the measured spectrum is far from the truth at long wavelengths.
    let (_, raw_ratio, _) = coverage(&raw, truth, 0.01, 0.05);
    assert!(raw_ratio < 0.3, "{raw_ratio}");
    // Trusted: exactly the bins with H ≥ 1/4, the bands between the zeros ν = 2j/b.
    assert_eq!(corrected.trusted.len(), raw.nu_cycles_per_m.len());
    for (&nu, &t) in raw.nu_cycles_per_m.iter().zip(&corrected.trusted) {
        assert_eq!(t, chord_gain(nu, b) >= 0.25, "{nu}");
        let nearest_zero = (nu * b / 2.0).round() * 2.0 / b;
        if (nu - nearest_zero).abs() < 0.05 / b {
            assert!(!t, "a bin next to a zero of H is trusted: {nu}");
        }
    }
    let bands = &corrected.trusted_bands_cycles_per_m;
    let cut = (0.75f64).acos() / PI / b;
    assert!(
        (bands[0][0] - cut).abs() < 1e-12,
        "low-ν cut {:?}",
        bands[0]
    );
    assert!(bands.len() >= 4);
    for band in bands {
        for j in 1..8 {
            let zero = 2.0 * j as f64 / b;
            assert!(zero < band[0] || zero > band[1], "zero {zero} in {band:?}");
        }
        assert!(chord_gain(band[0], b) >= 0.25 - 1e-9 && chord_gain(band[1], b) >= 0.25 - 1e-9);
    }
    for &nu in &corrected.psd.nu_cycles_per_m {
        assert!(bands.iter().any(|bd| bd[0] <= nu && nu <= bd[1]), "{nu}");
    }
}

#[test]
fn the_fit_recovers_k_and_n_with_the_bias_correction() {
    let (k, n) = (3e-7, 2.0);
    let truth = |nu: f64| k * nu.powf(-n);
    let y = gaussian(truth, 1 << 18, 0.25, 5);
    let fit = fit_power_law(&spectrum(&y, 0.25, &WelchOptions::default()), [1.5, 100.0]).unwrap();
    assert!((fit.n - n).abs() < 0.05, "n = {}", fit.n);
    assert!((fit.k / k - 1.0).abs() < 0.05, "K = {}", fit.k);
    assert!(fit.r_squared > 0.9, "{}", fit.r_squared);
    assert!((fit.nu_band_cycles_per_m[0] - 0.01).abs() < 1e-15);

    // Few degrees of freedom (4 Hann segments, no overlap: ν = 8), a steeper slope: the log
    // bias ψ(4) − ln 4 = −0.130 would put K 12 % low uncorrected.
    let (k, n) = (1e-8, 3.0);
    let truth = |nu: f64| k * nu.powf(-n);
    let y = gaussian(truth, 1 << 18, 0.25, 6);
    let opts = WelchOptions {
        segment_points: Some(1 << 16),
        overlap: 0.0,
        window: Window::Hann,
    };
    let psd = spectrum(&y, 0.25, &opts);
    assert!((psd.dof - 8.0).abs() < 1e-12);
    let fit = fit_power_law(&psd, [1.5, 100.0]).unwrap();
    assert!((fit.n - n).abs() < 0.05, "n = {}", fit.n);
    assert!((fit.k / k - 1.0).abs() < 0.05, "K = {}", fit.k);
    let bias = 1.0 + 0.5 + 1.0 / 3.0 - 0.577_215_664_901_532_9 - 4f64.ln();
    assert!(
        (fit.k * bias.exp() / k - 1.0).abs() > 0.08,
        "the correction matters"
    );
}

#[test]
fn the_fit_weights_each_decade_equally() {
    // A noiseless spectrum over 0.01 … 1 cycle/m, slope −2 in the first decade and −4 in the
    // second: weighted by Δ ln ν the fit is n = 3 (the kink is symmetric in ln ν); an equally
    // weighted fit over the linearly spaced bins would give n ≈ 3.9, the second decade
    // holding 90 % of them.
    let dnu = 1e-4;
    let nu: Vec<f64> = (100..=10_000).map(|k| k as f64 * dnu).collect();
    let phi = |v: f64| {
        if v < 0.1 {
            v.powi(-2)
        } else {
            0.01 * v.powi(-4)
        }
    };
    let psd = SpatialPsd {
        psd_m2_per_cycle_per_m: nu.iter().map(|&v| phi(v)).collect(),
        nu_cycles_per_m: nu,
        segments: 1,
        segment_points: 100_001,
        dof: 1e12,
        confidence: 0.95,
        lower_factor: 1.0,
        upper_factor: 1.0,
        spacing_m: 0.1,
        variance_m2: 1.0,
        bin_correlation: [0.0; 3],
    };
    let fit = fit_power_law(&psd, [1.0, 100.0]).unwrap();
    assert_eq!(fit.points, 9901);
    assert!((fit.n - 3.0).abs() < 0.02, "n = {}", fit.n);
    assert!(fit.r_squared < 0.999);
}

#[test]
fn fit_band_errors_name_the_band_and_the_resolvable_range() {
    let y = synthesize_profile(|nu| 1e-6 / (nu * nu), 4096, 0.25, 7);
    let psd = spectrum(&y, 0.25, &WelchOptions::default());
    let e = fit_power_law(&psd, [100.0, 1.5]).unwrap_err();
    assert_error(&e, None, &["fit_band", "0 < low < high", "[100, 1.5]"]);
    assert!(fit_power_law(&psd, [0.0, 1.0]).is_err());
    assert!(fit_power_law(&psd, [1.0, f64::NAN]).is_err());
    // Segment 512 × 0.25 m = 128 m: 200 … 1000 m holds no bin.
    let e = fit_power_law(&psd, [200.0, 1000.0]).unwrap_err();
    assert_error(
        &e,
        None,
        &["fit_band", "holds 0 bins", "0.500 m to 128.0 m"],
    );
}

#[test]
fn spectral_peaks_find_a_12_m_rail_line() {
    // A 12 m (≈ 39 ft rail) line of 2 mm on φ = K/ν², off the bins (2048/12 = 170.7).
    let (k, dx, lambda) = (1e-6, 0.25, 12.0);
    let base = synthesize_profile(|nu| k / (nu * nu), 1 << 18, dx, 8);
    let y: Vec<f64> = base
        .iter()
        .enumerate()
        .map(|(i, v)| v + 0.002 * (2.0 * PI * i as f64 * dx / lambda).cos())
        .collect();
    let psd = spectrum(&y, dx, &WelchOptions::default());
    let fit = fit_power_law(&psd, [1.5, 100.0]).unwrap();
    let peaks = spectral_peaks(&psd, &fit, 5);
    assert!(!peaks.is_empty() && peaks.len() <= 5);
    let dnu = 1.0 / (psd.segment_points as f64 * dx);
    let top = &peaks[0];
    // The line is at bin 170.67; the parabola through ln φ puts it within a tenth of a bin.
    assert!(
        (top.nu_cycles_per_m - 1.0 / lambda).abs() < 0.1 * dnu,
        "{top:?}"
    );
    assert!(
        (top.wavelength_m - lambda).abs() < 0.1 * lambda * lambda * dnu,
        "{top:?}"
    );
    assert!(top.ratio_to_background > 10.0 * psd.upper_factor, "{top:?}");
    assert!(peaks
        .windows(2)
        .all(|w| w[0].ratio_to_background >= w[1].ratio_to_background));
    assert!(peaks
        .iter()
        .all(|p| p.ratio_to_background > psd.upper_factor));
    // Without the line, no peak: the threshold holds the false alarms of the whole band to 5 %.
    let psd = spectrum(&base, dx, &WelchOptions::default());
    let quiet = spectral_peaks(&psd, &fit_power_law(&psd, [1.5, 100.0]).unwrap(), 5);
    assert!(quiet.is_empty(), "{quiet:?}");
}

#[test]
fn a_curved_spectrum_without_lines_has_no_peaks() {
    // An FRA-shaped spectrum bends from ν^−2 to ν^−4 around 0.13 cycle/m: a single K ν^−n fit
    // lies below it near the knee by almost 2×, but the local background follows the bend.
    let nu_c: f64 = 0.8245 / (2.0 * PI);
    let shape = |nu: f64| 1e-6 * nu_c * nu_c / (nu * nu * (nu * nu + nu_c * nu_c));
    for seed in [1, 2, 3] {
        let y = synthesize_profile(shape, 1 << 18, 0.3048, seed);
        let psd = spectrum(&y, 0.3048, &WelchOptions::default());
        let fit = fit_power_law(&psd, [1.5, 100.0]).unwrap();
        let peaks = spectral_peaks(&psd, &fit, 10);
        assert!(peaks.is_empty(), "seed {seed}: {peaks:?}");
    }
}

#[test]
fn analyse_profile_reads_ft_and_in_and_undoes_a_chord() {
    // 2^16 points every 1 ft, elevation in inches to 5 decimals; then its 14 ft mid-chord.
    let dx = 0.3048;
    let (k, n) = (3e-7, 2.0);
    let y = synthesize_profile(|nu| k * nu.powf(-n), 1 << 16, dx, 9);
    let text = |v: &[f64]| -> String {
        v.iter()
            .enumerate()
            .map(|(i, e)| format!("{:.3},{:.5}\n", i as f64, e / 0.0254))
            .collect()
    };
    let a = analyse_profile(text(&y).as_bytes(), &ProfileOptions::default()).unwrap();
    assert_eq!(a.points, 1 << 16);
    assert!(!a.resampled);
    assert!((a.spacing_m - dx).abs() < 1e-12);
    assert!((a.length_m - 65535.0 * dx).abs() < 1e-6);
    assert!(a.corrected.is_none());
    assert!((a.fit.n - n).abs() < 0.1, "{:?}", a.fit);
    assert!((a.fit.k / k - 1.0).abs() < 0.15, "{:?}", a.fit);

    let measured = chord_measure(&y, dx, 14.0 * dx).unwrap();
    let opts = ProfileOptions {
        chord: Some(ChordCorrection::default()),
        ..ProfileOptions::default()
    };
    let c = analyse_profile(text(&measured).as_bytes(), &opts).unwrap();
    let corrected = c.corrected.as_ref().unwrap();
    assert!(corrected.psd.nu_cycles_per_m.len() < c.psd.nu_cycles_per_m.len());
    assert!((c.fit.n - n).abs() < 0.1, "{:?}", c.fit);
    assert!((c.fit.k / k - 1.0).abs() < 0.15, "{:?}", c.fit);
    // Fitting the measured spectrum instead would be far off.
    let raw = fit_power_law(&c.psd, [1.5, 100.0]).unwrap();
    assert!((raw.n - n).abs() > 0.5, "{raw:?}");
}

#[test]
fn analysis_options_are_checked_with_their_names_and_ranges() {
    let text = ramp(1000);
    let run = |o: ProfileOptions| analyse_profile(text.as_bytes(), &o).unwrap_err();
    let d = ProfileOptions::default();
    let e = run(ProfileOptions {
        welch: WelchOptions {
            overlap: 0.95,
            ..WelchOptions::default()
        },
        ..d
    });
    assert_error(&e, None, &["overlap", "0 ≤ value ≤ 0.9", "0.95"]);
    let e = run(ProfileOptions {
        welch: WelchOptions {
            segment_points: Some(4096),
            ..WelchOptions::default()
        },
        ..d
    });
    assert_error(
        &e,
        None,
        &["too few points for the chosen segment: 1000 points, segment 4096"],
    );
    let e = run(ProfileOptions {
        welch: WelchOptions {
            segment_points: Some(8),
            ..WelchOptions::default()
        },
        ..d
    });
    assert_error(&e, None, &["segment points must be 16 … 1000, got 8"]);
    for (chord_m, min_gain, word) in [(0.0, 0.25, "chord_m"), (2000.0, 0.25, "chord_m")]
        .into_iter()
        .chain([(4.0, 0.0, "min_gain"), (4.0, 1.0, "min_gain")])
    {
        let e = run(ProfileOptions {
            chord: Some(ChordCorrection { chord_m, min_gain }),
            ..d
        });
        assert_error(&e, None, &[word]);
    }
    let e = run(ProfileOptions {
        fit_band_m: [3.0, 2.0],
        ..d
    });
    assert_error(&e, None, &["fit_band"]);
    // 1000 ft at 1 ft, segment 64 ft = 19.5 m: nothing between 50 and 90 m.
    let e = run(ProfileOptions {
        fit_band_m: [50.0, 90.0],
        ..d
    });
    assert_error(&e, None, &["fit_band", "holds 0 bins"]);
}

#[test]
fn csv_with_header_comments_blank_lines_and_semicolons() {
    let mut text = String::from("\u{feff}# track 1, MP 12\n\n  distance ; elevation ; note\n");
    for i in 0..MIN_PROFILE_POINTS {
        text.push_str(&format!("{}; {} ;x\r\n", i as f64 * 2.0, i as f64 * 0.5));
        if i == 3 {
            text.push_str("   # a comment line\n\n");
        }
    }
    let p = parse_profile_csv(text.as_bytes(), &ImportOptions::default()).unwrap();
    assert_eq!(p.distance_m.len(), MIN_PROFILE_POINTS);
    assert!((p.distance_m[1] - 2.0 * 0.3048).abs() < 1e-15, "ft");
    assert!((p.elevation_m[1] - 0.5 * 0.0254).abs() < 1e-15, "in");
    assert!((p.elevation_m[5] - 2.5 * 0.0254).abs() < 1e-15);
}

#[test]
fn csv_with_tabs_in_m_and_mm() {
    let text: String = (0..100)
        .map(|i| format!("{}\t{}\n", 100.0 + i as f64 * 0.25, i))
        .collect();
    let opts = ImportOptions {
        distance_unit: LengthUnit::M,
        elevation_unit: LengthUnit::Mm,
    };
    let p = parse_profile_csv(text.as_bytes(), &opts).unwrap();
    assert_eq!(p.distance_m.len(), 100);
    assert_eq!(p.distance_m[4], 101.0);
    assert!((p.elevation_m[7] - 0.007).abs() < 1e-15);
    // Commas too, with quotes and extra columns.
    let text: String = (0..100).map(|i| format!("\"{i}\",{i}e-1,9,9\n")).collect();
    let p = parse_profile_csv(text.as_bytes(), &opts).unwrap();
    assert!((p.elevation_m[3] - 0.0003).abs() < 1e-15);
    assert_eq!(LengthUnit::In.metres(), 0.0254);
    assert_eq!(LengthUnit::Ft.metres(), 0.3048);
}

#[test]
fn csv_errors_give_the_line_and_what_is_wrong() {
    let with = |line: usize, row: &str| {
        let mut rows: Vec<String> = ramp(100).lines().map(str::to_owned).collect();
        rows[line - 1] = row.to_owned();
        rows.join("\n")
    };
    let e = parse_err(&with(7, "6,abc"));
    assert_error(&e, Some(7), &["elevation", "\"abc\"", "not a number"]);
    assert_eq!(e.to_string(), format!("line 7: {}", e.message));
    let e = parse_err(&with(9, "x8,8"));
    assert_error(&e, Some(9), &["distance", "\"x8\""]);
    let e = parse_err(&with(5, "4,inf"));
    assert_error(&e, Some(5), &["elevation", "not a finite number"]);
    let e = parse_err(&with(5, "NaN,4"));
    assert_error(&e, Some(5), &["distance", "not a finite number"]);
    let long = "y".repeat(60);
    let e = parse_err(&with(5, &format!("4,{long}")));
    assert_error(&e, Some(5), &[&format!("\"{}…\"", &long[..40])]);
    let e = parse_err(&with(12, "11"));
    assert_error(&e, Some(12), &["two cells", "found 1"]);
    let e = parse_err(&with(20, "18,3"));
    assert_error(&e, Some(20), &["increase strictly", "previous 18, this 18"]);
    let e = parse_err(&with(20, "17.5,3"));
    assert_error(&e, Some(20), &["previous 18, this 17.5"]);
    // Only the first row may be a header.
    let e = parse_err(&with(30, "distance,elevation"));
    assert_error(&e, Some(30), &["distance", "\"distance\""]);
    // Comments and blank lines still count as lines.
    let e = parse_err(&format!("# c\n\nd,e\n0,1\n1,x\n{}", ramp(80)));
    assert_error(&e, Some(5), &["\"x\""]);
    let mut bad = ramp(100).into_bytes();
    bad.extend_from_slice(b"100,\xff\xfe\n");
    assert_error(&parse_err_bytes(&bad), Some(101), &["UTF-8"]);
    for empty in ["", "\n\n", "# only a comment\n", "distance,elevation\n"] {
        assert_error(&parse_err(empty), None, &["no data rows"]);
    }
    assert_error(
        &parse_err(&ramp(10)),
        None,
        &["10 points", &format!("at least {MIN_PROFILE_POINTS}")],
    );
}

fn parse_err_bytes(bytes: &[u8]) -> ProfileError {
    parse_profile_csv(bytes, &ImportOptions::default()).unwrap_err()
}

#[test]
fn a_file_over_the_size_limit_is_refused_before_parsing() {
    let big = vec![b'#'; railcar::profile::MAX_PROFILE_BYTES + 1];
    let e = parse_err_bytes(&big);
    assert_error(&e, None, &["bytes", "at most 268435456"]);
}

#[test]
fn resampling_keeps_uniform_samples_and_interpolates_the_others() {
    let uniform = Profile {
        distance_m: (0..100).map(|i| 5.0 + i as f64 * 0.3).collect(),
        elevation_m: (0..100).map(|i| (i as f64).sin()).collect(),
    };
    let u = resample_uniform(&uniform).unwrap();
    assert!(!u.resampled);
    assert_eq!(u.elevation_m, uniform.elevation_m);
    assert!((u.spacing_m - 0.3).abs() < 1e-12);

    // Jittered distances (0.2 … 0.4 m apart) of y = 2 + 0.5 x and of y = x².
    let xs: Vec<f64> = (0..200)
        .map(|i| i as f64 * 0.3 + 0.1 * ((i * 7) % 3) as f64 - 0.1)
        .collect();
    let line = Profile {
        distance_m: xs.clone(),
        elevation_m: xs.iter().map(|x| 2.0 + 0.5 * x).collect(),
    };
    let u = resample_uniform(&line).unwrap();
    assert!(u.resampled);
    let x0 = xs[0];
    let span = xs[199] - x0;
    assert!((u.spacing_m * (u.elevation_m.len() - 1) as f64 - span).abs() < 1e-9);
    for (i, e) in u.elevation_m.iter().enumerate() {
        let x = x0 + i as f64 * u.spacing_m;
        assert!((e - (2.0 + 0.5 * x)).abs() < 1e-12, "{i}: {e}");
    }
    let square = Profile {
        distance_m: xs.clone(),
        elevation_m: xs.iter().map(|x| x * x).collect(),
    };
    let u = resample_uniform(&square).unwrap();
    let mut worst: f64 = 0.0;
    for (i, e) in u.elevation_m.iter().enumerate() {
        let x = x0 + i as f64 * u.spacing_m;
        // Linear interpolation of x² over spacings ≤ 0.5 m errs by at most h²/4 ≤ 0.0625.
        assert!(
            *e >= x * x - 1e-9 && *e - x * x <= 0.0625,
            "{i}: {e} vs {}",
            x * x
        );
        worst = worst.max(e - x * x);
    }
    assert!(worst > 0.0, "interpolated, not copied");

    let irregular = Profile {
        distance_m: (0..99).map(|i| i as f64 * 1e-6).chain([1e6]).collect(),
        elevation_m: vec![0.0; 100],
    };
    let e = resample_uniform(&irregular).unwrap_err();
    assert_error(&e, None, &["too irregular"]);
    let mismatched = Profile {
        distance_m: vec![0.0, 1.0],
        elevation_m: vec![0.0],
    };
    assert!(resample_uniform(&mismatched).is_err());
}

#[test]
fn detrend_removes_a_straight_line() {
    let mut y: Vec<f64> = (0..101)
        .map(|i| 3.0 - 0.25 * i as f64 + (i as f64).cos())
        .collect();
    let cosines: Vec<f64> = (0..101).map(|i| (i as f64).cos()).collect();
    detrend_linear(&mut y);
    let (sum, moment) = y
        .iter()
        .enumerate()
        .fold((0.0, 0.0), |(s, m), (i, v)| (s + v, m + i as f64 * v));
    assert!(sum.abs() < 1e-10 && moment.abs() < 1e-8, "{sum} {moment}");
    let mut c = cosines.clone();
    detrend_linear(&mut c);
    for (a, b) in y.iter().zip(&c) {
        assert!((a - b).abs() < 1e-12);
    }
}

#[test]
fn chi_square_quantiles_match_the_tables() {
    // Tables to three decimals (five significant digits for ν = 1).
    for (p, dof, table) in [
        (0.025, 10.0, 3.247),
        (0.975, 10.0, 20.483),
        (0.025, 30.0, 16.791),
        (0.975, 30.0, 46.979),
        (0.975, 100.0, 129.561),
        (0.025, 100.0, 74.222),
        (0.05, 1.0, 0.003_932_14),
        (0.95, 1.0, 3.841),
    ] {
        let got = chi_square_quantile(p, dof);
        let tolerance = if dof == 1.0 && p < 0.5 { 1e-7 } else { 5e-4 };
        assert!(
            (got - table).abs() <= tolerance,
            "χ²_{p}({dof}) = {got}, table {table}"
        );
    }
    // Non-integer ν (Welch's equivalent dof) lies between its neighbours.
    let between = chi_square_quantile(0.025, 10.5);
    assert!(
        between > chi_square_quantile(0.025, 10.0) && between < chi_square_quantile(0.025, 11.0)
    );
    assert!(chi_square_quantile(1.0, 10.0).is_nan());
}

#[test]
fn adjacent_bins_are_correlated_as_the_window_says() {
    // A Hann window couples bins j apart: ρ₁² = 4/9, ρ₂² = 1/36, ρ₃² = 0;
    // a rectangular window's bins are independent. Ten Hann bins averaged have
    // 10ν / (1 + 2(0.9·4/9 + 0.8/36)) degrees of freedom, not 10ν.
    let y = synthesize_profile(|_| 1e-6, 1 << 14, 0.25, 5);
    let hann = spectrum(&y, 0.25, &WelchOptions::default());
    let [r1, r2, r3] = hann.bin_correlation;
    assert!((r1 - 4.0 / 9.0).abs() < 1e-9 && (r2 - 1.0 / 36.0).abs() < 1e-9 && r3 < 1e-12);
    let want = 10.0 * hann.dof / (1.0 + 2.0 * (0.9 * 4.0 / 9.0 + 0.8 / 36.0));
    assert!((averaged_dof(&hann, 10) - want).abs() < 1e-9 * want);
    assert!((averaged_dof(&hann, 1) - hann.dof).abs() < 1e-12);
    let rect = WelchOptions {
        window: Window::Rectangular,
        ..WelchOptions::default()
    };
    let rect = spectrum(&y, 0.25, &rect);
    assert!(rect.bin_correlation.iter().all(|r| *r < 1e-12));
    assert!((averaged_dof(&rect, 10) - 10.0 * rect.dof).abs() < 1e-9);
}
