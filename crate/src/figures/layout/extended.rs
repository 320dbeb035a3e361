//! The extended car's figures (issue 11): Fig. 3 at the front end, centre, rear end and
//! transformer, the geometric filters, the modes, the sweeps (Figs. 4–6, 9–11), rms and a_w
//! against speed (Figs. 12, 14) and along the car (Figs. 13a–b), laid out from
//! `crate::study`'s extended data. The paper's car with every extension off
//! ([`ExtendedCar::is_paper_model`]) is drawn by the paper model's fast 3-DOF path: its
//! figures are then the paper model's, to the last digit.

use super::comfort::{
    comfort_speed_layout, seat_layout, ComfortLooks, SeatCurve, SeatCurves, SeatWords,
};
use super::spectra::{input_plot, roughness_plot};
use super::sweeps::{peak_plot, rms_plot};
use super::{
    figure_settings_sweep, fmt, front_refused, linear_plot, peak_input, plot_figure, speed_text,
    transfer_layout, x_label, y_axis, EXT_COLOURS, EXT_LOOKS, EXT_STYLES, PALETTE,
};
use crate::car::extended::{Dof, ExtendedCar, ResponsePoint};
use crate::car::CarParameters;
use crate::error::InputError;
use crate::excitation::RandomInput;
use crate::figures::catalogue::{FigureId, FigureSpec, Layout};
use crate::figures::plot::{fmt_tick, note_off_scale, with_ghosts, Marker, Plot, Series, Style};
use crate::study::{
    ext_comfort_speed_figure, ext_figure_transfer_curves, ext_peak_sweep, ext_rms_sweep,
    ext_seat_profile, ext_speed_figure, geometric_filters, mode_figure, ExtSeatProfile,
    FigureSettings, ModeFigure, ModeLine, SeatQuantity, EXT_COMFORT_POINTS,
};
use crate::units::{Quantity, Units};
use serde::{Deserialize, Serialize};

/// The car a figure is drawn for: the paper's 3-DOF model or the extended car.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", content = "car", rename_all = "snake_case")]
pub enum CarModel {
    Paper(CarParameters),
    Extended(ExtendedCar),
}

/// Figure `id` of either model ([`plot_figure`] or [`extended_plot`]).
pub fn model_plot(
    id: FigureId,
    model: &CarModel,
    s: &FigureSettings,
    units: Units,
) -> Result<Plot, InputError> {
    match model {
        CarModel::Paper(p) => plot_figure(id, p, s, units),
        CarModel::Extended(e) => extended_plot(id, e, s, units),
    }
}

/// Why a design without the axles' delay (the paper's car, or a pin with the delay off) is not
/// drawn on the geometric filters: its filters are flat, the same for every such car.
pub const NO_DELAY_FILTERS: &str = "is not drawn: without a delay between its trucks (both meet a bump at the same moment) its filters are flat, all of the track's profile reaching the bounce (1 at every frequency) and none of it the pitch (0)";

/// What the compare says on the mode shapes when another design is drawn there.
pub const MODES_GHOSTS: &str = "Each other design’s mode is drawn thin grey on the row of the current car’s mode led by the same coordinate, at that mode’s sign (a mode shape’s sign is arbitrary; pointing at it reads out its frequency and damping).";

/// One other design laid out as a ghost of figure `id` ([`ghost_plot`]): its plot to draw
/// under the figure (`None`: nothing drawn) and a sentence for the figure's description (why it
/// is not drawn, or what of it is not).
#[derive(Clone, Debug, PartialEq)]
pub struct GhostLayout {
    pub plot: Option<Plot>,
    pub note: Option<String>,
}

/// Figure `id` as a ghost of another design (`model`, named `name`) is laid out under the figure
/// of the `current` design (either model): in its own model (a design of the paper's model by
/// the paper's, an extended car by its own, so that an extended car's ghost shows its front and
/// rear ends). On the geometric filters a design with the axles' delay is drawn with its own
/// truck and axle spacing at its delay's speed (the page's), one without it is not
/// ([`NO_DELAY_FILTERS`]); on the mode shapes each of its modes is drawn on the row of the
/// current car's mode led by the same coordinate ([`mode_rows`]; the paper's car as the extended
/// car with every extension off) at that mode's sign ([`match_mode_signs`]), one without a
/// counterpart is named in the note. Nothing for a figure that is not one of the model's, or
/// the Pareto front.
pub fn ghost_plot(
    id: &str,
    name: &str,
    current: &CarModel,
    model: &CarModel,
    s: &FigureSettings,
    units: Units,
) -> Result<GhostLayout, InputError> {
    let drawn = |plot: Plot| GhostLayout {
        plot: Some(plot),
        note: None,
    };
    let nothing = GhostLayout {
        plot: None,
        note: None,
    };
    match (FigureId::extended(id), model) {
        (Ok(FigureId::Filters), CarModel::Extended(e)) if e.speed_mph.is_some() => {
            extended_plot(FigureId::Filters, e, s, units).map(drawn)
        }
        (Ok(FigureId::Filters), _) => Ok(GhostLayout {
            plot: None,
            note: Some(format!("{} {NO_DELAY_FILTERS}.", capitalised(name))),
        }),
        (Ok(FigureId::Modes), _) => {
            let CarModel::Extended(own) = current else {
                return Ok(nothing);
            };
            let other = match model {
                CarModel::Paper(p) => ExtendedCar::from_paper(*p),
                CarModel::Extended(e) => *e,
            };
            let (plot, drawn, left) = modes_ghost(FigureId::Modes.spec(), own, &other, units)?;
            let mut note = format!("{name}: {}.", drawn.join("; "));
            if !left.is_empty() {
                note += &format!(
                    " Not drawn for {name} (the current car has no mode led by the same coordinate): {}.",
                    left.join("; ")
                );
            }
            Ok(GhostLayout {
                plot: Some(plot),
                note: Some(note),
            })
        }
        _ => {
            let id = match model {
                CarModel::Paper(_) => FigureId::study(id),
                CarModel::Extended(_) => FigureId::extended(id),
            };
            match id {
                Ok(id) if id.spec().layout != Layout::Front => {
                    model_plot(id, model, s, units).map(drawn)
                }
                _ => Ok(nothing),
            }
        }
    }
}

/// `name` with its first letter a capital, to begin a sentence.
fn capitalised(name: &str) -> String {
    let mut c = name.chars();
    c.next()
        .map(|f| f.to_uppercase().chain(c).collect())
        .unwrap_or_default()
}

/// `plot` (figure `id` of the `current` design) with the other designs `ghosts` (each a name
/// and its car) drawn under it as ghosts ([`ghost_plot`], [`with_ghosts`]), and what the
/// compare has to say of them in its description.
pub fn with_ghost_designs(
    plot: Plot,
    id: &str,
    current: &CarModel,
    ghosts: &[(&str, CarModel)],
    s: &FigureSettings,
    units: Units,
) -> Result<Plot, InputError> {
    let mut drawn = Vec::new();
    let mut notes = Vec::new();
    for (name, model) in ghosts {
        let g = ghost_plot(id, name, current, model, s, units)?;
        if let Some(p) = g.plot {
            drawn.push((*name, p));
        }
        notes.extend(g.note);
    }
    let named: Vec<(&str, &Plot)> = drawn.iter().map(|(n, p)| (*n, p)).collect();
    let mut plot = with_ghosts(plot, &named);
    if !drawn.is_empty() && FigureId::extended(id) == Ok(FigureId::Modes) {
        notes.insert(0, MODES_GHOSTS.to_string());
    }
    if !notes.is_empty() {
        plot.description = format!("{} {}", plot.description.trim_end(), notes.join(" "));
    }
    Ok(plot)
}

/// Computes figure `id` (one of [`FigureId::EXTENDED`]: "3", "filters", "modes", "4" … "14")
/// for the extended car and lays it out in `units`.
pub fn extended_figure_plot(
    id: &str,
    car: &ExtendedCar,
    s: &FigureSettings,
    units: Units,
) -> Result<Plot, InputError> {
    extended_plot(FigureId::extended(id)?, car, s, units)
}

/// Every figure of [`FigureId::EXTENDED`] for the extended car, laid out in `units`; the
/// filters only for a car with a speed (with the delay off there is no filter).
pub fn extended_all_plots(
    car: &ExtendedCar,
    s: &FigureSettings,
    units: Units,
) -> Result<Vec<Plot>, InputError> {
    FigureId::EXTENDED
        .iter()
        .filter(|&&id| id != FigureId::Filters || car.speed_mph.is_some())
        .map(|&id| extended_plot(id, car, s, units))
        .collect()
}

/// Computes figure `id` for the extended car and lays it out in `units`. The Pareto front is
/// refused (laid out from a search's result), and so are the filters without a speed.
pub fn extended_plot(
    id: FigureId,
    car: &ExtendedCar,
    s: &FigureSettings,
    units: Units,
) -> Result<Plot, InputError> {
    car.validate()?;
    s.validate()?;
    let spec = id.spec();
    let paper_model = car.is_paper_model();
    let plot = match spec.layout {
        Layout::Front => return Err(front_refused()),
        Layout::Diagram => return Err(super::diagram_refused()),
        #[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
        Layout::Ride => return Err(super::ride_refused()),
        Layout::Filters => filters_plot(spec, car, s, units)?,
        Layout::Modes => modes_plot(spec, car, units)?,
        Layout::Roughness => roughness_plot(spec, s, units),
        Layout::InputSpectra => input_plot(spec, s, units),
        _ if paper_model => return plot_figure(id, &car.car, s, units),
        Layout::Transfer => transfer_plot(spec, car, s, units)?,
        Layout::Peaks => {
            let input = peak_input(spec, s);
            let d = ext_peak_sweep(
                car,
                &input,
                s.peak_band,
                &figure_settings_sweep(spec, s),
                s.peak_tol(),
            )?;
            with_speed(peak_plot(spec, &d, &car.car, units, &EXT_LOOKS), car, units)
        }
        Layout::Rms => {
            let d = ext_rms_sweep(
                car,
                &s.spectrum,
                s.rms_band,
                &figure_settings_sweep(spec, s),
                s.rms_rel_tol(),
            )?;
            with_speed(rms_plot(spec, &d, &car.car, units, &EXT_LOOKS), car, units)
        }
        Layout::Speed => speed_plot(spec, car, s, units)?,
        Layout::SeatsAw | Layout::SeatsWz => seat_plot(spec, car, s, units)?,
        Layout::ComfortSpeed => comfort_speed_plot(spec, car, s, units)?,
    };
    Ok(note_off_scale(plot))
}

/// The axles' delay in words: "trucks' delay at 110 mph" or "delay off".
fn delay_text(car: &ExtendedCar, units: Units) -> String {
    match car.speed_mph {
        Some(v) => format!(
            "the extended car with the axles' delay at {} (trucks {} s apart; for a track input at the track's speed)",
            speed_text(v, units),
            fmt_tick(car.truck_delay_s())
        ),
        None => "the extended car with the axles' delay off (every axle in phase)".into(),
    }
}

fn with_speed(mut plot: Plot, car: &ExtendedCar, units: Units) -> Plot {
    plot.description = format!("{} For {}.", plot.description, delay_text(car, units));
    plot
}

/// Fig. 3: |H| at the front end, centre, rear end and transformer at the car's speed.
fn transfer_plot(
    spec: &FigureSpec,
    car: &ExtendedCar,
    s: &FigureSettings,
    units: Units,
) -> Result<Plot, InputError> {
    let d = ext_figure_transfer_curves(car, s)?;
    Ok(transfer_layout(
        spec,
        s,
        units,
        &d.f_hz,
        &[
            ("front end", &d.front_end),
            ("car centre", &d.centre),
            ("rear end", &d.rear_end),
            ("transformer", &d.transformer),
        ],
        &EXT_COLOURS,
        &EXT_STYLES,
        &format!(
            "the front end, car centre, rear end and transformer, for {}",
            delay_text(car, units)
        ),
    ))
}

/// Colours of the filters: bounce, pitch, wheelbase (none grey: the ghosts are).
const FILTER_COLOURS: [[u8; 3]; 3] = [[30, 90, 200], [200, 60, 30], [40, 140, 60]];

/// The geometric filters |cos(ωτ/2)|² (bounce) and |sin(ωτ/2)|² (pitch) of the trucks' delay
/// τ = l/V, and the wheelbase's cos²(ωτ_a/2), against frequency over the peak band at the car's
/// speed, every frequency where an input vanishes marked and labelled.
fn filters_plot(
    spec: &FigureSpec,
    car: &ExtendedCar,
    s: &FigureSettings,
    units: Units,
) -> Result<Plot, InputError> {
    let d = geometric_filters(car, s.peak_band, figure_curve_points(s))?;
    let line = |name: String, colour: [u8; 3], y: &[f64]| Series {
        name,
        colour,
        width: 2.0,
        faint: false,
        ghost: false,
        style: Style::PLAIN,
        x: d.f_hz.clone(),
        y: y.iter().map(|&v| Some(v)).collect(),
    };
    let mut series = vec![
        line("bounce |cos(ωτ/2)|²".into(), FILTER_COLOURS[0], &d.bounce),
        line("pitch |sin(ωτ/2)|²".into(), FILTER_COLOURS[1], &d.pitch),
    ];
    if let Some(w) = &d.wheelbase {
        series.push(line(
            "bogie axles |cos(ωτ_a/2)|²".into(),
            FILTER_COLOURS[2],
            w,
        ));
    }
    let mut markers = Vec::new();
    let mark = |markers: &mut Vec<Marker>, what: &str, law: &str, zeros: &[f64], c: [u8; 3]| {
        for &f in zeros {
            markers.push(Marker {
                label: format!("{what} input vanishes: f = {law} = {} Hz", fmt_tick(f)),
                colour: c,
                x: f,
                y: 0.0,
            });
        }
    };
    mark(
        &mut markers,
        "bounce",
        "(2k+1)V/(2l)",
        &d.bounce_zeros_hz,
        FILTER_COLOURS[0],
    );
    mark(
        &mut markers,
        "pitch",
        "kV/l",
        &d.pitch_zeros_hz,
        FILTER_COLOURS[1],
    );
    mark(
        &mut markers,
        "bogie axles'",
        "(2k+1)V/(2·2a)",
        &d.wheelbase_zeros_hz,
        FILTER_COLOURS[2],
    );
    let list = |z: &[f64]| {
        z.iter()
            .map(|f| fmt_tick(*f))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut description = format!(
        "What of one track profile reaches the car's bounce (cos²(ωτ/2)) and pitch (sin²(ωτ/2)) with the rear truck l = {} ft behind the front one at {} (τ = l/V = {} s). The bounce input vanishes at f = (2k+1)V/(2l): {} Hz; the pitch input at f = kV/l: {} Hz. At the body's bounce frequency f_s = {} Hz the bounce input vanishes at V = 2 l f_s/(2k+1) = {} (k = 0).",
        fmt_tick(d.truck_spacing_ft),
        speed_text(d.speed_mph, units),
        fmt_tick(car.truck_delay_s()),
        list(&d.bounce_zeros_hz),
        list(&d.pitch_zeros_hz),
        fmt_tick(car.car.fs_hz),
        speed_text(
            2.0 * d.truck_spacing_ft * car.car.fs_hz / crate::units::FT_S_PER_MPH,
            units
        ),
    );
    if d.wheelbase.is_some() {
        description += &format!(
            " Each bogie's two axles {} ft apart cancel at f = (2k+1)V/(2·2a): {} Hz.",
            fmt_tick(d.axle_spacing_ft),
            list(&d.wheelbase_zeros_hz)
        );
    }
    Ok(Plot {
        id: spec.id,
        title: format!("{} at {}", spec.title, speed_text(d.speed_mph, units)),
        x_label: x_label(spec, None, units),
        y_label: y_axis(spec, true, units).0,
        log_axes: false,
        series,
        markers,
        current_x: None,
        description,
        reciprocal_x_label: None,
    })
}

/// Frequencies of a figure's curve against frequency (as the paper's Fig. 3).
fn figure_curve_points(s: &FigureSettings) -> usize {
    crate::study::figure_curve_points(s)
}

/// How far apart the modes are stacked on the mode figure.
pub const MODE_SPACING: f64 = 2.5;

/// A mode's legend entry: its frequency (Hz, four significant digits) and damping ratio, and
/// the coordinate that dominates it.
pub fn mode_label(i: usize, f_hz: f64, damping_ratio: f64, oscillatory: bool, d: Dof) -> String {
    if oscillatory {
        format!(
            "mode {}: {} Hz, ζ = {:.3} ({})",
            i + 1,
            sig4(f_hz),
            damping_ratio,
            d.name()
        )
    } else {
        format!(
            "mode {}: overdamped, decay {} Hz ({})",
            i + 1,
            sig4(f_hz),
            d.name()
        )
    }
}

/// A value to four significant digits.
fn sig4(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let digits = (3 - v.abs().log10().floor() as i32).max(0) as usize;
    format!("{v:.digits$}")
}

/// Points along the car at which the mode figure draws each shape.
const MODE_POINTS: usize = 81;

/// The row of each of `other`'s modes on the mode figure of a car whose modes are `own`: the
/// k-th of `other`'s modes led by a coordinate ([`ModeLine::dominant`]) on the row of the k-th of
/// `own`'s led by the same kind of coordinate, in order of frequency as both lists are; `None`
/// where `own` has no such mode. The two bogies' bounce (or pitch) are one kind: their modes
/// come as a sum and a difference, and which bogie leads each is chance. For a car whose
/// modes lead in the same order it is each mode's own row.
pub fn mode_rows(own: &[ModeLine], other: &[ModeLine]) -> Vec<Option<usize>> {
    let kind = |d: Dof| match d {
        Dof::BogieBounce(_) => Dof::BogieBounce(0),
        Dof::BogiePitch(_) => Dof::BogiePitch(0),
        d => d,
    };
    other
        .iter()
        .enumerate()
        .map(|(i, m)| {
            let led = kind(m.dominant);
            let k = other[..i]
                .iter()
                .filter(|o| kind(o.dominant) == led)
                .count();
            own.iter()
                .enumerate()
                .filter(|(_, o)| kind(o.dominant) == led)
                .nth(k)
                .map(|(row, _)| row)
        })
        .collect()
}

/// The overlap of two drawn modes, ⟨a, b⟩ = Σ_k a_body(x_k) b_body(x_k) + a_g b_g + Σ_j a_j b_j:
/// the body's samples (the k-th of each car's [`MODE_POINTS`], at the same fraction of its
/// length: the same x for two cars of one length), the transformers' values where both carry
/// one, and the bogies' point by point where both have as many (the same axles). The body's 81
/// samples outweigh the few markers unless it barely moves (a bogie's or the transformer's own
/// mode): a ghost is drawn by its body alone ([`with_ghosts`] keeps no markers).
fn drawn_overlap(a: &ModeLine, b: &ModeLine) -> f64 {
    let body: f64 = a.body.iter().zip(&b.body).map(|(p, q)| p * q).sum();
    let transformer = match (a.transformer, b.transformer) {
        (Some((_, p)), Some((_, q))) => p * q,
        _ => 0.0,
    };
    let bogies: f64 = if a.bogies.len() == b.bogies.len() {
        a.bogies.iter().zip(&b.bogies).map(|(p, q)| p.1 * q.1).sum()
    } else {
        0.0
    };
    body + transformer + bogies
}

/// Turns each of another car's modes (`other`, on the rows `rows` of [`mode_rows`]) to the sign
/// of the current car's mode on its row (`own[row]`): a mode whose overlap with that one
/// ([`drawn_overlap`], the body along x, the transformer and the bogies) is negative has every
/// value negated (body, transformer, bogies). An eigenvector is defined up to a factor, its
/// sign chance (the solver's), so without this a design's pitch could be drawn mirrored against
/// the current car's pitch; a mode is the same mode at either sign. Modes with no row, or an
/// overlap of 0 (orthogonal), are left as they are.
pub fn match_mode_signs(own: &[ModeLine], other: &mut [ModeLine], rows: &[Option<usize>]) {
    for (m, row) in other.iter_mut().zip(rows) {
        let Some(current) = row.and_then(|r| own.get(r)) else {
            continue;
        };
        if drawn_overlap(m, current) < 0.0 {
            m.body.iter_mut().for_each(|v| *v = -*v);
            if let Some((_, v)) = &mut m.transformer {
                *v = -*v;
            }
            m.bogies.iter_mut().for_each(|(_, v)| *v = -*v);
        }
    }
}

/// The modes of another car (`other`) laid out for the mode figure of `own` (the current car):
/// each on the row [`mode_rows`] gives it (matched to the current car's modes by the kind of
/// coordinate that leads them and their order in frequency among those, not by index), turned
/// to the sign of the current mode on that row ([`match_mode_signs`]), labelled with its own
/// number, frequency and damping; the labels of those drawn, and of those with no row.
fn modes_ghost(
    spec: &FigureSpec,
    own: &ExtendedCar,
    other: &ExtendedCar,
    units: Units,
) -> Result<(Plot, Vec<String>, Vec<String>), InputError> {
    let mut d = mode_figure(other, MODE_POINTS)?;
    let own_modes = mode_figure(own, MODE_POINTS)?.modes;
    let rows = mode_rows(&own_modes, &d.modes);
    match_mode_signs(&own_modes, &mut d.modes, &rows);
    let plot = modes_layout(spec, &d, &rows, units);
    let (mut drawn, mut left) = (Vec::new(), Vec::new());
    for (i, (m, row)) in d.modes.iter().zip(&rows).enumerate() {
        let name = mode_label(i, m.f_hz, m.damping_ratio, m.oscillatory, m.dominant);
        if row.is_some() {
            drawn.push(name)
        } else {
            left.push(name)
        }
    }
    Ok((plot, drawn, left))
}

/// Each mode's deflected car along x, normalised to a largest displacement of 1 and stacked
/// [`MODE_SPACING`] apart (the lowest mode at the bottom); the transformer's and the bogies'
/// displacements marked at their places.
fn modes_plot(spec: &FigureSpec, car: &ExtendedCar, units: Units) -> Result<Plot, InputError> {
    let d = mode_figure(car, MODE_POINTS)?;
    let rows: Vec<Option<usize>> = (0..d.modes.len()).map(Some).collect();
    Ok(modes_layout(spec, &d, &rows, units))
}

/// The mode figure of `d`'s modes, mode i on row `rows[i]` (none: not drawn), stacked
/// [`MODE_SPACING`] apart: each mode's line, then the car at rest under each (faint), the
/// transformer's and the bogies' displacements marked.
fn modes_layout(spec: &FigureSpec, d: &ModeFigure, rows: &[Option<usize>], units: Units) -> Plot {
    let kx = units.factor(Quantity::Length);
    let x: Vec<f64> = d.x_ft.iter().map(|v| v * kx).collect();
    let mut series = Vec::new();
    let mut rest = Vec::new();
    let mut markers = Vec::new();
    let mut said = Vec::new();
    for (i, (m, row)) in d.modes.iter().zip(rows).enumerate() {
        let Some(row) = *row else { continue };
        let base = MODE_SPACING * row as f64;
        let colour = PALETTE[(i + 1) % PALETTE.len()];
        let name = mode_label(i, m.f_hz, m.damping_ratio, m.oscillatory, m.dominant);
        series.push(Series {
            name: name.clone(),
            colour,
            width: 2.5,
            faint: false,
            ghost: false,
            style: Style::PLAIN,
            x: x.clone(),
            y: m.body.iter().map(|v| Some(base + v)).collect(),
        });
        // The car at rest under each mode, after the modes (one CSV table of the shapes).
        rest.push(Series {
            name: format!("mode {} at rest", i + 1),
            colour,
            width: 1.0,
            faint: true,
            ghost: false,
            style: Style::PLAIN,
            x: vec![x[0], x[x.len() - 1]],
            y: vec![Some(base), Some(base)],
        });
        if let Some((xg, v)) = m.transformer {
            markers.push(Marker {
                label: format!("transformer, mode {}", i + 1),
                colour: [40, 140, 60],
                x: xg * kx,
                y: base + v,
            });
        }
        for &(xb, v) in &m.bogies {
            markers.push(Marker {
                label: format!("bogie, mode {}", i + 1),
                colour: [90, 90, 90],
                x: xb * kx,
                y: base + v,
            });
        }
        said.push(name);
    }
    series.extend(rest);
    let description = format!(
        "The car's {} modes from the complex eigenvalues of its state matrix, each drawn as the body's deflection z(x) = z + (x − L/2)θ + φ(x)q_B along the car, normalised to a largest displacement of 1 and stacked {MODE_SPACING} apart; green dots: the transformer at x_g, grey dots: the bogies under their axles. {}.",
        d.modes.len(),
        said.join("; ")
    );
    linear_plot(
        spec,
        x_label(spec, None, units),
        y_axis(spec, true, units).0,
        series,
        markers,
        None,
        description,
    )
}

fn point_name(p: ResponsePoint) -> String {
    match p {
        ResponsePoint::FrontEnd => "front end".into(),
        ResponsePoint::Centre => "car centre".into(),
        ResponsePoint::RearEnd => "rear end".into(),
        ResponsePoint::Transformer => "transformer".into(),
        ResponsePoint::Body(x) => format!("x = {x} ft"),
    }
}

/// Fig. 12: A_rms at the front end, centre, rear end and transformer against train speed,
/// the delay re-evaluated at each speed.
fn speed_plot(
    spec: &FigureSpec,
    car: &ExtendedCar,
    s: &FigureSettings,
    units: Units,
) -> Result<Plot, InputError> {
    let d = ext_speed_figure(car, s, s.rms_rel_tol())?;
    let (y_label, q) = y_axis(spec, s.spectrum.is_absolute(), units);
    let (kx, ky) = (units.factor(Quantity::Speed), units.factor(q));
    let x: Vec<f64> = d.speeds_mph.iter().map(|v| v * kx).collect();
    let series = d
        .rms_g
        .iter()
        .enumerate()
        .map(|(i, v)| Series {
            name: point_name(ResponsePoint::MAIN[i]),
            colour: EXT_COLOURS[i],
            width: 2.5,
            faint: false,
            ghost: false,
            style: EXT_STYLES[i],
            x: x.clone(),
            y: v.iter().map(|v| v.map(|v| v * ky)).collect(),
        })
        .collect();
    let summary: Vec<String> = ResponsePoint::MAIN
        .iter()
        .zip(&d.at_input)
        .map(|(p, a)| {
            format!(
                "{} {} {}",
                point_name(*p),
                fmt(a.map(|v| v * ky)),
                units.symbol(q)
            )
        })
        .collect();
    let speed_unit = units.symbol(Quantity::Speed);
    let (current, head) = match &s.spectrum {
        RandomInput::Track(t) => (Some(t.speed_mph), format!(
            "rms acceleration over {}–{} Hz at the front end, centre, rear end and transformer against train speed on {}. At {} {speed_unit}: {}.",
            s.rms_band.lo_hz, s.rms_band.hi_hz, t.spectrum.label(), fmt_tick(t.speed_mph * kx), summary.join(", ")
        )),
        RandomInput::Paper(_) => (None, format!(
            "rms acceleration over {}–{} Hz per unit K^½ against train speed for the spatial roughness K·ν^−n with the chosen n; choose a track spectrum for absolute values.",
            s.rms_band.lo_hz, s.rms_band.hi_hz
        )),
    };
    let delay = if car.speed_mph.is_some() {
        " The axles' delay is that of each speed."
    } else {
        " The axles' delay is off (every axle in phase)."
    };
    Ok(linear_plot(
        spec,
        x_label(spec, None, units),
        y_label,
        series,
        vec![],
        current.map(|v| v * kx),
        head + delay,
    ))
}

/// Figs. 13a (rms and a_w) and 13b (W_z) along the extended car, its four points marked (the
/// transformer's value at its x_g).
fn seat_plot(
    spec: &FigureSpec,
    car: &ExtendedCar,
    s: &FigureSettings,
    units: Units,
) -> Result<Plot, InputError> {
    let l = car.car.length_ft;
    let curve = |c: ExtSeatProfile| SeatCurve {
        marked: [0.0, 0.5 * l, l, c.transformer_x_ft]
            .into_iter()
            .zip(ResponsePoint::MAIN)
            .zip(c.at_points)
            .zip(EXT_COLOURS)
            .map(|(((x_ft, p), v), colour)| (point_name(p), colour, x_ft, v))
            .collect(),
        x_ft: c.x_ft,
        value: c.value,
    };
    let profile = |q| ext_seat_profile(car, s, q, s.rms_rel_tol()).map(curve);
    let curves = if spec.layout == Layout::SeatsAw {
        SeatCurves::Aw {
            rms: profile(SeatQuantity::RmsG)?,
            aw: profile(SeatQuantity::AwG)?,
        }
    } else {
        SeatCurves::Wz(profile(SeatQuantity::Wz)?)
    };
    Ok(seat_layout(
        spec,
        s,
        units,
        curves,
        &SeatWords {
            places: "the front end, centre, rear end and the transformer at its x_g",
            car_text: format!(", for {}", delay_text(car, units)),
        },
    ))
}

/// Fig. 14: a_w at the front end, centre and rear end against train speed (the delay of each
/// speed), for the car and, when there is one, the optimised paper parameters in it.
fn comfort_speed_plot(
    spec: &FigureSpec,
    car: &ExtendedCar,
    s: &FigureSettings,
    units: Units,
) -> Result<Plot, InputError> {
    let d = ext_comfort_speed_figure(car, s, s.rms_rel_tol())?;
    let names = EXT_COMFORT_POINTS.map(point_name);
    Ok(comfort_speed_layout(
        spec,
        s,
        units,
        &d,
        &ComfortLooks {
            names: &names,
            colours: [
                &[EXT_COLOURS[0], EXT_COLOURS[1], EXT_COLOURS[2]],
                &[[120, 30, 10], [10, 40, 120], [90, 30, 100]],
            ],
            styles: &[EXT_STYLES[0], EXT_STYLES[1], EXT_STYLES[2]],
            short_names: &["front end", "centre", "rear end"],
            places: "the front end, centre and rear end",
            car_text: Some(delay_text(car, units)),
            no_optimum: "",
        },
    ))
}
