//! Track roughness as a spatial spectrum of the vertical profile, and the temporal spectrum it
//! becomes under a car running at speed V: φ_t(f) = φ_x(f/V) / V (the paper's Figs. 7 and 8;
//! docs/model.md §7.2 for the speed conversion, §7.3 for the library).
//!
//! Convention everywhere in this module: one-sided spectral densities per unit *cyclic* spatial
//! frequency ν (cycles per unit length), so that the variance of the profile is ∫₀^∞ φ_x(ν) dν.
//! The standard spectra below are published per unit *angular* spatial frequency Ω = 2πν
//! (rad/m); for those, φ_x(ν) = 2π · S(2πν), and the published constants are kept as printed.

use crate::error::{check_range, InputError, WireError};
use crate::excitation::{check_slope, MeasuredSpectrum};
use crate::units::{FT_S_PER_MPH, M_PER_FT};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::sync::Arc;

pub use crate::car::MAX_SPEED_MPH;

/// FRA cut-off wavenumber Ω_c, rad/m.
pub const FRA_OMEGA_C: f64 = 0.8245;
/// FRA scale factor k.
pub const FRA_K: f64 = 0.25;
/// FRA roughness constants A_v of the vertical profile, classes 1 to 6, cm²·rad/m.
pub const FRA_AV_CM2_RAD_PER_M: [f64; 6] = [1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339];

/// ERRI / ORE B176 cut-off wavenumbers Ω_c and Ω_r, rad/m.
pub const ERRI_OMEGA_C: f64 = 0.8246;
pub const ERRI_OMEGA_R: f64 = 0.0206;
/// ERRI / ORE B176 roughness constants A_v (low and high disturbance), m²·rad/m.
pub const ERRI_AV_LOW_M2_RAD_PER_M: f64 = 4.032e-7;
pub const ERRI_AV_HIGH_M2_RAD_PER_M: f64 = 1.080e-6;

/// The two levels of the ERRI (ORE B176) spectrum.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Disturbance {
    Low,
    High,
}

/// A spatial spectrum of the vertical track profile: `{kind, …}` with the variant's fields;
/// read through [`SpectrumWire`] (see [`crate::excitation::RandomWire`] for why).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind", try_from = "SpectrumWire")]
pub enum TrackSpectrum {
    /// The paper's form with an absolute level: φ_x(ν) = K ν^(−n), ν in cycles/ft, φ_x in
    /// ft²/(cycle/ft), K in ft²·(cycle/ft)^(n−1) (Mixson & Steiner 1969, Fig. 7).
    PowerLaw { k: f64, n: f64 },
    /// US Federal Railroad Administration track class 1–6 (vertical profile):
    /// S(Ω) = k A_v Ω_c² / (Ω² (Ω² + Ω_c²)) in cm²/(rad/m), one-sided, Ω in rad/m,
    /// k = 0.25, Ω_c = 0.8245 rad/m (0.04 cycle/ft, a 25 ft cut-off wavelength), valid for
    /// wavelengths 1.524–304.8 m (5–1000 ft). Constants as tabulated by Berawi (PhD thesis,
    /// FEUP Porto, 2013) and used in the TTB-2D train–track–bridge toolbox (Cantero, NTNU);
    /// the same form and k in the OpenRailVehicleDynamics track-spectra notes.
    Fra { class: u8 },
    /// ERRI B176 (ORE B176, 1989) spectrum for high-speed lines:
    /// S(Ω) = A_v Ω_c² / ((Ω² + Ω_r²)(Ω² + Ω_c²)) in m²/(rad/m), one-sided,
    /// Ω_c = 0.8246 rad/m, Ω_r = 0.0206 rad/m; A_v = 4.032e-7 (low) or 1.080e-6 m²·rad/m (high).
    Erri { level: Disturbance },
    /// A spectrum estimated from a measured profile.
    Measured(Arc<MeasuredSpectrum>),
}

/// The flat form a [`TrackSpectrum`] is read from.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpectrumWire {
    kind: SpectrumKind,
    k: Option<f64>,
    n: Option<f64>,
    class: Option<u8>,
    level: Option<Disturbance>,
    nu_cycles_per_m: Option<Vec<f64>>,
    psd_m2_per_cycle_per_m: Option<Vec<f64>>,
    dof: Option<Vec<f64>>,
    peaks: Option<Vec<[f64; 2]>>,
}

#[derive(Clone, Copy, Deserialize)]
#[serde(rename_all = "snake_case")]
enum SpectrumKind {
    PowerLaw,
    Fra,
    Erri,
    Measured,
}

impl TryFrom<SpectrumWire> for TrackSpectrum {
    type Error = WireError;
    fn try_from(w: SpectrumWire) -> Result<Self, WireError> {
        let need = |what: &str| WireError::new(format!("a {what} spectrum needs its fields"));
        Ok(match w.kind {
            SpectrumKind::PowerLaw => TrackSpectrum::PowerLaw {
                k: w.k.ok_or_else(|| need("power_law (k, n)"))?,
                n: w.n.ok_or_else(|| need("power_law (k, n)"))?,
            },
            SpectrumKind::Fra => TrackSpectrum::Fra {
                class: w.class.ok_or_else(|| need("fra (class)"))?,
            },
            SpectrumKind::Erri => TrackSpectrum::Erri {
                level: w.level.ok_or_else(|| need("erri (level)"))?,
            },
            SpectrumKind::Measured => TrackSpectrum::Measured(Arc::new(MeasuredSpectrum {
                nu_cycles_per_m: w.nu_cycles_per_m.ok_or_else(|| need("measured"))?,
                psd_m2_per_cycle_per_m: w.psd_m2_per_cycle_per_m.ok_or_else(|| need("measured"))?,
                n: w.n.ok_or_else(|| need("measured (n)"))?,
                dof: w.dof.unwrap_or_default(),
                k: w.k.unwrap_or_default(),
                peaks: w.peaks.unwrap_or_default(),
            })),
        })
    }
}

impl TrackSpectrum {
    /// The paper's spatial power law from a level in SI: K_SI in m²·(cycle/m)^(n−1) is
    /// K_US · 0.3048^(3−n) for the same physical roughness.
    pub fn power_law_from_si(k_si: f64, n: f64) -> TrackSpectrum {
        TrackSpectrum::PowerLaw {
            k: k_si / M_PER_FT.powf(3.0 - n),
            n,
        }
    }

    pub fn validate(&self) -> Result<(), InputError> {
        match self {
            TrackSpectrum::PowerLaw { k, n } => {
                check_range(
                    "k",
                    "roughness level K (ft²·(cycle/ft)^(n−1))",
                    *k,
                    0.0,
                    false,
                    1.0e3,
                )?;
                check_slope("n", *n)
            }
            TrackSpectrum::Fra { class } if (1..=6).contains(class) => Ok(()),
            TrackSpectrum::Fra { class } => Err(InputError::new(
                "track",
                format!("FRA track class must be 1 to 6, got {class}"),
            )),
            TrackSpectrum::Erri { .. } => Ok(()),
            TrackSpectrum::Measured(m) => m.validate(),
        }
    }

    /// φ_x(ν): one-sided PSD in m²/(cycle/m) at ν cycles/m.
    pub fn psd_m2_per_cycle_per_m(&self, nu: f64) -> f64 {
        let omega = 2.0 * PI * nu;
        let w2 = omega * omega;
        match self {
            TrackSpectrum::PowerLaw { .. } => {
                self.psd_ft2_per_cycle_per_ft(nu * M_PER_FT) * M_PER_FT.powi(3)
            }
            TrackSpectrum::Fra { class } => {
                let av = FRA_AV_CM2_RAD_PER_M[(*class as usize).clamp(1, 6) - 1];
                let c2 = FRA_OMEGA_C * FRA_OMEGA_C;
                let s_cm2_per_rad_per_m = FRA_K * av * c2 / (w2 * (w2 + c2));
                2.0 * PI * s_cm2_per_rad_per_m * 1e-4
            }
            TrackSpectrum::Erri { level } => {
                let av = match level {
                    Disturbance::Low => ERRI_AV_LOW_M2_RAD_PER_M,
                    Disturbance::High => ERRI_AV_HIGH_M2_RAD_PER_M,
                };
                let (c2, r2) = (ERRI_OMEGA_C * ERRI_OMEGA_C, ERRI_OMEGA_R * ERRI_OMEGA_R);
                2.0 * PI * av * c2 / ((w2 + r2) * (w2 + c2))
            }
            TrackSpectrum::Measured(m) => m.psd_m2_per_cycle_per_m(nu),
        }
    }

    /// φ_x(ν): one-sided PSD in ft²/(cycle/ft) at ν cycles/ft (the core's units).
    pub fn psd_ft2_per_cycle_per_ft(&self, nu: f64) -> f64 {
        match self {
            TrackSpectrum::PowerLaw { k, n } => k * (-n * nu.ln()).exp(),
            _ => self.psd_m2_per_cycle_per_m(nu / M_PER_FT) / M_PER_FT.powi(3),
        }
    }

    /// A short name: `power_law`, `fra4`, `erri_high`, `measured`.
    pub fn name(&self) -> String {
        match self {
            TrackSpectrum::PowerLaw { .. } => "power_law".into(),
            TrackSpectrum::Fra { class } => format!("fra{class}"),
            TrackSpectrum::Erri {
                level: Disturbance::Low,
            } => "erri_low".into(),
            TrackSpectrum::Erri {
                level: Disturbance::High,
            } => "erri_high".into(),
            TrackSpectrum::Measured(_) => "measured".into(),
        }
    }

    /// What a reader needs to know of its source, for legends and descriptions.
    pub fn label(&self) -> String {
        match self {
            TrackSpectrum::PowerLaw { k, n } => format!("K·ν^−n, K = {k:.4e}, n = {n}"),
            TrackSpectrum::Fra { class } => format!("FRA class {class}"),
            TrackSpectrum::Erri {
                level: Disturbance::Low,
            } => "ERRI B176 low".into(),
            TrackSpectrum::Erri {
                level: Disturbance::High,
            } => "ERRI B176 high".into(),
            TrackSpectrum::Measured(_) => "measured profile".into(),
        }
    }
}

/// The library of standard spectra the page offers (besides the power law and a measurement).
pub fn standard_spectra() -> Vec<TrackSpectrum> {
    let mut out: Vec<TrackSpectrum> = (1..=6).map(|class| TrackSpectrum::Fra { class }).collect();
    out.push(TrackSpectrum::Erri {
        level: Disturbance::Low,
    });
    out.push(TrackSpectrum::Erri {
        level: Disturbance::High,
    });
    out
}

/// A track spectrum run over at a train speed: random input with an absolute level.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrackInput {
    pub spectrum: TrackSpectrum,
    /// Train speed V, mph.
    pub speed_mph: f64,
}

impl TrackInput {
    pub fn validate(&self) -> Result<(), InputError> {
        check_range(
            "speed",
            "train speed (mph)",
            self.speed_mph,
            0.0,
            false,
            MAX_SPEED_MPH,
        )?;
        self.spectrum.validate()
    }

    /// Train speed, ft/s.
    pub fn speed_ft_s(&self) -> f64 {
        self.speed_mph * FT_S_PER_MPH
    }

    /// The temporal displacement PSD φ_t(f) = φ_x(f/V) / V, ft²/Hz, at f Hz: a wavelength λ
    /// passes under a wheel at f = V/λ, and the variance is kept (φ_t df = φ_x dν).
    pub fn psd_ft2_per_hz(&self, f_hz: f64) -> f64 {
        let v = self.speed_ft_s();
        self.spectrum.psd_ft2_per_cycle_per_ft(f_hz / v) / v
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn power_law_units_round_trip() {
        // K ν^-n in SI and US describe the same roughness.
        let s = TrackSpectrum::power_law_from_si(2.0e-7, 2.5);
        let nu_m = 0.05;
        let via_us = s.psd_m2_per_cycle_per_m(nu_m);
        assert!((via_us - 2.0e-7 * nu_m.powf(-2.5)).abs() < 1e-12 * via_us);
    }

    #[test]
    fn validation_names_fields() {
        assert_eq!(
            TrackSpectrum::Fra { class: 7 }
                .validate()
                .unwrap_err()
                .field,
            "track"
        );
        let t = TrackInput {
            spectrum: TrackSpectrum::Fra { class: 4 },
            speed_mph: -1.0,
        };
        assert_eq!(t.validate().unwrap_err().field, "speed");
        let bad = TrackSpectrum::PowerLaw { k: 1e-6, n: 4.5 };
        assert_eq!(bad.validate().unwrap_err().field, "n");
    }

    #[test]
    fn measured_interpolates_and_extends() {
        let m = MeasuredSpectrum {
            nu_cycles_per_m: vec![0.01, 0.1, 1.0],
            psd_m2_per_cycle_per_m: vec![1e-2, 1e-4, 1e-6],
            n: 2.0,
            dof: vec![],
            k: 0.0,
            peaks: vec![],
        };
        m.validate().unwrap();
        for nu in [0.001, 0.02, 0.3, 5.0] {
            let want = 1e-2 * (nu / 0.01f64).powi(-2);
            assert!(
                (m.psd_m2_per_cycle_per_m(nu) / want - 1.0).abs() < 1e-12,
                "{nu}"
            );
        }
        let s = MeasuredSpectrum::smoothed(
            &[1.0, 1.1, 1.2, 5.0],
            &[1.0, 2.0, 3.0, 4.0],
            |m| 8.0 * m as f64,
            2.0,
            10,
        );
        assert_eq!(s.psd_m2_per_cycle_per_m, vec![2.0, 4.0]);
        assert_eq!(s.dof, vec![24.0, 8.0]);
    }
}
