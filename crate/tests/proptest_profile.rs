//! Property tests of the profile CSV reader ([`parse_profile_csv`]) with random and hostile
//! input: arbitrary bytes, huge numbers, NaN and infinity text, markup, mixed separators, quotes
//! and multi-byte text. The reader runs in wasm on files a user drops on the page, so it must
//! never panic, and every refusal must say where: an error belonging to a row names its 1-based
//! line (within the file), and only the whole-file refusals (size, no data, too few points) may
//! name none.
//!
//! Native only: proptest seeds its runner from the operating system's random source (rand's
//! `sys_rng`, getrandom), which on wasm32-unknown-unknown does not build without a
//! `getrandom_backend="wasm_js"` cfg in RUSTFLAGS, a flag the crate's wasm builds do not set; the
//! reader's fixed hostile cases run in wasm too, in tests/profile.rs.
#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use railcar::profile::{parse_profile_csv, ImportOptions, MIN_PROFILE_POINTS};
use railcar::ProfileError;

/// The refusals that belong to the whole file rather than to one of its lines.
const WHOLE_FILE: [&str; 4] = [
    "bytes, at most",
    "holds no data rows",
    "are needed",
    "could not be read as CSV",
];

/// Lines of a file as the reader counts them (a final line without a newline counts).
fn line_count(bytes: &[u8]) -> usize {
    bytes.iter().filter(|&&b| b == b'\n').count() + 1
}

/// Checks a refusal names a line of the file, or is one of the whole-file refusals.
fn check_refusal(e: &ProfileError, bytes: &[u8]) -> Result<(), TestCaseError> {
    prop_assert!(!e.message.is_empty(), "an empty message");
    match e.line {
        Some(line) => prop_assert!(
            (1..=line_count(bytes)).contains(&line),
            "line {line} outside the file's {} lines: {e}",
            line_count(bytes)
        ),
        None => prop_assert!(
            WHOLE_FILE.iter().any(|w| e.message.contains(w)),
            "a refusal naming no line: {e}"
        ),
    }
    Ok(())
}

/// A valid profile of `rows` rows, distance i ft and a small elevation, with `sep` between cells.
fn valid_rows(rows: usize, sep: &str) -> Vec<String> {
    (0..rows)
        .map(|i| format!("{i}{sep}{:.4}", (i as f64 * 0.37).sin()))
        .collect()
}

/// Cells a hostile or careless file may hold.
fn hostile_cell() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("NaN".to_owned()),
        Just("nan".to_owned()),
        Just("inf".to_owned()),
        Just("-Infinity".to_owned()),
        Just("1e400".to_owned()),
        Just("-1e309".to_owned()),
        Just("".to_owned()),
        Just("<script>alert(1)</script>".to_owned()),
        Just("<b>1</b>".to_owned()),
        Just("\"1,5\"".to_owned()),
        Just("1,5".to_owned()),
        Just("1;5".to_owned()),
        Just("1\t5".to_owned()),
        Just("0x10".to_owned()),
        Just("1_000".to_owned()),
        Just("١٢٣".to_owned()),
        Just("€".repeat(60)),
        Just("\"unclosed".to_owned()),
        any::<f64>().prop_map(|v| format!("{v:e}")),
        any::<f64>().prop_map(|v| format!("{v}")),
        any::<i128>().prop_map(|v| format!("{v}")),
        "[ -~]{0,50}",
        "\\PC{0,20}",
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_bytes_never_panic_and_every_refusal_says_where(
        bytes in proptest::collection::vec(any::<u8>(), 0..2048)
    ) {
        if let Err(e) = parse_profile_csv(&bytes, &ImportOptions::default()) {
            check_refusal(&e, &bytes)?;
        }
    }

    #[test]
    fn text_of_numbers_and_separators_never_panics(
        text in "([0-9eE+\\-.,;\t \"#\r\n]|nan|inf|NaN){0,400}"
    ) {
        let bytes = text.as_bytes();
        if let Err(e) = parse_profile_csv(bytes, &ImportOptions::default()) {
            check_refusal(&e, bytes)?;
        }
    }

    #[test]
    fn a_hostile_cell_in_a_valid_file_is_refused_at_its_line_or_read(
        rows in MIN_PROFILE_POINTS..200usize,
        at in 1usize..200,
        column in 0usize..2,
        cell in hostile_cell(),
        sep in prop_oneof![Just(","), Just(";"), Just("\t")],
    ) {
        let mut lines = valid_rows(rows, sep);
        let at = at % rows; // 0-based row; line at + 2 after the header
        let (x, y) = lines[at].split_once(sep).expect("a valid row");
        lines[at] = if column == 0 {
            format!("{cell}{sep}{y}")
        } else {
            format!("{x}{sep}{cell}")
        };
        let text = format!("distance{sep}elevation\n{}\n", lines.join("\n"));
        let bytes = text.as_bytes();
        match parse_profile_csv(bytes, &ImportOptions::default()) {
            // Some cells are numbers after all (a finite f64, a quoted cell, a separator
            // that splits off a number); the file then holds every row.
            Ok(p) => prop_assert!(p.distance_m.len() >= rows - 1),
            Err(e) => {
                check_refusal(&e, bytes)?;
                // The bad cell's own line, or the next one (a distance that reads as a large
                // number makes the next distance decrease), or, for an unclosed quote that
                // swallows the rest of the file, a later line or a whole-file refusal.
                if let Some(line) = e.line {
                    let own = at + 2;
                    prop_assert!(
                        line == own || line == own + 1 || cell.contains('"'),
                        "refused at line {line}, the hostile cell {cell:?} is on line {own}: {e}"
                    );
                }
            }
        }
    }

    #[test]
    fn huge_and_tiny_numbers_read_exactly_or_are_refused_as_not_finite(
        v in any::<f64>(),
    ) {
        let mut lines = valid_rows(MIN_PROFILE_POINTS, ",");
        lines[10] = format!("10,{v:e}");
        let text = lines.join("\n");
        match parse_profile_csv(text.as_bytes(), &ImportOptions::default()) {
            Ok(p) => {
                prop_assert!(v.is_finite());
                // The elevation unit is inches by default.
                let want = v * railcar::M_PER_IN;
                prop_assert!(p.elevation_m[10] == want, "{} ≠ {want}", p.elevation_m[10]);
            }
            Err(e) => {
                prop_assert!(!v.is_finite(), "a finite {v:e} refused: {e}");
                prop_assert_eq!(e.line, Some(11));
                prop_assert!(e.message.contains("elevation"), "{}", e);
            }
        }
    }
}
