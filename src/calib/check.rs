//! How well a calibration does on a static recording: |a| − g per sample, before and
//! after the correction (the `imukit.calib-check.v1` report).

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::file::{CalibFile, InputUnits, TurnRecord};
use super::statics::{StaticConfig, Windows};
use super::{fit, orient};
use crate::document::Document;

/// Mean and RMS of |a| − g over the samples, m/s².
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct NormError {
    /// Mean, m/s².
    pub mean: f64,
    /// RMS, m/s².
    pub rms: f64,
}

impl NormError {
    fn of(e: &[f64]) -> NormError {
        let n = e.len().max(1) as f64;
        NormError {
            mean: e.iter().sum::<f64>() / n,
            rms: (e.iter().map(|x| x * x).sum::<f64>() / n).sqrt(),
        }
    }
}

/// The `imukit.calib-check.v1` report (fields in the file's alphabetical order).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CheckReport {
    /// Always `imukit.calib-check.v1`.
    pub format: String,
    /// Gravity of the calibration, m/s².
    pub g: f64,
    /// After the correction.
    pub norm_error_after: NormError,
    /// Before it (`null` for raw counts, which are not in m/s²).
    pub norm_error_before: Option<NormError>,
    /// Samples checked.
    pub samples: usize,
    /// The turns between holds of one orientation, integrated after calibration.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub turns: Vec<TurnRecord>,
    /// What the numbers are.
    pub units: String,
}

impl Document for CheckReport {
    const FORMAT: &'static str = "imukit.calib-check.v1";
}

/// The report of `calib` on samples at times `t` (s): the accelerometer's |a| − g and,
/// with the gyroscope, what each turn between two holds of one orientation integrates
/// to after calibration.
///
/// ```
/// use imukit::calib::check::check;
/// use imukit::calib::file::{CalibFile, InputUnits, TriadCalib};
///
/// let accel = TriadCalib { o: [0.1, 0.0, 0.0], ..TriadCalib::none() };
/// let calib = CalibFile::new(9.8, InputUnits::Si, accel, TriadCalib::none());
/// let r = check(&calib, &[0.0], [&[0.1], &[0.0], &[9.8]], None);
/// assert!(r.norm_error_after.rms < 1e-12);
/// ```
pub fn check(
    calib: &CalibFile,
    t: &[f64],
    accel: [&[f64]; 3],
    gyro: Option<[&[f64]; 3]>,
) -> CheckReport {
    let n = accel[0].len();
    let (mut before, mut after) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for ((&x, &y), &z) in accel[0].iter().zip(accel[1]).zip(accel[2]) {
        let v = Vector3::new(x, y, z);
        before.push(v.norm() - calib.g);
        after.push(calib.accel.correct(v).norm() - calib.g);
    }
    CheckReport {
        format: <CheckReport as Document>::FORMAT.to_string(),
        g: calib.g,
        norm_error_after: NormError::of(&after),
        norm_error_before: (calib.input == InputUnits::Si).then(|| NormError::of(&before)),
        samples: n,
        turns: gyro.map_or_else(Vec::new, |g| turns_after(calib, t, accel, g)),
        units: "m/s^2 (|a| - g per sample)".to_string(),
    }
}

/// The turns of a recording, integrated after calibration.
fn turns_after(
    calib: &CalibFile,
    t: &[f64],
    accel: [&[f64]; 3],
    gyro: [&[f64]; 3],
) -> Vec<TurnRecord> {
    if t.len() < 10 {
        return Vec::new();
    }
    let raw = calib.input == InputUnits::Counts;
    let config = StaticConfig {
        raw,
        ..StaticConfig::default()
    };
    let windows = Windows::new(t, accel, Some(gyro), &config);
    let intervals = windows.intervals(t, accel, Some(gyro), fit::THRESHOLD, &config);
    let orientations = orient::orientations(&intervals, orient::centre(&intervals, raw));
    let search = orient::TurnSearch {
        bias: super::gyro::static_offset(&intervals),
        sd: windows.sd_g(),
        angle: None,
    };
    let turns = orient::turns(t, gyro, &intervals, &orientations, &search);
    fit::turn_records(calib, t, accel, gyro, &turns, raw)
}
