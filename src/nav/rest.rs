//! A rest: a stretch of samples where the sensor is still, and what it gives — the
//! gravity direction that levels the sensor, the gyro bias, the accelerometer's offset
//! along gravity (the thesis's offset removal, 3.3, made general) and the noise floor.
//!
//! ```
//! use imukit::nav::rest::Rest;
//! use imukit::sensor::Sample;
//! use nalgebra::Vector3;
//!
//! // Half a second still and tilted, with a gyro bias of 0.01 rad/s about z.
//! let samples: Vec<Sample> = (0..100)
//!     .map(|k| Sample {
//!         t: k as f64 * 0.005,
//!         f: Vector3::new(0.0, 1.0, 9.75) + Vector3::repeat(1e-3 * (k % 3) as f64),
//!         w: Vector3::new(0.0, 0.0, 0.01),
//!     })
//!     .collect();
//! let rest = Rest::of(&samples).unwrap();
//! assert!((rest.gyro_bias().z - 0.01).abs() < 1e-12);
//! assert!((rest.rate().unwrap() - 200.0).abs() < 1e-9);
//! // Levelled, the mean specific force points straight up.
//! let up = rest.level() * rest.mean_f;
//! assert!(up.x.abs() < 1e-9 && up.y.abs() < 1e-9 && up.z > 0.0);
//! ```

use nalgebra::{UnitQuaternion, Vector3};

use super::strapdown::level;
use crate::sensor::Sample;

/// The statistics of a still stretch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rest {
    /// Time of its first sample, s.
    pub start: f64,
    /// Time of its last sample, s.
    pub end: f64,
    /// Number of samples.
    pub samples: usize,
    /// Mean specific force, sensor frame, m/s².
    pub mean_f: Vector3<f64>,
    /// Mean angular rate (the gyro bias at rest), rad/s.
    pub mean_w: Vector3<f64>,
    /// Per-axis sample variance of the specific force, (m/s²)².
    pub var_f: Vector3<f64>,
    /// Per-axis sample variance of the angular rate, (rad/s)².
    pub var_w: Vector3<f64>,
    /// Mean time of its samples, s.
    pub t_mean: f64,
    /// Per-axis drift of the rate over the rest (least-squares slope), rad/s².
    pub drift_w: Vector3<f64>,
    /// Standard deviation of that slope under white noise, rad/s².
    pub drift_w_sd: Vector3<f64>,
}

impl Rest {
    /// The statistics of `samples`; `None` for fewer than two.
    pub fn of(samples: &[Sample]) -> Option<Rest> {
        if samples.len() < 2 {
            return None;
        }
        let n = samples.len() as f64;
        let mean_f = samples.iter().map(|s| s.f).sum::<Vector3<f64>>() / n;
        let mean_w = samples.iter().map(|s| s.w).sum::<Vector3<f64>>() / n;
        let var = |x: &dyn Fn(&Sample) -> Vector3<f64>, m: Vector3<f64>| {
            samples
                .iter()
                .map(|s| (x(s) - m).component_mul(&(x(s) - m)))
                .sum::<Vector3<f64>>()
                / (n - 1.0)
        };
        // The rate's trend: ŵ(t) = w̄ + d (t − t̄), d = Σ(t − t̄)(w − w̄) / Σ(t − t̄)².
        let t_mean = samples.iter().map(|s| s.t).sum::<f64>() / n;
        let stt: f64 = samples.iter().map(|s| (s.t - t_mean).powi(2)).sum();
        let stw = samples
            .iter()
            .map(|s| (s.w - mean_w) * (s.t - t_mean))
            .sum::<Vector3<f64>>();
        let drift_w = if stt > 0.0 {
            stw / stt
        } else {
            Vector3::zeros()
        };
        let var_w = var(&|s| s.w, mean_w);
        let drift_w_sd = if stt > 0.0 {
            var_w.map(|v| (v / stt).sqrt())
        } else {
            Vector3::repeat(f64::INFINITY)
        };
        Some(Rest {
            start: samples[0].t,
            end: samples[samples.len() - 1].t,
            samples: samples.len(),
            mean_f,
            mean_w,
            var_f: var(&|s| s.f, mean_f),
            var_w,
            t_mean,
            drift_w,
            drift_w_sd,
        })
    }

    /// Its length, s.
    pub fn duration(&self) -> f64 {
        self.end - self.start
    }

    /// The sampling rate over the rest, Hz; `None` when its samples span no time.
    pub fn rate(&self) -> Option<f64> {
        crate::sensor::rate_over(self.samples, self.duration())
    }

    /// Accelerometer white-noise σ per sample, the mean over the axes, m/s².
    pub fn sd_a(&self) -> f64 {
        (self.var_f.sum() / 3.0).sqrt()
    }

    /// Gyroscope white-noise σ per sample, the mean over the axes, rad/s.
    pub fn sd_g(&self) -> f64 {
        (self.var_w.sum() / 3.0).sqrt()
    }

    /// The gyro bias: the mean rate at rest, rad/s.
    pub fn gyro_bias(&self) -> Vector3<f64> {
        self.mean_w
    }

    /// The gyro bias at the rest's end, rad/s: the mean carried along the rate's trend
    /// when the trend is significant (more than 3σ on an axis, a sensor still warming
    /// up), else the mean. What follows the rest is closer to its end than to its middle.
    pub fn gyro_bias_at_end(&self) -> Vector3<f64> {
        let significant = (0..3).any(|i| self.drift_w[i].abs() > 3.0 * self.drift_w_sd[i]);
        if significant {
            self.mean_w + self.drift_w * (self.end - self.t_mean)
        } else {
            self.mean_w
        }
    }

    /// The accelerometer's offset along gravity, m/s²: f̄ − g·f̄/‖f̄‖ (the part of the
    /// offset that a rest can see; the part across gravity tilts the levelling instead).
    pub fn accel_offset(&self, g: f64) -> Vector3<f64> {
        self.mean_f - self.mean_f.normalize() * g
    }

    /// |‖f̄‖ − g|, m/s²: how far the rest's specific force is from gravity.
    pub fn gravity_error(&self, g: f64) -> f64 {
        (self.mean_f.norm() - g).abs()
    }

    /// The attitude that levels the sensor: roll and pitch from f̄, yaw 0.
    pub fn level(&self) -> UnitQuaternion<f64> {
        let (roll, pitch) = level(&self.mean_f);
        UnitQuaternion::from_euler_angles(roll, pitch, 0.0)
    }
}
