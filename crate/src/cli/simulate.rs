//! `railcar simulate` (issue 13): the car (paper model, or --model extended) run at --speed
//! over a synthetic profile (--track NAME --seed N --track-length FT), a measured one
//! (--profile FILE) or a discrete defect (--defect KIND,LENGTH_FT,DEPTH_IN); CSV of the
//! acceleration histories in g (t_s and one column per location) or --json with the comfort
//! indices per location.

use super::args::{AnalysisFlags, Cli, Command, ModelArg, UnitArg, UnitsArg};
use super::error::CliError;
use super::extended::{base_car, checked, Speed};
use super::parse::library_spectrum;

use railcar::extended::{ExtendedCar, ResponsePoint};
use railcar::figures::{plot_svg, ride_history_plot, ride_psd_plot, ride_rms_plot, RIDE_FIGURES};
use railcar::profile::{parse_profile_csv, ImportOptions, LengthUnit};
use railcar::simulation::{
    measured_profile, plan_ride, simulate, Defect, DefectKind, RidePlan, RideSource, SimCar,
};
use railcar::time_comfort::{mean_comfort_rating, time_comfort};
use railcar::{comfort_reaction, ride_study, CarParameters, RideCar, Units};
use railcar::{InputError, MAX_SPEED_MPH, M_PER_IN};
use serde_json::json;
use std::path::PathBuf;

/// The flags of `railcar simulate` (see args.rs).
pub struct SimulateArgs<'a> {
    pub speed: f64,
    pub track: &'a Option<String>,
    pub seed: u64,
    pub track_length: Option<f64>,
    pub k: f64,
    pub n: f64,
    pub profile: &'a Option<PathBuf>,
    pub analysis: &'a AnalysisFlags,
    pub defect: &'a Option<String>,
    pub duration: Option<f64>,
    pub dt: Option<f64>,
    pub at: &'a Option<String>,
    pub json: bool,
    pub figure: &'a Option<String>,
    pub figure_at: &'a str,
    pub units: UnitsArg,
}

/// The flag of a core field, for messages.
fn flag_of(field: &str) -> &'static str {
    match field {
        "speed" => "--speed",
        "duration" => "--duration",
        "dt" => "--dt",
        "length" => "--track-length",
        "defect_length" | "defect_depth" => "--defect",
        "location" => "--at",
        "track" => "--track",
        _ => "--model",
    }
}

fn flag_error(e: InputError) -> CliError {
    CliError::value(flag_of(&e.field), e.message)
}

/// `--defect KIND,LENGTH_FT,DEPTH_IN` (KIND dip, cosine or step; depth positive down).
pub fn parse_defect(s: &str) -> Result<Defect, CliError> {
    let bad = || {
        CliError::value(
            "--defect",
            format!(
                "must be KIND,LENGTH_FT,DEPTH_IN with KIND one of dip, cosine, step (e.g. \
                 dip,20,0.5), got {s:?}"
            ),
        )
    };
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let [kind, length, depth] = parts[..] else {
        return Err(bad());
    };
    let kind = DefectKind::from_key(kind).ok_or_else(bad)?;
    let num = |t: &str| t.parse::<f64>().ok().filter(|v| v.is_finite());
    let (Some(length_ft), Some(depth_in)) = (num(length), num(depth)) else {
        return Err(bad());
    };
    let d = Defect {
        kind,
        length_ft,
        depth_ft: depth_in * M_PER_IN / railcar::M_PER_FT,
        start_ft: 0.0,
    };
    d.validate().map_err(|e| {
        CliError::value(
            "--defect",
            format!(
                "{} (depth in inches: |depth| ≤ {} in)",
                e.message,
                railcar::simulation::MAX_DEFECT_DEPTH_FT * 12.0
            ),
        )
    })?;
    Ok(d)
}

/// `--at X,X,…`: body points x ft from the front end.
fn parse_at(s: &str) -> Result<Vec<ResponsePoint>, CliError> {
    s.split(',')
        .map(|t| {
            t.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .map(ResponsePoint::Body)
                .ok_or_else(|| {
                    CliError::value(
                        "--at",
                        format!("must be distances from the front end in ft, x,x,…, got {t:?}"),
                    )
                })
        })
        .collect()
}

/// The car of the flags: the paper's model, or the extended car at `speed` (its delays), or
/// with --no-delay every axle in phase.
enum FlagCar {
    Paper(CarParameters),
    Extended(ExtendedCar),
}

impl FlagCar {
    fn of(cli: &Cli, speed: f64) -> Result<FlagCar, CliError> {
        Ok(match cli.ext.model {
            ModelArg::Paper => FlagCar::Paper(cli.car.parameters()?),
            ModelArg::Extended => {
                let (car, s) = base_car(cli, Some(speed))?;
                FlagCar::Extended(match s {
                    Speed::NoDelay(_) => checked(car, None)?,
                    _ => checked(car, Some(speed))?,
                })
            }
        })
    }

    fn sim(&self) -> Result<SimCar, CliError> {
        match self {
            FlagCar::Paper(p) => SimCar::paper(p),
            FlagCar::Extended(e) => SimCar::extended(e),
        }
        .map_err(CliError::from)
    }

    fn ride(&self) -> RideCar<'_> {
        match self {
            FlagCar::Paper(p) => RideCar::Paper(p),
            FlagCar::Extended(e) => RideCar::Extended(e),
        }
    }
}

/// Buckets of a ride figure's history drawn by the CLI (its SVG is 1280 pixels wide).
const FIGURE_BUCKETS: usize = 1280;

/// `--figure`: the ride's figure `id` at `--figure-at` as SVG, laid out by the core from its
/// study ([`ride_study`]), 1280 × 794 as `railcar figure` draws.
fn ride_figure(
    a: &SimulateArgs,
    car: &FlagCar,
    source: &RideSource,
    id: &str,
) -> Result<String, CliError> {
    let ids: Vec<&str> = RIDE_FIGURES.iter().map(|f| f.as_str()).collect();
    if !ids.contains(&id) {
        return Err(CliError::value(
            "--figure",
            format!("the ride's figures are {}, got {id:?}", ids.join(", ")),
        ));
    }
    let names: Vec<String> = ResponsePoint::MAIN.iter().map(|p| p.name()).collect();
    let point = names.iter().position(|n| n == a.figure_at).ok_or_else(|| {
        CliError::value(
            "--figure-at",
            format!("one of {}, got {:?}", names.join(", "), a.figure_at),
        )
    })?;
    let study = ride_study(
        car.ride(),
        source,
        a.speed,
        a.duration,
        a.dt,
        FIGURE_BUCKETS,
        &mut |_| true,
    )
    .map_err(flag_error)?;
    let units = match a.units {
        UnitsArg::Us => Units::Us,
        UnitsArg::Si => Units::Si,
    };
    let plot = match id {
        "ride_history" => ride_history_plot(&study, point, units),
        "ride_rms" => ride_rms_plot(&study, point, units),
        _ => ride_psd_plot(&study, point, units),
    }
    .ok_or_else(|| {
        CliError::value(
            "--figure",
            "ride_psd needs a synthetic --track: a measured profile or a defect has no \
             spectrum to compare with",
        )
    })?;
    plot_svg(&plot, (1280, 794)).map_err(|e| CliError::Figure(e.to_string()))
}

/// `railcar simulate`, whichever model: its flags from the parsed command.
pub fn run_command(cli: &Cli) -> Result<String, CliError> {
    let Command::Simulate {
        speed,
        track,
        seed,
        track_length,
        k,
        n,
        profile,
        analysis,
        defect,
        duration,
        dt,
        at,
        json,
        figure,
        figure_at,
        units,
    } = &cli.command
    else {
        unreachable!("run_command is called for `railcar simulate` only")
    };
    run(
        cli,
        &SimulateArgs {
            speed: *speed,
            track,
            seed: *seed,
            track_length: *track_length,
            k: *k,
            n: *n,
            profile,
            analysis,
            defect,
            duration: *duration,
            dt: *dt,
            at,
            json: *json,
            figure,
            figure_at,
            units: *units,
        },
    )
}

/// Runs `railcar simulate`.
pub fn run(cli: &Cli, a: &SimulateArgs) -> Result<String, CliError> {
    if !(a.speed > 0.0 && a.speed <= MAX_SPEED_MPH) {
        return Err(CliError::value(
            "--speed",
            format!(
                "train speed V (mph) must be a number with 0 < value ≤ {MAX_SPEED_MPH}, got {}",
                a.speed
            ),
        ));
    }
    let flag_car = FlagCar::of(cli, a.speed)?;
    let car = flag_car.sim()?;
    let sources = [a.track.is_some(), a.profile.is_some(), a.defect.is_some()];
    if sources.iter().filter(|&&x| x).count() != 1 {
        return Err(CliError::value(
            "--track",
            "give one track: --track NAME (with --seed, --track-length), --profile FILE or \
             --defect KIND,LENGTH_FT,DEPTH_IN",
        ));
    }
    let source = if let Some(name) = a.track {
        let spectrum = library_spectrum(name, a.k, a.n).map_err(|e| match e {
            CliError::Input(e) => flag_error(e),
            other => other,
        })?;
        RideSource::Synthetic {
            spectrum,
            seed: a.seed,
            length_ft: a.track_length,
        }
    } else if let Some(path) = a.profile {
        let unit = |u: UnitArg| match u {
            UnitArg::Ft => LengthUnit::Ft,
            UnitArg::In => LengthUnit::In,
            UnitArg::M => LengthUnit::M,
            UnitArg::Mm => LengthUnit::Mm,
        };
        let opts = ImportOptions {
            distance_unit: unit(a.analysis.distance_unit),
            elevation_unit: unit(a.analysis.elevation_unit),
        };
        let bytes = std::fs::read(path).map_err(|e| CliError::file(path, e))?;
        let p = parse_profile_csv(&bytes, &opts).map_err(|e| CliError::file(path, e))?;
        RideSource::Measured(measured_profile(&p).map_err(|e| CliError::file(path, e))?)
    } else {
        RideSource::Defect(parse_defect(a.defect.as_deref().unwrap_or_default())?)
    };
    if let Some(id) = a.figure {
        return ride_figure(a, &flag_car, &source, id);
    }
    let RidePlan { profile, settings } =
        plan_ride(&car, &source, a.speed, a.duration, a.dt).map_err(flag_error)?;
    let duration = settings.duration_s;
    let mut points = ResponsePoint::MAIN.to_vec();
    if let Some(at) = a.at {
        points.extend(parse_at(at)?);
    }
    let h = simulate(&car, &profile, &points, &settings).map_err(flag_error)?;
    let names: Vec<String> = points.iter().map(|p| p.name()).collect();
    if !a.json {
        let mut out = String::with_capacity(h.len() * 16 * (points.len() + 1));
        out += "t_s";
        for n in &names {
            out.push(',');
            out += n;
        }
        out.push('\n');
        for j in 0..h.len() {
            out += &format!("{}", h.time_s(j));
            for acc in &h.acceleration_g {
                out += &format!(",{}", acc[j]);
            }
            out.push('\n');
        }
        return Ok(out);
    }
    let mut locations = serde_json::Map::new();
    for (name, acc) in names.iter().zip(&h.acceleration_g) {
        let c = time_comfort(acc, h.dt_s);
        locations.insert(
            name.clone(),
            json!({
                "rms_g": c.rms_g,
                "a_w_m_s2": c.a_w_m_s2,
                "mtvv_m_s2": c.mtvv_m_s2,
                "vdv_m_s1_75": c.vdv_m_s1_75,
                "crest_factor": c.crest_factor,
                "cc_z_p95_m_s2": c.cc_z_p95_m_s2,
                "n_mv_z": c.n_mv_z,
                "n_mv_z_rating": mean_comfort_rating(c.n_mv_z),
                "iso2631_reaction": comfort_reaction(c.a_w_m_s2),
            }),
        );
    }
    let out = json!({
        "model": match cli.ext.model { ModelArg::Paper => "paper", ModelArg::Extended => "extended" },
        "speed_mph": a.speed,
        "duration_s": duration,
        "dt_s": h.dt_s,
        "samples": h.len(),
        "locations": locations,
        "note": "n_mv_z is the vertical term 6·a_ZP95 (W_b) of EN 12299's mean comfort N_MV; its \
                 longitudinal and lateral terms need a model with those motions, which this \
                 vertical model lacks, so N_MV ≥ n_mv_z",
    });
    Ok(serde_json::to_string_pretty(&out)? + "\n")
}
