//! The command line's arguments: every command, flag and value parser (clap derive). The
//! values' own syntax is parsed by the plain functions of [`super::parse`], wrapped here for clap.

use super::parse::{parse_band, parse_fit_band};
use clap::{Args, Parser, Subcommand, ValueEnum};
use railcar::{Band, Criterion, PowerLawSpectrum};
use std::path::PathBuf;

/// `--band` for clap, which names the flag itself: the parser's message only.
fn clap_band(s: &str) -> Result<Band, String> {
    parse_band(s).map_err(|e| e.detail())
}

/// `--fit-band` for clap.
fn clap_fit_band(s: &str) -> Result<[f64; 2], String> {
    parse_fit_band(s).map_err(|e| e.detail())
}

#[derive(Parser)]
#[command(
    name = "railcar",
    version,
    allow_negative_numbers = true,
    about = "Vertical suspension of a railroad car (Mixson & Steiner, NASA Langley, 1969)"
)]
pub struct Cli {
    #[command(flatten)]
    pub car: CarFlags,
    #[command(flatten)]
    pub ext: ExtFlags,
    #[command(subcommand)]
    pub command: Command,
}

/// The car, in lb, ft and Hz; each left out takes the paper's value (Fig. 2: W = 153600 lb,
/// W_g = 13000 lb, L = 85 ft, x_t = 12.5 ft, f_s = 1 Hz, f_B = 5 Hz, f_g = 4.65 Hz, n_g = 0.18,
/// n_s = 0.085), or with --vehicle / --preset the file's or preset's.
#[derive(Args)]
pub struct CarFlags {
    /// Car weight W, lb
    #[arg(long, global = true)]
    pub car_weight: Option<f64>,
    /// Transformer weight W_g, lb
    #[arg(long, global = true)]
    pub transformer_weight: Option<f64>,
    /// Car length L, ft
    #[arg(long, global = true)]
    pub length: Option<f64>,
    /// Suspension point x_t from each car end, ft
    #[arg(long, global = true)]
    pub truck: Option<f64>,
    /// Car bounce frequency f_s, Hz
    #[arg(long, global = true)]
    pub fs: Option<f64>,
    /// Car first bending frequency f_B, Hz
    #[arg(long, global = true)]
    pub fb: Option<f64>,
    /// Transformer frequency f_g, Hz
    #[arg(long, global = true)]
    pub fg: Option<f64>,
    /// Transformer damping ratio n_g
    #[arg(long, global = true)]
    pub ng: Option<f64>,
    /// Car damping ratio n_s
    #[arg(long, global = true)]
    pub ns: Option<f64>,
}

/// Which model of the car.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ModelArg {
    /// The paper's 3-DOF car (bounce, bending, transformer; both trucks in phase)
    Paper,
    /// The extended car (issue 11): pitch, the axles' delays at --speed, bogies on a primary,
    /// bending damping, the transformer anywhere (docs/model.md §14)
    Extended,
}

/// A preset of the extended car.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PresetArg {
    /// The paper's car as the paper models it
    Paper,
    /// The paper's car with rigid pitch (r = L/√12) and the rear truck delayed at --speed
    #[value(name = "paper_pitch", alias = "paper_pitch_delay")]
    PaperPitch,
    /// The Manchester benchmark vehicle 1 (2-D vertical; Iwnicki 1998)
    #[value(alias = "manchester1")]
    Manchester,
}

/// The extended car's parameters beyond the paper's (with --model extended only), US units.
#[derive(Args)]
pub struct ExtFlags {
    /// The car model
    #[arg(long, global = true, value_enum, default_value = "paper")]
    pub model: ModelArg,
    /// Body pitch radius of gyration r, ft (default L/√12)
    #[arg(long, global = true)]
    pub pitch_radius: Option<f64>,
    /// Body bending (structural) damping ratio n_B (default 0)
    #[arg(long, global = true)]
    pub nb: Option<f64>,
    /// Transformer position x_g from the front end, ft (default L/2)
    #[arg(long, global = true)]
    pub transformer_x: Option<f64>,
    /// Weight of one bogie W_t, lb (default 0 = a massless bogie on a rigid primary)
    #[arg(long, global = true)]
    pub bogie_weight: Option<f64>,
    /// Bogie pitch radius of gyration r_t, ft
    #[arg(long, global = true)]
    pub bogie_radius: Option<f64>,
    /// Axle spacing (wheelbase) 2a, ft (default 0 = one input per truck)
    #[arg(long, global = true)]
    pub axle_spacing: Option<f64>,
    /// Primary suspension frequency f_p, Hz
    #[arg(long, global = true)]
    pub fp: Option<f64>,
    /// Primary damping ratio n_p
    #[arg(long, global = true)]
    pub np: Option<f64>,
    /// The body's measured free-free bending frequency, Hz (replaces --fb, which is the paper's
    /// parameter: its free-free frequency is 1.034 f_B)
    #[arg(long, global = true)]
    pub fb_free_free: Option<f64>,
    /// Delay off (V → ∞, every axle in phase: the paper's input) instead of --speed
    #[arg(long, global = true)]
    pub no_delay: bool,
    /// A vehicle file (JSON, "units": "us" or "si"; see `railcar vehicle`); flags given override it
    #[arg(long, global = true, conflicts_with = "preset")]
    pub vehicle: Option<PathBuf>,
    /// A preset of the extended car; flags given override it
    #[arg(long, global = true, value_enum)]
    pub preset: Option<PresetArg>,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum InputKind {
    Sine,
    Random,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum UnitsArg {
    Us,
    Si,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum CriterionArg {
    Peak,
    Rms,
    /// ISO 2631-1 weighted rms a_w (needs a track)
    Aw,
    /// Sperling's ride index (needs a track)
    Wz,
    /// W_b-weighted rms, EN 12299 / ISO 2631-4's vertical weighting (needs a track)
    Wb,
}

impl CriterionArg {
    pub fn criterion(&self) -> Criterion {
        match self {
            CriterionArg::Peak => Criterion::Peak,
            CriterionArg::Rms => Criterion::Rms,
            CriterionArg::Aw => Criterion::Aw,
            CriterionArg::Wz => Criterion::Wz,
            CriterionArg::Wb => Criterion::Wb,
        }
    }
}

/// Track input and analysis band.
#[derive(Args)]
pub struct InputFlags {
    /// Track input: sine, or random roughness (K f^-n, or --track at --speed)
    #[arg(long, value_enum)]
    pub input: InputKind,
    #[command(flatten)]
    pub random: RandomFlags,
    /// Analysis band LO,HI in Hz (default 0,15 for peaks, 0,10 for rms)
    #[arg(long, value_parser = clap_band)]
    pub band: Option<Band>,
}

/// The random input: the paper's K f^-n (per unit K), or a track spectrum at a train speed.
#[derive(Args)]
pub struct RandomFlags {
    /// Slope n of the paper's K f^-n or of --track power_law (2.07 high, 2.64 middle estimate)
    #[arg(long, default_value_t = PowerLawSpectrum::HIGH.n)]
    pub n: f64,
    /// Track spectrum, absolute: fra1 … fra6 (US FRA classes), erri_low, erri_high (ERRI B176),
    /// power_law (K ν^-n with --k and --n), measured or measured_fit (--profile's spectrum or
    /// its fitted K ν^-n); left out, the paper's K f^-n per unit K (or measured with --profile)
    #[arg(long)]
    pub track: Option<String>,
    /// A measured profile, CSV of distance and elevation (see --distance-unit, --elevation-unit)
    #[arg(long)]
    pub profile: Option<PathBuf>,
    #[command(flatten)]
    pub analysis: AnalysisFlags,
    /// Level K of --track power_law, ft²·(cycle/ft)^(n−1)
    #[arg(long, default_value_t = 1e-6)]
    pub k: f64,
    /// Train speed for --track, mph (default 110); with --model extended also the speed of the
    /// axles' delays
    #[arg(long)]
    pub speed: Option<f64>,
}

/// How a measured profile is read and its spectrum estimated.
#[derive(Args)]
pub struct AnalysisFlags {
    /// Unit of the profile's distances
    #[arg(long, value_enum, default_value = "ft")]
    pub distance_unit: UnitArg,
    /// Unit of the profile's elevations
    #[arg(long, value_enum, default_value = "in")]
    pub elevation_unit: UnitArg,
    /// Points per Welch segment (default: a power of two ≤ N/8, 64 … 8192)
    #[arg(long)]
    pub segment: Option<usize>,
    /// Overlap of the Welch segments, 0 … 0.9
    #[arg(long, default_value_t = 0.5)]
    pub overlap: f64,
    /// Window of the Welch segments
    #[arg(long, value_enum, default_value = "hann")]
    pub window: WindowArg,
    /// The profile holds mid-chord offsets of a chord this long (ft; the paper's rod: 14): undo it
    #[arg(long)]
    pub chord_ft: Option<f64>,
    /// Wavelengths LO,HI in m of the K ν^-n fit
    #[arg(long, default_value = "1.5,100", value_parser = clap_fit_band)]
    pub fit_band: [f64; 2],
}

#[derive(Clone, Copy, ValueEnum)]
pub enum UnitArg {
    Ft,
    In,
    M,
    Mm,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum WindowArg {
    Hann,
    Hamming,
    Rectangular,
}

#[derive(Subcommand)]
pub enum Command {
    /// Acceleration transfer functions (Fig. 3) as CSV: f_hz,end,centre,transformer in g per ft
    /// (with --model extended: f_hz,front_end,centre,rear_end,transformer at --speed)
    Tf {
        /// Train speed, mph, for the extended car's axle delays (required with --model extended
        /// unless --no-delay)
        #[arg(long)]
        speed: Option<f64>,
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
        /// end, centre, transformer or a distance along the car in ft (with --model extended:
        /// front_end or end, centre, rear_end or x in ft from the front end)
        #[arg(long, default_value = "end")]
        location: String,
        /// Seats of a combined objective, x:weight,… (x in ft); replaces --location
        #[arg(long)]
        seats: Option<String>,
        /// The same seats with x as a fraction x/L of the car length (the page's convention: 0
        /// the front end, 0.5 the centre, 1 the rear end), x/L:weight,…; replaces --location
        #[arg(long, conflicts_with = "seats")]
        seats_xl: Option<String>,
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
    /// (with --model extended the end is the worse of the front and rear ends)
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
    /// The car as a vehicle file (JSON) for --vehicle: the extended car of the flags, --preset
    /// or --vehicle, in US or SI units
    Vehicle {
        /// Units of the file written
        #[arg(long, value_enum, default_value = "us")]
        units: UnitsArg,
        /// A free-text name written into the file
        #[arg(long)]
        name: Option<String>,
        /// Train speed, mph, written into the file (the axles' delays)
        #[arg(long)]
        speed: Option<f64>,
    },
    /// A ride in the time domain (issue 13): the car run at --speed over a synthetic profile
    /// (--track), a measured one (--profile) or a defect (--defect), integrated exactly (state
    /// space, first-order hold). CSV of t_s and the acceleration at each location in g, or
    /// --json with ISO 2631-1 and EN 12299 (vertical) comfort indices per location
    Simulate {
        /// Train speed V, mph
        #[arg(long, default_value_t = 110.0)]
        speed: f64,
        /// A synthetic profile drawn from a library spectrum: fra1 … fra6, erri_low,
        /// erri_high, power_law (with --k, --n)
        #[arg(long)]
        track: Option<String>,
        /// Seed of the synthetic profile's random phases
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Length of the synthetic profile, ft (default: what --duration needs; --length is
        /// the car's length L)
        #[arg(long)]
        track_length: Option<f64>,
        /// Level K of --track power_law, ft²·(cycle/ft)^(n−1)
        #[arg(long, default_value_t = 1e-6)]
        k: f64,
        /// Slope n of --track power_law
        #[arg(long, default_value_t = 2.0)]
        n: f64,
        /// A measured profile, CSV of distance and elevation (see --distance-unit,
        /// --elevation-unit)
        #[arg(long)]
        profile: Option<PathBuf>,
        #[command(flatten)]
        analysis: AnalysisFlags,
        /// A discrete defect on level track, KIND,LENGTH_FT,DEPTH_IN: dip (a dipped joint),
        /// cosine (a cosine dip; negative depth: a bump) or step (down, over the length)
        #[arg(long)]
        defect: Option<String>,
        /// Ride duration, s (default: 60 s on --track, the whole --profile, the defect passed
        /// and 5 s more)
        #[arg(long)]
        duration: Option<f64>,
        /// Time step, s (default min(1/200 s, 1/(20 f_max), the profile's spacing / V))
        #[arg(long)]
        dt: Option<f64>,
        /// More body points, x ft from the front end, x,x,…
        #[arg(long)]
        at: Option<String>,
        /// Print the comfort indices per location as JSON instead of the histories
        #[arg(long)]
        json: bool,
        /// Draw one of the ride's figures as SVG instead: ride_history (the acceleration with
        /// C_Cz(t)), ride_rms (the 5-s rms values, a_ZP95, EN 12299's scale), ride_psd (the
        /// simulated PSD over the frequency domain's; a synthetic --track only)
        #[arg(long)]
        figure: Option<String>,
        /// The figure's location: front_end, centre, rear_end or transformer
        #[arg(long, default_value = "front_end")]
        figure_at: String,
        /// The figure's units (the PSD's g²/Hz or (m/s²)²/Hz, the speed's mph or km/h)
        #[arg(long, value_enum, default_value = "us")]
        units: UnitsArg,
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
