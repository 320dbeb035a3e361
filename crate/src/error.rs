//! The crate's error types: a bad field of a car, an input or a request ([`InputError`]), a bad
//! profile file or analysis option ([`ProfileError`], with its line), and a serialised value of
//! the wrong shape ([`WireError`]).

use serde::Serialize;
use std::fmt;

/// A value outside its allowed range, with the field named.
#[derive(Clone, Debug, PartialEq)]
pub struct InputError {
    /// The share-link / command-line key of the offending field.
    pub field: String,
    /// What is wrong and what is allowed.
    pub message: String,
}

impl InputError {
    pub fn new(field: impl Into<String>, message: impl Into<String>) -> Self {
        InputError {
            field: field.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.message)
    }
}

impl std::error::Error for InputError {}

/// Checks that `value` is a finite number in `lo < value < hi` (or `lo ≤` when `lo_inclusive`).
pub fn check_range(
    field: &str,
    label: &str,
    value: f64,
    lo: f64,
    lo_inclusive: bool,
    hi: f64,
) -> Result<(), InputError> {
    let above = if lo_inclusive {
        value >= lo
    } else {
        value > lo
    };
    if value.is_finite() && above && value <= hi {
        Ok(())
    } else {
        let op = if lo_inclusive { "≤" } else { "<" };
        Err(InputError::new(
            field,
            format!("{label} must be a number with {lo} {op} value ≤ {hi}, got {value}"),
        ))
    }
}

/// What is wrong with a profile or with the options of its analysis.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct ProfileError {
    /// 1-based line of the file, when the error belongs to one.
    pub line: Option<usize>,
    /// What is wrong and what is allowed.
    pub message: String,
}

impl ProfileError {
    pub fn new(message: impl Into<String>) -> Self {
        ProfileError {
            line: None,
            message: message.into(),
        }
    }

    pub fn at(line: usize, message: impl Into<String>) -> Self {
        ProfileError {
            line: Some(line),
            message: message.into(),
        }
    }
}

impl fmt::Display for ProfileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(f, "line {line}: {}", self.message),
            None => f.write_str(&self.message),
        }
    }
}

impl std::error::Error for ProfileError {}

/// A serialised input or spectrum whose fields do not make one (missing or conflicting fields).
/// serde reports it through its `Display`, so the message reaches the caller unchanged.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WireError {
    /// What is missing or conflicting, and what shape is expected.
    pub message: String,
}

impl WireError {
    pub fn new(message: impl Into<String>) -> Self {
        WireError {
            message: message.into(),
        }
    }
}

impl fmt::Display for WireError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for WireError {}
