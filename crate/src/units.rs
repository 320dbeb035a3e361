//! Every physical constant and unit conversion of the core, and the display units: the paper's US
//! customary units or SI. The core computes in lb, ft and Hz; these factors convert a quantity for
//! display and export only (docs/model.md §6).
//!
//! One g: the paper's G = 32.2 ft/s² is the model's g ([`GRAVITY_FT_S2`]), and every m/s² is
//! derived from that same constant ([`M_S2_PER_G`] = 32.2 × 0.3048 = 9.81456 m/s²), so the
//! paper's figures reproduce as printed and an SI acceleration is the same physical quantity as
//! the g it came from. ISO's standard gravity is named ([`STANDARD_GRAVITY_M_S2`]) but nothing
//! converts with it.

use serde::{Deserialize, Serialize};

/// Acceleration of gravity used by the paper, ft/s² (the model's g).
pub const GRAVITY_FT_S2: f64 = 32.2;
/// Metres per foot (exact, international foot).
pub const M_PER_FT: f64 = 0.3048;
/// Metres per inch (exact).
pub const M_PER_IN: f64 = 0.0254;
/// Inches per foot.
pub const IN_PER_FT: f64 = 12.0;
/// Kilograms per pound (mass).
pub const KG_PER_LB: f64 = 0.453_592_37;
/// m/s² per g, for the model's g: the paper's 32.2 ft/s² in metres (9.81456 m/s²). Every SI
/// acceleration (responses, a_w, Sperling's input) is converted with this factor.
pub const M_S2_PER_G: f64 = GRAVITY_FT_S2 * M_PER_FT;
/// ISO 80000 standard gravity, m/s² (9.80665). Named for reference only: nothing converts with
/// it, because the model's g is the paper's [`GRAVITY_FT_S2`] (see [`M_S2_PER_G`]).
pub const STANDARD_GRAVITY_M_S2: f64 = 9.806_65;
/// Feet per mile.
pub const FT_PER_MILE: f64 = 5280.0;
/// Seconds per hour.
pub const S_PER_HOUR: f64 = 3600.0;
/// Feet per second in one mile per hour.
pub const FT_S_PER_MPH: f64 = FT_PER_MILE / S_PER_HOUR;
/// Kilometres per hour in one mile per hour.
pub const KMH_PER_MPH: f64 = 1.609_344;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Units {
    /// lb, ft, g per ft: the paper's.
    #[default]
    Us,
    /// kg, m, g per m.
    Si,
}

/// The kinds of quantity the figures and fields show.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// Frequency, Hz (the same in both).
    Frequency,
    /// A damping ratio (dimensionless).
    Ratio,
    /// Weight: lb or kg.
    Weight,
    /// Length: ft or m.
    Length,
    /// Acceleration per unit track displacement: g/ft or g/m.
    TransferFunction,
    /// Output spectral density per unit roughness level K: g²/Hz per ft²·Hz^(n−1), or per m².
    OutputPsdPerK,
    /// rms acceleration per unit K^½.
    RmsPerRootK,
    /// Displacement spectral density in time: ft²/Hz or m²/Hz.
    DisplacementPsd,
    /// Spatial frequency: cycles/ft or cycles/m.
    SpatialFrequency,
    /// Roughness spectral density over spatial frequency: ft²/(cycle/ft) or m²/(cycle/m).
    RoughnessPsd,
    /// Train speed: mph or km/h.
    Speed,
    /// Output spectral density of an absolute input: g²/Hz or (m/s²)²/Hz.
    OutputPsd,
    /// rms acceleration of an absolute input: g or m/s².
    Rms,
}

impl Units {
    /// Multiplies a value in the paper's units into these units.
    pub fn factor(self, q: Quantity) -> f64 {
        if self == Units::Us {
            return 1.0;
        }
        match q {
            Quantity::Frequency | Quantity::Ratio => 1.0,
            Quantity::Weight => KG_PER_LB,
            Quantity::Length => M_PER_FT,
            Quantity::TransferFunction => 1.0 / M_PER_FT,
            // The same physical level is K_SI = K_US · 0.3048², so a value per unit K scales
            // by 1/0.3048² (and per unit K^½ by 1/0.3048).
            Quantity::OutputPsdPerK => 1.0 / (M_PER_FT * M_PER_FT),
            Quantity::RmsPerRootK => 1.0 / M_PER_FT,
            Quantity::DisplacementPsd => M_PER_FT * M_PER_FT,
            Quantity::SpatialFrequency => 1.0 / M_PER_FT,
            Quantity::RoughnessPsd => M_PER_FT.powi(3),
            Quantity::Speed => KMH_PER_MPH,
            Quantity::OutputPsd => M_S2_PER_G * M_S2_PER_G,
            Quantity::Rms => M_S2_PER_G,
        }
    }

    /// The unit's symbol.
    pub fn symbol(self, q: Quantity) -> &'static str {
        let si = self == Units::Si;
        match q {
            Quantity::Frequency => "Hz",
            Quantity::Ratio => "",
            Quantity::Weight if si => "kg",
            Quantity::Weight => "lb",
            Quantity::Length if si => "m",
            Quantity::Length => "ft",
            Quantity::TransferFunction if si => "g per m",
            Quantity::TransferFunction => "g per ft",
            Quantity::OutputPsdPerK if si => "g²/Hz per unit K in m²·Hz^(n−1)",
            Quantity::OutputPsdPerK => "g²/Hz per unit K in ft²·Hz^(n−1)",
            Quantity::RmsPerRootK if si => "g per unit K^½, K in m²·Hz^(n−1)",
            Quantity::RmsPerRootK => "g per unit K^½, K in ft²·Hz^(n−1)",
            Quantity::DisplacementPsd if si => "m²/Hz",
            Quantity::DisplacementPsd => "ft²/Hz",
            Quantity::SpatialFrequency if si => "cycles/m",
            Quantity::SpatialFrequency => "cycles/ft",
            Quantity::RoughnessPsd if si => "m² per cycle/m",
            Quantity::RoughnessPsd => "ft² per cycle/ft",
            Quantity::Speed if si => "km/h",
            Quantity::Speed => "mph",
            Quantity::OutputPsd if si => "(m/s²)²/Hz",
            Quantity::OutputPsd => "g²/Hz",
            Quantity::Rms if si => "m/s²",
            Quantity::Rms => "g",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn si_factors_are_consistent() {
        // 1 g per ft of displacement is 1/0.3048 g per m; 13,000 lb is 5,896.7 kg.
        assert!((Units::Si.factor(Quantity::TransferFunction) - 3.280_839_895).abs() < 1e-9);
        assert!((13_000.0 * Units::Si.factor(Quantity::Weight) - 5_896.701).abs() < 1e-3);
        // rms per K^½ squared is the PSD per K factor.
        let r = Units::Si.factor(Quantity::RmsPerRootK);
        assert!((r * r - Units::Si.factor(Quantity::OutputPsdPerK)).abs() < 1e-12);
        assert_eq!(Units::Us.factor(Quantity::RoughnessPsd), 1.0);
    }
}
