//! Property tests of the value parsers and of clap's parse, in process (a spawn per case would be
//! too slow): random and hostile input never panics, every refusal is one short line naming its
//! flag, and what is accepted is what was written. Run with `cargo test --bin railcar`.

use super::args::Cli;
use super::commands::run;
use super::error::CliError;
use super::parse::*;
use clap::Parser;
use proptest::prelude::*;
use railcar::{Location, Parameter};

/// Pieces of hostile input: separators, number edge cases, markup, odd unicode.
const PIECES: &[&str] = &[
    "",
    ",",
    ":",
    ",,",
    "::",
    " ",
    "\t",
    "\n",
    "\r\n",
    "0",
    "-0",
    "0.5",
    "1",
    "42.5",
    "85",
    "200",
    "1e400",
    "-1e400",
    "1e-400",
    "1e308",
    "NaN",
    "nan",
    "inf",
    "-inf",
    "infinity",
    "+1",
    "1_0",
    "0x10",
    "1,5",
    "fg",
    "ng",
    "ns",
    "fra",
    "fra4",
    "fra٣",
    "erri_low",
    "power_law",
    "measured",
    "<svg onload=alert(1)>",
    "\"",
    "'",
    "\\",
    "%s",
    "{}",
    "\u{202e}",
    "\u{0}",
    "١",
    "１",
    "é",
    "😀",
    "--band",
    "-",
    "--",
];

/// A hostile string: arbitrary unicode, or a run of [`PIECES`].
fn hostile() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<String>(),
        "\\PC{0,60}",
        prop::collection::vec(prop::sample::select(PIECES), 0..12).prop_map(|v| v.concat()),
    ]
}

/// A number's text: any f64 (NaN, infinities, subnormals, huge) or a hostile string.
fn number_text() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<f64>().prop_map(|x| x.to_string()),
        (-1e3f64..1e3).prop_map(|x| x.to_string()),
        prop::sample::select(PIECES).prop_map(str::to_string),
    ]
}

/// A refusal: one line, not too long, naming `flag`.
fn assert_refusal(e: &CliError, flag: &str) {
    let text = e.to_string();
    assert!(text.contains(flag), "{flag} not named in {text:?}");
    assert!(!text.contains('\n') && !text.contains('\r'), "{text:?}");
    assert!(
        text.chars().count() < 1000,
        "{} chars",
        text.chars().count()
    );
    assert!(!e.detail().is_empty());
    assert!(e.line().starts_with("error: "));
}

proptest! {
    #[test]
    fn band_parser_accepts_only_bands_the_core_accepts(s in hostile()) {
        match parse_band(&s) {
            Ok(b) => prop_assert!(b.lo_hz >= 0.0 && b.lo_hz < b.hi_hz && b.hi_hz <= 200.0),
            Err(e) => assert_refusal(&e, "--band"),
        }
    }

    #[test]
    fn band_of_two_numbers_is_refused_exactly_outside_0_le_lo_lt_hi_le_200(
        lo in number_text(), hi in number_text()
    ) {
        let (a, b) = (lo.trim().parse::<f64>(), hi.trim().parse::<f64>());
        match (parse_band(&format!("{lo},{hi}")), a, b) {
            (Ok(band), Ok(a), Ok(b)) => {
                prop_assert_eq!((band.lo_hz, band.hi_hz), (a, b));
                prop_assert!((0.0..b).contains(&a) && b <= 200.0);
            }
            (Err(e), Ok(a), Ok(b)) => {
                prop_assert!(!((0.0..b).contains(&a) && b <= 200.0), "{a},{b} refused");
                assert_refusal(&e, "--band");
                prop_assert!(e.to_string().contains("band"));
            }
            (Err(e), _, _) => {
                assert_refusal(&e, "--band");
                prop_assert!(e.to_string().contains("is not a number"), "{}", e);
            }
            (Ok(band), _, _) => prop_assert!(false, "{lo:?},{hi:?} accepted as {band:?}"),
        }
    }

    #[test]
    fn fit_band_parser_never_panics_and_round_trips_numbers(
        s in hostile(), lo in any::<f64>(), hi in any::<f64>()
    ) {
        if let Err(e) = parse_fit_band(&s) {
            assert_refusal(&e, "--fit-band");
        }
        let got = parse_fit_band(&format!("{lo},{hi}")).unwrap();
        prop_assert!(got[0].to_bits() == lo.to_bits() || (lo.is_nan() && got[0].is_nan()));
        prop_assert!(got[1].to_bits() == hi.to_bits() || (hi.is_nan() && got[1].is_nan()));
    }

    #[test]
    fn seat_parsers_never_panic_and_name_their_flag(s in hostile(), l in 1.0f64..1000.0) {
        for axis in [SeatAxis::Feet, SeatAxis::FractionOfLength] {
            match parse_seats(&s, axis, l) {
                Ok(seats) => {
                    prop_assert!(!seats.is_empty());
                    for seat in seats {
                        let Location::Point(x) = seat.location else { panic!("{seat:?}") };
                        if axis == SeatAxis::FractionOfLength {
                            prop_assert!((0.0..=l).contains(&x), "{x} of {l}");
                        }
                    }
                }
                Err(e) => assert_refusal(&e, axis.flag()),
            }
        }
    }

    #[test]
    fn seats_in_x_over_l_are_the_same_seats_in_ft(
        seats in prop::collection::vec((0.0f64..=1.0, 0.0f64..1e6), 1..8),
        l in 1.0f64..1000.0,
    ) {
        let list = |f: &dyn Fn(f64) -> f64| {
            seats.iter().map(|(x, w)| format!("{}:{w}", f(*x))).collect::<Vec<_>>().join(",")
        };
        let xl = parse_seats(&list(&|x| x), SeatAxis::FractionOfLength, l).unwrap();
        let ft = parse_seats(&list(&|x| x * l), SeatAxis::Feet, l).unwrap();
        prop_assert_eq!(&xl, &ft);
        for (seat, (_, w)) in xl.iter().zip(&seats) {
            prop_assert_eq!(seat.weight, *w);
        }
    }

    #[test]
    fn x_over_l_outside_0_to_1_is_refused_with_the_range(x in number_text(), w in 0.0f64..10.0) {
        let v = x.trim().parse::<f64>();
        let r = parse_seats(&format!("{x}:{w}"), SeatAxis::FractionOfLength, 85.0);
        match (r, v) {
            (Ok(_), Ok(v)) => prop_assert!((0.0..=1.0).contains(&v)),
            (Err(e), Ok(v)) => {
                prop_assert!(!(0.0..=1.0).contains(&v) || x.contains(':') || x.contains(','));
                assert_refusal(&e, "--seats-xl");
            }
            (Err(e), Err(_)) => assert_refusal(&e, "--seats-xl"),
            (Ok(s), Err(_)) => prop_assert!(x.contains(','), "{x:?} accepted as {s:?}"),
        }
    }

    #[test]
    fn free_parameter_lists_hold_only_fg_ng_ns(s in hostile()) {
        for flag in ["--order", "--vary"] {
            match parse_free(flag, &s) {
                Ok(ps) => prop_assert!(ps.iter().all(|p| matches!(
                    p, Parameter::Fg | Parameter::Ng | Parameter::Ns
                ))),
                Err(e) => assert_refusal(&e, flag),
            }
        }
    }

    #[test]
    fn track_names_are_refused_naming_the_track(s in hostile()) {
        if let Err(e) = library_spectrum(&s, 1e-6, 2.0) {
            assert_refusal(&e, "track");
        }
    }

    #[test]
    fn figure_size_and_profile_checks_follow_their_ranges(
        w in any::<u32>(), h in any::<u32>(),
        points in any::<usize>(), spacing in any::<f64>(), longest in any::<f64>(),
    ) {
        let size_ok = (200..=4000).contains(&w) && (150..=4000).contains(&h);
        match check_figure_size(w, h) {
            Ok(()) => prop_assert!(size_ok),
            Err(e) => {
                prop_assert!(!size_ok);
                assert_refusal(&e, "--width");
            }
        }
        match check_generate(points, spacing, longest) {
            Ok(()) => prop_assert!(
                (64..=10_000_000).contains(&points) && spacing > 0.0 && spacing <= 100.0
                    && longest > 2.0 * spacing
            ),
            Err(e) => {
                assert_refusal(&e, "--points");
                assert_refusal(&e, "--spacing-ft");
            }
        }
    }

    /// clap's parse of hostile flag values, and the car's check in `tf`: never a panic, and a
    /// refusal is one line.
    #[test]
    fn hostile_command_lines_give_one_line_errors(
        flag in prop::sample::select(&[
            "--car-weight", "--transformer-weight", "--length", "--truck", "--fs", "--fb",
            "--fg", "--ng", "--ns",
        ][..]),
        value in prop_oneof![number_text(), hostile()],
        points in prop::sample::select(&["1", "2", "5", "0", "-1", "x", "99999999999999999999"][..]),
    ) {
        let args = ["railcar", flag, value.as_str(), "tf", "--points", points];
        match Cli::try_parse_from(args) {
            Ok(cli) => match run(&cli) {
                Ok(out) => prop_assert!(out.starts_with("f_hz,end,centre,transformer\n")),
                Err(e) => {
                    // "error: FIELD: …", the field a flag's name (car_lb, truck_ft, ng, points …).
                    let line = e.line();
                    let field = line.strip_prefix("error: ").and_then(|l| l.split_once(": "));
                    prop_assert!(!line.contains('\n'), "{line:?}");
                    prop_assert!(
                        field.is_some_and(|(f, _)| !f.is_empty()
                            && f.chars().all(|c| c.is_ascii_lowercase() || c == '_')),
                        "{line:?} names no field"
                    );
                }
            },
            Err(e) => {
                prop_assert!(e.use_stderr());
                let line = CliError::from(e).line();
                prop_assert!(line.starts_with("error: ") && !line.contains('\n'), "{line:?}");
            }
        }
    }
}

#[test]
fn refusals_keep_todays_messages() {
    let msg = |r: Result<Vec<railcar::Seat>, CliError>| r.unwrap_err().to_string();
    assert_eq!(
        msg(parse_seats("10", SeatAxis::Feet, 85.0)),
        "--seats: \"10\" is not x:weight"
    );
    assert_eq!(
        msg(parse_seats("10:x", SeatAxis::Feet, 85.0)),
        "--seats: \"x\" is not a number"
    );
    assert_eq!(
        msg(parse_seats("1.5:1", SeatAxis::FractionOfLength, 85.0)),
        "--seats-xl: \"1.5:1\": x/L must be 0 … 1 (0 the front end, 0.5 the centre, 1 the rear \
         end), got 1.5"
    );
    assert_eq!(
        parse_free("--order", "fg,xx").unwrap_err().to_string(),
        "--order: \"xx\" is not one of fg, ng, ns"
    );
    assert_eq!(
        parse_band("4").unwrap_err().detail(),
        "expected LO,HI in Hz"
    );
    // A long hostile value is echoed cut short.
    let long = "<svg>".repeat(100);
    let e = parse_free("--vary", &long).unwrap_err().to_string();
    assert!(e.len() < 80 && e.contains('…'), "{e}");
    assert_eq!(quote("a\nb"), "\"a\\nb\"");
}

#[test]
fn only_the_exact_measured_names_read_a_profile() {
    // `measuredX` was once taken for `measured` (a prefix match); it is refused as a track name.
    for name in ["measuredX", "measured_bogus", "measured_fit "] {
        let cli = Cli::try_parse_from(["railcar", "metrics", "--input", "random", "--track", name])
            .unwrap();
        let e = run(&cli).unwrap_err();
        assert!(
            matches!(&e, CliError::Input(i) if i.field == "track")
                && e.to_string().contains("is not one of"),
            "{e}"
        );
    }
    let cli = Cli::try_parse_from([
        "railcar", "metrics", "--input", "random", "--track", "measured",
    ])
    .unwrap();
    assert_eq!(
        run(&cli).unwrap_err(),
        CliError::NeedsProfile {
            track: "measured".into()
        }
    );
}
