//! What a sensor is: the error parameters of each triad (thesis 3.2), the presets and
//! datasheet figures, and the `imukit.sensor.v1` file.
//!
//! Each triad outputs V = S⁻¹A + O + b(t) + w (the thesis's A = S(V − O), eq. 3.3, plus a
//! drifting bias and white noise); the simulator of these errors is
//! [`sim::sensor`](crate::sim::sensor).

use std::collections::BTreeMap;

use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};

use super::ranges::{AccelRange, GyroRange};
use crate::document::{self, Document};
use crate::error::{Error, Result};
use crate::schema::STANDARD_GRAVITY;

/// The `format` field of a sensor file.
pub const SENSOR_FORMAT: &str = "imukit.sensor.v1";

/// Error parameters of one 3-axis sensor, in SI units of its quantity
/// (m/s² for the accelerometer, rad/s for the gyroscope).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TriadParams {
    /// Scale/cross-axis matrix of A = S(V − O) (thesis eq. 3.3); symmetric in the thesis.
    #[serde(rename = "S")]
    pub s: [[f64; 3]; 3],
    /// Offset O, units.
    #[serde(rename = "O")]
    pub o: [f64; 3],
    /// White-noise density, units/√Hz (σ per sample = density·√rate).
    pub noise_density: f64,
    /// Steady-state σ of the Gauss–Markov bias, units (0: none).
    pub bias_instability: f64,
    /// Correlation time of the Gauss–Markov bias, s.
    pub bias_tau: f64,
    /// Density of the bias random walk, units/s/√Hz (0: none).
    pub random_walk: f64,
    /// Saturation level, units (0: unlimited).
    pub full_scale: f64,
    /// Quantisation step, units per count (0: no quantisation).
    pub lsb: f64,
}

/// Every parameter of a simulated IMU: the `imukit.sensor.v1` file that `--params`
/// writes and `--sensor FILE.json` reads.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SensorParams {
    /// Always `imukit.sensor.v1`.
    pub format: String,
    /// Preset name or a label.
    pub name: String,
    /// Gravity, m/s².
    pub g: f64,
    /// Accelerometer, m/s².
    pub accel: TriadParams,
    /// Gyroscope, rad/s.
    pub gyro: TriadParams,
    /// Standard deviation of the sample interval, s (0: a perfect clock).
    pub jitter: f64,
    /// Units of every field, for the reader of the file (text per field name).
    #[serde(default)]
    pub units: BTreeMap<String, String>,
}

impl Document for SensorParams {
    const FORMAT: &'static str = SENSOR_FORMAT;
}

/// The built-in sensors.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum Preset {
    /// No errors at all: exact specific force and rate, no quantisation.
    Ideal,
    /// MPU-9250 noise, with the thesis's own calibration results as errors
    /// (S and O of its Table 3.2, gyro offsets of its Table 3.3).
    Mpu9250,
    /// MPU-9250 noise with only what a good calibration leaves (mg, 0.01 °/s, 0.1 %).
    #[cfg_attr(feature = "cli", value(name = "mpu9250-calibrated"))]
    Mpu9250Calibrated,
}

const DEG: f64 = std::f64::consts::PI / 180.0;
/// MPU-9250 datasheet accelerometer noise, 300 µg/√Hz, in m/s²/√Hz.
pub const MPU9250_ACCEL_DENSITY: f64 = 300e-6 * STANDARD_GRAVITY;
/// MPU-9250 datasheet gyroscope noise, 0.01 °/s/√Hz, in rad/s/√Hz.
pub const MPU9250_GYRO_DENSITY: f64 = 0.01 * DEG;

fn identity() -> [[f64; 3]; 3] {
    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
}

fn units() -> BTreeMap<String, String> {
    [
        ("g", "m/s^2"),
        (
            "accel",
            "S dimensionless (A = S(V - O)); O, bias_instability, full_scale, lsb in m/s^2; \
             noise_density m/s^2/sqrt(Hz); random_walk m/s^3/sqrt(Hz); bias_tau s",
        ),
        (
            "gyro",
            "S dimensionless (w = S(V - O)); O, bias_instability, full_scale, lsb in rad/s; \
             noise_density rad/s/sqrt(Hz); random_walk rad/s^2/sqrt(Hz); bias_tau s",
        ),
        ("jitter", "s (standard deviation of the sample interval)"),
        (
            "discrete_noise",
            "sigma per sample = noise_density * sqrt(rate) (Kalibr convention)",
        ),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_string(), v.to_string()))
    .collect()
}

impl SensorParams {
    /// The parameters of `preset` for the given ranges and gravity.
    ///
    /// Bias instability and random walk are not in the MPU-9250 datasheet: the presets use
    /// figures typical of consumer MEMS (accelerometer 1e-3 m/s², τ = 100 s, 5e-5 m/s³/√Hz;
    /// gyroscope 5e-5 rad/s ≈ 10 °/h, τ = 100 s, 1e-6 rad/s²/√Hz).
    pub fn preset(preset: Preset, accel: AccelRange, gyro: GyroRange, g: f64) -> Self {
        let a_lsb = accel.si_per_count(g);
        let g_lsb = gyro.si_per_count();
        let a_fs = accel.full_scale_g() * g;
        let g_fs = gyro.full_scale_dps() * DEG;
        let noisy = |s, o, density, bi, rw, fs, lsb| TriadParams {
            s,
            o,
            noise_density: density,
            bias_instability: bi,
            bias_tau: 100.0,
            random_walk: rw,
            full_scale: fs,
            lsb,
        };
        let (name, a, w) = match preset {
            Preset::Ideal => {
                let exact = TriadParams {
                    s: identity(),
                    o: [0.0; 3],
                    noise_density: 0.0,
                    bias_instability: 0.0,
                    bias_tau: 100.0,
                    random_walk: 0.0,
                    full_scale: 0.0,
                    lsb: 0.0,
                };
                ("ideal", exact.clone(), exact)
            }
            Preset::Mpu9250 => {
                // Thesis Table 3.2 (Sxx Syy Szz Sxy Sxz Syz; eq. 3.8 prints Sxz as 0.0185,
                // the table's 0.0108 is used) and O in counts at 16384 LSB/g.
                let s = [
                    [1.0928, 0.0158, 0.0108],
                    [0.0158, 1.0400, 0.0185],
                    [0.0108, 0.0185, 1.0893],
                ];
                let o_counts = [-158.9248, 3.2768, 26.2144];
                let o = o_counts.map(|c| c * g / 16384.0);
                // Thesis Table 3.3: gyro offsets in counts at 131 LSB/(°/s); S = I (eq. 3.9).
                let og = [50.22, -167.16, -155.86].map(|c: f64| c / 131.0 * DEG);
                (
                    "mpu9250",
                    noisy(s, o, MPU9250_ACCEL_DENSITY, 1e-3, 5e-5, a_fs, a_lsb),
                    noisy(
                        identity(),
                        og,
                        MPU9250_GYRO_DENSITY,
                        5e-5,
                        1e-6,
                        g_fs,
                        g_lsb,
                    ),
                )
            }
            Preset::Mpu9250Calibrated => {
                let s = [
                    [1.001, 0.0005, -0.0003],
                    [0.0005, 0.9992, 0.0004],
                    [-0.0003, 0.0004, 1.0012],
                ];
                let o = [3e-3 * g, -2e-3 * g, 4e-3 * g];
                let sg = [
                    [0.9993, 0.0004, 0.0],
                    [0.0004, 1.0008, -0.0003],
                    [0.0, -0.0003, 1.0005],
                ];
                let og = [0.03 * DEG, -0.02 * DEG, 0.04 * DEG];
                (
                    "mpu9250-calibrated",
                    noisy(s, o, MPU9250_ACCEL_DENSITY, 1e-3, 5e-5, a_fs, a_lsb),
                    noisy(sg, og, MPU9250_GYRO_DENSITY, 5e-5, 1e-6, g_fs, g_lsb),
                )
            }
        };
        SensorParams {
            format: SENSOR_FORMAT.to_string(),
            name: name.to_string(),
            g,
            accel: a,
            gyro: w,
            jitter: 0.0,
            units: units(),
        }
    }

    /// Reads a sensor file, checking its format tag and values.
    pub fn from_json(text: &str, what: &str) -> Result<Self> {
        let p: SensorParams = document::parse(text, what)?;
        for (label, t) in [("accel", &p.accel), ("gyro", &p.gyro)] {
            let m = Matrix3::from_fn(|i, j| t.s[i][j]);
            if !m.iter().chain(t.o.iter()).all(|v| v.is_finite()) || m.try_inverse().is_none() {
                return Err(Error::input(format!(
                    "{what}: {label}.S must be finite and invertible"
                )));
            }
            let nonneg = [
                t.noise_density,
                t.bias_instability,
                t.random_walk,
                t.full_scale,
                t.lsb,
            ];
            if nonneg.iter().any(|v| !(v.is_finite() && *v >= 0.0))
                || t.bias_tau.is_nan()
                || t.bias_tau <= 0.0
            {
                return Err(Error::input(format!(
                    "{what}: {label} noise terms, full_scale and lsb must be ≥ 0 and bias_tau > 0"
                )));
            }
        }
        if p.g.is_nan() || p.g <= 0.0 || p.jitter.is_nan() || p.jitter < 0.0 {
            return Err(Error::input(format!(
                "{what}: g must be > 0 and jitter ≥ 0"
            )));
        }
        Ok(p)
    }
}
