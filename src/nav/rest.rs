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

    /// The gyro bias at the rest's end, rad/s: on each axis the mean carried along the
    /// rate's trend when that axis's trend is significant (more than 3σ: a sensor still
    /// warming up), else the mean. What follows the rest is closer to its end than to
    /// its middle. Axis by axis, since carrying a trend along doubles the estimate's σ
    /// (√(1 + 3) for evenly spaced samples): one axis's chance 3σ slope must not cost
    /// the other two.
    pub fn gyro_bias_at_end(&self) -> Vector3<f64> {
        Vector3::from_fn(|i, _| {
            if self.drift_w[i].abs() > 3.0 * self.drift_w_sd[i] {
                self.mean_w[i] + self.drift_w[i] * (self.end - self.t_mean)
            } else {
                self.mean_w[i]
            }
        })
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

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_distr::{Distribution, StandardNormal};

    /// A 2 s rest at 200 Hz: rate `w0 + drift·t` plus white noise of σ `sd` (rad/s).
    fn rest(rng: &mut impl rand::Rng, w0: Vector3<f64>, drift: Vector3<f64>, sd: f64) -> Rest {
        let samples: Vec<Sample> = (0..400)
            .map(|k| {
                let t = k as f64 * 0.005;
                let noise = Vector3::from_fn(|_, _| {
                    let z: f64 = StandardNormal.sample(rng);
                    sd * z
                });
                Sample {
                    t,
                    f: Vector3::new(0.0, 0.0, 9.81),
                    w: w0 + drift * t + noise,
                }
            })
            .collect();
        Rest::of(&samples).unwrap()
    }

    #[test]
    fn a_warming_axis_is_carried_to_the_end_alone() {
        // x warms by 0.01 rad/s² (about 50σ of its slope); y and z are noise only.
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let w0 = Vector3::new(0.02, -0.01, 0.005);
        let r = rest(&mut rng, w0, Vector3::new(0.01, 0.0, 0.0), 1e-3);
        let b = r.gyro_bias_at_end();
        // The x slope's σ is 1.1e-4 rad/s², so the end's estimate is good to ~1e-4.
        assert!((b.x - (w0.x + 0.01 * r.end)).abs() < 5e-4, "{b}");
        for i in 1..3 {
            if r.drift_w[i].abs() <= 3.0 * r.drift_w_sd[i] {
                assert_eq!(b[i], r.mean_w[i], "axis {i}");
            }
        }
    }

    #[test]
    fn on_noise_alone_the_rest_end_bias_is_the_mean_but_for_chance_axes() {
        // 3000 still rests: an axis is carried along when its slope is beyond 3σ, by
        // chance on 0.27 % of axes (binomial: 24 ± 5 of 9000), and alone: some rests
        // have one axis carried and not the others. Over all axes the RMS error stays
        // within 10 % of the mean's σ/√n.
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let (sd, n) = (1e-3, 400.0f64);
        let (mut carried, mut sum_sq, mut mixed) = (0, 0.0, 0);
        for _ in 0..3000 {
            let r = rest(&mut rng, Vector3::zeros(), Vector3::zeros(), sd);
            let b = r.gyro_bias_at_end();
            let moved: Vec<bool> = (0..3).map(|i| b[i] != r.mean_w[i]).collect();
            carried += moved.iter().filter(|&&m| m).count();
            mixed += usize::from(moved.iter().any(|&m| m) && !moved.iter().all(|&m| m));
            sum_sq += b.norm_squared();
        }
        assert!((9..=45).contains(&carried), "{carried} axes carried along");
        assert!(
            mixed > 0,
            "no rest had one axis carried along and not the others"
        );
        let rms = (sum_sq / 9000.0).sqrt();
        let expected = sd / n.sqrt();
        assert!(
            (rms / expected - 1.0).abs() < 0.1,
            "{rms:e} against {expected:e}"
        );
    }
}
