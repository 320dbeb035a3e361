//! `railcar figure --model extended ID`: the extended car's figures (issue 11) as SVG or CSV,
//! the car built from --vehicle or --preset and every car and extended flag as for tf and
//! metrics ([`super::extended`]).

use super::args::{Cli, Command, UnitsArg};
use super::error::CliError;
use super::extended::{base_car, checked, speed_required, Speed, DEFAULT_TRACK_SPEED_MPH};
use super::parse::check_figure_size;
use railcar::figures::{extended_figure_plot, plot_csv, plot_svg, FigureId};
use railcar::{FigureSettings, Units};

/// Whether a figure of the extended car is the same at every speed (no delay in it).
fn speed_free(id: &str) -> bool {
    matches!(id, "modes" | "7" | "8")
}

/// Runs `figure` with --model extended. The speed (--speed, or the vehicle file's) sets the
/// axles' delay and a track's speed; --no-delay puts every axle in phase. A track input
/// without a speed runs at 110 mph; the paper's K f^-n and sine figures need --speed (or
/// --no-delay), except the figures that do not depend on it (modes, 7, 8).
pub fn figure(cli: &Cli) -> Result<String, CliError> {
    let Command::Figure {
        id,
        random,
        width,
        height,
        points,
        units,
        csv,
    } = &cli.command
    else {
        unreachable!("figure_ext::figure runs the figure command");
    };
    check_figure_size(*width, *height)?;
    FigureId::extended(id)?;
    let (car, speed) = base_car(cli, random.speed)?;
    let is_track = random.track.is_some() || random.profile.is_some();
    let (car_speed, track_speed) = match speed {
        Speed::At(v) => (Some(v), v),
        Speed::NoDelay(v) => (None, v),
        Speed::Unset if is_track => (Some(DEFAULT_TRACK_SPEED_MPH), DEFAULT_TRACK_SPEED_MPH),
        Speed::Unset if speed_free(id) => (None, DEFAULT_TRACK_SPEED_MPH),
        Speed::Unset => return Err(speed_required(&format!("figure {id}"))),
    };
    let car = checked(car, car_speed)?;
    let units = match units {
        UnitsArg::Us => Units::Us,
        UnitsArg::Si => Units::Si,
    };
    let settings = FigureSettings {
        points: *points,
        spectrum: random.random_at(track_speed)?,
        ..FigureSettings::default()
    };
    let plot = extended_figure_plot(id, &car, &settings, units)?;
    if *csv {
        return Ok(plot_csv(&plot));
    }
    plot_svg(&plot, (*width, *height)).map_err(|e| CliError::Figure(e.to_string()))
}
