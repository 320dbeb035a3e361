//! The page's state: defaults from the core, the check of each key with the page's messages,
//! the share-link codec (URLSearchParams' reading and writing, JavaScript's numbers), the
//! measured-profile fallbacks, the conversions to the core's types; native and wasm.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use railcar::state::{
    decode, encode, form_pairs, js_number, js_number_string, parse_seats, schema, KeyKind,
    LocChoice, PageState, ProfileFit, ProfileSpectra, SeatPosition, TrackChoice, Value, LINK_KEYS,
    SCHEMA_JSON, TEXT_KEYS,
};
use railcar::state::{
    export_notes, parse_pins, parse_yaxes, pins_text, read_compare, sanitise_pin_name, yaxes_text,
    Pin, MAX_COMPARE_TEXT_CHARS, MAX_PIN_NAME_CHARS,
};
use railcar::{Band, Input, PowerLawSpectrum, RandomInput};
use railcar::{Bounds, Criterion, Objective, Seat};
use railcar::{CarParameters, Location, Parameter};
use railcar::{MeasuredSpectrum, TrackInput, TrackSpectrum};
use std::sync::Arc;

const FIT: ProfileFit = ProfileFit { k: 2.0e-6, n: 2.5 };

fn set(s: &mut PageState, key: &str, raw: &str) {
    s.set_raw(key, raw, Some(FIT))
        .unwrap_or_else(|e| panic!("{key}={raw}: {e}"));
}

/// The default state with `pairs` (key, link text) set in order.
fn state_with(pairs: &[(&str, &str)]) -> PageState {
    let mut s = PageState::default();
    for (k, v) in pairs {
        set(&mut s, k, v);
    }
    s
}

fn refused(key: &str, raw: &str) -> String {
    let s = PageState::default();
    let e = s
        .check(key, &PageState::value_of(key, raw), None)
        .expect_err(&format!("{key}={raw} accepted"));
    assert_eq!(e.key, key);
    e.message
}

#[test]
fn defaults_are_the_cores() {
    let d = PageState::default();
    assert_eq!(d.car(), CarParameters::PAPER);
    assert_eq!(d.bounds(), Bounds::PAPER);
    assert_eq!(d.n, PowerLawSpectrum::HIGH.n);
    assert_eq!(d.bands().peak, Band::PEAKS);
    assert_eq!(d.bands().rms, Band::RMS);
    assert_eq!((d.points, d.speed, d.k), (201, 110.0, 3.5e-6));
    assert_eq!(d.seats, "0.25:1, 0.5:1, 0.75:1");
    assert_eq!(d.vary, "fg,ng,ns");
    assert_eq!((d.view.as_str(), d.run_from.as_str()), ("3", ""));
    // Nothing to write at the paper's values, and the defaults pass their own checks.
    assert_eq!(encode(&d), "");
    for key in LINK_KEYS.iter().filter(|&&k| k != "run_from") {
        d.check(key, &d.get(key).unwrap(), None)
            .unwrap_or_else(|e| panic!("default {key}: {e}"));
    }
}

#[test]
fn schema_lists_every_key_once_with_its_kind() {
    let s = schema();
    let keys: Vec<&str> = s.keys.iter().map(|k| k.key).collect();
    assert_eq!(keys, LINK_KEYS);
    for k in &s.keys {
        let text = TEXT_KEYS.contains(&k.key);
        assert_eq!(k.kind == KeyKind::Number, !text, "{}", k.key);
        if k.kind == KeyKind::Choice {
            assert!(k
                .choices
                .iter()
                .any(|c| Value::Text(c.to_string()) == k.default));
        }
    }
    assert_eq!(s.slopes.middle, PowerLawSpectrum::MIDDLE.n);
    assert_eq!((s.max_seats, s.front_points, s.draft_points), (64, 21, 21));
    assert_eq!(s.tracks.len(), 12);
    assert!(s.track_sources["fra"].contains("k = 0.25, Ω_c = 0.8245 rad/m"));
    assert!(s.track_sources["erri"].contains("Ω_c = 0.8246, Ω_r = 0.0206 rad/m"));
    assert!(s.track_sources["measured"].contains("smoothed to 20 values per decade"));
    assert_eq!(s.varied, ["fg", "ng", "ns"]);
    // The car fields are the core's serde names, in Parameter::ALL's order.
    let car = serde_json::to_value(CarParameters::PAPER).unwrap();
    for (i, p) in Parameter::ALL.iter().enumerate() {
        let k = &s.keys[i];
        assert_eq!(k.key, p.key());
        assert_eq!(
            car[k.field.unwrap()].as_f64(),
            Some(p.get(&CarParameters::PAPER))
        );
    }
    // The criteria's and units' strings are the core's serde names.
    for (c, name) in Criterion::ALL.iter().zip(&s.criteria) {
        assert_eq!(serde_json::to_value(c).unwrap(), *name);
    }
    assert_eq!(serde_json::to_value(railcar::Units::Si).unwrap(), "si");
    let fg = &s.keys[6];
    assert_eq!(fg.range.unwrap().max, 1000.0);
    assert_eq!(fg.slider.unwrap().step, 0.01);
}

/// The page's module hands over the schema as the text of crate/src/state/schema.json (so that
/// it does not hold the code building it): that text must be `schema()`'s, byte for byte.
#[test]
fn schema_json_is_the_schemas() {
    let json = serde_json::to_string(&schema()).unwrap() + "\n";
    if json == SCHEMA_JSON {
        return;
    }
    #[cfg(not(target_arch = "wasm32"))]
    if std::env::var_os("RAILCAR_BLESS").is_some() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/src/state/schema.json");
        std::fs::write(path, &json).unwrap();
        eprintln!("wrote {path}");
        return;
    }
    let line = json
        .lines()
        .zip(SCHEMA_JSON.lines())
        .position(|(a, b)| a != b)
        .map_or_else(|| "its end".to_string(), |i| format!("line {}", i + 1));
    panic!(
        "crate/src/state/schema.json is not schema()'s JSON (first difference at {line}); \
         regenerate it with: RAILCAR_BLESS=1 cargo test --test state schema_json"
    );
}

/// A non-default value of every key, valid together.
const EVERY_KEY: [(&str, &str); 33] = [
    ("car_lb", "160000"),
    ("tr_lb", "12000"),
    ("length_ft", "90"),
    ("truck_ft", "10"),
    ("fs", "1.2"),
    ("fb", "6"),
    ("fg", "4.3"),
    ("ng", "0.25"),
    ("ns", "0.12"),
    ("input", "random"),
    ("track", "fra4"),
    ("n", "2.64"),
    ("k", "1e-7"),
    ("speed", "160"),
    ("fmin", "1"),
    ("fmax", "12"),
    ("rms_fmin", "0.5"),
    ("rms_fmax", "8"),
    ("points", "101"),
    ("units", "si"),
    ("view", "10a"),
    ("crit", "rms"),
    ("loc", "seats"),
    ("seats", "0.3:1, 0.5:2"),
    ("vary", "ng,fg"),
    ("fg_lo", "3.5"),
    ("fg_hi", "6"),
    ("ng_lo", "0.1"),
    ("ng_hi", "0.5"),
    ("ns_lo", "0.05"),
    ("ns_hi", "0.9"),
    ("run", "joint"),
    ("run_from", "4.65,0.18,0.085"),
];

#[test]
fn every_key_round_trips_alone_and_together() {
    let mut all = PageState::default();
    for (key, raw) in EVERY_KEY {
        let mut s = PageState::default();
        set(&mut s, key, raw);
        assert_ne!(s, PageState::default(), "{key}");
        let link = encode(&s);
        assert_eq!(
            link,
            format!("{key}={}", link.split_once('=').unwrap().1),
            "{key}"
        );
        let d = decode(&link, None);
        assert_eq!(d.problems, Vec::<String>::new(), "{link}");
        assert_eq!(d.state, s, "{link}");
        set(&mut all, key, raw);
    }
    let link = encode(&all);
    assert!(
        link.starts_with("car_lb=160000&tr_lb=12000&length_ft=90&"),
        "{link}"
    );
    assert!(link.contains("&k=1e-7&"), "{link}");
    assert!(link.contains("&seats=0.3%3A1%2C+0.5%3A2&"), "{link}");
    assert!(
        link.ends_with("&run=joint&run_from=4.65%2C0.18%2C0.085"),
        "{link}"
    );
    let d = decode(&format!("#{link}"), None);
    assert_eq!((d.state, d.problems), (all, vec![]));
    // The extended car's own figures are views too (a link reopens them).
    for view in ["filters", "modes"] {
        let link = format!("view={view}&model=extended");
        let d = decode(&link, None);
        assert_eq!(d.problems, Vec::<String>::new(), "{link}");
        assert_eq!(encode(&d.state), link);
    }
    // A measured track round-trips with the profile it was made with.
    let mut m = PageState::default();
    m.apply_profile(FIT);
    let d = decode(&encode(&m), Some(FIT));
    assert_eq!((d.state, d.problems), (m, vec![]));
}

#[test]
fn every_bad_value_is_refused_with_the_pages_message() {
    let tracks = "paper, power_law, fra1, fra2, fra3, fra4, fra5, fra6, erri_low, erri_high, \
                  measured, measured_fit";
    let views =
        "3, 4, 5, 6, 7, 8, 9, 10a, 10b, 11, 12, 13a, 13b, 14, filters, modes, front or reproduce";
    let exact = [
        ("input", "Sine", "input must be sine or random".to_string()),
        ("track", "fra7", format!("track must be one of {tracks}")),
        (
            "track",
            "measured",
            "track: import a measured profile first".into(),
        ),
        ("units", "metric", "units must be us or si".into()),
        ("view", "15", format!("view must be one of {views}")),
        (
            "crit",
            "max",
            "crit must be one of peak, rms, aw, wz".into(),
        ),
        (
            "loc",
            "roof",
            "loc must be one of end, centre, transformer, seats".into(),
        ),
        ("run", "cyclic", "run must be joint or front".into()),
        (
            "vary",
            "",
            "vary: a list of fg, ng, ns, each at most once".into(),
        ),
        (
            "vary",
            "fg,fg",
            "vary: a list of fg, ng, ns, each at most once".into(),
        ),
        (
            "vary",
            "fg,fs",
            "vary: a list of fg, ng, ns, each at most once".into(),
        ),
        (
            "run_from",
            "4.65,0.18",
            "run_from: f_g, n_g and n_s of the run’s start".into(),
        ),
        (
            "run_from",
            "4.65,x,0.1",
            "run_from: f_g, n_g and n_s of the run’s start".into(),
        ),
        (
            "run_from",
            "4.65,-1,0.1",
            "run_from: ng: transformer damping n_g must be a number with 0 ≤ value ≤ 10, got -1"
                .into(),
        ),
        (
            "seats",
            " , ",
            "seats: give at least one x/L:weight pair, e.g. 0.5:1".into(),
        ),
        (
            "seats",
            &"0.5:1,".repeat(65),
            "seats: at most 64 pairs".into(),
        ),
        (
            "seats",
            "1.5:1",
            "seats: “1.5:1”: x/L must be 0–1 (0 the car end, 0.5 the centre)".into(),
        ),
        (
            "seats",
            "0.5 : 1 : 2, 0.2:1",
            "seats: “0.5 : 1 : 2”: x/L must be 0–1 (0 the car end, 0.5 the centre)".into(),
        ),
        (
            "seats",
            "0.5:-1",
            "seats: “0.5:-1”: the weight must be 0–1e6".into(),
        ),
        (
            "seats",
            "0.5:0, 0.2:0",
            "seats: at least one weight must be above 0".into(),
        ),
        (
            "points",
            "20.5",
            "points: values per sweep must be a whole number".into(),
        ),
        (
            "points",
            "Infinity",
            "points: values per sweep must be a whole number".into(),
        ),
        (
            "points",
            "100000000",
            "points: values per sweep must be between 11 and 2001, got 100000000".into(),
        ),
        (
            "points",
            "-5",
            "figure settings: invalid type: floating point `-5.0`, expected usize".into(),
        ),
        (
            "points",
            "1e20",
            "figure settings: invalid type: floating point `100000000000000000000.0`, expected \
             usize"
                .into(),
        ),
        (
            "points",
            "5000000000",
            "figure settings: invalid value: integer `5000000000`, expected usize".into(),
        ),
        (
            "fg",
            "-3",
            "fg: transformer frequency f_g (Hz) must be a number with 0 < value ≤ 1000, got -3"
                .into(),
        ),
        (
            "length_ft",
            "20",
            "truck_ft: suspension point x_t (ft) must be a number with 0 < value < 10 (half the \
             car length), got 12.5"
                .into(),
        ),
        (
            "fmin",
            "20",
            "fmax: band end (Hz) must be greater than the band start 20 Hz, got 15".into(),
        ),
        (
            "n",
            "4",
            "n: spectrum slope n must be a number with 0 ≤ n < 4 (the output acceleration \
             spectrum is unbounded at 0 Hz beyond), got 4"
                .into(),
        ),
        (
            "speed",
            "400",
            "speed: train speed (mph) must be a number with 0 < value ≤ 300, got 400".into(),
        ),
        (
            "ns_lo",
            "2",
            "ns: bounds of ns must satisfy 0 ≤ low < high ≤ 10, got [2, 1]".into(),
        ),
    ];
    for (key, raw, want) in exact {
        assert_eq!(refused(key, raw), want, "{key}={raw}");
    }
    // Every numeric key refuses text, blanks and NaN by name; every key refuses something.
    for key in LINK_KEYS {
        if TEXT_KEYS.contains(&key) {
            let m = refused(key, "<img src=x onerror=alert(1)>");
            assert!(m.starts_with(key), "{key}: {m}");
        } else {
            for raw in ["abc", "", "  ", "NaN", "1,5", "inf"] {
                // A blank measured free-free bending frequency is none (0), a blank ride
                // duration or step the default (0), not an error.
                if schema().blank_is_none.contains(&key) && raw.trim().is_empty() {
                    continue;
                }
                assert_eq!(
                    refused(key, raw),
                    format!("{key}: not a number"),
                    "{key}={raw:?}"
                );
            }
            let m = refused(key, "-1e9");
            assert!(m.contains(':') && m.contains("-1000000000"), "{key}: {m}");
        }
    }
}

#[test]
fn a_link_is_read_in_the_dependent_order() {
    // fmin=20 passes once fmax=30 is read, a 20 ft car once x_t = 5 ft is.
    let d = decode(
        "fmin=20&fmax=30&truck_ft=5&length_ft=20&car_lb=200000",
        None,
    );
    assert_eq!(d.problems, Vec::<String>::new());
    let s = d.state;
    assert_eq!(
        (s.fmin, s.fmax, s.truck_ft, s.length_ft, s.car_lb),
        (20.0, 30.0, 5.0, 20.0, 2e5)
    );
    // The seats' x/L is checked whatever the length, the bounds against each other.
    let d = decode("fg_lo=7.5&fg_hi=8", None);
    assert_eq!(
        (d.state.fg_lo, d.state.fg_hi, d.problems.len()),
        (7.5, 8.0, 0)
    );
    // Still refused once nothing new applies: listed with the latest problem, in link order.
    let d = decode("rms_fmin=12&ns=0.1&fmin=40", None);
    assert_eq!(d.state.ns, 0.1);
    assert_eq!(
        d.problems,
        [
            "fmin=40 ignored: fmax: band end (Hz) must be greater than the band start 40 Hz, got 15",
            "rms_fmin=12 ignored: fmax: band end (Hz) must be greater than the band start 12 Hz, got 10",
        ]
    );
}

#[test]
fn a_hostile_link_is_listed_and_ignored() {
    let d = decode(
        "#fg=<img src=x onerror=alert(1)>&ng=-1&points=100000000&bogus=1&ns=0.1",
        None,
    );
    assert_eq!(
        d.problems,
        [
            "unknown key “bogus” ignored",
            "fg=<img src=x onerror=alert(1)> ignored: fg: not a number",
            "ng=-1 ignored: ng: transformer damping n_g must be a number with 0 ≤ value ≤ 10, got -1",
            "points=100000000 ignored: points: values per sweep must be between 11 and 2001, got 100000000",
        ]
    );
    assert_eq!(
        d.state,
        PageState {
            ns: 0.1,
            ..PageState::default()
        }
    );
    // Keys and values are cut to 40 UTF-16 units; a cut surrogate pair shows as U+FFFD.
    let long = "x".repeat(60);
    let d = decode(
        &format!("{long}=1&{long}=2&seats={}", "😀".repeat(30)),
        None,
    );
    let key40 = format!("unknown key “{}” ignored", "x".repeat(40));
    assert_eq!(d.problems[..2], [key40.clone(), key40]);
    assert!(d.problems[2].starts_with(&format!("seats={} ignored: seats: “", "😀".repeat(20))));
    let d = decode(&format!("seats=a{}", "😀".repeat(30)), None);
    assert!(d.problems[0].starts_with(&format!("seats=a{}\u{fffd} ignored", "😀".repeat(19))));
}

#[test]
fn links_are_read_as_url_search_params_reads_them() {
    let pairs = form_pairs("?a=1+2&&b=%41%zz%4&c&d==e&a=3&%F0%9F%98%80=%ff");
    let want = [
        ("a", "1 2"),
        ("b", "A%zz%4"),
        ("c", ""),
        ("d", "=e"),
        ("a", "3"),
        ("😀", "\u{fffd}"),
    ];
    let got: Vec<(&str, &str)> = pairs
        .iter()
        .map(|(k, v)| (k.as_str(), v.as_str()))
        .collect();
    assert_eq!(got, want);
    // Repeated keys: the first value; '+' and %20 are spaces; numbers as Number() reads them.
    let d = decode(
        "ns=0.2&ns=0.3&seats=0.3%3A1,+0.6:2&fg=+4.5e0%20&ng=0x0",
        None,
    );
    assert_eq!(d.problems, Vec::<String>::new());
    assert_eq!((d.state.ns, d.state.fg, d.state.ng), (0.2, 4.5, 0.0));
    assert_eq!(d.state.seats, "0.3:1, 0.6:2");
    // Unknown keys are listed once per occurrence, a key without '=' too.
    let d = decode("#?zz&zz=1&fg", None);
    assert_eq!(d.problems.len(), 3, "{:?}", d.problems);
    assert_eq!(d.problems[2], "fg= ignored: fg: not a number");
}

#[test]
fn numbers_are_read_and_written_as_javascript_does() {
    for (text, want) in [
        ("12", 12.0),
        ("  12\n", 12.0),
        ("\u{a0}1.5\u{feff}", 1.5),
        (".5", 0.5),
        ("5.", 5.0),
        ("+5", 5.0),
        ("-5e-1", -0.5),
        ("0x1F", 31.0),
        ("0b101", 5.0),
        ("0o17", 15.0),
        ("Infinity", f64::INFINITY),
        ("-Infinity", f64::NEG_INFINITY),
        ("1e400", f64::INFINITY),
        ("", 0.0),
    ] {
        assert_eq!(js_number(text), want, "{text:?}");
    }
    for text in [
        "inf", "nan", "NaN", "infinity", "1_000", "1e", ".", "+-1", "-0x1", "0x", "1 2", "e5",
        "\u{85}1",
    ] {
        assert!(js_number(text).is_nan(), "{text:?}");
    }
    let js = |v: f64| js_number_string(railcar::state::to_precision_10(v));
    for (v, want) in [
        (0.1 + 0.2, "0.3"),
        (1e-7, "1e-7"),
        (0.000001, "0.000001"),
        (1.5e-6, "0.0000015"),
        (123456789012.0, "123456789000"),
        (12345678905.0, "12345678910"),
        (-2.5, "-2.5"),
        (1.0 / 3.0, "0.3333333333"),
        (2f64.powi(60), "1152921505000000000"),
        (1e21, "1e+21"),
        (1.234e25, "1.234e+25"),
        (-1.5e-9, "-1.5e-9"),
        (9999999999.5, "10000000000"),
        (0.30000000000000004, "0.3"),
        (-0.0, "0"),
        (4.65, "4.65"),
        (153600.0, "153600"),
    ] {
        assert_eq!(js(v), want, "{v:e}");
    }
    assert_eq!(js_number_string(f64::NAN), "NaN");
    assert_eq!(js_number_string(f64::NEG_INFINITY), "-Infinity");
    // In a link: the rounded value, and what is read back is that value.
    let s = PageState {
        ns: 0.1 + 0.2,
        fg: 4.123456789049,
        ..PageState::default()
    };
    assert_eq!(encode(&s), "fg=4.123456789&ns=0.3");
}

#[test]
fn measured_profile_links_fall_back_to_their_fit() {
    // No profile here: the link's fitted K and n, as K·ν^−n.
    let d = decode("track=measured&k=2e-6&n=2.5&input=random", None);
    assert_eq!(d.state.track, TrackChoice::PowerLaw);
    assert_eq!((d.state.k, d.state.n), (2e-6, 2.5));
    assert_eq!(
        d.problems,
        ["track=measured: this link was made with a measured profile, which a link cannot carry; \
          it carries the profile’s fitted K and n, used here as K·ν^−n (import the profile for \
          its whole spectrum)"]
    );
    // Another profile kept here: the same.
    let d = decode("track=measured_fit&k=3e-6&n=2.5", Some(FIT));
    assert_eq!(d.state.track, TrackChoice::PowerLaw);
    assert_eq!(
        d.problems,
        ["track=measured_fit: the profile kept in this browser is not the one this link was made \
          with; the link’s fitted K and n are used as K·ν^−n"]
    );
    // The same profile (within 1e-6): the measured track is kept.
    let d = decode("track=measured_fit&k=2.000001e-6&n=2.5", Some(FIT));
    assert_eq!(
        (d.state.track, d.problems.len()),
        (TrackChoice::MeasuredFit, 0)
    );
}

fn measured() -> ProfileSpectra {
    ProfileSpectra {
        fit_us: TrackSpectrum::PowerLaw { k: FIT.k, n: FIT.n },
        measured: Arc::new(MeasuredSpectrum {
            nu_cycles_per_m: vec![0.01, 0.1, 1.0],
            psd_m2_per_cycle_per_m: vec![1e-2, 1e-4, 1e-6],
            n: 2.0,
            dof: vec![],
            k: 0.0,
            peaks: vec![],
        }),
    }
}

#[test]
fn conversions_match_the_hand_built_core_types() {
    let mut s = PageState::default();
    for (key, raw) in EVERY_KEY {
        set(&mut s, key, raw);
    }
    let car = CarParameters {
        car_weight_lb: 160000.0,
        transformer_weight_lb: 12000.0,
        length_ft: 90.0,
        truck_ft: 10.0,
        fs_hz: 1.2,
        fb_hz: 6.0,
        fg_hz: 4.3,
        ng: 0.25,
        ns: 0.12,
    };
    assert_eq!(s.car(), car);
    let track = RandomInput::Track(TrackInput {
        spectrum: TrackSpectrum::Fra { class: 4 },
        speed_mph: 160.0,
    });
    let objective = Objective {
        input: Input::Random(track.clone()),
        criterion: Criterion::Rms,
        location: Location::End,
        band: Band {
            lo_hz: 0.5,
            hi_hz: 8.0,
        },
        seats: vec![
            Seat {
                location: Location::Point(0.3 * 90.0),
                weight: 1.0,
            },
            Seat {
                location: Location::Point(0.5 * 90.0),
                weight: 2.0,
            },
        ],
    };
    assert_eq!(s.objective(None).unwrap(), objective);
    objective.validate(&car).unwrap();
    let r = s.request(None).unwrap();
    assert_eq!(r.free, [Parameter::Ng, Parameter::Fg]);
    assert_eq!(
        r.bounds,
        Bounds {
            fg_hz: [3.5, 6.0],
            ng: [0.1, 0.5],
            ns: [0.05, 0.9]
        }
    );
    assert_eq!(s.run_from(), Some([4.65, 0.18, 0.085]));
    let f = s.settings(true, None, Some(car)).unwrap();
    assert_eq!(
        (f.points, f.draft, f.optimum, f.spectrum),
        (21, true, Some(car), track)
    );
    assert_eq!(s.settings(false, None, None).unwrap().points, 101);
    assert_eq!(
        f.peak_band,
        Band {
            lo_hz: 1.0,
            hi_hz: 12.0
        }
    );
    // The paper's input per unit K, a power law, the measured ones from the profile.
    let d = PageState::default();
    assert_eq!(d.input(None).unwrap(), Input::Sine);
    assert_eq!(
        d.random_input(None).unwrap(),
        RandomInput::Paper(PowerLawSpectrum { k: 1.0, n: 2.07 })
    );
    let p = PageState {
        track: TrackChoice::PowerLaw,
        ..d.clone()
    };
    assert_eq!(
        p.random_input(None).unwrap(),
        RandomInput::Track(TrackInput {
            spectrum: TrackSpectrum::PowerLaw { k: 3.5e-6, n: 2.07 },
            speed_mph: 110.0
        })
    );
    let m = PageState {
        track: TrackChoice::Measured,
        ..d.clone()
    };
    assert_eq!(
        m.random_input(None).unwrap_err().message,
        "track: import a measured profile first"
    );
    let prof = measured();
    let RandomInput::Track(t) = m.random_input(Some(&prof)).unwrap() else {
        panic!()
    };
    assert_eq!(t.spectrum, TrackSpectrum::Measured(prof.measured.clone()));
    let fit = PageState {
        track: TrackChoice::MeasuredFit,
        ..d.clone()
    };
    let RandomInput::Track(t) = fit.random_input(Some(&prof)).unwrap() else {
        panic!()
    };
    assert_eq!(t.spectrum, prof.fit_us);
    assert_eq!(prof.fit(), Some(FIT));
    // Locations other than seats carry no seats.
    let c = PageState {
        loc: LocChoice::Centre,
        ..d
    };
    assert_eq!(
        c.objective(None).unwrap(),
        Objective::paper(Input::Sine, Criterion::Peak, Location::Centre)
    );
}

#[test]
fn seats_in_either_convention() {
    let xl = parse_seats("0.25:1, 0.5 :2", SeatPosition::FractionOfLength, 80.0).unwrap();
    let ft = parse_seats("20:1,40: 2", SeatPosition::Feet, 80.0).unwrap();
    assert_eq!(xl, ft);
    assert_eq!(
        xl[1],
        Seat {
            location: Location::Point(40.0),
            weight: 2.0
        }
    );
    assert_eq!(
        parse_seats("90:1", SeatPosition::Feet, 80.0).unwrap_err(),
        "seats: “90:1”: x must be 0–80 ft (0 the car end, 40 the centre)"
    );
    assert_eq!(
        parse_seats("", SeatPosition::Feet, 80.0).unwrap_err(),
        "seats: give at least one x:weight pair (x in ft), e.g. 42.5:1"
    );
}

/// Random and hostile links (native only: proptest does not run in wasm).
#[cfg(not(target_arch = "wasm32"))]
mod properties {
    use super::*;
    use proptest::prelude::*;

    fn check_decoded(link: &str, fit: Option<ProfileFit>) {
        let d = decode(link, fit);
        for line in &d.problems {
            let named = line.starts_with("unknown key “")
                || LINK_KEYS.iter().any(|k| line.starts_with(&format!("{k}=")));
            assert!(named, "{line}");
        }
        // What was applied is a state every value of which passes its check.
        for key in LINK_KEYS
            .iter()
            .filter(|&&k| !(k == "run_from" && d.state.run_from.is_empty()))
        {
            d.state
                .check(key, &d.state.get(key).unwrap(), fit)
                .unwrap_or_else(|e| panic!("{link}: {key}: {e}"));
        }
        // And it writes a link that reads back as itself.
        let again = decode(&encode(&d.state), fit);
        assert_eq!(again.problems, Vec::<String>::new());
        assert_eq!(encode(&again.state), encode(&d.state));
    }

    fn hostile_value() -> impl Strategy<Value = String> {
        prop_oneof![
            any::<String>(),
            "[-+0-9.eE]{0,12}",
            "%[0-9a-fA-F%]{0,4}[^&]{0,6}",
            Just("NaN".to_string()),
            Just("Infinity".to_string()),
            Just("-Infinity".to_string()),
            Just("1e308".to_string()),
            Just("1e-320".to_string()),
            Just("<script>alert(1)</script>".to_string()),
            (-1e12f64..1e12).prop_map(|v| v.to_string()),
            (0.0f64..1.0).prop_map(|v| format!("{v:.3}:{}", v * 3.0)),
        ]
    }

    fn key() -> impl Strategy<Value = String> {
        prop_oneof![
            4 => proptest::sample::select(LINK_KEYS.to_vec()).prop_map(str::to_string),
            1 => any::<String>(),
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 400, failure_persistence: None, ..ProptestConfig::default() })]

        #[test]
        fn any_text_decodes_without_panic(link in any::<String>()) {
            check_decoded(&link, None);
            check_decoded(&link, Some(FIT));
        }

        #[test]
        fn hostile_pairs_are_named(pairs in proptest::collection::vec((key(), hostile_value()), 0..12)) {
            let link: String = pairs.iter().map(|(k, v)| format!("{k}={v}")).collect::<Vec<_>>().join("&");
            check_decoded(&link, None);
            for (k, v) in &pairs {
                let mut s = PageState::default();
                if let Err(e) = s.set_raw(k, v, None) {
                    prop_assert_eq!(&e.key, k);
                    prop_assert!(!e.message.is_empty());
                    prop_assert_eq!(&s, &PageState::default());
                }
            }
        }

        #[test]
        fn valid_states_round_trip(
            values in proptest::collection::vec((0usize..EVERY_KEY.len(), 0u32..2_000_000, 0usize..4), 0..40)
        ) {
            let mut s = PageState::default();
            for (i, m, pick) in values {
                let (key, example) = EVERY_KEY[i];
                let raw = if TEXT_KEYS.contains(&key) {
                    let schema = schema();
                    let choices = &schema.keys.iter().find(|k| k.key == key).unwrap().choices;
                    match (choices.is_empty(), key) {
                        (false, _) => choices[pick % choices.len()].to_string(),
                        (true, "seats") => format!("{}:{}, 0.9:1", m as f64 / 2e6, pick),
                        (true, "vary") => ["fg", "ng,ns", "ns,fg,ng", "fg,ns"][pick].to_string(),
                        _ => example.to_string(),
                    }
                } else if key == "points" {
                    (11 + m % 1990).to_string()
                } else {
                    // A few significant digits about the example, either way.
                    let base: f64 = example.parse().unwrap();
                    js_number_string(railcar::state::to_precision_10(base * (0.5 + m as f64 / 2e6)))
                };
                let _ = s.set_raw(key, &raw, Some(FIT));
            }
            let link = encode(&s);
            let d = decode(&link, Some(FIT));
            prop_assert_eq!(d.problems, Vec::<String>::new());
            prop_assert_eq!(d.state, s);
        }
    }
}

/// The binding as the page calls it.
#[cfg(all(target_arch = "wasm32", feature = "page"))]
mod binding {
    use super::*;
    // Explicit, so that it wins over the prelude's #[test] that the glob import also brings.
    use railcar::web::state::{
        state_check, state_decode, state_defaults, state_encode, state_schema,
    };
    use wasm_bindgen::JsValue;
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn the_page_reads_and_checks_through_the_binding() {
        let d = state_defaults().unwrap();
        let fg = js_sys::Reflect::get(&d, &"fg".into()).unwrap();
        assert_eq!(fg.as_f64(), Some(4.65));
        assert_eq!(
            state_check(d.clone(), "input", "Sine".into(), JsValue::NULL)
                .unwrap()
                .as_deref(),
            Some("input must be sine or random")
        );
        assert_eq!(
            state_check(d.clone(), "fg", JsValue::from_f64(4.5), JsValue::NULL).unwrap(),
            None
        );
        assert_eq!(
            state_check(d.clone(), "fg", JsValue::NULL, JsValue::NULL)
                .unwrap()
                .as_deref(),
            Some("fg: not a number")
        );
        let r = state_decode("#ns=0.1&bogus=1", JsValue::NULL).unwrap();
        let s = js_sys::Reflect::get(&r, &"state".into()).unwrap();
        assert_eq!(state_encode(s.clone()).unwrap(), "ns=0.1");
        let problems = js_sys::Reflect::get(&r, &"problems".into()).unwrap();
        assert_eq!(js_sys::Array::from(&problems).length(), 1);
        #[cfg(feature = "extra")]
        assert!(railcar::web::extra::state_request(s, JsValue::NULL).is_ok());
        assert!(state_schema().is_ok());
        // A malformed state throws, naming the field.
        let bad = js_sys::Object::new();
        assert!(state_encode(bad.into()).is_err());
    }
}

// --- the extended car (issue 11) ------------------------------------------------------------

use railcar::extended::{ExtParameter, ExtendedCar};
use railcar::state::{DelayChoice, ModelChoice, EXT_PARAMS};

/// A non-default value of every key of the extended car, valid together (the model extended).
const EXTENDED_KEYS: [(&str, &str); 11] = [
    ("model", "extended"),
    ("delay", "off"),
    ("pitch_radius_ft", "20"),
    ("nb", "0.015"),
    ("transformer_x_ft", "30"),
    ("bogie_lb", "5765"),
    ("bogie_radius_ft", "2.5"),
    ("axle_spacing_ft", "8.4"),
    ("fp", "6.2"),
    ("np", "0.1"),
    ("fb_ff", "6.5"),
];

#[test]
fn extended_keys_are_the_cores_and_default_to_the_paper_with_pitch_and_delay() {
    // The link keys are the core's ExtParameter keys, in its order, after the paper's.
    let ext: Vec<&str> = ExtParameter::ALL.iter().map(|p| p.key()).collect();
    assert_eq!(LINK_KEYS[35..43], ext[..]);
    assert_eq!(LINK_KEYS[33..35], ["model", "delay"]);
    assert_eq!(LINK_KEYS[43], "fb_ff");
    let mut group = ext.clone();
    group.push("fb_ff");
    assert_eq!(schema().extended_params, group);
    // Then the page's walkthrough step and presentation mode, the ride's keys, and the compare's pins and fixed axes,
    // closing the link.
    assert_eq!(LINK_KEYS[44..46], ["walk", "present"]);
    assert_eq!(
        LINK_KEYS[46..53],
        [
            "ride",
            "ride_seed",
            "defect",
            "defect_ft",
            "defect_in",
            "ride_s",
            "ride_dt"
        ]
    );
    assert_eq!(LINK_KEYS[53..], ["pins", "yaxes"]);
    // The ride's own list is that slice (what the on-demand module checks a link's ride by).
    assert_eq!(railcar::state::RIDE_KEYS, &LINK_KEYS[46..53]);
    assert_eq!(
        schema().presets,
        ["paper", "paper_pitch_delay", "manchester1"]
    );
    assert_eq!(
        schema().extended_figures,
        railcar::figures::extended_figure_ids()
    );
    let d = PageState::default();
    assert_eq!((d.model, d.delay), (ModelChoice::Paper, DelayChoice::On));
    assert_eq!(
        d.extended_car(),
        ExtendedCar::paper_with_pitch_and_delay(d.speed)
    );
    // Off: the paper's model exactly.
    let mut s = d.clone();
    set(&mut s, "delay", "off");
    assert_eq!(s.extended_car(), ExtendedCar::paper());
    assert!(s.extended_car().is_paper_model());
    // Each control's field is the core's serde name, its range the core's where it is fixed.
    let car = serde_json::to_value(ExtendedCar::paper()).unwrap();
    for p in EXT_PARAMS {
        let k = schema()
            .keys
            .into_iter()
            .find(|k| k.key == p.parameter.key())
            .unwrap();
        assert_eq!(
            car[k.field.unwrap()].as_f64(),
            Some(p.parameter.get(&ExtendedCar::paper()))
        );
        assert_eq!(k.quantity, Some(p.quantity));
        if let Some(r) = k.range {
            let (lo, inclusive, hi) = ExtendedCar::paper().range(p.parameter);
            assert_eq!((r.min, r.min_inclusive, r.max), (lo, inclusive, hi));
        }
    }
}

#[test]
fn every_extended_key_round_trips_and_old_links_read_as_before() {
    let mut all = PageState::default();
    for (key, raw) in EXTENDED_KEYS {
        let mut s = PageState::default();
        set(&mut s, key, raw);
        assert_ne!(s, PageState::default(), "{key}");
        let link = encode(&s);
        assert_eq!(link, format!("{key}={raw}"), "{key}");
        let d = decode(&link, None);
        assert_eq!((&d.state, &d.problems), (&s, &vec![]), "{link}");
        set(&mut all, key, raw);
    }
    let link = encode(&all);
    assert!(
        link.starts_with("model=extended&delay=off&pitch_radius_ft=20&"),
        "{link}"
    );
    let d = decode(&format!("#{link}"), None);
    assert_eq!((&d.state, d.problems), (&all, vec![]));
    let e = all.extended_car();
    assert_eq!(
        (
            e.pitch_radius_ft,
            e.nb,
            e.transformer_x_ft,
            e.bogie_weight_lb
        ),
        (20.0, 0.015, 30.0, 5765.0)
    );
    assert_eq!(
        (
            e.bogie_radius_ft,
            e.axle_spacing_ft,
            e.fp_hz,
            e.np,
            e.speed_mph
        ),
        (2.5, 8.4, 6.2, 0.1, None)
    );
    e.validate().unwrap();
    // With every paper key too, in any order: the extended keys need not come first.
    let mut both = all.clone();
    for (key, raw) in EVERY_KEY {
        set(&mut both, key, raw);
    }
    let link = encode(&both);
    let mut pairs: Vec<&str> = link.split('&').collect();
    pairs.reverse();
    let d = decode(&pairs.join("&"), Some(FIT));
    assert_eq!((d.state, d.problems), (both, vec![]));
    // An old link (no model key) reads as the paper's model with every extended key at its
    // default, and writes the same link back.
    for (key, raw) in EVERY_KEY {
        let mut s = PageState::default();
        set(&mut s, key, raw);
        let link = encode(&s);
        let d = decode(&link, None);
        assert_eq!(d.state.model, ModelChoice::Paper);
        for (k, _) in EXTENDED_KEYS {
            assert_eq!(d.state.get(k), PageState::default().get(k), "{link}: {k}");
        }
        assert_eq!(encode(&d.state), link);
    }
}

#[test]
fn bad_extended_values_are_refused_naming_the_key_and_range() {
    assert_eq!(
        refused("model", "bogie"),
        "model must be one of paper, extended"
    );
    assert_eq!(refused("delay", "yes"), "delay must be one of on, off");
    for (key, raw, range) in [
        ("nb", "-0.1", "0 ≤ value ≤ 10"),
        ("np", "11", "0 ≤ value ≤ 10"),
        ("fp", "0", "0 < value ≤ 1000"),
        ("bogie_lb", "-5", "0 ≤ value ≤"),
        ("pitch_radius_ft", "0", "0 < value ≤ 85"),
        ("pitch_radius_ft", "86", "0 < value ≤ 85"),
        ("transformer_x_ft", "90", "0 ≤ value ≤ 85"),
        ("axle_spacing_ft", "26", "0 ≤ value ≤ 25"),
        ("bogie_radius_ft", "-1", "0 ≤ value ≤"),
    ] {
        let m = refused(key, raw);
        assert!(m.starts_with(&format!("{key}: ")), "{key}={raw}: {m}");
        assert!(m.contains(range), "{key}={raw}: {m}");
        assert!(
            m.ends_with(&format!("got {}", js_number(raw))),
            "{key}={raw}: {m}"
        );
    }
    assert_eq!(refused("nb", "x"), "nb: not a number");
    // The paper's model needs a transformer; the extended one allows none.
    assert!(refused("tr_lb", "0").starts_with("tr_lb: "));
    let mut s = PageState::default();
    set(&mut s, "model", "extended");
    set(&mut s, "tr_lb", "0");
    let e = s
        .check("model", &Value::Text("paper".into()), None)
        .unwrap_err();
    assert_eq!(e.key, "model");
    assert!(e.message.starts_with("tr_lb: "), "{}", e.message);
    // A shorter car in the extended model: x_g = 42.5 ft no longer fits (the paper model ignores it).
    let e = s
        .check("length_ft", &Value::Number(40.0), None)
        .unwrap_err();
    assert!(e.message.starts_with("transformer_x_ft: "), "{}", e.message);
    assert!(e.message.contains("0 ≤ value ≤ 40"), "{}", e.message);
    // A link with both reads them in an order where each passes.
    let d = decode(
        "model=extended&tr_lb=0&transformer_x_ft=30&length_ft=40",
        None,
    );
    assert_eq!(d.problems, Vec::<String>::new());
    assert_eq!(
        (d.state.tr_lb, d.state.length_ft, d.state.transformer_x_ft),
        (0.0, 40.0, 30.0)
    );
    let d = decode("nb=11&model=car", None);
    assert_eq!(d.problems.len(), 2, "{:?}", d.problems);
    assert!(
        d.problems[0].starts_with("model=car ignored: model must be one of"),
        "{:?}",
        d.problems
    );
    assert!(
        d.problems[1].starts_with("nb=11 ignored: nb: "),
        "{:?}",
        d.problems
    );
}

#[test]
fn a_preset_or_vehicle_sets_the_state_of_its_car() {
    for (name, car) in ExtendedCar::presets(125.0) {
        let mut s = PageState::default();
        s.apply_extended(&car);
        assert_eq!(s.model, ModelChoice::Extended, "{name}");
        let back = s.extended_car();
        // The measured free-free bending frequency is the page's fb_ff (the Manchester
        // coach's 9.5 Hz) and f_B the car's own; every value is the car's to the link's 10
        // significant digits.
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs();
        assert!(
            close(back.free_free_bending_hz(), car.free_free_bending_hz()),
            "{name}"
        );
        assert_eq!(back.fb_free_free_hz, car.fb_free_free_hz, "{name}");
        assert_eq!(
            s.fb_ff,
            if name == "manchester1" { 9.5 } else { 0.0 },
            "{name}"
        );
        assert_eq!(back.speed_mph, car.speed_mph, "{name}");
        for p in Parameter::ALL {
            assert!(close(p.get(&back.car), p.get(&car.car)), "{name} {p:?}");
        }
        for p in ExtParameter::ALL {
            assert!(close(p.get(&back), p.get(&car)), "{name} {p:?}");
        }
        back.validate().unwrap();
        if name == "paper_pitch_delay" {
            // The default extended car: nothing to write but the model.
            assert_eq!(encode(&s), "speed=125&model=extended", "{name}");
        }
        // Every value passes the page's own checks, and the link carries it.
        for (key, value) in PageState::extended_patch(&car) {
            s.check(key, &value, None)
                .unwrap_or_else(|e| panic!("{name} {key}: {e}"));
        }
        // The link carries 10 significant digits: it reads back to the same link.
        let d = decode(&encode(&s), None);
        assert_eq!(d.problems, Vec::<String>::new(), "{name}");
        assert_eq!(encode(&d.state), encode(&s), "{name}");
    }
}

// --- plausibility: accepted but flagged (issue 12) ------------------------------------------------

/// The paper's car, and every preset of the extended car, are realistic: nothing is flagged.
#[test]
fn the_papers_car_and_the_presets_are_plausible() {
    let d = PageState::default();
    assert_eq!(d.implausible(), Vec::<(&str, &str)>::new());
    for (name, car) in railcar::extended::ExtendedCar::presets(d.speed) {
        let mut s = d.clone();
        for (key, value) in PageState::extended_patch(&car) {
            s.assign(key, value).unwrap();
        }
        assert_eq!(s.implausible(), Vec::<(&str, &str)>::new(), "preset {name}");
    }
    // The paper's own optima (Table I runs from 0.047 to 0.51) are inside the damping range.
    for ns in [0.047, 0.114, 0.35, 0.51] {
        let mut s = d.clone();
        set(&mut s, "ns", &ns.to_string());
        assert!(s.implausible().is_empty(), "n_s = {ns}");
    }
}

/// The issue's examples: each accepted by the core's checks, each flagged with its reason.
#[test]
fn the_issues_implausible_values_are_accepted_and_flagged() {
    let flagged = |pairs: &[(&str, &str)]| {
        let mut s = PageState::default();
        for (k, v) in pairs {
            set(&mut s, k, v); // accepted: set() panics on a refusal
        }
        s.implausible()
    };
    let fg = flagged(&[("fg", "99")]);
    assert_eq!(fg.len(), 1);
    assert_eq!(fg[0].0, "fg");
    assert!(fg[0].1.contains("tuned near f_B"), "{fg:?}");
    let ns = flagged(&[("ns", "5")]);
    assert_eq!(ns, vec![("ns", ns[0].1)]);
    assert!(ns[0].1.starts_with("more than critical damping"), "{ns:?}");
    // A 10 lb car carrying a 13,000 lb transformer: the car, and the ratio W_g/W.
    let light = flagged(&[("car_lb", "10")]);
    let keys: Vec<&str> = light.iter().map(|f| f.0).collect();
    assert_eq!(keys, ["car_lb", "tr_lb"]);
    assert!(light[1]
        .1
        .starts_with("a transformer heavier than a fifth of the car"));
    // Just inside and just outside one range's ends (ends included).
    assert!(flagged(&[("fs", "4")]).is_empty());
    assert_eq!(flagged(&[("fs", "4.01")])[0].0, "fs");
    assert_eq!(
        flagged(&[("fs", "0.49")])[0].1,
        railcar::state::PLAUSIBLE[4].below
    );
    // x_t / L: the ratio, not the value (12.5 ft of an 85 ft car is fine, 2 ft is not).
    assert_eq!(flagged(&[("truck_ft", "2")])[0].0, "truck_ft");
}

/// Each realistic range lies inside what the core accepts, names a key of the state, and has
/// a reason for each end it can be left by.
#[test]
fn the_plausible_table_lies_inside_the_allowed_ranges() {
    let sch = schema();
    assert_eq!(sch.plausible, railcar::state::PLAUSIBLE.to_vec());
    for p in railcar::state::PLAUSIBLE {
        let key = sch
            .keys
            .iter()
            .find(|k| k.key == p.key)
            .expect("a key of the state");
        assert!(p.lo < p.hi, "{}", p.key);
        match p.per {
            Some(per) => assert!(LINK_KEYS.contains(&per), "{}", p.key),
            None => {
                if let Some(r) = key.range {
                    assert!(
                        r.min <= p.lo && p.hi <= r.max,
                        "{}: {}–{} outside {r:?}",
                        p.key,
                        p.lo,
                        p.hi
                    );
                }
            }
        }
        // A lower end above what the core allows can be left: it needs its reason.
        let lowest_allowed = key.range.map_or(0.0, |r| r.min);
        if p.lo > lowest_allowed {
            assert!(!p.below.is_empty(), "{}: no reason below {}", p.key, p.lo);
        }
        assert!(!p.above.is_empty(), "{}", p.key);
    }
}

// --- the measured free-free bending frequency (issue 11) ----------------------------------------

#[test]
fn the_measured_free_free_bending_frequency_round_trips_and_is_the_cars() {
    let ratio = railcar::extended::free_free_bending_ratio();
    let mut s = PageState::default();
    // None by default: the bending stiffness is the paper's, 1.034 f_B free-free.
    assert_eq!(s.fb_ff, 0.0);
    assert_eq!(s.extended_car().fb_free_free_hz, None);
    assert!((s.extended_car().free_free_bending_hz() - 5.0 * ratio).abs() < 1e-12);
    set(&mut s, "fb_ff", "6.5");
    let link = encode(&s);
    assert_eq!(link, "fb_ff=6.5");
    let d = decode(&format!("#{link}"), None);
    assert_eq!((&d.state, &d.problems), (&s, &vec![]));
    let e = s.extended_car();
    assert_eq!(e.fb_free_free_hz, Some(6.5));
    // It replaces the paper's f_B: the same stiffness as f_B = 6.5 / 1.034 (= 6.2845 Hz).
    assert!((e.paper_fb_hz() - 6.5 / ratio).abs() < 1e-12);
    assert!(
        (e.paper_fb_hz() - 6.2845).abs() < 1e-4,
        "{}",
        e.paper_fb_hz()
    );
    // An empty value (a cleared field, or `fb_ff=` in a link) is none, as is 0.
    set(&mut s, "fb_ff", "");
    assert_eq!((s.fb_ff, encode(&s).as_str()), (0.0, ""));
    let d = decode("fb_ff=&model=extended", None);
    assert_eq!((d.state.fb_ff, d.problems.len()), (0.0, 0));
    set(&mut s, "fb_ff", "0");
    assert_eq!(s.extended_car().fb_free_free_hz, None);
    // The vehicle file's measured value is the page's key, both ways.
    let mut m = PageState::default();
    m.apply_extended(&ExtendedCar::manchester_benchmark_1(110.0));
    assert_eq!(m.fb_ff, 9.5);
    assert!(encode(&m).contains("&fb_ff=9.5"), "{}", encode(&m));
    assert_eq!(m.extended_car().fb_free_free_hz, Some(9.5));
}

#[test]
fn a_bad_measured_free_free_bending_frequency_is_refused_with_its_range() {
    for raw in ["-1", "1001", "abc", "Infinity"] {
        let e = refused("fb_ff", raw);
        assert!(
            e.starts_with("fb_ff: ")
                && (e.contains("0 < value ≤ 1000 Hz") || e.contains("not a number")),
            "{raw}: {e}"
        );
    }
    assert_eq!(
        refused("fb_ff", "-1"),
        "fb_ff: the measured free-free bending frequency must be empty or 0 (none: 1.034 f_B) \
         or 0 < value ≤ 1000 Hz, got -1"
    );
    let d = decode("fb_ff=-2&fp=7", None);
    assert_eq!(d.problems.len(), 1, "{:?}", d.problems);
    assert!(
        d.problems[0].starts_with("fb_ff=-2 ignored: fb_ff: "),
        "{:?}",
        d.problems
    );
    assert_eq!((d.state.fb_ff, d.state.fp), (0.0, 7.0));
    // Its range crosses to the page in the schema, with its label and field.
    let k = schema()
        .keys
        .into_iter()
        .find(|k| k.key == "fb_ff")
        .unwrap();
    let r = k.range.unwrap();
    assert_eq!(
        (r.min, r.min_inclusive, r.max, r.max_inclusive),
        (0.0, true, 1000.0, true)
    );
    assert_eq!(k.field, Some("fb_free_free_hz"));
    assert!(k.label.unwrap().contains("replaces f_B’s 1.034 f_B"));
    assert_eq!(schema().blank_is_none, ["fb_ff", "ride_s", "ride_dt"]);
}

// --- the design search of the extended car (issue 11) ---------------------------------------------

/// The page's design search with the model extended runs on the state's extended car: the
/// joint optimum of the centre's rms on FRA class 4 at 110 mph for the default extended car
/// (the preset paper_pitch) is exactly the one of `railcar --model extended --preset paper_pitch
/// optimise --input random --track fra4 --speed 110 --criterion rms --location centre --joint`
/// (the same core call), and the one docs/results.md tabulates: f_g 5.045 Hz, n_g 0.088,
/// n_s 0.152, 0.0566 g; the paper model's differs (4.801, 0.130, 0.190).
#[test]
fn the_extended_models_design_search_is_the_clis() {
    use railcar::{joint_optimise_on, CarModel};
    let mut s = PageState::default();
    for (k, v) in [
        ("model", "extended"),
        ("input", "random"),
        ("track", "fra4"),
        ("crit", "rms"),
        ("loc", "centre"),
    ] {
        set(&mut s, k, v);
    }
    let r = s.request(None).unwrap();
    let model = s.design_model();
    assert_eq!(model.name(), "extended");
    let page = joint_optimise_on(
        &model,
        &r.objective,
        &r.car,
        &r.free,
        &r.bounds,
        &mut |_| {},
    )
    .unwrap();
    // The CLI's path: the preset at --speed 110, the objective of its flags.
    let cli_model = CarModel::Extended(ExtendedCar::paper_with_pitch_and_delay(110.0));
    let track = RandomInput::Track(TrackInput {
        spectrum: TrackSpectrum::Fra { class: 4 },
        speed_mph: 110.0,
    });
    let objective = Objective::paper(Input::Random(track), Criterion::Rms, Location::Centre);
    let cli = joint_optimise_on(
        &cli_model,
        &objective,
        &CarParameters::PAPER,
        &[Parameter::Fg, Parameter::Ng, Parameter::Ns],
        &Bounds::PAPER,
        &mut |_| {},
    )
    .unwrap();
    assert_eq!(page.optimum, cli.optimum);
    assert_eq!(page.value, cli.value);
    let o = page.optimum;
    let v = page.value.unwrap();
    assert!((o.fg_hz - 5.045).abs() < 5e-4, "{o:?}");
    assert!((o.ng - 0.088).abs() < 5e-4, "{o:?}");
    assert!((o.ns - 0.152).abs() < 5e-4, "{o:?}");
    assert!((v - 0.0566).abs() < 5e-5, "{v}");
    // The paper's model of the same state: another optimum.
    set(&mut s, "model", "paper");
    let r = s.request(None).unwrap();
    let paper = joint_optimise_on(
        &s.design_model(),
        &r.objective,
        &r.car,
        &r.free,
        &r.bounds,
        &mut |_| {},
    )
    .unwrap();
    assert!(
        (paper.optimum.fg_hz - 4.801).abs() < 5e-4,
        "{:?}",
        paper.optimum
    );
    assert!(
        (paper.optimum.ns - 0.190).abs() < 5e-4,
        "{:?}",
        paper.optimum
    );
}

#[test]
fn the_extended_models_request_is_checked_in_its_model() {
    use railcar::validate_request_on;
    let mut s = PageState::default();
    set(&mut s, "model", "extended");
    // No transformer is a valid extended car (the paper's model refuses it) …
    set(&mut s, "tr_lb", "0");
    let r = s.request(None).unwrap();
    validate_request_on(&s.design_model(), &r.objective, &r.car, &r.free, &r.bounds).unwrap();
    assert!(railcar::validate_request(&r.objective, &r.car, &r.free, &r.bounds).is_err());
    // … and its transformer is not a seat.
    set(&mut s, "tr_lb", "13000");
    set(&mut s, "loc", "transformer");
    let r = s.request(None).unwrap();
    let e = validate_request_on(&s.design_model(), &r.objective, &r.car, &r.free, &r.bounds)
        .unwrap_err();
    assert_eq!(e.field, "location");
    assert!(
        e.message.contains("not a seat of the extended car"),
        "{}",
        e.message
    );
}

/// The walkthrough's step and presentation mode (issue 12): a whole step 0…7 and on/off, in the
/// link after every other key, refused by name with the range otherwise.
#[test]
fn walkthrough_and_presentation_keys_round_trip_and_refuse_bad_values() {
    let d = PageState::default();
    assert_eq!((d.walk, d.present.as_str()), (0.0, "off"));
    assert_eq!(schema().walk_steps, railcar::state::WALK_STEPS);
    assert_eq!(railcar::state::WALK_STEPS, 7);
    let walk = schema().keys.into_iter().find(|k| k.key == "walk").unwrap();
    let r = walk.range.unwrap();
    assert_eq!((walk.kind, r.min, r.max), (KeyKind::Number, 0.0, 7.0));
    let present = schema()
        .keys
        .into_iter()
        .find(|k| k.key == "present")
        .unwrap();
    assert_eq!(
        (present.kind, present.choices),
        (KeyKind::Choice, vec!["off", "on"])
    );
    for step in 1..=7 {
        let link = format!("fg=4.3&view=6&walk={step}&present=on");
        let dec = decode(&link, None);
        assert_eq!(dec.problems, Vec::<String>::new(), "{link}");
        assert_eq!(
            (dec.state.walk, dec.state.present.as_str()),
            (f64::from(step), "on")
        );
        assert_eq!((dec.state.fg, dec.state.view.as_str()), (4.3, "6"));
        assert_eq!(encode(&dec.state), link);
    }
    for raw in ["8", "-1", "2.5", "1e3"] {
        assert_eq!(
            refused("walk", raw),
            format!(
                "walk: the walkthrough's step must be a whole number from 0 (closed) to 7, got {}",
                js_number_string(js_number(raw))
            ),
            "{raw}"
        );
    }
    assert_eq!(refused("present", "yes"), "present must be one of off, on");
    let dec = decode("walk=9&present=1&ns=0.1", None);
    assert_eq!((dec.state.walk, dec.state.ns), (0.0, 0.1));
    assert_eq!(dec.problems.len(), 2, "{:?}", dec.problems);
}

/// The ride's keys (issue 13): the source, the seed, the defect's kind, length (ft) and depth
/// (in), the duration and the step (0 or empty: the core's defaults), after every other key;
/// each refused by name with the core's range, and the state's defect the core's.
#[test]
fn ride_keys_round_trip_and_refuse_bad_values_with_the_cores_ranges() {
    use railcar::simulation::{
        DefectKind, MAX_DEFECT_DEPTH_FT, MAX_DEFECT_LENGTH_FT, MAX_DT_S, MAX_DURATION_S, MIN_DT_S,
    };
    let d = PageState::default();
    assert_eq!(
        (
            d.ride.as_str(),
            d.ride_seed,
            d.defect.as_str(),
            d.ride_s,
            d.ride_dt
        ),
        ("", 1.0, "dip", 0.0, 0.0)
    );
    let keys = schema().keys;
    let key = |k: &str| keys.iter().find(|s| s.key == k).unwrap().clone();
    assert_eq!(key("ride").choices, vec!["", "track", "defect"]);
    assert_eq!(
        key("defect").choices,
        DefectKind::ALL.map(|k| k.key()).to_vec()
    );
    assert_eq!(key("defect_ft").range.unwrap().max, MAX_DEFECT_LENGTH_FT);
    assert_eq!(
        key("defect_in").range.unwrap().max,
        MAX_DEFECT_DEPTH_FT * 12.0
    );
    assert_eq!(key("ride_s").range.unwrap().max, MAX_DURATION_S);
    assert_eq!(key("ride_dt").range.unwrap().max, MAX_DT_S);
    assert_eq!(key("defect_in").quantity, Some("depth"));
    assert!(schema().blank_is_none.contains(&"ride_s"));
    assert_eq!(schema().m_per_in, railcar::M_PER_IN);
    // Round trips: a track ride with a seed, duration and step; a defect ride.
    for link in [
        "input=random&track=fra4&ride=track&ride_seed=42&ride_s=120&ride_dt=0.004",
        "ride=defect&defect=cosine&defect_ft=30&defect_in=-0.75",
        "ride=defect&defect=step&defect_ft=0&defect_in=1",
        "ride=track&ride_seed=9999999999",
    ] {
        let dec = decode(link, None);
        assert_eq!(dec.problems, Vec::<String>::new(), "{link}");
        assert_eq!(encode(&dec.state), link);
    }
    let dec = decode(
        "ride=defect&defect=cosine&defect_ft=30&defect_in=-0.75",
        None,
    );
    let defect = dec.state.defect();
    assert_eq!(defect.kind, DefectKind::Cosine);
    assert_eq!(defect.length_ft, 30.0);
    assert!((defect.depth_ft + 0.75 / 12.0).abs() < 1e-15);
    // An empty duration or step is the default (0), as an empty fb_ff is none.
    let mut s = PageState::default();
    set(&mut s, "ride_s", "");
    set(&mut s, "ride_dt", " ");
    assert_eq!((s.ride_s, s.ride_dt), (0.0, 0.0));
    // Refusals: the key, the range, the unit.
    assert_eq!(
        refused("ride", "fast"),
        "ride must be track or defect (or empty: none)"
    );
    assert_eq!(
        refused("defect", "pothole"),
        "defect must be one of dip, cosine, step"
    );
    for raw in ["-1", "1e20"] {
        assert_eq!(
            refused("ride_seed", raw),
            format!(
                "ride_seed: seed must be a number with 0 ≤ value ≤ 9999999999, got {}",
                js_number(raw)
            ),
            "{raw}"
        );
    }
    assert_eq!(
        refused("ride_seed", "2.5"),
        "ride_seed: seed must be a whole number, got 2.5"
    );
    assert_eq!(
        refused("defect_ft", "0"),
        "defect_ft: defect length (ft) must be a number with 0 < value ≤ 1000, got 0"
    );
    assert_eq!(
        refused("defect_ft", "2000"),
        "defect_ft: defect length (ft) must be a number with 0 < value ≤ 1000, got 2000"
    );
    assert_eq!(
        refused("defect_in", "-30"),
        "defect_in: defect depth (in; negative: a bump) must be a number with -24 ≤ value ≤ 24, got -30"
    );
    assert_eq!(
        refused("ride_s", "5000"),
        "ride_s: ride duration (s; 0: the default) must be a number with 0 < value ≤ 3600, got 5000"
    );
    assert_eq!(
        refused("ride_dt", "1"),
        format!(
            "ride_dt: time step (s; 0: the default) must be a number with {MIN_DT_S} ≤ value ≤ {MAX_DT_S}, got 1"
        )
    );
    assert_eq!(refused("ride_dt", "x"), "ride_dt: not a number");
    // A step may be sharp (length 0); the other kinds may not.
    let mut s = PageState::default();
    set(&mut s, "defect", "step");
    set(&mut s, "defect_ft", "0");
    // A bad value in a link is listed and the rest kept.
    let dec = decode("ride=track&ride_seed=-3&ns=0.1", None);
    assert_eq!(
        (dec.state.ride.as_str(), dec.state.ride_seed, dec.state.ns),
        ("track", 1.0, 0.1)
    );
    assert_eq!(dec.problems.len(), 1, "{:?}", dec.problems);
}
// --- compare (issue 12): pinned designs and fixed axes in the link ----------------------------

/// The link's form of a pin: name, then the nine parameters in Parameter::ALL's order.
fn pin_text(name: &str, p: &CarParameters) -> String {
    let mut t = name.to_string();
    for q in Parameter::ALL {
        t.push('~');
        t.push_str(&js_number_string(q.get(p)));
    }
    t
}

#[test]
fn pins_round_trip_through_the_link_with_their_names_and_cars() {
    let a = CarParameters {
        fg_hz: 4.2,
        ns: 0.12,
        ..CarParameters::PAPER
    };
    let b = CarParameters {
        car_weight_lb: 120000.0,
        ng: 0.25,
        ..CarParameters::PAPER
    };
    let text = format!("{}|{}", pin_text("softer", &a), pin_text("light car", &b));
    let mut s = PageState::default();
    set(&mut s, "pins", &text);
    let pins = parse_pins(&s.pins).unwrap();
    assert_eq!(pins.len(), 2);
    assert_eq!((pins[0].name.as_str(), pins[0].params), ("softer", a));
    assert_eq!((pins[1].name.as_str(), pins[1].params), ("light car", b));
    // Through the link and back: the same pins (the text is form-encoded in the hash).
    let hash = encode(&s);
    assert!(hash.starts_with("pins="), "{hash}");
    let dec = decode(&hash, None);
    assert_eq!(dec.problems, Vec::<String>::new());
    assert_eq!(parse_pins(&dec.state.pins).unwrap(), pins);
    assert_eq!(dec.state, s);
    // pins_text writes what parse_pins reads.
    assert_eq!(parse_pins(&pins_text(&pins)).unwrap(), pins);
    assert_eq!(schema().max_pins, 3);
    let k = schema().keys.into_iter().find(|k| k.key == "pins").unwrap();
    assert_eq!(k.kind, KeyKind::Text);
}

#[test]
fn a_pin_name_is_sanitised_text_that_never_breaks_the_link() {
    let evil = "<img src=x onerror=alert(1)> \"quoted\" 'single' & co";
    let p = CarParameters::PAPER;
    let mut s = PageState::default();
    set(&mut s, "pins", &pin_text(evil, &p));
    let pins = parse_pins(&s.pins).unwrap();
    // Markup characters stay as text (the page shows names as text, exports escape them)...
    assert_eq!(pins[0].name, "<img src=x onerror=alert(1)> \"quoted\" 's");
    assert_eq!(pins[0].name.chars().count(), MAX_PIN_NAME_CHARS);
    // ...and the escaped form carries none of them.
    let escaped = railcar::figures::xml_escape(&pins[0].name);
    assert!(!escaped.contains(['<', '>', '"', '\'']), "{escaped}");
    assert_eq!(
        escaped,
        "&lt;img src=x onerror=alert(1)&gt; &quot;quoted&quot; &#39;s"
    );
    // Control characters, direction overrides and the separators go; white space runs are one.
    assert_eq!(
        sanitise_pin_name("a\u{0}b\u{202E}c~d|e\n\t  f  ", "x"),
        "abc-d-e f"
    );
    assert_eq!(sanitise_pin_name(" \u{7} ", "design 2"), "design 2");
    // A name with separators cannot smuggle a fourth design or a parameter in.
    let names = [pin_text("a", &p), pin_text("b", &p)].join("|");
    let pins = parse_pins(&names).unwrap();
    let mut renamed = pins.clone();
    renamed[0].name = "x|y~1~2".into();
    let back = parse_pins(&pins_text(&renamed)).unwrap();
    assert_eq!(back.len(), 2);
    assert_eq!(back[0].name, "x-y-1-2");
    assert_eq!(back[0].params, p);
}

#[test]
fn bad_pins_are_refused_by_design_with_the_reason() {
    let p = CarParameters::PAPER;
    let four = vec![pin_text("a", &p); 4].join("|");
    assert_eq!(
        refused("pins", &four),
        "pins: at most 3 pinned designs, got 4"
    );
    let short = "a~1~2";
    assert_eq!(
        refused("pins", short),
        "pins: design 1 (“a”): a name and the car’s 9 parameters expected (and 10 more for the extended car)"
    );
    let nan = pin_text("b", &p).replace("~4.65~", "~x~");
    assert_eq!(
        refused("pins", &nan),
        "pins: design 1 (“b”): fg: not a number"
    );
    let bad = CarParameters { ns: -0.1, ..p };
    let msg = refused(
        "pins",
        &format!("{}|{}", pin_text("ok", &p), pin_text("neg", &bad)),
    );
    assert!(msg.starts_with("pins: design 2 (“neg”): "), "{msg}");
    assert_eq!(
        msg,
        format!("pins: design 2 (“neg”): {}", bad.validate().unwrap_err())
    );
    let long = "a".repeat(MAX_COMPARE_TEXT_CHARS + 1);
    assert_eq!(
        refused("pins", &long),
        format!("pins: at most {MAX_COMPARE_TEXT_CHARS} characters, got 1001")
    );
    // The on-demand module's reading of a state (the page's module checks only the length):
    // what does not read is none of it, and a line as a link's problems are written.
    let s = PageState {
        pins: short.into(),
        yaxes: "4:0:30".into(),
        ..PageState::default()
    };
    let (pins, axes, problems) = read_compare(&s);
    assert!(pins.is_empty());
    assert_eq!((axes.len(), axes[0].hi), (1, 30.0));
    assert_eq!(
        problems,
        ["pins=a~1~2 ignored: pins: design 1 (“a”): a name and the car’s 9 parameters expected (and 10 more for the extended car)"]
    );
    // A refused link value leaves the rest applied.
    let dec = decode(&format!("ns=0.1&pins={short}"), None);
    assert_eq!((dec.state.ns, dec.state.pins.as_str()), (0.1, ""));
    assert_eq!(dec.problems.len(), 1, "{:?}", dec.problems);
}

#[test]
fn an_extended_cars_pin_keeps_its_model_extensions_and_delay_through_the_link() {
    // The state's design with the extended model, pitch radius, bogies and the delay on.
    let mut s = state_with(&[
        ("model", "extended"),
        ("delay", "on"),
        ("speed", "90"),
        ("pitch_radius_ft", "20"),
        ("bogie_lb", "9000"),
        ("axle_spacing_ft", "8.5"),
        ("fb_ff", "6.2"),
        ("ns", "0.12"),
    ]);
    let pin = Pin::of_state(&s, "bogies <b>");
    let e = pin.extended.expect("an extended pin");
    assert_eq!(e.delay, DelayChoice::On);
    assert_eq!(pin.params, s.car());
    // Its extended car is the state's, the delay at the speed it is drawn at (the page's).
    assert_eq!(pin.extended_car(90.0), Some(s.extended_car()));
    assert_eq!(pin.extended_car(60.0).unwrap().speed_mph, Some(60.0));
    // The link: the paper's nine, then r, n_B, x_g, W_t, r_t, 2a, f_p, n_p, the delay, fb_ff.
    let text = pins_text(std::slice::from_ref(&pin));
    let fields: Vec<&str> = text.split('~').collect();
    assert_eq!(fields.len(), 20, "{text}");
    assert_eq!(fields[0], "bogies <b>");
    assert_eq!(fields[9], "0.12");
    assert_eq!((fields[10], fields[13], fields[15]), ("20", "9000", "8.5"));
    assert_eq!(&fields[18..], ["on", "6.2"]);
    // Read back: the numbers as the link writes them (10 significant digits), then stable.
    let read = parse_pins(&text).unwrap();
    let back = read[0].extended.unwrap().car;
    assert_eq!((read[0].params, back.pitch_radius_ft), (pin.params, 20.0));
    assert!((back.bogie_radius_ft - e.car.bogie_radius_ft).abs() <= 1e-9 * e.car.bogie_radius_ft);
    assert_eq!(pins_text(&read), text);
    let pin = read[0].clone();
    // Through a share link and back, beside a pin of the paper's model.
    let paper = Pin::of_state(&PageState::default(), "paper");
    assert_eq!(paper.extended, None);
    let both = pins_text(&[paper.clone(), pin.clone()]);
    let mut t = PageState::default();
    set(&mut t, "pins", &both);
    let dec = decode(&encode(&t), None);
    assert_eq!(dec.problems, Vec::<String>::new());
    assert_eq!(parse_pins(&dec.state.pins).unwrap(), vec![paper, pin]);
    // The delay off: no speed whatever the page's.
    set(&mut s, "delay", "off");
    assert_eq!(
        Pin::of_state(&s, "x").extended_car(90.0).unwrap().speed_mph,
        None
    );
    // Refused by name: a delay that is not on or off, a bad fb_ff, an extension out of range.
    let bad_delay = text.replace("~on~", "~maybe~");
    assert_eq!(
        refused("pins", &bad_delay),
        "pins: design 1 (“bogies <b>”): delay: on or off expected"
    );
    let bad_ff = text.replace("~on~6.2", "~on~-3");
    assert!(
        refused("pins", &bad_ff).starts_with("pins: design 1 (“bogies <b>”): fb_ff: "),
        "{}",
        refused("pins", &bad_ff)
    );
    let bad_bogie = text.replace("~9000~", "~-5~");
    let msg = refused("pins", &bad_bogie);
    assert!(msg.starts_with("pins: design 1 (“bogies <b>”): "), "{msg}");
    assert!(msg.contains("bogie"), "{msg}");
}

#[test]
fn fixed_axes_round_trip_and_refuse_bad_ranges() {
    let mut s = PageState::default();
    set(&mut s, "yaxes", "4:0:37.5,9:0:62.25,7:1e-9:0.01");
    let axes = parse_yaxes(&s.yaxes).unwrap();
    assert_eq!(
        axes.iter()
            .map(|a| (a.figure.as_str(), a.lo, a.hi))
            .collect::<Vec<_>>(),
        [("4", 0.0, 37.5), ("9", 0.0, 62.25), ("7", 1e-9, 0.01)]
    );
    let dec = decode(&encode(&s), None);
    assert_eq!(dec.problems, Vec::<String>::new());
    assert_eq!(dec.state.yaxes, s.yaxes);
    assert_eq!(yaxes_text(&axes), "4:0:37.5,9:0:62.25,7:1e-9:0.01");
    assert_eq!(
        refused("yaxes", "4:5:5"),
        "yaxes: figure 4: a range lo < hi of finite numbers expected"
    );
    assert_eq!(
        refused("yaxes", "4:0:1,4:0:2"),
        "yaxes: figure 4 given twice"
    );
    assert_eq!(
        refused("yaxes", "4:0"),
        "yaxes: “4:0”: figure:lo:hi expected"
    );
    // The extended car's figures too: its filters and modes (issue 12's fixed axes on every
    // figure); the Pareto front (its axes are the front's own) and an unknown id are refused.
    let both = "modes:-1.5:16.5,filters:0:1.05";
    assert_eq!(yaxes_text(&parse_yaxes(both).unwrap()), both);
    assert_eq!(
        decode(&format!("yaxes={both}"), None).problems,
        Vec::<String>::new()
    );
    for bad in ["front", "fig4"] {
        assert!(
            refused("yaxes", &format!("{bad}:0:1")).starts_with(&format!(
                "yaxes: “{bad}” is not a figure (3, filters, modes, 4,"
            )),
            "{bad}"
        );
    }
}

#[test]
fn export_notes_carry_the_parameters_input_pins_and_link() {
    let mut s = PageState::default();
    set(&mut s, "ns", "0.1");
    set(&mut s, "input", "random");
    set(&mut s, "track", "fra4");
    set(&mut s, "speed", "90");
    set(&mut s, "pins", &pin_text("<b>", &CarParameters::PAPER));
    let notes = export_notes(&s);
    let all = notes.join("\n");
    assert!(notes[0].contains("the paper’s 3-DOF car"), "{all}");
    assert!(
        notes[1].contains("f_g = 4.65 Hz, n_g = 0.18, n_s = 0.1"),
        "{all}"
    );
    assert!(
        notes[1].starts_with("Car: W = 153600 lb, W_g = 13000 lb, L = 85 ft"),
        "{all}"
    );
    assert!(
        notes[2].starts_with("Input: random") && notes[2].contains("fra4 at 90 mph"),
        "{all}"
    );
    assert!(
        all.contains("Pinned designs: <b> (f_g = 4.65 Hz, n_g = 0.18, n_s = 0.085)"),
        "{all}"
    );
    let link = notes.last().unwrap();
    assert_eq!(link, &format!("Share link: #{}", encode(&s)));
    assert!(!export_notes(&PageState::default())
        .join("\n")
        .contains("Pinned"));
}
