//! The sweep figures: every peak and the maximum function (Figs. 4–6, 9), rms acceleration
//! (Figs. 10a, 10b, 11), against one car parameter.

use super::{minimiser, random_label, x_label, y_axis, Looks};
use crate::car::CarParameters;
use crate::excitation::Input;
use crate::figures::catalogue::FigureSpec;
use crate::figures::plot::{Plot, Series};
use crate::study::{PeakSweep, RmsSweep};
use crate::units::Units;

pub(super) fn peak_plot(
    spec: &FigureSpec,
    d: &PeakSweep,
    p: &CarParameters,
    units: Units,
    looks: &Looks,
) -> Plot {
    let absolute = match &d.input {
        Input::Sine => true,
        Input::Random(r) => r.is_absolute(),
    };
    let (y_label, q) = y_axis(spec, absolute, units);
    let k = units.factor(q);
    let mut series = Vec::new();
    let mut markers = Vec::new();
    let mut summary = Vec::new();
    for (i, l) in d.locations.iter().enumerate() {
        let colour = looks.colours[i % looks.colours.len()];
        for c in l.curves.iter().filter(|c| !c.at_band_edge) {
            series.push(Series {
                name: format!("{} peak near {:.1} Hz", (looks.name)(l.location), c.near_hz),
                colour,
                width: 1.0,
                faint: true,
                x: d.values.clone(),
                y: c.value.iter().map(|v| v.map(|v| v * k)).collect(),
            });
        }
        series.push(Series {
            name: format!("{} maximum function", (looks.name)(l.location)),
            colour,
            width: 3.0,
            faint: false,
            x: d.values.clone(),
            y: l.maximum.iter().map(|v| v.map(|v| v * k)).collect(),
        });
        let (marker, text) = minimiser(
            &(looks.name)(l.location),
            &l.minimum,
            k,
            colour,
            d.sweep.parameter.key(),
        );
        markers.extend(marker);
        summary.push(text);
    }
    Plot {
        id: spec.id,
        title: spec.title.into(),
        x_label: x_label(spec, Some(d.sweep.parameter), units),
        y_label,
        log_axes: false,
        series,
        markers,
        current_x: Some(d.sweep.parameter.get(p)),
        description: format!(
            "Every peak of the response (thin) and the maximum function (thick) at {} against {}. {}.",
            looks.places,
            d.sweep.parameter.label(),
            summary.join("; ")
        ),
        reciprocal_x_label: None,
    }
}

pub(super) fn rms_plot(
    spec: &FigureSpec,
    d: &RmsSweep,
    p: &CarParameters,
    units: Units,
    looks: &Looks,
) -> Plot {
    let (y_label, q) = y_axis(spec, d.spectrum.is_absolute(), units);
    let k = units.factor(q);
    let mut series = Vec::new();
    let mut markers = Vec::new();
    let mut summary = Vec::new();
    for (i, l) in d.locations.iter().enumerate() {
        let colour = looks.colours[i % looks.colours.len()];
        series.push(Series {
            name: (looks.name)(l.location),
            colour,
            width: 2.5,
            faint: false,
            x: d.values.clone(),
            y: l.rms_g.iter().map(|v| v.map(|v| v * k)).collect(),
        });
        let (marker, text) = minimiser(
            &(looks.name)(l.location),
            &l.minimum,
            k,
            colour,
            d.sweep.parameter.key(),
        );
        markers.extend(marker);
        summary.push(text);
    }
    Plot {
        id: spec.id,
        title: spec.title.into(),
        x_label: x_label(spec, Some(d.sweep.parameter), units),
        y_label,
        log_axes: false,
        series,
        markers,
        current_x: Some(d.sweep.parameter.get(p)),
        description: format!(
            "rms acceleration over {}–{} Hz for random input {} at {} against {}. {}.",
            d.band.lo_hz,
            d.band.hi_hz,
            random_label(&d.spectrum, units),
            looks.places,
            d.sweep.parameter.label(),
            summary.join("; ")
        ),
        reciprocal_x_label: None,
    }
}
