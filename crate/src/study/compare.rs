//! The criteria of several designs side by side (the page's compare table and report, issue
//! 12): for each design the largest peak of the transfer function under sine input over the
//! peak band (the "maximum function" of Figs. 4–6), the rms acceleration under the figures'
//! random input over the rms band (Figs. 10–11), and at the car end and centre the ISO 2631-1
//! W_k-weighted a_w and Sperling's W_z under the comfort figures' input (Figs. 13–14), each
//! with its difference to the first design (the current one). Computed by the same
//! [`Criterion::values`] the design searches minimise ([`CarModel::values`]: for a design of
//! the extended car, its extended values). When any design is an extended car the rows are at
//! its front end, centre, rear end and transformer (a paper model's car, symmetric, has the
//! same value at both ends).

use crate::car::{CarParameters, Location};
use crate::design::{CarModel, Criterion};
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
    /// "car end", "car centre" or "transformer" (with an extended car "front end", "car
    /// centre", "rear end" or "transformer").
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

/// Where a table's rows are: the paper's locations, or the extended car's.
#[derive(Clone, Copy, PartialEq)]
enum Where {
    End,
    Centre,
    Rear,
    Transformer,
}

impl Where {
    /// The location in the car `p`'s words.
    fn location(self, p: &CarParameters) -> Location {
        match self {
            Where::End => Location::End,
            Where::Centre => Location::Centre,
            Where::Rear => CarModel::rear_end(p),
            Where::Transformer => Location::Transformer,
        }
    }

    fn name(self, extended: bool) -> &'static str {
        match (self, extended) {
            (Where::End, false) => "car end",
            (Where::End, true) => "front end",
            (Where::Centre, _) => "car centre",
            (Where::Rear, _) => "rear end",
            (Where::Transformer, _) => "transformer",
        }
    }
}

/// One kind of row: the criterion in words, the criterion, its input, band and locations, the
/// display factor and unit.
type Kind<'a> = (
    &'a str,
    Criterion,
    &'a Input,
    Band,
    &'a [Where],
    f64,
    String,
);

/// The criteria table of `designs` (name, car of the paper's model; the first is the
/// reference) for the figures' settings `s`, in `units` ([`criteria_table_on`]).
pub fn criteria_table(
    designs: &[(String, CarParameters)],
    s: &FigureSettings,
    units: Units,
) -> Result<CriteriaTable, InputError> {
    let designs: Vec<(String, CarModel, CarParameters)> = designs
        .iter()
        .map(|(n, p)| (n.clone(), CarModel::Paper, *p))
        .collect();
    criteria_table_on(&designs, s, units)
}

/// The criteria table of `designs` (name, model, the paper's parameters; the first is the
/// reference; an extended model's car is its car with these parameters) for the figures'
/// settings `s`, in `units`. Refuses no design, more than [`MAX_COMPARED`], or an invalid car
/// (the message names the design). With an extended car among them, every design's rows are
/// at its front end, centre, rear end (x = L) and transformer, the comfort rows at the front
/// end, centre and rear end.
pub fn criteria_table_on(
    designs: &[(String, CarModel, CarParameters)],
    s: &FigureSettings,
    units: Units,
) -> Result<CriteriaTable, InputError> {
    if designs.is_empty() || designs.len() > MAX_COMPARED {
        return Err(InputError::new(
            "designs",
            format!("1 to {MAX_COMPARED} designs, got {}", designs.len()),
        ));
    }
    for (name, model, p) in designs {
        model
            .validate_car(p)
            .map_err(|e| InputError::new("designs", format!("{name}: {e}")))?;
    }
    s.validate()?;
    let extended = designs.iter().any(|d| matches!(d.1, CarModel::Extended(_)));
    let (all, ends): (&[Where], &[Where]) = if extended {
        (
            &[Where::End, Where::Centre, Where::Rear, Where::Transformer],
            &[Where::End, Where::Centre, Where::Rear],
        )
    } else {
        (
            &[Where::End, Where::Centre, Where::Transformer],
            &[Where::End, Where::Centre],
        )
    };
    let random = Input::Random(s.spectrum.clone());
    let comfort = s.comfort_input();
    let comfort_in = Input::Random(RandomInput::Track(comfort.clone()));
    let (rms_q, rms_words) = match s.spectrum {
        RandomInput::Paper(_) => (Quantity::RmsPerRootK, "rms, random input per unit K"),
        RandomInput::Track(_) => (Quantity::Rms, "rms, random input"),
    };
    // (criterion in words, the criterion, its input, band, locations, display factor, unit)
    let kinds: [Kind; 4] = [
        (
            "largest peak, sine input",
            Criterion::Peak,
            &Input::Sine,
            s.peak_band,
            all,
            units.factor(Quantity::TransferFunction),
            units.symbol(Quantity::TransferFunction).to_string(),
        ),
        (
            rms_words,
            Criterion::Rms,
            &random,
            s.rms_band,
            all,
            units.factor(rms_q),
            units.symbol(rms_q).to_string(),
        ),
        (
            "a_w (ISO 2631-1 W_k)",
            Criterion::Aw,
            &comfort_in,
            s.rms_band,
            ends,
            1.0,
            "m/s²".to_string(),
        ),
        (
            "W_z (Sperling)",
            Criterion::Wz,
            &comfort_in,
            s.rms_band,
            ends,
            1.0,
            String::new(),
        ),
    ];
    let mut rows = Vec::new();
    for (words, criterion, input, band, locations, factor, unit) in kinds {
        let per_design: Vec<Vec<f64>> = designs
            .iter()
            .map(|(_, model, p)| {
                let at: Vec<Location> = locations.iter().map(|w| w.location(p)).collect();
                model.values(criterion, p, input, band, &at)
            })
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
                location: loc.name(extended),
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
        designs: designs.iter().map(|d| d.0.clone()).collect(),
        rows,
        comfort_input,
    })
}
