//! The one error type of imukit, and how each kind maps to an exit code.

use std::fmt;
use std::io;

/// Result with imukit's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Everything that can go wrong in a tool or a library call.
///
/// `Display` gives the one line a user sees after the tool's name
/// (`imu-est: line 17, column "ax": "1.2.3" is not a number`).
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A value in the input that cannot be used, with its position.
    #[error("{}", format_data(*.line, .column.as_deref(), .value.as_deref(), .reason))]
    Data {
        /// 1-based line number in the input, when known.
        line: Option<u64>,
        /// Column name, when known.
        column: Option<String>,
        /// The offending text, when there is one.
        value: Option<String>,
        /// What is wrong with it ("is not a number").
        reason: String,
    },
    /// The input as a whole does not fit (missing columns, empty input, too few rows).
    #[error("{0}")]
    Input(String),
    /// Options that contradict each other or the input; exits like a clap usage error.
    #[error("{0}")]
    Usage(String),
    /// A time stamp not after the previous one.
    #[error("{}", format_data(Some(*.line), Some(.column), Some(.value), &format!("does not increase; the previous time is {previous}")))]
    NotIncreasing {
        /// 1-based line number.
        line: u64,
        /// The time column's name.
        column: String,
        /// The stamp as written.
        value: String,
        /// The previous stamp, s.
        previous: f64,
    },
    /// No inertial columns (ax … gz) where the tool looks for them by default.
    #[error("no inertial columns (ax … gz) in the input; it has {}", NameList(.found))]
    NoInertialColumns {
        /// The columns the input has.
        found: Vec<String>,
    },
    /// A figure whose columns the table does not have.
    #[error("a {figure} figure needs column{} {}; the input has {}", if .missing.len() > 1 { "s" } else { "" }, NameList(.missing), NameList(.found))]
    FigureColumns {
        /// The figure's kind.
        figure: String,
        /// The columns missing.
        missing: Vec<String>,
        /// The columns the table has.
        found: Vec<String>,
    },
    /// A calibration that cannot be fitted from what was recorded.
    #[error(transparent)]
    Calib(#[from] crate::calib::Error),
    /// A capture that cannot be made as asked.
    #[error(transparent)]
    Capture(#[from] crate::capture::table::Error),
    /// Stopped on request (Ctrl-C in the `imu` shell; see [`crate::interrupt`]).
    #[error("interrupted")]
    Interrupted,
    /// Reading or writing failed.
    #[error("{context}: {source}")]
    Io {
        /// What was being done ("reading input", "opening calib.json").
        context: String,
        /// The operating-system error.
        source: io::Error,
    },
}

/// The text of a data error: `line L, column "c": "v" reason`, each part when known.
pub fn format_data(
    line: Option<u64>,
    column: Option<&str>,
    value: Option<&str>,
    reason: &str,
) -> String {
    let mut s = String::new();
    if let Some(l) = line {
        s.push_str(&format!("line {l}"));
    }
    if let Some(c) = column {
        if !s.is_empty() {
            s.push_str(", ");
        }
        s.push_str(&format!("column {c:?}"));
    }
    if !s.is_empty() {
        s.push_str(": ");
    }
    if let Some(v) = value {
        s.push_str(&format!("{v:?} "));
    }
    s.push_str(reason);
    s
}

impl Error {
    /// A data error at `line` in `column` for `value`.
    pub fn data(line: u64, column: &str, value: &str, reason: impl Into<String>) -> Self {
        Error::Data {
            line: Some(line),
            column: Some(column.to_string()),
            value: Some(value.to_string()),
            reason: reason.into(),
        }
    }

    /// A data error at `line` with no single column to blame.
    pub fn at_line(line: u64, reason: impl Into<String>) -> Self {
        Error::Data {
            line: Some(line),
            column: None,
            value: None,
            reason: reason.into(),
        }
    }

    /// An input-level error.
    pub fn input(msg: impl Into<String>) -> Self {
        Error::Input(msg.into())
    }

    /// A usage error (exit code 2).
    pub fn usage(msg: impl Into<String>) -> Self {
        Error::Usage(msg.into())
    }

    /// An I/O error with what was being done.
    pub fn io(context: impl Into<String>, source: io::Error) -> Self {
        Error::Io {
            context: context.into(),
            source,
        }
    }

    /// True when the error is a closed output pipe (`| head`), which ends a tool quietly.
    pub fn is_broken_pipe(&self) -> bool {
        matches!(self, Error::Io { source, .. } if source.kind() == io::ErrorKind::BrokenPipe)
    }

    /// The process exit code: 2 for usage errors, 130 when interrupted, 1 for everything
    /// else.
    pub fn exit_code(&self) -> u8 {
        match self {
            Error::Usage(_) => 2,
            Error::Calib(c) if c.is_usage() => 2,
            Error::Capture(c) => c.exit_code(),
            Error::Interrupted => 130,
            _ => 1,
        }
    }
}

impl From<io::Error> for Error {
    fn from(e: io::Error) -> Self {
        Error::io("I/O error", e)
    }
}

impl From<serde_json::Error> for Error {
    fn from(e: serde_json::Error) -> Self {
        if e.is_io() {
            return Error::io("writing JSON", io::Error::other(e.to_string()));
        }
        Error::input(format!("JSON: {e}"))
    }
}

/// Formats a list of names as `"a", "b"` for messages.
pub struct NameList<'a>(pub &'a [String]);

/// Names shown in an error before the rest are counted: an error stays one line.
const NAMES_SHOWN: usize = 64;

/// Characters of one name shown in an error.
const NAME_CHARS: usize = 40;

impl fmt::Display for NameList<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, n) in self.0.iter().take(NAMES_SHOWN).enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            if n.chars().count() > NAME_CHARS {
                let short: String = n.chars().take(NAME_CHARS).collect();
                write!(f, "{short:?}…")?;
            } else {
                write!(f, "{n:?}")?;
            }
        }
        if self.0.len() > NAMES_SHOWN {
            write!(f, " and {} more", self.0.len() - NAMES_SHOWN)?;
        }
        Ok(())
    }
}
