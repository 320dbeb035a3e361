//! The catalogue of figures: every figure's id, as the page, the share links and the command
//! line spell it ("3" … "14", "10a", "front"), and one table of what each shows.

use crate::car::Parameter;
use crate::error::InputError;
use crate::study::Sweep;
use crate::units::Quantity;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// A figure: the paper's Figures 3–11 (10 in two parts), the added 12–14 (13 in two parts),
/// and the Pareto front of a design search. Serialised as its id string ("10a").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum FigureId {
    #[serde(rename = "3")]
    Fig3,
    #[serde(rename = "4")]
    Fig4,
    #[serde(rename = "5")]
    Fig5,
    #[serde(rename = "6")]
    Fig6,
    #[serde(rename = "7")]
    Fig7,
    #[serde(rename = "8")]
    Fig8,
    #[serde(rename = "9")]
    Fig9,
    #[serde(rename = "10a")]
    Fig10a,
    #[serde(rename = "10b")]
    Fig10b,
    #[serde(rename = "11")]
    Fig11,
    #[serde(rename = "12")]
    Fig12,
    #[serde(rename = "13a")]
    Fig13a,
    #[serde(rename = "13b")]
    Fig13b,
    #[serde(rename = "14")]
    Fig14,
    /// The centre-versus-end Pareto front: laid out from a design search's result
    /// ([`crate::figures::front_plot`]), not computed from a car alone.
    #[serde(rename = "front")]
    Front,
    /// The extended car's geometric filters of the trucks' (and axles') delays against
    /// frequency (issue 11).
    #[serde(rename = "filters")]
    Filters,
    /// The extended car's modes: each mode's deflected car along x with its frequency and
    /// damping ratio (issue 11).
    #[serde(rename = "modes")]
    Modes,
    /// The model drawn: the car of the paper's Fig. 2 (or the extended car) with every symbol
    /// labelled (issue 12); laid out by [`crate::figures::model_diagram`], not a plot.
    #[serde(rename = "diagram")]
    Diagram,
    /// A ride's acceleration history at one point with EN 12299's C_Cz(t) over it (issue 13);
    /// laid out from a ride ([`crate::figures::ride_history_plot`]), not from a car alone.
    #[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
    #[serde(rename = "ride_history")]
    RideHistory,
    /// The distribution of a ride's 5-s rms values with their 95th percentile a_ZP95 and EN
    /// 12299's scale of N_MV (issue 13).
    #[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
    #[serde(rename = "ride_rms")]
    RideRms,
    /// A ride's simulated acceleration PSD over the frequency-domain PSD (issue 13).
    #[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
    #[serde(rename = "ride_psd")]
    RidePsd,
}

/// How a figure is laid out (which routine of `layout` draws it up).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// Transfer functions against frequency (Fig. 3).
    Transfer,
    /// Every peak and the maximum function against a swept parameter (Figs. 4–6, 9).
    Peaks,
    /// Track roughness spectra against spatial frequency (Fig. 7).
    Roughness,
    /// Input spectra in time (Fig. 8).
    InputSpectra,
    /// rms acceleration against a swept parameter (Figs. 10a, 10b, 11).
    Rms,
    /// rms acceleration against train speed (Fig. 12).
    Speed,
    /// rms and a_w along the car (Fig. 13a).
    SeatsAw,
    /// Sperling's W_z along the car (Fig. 13b).
    SeatsWz,
    /// a_w against train speed (Fig. 14).
    ComfortSpeed,
    /// A design search's Pareto front.
    Front,
    /// The geometric filters |cos(ωτ/2)|², |sin(ωτ/2)|² against frequency (extended car).
    Filters,
    /// Each mode's deflected car along x (extended car).
    Modes,
    /// The model's diagram ([`crate::figures::model_diagram`]).
    Diagram,
    /// A ride's figures ([`crate::figures::ride_history_plot`] and the others).
    #[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
    Ride,
}

/// The input a figure is computed for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FigureInput {
    /// Unit sine track displacement at every frequency.
    Sine,
    /// The chosen random input ([`crate::study::FigureSettings::spectrum`]).
    Random,
    /// The comfort input: a track at a speed ([`crate::study::FigureSettings::comfort_input`]).
    Comfort,
    /// The design objective's input.
    Objective,
}

/// The range a figure sweeps one car parameter over.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweptRange {
    pub parameter: Parameter,
    pub from: f64,
    pub to: f64,
}

/// A figure's horizontal axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum XAxis {
    /// The swept parameter.
    Swept,
    /// A fixed quantity under a label (its unit symbol appended).
    Of(&'static str, Quantity),
    /// The design criterion at the car centre.
    Criterion,
}

/// A figure's vertical axis: its label and quantity for an absolute input (a track at a speed,
/// and the sine input), and for the paper's random input, per unit K.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum YAxis {
    Of {
        absolute: (&'static str, Quantity),
        per_k: (&'static str, Quantity),
    },
    /// The design criterion at the car end.
    Criterion,
}

impl YAxis {
    /// The label and quantity for an absolute input or one per unit K.
    pub fn of(self, absolute: bool) -> Option<(&'static str, Quantity)> {
        match self {
            YAxis::Of { absolute: a, .. } if absolute => Some(a),
            YAxis::Of { per_k, .. } => Some(per_k),
            YAxis::Criterion => None,
        }
    }
}

/// One row of the catalogue.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FigureSpec {
    pub id: FigureId,
    pub title: &'static str,
    pub layout: Layout,
    pub input: FigureInput,
    pub sweep: Option<SweptRange>,
    pub x_axis: XAxis,
    pub y_axis: YAxis,
}

const fn swept(parameter: Parameter, from: f64, to: f64) -> Option<SweptRange> {
    Some(SweptRange {
        parameter,
        from,
        to,
    })
}

const FREQUENCY: XAxis = XAxis::Of("frequency", Quantity::Frequency);
const SPEED: XAxis = XAxis::Of("train speed V", Quantity::Speed);
const ALONG: XAxis = XAxis::Of("position along the car x", Quantity::Length);
#[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
const TIME: XAxis = XAxis::Of("time t (s)", Quantity::Ratio);

/// A vertical axis the same for every input.
const fn y(label: &'static str, q: Quantity) -> YAxis {
    YAxis::Of {
        absolute: (label, q),
        per_k: (label, q),
    }
}

const RMS: YAxis = YAxis::Of {
    absolute: ("rms acceleration", Quantity::Rms),
    per_k: ("rms acceleration", Quantity::RmsPerRootK),
};
const SINE_PEAKS: YAxis = y(
    "peak acceleration / track displacement",
    Quantity::TransferFunction,
);

/// How many figures this build has: every build but the page's module has the ride's three
/// ([`FigureId::RideHistory`] …), which only the on-demand module and the CLI draw (the page's
/// first load leaves them, their texts and their layouts out).
pub const FIGURE_COUNT: usize = if cfg!(any(not(target_arch = "wasm32"), feature = "extra")) {
    21
} else {
    18
};

/// Every figure, in [`FigureId`] order: the one table every question about a figure reads.
pub const FIGURES: [FigureSpec; FIGURE_COUNT] = {
    use FigureId as F;
    use FigureInput as I;
    use Layout as L;
    use Parameter as P;
    [
        FigureSpec {
            id: F::Fig3,
            title: "Fig. 3  Acceleration transfer functions",
            layout: L::Transfer,
            input: I::Sine,
            sweep: None,
            x_axis: FREQUENCY,
            y_axis: y(
                "acceleration / track displacement",
                Quantity::TransferFunction,
            ),
        },
        FigureSpec {
            id: F::Fig4,
            title: "Fig. 4  Peaks vs transformer frequency (sine input)",
            layout: L::Peaks,
            input: I::Sine,
            sweep: swept(P::Fg, 3.0, 7.0),
            x_axis: XAxis::Swept,
            y_axis: SINE_PEAKS,
        },
        FigureSpec {
            id: F::Fig5,
            title: "Fig. 5  Peaks vs transformer damping (sine input)",
            layout: L::Peaks,
            input: I::Sine,
            sweep: swept(P::Ng, 0.0, 0.5),
            x_axis: XAxis::Swept,
            y_axis: SINE_PEAKS,
        },
        FigureSpec {
            id: F::Fig6,
            title: "Fig. 6  Peaks vs car damping (sine input)",
            layout: L::Peaks,
            input: I::Sine,
            sweep: swept(P::Ns, 0.0, 0.3),
            x_axis: XAxis::Swept,
            y_axis: SINE_PEAKS,
        },
        FigureSpec {
            id: F::Fig7,
            title: "Fig. 7  Track roughness spectra",
            layout: L::Roughness,
            input: I::Random,
            sweep: None,
            x_axis: XAxis::Of("spatial frequency ν", Quantity::SpatialFrequency),
            y_axis: YAxis::Of {
                absolute: ("roughness PSD φ_x", Quantity::RoughnessPsd),
                per_k: ("roughness PSD, relative", Quantity::RoughnessPsd),
            },
        },
        FigureSpec {
            id: F::Fig8,
            title: "Fig. 8  Input spectra in time",
            layout: L::InputSpectra,
            input: I::Random,
            sweep: None,
            x_axis: FREQUENCY,
            y_axis: YAxis::Of {
                absolute: ("displacement PSD φ_t", Quantity::DisplacementPsd),
                per_k: ("displacement PSD φ, K = 1", Quantity::DisplacementPsd),
            },
        },
        FigureSpec {
            id: F::Fig9,
            title: "Fig. 9  Peak output spectral density vs car damping (random input)",
            layout: L::Peaks,
            input: I::Random,
            sweep: swept(P::Ns, 0.0, 0.8),
            x_axis: XAxis::Swept,
            y_axis: YAxis::Of {
                absolute: ("peak output spectral density", Quantity::OutputPsd),
                per_k: ("peak output spectral density", Quantity::OutputPsdPerK),
            },
        },
        FigureSpec {
            id: F::Fig10a,
            title: "Fig. 10a  rms acceleration vs transformer frequency",
            layout: L::Rms,
            input: I::Random,
            sweep: swept(P::Fg, 3.0, 7.0),
            x_axis: XAxis::Swept,
            y_axis: RMS,
        },
        FigureSpec {
            id: F::Fig10b,
            title: "Fig. 10b  rms acceleration vs transformer damping",
            layout: L::Rms,
            input: I::Random,
            sweep: swept(P::Ng, 0.0, 0.5),
            x_axis: XAxis::Swept,
            y_axis: RMS,
        },
        FigureSpec {
            id: F::Fig11,
            title: "Fig. 11  rms acceleration vs car damping",
            layout: L::Rms,
            input: I::Random,
            sweep: swept(P::Ns, 0.0, 0.5),
            x_axis: XAxis::Swept,
            y_axis: RMS,
        },
        FigureSpec {
            id: F::Fig12,
            title: "Fig. 12  rms acceleration vs train speed",
            layout: L::Speed,
            input: I::Random,
            sweep: None,
            x_axis: SPEED,
            y_axis: RMS,
        },
        FigureSpec {
            id: F::Fig13a,
            title: "Fig. 13a  rms and ISO 2631 weighted acceleration along the car",
            layout: L::SeatsAw,
            input: I::Comfort,
            sweep: None,
            x_axis: ALONG,
            y_axis: y("acceleration", Quantity::Rms),
        },
        FigureSpec {
            id: F::Fig13b,
            title: "Fig. 13b  Sperling ride index along the car",
            layout: L::SeatsWz,
            input: I::Comfort,
            sweep: None,
            x_axis: ALONG,
            y_axis: y("Sperling ride index W_z", Quantity::Ratio),
        },
        FigureSpec {
            id: F::Fig14,
            title: "Fig. 14  Ride comfort a_w vs train speed",
            layout: L::ComfortSpeed,
            input: I::Comfort,
            sweep: None,
            x_axis: SPEED,
            y_axis: y("weighted acceleration a_w", Quantity::Rms),
        },
        FigureSpec {
            id: F::Front,
            title: "Pareto front: car centre vs car end",
            layout: L::Front,
            input: I::Objective,
            sweep: None,
            x_axis: XAxis::Criterion,
            y_axis: YAxis::Criterion,
        },
        FigureSpec {
            id: F::Filters,
            title: "Geometric filters of the trucks' delay",
            layout: L::Filters,
            input: I::Sine,
            sweep: None,
            x_axis: FREQUENCY,
            y_axis: y("input filter |.|²", Quantity::Ratio),
        },
        FigureSpec {
            id: F::Modes,
            title: "Modes of the car",
            layout: L::Modes,
            input: I::Sine,
            sweep: None,
            x_axis: ALONG,
            y_axis: y(
                "normalised deflection, each mode 2.5 above the last",
                Quantity::Ratio,
            ),
        },
        FigureSpec {
            id: F::Diagram,
            title: "The model",
            layout: L::Diagram,
            input: I::Sine,
            sweep: None,
            x_axis: ALONG,
            y_axis: y("schematic height", Quantity::Ratio),
        },
        #[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
        FigureSpec {
            id: F::RideHistory,
            title: "Ride: acceleration and continuous comfort C_Cz(t)",
            layout: L::Ride,
            input: I::Comfort,
            sweep: None,
            x_axis: TIME,
            y_axis: y("acceleration", Quantity::Ratio),
        },
        #[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
        FigureSpec {
            id: F::RideRms,
            title: "Ride: 5-s rms values and their 95th percentile",
            layout: L::Ride,
            input: I::Comfort,
            sweep: None,
            x_axis: XAxis::Of("5-s rms of the W_b-weighted acceleration", Quantity::Ratio),
            y_axis: y("number of 5-s blocks", Quantity::Ratio),
        },
        #[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
        FigureSpec {
            id: F::RidePsd,
            title: "Ride: simulated acceleration PSD and the frequency domain's",
            layout: L::Ride,
            input: I::Comfort,
            sweep: None,
            x_axis: FREQUENCY,
            y_axis: y("acceleration PSD", Quantity::OutputPsd),
        },
    ]
};

impl FigureId {
    /// One sentence under the figure: what to look for in it (issue 12), for a student who
    /// sees it for the first time.
    pub fn look_for(self) -> &'static str {
        use FigureId as F;
        match self {
            F::Fig3 => "the car's two resonances, bounce near f_s and first bending near f_B, and how the transformer tuned near f_B splits the bending peak at the centre into two lower ones.",
            F::Fig4 => "each location's maximum function is lowest (its dot) at a different f_g; the dashed line is the current f_g, and its distance from a dot is what retuning could gain.",
            F::Fig5 => "with too little transformer damping n_g the absorber's two peaks are sharp, with too much the transformer rides with the car; the dots are the n_g that balance them.",
            F::Fig6 => "car damping n_s lowers the peaks only up to a point, and the end and the centre want different n_s (their dots): the trade-off the paper settles with n_s = 0.085.",
            F::Fig7 => "every spectrum falls steeply with spatial frequency, so the long wavelengths (top axis) carry most of the roughness; the chosen track is drawn in bold.",
            F::Fig8 => "how steeply the input falls with frequency: a steeper slope n puts more of the input at the bounce frequency than at the bending one.",
            F::Fig9 => "under random input the peaks grow without bound as n_s → 0 (cut at the top and marked ▲); the dots are the n_s that minimise each location's largest peak.",
            F::Fig10a => "where the rms minima (dots) lie against f_g, and how much flatter the rms curves are than Fig. 4's peaks.",
            F::Fig10b => "the n_g at which each location's rms is lowest (the dots) and how flat the curve is around it: a flat minimum forgives an imprecise damper.",
            F::Fig11 => "the car damping n_s that minimises rms at the end and at the centre (the dots), and how far apart they are.",
            F::Fig12 => "how the rms acceleration grows with train speed on the chosen track, and which location grows fastest; the dashed line is the current speed.",
            F::Fig13a => "where along the car the ride is worst; a_w weights the frequencies people feel most (about 4–8 Hz vertically) above the plain rms.",
            F::Fig13b => "Sperling's W_z along the car against his scale: 1 very good, 2 good, 3 satisfactory, 4 acceptable, 4.5 not acceptable.",
            F::Fig14 => "the speed at which each curve crosses an ISO 2631-1 boundary (the labelled lines); below 0.315 m/s² is \"not uncomfortable\".",
            F::Front => "every point of the front is a design that no other beats at both the centre and the end; the paper's n_s-only compromise (grey) lies close to it.",
            F::Filters => "the frequencies where the trucks' delay cancels bounce or pitch input (marked): at this speed the car is not excited in that motion there.",
            F::Modes => "each mode's shape along the car with its frequency and damping ratio: bounce, pitch, bending and the transformer's own.",
            F::Diagram => "what each symbol is and where it acts: the trucks at x_t from each end, the transformer under the body at x_g; a label leads to its control.",
            #[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
            F::RideHistory => "where the ride is roughest in time, and how the 5-s rms C_Cz(t) (thick) follows the acceleration (grey band, each pixel's lowest to highest).",
            #[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
            F::RideRms => "where the 95th percentile a_ZP95 (dashed) falls among EN 12299's ratings of N_MV,z = 6·a_ZP95 (the labelled lines).",
            #[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
            F::RidePsd => "the simulated PSD (thin, with its 95 % band dotted) scattering about the frequency domain's (thick): the time domain and the frequency domain agree.",
        }
    }

    /// The figures of the study, in the page's order: every figure computed from a car and
    /// figure settings (all but [`FigureId::Front`]).
    pub const ALL: [FigureId; 14] = [
        FigureId::Fig3,
        FigureId::Fig4,
        FigureId::Fig5,
        FigureId::Fig6,
        FigureId::Fig7,
        FigureId::Fig8,
        FigureId::Fig9,
        FigureId::Fig10a,
        FigureId::Fig10b,
        FigureId::Fig11,
        FigureId::Fig12,
        FigureId::Fig13a,
        FigureId::Fig13b,
        FigureId::Fig14,
    ];

    /// The figures of the extended car (issue 11), in the page's order: Fig. 3, the geometric
    /// filters, the modes, then Figs. 4–14 (the rest of [`FigureId::ALL`]).
    pub const EXTENDED: [FigureId; 16] = {
        let mut ids = [FigureId::Fig3; 16];
        ids[1] = FigureId::Filters;
        ids[2] = FigureId::Modes;
        let mut i = 1;
        while i < FigureId::ALL.len() {
            ids[i + 2] = FigureId::ALL[i];
            i += 1;
        }
        ids
    };

    /// Whether the figure is only defined for the extended car.
    pub const fn extended_only(self) -> bool {
        matches!(self, FigureId::Filters | FigureId::Modes)
    }

    /// A figure of the extended car ([`FigureId::EXTENDED`]) by its id; refused naming the
    /// field `figure` and the figures there are.
    pub fn extended(id: &str) -> Result<FigureId, InputError> {
        FigureId::EXTENDED
            .into_iter()
            .find(|f| f.as_str() == id)
            .ok_or_else(|| {
                InputError::new(
                    "figure",
                    format!(
                        "no figure {id:?} of the extended car; its figures are {}",
                        extended_figure_ids().join(", ")
                    ),
                )
            })
    }

    /// The id as the page, the links and the command line spell it: "3", "10a", "front".
    pub const fn as_str(self) -> &'static str {
        match self {
            FigureId::Fig3 => "3",
            FigureId::Fig4 => "4",
            FigureId::Fig5 => "5",
            FigureId::Fig6 => "6",
            FigureId::Fig7 => "7",
            FigureId::Fig8 => "8",
            FigureId::Fig9 => "9",
            FigureId::Fig10a => "10a",
            FigureId::Fig10b => "10b",
            FigureId::Fig11 => "11",
            FigureId::Fig12 => "12",
            FigureId::Fig13a => "13a",
            FigureId::Fig13b => "13b",
            FigureId::Fig14 => "14",
            FigureId::Front => "front",
            FigureId::Filters => "filters",
            FigureId::Modes => "modes",
            FigureId::Diagram => "diagram",
            #[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
            FigureId::RideHistory => "ride_history",
            #[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
            FigureId::RideRms => "ride_rms",
            #[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
            FigureId::RidePsd => "ride_psd",
        }
    }

    /// The figure's row of [`FIGURES`].
    pub const fn spec(self) -> &'static FigureSpec {
        &FIGURES[self as usize]
    }

    /// A figure of the study ([`FigureId::ALL`]) by its id; refused naming the field `figure`
    /// and the figures there are.
    pub fn study(id: &str) -> Result<FigureId, InputError> {
        FigureId::ALL
            .into_iter()
            .find(|f| f.as_str() == id)
            .ok_or_else(|| {
                InputError::new(
                    "figure",
                    format!(
                        "no figure {id:?}; the figures are {}",
                        figure_ids().join(", ")
                    ),
                )
            })
    }
}

/// The ids of the study's figures, in order (what the page lists).
pub fn figure_ids() -> Vec<&'static str> {
    FigureId::ALL.iter().map(|f| f.as_str()).collect()
}

/// The ids of the extended car's figures, in order.
pub fn extended_figure_ids() -> Vec<&'static str> {
    FigureId::EXTENDED.iter().map(|f| f.as_str()).collect()
}

impl Layout {
    /// Whether the page's own module leaves figures of this layout to the on-demand module
    /// (`railcar_extra`): the comfort figures (Figs. 12–14), out of view at the page's first
    /// picture, whose speed sweeps, seat profiles and weighting filters would be about 10 KB
    /// of the first load (189,830 against 200,373 bytes gzipped when measured, session 12).
    /// The page module's [`crate::figures::plot_figure`] refuses them; everywhere else (natively,
    /// the on-demand module) every layout is drawn.
    pub const fn drawn_on_demand(self) -> bool {
        matches!(
            self,
            Layout::Speed | Layout::SeatsAw | Layout::SeatsWz | Layout::ComfortSpeed
        )
    }
}

/// The ids of the study's figures the page draws with the on-demand module whatever the car
/// model ([`Layout::drawn_on_demand`]), in order.
pub fn on_demand_figure_ids() -> Vec<&'static str> {
    FigureId::ALL
        .iter()
        .filter(|f| f.spec().layout.drawn_on_demand())
        .map(|f| f.as_str())
        .collect()
}

impl fmt::Display for FigureId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for FigureId {
    type Err = InputError;

    /// Any figure, the Pareto front ("front") included.
    fn from_str(id: &str) -> Result<FigureId, InputError> {
        FIGURES
            .iter()
            .map(|s| s.id)
            .find(|f| f.as_str() == id)
            .ok_or_else(|| {
                InputError::new(
                    "figure",
                    format!(
                        "no figure {id:?}; the figures are {}, and front, diagram (of the extended car also filters, modes)",
                        figure_ids().join(", ")
                    ),
                )
            })
    }
}

impl FigureSpec {
    /// The figure's sweep at `points` values, minimisers refined; `None` unless it sweeps a
    /// parameter.
    pub fn sweep_at(&self, points: usize) -> Option<Sweep> {
        self.sweep.map(|r| Sweep {
            parameter: r.parameter,
            from: r.from,
            to: r.to,
            points,
            refine_minimum: true,
        })
    }
}

/// The sweep ranges of the paper's figures: figure `figure`'s sweep at `points` values, `None`
/// for a figure that sweeps no parameter (or no figure).
pub fn figure_sweep(figure: &str, points: usize) -> Option<Sweep> {
    figure.parse::<FigureId>().ok()?.spec().sweep_at(points)
}

/// The title of each figure.
pub fn figure_title(id: &str) -> Option<&'static str> {
    id.parse::<FigureId>().ok().map(|f| f.spec().title)
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn ids_round_trip_through_text_serde_and_the_table() {
        for (i, spec) in FIGURES.iter().enumerate() {
            let id = spec.id;
            assert_eq!(id as usize, i, "{id}: the table is in FigureId order");
            assert_eq!(id.as_str().parse::<FigureId>().unwrap(), id);
            let json = serde_json::to_string(&id).unwrap();
            assert_eq!(json, format!("\"{id}\""));
            assert_eq!(serde_json::from_str::<FigureId>(&json).unwrap(), id);
        }
        assert_eq!(
            figure_ids().join(" "),
            "3 4 5 6 7 8 9 10a 10b 11 12 13a 13b 14"
        );
        let e = "13".parse::<FigureId>().unwrap_err();
        assert_eq!(e.field, "figure");
        assert!(e.message.contains("\"13\"") && e.message.contains("13a, 13b, 14, and front"));
        let e = FigureId::study("front").unwrap_err();
        assert!(e
            .message
            .ends_with("the figures are 3, 4, 5, 6, 7, 8, 9, 10a, 10b, 11, 12, 13a, 13b, 14"));
    }

    #[test]
    fn swept_ranges_are_the_papers() {
        // Mixson & Steiner's abscissas: f_g 3–7 Hz (Figs. 4, 10a), n_g 0–0.5 (Figs. 5, 10b),
        // n_s 0–0.3 (Fig. 6), 0–0.8 (Fig. 9), 0–0.5 (Fig. 11).
        let range = |id: &str| figure_sweep(id, 21).map(|s| (s.parameter, s.from, s.to, s.points));
        assert_eq!(range("4"), Some((Parameter::Fg, 3.0, 7.0, 21)));
        assert_eq!(range("10a"), range("4"));
        assert_eq!(range("5"), Some((Parameter::Ng, 0.0, 0.5, 21)));
        assert_eq!(range("10b"), range("5"));
        assert_eq!(range("6"), Some((Parameter::Ns, 0.0, 0.3, 21)));
        assert_eq!(range("9"), Some((Parameter::Ns, 0.0, 0.8, 21)));
        assert_eq!(range("11"), Some((Parameter::Ns, 0.0, 0.5, 21)));
        for id in ["3", "7", "8", "12", "13a", "13b", "14", "front", "13", ""] {
            assert_eq!(range(id), None, "{id}");
        }
        for spec in FIGURES {
            assert_eq!(
                spec.sweep.is_some(),
                spec.x_axis == XAxis::Swept,
                "{}",
                spec.id
            );
            assert!(spec.sweep_at(5).is_none_or(|s| s.refine_minimum));
        }
    }
}
