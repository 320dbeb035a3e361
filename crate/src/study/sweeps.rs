//! The data behind the paper's figures: transfer functions (Fig. 3), peak curves and maximum
//! functions against a varied parameter (Figs. 4–6 for sine input, Fig. 9 for random), rms
//! curves (Figs. 10–11), the roughness spectra (Figs. 7–8), and the new comfort figures: rms,
//! a_w and W_z along the car (Fig. 13) and comfort against speed (Fig. 14).

use crate::analysis::weighted_rms_m_s2;
use crate::analysis::{
    peaks, rms_acceleration, rms_acceleration_at_tol, weighted_rms, Peak, RMS_REL_TOL,
};
use crate::car::Response;
use crate::car::{mode_shape, CarParameters, Location, Parameter, CENTRE_SHAPE};
use crate::design::{Criterion, Objective, X_TOL};
use crate::error::InputError;
use crate::excitation::{roughness_family, Band, Input, PowerLawSpectrum, RandomInput};
use crate::excitation::{standard_spectra, TrackInput, TrackSpectrum};
use crate::numeric::{lin_space, log_space, sort_by_f64_key, sort_f64};
use crate::numeric::{refine_scanned_minimum, Minimum1d};
use serde::{Deserialize, Serialize};

/// Most points accepted for one curve or sweep.
pub const MAX_POINTS: usize = 20_000;

/// Checks a requested number of points, 2 ≤ points ≤ [`MAX_POINTS`].
pub fn check_points(field: &str, points: usize) -> Result<(), InputError> {
    if (2..=MAX_POINTS).contains(&points) {
        Ok(())
    } else {
        Err(InputError::new(
            field,
            format!("number of points must be between 2 and {MAX_POINTS}, got {points}"),
        ))
    }
}

/// Figure 3: acceleration transfer functions (g per ft of track displacement) against frequency.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TransferCurves {
    pub f_hz: Vec<f64>,
    pub end: Vec<f64>,
    pub centre: Vec<f64>,
    pub transformer: Vec<f64>,
}

/// The transfer functions at the paper's three locations at `points` frequencies over `band`.
pub fn transfer_curves(p: &CarParameters, band: Band, points: usize) -> TransferCurves {
    let r = Response::new(p);
    let f_hz = lin_space(band.lo_hz, band.hi_hz, points);
    let mut out = TransferCurves {
        end: Vec::with_capacity(points),
        centre: Vec::with_capacity(points),
        transformer: Vec::with_capacity(points),
        f_hz: Vec::new(),
    };
    for &f in &f_hz {
        let [e, c, t] = r.transfer_functions3(f);
        out.end.push(e);
        out.centre.push(c);
        out.transformer.push(t);
    }
    out.f_hz = f_hz;
    out
}

/// A varied parameter and its range.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sweep {
    pub parameter: Parameter,
    pub from: f64,
    pub to: f64,
    pub points: usize,
    /// Refine each minimiser by Brent's method (else the best sweep value, for a quick draft).
    pub refine_minimum: bool,
}

impl Sweep {
    pub fn values(&self) -> Vec<f64> {
        lin_space(self.from, self.to, self.points)
    }

    /// Checks the range against the parameter's own limits (with the rest of `base`).
    pub fn validate(&self, base: &CarParameters) -> Result<(), InputError> {
        check_points("points", self.points)?;
        base.set(self.parameter, self.from)?;
        base.set(self.parameter, self.to)?;
        if self.to <= self.from {
            return Err(InputError::new(
                self.parameter.key(),
                format!(
                    "sweep of {} must end above its start {}, got {}",
                    self.parameter.label(),
                    self.from,
                    self.to
                ),
            ));
        }
        Ok(())
    }
}

/// One peak traced against the varied parameter: a "peak acceleration curve" (Fig. 4).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PeakCurve {
    /// The median frequency of the peak over the sweep, Hz: the paper names its curves so
    /// ("the 1, 4.5 and 5.5 cps peaks").
    pub near_hz: f64,
    /// True for the value at an end of the band rather than an interior maximum.
    pub at_band_edge: bool,
    /// The peak's frequency at each sweep value (`None` where this peak does not exist).
    pub f_hz: Vec<Option<f64>>,
    /// Its value at each sweep value (`None` where absent or unbounded).
    pub value: Vec<Option<f64>>,
}

/// Every peak curve and the maximum function at one location.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LocationPeaks {
    pub location: Location,
    pub curves: Vec<PeakCurve>,
    /// The maximum function: the largest peak at each sweep value (`None` if unbounded).
    pub maximum: Vec<Option<f64>>,
    /// Which curve gives the maximum at each sweep value.
    pub maximum_curve: Vec<Option<usize>>,
    /// The minimiser of the maximum function within the sweep range.
    pub minimum: Minimum1d,
}

/// Figures 4, 5, 6 (sine) and 9 (random): peak curves against a varied parameter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PeakSweep {
    pub sweep: Sweep,
    pub input: Input,
    pub band: Band,
    pub values: Vec<f64>,
    pub locations: Vec<LocationPeaks>,
}

/// Traces every peak of `input`'s response over `band` at each location as `sweep` varies.
/// Peaks are joined into curves by nearest frequency from one sweep value to the next.
pub fn peak_sweep(
    base: &CarParameters,
    input: &Input,
    band: Band,
    sweep: &Sweep,
    locations: &[Location],
) -> PeakSweep {
    let values = sweep.values();
    let all: Vec<Vec<Vec<Peak>>> = values
        .iter()
        .map(|&x| {
            peaks(
                &Response::new(&sweep.parameter.with(base, x)),
                input,
                band,
                locations,
            )
        })
        .collect();
    peak_sweep_of(
        input,
        band,
        sweep,
        values,
        locations,
        &all,
        |_, location| {
            let obj = Objective {
                input: input.clone(),
                criterion: Criterion::Peak,
                location,
                band,
                seats: Vec::new(),
            };
            move |x: f64| obj.evaluate(&sweep.parameter.with(base, x))
        },
    )
}

/// A peak sweep from the peaks found at each sweep value (`all[value][location]`), of either
/// car model: per location, the peaks joined into curves ([`trace_curves`]), the maximum
/// function ([`maximum_function`]) and its minimiser ([`refine_minimum`]) of the largest peak
/// `objective(location index, location)(x)`.
pub(super) fn peak_sweep_of<F: FnMut(f64) -> f64>(
    input: &Input,
    band: Band,
    sweep: &Sweep,
    values: Vec<f64>,
    locations: &[Location],
    all: &[Vec<Vec<Peak>>],
    objective: impl Fn(usize, Location) -> F,
) -> PeakSweep {
    let locations = locations
        .iter()
        .enumerate()
        .map(|(li, &location)| {
            let per_value: Vec<&[Peak]> = all.iter().map(|v| v[li].as_slice()).collect();
            let curves = trace_curves(&per_value);
            let (maximum, maximum_curve) = maximum_function(&curves, &per_value);
            let minimum = refine_minimum(
                objective(li, location),
                &values,
                &maximum,
                sweep.refine_minimum,
            );
            LocationPeaks {
                location,
                curves,
                maximum,
                maximum_curve,
                minimum,
            }
        })
        .collect();
    PeakSweep {
        sweep: *sweep,
        input: input.clone(),
        band,
        values,
        locations,
    }
}

/// Joins the peaks found at successive sweep values into curves: each peak continues the curve
/// whose last frequency is nearest (within 30 %), the closest pairs first; the rest start new
/// curves.
pub(super) fn trace_curves(per_value: &[&[Peak]]) -> Vec<PeakCurve> {
    let n = per_value.len();
    let mut curves: Vec<PeakCurve> = Vec::new();
    let mut last_f: Vec<f64> = Vec::new();
    for (i, peaks) in per_value.iter().enumerate() {
        let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
        for (pi, p) in peaks.iter().enumerate() {
            for (ci, &lf) in last_f.iter().enumerate() {
                let d = (p.f_hz - lf).abs() / lf.max(p.f_hz).max(1e-9);
                if d < 0.3 && curves[ci].at_band_edge == p.at_band_edge {
                    pairs.push((d, pi, ci));
                }
            }
        }
        sort_by_f64_key(&mut pairs, |p| p.0);
        let mut peak_used = vec![false; peaks.len()];
        let mut curve_used = vec![false; curves.len()];
        for (_, pi, ci) in pairs {
            if peak_used[pi] || curve_used[ci] {
                continue;
            }
            peak_used[pi] = true;
            curve_used[ci] = true;
            curves[ci].f_hz[i] = Some(peaks[pi].f_hz);
            curves[ci].value[i] = peaks[pi].value;
            last_f[ci] = peaks[pi].f_hz;
        }
        for (_, p) in peaks.iter().enumerate().filter(|(pi, _)| !peak_used[*pi]) {
            let mut c = PeakCurve {
                near_hz: p.f_hz,
                at_band_edge: p.at_band_edge,
                f_hz: vec![None; n],
                value: vec![None; n],
            };
            c.f_hz[i] = Some(p.f_hz);
            c.value[i] = p.value;
            curves.push(c);
            last_f.push(p.f_hz);
        }
    }
    for c in &mut curves {
        let mut fs: Vec<f64> = c.f_hz.iter().flatten().copied().collect();
        sort_f64(&mut fs);
        c.near_hz = fs.get(fs.len() / 2).copied().unwrap_or(c.near_hz);
    }
    sort_by_f64_key(&mut curves, |c| c.near_hz);
    curves
}

/// The largest peak at each sweep value and the curve it belongs to.
pub(super) fn maximum_function(
    curves: &[PeakCurve],
    per_value: &[&[Peak]],
) -> (Vec<Option<f64>>, Vec<Option<usize>>) {
    per_value
        .iter()
        .enumerate()
        .map(|(i, peaks)| {
            let top = peaks
                .iter()
                .max_by(|a, b| a.magnitude().total_cmp(&b.magnitude()));
            let Some(top) = top else {
                return (Some(0.0), None);
            };
            let curve = curves.iter().position(|c| c.f_hz[i] == Some(top.f_hz));
            (top.value, curve)
        })
        .unzip()
}

/// The minimum of a swept objective: the best sweep value, refined by Brent's method between
/// its neighbours to a hundredth of the sweep step (at least [`X_TOL`]); the flat range is read
/// off the sweep.
pub(super) fn refine_minimum(
    objective: impl FnMut(f64) -> f64,
    xs: &[f64],
    ys: &[Option<f64>],
    refine: bool,
) -> Minimum1d {
    let ys: Vec<f64> = ys.iter().map(|v| v.unwrap_or(f64::INFINITY)).collect();
    let step = (xs[xs.len() - 1] - xs[0]).abs() / (xs.len() - 1).max(1) as f64;
    refine_scanned_minimum(objective, xs, &ys, refine.then(|| X_TOL.max(0.01 * step)))
}

/// rms acceleration against the varied parameter at one location.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LocationRms {
    pub location: Location,
    /// A_rms in g (per unit K^½ for the paper's input) at each sweep value (`None` if
    /// unbounded).
    pub rms_g: Vec<Option<f64>>,
    pub minimum: Minimum1d,
}

/// Figures 10 (a: f_g, b: n_g) and 11 (n_s): rms acceleration against a varied parameter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RmsSweep {
    pub sweep: Sweep,
    pub spectrum: RandomInput,
    pub band: Band,
    pub values: Vec<f64>,
    pub locations: Vec<LocationRms>,
}

pub fn rms_sweep(
    base: &CarParameters,
    spectrum: &RandomInput,
    band: Band,
    sweep: &Sweep,
    locations: &[Location],
) -> RmsSweep {
    rms_sweep_at_tol(base, spectrum, band, sweep, locations, RMS_REL_TOL)
}

/// [`rms_sweep`] with the sweep's integrals to the relative tolerance `rel_tol` (the figures'
/// [`crate::study::FIGURE_REL_TOL`]); the minimisers are refined at the full
/// [`RMS_REL_TOL`] as in [`rms_sweep`].
pub fn rms_sweep_at_tol(
    base: &CarParameters,
    spectrum: &RandomInput,
    band: Band,
    sweep: &Sweep,
    locations: &[Location],
    rel_tol: f64,
) -> RmsSweep {
    let values = sweep.values();
    let all: Vec<Vec<Option<f64>>> = values
        .iter()
        .map(|&x| {
            let r = Response::new(&sweep.parameter.with(base, x));
            rms_acceleration_at_tol(&r, spectrum, band, locations, rel_tol)
                .into_iter()
                .map(|v| v.rms_g)
                .collect()
        })
        .collect();
    rms_sweep_of(
        spectrum,
        band,
        sweep,
        values,
        locations,
        &all,
        |_, location| {
            let obj = Objective {
                input: Input::Random(spectrum.clone()),
                criterion: Criterion::Rms,
                location,
                band,
                seats: Vec::new(),
            };
            move |x: f64| obj.evaluate(&sweep.parameter.with(base, x))
        },
    )
}

/// An rms sweep from the A_rms found at each sweep value (`all[value][location]`), of either
/// car model: per location, its curve and the minimiser ([`refine_minimum`]) of
/// `objective(location index, location)(x)`.
pub(super) fn rms_sweep_of<F: FnMut(f64) -> f64>(
    spectrum: &RandomInput,
    band: Band,
    sweep: &Sweep,
    values: Vec<f64>,
    locations: &[Location],
    all: &[Vec<Option<f64>>],
    objective: impl Fn(usize, Location) -> F,
) -> RmsSweep {
    let locations = locations
        .iter()
        .enumerate()
        .map(|(li, &location)| {
            let rms_g: Vec<Option<f64>> = all.iter().map(|v| v[li]).collect();
            let minimum = refine_minimum(
                objective(li, location),
                &values,
                &rms_g,
                sweep.refine_minimum,
            );
            LocationRms {
                location,
                rms_g,
                minimum,
            }
        })
        .collect();
    RmsSweep {
        sweep: *sweep,
        spectrum: spectrum.clone(),
        band,
        values,
        locations,
    }
}

/// Figure 7: roughness spectra over spatial frequency and wavelength. For the paper's input,
/// K ν^(−n) for the family of slopes it found in measured surfaces (n from 2.0 to 4.1) and its
/// two chosen inputs, all through one point; for a track input, the standard spectra of
/// [`standard_spectra`] at their published levels and the chosen one.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RoughnessCurves {
    pub nu_cycles_per_ft: Vec<f64>,
    pub wavelength_ft: Vec<f64>,
    /// Each curve's name and values, ft² per (cycle/ft).
    pub curves: Vec<(String, Vec<f64>)>,
    /// Index in `curves` of the chosen spectrum, drawn bold (track input only).
    pub chosen: Option<usize>,
}

/// The slopes drawn in Fig. 7: the range the paper reports (2.0–4.1) and its two inputs.
pub const FIGURE7_SLOPES: [f64; 5] = [2.0, 2.07, 2.64, 3.0, 4.1];
/// Spatial frequency where every Fig. 7 curve passes through the same value, cycles/ft.
pub const FIGURE7_NU_REF: f64 = 0.01;
/// Value of every Fig. 7 curve at [`FIGURE7_NU_REF`], ft²/(cycle/ft).
pub const FIGURE7_PSD_REF: f64 = 1.0;

pub fn roughness_curves(spectrum: &RandomInput, points: usize) -> RoughnessCurves {
    let nu = log_space(1e-3, 1.0, points);
    let wavelength_ft = nu.iter().map(|v| 1.0 / v).collect();
    let curve = |t: &TrackSpectrum| nu.iter().map(|&v| t.psd_ft2_per_cycle_per_ft(v)).collect();
    let (curves, chosen) = match spectrum {
        RandomInput::Paper(_) => {
            let family = roughness_family(&FIGURE7_SLOPES, &nu, FIGURE7_NU_REF, FIGURE7_PSD_REF);
            let named = FIGURE7_SLOPES
                .iter()
                .zip(family)
                .map(|(n, c)| (format!("n = {n}"), c))
                .collect();
            (named, None)
        }
        RandomInput::Track(t) => {
            let mut named: Vec<(String, Vec<f64>)> = standard_spectra()
                .iter()
                .filter(|s| **s != t.spectrum)
                .map(|s| (s.label(), curve(s)))
                .collect();
            named.push((
                format!("chosen: {}", t.spectrum.label()),
                curve(&t.spectrum),
            ));
            let i = named.len() - 1;
            (named, Some(i))
        }
    };
    RoughnessCurves {
        wavelength_ft,
        curves,
        chosen,
        nu_cycles_per_ft: nu,
    }
}

/// Figure 8: temporal input spectra φ(f) against frequency in Hz: the paper's two inputs
/// φ(f) = K f^(−n) (K = 1) and the chosen slope; or, for a track input, the chosen track at
/// the chosen speed and at the paper's 114 and 160 mph for comparison.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct InputSpectra {
    pub f_hz: Vec<f64>,
    /// Each curve's name and values, ft²/Hz (per unit K for the paper's input).
    pub curves: Vec<(String, Vec<f64>)>,
    /// Index in `curves` of the input the other figures use.
    pub chosen: usize,
}

/// The paper's speeds: the Metroliner's 114 mph and the 160 mph wanted (Introduction).
pub const PAPER_SPEEDS_MPH: [f64; 2] = [114.0, 160.0];

/// `speed` writes a speed in mph as the legend shows it (mph or km/h).
pub fn input_spectra(
    spectrum: &RandomInput,
    band: Band,
    points: usize,
    speed: impl Fn(f64) -> String,
) -> InputSpectra {
    let f_hz = log_space(band.lo_hz.max(band.hi_hz * 1e-3), band.hi_hz, points);
    let curve = |r: &RandomInput| f_hz.iter().map(|&f| r.psd_ft2_per_hz(f)).collect();
    let mut curves: Vec<(String, Vec<f64>)> = Vec::new();
    let chosen = match spectrum {
        RandomInput::Paper(s) => {
            for (name, p) in [
                ("high estimate", PowerLawSpectrum::HIGH),
                ("middle estimate", PowerLawSpectrum::MIDDLE),
            ] {
                curves.push((format!("{name}, n = {}", p.n), curve(&p.into())));
            }
            match [PowerLawSpectrum::HIGH.n, PowerLawSpectrum::MIDDLE.n]
                .iter()
                .position(|&n| n == s.n)
            {
                Some(i) => i,
                None => {
                    curves.push((format!("chosen input, n = {}", s.n), curve(spectrum)));
                    2
                }
            }
        }
        RandomInput::Track(t) => {
            for v in PAPER_SPEEDS_MPH.into_iter().filter(|&v| v != t.speed_mph) {
                let at = RandomInput::Track(TrackInput {
                    speed_mph: v,
                    ..t.clone()
                });
                curves.push((
                    format!("{} at {}", t.spectrum.label(), speed(v)),
                    curve(&at),
                ));
            }
            curves.push((
                format!("chosen: {} at {}", t.spectrum.label(), speed(t.speed_mph)),
                curve(spectrum),
            ));
            curves.len() - 1
        }
    };
    InputSpectra {
        f_hz,
        curves,
        chosen,
    }
}

/// The new Figure 12: rms acceleration against train speed for one track spectrum.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpeedSweep {
    pub spectrum: TrackSpectrum,
    pub band: Band,
    pub speeds_mph: Vec<f64>,
    /// Per location, A_rms in g (per unit K^½ for a power law of unit K) at each speed.
    pub rms_g: Vec<(Location, Vec<Option<f64>>)>,
}

/// The speed range of Figure 12, mph.
pub const SPEED_RANGE_MPH: [f64; 2] = [20.0, 200.0];

pub fn speed_sweep(
    p: &CarParameters,
    spectrum: &TrackSpectrum,
    band: Band,
    speeds_mph: &[f64],
    locations: &[Location],
) -> SpeedSweep {
    let rms = across_speeds(p, spectrum, speeds_mph, &|r, input| {
        rms_acceleration(r, input, band, locations)
            .into_iter()
            .map(|x| x.rms_g)
            .collect()
    });
    SpeedSweep {
        spectrum: spectrum.clone(),
        band,
        speeds_mph: speeds_mph.to_vec(),
        rms_g: locations.iter().copied().zip(rms).collect(),
    }
}

/// `value` (one number per location, `None` if unbounded) for the car `p` on the track at each
/// speed, regrouped per location.
fn across_speeds(
    p: &CarParameters,
    spectrum: &TrackSpectrum,
    speeds_mph: &[f64],
    value: &dyn Fn(&Response, &RandomInput) -> Vec<Option<f64>>,
) -> Vec<Vec<Option<f64>>> {
    let r = Response::new(p);
    let per_speed: Vec<Vec<Option<f64>>> = speeds_mph
        .iter()
        .map(|&v| {
            let input = RandomInput::Track(TrackInput {
                spectrum: spectrum.clone(),
                speed_mph: v,
            });
            value(&r, &input)
        })
        .collect();
    let locations = per_speed.first().map_or(0, Vec::len);
    (0..locations)
        .map(|i| per_speed.iter().map(|v| v[i]).collect())
        .collect()
}

/// The mean square of a weighted acceleration at every point along the car (Fig. 13) and on
/// the transformer, g² (unit weighting: rms², W_k: a_w², B_z: Sperling's).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SeatCurve {
    pub x_ft: Vec<f64>,
    pub mean_square_g2: Vec<f64>,
    pub transformer_g2: f64,
}

/// Fig. 13's data at `points` positions from x = 0 to L, for one frequency weighting. The
/// body's motion A + φ(x) B is linear in the shape φ(x), so the mean square is a quadratic
/// a + bφ + cφ² in it: three integrals (at φ = 1, the end; φ = 1 − π/2, the centre; φ = 0) give
/// it exactly at every seat. `None` when the response is unbounded.
pub fn seat_curve(
    p: &CarParameters,
    input: &RandomInput,
    band: Band,
    points: usize,
    weighting: &dyn Fn(f64) -> f64,
) -> Option<SeatCurve> {
    let l = p.length_ft;
    // φ(x) = 1 − (π/2) sin(πx/L) vanishes at sin(πx/L) = 2/π.
    let x0 = l * (2.0 / std::f64::consts::PI).asin() / std::f64::consts::PI;
    let locations = [
        Location::End,
        Location::Centre,
        Location::Point(x0),
        Location::Transformer,
    ];
    let ms: Vec<f64> = weighted_rms(&Response::new(p), input, band, &locations, weighting)
        .iter()
        .map(|a| a.rms_g.map(|g| g * g))
        .collect::<Option<_>>()?;
    let (m1, mc, a) = (ms[0], ms[1], ms[2]);
    let pc = CENTRE_SHAPE;
    let c = ((mc - a) - pc * (m1 - a)) / (pc * pc - pc);
    let b = m1 - a - c;
    let x_ft = lin_space(0.0, l, points);
    let mean_square_g2 = x_ft
        .iter()
        .map(|&x| {
            let phi = mode_shape(x / l);
            (a + b * phi + c * phi * phi).max(0.0)
        })
        .collect();
    Some(SeatCurve {
        x_ft,
        mean_square_g2,
        transformer_g2: ms[3],
    })
}

/// Fig. 14's data: a_w (m/s²) against train speed at each location, for one car.
pub fn comfort_speed_sweep(
    p: &CarParameters,
    spectrum: &TrackSpectrum,
    band: Band,
    speeds_mph: &[f64],
    locations: &[Location],
) -> Vec<Vec<Option<f64>>> {
    across_speeds(p, spectrum, speeds_mph, &|r, input| {
        weighted_rms_m_s2(r, input, band, locations)
    })
}

/// Most values accepted for one figure sweep: each costs a full peak search or rms integral.
pub const MAX_SWEEP_POINTS: usize = 2001;

/// What the figure set is computed for.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FigureSettings {
    /// Values per sweep and frequencies per transfer-function curve.
    pub points: usize,
    /// Band of the peak figures (3–6, 9).
    pub peak_band: Band,
    /// Band of the rms figures (10–12).
    pub rms_band: Band,
    /// Random input of Figs. 7–12 (the paper's high estimate by default).
    pub spectrum: RandomInput,
    /// A quick draft while a control moves: minimisers are the best sweep values, unrefined.
    pub draft: bool,
    /// An optimised car to compare with on Fig. 14.
    pub optimum: Option<CarParameters>,
}

impl Default for FigureSettings {
    fn default() -> Self {
        FigureSettings {
            points: 201,
            peak_band: Band::PEAKS,
            rms_band: Band::RMS,
            spectrum: PowerLawSpectrum::HIGH.into(),
            draft: false,
            optimum: None,
        }
    }
}

impl FigureSettings {
    /// The relative tolerance of the figures' mean-square integrals (on the quadrature's error
    /// estimate): [`crate::study::FIGURE_REL_TOL`], or for a draft
    /// [`crate::study::DRAFT_REL_TOL`].
    pub fn rms_rel_tol(&self) -> f64 {
        if self.draft {
            crate::study::DRAFT_REL_TOL
        } else {
            crate::study::FIGURE_REL_TOL
        }
    }

    /// The relative tolerance to which the extended car's figures refine a peak's value:
    /// [`crate::study::FIGURE_PEAK_TOL`], or for a draft [`crate::study::DRAFT_PEAK_TOL`].
    pub fn peak_tol(&self) -> f64 {
        if self.draft {
            crate::study::DRAFT_PEAK_TOL
        } else {
            crate::study::FIGURE_PEAK_TOL
        }
    }

    /// The track spectrum of Fig. 12: the chosen track, or for the paper's K f^(−n) the
    /// spatial K ν^(−n) of the same K and n (results then per unit K).
    pub fn speed_track(&self) -> TrackSpectrum {
        match &self.spectrum {
            RandomInput::Paper(s) => TrackSpectrum::PowerLaw { k: s.k, n: s.n },
            RandomInput::Track(t) => t.spectrum.clone(),
        }
    }

    /// The input of the comfort figures (13, 14), which need an absolute level: the chosen
    /// track, or for the paper's per-unit-K input [`COMFORT_FALLBACK`].
    pub fn comfort_input(&self) -> TrackInput {
        match &self.spectrum {
            RandomInput::Track(t) => t.clone(),
            RandomInput::Paper(_) => COMFORT_FALLBACK,
        }
    }

    /// Checks every field; an error names it.
    pub fn validate(&self) -> Result<(), InputError> {
        if let Some(o) = &self.optimum {
            o.validate()
                .map_err(|e| InputError::new("optimum", format!("{}: {}", e.field, e.message)))?;
        }
        if !(11..=MAX_SWEEP_POINTS).contains(&self.points) {
            return Err(InputError::new(
                "points",
                format!(
                    "values per sweep must be between 11 and {MAX_SWEEP_POINTS}, got {}",
                    self.points
                ),
            ));
        }
        self.peak_band.validate()?;
        self.rms_band.validate()?;
        self.spectrum.validate()
    }
}

/// The comfort figures' input when the chosen one is the paper's per unit K: FRA class 4 at
/// 110 mph (the README's example).
pub const COMFORT_FALLBACK: TrackInput = TrackInput {
    spectrum: TrackSpectrum::Fra { class: 4 },
    speed_mph: 110.0,
};
