//! The calibration file (`imukit.calib.v1`) and the correction it describes.

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use crate::document::{self, Document, Real};
use crate::error::Result;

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
    /// Per-axis scale and offset: S diagonal (what six orientations determine).
    Diagonal,
    /// Ferraris's six faces and three turns (Ferraris et al. 1995, as imucal computes it).
    Ferraris,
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
    /// The gyroscope's acceleration sensitivity (Ferraris's K_ga): input units per m/s²
    /// of calibrated specific force, removed with the offset.
    #[serde(rename = "G", default, skip_serializing_if = "Option::is_none")]
    pub g_sensitivity: Option<[[f64; 3]; 3]>,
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
    /// The scales K of S⁻¹ = K·R (Ferraris): output per input unit, per axis.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scale: Option<[f64; 3]>,
    /// The misalignment R of S⁻¹ = K·R (Ferraris): rows of unit length.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub misalignment: Option<[[f64; 3]; 3]>,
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

/// How the recording was made.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Protocol {
    /// Static orientations joined by rotations (imu_tk; the thesis's 20 positions).
    Multipos,
    /// Six faces and three turns (Ferraris et al. 1995).
    Ferraris,
    /// Averaged positions given by hand.
    Positions,
}

/// An orientation the recording held.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OrientationRecord {
    /// Gravity direction, sensor frame (unit).
    pub gravity: [f64; 3],
    /// The face it is (`+x` … `-z`), when it is one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub face: Option<String>,
    /// Static intervals in it.
    pub intervals: usize,
    /// Samples.
    pub samples: usize,
}

/// A turn between two holds of one orientation, and what it integrates to.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TurnRecord {
    /// The axis turned about (`x`, `y`, `z`).
    pub axis: String,
    /// Start, s.
    pub t_start: f64,
    /// End, s.
    pub t_end: f64,
    /// The angle about that axis from the gyro less its offset, degrees (SI input only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub angle_before_deg: Option<f64>,
    /// The angle about that axis after calibration, degrees.
    pub angle_after_deg: f64,
    /// The rate about that axis sat at this magnitude (input units) for several samples:
    /// the gyroscope's range clipped the turn.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub clipped_at: Option<f64>,
}

/// The noise floor of the recording, per sample, input units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct NoiseFloorRecord {
    /// Accelerometer σ.
    pub accel_sd: f64,
    /// Gyroscope σ.
    pub gyro_sd: f64,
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
            g_sensitivity: None,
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

/// The smallest ratio of S's smallest to largest singular value a file may have: a
/// real scale and cross-axis matrix is within a few percent of a rotation.
const MIN_INVERSE_CONDITION: f64 = 1e-6;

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
    /// Gyroscope: ω = S(V − O − G·A).
    pub gyro: TriadCalib,
    /// How the recording was made.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub protocol: Option<Protocol>,
    /// The distinct orientations held.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub orientations: Option<Vec<OrientationRecord>>,
    /// The turns between holds of one orientation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub turns: Option<Vec<TurnRecord>>,
    /// The recording's noise floor, by which its static intervals were found.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub noise_floor: Option<NoiseFloorRecord>,
    /// The static intervals used (a recording's fit).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub intervals: Option<Vec<IntervalRecord>>,
    /// Distinct orientations (positions) used.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub positions: Option<usize>,
    /// Threshold multiplier of the static detector.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub threshold_multiplier: Option<f64>,
}

impl Document for CalibFile {
    const FORMAT: &'static str = CALIB_FORMAT;

    /// Gravity positive, every figure finite, each S invertible.
    fn validate(&self) -> std::result::Result<(), String> {
        if !(self.g.is_finite() && self.g > 0.0) {
            return Err(format!(
                "g is {}, and gravity must be a positive number of m/s²",
                self.g
            ));
        }
        for (name, t) in [("accel", &self.accel), ("gyro", &self.gyro)] {
            let sensitivity = t.g_sensitivity.iter().flatten().flatten();
            if !t
                .s
                .iter()
                .flatten()
                .chain(t.o.iter())
                .chain(sensitivity)
                .all(|v| v.is_finite())
            {
                return Err(format!("{name} S, O and G must be finite"));
            }
            let sv = t.matrix().singular_values();
            let (lo, hi) = (sv.min(), sv.max());
            if lo <= hi * MIN_INVERSE_CONDITION {
                return Err(format!(
                    "{name} S is singular (singular values {lo:.3e} to {hi:.3e}): it would \
                     map different readings to the same value"
                ));
            }
        }
        Ok(())
    }
}

impl CalibFile {
    /// A file of the two corrections alone (no protocol, intervals or turns), for
    /// gravity `g` (m/s²) and input in `input` units.
    pub fn new(g: f64, input: InputUnits, accel: TriadCalib, gyro: TriadCalib) -> CalibFile {
        CalibFile {
            format: CALIB_FORMAT.into(),
            g,
            input,
            accel,
            gyro,
            protocol: None,
            orientations: None,
            turns: None,
            noise_floor: None,
            intervals: None,
            positions: None,
            threshold_multiplier: None,
        }
    }

    /// Reads and checks a calibration file.
    pub fn from_json(text: &str, what: &str) -> Result<Self> {
        document::parse(text, what)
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

    /// Corrects one sample: A = S_a(V_a − O_a), then ω = S_g(V_g − O_g − G·A).
    pub fn correct_pair(&self, a: Vector3<f64>, w: Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let a = self.accel.correct(a);
        let w = match &self.gyro.g_sensitivity {
            Some(g) => w - Matrix3::from_fn(|i, j| g[i][j]) * a,
            None => w,
        };
        (a, self.gyro.correct(w))
    }

    /// Applies x = S(v − O) to the triads at `at` (from [`triads_in`](Self::triads_in)) in `values`.
    pub fn correct_values(&self, at: &[Option<[usize; 3]>; 2], values: &mut [f64]) {
        let get =
            |p: &[usize; 3], values: &[f64]| Vector3::new(values[p[0]], values[p[1]], values[p[2]]);
        let put = |p: &[usize; 3], v: Vector3<f64>, values: &mut [f64]| {
            for (k, &i) in p.iter().enumerate() {
                values[i] = v[k];
            }
        };
        match at {
            [Some(a), Some(g)] => {
                let (ca, cg) = self.correct_pair(get(a, values), get(g, values));
                put(a, ca, values);
                put(g, cg, values);
            }
            [Some(a), None] => put(a, self.accel.correct(get(a, values)), values),
            [None, Some(g)] => put(g, self.gyro.correct(get(g, values)), values),
            [None, None] => {}
        }
    }
}
