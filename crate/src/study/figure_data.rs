//! The data of the figures that are more than one sweep: the resolution each figure is
//! computed at, the rms and comfort values quoted in their descriptions, the comfort indices
//! along the car (Figs. 13a–b) and against speed (Fig. 14). The figures' layout
//! (`crate::figures`) only scales and names what these return.

use crate::analysis::{
    rms_acceleration, sperling_from_weighted_ms, sperling_weighting, weighted_rms_m_s2,
    wk_weighting, Rms,
};
use crate::car::{CarParameters, Location, Response};
use crate::error::InputError;
use crate::excitation::{MeasuredSpectrum, RandomInput, TrackInput};
use crate::numeric::lin_space;
use crate::study::{
    comfort_speed_sweep, seat_curve, speed_sweep, transfer_curves, FigureSettings, SpeedSweep,
    TransferCurves, SPEED_RANGE_MPH,
};
use crate::units::M_S2_PER_G;

/// Fig. 3's transfer functions: 1,501 frequencies at the default 201 sweep values, fewer for
/// a draft.
pub fn figure_transfer_curves(p: &CarParameters, s: &FigureSettings) -> TransferCurves {
    transfer_curves(p, s.peak_band, (s.points * 15 / 2).clamp(301, 1501))
}

/// Fig. 7's fit of a measured spectrum, K·ν^(−n) in m²/(cycle/m), at each of its spatial
/// frequencies (ν in cycles/m).
pub fn measured_fit_psd(m: &MeasuredSpectrum) -> Vec<f64> {
    m.nu_cycles_per_m
        .iter()
        .map(|nu| m.k * nu.powf(-m.n))
        .collect()
}

/// Fig. 12's data: rms acceleration against train speed at the paper's three locations, and
/// at the chosen input itself (quoted in the description).
#[derive(Clone, Debug, PartialEq)]
pub struct SpeedFigure {
    pub sweep: SpeedSweep,
    /// A_rms at [`Location::PAPER`] for the chosen input.
    pub at_input: Vec<Rms>,
}

/// Fig. 12: the speed sweep on [`FigureSettings::speed_track`] over [`SPEED_RANGE_MPH`].
pub fn speed_figure(p: &CarParameters, s: &FigureSettings) -> SpeedFigure {
    let track = s.speed_track();
    // A smooth curve needs fewer speeds than a sweep has values (each is three rms integrals).
    let count = (s.points / 3).max(11);
    let speeds = lin_space(SPEED_RANGE_MPH[0], SPEED_RANGE_MPH[1], count);
    SpeedFigure {
        sweep: speed_sweep(p, &track, s.rms_band, &speeds, &Location::PAPER),
        at_input: rms_acceleration(&Response::new(p), &s.spectrum, s.rms_band, &Location::PAPER),
    }
}

/// What Figs. 13a–b show at each seat.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SeatQuantity {
    /// Unweighted rms acceleration, g.
    RmsG,
    /// ISO 2631-1 W_k-weighted rms acceleration a_w, g.
    AwG,
    /// Sperling's ride index W_z (vertical weighting).
    Wz,
}

/// One comfort quantity at every seat along the car, and at the paper's three locations.
#[derive(Clone, Debug, PartialEq)]
pub struct SeatProfile {
    pub x_ft: Vec<f64>,
    pub value: Vec<f64>,
    /// At the car end, the car centre and the transformer (under the centre).
    pub at_locations: [f64; 3],
}

/// Figs. 13a–b: `quantity` along the car on [`FigureSettings::comfort_input`], at an odd
/// number of seats (one at the centre, x = L/2). Refused when the response is unbounded.
pub fn seat_profile(
    p: &CarParameters,
    s: &FigureSettings,
    quantity: SeatQuantity,
) -> Result<SeatProfile, InputError> {
    let input = RandomInput::Track(s.comfort_input());
    let points = (s.points / 2).clamp(21, 201) | 1;
    let weighting: &dyn Fn(f64) -> f64 = match quantity {
        SeatQuantity::RmsG => &|_| 1.0,
        SeatQuantity::AwG => &wk_weighting,
        SeatQuantity::Wz => &sperling_weighting,
    };
    let c = seat_curve(p, &input, s.rms_band, points, weighting).ok_or_else(|| {
        InputError::new(
            "figure",
            "the response is unbounded (an undamped resonance in the rms band): no comfort values",
        )
    })?;
    let value_of = |g2: f64| match quantity {
        SeatQuantity::RmsG | SeatQuantity::AwG => g2.sqrt(),
        SeatQuantity::Wz => sperling_from_weighted_ms(g2 * M_S2_PER_G * M_S2_PER_G),
    };
    let centre = c.mean_square_g2.len() / 2;
    Ok(SeatProfile {
        at_locations: [
            value_of(c.mean_square_g2[0]),
            value_of(c.mean_square_g2[centre]),
            value_of(c.transformer_g2),
        ],
        value: c.mean_square_g2.iter().map(|&v| value_of(v)).collect(),
        x_ft: c.x_ft,
    })
}

/// The locations of Fig. 14: the car end and the car centre.
pub const COMFORT_SPEED_LOCATIONS: [Location; 2] = [Location::End, Location::Centre];

/// One car's a_w on Fig. 14, of either car model: `C` is [`CarParameters`] for the paper's car,
/// [`crate::car::extended::ExtendedCar`] for the extended car ([`crate::study::ExtCarComfort`]).
#[derive(Clone, Debug, PartialEq)]
pub struct CarComfort<C = CarParameters> {
    pub car: C,
    /// Per location of [`COMFORT_SPEED_LOCATIONS`] (the extended car: per point of
    /// [`crate::study::EXT_COMFORT_POINTS`]), a_w in m/s² at each speed.
    pub aw_m_s2: Vec<Vec<Option<f64>>>,
    /// a_w in m/s² at the comfort input's own speed, per location.
    pub at_input_m_s2: Vec<Option<f64>>,
}

/// Fig. 14's data: a_w against train speed on the comfort input's track, of either car model
/// (the extended car's: [`crate::study::ExtComfortSpeedFigure`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ComfortSpeedFigure<C = CarParameters> {
    pub input: TrackInput,
    pub speeds_mph: Vec<f64>,
    /// The current car, then the optimised car when there is one (the extended car:
    /// [`FigureSettings::optimum`]'s paper parameters in it).
    pub cars: Vec<CarComfort<C>>,
}

/// Fig. 14's train speeds, of either car model: over [`SPEED_RANGE_MPH`], an eighth of the
/// settings' points but at least 11 (a_w is smooth in the speed: a curve needs few speeds, and
/// each is an integral per car).
pub(super) fn comfort_speeds_mph(s: &FigureSettings) -> Vec<f64> {
    let count = (s.points / 8).max(11);
    lin_space(SPEED_RANGE_MPH[0], SPEED_RANGE_MPH[1], count)
}

/// Fig. 14: a_w at the car end and centre against speed over [`SPEED_RANGE_MPH`], for the car
/// `p` and [`FigureSettings::optimum`].
pub fn comfort_speed_figure(p: &CarParameters, s: &FigureSettings) -> ComfortSpeedFigure {
    let input = s.comfort_input();
    let speeds = comfort_speeds_mph(s);
    let cars = std::iter::once(*p)
        .chain(s.optimum)
        .map(|car| CarComfort {
            car,
            aw_m_s2: comfort_speed_sweep(
                &car,
                &input.spectrum,
                s.rms_band,
                &speeds,
                &COMFORT_SPEED_LOCATIONS,
            ),
            at_input_m_s2: weighted_rms_m_s2(
                &Response::new(&car),
                &RandomInput::Track(input.clone()),
                s.rms_band,
                &COMFORT_SPEED_LOCATIONS,
            ),
        })
        .collect();
    ComfortSpeedFigure {
        input,
        speeds_mph: speeds,
        cars,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::{sperling_wz, weighted_rms};
    use crate::excitation::TrackSpectrum;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    fn fra4_at_110() -> FigureSettings {
        FigureSettings {
            spectrum: RandomInput::Track(TrackInput {
                spectrum: TrackSpectrum::Fra { class: 4 },
                speed_mph: 110.0,
            }),
            ..FigureSettings::default()
        }
    }

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs()
    }

    #[test]
    fn seat_profiles_agree_with_the_direct_integrals_at_the_papers_locations() {
        // The seat curve is a quadratic in the mode shape fitted through three integrals: at
        // the paper's locations it must give what integrating there directly gives.
        let (p, s) = (CarParameters::PAPER, fra4_at_110());
        let r = Response::new(&p);
        let input = RandomInput::Track(s.comfort_input());
        let rms = seat_profile(&p, &s, SeatQuantity::RmsG).unwrap();
        let aw = seat_profile(&p, &s, SeatQuantity::AwG).unwrap();
        let wz = seat_profile(&p, &s, SeatQuantity::Wz).unwrap();
        let direct = rms_acceleration(&r, &input, s.rms_band, &Location::PAPER);
        let direct_aw = weighted_rms(&r, &input, s.rms_band, &Location::PAPER, wk_weighting);
        let direct_wz = sperling_wz(&r, &input, s.rms_band, &Location::PAPER);
        for i in 0..3 {
            let (a, b) = (rms.at_locations[i], direct[i].rms_g.unwrap());
            assert!(close(a, b, 1e-6), "rms at {i}: {a} vs {b}");
            let (a, b) = (aw.at_locations[i], direct_aw[i].rms_g.unwrap());
            assert!(close(a, b, 1e-6), "a_w at {i}: {a} vs {b}");
            let (a, b) = (wz.at_locations[i], direct_wz[i].unwrap());
            assert!(close(a, b, 1e-6), "W_z at {i}: {a} vs {b}");
        }
        // An odd number of seats from x = 0 to L, the middle one at the centre.
        let n = rms.x_ft.len();
        assert!(n % 2 == 1 && rms.value.len() == n);
        assert!(close(rms.x_ft[n / 2], 0.5 * p.length_ft, 1e-12));
        assert_eq!(rms.value[n / 2], rms.at_locations[1]);
    }

    #[test]
    fn speed_curves_pass_through_the_value_at_the_inputs_speed() {
        // 110 mph is on both speed grids at the default 201 points (20 + 33·180/66 and
        // 20 + 12·7.5): the sweep over speeds and the direct value at the input agree there.
        let (p, s) = (CarParameters::PAPER, fra4_at_110());
        let d = speed_figure(&p, &s);
        let i = d
            .sweep
            .speeds_mph
            .iter()
            .position(|&v| close(v, 110.0, 1e-12));
        let i = i.expect("110 mph on Fig. 12's grid");
        for ((_, v), a) in d.sweep.rms_g.iter().zip(&d.at_input) {
            assert!(close(v[i].unwrap(), a.rms_g.unwrap(), 1e-9));
        }
        let mut opt = p;
        opt.ns = 0.2;
        let c = comfort_speed_figure(
            &p,
            &FigureSettings {
                optimum: Some(opt),
                ..s
            },
        );
        assert_eq!(c.cars.len(), 2);
        let i = c.speeds_mph.iter().position(|&v| close(v, 110.0, 1e-12));
        let i = i.expect("110 mph on Fig. 14's grid");
        for car in &c.cars {
            for (v, a) in car.aw_m_s2.iter().zip(&car.at_input_m_s2) {
                assert!(close(v[i].unwrap(), a.unwrap(), 1e-9));
            }
        }
        assert_ne!(c.cars[0].at_input_m_s2, c.cars[1].at_input_m_s2);
    }

    #[test]
    fn an_undamped_car_has_no_seat_values() {
        let p = CarParameters {
            ns: 0.0,
            ng: 0.0,
            ..CarParameters::PAPER
        };
        let e = seat_profile(&p, &fra4_at_110(), SeatQuantity::AwG).unwrap_err();
        assert_eq!(e.field, "figure");
        assert!(e.message.contains("unbounded"), "{}", e.message);
    }
}
