//! The `railcar` command line (native only).
#![cfg(not(target_arch = "wasm32"))]

mod common;
use common::railcar;

#[test]
fn reproduce_json_matches_the_paper() {
    let (code, out, _) = railcar(&["reproduce", "--json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let cases = v["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 25);
    for c in cases {
        for key in [
            "input",
            "criterion",
            "location",
            "parameter",
            "computed",
            "paper",
        ] {
            assert!(c.get(key).is_some(), "{key} missing in {c}");
        }
        let (computed, paper) = (
            c["computed"].as_f64().unwrap(),
            c["paper"].as_f64().unwrap(),
        );
        assert!(
            (computed - paper).abs() <= c["tolerance"].as_f64().unwrap(),
            "{c}"
        );
    }
    let inputs: std::collections::BTreeSet<_> =
        cases.iter().map(|c| c["input"].as_str().unwrap()).collect();
    assert_eq!(
        inputs.into_iter().collect::<Vec<_>>(),
        ["high_random", "middle_random", "sine"]
    );
}

#[test]
fn tf_csv_has_the_header_and_model_md_values() {
    let (code, out, _) = railcar(&["tf", "--fmin", "1", "--fmax", "5.5", "--points", "10"]);
    assert_eq!(code, 0);
    let mut lines = out.lines();
    assert_eq!(lines.next(), Some("f_hz,end,centre,transformer"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 10);
    assert!((rows[0][1] - 5.80939).abs() < 1e-4 && (rows[9][3] - 8.84290).abs() < 1e-4);
}

#[test]
fn metrics_and_optimise_give_json() {
    let (code, out, _) = railcar(&["metrics", "--input", "random", "--n", "2.07"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let end = &v["locations"][0];
    assert_eq!(end["location"], "end");
    assert!(end["rms_g"].as_f64().unwrap() > 0.0 && end["peak"]["f_hz"].as_f64().unwrap() > 0.0);
    let (code, out, _) = railcar(&[
        "--ns",
        "0.3",
        "optimise",
        "--input",
        "sine",
        "--criterion",
        "peak",
        "--location",
        "end",
        "--order",
        "ns",
    ]);
    assert_eq!(code, 0, "{out}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!((v["optimum"]["ns"].as_f64().unwrap() - 0.057).abs() < 0.005);
    assert!(!v["history"].as_array().unwrap().is_empty());
}

#[test]
fn bad_input_exits_non_zero_with_one_line_naming_it() {
    for (args, needle) in [
        (vec!["metrics", "--bogus"], "--bogus"),
        (vec!["--ng", "-1", "tf"], "ng"),
        (vec!["--truck", "50", "tf"], "truck_ft"),
        (vec!["metrics", "--input", "random", "--n", "5"], "n"),
        (vec!["tf", "--points", "1"], "points"),
        (
            vec!["optimise", "--input", "sine", "--criterion", "rms"],
            "criterion",
        ),
        (vec!["metrics", "--input", "sine", "--band", "4,2"], "band"),
    ] {
        let (code, out, err) = railcar(&args);
        assert_ne!(code, 0, "{args:?}");
        assert!(out.is_empty(), "{args:?}: {out}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

#[test]
fn figure_svg_is_drawn_with_title_and_curves() {
    let (code, out, _) = railcar(&["figure", "4"]);
    assert_eq!(code, 0);
    assert!(
        out.starts_with("<svg") && out.contains("Fig. 4") && out.matches("<polyline").count() > 5
    );
}

#[test]
fn a_generated_profile_round_trips_through_spectrum_and_metrics() {
    let dir = std::env::temp_dir().join(format!("railcar-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("fra4.csv");
    let (code, csv, _) = railcar(&["generate-profile", "--track", "fra4", "--points", "65536"]);
    assert_eq!(code, 0);
    assert!(csv.starts_with("distance_ft,elevation_in\n0.000000,"));
    std::fs::write(&file, &csv).unwrap();
    let path = file.to_str().unwrap();
    // The Welch estimate follows the library spectrum: near ν = 0.1 cycle/m the raw bins over
    // FRA 4's 2π·0.25·A_v Ω_c²/(Ω²(Ω² + Ω_c²)) (cm² → m²) average to 1 within their scatter.
    let fra4 = |nu: f64| {
        let (w2, c2) = ((2.0 * std::f64::consts::PI * nu).powi(2), 0.8245f64.powi(2));
        2.0 * std::f64::consts::PI * 0.25 * 0.5376 * c2 / (w2 * (w2 + c2)) * 1e-4
    };
    let (code, out, _) = railcar(&["spectrum", "--profile", path, "--json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["analysis"]["points"], 65536);
    let psd = &v["analysis"]["psd"];
    let (nu, phi) = (
        psd["nu_cycles_per_m"].as_array().unwrap(),
        psd["psd_m2_per_cycle_per_m"].as_array().unwrap(),
    );
    let near: Vec<f64> = nu
        .iter()
        .zip(phi)
        .filter(|(n, _)| (0.08..0.125).contains(&n.as_f64().unwrap()))
        .map(|(n, p)| p.as_f64().unwrap() / fra4(n.as_f64().unwrap()))
        .collect();
    let mean = near.iter().sum::<f64>() / near.len() as f64;
    assert!(
        near.len() > 20 && (mean - 1.0).abs() < 0.1,
        "{mean} over {}",
        near.len()
    );
    // The car's rms at 110 mph on the measured spectrum is the library's within a few per cent.
    let rms = |args: &[&str]| {
        let (code, out, err) =
            railcar(&[&["metrics", "--input", "random", "--speed", "110"], args].concat());
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        v["locations"][0]["rms_g"].as_f64().unwrap()
    };
    let (measured, library) = (rms(&["--profile", path]), rms(&["--track", "fra4"]));
    assert!(
        (measured / library - 1.0).abs() < 0.05,
        "{measured} vs {library}"
    );
    // A broken file: exit 2 and one line naming the file and the line.
    std::fs::write(&file, "distance_ft,elevation_in\n0,1\n1,x\n").unwrap();
    let (code, _, err) = railcar(&["spectrum", "--profile", path]);
    assert_eq!(code, 2);
    assert!(err.contains("fra4.csv") && err.contains("line 3"), "{err}");
    assert_eq!(err.trim().lines().count(), 1);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn joint_optimise_pareto_and_comfort_metrics_on_the_command_line() {
    let (code, out, _) = railcar(&["optimise", "--input", "sine", "--joint"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let (joint, cyclic) = (
        v["joint"]["value"].as_f64().unwrap(),
        v["joint"]["cyclic"]["value"].as_f64().unwrap(),
    );
    assert!(joint <= cyclic, "{joint} > {cyclic}");
    assert!((v["den_hartog"]["fg_hz"].as_f64().unwrap() - 4.68).abs() < 0.01);
    // The paper's own compromise: n_s alone, from the centre's 0.114 to the end's 0.057.
    let (code, out, _) = railcar(&["pareto", "--input", "sine", "--vary", "ns", "--points", "5"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let pts = v["points"].as_array().unwrap();
    let ns = |i: usize| pts[i]["car"]["ns"].as_f64().unwrap();
    assert!((ns(0) - 0.114).abs() < 0.003 && (ns(pts.len() - 1) - 0.057).abs() < 0.003);
    // a_w and W_z need a track; with one, metrics gives them with their verbal scales.
    let (code, _, err) = railcar(&["optimise", "--input", "random", "--criterion", "aw"]);
    assert_eq!(code, 2);
    assert!(
        err.starts_with("error: criterion:") && err.contains("track"),
        "{err}"
    );
    let (code, out, _) = railcar(&[
        "metrics", "--input", "random", "--track", "fra4", "--speed", "110",
    ]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let end = &v["locations"][0];
    assert!(
        (end["a_w_m_s2"].as_f64().unwrap() - 1.022).abs() < 0.001,
        "{end}"
    );
    assert_eq!(end["a_w_reaction"], "uncomfortable");
    assert!(end["wz"].as_f64().unwrap() > 4.0);
}

#[test]
fn seats_in_x_over_l_are_the_seats_in_ft() {
    // L = 85 ft, the paper's car: x/L 0.5 is 42.5 ft, 0.25 is 21.25 ft, 1 the rear end at 85 ft.
    let base = [
        "optimise",
        "--input",
        "random",
        "--criterion",
        "rms",
        "--order",
        "ns",
    ];
    let (code, ft, err) = railcar(&[&base[..], &["--seats", "42.5:1,21.25:2,85:0.5"]].concat());
    assert_eq!(code, 0, "{err}");
    let (code, xl, err) = railcar(&[&base[..], &["--seats-xl", "0.5:1,0.25:2,1:0.5"]].concat());
    assert_eq!(code, 0, "{err}");
    assert_eq!(xl, ft);
    // A different car length moves the same x/L seats with it.
    let (_, long, _) =
        railcar(&[&["--length", "100"][..], &base, &["--seats-xl", "0.5:1"]].concat());
    let (_, long_ft, _) =
        railcar(&[&["--length", "100"][..], &base, &["--seats", "50:1"]].concat());
    assert_eq!(long, long_ft);
    assert_ne!(long, ft);
    // Not both at once.
    let (code, out, err) =
        railcar(&[&base[..], &["--seats", "42.5:1", "--seats-xl", "0.5:1"]].concat());
    assert_eq!(code, 2);
    assert!(
        out.is_empty() && err.contains("--seats-xl") && err.contains("--seats"),
        "{err}"
    );
}

#[test]
fn a_bad_seat_is_refused_with_its_flag_and_range() {
    let (code, out, err) = railcar(&["optimise", "--input", "sine", "--seats-xl", "1.5:1"]);
    assert_eq!((code, out.as_str()), (2, ""));
    assert_eq!(
        err,
        "error: --seats-xl: \"1.5:1\": x/L must be 0 … 1 (0 the front end, 0.5 the centre, 1 the \
         rear end), got 1.5\n"
    );
    let (code, _, err) = railcar(&["optimise", "--input", "sine", "--seats", "500:1"]);
    assert_eq!(code, 2);
    assert_eq!(
        err,
        "error: seats: position along the car x (ft) must be a number with 0 ≤ value ≤ 85, got 500\n"
    );
    let (code, _, err) = railcar(&["optimise", "--input", "sine", "--seats-xl", "0.5"]);
    assert_eq!(code, 2);
    assert_eq!(err, "error: --seats-xl: \"0.5\" is not x/L:weight\n");
}
