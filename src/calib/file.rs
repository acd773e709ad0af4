//! The calibration file (`imukit.calib.v1`) and the correction it describes.

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use crate::document::{self, Document, Real};
use crate::error::{Error, Result};

/// The `format` field of a calibration file.
pub const CALIB_FORMAT: &str = "imukit.calib.v1";

/// The model a triad's correction was fitted with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TriadModel {
    /// Frosio's symmetric S and O (thesis 3.2.2–3.2.3).
    Frosio,
    /// A general S (imu_tk's T·K for the accelerometer; gravity matching for the gyro).
    Full,
    /// Offsets only, S = I (thesis 3.2.4).
    Offset,
    /// Not calibrated: the identity.
    None,
}

/// What the calibrated columns held.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum InputUnits {
    /// SI columns (`ax` …): S dimensionless, O in m/s² and rad/s.
    Si,
    /// Raw counts (`ax_raw` …): S in SI units per count, O in counts.
    Counts,
}

/// One sensor's correction, x = S(v − O), with what the fit says about it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TriadCalib {
    /// The model.
    pub model: TriadModel,
    /// 3×3 matrix from input units to SI.
    #[serde(rename = "S")]
    pub s: [[f64; 3]; 3],
    /// Offset, input units.
    #[serde(rename = "O")]
    pub o: [f64; 3],
    /// What the fit says about it.
    #[serde(flatten)]
    pub stats: TriadStats,
}

/// What a fit reports about one triad; only the fields the model has are written
/// (in alphabetical order, the file's order).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TriadStats {
    /// σ of O, input units.
    #[serde(rename = "O_sd", default, skip_serializing_if = "Option::is_none")]
    pub o_sd: Option<[Real; 3]>,
    /// σ of S's elements.
    #[serde(rename = "S_sd", default, skip_serializing_if = "Option::is_none")]
    pub s_sd: Option<[[Real; 3]; 3]>,
    /// Scaled condition number of the fit's Jacobian.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub condition_number: Option<f64>,
    /// Largest gravity-direction error across rotations after the fit, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gravity_direction_max_deg: Option<f64>,
    /// RMS gravity-direction error across rotations, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gravity_direction_rms_deg: Option<f64>,
    /// The same before the fit, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gravity_direction_rms_deg_before: Option<f64>,
    /// Solver iterations.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub iterations: Option<usize>,
    /// The full model's own parameters (they are not S's elements).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub params: Option<ModelParams>,
    /// RMS of |a| − g over the positions after the fit, m/s².
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub residual_rms_after: Option<f64>,
    /// The same before, m/s².
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub residual_rms_before: Option<f64>,
    /// σ of one residual from the fit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub residual_sigma: Option<f64>,
    /// Rotations between static intervals used.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotations: Option<usize>,
    /// RMS of |a| − g per sample over the intervals after the fit, m/s².
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sample_residual_rms_after: Option<f64>,
    /// The same before, m/s².
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sample_residual_rms_before: Option<f64>,
    /// The solver's name.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub solver: Option<String>,
}

/// A model's parameters by name with their σ.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelParams {
    /// Names.
    pub names: Vec<String>,
    /// σ of each.
    pub sd: Vec<Real>,
    /// Values.
    pub values: Vec<f64>,
}

/// A static interval of the recording.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IntervalRecord {
    /// Samples in it.
    pub samples: usize,
    /// Its last time, s.
    pub t_end: f64,
    /// Its first time, s.
    pub t_start: f64,
}

impl TriadCalib {
    /// The identity correction (a sensor that was not calibrated).
    pub fn none() -> TriadCalib {
        TriadCalib {
            model: TriadModel::None,
            s: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            o: [0.0; 3],
            stats: TriadStats::default(),
        }
    }

    /// S as a matrix.
    pub fn matrix(&self) -> Matrix3<f64> {
        Matrix3::from_fn(|i, j| self.s[i][j])
    }

    /// O as a vector.
    pub fn offset(&self) -> Vector3<f64> {
        Vector3::from(self.o)
    }

    /// Applies x = S(v − O).
    pub fn correct(&self, v: Vector3<f64>) -> Vector3<f64> {
        self.matrix() * (v - self.offset())
    }
}

/// The whole calibration file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CalibFile {
    /// Always `imukit.calib.v1`.
    pub format: String,
    /// Gravity used, m/s².
    pub g: f64,
    /// SI when fitted on SI columns (ax …), counts when on raw columns (ax_raw …).
    pub input: InputUnits,
    /// Accelerometer: A = S(V − O).
    pub accel: TriadCalib,
    /// Gyroscope: ω = S(V − O).
    pub gyro: TriadCalib,
    /// The static intervals used (a recording's fit).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub intervals: Option<Vec<IntervalRecord>>,
    /// Positions (orientations) used.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub positions: Option<usize>,
    /// Threshold multiplier of the static detector.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub threshold_multiplier: Option<f64>,
}

impl Document for CalibFile {
    const FORMAT: &'static str = CALIB_FORMAT;
}

impl CalibFile {
    /// Reads and checks a calibration file.
    pub fn from_json(text: &str, what: &str) -> Result<Self> {
        let c: CalibFile = document::parse(text, what)?;
        for (name, t) in [("accel", &c.accel), ("gyro", &c.gyro)] {
            if !t
                .s
                .iter()
                .flatten()
                .chain(t.o.iter())
                .all(|v| v.is_finite())
            {
                return Err(Error::input(format!(
                    "{what}: {name} S and O must be finite"
                )));
            }
        }
        Ok(c)
    }

    /// The input column names this file applies to (`ax` … or `ax_raw` …).
    pub fn input_columns(&self) -> [String; 6] {
        let suffix = if self.input == InputUnits::Counts {
            crate::schema::RAW_SUFFIX
        } else {
            ""
        };
        crate::schema::IMU6.map(|c| format!("{c}{suffix}"))
    }

    /// Where each triad's three columns are among `names` (column names, a `_raw`
    /// suffix ignored): the accelerometer's and the gyroscope's, when all three are there.
    pub fn triads_in(&self, names: &[&str]) -> [Option<[usize; 3]>; 2] {
        let cols = self.input_columns();
        let strip = |n: &str| n.trim_end_matches(crate::schema::RAW_SUFFIX).to_string();
        let find = |triad: &[String]| -> Option<[usize; 3]> {
            let mut at = [0; 3];
            for (k, c) in triad.iter().enumerate() {
                at[k] = names.iter().position(|n| strip(n) == strip(c))?;
            }
            Some(at)
        };
        [find(&cols[..3]), find(&cols[3..])]
    }

    /// Applies x = S(v − O) to the triads at `at` (from [`triads_in`](Self::triads_in)) in `values`.
    pub fn correct_values(&self, at: &[Option<[usize; 3]>; 2], values: &mut [f64]) {
        for (triad, pos) in [&self.accel, &self.gyro].into_iter().zip(at) {
            if let Some(p) = pos {
                let v = triad.correct(Vector3::new(values[p[0]], values[p[1]], values[p[2]]));
                for (k, &i) in p.iter().enumerate() {
                    values[i] = v[k];
                }
            }
        }
    }
}
