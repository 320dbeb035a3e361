//! The car animated (issue 13): one function, [`AnimatedCar::frame`], turns the car's
//! coordinates and the track under it into a frame's geometry (the body bending and pitching,
//! the bogies with their axles and primary springs, the secondary springs, the transformer on
//! its spring at x_g, the track), so that a front end only maps feet to pixels and strokes the
//! lines. Two sources feed it: a ride's recorded frames ([`RideAnimation`], from
//! [`crate::simulation::RideFrames`]) and a mode of the car oscillating at its frequency
//! ([`ModeAnimation`]).
//!
//! Geometry (ft): x along the car from its front end (x = 0 leads; drawn on the left, as the
//! model diagram and the mode figure draw it, so the car runs to the left and the track
//! scrolls to the right), y up from the rail at rest. Horizontally to scale; the heights at
//! rest are a schematic stack ([`WHEEL_RADIUS_FT`] …). Every element moves vertically by
//! `scale` × its displacement: the body at x by z(x) = z + (x − L/2)θ + φ(x) q_B with
//! φ(x) = 1 − (π/2) sin(πx/L) (docs/model.md §14), a bogie frame at x by z_t + (x − x_c)θ_t,
//! the transformer by g, an axle by its input s_k, the track by its elevation u. The view
//! follows the track: the straight line a + b(x − L/2) fitted by least squares to the track
//! drawn under the car is taken off every displacement before scaling (a vertical shift and a
//! small rotation of the whole picture, which changes no spring's deflection), so that the
//! track's long waves do not carry the exaggerated car off the canvas.
//!
//! The track drawn is what the model's axles read: with the axles' delays on (the extended car
//! at a speed) the profile under the car, each axle sitting on it at its own position; with
//! every axle in phase (the paper's model, or the delay off) the one input, drawn level under
//! the whole car.

use super::layout::mode_label;
use crate::car::extended::{Dof, ExtMode, ExtendedCar, ExtendedResponse, MAX_AXLES};
use crate::car::{mode_shape, CarParameters};
use crate::error::{check_range, InputError};
use crate::numeric::lin_space;
use crate::simulation::{RideFrames, TRACK_MARGIN_CARS};
use crate::study::{mode_figure, normalised_mode_shape};
use num_complex::Complex64;
use serde::Serialize;
use std::f64::consts::PI;

/// The wheels' radius, ft (the axle centre's height above the rail at rest).
pub const WHEEL_RADIUS_FT: f64 = 1.5;
/// A bogie frame's centre line above the rail at rest, ft.
pub const BOGIE_Y_FT: f64 = 3.2;
/// Half a bogie frame's depth, ft.
pub const BOGIE_HALF_HEIGHT_FT: f64 = 0.4;
/// The body's floor above the rail at rest, ft.
pub const FLOOR_Y_FT: f64 = 5.6;
/// The body's height, floor to roof, ft.
pub const BODY_HEIGHT_FT: f64 = 8.0;
/// The transformer's spring at rest (the floor to the top of its box), ft.
pub const TRANSFORMER_DROP_FT: f64 = 1.4;
/// Half the transformer box's height, ft.
pub const TRANSFORMER_HALF_HEIGHT_FT: f64 = 0.6;
/// Points of the body's polyline besides the trucks and the transformer.
pub const BODY_POINTS: usize = 49;
/// Largest exaggeration factor.
pub const MAX_SCALE: f64 = 10_000.0;
/// A mode's largest displacement before exaggeration, ft (1 in).
pub const MODE_AMPLITUDE_FT: f64 = 1.0 / 12.0;
/// An overdamped mode (a real root) is shown decaying from its shape over this many time
/// constants 1/|λ|, then again.
pub const OVERDAMPED_LOOP_TIME_CONSTANTS: f64 = 3.0;
/// The suggested scale makes the largest drawn displacement of a ride about this, ft.
pub const SUGGESTED_DISPLACEMENT_FT: f64 = 1.5;
/// Frames a suggested scale looks at, at most (evenly through the ride).
const SUGGEST_FRAMES: usize = 600;

/// The car's position at one moment: its coordinates and its axles' inputs.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CarPose {
    /// Body bounce z at the centre, ft.
    pub z_ft: f64,
    /// Body pitch θ, rad (positive: the rear end up).
    pub pitch_rad: f64,
    /// Bending amplitude q_B, ft.
    pub bending_ft: f64,
    /// Transformer displacement g, ft (none without an underfloor mass).
    pub transformer_ft: Option<f64>,
    /// Each bogie's bounce z_t, ft, and pitch θ_t, rad (positive: its rear axle up); a massless
    /// bogie's from its axles' inputs (it sits on them).
    pub bogies: [(f64, f64); 2],
    /// The input s_k under each axle, ft, front to rear.
    pub inputs_ft: Vec<f64>,
}

/// One frame's geometry, ft (x from the front end, y up from the rail at rest).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CarFrame {
    /// The body's polyline positions.
    pub body_x_ft: Vec<f64>,
    /// Its floor (the bottom edge) and roof at those positions.
    pub floor_ft: Vec<f64>,
    pub roof_ft: Vec<f64>,
    /// The track under the car, (x, y), ascending in x.
    pub track: Vec<[f64; 2]>,
    /// Each axle's centre (x, y); the wheel of [`WHEEL_RADIUS_FT`] touches the track there.
    pub wheels: Vec<[f64; 2]>,
    /// Each bogie frame's centre line, (x₀, y₀, x₁, y₁).
    pub bogies: Vec<[f64; 4]>,
    /// Each primary spring, (x, y at the axle, x, y under the bogie frame); none for a
    /// massless bogie on a rigid primary.
    pub primary: Vec<[f64; 4]>,
    /// Each secondary spring at a truck centre, (x, y on the bogie, x, y at the floor).
    pub secondary: Vec<[f64; 4]>,
    /// The transformer's spring, (x_g, y at the floor, x_g, y at the box's top); the box hangs
    /// below it, [`CarLayout::transformer_half_ft`] across and 2·[`TRANSFORMER_HALF_HEIGHT_FT`]
    /// deep.
    pub transformer: Option<[f64; 4]>,
    /// The view's line taken off every displacement: (a ft at x = L/2, b ft/ft).
    pub reference: [f64; 2],
}

/// What stays the same from frame to frame: the extent at rest and the sizes of the parts.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CarLayout {
    pub length_ft: f64,
    /// The drawn track's ends, ft (the car's ends ± [`TRACK_MARGIN_CARS`] L).
    pub x_range_ft: [f64; 2],
    /// The rail and the roof at rest, ft.
    pub y_range_ft: [f64; 2],
    pub wheel_radius_ft: f64,
    pub bogie_half_height_ft: f64,
    pub body_height_ft: f64,
    /// Half the transformer box's width and height, ft.
    pub transformer_half_ft: [f64; 2],
    /// Whether the bogies have mass on a primary suspension (else rigid, on their axles).
    pub primary: bool,
    /// Whether every axle reads the same input (the paper's model, or the delay off).
    pub in_phase: bool,
}

/// A car ready to be drawn: its geometry and how its coordinates map to the drawing.
#[derive(Clone, Debug, PartialEq)]
pub struct AnimatedCar {
    car: ExtendedCar,
    /// The coordinates, in the order the motions give them.
    dofs: Vec<Dof>,
    axle_x_ft: Vec<f64>,
    in_phase: bool,
    body_x_ft: Vec<f64>,
}

impl AnimatedCar {
    /// The paper's 3-DOF car: q = (A, B, g), the body at x displaced A + φ(x) B (bounce and
    /// bending, no pitch), massless trucks on their one in-phase input.
    pub fn paper(p: &CarParameters) -> Result<AnimatedCar, InputError> {
        p.validate()?;
        Ok(AnimatedCar::new(
            ExtendedCar::from_paper(*p),
            vec![Dof::BodyBounce, Dof::Bending, Dof::Transformer],
            true,
        ))
    }

    /// The extended car, its coordinates in [`ExtendedResponse::dofs`] order; its axles in
    /// phase when it has no speed (the delay off).
    pub fn extended(e: &ExtendedCar) -> Result<AnimatedCar, InputError> {
        let r = ExtendedResponse::new(e)?;
        Ok(AnimatedCar::new(
            *e,
            r.dofs().to_vec(),
            e.speed_mph.is_none(),
        ))
    }

    fn new(car: ExtendedCar, dofs: Vec<Dof>, in_phase: bool) -> AnimatedCar {
        let l = car.car.length_ft;
        let mut body_x_ft = lin_space(0.0, l, BODY_POINTS);
        body_x_ft.extend([car.car.truck_ft, l - car.car.truck_ft]);
        if car.car.transformer_weight_lb > 0.0 {
            body_x_ft.push(car.transformer_x_ft);
        }
        crate::numeric::sort_f64(&mut body_x_ft);
        body_x_ft.dedup();
        AnimatedCar {
            axle_x_ft: car.axle_positions_ft(),
            car,
            dofs,
            in_phase,
            body_x_ft,
        }
    }

    /// Number of coordinates.
    pub fn dof_count(&self) -> usize {
        self.dofs.len()
    }

    /// The axles' positions from the front end, ft.
    pub fn axle_x_ft(&self) -> &[f64] {
        &self.axle_x_ft
    }

    /// Whether every axle reads the same input.
    pub fn in_phase(&self) -> bool {
        self.in_phase
    }

    /// How far behind the leading axle axle k reads the track, ft (0 for all in phase).
    pub fn axle_offset_ft(&self) -> Vec<f64> {
        let x0 = self.axle_x_ft[0];
        self.axle_x_ft
            .iter()
            .map(|x| if self.in_phase { 0.0 } else { x - x0 })
            .collect()
    }

    fn length(&self) -> f64 {
        self.car.car.length_ft
    }

    fn margin(&self) -> f64 {
        TRACK_MARGIN_CARS * self.length()
    }

    fn has_primary(&self) -> bool {
        self.car.bogie_weight_lb > 0.0
    }

    fn truck_centres(&self) -> [f64; 2] {
        let (l, xt) = (self.length(), self.car.car.truck_ft);
        [xt, l - xt]
    }

    /// The extent and the parts' sizes.
    pub fn layout(&self) -> CarLayout {
        let (l, m) = (self.length(), self.margin());
        CarLayout {
            length_ft: l,
            x_range_ft: [-m, l + m],
            y_range_ft: [0.0, FLOOR_Y_FT + BODY_HEIGHT_FT],
            wheel_radius_ft: WHEEL_RADIUS_FT,
            bogie_half_height_ft: BOGIE_HALF_HEIGHT_FT,
            body_height_ft: BODY_HEIGHT_FT,
            transformer_half_ft: [(0.035 * l).max(2.0), TRANSFORMER_HALF_HEIGHT_FT],
            primary: self.has_primary(),
            in_phase: self.in_phase,
        }
    }

    /// The pose of coordinates `q` (in this car's order) with the axles' inputs `inputs_ft`
    /// (front to rear; missing ones 0).
    pub fn pose(&self, q: &[f64], inputs_ft: &[f64]) -> CarPose {
        let na = self.axle_x_ft.len();
        let inputs: Vec<f64> = (0..na)
            .map(|k| inputs_ft.get(k).copied().unwrap_or(0.0))
            .collect();
        let mut pose = CarPose {
            z_ft: 0.0,
            pitch_rad: 0.0,
            bending_ft: 0.0,
            transformer_ft: None,
            bogies: [(0.0, 0.0); 2],
            inputs_ft: inputs,
        };
        // A massless bogie sits on its axles.
        let per = na / 2;
        for j in 0..2 {
            let s = &pose.inputs_ft[j * per..(j + 1) * per];
            let x = &self.axle_x_ft[j * per..(j + 1) * per];
            let z = s.iter().sum::<f64>() / per as f64;
            let pitch = if per == 2 {
                (s[1] - s[0]) / (x[1] - x[0])
            } else {
                0.0
            };
            pose.bogies[j] = (z, pitch);
        }
        for (d, &v) in self.dofs.iter().zip(q) {
            match *d {
                Dof::BodyBounce => pose.z_ft = v,
                Dof::BodyPitch => pose.pitch_rad = v,
                Dof::Bending => pose.bending_ft = v,
                Dof::Transformer => pose.transformer_ft = Some(v),
                Dof::BogieBounce(j) => pose.bogies[j.min(1)].0 = v,
                Dof::BogiePitch(j) => pose.bogies[j.min(1)].1 = v,
            }
        }
        if self.car.car.transformer_weight_lb > 0.0 && pose.transformer_ft.is_none() {
            pose.transformer_ft = Some(0.0);
        }
        pose
    }

    /// The body's displacement at `x_ft`, z + (x − L/2)θ + φ(x) q_B, ft.
    pub fn body_ft(&self, pose: &CarPose, x_ft: f64) -> f64 {
        let l = self.length();
        pose.z_ft + (x_ft - 0.5 * l) * pose.pitch_rad + mode_shape(x_ft / l) * pose.bending_ft
    }

    /// The frame of `pose` over `track` ((x, elevation ft) ascending in x, as
    /// [`RideAnimation`] and [`ModeAnimation`] make it), every displacement × `scale` (0 <
    /// scale ≤ [`MAX_SCALE`], refused naming `scale`).
    pub fn frame(
        &self,
        pose: &CarPose,
        track: &[[f64; 2]],
        scale: f64,
    ) -> Result<CarFrame, InputError> {
        check_range(
            "scale",
            "exaggeration factor of the displacements",
            scale,
            0.0,
            false,
            MAX_SCALE,
        )?;
        let l = self.length();
        let [a, b] = reference_line(track, 0.5 * l);
        let y = |rest: f64, x: f64, disp: f64| rest + scale * (disp - (a + b * (x - 0.5 * l)));
        let floor: Vec<f64> = self
            .body_x_ft
            .iter()
            .map(|&x| y(FLOOR_Y_FT, x, self.body_ft(pose, x)))
            .collect();
        let roof = floor.iter().map(|f| f + BODY_HEIGHT_FT).collect();
        let track_drawn = track.iter().map(|&[x, u]| [x, y(0.0, x, u)]).collect();
        let wheels = self
            .axle_x_ft
            .iter()
            .zip(&pose.inputs_ft)
            .map(|(&x, &s)| [x, y(WHEEL_RADIUS_FT, x, s)])
            .collect();
        let half_frame = if self.car.axle_spacing_ft > 0.0 {
            0.5 * self.car.axle_spacing_ft + WHEEL_RADIUS_FT
        } else {
            1.5 * WHEEL_RADIUS_FT
        };
        let per = self.axle_x_ft.len() / 2;
        let mut bogies = Vec::with_capacity(2);
        let mut primary = Vec::new();
        let mut secondary = Vec::with_capacity(2);
        for (j, &xc) in self.truck_centres().iter().enumerate() {
            let (zt, th) = pose.bogies[j];
            let at = |x: f64| zt + (x - xc) * th;
            let (x0, x1) = (xc - half_frame, xc + half_frame);
            bogies.push([x0, y(BOGIE_Y_FT, x0, at(x0)), x1, y(BOGIE_Y_FT, x1, at(x1))]);
            if self.has_primary() {
                for k in j * per..(j + 1) * per {
                    let x = self.axle_x_ft[k];
                    primary.push([
                        x,
                        y(WHEEL_RADIUS_FT, x, pose.inputs_ft[k]),
                        x,
                        y(BOGIE_Y_FT - BOGIE_HALF_HEIGHT_FT, x, at(x)),
                    ]);
                }
            }
            secondary.push([
                xc,
                y(BOGIE_Y_FT + BOGIE_HALF_HEIGHT_FT, xc, zt),
                xc,
                y(FLOOR_Y_FT, xc, self.body_ft(pose, xc)),
            ]);
        }
        let transformer = pose.transformer_ft.map(|g| {
            let xg = self.car.transformer_x_ft;
            [
                xg,
                y(FLOOR_Y_FT, xg, self.body_ft(pose, xg)),
                xg,
                y(FLOOR_Y_FT - TRANSFORMER_DROP_FT, xg, g),
            ]
        });
        Ok(CarFrame {
            body_x_ft: self.body_x_ft.clone(),
            floor_ft: floor,
            roof_ft: roof,
            track: track_drawn,
            wheels,
            bogies,
            primary,
            secondary,
            transformer,
            reference: [a, b],
        })
    }
}

/// The least-squares line a + b(x − x_c) through `points` (x, u); (ū, 0) if they share one x,
/// (0, 0) if there are none.
pub fn reference_line(points: &[[f64; 2]], x_c: f64) -> [f64; 2] {
    let n = points.len() as f64;
    if points.is_empty() {
        return [0.0, 0.0];
    }
    let xm = points.iter().map(|p| p[0]).sum::<f64>() / n;
    let um = points.iter().map(|p| p[1]).sum::<f64>() / n;
    let sxx: f64 = points.iter().map(|p| (p[0] - xm).powi(2)).sum();
    let sxu: f64 = points.iter().map(|p| (p[0] - xm) * (p[1] - um)).sum();
    let b = if sxx > 0.0 { sxu / sxx } else { 0.0 };
    [um + b * (x_c - xm), b]
}

/// A ride's animation: the car's recorded frames and the track under it.
#[derive(Clone, Debug, PartialEq)]
pub struct RideAnimation {
    pub car: AnimatedCar,
    pub frames: RideFrames,
}

impl RideAnimation {
    /// The animation of `frames` (checked, named `frames`) for `car`, which must be the car
    /// the ride ran (its coordinates and its axles' offsets).
    pub fn new(car: AnimatedCar, frames: RideFrames) -> Result<RideAnimation, InputError> {
        frames.validate()?;
        if frames.dof_count != car.dof_count() {
            return Err(InputError::new(
                "frames",
                format!(
                    "the ride's frames have {} coordinates, the car {}: animate a ride with the \
                     car it ran",
                    frames.dof_count,
                    car.dof_count()
                ),
            ));
        }
        let offsets = car.axle_offset_ft();
        let matches = if car.in_phase() {
            frames.axle_offset_ft.iter().all(|d| *d == 0.0)
        } else {
            frames.axle_offset_ft.len() == offsets.len()
                && frames
                    .axle_offset_ft
                    .iter()
                    .zip(&offsets)
                    .all(|(a, b)| (a - b).abs() <= 1e-9 * (1.0 + b.abs()))
        };
        if !matches {
            return Err(InputError::new(
                "frames",
                "the ride's axles are not the car's: animate a ride with the car it ran",
            ));
        }
        Ok(RideAnimation { car, frames })
    }

    /// The time of the last frame, s.
    pub fn duration_s(&self) -> f64 {
        self.frames.duration_s()
    }

    /// The pose at `t_s` and the track under the car ((x, elevation), ascending in x).
    pub fn pose_at(&self, t_s: f64) -> (CarPose, Vec<[f64; 2]>) {
        let f = &self.frames;
        let mut q = vec![0.0; f.dof_count];
        f.coordinates_at(t_s, &mut q);
        let t = t_s.clamp(0.0, self.duration_s());
        let t = if t.is_nan() { 0.0 } else { t };
        let lead = f.lead_ft(t);
        let l = self.car.length();
        let m = self.car.margin();
        let x1 = self.car.axle_x_ft[0];
        // Car point x reads the track at lead + x₁ − x.
        let (track, inputs): (Vec<[f64; 2]>, Vec<f64>) = if self.car.in_phase() {
            let s = f.elevation_ft(lead);
            (vec![[-m, s], [l + m, s]], vec![s; self.car.axle_x_ft.len()])
        } else {
            let mut along = Vec::new();
            f.track_between(lead + x1 - l - m, lead + x1 + m, &mut along);
            let track = along.iter().map(|&[xt, u]| [lead + x1 - xt, u]).collect();
            let inputs = self
                .car
                .axle_x_ft
                .iter()
                .map(|&x| f.elevation_ft(lead + x1 - x))
                .collect();
            (track, inputs)
        };
        (self.car.pose(&q, &inputs), track)
    }

    /// The frame at `t_s` (held within the ride), every displacement × `scale`.
    pub fn frame(&self, t_s: f64, scale: f64) -> Result<CarFrame, InputError> {
        let (pose, track) = self.pose_at(t_s);
        self.car.frame(&pose, &track, scale)
    }

    /// A scale that makes the largest drawn displacement (of the body, the bogies, the
    /// transformer, the wheels and the track, from the view's line) about
    /// [`SUGGESTED_DISPLACEMENT_FT`], from up to 600 frames through the ride, rounded down to
    /// 1, 2 or 5 × a power of ten, within 1 … [`MAX_SCALE`].
    pub fn suggested_scale(&self) -> f64 {
        let frames = self.frames.len().max(1);
        let step = frames.div_ceil(SUGGEST_FRAMES).max(1);
        let rest = self.car.frame(&self.car.pose(&[], &[]), &[], 1.0);
        let mut big = 0.0f64;
        if let Ok(rest) = rest {
            for j in (0..frames).step_by(step) {
                if let Ok(f) = self.frame(j as f64 * self.frames.frame_s, 1.0) {
                    big = big.max(largest_move(&f, &rest));
                }
            }
        }
        nice_scale(SUGGESTED_DISPLACEMENT_FT / big)
    }
}

/// The largest vertical move of any drawn point of `f` from the car at rest (`rest`, drawn
/// over no track), ft; the track's from the rail.
fn largest_move(f: &CarFrame, rest: &CarFrame) -> f64 {
    let pairs = |a: &[[f64; 4]], b: &[[f64; 4]]| {
        a.iter()
            .zip(b)
            .flat_map(|(p, q)| [(p[1] - q[1]).abs(), (p[3] - q[3]).abs()])
            .fold(0.0, f64::max)
    };
    let body = f
        .floor_ft
        .iter()
        .zip(&rest.floor_ft)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    let wheels = f
        .wheels
        .iter()
        .zip(&rest.wheels)
        .map(|(a, b)| (a[1] - b[1]).abs())
        .fold(0.0, f64::max);
    let track = f.track.iter().map(|p| p[1].abs()).fold(0.0, f64::max);
    let tr = match (f.transformer, rest.transformer) {
        (Some(a), Some(b)) => pairs(&[a], &[b]),
        _ => 0.0,
    };
    body.max(wheels)
        .max(track)
        .max(tr)
        .max(pairs(&f.bogies, &rest.bogies))
}

/// `s` rounded down to 1, 2 or 5 × 10^k, within 1 … [`MAX_SCALE`] (1 for no motion).
fn nice_scale(s: f64) -> f64 {
    if !s.is_finite() || s <= 1.0 {
        return if s.is_finite() {
            1.0
        } else {
            MAX_SCALE.min(100.0)
        };
    }
    let p = 10f64.powf(s.log10().floor());
    let m = s / p;
    let k = if m >= 5.0 {
        5.0
    } else if m >= 2.0 {
        2.0
    } else {
        1.0
    };
    (k * p).min(MAX_SCALE)
}

/// One mode of the car, as the list to pick from shows it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModeEntry {
    /// Its place in [`animation_modes`] (and [`ModeAnimation::new`]'s `index`).
    pub index: usize,
    /// The mode figure's legend entry: frequency, damping ratio, dominant coordinate.
    pub label: String,
    /// Natural frequency |λ|/2π, Hz.
    pub f_hz: f64,
    /// Damped frequency Im λ/2π, Hz (0 for a real root).
    pub damped_f_hz: f64,
    pub damping_ratio: f64,
    pub oscillatory: bool,
    /// The share of its amplitude a damped oscillation loses per cycle,
    /// 1 − exp(−2πζ/√(1 − ζ²)) (`None` for a real root).
    pub decay_per_cycle: Option<f64>,
    /// The animation's loop, s: one damped period 1/f_d, or for a real root
    /// [`OVERDAMPED_LOOP_TIME_CONSTANTS`]/|λ|.
    pub loop_s: f64,
}

/// Every mode of `car` to animate, ascending in frequency (the mode figure's order). For the
/// paper's model (`paper_model`) the extended car's paper limit without its pitch mode: the
/// paper's model has no pitch coordinate (its in-phase input never excites pitch).
pub fn animation_modes(car: &ExtendedCar, paper_model: bool) -> Result<Vec<ModeEntry>, InputError> {
    let figure = mode_figure(car, 2)?;
    let modes = ExtendedResponse::new(car)?.modes();
    Ok(figure
        .modes
        .iter()
        .zip(&modes)
        .filter(|(line, _)| !(paper_model && line.dominant == Dof::BodyPitch))
        .enumerate()
        .map(|(i, (line, m))| ModeEntry {
            index: i,
            label: mode_label(
                i,
                line.f_hz,
                line.damping_ratio,
                line.oscillatory,
                line.dominant,
            ),
            f_hz: m.f_hz,
            damped_f_hz: m.damped_f_hz,
            damping_ratio: m.damping_ratio,
            oscillatory: m.oscillatory,
            decay_per_cycle: m.oscillatory.then(|| {
                let z = m.damping_ratio.min(1.0 - 1e-12);
                1.0 - (-2.0 * PI * z / (1.0 - z * z).sqrt()).exp()
            }),
            loop_s: if m.oscillatory {
                1.0 / m.damped_f_hz
            } else {
                OVERDAMPED_LOOP_TIME_CONSTANTS / m.eigenvalue.norm().max(1e-12)
            },
        })
        .collect())
}

/// A mode of the car oscillating at its damped frequency, drawn without its decay (its
/// [`ModeEntry::decay_per_cycle`] says what it loses per cycle), the largest displacement
/// [`MODE_AMPLITUDE_FT`] before exaggeration: q(t) = A Re(ψ e^(iω_d t)), ψ the shape scaled so
/// that its largest drawn displacement is 1 at t = 0. A real root is shown decaying,
/// q(t) = A ψ e^(λt), over [`ModeEntry::loop_s`]. The track is level and at rest.
#[derive(Clone, Debug, PartialEq)]
pub struct ModeAnimation {
    pub car: AnimatedCar,
    pub entry: ModeEntry,
    eigenvalue: Complex64,
    shape: Vec<Complex64>,
}

impl ModeAnimation {
    /// Mode `index` of [`animation_modes`]`(car, paper_model)`; an index beyond them is refused
    /// naming `mode` and the range.
    pub fn new(
        car: &ExtendedCar,
        paper_model: bool,
        index: usize,
    ) -> Result<ModeAnimation, InputError> {
        let entries = animation_modes(car, paper_model)?;
        let animated = AnimatedCar::extended(car)?;
        let r = ExtendedResponse::new(car)?;
        let figure = mode_figure(car, 2)?;
        let modes: Vec<ExtMode> = r
            .modes()
            .into_iter()
            .zip(&figure.modes)
            .filter(|(_, line)| !(paper_model && line.dominant == Dof::BodyPitch))
            .map(|(m, _)| m)
            .collect();
        let (Some(entry), Some(mode)) = (entries.get(index), modes.get(index)) else {
            return Err(InputError::new(
                "mode",
                format!(
                    "mode must be an integer with 1 ≤ value ≤ {} (the car's modes), got {}",
                    entries.len(),
                    index + 1
                ),
            ));
        };
        let x = lin_space(0.0, car.car.length_ft, BODY_POINTS);
        let shape = normalised_mode_shape(car, &r, mode, &x);
        Ok(ModeAnimation {
            car: animated,
            entry: entry.clone(),
            eigenvalue: mode.eigenvalue,
            shape,
        })
    }

    /// The coordinates at `t_s` (within the loop), ft and rad.
    pub fn coordinates_at(&self, t_s: f64) -> Vec<f64> {
        let t = if t_s.is_finite() {
            t_s.rem_euclid(self.entry.loop_s)
        } else {
            0.0
        };
        let a = MODE_AMPLITUDE_FT;
        if self.entry.oscillatory {
            let turn = Complex64::from_polar(1.0, self.eigenvalue.im * t);
            self.shape.iter().map(|v| a * (v * turn).re).collect()
        } else {
            let decay = (self.eigenvalue.re * t).exp();
            self.shape.iter().map(|v| a * v.re * decay).collect()
        }
    }

    /// The frame at `t_s`, every displacement × `scale`.
    pub fn frame(&self, t_s: f64, scale: f64) -> Result<CarFrame, InputError> {
        let q = self.coordinates_at(t_s);
        let pose = self.car.pose(&q, &[0.0; MAX_AXLES]);
        let (l, m) = (self.car.length(), self.car.margin());
        self.car.frame(&pose, &[[-m, 0.0], [l + m, 0.0]], scale)
    }
}
