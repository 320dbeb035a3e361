//! Passenger comfort (issue 5): the ISO 2631-1:1997 frequency weighting W_k for vertical
//! whole-body vibration, the weighted rms acceleration a_w it gives from an output spectral
//! density, and the standard's comfort scale; Sperling's ride index W_z (vertical) in its
//! spectral form, and its verbal scale (docs/model.md §10; as criteria, §9.3).

use crate::analysis::weighted_rms;
use crate::car::Location;
use crate::car::Response;
use crate::excitation::{Band, RandomInput};
use crate::units::M_S2_PER_G;
use num_complex::Complex64;
use std::f64::consts::PI;

/// A frequency weighting in the form of ISO 2631-1:1997 Annex A (and ISO 2631-4:2001 Annex A,
/// ISO 8041:2005 Table 3): band limiting by a high pass f₁ and a low pass f₂ (Butterworth,
/// Q₁ = Q₂ = 1/√2), an acceleration–velocity transition (f₃, f₄, Q₄), an upward step (f₅, Q₅,
/// f₆, Q₆) and a gain K:
/// H_h = s²/(s² + ω₁s/Q₁ + ω₁²), H_l = ω₂²/(s² + ω₂s/Q₂ + ω₂²),
/// H_t = (1 + s/ω₃)/(1 + s/(Q₄ω₄) + s²/ω₄²),
/// H_s = (1 + s/(Q₅ω₅) + s²/ω₅²)/(1 + s/(Q₆ω₆) + s²/ω₆²) · (ω₅/ω₆)², W = K H_h H_l H_t H_s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnnexAWeighting {
    pub name: &'static str,
    pub f1_hz: f64,
    pub f2_hz: f64,
    pub f3_hz: f64,
    pub f4_hz: f64,
    pub q4: f64,
    pub f5_hz: f64,
    pub q5: f64,
    pub f6_hz: f64,
    pub q6: f64,
    pub gain: f64,
}

/// W_k, vertical, seated (ISO 2631-1:1997 Table A.2): f₁ = 0.4, f₂ = 100, f₃ = f₄ = 12.5 Hz,
/// Q₄ = 0.63, f₅ = 2.37 Hz, Q₅ = 0.91, f₆ = 3.35 Hz, Q₆ = 0.91, K = 1.
pub const WK: AnnexAWeighting = AnnexAWeighting {
    name: "W_k",
    f1_hz: 0.4,
    f2_hz: 100.0,
    f3_hz: 12.5,
    f4_hz: 12.5,
    q4: 0.63,
    f5_hz: 2.37,
    q5: 0.91,
    f6_hz: 3.35,
    q6: 0.91,
    gain: 1.0,
};

/// W_b, vertical, for rail vehicles (ISO 2631-4:2001 Table A.1, which EN 12299:2009 uses for
/// its vertical comfort indices): f₁ = 0.4, f₂ = 100, f₃ = f₄ = 16 Hz, Q₄ = 0.55, f₅ = 2.5 Hz,
/// Q₅ = 0.9, f₆ = 4 Hz, Q₆ = 0.95, K = 1.024 (the parameters as reprinted from ISO 8041 in the
/// Larson Davis HVM200 reference manual, Table 3.1).
pub const WB: AnnexAWeighting = AnnexAWeighting {
    name: "W_b",
    f1_hz: 0.4,
    f2_hz: 100.0,
    f3_hz: 16.0,
    f4_hz: 16.0,
    q4: 0.55,
    f5_hz: 2.5,
    q5: 0.9,
    f6_hz: 4.0,
    q6: 0.95,
    gain: 1.024,
};

impl AnnexAWeighting {
    /// The four sections (high pass, low pass, transition, step) as (b₂, b₁, b₀, a₁, a₀) of
    /// (b₂s² + b₁s + b₀)/(s² + a₁s + a₀), the gain K in the first, rad/s.
    pub fn sections(&self) -> [[f64; 5]; 4] {
        let w = |f: f64| 2.0 * PI * f;
        let q = std::f64::consts::FRAC_1_SQRT_2;
        let (w1, w2, w3, w4, w5, w6) = (
            w(self.f1_hz),
            w(self.f2_hz),
            w(self.f3_hz),
            w(self.f4_hz),
            w(self.f5_hz),
            w(self.f6_hz),
        );
        let k = self.gain;
        [
            [k, 0.0, 0.0, w1 / q, w1 * w1],
            [0.0, 0.0, w2 * w2, w2 / q, w2 * w2],
            // (1 + s/ω₃)/(1 + s/(Q₄ω₄) + s²/ω₄²) = (ω₄²/ω₃ s + ω₄²)/(s² + ω₄s/Q₄ + ω₄²).
            [0.0, w4 * w4 / w3, w4 * w4, w4 / self.q4, w4 * w4],
            // (ω₅/ω₆)²·(1 + s/(Q₅ω₅) + s²/ω₅²)/(1 + s/(Q₆ω₆) + s²/ω₆²)
            // = (s² + ω₅s/Q₅ + ω₅²)/(s² + ω₆s/Q₆ + ω₆²).
            [1.0, w5 / self.q5, w5 * w5, w6 / self.q6, w6 * w6],
        ]
    }

    /// W(i2πf), complex.
    pub fn response(&self, f_hz: f64) -> Complex64 {
        let s = Complex64::new(0.0, 2.0 * PI * f_hz);
        self.sections()
            .iter()
            .map(|[b2, b1, b0, a1, a0]| (b2 * s * s + b1 * s + b0) / (s * s + a1 * s + a0))
            .product()
    }

    /// |W(f)|.
    pub fn magnitude(&self, f_hz: f64) -> f64 {
        self.response(f_hz).norm()
    }
}

/// |W_k(f)|, ISO 2631-1:1997 Annex A ([`WK`]).
pub fn wk_weighting(f_hz: f64) -> f64 {
    WK.magnitude(f_hz)
}

/// |W_b(f)|, ISO 2631-4:2001 Annex A as EN 12299:2009 uses it, gain 1.024 included ([`WB`]).
pub fn wb_weighting(f_hz: f64) -> f64 {
    WB.magnitude(f_hz)
}

/// The frequency-weighted rms acceleration a_w = [∫_band W_k(f)² S(f) df]^½ in m/s² at each
/// location, S the output acceleration spectral density of `input` (converted from g²/Hz).
/// `None` where the response is unbounded.
pub fn weighted_rms_m_s2(
    r: &Response,
    input: &RandomInput,
    band: Band,
    locations: &[Location],
) -> Vec<Option<f64>> {
    rms_m_s2(r, input, band, locations, wk_weighting)
}

/// The W_b-weighted rms acceleration [∫_band W_b(f)² S(f) df]^½ in m/s² at each location
/// (EN 12299's vertical weighting; `None` where unbounded).
pub fn wb_weighted_rms_m_s2(
    r: &Response,
    input: &RandomInput,
    band: Band,
    locations: &[Location],
) -> Vec<Option<f64>> {
    rms_m_s2(r, input, band, locations, wb_weighting)
}

/// [`weighted_rms`] in m/s² (`None` where unbounded).
fn rms_m_s2(
    r: &Response,
    input: &RandomInput,
    band: Band,
    locations: &[Location],
    weighting: fn(f64) -> f64,
) -> Vec<Option<f64>> {
    weighted_rms(r, input, band, locations, weighting)
        .into_iter()
        .map(|a| a.rms_g.map(|g| g * M_S2_PER_G))
        .collect()
}

/// ISO 2631-1:1997 Annex C: the likely reaction of passengers to a weighted rms a_w (m/s²);
/// the standard's ranges overlap, and the lower one is named here where they do.
pub fn comfort_reaction(a_w_m_s2: f64) -> &'static str {
    on_scale(
        a_w_m_s2,
        &[
            (0.315, "not uncomfortable"),
            (0.63, "a little uncomfortable"),
            (1.0, "fairly uncomfortable"),
            (1.6, "uncomfortable"),
            (2.5, "very uncomfortable"),
        ],
        "extremely uncomfortable",
    )
}

/// The label of the first `(limit, label)` of `scale` whose limit `v` is below, else `top`.
fn on_scale(v: f64, scale: &[(f64, &'static str)], top: &'static str) -> &'static str {
    scale
        .iter()
        .find(|(limit, _)| v < *limit)
        .map_or(top, |(_, label)| label)
}

/// Sperling's frequency weighting for vertical vibration, B_z(f), f in Hz (Förstberg, "Ride
/// comfort and motion sickness in tilting trains", KTH TRITA-FKT 2000:28, §3; Gangadharan,
/// Sujatha & Ramamurti, IMAC-XXII 2004, eq. 7; the lateral weighting is 1.25 B_z):
/// B_z = 0.588·[(1.911 f² + (0.25 f²)²) / ((1 − 0.277 f²)² + (1.563 f − 0.0368 f³)²)]^½.
/// A rational fit to the weighting in Sperling's single-sine formula (see
/// [`sperling_from_weighted_ms`]), 0.896^(10/3)·(F(f)/f)^(1/3) = 0.6935·(F(f)/f)^(1/3): the W_z
/// they give differ by under 4 % over 0.5–12.5 Hz and 6 % up to 20 Hz; above 20 Hz B_z falls as
/// 4/f, Sperling's as f^(−1/3).
pub fn sperling_weighting(f_hz: f64) -> f64 {
    let f2 = f_hz * f_hz;
    let num = 1.911 * f2 + (0.25 * f2).powi(2);
    let den = (1.0 - 0.277 * f2).powi(2) + (1.563 * f_hz - 0.0368 * f2 * f_hz).powi(2);
    0.588 * (num / den).sqrt()
}

/// Sperling's ride index from the mean square ms = ∫ B_z(f)² S(f) df of the B_z-weighted
/// acceleration, in (m/s²)²: W_z = (2·10⁴·ms)^0.15 = 4.417·a_B^0.3, a_B = √ms in m/s².
/// From Sperling's formula for one sine of peak acceleration b in cm/s² at f Hz,
/// W_z = 0.896·(b³ F(f)/f)^(1/10), F(f) = 0.325 f² (0.5–5.9 Hz), 400/f² (5.9–20 Hz), 1 above
/// (Sperling & Betzhold, Glasers Annalen 80, 1956; Garg & Dukkipati, "Dynamics of Railway
/// Vehicle Systems", 1984, ch. 11): that is W_z = (b·B̃(f))^0.3 with
/// B̃ = 0.896^(10/3)·(F/f)^(1/3), which B_z fits; a sine of rms a (m/s²) has
/// b = 100·√2·a cm/s², so W_z = (100·√2·a_B)^0.3. The constant (100√2)^0.3 = 4.417 is
/// Förstberg's W_z = 4.42·a_w^0.3 (2000, eq. 3.1), and this is the "square, then 6.67th root"
/// algorithm that Deng et al. (Vehicle System Dynamics 58, 2020, 313–330) find independent of
/// the record length. Several frequencies therefore add as (Σ W_z,i^(20/3))^(3/20), not as the
/// (Σ W_z,i^10)^(1/10) of the single-sine form.
pub fn sperling_from_weighted_ms(ms_m2_s4: f64) -> f64 {
    (2.0e4 * ms_m2_s4).powf(0.15)
}

/// Sperling's W_z at each location: [`sperling_from_weighted_ms`] of ∫_band B_z(f)² S(f) df,
/// S the output acceleration spectral density of `input` in (m/s²)²/Hz, through
/// [`weighted_rms`]. `None` where the response is unbounded. W_z goes as (input level)^0.15, so
/// it means something for an absolute input (a track at a speed); for the paper's K f^(−n) it is
/// the value at K = 1.
pub fn sperling_wz(
    r: &Response,
    input: &RandomInput,
    band: Band,
    locations: &[Location],
) -> Vec<Option<f64>> {
    rms_m_s2(r, input, band, locations, sperling_weighting)
        .into_iter()
        .map(|a| a.map(|a| sperling_from_weighted_ms(a * a)))
        .collect()
}

/// Sperling's ride comfort scale: the description of the highest point of the scale that `wz`
/// reaches, "not noticeable" below the first. The points (as tabulated in Urban Rail Transit,
/// doi:10.1007/s40864-015-0007-8, Table 4): 1 just noticeable; 2 clearly noticeable; 2.5 more
/// pronounced but not unpleasant; 3 strong, irregular, but still tolerable; 3.25 very
/// irregular; 3.5 extremely irregular, unpleasant; 4 extremely unpleasant, prolonged exposure
/// harmful.
pub fn sperling_scale(wz: f64) -> &'static str {
    on_scale(
        wz,
        &[
            (1.0, "not noticeable"),
            (2.0, "just noticeable"),
            (2.5, "clearly noticeable"),
            (3.0, "more pronounced but not unpleasant"),
            (3.25, "strong, irregular, but still tolerable"),
            (3.5, "very irregular"),
            (4.0, "extremely irregular, unpleasant"),
        ],
        "extremely unpleasant, prolonged exposure harmful",
    )
}

/// ISO 8041-1:2017 Annex B's design-goal factors of the whole-body weightings, for the tests
/// of the frequency-domain weighting (here) and of the time-domain filters
/// (`time_comfort.rs`).
#[cfg(test)]
pub(crate) mod iso_8041_tables {
    /// ISO 8041-1:2017 ("Human response to vibration: Measuring instrumentation"), Annex B,
    /// Table B.1 (W_b) and Table B.8 (W_k): at each one-third-octave band n = −10…26, the
    /// exact band centre f = 10^(n/10) Hz (not the nominal one), the weighting's magnitude and
    /// phase (degrees, on the tables' one continuous branch), printed to 4 significant figures.
    /// The standard itself could not be read here: the values are as transcribed from its
    /// pages, and cross-checked there against the tables' dB columns, in the phonometry
    /// project's reference data (github.com/jmrplens/phonometry,
    /// `tests/reference_data/vibration.py`, `ISO8041_1_ANNEX_B_FACTORS` and
    /// `ISO8041_1_ANNEX_B_PHASES_DEG`). ISO 8041 tabulates the same W_b as ISO 2631-4:2001
    /// and EN 12299:2009 (its Table 3 gives the Annex A parameters with Q₁ = 1/√2 exactly,
    /// where ISO 2631-4 Table A.1 prints 0.71), so these rows are the standard's tabulated
    /// factors of W_b with the gain K = 1.024 included.
    pub const TABLE_B1_WB: [(i32, f64, f64); 37] = [
        (-10, 0.02494, 160.0),
        (-9, 0.03941, 154.5),
        (-8, 0.06198, 147.4),
        (-7, 0.09645, 138.1),
        (-6, 0.1464, 126.0),
        (-5, 0.2113, 110.7),
        (-4, 0.28, 93.14),
        (-3, 0.3347, 75.73),
        (-2, 0.3666, 60.94),
        (-1, 0.3808, 49.84),
        (0, 0.3853, 42.42),
        (1, 0.3864, 38.51),
        (2, 0.3916, 38.27),
        (3, 0.4168, 41.76),
        (4, 0.496, 46.57),
        (5, 0.6653, 45.79),
        (6, 0.885, 34.64),
        (7, 1.026, 17.75),
        (8, 1.054, 1.77),
        (9, 1.026, -11.94),
        (10, 0.9745, -24.56),
        (11, 0.9042, -37.1),
        (12, 0.8144, -49.93),
        (13, 0.7088, -62.89),
        (14, 0.5973, -75.75),
        (15, 0.4906, -88.55),
        (16, 0.395, -101.7),
        (17, 0.3118, -116.0),
        (18, 0.2389, -132.2),
        (19, 0.1734, -150.9),
        (20, 0.1154, -171.3),
        (21, 0.06929, -191.3),
        (22, 0.03818, -208.5),
        (23, 0.01999, -222.2),
        (24, 0.0102, -232.8),
        (25, 0.005154, -240.8),
        (26, 0.002591, -247.1),
    ];

    /// ISO 8041-1:2017 Annex B Table B.8: W_k, as [`TABLE_B1_WB`].
    pub const TABLE_B8_WK: [(i32, f64, f64); 37] = [
        (-10, 0.03121, 159.8),
        (-9, 0.04931, 154.3),
        (-8, 0.07756, 147.1),
        (-7, 0.1207, 137.7),
        (-6, 0.1832, 125.4),
        (-5, 0.2644, 109.9),
        (-4, 0.3504, 92.2),
        (-3, 0.4188, 74.54),
        (-2, 0.4588, 59.44),
        (-1, 0.4767, 47.96),
        (0, 0.4825, 40.06),
        (1, 0.4846, 35.55),
        (2, 0.4935, 34.48),
        (3, 0.5308, 36.45),
        (4, 0.6335, 37.98),
        (5, 0.8071, 32.73),
        (6, 0.9648, 20.35),
        (7, 1.039, 6.309),
        (8, 1.054, -6.841),
        (9, 1.037, -19.73),
        (10, 0.9884, -33.3),
        (11, 0.8989, -47.62),
        (12, 0.7743, -61.84),
        (13, 0.6373, -75.03),
        (14, 0.5103, -87.02),
        (15, 0.4031, -98.35),
        (16, 0.316, -109.9),
        (17, 0.2451, -122.7),
        (18, 0.1857, -137.6),
        (19, 0.1339, -155.2),
        (20, 0.08873, -174.8),
        (21, 0.05311, -194.1),
        (22, 0.02922, -210.7),
        (23, 0.01528, -224.0),
        (24, 0.007795, -234.2),
        (25, 0.003935, -241.9),
        (26, 0.001978, -247.9),
    ];

    /// Half a unit in the 4th significant figure of `v`: the tables' rounding.
    pub fn half_unit_4sf(v: f64) -> f64 {
        0.5 * 10f64.powi(v.abs().log10().floor() as i32 - 3)
    }

    /// The exact one-third-octave centre of band n, Hz.
    pub fn band_centre_hz(n: i32) -> f64 {
        10f64.powf(f64::from(n) / 10.0)
    }

    /// `deg` moved by whole turns to within 180° of `near`.
    pub fn on_branch_deg(deg: f64, near: f64) -> f64 {
        deg - 360.0 * ((deg - near) / 360.0).round()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    /// ISO 2631-1:1997 Table 3, W_k (printed there ×1000) at the one-third-octave bands
    /// 0.5–80 Hz, as (nominal centre frequency, factor). Annex A, evaluated at these nominal
    /// frequencies, reproduces them to 0.3 % (at the exact centres 10^(n/10), only to 1.4 %).
    const ISO_TABLE_3_WK: [(f64, f64); 23] = [
        (0.5, 0.418),
        (0.63, 0.459),
        (0.8, 0.477),
        (1.0, 0.482),
        (1.25, 0.484),
        (1.6, 0.494),
        (2.0, 0.531),
        (2.5, 0.631),
        (3.15, 0.804),
        (4.0, 0.967),
        (5.0, 1.039),
        (6.3, 1.054),
        (8.0, 1.036),
        (10.0, 0.988),
        (12.5, 0.902),
        (16.0, 0.768),
        (20.0, 0.636),
        (25.0, 0.513),
        (31.5, 0.405),
        (40.0, 0.314),
        (50.0, 0.246),
        (63.0, 0.186),
        (80.0, 0.132),
    ];

    #[test]
    fn wk_matches_iso_2631_1_table_3() {
        // Within one unit of the table's last digit.
        for (f, want) in ISO_TABLE_3_WK {
            let got = wk_weighting(f);
            assert!((got - want).abs() < 1e-3, "{f} Hz: {got} vs {want}");
        }
    }

    #[test]
    fn a_w_of_three_sines_by_table_3_and_by_the_weighting() {
        // ISO 2631-1:1997 §6.4.2: from one-third-octave band rms values a_i,
        // a_w = [Σ (W_i a_i)²]^½. Sines of rms 0.2, 0.4 and 0.1 m/s² at 1, 4 and 8 Hz, each alone
        // in its band: by Table 3, (0.482·0.2)² + (0.967·0.4)² + (1.036·0.1)² = 0.169643, so
        // a_w = 0.41188 m/s², "a little uncomfortable" (Annex C: 0.315–0.63 m/s²).
        let sines = [(1.0, 0.2), (4.0, 0.4), (8.0, 0.1)];
        let table = |f: f64| ISO_TABLE_3_WK.iter().find(|b| b.0 == f).expect("a band").1;
        let by_bands = sines
            .iter()
            .map(|&(f, a)| (table(f) * a).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!((by_bands - 0.41188).abs() < 1e-5, "{by_bands}");
        // The same spectrum as lines, S(f) = Σ a_i² δ(f − f_i): ∫ W_k² S df = Σ W_k(f_i)² a_i².
        let by_weighting = sines
            .iter()
            .map(|&(f, a)| (wk_weighting(f) * a).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!(
            (by_weighting - by_bands).abs() < 1e-3 * by_bands,
            "{by_weighting}"
        );
        assert_eq!(comfort_reaction(by_weighting), "a little uncomfortable");
    }

    #[test]
    fn weighted_rms_matches_a_fine_composite_rule() {
        use crate::analysis::output_psd;
        use crate::car::CarParameters;
        use crate::excitation::{TrackInput, TrackSpectrum};
        let r = Response::new(&CarParameters::PAPER);
        let input = RandomInput::Track(TrackInput {
            spectrum: TrackSpectrum::Fra { class: 4 },
            speed_mph: 110.0,
        });
        let got = weighted_rms_m_s2(&r, &input, Band::RMS, &Location::PAPER);
        for (i, loc) in Location::PAPER.into_iter().enumerate() {
            // Composite Simpson over 0–10 Hz on 200,000 intervals.
            let n = 200_000;
            let h = 10.0 / n as f64;
            let g = |f: f64| wk_weighting(f).powi(2) * output_psd(&r, &input, f, loc);
            let mut sum = g(0.0) + g(10.0);
            for k in 1..n {
                sum += g(k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
            }
            let want = (sum * h / 3.0).sqrt() * M_S2_PER_G;
            let a = got[i].expect("damped");
            assert!((a - want).abs() < 1e-6 * want, "{loc:?}: {a} vs {want}");
        }
    }

    #[test]
    fn wb_and_wk_match_iso_8041_1_annex_b_in_magnitude_and_phase() {
        // Tables B.1 and B.8 at the 37 exact band centres 0.1–398 Hz: the Annex A forms (W_b
        // with its gain 1.024) reproduce every printed magnitude and phase to within the
        // tables' rounding, half a unit in the 4th significant figure (largest: 0.99 of it
        // for W_b's 1.054 at 6.31 Hz and W_k's phase −6.841° at 6.31 Hz). A W_b without the
        // gain, or with W_k's step (2.37/3.35 Hz), would miss by 2.4 % or more.
        use super::iso_8041_tables::*;
        for (w, table) in [(&WB, &TABLE_B1_WB), (&WK, &TABLE_B8_WK)] {
            for &(n, mag, phase_deg) in table.iter() {
                let f = band_centre_hz(n);
                let r = w.response(f);
                let slack = 1.0 + 1e-9;
                assert!(
                    (r.norm() - mag).abs() <= half_unit_4sf(mag) * slack,
                    "{} band {n} ({f} Hz): |W| {} vs {mag}",
                    w.name,
                    r.norm()
                );
                let got_deg = on_branch_deg(r.arg().to_degrees(), phase_deg);
                assert!(
                    (got_deg - phase_deg).abs() <= half_unit_4sf(phase_deg) * slack,
                    "{} band {n} ({f} Hz): phase {got_deg}° vs {phase_deg}°",
                    w.name
                );
            }
        }
        // The tables tell W_b from W_k and from W_b without its gain.
        let no_gain = AnnexAWeighting { gain: 1.0, ..WB };
        let band_8 = band_centre_hz(8);
        assert!((no_gain.magnitude(band_8) - 1.054).abs() > 0.02);
        assert!((wk_weighting(band_centre_hz(0)) - 0.3853).abs() > 0.09);
    }

    #[test]
    fn wb_matches_its_published_reference_value() {
        // ISO 8041:2005 gives each weighting's value at its reference frequency, 100 rad/s
        // (15.915 Hz), for W_b 0.8126 (as listed by ZETLAB, "Frequency weighting functions",
        // zetlab.com/en/shop/virtual-devices/frequency-weighting-functions). The gain
        // K = 1.024 is part of it: without it the value would be 0.8126/1.024 = 0.7936.
        let f_ref = 100.0 / (2.0 * PI);
        let got = wb_weighting(f_ref);
        assert!((got - 0.8126).abs() < 1e-4, "{got}");
        let without_gain = AnnexAWeighting { gain: 1.0, ..WB };
        assert!((without_gain.magnitude(f_ref) - 0.8126 / 1.024).abs() < 1e-4);
    }

    #[test]
    fn comfort_scale_boundaries() {
        // ISO 2631-1 Annex C: each boundary belongs to the range above it.
        for (a, want) in [
            (0.2, "not uncomfortable"),
            (0.3149, "not uncomfortable"),
            (0.315, "a little uncomfortable"),
            (0.6299, "a little uncomfortable"),
            (0.63, "fairly uncomfortable"),
            (1.0, "uncomfortable"),
            (1.6, "very uncomfortable"),
            (2.5, "extremely uncomfortable"),
            (3.0, "extremely uncomfortable"),
        ] {
            assert_eq!(comfort_reaction(a), want, "{a} m/s²");
        }
    }

    /// Sperling's single-sine formula, vertical: W_z = 0.896·(b³ F(f)/f)^(1/10), b the peak
    /// acceleration in cm/s² (Sperling & Betzhold 1956; Garg & Dukkipati 1984, ch. 11).
    fn sperling_single_sine(b_cm_s2: f64, f_hz: f64) -> f64 {
        let correction = match f_hz {
            f if f < 5.9 => 0.325 * f * f,
            f if f <= 20.0 => 400.0 / (f * f),
            _ => 1.0,
        };
        0.896 * (b_cm_s2.powi(3) * correction / f_hz).powf(0.1)
    }

    #[test]
    fn spectral_wz_of_one_sine_reproduces_sperlings_formula() {
        // A single-line spectrum: a sine of peak b cm/s² has mean square (b/100)²/2 (m/s²)².
        // The tolerances are B_z's fit to Sperling's weighting (see `sperling_weighting`).
        let cases = [
            (0.5, 0.04),
            (0.8, 0.01),
            (1.0, 0.01),
            (2.0, 0.01),
            (3.15, 0.01),
            (4.0, 0.01),
            (5.0, 0.01),
            (6.3, 0.015),
            (8.0, 0.01),
            (10.0, 0.015),
            (12.5, 0.03),
            (16.0, 0.05),
            (20.0, 0.06),
        ];
        for (f, tol) in cases {
            for b in [10.0, 100.0] {
                let ms = (sperling_weighting(f) * b / 100.0).powi(2) / 2.0;
                let got = sperling_from_weighted_ms(ms);
                let want = sperling_single_sine(b, f);
                assert!(
                    (got - want).abs() < tol * want,
                    "{f} Hz, {b} cm/s²: {got} vs {want}"
                );
            }
        }
    }

    #[test]
    fn sperling_constants_match_the_published_forms() {
        // Förstberg 2000, eq. 3.1: W_z = 4.42·a_w^0.3, a_w the B-weighted rms in m/s².
        let c = sperling_from_weighted_ms(1.0);
        assert!((c - 4.42).abs() < 1e-3 * 4.42, "{c}");
        // GB 5599-85 writes the single-sine formula for A in g: W = 7.08·(A³ F(f)/f)^(1/10).
        let (a_g, f) = (0.05_f64, 3.0);
        let gb = 7.08 * (a_g.powi(3) * 0.325 * f * f / f).powf(0.1);
        let cm = sperling_single_sine(a_g * 100.0 * M_S2_PER_G, f);
        assert!((cm - gb).abs() < 1e-3 * gb, "{cm} vs {gb}");
    }

    #[test]
    fn sperling_scale_points() {
        assert_eq!(sperling_scale(0.5), "not noticeable");
        assert_eq!(sperling_scale(1.0), "just noticeable");
        assert_eq!(sperling_scale(2.0), "clearly noticeable");
        assert_eq!(sperling_scale(2.7), "more pronounced but not unpleasant");
        assert_eq!(
            sperling_scale(3.0),
            "strong, irregular, but still tolerable"
        );
        assert_eq!(sperling_scale(3.3), "very irregular");
        assert_eq!(sperling_scale(3.9), "extremely irregular, unpleasant");
        assert_eq!(
            sperling_scale(4.0),
            "extremely unpleasant, prolonged exposure harmful"
        );
    }
}
