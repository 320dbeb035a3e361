//! Compare and exports (issue 12): a figure against fixed axes (the range kept, what leaves it
//! cut and said with its true maximum), exports carrying the parameters (an SVG's footer,
//! `<desc>` and `<metadata>`, escaped; a CSV's `# ` lines above its header), and the criteria
//! table of several designs against a second computation. Runs natively and in wasm (the SVG
//! checks natively: plotters measures text with a canvas in wasm).
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

mod figure;

use railcar::figures::{
    csv_with_notes, off_scale, off_scale_in, plot_csv, with_y_range, y_view, y_view_in, Plot,
};
use railcar::{criteria_table, output_psd, CriteriaRow, CriteriaTable, Response};
use railcar::{CarParameters, FigureSettings, Location, RandomInput, Units, M_PER_FT};

/// The criteria table's row of the criterion beginning `c` at location `l`.
fn row_of<'a>(t: &'a CriteriaTable, c: &str, l: &str) -> &'a CriteriaRow {
    t.rows
        .iter()
        .find(|r| r.criterion.starts_with(c) && r.location == l)
        .unwrap_or_else(|| panic!("{c} {l}"))
}

fn max_of(plot: &Plot, name: &str) -> f64 {
    let s = plot.series.iter().find(|s| s.name == name).unwrap();
    s.y.iter()
        .flatten()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max)
}

#[test]
fn fixed_axes_keep_the_range_and_say_what_leaves_it() {
    // Fig. 4 of the paper's car, frozen; then the car damped less: its curves rise higher.
    let frozen = y_view(&figure::plot("4", &CarParameters::PAPER));
    let softer = CarParameters {
        ns: 0.04,
        ..CarParameters::PAPER
    };
    let own = figure::plot("4", &softer);
    assert_ne!(
        y_view(&own),
        frozen,
        "the figure's own axes follow the change"
    );
    assert_eq!(y_view_in(&own, Some(frozen)), frozen);
    let fixed = with_y_range(own.clone(), frozen);
    assert!(
        fixed.description.ends_with(&format!(
            "Axes fixed: vertical axis from 0 to {}.",
            sig4(frozen[1])
        )),
        "{}",
        fixed.description
    );
    // Every thick curve above the frozen top is named with its true maximum (read from its
    // series directly).
    let off = off_scale_in(&own, Some(frozen));
    assert!(!off.is_empty());
    for o in off.iter().filter(|o| !o.faint) {
        assert!(o.y > frozen[1]);
        assert_eq!(o.y, max_of(&own, &o.series));
        assert!(
            fixed
                .description
                .contains(&format!("{} rises to {}", o.series, sig4(o.y))),
            "{}: {}",
            o.series,
            fixed.description
        );
    }
    assert!(fixed.description.contains(&format!(
        "Off scale (cut at the axis top, {}",
        sig4(frozen[1])
    )));
    // Only one off-scale sentence: the figure's own (against its own top) is replaced.
    assert_eq!(fixed.description.matches("Off scale").count(), 1);
    // A range high enough: nothing off scale, and none said.
    let roomy = with_y_range(own.clone(), [0.0, 1e9]);
    assert!(off_scale_in(&own, Some([0.0, 1e9])).is_empty());
    assert!(
        !roomy.description.contains("Off scale"),
        "{}",
        roomy.description
    );
    // An unusable range changes nothing.
    for bad in [
        [1.0, 1.0],
        [2.0, 1.0],
        [f64::NAN, 1.0],
        [0.0, f64::INFINITY],
    ] {
        assert_eq!(with_y_range(own.clone(), bad), own, "{bad:?}");
        assert_eq!(y_view_in(&own, Some(bad)), y_view(&own));
    }
    // On log axes a range must be above zero.
    let fig8 = figure::plot("8", &CarParameters::PAPER);
    assert_eq!(y_view_in(&fig8, Some([0.0, 1.0])), y_view(&fig8));
    assert_eq!(y_view_in(&fig8, Some([1e-6, 1.0])), [1e-6, 1.0]);
    // Without a fixed range, the figure's own off-scale list.
    assert_eq!(off_scale_in(&own, None), off_scale(&own));
}

/// Four significant digits as the descriptions write them.
fn sig4(v: f64) -> String {
    let e = v.abs().log10().floor() as i32;
    let decimals = (3 - e).max(0) as usize;
    let t = format!("{v:.decimals$}");
    if t.contains('.') {
        t.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        t
    }
}

#[test]
fn a_csv_export_carries_its_notes_as_comment_lines_above_the_header() {
    let plot = figure::plot("3", &CarParameters::PAPER);
    let csv = plot_csv(&plot);
    let notes = vec![
        "Car: f_g = 4.65 Hz".to_string(),
        "two\nlines, \"quoted\"".to_string(),
    ];
    let out = csv_with_notes(&csv, &notes);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "# Car: f_g = 4.65 Hz");
    assert_eq!(lines[1], "# two lines, \"quoted\"");
    // The first line not begun with '#' is the header, and the table follows unchanged.
    let body: Vec<&str> = lines
        .iter()
        .copied()
        .skip_while(|l| l.starts_with('#'))
        .collect();
    assert_eq!(body, csv.lines().collect::<Vec<_>>());
    assert!(body[0].starts_with('"'), "{}", body[0]);
    // No notes, no change; at most eight lines.
    assert_eq!(csv_with_notes(&csv, &[]), csv);
    let many = vec!["x".to_string(); 20];
    assert_eq!(
        csv_with_notes("", &many).lines().count(),
        railcar::figures::MAX_NOTES
    );
}

native_svg_test! {
    fn an_svg_export_carries_its_notes_escaped_in_a_footer_desc_and_metadata() {
        use railcar::figures::{plot_svg, plot_svg_in};
        let plot = figure::plot("4", &CarParameters::PAPER);
        let notes = vec![
            "Car: f_g = 4.65 Hz, n_g = 0.18, n_s = 0.085".to_string(),
            "Pinned designs: <img src=x onerror=alert(1)> \"q\" 's'".to_string(),
        ];
        let svg = plot_svg_in(&plot, (1280, 794), None, &notes).unwrap();
        assert!(svg.starts_with("<svg"), "{}", &svg[..80]);
        // One document: the footer inside it, the root closed last.
        assert_eq!(svg.matches("</svg>").count(), 1);
        assert!(svg.trim_end().ends_with("</svg>"));
        assert!(svg.contains("<desc>Car: f_g = 4.65 Hz, n_g = 0.18, n_s = 0.085\n"));
        assert!(svg.contains("<metadata><railcar"));
        // Drawn as a footer too (plotters writes each text element's content on its own line).
        assert!(svg.contains(">\nCar: f_g = 4.65 Hz, n_g = 0.18, n_s = 0.085\n<"));
        // Escaped everywhere: no element or attribute from the note.
        assert!(!svg.contains("<img"), "markup injected");
        assert!(svg.contains("&lt;img src=x onerror=alert(1)&gt;"));
        assert_eq!(svg.matches("<svg").count(), 1);
        // Without notes it is the plain export.
        assert_eq!(
            plot_svg_in(&plot, (1280, 794), None, &[]).unwrap(),
            plot_svg(&plot, (1280, 794)).unwrap()
        );
        // A fixed range changes the axis: its top tick differs from the figure's own.
        let fixed = plot_svg_in(&plot, (1280, 794), Some([0.0, 100.0]), &[]).unwrap();
        assert!(fixed.contains(">\n100.0\n<") && !svg.contains(">\n100.0\n<"));
        assert!(plot_svg_in(&plot, (640, 120), None, &notes).is_err());
    }
}

#[test]
fn the_criteria_table_matches_a_second_computation_and_differences_the_first_design() {
    let current = CarParameters {
        ns: 0.12,
        ..CarParameters::PAPER
    };
    let pin = CarParameters::PAPER;
    let s = FigureSettings::default();
    let designs = vec![
        ("current design".to_string(), current),
        ("paper".to_string(), pin),
    ];
    let t = criteria_table(&designs, &s, Units::Us).unwrap();
    assert_eq!(t.designs, ["current design", "paper"]);
    // 3 peaks, 3 rms, a_w and W_z at the end and centre.
    assert_eq!(t.rows.len(), 10);
    let row = |c: &str, l: &str| row_of(&t, c, l);
    for r in &t.rows {
        assert_eq!(
            r.differences[0],
            Some(0.0),
            "{} {}",
            r.criterion,
            r.location
        );
        let (a, b) = (r.values[0].unwrap(), r.values[1].unwrap());
        assert_eq!(r.differences[1], Some(b - a));
        assert_eq!(r.relative[1], Some((b - a) / a));
    }
    // Second method: the largest peak of the transfer function on a dense grid, and the rms as
    // the trapezoidal integral of the output PSD.
    for (j, (loc, name)) in Location::PAPER
        .iter()
        .zip(["car end", "car centre", "transformer"])
        .enumerate()
    {
        for (k, p) in [current, pin].iter().enumerate() {
            let r = Response::new(p);
            let (lo, hi) = (s.peak_band.lo_hz, s.peak_band.hi_hz);
            let n = 60_000;
            let dense = (0..=n)
                .map(|i| r.transfer_functions3(lo + (hi - lo) * i as f64 / n as f64)[j])
                .fold(0.0, f64::max);
            let v = row("largest peak", name).values[k].unwrap();
            assert!(
                (v - dense).abs() <= 1e-5 * dense && v >= dense * (1.0 - 1e-12),
                "{name}: {v} {dense}"
            );
            let (lo, hi) = (s.rms_band.lo_hz.max(1e-6), s.rms_band.hi_hz);
            let n = 200_000;
            let h = (hi - lo) / n as f64;
            let ms: f64 = (0..=n)
                .map(|i| {
                    let w = if i == 0 || i == n { 0.5 } else { 1.0 };
                    w * output_psd(&r, &s.spectrum, lo + h * i as f64, *loc)
                })
                .sum::<f64>()
                * h;
            let rms = row("rms", name).values[k].unwrap();
            assert!(
                (rms - ms.sqrt()).abs() <= 2e-3 * rms,
                "{name}: {rms} {}",
                ms.sqrt()
            );
        }
    }
    // The paper's per-unit-K input: the comfort rows use FRA class 4 at 110 mph, and say so.
    assert!(matches!(s.spectrum, RandomInput::Paper(_)));
    assert!(
        t.comfort_input.contains("FRA class 4 at 110 mph"),
        "{}",
        t.comfort_input
    );
    let aw = row("a_w", "car centre").values[0].unwrap();
    assert!(aw > 0.01 && aw < 2.0, "a_w {aw} m/s²");
    // SI: a transfer function in g per m is the g per ft value over 0.3048; a_w unchanged.
    let si = criteria_table(&designs, &s, Units::Si).unwrap();
    let (us_peak, si_peak) = (t.rows[0].values[0].unwrap(), si.rows[0].values[0].unwrap());
    assert!((si_peak - us_peak / M_PER_FT).abs() <= 1e-12 * si_peak);
    assert_eq!(si.rows[0].unit, "g per m");
    assert_eq!(si.rows[6].values, t.rows[6].values);
    // Refusals name what is wrong.
    assert_eq!(
        criteria_table(&[], &s, Units::Us).unwrap_err().to_string(),
        "designs: 1 to 8 designs, got 0"
    );
    let bad = CarParameters { fg_hz: -1.0, ..pin };
    let e = criteria_table(&[("x".into(), pin), ("bad one".into(), bad)], &s, Units::Us)
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("designs: bad one: "), "{e}");
}

#[test]
fn the_criteria_table_of_an_extended_car_is_at_its_four_places_against_a_dense_grid() {
    use railcar::extended::{ExtendedCar, ExtendedResponse, ResponsePoint};
    use railcar::{criteria_table_on, CarModel};
    // The paper's car with pitch and the trucks' delay at 110 mph (its ends differ), against
    // the paper's car in the paper's model (symmetric: one value at both ends).
    let ext = ExtendedCar::paper_with_pitch_and_delay(110.0);
    let s = FigureSettings::default();
    let designs = vec![
        (
            "current design".to_string(),
            CarModel::Extended(ext),
            ext.car,
        ),
        ("paper".to_string(), CarModel::Paper, CarParameters::PAPER),
    ];
    let t = criteria_table_on(&designs, &s, Units::Us).unwrap();
    // 4 peaks, 4 rms, a_w and W_z at the front end, centre and rear end.
    assert_eq!(t.rows.len(), 14);
    let row = |c: &str, l: &str| row_of(&t, c, l);
    for l in ["front end", "car centre", "rear end", "transformer"] {
        row("largest peak", l);
        row("rms", l);
    }
    assert!(t.rows.iter().all(|r| r.location != "car end"));
    assert!(!t
        .rows
        .iter()
        .any(|r| r.criterion.starts_with("a_w") && r.location == "transformer"));
    // The paper's model: the rear end is the car end, as its own table says.
    let paper = criteria_table(&[("p".into(), CarParameters::PAPER)], &s, Units::Us).unwrap();
    for c in ["largest peak", "rms", "a_w", "W_z"] {
        let end = row(c, "front end").values[1];
        let (e, r) = (end.unwrap(), row(c, "rear end").values[1].unwrap());
        // The mode shape at x = L against the end's constant: equal to rounding.
        assert!((e - r).abs() <= 1e-12 * e, "{c}: {e} {r}");
        let own = paper
            .rows
            .iter()
            .find(|r| r.criterion.starts_with(c) && r.location == "car end")
            .unwrap();
        assert_eq!(own.values[0], end, "{c}");
    }
    // Second method for the extended car: the largest |H| on a dense grid at both ends.
    let r = ExtendedResponse::new(&ext).unwrap();
    let (lo, hi) = (s.peak_band.lo_hz, s.peak_band.hi_hz);
    let n = 60_000;
    for (point, name) in [
        (ResponsePoint::FrontEnd, "front end"),
        (ResponsePoint::Body(ext.car.length_ft), "rear end"),
        (ResponsePoint::Transformer, "transformer"),
    ] {
        let dense = (0..=n)
            .map(|i| r.transfer_function(lo + (hi - lo) * i as f64 / n as f64, point))
            .fold(0.0, f64::max);
        let v = row("largest peak", name).values[0].unwrap();
        assert!(
            (v - dense).abs() <= 1e-5 * dense && v >= dense * (1.0 - 1e-12),
            "{name}: {v} {dense}"
        );
    }
    // The pitch and the delay: the front and rear ends differ.
    let (f, b) = (
        row("rms", "front end").values[0].unwrap(),
        row("rms", "rear end").values[0].unwrap(),
    );
    assert!((f - b).abs() > 1e-3 * f, "{f} {b}");
    // A bad extended car is refused by its name.
    let bad = ExtendedCar {
        bogie_weight_lb: -1.0,
        ..ext
    };
    let e = criteria_table_on(
        &[("bad bogie".into(), CarModel::Extended(bad), bad.car)],
        &s,
        Units::Us,
    )
    .unwrap_err()
    .to_string();
    assert!(e.starts_with("designs: bad bogie: "), "{e}");
}
