//! Track input: a sine of unit amplitude, or random roughness: the power-law displacement
//! spectral density φ(f) = K f^(−n) of the paper (Figs. 7 and 8, level per unit K), or a track
//! spectrum run over at a train speed (absolute level, see [`crate::excitation`]). Derivation: docs/model.md §7.

use crate::error::{check_range, InputError, WireError};
use crate::excitation::{PowerLawSpectrum, TrackInput, TrackSpectrum};
use serde::{Deserialize, Serialize};

/// A random input: its temporal displacement spectral density φ(f). Written as `{k, n}` or
/// `{spectrum, speed_mph}`; read through [`RandomWire`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged, try_from = "RandomWire")]
pub enum RandomInput {
    /// The paper's φ(f) = K f^(−n): results are per unit K.
    Paper(PowerLawSpectrum),
    /// A track spectrum at a train speed: results in g, g²/Hz.
    Track(TrackInput),
}

/// The flat form a random input is read from. serde's untagged and internally tagged enums
/// buffer their input to try each variant, which costs the page ~10 KiB of wasm; one struct of
/// optional fields reads straight through, and [`TryFrom`] says what is missing.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RandomWire {
    kind: Option<InputKind>,
    k: Option<f64>,
    n: Option<f64>,
    spectrum: Option<TrackSpectrum>,
    speed_mph: Option<f64>,
}

#[derive(Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
enum InputKind {
    Sine,
    Random,
}

impl TryFrom<RandomWire> for RandomInput {
    type Error = WireError;
    fn try_from(w: RandomWire) -> Result<Self, WireError> {
        match w {
            RandomWire {
                k: Some(k),
                n: Some(n),
                spectrum: None,
                speed_mph: None,
                ..
            } => Ok(RandomInput::Paper(PowerLawSpectrum { k, n })),
            RandomWire {
                k: None,
                n: None,
                spectrum: Some(spectrum),
                speed_mph: Some(speed_mph),
                ..
            } => Ok(RandomInput::Track(TrackInput {
                spectrum,
                speed_mph,
            })),
            _ => Err(WireError::new(
                "a random input is {k, n} (the paper's K f^-n) or {spectrum, speed_mph}",
            )),
        }
    }
}

impl TryFrom<RandomWire> for Input {
    type Error = WireError;
    fn try_from(w: RandomWire) -> Result<Self, WireError> {
        match w.kind {
            Some(InputKind::Sine) if w.k.is_none() && w.spectrum.is_none() => Ok(Input::Sine),
            Some(InputKind::Sine) => Err(WireError::new("a sine input has no spectrum")),
            Some(InputKind::Random) => Ok(Input::Random(w.try_into()?)),
            None => Err(WireError::new("missing field `kind` (sine or random)")),
        }
    }
}

impl From<PowerLawSpectrum> for RandomInput {
    fn from(s: PowerLawSpectrum) -> Self {
        RandomInput::Paper(s)
    }
}

impl RandomInput {
    pub fn validate(&self) -> Result<(), InputError> {
        match self {
            RandomInput::Paper(s) => s.validate(),
            RandomInput::Track(t) => t.validate(),
        }
    }

    /// φ(f), ft²/Hz (per unit K for the paper's form).
    pub fn psd_ft2_per_hz(&self, f_hz: f64) -> f64 {
        match self {
            RandomInput::Paper(s) => s.psd_ft2_per_hz(f_hz),
            RandomInput::Track(t) => t.psd_ft2_per_hz(f_hz),
        }
    }

    /// φ(f) as the weight of |TF|²: at 0 Hz taken as 0, the limit of |TF|² φ (n < 4 and
    /// TF ∝ f²), where φ itself may be unbounded.
    pub fn spectral_weight(&self, f_hz: f64) -> f64 {
        if f_hz <= 0.0 {
            0.0
        } else {
            self.psd_ft2_per_hz(f_hz)
        }
    }

    /// True when results are absolute (g, g²/Hz), false when per unit K.
    pub fn is_absolute(&self) -> bool {
        matches!(self, RandomInput::Track(_))
    }

    /// A short name: `high_random`, `middle_random`, `random_n=<n>` or `<track>@<speed>mph`.
    pub fn name(&self) -> String {
        match self {
            RandomInput::Paper(s) if s.n == PowerLawSpectrum::HIGH.n => "high_random".into(),
            RandomInput::Paper(s) if s.n == PowerLawSpectrum::MIDDLE.n => "middle_random".into(),
            RandomInput::Paper(s) => format!("random_n={}", s.n),
            RandomInput::Track(t) => format!("{}@{}mph", t.spectrum.name(), t.speed_mph),
        }
    }
}

/// What moves the track under the car: `{kind: "sine"}` or `{kind: "random", …}` with the
/// fields of a [`RandomInput`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind", try_from = "RandomWire")]
pub enum Input {
    /// A sine of unit amplitude at each frequency: responses are transfer functions (g/ft).
    Sine,
    /// Random roughness: responses are output spectral densities S = |TF|² φ (g²/Hz).
    Random(RandomInput),
}

impl Input {
    /// The paper's random input φ(f) = K f^(−n).
    pub fn paper(s: PowerLawSpectrum) -> Input {
        Input::Random(RandomInput::Paper(s))
    }

    pub fn validate(&self) -> Result<(), InputError> {
        match self {
            Input::Sine => Ok(()),
            Input::Random(s) => s.validate(),
        }
    }

    /// The input displacement spectral density φ(f) (ft²/Hz) that weights |TF|² (see
    /// [`RandomInput::spectral_weight`]), or `None` for sine input (the transfer function
    /// itself is the response).
    pub fn spectral_weight(&self, f_hz: f64) -> Option<f64> {
        match self {
            Input::Sine => None,
            Input::Random(s) => Some(s.spectral_weight(f_hz)),
        }
    }

    /// The quantity whose peaks the paper minimises, from the transfer function `tf` (g/ft) at
    /// `f_hz`: `tf` itself for sine input, the output spectral density |TF|² φ(f) for random.
    pub fn response_quantity(&self, f_hz: f64, tf: f64) -> f64 {
        self.spectral_weight(f_hz).map_or(tf, |phi| tf * tf * phi)
    }

    /// A short name: `sine` or the random input's name.
    pub fn name(&self) -> String {
        match self {
            Input::Sine => "sine".into(),
            Input::Random(s) => s.name(),
        }
    }
}

/// A frequency band [lo, hi] in Hz.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Band {
    pub lo_hz: f64,
    pub hi_hz: f64,
}

/// Highest frequency accepted for an analysis band, Hz.
pub const MAX_BAND_HZ: f64 = 200.0;

impl Band {
    /// The paper's peak search band, 0–15 Hz (Fig. 3).
    pub const PEAKS: Band = Band {
        lo_hz: 0.0,
        hi_hz: 15.0,
    };
    /// The band over which the paper's rms values (Table II) are reproduced, 0–10 Hz.
    pub const RMS: Band = Band {
        lo_hz: 0.0,
        hi_hz: 10.0,
    };

    pub fn new(lo_hz: f64, hi_hz: f64) -> Result<Band, InputError> {
        let b = Band { lo_hz, hi_hz };
        b.validate()?;
        Ok(b)
    }

    pub fn validate(&self) -> Result<(), InputError> {
        check_range(
            "fmin",
            "band start (Hz)",
            self.lo_hz,
            0.0,
            true,
            MAX_BAND_HZ,
        )?;
        check_range("fmax", "band end (Hz)", self.hi_hz, 0.0, false, MAX_BAND_HZ)?;
        if self.hi_hz <= self.lo_hz {
            return Err(InputError::new(
                "fmax",
                format!(
                    "band end (Hz) must be greater than the band start {} Hz, got {}",
                    self.lo_hz, self.hi_hz
                ),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::excitation::roughness_family;
    use crate::numeric::log_space;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn power_law_and_validation() {
        let s = PowerLawSpectrum::HIGH;
        assert!((s.psd_ft2_per_hz(2.0) - 2f64.powf(-2.07)).abs() < 1e-15);
        assert_eq!(PowerLawSpectrum::with_slope(4.5).unwrap_err().field, "n");
        assert_eq!(Band::new(5.0, 2.0).unwrap_err().field, "fmax");
        assert_eq!(Band::new(-1.0, 2.0).unwrap_err().field, "fmin");
        assert_eq!(
            Input::paper(PowerLawSpectrum::MIDDLE).name(),
            "middle_random"
        );
        let fam = roughness_family(&[2.0, 3.0], &[0.01, 0.1], 0.1, 1e-3);
        assert!((fam[0][0] - 1e-1).abs() < 1e-12 && (fam[1][0] - 1.0).abs() < 1e-12);
        let ls = log_space(1.0, 100.0, 3);
        assert!((ls[1] - 10.0).abs() < 1e-12 && (ls[2] - 100.0).abs() < 1e-12);
    }
}
