//! The criteria of several designs side by side (the page's compare table and report, issue
//! 12): for each design the largest peak of the transfer function under sine input over the
//! peak band (the "maximum function" of Figs. 4–6), the rms acceleration under the figures'
//! random input over the rms band (Figs. 10–11), and at the car end and centre the ISO 2631-1
//! W_k-weighted a_w and Sperling's W_z under the comfort figures' input (Figs. 13–14), each
//! with its difference to the first design (the current one). Computed by the same
//! [`Criterion::values`] the design searches minimise.

use crate::car::{CarParameters, Location, Response};
use crate::design::Criterion;
use crate::error::InputError;
use crate::excitation::{Band, Input, RandomInput};
use crate::study::FigureSettings;
use crate::units::{Quantity, Units};
use serde::Serialize;

/// At most this many designs in one table (the current one, three pins, the paper's car and
/// room to spare).
pub const MAX_COMPARED: usize = 8;

/// One criterion at one location for every design.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CriteriaRow {
    /// What is computed, in words ("largest peak, sine input").
    pub criterion: String,
    /// "car end", "car centre" or "transformer".
    pub location: &'static str,
    /// The unit of the values and differences (in the chosen units; "" for W_z).
    pub unit: String,
    /// Each design's value, in the designs' order (`None`: unbounded).
    pub values: Vec<Option<f64>>,
    /// Each design's value less the first design's (the first's is 0; `None` where either is
    /// unbounded).
    pub differences: Vec<Option<f64>>,
    /// The difference as a fraction of the first design's value (`None` where that is 0 or
    /// unbounded).
    pub relative: Vec<Option<f64>>,
}

/// The criteria of `designs`, the first of which the others are compared with.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CriteriaTable {
    /// The designs' names, in the order given.
    pub designs: Vec<String>,
    pub rows: Vec<CriteriaRow>,
    /// The input of the comfort rows, in words.
    pub comfort_input: String,
}

fn location_name(l: Location) -> &'static str {
    match l {
        Location::End => "car end",
        Location::Centre => "car centre",
        Location::Transformer => "transformer",
        Location::Point(_) => "a seat",
    }
}

/// One kind of row: the criterion in words, the criterion, its input, band and locations, the
/// display factor and unit.
type Kind<'a> = (
    &'a str,
    Criterion,
    &'a Input,
    Band,
    &'a [Location],
    f64,
    String,
);

/// The criteria table of `designs` (name, car; the first is the reference) for the figures'
/// settings `s`, in `units`. Refuses no design, more than [`MAX_COMPARED`], or an invalid car
/// (the message names the design).
pub fn criteria_table(
    designs: &[(String, CarParameters)],
    s: &FigureSettings,
    units: Units,
) -> Result<CriteriaTable, InputError> {
    if designs.is_empty() || designs.len() > MAX_COMPARED {
        return Err(InputError::new(
            "designs",
            format!("1 to {MAX_COMPARED} designs, got {}", designs.len()),
        ));
    }
    for (name, p) in designs {
        p.validate()
            .map_err(|e| InputError::new("designs", format!("{name}: {e}")))?;
    }
    s.validate()?;
    let responses: Vec<Response> = designs.iter().map(|(_, p)| Response::new(p)).collect();
    let random = Input::Random(s.spectrum.clone());
    let comfort = s.comfort_input();
    let comfort_in = Input::Random(RandomInput::Track(comfort.clone()));
    let (rms_q, rms_words) = match s.spectrum {
        RandomInput::Paper(_) => (Quantity::RmsPerRootK, "rms, random input per unit K"),
        RandomInput::Track(_) => (Quantity::Rms, "rms, random input"),
    };
    let ends = [Location::End, Location::Centre];
    // (criterion in words, the criterion, its input, band, locations, display factor, unit)
    let kinds: [Kind; 4] = [
        (
            "largest peak, sine input",
            Criterion::Peak,
            &Input::Sine,
            s.peak_band,
            &Location::PAPER,
            units.factor(Quantity::TransferFunction),
            units.symbol(Quantity::TransferFunction).to_string(),
        ),
        (
            rms_words,
            Criterion::Rms,
            &random,
            s.rms_band,
            &Location::PAPER,
            units.factor(rms_q),
            units.symbol(rms_q).to_string(),
        ),
        (
            "a_w (ISO 2631-1 W_k)",
            Criterion::Aw,
            &comfort_in,
            s.rms_band,
            &ends,
            1.0,
            "m/s²".to_string(),
        ),
        (
            "W_z (Sperling)",
            Criterion::Wz,
            &comfort_in,
            s.rms_band,
            &ends,
            1.0,
            String::new(),
        ),
    ];
    let mut rows = Vec::new();
    for (words, criterion, input, band, locations, factor, unit) in kinds {
        let per_design: Vec<Vec<f64>> = responses
            .iter()
            .map(|r| criterion.values(r, input, band, locations))
            .collect();
        for (j, &loc) in locations.iter().enumerate() {
            let values: Vec<Option<f64>> = per_design
                .iter()
                .map(|v| Some(v[j] * factor).filter(|x| x.is_finite()))
                .collect();
            let first = values[0];
            let differences = values
                .iter()
                .map(|v| Some((*v)? - first?))
                .collect::<Vec<_>>();
            let relative = differences
                .iter()
                .map(|d| Some((*d)? / first.filter(|f| *f != 0.0)?))
                .collect();
            rows.push(CriteriaRow {
                criterion: words.to_string(),
                location: location_name(loc),
                unit: unit.clone(),
                values,
                differences,
                relative,
            });
        }
    }
    let speed = comfort.speed_mph * units.factor(Quantity::Speed);
    let comfort_input = match s.spectrum {
        RandomInput::Paper(_) => format!(
            "the comfort figures’ track for the paper’s per-unit-K input: {} at {speed:.0} {}",
            comfort.spectrum.label(),
            units.symbol(Quantity::Speed)
        ),
        RandomInput::Track(_) => format!(
            "the chosen track at {speed:.0} {}",
            units.symbol(Quantity::Speed)
        ),
    };
    Ok(CriteriaTable {
        designs: designs.iter().map(|(n, _)| n.clone()).collect(),
        rows,
        comfort_input,
    })
}
