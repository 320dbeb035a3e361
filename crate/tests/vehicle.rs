//! The vehicle file (issue 11): round trips in both unit systems for every preset, refusals
//! naming their key, and (natively) random and hostile JSON: never a panic, every refusal
//! names a key.
#![cfg(feature = "cli")]
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use railcar::extended::ExtendedCar;
use railcar::vehicle::{read_vehicle_json, write_vehicle_json, VehicleUnits, FILE_KEY};

fn presets() -> Vec<(&'static str, ExtendedCar)> {
    ExtendedCar::presets(110.0).into_iter().collect()
}

fn close(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-14 * a.abs().max(b.abs())
}

fn same(a: &ExtendedCar, b: &ExtendedCar) -> bool {
    let fields = |e: &ExtendedCar| {
        let c = &e.car;
        [
            c.car_weight_lb,
            c.transformer_weight_lb,
            c.length_ft,
            c.truck_ft,
            c.fs_hz,
            c.fb_hz,
            c.fg_hz,
            c.ng,
            c.ns,
            e.pitch_radius_ft,
            e.nb,
            e.transformer_x_ft,
            e.bogie_weight_lb,
            e.bogie_radius_ft,
            e.axle_spacing_ft,
            e.fp_hz,
            e.np,
            e.speed_mph.unwrap_or(-1.0),
            e.fb_free_free_hz.unwrap_or(-1.0),
        ]
    };
    fields(a).iter().zip(fields(b)).all(|(x, y)| close(*x, y))
}

#[test]
fn every_preset_round_trips_in_both_unit_systems() {
    for (name, car) in presets() {
        let us = write_vehicle_json(&car, VehicleUnits::Us, Some(name));
        let (units, n, back) = read_vehicle_json(&us).unwrap();
        assert_eq!((units, n.as_deref()), (VehicleUnits::Us, Some(name)));
        // serde_json parses to within an ulp (its exact float_roundtrip feature is off).
        assert!(same(&back, &car), "{name}: {back:?} vs {car:?}");
        let si = write_vehicle_json(&car, VehicleUnits::Si, None);
        let (units, n, back) = read_vehicle_json(&si).unwrap();
        assert_eq!((units, n), (VehicleUnits::Si, None));
        assert!(same(&back, &car), "{name}: {back:?} vs {car:?}");
    }
}

#[test]
fn si_files_hold_the_published_si_values() {
    // The Manchester vehicle 1: body 32,000 kg, bogie 2,615 kg, wheelbase 2.56 m, bogie
    // centres 19 m apart (truck 3 m from each end of a 25 m body).
    let car = ExtendedCar::manchester_benchmark_1(100.0);
    let si = write_vehicle_json(&car, VehicleUnits::Si, None);
    let v: serde_json::Value = serde_json::from_str(&si).unwrap();
    let get = |k: &str| v[k].as_f64().unwrap();
    assert!(close(get("car_mass_kg"), 32_000.0) || (get("car_mass_kg") - 32_000.0).abs() < 1e-9);
    assert!((get("bogie_mass_kg") - 2_615.0).abs() < 1e-9);
    assert!((get("axle_spacing_m") - 2.56).abs() < 1e-12);
    assert!((get("length_m") - 25.0).abs() < 1e-12);
    assert!((get("truck_m") - 3.0).abs() < 1e-12);
    assert!((get("speed_km_h") - 160.9344).abs() < 1e-9);
    assert!(v.get("car_weight_lb").is_none());
}

fn refusal(text: &str) -> String {
    read_vehicle_json(text).unwrap_err().field
}

#[test]
fn refusals_name_the_key_and_the_range() {
    let good = write_vehicle_json(&ExtendedCar::paper(), VehicleUnits::Us, None);
    let edit = |from: &str, to: &str| {
        assert!(good.contains(from), "{from}");
        good.replacen(from, to, 1)
    };
    assert_eq!(refusal(&edit("\"nb\"", "\"nB\"")), "nB");
    assert_eq!(
        refusal(&edit("\"nb\"", "\"pitch_radius_m\"")),
        "pitch_radius_m"
    );
    assert_eq!(
        refusal(&edit("\"units\": \"us\"", "\"units\": \"metric\"")),
        "units"
    );
    assert_eq!(refusal(&edit("\"units\": \"us\",", "")), "units");
    let e = read_vehicle_json(&edit("\"ns\": 0.085", "\"ns\": -0.5")).unwrap_err();
    assert_eq!(e.field, "ns");
    assert!(e.message.contains("0 ≤ value ≤"), "{e}");
    let e = read_vehicle_json(&edit("\"ns\": 0.085", "\"ns\": \"0.085\"")).unwrap_err();
    assert_eq!(e.field, "ns");
    assert_eq!(refusal(&edit("\"ns\": 0.085,", "")), "ns");
    assert_eq!(
        refusal(&edit("\"ns\": 0.085", "\"ns\": 0.085, \"ns\": 0.1")),
        "ns"
    );
    let e = read_vehicle_json(&edit("\"truck_ft\": 12.5", "\"truck_ft\": 50")).unwrap_err();
    assert_eq!(e.field, "truck_ft");
    assert!(e.message.contains("< 42.5"), "{e}");
    // A range in the file's own units.
    let si = write_vehicle_json(&ExtendedCar::paper(), VehicleUnits::Si, None);
    let at = si.find("\"transformer_x_m\": ").unwrap();
    let end = at + si[at..].find(',').unwrap();
    let bad = format!("{}\"transformer_x_m\": 30{}", &si[..at], &si[end..]);
    let e = read_vehicle_json(&bad).unwrap_err();
    assert_eq!(e.field, "transformer_x_m");
    assert!(e.message.contains("25.908"), "{e}");
    for text in ["", "[]", "3", "{", "null", "{\"units\": \"us\"} x"] {
        assert_eq!(refusal(text), FILE_KEY, "{text:?}");
    }
}

#[cfg(not(target_arch = "wasm32"))]
mod hostile {
    use super::*;
    use proptest::prelude::*;

    fn keys() -> Vec<String> {
        let s = write_vehicle_json(&ExtendedCar::paper(), VehicleUnits::Us, Some("x"));
        let t = write_vehicle_json(&ExtendedCar::paper(), VehicleUnits::Si, Some("x"));
        let v: serde_json::Value = serde_json::from_str(&s).unwrap();
        let w: serde_json::Value = serde_json::from_str(&t).unwrap();
        let mut k: Vec<String> = v.as_object().unwrap().keys().cloned().collect();
        k.extend(w.as_object().unwrap().keys().cloned());
        k.push("speed_mph".into());
        k.push("bogus".into());
        k
    }

    fn value() -> impl Strategy<Value = serde_json::Value> {
        prop_oneof![
            any::<f64>().prop_map(|x| serde_json::json!(x)),
            (-1e3f64..1e3).prop_map(|x| serde_json::json!(x)),
            Just(serde_json::json!("us")),
            Just(serde_json::json!("si")),
            Just(serde_json::Value::Null),
            Just(serde_json::json!([1, [2]])),
            Just(serde_json::json!({"a": 1})),
            Just(serde_json::json!(true)),
            any::<i64>().prop_map(|x| serde_json::json!(x)),
        ]
    }

    proptest! {
        #[test]
        fn random_text_never_panics(text in ".{0,200}") {
            if let Err(e) = read_vehicle_json(&text) {
                prop_assert!(!e.field.is_empty());
            }
        }

        #[test]
        fn random_objects_are_refused_naming_a_key(
            picks in proptest::collection::vec((0usize..64, value()), 0..30),
            base in 0usize..3,
            si in any::<bool>(),
        ) {
            let keys = keys();
            let units = if si { VehicleUnits::Si } else { VehicleUnits::Us };
            let car = presets()[base].1;
            let mut v: serde_json::Value =
                serde_json::from_str(&write_vehicle_json(&car, units, None)).unwrap();
            let obj = v.as_object_mut().unwrap();
            for (k, val) in picks {
                obj.insert(keys[k % keys.len()].clone(), val);
            }
            let text = serde_json::to_string(&v).unwrap();
            match read_vehicle_json(&text) {
                Ok((_, _, car)) => prop_assert!(car.validate().is_ok()),
                Err(e) => {
                    prop_assert!(e.field == FILE_KEY || keys.contains(&e.field) || e.field == "units"
                        || e.field == "name", "{e}");
                    prop_assert!(text.contains(&format!("\"{}\"", e.field)) || e.field == FILE_KEY
                        || e.message.contains("missing"), "{e}");
                }
            }
        }
    }
}
