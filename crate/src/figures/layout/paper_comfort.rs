//! The paper model's figures against train speed and along the car: rms acceleration against
//! speed (Fig. 12), rms, a_w and W_z at every seat (Figs. 13a–b), a_w against speed (Fig. 14),
//! laid out by `super::comfort`'s shared layouts. Compiled everywhere but in the page's module,
//! which leaves these figures to the on-demand one ([`crate::figures::Layout::drawn_on_demand`]).

use super::comfort::{
    comfort_speed_layout, seat_layout, ComfortLooks, SeatCurve, SeatCurves, SeatWords,
};
use super::{fmt, linear_plot, location_name, x_label, y_axis, LOCATION_COLOURS, LOCATION_STYLES};
use crate::car::CarParameters;
use crate::error::InputError;
use crate::excitation::RandomInput;
use crate::figures::catalogue::{FigureSpec, Layout};
use crate::figures::plot::{fmt_tick, Plot, Series};
use crate::study::{
    comfort_speed_figure, seat_profile, speed_figure, FigureSettings, SeatProfile, SeatQuantity,
    COMFORT_SPEED_LOCATIONS,
};
use crate::units::{Quantity, Units};

/// Figure 12: rms acceleration against train speed at the three locations, for the chosen
/// track (or, for the paper's K f^(−n), the spatial K ν^(−n) with the same K and n).
pub(super) fn speed_plot(
    spec: &FigureSpec,
    p: &CarParameters,
    s: &FigureSettings,
    units: Units,
) -> Plot {
    let data = speed_figure(p, s);
    let d = &data.sweep;
    let (y_label, q) = y_axis(spec, s.spectrum.is_absolute(), units);
    let (kx, ky) = (units.factor(Quantity::Speed), units.factor(q));
    let x: Vec<f64> = d.speeds_mph.iter().map(|v| v * kx).collect();
    let current = match &s.spectrum {
        RandomInput::Track(t) => Some(t.speed_mph),
        RandomInput::Paper(_) => None,
    };
    let series = d
        .rms_g
        .iter()
        .enumerate()
        .map(|(i, (l, v))| Series {
            name: location_name(*l),
            colour: LOCATION_COLOURS[i % 3],
            width: 2.5,
            faint: false,
            ghost: false,
            style: LOCATION_STYLES[i % 3],
            x: x.clone(),
            y: v.iter().map(|v| v.map(|v| v * ky)).collect(),
        })
        .collect();
    let summary: Vec<String> = d
        .rms_g
        .iter()
        .zip(&data.at_input)
        .map(|((l, _), a)| {
            format!(
                "{} {} {}",
                location_name(*l),
                fmt(a.rms_g.map(|v| v * ky)),
                units.symbol(q)
            )
        })
        .collect();
    let speed_unit = units.symbol(Quantity::Speed);
    let head = match &s.spectrum {
        RandomInput::Track(t) => format!(
            "rms acceleration over {}–{} Hz at the car end, centre and transformer against train speed on {}. At {} {speed_unit}: {}.",
            s.rms_band.lo_hz, s.rms_band.hi_hz, t.spectrum.label(), fmt_tick(t.speed_mph * kx), summary.join(", ")
        ),
        RandomInput::Paper(_) => format!(
            "rms acceleration over {}–{} Hz per unit K^½ against train speed for the spatial roughness K·ν^−n with the chosen n; choose a track spectrum for absolute values.",
            s.rms_band.lo_hz, s.rms_band.hi_hz
        ),
    };
    linear_plot(
        spec,
        x_label(spec, None, units),
        y_label,
        series,
        vec![],
        current.map(|v| v * kx),
        head,
    )
}

/// Figs. 13a (rms and a_w) and 13b (W_z) along the car, the paper's three locations marked
/// (the transformer's value at its place under the centre).
pub(super) fn seat_plot(
    spec: &FigureSpec,
    p: &CarParameters,
    s: &FigureSettings,
    units: Units,
) -> Result<Plot, InputError> {
    // The paper's three locations: the end, the centre and the transformer under it.
    let half = 0.5 * p.length_ft;
    let curve = |c: &SeatProfile| SeatCurve {
        x_ft: c.x_ft.clone(),
        value: c.value.clone(),
        marked: [
            ("car end", 0.0),
            ("car centre", half),
            ("transformer", half),
        ]
        .into_iter()
        .zip(c.at_locations)
        .zip(LOCATION_COLOURS)
        .map(|(((label, x_ft), v), colour)| (label.to_string(), colour, x_ft, v))
        .collect(),
    };
    let curves = if spec.layout == Layout::SeatsAw {
        SeatCurves::Aw {
            rms: curve(&seat_profile(p, s, SeatQuantity::RmsG)?),
            aw: curve(&seat_profile(p, s, SeatQuantity::AwG)?),
        }
    } else {
        SeatCurves::Wz(curve(&seat_profile(p, s, SeatQuantity::Wz)?))
    };
    Ok(seat_layout(
        spec,
        s,
        units,
        curves,
        &SeatWords {
            places: "the paper's three locations",
            car_text: String::new(),
        },
    ))
}

/// Fig. 14: a_w at the car end and centre against train speed on the comfort input's track,
/// for the current car and, when there is one, the optimised car.
pub(super) fn comfort_speed_plot(
    spec: &FigureSpec,
    p: &CarParameters,
    s: &FigureSettings,
    units: Units,
) -> Plot {
    let d = comfort_speed_figure(p, s);
    let names = COMFORT_SPEED_LOCATIONS.map(location_name);
    comfort_speed_layout(
        spec,
        s,
        units,
        &d,
        &ComfortLooks {
            names: &names,
            colours: [
                &[LOCATION_COLOURS[0], LOCATION_COLOURS[1]],
                &[[120, 30, 10], [10, 40, 120]],
            ],
            styles: &[LOCATION_STYLES[0], LOCATION_STYLES[1]],
            short_names: &["end", "centre"],
            places: "the car end and centre",
            car_text: None,
            no_optimum: " Run the joint optimisation to compare the optimised car.",
        },
    )
}
