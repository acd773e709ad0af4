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
