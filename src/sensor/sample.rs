//! One inertial sample as the library's engines take it.

use nalgebra::Vector3;

/// What a 6-axis IMU reports at one instant, in the canonical units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time since the start of the recording, s.
    pub t: f64,
    /// Specific force, sensor frame, m/s².
    pub f: Vector3<f64>,
    /// Angular rate, sensor frame, rad/s.
    pub w: Vector3<f64>,
}

impl Sample {
    /// A sample from its time and the six values `ax, ay, az, gx, gy, gz`.
    pub fn from_row(t: f64, v: [f64; 6]) -> Sample {
        Sample {
            t,
            f: Vector3::new(v[0], v[1], v[2]),
            w: Vector3::new(v[3], v[4], v[5]),
        }
    }
}

/// The mean sampling rate of increasing times `t`, Hz: (n − 1) / (t_last − t_first).
/// `None` when there are fewer than two times or they do not span any time, so that
/// each caller decides, and says, what to assume instead.
///
/// ```
/// use imukit::sensor::sample_rate;
/// assert_eq!(sample_rate(&[0.0, 0.005, 0.010]), Some(200.0));
/// assert_eq!(sample_rate(&[1.0]), None);
/// ```
pub fn sample_rate(t: &[f64]) -> Option<f64> {
    rate_over(t.len(), t.last()? - t.first()?)
}

/// The mean rate of `count` samples spanning `span` seconds, Hz: (count − 1) / span;
/// `None` for fewer than two samples or a span that is not a positive number.
pub fn rate_over(count: usize, span: f64) -> Option<f64> {
    (count > 1 && span > 0.0 && span.is_finite()).then(|| (count - 1) as f64 / span)
}

/// The mean sample interval of increasing times `t`, s: (t_last − t_first) / (n − 1).
pub fn mean_interval(t: &[f64]) -> Option<f64> {
    let span = t.last()? - t.first()?;
    (t.len() > 1 && span > 0.0 && span.is_finite()).then(|| span / (t.len() - 1) as f64)
}
