//! railcar: the vertical suspension of a railroad car, after Mixson & Steiner (NASA Langley,
//! 1969). A plain numerical core (no web dependency) and, on wasm32, thin binding layers: one
//! for the page, one for what it loads on demand (profile analysis, SVG export).
//!
//! The modules are layered, each importing only from those before it (checked by
//! `tools/layers.mjs`): [`units`] and `error` → `numeric` → `car` → `excitation` → [`profile`]
//! → `analysis` → `design` → `study` → [`figures`] → [`state`] → `web`. The core's types and functions are
//! re-exported here; the profile pipeline, the figures and the bindings keep their namespaces.

mod analysis;
mod car;
mod design;
mod error;
mod excitation;
pub mod figures;
mod numeric;
pub mod profile;
/// A ride in the time domain (issue 13): the car run over a profile by the exact
/// discretisation of its state-space model (docs/model.md §15).
pub mod simulation;
pub mod state;
mod study;
mod units;
#[cfg(all(target_arch = "wasm32", any(feature = "page", feature = "extra")))]
pub mod web;

/// The extended car's criteria: rms, a_w, W_z and peaks at any point (issue 11).
pub use analysis::extended as extended_analysis;
/// Comfort from a time history (issue 13): W_k and W_b filters, a_w, MTVV, VDV, EN 12299.
pub use analysis::time_comfort;
pub use analysis::{
    comfort_reaction, largest_peak, largest_peaks, output_psd, peaks, rms_acceleration,
    sperling_from_weighted_ms, sperling_scale, sperling_weighting, sperling_wz,
    wb_weighted_rms_m_s2, wb_weighting, weighted_rms, weighted_rms_m_s2, wk_weighting,
    AnnexAWeighting, Peak, Rms, PEAK_F_TOL, RMS_REL_TOL, WB, WK,
};
/// The extended car (issue 11): pitch, axle delays, bogies, bending damping, the transformer
/// anywhere; the paper's car is its exact special case (docs/model.md §14).
pub use car::extended;
/// The vehicle file: an extended car as JSON in US or SI units (issue 11).
pub use car::vehicle;
pub use car::{
    absorber_peak_gain, acceleration_gain, den_hartog, den_hartog_minimax, minimax_absorber,
    mode_shape, primary_gain, Amplitudes, CarParameters, Location, MinimaxAbsorber, Mode,
    Parameter, PrimaryResponse, Response, SystemMatrices, TunedAbsorber, CENTRE_SHAPE, MAX_DAMPING,
    MAX_FREQUENCY_HZ, MAX_LENGTH_FT, MAX_WEIGHT_LB,
};
pub use design::{
    cyclic_optimise, cyclic_optimise_on, joint_optimise, joint_optimise_on, pareto_front,
    pareto_front_on, sensitivity, sensitivity_on, Bands, Bounds, CarModel, Criterion, CyclicResult,
    FrontPoint, JointResult, JointStart, Objective, ParetoFront, Progress, Seat, Sensitivity,
    SensitivityRow, Step, CYCLES, CYCLE_TOL, DOMINANCE_TOL, MAX_SEATS, PAPER_CHOICES_NS,
    SCAN_POINTS, SENSITIVITY_STEP, X_TOL,
};
pub use design::{validate_request, validate_request_on};
pub use error::{InputError, ProfileError, WireError};
pub use excitation::{
    roughness_family, standard_spectra, Band, Disturbance, Input, MeasuredSpectrum,
    PowerLawSpectrum, RandomInput, RandomWire, SpectrumWire, TrackInput, TrackSpectrum,
    ERRI_AV_HIGH_M2_RAD_PER_M, ERRI_AV_LOW_M2_RAD_PER_M, ERRI_OMEGA_C, ERRI_OMEGA_R,
    FRA_AV_CM2_RAD_PER_M, FRA_K, FRA_OMEGA_C, MAX_BAND_HZ, MAX_MEASURED_POINTS, MAX_RANDOM_SLOPE,
    MAX_SPEED_MPH, SMOOTHING_PER_DECADE,
};
/// The sweep ranges of the paper's figures, from the figure catalogue.
pub use figures::figure_sweep;
pub use numeric::{
    integrate, lin_space, log_space, min_max_envelope, Integral, Minimum1d, FLAT_TOLERANCE,
};
pub use study::{
    bounce_filter, comfort_speed_figure, ext_car_at_speed, ext_car_for_input,
    ext_comfort_speed_figure, ext_figure_transfer_curves, ext_locations, ext_mean_squares,
    ext_peak_sweep, ext_rms_at_tol, ext_rms_sweep, ext_seat_profile, ext_speed_figure,
    ext_transfer_curves, figure_curve_points, figure_transfer_curves, filter_zeros_hz,
    geometric_filters, mode_figure, pitch_filter, rms_sweep_at_tol, seat_profile, speed_figure,
    CarComfort, ComfortSpeedFigure, ExtCarComfort, ExtComfortSpeedFigure, ExtSeatProfile,
    ExtSpeedFigure, ExtTransferCurves, GeometricFilters, ModeFigure, ModeLine, SeatProfile,
    SeatQuantity, SpeedFigure, DRAFT_PEAK_TOL, DRAFT_REL_TOL, EXT_COMFORT_POINTS, FIGURE_PEAK_TOL,
    FIGURE_REL_TOL,
};
pub use study::{
    check_points, comfort_speed_sweep, input_spectra, peak_sweep, reproduce_paper, rms_sweep,
    roughness_curves, seat_curve, speed_sweep, transfer_curves, Case, FigureSettings, InputSpectra,
    LocationPeaks, LocationRms, PeakCurve, PeakSweep, Reproduction, RmsSweep, RoughnessCurves,
    SeatCurve, SpeedSweep, Sweep, TransferCurves, ABOVE_BOUNCE, COMFORT_FALLBACK, FIGURE7_NU_REF,
    FIGURE7_PSD_REF, FIGURE7_SLOPES, MAX_POINTS, MAX_SWEEP_POINTS, PAPER_SPEEDS_MPH,
    SPEED_RANGE_MPH,
};
pub use study::{criteria_table, criteria_table_on, CriteriaRow, CriteriaTable, MAX_COMPARED};
pub use study::{ext_sweep_peaks, PointEvaluator};
pub use study::{
    ride_psd, ride_study, ride_study_with_frames, Envelope, RideCar, RidePointStudy, RidePsd,
    RideRun, RideStudy, RIDE_PSD_MAX_HZ, RIDE_PSD_SEGMENT_S,
};
pub use units::{
    Quantity, Units, FT_PER_MILE, FT_S_PER_MPH, GRAVITY_FT_S2, IN_PER_FT, KG_PER_LB, KMH_PER_MPH,
    M_PER_FT, M_PER_IN, M_S2_PER_G, STANDARD_GRAVITY_M_S2, S_PER_HOUR,
};
