//! Reading a profile file: a CSV of (distance, elevation) pairs, its delimiter, header, comments
//! and units detected or given; every refusal is a [`ProfileError`] naming its line, never a panic
//! (this runs in wasm on user files).

use crate::error::ProfileError;
use crate::units::{M_PER_FT, M_PER_IN};
use serde::{Deserialize, Serialize};

/// Largest file accepted, bytes (checked before anything is parsed).
pub const MAX_PROFILE_BYTES: usize = 256 * 1024 * 1024;
/// Most points accepted in a profile (and in its uniform resampling).
pub const MAX_PROFILE_POINTS: usize = 10_000_000;
/// Fewest points accepted: one default Welch segment.
pub const MIN_PROFILE_POINTS: usize = 64;

/// A length unit of a profile file's columns.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LengthUnit {
    Ft,
    In,
    M,
    Mm,
}

impl LengthUnit {
    /// Metres per unit (exact: 1 ft = 0.3048 m, 1 in = 0.0254 m).
    pub fn metres(self) -> f64 {
        match self {
            LengthUnit::Ft => M_PER_FT,
            LengthUnit::In => M_PER_IN,
            LengthUnit::M => 1.0,
            LengthUnit::Mm => 0.001,
        }
    }
}

/// The units of a profile file's two columns.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ImportOptions {
    pub distance_unit: LengthUnit,
    pub elevation_unit: LengthUnit,
}

impl Default for ImportOptions {
    /// US practice: distance in ft, elevation in inches.
    fn default() -> Self {
        ImportOptions {
            distance_unit: LengthUnit::Ft,
            elevation_unit: LengthUnit::In,
        }
    }
}

/// A measured profile, SI: distance strictly increasing, m; elevation, m.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Profile {
    pub distance_m: Vec<f64>,
    pub elevation_m: Vec<f64>,
}

/// Parses a profile CSV: one `distance, elevation` pair per row, in the units of `opts`.
///
/// The delimiter is the first of tab, `;`, `,` found on the first line that is not blank or a
/// comment. Cells are trimmed of ASCII white space (by slicing: csv's own `Trim` rebuilds every
/// record and is 5× slower); blank lines and lines starting with `#` are skipped; a UTF-8 BOM
/// is skipped. The first row is a header (and skipped) when its first cells are not numbers;
/// only the first row may be. Columns beyond the second are ignored. Distances must increase
/// strictly. Errors carry the 1-based line.
pub fn parse_profile_csv(bytes: &[u8], opts: &ImportOptions) -> Result<Profile, ProfileError> {
    if bytes.len() > MAX_PROFILE_BYTES {
        return Err(ProfileError::new(format!(
            "the file has {} bytes, at most {MAX_PROFILE_BYTES} are accepted",
            bytes.len()
        )));
    }
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let mut reader = ::csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .comment(Some(b'#'))
        .delimiter(detect_delimiter(bytes))
        .from_reader(bytes);
    let (to_m_x, to_m_y) = (opts.distance_unit.metres(), opts.elevation_unit.metres());
    let mut distance_m = Vec::new();
    let mut elevation_m = Vec::new();
    let mut record = ::csv::ByteRecord::new();
    let mut first_row = true;
    let mut previous: Option<f64> = None;
    loop {
        let more = reader.read_byte_record(&mut record).map_err(|e| {
            let message = format!("the file could not be read as CSV: {e}");
            match e.position() {
                Some(p) => ProfileError::at(p.line() as usize, message),
                None => ProfileError::new(message),
            }
        })?;
        if !more {
            break;
        }
        let line = record.position().map_or(0, |p| p.line() as usize);
        let first = record.get(0).unwrap_or_default().trim_ascii();
        if (record.len() <= 1 && first.is_empty()) || first.starts_with(b"#") {
            continue;
        }
        if std::mem::take(&mut first_row) && is_header(&record) {
            continue;
        }
        let second = match record.get(1) {
            Some(cell) => cell.trim_ascii(),
            None => {
                return Err(ProfileError::at(
                    line,
                    "a data row needs two cells, distance and elevation, found 1 \
                     (delimiters: comma, semicolon or tab)",
                ))
            }
        };
        let x = parse_cell(first, line, "distance")?;
        let y = parse_cell(second, line, "elevation")?;
        if let Some(p) = previous {
            if x <= p {
                return Err(ProfileError::at(
                    line,
                    format!("distances must increase strictly: previous {p}, this {x}"),
                ));
            }
        }
        if distance_m.len() == MAX_PROFILE_POINTS {
            return Err(ProfileError::at(
                line,
                format!("the profile has more than {MAX_PROFILE_POINTS} points"),
            ));
        }
        distance_m.push(x * to_m_x);
        elevation_m.push(y * to_m_y);
        previous = Some(x);
    }
    if distance_m.is_empty() {
        return Err(ProfileError::new(
            "the file holds no data rows (one distance, elevation pair per line)",
        ));
    }
    if distance_m.len() < MIN_PROFILE_POINTS {
        return Err(ProfileError::new(format!(
            "the profile has {} points, at least {MIN_PROFILE_POINTS} are needed",
            distance_m.len()
        )));
    }
    Ok(Profile {
        distance_m,
        elevation_m,
    })
}

/// Tab, then `;`, then `,`: the first found on the first line that is not blank or a comment.
fn detect_delimiter(bytes: &[u8]) -> u8 {
    bytes
        .split(|&b| b == b'\n')
        .map(<[u8]>::trim_ascii)
        .find(|l| !l.is_empty() && !l.starts_with(b"#"))
        .and_then(|l| [b'\t', b';'].into_iter().find(|d| l.contains(d)))
        .unwrap_or(b',')
}

/// A header row: none of its first two cells reads as a number.
fn is_header(record: &::csv::ByteRecord) -> bool {
    record.iter().take(2).all(|cell| {
        std::str::from_utf8(cell.trim_ascii())
            .ok()
            .and_then(|s| s.parse::<f64>().ok())
            .is_none()
    })
}

/// One cell as a finite number, or an error quoting it (at most 40 characters).
fn parse_cell(cell: &[u8], line: usize, column: &str) -> Result<f64, ProfileError> {
    // fast-float2 reads the bytes directly, about twice as fast as std's `str::parse` here,
    // which is most of an import's time; it must take the whole cell.
    if let Ok(v) = fast_float2::parse::<f64, _>(cell) {
        if v.is_finite() {
            return Ok(v);
        }
    }
    let text = std::str::from_utf8(cell).map_err(|_| {
        ProfileError::at(line, format!("the {column} cell is not valid UTF-8 text"))
    })?;
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(ProfileError::at(
            line,
            format!(
                "the {column} cell \"{}\" is not a finite number",
                clip(text)
            ),
        )),
        Err(_) => Err(ProfileError::at(
            line,
            format!("the {column} cell \"{}\" is not a number", clip(text)),
        )),
    }
}

fn clip(text: &str) -> String {
    match text.char_indices().nth(40) {
        Some((i, _)) => format!("{}…", &text[..i]),
        None => text.to_owned(),
    }
}
