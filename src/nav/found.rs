//! What the rest finder ([`super::finder`]) decides: the rest, the record's noise floor
//! and what may be wrong with the rest.

use nalgebra::Vector3;

use super::rest::Rest;

/// The noise floor of a record: σ per sample that its quiet windows show.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NoiseFloor {
    /// Accelerometer σ per sample (mean over the axes), m/s².
    pub sd_a: f64,
    /// Gyroscope σ per sample (mean over the axes), rad/s.
    pub sd_g: f64,
    /// The gyro bias of the quietest windows, rad/s.
    pub bias: Vector3<f64>,
}

/// What may be wrong with the rest used.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RestWarning {
    /// No still stretch long enough starts within the first seconds: the first
    /// `seconds` were used instead.
    NoneFound {
        /// Length used, s.
        seconds: f64,
    },
    /// The rest found starts `start` s after the record, after motion: what comes
    /// before it is taken as if it were still.
    StartsLate {
        /// Its start, s after the first sample.
        start: f64,
    },
    /// A forced rest moves from `from` s on: its variance reaches `ratio` × the floor.
    NotStill {
        /// First time of a moving window inside the rest, s.
        from: f64,
        /// Largest window variance over the floor.
        ratio: f64,
    },
}

impl std::fmt::Display for RestWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RestWarning::NoneFound { seconds } => write!(
                f,
                "no still stretch starts in the first seconds: the first {seconds:.3} s are used as the rest"
            ),
            RestWarning::StartsLate { start } => write!(
                f,
                "the rest starts {start:.3} s after the first sample, after motion: \
                 the samples before it are integrated as if still"
            ),
            RestWarning::NotStill { from, ratio } => write!(
                f,
                "the rest is not still from {from:.3} s on (window variance {ratio:.1}× the noise floor)"
            ),
        }
    }
}

/// The initial rest found (or forced), and how sure of it the finder is.
#[derive(Debug, Clone, PartialEq)]
pub struct Found {
    /// The rest's statistics; `None` with fewer than two samples.
    pub rest: Option<Rest>,
    /// Its samples: indices `start..end` of the samples pushed.
    pub range: std::ops::Range<usize>,
    /// The record's noise floor, when there were windows to estimate it.
    pub floor: Option<NoiseFloor>,
    /// What is wrong with it, if anything.
    pub warning: Option<RestWarning>,
}
