//! The calibration file (`imukit.calib.v1`) and the correction it describes.

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use crate::document::{self, Document};
use crate::error::{Error, Result};

/// The `format` field of a calibration file.
pub const CALIB_FORMAT: &str = "imukit.calib.v1";

/// One sensor's correction, x = S(v − O), with what the fit says about it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TriadCalib {
    /// Model name (`frosio`, `full`, `offset`).
    pub model: String,
    /// 3×3 matrix from input units to SI.
    #[serde(rename = "S")]
    pub s: [[f64; 3]; 3],
    /// Offset, input units.
    #[serde(rename = "O")]
    pub o: [f64; 3],
    /// Anything else the fit reports (standard deviations, residuals, solver).
    #[serde(flatten)]
    pub stats: serde_json::Map<String, serde_json::Value>,
}

impl TriadCalib {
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
    /// `si` when fitted on SI columns (ax …), `counts` when on raw columns (ax_raw …).
    pub input: String,
    /// Accelerometer: A = S(V − O).
    pub accel: TriadCalib,
    /// Gyroscope: ω = S(V − O).
    pub gyro: TriadCalib,
    /// Everything else (positions, intervals, residuals).
    #[serde(flatten)]
    pub extra: serde_json::Map<String, serde_json::Value>,
}

impl Document for CalibFile {
    const FORMAT: &'static str = CALIB_FORMAT;
}

impl CalibFile {
    /// Reads and checks a calibration file.
    pub fn from_json(text: &str, what: &str) -> Result<Self> {
        let c: CalibFile = document::parse(text, what)?;
        if c.input != "si" && c.input != "counts" {
            return Err(Error::input(format!(
                "{what}: input must be \"si\" or \"counts\", not {:?}",
                c.input
            )));
        }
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
        let suffix = if self.input == "counts" {
            crate::schema::RAW_SUFFIX
        } else {
            ""
        };
        crate::schema::IMU6.map(|c| format!("{c}{suffix}"))
    }
}
