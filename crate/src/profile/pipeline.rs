//! Measured track profiles turned into spatial spectra.
//!
//! A profile is a CSV of (distance, elevation) pairs. [`analyse_profile`] runs the whole chain:
//! [`parse_profile_csv`] → [`resample_uniform`] → [`detrend_linear`] → [`welch_psd`] →
//! [`correct_chord`] (when the file holds mid-chord offsets) → [`fit_power_law`] →
//! [`spectral_peaks`].
//!
//! Units inside are SI: distance and elevation in m, spatial frequency ν in cycles/m, one-sided
//! PSD φ(ν) in m²/(cycle/m), so that Σ φ_k Δν is the variance of the profile (Parseval).
//! Every error on user input is a [`ProfileError`], never a panic: this runs in wasm on user
//! files.

use crate::error::ProfileError;
use crate::numeric::{chi_square_quantile, digamma, CONFIDENCE};
use crate::units::{M_PER_FT, M_PER_IN};
use rustfft::num_complex::Complex;
use rustfft::FftPlanner;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Largest file accepted, bytes (checked before anything is parsed).
pub const MAX_PROFILE_BYTES: usize = 256 * 1024 * 1024;
/// Most points accepted in a profile (and in its uniform resampling).
pub const MAX_PROFILE_POINTS: usize = 10_000_000;
/// Fewest points accepted: one default Welch segment.
pub const MIN_PROFILE_POINTS: usize = 64;
/// Most points per Welch segment (the peak search's running median grows with the bins).
pub const MAX_SEGMENT_POINTS: usize = 65_536;
/// Most peaks [`analyse_profile`] reports.
pub const MAX_PEAKS: usize = 10;

/// A length unit of a profile file's columns.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LengthUnit {
    Ft,
    In,
    M,
    Mm,
}

impl LengthUnit {
    /// Metres per unit (exact: 1 ft = 0.3048 m, 1 in = 0.0254 m).
    pub fn metres(self) -> f64 {
        match self {
            LengthUnit::Ft => M_PER_FT,
            LengthUnit::In => M_PER_IN,
            LengthUnit::M => 1.0,
            LengthUnit::Mm => 0.001,
        }
    }
}

/// The units of a profile file's two columns.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ImportOptions {
    pub distance_unit: LengthUnit,
    pub elevation_unit: LengthUnit,
}

impl Default for ImportOptions {
    /// US practice: distance in ft, elevation in inches.
    fn default() -> Self {
        ImportOptions {
            distance_unit: LengthUnit::Ft,
            elevation_unit: LengthUnit::In,
        }
    }
}

/// A measured profile, SI: distance strictly increasing, m; elevation, m.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Profile {
    pub distance_m: Vec<f64>,
    pub elevation_m: Vec<f64>,
}

/// Parses a profile CSV: one `distance, elevation` pair per row, in the units of `opts`.
///
/// The delimiter is the first of tab, `;`, `,` found on the first line that is not blank or a
/// comment. Cells are trimmed of ASCII white space (by slicing: csv's own `Trim` rebuilds every
/// record and is 5× slower); blank lines and lines starting with `#` are skipped; a UTF-8 BOM
/// is skipped. The first row is a header (and skipped) when its first cells are not numbers;
/// only the first row may be. Columns beyond the second are ignored. Distances must increase
/// strictly. Errors carry the 1-based line.
pub fn parse_profile_csv(bytes: &[u8], opts: &ImportOptions) -> Result<Profile, ProfileError> {
    if bytes.len() > MAX_PROFILE_BYTES {
        return Err(ProfileError::new(format!(
            "the file has {} bytes, at most {MAX_PROFILE_BYTES} are accepted",
            bytes.len()
        )));
    }
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .comment(Some(b'#'))
        .delimiter(detect_delimiter(bytes))
        .from_reader(bytes);
    let (to_m_x, to_m_y) = (opts.distance_unit.metres(), opts.elevation_unit.metres());
    let mut distance_m = Vec::new();
    let mut elevation_m = Vec::new();
    let mut record = csv::ByteRecord::new();
    let mut first_row = true;
    let mut previous: Option<f64> = None;
    loop {
        let more = reader.read_byte_record(&mut record).map_err(|e| {
            let message = format!("the file could not be read as CSV: {e}");
            match e.position() {
                Some(p) => ProfileError::at(p.line() as usize, message),
                None => ProfileError::new(message),
            }
        })?;
        if !more {
            break;
        }
        let line = record.position().map_or(0, |p| p.line() as usize);
        let first = record.get(0).unwrap_or_default().trim_ascii();
        if (record.len() <= 1 && first.is_empty()) || first.starts_with(b"#") {
            continue;
        }
        if std::mem::take(&mut first_row) && is_header(&record) {
            continue;
        }
        let second = match record.get(1) {
            Some(cell) => cell.trim_ascii(),
            None => {
                return Err(ProfileError::at(
                    line,
                    "a data row needs two cells, distance and elevation, found 1 \
                     (delimiters: comma, semicolon or tab)",
                ))
            }
        };
        let x = parse_cell(first, line, "distance")?;
        let y = parse_cell(second, line, "elevation")?;
        if let Some(p) = previous {
            if x <= p {
                return Err(ProfileError::at(
                    line,
                    format!("distances must increase strictly: previous {p}, this {x}"),
                ));
            }
        }
        if distance_m.len() == MAX_PROFILE_POINTS {
            return Err(ProfileError::at(
                line,
                format!("the profile has more than {MAX_PROFILE_POINTS} points"),
            ));
        }
        distance_m.push(x * to_m_x);
        elevation_m.push(y * to_m_y);
        previous = Some(x);
    }
    if distance_m.is_empty() {
        return Err(ProfileError::new(
            "the file holds no data rows (one distance, elevation pair per line)",
        ));
    }
    if distance_m.len() < MIN_PROFILE_POINTS {
        return Err(ProfileError::new(format!(
            "the profile has {} points, at least {MIN_PROFILE_POINTS} are needed",
            distance_m.len()
        )));
    }
    Ok(Profile {
        distance_m,
        elevation_m,
    })
}

/// Tab, then `;`, then `,`: the first found on the first line that is not blank or a comment.
fn detect_delimiter(bytes: &[u8]) -> u8 {
    bytes
        .split(|&b| b == b'\n')
        .map(<[u8]>::trim_ascii)
        .find(|l| !l.is_empty() && !l.starts_with(b"#"))
        .and_then(|l| [b'\t', b';'].into_iter().find(|d| l.contains(d)))
        .unwrap_or(b',')
}

/// A header row: none of its first two cells reads as a number.
fn is_header(record: &csv::ByteRecord) -> bool {
    record.iter().take(2).all(|cell| {
        std::str::from_utf8(cell.trim_ascii())
            .ok()
            .and_then(|s| s.parse::<f64>().ok())
            .is_none()
    })
}

/// One cell as a finite number, or an error quoting it (at most 40 characters).
fn parse_cell(cell: &[u8], line: usize, column: &str) -> Result<f64, ProfileError> {
    // fast-float2 reads the bytes directly, about twice as fast as std's `str::parse` here,
    // which is most of an import's time; it must take the whole cell.
    if let Ok(v) = fast_float2::parse::<f64, _>(cell) {
        if v.is_finite() {
            return Ok(v);
        }
    }
    let text = std::str::from_utf8(cell).map_err(|_| {
        ProfileError::at(line, format!("the {column} cell is not valid UTF-8 text"))
    })?;
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(ProfileError::at(
            line,
            format!(
                "the {column} cell \"{}\" is not a finite number",
                clip(text)
            ),
        )),
        Err(_) => Err(ProfileError::at(
            line,
            format!("the {column} cell \"{}\" is not a number", clip(text)),
        )),
    }
}

fn clip(text: &str) -> String {
    match text.char_indices().nth(40) {
        Some((i, _)) => format!("{}…", &text[..i]),
        None => text.to_owned(),
    }
}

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
fn median(v: &mut [f64]) -> Option<f64> {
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

/// The data window of each Welch segment.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Window {
    Hann,
    Hamming,
    Rectangular,
}

impl Window {
    /// The periodic ("DFT-even") window of `len` points, n = 0 … len − 1:
    /// Hann w = 0.5 − 0.5 cos(2πn/len), Hamming w = 0.54 − 0.46 cos(2πn/len), rectangular 1.
    pub fn values(self, len: usize) -> Vec<f64> {
        let a = match self {
            Window::Hann => 0.5,
            Window::Hamming => 0.54,
            Window::Rectangular => 1.0,
        };
        (0..len)
            .map(|n| a - (1.0 - a) * (2.0 * PI * n as f64 / len as f64).cos())
            .collect()
    }
}

/// Welch's averaged periodogram.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WelchOptions {
    /// Points per segment S; `None`: [`default_segment_points`].
    pub segment_points: Option<usize>,
    /// Fraction of a segment shared with the next, 0 … 0.9.
    pub overlap: f64,
    pub window: Window,
}

impl Default for WelchOptions {
    fn default() -> Self {
        WelchOptions {
            segment_points: None,
            overlap: 0.5,
            window: Window::Hann,
        }
    }
}

impl WelchOptions {
    /// Checks the overlap (the segment is checked against the profile by [`welch_psd`]).
    pub fn validate(&self) -> Result<(), ProfileError> {
        if (0.0..=0.9).contains(&self.overlap) {
            Ok(())
        } else {
            Err(ProfileError::new(format!(
                "overlap must be a number with 0 ≤ value ≤ 0.9, got {}",
                self.overlap
            )))
        }
    }
}

/// The default segment for `n` points: the largest power of two ≤ n/8, kept within 64 … 8192
/// (so at least ~15 half-overlapping segments when n ≥ 512).
pub fn default_segment_points(n: usize) -> usize {
    1 << (n / 8).clamp(64, 8192).ilog2()
}

/// A one-sided spatial PSD with its pointwise confidence band.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpatialPsd {
    /// ν_k = k/(S·Δx), k = 1 … ⌊S/2⌋ (DC dropped), cycles/m.
    pub nu_cycles_per_m: Vec<f64>,
    /// φ(ν_k), m²/(cycle/m). The Nyquist bin (k = S/2, S even) covers half a bin: it holds
    /// φ/2, so that Σ φ_k Δν is the variance.
    pub psd_m2_per_cycle_per_m: Vec<f64>,
    /// Number K of segments averaged.
    pub segments: usize,
    /// Points S per segment.
    pub segment_points: usize,
    /// Equivalent degrees of freedom ν of each bin's estimate.
    pub dof: f64,
    /// Confidence level c of the band.
    pub confidence: f64,
    /// φ·lower_factor … φ·upper_factor holds the true value with probability c, bin by bin.
    pub lower_factor: f64,
    pub upper_factor: f64,
    /// Sample spacing Δx, m.
    pub spacing_m: f64,
    /// Variance of the samples analysed (about their mean), m².
    pub variance_m2: f64,
    /// ρ_j², j = 1, 2, 3: the squared correlation of bins j apart, from the window's spectrum,
    /// ρ_j = Σ w_n² e^(−2πijn/S) / Σ w_n² (Hann: 4/9, 1/36, 0; rectangular: 0). Averaging m
    /// adjacent bins gives m·ν / (1 + 2 Σ_j (1 − j/m) ρ_j²) degrees of freedom, not m·ν.
    pub bin_correlation: [f64; 3],
}

/// Welch's PSD estimate of `y` sampled every `spacing_m`.
///
/// Segments of S points start every D = max(1, round(S(1 − overlap))) points (a tail shorter
/// than D is left out). Each has its mean removed and is windowed (w); two real segments share
/// one complex FFT (z = a + ib gives |A_k|² + |B_k|² = (|Z_k|² + |Z_{S−k}|²)/2). Then
/// φ_k = 2 ⟨|X_k|²⟩ Δx / Σw² (factor 1 instead of 2 at the Nyquist bin), so that with a
/// rectangular window Σ φ_k Δν = the mean variance of the segments (DC is zero after the mean
/// removal). Degrees of freedom, for overlapping segments (Welch 1967; Percival & Walden 1993,
/// eq. 292b): ν = 2K / (1 + 2 Σ_{m=1}^{K−1} (1 − m/K) ρ(m)²), ρ(m) = Σ_n w_n w_{n+mD} / Σ_n w_n².
/// Band: lower_factor = ν/χ²_{(1+c)/2}(ν), upper_factor = ν/χ²_{(1−c)/2}(ν).
pub fn welch_psd(
    y: &[f64],
    spacing_m: f64,
    opts: &WelchOptions,
) -> Result<SpatialPsd, ProfileError> {
    if !(spacing_m.is_finite() && spacing_m > 0.0) {
        return Err(ProfileError::new(format!(
            "the spacing must be a positive number of metres, got {spacing_m}"
        )));
    }
    opts.validate()?;
    let n = y.len();
    let s = opts
        .segment_points
        .unwrap_or_else(|| default_segment_points(n));
    if s > n {
        return Err(ProfileError::new(format!(
            "too few points for the chosen segment: {n} points, segment {s}"
        )));
    }
    if !(16..=MAX_SEGMENT_POINTS).contains(&s) {
        return Err(ProfileError::new(format!(
            "segment points must be 16 … {}, got {s}",
            n.min(MAX_SEGMENT_POINTS)
        )));
    }
    let hop = ((s as f64 * (1.0 - opts.overlap)).round() as usize).max(1);
    let w = opts.window.values(s);
    let sum_w2: f64 = w.iter().map(|v| v * v).sum();
    let fft = FftPlanner::new().plan_fft_forward(s);
    let mut buf = vec![Complex::new(0.0, 0.0); s];
    let mut scratch = vec![Complex::new(0.0, 0.0); fft.get_inplace_scratch_len()];
    let bins = s / 2;
    let mut power = vec![0.0; bins];
    let mut segments = y.windows(s).step_by(hop);
    let mut count = 0usize;
    while let Some(a) = segments.next() {
        let b = segments.next();
        let ma = mean(a);
        match b {
            Some(b) => {
                let mb = mean(b);
                for (((z, wi), ai), bi) in buf.iter_mut().zip(&w).zip(a).zip(b) {
                    *z = Complex::new((ai - ma) * wi, (bi - mb) * wi);
                }
                count += 2;
            }
            None => {
                for ((z, wi), ai) in buf.iter_mut().zip(&w).zip(a) {
                    *z = Complex::new((ai - ma) * wi, 0.0);
                }
                count += 1;
            }
        }
        fft.process_with_scratch(&mut buf, &mut scratch);
        let up = buf[1..=bins].iter();
        let down = buf[s - bins..].iter().rev();
        for ((p, zk), zmk) in power.iter_mut().zip(up).zip(down) {
            *p += 0.5 * (zk.norm_sqr() + zmk.norm_sqr());
        }
    }
    let dnu = 1.0 / (s as f64 * spacing_m);
    let scale = spacing_m / (count as f64 * sum_w2);
    let nu_cycles_per_m = (1..=bins).map(|k| k as f64 * dnu).collect();
    let psd_m2_per_cycle_per_m = power
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let one_sided = if s.is_multiple_of(2) && i + 1 == bins {
                1.0
            } else {
                2.0
            };
            one_sided * p * scale
        })
        .collect();
    let dof = welch_dof(&w, hop, count);
    let (lower_factor, upper_factor) = confidence_factors(dof);
    let bin_correlation = [1.0, 2.0, 3.0].map(|j: f64| {
        let (mut re, mut im) = (0.0, 0.0);
        for (i, v) in w.iter().enumerate() {
            let a = -2.0 * PI * j * i as f64 / s as f64;
            re += v * v * a.cos();
            im += v * v * a.sin();
        }
        (re * re + im * im) / (sum_w2 * sum_w2)
    });
    let m = mean(y);
    let variance_m2 = y.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / n as f64;
    Ok(SpatialPsd {
        nu_cycles_per_m,
        psd_m2_per_cycle_per_m,
        segments: count,
        segment_points: s,
        dof,
        confidence: CONFIDENCE,
        lower_factor,
        upper_factor,
        spacing_m,
        variance_m2,
        bin_correlation,
    })
}

/// Degrees of freedom of the mean of `m` adjacent bins of `psd` (see
/// [`SpatialPsd::bin_correlation`]).
pub fn averaged_dof(psd: &SpatialPsd, m: usize) -> f64 {
    let mf = m as f64;
    let r: f64 = psd
        .bin_correlation
        .iter()
        .enumerate()
        .filter(|(j, _)| j + 1 < m)
        .map(|(j, rho2)| 2.0 * (1.0 - (j + 1) as f64 / mf) * rho2)
        .sum();
    mf * psd.dof / (1.0 + r)
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

/// ν = 2K / (1 + 2 Σ_{m=1}^{K−1} (1 − m/K) ρ(m)²), ρ(m) = Σ_n w_n w_{n+mD} / Σ_n w_n²
/// (ρ = 0 once mD ≥ S).
fn welch_dof(w: &[f64], hop: usize, segments: usize) -> f64 {
    let sum_w2: f64 = w.iter().map(|v| v * v).sum();
    let k = segments as f64;
    let mut sum = 0.0;
    for m in 1..segments {
        let shift = m * hop;
        if shift >= w.len() {
            break;
        }
        let rho = w.iter().zip(&w[shift..]).map(|(a, b)| a * b).sum::<f64>() / sum_w2;
        sum += (1.0 - m as f64 / k) * rho * rho;
    }
    2.0 * k / (1.0 + 2.0 * sum)
}

/// (lower, upper) factors of the [`CONFIDENCE`] band for `dof` degrees of freedom.
fn confidence_factors(dof: f64) -> (f64, f64) {
    let tail = 0.5 * (1.0 - CONFIDENCE);
    (
        dof / chi_square_quantile(1.0 - tail, dof),
        dof / chi_square_quantile(tail, dof),
    )
}

/// Gain of the mid-chord measurement m(x) = y(x) − [y(x − b/2) + y(x + b/2)]/2:
/// H(ν) = 1 − cos(π ν b), zero at ν = 2j/b, 2 at ν = (2j + 1)/b.
pub fn chord_gain(nu_cycles_per_m: f64, chord_m: f64) -> f64 {
    1.0 - (PI * nu_cycles_per_m * chord_m).cos()
}

/// The mid-chord measurement to undo: chord b and the least gain still trusted.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ChordCorrection {
    /// Chord b, m (the paper's rod: 14 ft = 4.2672 m).
    pub chord_m: f64,
    /// Bins with H(ν) < min_gain (a correction 1/H² above 1/min_gain²) are not trusted.
    pub min_gain: f64,
}

impl Default for ChordCorrection {
    /// The paper's 14 ft chord, bins trusted down to a gain of 1/4 (a correction ≤ 16).
    fn default() -> Self {
        ChordCorrection {
            chord_m: 14.0 * M_PER_FT,
            min_gain: 0.25,
        }
    }
}

impl ChordCorrection {
    /// 0 < chord_m ≤ 1000 m, 0 < min_gain < 1.
    pub fn validate(&self) -> Result<(), ProfileError> {
        if !(self.chord_m > 0.0 && self.chord_m <= 1000.0) {
            return Err(ProfileError::new(format!(
                "chord_m must be a number with 0 < value ≤ 1000 (m), got {}",
                self.chord_m
            )));
        }
        if !(self.min_gain > 0.0 && self.min_gain < 1.0) {
            return Err(ProfileError::new(format!(
                "min_gain must be a number with 0 < value < 1, got {}",
                self.min_gain
            )));
        }
        Ok(())
    }
}

/// A chord-corrected spectrum: only trusted bins, and where they are.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CorrectedPsd {
    pub chord: ChordCorrection,
    /// φ_k / H(ν_k)² at the trusted bins only (the others are dropped); the other fields are
    /// those of the measured spectrum.
    pub psd: SpatialPsd,
    /// For each bin of the measured spectrum, whether H(ν_k) ≥ min_gain.
    pub trusted: Vec<bool>,
    /// The ν bands where H ≥ min_gain that hold trusted bins, clipped to the spectrum's range:
    /// with a = arccos(1 − min_gain)/π, lobe j is [(2j + a)/b, (2j + 2 − a)/b], between the
    /// zeros ν = 2j/b, the first starting at the low-ν cut a/b. Draw the corrected spectrum band
    /// by band, never across a zero. At most one band per bin.
    pub trusted_bands_cycles_per_m: Vec<[f64; 2]>,
}

/// Undoes the mid-chord measurement: φ_true = φ_measured / H(ν)², kept where H ≥ min_gain.
pub fn correct_chord(psd: &SpatialPsd, c: &ChordCorrection) -> Result<CorrectedPsd, ProfileError> {
    c.validate()?;
    let nu = &psd.nu_cycles_per_m;
    let gains: Vec<f64> = nu.iter().map(|&v| chord_gain(v, c.chord_m)).collect();
    let trusted: Vec<bool> = gains.iter().map(|&g| g >= c.min_gain).collect();
    let mut nu_cycles_per_m = Vec::new();
    let mut psd_m2_per_cycle_per_m = Vec::new();
    for (((&v, &p), &g), &t) in nu
        .iter()
        .zip(&psd.psd_m2_per_cycle_per_m)
        .zip(&gains)
        .zip(&trusted)
    {
        if t {
            nu_cycles_per_m.push(v);
            psd_m2_per_cycle_per_m.push(p / (g * g));
        }
    }
    let nu_min = nu.first().copied().unwrap_or(0.0);
    let nu_max = nu.last().copied().unwrap_or(0.0);
    let a = (1.0 - c.min_gain).acos() / PI;
    let b = c.chord_m;
    let mut trusted_bands_cycles_per_m: Vec<[f64; 2]> = Vec::new();
    let mut last_lobe = None;
    for (&v, &t) in nu.iter().zip(&trusted) {
        let lobe = (0.5 * v * b).floor();
        if !t {
            last_lobe = None;
        } else if last_lobe != Some(lobe as u64) {
            last_lobe = Some(lobe as u64);
            let lo = (2.0 * lobe + a) / b;
            let hi = (2.0 * lobe + 2.0 - a) / b;
            trusted_bands_cycles_per_m.push([lo.max(nu_min), hi.min(nu_max)]);
        }
    }
    Ok(CorrectedPsd {
        chord: *c,
        psd: SpatialPsd {
            nu_cycles_per_m,
            psd_m2_per_cycle_per_m,
            ..*psd
        },
        trusted,
        trusted_bands_cycles_per_m,
    })
}

/// Applies the mid-chord operator m_i = y_i − (y_{i−h} + y_{i+h})/2, h = b/(2Δx) samples (must
/// be a whole number); the h points at each end, which it cannot compute, are dropped.
pub fn chord_measure(y: &[f64], spacing_m: f64, chord_m: f64) -> Result<Vec<f64>, ProfileError> {
    if !(spacing_m.is_finite() && spacing_m > 0.0) {
        return Err(ProfileError::new(format!(
            "the spacing must be a positive number of metres, got {spacing_m}"
        )));
    }
    ChordCorrection {
        chord_m,
        ..ChordCorrection::default()
    }
    .validate()?;
    let half = chord_m / (2.0 * spacing_m);
    let h = half.round();
    if h < 1.0 || (half - h).abs() > 1e-6 * half {
        return Err(ProfileError::new(format!(
            "chord_m/2 must be a whole number of samples: a {chord_m} m chord at {spacing_m} m \
             spacing gives {half} samples"
        )));
    }
    if 2.0 * h >= y.len() as f64 {
        return Err(ProfileError::new(format!(
            "too few points for the chord: {} points, the chord spans {}",
            y.len(),
            2.0 * h + 1.0
        )));
    }
    let h = h as usize;
    Ok(y.windows(2 * h + 1)
        .map(|w| w[h] - 0.5 * (w[0] + w[2 * h]))
        .collect())
}

/// φ(ν) = K ν^(−n), ν in cycles/m, φ in m²/(cycle/m) (K in m²·(cycle/m)^(n−1)).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PowerLawFit {
    pub k: f64,
    pub n: f64,
    /// The fitted band [1/λ_high, 1/λ_low], cycles/m.
    pub nu_band_cycles_per_m: [f64; 2],
    /// Bins used.
    pub points: usize,
    /// Weighted coefficient of determination of ln φ on ln ν.
    pub r_squared: f64,
}

impl PowerLawFit {
    /// K ν^(−n), m²/(cycle/m).
    pub fn psd_m2_per_cycle_per_m(&self, nu_cycles_per_m: f64) -> f64 {
        self.k * nu_cycles_per_m.powf(-self.n)
    }
}

/// Checks a fit band of wavelengths [low, high], m.
fn check_fit_band(band: [f64; 2]) -> Result<(), ProfileError> {
    let [lo, hi] = band;
    if lo.is_finite() && hi.is_finite() && lo > 0.0 && lo < hi {
        Ok(())
    } else {
        Err(ProfileError::new(format!(
            "fit_band must be two wavelengths in m with 0 < low < high, got [{lo}, {hi}]"
        )))
    }
}

/// Whether ν is the Nyquist bin (half a bin wide, it holds φ/2): left out of fits and peaks.
fn is_nyquist(psd: &SpatialPsd, nu: f64) -> bool {
    psd.segment_points.is_multiple_of(2) && (nu * 2.0 * psd.spacing_m - 1.0).abs() < 1e-9
}

/// Fits φ = K ν^(−n) over the bins whose wavelength 1/ν is in `wavelength_band_m` (m,
/// inclusive; the Nyquist bin and bins with φ ≤ 0 left out).
///
/// Weighted least squares of ln φ on ln ν with weights ∝ Δ ln ν = 1/ν per (linearly spaced)
/// bin, so that each decade counts the same instead of the many short-wavelength bins
/// dominating. Each ln φ̂_k is biased by E[ln(χ²_ν/ν)] = ψ(ν/2) − ln(ν/2) (ψ the digamma
/// function, ν = dof); it is subtracted from the intercept so that ln K is unbiased.
pub fn fit_power_law(
    psd: &SpatialPsd,
    wavelength_band_m: [f64; 2],
) -> Result<PowerLawFit, ProfileError> {
    check_fit_band(wavelength_band_m)?;
    let [lo, hi] = wavelength_band_m;
    let band = [1.0 / hi, 1.0 / lo];
    let points: Vec<(f64, f64, f64)> = psd
        .nu_cycles_per_m
        .iter()
        .zip(&psd.psd_m2_per_cycle_per_m)
        .filter(|&(&v, &p)| {
            v >= band[0] && v <= band[1] && p > 0.0 && p.is_finite() && !is_nyquist(psd, v)
        })
        .map(|(&v, &p)| (v.ln(), p.ln(), 1.0 / v))
        .collect();
    if points.len() < 3 {
        let range = match (psd.nu_cycles_per_m.first(), psd.nu_cycles_per_m.last()) {
            (Some(&a), Some(&b)) => format!(
                "this spectrum resolves wavelengths from {:.3} m to {:.1} m",
                1.0 / b,
                1.0 / a
            ),
            _ => "this spectrum has no bins".to_owned(),
        };
        return Err(ProfileError::new(format!(
            "fit_band [{lo}, {hi}] m holds {} bins of the spectrum, at least 3 are needed; {range}",
            points.len()
        )));
    }
    let sw: f64 = points.iter().map(|p| p.2).sum();
    let xm = points.iter().map(|p| p.2 * p.0).sum::<f64>() / sw;
    let ym = points.iter().map(|p| p.2 * p.1).sum::<f64>() / sw;
    let sxx: f64 = points.iter().map(|p| p.2 * (p.0 - xm).powi(2)).sum();
    let sxy: f64 = points.iter().map(|p| p.2 * (p.0 - xm) * (p.1 - ym)).sum();
    let slope = sxy / sxx;
    let intercept = ym - slope * xm;
    let ss_res: f64 = points
        .iter()
        .map(|p| p.2 * (p.1 - intercept - slope * p.0).powi(2))
        .sum();
    let ss_tot: f64 = points.iter().map(|p| p.2 * (p.1 - ym).powi(2)).sum();
    let half_dof = 0.5 * psd.dof;
    let bias = digamma(half_dof) - half_dof.ln();
    Ok(PowerLawFit {
        k: (intercept - bias).exp(),
        n: -slope,
        nu_band_cycles_per_m: band,
        points: points.len(),
        r_squared: if ss_tot > 0.0 {
            1.0 - ss_res / ss_tot
        } else {
            1.0
        },
    })
}

/// A significant line of the spectrum (rail length, joint spacing).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpectralPeak {
    /// 1/ν of the interpolated peak, m.
    pub wavelength_m: f64,
    /// The interpolated peak's ν, cycles/m.
    pub nu_cycles_per_m: f64,
    /// The estimate at the peak's bin, m²/(cycle/m).
    pub psd_m2_per_cycle_per_m: f64,
    /// That estimate over the local background at the bin.
    pub ratio_to_background: f64,
}

/// Half-width of the running median that estimates a spectrum's smooth background, as a
/// factor in ν (a sixth of a decade each side): wide against one line (a few bins), narrow
/// against the bends of a track spectrum (the FRA knee spans about a decade).
const BACKGROUND_HALF_WIDTH: f64 = 1.467_799_267_622_069; // 10^(1/6)

/// Probability that any bin of a featureless spectrum inside the band is taken for a peak.
pub const PEAK_FALSE_ALARM: f64 = 0.05;

/// Lines standing above a spectrum's smooth background: spectral peaks at fixed wavelengths
/// (rail length, joint spacing; the paper found peaks at 40, 20 and 14 ft).
///
/// The background at each bin is the running median of the estimate over ν/w … ν·w
/// ([`BACKGROUND_HALF_WIDTH`]), divided by the median of χ²_ν/ν so that it estimates the mean;
/// it follows a curved spectrum (which a single K ν^(−n) fit does not) and ignores a narrow
/// line. A local maximum inside the fit's band is a peak when it exceeds the background by
/// the factor that a χ²_ν/ν bin exceeds with probability [`PEAK_FALSE_ALARM`]/M, M the bins in
/// the band (a Bonferroni bound: a featureless spectrum shows no peak at all with probability
/// ≥ 95 %). Strongest ratio first, at most `max_peaks`. A peak needs both neighbouring bins
/// (contiguous, which excludes the edges of chord-trusted bands); its ν is refined by the
/// vertex of the parabola through ln φ at the three bins, ν = ν_i + Δν (a − c) / (2 (a − 2b + c)).
pub fn spectral_peaks(psd: &SpatialPsd, fit: &PowerLawFit, max_peaks: usize) -> Vec<SpectralPeak> {
    let nu = &psd.nu_cycles_per_m;
    let phi = &psd.psd_m2_per_cycle_per_m;
    let [band_lo, band_hi] = fit.nu_band_cycles_per_m;
    let in_band = |v: f64| v >= band_lo && v <= band_hi;
    let bins = nu.iter().filter(|&&v| in_band(v)).count().max(1);
    let threshold = psd.dof / chi_square_quantile(PEAK_FALSE_ALARM / bins as f64, psd.dof);
    let median_of_chi2 = chi_square_quantile(0.5, psd.dof) / psd.dof;
    let (mut lo, mut hi) = (0, 0);
    let mut window: Vec<f64> = Vec::new();
    let mut peaks = Vec::new();
    for i in 1..nu.len().saturating_sub(1) {
        let (v, p) = (&nu[i - 1..=i + 1], &phi[i - 1..=i + 1]);
        let dnu = v[1] - v[0];
        let contiguous = ((v[2] - v[1]) - dnu).abs() <= 1e-6 * dnu;
        let local_max = p[1] > p[0] && p[1] >= p[2];
        if !(local_max && contiguous && in_band(v[1])) || is_nyquist(psd, v[2]) {
            continue;
        }
        while nu[lo] < v[1] / BACKGROUND_HALF_WIDTH {
            lo += 1;
        }
        while hi < nu.len() && nu[hi] <= v[1] * BACKGROUND_HALF_WIDTH {
            hi += 1;
        }
        window.clear();
        window.extend_from_slice(&phi[lo..hi]);
        let background = median(&mut window).unwrap_or(p[1]) / median_of_chi2;
        let ratio = p[1] / background;
        if ratio.is_nan() || ratio <= threshold {
            continue;
        }
        let (a, b, c) = (p[0].ln(), p[1].ln(), p[2].ln());
        let delta = 0.5 * (a - c) / (a - 2.0 * b + c);
        let delta = if delta.is_finite() {
            delta.clamp(-0.5, 0.5)
        } else {
            0.0
        };
        let nu_peak = v[1] + delta * dnu;
        peaks.push(SpectralPeak {
            wavelength_m: 1.0 / nu_peak,
            nu_cycles_per_m: nu_peak,
            psd_m2_per_cycle_per_m: p[1],
            ratio_to_background: ratio,
        });
    }
    peaks.sort_by(|a, b| b.ratio_to_background.total_cmp(&a.ratio_to_background));
    peaks.truncate(max_peaks);
    peaks
}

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

/// Everything [`analyse_profile`] needs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ProfileOptions {
    pub import: ImportOptions,
    pub welch: WelchOptions,
    /// The file holds mid-chord offsets of this chord: undo it.
    pub chord: Option<ChordCorrection>,
    /// Wavelengths [low, high] of the power-law fit, m.
    pub fit_band_m: [f64; 2],
}

impl Default for ProfileOptions {
    /// ft/in, Welch's defaults, no chord, fit over 1.5 … 100 m: inside the ~1.5 … 300 m where
    /// the FRA class spectra apply, and at 100 mph (44.7 m/s) the band is 0.45 … 30 Hz, which
    /// holds the car's bounce (1 Hz), bending (5 Hz) and transformer (≈ 4.7 Hz) modes; stopping
    /// at 100 m keeps the fit off the few lowest bins of shorter records.
    fn default() -> Self {
        ProfileOptions {
            import: ImportOptions::default(),
            welch: WelchOptions::default(),
            chord: None,
            fit_band_m: [1.5, 100.0],
        }
    }
}

impl ProfileOptions {
    /// The checks that need no profile: overlap, chord and fit band.
    pub fn validate(&self) -> Result<(), ProfileError> {
        self.welch.validate()?;
        if let Some(c) = &self.chord {
            c.validate()?;
        }
        check_fit_band(self.fit_band_m)
    }
}

/// A profile's analysis, as the page reads it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ProfileAnalysis {
    /// Points read from the file.
    pub points: usize,
    /// Last minus first distance, m.
    pub length_m: f64,
    /// Spacing of the (possibly resampled) profile, m.
    pub spacing_m: f64,
    pub resampled: bool,
    /// Welch's PSD of the detrended profile (the measured one when a chord is given).
    pub psd: SpatialPsd,
    pub corrected: Option<CorrectedPsd>,
    /// Fitted on `corrected` when given, else on `psd`.
    pub fit: PowerLawFit,
    /// Peaks of the fitted spectrum, at most [`MAX_PEAKS`].
    pub peaks: Vec<SpectralPeak>,
}

/// Parses, resamples, detrends, estimates, corrects, fits and finds the peaks of a profile CSV.
pub fn analyse_profile(
    bytes: &[u8],
    opts: &ProfileOptions,
) -> Result<ProfileAnalysis, ProfileError> {
    opts.validate()?;
    let profile = parse_profile_csv(bytes, &opts.import)?;
    let mut uniform = resample_uniform(&profile)?;
    detrend_linear(&mut uniform.elevation_m);
    let psd = welch_psd(&uniform.elevation_m, uniform.spacing_m, &opts.welch)?;
    let corrected = opts
        .chord
        .as_ref()
        .map(|c| correct_chord(&psd, c))
        .transpose()?;
    let fitted = corrected.as_ref().map_or(&psd, |c| &c.psd);
    let fit = fit_power_law(fitted, opts.fit_band_m)?;
    // A track input needs 0 ≤ n < 4 (spectra::MAX_RANDOM_SLOPE); outside, say why it may be.
    if !(0.0..4.0).contains(&fit.n) {
        return Err(ProfileError::new(format!(
            "fit_band: the fitted slope n = {:.2} is outside 0 ≤ n < 4, which a track input needs \
             (mid-chord offsets not undone give n < 0; a band at the record's ends can give n ≥ 4)",
            fit.n
        )));
    }
    let peaks = spectral_peaks(fitted, &fit, MAX_PEAKS);
    let length_m = match (profile.distance_m.first(), profile.distance_m.last()) {
        (Some(a), Some(b)) => b - a,
        _ => 0.0,
    };
    Ok(ProfileAnalysis {
        points: profile.distance_m.len(),
        length_m,
        spacing_m: uniform.spacing_m,
        resampled: uniform.resampled,
        psd,
        corrected,
        fit,
        peaks,
    })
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

    #[test]
    fn welch_dof_is_2k_without_overlap_and_1_9k_for_hann_at_half() {
        let rect = Window::Rectangular.values(256);
        assert!((welch_dof(&rect, 256, 10) - 20.0).abs() < 1e-12);
        let hann = Window::Hann.values(256);
        // ρ(1) = 1/6 for periodic Hann at 50 %: ν = 2K / (1 + 2 (1 − 1/K) / 36).
        let k = 100.0;
        let want = 2.0 * k / (1.0 + 2.0 * (1.0 - 1.0 / k) / 36.0);
        assert!((welch_dof(&hann, 128, 100) - want).abs() < 1e-9);
    }
}
