//! `railcar simulate` (issue 13; native only: it runs the binary): the CSV of histories against
//! the library's ride, the JSON's indices, reproducible seeds, a measured profile, and bad
//! values refused naming the flag and the range.
#![cfg(not(target_arch = "wasm32"))]

mod common;
use common::{csv, ok, railcar};
use railcar::extended::{ExtendedCar, ResponsePoint};
use railcar::simulation::{
    simulate, synthetic_profile, Defect, DefectKind, RideProfile, RideSettings, SimCar,
};
use railcar::{CarParameters, TrackSpectrum, FT_S_PER_MPH, M_PER_FT, M_PER_IN};

fn refused(args: &[&str], words: &[&str]) {
    let (code, _, err) = railcar(args);
    assert_eq!(code, 2, "{args:?} should be refused");
    for w in words {
        assert!(err.contains(w), "{args:?}: {err:?} lacks {w:?}");
    }
}

#[test]
fn a_dipped_joint_ride_is_the_librarys_history() {
    let out = ok(&[
        "simulate",
        "--speed",
        "80",
        "--defect",
        "dip,20,0.5",
        "--dt",
        "0.002",
        "--at",
        "30",
    ]);
    let (header, rows) = csv(&out);
    assert_eq!(header, "t_s,front_end,centre,rear_end,transformer,x=30ft");
    // The library's ride of the paper's car over the same defect.
    let car = SimCar::paper(&CarParameters::PAPER).unwrap();
    let v = 80.0 * FT_S_PER_MPH;
    let d = Defect {
        kind: DefectKind::DippedJoint,
        length_ft: 20.0,
        depth_ft: 0.5 * M_PER_IN / M_PER_FT,
        start_ft: 0.0,
    };
    // Default duration: 1 s lead-in, the defect under every axle, 5 s more.
    let duration = 1.0 + (car.axle_span_ft() + 20.0) / v + 5.0;
    let mut points = ResponsePoint::MAIN.to_vec();
    points.push(ResponsePoint::Body(30.0));
    let h = simulate(
        &car,
        &RideProfile::Defect(d),
        &points,
        &RideSettings {
            speed_mph: 80.0,
            duration_s: duration,
            dt_s: 0.002,
        },
    )
    .unwrap();
    assert_eq!(rows.len(), h.len());
    for (j, row) in rows.iter().enumerate() {
        assert_eq!(row[0], h.time_s(j));
        for i in 0..points.len() {
            assert_eq!(row[i + 1], h.acceleration_g[i][j], "row {j} column {i}");
        }
    }
    // At rest on level track until the leading axle reaches the joint at t = 1 s; then moved.
    assert!(rows
        .iter()
        .take_while(|r| r[0] < 0.999)
        .all(|r| r[1..].iter().all(|&a| a == 0.0)));
    let peak = rows.iter().map(|r| r[2].abs()).fold(0.0, f64::max);
    assert!(peak > 1e-3, "{peak}");
}

#[test]
fn an_extended_ride_on_a_synthetic_track_is_the_librarys_and_reproducible() {
    let args = [
        "simulate",
        "--model",
        "extended",
        "--preset",
        "manchester",
        "--speed",
        "110",
        "--track",
        "fra4",
        "--seed",
        "5",
        "--duration",
        "8",
        "--dt",
        "0.005",
    ];
    let out = ok(&args);
    assert_eq!(out, ok(&args));
    let mut other = args;
    other[10] = "6";
    assert_ne!(out, ok(&other));
    let (_, rows) = csv(&out);
    let car = SimCar::extended(&ExtendedCar::manchester_benchmark_1(110.0)).unwrap();
    let v = 110.0 * FT_S_PER_MPH;
    let length = v * (8.0 + 0.01) + car.axle_span_ft();
    let p = synthetic_profile(&TrackSpectrum::Fra { class: 4 }, length, v * 0.005, 5).unwrap();
    let settings = RideSettings {
        speed_mph: 110.0,
        duration_s: 8.0,
        dt_s: 0.005,
    };
    let h = simulate(
        &car,
        &RideProfile::Sampled(p),
        &ResponsePoint::MAIN,
        &settings,
    )
    .unwrap();
    assert_eq!(rows.len(), 1601);
    for (j, row) in rows.iter().enumerate() {
        for i in 0..4 {
            assert_eq!(row[i + 1], h.acceleration_g[i][j]);
        }
    }
}

#[test]
fn json_gives_the_comfort_indices_per_location() {
    let out = ok(&[
        "simulate",
        "--track",
        "fra4",
        "--seed",
        "2",
        "--duration",
        "30",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["model"], "paper");
    assert_eq!(v["samples"], 6001);
    for name in ["front_end", "centre", "rear_end", "transformer"] {
        let l = &v["locations"][name];
        for key in [
            "a_w_m_s2",
            "mtvv_m_s2",
            "vdv_m_s1_75",
            "crest_factor",
            "cc_z_p95_m_s2",
            "n_mv_z",
            "rms_g",
        ] {
            assert!(l[key].as_f64().unwrap() > 0.0, "{name}.{key}: {l}");
        }
        let (p95, n) = (
            l["cc_z_p95_m_s2"].as_f64().unwrap(),
            l["n_mv_z"].as_f64().unwrap(),
        );
        assert!((n - 6.0 * p95).abs() < 1e-12 * n);
        // The running rms's maximum is at least the whole record's rms, VDV at least
        // a_w·T^¼ (Hölder).
        let aw = l["a_w_m_s2"].as_f64().unwrap();
        assert!(l["mtvv_m_s2"].as_f64().unwrap() >= aw);
        assert!(l["vdv_m_s1_75"].as_f64().unwrap() >= aw * 30f64.powf(0.25) * 0.999);
    }
    // The paper's car is symmetric: front and rear end alike.
    assert_eq!(v["locations"]["front_end"], v["locations"]["rear_end"]);
    assert!(v["note"].as_str().unwrap().contains("lateral"));
}

#[test]
fn a_measured_profile_is_ridden_to_its_end() {
    let dir = std::env::temp_dir().join(format!("railcar-sim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("profile.csv");
    let text = ok(&[
        "generate-profile",
        "--points",
        "4096",
        "--spacing-ft",
        "1",
        "--seed",
        "4",
    ]);
    std::fs::write(&path, text).unwrap();
    let p = path.to_str().unwrap();
    let out = ok(&["simulate", "--profile", p, "--speed", "60", "--dt", "0.01"]);
    let (_, rows) = csv(&out);
    // 4095 ft at 88 ft/s (the paper's trucks read the profile at the same place), every
    // 0.01 s.
    let t_max = 4095.0 / (60.0 * FT_S_PER_MPH);
    assert_eq!(rows.len(), (t_max / 0.01 + 1e-9).floor() as usize + 1);
    refused(
        &[
            "simulate",
            "--profile",
            p,
            "--speed",
            "60",
            "--duration",
            "100",
        ],
        &["--duration", "46.534"],
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_values_are_refused_naming_the_flag_and_the_range() {
    refused(
        &["simulate", "--track", "fra4", "--speed", "0"],
        &["--speed", "300"],
    );
    refused(
        &["simulate", "--track", "fra4", "--dt", "0.5"],
        &["--dt", "0.1"],
    );
    refused(
        &["simulate", "--track", "fra4", "--duration", "5000"],
        &["--duration", "3600"],
    );
    refused(&["simulate", "--track", "fra9"], &["--track", "1 to 6"]);
    refused(
        &["simulate", "--defect", "bump,1,1"],
        &["--defect", "dip, cosine, step"],
    );
    refused(
        &["simulate", "--defect", "dip,0,1"],
        &["--defect", "length"],
    );
    refused(
        &["simulate", "--defect", "cosine,10,40"],
        &["--defect", "24 in"],
    );
    refused(
        &["simulate", "--defect", "dip,10,1", "--at", "90"],
        &["--at", "85"],
    );
    refused(
        &["simulate", "--track", "fra4", "--defect", "dip,10,1"],
        &["--track", "one track"],
    );
    refused(&["simulate"], &["--track"]);
    refused(
        &[
            "simulate",
            "--track",
            "fra4",
            "--duration",
            "3000",
            "--dt",
            "0.001",
        ],
        &["--dt", "2000000"],
    );
    refused(
        &["simulate", "--track", "fra4", "--bogie-weight", "1000"],
        &["--model extended"],
    );
}

#[test]
fn a_rides_figures_are_drawn_as_svg_with_the_cores_numbers() {
    use railcar::figures::ride_rms_plot;
    use railcar::simulation::RideSource;
    use railcar::{ride_study, RideCar, Units};
    let args = [
        "simulate",
        "--track",
        "fra4",
        "--seed",
        "4",
        "--speed",
        "110",
        "--duration",
        "30",
    ];
    // The 5-s values' figure at the transformer: its a_ZP95 is the library study's.
    let mut rms = args.to_vec();
    rms.extend(["--figure", "ride_rms", "--figure-at", "transformer"]);
    let svg = ok(&rms);
    assert!(svg.starts_with("<svg"), "{}", &svg[..80.min(svg.len())]);
    let study = ride_study(
        RideCar::Paper(&CarParameters::PAPER),
        &RideSource::Synthetic {
            spectrum: TrackSpectrum::Fra { class: 4 },
            seed: 4,
            length_ft: None,
        },
        110.0,
        Some(30.0),
        None,
        1280,
        &mut |_| true,
    )
    .unwrap();
    let plot = ride_rms_plot(&study, 3, Units::Us).unwrap();
    let label = &plot
        .series
        .iter()
        .find(|s| s.name.starts_with("a_ZP95"))
        .unwrap()
        .name;
    assert!(svg.contains(label.as_str()), "{label} not in the SVG");
    for id in ["ride_history", "ride_psd"] {
        let mut a = args.to_vec();
        a.extend(["--figure", id, "--units", "si"]);
        assert!(ok(&a).starts_with("<svg"), "{id}");
    }
    // A defect has no spectrum to compare with; a bad figure or location names its flag.
    refused(
        &["simulate", "--defect", "dip,20,0.5", "--figure", "ride_psd"],
        &["--figure", "no spectrum to compare with"],
    );
    let mut bad = args.to_vec();
    bad.extend(["--figure", "ride_speed"]);
    refused(&bad, &["--figure", "ride_history, ride_rms, ride_psd"]);
    let mut bad = args.to_vec();
    bad.extend(["--figure", "ride_rms", "--figure-at", "roof"]);
    refused(
        &bad,
        &["--figure-at", "front_end, centre, rear_end, transformer"],
    );
}

/// The cells of the README table whose header row starts with `header_start`: one Vec per
/// body row.
fn readme_table(readme: &str, header_start: &str) -> Vec<Vec<String>> {
    let mut lines = readme.lines().skip_while(|l| !l.starts_with(header_start));
    assert!(
        lines.next().is_some(),
        "README has no table {header_start:?}"
    );
    lines
        .skip(1)
        .take_while(|l| l.starts_with('|'))
        .map(|l| {
            l.trim_matches('|')
                .split('|')
                .map(|c| c.trim().to_string())
                .collect()
        })
        .collect()
}

/// `value` printed with as many decimals as `cell` has.
fn as_printed(value: f64, cell: &str) -> String {
    let decimals = cell.split_once('.').map_or(0, |(_, d)| d.len());
    format!("{value:.decimals$}")
}

#[test]
fn the_readmes_worked_example_is_what_the_commands_print() {
    // README.md's ride section: each number re-computed by the commands it quotes, compared at
    // the precision printed, so that the README cannot drift from the program.
    let readme = include_str!("../../README.md");
    let coach = ["--model", "extended", "--preset", "manchester1"];
    let cars: [(&str, &[&str]); 2] = [("paper's car", &[]), ("Manchester coach", &coach)];
    let json = |car: &[&str], cmd: &[&str]| -> serde_json::Value {
        let args: Vec<&str> = car.iter().chain(cmd).copied().collect();
        serde_json::from_str(&ok(&args)).expect("JSON")
    };
    // (metrics' location, simulate's) for each README location.
    let keys = |car: &str, loc: &str| -> (&'static str, &'static str) {
        match (car, loc) {
            ("paper's car", "end") => ("end", "front_end"),
            (_, "centre") => ("centre", "centre"),
            (_, "front end") => ("front_end", "front_end"),
            (_, "rear end") => ("rear_end", "rear_end"),
            other => panic!("README row {other:?}"),
        }
    };
    let metrics = [
        "metrics", "--input", "random", "--track", "fra4", "--speed", "110",
    ];
    let ride = [
        "simulate",
        "--speed",
        "110",
        "--track",
        "fra4",
        "--seed",
        "1",
        "--duration",
        "600",
        "--json",
    ];
    let dip = [
        "simulate",
        "--speed",
        "110",
        "--defect",
        "dip,20,0.5",
        "--json",
    ];
    let rows = readme_table(readme, "| car | location | rms (g), frequency domain");
    assert_eq!(rows.len(), 5);
    let (mut rms_diff, mut aw_diff) = (Vec::new(), Vec::new());
    for (name, car) in cars {
        let fd = json(car, &metrics);
        let td = json(car, &ride);
        for row in rows.iter().filter(|r| r[0] == name) {
            let (m, s) = keys(name, &row[1]);
            let fd_loc = fd["locations"]
                .as_array()
                .unwrap()
                .iter()
                .find(|l| l["location"] == m)
                .expect("metrics location");
            let td_loc = &td["locations"][s];
            let got = [
                fd_loc["rms_g"].as_f64().unwrap(),
                td_loc["rms_g"].as_f64().unwrap(),
                fd_loc["a_w_m_s2"].as_f64().unwrap(),
                td_loc["a_w_m_s2"].as_f64().unwrap(),
                td_loc["n_mv_z"].as_f64().unwrap(),
            ];
            for (v, cell) in got.iter().zip(&row[2..7]) {
                assert_eq!(&as_printed(*v, cell), cell, "{name}, {}: {row:?}", row[1]);
            }
            assert_eq!(row[7], td_loc["n_mv_z_rating"].as_str().unwrap(), "{row:?}");
            rms_diff.push(100.0 * (got[1] / got[0] - 1.0));
            aw_diff.push(100.0 * (got[3] / got[2] - 1.0));
        }
    }
    // The prose's ranges of agreement.
    let range = |d: &[f64]| {
        let lo = d.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = d.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        format!("{lo:.1}–{hi:.1} %")
    };
    let prose = format!(
        "agree to {} in rms and {} in a_w",
        range(&rms_diff),
        range(&aw_diff)
    );
    assert!(readme.contains(&prose), "README lacks {prose:?}");
    let rows = readme_table(readme, "| car | location | MTVV (m/s²)");
    assert_eq!(rows.len(), 5);
    for (name, car) in cars {
        let td = json(car, &dip);
        for row in rows.iter().filter(|r| r[0] == name) {
            let loc = &td["locations"][keys(name, &row[1]).1];
            for (key, cell) in ["mtvv_m_s2", "vdv_m_s1_75"].iter().zip(&row[2..4]) {
                let v = loc[*key].as_f64().unwrap();
                assert_eq!(&as_printed(v, cell), cell, "{name}, {}: {key}", row[1]);
            }
        }
    }
}
