//! Calibration: static-interval detection, accelerometer (Frosio, imu_tk) and
//! gyroscope (offsets, gravity matching) models, and the calibration file.

pub mod accel;
pub mod check;
pub mod ferraris;
pub mod file;
pub mod fit;
pub mod gyro;
pub mod intervals;
pub mod lm;
pub mod orient;
pub mod sections;
pub mod statics;

/// Why a calibration cannot be fitted.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// Too few samples in the whole recording.
    #[error("{0} samples are too few for a calibration")]
    TooFewSamples(usize),
    /// Too few distinct orientations for the model.
    #[error(
        "{found} distinct orientation(s) found, at least {needed} are needed (6 for per-axis scale and \
         offset): record at least {needed} different orientations (20 in the thesis), each held still \
         for longer than the shortest static interval, with every axis pointing up and down at least once"
    )]
    TooFewPositions {
        /// Orientations found.
        found: usize,
        /// Orientations the model needs.
        needed: usize,
    },
    /// Orientations that leave the parameters undetermined.
    #[error(
        "the {positions} orientations do not excite all axes (condition number {condition:.2e}): \
         turn the sensor so that each axis points up and down, and tilt it between them"
    )]
    Unexcited {
        /// Orientations used.
        positions: usize,
        /// Scaled condition number of the fit.
        condition: f64,
    },
    /// Nelder–Mead was asked for a model other than Frosio's.
    #[error("the Nelder–Mead solver fits the frosio model only")]
    SolverNeedsFrosio,
    /// Nelder–Mead failed.
    #[error("{0}")]
    Solver(String),
    /// Raw gyro counts with the offset-only model, which has no scale.
    #[error(
        "raw gyroscope counts need a scale: fit the full gyroscope model, or capture in SI units"
    )]
    RawGyroNeedsScale,
    /// A matrix of the fit that cannot be inverted.
    #[error("the {0} matrix of the fit is singular: the orientations do not separate the axes")]
    Singular(&'static str),
    /// The Ferraris protocol without a gyroscope.
    #[error(
        "the Ferraris protocol calibrates the gyroscope from its turns: the input has no gyroscope columns"
    )]
    FerrarisNeedsGyro,
    /// A recording that does not hold the six faces and three turns.
    #[error(
        "not a Ferraris recording: {faces} of the six faces (each axis up and down) and {turns} turns between \
         holds of one orientation found, the six faces and a turn about each axis are needed"
    )]
    NotFerraris {
        /// Faces found.
        faces: usize,
        /// Turns found.
        turns: usize,
    },
    /// A section list reaching past the recording.
    #[error("the section list reaches sample {end}, the recording has {rows} rows")]
    SectionsOutside {
        /// One past the last sample the sections need.
        end: usize,
        /// Rows read.
        rows: usize,
    },
    /// Too few rotations between static intervals for the full gyro model.
    #[error(
        "{0} rotations between static intervals: the full gyroscope model needs several, about every axis"
    )]
    TooFewRotations(usize),
}

impl Error {
    /// True for a choice of options that cannot work (exit 2), not a fault of the data.
    pub fn is_usage(&self) -> bool {
        matches!(self, Error::SolverNeedsFrosio | Error::RawGyroNeedsScale)
    }
}
