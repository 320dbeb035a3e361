//! A ride's figures (issue 13), laid out from its study ([`crate::study::ride_study`]): the
//! acceleration history at one point with EN 12299's C_Cz(t) over it, the distribution of the
//! 5-s rms values with their 95th percentile and EN 12299's scale of N_MV, and the simulated
//! acceleration PSD over the frequency-domain one. The history and the distribution are in
//! m/s² in either unit system (the unit EN 12299 and ISO 2631-1 quote, as a_w's figures are);
//! the PSD in g²/Hz or (m/s²)²/Hz.

use super::EXT_COLOURS;
use crate::analysis::time_comfort::{
    continuous_comfort_rating, COMFORT_PERCENTILE, MEAN_COMFORT_SCALE,
};
use crate::figures::catalogue::FigureId;
use crate::figures::plot::{fmt_sig, note_off_scale, Dash, Plot, Series, Style};
use crate::study::{Envelope, RidePointStudy, RideStudy};
use crate::units::{Quantity, Units, M_S2_PER_G};

/// The ride's figures, in the page's order.
pub const RIDE_FIGURES: [FigureId; 3] =
    [FigureId::RideHistory, FigureId::RideRms, FigureId::RidePsd];

/// EN 12299's N_MV = 6·a_ZP95: the factor between a 5-s rms value and the index.
const N_MV_PER_A_M_S2: f64 = 6.0;

/// Dark grey of the reference lines (the rating scale, the percentile).
const INK: [u8; 3] = [60, 60, 60];

fn plot(id: FigureId, x_label: String, y_label: String, log_axes: bool) -> Plot {
    Plot {
        id,
        title: id.spec().title.to_string(),
        x_label,
        y_label,
        log_axes,
        series: Vec::new(),
        markers: Vec::new(),
        current_x: None,
        description: String::new(),
        reciprocal_x_label: None,
    }
}

/// The envelope as one line through each bucket's lowest and highest value in turn (at the
/// bucket's middle), which at a bucket a pixel fills the band between them, times `scale`.
fn zigzag(e: &Envelope, scale: f64) -> (Vec<f64>, Vec<Option<f64>>) {
    let mut x = Vec::with_capacity(2 * e.values.len());
    let mut y = Vec::with_capacity(2 * e.values.len());
    for (i, [lo, hi]) in e.values.iter().enumerate() {
        let t = e.t0_s + (i as f64 + 0.5) * e.bucket_s;
        x.extend([t, t]);
        y.extend([Some(lo * scale), Some(hi * scale)]);
    }
    (x, y)
}

fn ride_words(ride: &RideStudy, p: &RidePointStudy, units: Units) -> String {
    let speed = ride.speed_mph * units.factor(Quantity::Speed);
    format!(
        "The {} over a {} s ride at {} {} (every {} s, {} samples)",
        p.name.replace('_', " "),
        fmt_sig(ride.duration_s),
        fmt_sig(speed),
        units.symbol(Quantity::Speed),
        fmt_sig(ride.dt_s),
        ride.samples
    )
}

/// The acceleration history of the ride's point `point` (an index of its points), m/s², as
/// each bucket's lowest-to-highest band, with EN 12299's C_Cz(t) (the 5-s running rms of the
/// W_b-weighted acceleration) over it.
pub fn ride_history_plot(ride: &RideStudy, point: usize, units: Units) -> Option<Plot> {
    let p = ride.points.get(point)?;
    let colour = EXT_COLOURS[point % EXT_COLOURS.len()];
    // The band in the point's colour, lightened 60 % towards white, under C_Cz(t).
    let light = colour.map(|c| (f64::from(c) + (255.0 - f64::from(c)) * 0.6).round() as u8);
    let mut out = plot(
        FigureId::RideHistory,
        "time t (s)".into(),
        "acceleration (m/s²)".into(),
        false,
    );
    let (x, y) = zigzag(&p.acceleration_g, M_S2_PER_G);
    out.series.push(Series {
        name: "acceleration (each pixel's lowest to highest)".into(),
        colour: light,
        width: 1.0,
        faint: false,
        style: Style::PLAIN,
        ghost: false,
        x,
        y,
    });
    let (x, y) = zigzag(&p.cc_z_m_s2, 1.0);
    out.series.push(Series {
        name: "C_Cz(t): 5-s rms, W_b-weighted".into(),
        colour,
        width: 2.5,
        faint: false,
        style: Style::PLAIN,
        ghost: false,
        x,
        y,
    });
    let peak = p
        .acceleration_g
        .values
        .iter()
        .map(|[lo, hi]| lo.abs().max(hi.abs()))
        .fold(0.0, f64::max)
        * M_S2_PER_G;
    let (cc_max, cc_at) =
        p.cc_z_m_s2
            .values
            .iter()
            .enumerate()
            .fold((0.0f64, 0.0), |(m, at), (i, [_, hi])| {
                if *hi > m {
                    (
                        *hi,
                        p.cc_z_m_s2.t0_s + (i as f64 + 0.5) * p.cc_z_m_s2.bucket_s,
                    )
                } else {
                    (m, at)
                }
            });
    let cc = if p.cc_z_m_s2.values.is_empty() {
        "The ride is shorter than 5 s: C_Cz(t) has no value.".to_string()
    } else {
        format!(
            "C_Cz(t) is highest, {} m/s², at t = {} s (EN 12299's continuous comfort: {}).",
            fmt_sig(cc_max),
            fmt_sig(cc_at),
            continuous_comfort_rating(cc_max)
        )
    };
    out.description = format!(
        "{}: the vertical acceleration in m/s² (the unit EN 12299 quotes, in either unit \
         system), drawn as a band from each pixel's lowest to its highest value; its largest \
         |a| is {} m/s² and its rms {} m/s². {cc}",
        ride_words(ride, p, units),
        fmt_sig(peak),
        fmt_sig(p.comfort.rms_g * M_S2_PER_G),
    );
    Some(note_off_scale(out))
}

/// A vertical line at `x` from 0 to `top`, its name written at its top.
fn vertical(name: String, x: f64, top: f64, dash: Dash) -> Series {
    Series {
        name,
        colour: INK,
        width: 1.25,
        faint: false,
        style: Style {
            dash,
            mark: None,
            label_on_line: true,
        },
        ghost: false,
        x: vec![x, x],
        y: vec![Some(0.0), Some(top)],
    }
}

/// The distribution of the ride's 5-s rms values at point `point` (a histogram of
/// ⌈√N⌉ bins, 5 … 30, from 0), their 95th percentile a_ZP95 marked (the dashed line, labelled
/// with it and N_MV,z = 6·a_ZP95) and EN 12299's scale of N_MV as the labelled lines
/// a = N_MV/6, up to the first above every value.
pub fn ride_rms_plot(ride: &RideStudy, point: usize, units: Units) -> Option<Plot> {
    let p = ride.points.get(point)?;
    let colour = EXT_COLOURS[point % EXT_COLOURS.len()];
    let mut out = plot(
        FigureId::RideRms,
        "5-s rms of the W_b-weighted acceleration (m/s²)".into(),
        "5-s blocks".into(),
        false,
    );
    let v = &p.block_rms_m_s2;
    let p95 = p.comfort.cc_z_p95_m_s2;
    let words = ride_words(ride, p, units);
    if v.is_empty() {
        out.description =
            format!("{words}: shorter than 5 s, so there is no 5-s rms value and no a_ZP95.");
        return Some(note_off_scale(out));
    }
    let highest = v.iter().copied().fold(0.0, f64::max).max(p95);
    let lowest = v.iter().copied().fold(f64::INFINITY, f64::min);
    let bins = ((v.len() as f64).sqrt().ceil() as usize).clamp(5, 30);
    // The bins span the values (the axis still starts at 0, where the scale begins).
    let span = highest - lowest;
    let width = if span > 0.0 {
        span * 1.0001 / bins as f64
    } else {
        (highest.abs() * 0.01).max(1e-9)
    };
    let start = if span > 0.0 {
        lowest
    } else {
        lowest - 0.5 * width * bins as f64
    };
    let mut counts = vec![0usize; bins];
    for &x in v {
        counts[(((x - start) / width) as usize).min(bins - 1)] += 1;
    }
    let edge = |i: usize| start + i as f64 * width;
    // From 0 along the axis, so that the axis starts where the scale does.
    let (mut x, mut y) = (
        vec![0.0_f64.min(edge(0)), edge(0)],
        vec![Some(0.0), Some(0.0)],
    );
    for (i, &c) in counts.iter().enumerate() {
        let c = c as f64;
        x.extend([edge(i), edge(i + 1)]);
        y.extend([Some(c), Some(c)]);
    }
    x.push(edge(bins));
    y.push(Some(0.0));
    out.series.push(Series {
        name: format!("5-s rms values ({} blocks)", v.len()),
        colour,
        width: 2.0,
        faint: false,
        style: Style::PLAIN,
        ghost: false,
        x,
        y,
    });
    let most = counts.iter().copied().max().unwrap_or(1).max(1) as f64;
    // EN 12299's scale of N_MV, as 5-s rms values a = N_MV/6, up to the first boundary above
    // every value (so the band a_ZP95 falls in is closed on both sides).
    let mut scale = Vec::new();
    for (limit, below) in MEAN_COMFORT_SCALE {
        let a = limit / N_MV_PER_A_M_S2;
        out.series.push(vertical(
            format!("N_MV,z = {}", fmt_sig(limit)),
            a,
            most,
            Dash::Solid,
        ));
        scale.push(format!(
            "{} m/s² (N_MV,z = {}: {below} below it)",
            fmt_sig(a),
            fmt_sig(limit)
        ));
        if a > highest {
            break;
        }
    }
    out.series.push(vertical(
        format!("a_ZP95 = {} m/s²", fmt_sig(p95)),
        p95,
        0.8 * most,
        Dash::Dashed,
    ));
    out.description = format!(
        "{words}: the distribution of its {} consecutive 5-s rms values of the W_b-weighted \
         acceleration, from {} to {} m/s², in {bins} bins. Their {}th percentile a_ZP95 = {} m/s² (the dashed \
         line) gives EN 12299's vertical term N_MV,z = 6·a_ZP95 = {}: {}. The solid lines are \
         the scale's boundaries {}. N_MV's lateral and longitudinal terms need a model with \
         those motions, which this one does not have: N_MV,z is a lower bound of N_MV.",
        v.len(),
        fmt_sig(lowest),
        fmt_sig(highest),
        COMFORT_PERCENTILE,
        fmt_sig(p95),
        fmt_sig(p.comfort.n_mv_z),
        p.n_mv_z_rating,
        scale.join(", ")
    );
    Some(note_off_scale(out))
}

/// The simulated acceleration PSD at point `point` (Welch), with its 95 % band, over the
/// frequency-domain PSD of the same car, speed and spectrum, in `units`, on log axes; `None`
/// for a ride with no spectrum to compare with (a defect).
pub fn ride_psd_plot(ride: &RideStudy, point: usize, units: Units) -> Option<Plot> {
    let p = ride.points.get(point)?;
    let psd = p.psd.as_ref()?;
    let colour = EXT_COLOURS[point % EXT_COLOURS.len()];
    let k = units.factor(Quantity::OutputPsd);
    let mut out = plot(
        FigureId::RidePsd,
        "frequency (Hz)".into(),
        format!("acceleration PSD ({})", units.symbol(Quantity::OutputPsd)),
        true,
    );
    let scaled = |v: &[f64], f: f64| v.iter().map(|y| Some(y * k * f)).collect::<Vec<_>>();
    let band = |name: &str, f: f64| Series {
        name: name.into(),
        colour: [150, 150, 150],
        width: 1.0,
        faint: false,
        style: Style {
            dash: Dash::Dotted,
            mark: None,
            label_on_line: false,
        },
        ghost: false,
        x: psd.f_hz.clone(),
        y: scaled(&psd.simulated_g2_per_hz, f),
    };
    out.series
        .push(band("simulated, 95 % band", psd.upper_factor));
    // Thin (faint): the band's other edge, kept out of the legend, which names the band once.
    out.series.push(Series {
        faint: true,
        ..band("simulated, 95 % band (lower edge)", psd.lower_factor)
    });
    out.series.push(Series {
        name: "simulated (Welch)".into(),
        colour,
        width: 1.0,
        faint: false,
        style: Style::PLAIN,
        ghost: false,
        x: psd.f_hz.clone(),
        y: scaled(&psd.simulated_g2_per_hz, 1.0),
    });
    out.series.push(Series {
        name: "frequency domain |H|²·S".into(),
        colour: [20, 20, 20],
        width: 2.5,
        faint: false,
        style: Style::PLAIN,
        ghost: false,
        x: psd.f_hz.clone(),
        y: scaled(&psd.frequency_g2_per_hz, 1.0),
    });
    let within = psd
        .simulated_g2_per_hz
        .iter()
        .zip(&psd.frequency_g2_per_hz)
        .filter(|&(&s, &f)| f >= s * psd.lower_factor && f <= s * psd.upper_factor)
        .count();
    let n = psd.f_hz.len().max(1);
    let rms_k = units.factor(Quantity::Rms);
    let rms = match p.frequency_rms_g {
        Some(f) => format!(
            " The simulated rms is {} {u}, the frequency domain's {} {u} ({:+.1} %).",
            fmt_sig(p.comfort.rms_g * rms_k),
            fmt_sig(f * rms_k),
            100.0 * (p.comfort.rms_g / f - 1.0),
            u = units.symbol(Quantity::Rms)
        ),
        None => String::new(),
    };
    out.description = format!(
        "{}: the acceleration PSD estimated from the history (Welch: Hann windows of {} s, half \
         overlapping, {} degrees of freedom; its 95 % band from {}× to {}× the estimate, \
         dotted) over the frequency-domain PSD |H(f)|²·S(f) of the same car, speed and track \
         spectrum (thick), in {}. At {} of the {} frequencies from {} to {} Hz ({} %) the \
         frequency-domain PSD lies within the band (95 % expected).{rms}",
        ride_words(ride, p, units),
        fmt_sig(psd.segment_s),
        fmt_sig(psd.dof),
        fmt_sig(psd.lower_factor),
        fmt_sig(psd.upper_factor),
        units.symbol(Quantity::OutputPsd),
        within,
        psd.f_hz.len(),
        fmt_sig(psd.f_hz.first().copied().unwrap_or(0.0)),
        fmt_sig(psd.f_hz.last().copied().unwrap_or(0.0)),
        (100.0 * within as f64 / n as f64).round()
    );
    Some(note_off_scale(out))
}
