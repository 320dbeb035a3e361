//! The command line's value parsers and range checks, plain functions testable without clap:
//! each refusal is a [`CliError`] naming the flag and what is allowed, and no input panics.

use super::error::CliError;
use railcar::{Band, Bounds, Disturbance, Location, Parameter, Seat, TrackSpectrum};

/// Longest stretch of a refused value echoed in a message (hostile input stays one short line).
const ECHO_CHARS: usize = 40;

/// `s` quoted and escaped as in Rust's `{:?}` (a newline becomes `\n`), cut after
/// [`ECHO_CHARS`] characters.
pub fn quote(s: &str) -> String {
    match s.char_indices().nth(ECHO_CHARS) {
        Some((cut, _)) => format!("{:?}…", &s[..cut]),
        None => format!("{s:?}"),
    }
}

/// `--band LO,HI` in Hz, checked by the core (0 ≤ LO < HI ≤ 200).
pub fn parse_band(s: &str) -> Result<Band, CliError> {
    let flag = "--band";
    let (lo, hi) = s
        .split_once(',')
        .ok_or_else(|| CliError::value(flag, "expected LO,HI in Hz"))?;
    let num = |t: &str| {
        t.trim()
            .parse::<f64>()
            .map_err(|_| CliError::value(flag, format!("{} is not a number", quote(t))))
    };
    let (lo, hi) = (num(lo)?, num(hi)?);
    Band::new(lo, hi).map_err(|e| CliError::value(flag, e.to_string()))
}

/// `--fit-band LO,HI`: wavelengths in m (their range is checked with the profile's analysis).
pub fn parse_fit_band(s: &str) -> Result<[f64; 2], CliError> {
    let flag = "--fit-band";
    let (lo, hi) = s
        .split_once(',')
        .ok_or_else(|| CliError::value(flag, "expected LO,HI"))?;
    let num = |t: &str| {
        t.trim()
            .parse::<f64>()
            .map_err(|_| CliError::value(flag, format!("{} is not a number", quote(t))))
    };
    Ok([num(lo)?, num(hi)?])
}

/// Where a seat's x is measured along the car.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SeatAxis {
    /// `--seats`: x in ft from the front end, 0 … L (checked by the core against L).
    Feet,
    /// `--seats-xl`: x/L, the page's convention: 0 the front end, 0.5 the centre, 1 the rear end.
    FractionOfLength,
}

impl SeatAxis {
    /// The seats of `--seats` (ft) or `--seats-xl` (x/L), whichever was given (clap makes them
    /// exclusive), with the axis they are measured on.
    pub fn of_flags<'a>(
        seats_ft: &'a Option<String>,
        seats_xl: &'a Option<String>,
    ) -> Option<(&'a str, SeatAxis)> {
        match (seats_ft, seats_xl) {
            (Some(s), _) => Some((s.as_str(), SeatAxis::Feet)),
            (None, Some(s)) => Some((s.as_str(), SeatAxis::FractionOfLength)),
            (None, None) => None,
        }
    }

    pub fn flag(self) -> &'static str {
        match self {
            SeatAxis::Feet => "--seats",
            SeatAxis::FractionOfLength => "--seats-xl",
        }
    }
}

/// Seats of a combined objective, `x:weight,…`, x along `axis` on a car `length_ft` long; the
/// seats' x in ft. The syntax is checked here, x/L against 0 … 1 for `--seats-xl`; x in ft, the
/// weights (0 … 1e6, one above 0) and the number of seats are checked by the core's objective.
pub fn parse_seats(text: &str, axis: SeatAxis, length_ft: f64) -> Result<Vec<Seat>, CliError> {
    let flag = axis.flag();
    text.split(',')
        .map(|item| {
            let (x, w) = item.split_once(':').ok_or_else(|| {
                let form = match axis {
                    SeatAxis::Feet => "x:weight",
                    SeatAxis::FractionOfLength => "x/L:weight",
                };
                CliError::value(flag, format!("{} is not {form}", quote(item)))
            })?;
            let num = |v: &str| {
                v.trim()
                    .parse::<f64>()
                    .map_err(|_| CliError::value(flag, format!("{} is not a number", quote(v))))
            };
            let (x, weight) = (num(x)?, num(w)?);
            let x_ft = match axis {
                SeatAxis::Feet => x,
                SeatAxis::FractionOfLength if (0.0..=1.0).contains(&x) => x * length_ft,
                SeatAxis::FractionOfLength => {
                    return Err(CliError::value(
                        flag,
                        format!(
                            "{}: x/L must be 0 … 1 (0 the front end, 0.5 the centre, 1 the rear \
                             end), got {x}",
                            quote(item)
                        ),
                    ))
                }
            };
            Ok(Seat {
                location: Location::Point(x_ft),
                weight,
            })
        })
        .collect()
}

/// Free parameters of `flag` (`--order`, `--vary`): "fg,ng,ns" in any order.
pub fn parse_free(flag: &'static str, s: &str) -> Result<Vec<Parameter>, CliError> {
    s.split(',')
        .map(|k| {
            Parameter::from_key(k.trim())
                .filter(|p| Bounds::PAPER.of(*p).is_some())
                .ok_or_else(|| {
                    CliError::value(flag, format!("{} is not one of fg, ng, ns", quote(k)))
                })
        })
        .collect()
}

/// A track spectrum by name (`--track`): fra1 … fra6, erri_low, erri_high, power_law (with
/// `k`, `n`); the measured ones are the caller's (they need a profile).
pub fn library_spectrum(name: &str, k: f64, n: f64) -> Result<TrackSpectrum, CliError> {
    let s = match name {
        "power_law" => TrackSpectrum::PowerLaw { k, n },
        "erri_low" => TrackSpectrum::Erri {
            level: Disturbance::Low,
        },
        "erri_high" => TrackSpectrum::Erri {
            level: Disturbance::High,
        },
        // "fra" and one byte: an ASCII character, so [3..] is on a character boundary.
        f if f.starts_with("fra") && f.len() == 4 => TrackSpectrum::Fra {
            class: f[3..].parse().unwrap_or(0),
        },
        other => {
            return Err(railcar::InputError::new(
                "track",
                format!(
                    "--track {} is not one of fra1 … fra6, erri_low, erri_high, power_law, \
                     measured, measured_fit",
                    quote(other)
                ),
            )
            .into())
        }
    };
    s.validate()?;
    Ok(s)
}

/// `figure --width` 200 … 4000 and `--height` 150 … 4000 pixels.
pub fn check_figure_size(width: u32, height: u32) -> Result<(), CliError> {
    if (200..=4000).contains(&width) && (150..=4000).contains(&height) {
        Ok(())
    } else {
        Err(CliError::value(
            "figure",
            "--width must be 200–4000 and --height 150–4000 pixels",
        ))
    }
}

/// `generate-profile --points` 64 … 10⁷, `--spacing-ft` in (0, 100] and `--longest-ft` more
/// than two spacings.
pub fn check_generate(points: usize, spacing_ft: f64, longest_ft: f64) -> Result<(), CliError> {
    let ok = (64..=10_000_000).contains(&points)
        && spacing_ft > 0.0
        && spacing_ft <= 100.0
        && longest_ft > 2.0 * spacing_ft;
    if ok {
        Ok(())
    } else {
        Err(CliError::value(
            "generate-profile",
            "--points must be 64 … 10000000, --spacing-ft 0 … 100 and --longest-ft more than two \
             spacings",
        ))
    }
}
