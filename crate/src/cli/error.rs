//! The command line's one error type: every failure exits with status 2 and one line on stderr
//! naming the flag or value and what is allowed (an IO error names the file).

use railcar::InputError;
use std::fmt;
use std::path::{Path, PathBuf};

/// Why a command did not run.
#[derive(Debug, PartialEq)]
pub enum CliError {
    /// clap refused the command line (an unknown flag, a bad choice, a missing or conflicting
    /// argument): the first line of its message, which names the flag.
    Usage(String),
    /// A value refused by the command line's own parsers and checks. `flag` is the flag (or, when
    /// the message names several flags, the command), `message` what is wrong and allowed.
    Value { flag: &'static str, message: String },
    /// `--track measured` or `measured_fit` without the profile it needs.
    NeedsProfile { track: String },
    /// A value refused by the core: its field (the flag's name) and allowed range.
    Input(InputError),
    /// A file that could not be read, or a profile that could not be analysed (with its line).
    File { path: PathBuf, message: String },
    /// A figure that could not be laid out or drawn (an unknown id names the figures).
    Figure(String),
    /// A result that could not be written as JSON.
    Json(String),
}

impl CliError {
    pub fn value(flag: &'static str, message: impl Into<String>) -> Self {
        CliError::Value {
            flag,
            message: message.into(),
        }
    }

    /// A file's read or analysis error, naming the file.
    pub fn file(path: &Path, message: impl fmt::Display) -> Self {
        CliError::File {
            path: path.to_path_buf(),
            message: message.to_string(),
        }
    }

    /// The message without the flag in front, for clap's value parsers (clap names the flag).
    pub fn detail(&self) -> String {
        match self {
            CliError::Value { message, .. } => message.clone(),
            other => other.to_string(),
        }
    }

    /// The one line written to stderr.
    pub fn line(&self) -> String {
        match self {
            CliError::Usage(line) => line.clone(),
            other => format!("error: {other}"),
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Usage(line) => f.write_str(line.strip_prefix("error: ").unwrap_or(line)),
            CliError::Value { flag, message } => write!(f, "{flag}: {message}"),
            CliError::NeedsProfile { track } => {
                write!(f, "--track {track} needs --profile FILE.csv")
            }
            CliError::Input(e) => write!(f, "{e}"),
            CliError::File { path, message } => write!(f, "{}: {message}", path.display()),
            CliError::Figure(message) | CliError::Json(message) => f.write_str(message),
        }
    }
}

impl std::error::Error for CliError {}

impl From<InputError> for CliError {
    fn from(e: InputError) -> Self {
        CliError::Input(e)
    }
}

impl From<serde_json::Error> for CliError {
    fn from(e: serde_json::Error) -> Self {
        CliError::Json(e.to_string())
    }
}

impl From<clap::Error> for CliError {
    /// The first line of clap's message (`error: …`).
    fn from(e: clap::Error) -> Self {
        let text = e.to_string();
        CliError::Usage(
            text.lines()
                .next()
                .unwrap_or("error: bad arguments")
                .to_string(),
        )
    }
}
