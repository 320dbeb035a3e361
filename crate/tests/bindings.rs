//! The JavaScript binding layer, inside wasm under node: plain objects in and out, every bad
//! input a thrown Error naming the field, never a panic.
#![cfg(all(target_arch = "wasm32", feature = "page", feature = "extra"))]

use railcar::web::bindings::{paper_parameters, Car};
use railcar::web::extra::{all_figures, validate_parameters, CarResponse};
use railcar::web::extra::{analyse_profile_csv, figure_svg, optimise, reproduce_paper};
use serde_json::Value;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

fn js(v: Value) -> JsValue {
    v.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .unwrap()
}

fn value(v: JsValue) -> Value {
    serde_wasm_bindgen::from_value(v).unwrap()
}

/// A ride's result (`simulate_ride`'s) as JSON: its `animation` (the recorded frames as
/// Float32Arrays, which JSON cannot hold) checked to hold its coordinates as one, then left out.
fn ride_value(r: JsValue) -> Value {
    let animation = js_sys::Reflect::get(&r, &"animation".into()).unwrap();
    let coordinates = js_sys::Reflect::get(&animation, &"coordinates".into()).unwrap();
    assert!(coordinates.is_instance_of::<js_sys::Float32Array>());
    assert!(js_sys::Reflect::delete_property(
        r.unchecked_ref::<js_sys::Object>(),
        &"animation".into()
    )
    .unwrap());
    value(r)
}

fn message(e: JsValue) -> String {
    js_sys::Error::from(e).message().into()
}

use serde::Serialize;

fn paper() -> Value {
    value(paper_parameters().unwrap())
}

#[wasm_bindgen_test]
fn reproduction_through_the_bindings_matches_the_paper() {
    let r = value(reproduce_paper().unwrap());
    let cases = r["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 25);
    for c in cases {
        let d = (c["computed"].as_f64().unwrap() - c["paper"].as_f64().unwrap()).abs();
        assert!(d <= c["tolerance"].as_f64().unwrap(), "{c}");
    }
}

#[wasm_bindgen_test]
fn car_gives_model_md_values_and_rejects_bad_input() {
    let car = CarResponse::new(js(paper())).unwrap();
    let tf = car.transfer_function_at(4.5).unwrap();
    assert!((tf[0] - 10.1823).abs() < 1e-3 && (tf[2] - 15.0731).abs() < 1e-3);
    let mut bad = paper();
    bad["ng"] = (-0.5).into();
    let e = message(CarResponse::new(js(bad.clone())).err().expect("refused"));
    assert!(e.starts_with("ng:") && e.contains("0 ≤ value ≤ 10"), "{e}");
    let e = message(Car::new(js(bad)).err().expect("refused"));
    assert!(e.starts_with("ng:") && e.contains("0 ≤ value ≤ 10"), "{e}");
    let mut bad = paper();
    bad["fg_hz"] = "4.65<script>".into();
    assert!(message(validate_parameters(js(bad)).unwrap_err()).starts_with("car parameters:"));
    let mut bad = paper();
    bad["colour"] = "red".into();
    assert!(message(validate_parameters(js(bad)).unwrap_err()).contains("colour"));
    assert!(message(
        car.transfer_functions(0.0, 15.0, 10_000_000)
            .err()
            .expect("refused")
    )
    .starts_with("points:"));
    assert!(message(car.transfer_function_at(f64::NAN).unwrap_err()).starts_with("f_hz:"));
}

#[wasm_bindgen_test]
fn figures_and_optimisation_take_plain_objects() {
    let f = value(all_figures(js(paper()), js(serde_json::json!({ "points": 21 }))).unwrap());
    let plots = f.as_array().unwrap();
    assert_eq!(plots.len(), 14);
    assert_eq!(plots[3]["id"], "6");
    assert_eq!(plots[3]["series"][0]["x"].as_array().unwrap().len(), 21);
    let si = value(
        all_figures(
            js(paper()),
            js(serde_json::json!({ "points": 21, "units": "si" })),
        )
        .unwrap(),
    );
    assert!(si[0]["y_label"].as_str().unwrap().contains("g per m"));
    let e = all_figures(js(paper()), js(serde_json::json!({ "pionts": 21 })))
        .err()
        .expect("refused");
    assert!(message(e).contains("pionts"));
    // Under node there is no document to measure text with: an error, not a panic.
    let e = figure_svg("3", js(paper()), JsValue::UNDEFINED, 800, 500).unwrap_err();
    assert!(message(e).contains("browser"));
    let objective = serde_json::json!({
        "input": { "kind": "sine" }, "criterion": "peak",
        "location": { "kind": "end" }, "band": { "lo_hz": 0.0, "hi_hz": 15.0 }
    });
    let r = value(
        optimise(
            js(paper()),
            js(objective),
            js(serde_json::json!(["ns"])),
            JsValue::UNDEFINED,
            JsValue::UNDEFINED,
        )
        .unwrap(),
    );
    assert!((r["optimum"]["ns"].as_f64().unwrap() - 0.057).abs() < 0.005);
}

#[wasm_bindgen_test]
fn track_input_at_a_speed_gives_absolute_rms_and_names_bad_fields() {
    let car = Car::new(js(paper())).unwrap();
    let band = js(serde_json::json!({ "lo_hz": 0.0, "hi_hz": 10.0 }));
    let input = |class: u32, speed: f64| {
        js(serde_json::json!({
            "kind": "random", "spectrum": { "kind": "fra", "class": class }, "speed_mph": speed
        }))
    };
    let rms = |class, speed| {
        let m = value(car.metrics(input(class, speed), band.clone()).unwrap());
        m["rms"][0]["rms_g"].as_f64().unwrap()
    };
    // The classes share one shape: rms scales with √A_v (class 4 / class 6 = √(0.5376/0.0339)).
    let ratio = rms(4, 110.0) / rms(6, 110.0);
    assert!(
        (ratio - (0.5376f64 / 0.0339).sqrt()).abs() < 1e-9,
        "{ratio}"
    );
    let e = car.metrics(input(4, -5.0), band.clone()).unwrap_err();
    assert!(message(e).contains("speed"));
    let e = car.metrics(input(9, 110.0), band).unwrap_err();
    assert!(message(e).contains("class"));
}

#[wasm_bindgen_test]
fn profile_analysis_reports_the_line_of_bad_input() {
    let mut csv = String::from("distance_ft,elevation_in\n");
    for i in 0..4096 {
        let x = i as f64 * 0.5;
        csv += &format!("{x},{}\n", 0.1 * (x / 39.0 * std::f64::consts::TAU).sin());
    }
    let r = value(analyse_profile_csv(csv.as_bytes(), JsValue::UNDEFINED).unwrap());
    assert_eq!(r["analysis"]["points"], 4096);
    assert!(r["measured"]["nu_cycles_per_m"].as_array().unwrap().len() > 10);
    assert_eq!(r["fit_us"]["kind"], "power_law");
    let bad = csv.replacen("1,", "1,abc", 1);
    let e = message(analyse_profile_csv(bad.as_bytes(), JsValue::UNDEFINED).unwrap_err());
    assert!(e.contains("line 4"), "{e}");
    let e = message(analyse_profile_csv(b"", JsValue::UNDEFINED).unwrap_err());
    assert!(e.contains("no data rows"), "{e}");
}

#[wasm_bindgen_test]
fn joint_optimisation_beats_the_cyclic_one_and_reports_progress() {
    use railcar::web::extra::design_optimise;
    let objective = serde_json::json!({
        "input": {"kind": "sine"}, "criterion": "peak", "location": {"kind": "end"},
        "band": {"lo_hz": 0.0, "hi_hz": 15.0}, "seats": []
    });
    let seen = std::rc::Rc::new(std::cell::RefCell::new(Vec::<f64>::new()));
    let log = seen.clone();
    let progress =
        wasm_bindgen::closure::Closure::<dyn FnMut(f64)>::new(move |x| log.borrow_mut().push(x));
    let free = js(serde_json::json!(["fg", "ng", "ns"]));
    let r = value(
        design_optimise(
            js(paper()),
            js(objective.clone()),
            free,
            JsValue::NULL,
            JsValue::NULL,
            progress.as_ref().unchecked_ref(),
            JsValue::UNDEFINED,
        )
        .unwrap(),
    );
    let (joint, cyclic) = (
        r["joint"]["value"].as_f64().unwrap(),
        r["joint"]["cyclic"]["value"].as_f64().unwrap(),
    );
    // Bands for the sensitivity's other criteria are checked too.
    let bad_bands = serde_json::json!({"peak": {"lo_hz": 0.0, "hi_hz": 15.0}, "rms": {"lo_hz": 5.0, "hi_hz": 1.0}});
    let e = message(
        design_optimise(
            js(paper()),
            js(objective.clone()),
            js(serde_json::json!(["ns"])),
            JsValue::NULL,
            js(bad_bands),
            progress.as_ref().unchecked_ref(),
            JsValue::UNDEFINED,
        )
        .unwrap_err(),
    );
    assert!(e.contains("band") || e.contains("Hz"), "{e}");
    // The paper's sine end optimum (n_s = 0.057 at f_g 4.65, n_g 0.18): the joint search
    // lands next to it, below the cyclic search's local optimum.
    assert!(joint < cyclic, "{joint} vs {cyclic}");
    assert!((r["joint"]["optimum"]["ns"].as_f64().unwrap() - 0.057).abs() < 0.005);
    let p = seen.borrow();
    assert!(p.len() >= 3 && p.windows(2).all(|w| w[0] <= w[1]) && *p.last().unwrap() == 1.0);
    // Den Hartog's reference and the sensitivity come along.
    assert!((r["absorber"]["fg_hz"].as_f64().unwrap() - 4.65).abs() < 0.3);
    assert_eq!(r["sensitivity"]["rows"].as_array().unwrap().len(), 6);
    // Bad input is named, never a panic.
    let mut bad = objective;
    bad["criterion"] = "wz".into();
    let free = js(serde_json::json!(["fg"]));
    let e = message(
        design_optimise(
            js(paper()),
            js(bad),
            free,
            JsValue::NULL,
            JsValue::NULL,
            progress.as_ref().unchecked_ref(),
            JsValue::UNDEFINED,
        )
        .unwrap_err(),
    );
    assert!(e.starts_with("criterion:") && e.contains("track"), "{e}");
    let free = js(serde_json::json!(["fg", "fg"]));
    let ok = serde_json::json!({
        "input": {"kind": "sine"}, "criterion": "peak", "location": {"kind": "end"},
        "band": {"lo_hz": 0.0, "hi_hz": 15.0}, "seats": []
    });
    let e = message(
        design_optimise(
            js(paper()),
            js(ok),
            free,
            JsValue::NULL,
            JsValue::NULL,
            progress.as_ref().unchecked_ref(),
            JsValue::UNDEFINED,
        )
        .unwrap_err(),
    );
    assert!(e.starts_with("free:"), "{e}");
}

#[wasm_bindgen_test]
fn pareto_front_through_the_bindings_is_non_dominated() {
    use railcar::web::extra::design_front;
    use railcar::web::extra::validate_design;
    let objective = serde_json::json!({
        "input": {"kind": "sine"}, "criterion": "peak", "location": {"kind": "end"},
        "band": {"lo_hz": 0.0, "hi_hz": 15.0}, "seats": []
    });
    let progress = wasm_bindgen::closure::Closure::<dyn FnMut(f64)>::new(|_| {});
    let free = serde_json::json!(["ns"]);
    let r = value(
        design_front(
            js(paper()),
            js(objective.clone()),
            js(free.clone()),
            JsValue::NULL,
            11,
            progress.as_ref().unchecked_ref(),
            JsValue::UNDEFINED,
        )
        .unwrap(),
    );
    let pts = r["front"]["points"].as_array().unwrap();
    let xy: Vec<(f64, f64)> = pts
        .iter()
        .map(|p| (p["centre"].as_f64().unwrap(), p["end"].as_f64().unwrap()))
        .collect();
    // Neither at least as good on both and better on one.
    for a in &xy {
        for b in &xy {
            let dominates = a.0 <= b.0 && a.1 <= b.1 && (a.0 < b.0 || a.1 < b.1);
            assert!(!dominates, "{a:?} dominates {b:?}");
        }
    }
    // n_s alone at f_g 4.65, n_g 0.18: the front runs from the paper's centre choice (0.114)
    // to its end choice (0.057).
    let ns = |p: &Value| p["car"]["ns"].as_f64().unwrap();
    assert!((ns(&pts[0]) - 0.114).abs() < 0.003, "{}", ns(&pts[0]));
    assert!((ns(&pts[pts.len() - 1]) - 0.057).abs() < 0.003);
    assert!(r["us"]["csv"].as_str().unwrap().lines().count() > pts.len());
    // The page checks a request before it starts a worker.
    let bounds = serde_json::json!({"fg_hz": [3.0, 7.0], "ng": [0.0, 0.6], "ns": [0.5, 0.2]});
    let e = message(validate_design(js(paper()), js(objective), js(free), js(bounds)).unwrap_err());
    assert!(e.starts_with("ns:") && e.contains("low < high"), "{e}");
}

/// With the page state's model extended the on-demand module's joint search runs on its
/// extended car: exactly the core's `joint_optimise_on` of the preset paper_pitch at 110 mph
/// (what `railcar --model extended --preset paper_pitch optimise --input random --track fra4
/// --speed 110 --criterion rms --location centre --joint` calls; docs/results.md: f_g 5.045 Hz,
/// n_g 0.088, n_s 0.152), and without the state the paper model's (4.801 Hz); the summary line's
/// rms are the core's `ext_rms_acceleration` at the front end, centre, rear end, transformer.
#[wasm_bindgen_test]
fn an_extended_states_design_search_and_summary_are_the_extended_cars() {
    use railcar::extended::{ExtendedCar, ExtendedResponse, ResponsePoint};
    use railcar::extended_analysis::ext_rms_acceleration;
    use railcar::web::extra::state_request;
    use railcar::web::extra::{design_optimise, extended_summary};
    use railcar::web::state::{state_defaults, state_settings};
    use railcar::{joint_optimise_on, Band, Bounds, CarModel, CarParameters, Criterion};
    use railcar::{Input, Location, Objective, Parameter, RandomInput, TrackInput, TrackSpectrum};
    let s = state_defaults().unwrap();
    for (k, v) in [
        ("model", "extended"),
        ("input", "random"),
        ("track", "fra4"),
        ("crit", "rms"),
        ("loc", "centre"),
    ] {
        js_sys::Reflect::set(&s, &k.into(), &v.into()).unwrap();
    }
    let q = value(state_request(s.clone(), JsValue::NULL).unwrap());
    let progress = wasm_bindgen::closure::Closure::<dyn FnMut(f64)>::new(|_| {});
    let run = |state: JsValue| {
        value(
            design_optimise(
                js(q["car"].clone()),
                js(q["objective"].clone()),
                js(q["free"].clone()),
                js(q["bounds"].clone()),
                JsValue::NULL,
                progress.as_ref().unchecked_ref(),
                state,
            )
            .unwrap(),
        )
    };
    let r = run(s.clone());
    assert_eq!(r["model"], "extended");
    let track = RandomInput::Track(TrackInput {
        spectrum: TrackSpectrum::Fra { class: 4 },
        speed_mph: 110.0,
    });
    let car = ExtendedCar::paper_with_pitch_and_delay(110.0);
    let core = joint_optimise_on(
        &CarModel::Extended(car),
        &Objective::paper(
            Input::Random(track.clone()),
            Criterion::Rms,
            Location::Centre,
        ),
        &CarParameters::PAPER,
        &[Parameter::Fg, Parameter::Ng, Parameter::Ns],
        &Bounds::PAPER,
        &mut |_| {},
    )
    .unwrap();
    let o = &r["joint"]["optimum"];
    let got = |k: &str| o[k].as_f64().unwrap();
    assert_eq!(
        (got("fg_hz"), got("ng"), got("ns")),
        (core.optimum.fg_hz, core.optimum.ng, core.optimum.ns)
    );
    assert!(
        (got("fg_hz") - 5.045).abs() < 5e-4 && (got("ns") - 0.152).abs() < 5e-4,
        "{o}"
    );
    // Den Hartog's reference: of the paper's 3-DOF model of the same body.
    assert!(r["absorber"]["fg_hz"].as_f64().is_some());
    // The paper's model without the state (and with a state of the paper's model).
    let paper = run(JsValue::NULL);
    assert_eq!(paper["model"], "paper");
    let pf = paper["joint"]["optimum"]["fg_hz"].as_f64().unwrap();
    assert!((pf - 4.801).abs() < 5e-4, "{pf}");
    // The summary line: the core's rms at the four locations, named as the CLI names them.
    let f = state_settings(s.clone(), false, JsValue::NULL, JsValue::NULL).unwrap();
    let sum = value(extended_summary(s, f).unwrap());
    let resp = ExtendedResponse::new(&car).unwrap();
    let rms = ext_rms_acceleration(&resp, &track, Band::RMS, &ResponsePoint::MAIN);
    let rows = sum.as_array().unwrap();
    assert_eq!(rows.len(), 4);
    for ((row, want), name) in
        rows.iter()
            .zip(&rms)
            .zip(["front_end", "centre", "rear_end", "transformer"])
    {
        assert_eq!(row["location"], name);
        assert_eq!(row["rms"]["rms_g"].as_f64(), want.rms_g, "{name}");
        assert!(row["peak"]["f_hz"].as_f64().unwrap() > 0.0, "{name}");
    }
    let front = rows[0]["rms"]["rms_g"].as_f64().unwrap();
    assert!((front - 0.2027).abs() < 5e-5, "{front}");
}

#[wasm_bindgen_test]
fn a_ride_through_the_bindings_is_the_cores_and_bad_rides_name_their_field() {
    use railcar::extended::ResponsePoint;
    use railcar::simulation::{plan_ride, simulate, RideSource, SimCar};
    use railcar::time_comfort::time_comfort;
    use railcar::web::extra::simulate_ride;
    use railcar::web::state::state_defaults;
    use railcar::TrackSpectrum;
    // The default state (the paper's model) on FRA class 4 at 110 mph: a 30-s ride, seed 3.
    let s = state_defaults().unwrap();
    for (k, v) in [("input", "random"), ("track", "fra4")] {
        js_sys::Reflect::set(&s, &k.into(), &v.into()).unwrap();
    }
    let ride = serde_json::json!({ "source": "track", "seed": 3, "duration_s": 30.0 });
    // No progress, no measured profile.
    let run = |s: &JsValue, ride: serde_json::Value, buckets: usize| {
        simulate_ride(s.clone(), js(ride), buckets, None, None, JsValue::UNDEFINED)
    };
    let r = ride_value(run(&s, ride.clone(), 500).unwrap());
    assert_eq!(r["model"], "paper");
    let car = SimCar::paper(&railcar::CarParameters::PAPER).unwrap();
    let source = RideSource::Synthetic {
        spectrum: TrackSpectrum::Fra { class: 4 },
        seed: 3,
        length_ft: None,
    };
    let plan = plan_ride(&car, &source, 110.0, Some(30.0), None).unwrap();
    let h = simulate(&car, &plan.profile, &ResponsePoint::MAIN, &plan.settings).unwrap();
    assert_eq!(r["samples"].as_u64().unwrap() as usize, h.len());
    for (k, p) in r["points"].as_array().unwrap().iter().enumerate() {
        let want = time_comfort(&h.acceleration_g[k], h.dt_s);
        assert_eq!(p["comfort"]["a_w_m_s2"].as_f64().unwrap(), want.a_w_m_s2);
        assert_eq!(p["comfort"]["n_mv_z"].as_f64().unwrap(), want.n_mv_z);
        // The plotted envelope holds the history's extremes.
        let env = p["acceleration_g"]["values"].as_array().unwrap();
        assert!(env.len() <= 500);
        let top = env
            .iter()
            .map(|b| b[1].as_f64().unwrap())
            .fold(f64::MIN, f64::max);
        let peak = h.acceleration_g[k].iter().cloned().fold(f64::MIN, f64::max);
        assert_eq!(top, peak);
    }
    // Refusals name the field: the paper's per-unit-K input, a bad source, speed, duration.
    // (A JsValue's clone is the same object: the track is set back after.)
    js_sys::Reflect::set(&s, &"track".into(), &"paper".into()).unwrap();
    let e = message(run(&s, ride.clone(), 500).unwrap_err());
    assert!(e.starts_with("track:"), "{e}");
    js_sys::Reflect::set(&s, &"track".into(), &"fra4".into()).unwrap();
    let e = message(run(&s, serde_json::json!({"source": "<b>"}), 500).unwrap_err());
    assert!(
        e.starts_with("source must be track, measured or defect"),
        "{e}"
    );
    let long = serde_json::json!({ "source": "track", "seed": 1, "duration_s": 1e6 });
    let e = message(run(&s, long, 500).unwrap_err());
    assert!(e.starts_with("duration:") && e.contains("≤ 3600"), "{e}");
    let deep = serde_json::json!({ "source": "defect", "defect_kind": "dip",
        "defect_length_ft": 20.0, "defect_depth_in": 1e3 });
    let e = message(run(&s, deep, 500).unwrap_err());
    assert!(e.starts_with("defect_depth:"), "{e}");
    let e = message(run(&s, ride, 0).unwrap_err());
    assert!(e.starts_with("buckets"), "{e}");
}

#[wasm_bindgen_test]
fn a_ride_over_an_imported_measured_profile_is_the_cores() {
    use railcar::extended::ResponsePoint;
    use railcar::profile::{parse_profile_csv, ImportOptions};
    use railcar::simulation::{measured_profile, plan_ride, simulate, RideSource, SimCar};
    use railcar::time_comfort::time_comfort;
    use railcar::web::extra::simulate_ride;
    use railcar::web::state::state_defaults;
    // A measured profile (m, m) of 2,000 samples every 0.25 m: two sines; the page's default
    // import options (metres). The ride runs it to its end.
    let csv: String = std::iter::once("distance_m,elevation_m\n".to_string())
        .chain((0..2000).map(|i| {
            let x = i as f64 * 0.25;
            let y = 0.004 * (x / 7.0).sin() + 0.001 * (x / 1.3).cos();
            format!("{x},{y}\n")
        }))
        .collect();
    let s = state_defaults().unwrap();
    js_sys::Reflect::set(&s, &"speed".into(), &JsValue::from_f64(60.0)).unwrap();
    let ride = js(serde_json::json!({ "source": "measured" }));
    let r = ride_value(
        simulate_ride(
            s.clone(),
            ride,
            300,
            None,
            Some(csv.clone().into_bytes()),
            JsValue::UNDEFINED,
        )
        .unwrap(),
    );
    let car = SimCar::paper(&railcar::CarParameters::PAPER).unwrap();
    let p = parse_profile_csv(csv.as_bytes(), &ImportOptions::default()).unwrap();
    let source = RideSource::Measured(measured_profile(&p).unwrap());
    let plan = plan_ride(&car, &source, 60.0, None, None).unwrap();
    let h = simulate(&car, &plan.profile, &ResponsePoint::MAIN, &plan.settings).unwrap();
    assert_eq!(r["samples"].as_u64().unwrap() as usize, h.len());
    assert_eq!(r["synthetic"], false);
    for (k, p) in r["points"].as_array().unwrap().iter().enumerate() {
        let want = time_comfort(&h.acceleration_g[k], h.dt_s);
        assert_eq!(p["comfort"]["a_w_m_s2"].as_f64().unwrap(), want.a_w_m_s2);
        assert!(p["psd"].is_null());
    }
    // Without the profile: refused naming the track.
    let e = message(
        simulate_ride(
            s,
            js(serde_json::json!({ "source": "measured" })),
            300,
            None,
            None,
            JsValue::UNDEFINED,
        )
        .unwrap_err(),
    );
    assert!(
        e.starts_with("track:") && e.contains("imported profile"),
        "{e}"
    );
}

/// Compare (issue 12): the link's texts from plain objects (names sanitised), the compare of a
/// state, the criteria table and the exports' notes; bad input a thrown message naming it.
#[wasm_bindgen_test]
fn compare_bindings_keep_names_as_text_and_compute_the_table() {
    use railcar::web::extra::{compare_link, compare_of, criteria_table, export_notes};
    use railcar::web::state::state_defaults;
    use serde_json::json;
    let pins = js(json!([{ "name": "<b>x</b>|y\u{202E}", "params": paper() }]));
    let axes = js(json!([{ "figure": "4", "lo": 0.0, "hi": 40.0 }]));
    let t = value(compare_link(pins, axes).unwrap());
    let text = t["pins"].as_str().unwrap();
    assert!(
        text.starts_with("<b>x</b>-y~153600~13000~85~12.5~1~5~4.65~0.18~0.085"),
        "{text}"
    );
    assert_eq!(t["yaxes"], "4:0:40");
    let mut state = value(state_defaults().unwrap());
    state["pins"] = t["pins"].clone();
    state["yaxes"] = t["yaxes"].clone();
    state["ns"] = 0.1.into();
    let c = value(compare_of(js(state.clone())).unwrap());
    assert_eq!(c["pins"][0]["name"], "<b>x</b>-y");
    assert_eq!(c["pins"][0]["params"], paper());
    let axis = &c["yaxes"][0];
    assert_eq!(
        (
            axis["figure"].as_str(),
            axis["lo"].as_f64(),
            axis["hi"].as_f64()
        ),
        (Some("4"), Some(0.0), Some(40.0))
    );
    assert_eq!(c["problems"], json!([]));
    let notes: Vec<String> = export_notes(js(state.clone())).unwrap();
    assert!(notes.iter().any(|n| n.ends_with("n_s = 0.1")), "{notes:?}");
    assert!(notes
        .iter()
        .any(|n| n.starts_with("Pinned designs: <b>x</b>-y (f_g = 4.65 Hz")));
    let table = value(
        criteria_table(
            js(state.clone()),
            JsValue::UNDEFINED,
            js(json!([{ "name": "paper", "params": paper() }])),
        )
        .unwrap(),
    );
    assert_eq!(table["designs"], json!(["current design", "paper"]));
    assert_eq!(table["rows"].as_array().unwrap().len(), 10);
    // n_s 0.1 against the paper's 0.085: the differences are the values' own.
    for r in table["rows"].as_array().unwrap() {
        let v = |i: usize| r["values"][i].as_f64().unwrap();
        assert_eq!(r["differences"][1].as_f64().unwrap(), v(1) - v(0), "{r}");
    }
    // Refusals name what is wrong.
    let four = js(json!(vec![json!({ "name": "a", "params": paper() }); 4]));
    assert_eq!(
        message(compare_link(four, js(json!([]))).unwrap_err()),
        "pins: at most 3 pinned designs, got 4"
    );
    let bad = js(json!([{ "figure": "front", "lo": 0.0, "hi": 1.0 }]));
    assert!(message(compare_link(js(json!([])), bad).unwrap_err())
        .starts_with("yaxes: “front” is not a figure"));
    let mut unknown = paper();
    unknown["colour"] = "red".into();
    let e = message(
        criteria_table(
            js(state),
            JsValue::UNDEFINED,
            js(json!([{ "name": "x", "params": unknown }])),
        )
        .unwrap_err(),
    );
    assert_eq!(e, "designs: unknown field `[0].params.colour`");
    let ghosts =
        js(json!({ "ghosts": [{ "name": "x", "params": paper(), "extra": 1 }], "y_range": null }));
    let view_error = message(
        railcar::web::extra::export_figure_csv(
            "4",
            js(value(state_defaults().unwrap())),
            JsValue::UNDEFINED,
            ghosts,
        )
        .unwrap_err(),
    );
    assert_eq!(view_error, "compare view: unknown field `ghosts[0].extra`");
}
