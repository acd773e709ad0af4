//! The Kalibr / allan_variance_ros noise model (`imu.yaml`) from a noise report.

use std::fmt;

use super::report::{ColumnReport, NoiseReport};

/// The four continuous-time densities Kalibr takes, means over each triad. A random
/// walk the record is too short to show is its upper bound from the record's length
/// (flagged), since Kalibr needs a number.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KalibrModel {
    /// Accelerometer white noise, m/s²/√Hz.
    pub accelerometer_noise_density: Option<f64>,
    /// Accelerometer bias random walk, m/s³/√Hz.
    pub accelerometer_random_walk: Option<f64>,
    /// Gyroscope white noise, rad/s/√Hz.
    pub gyroscope_noise_density: Option<f64>,
    /// Gyroscope bias random walk, rad/s²/√Hz.
    pub gyroscope_random_walk: Option<f64>,
    /// True where the random walk is a bound, not a fit (accelerometer, gyroscope).
    pub walk_is_bound: (bool, bool),
    /// Sampling rate, Hz.
    pub update_rate: f64,
    /// Samples in the record.
    pub samples: usize,
    /// Length of the record, s.
    pub duration: f64,
}

fn mean(v: Vec<Option<f64>>) -> Option<f64> {
    let v: Vec<f64> = v.into_iter().collect::<Option<Vec<f64>>>()?;
    (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
}

impl KalibrModel {
    /// The model of a report: white density from the Allan fit (N) or else the PSD, random
    /// walk from the Allan fit (K), each the mean over the triad's columns (`ax ay az`,
    /// `gx gy gz`); a term missing on any axis is missing.
    pub fn of(report: &NoiseReport) -> KalibrModel {
        let pick = |prefix: char, f: &dyn Fn(&ColumnReport) -> Option<f64>| {
            mean(
                report
                    .columns
                    .iter()
                    .filter(|(n, _)| n.starts_with(prefix) && n.len() == 2)
                    .map(|(_, r)| f(r))
                    .collect(),
            )
        };
        let density = |r: &ColumnReport| {
            r.allan
                .random_walk_white
                .map(|c| c.value)
                .or(r.white_density_psd)
        };
        let walk = |r: &ColumnReport| r.allan.rate_random_walk.map(|c| c.value);
        let bound = |r: &ColumnReport| {
            r.allan
                .rate_random_walk
                .map(|c| c.value)
                .or(r.rate_random_walk_bound)
        };
        let (aw, gw) = (pick('a', &walk), pick('g', &walk));
        KalibrModel {
            accelerometer_noise_density: pick('a', &density),
            accelerometer_random_walk: aw.or_else(|| pick('a', &bound)),
            gyroscope_noise_density: pick('g', &density),
            gyroscope_random_walk: gw.or_else(|| pick('g', &bound)),
            walk_is_bound: (aw.is_none(), gw.is_none()),
            update_rate: report.timing.rate,
            samples: report.timing.n,
            duration: report.timing.duration,
        }
    }
}

impl fmt::Display for KalibrModel {
    /// The `imu.yaml` text.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = |x: Option<f64>| x.map_or("null".to_string(), |x| format!("{x:e}"));
        let why = |bound: bool| {
            if bound {
                "; an upper bound: the recording is too short to show the random walk"
            } else {
                ""
            }
        };
        write!(
            f,
            "# Kalibr IMU noise model from imu-noise ({n} samples, {d} s).\n\
             # Densities are continuous-time: sigma per sample = density * sqrt(update_rate).\n\
             accelerometer_noise_density: {an}  # m/s^2/sqrt(Hz)\n\
             accelerometer_random_walk: {ak}  # m/s^3/sqrt(Hz){ab}\n\
             gyroscope_noise_density: {gn}  # rad/s/sqrt(Hz)\n\
             gyroscope_random_walk: {gk}  # rad/s^2/sqrt(Hz){gb}\n\
             rostopic: /imu0\n\
             update_rate: {rate}  # Hz\n",
            ab = why(self.walk_is_bound.0),
            gb = why(self.walk_is_bound.1),
            n = self.samples,
            d = self.duration,
            an = v(self.accelerometer_noise_density),
            ak = v(self.accelerometer_random_walk),
            gn = v(self.gyroscope_noise_density),
            gk = v(self.gyroscope_random_walk),
            rate = self.update_rate,
        )
    }
}
