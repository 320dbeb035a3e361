//! The extended car of issue 11: the paper's flexible car body with pitch, structural damping,
//! the transformer (or any underfloor mass) anywhere along the car, bogies on a primary
//! suspension, and one track profile reaching every axle with the delay of its distance behind
//! the leading axle. The paper's 3-DOF car (Mixson & Steiner 1969, [`crate::response`]) is the
//! special case "no delay, massless rigid bogies, n_B = 0, x_g = L/2", and equals it to 1e-12.
//!
//! # The model (units: lb, ft, Hz, s; G = 32.2 ft/s² the paper's g)
//!
//! x runs along the car from the front end (x = 0 leads, x = L is the rear end).
//!
//! * Body: displacement z(x) = z + (x − L/2) θ + φ(x) q_B with the paper's bending shape
//!   φ(x) = 1 − (π/2) sin(πx/L). Mass M = W/G, pitch inertia M r² (r the pitch radius of
//!   gyration, default L/√12, a uniform body), bending modal mass m_B = (π²/8 − 1) M and
//!   stiffness k_B = M ω_B²/4 as in the paper (so the free-free bending frequency is
//!   f_B √((1/4)/(π²/8 − 1)) = 1.034 f_B; it may be entered directly instead), structural
//!   damping c_B = 2 n_B √(k_B m_B). The three shapes 1, x − L/2 and φ are orthogonal over the
//!   uniform body, so the body's mass matrix is diagonal.
//! * Secondary suspension, one per truck at x_t and L − x_t: k_s = M ω_s²/2, c_s = n_s M ω_s
//!   (the paper's f_s and n_s keep their meaning: n_s is the damping per truck relative to
//!   M ω_s, and 2c_s = 2 n_s M ω_s is the paper's total).
//! * Transformer m_g = M W_g/W at x_g (default L/2) on k_g = m_g ω_g², c_g = 2 n_g ω_g m_g,
//!   acting on g − z(x_g). W_g = 0 means no underfloor mass (no coordinate; its "output" is
//!   then the body at x_g).
//! * Bogies (each): m_t = M W_t/W, pitch inertia m_t r_t², two axles at ±a about the bogie
//!   centre (axle spacing 2a); primary per axle k_p = m_t ω_p²/2, c_p = n_p m_t ω_p, acting on
//!   z_t + ξ θ_t − s_k (ξ = ∓a the axle's offset, positive rearward). The secondary acts on
//!   z(x_j) − z_tj. W_t = 0 means a massless bogie on a rigid primary: the truck centre follows
//!   the mean of its axles' inputs, so the secondary acts on z(x_j) − mean_k s_k. Axle spacing
//!   0 means one input per truck (and no bogie pitch coordinate).
//! * Track: one profile reaches axle k delayed by τ_k = (x_k − x_1)/V, its distance behind
//!   the leading axle over the speed V; in the frequency domain s_k = S₀ e^(−iωτ_k). Without a
//!   speed the delay is off (V → ∞, every axle in phase, the paper's input).
//!
//! Every spring and damper is a rank-one term on the full coordinate vector y = (q, s):
//! ½ k (ℓ·y)², so K_f = Σ k ℓ ℓᵀ and C_f = Σ c ℓ ℓᵀ. Partitioned into the free coordinates q
//! and the prescribed axle inputs s,
//!
//! ```text
//! M q̈ + C q̇ + K q = K_in s + C_in ṡ,    K_in = −K_f[q, s],  C_in = −C_f[q, s]
//! Q(ω) = [K − ω² M + iω C]⁻¹ Σ_k (K_in,k + iω C_in,k) e^(−iωτ_k)     (per ft of track, S₀ = 1)
//! ```
//!
//! and the acceleration at a body point in the paper's g per ft of track is
//! H(ω) = −ω² [Q_z + (x − L/2) Q_θ + φ(x) Q_B] / G = Σ_k H_k(ω) e^(−iωτ_k). For random input
//! the output PSD is |H(ω)|² times the input PSD (exact: one profile reaches every axle).
//!
//! Modes: the complex eigenvalues λ of the first-order state matrix
//! A = [0, I; −M⁻¹K, −M⁻¹C] (2n × 2n, nalgebra's real Schur form), each mode's natural
//! frequency |λ|/2π and damping ratio −Re λ/|λ|, and its shape, the null vector of
//! λ²M + λC + K found by inverse iteration.

use crate::car::{
    mode_shape, CarParameters, Location, Parameter, MAX_DAMPING, MAX_FREQUENCY_HZ, MAX_LENGTH_FT,
    MAX_SPEED_MPH, MAX_WEIGHT_LB,
};
use crate::error::{check_range, InputError};
use crate::numeric::{resonance_breaks, sort_by_f64_key};
use crate::units::{FT_S_PER_MPH, GRAVITY_FT_S2, KG_PER_LB, M_PER_FT};
use nalgebra::{DMatrix, DVector, Schur};
use num_complex::Complex64;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Most coordinates the extended car has: body bounce, pitch, bending, transformer, and
/// bounce and pitch of each of two bogies.
pub const MAX_DOF: usize = 8;
/// Couplings smaller than this fraction of √(a_ii a_jj) (in K or C) count as none: the
/// rounding left where the car's symmetry cancels a term exactly (the body's pitch against its
/// bending with the trucks placed symmetrically: 7e-10 against 1.5e7 for the paper's car).
pub const COUPLING_REL: f64 = 1e-13;

/// The damping ratio at or below which a mode counts as undamped: the response at its
/// frequency is unbounded, and so is the mean square of every point it moves.
pub const UNDAMPED_RATIO: f64 = 1e-12;

/// Eigenvalues closer than this fraction of |λ| are one repeated eigenvalue (two identical
/// decoupled bogies give the same λ twice, to rounding): its modes get independent shapes,
/// and the peak search's grid counts it once.
pub const REPEATED_EIGENVALUE_REL: f64 = 1e-8;

/// Most axles (track inputs): two bogies of two axles.
pub const MAX_AXLES: usize = 4;

/// The body's free-free bending frequency over the paper's f_B: with the paper's stiffness
/// M ω_B²/4 over the modal mass (π²/8 − 1) M, f_true = f_B √((1/4)/(π²/8 − 1)) ≈ 1.0343 f_B.
pub fn free_free_bending_ratio() -> f64 {
    (0.25 / (PI * PI / 8.0 - 1.0)).sqrt()
}

/// Every parameter of the extended car, in the paper's US customary units (lb, ft, Hz,
/// ratios). `car` holds the paper's parameters with their meaning unchanged, except that a
/// transformer weight of 0 is allowed here (no underfloor mass).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExtendedCar {
    /// W, W_g, L, x_t, f_s, f_B, f_g, n_g, n_s as in the paper (Fig. 2).
    pub car: CarParameters,
    /// Body pitch radius of gyration r, ft (pitch inertia M r²; default L/√12).
    pub pitch_radius_ft: f64,
    /// Body structural (bending) damping ratio n_B, c_B = 2 n_B √(k_B m_B) (default 0;
    /// typical 0.01–0.02).
    pub nb: f64,
    /// Transformer position x_g from the front end, ft (default L/2).
    pub transformer_x_ft: f64,
    /// Weight of one bogie (truck) W_t, lb; 0 = a massless bogie on a rigid primary.
    pub bogie_weight_lb: f64,
    /// Bogie pitch radius of gyration r_t, ft (pitch inertia m_t r_t²).
    pub bogie_radius_ft: f64,
    /// Axle spacing (bogie wheelbase) 2a, ft; 0 = one input per truck.
    pub axle_spacing_ft: f64,
    /// Primary suspension (bogie bounce on its axles) frequency f_p, Hz: k_p = m_t ω_p²/2 per
    /// axle.
    pub fp_hz: f64,
    /// Primary damping ratio n_p: c_p = n_p m_t ω_p per axle.
    pub np: f64,
    /// Train speed V, mph, for the axles' delays; `None` = delay off (V → ∞, the paper's
    /// in-phase input).
    pub speed_mph: Option<f64>,
    /// The body's measured free-free bending frequency, Hz; when given it replaces the
    /// paper's f_B (`car.fb_hz`): k_B = m_B (2π f)².
    pub fb_free_free_hz: Option<f64>,
}

/// One named, validated scalar field of [`ExtendedCar`] beyond the paper's [`Parameter`]s.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ExtParameter {
    PitchRadius,
    Nb,
    TransformerX,
    BogieWeight,
    BogieRadius,
    AxleSpacing,
    Fp,
    Np,
}

impl ExtParameter {
    pub const ALL: [ExtParameter; 8] = [
        ExtParameter::PitchRadius,
        ExtParameter::Nb,
        ExtParameter::TransformerX,
        ExtParameter::BogieWeight,
        ExtParameter::BogieRadius,
        ExtParameter::AxleSpacing,
        ExtParameter::Fp,
        ExtParameter::Np,
    ];

    /// The short name used in messages (and, later, on the command line and in share links).
    pub fn key(self) -> &'static str {
        match self {
            ExtParameter::PitchRadius => "pitch_radius_ft",
            ExtParameter::Nb => "nb",
            ExtParameter::TransformerX => "transformer_x_ft",
            ExtParameter::BogieWeight => "bogie_lb",
            ExtParameter::BogieRadius => "bogie_radius_ft",
            ExtParameter::AxleSpacing => "axle_spacing_ft",
            ExtParameter::Fp => "fp",
            ExtParameter::Np => "np",
        }
    }

    pub fn from_key(key: &str) -> Option<ExtParameter> {
        ExtParameter::ALL.into_iter().find(|p| p.key() == key)
    }

    /// A readable name with its unit.
    pub fn label(self) -> &'static str {
        match self {
            ExtParameter::PitchRadius => "body pitch radius of gyration r (ft)",
            ExtParameter::Nb => "body bending damping n_B",
            ExtParameter::TransformerX => "transformer position x_g from the front end (ft)",
            ExtParameter::BogieWeight => "bogie weight W_t (lb)",
            ExtParameter::BogieRadius => "bogie pitch radius of gyration r_t (ft)",
            ExtParameter::AxleSpacing => "axle spacing 2a (ft)",
            ExtParameter::Fp => "primary frequency f_p (Hz)",
            ExtParameter::Np => "primary damping n_p",
        }
    }

    pub fn get(self, e: &ExtendedCar) -> f64 {
        match self {
            ExtParameter::PitchRadius => e.pitch_radius_ft,
            ExtParameter::Nb => e.nb,
            ExtParameter::TransformerX => e.transformer_x_ft,
            ExtParameter::BogieWeight => e.bogie_weight_lb,
            ExtParameter::BogieRadius => e.bogie_radius_ft,
            ExtParameter::AxleSpacing => e.axle_spacing_ft,
            ExtParameter::Fp => e.fp_hz,
            ExtParameter::Np => e.np,
        }
    }

    /// A copy of `e` with this parameter set to `value` (not validated).
    pub fn with(self, e: &ExtendedCar, value: f64) -> ExtendedCar {
        let mut q = *e;
        let slot = match self {
            ExtParameter::PitchRadius => &mut q.pitch_radius_ft,
            ExtParameter::Nb => &mut q.nb,
            ExtParameter::TransformerX => &mut q.transformer_x_ft,
            ExtParameter::BogieWeight => &mut q.bogie_weight_lb,
            ExtParameter::BogieRadius => &mut q.bogie_radius_ft,
            ExtParameter::AxleSpacing => &mut q.axle_spacing_ft,
            ExtParameter::Fp => &mut q.fp_hz,
            ExtParameter::Np => &mut q.np,
        };
        *slot = value;
        q
    }
}

/// Key of [`ExtendedCar::speed_mph`] in messages.
pub const SPEED_KEY: &str = "speed";
/// Key of [`ExtendedCar::fb_free_free_hz`] in messages.
pub const FB_FREE_FREE_KEY: &str = "fb_free_free";

impl ExtendedCar {
    /// The paper's car `car` with every extension at its default: r = L/√12, n_B = 0,
    /// x_g = L/2, massless rigid bogies with one input per truck, delay off. (The primary's
    /// f_p, n_p and r_t, unused while W_t = 0, default to the Manchester vehicle 1's.) With
    /// these defaults the extended car is the paper's model.
    pub fn from_paper(car: CarParameters) -> ExtendedCar {
        let m = ManchesterVehicle1::derived();
        ExtendedCar {
            car,
            pitch_radius_ft: car.length_ft / 12f64.sqrt(),
            nb: 0.0,
            transformer_x_ft: 0.5 * car.length_ft,
            bogie_weight_lb: 0.0,
            bogie_radius_ft: m.bogie_radius_ft,
            axle_spacing_ft: 0.0,
            fp_hz: m.fp_hz,
            np: m.np,
            speed_mph: None,
            fb_free_free_hz: None,
        }
    }

    /// Preset: the paper's car (Fig. 2, f_g = 4.65 Hz, n_g = 0.18, n_s = 0.085) as the paper
    /// models it (no delay, no bogie, the transformer at the centre).
    pub fn paper() -> ExtendedCar {
        ExtendedCar::from_paper(CarParameters::PAPER)
    }

    /// Preset: the paper's car with rigid-body pitch (r = L/√12, so f_θ = f_s·(L/2 − x_t)/r
    /// = 1.22 Hz) and the rear truck's input delayed by the truck spacing L − 2x_t = 60 ft over
    /// V, at `speed_mph`.
    pub fn paper_with_pitch_and_delay(speed_mph: f64) -> ExtendedCar {
        ExtendedCar {
            speed_mph: Some(speed_mph),
            ..ExtendedCar::paper()
        }
    }

    /// Preset: the Manchester benchmark vehicle 1 in its 2-D vertical reduction, see
    /// [`ManchesterVehicle1`], at `speed_mph`.
    pub fn manchester_benchmark_1(speed_mph: f64) -> ExtendedCar {
        ManchesterVehicle1::derived().car(speed_mph)
    }

    /// The three presets with their short names, at `speed_mph` where they use one.
    pub fn presets(speed_mph: f64) -> [(&'static str, ExtendedCar); 3] {
        [
            ("paper", ExtendedCar::paper()),
            (
                "paper_pitch_delay",
                ExtendedCar::paper_with_pitch_and_delay(speed_mph),
            ),
            (
                "manchester1",
                ExtendedCar::manchester_benchmark_1(speed_mph),
            ),
        ]
    }

    /// The allowed range of one extended parameter given the others: (low, low inclusive,
    /// high).
    pub fn range(&self, p: ExtParameter) -> (f64, bool, f64) {
        let l = self.car.length_ft;
        match p {
            ExtParameter::PitchRadius => (0.0, false, l),
            ExtParameter::Nb | ExtParameter::Np => (0.0, true, MAX_DAMPING),
            ExtParameter::TransformerX => (0.0, true, l),
            ExtParameter::BogieWeight => (0.0, true, MAX_WEIGHT_LB),
            ExtParameter::BogieRadius => (0.0, true, MAX_LENGTH_FT),
            // The leading axle stays under the car (a ≤ x_t) and the two bogies' axles do not
            // cross (a ≤ L/2 − x_t).
            ExtParameter::AxleSpacing => (
                0.0,
                true,
                (2.0 * self.car.truck_ft).min(l - 2.0 * self.car.truck_ft),
            ),
            ExtParameter::Fp => (0.0, false, MAX_FREQUENCY_HZ),
        }
    }

    /// Every field in range, or the first one that is not, with its key and allowed range.
    pub fn validate(&self) -> Result<(), InputError> {
        let car = &self.car;
        for p in Parameter::ALL {
            let (lo, inclusive, hi) = match p {
                Parameter::TransformerWeight => (0.0, true, MAX_WEIGHT_LB),
                _ => car.range(p),
            };
            check_range(p.key(), p.label(), p.get(car), lo, inclusive, hi)?;
        }
        if car.truck_ft >= 0.5 * car.length_ft {
            return Err(InputError::new(
                Parameter::Truck.key(),
                format!(
                    "{} must be a number with 0 < value < {} (half the car length), got {}",
                    Parameter::Truck.label(),
                    0.5 * car.length_ft,
                    car.truck_ft
                ),
            ));
        }
        for p in ExtParameter::ALL {
            let (lo, inclusive, hi) = self.range(p);
            check_range(p.key(), p.label(), p.get(self), lo, inclusive, hi)?;
        }
        if self.bogie_weight_lb > 0.0 && self.axle_spacing_ft > 0.0 && self.bogie_radius_ft <= 0.0 {
            return Err(InputError::new(
                ExtParameter::BogieRadius.key(),
                format!(
                    "{} must be a number with 0 < value ≤ {MAX_LENGTH_FT} for a bogie with \
                     weight and two axles, got {}",
                    ExtParameter::BogieRadius.label(),
                    self.bogie_radius_ft
                ),
            ));
        }
        if let Some(v) = self.speed_mph {
            check_range(
                SPEED_KEY,
                "train speed V (mph)",
                v,
                0.0,
                false,
                MAX_SPEED_MPH,
            )?;
        }
        if let Some(f) = self.fb_free_free_hz {
            check_range(
                FB_FREE_FREE_KEY,
                "measured free-free bending frequency (Hz)",
                f,
                0.0,
                false,
                MAX_FREQUENCY_HZ,
            )?;
        }
        Ok(())
    }

    /// The body's free-free bending frequency √(k_B/m_B)/2π, Hz: the measured one if given,
    /// else 1.034 f_B.
    pub fn free_free_bending_hz(&self) -> f64 {
        self.fb_free_free_hz
            .unwrap_or(self.car.fb_hz * free_free_bending_ratio())
    }

    /// The paper's parameter f_B that gives the same bending stiffness, Hz.
    pub fn paper_fb_hz(&self) -> f64 {
        self.free_free_bending_hz() / free_free_bending_ratio()
    }

    /// Whether this is the paper's model: no delay, massless rigid bogies, n_B = 0,
    /// x_g = L/2 and a transformer (pitch is then never excited).
    pub fn is_paper_model(&self) -> bool {
        self.speed_mph.is_none()
            && self.bogie_weight_lb == 0.0
            && self.nb == 0.0
            && self.transformer_x_ft == 0.5 * self.car.length_ft
            && self.car.transformer_weight_lb > 0.0
    }

    /// Axle positions x_k from the front end, ft, front to rear.
    pub fn axle_positions_ft(&self) -> Vec<f64> {
        let (l, xt, a) = (
            self.car.length_ft,
            self.car.truck_ft,
            0.5 * self.axle_spacing_ft,
        );
        let mut out = Vec::with_capacity(MAX_AXLES);
        for centre in [xt, l - xt] {
            if a > 0.0 {
                out.extend([centre - a, centre + a]);
            } else {
                out.push(centre);
            }
        }
        out
    }

    /// Delay τ_k = (x_k − x_1)/V of each axle behind the leading one, s (all 0 with the delay
    /// off).
    pub fn axle_delays_s(&self) -> Vec<f64> {
        let x = self.axle_positions_ft();
        match self.speed_mph {
            Some(v) => x
                .iter()
                .map(|xk| (xk - x[0]) / (v * FT_S_PER_MPH))
                .collect(),
            None => vec![0.0; x.len()],
        }
    }

    /// Delay of the rear truck centre behind the front one, (L − 2x_t)/V, s (0 with the delay
    /// off): the geometric filters of bounce and pitch, |cos(ωτ/2)|² and |sin(ωτ/2)|², use it.
    pub fn truck_delay_s(&self) -> f64 {
        self.speed_mph.map_or(0.0, |v| {
            (self.car.length_ft - 2.0 * self.car.truck_ft) / (v * FT_S_PER_MPH)
        })
    }
}

/// The bounce part (1 + e^(−iωτ))/2 of two inputs τ apart: a symmetric car's centre, bending
/// and transformer respond to it as the paper's car to an in-phase input. |.|² = cos²(ωτ/2).
pub fn bounce_input_factor(f_hz: f64, delay_s: f64) -> Complex64 {
    0.5 * (Complex64::new(1.0, 0.0) + Complex64::from_polar(1.0, -2.0 * PI * f_hz * delay_s))
}

/// The pitch part (1 − e^(−iωτ))/2 of two inputs τ apart (front +, rear −). |.|² =
/// sin²(ωτ/2).
pub fn pitch_input_factor(f_hz: f64, delay_s: f64) -> Complex64 {
    0.5 * (Complex64::new(1.0, 0.0) - Complex64::from_polar(1.0, -2.0 * PI * f_hz * delay_s))
}

/// The Manchester benchmark vehicle 1 (a conventional passenger coach), in SI as published,
/// reduced to 2-D vertical (per-side springs and dampers doubled for the model's two sides).
/// Source: S. Iwnicki (ed.), "The Manchester Benchmarks for Rail Vehicle Simulation",
/// Vehicle System Dynamics 30 (1998) 295–313, vehicle 1; the 2-D reduction as in the TTB-2D
/// toolbox (D. Cantero, NTNU, `TrainProp_Manchester_BenchMark.m`). These are the preset's only
/// inputs: [`ManchesterVehicle1::car`] converts them to US units once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ManchesterVehicle1 {
    /// Body mass 32,000 kg (Iwnicki 1998).
    pub body_kg: f64,
    /// Body pitch inertia 1.97·10⁶ kg·m² (Iwnicki 1998).
    pub body_pitch_kg_m2: f64,
    /// Bogie centres 19 m apart (semi-spacing 9.5 m, Iwnicki 1998).
    pub bogie_centres_m: f64,
    /// Body length 25 m: not a benchmark value (the benchmark body is rigid); 3 m overhang
    /// beyond each bogie centre as in TTB-2D's reduction. It places the bending shape.
    pub body_length_m: f64,
    /// Bogie frame mass 2,615 kg (Iwnicki 1998).
    pub bogie_kg: f64,
    /// Bogie pitch inertia 1,476 kg·m² (Iwnicki 1998).
    pub bogie_pitch_kg_m2: f64,
    /// Wheelbase 2.56 m (semi-wheelbase 1.28 m, Iwnicki 1998).
    pub wheelbase_m: f64,
    /// Primary vertical stiffness per axle box 1.2 MN/m (Iwnicki 1998; two per axle in 2-D).
    pub primary_n_m_per_box: f64,
    /// Primary vertical damping per axle box 4 kN·s/m (Iwnicki 1998; two per axle in 2-D).
    pub primary_n_s_m_per_box: f64,
    /// Secondary vertical stiffness per side 430 kN/m (Iwnicki 1998; two per truck in 2-D).
    pub secondary_n_m_per_side: f64,
    /// Secondary vertical damping per side 20 kN·s/m (Iwnicki 1998; two per truck in 2-D).
    pub secondary_n_s_m_per_side: f64,
    /// First vertical bending (free-free) frequency 9.5 Hz: not a benchmark value (its body
    /// is rigid); the issue's choice of 9–10 Hz, typical of a passenger coach body.
    pub bending_free_free_hz: f64,
    /// Structural damping ratio of the bending mode 0.015: not a benchmark value; the issue's
    /// 1–2 %.
    pub bending_damping: f64,
}

/// The Manchester vehicle 1's preset values in the model's parameters (US units, Hz, ratios).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ManchesterDerived {
    pub vehicle: ManchesterVehicle1,
    pub car_weight_lb: f64,
    pub length_ft: f64,
    pub truck_ft: f64,
    pub pitch_radius_ft: f64,
    pub bogie_weight_lb: f64,
    pub bogie_radius_ft: f64,
    pub axle_spacing_ft: f64,
    /// f_s = √(2 k_s/M)/2π with k_s = 2 × 430 kN/m per truck.
    pub fs_hz: f64,
    /// n_s = c_s/(M ω_s) with c_s = 2 × 20 kN·s/m per truck.
    pub ns: f64,
    /// f_p = √(2 k_p/m_t)/2π with k_p = 2 × 1.2 MN/m per axle.
    pub fp_hz: f64,
    /// n_p = c_p/(m_t ω_p) with c_p = 2 × 4 kN·s/m per axle.
    pub np: f64,
}

impl ManchesterVehicle1 {
    /// The published values (see the field docs for the source of each).
    pub const VALUES: ManchesterVehicle1 = ManchesterVehicle1 {
        body_kg: 32_000.0,
        body_pitch_kg_m2: 1.97e6,
        bogie_centres_m: 19.0,
        body_length_m: 25.0,
        bogie_kg: 2_615.0,
        bogie_pitch_kg_m2: 1_476.0,
        wheelbase_m: 2.56,
        primary_n_m_per_box: 1.2e6,
        primary_n_s_m_per_box: 4.0e3,
        secondary_n_m_per_side: 430.0e3,
        secondary_n_s_m_per_side: 20.0e3,
        bending_free_free_hz: 9.5,
        bending_damping: 0.015,
    };

    /// The one place the preset is converted from SI: masses to weights in lb (kg / 0.45359237;
    /// only the ratios W_t/W matter), lengths to ft, springs and dampers to frequencies and
    /// damping ratios in the model's definitions.
    pub fn derived() -> ManchesterDerived {
        let v = ManchesterVehicle1::VALUES;
        let ft = |m: f64| m / M_PER_FT;
        // 2-D model: two sides.
        let ks = 2.0 * v.secondary_n_m_per_side;
        let cs = 2.0 * v.secondary_n_s_m_per_side;
        let kp = 2.0 * v.primary_n_m_per_box;
        let cp = 2.0 * v.primary_n_s_m_per_box;
        let ws = (2.0 * ks / v.body_kg).sqrt();
        let wp = (2.0 * kp / v.bogie_kg).sqrt();
        ManchesterDerived {
            vehicle: v,
            car_weight_lb: v.body_kg / KG_PER_LB,
            length_ft: ft(v.body_length_m),
            truck_ft: ft(0.5 * (v.body_length_m - v.bogie_centres_m)),
            pitch_radius_ft: ft((v.body_pitch_kg_m2 / v.body_kg).sqrt()),
            bogie_weight_lb: v.bogie_kg / KG_PER_LB,
            bogie_radius_ft: ft((v.bogie_pitch_kg_m2 / v.bogie_kg).sqrt()),
            axle_spacing_ft: ft(v.wheelbase_m),
            fs_hz: ws / (2.0 * PI),
            ns: cs / (v.body_kg * ws),
            fp_hz: wp / (2.0 * PI),
            np: cp / (v.bogie_kg * wp),
        }
    }
}

impl ManchesterDerived {
    /// The extended car: no underfloor mass (W_g = 0; f_g and n_g keep the paper's values,
    /// unused), the bending mode entered as its free-free frequency.
    pub fn car(&self, speed_mph: f64) -> ExtendedCar {
        let v = &self.vehicle;
        ExtendedCar {
            car: CarParameters {
                car_weight_lb: self.car_weight_lb,
                transformer_weight_lb: 0.0,
                length_ft: self.length_ft,
                truck_ft: self.truck_ft,
                fs_hz: self.fs_hz,
                fb_hz: v.bending_free_free_hz / free_free_bending_ratio(),
                fg_hz: CarParameters::PAPER.fg_hz,
                ng: CarParameters::PAPER.ng,
                ns: self.ns,
            },
            pitch_radius_ft: self.pitch_radius_ft,
            nb: v.bending_damping,
            transformer_x_ft: 0.5 * self.length_ft,
            bogie_weight_lb: self.bogie_weight_lb,
            bogie_radius_ft: self.bogie_radius_ft,
            axle_spacing_ft: self.axle_spacing_ft,
            fp_hz: self.fp_hz,
            np: self.np,
            speed_mph: Some(speed_mph),
            fb_free_free_hz: Some(v.bending_free_free_hz),
        }
    }
}

/// A generalised coordinate of the extended car.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind", content = "bogie")]
pub enum Dof {
    /// Body bounce z at the centre, ft.
    BodyBounce,
    /// Body pitch θ, rad (positive: the rear end up, z(x) = z + (x − L/2)θ).
    BodyPitch,
    /// Bending amplitude q_B, ft (shape φ(x) = 1 − (π/2) sin(πx/L)).
    Bending,
    /// Transformer displacement g, ft.
    Transformer,
    /// Bounce of bogie 0 (front) or 1 (rear), ft.
    BogieBounce(usize),
    /// Pitch of bogie 0 (front) or 1 (rear), rad (positive: its rear axle up).
    BogiePitch(usize),
}

impl Dof {
    pub fn name(self) -> String {
        match self {
            Dof::BodyBounce => "body bounce".into(),
            Dof::BodyPitch => "body pitch".into(),
            Dof::Bending => "body bending".into(),
            Dof::Transformer => "transformer".into(),
            Dof::BogieBounce(j) => format!("{} bogie bounce", ["front", "rear"][j.min(1)]),
            Dof::BogiePitch(j) => format!("{} bogie pitch", ["front", "rear"][j.min(1)]),
        }
    }
}

/// Where the extended car's accelerations are read.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind", content = "x_ft")]
pub enum ResponsePoint {
    /// The front end of the body, x = 0 (it leads).
    FrontEnd,
    /// The body centre, x = L/2.
    Centre,
    /// The rear end of the body, x = L.
    RearEnd,
    /// The transformer mass (the body at x_g when there is none).
    Transformer,
    /// The body at x ft from the front end.
    Body(f64),
}

impl ResponsePoint {
    /// The four outputs of `railcar tf --model extended`, in its column order.
    pub const MAIN: [ResponsePoint; 4] = [
        ResponsePoint::FrontEnd,
        ResponsePoint::Centre,
        ResponsePoint::RearEnd,
        ResponsePoint::Transformer,
    ];

    pub fn name(self) -> String {
        match self {
            ResponsePoint::FrontEnd => "front_end".into(),
            ResponsePoint::Centre => "centre".into(),
            ResponsePoint::RearEnd => "rear_end".into(),
            ResponsePoint::Transformer => "transformer".into(),
            ResponsePoint::Body(x) => format!("x={x}ft"),
        }
    }
}

impl From<Location> for ResponsePoint {
    /// The paper's locations: its car end is the front end (x = 0).
    fn from(l: Location) -> Self {
        match l {
            Location::End => ResponsePoint::FrontEnd,
            Location::Centre => ResponsePoint::Centre,
            Location::Transformer => ResponsePoint::Transformer,
            Location::Point(x) => ResponsePoint::Body(x),
        }
    }
}

/// The assembled matrices, in slugs (lb·s²/ft), lb/ft and lb·s/ft.
#[derive(Clone, Debug, PartialEq)]
pub struct ExtendedMatrices {
    /// The coordinates q, in order.
    pub dofs: Vec<Dof>,
    /// M (diagonal).
    pub mass: DMatrix<f64>,
    pub damping: DMatrix<f64>,
    pub stiffness: DMatrix<f64>,
    /// K_in (n × axles): the force on q per unit displacement of each axle's input.
    pub input_stiffness: DMatrix<f64>,
    /// C_in (n × axles): the force on q per unit velocity of each axle's input.
    pub input_damping: DMatrix<f64>,
    /// K_f[s, s] (axles × axles): with K_f[s, q] = −K_inᵀ, the force the track exerts.
    pub ground_stiffness: DMatrix<f64>,
    pub ground_damping: DMatrix<f64>,
    /// x_k of each axle from the front end, ft.
    pub axle_x_ft: Vec<f64>,
    /// τ_k of each axle, s.
    pub delays_s: Vec<f64>,
}

/// Complex displacement amplitudes of the coordinates per ft of track (the first `n` used).
pub type ExtAmplitudes = [Complex64; MAX_DOF];

const ZERO: Complex64 = Complex64::new(0.0, 0.0);

/// The extended car prepared for evaluation at many frequencies: fixed-size storage, one
/// complex LU of n ≤ 8 per frequency, no allocation.
#[derive(Clone, Debug)]
pub struct ExtendedResponse {
    n: usize,
    n_axles: usize,
    dofs: [Dof; MAX_DOF],
    // The packed matrices are read in place by the figures' fast evaluator
    // (`study::fast::PointEvaluator`), which copies them per sweep value.
    pub(crate) mass: [f64; MAX_DOF],
    pub(crate) stiffness: [[f64; MAX_DOF]; MAX_DOF],
    pub(crate) damping: [[f64; MAX_DOF]; MAX_DOF],
    /// Column k: K_in and C_in of axle k.
    pub(crate) input_stiffness: [[f64; MAX_DOF]; MAX_AXLES],
    pub(crate) input_damping: [[f64; MAX_DOF]; MAX_AXLES],
    ground_stiffness: [[f64; MAX_AXLES]; MAX_AXLES],
    ground_damping: [[f64; MAX_AXLES]; MAX_AXLES],
    pub(crate) delays_s: [f64; MAX_AXLES],
    axle_x_ft: [f64; MAX_AXLES],
    transformer: Option<usize>,
    length_ft: f64,
    transformer_x_ft: f64,
}

/// A mode of the extended car, from one complex eigenvalue λ of the state matrix (the first
/// of a conjugate pair, Im λ > 0, or a real root of an overdamped motion).
#[derive(Clone, Debug, PartialEq)]
pub struct ExtMode {
    /// λ, 1/s.
    pub eigenvalue: Complex64,
    /// Natural frequency |λ|/2π, Hz (for a real root: its decay rate over 2π).
    pub f_hz: f64,
    /// Damped frequency Im λ / 2π, Hz.
    pub damped_f_hz: f64,
    /// Damping ratio −Re λ / |λ| (1 for a real root).
    pub damping_ratio: f64,
    /// False for a real root (no oscillation).
    pub oscillatory: bool,
    /// Shape: the null vector of λ²M + λC + K over the coordinates, scaled so that its
    /// largest component is 1.
    pub shape: Vec<Complex64>,
}

impl ExtendedResponse {
    /// Assembles the car after validating it.
    pub fn new(car: &ExtendedCar) -> Result<ExtendedResponse, InputError> {
        car.validate()?;
        Ok(ExtendedResponse::assemble(car))
    }

    fn assemble(e: &ExtendedCar) -> ExtendedResponse {
        let p = &e.car;
        let l = p.length_ft;
        let m_body = p.car_weight_lb / GRAVITY_FT_S2;
        let ws = 2.0 * PI * p.fs_hz;
        let wg = 2.0 * PI * p.fg_hz;
        let wp = 2.0 * PI * e.fp_hz;
        let mb = (PI * PI / 8.0 - 1.0) * m_body;
        let kb = match e.fb_free_free_hz {
            Some(f) => mb * (2.0 * PI * f).powi(2),
            None => m_body * (2.0 * PI * p.fb_hz).powi(2) / 4.0,
        };
        let cb = 2.0 * e.nb * (kb * mb).sqrt();
        let ks = m_body * ws * ws / 2.0;
        let cs = p.ns * m_body * ws;

        // Coordinates.
        let mut dofs = [Dof::BodyBounce; MAX_DOF];
        let mut mass = [0.0; MAX_DOF];
        let mut n = 0;
        let mut push = |d: Dof, m: f64| {
            dofs[n] = d;
            mass[n] = m;
            n += 1;
            n - 1
        };
        push(Dof::BodyBounce, m_body);
        push(Dof::BodyPitch, m_body * e.pitch_radius_ft.powi(2));
        push(Dof::Bending, mb);
        let mg = m_body * p.transformer_weight_lb / p.car_weight_lb;
        let transformer = (p.transformer_weight_lb > 0.0).then(|| push(Dof::Transformer, mg));
        let a = 0.5 * e.axle_spacing_ft;
        let mt = m_body * e.bogie_weight_lb / p.car_weight_lb;
        let mut bogies: [Option<(usize, Option<usize>)>; 2] = [None; 2];
        if e.bogie_weight_lb > 0.0 {
            for (j, slot) in bogies.iter_mut().enumerate() {
                let bounce = push(Dof::BogieBounce(j), mt);
                let pitch =
                    (a > 0.0).then(|| push(Dof::BogiePitch(j), mt * e.bogie_radius_ft.powi(2)));
                *slot = Some((bounce, pitch));
            }
        }
        let axle_x = e.axle_positions_ft();
        let delays = e.axle_delays_s();
        let na = axle_x.len();

        // Rank-one elements on y = (q, s): (stiffness, damping, link vector).
        const NY: usize = MAX_DOF + MAX_AXLES;
        let mut kf = [[0.0; NY]; NY];
        let mut cf = [[0.0; NY]; NY];
        let mut add = |k: f64, c: f64, link: &[f64; NY]| {
            // An element links a few coordinates: only their rows and columns change.
            for i in (0..NY).filter(|&i| link[i] != 0.0) {
                for j in (0..NY).filter(|&j| link[j] != 0.0) {
                    let ll = link[i] * link[j];
                    kf[i][j] += k * ll;
                    cf[i][j] += c * ll;
                }
            }
        };
        let body = |x: f64, link: &mut [f64; NY], sign: f64| {
            link[0] += sign;
            link[1] += sign * (x - 0.5 * l);
            link[2] += sign * mode_shape(x / l);
        };
        let s_index = |k: usize| MAX_DOF + k;
        // Bending elasticity and structural damping act on q_B alone.
        let mut bend = [0.0; NY];
        bend[2] = 1.0;
        add(kb, cb, &bend);
        if let Some(ig) = transformer {
            let kg = mg * wg * wg;
            let cg = 2.0 * p.ng * wg * mg;
            let mut link = [0.0; NY];
            link[ig] = 1.0;
            body(e.transformer_x_ft, &mut link, -1.0);
            add(kg, cg, &link);
        }
        let per_truck = na / 2;
        let centres = [p.truck_ft, l - p.truck_ft];
        let kp = mt * wp * wp / 2.0;
        let cp = e.np * mt * wp;
        for (j, &xc) in centres.iter().enumerate() {
            let axles = j * per_truck..(j + 1) * per_truck;
            let mut link = [0.0; NY];
            body(xc, &mut link, 1.0);
            match bogies[j] {
                None => {
                    // Massless rigid bogie: the truck centre is the mean of its axles' inputs.
                    for k in axles {
                        link[s_index(k)] = -1.0 / per_truck as f64;
                    }
                    add(ks, cs, &link);
                }
                Some((bounce, pitch)) => {
                    link[bounce] = -1.0;
                    add(ks, cs, &link);
                    for k in axles {
                        let mut primary = [0.0; NY];
                        primary[bounce] = 1.0;
                        if let Some(ip) = pitch {
                            primary[ip] = axle_x[k] - xc;
                        }
                        primary[s_index(k)] = -1.0;
                        add(kp, cp, &primary);
                    }
                }
            }
        }

        let mut r = ExtendedResponse {
            n,
            n_axles: na,
            dofs,
            mass,
            stiffness: [[0.0; MAX_DOF]; MAX_DOF],
            damping: [[0.0; MAX_DOF]; MAX_DOF],
            input_stiffness: [[0.0; MAX_DOF]; MAX_AXLES],
            input_damping: [[0.0; MAX_DOF]; MAX_AXLES],
            ground_stiffness: [[0.0; MAX_AXLES]; MAX_AXLES],
            ground_damping: [[0.0; MAX_AXLES]; MAX_AXLES],
            delays_s: [0.0; MAX_AXLES],
            axle_x_ft: [0.0; MAX_AXLES],
            transformer,
            length_ft: l,
            transformer_x_ft: e.transformer_x_ft,
        };
        for i in 0..n {
            for j in 0..n {
                r.stiffness[i][j] = kf[i][j];
                r.damping[i][j] = cf[i][j];
            }
        }
        for k in 0..na {
            for i in 0..n {
                r.input_stiffness[k][i] = -kf[i][s_index(k)];
                r.input_damping[k][i] = -cf[i][s_index(k)];
            }
            for m in 0..na {
                r.ground_stiffness[k][m] = kf[s_index(k)][s_index(m)];
                r.ground_damping[k][m] = cf[s_index(k)][s_index(m)];
            }
            r.delays_s[k] = delays[k];
            r.axle_x_ft[k] = axle_x[k];
        }
        r
    }

    /// Number of coordinates n.
    pub fn dof_count(&self) -> usize {
        self.n
    }

    /// The coordinates, in order.
    pub fn dofs(&self) -> &[Dof] {
        &self.dofs[..self.n]
    }

    /// Index of a coordinate, if the car has it.
    pub fn dof_index(&self, d: Dof) -> Option<usize> {
        self.dofs().iter().position(|&x| x == d)
    }

    /// Number of axles (track inputs).
    pub fn axle_count(&self) -> usize {
        self.n_axles
    }

    /// τ_k of each axle, s.
    pub fn delays_s(&self) -> &[f64] {
        &self.delays_s[..self.n_axles]
    }

    /// The assembled matrices (for inspection and tests; the solves use packed storage).
    pub fn matrices(&self) -> ExtendedMatrices {
        let (n, na) = (self.n, self.n_axles);
        ExtendedMatrices {
            dofs: self.dofs().to_vec(),
            mass: DMatrix::from_fn(n, n, |i, j| if i == j { self.mass[i] } else { 0.0 }),
            damping: DMatrix::from_fn(n, n, |i, j| self.damping[i][j]),
            stiffness: DMatrix::from_fn(n, n, |i, j| self.stiffness[i][j]),
            input_stiffness: DMatrix::from_fn(n, na, |i, k| self.input_stiffness[k][i]),
            input_damping: DMatrix::from_fn(n, na, |i, k| self.input_damping[k][i]),
            ground_stiffness: DMatrix::from_fn(na, na, |k, m| self.ground_stiffness[k][m]),
            ground_damping: DMatrix::from_fn(na, na, |k, m| self.ground_damping[k][m]),
            axle_x_ft: self.axle_x_ft[..na].to_vec(),
            delays_s: self.delays_s().to_vec(),
        }
    }

    /// The dynamic stiffness D(ω) = K − ω² M + iω C in packed storage.
    fn dynamic_stiffness(&self, w: f64) -> [[Complex64; MAX_DOF]; MAX_DOF] {
        let mut d = [[ZERO; MAX_DOF]; MAX_DOF];
        for (i, row) in d.iter_mut().enumerate().take(self.n) {
            for (j, v) in row.iter_mut().enumerate().take(self.n) {
                *v = Complex64::new(self.stiffness[i][j], w * self.damping[i][j]);
            }
            row[i].re -= w * w * self.mass[i];
        }
        d
    }

    /// The force per ft of track on the coordinates from axle k alone, K_in,k + iω C_in,k.
    fn axle_force(&self, w: f64, k: usize) -> [Complex64; MAX_DOF] {
        let mut f = [ZERO; MAX_DOF];
        for (i, v) in f.iter_mut().enumerate().take(self.n) {
            *v = Complex64::new(self.input_stiffness[k][i], w * self.input_damping[k][i]);
        }
        f
    }

    /// The excitation Σ_k (K_in,k + iω C_in,k) e^(−iωτ_k) per ft of track at `f_hz`.
    pub fn excitation(&self, f_hz: f64) -> DVector<Complex64> {
        let f = self.delayed_force(2.0 * PI * f_hz);
        DVector::from_fn(self.n, |i, _| f[i])
    }

    fn delayed_force(&self, w: f64) -> [Complex64; MAX_DOF] {
        let mut f = [ZERO; MAX_DOF];
        for k in 0..self.n_axles {
            let phase = Complex64::from_polar(1.0, -w * self.delays_s[k]);
            let fk = self.axle_force(w, k);
            for i in 0..self.n {
                f[i] += fk[i] * phase;
            }
        }
        f
    }

    /// Q(ω) = D(ω)⁻¹ Σ_k (K_in,k + iω C_in,k) e^(−iωτ_k): the coordinates' complex
    /// displacements per ft of track at `f_hz` (infinite at an undamped resonance).
    pub fn amplitudes(&self, f_hz: f64) -> ExtAmplitudes {
        let w = 2.0 * PI * f_hz;
        let mut d = self.dynamic_stiffness(w);
        let mut rhs = [self.delayed_force(w)];
        if !solve_in_place(&mut d, &mut rhs, self.n) {
            return [Complex64::new(f64::INFINITY, 0.0); MAX_DOF];
        }
        rhs[0]
    }

    /// The coordinates' responses to each axle's input alone, without its delay (H_k as
    /// displacements), from one factorisation.
    pub fn axle_amplitudes(&self, f_hz: f64) -> [ExtAmplitudes; MAX_AXLES] {
        let w = 2.0 * PI * f_hz;
        let mut d = self.dynamic_stiffness(w);
        let mut rhs = [[ZERO; MAX_DOF]; MAX_AXLES];
        for (k, r) in rhs.iter_mut().enumerate().take(self.n_axles) {
            *r = self.axle_force(w, k);
        }
        if !solve_in_place(&mut d, &mut rhs[..self.n_axles], self.n) {
            return [[Complex64::new(f64::INFINITY, 0.0); MAX_DOF]; MAX_AXLES];
        }
        rhs
    }

    /// The complex displacement of a point from coordinate amplitudes `q`.
    pub fn displacement(&self, q: &[Complex64], point: ResponsePoint) -> Complex64 {
        let l = self.length_ft;
        let body = |x: f64| q[0] + (x - 0.5 * l) * q[1] + mode_shape(x / l) * q[2];
        match point {
            ResponsePoint::FrontEnd => body(0.0),
            ResponsePoint::Centre => body(0.5 * l),
            ResponsePoint::RearEnd => body(l),
            ResponsePoint::Body(x) => body(x),
            ResponsePoint::Transformer => match self.transformer {
                Some(i) => q[i],
                None => body(self.transformer_x_ft),
            },
        }
    }

    /// The complex acceleration H(ω) = −ω² X / G at `point`, in g per ft of track, at `f_hz`.
    pub fn acceleration(&self, f_hz: f64, point: ResponsePoint) -> Complex64 {
        let q = self.amplitudes(f_hz);
        acceleration_g(f_hz, self.displacement(&q, point))
    }

    /// The complex accelerations at `points` into `out`, from one solve.
    pub fn accelerations(&self, f_hz: f64, points: &[ResponsePoint], out: &mut [Complex64]) {
        let q = self.amplitudes(f_hz);
        for (o, &p) in out.iter_mut().zip(points) {
            *o = acceleration_g(f_hz, self.displacement(&q, p));
        }
    }

    /// |H(ω)| at `point`, g per ft of track: the transfer function for sine input at the car's
    /// speed.
    pub fn transfer_function(&self, f_hz: f64, point: ResponsePoint) -> f64 {
        self.acceleration(f_hz, point).norm()
    }

    /// |H| at the front end, centre, rear end and transformer ([`ResponsePoint::MAIN`]) from
    /// one solve.
    pub fn transfer_functions4(&self, f_hz: f64) -> [f64; 4] {
        let q = self.amplitudes(f_hz);
        ResponsePoint::MAIN.map(|p| acceleration_g(f_hz, self.displacement(&q, p)).norm())
    }

    /// The output PSD |Σ_k H_k e^(−iωτ_k)|² φ(f), g²/Hz, for an input displacement PSD φ(f)
    /// in ft²/Hz at `f_hz` (exact for one profile reaching every axle).
    pub fn output_psd(&self, f_hz: f64, point: ResponsePoint, input_psd_ft2_per_hz: f64) -> f64 {
        self.acceleration(f_hz, point).norm_sqr() * input_psd_ft2_per_hz
    }

    /// The accelerations H_k(ω) at `point` from each axle's input alone, without its delay, g
    /// per ft: H(ω) = Σ_k H_k(ω) e^(−iωτ_k).
    pub fn axle_accelerations(&self, f_hz: f64, point: ResponsePoint) -> [Complex64; MAX_AXLES] {
        let q = self.axle_amplitudes(f_hz);
        let mut out = [ZERO; MAX_AXLES];
        for k in 0..self.n_axles {
            out[k] = acceleration_g(f_hz, self.displacement(&q[k], point));
        }
        out
    }

    /// The first-order state matrix A = [0, I; −M⁻¹K, −M⁻¹C] (2n × 2n) of x = (q, q̇).
    pub fn state_matrix(&self) -> DMatrix<f64> {
        self.group_state_matrix(&(0..self.n).collect::<Vec<_>>())
    }

    /// The state matrix of the coordinates `g` alone (2|g| × 2|g|), as [`Self::state_matrix`].
    fn group_state_matrix(&self, g: &[usize]) -> DMatrix<f64> {
        let n = g.len();
        DMatrix::from_fn(2 * n, 2 * n, |i, j| {
            if i < n {
                if j == i + n {
                    1.0
                } else {
                    0.0
                }
            } else {
                let r = g[i - n];
                if j < n {
                    -self.stiffness[r][g[j]] / self.mass[r]
                } else {
                    -self.damping[r][g[j - n]] / self.mass[r]
                }
            }
        })
    }

    /// Every eigenvalue of the state matrix (2n, in conjugate pairs or real), 1/s, from
    /// nalgebra's real Schur decomposition of each uncoupled group's own state matrix
    /// ([`Self::coupled_groups`]: the state matrix is block diagonal in them, so its
    /// eigenvalues are theirs, at a fraction of the cost); `None` if one does not converge.
    pub fn eigenvalues(&self) -> Option<Vec<Complex64>> {
        self.eigenvalues_of(false)
    }

    /// [`Self::eigenvalues`]; with `fixed_size` the 3-coordinate groups (the commonest: a
    /// symmetric car's bounce, bending and transformer) are decomposed on a fixed-size 6 × 6
    /// matrix, without the heap and the dynamic strides: the same operations, so the same
    /// eigenvalues, at three quarters of the cost. Only the figures' sweeps ask for it (through
    /// [`Self::sweep_modes`]), so that the page's module, which draws the modes, does not carry
    /// a second copy of the decomposition.
    fn eigenvalues_of(&self, fixed_size: bool) -> Option<Vec<Complex64>> {
        let mut out = Vec::with_capacity(2 * self.n);
        for g in self.coupled_groups() {
            let a = self.group_state_matrix(&g);
            if fixed_size && g.len() == 3 {
                let a6 = nalgebra::SMatrix::<f64, 6, 6>::from_fn(|i, j| a[(i, j)]);
                let schur = Schur::try_new(a6, f64::EPSILON, 10_000)?;
                out.extend(schur.complex_eigenvalues().iter().copied());
            } else {
                let schur = Schur::try_new(a, f64::EPSILON, 10_000)?;
                out.extend(schur.complex_eigenvalues().iter().copied());
            }
        }
        Some(out)
    }

    /// The groups of coordinates coupled (directly or through others) by K or C (M is
    /// diagonal), each ascending, in order of their first coordinate: a coupling smaller than
    /// [`COUPLING_REL`] of √(a_ii a_jj) counts as none.
    pub fn coupled_groups(&self) -> Vec<Vec<usize>> {
        let n = self.n;
        let mut group: Vec<usize> = (0..n).collect();
        let couples = |a: &[[f64; MAX_DOF]; MAX_DOF], i: usize, j: usize| {
            a[i][j].abs().max(a[j][i].abs()) > COUPLING_REL * (a[i][i] * a[j][j]).abs().sqrt()
        };
        // Merge until nothing changes (n ≤ 8: a few passes).
        let mut changed = true;
        while changed {
            changed = false;
            for i in 0..n {
                for j in 0..n {
                    if i != j
                        && group[i] != group[j]
                        && (couples(&self.stiffness, i, j) || couples(&self.damping, i, j))
                    {
                        let (keep, drop) = (group[i].min(group[j]), group[i].max(group[j]));
                        for g in group.iter_mut().filter(|g| **g == drop) {
                            *g = keep;
                        }
                        changed = true;
                    }
                }
            }
        }
        let mut out: Vec<Vec<usize>> = Vec::new();
        for i in 0..n {
            match out.iter_mut().find(|c| group[c[0]] == group[i]) {
                Some(c) => c.push(i),
                None => out.push(vec![i]),
            }
        }
        out
    }

    /// Every mode, ascending in natural frequency: one per conjugate pair of eigenvalues
    /// (Im λ > 0) and one per real root, each with its frequency, damping ratio and shape.
    /// A repeated eigenvalue (two identical decoupled bogies) gets independent shapes.
    /// Empty if the eigenvalues do not converge.
    pub fn modes(&self) -> Vec<ExtMode> {
        self.modes_shaped(true)
    }

    /// [`Self::modes`] with the shapes of the undamped modes only (damping ratio at most
    /// [`UNDAMPED_RATIO`], whose shapes decide which points an unbounded resonance moves);
    /// the others' `shape` is empty. For the figures' sweeps, which read the modes' frequencies
    /// and damping (the quadrature's breaks, the peak grid) of every car: the shapes' inverse
    /// iteration was a third of the modes' cost.
    pub fn sweep_modes(&self) -> Vec<ExtMode> {
        self.modes_shaped(false)
    }

    fn modes_shaped(&self, every_shape: bool) -> Vec<ExtMode> {
        let Some(lambdas) = self.eigenvalues_of(!every_shape) else {
            return Vec::new();
        };
        let mut out: Vec<ExtMode> = Vec::with_capacity(self.n * 2);
        for lam in lambdas {
            let size = lam.norm();
            let real = lam.im.abs() <= 1e-9 * size;
            if !real && lam.im < 0.0 {
                continue;
            }
            let lam = if real {
                Complex64::new(lam.re, 0.0)
            } else {
                lam
            };
            // Shapes already found for (nearly) the same eigenvalue, to stay independent of.
            let earlier: Vec<&[Complex64]> = out
                .iter()
                .filter(|m| (m.eigenvalue - lam).norm() <= REPEATED_EIGENVALUE_REL * size)
                .map(|m| m.shape.as_slice())
                .collect();
            let damping_ratio = if real {
                1.0
            } else if size > 0.0 {
                -lam.re / size
            } else {
                0.0
            };
            let shape = if every_shape || damping_ratio <= UNDAMPED_RATIO {
                self.mode_shape_at(lam, &earlier)
            } else {
                Vec::new()
            };
            out.push(ExtMode {
                eigenvalue: lam,
                f_hz: size / (2.0 * PI),
                damped_f_hz: lam.im / (2.0 * PI),
                damping_ratio,
                oscillatory: !real,
                shape,
            });
        }
        sort_by_f64_key(&mut out, |m| m.f_hz);
        out
    }

    /// The null vector of λ²M + λC + K by inverse iteration from a generic start, kept
    /// orthogonal to the `earlier` shapes of the same eigenvalue, scaled so that its largest
    /// component is 1.
    fn mode_shape_at(&self, lam: Complex64, earlier: &[&[Complex64]]) -> Vec<Complex64> {
        let n = self.n;
        let mut d = [[ZERO; MAX_DOF]; MAX_DOF];
        let mut scale = 0.0f64;
        for (i, row) in d.iter_mut().enumerate().take(n) {
            for (j, x) in row.iter_mut().enumerate().take(n) {
                let m = if i == j { self.mass[i] } else { 0.0 };
                *x = lam * lam * m + lam * self.damping[i][j] + self.stiffness[i][j];
                scale = scale.max(x.norm());
            }
        }
        let mut v = [ZERO; MAX_DOF];
        for (i, x) in v.iter_mut().enumerate().take(n) {
            *x = Complex64::new(1.0 + 0.1 * i as f64, 0.05 * (i * i) as f64);
        }
        let project_out = |v: &mut [Complex64; MAX_DOF]| {
            for e in earlier {
                let ee: f64 = e.iter().map(|x| x.norm_sqr()).sum();
                let c: Complex64 = e.iter().zip(v.iter()).map(|(a, b)| a.conj() * b).sum();
                for (x, a) in v.iter_mut().zip(e.iter()) {
                    *x -= c / ee * a;
                }
            }
        };
        project_out(&mut v);
        let lu = factor_in_place(&mut d, n, scale * 1e-14);
        for _ in 0..3 {
            lu_solve(&d, &lu, &mut v, n);
            project_out(&mut v);
            let big = v[..n]
                .iter()
                .copied()
                .max_by(|a, b| a.norm().total_cmp(&b.norm()))
                .unwrap_or(ZERO);
            if big == ZERO || !big.norm().is_finite() {
                break;
            }
            for x in v.iter_mut().take(n) {
                *x /= big;
            }
        }
        v[..n].to_vec()
    }

    /// The body's complex deflection at x ft from the front end in a mode (for drawing it).
    pub fn mode_deflection(&self, mode: &ExtMode, x_ft: f64) -> Complex64 {
        self.displacement(&mode.shape, ResponsePoint::Body(x_ft))
    }

    /// Frequencies at which to split a quadrature of a response spectrum over [lo, hi] Hz:
    /// the band's ends and f_k (1 ± 3ζ_k) around every oscillatory mode ([`resonance_breaks`]).
    pub fn quadrature_breaks(&self, lo_hz: f64, hi_hz: f64) -> Vec<f64> {
        resonance_breaks(
            self.modes()
                .iter()
                .filter(|m| m.oscillatory)
                .map(|m| (m.f_hz, m.damping_ratio)),
            lo_hz,
            hi_hz,
        )
    }
}

/// −ω² X / G: the acceleration in the paper's g of a displacement amplitude X (ft) at `f_hz`.
pub fn acceleration_g(f_hz: f64, displacement: Complex64) -> Complex64 {
    let w = 2.0 * PI * f_hz;
    -displacement * (w * w / GRAVITY_FT_S2)
}

/// Row permutation of an in-place LU factorisation.
type Pivots = [usize; MAX_DOF];

/// LU with partial pivoting of the leading n × n block of `a`, in place; pivots smaller than
/// `tiny` are replaced by `tiny` (inverse iteration on a singular matrix).
fn factor_in_place(a: &mut [[Complex64; MAX_DOF]; MAX_DOF], n: usize, tiny: f64) -> Pivots {
    let mut piv = [0; MAX_DOF];
    for col in 0..n {
        let mut best = col;
        for r in col + 1..n {
            if a[r][col].norm_sqr() > a[best][col].norm_sqr() {
                best = r;
            }
        }
        piv[col] = best;
        a.swap(col, best);
        if a[col][col].norm() < tiny {
            a[col][col] = Complex64::new(tiny.max(f64::MIN_POSITIVE), 0.0);
        }
        let inv = a[col][col].inv();
        let (top, below) = a.split_at_mut(col + 1);
        let pivot_row = &top[col];
        for row in below.iter_mut().take(n - col - 1) {
            let factor = row[col] * inv;
            row[col] = factor;
            if factor != ZERO {
                for (x, &v) in row[col + 1..n].iter_mut().zip(&pivot_row[col + 1..n]) {
                    *x -= factor * v;
                }
            }
        }
    }
    piv
}

/// Solves with a factorisation of [`factor_in_place`], `b` overwritten by x.
fn lu_solve(
    a: &[[Complex64; MAX_DOF]; MAX_DOF],
    piv: &Pivots,
    b: &mut [Complex64; MAX_DOF],
    n: usize,
) {
    for (col, &p) in piv.iter().enumerate().take(n) {
        b.swap(col, p);
    }
    for r in 0..n {
        let mut s = b[r];
        for c in 0..r {
            s -= a[r][c] * b[c];
        }
        b[r] = s;
    }
    for r in (0..n).rev() {
        let mut s = b[r];
        for c in r + 1..n {
            s -= a[r][c] * b[c];
        }
        b[r] = s / a[r][r];
    }
}

/// Solves D x = b for every right-hand side in `rhs` (overwritten by x); false if D is exactly
/// singular (an undamped resonance).
fn solve_in_place(
    d: &mut [[Complex64; MAX_DOF]; MAX_DOF],
    rhs: &mut [[Complex64; MAX_DOF]],
    n: usize,
) -> bool {
    let piv = factor_in_place(d, n, 0.0);
    if (0..n).any(|i| d[i][i] == ZERO || !d[i][i].norm().is_finite()) {
        return false;
    }
    for b in rhs.iter_mut() {
        lu_solve(d, &piv, b, n);
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn lu_solves_a_small_complex_system() {
        let mut a = [[ZERO; MAX_DOF]; MAX_DOF];
        let vals = [[2.0, 1.0, 0.5], [1.0, 0.0, 3.0], [0.5, 3.0, 1.0]];
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] = Complex64::new(vals[i][j], 0.1 * (i + j) as f64);
            }
        }
        let x = [
            Complex64::new(1.0, -1.0),
            Complex64::new(0.5, 2.0),
            Complex64::new(-3.0, 0.0),
        ];
        let mut b = [[ZERO; MAX_DOF]];
        for i in 0..3 {
            for j in 0..3 {
                b[0][i] += a[i][j] * x[j];
            }
        }
        let mut f = a;
        assert!(solve_in_place(&mut f, &mut b, 3));
        for i in 0..3 {
            assert!((b[0][i] - x[i]).norm() < 1e-13, "{:?}", b[0]);
        }
    }

    #[test]
    fn free_free_ratio_is_the_issues_1_034() {
        assert!((free_free_bending_ratio() - 1.0343).abs() < 1e-4);
    }
}
