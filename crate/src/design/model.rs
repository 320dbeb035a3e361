//! Which model of the car a design search evaluates: the paper's 3-DOF car (today's path,
//! unchanged) or the extended car of issue 11 (docs/model.md §14), whose extensions (pitch,
//! the axles' delays at a speed, bogies, bending damping, the transformer anywhere) are held
//! while the paper's parameters f_g, n_g and n_s are searched.
//!
//! Every design search varies a [`CarParameters`]; the extended model takes it as the
//! extended car's `car` and keeps the rest of its [`ExtendedCar`], so the results (optima,
//! fronts, sensitivities) have the same shape for both models.

use crate::car::extended::{ExtendedCar, ExtendedResponse, ResponsePoint};
use crate::car::{CarParameters, Location, Response};
use crate::design::Criterion;
use crate::error::InputError;
use crate::excitation::{Band, Input};

/// The car model of a design search.
#[derive(Clone, Debug, PartialEq)]
pub enum CarModel {
    /// The paper's 3-DOF car ([`Response`]): bounce, bending and the transformer, both trucks
    /// in phase.
    Paper,
    /// The extended car: its `car` field is replaced by the design being evaluated; its
    /// speed (the axles' delays; `None` = delay off) must be the one the input is run at.
    Extended(ExtendedCar),
}

impl CarModel {
    /// `"paper"` or `"extended"`.
    pub fn name(&self) -> &'static str {
        match self {
            CarModel::Paper => "paper",
            CarModel::Extended(_) => "extended",
        }
    }

    /// The extended car with the paper's parameters `p` (`None` for the paper's model).
    pub fn extended_car(&self, p: &CarParameters) -> Option<ExtendedCar> {
        match self {
            CarModel::Paper => None,
            CarModel::Extended(e) => Some(ExtendedCar { car: *p, ..*e }),
        }
    }

    /// Checks the car `p` in this model (the extended one allows W_g = 0 and checks every
    /// extension too); the error names the field and its range.
    pub fn validate_car(&self, p: &CarParameters) -> Result<(), InputError> {
        match self.extended_car(p) {
            None => p.validate(),
            Some(e) => e.validate(),
        }
    }

    /// Checks that `location` is a position of this model's objective (`field` names it in
    /// the message): on the extended car the seats are on the body (front end, centre, rear
    /// end, any x), not the transformer.
    pub fn check_location(&self, field: &str, location: Location) -> Result<(), InputError> {
        match (self, location) {
            (CarModel::Extended(_), Location::Transformer) => Err(InputError::new(
                field,
                "the transformer is not a seat of the extended car: choose the front end, the \
                 centre, the rear end or a distance x in ft from the front end (0 ≤ x ≤ L)",
            )),
            _ => Ok(()),
        }
    }

    /// The car's rear end as a [`Location`] (x = L; the paper's car is symmetric, so there it
    /// equals [`Location::End`]).
    pub fn rear_end(p: &CarParameters) -> Location {
        Location::Point(p.length_ft)
    }

    /// `criterion` at each of `locations` for the car `p` in this model; +∞ where the
    /// response is unbounded, the criterion does not apply to `input`, or (extended) the car
    /// is out of range. The paper's model is exactly [`Criterion::values`] of [`Response`].
    pub fn values(
        &self,
        criterion: Criterion,
        p: &CarParameters,
        input: &Input,
        band: Band,
        locations: &[Location],
    ) -> Vec<f64> {
        match self.extended_car(p) {
            None => criterion.values(&Response::new(p), input, band, locations),
            Some(e) => match ExtendedResponse::new(&e) {
                Ok(r) => {
                    let points: Vec<ResponsePoint> =
                        locations.iter().map(|&l| ResponsePoint::from(l)).collect();
                    criterion.extended_values(&r, input, band, &points)
                }
                Err(_) => vec![f64::INFINITY; locations.len()],
            },
        }
    }
}
