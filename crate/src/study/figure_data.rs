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
use crate::excitation::{RandomInput, TrackInput};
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

/// One car's a_w on Fig. 14.
#[derive(Clone, Debug, PartialEq)]
pub struct CarComfort {
    pub car: CarParameters,
    /// Per location of [`COMFORT_SPEED_LOCATIONS`], a_w in m/s² at each speed.
    pub aw_m_s2: Vec<Vec<Option<f64>>>,
    /// a_w in m/s² at the comfort input's own speed, per location.
    pub at_input_m_s2: Vec<Option<f64>>,
}

/// Fig. 14's data: a_w against train speed on the comfort input's track.
#[derive(Clone, Debug, PartialEq)]
pub struct ComfortSpeedFigure {
    pub input: TrackInput,
    pub speeds_mph: Vec<f64>,
    /// The current car, then the optimised car when there is one.
    pub cars: Vec<CarComfort>,
}

/// Fig. 14: a_w at the car end and centre against speed over [`SPEED_RANGE_MPH`], for the car
/// `p` and [`FigureSettings::optimum`].
pub fn comfort_speed_figure(p: &CarParameters, s: &FigureSettings) -> ComfortSpeedFigure {
    let input = s.comfort_input();
    // a_w is smooth in the speed: a curve needs few speeds (each is an integral per car).
    let count = (s.points / 8).max(11);
    let speeds = lin_space(SPEED_RANGE_MPH[0], SPEED_RANGE_MPH[1], count);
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
