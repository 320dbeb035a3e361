//! The three-degree-of-freedom car of Mixson & Steiner (1969), Fig. 2 and Appendix B.
//!
//! A flexible beam (the car body) on two suspension points, its rigid bounce `A` and first
//! bending mode `B` with shape φ(x) = 1 − (π/2)·sin(πx/L), and a transformer `g` hung on a
//! spring and damper under the midpoint. Units are the paper's: lb, ft, Hz, and g = 32.2 ft/s².
//! The derivation, entry by entry: docs/model.md §2 (geometry, parameters) and §3 (equations of
//! motion); the units: §6.

use crate::error::{check_range, InputError};
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Bending-mode shape at the car centre (and so at the transformer), p = 1 − π/2.
pub const CENTRE_SHAPE: f64 = 1.0 - PI / 2.0;

/// Every parameter of the model, in the paper's US customary units (Fig. 2).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CarParameters {
    /// Car body weight W, lb.
    pub car_weight_lb: f64,
    /// Transformer weight W_g, lb.
    pub transformer_weight_lb: f64,
    /// Car length L, ft.
    pub length_ft: f64,
    /// Distance x_t of each suspension point (truck) from its car end, ft.
    pub truck_ft: f64,
    /// Rigid-body bounce frequency f_s, Hz.
    pub fs_hz: f64,
    /// First bending frequency f_B, Hz.
    pub fb_hz: f64,
    /// Transformer suspension frequency f_g, Hz.
    pub fg_hz: f64,
    /// Transformer damping ratio n_g = c_g / (2 M_g ω_g).
    pub ng: f64,
    /// Car damping ratio n_s = c_s / (M ω_s).
    pub ns: f64,
}

/// One named, validated field of [`CarParameters`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Parameter {
    CarWeight,
    TransformerWeight,
    Length,
    Truck,
    Fs,
    Fb,
    Fg,
    Ng,
    Ns,
}

/// Upper limit accepted for any frequency, Hz: far above anything a car body does.
pub const MAX_FREQUENCY_HZ: f64 = 1000.0;
/// Upper limit accepted for a damping ratio (ten times critical).
pub const MAX_DAMPING: f64 = 10.0;
/// Upper limit accepted for a weight, lb.
pub const MAX_WEIGHT_LB: f64 = 1.0e8;
/// Highest train speed accepted, mph (about 480 km/h).
pub const MAX_SPEED_MPH: f64 = 300.0;
/// Upper limit accepted for the car length, ft.
pub const MAX_LENGTH_FT: f64 = 1000.0;

impl Parameter {
    pub const ALL: [Parameter; 9] = [
        Parameter::CarWeight,
        Parameter::TransformerWeight,
        Parameter::Length,
        Parameter::Truck,
        Parameter::Fs,
        Parameter::Fb,
        Parameter::Fg,
        Parameter::Ng,
        Parameter::Ns,
    ];

    /// The short name used on the command line and in share links.
    pub fn key(self) -> &'static str {
        match self {
            Parameter::CarWeight => "car_lb",
            Parameter::TransformerWeight => "tr_lb",
            Parameter::Length => "length_ft",
            Parameter::Truck => "truck_ft",
            Parameter::Fs => "fs",
            Parameter::Fb => "fb",
            Parameter::Fg => "fg",
            Parameter::Ng => "ng",
            Parameter::Ns => "ns",
        }
    }

    /// Looks a parameter up by its [`key`](Self::key).
    pub fn from_key(key: &str) -> Option<Parameter> {
        Parameter::ALL.into_iter().find(|p| p.key() == key)
    }

    /// A readable name with its unit, for messages and axis labels.
    pub fn label(self) -> &'static str {
        match self {
            Parameter::CarWeight => "car weight W (lb)",
            Parameter::TransformerWeight => "transformer weight W_g (lb)",
            Parameter::Length => "car length L (ft)",
            Parameter::Truck => "suspension point x_t (ft)",
            Parameter::Fs => "car bounce frequency f_s (Hz)",
            Parameter::Fb => "car bending frequency f_B (Hz)",
            Parameter::Fg => "transformer frequency f_g (Hz)",
            Parameter::Ng => "transformer damping n_g",
            Parameter::Ns => "car damping n_s",
        }
    }

    pub fn get(self, p: &CarParameters) -> f64 {
        match self {
            Parameter::CarWeight => p.car_weight_lb,
            Parameter::TransformerWeight => p.transformer_weight_lb,
            Parameter::Length => p.length_ft,
            Parameter::Truck => p.truck_ft,
            Parameter::Fs => p.fs_hz,
            Parameter::Fb => p.fb_hz,
            Parameter::Fg => p.fg_hz,
            Parameter::Ng => p.ng,
            Parameter::Ns => p.ns,
        }
    }

    /// A copy of `p` with this parameter set to `value` (not validated).
    pub fn with(self, p: &CarParameters, value: f64) -> CarParameters {
        let mut q = *p;
        let slot = match self {
            Parameter::CarWeight => &mut q.car_weight_lb,
            Parameter::TransformerWeight => &mut q.transformer_weight_lb,
            Parameter::Length => &mut q.length_ft,
            Parameter::Truck => &mut q.truck_ft,
            Parameter::Fs => &mut q.fs_hz,
            Parameter::Fb => &mut q.fb_hz,
            Parameter::Fg => &mut q.fg_hz,
            Parameter::Ng => &mut q.ng,
            Parameter::Ns => &mut q.ns,
        };
        *slot = value;
        q
    }
}

impl CarParameters {
    /// The paper's car (Fig. 2) at its sine-input optimum: f_g = 4.65 Hz, n_g = 0.18, n_s = 0.085.
    pub const PAPER: CarParameters = CarParameters {
        car_weight_lb: 153_600.0,
        transformer_weight_lb: 13_000.0,
        length_ft: 85.0,
        truck_ft: 12.5,
        fs_hz: 1.0,
        fb_hz: 5.0,
        fg_hz: 4.65,
        ng: 0.18,
        ns: 0.085,
    };

    /// The allowed range of one parameter given the others: (low, low inclusive, high).
    pub fn range(&self, p: Parameter) -> (f64, bool, f64) {
        match p {
            Parameter::CarWeight | Parameter::TransformerWeight => (0.0, false, MAX_WEIGHT_LB),
            Parameter::Length => (0.0, false, MAX_LENGTH_FT),
            // Strictly below L/2: `validate` checks the upper end itself.
            Parameter::Truck => (0.0, false, f64::MAX),
            Parameter::Fs | Parameter::Fb | Parameter::Fg => (0.0, false, MAX_FREQUENCY_HZ),
            Parameter::Ng | Parameter::Ns => (0.0, true, MAX_DAMPING),
        }
    }

    /// Every field in range, or the first one that is not. The suspension point must lie
    /// strictly inside the half car: 0 < x_t < L/2.
    pub fn validate(&self) -> Result<(), InputError> {
        for p in Parameter::ALL {
            let (lo, inclusive, hi) = self.range(p);
            check_range(p.key(), p.label(), p.get(self), lo, inclusive, hi)?;
        }
        if self.truck_ft >= 0.5 * self.length_ft {
            return Err(InputError::new(
                Parameter::Truck.key(),
                format!(
                    "{} must be a number with 0 < value < {} (half the car length), got {}",
                    Parameter::Truck.label(),
                    0.5 * self.length_ft,
                    self.truck_ft
                ),
            ));
        }
        Ok(())
    }

    /// A copy with one parameter changed, validated.
    pub fn set(&self, p: Parameter, value: f64) -> Result<CarParameters, InputError> {
        let q = p.with(self, value);
        q.validate()?;
        Ok(q)
    }

    /// Mass ratio m_g = W_g / W.
    pub fn mass_ratio(&self) -> f64 {
        self.transformer_weight_lb / self.car_weight_lb
    }

    /// Bending shape at the suspension points, ζ = φ(x_t) = 1 − (π/2)·sin(π x_t / L).
    pub fn zeta(&self) -> f64 {
        mode_shape(self.truck_ft / self.length_ft)
    }

    /// The matrices M̄, C̄, K̄ and the base-excitation vectors k̄_b, c̄_b of docs/model.md §3.5 (all divided
    /// by the car mass M), in rad/s.
    pub fn matrices(&self) -> SystemMatrices {
        let ws = 2.0 * PI * self.fs_hz;
        let wb = 2.0 * PI * self.fb_hz;
        let wg = 2.0 * PI * self.fg_hz;
        let mg = self.mass_ratio();
        let z = self.zeta();
        let p = CENTRE_SHAPE;
        let kg = mg * wg * wg;
        let ks = ws * ws;
        let a = 2.0 * self.ns * ws;
        let b = 2.0 * self.ng * mg * wg;
        // Both K̄ and C̄ are sums of rank-one terms: the car suspension acts on A + ζB,
        // the transformer suspension on A + pB − g.
        let v = Vector3::new(1.0, z, 0.0);
        let w = Vector3::new(1.0, p, -1.0);
        let stiffness = ks * v * v.transpose()
            + kg * w * w.transpose()
            + Matrix3::from_diagonal(&Vector3::new(0.0, wb * wb / 4.0, 0.0));
        let damping = a * v * v.transpose() + b * w * w.transpose();
        SystemMatrices {
            mass: Matrix3::from_diagonal(&Vector3::new(1.0, PI * PI / 8.0 - 1.0, mg)),
            damping,
            stiffness,
            base_stiffness: ks * v,
            base_damping: a * v,
        }
    }
}

/// Bending-mode shape φ at a fraction `x_over_l` of the car length: φ = 1 − (π/2)·sin(π x/L).
pub fn mode_shape(x_over_l: f64) -> f64 {
    1.0 - 0.5 * PI * (PI * x_over_l).sin()
}

/// M̄ q̈ + C̄ q̇ + K̄ q = k̄_b s + c̄_b ṡ, q = (A, B, g): docs/model.md §3.5's equations divided by M.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SystemMatrices {
    pub mass: Matrix3<f64>,
    pub damping: Matrix3<f64>,
    pub stiffness: Matrix3<f64>,
    pub base_stiffness: Vector3<f64>,
    pub base_damping: Vector3<f64>,
}

/// A place on the car where accelerations are read.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind", content = "x_ft")]
pub enum Location {
    /// Car end, x = 0 (the paper's A(0)).
    End,
    /// Car centre, x = L/2 (the paper's A(L/2)).
    Centre,
    /// The transformer mass (the paper's g).
    Transformer,
    /// Any point x (ft from one end) along the car body.
    Point(f64),
}

impl Location {
    /// The paper's three locations, in the order of its tables' columns in this crate.
    pub const PAPER: [Location; 3] = [Location::End, Location::Centre, Location::Transformer];

    pub fn name(self) -> String {
        match self {
            Location::End => "end".into(),
            Location::Centre => "centre".into(),
            Location::Transformer => "transformer".into(),
            Location::Point(x) => format!("x={x}ft"),
        }
    }

    /// Parses `end`, `centre` (or `center`), `transformer` or a distance in ft.
    pub fn parse(s: &str) -> Result<Location, InputError> {
        match s {
            "end" => Ok(Location::End),
            "centre" | "center" | "middle" => Ok(Location::Centre),
            "transformer" => Ok(Location::Transformer),
            _ => s.parse::<f64>().map(Location::Point).map_err(|_| {
                InputError::new(
                    "location",
                    format!(
                        "location must be end, centre, transformer or a distance in ft, got {s:?}"
                    ),
                )
            }),
        }
    }

    /// Checks a [`Location::Point`] lies on the car, 0 ≤ x ≤ L.
    pub fn validate(self, p: &CarParameters) -> Result<(), InputError> {
        match self {
            Location::Point(x) => check_range(
                "location",
                "position along the car x (ft)",
                x,
                0.0,
                true,
                p.length_ft,
            ),
            _ => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn paper_values_and_derived_quantities() {
        let p = CarParameters::PAPER;
        assert!(p.validate().is_ok());
        assert!((p.mass_ratio() - 0.084635).abs() < 1e-6);
        assert!((p.zeta() - 0.29984).abs() < 1e-5);
        let m = p.matrices();
        assert!((m.mass[(1, 1)] - (PI * PI / 8.0 - 1.0)).abs() < 1e-15);
        // K̄ and C̄ are symmetric and match docs/model.md §3.5's K̄12 entry.
        assert_eq!(m.stiffness, m.stiffness.transpose());
        assert_eq!(m.damping, m.damping.transpose());
        let (ws, wg) = (2.0 * PI, 2.0 * PI * 4.65);
        let k12 = p.zeta() * ws * ws + CENTRE_SHAPE * p.mass_ratio() * wg * wg;
        assert!((m.stiffness[(0, 1)] - k12).abs() < 1e-9);
    }

    #[test]
    fn validation_names_the_field_and_range() {
        let p = CarParameters::PAPER;
        let e = p.set(Parameter::Ng, -0.1).unwrap_err();
        assert_eq!(e.field, "ng");
        assert!(e.message.contains("0 ≤ value ≤ 10"), "{e}");
        let e = p.set(Parameter::Truck, 50.0).unwrap_err();
        assert_eq!(e.field, "truck_ft");
        assert!(e.message.contains("42.5"), "{e}");
        assert_eq!(p.set(Parameter::Fg, f64::NAN).unwrap_err().field, "fg");
        assert_eq!(
            p.set(Parameter::CarWeight, 0.0).unwrap_err().field,
            "car_lb"
        );
        assert_eq!(
            Parameter::from_key("tr_lb"),
            Some(Parameter::TransformerWeight)
        );
        assert!(Location::Point(90.0).validate(&p).is_err());
    }
}
