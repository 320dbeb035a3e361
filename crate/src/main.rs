//! `railcar`: the command line over the numerical core, for scripting and batch studies.
//! Car flags are in the paper's US units; left out, they take the paper's values.

use clap::{Args, Parser, Subcommand, ValueEnum};
use railcar::den_hartog;
use railcar::figures::{figure_plot, plot_csv, plot_svg};
use railcar::log_space;
use railcar::profile::{
    analyse_profile, chord_measure, synthesize_profile, ChordCorrection, ImportOptions, LengthUnit,
    ProfileAnalysis, ProfileOptions, WelchOptions, Window,
};
use railcar::reproduce_paper;
use railcar::Response;
use railcar::Units;
use railcar::M_PER_FT;
use railcar::{check_points, transfer_curves, FigureSettings};
use railcar::{comfort_reaction, sperling_scale, sperling_wz, weighted_rms_m_s2};
use railcar::{cyclic_optimise, Bands, Bounds, Criterion, Objective, Seat};
use railcar::{joint_optimise, pareto_front, sensitivity, SENSITIVITY_STEP};
use railcar::{peaks, rms_acceleration, Peak};
use railcar::{Band, Input, PowerLawSpectrum, RandomInput};
use railcar::{CarParameters, InputError, Location, Parameter};
use railcar::{Disturbance, MeasuredSpectrum, TrackInput, TrackSpectrum};
use serde_json::json;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;

#[derive(Parser)]
#[command(
    name = "railcar",
    version,
    allow_negative_numbers = true,
    about = "Vertical suspension of a railroad car (Mixson & Steiner, NASA Langley, 1969)"
)]
struct Cli {
    #[command(flatten)]
    car: CarFlags,
    #[command(subcommand)]
    command: Command,
}

/// The car, in lb, ft and Hz.
#[derive(Args)]
struct CarFlags {
    /// Car weight W, lb
    #[arg(long, global = true, default_value_t = CarParameters::PAPER.car_weight_lb)]
    car_weight: f64,
    /// Transformer weight W_g, lb
    #[arg(long, global = true, default_value_t = CarParameters::PAPER.transformer_weight_lb)]
    transformer_weight: f64,
    /// Car length L, ft
    #[arg(long, global = true, default_value_t = CarParameters::PAPER.length_ft)]
    length: f64,
    /// Suspension point x_t from each car end, ft
    #[arg(long, global = true, default_value_t = CarParameters::PAPER.truck_ft)]
    truck: f64,
    /// Car bounce frequency f_s, Hz
    #[arg(long, global = true, default_value_t = CarParameters::PAPER.fs_hz)]
    fs: f64,
    /// Car first bending frequency f_B, Hz
    #[arg(long, global = true, default_value_t = CarParameters::PAPER.fb_hz)]
    fb: f64,
    /// Transformer frequency f_g, Hz
    #[arg(long, global = true, default_value_t = CarParameters::PAPER.fg_hz)]
    fg: f64,
    /// Transformer damping ratio n_g
    #[arg(long, global = true, default_value_t = CarParameters::PAPER.ng)]
    ng: f64,
    /// Car damping ratio n_s
    #[arg(long, global = true, default_value_t = CarParameters::PAPER.ns)]
    ns: f64,
}

impl CarFlags {
    fn parameters(&self) -> Result<CarParameters, InputError> {
        let p = CarParameters {
            car_weight_lb: self.car_weight,
            transformer_weight_lb: self.transformer_weight,
            length_ft: self.length,
            truck_ft: self.truck,
            fs_hz: self.fs,
            fb_hz: self.fb,
            fg_hz: self.fg,
            ng: self.ng,
            ns: self.ns,
        };
        p.validate()?;
        Ok(p)
    }
}

#[derive(Clone, Copy, ValueEnum)]
enum InputKind {
    Sine,
    Random,
}

#[derive(Clone, Copy, ValueEnum)]
enum UnitsArg {
    Us,
    Si,
}

#[derive(Clone, Copy, ValueEnum)]
enum CriterionArg {
    Peak,
    Rms,
    /// ISO 2631-1 weighted rms a_w (needs a track)
    Aw,
    /// Sperling's ride index (needs a track)
    Wz,
}

impl CriterionArg {
    fn criterion(&self) -> Criterion {
        match self {
            CriterionArg::Peak => Criterion::Peak,
            CriterionArg::Rms => Criterion::Rms,
            CriterionArg::Aw => Criterion::Aw,
            CriterionArg::Wz => Criterion::Wz,
        }
    }
}

/// Seats of a combined objective: "x:weight,…" with x in ft from one end.
fn parse_seats(s: &str) -> Result<Vec<Seat>, String> {
    s.split(',')
        .map(|item| {
            let (x, w) = item
                .split_once(':')
                .ok_or_else(|| format!("--seats: {item:?} is not x:weight"))?;
            let num = |v: &str| {
                v.trim()
                    .parse::<f64>()
                    .map_err(|_| format!("--seats: {v:?} is not a number"))
            };
            Ok(Seat {
                location: Location::Point(num(x)?),
                weight: num(w)?,
            })
        })
        .collect()
}

/// Free parameters: "fg,ng,ns" in any order.
fn parse_free(s: &str) -> Result<Vec<Parameter>, String> {
    s.split(',')
        .map(|k| {
            Parameter::from_key(k.trim())
                .filter(|p| Bounds::PAPER.of(*p).is_some())
                .ok_or_else(|| format!("{k:?} is not one of fg, ng, ns"))
        })
        .collect()
}

/// Track input and analysis band.
#[derive(Args)]
struct InputFlags {
    /// Track input: sine, or random roughness (K f^-n, or --track at --speed)
    #[arg(long, value_enum)]
    input: InputKind,
    #[command(flatten)]
    random: RandomFlags,
    /// Analysis band LO,HI in Hz (default 0,15 for peaks, 0,10 for rms)
    #[arg(long, value_parser = parse_band)]
    band: Option<Band>,
}

/// The random input: the paper's K f^-n (per unit K), or a track spectrum at a train speed.
#[derive(Args)]
struct RandomFlags {
    /// Slope n of the paper's K f^-n or of --track power_law (2.07 high, 2.64 middle estimate)
    #[arg(long, default_value_t = PowerLawSpectrum::HIGH.n)]
    n: f64,
    /// Track spectrum, absolute: fra1 … fra6 (US FRA classes), erri_low, erri_high (ERRI B176),
    /// power_law (K ν^-n with --k and --n), measured or measured_fit (--profile's spectrum or
    /// its fitted K ν^-n); left out, the paper's K f^-n per unit K (or measured with --profile)
    #[arg(long)]
    track: Option<String>,
    /// A measured profile, CSV of distance and elevation (see --distance-unit, --elevation-unit)
    #[arg(long)]
    profile: Option<PathBuf>,
    #[command(flatten)]
    analysis: AnalysisFlags,
    /// Level K of --track power_law, ft²·(cycle/ft)^(n−1)
    #[arg(long, default_value_t = 1e-6)]
    k: f64,
    /// Train speed for --track, mph
    #[arg(long, default_value_t = 110.0)]
    speed: f64,
}

/// How a measured profile is read and its spectrum estimated.
#[derive(Args)]
struct AnalysisFlags {
    /// Unit of the profile's distances
    #[arg(long, value_enum, default_value = "ft")]
    distance_unit: UnitArg,
    /// Unit of the profile's elevations
    #[arg(long, value_enum, default_value = "in")]
    elevation_unit: UnitArg,
    /// Points per Welch segment (default: a power of two ≤ N/8, 64 … 8192)
    #[arg(long)]
    segment: Option<usize>,
    /// Overlap of the Welch segments, 0 … 0.9
    #[arg(long, default_value_t = 0.5)]
    overlap: f64,
    /// Window of the Welch segments
    #[arg(long, value_enum, default_value = "hann")]
    window: WindowArg,
    /// The profile holds mid-chord offsets of a chord this long (ft; the paper's rod: 14): undo it
    #[arg(long)]
    chord_ft: Option<f64>,
    /// Wavelengths LO,HI in m of the K ν^-n fit
    #[arg(long, default_value = "1.5,100", value_parser = parse_pair)]
    fit_band: [f64; 2],
}

#[derive(Clone, Copy, ValueEnum)]
enum UnitArg {
    Ft,
    In,
    M,
    Mm,
}

#[derive(Clone, Copy, ValueEnum)]
enum WindowArg {
    Hann,
    Hamming,
    Rectangular,
}

impl AnalysisFlags {
    fn options(&self) -> ProfileOptions {
        let unit = |u: UnitArg| match u {
            UnitArg::Ft => LengthUnit::Ft,
            UnitArg::In => LengthUnit::In,
            UnitArg::M => LengthUnit::M,
            UnitArg::Mm => LengthUnit::Mm,
        };
        ProfileOptions {
            import: ImportOptions {
                distance_unit: unit(self.distance_unit),
                elevation_unit: unit(self.elevation_unit),
            },
            welch: WelchOptions {
                segment_points: self.segment,
                overlap: self.overlap,
                window: match self.window {
                    WindowArg::Hann => Window::Hann,
                    WindowArg::Hamming => Window::Hamming,
                    WindowArg::Rectangular => Window::Rectangular,
                },
            },
            chord: self.chord_ft.map(|b| ChordCorrection {
                chord_m: b * M_PER_FT,
                ..ChordCorrection::default()
            }),
            fit_band_m: self.fit_band,
        }
    }

    /// Reads and analyses `path`; the error names the file and the line.
    fn analyse(&self, path: &PathBuf) -> Result<ProfileAnalysis, String> {
        let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
        analyse_profile(&bytes, &self.options()).map_err(|e| format!("{}: {e}", path.display()))
    }
}

fn parse_pair(s: &str) -> Result<[f64; 2], String> {
    let (lo, hi) = s.split_once(',').ok_or("expected LO,HI")?;
    let num = |t: &str| {
        t.trim()
            .parse::<f64>()
            .map_err(|_| format!("{t:?} is not a number"))
    };
    Ok([num(lo)?, num(hi)?])
}

/// A track spectrum by name: fra1 … fra6, erri_low, erri_high, power_law (with k, n).
fn library_spectrum(name: &str, k: f64, n: f64) -> Result<TrackSpectrum, InputError> {
    let s = match name {
        "power_law" => TrackSpectrum::PowerLaw { k, n },
        "erri_low" => TrackSpectrum::Erri {
            level: Disturbance::Low,
        },
        "erri_high" => TrackSpectrum::Erri {
            level: Disturbance::High,
        },
        f if f.starts_with("fra") && f.len() == 4 => TrackSpectrum::Fra {
            class: f[3..].parse().unwrap_or(0),
        },
        other => {
            return Err(InputError::new(
                "track",
                format!(
                    "--track {other:?} is not one of fra1 … fra6, erri_low, erri_high, power_law, \
                     measured, measured_fit"
                ),
            ))
        }
    };
    s.validate()?;
    Ok(s)
}

impl RandomFlags {
    /// The track spectrum chosen, if any (reading and analysing --profile when needed).
    fn track(&self) -> Result<Option<TrackSpectrum>, String> {
        let name = match (&self.track, &self.profile) {
            (None, None) => return Ok(None),
            (None, Some(_)) => "measured",
            (Some(t), _) => t.as_str(),
        };
        if !name.starts_with("measured") {
            return library_spectrum(name, self.k, self.n)
                .map(Some)
                .map_err(|e| e.to_string());
        }
        let path = self
            .profile
            .as_ref()
            .ok_or_else(|| format!("--track {name} needs --profile FILE.csv"))?;
        let m = MeasuredSpectrum::from_analysis(&self.analysis.analyse(path)?);
        Ok(Some(if name == "measured_fit" {
            TrackSpectrum::power_law_from_si(m.k, m.n)
        } else {
            TrackSpectrum::Measured(Arc::new(m))
        }))
    }

    fn random(&self) -> Result<RandomInput, String> {
        let Some(spectrum) = self.track()? else {
            return PowerLawSpectrum::with_slope(self.n)
                .map(Into::into)
                .map_err(|e| e.to_string());
        };
        let t = TrackInput {
            spectrum,
            speed_mph: self.speed,
        };
        t.validate().map_err(|e| e.to_string())?;
        Ok(RandomInput::Track(t))
    }
}

impl InputFlags {
    fn input(&self) -> Result<Input, String> {
        match self.input {
            InputKind::Sine => Ok(Input::Sine),
            InputKind::Random => Ok(Input::Random(self.random.random()?)),
        }
    }
}

fn parse_band(s: &str) -> Result<Band, String> {
    let (lo, hi) = s.split_once(',').ok_or("expected LO,HI in Hz")?;
    let lo: f64 = lo
        .trim()
        .parse()
        .map_err(|_| format!("{lo:?} is not a number"))?;
    let hi: f64 = hi
        .trim()
        .parse()
        .map_err(|_| format!("{hi:?} is not a number"))?;
    Band::new(lo, hi).map_err(|e| e.to_string())
}

#[derive(Subcommand)]
enum Command {
    /// Acceleration transfer functions (Fig. 3) as CSV: f_hz,end,centre,transformer in g per ft
    Tf {
        #[arg(long, default_value_t = 0.0)]
        fmin: f64,
        #[arg(long, default_value_t = 15.0)]
        fmax: f64,
        #[arg(long, default_value_t = 301)]
        points: usize,
    },
    /// Peaks (value and frequency) and, for random input, rms at each location (per unit K for
    /// the paper's input; with a track, also ISO 2631-1 a_w and Sperling's W_z), as JSON
    Metrics {
        #[command(flatten)]
        input: InputFlags,
    },
    /// The paper's cyclic one-parameter-at-a-time optimisation, as JSON with its history
    Optimise {
        #[command(flatten)]
        input: InputFlags,
        #[arg(long, value_enum, default_value = "peak")]
        criterion: CriterionArg,
        /// end, centre, transformer or a distance along the car in ft
        #[arg(long, default_value = "end")]
        location: String,
        /// Seats of a combined objective, x:weight,… (x in ft); replaces --location
        #[arg(long)]
        seats: Option<String>,
        /// Parameters varied, in order
        #[arg(long, default_value = "fg,ng,ns")]
        order: String,
        /// Most cycles
        #[arg(long, default_value_t = 10)]
        cycles: usize,
        /// Optimise the parameters jointly (Nelder–Mead, several starts) beside the cyclic
        /// search, with the sensitivity at the optimum and Den Hartog's absorber for reference
        #[arg(long)]
        joint: bool,
    },
    /// The centre-versus-end Pareto front of a criterion over the varied parameters, as JSON
    Pareto {
        #[command(flatten)]
        input: InputFlags,
        #[arg(long, value_enum, default_value = "peak")]
        criterion: CriterionArg,
        /// Parameters varied
        #[arg(long, default_value = "fg,ng,ns")]
        vary: String,
        /// Designs on the front
        #[arg(long, default_value_t = 21)]
        points: usize,
    },
    /// The paper's study: every published value beside the computed one
    Reproduce {
        /// Print JSON instead of a table
        #[arg(long)]
        json: bool,
    },
    /// A track spectrum as CSV (nu_cycles_per_m, wavelength_m, psd_m2_per_cycle_per_m), or with
    /// --profile the measured profile's analysis (Welch PSD with its 95 % band, chord
    /// correction, K ν^-n fit, peaks) as CSV or --json
    Spectrum {
        #[command(flatten)]
        random: RandomFlags,
        /// Print the whole analysis as JSON (with --profile)
        #[arg(long)]
        json: bool,
        /// Spatial frequencies of a library spectrum, log-spaced over 0.002 … 2 cycles/m
        #[arg(long, default_value_t = 61)]
        points: usize,
    },
    /// A synthetic vertical profile drawn from a track spectrum (random phases), as CSV of
    /// distance_ft,elevation_in: test data for --profile
    GenerateProfile {
        /// fra1 … fra6, erri_low, erri_high, power_law (with --k, --n)
        #[arg(long, default_value = "fra4")]
        track: String,
        /// Level K of power_law, ft²·(cycle/ft)^(n−1)
        #[arg(long, default_value_t = 1e-6)]
        k: f64,
        /// Slope n of power_law
        #[arg(long, default_value_t = 2.0)]
        n: f64,
        /// Samples (a power of two is fastest)
        #[arg(long, default_value_t = 65_536)]
        points: usize,
        /// Sample spacing, ft
        #[arg(long, default_value_t = 1.0)]
        spacing_ft: f64,
        /// Seed of the random phases
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Write mid-chord offsets of a chord this long (ft) instead of the profile itself
        #[arg(long)]
        chord_ft: Option<f64>,
        /// Longest wavelength generated, ft (the FRA spectra hold up to 1000 ft)
        #[arg(long, default_value_t = 1000.0)]
        longest_ft: f64,
    },
    /// Draw one of the figures (3, 4, 5, 6, 7, 8, 9, 10a, 10b, 11, 12, 13a, 13b, 14) as SVG on stdout
    Figure {
        id: String,
        #[command(flatten)]
        random: RandomFlags,
        #[arg(long, default_value_t = 800)]
        width: u32,
        #[arg(long, default_value_t = 500)]
        height: u32,
        /// Values per sweep
        #[arg(long, default_value_t = 201)]
        points: usize,
        /// Display units
        #[arg(long, value_enum, default_value = "us")]
        units: UnitsArg,
        /// Write the figure's data as CSV instead of SVG
        #[arg(long)]
        csv: bool,
    },
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            // --help and --version.
            print!("{e}");
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            let text = e.to_string();
            eprintln!("{}", text.lines().next().unwrap_or("error: bad arguments"));
            return ExitCode::from(2);
        }
    };
    match run(&cli) {
        Ok(out) => {
            print!("{out}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}

fn peak_json(p: &Peak) -> serde_json::Value {
    json!({ "f_hz": p.f_hz, "value": p.value, "unbounded": p.value.is_none(), "at_band_edge": p.at_band_edge })
}

fn run(cli: &Cli) -> Result<String, String> {
    let p = cli.car.parameters().map_err(|e| e.to_string())?;
    match &cli.command {
        Command::Tf { fmin, fmax, points } => {
            let band = Band::new(*fmin, *fmax).map_err(|e| e.to_string())?;
            check_points("points", *points).map_err(|e| e.to_string())?;
            let c = transfer_curves(&p, band, *points);
            let mut out = String::from("f_hz,end,centre,transformer\n");
            for i in 0..c.f_hz.len() {
                out += &format!(
                    "{},{},{},{}\n",
                    c.f_hz[i], c.end[i], c.centre[i], c.transformer[i]
                );
            }
            Ok(out)
        }
        Command::Metrics { input } => {
            let inp = input.input()?;
            let peak_band = input.band.unwrap_or(Band::PEAKS);
            let rms_band = input.band.unwrap_or(Band::RMS);
            let r = Response::new(&p);
            let all = peaks(&r, &inp, peak_band, &Location::PAPER);
            let rms = match &inp {
                Input::Random(s) => Some(rms_acceleration(&r, s, rms_band, &Location::PAPER)),
                Input::Sine => None,
            };
            // The comfort indices, for a track at a speed (an absolute level).
            let comfort = match &inp {
                Input::Random(s @ RandomInput::Track(_)) => Some((
                    weighted_rms_m_s2(&r, s, rms_band, &Location::PAPER),
                    sperling_wz(&r, s, rms_band, &Location::PAPER),
                )),
                _ => None,
            };
            let locations: Vec<_> = Location::PAPER
                .iter()
                .enumerate()
                .map(|(i, loc)| {
                    let top = all[i]
                        .iter()
                        .max_by(|a, b| a.magnitude().total_cmp(&b.magnitude()));
                    json!({
                        "location": loc.name(),
                        "peak": top.map(peak_json),
                        "peaks": all[i].iter().map(peak_json).collect::<Vec<_>>(),
                        "rms_g": rms.as_ref().map(|v| v[i].rms_g),
                        "a_w_m_s2": comfort.as_ref().map(|c| c.0[i]),
                        "a_w_reaction": comfort.as_ref().and_then(|c| c.0[i]).map(comfort_reaction),
                        "wz": comfort.as_ref().map(|c| c.1[i]),
                        "wz_scale": comfort.as_ref().and_then(|c| c.1[i]).map(sperling_scale),
                    })
                })
                .collect();
            let units = match &inp {
                Input::Sine => "peak values in g per ft of track displacement",
                Input::Random(r) if r.is_absolute() => {
                    "peak values in g²/Hz, rms in g, a_w (ISO 2631-1) in m/s², W_z (Sperling)"
                }
                Input::Random(_) => "peak values in g²/Hz, rms in g, per unit K (ft²·Hz^(n−1))",
            };
            let out = json!({
                "input": inp.name(), "peak_band_hz": [peak_band.lo_hz, peak_band.hi_hz],
                "rms_band_hz": rms.as_ref().map(|_| [rms_band.lo_hz, rms_band.hi_hz]),
                "units": units, "locations": locations,
            });
            Ok(format!("{out:#}\n"))
        }
        Command::Optimise {
            input,
            criterion,
            location,
            seats,
            order,
            cycles,
            joint,
        } => {
            let location = Location::parse(location).map_err(|e| e.to_string())?;
            let mut obj = Objective::paper(input.input()?, criterion.criterion(), location);
            if let Some(b) = input.band {
                obj.band = b;
            }
            if let Some(seats) = seats {
                obj.seats = parse_seats(seats)?;
            }
            let order = parse_free(order).map_err(|e| format!("--order: {e}"))?;
            let json = if *joint {
                let res = joint_optimise(&obj, &p, &order, &Bounds::PAPER, &mut |_| {})
                    .map_err(|e| e.to_string())?;
                let bands = input
                    .band
                    .map_or(Bands::PAPER, |b| Bands { peak: b, rms: b });
                let sens = sensitivity(&obj, &bands, &res.optimum, &order, SENSITIVITY_STEP);
                json!({ "joint": res, "sensitivity": sens, "den_hartog": den_hartog(&p) })
            } else {
                let res = cyclic_optimise(&obj, &p, &order, &Bounds::PAPER, *cycles)
                    .map_err(|e| e.to_string())?;
                serde_json::to_value(&res).map_err(|e| e.to_string())?
            };
            Ok(format!("{json:#}\n"))
        }
        Command::Pareto {
            input,
            criterion,
            vary,
            points,
        } => {
            let mut obj = Objective::paper(input.input()?, criterion.criterion(), Location::Centre);
            if let Some(b) = input.band {
                obj.band = b;
            }
            let free = parse_free(vary).map_err(|e| format!("--vary: {e}"))?;
            let front = pareto_front(&obj, &p, &free, &Bounds::PAPER, *points, &mut |_| {})
                .map_err(|e| e.to_string())?;
            Ok(format!(
                "{:#}\n",
                serde_json::to_value(&front).map_err(|e| e.to_string())?
            ))
        }
        Command::Reproduce { json } => {
            let r = reproduce_paper();
            if *json {
                return Ok(format!(
                    "{:#}\n",
                    serde_json::to_value(&r).map_err(|e| e.to_string())?
                ));
            }
            let mut out = format!(
                "{:<14} {:<5} {:<12} {:<20} {:>9} {:>7} {:>6}\n",
                "input", "crit", "location", "parameter", "computed", "paper", "agrees"
            );
            for c in &r.cases {
                out += &format!(
                    "{:<14} {:<5} {:<12} {:<20} {:>9.4} {:>7} {:>6}\n",
                    c.input,
                    c.criterion,
                    c.location,
                    c.parameter,
                    c.computed,
                    c.paper,
                    if c.agrees() { "yes" } else { "NO" }
                );
            }
            Ok(out)
        }
        Command::Spectrum {
            random,
            json,
            points,
        } => spectrum(random, *json, *points),
        Command::GenerateProfile {
            track,
            k,
            n,
            points,
            spacing_ft,
            seed,
            chord_ft,
            longest_ft,
        } => generate_profile(
            &library_spectrum(track, *k, *n).map_err(|e| e.to_string())?,
            *points,
            *spacing_ft,
            *seed,
            *chord_ft,
            *longest_ft,
        ),
        Command::Figure {
            id,
            random,
            width,
            height,
            points,
            units,
            csv,
        } => {
            if !(200..=4000).contains(width) || !(150..=4000).contains(height) {
                return Err("figure: --width must be 200–4000 and --height 150–4000 pixels".into());
            }
            let units = match units {
                UnitsArg::Us => Units::Us,
                UnitsArg::Si => Units::Si,
            };
            let settings = FigureSettings {
                points: *points,
                spectrum: random.random()?,
                ..FigureSettings::default()
            };
            let plot = figure_plot(id, &p, &settings, units).map_err(|e| e.to_string())?;
            if *csv {
                return Ok(plot_csv(&plot));
            }
            plot_svg(&plot, (*width, *height))
        }
    }
}

/// `railcar spectrum`: a library spectrum's values, or a measured profile's analysis.
fn spectrum(random: &RandomFlags, json: bool, points: usize) -> Result<String, String> {
    if let Some(path) = &random.profile {
        let a = random.analysis.analyse(path)?;
        if json {
            let measured = MeasuredSpectrum::from_analysis(&a);
            let v = json!({ "analysis": a, "measured": measured });
            return Ok(format!("{v:#}\n"));
        }
        let psd = &a.psd;
        let corrected = a.corrected.as_ref();
        let mut out = String::from(
            "nu_cycles_per_m,wavelength_m,psd_m2_per_cycle_per_m,lower_95,upper_95,corrected\n",
        );
        let mut c = 0;
        for (i, (&nu, &p)) in psd
            .nu_cycles_per_m
            .iter()
            .zip(&psd.psd_m2_per_cycle_per_m)
            .enumerate()
        {
            let fixed = corrected.and_then(|c_psd| {
                (c_psd.trusted[i]).then(|| {
                    c += 1;
                    c_psd.psd.psd_m2_per_cycle_per_m[c - 1]
                })
            });
            out += &format!(
                "{nu},{},{p},{},{},{}\n",
                1.0 / nu,
                p * psd.lower_factor,
                p * psd.upper_factor,
                fixed.map_or(String::new(), |v| v.to_string())
            );
        }
        return Ok(out);
    }
    check_points("points", points).map_err(|e| e.to_string())?;
    let t = random
        .track()?
        .ok_or("spectrum: give --track NAME or --profile FILE.csv")?;
    let mut out = String::from("nu_cycles_per_m,wavelength_m,psd_m2_per_cycle_per_m\n");
    for nu in log_space(0.002, 2.0, points) {
        out += &format!("{nu},{},{}\n", 1.0 / nu, t.psd_m2_per_cycle_per_m(nu));
    }
    Ok(out)
}

/// `railcar generate-profile`: random-phase samples of a library spectrum, for wavelengths up
/// to `longest_ft`.
fn generate_profile(
    t: &TrackSpectrum,
    points: usize,
    spacing_ft: f64,
    seed: u64,
    chord_ft: Option<f64>,
    longest_ft: f64,
) -> Result<String, String> {
    let ok = (64..=10_000_000).contains(&points)
        && spacing_ft > 0.0
        && spacing_ft <= 100.0
        && longest_ft > 2.0 * spacing_ft;
    if !ok {
        return Err(
            "generate-profile: --points must be 64 … 10000000, --spacing-ft 0 … 100 \
                    and --longest-ft more than two spacings"
                .into(),
        );
    }
    let dx = spacing_ft * M_PER_FT;
    let nu_min = 1.0 / (longest_ft * M_PER_FT);
    let psd = |nu: f64| {
        if nu < nu_min {
            0.0
        } else {
            t.psd_m2_per_cycle_per_m(nu)
        }
    };
    let mut y = synthesize_profile(psd, points, dx, seed);
    if let Some(b) = chord_ft {
        y = chord_measure(&y, dx, b * M_PER_FT).map_err(|e| format!("--chord-ft: {e}"))?;
    }
    let mut out = String::with_capacity(24 * y.len());
    out += "distance_ft,elevation_in\n";
    for (i, v) in y.iter().enumerate() {
        out += &format!("{:.6},{:.6}\n", i as f64 * spacing_ft, v / 0.0254);
    }
    Ok(out)
}
