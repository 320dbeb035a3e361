//! Seat lists of a combined objective: `x:weight` pairs, comma separated, with the position
//! convention explicit: the page's x/L (0 the car end, 0.5 the centre) or the command line's x
//! in ft from the car end.

use super::codec::{is_js_space, js_number, js_slice, js_trim};
use crate::car::Location;
use crate::design::{Seat, MAX_SEATS};

/// How a seat's position is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SeatPosition {
    /// x/L, 0–1: the page's convention.
    FractionOfLength,
    /// x in ft from the car end, 0–L: the command line's `--seats`.
    Feet,
}

/// Largest weight of one seat.
const MAX_WEIGHT: f64 = 1e6;

/// Parses `x:weight, …` into the core's seats (positions in ft for a car `length_ft` long).
/// Every error names `seats` and what is allowed, as the page shows it.
pub fn parse_seats(
    text: &str,
    position: SeatPosition,
    length_ft: f64,
) -> Result<Vec<Seat>, String> {
    let items: Vec<&str> = text
        .split(',')
        .map(js_trim)
        .filter(|t| !t.is_empty())
        .collect();
    let example = match position {
        SeatPosition::FractionOfLength => "x/L:weight pair, e.g. 0.5:1",
        SeatPosition::Feet => "x:weight pair (x in ft), e.g. 42.5:1",
    };
    if items.is_empty() {
        return Err(format!("seats: give at least one {example}"));
    }
    if items.len() > MAX_SEATS {
        return Err(format!("seats: at most {MAX_SEATS} pairs"));
    }
    let mut seats = Vec::with_capacity(items.len());
    for item in items {
        let (x, w) = pair(item).unwrap_or((f64::NAN, f64::NAN));
        let shown = js_slice(item, 20);
        let x_ft = match position {
            SeatPosition::FractionOfLength if (0.0..=1.0).contains(&x) => x * length_ft,
            SeatPosition::Feet if (0.0..=length_ft).contains(&x) => x,
            SeatPosition::FractionOfLength => {
                return Err(format!(
                    "seats: “{shown}”: x/L must be 0–1 (0 the car end, 0.5 the centre)"
                ))
            }
            SeatPosition::Feet => {
                return Err(format!(
                    "seats: “{shown}”: x must be 0–{length_ft} ft (0 the car end, {} the centre)",
                    0.5 * length_ft
                ))
            }
        };
        if !(0.0..=MAX_WEIGHT).contains(&w) {
            return Err(format!("seats: “{shown}”: the weight must be 0–1e6"));
        }
        seats.push(Seat {
            location: Location::Point(x_ft),
            weight: w,
        });
    }
    if !seats.iter().any(|s| s.weight > 0.0) {
        return Err("seats: at least one weight must be above 0".into());
    }
    Ok(seats)
}

/// `^([0-9.eE+-]+)\s*:\s*([0-9.eE+-]+)$`, each number read as JavaScript's `Number` reads it.
fn pair(item: &str) -> Option<(f64, f64)> {
    let numeric = |c: char| c.is_ascii_digit() || matches!(c, '.' | 'e' | 'E' | '+' | '-');
    let split = item.find(|c: char| !numeric(c))?;
    let (x, rest) = item.split_at(split);
    let rest = rest.trim_start_matches(is_js_space).strip_prefix(':')?;
    let w = rest.trim_start_matches(is_js_space);
    if x.is_empty() || w.is_empty() || !w.chars().all(numeric) {
        return None;
    }
    Some((js_number(x), js_number(w)))
}
