//! The navigator set up from the initial rest: the plain strapdown with the rest's
//! biases removed, or the zero-velocity aided filter started at the rest with its
//! levelled initial covariance.
//!
//! ```
//! use imukit::nav::navigator::{Aided, Config, Navigator};
//! use imukit::nav::rest::Rest;
//! use imukit::nav::zupt::Sample;
//! use imukit::sensor::Sample as Reading;
//! use nalgebra::Vector3;
//!
//! // Two seconds at rest, level, at 100 Hz: the aided navigator stays at the origin.
//! let f = Vector3::new(0.0, 0.0, 9.80665);
//! let readings: Vec<Reading> = (0..200)
//!     .map(|k| Reading { t: k as f64 * 0.01, f, w: Vector3::zeros() })
//!     .collect();
//! let rest = Rest::of(&readings[..100]).unwrap();
//! let config = Config { aided: Some(Aided::default()), ..Config::default() };
//! let mut nav = Navigator::new(&config, &rest, rest.level());
//! for r in &readings {
//!     let (state, sd) = nav.step(&Sample { t: r.t, f: r.f, w: r.w, still: true, attitude: None });
//!     assert!(state.p.norm() < 1e-9 && sd.is_some());
//! }
//! ```

use nalgebra::{UnitQuaternion, Vector3};

use super::eskf::{Filter, Mat15, Nominal, ProcessNoise, Vec15, idx};
use super::rest::Rest;
use super::smooth::position_velocity_sd;
use super::strapdown::{Method, State, Strapdown};
use super::zupt::{Aiding, Sample, Tracker};
use crate::sensor::{MPU9250_ACCEL_DENSITY, MPU9250_GYRO_DENSITY};

/// The zero-velocity aided filter's settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aided {
    /// Accelerometer white-noise σ per sample, m/s²; `None`: the rest's scatter.
    pub sigma_a: Option<f64>,
    /// Gyroscope white-noise σ per sample, rad/s; `None`: the rest's scatter.
    pub sigma_g: Option<f64>,
    /// Initial σ of the accelerometer bias across gravity, m/s².
    pub accel_bias_sd: f64,
    /// Accelerometer bias random walk, m/s²/√s.
    pub accel_bias_rw: f64,
    /// Gyroscope bias random walk, rad/s/√s.
    pub gyro_bias_rw: f64,
    /// σ of a zero-velocity pseudo-measurement, m/s.
    pub zupt_sd: f64,
    /// Zero angular rate at rest too.
    pub zaru: bool,
    /// σ of the flat-floor height at rest, m; `None`: no flat floor.
    pub level_sd: Option<f64>,
}

impl Default for Aided {
    /// The defaults of `imu-integrate --zupt`: a good calibration's accelerometer bias
    /// (0.03 m/s²), consumer-MEMS bias random walks, 0.01 m/s zero-velocity updates.
    fn default() -> Aided {
        Aided {
            sigma_a: None,
            sigma_g: None,
            accel_bias_sd: 0.03,
            accel_bias_rw: 1.5e-4,
            gyro_bias_rw: 7e-6,
            zupt_sd: 0.01,
            zaru: false,
            level_sd: None,
        }
    }
}

/// What the navigator integrates with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Config {
    /// Strapdown scheme of the free navigator (the aided one runs the quadratic).
    pub method: Method,
    /// Planar: vertical acceleration and velocity forced to zero (free navigator only).
    pub planar: bool,
    /// Gravity, m/s².
    pub g: f64,
    /// The aided filter; `None` for free inertial navigation.
    pub aided: Option<Aided>,
}

impl Default for Config {
    /// Free inertial navigation with the third-order scheme.
    fn default() -> Config {
        Config {
            method: Method::Quadratic,
            planar: false,
            g: crate::schema::STANDARD_GRAVITY,
            aided: None,
        }
    }
}

/// One sample at a time: the state, and σ of position and velocity when aided.
#[derive(Debug, Clone)]
pub enum Navigator {
    /// The plain strapdown, with the rest's biases removed from each sample.
    Free {
        /// The integrator.
        strapdown: Box<Strapdown>,
        /// Accelerometer offset removed, m/s².
        bias_a: Vector3<f64>,
        /// Gyro bias removed, rad/s.
        bias_g: Vector3<f64>,
    },
    /// The aided filter.
    Aided(Box<Tracker>),
}

impl Navigator {
    /// Starts at `rest` with attitude `q0` (the rest's levelling, or a given one).
    pub fn new(config: &Config, rest: &Rest, q0: UnitQuaternion<f64>) -> Navigator {
        match &config.aided {
            Some(a) => Navigator::Aided(Box::new(tracker(a, config.g, rest, q0))),
            None => Navigator::Free {
                strapdown: Box::new(Strapdown::new(config.method, config.g, q0, config.planar)),
                bias_a: rest.accel_offset(config.g),
                bias_g: rest.gyro_bias_at_end(),
            },
        }
    }

    /// Takes one sample; returns the state after it and, when aided, σ of position and
    /// velocity (m, m/s).
    pub fn step(&mut self, s: &Sample) -> (State, Option<[f64; 6]>) {
        match self {
            Navigator::Free {
                strapdown,
                bias_a,
                bias_g,
            } => {
                let f = s.f - *bias_a;
                let state = match &s.attitude {
                    Some(given) => strapdown.step_at(s.t, f, given.q),
                    None => strapdown.step(s.t, f, s.w - *bias_g),
                };
                (*state, None)
            }
            Navigator::Aided(t) => {
                t.step(s);
                (t.state().nav, Some(position_velocity_sd(t.covariance())))
            }
        }
    }
}

/// White-noise σ per sample of the accelerometer and gyro for the filter: given, the
/// rest's scatter (over at least 20 samples), or the MPU-9250 datasheet's at the rest's
/// rate (200 Hz when it spans no time).
pub fn white_noise(a: &Aided, rest: &Rest) -> (f64, f64) {
    let rate_sqrt = rest.rate().unwrap_or(200.0).sqrt();
    let from_rest = |sd: f64| (rest.samples >= 20 && sd > 0.0).then_some(sd);
    let sd_a = a
        .sigma_a
        .or(from_rest(rest.sd_a()))
        .unwrap_or(MPU9250_ACCEL_DENSITY * rate_sqrt);
    let sd_g = a
        .sigma_g
        .or(from_rest(rest.sd_g()))
        .unwrap_or(MPU9250_GYRO_DENSITY * rate_sqrt);
    (sd_a, sd_g)
}

/// The aided filter started at `rest` with attitude `q0`.
pub fn tracker(a: &Aided, g: f64, rest: &Rest, q0: UnitQuaternion<f64>) -> Tracker {
    let (sd_a, sd_g) = white_noise(a, rest);
    let rate_sqrt = rest.rate().unwrap_or(200.0).sqrt();
    let noise = ProcessNoise {
        accel: sd_a / rate_sqrt,
        gyro: sd_g / rate_sqrt,
        accel_bias: a.accel_bias_rw,
        gyro_bias: a.gyro_bias_rw,
    };
    let x = Nominal {
        nav: State::at_rest(q0),
        ba: rest.accel_offset(g),
        bg: rest.gyro_bias_at_end(),
    };
    let aiding = Aiding {
        zupt_sd: a.zupt_sd,
        zaru_sd: a.zaru.then_some(sd_g),
        level_sd: a.level_sd,
    };
    let cov = initial_covariance(g, &q0, a.accel_bias_sd, rest.samples, sd_a, sd_g);
    Tracker::new(Filter::new(x, cov, noise, g), aiding)
}

/// P₀ after levelling on a rest of `n` samples. A horizontal accelerometer bias u
/// (navigation frame, σ `accel_bias_sd`) tilts the levelled attitude so that the two
/// cancel at rest: δθ = (−u_y, u_x, 0)/g and δbₐ = Rᵀ(u_x, u_y, 0), fully correlated.
/// The rest's mean adds its own noise (σ²/n) to tilt, accelerometer and gyro bias.
pub fn initial_covariance(
    g: f64,
    q0: &UnitQuaternion<f64>,
    accel_bias_sd: f64,
    n: usize,
    sd_a: f64,
    sd_g: f64,
) -> Mat15 {
    let r = q0.to_rotation_matrix().into_inner();
    let mut cov = Mat15::zeros();
    for (ux, uy) in [(1.0, 0.0), (0.0, 1.0)] {
        let mut j = Vec15::zeros();
        j[idx::TH] = -uy / g;
        j[idx::TH + 1] = ux / g;
        let ba = r.transpose() * Vector3::new(ux, uy, 0.0);
        j.fixed_rows_mut::<3>(idx::BA).copy_from(&ba);
        cov += j * j.transpose() * (accel_bias_sd * accel_bias_sd);
    }
    let n = n as f64;
    let mean_var_a = sd_a * sd_a / n;
    for k in 0..3 {
        cov[(idx::P + k, idx::P + k)] += 1e-12;
        cov[(idx::V + k, idx::V + k)] += 1e-8;
        cov[(idx::BA + k, idx::BA + k)] += mean_var_a;
        cov[(idx::BG + k, idx::BG + k)] += sd_g * sd_g / n + 1e-14;
    }
    cov[(idx::TH, idx::TH)] += mean_var_a / (g * g);
    cov[(idx::TH + 1, idx::TH + 1)] += mean_var_a / (g * g);
    cov[(idx::TH + 2, idx::TH + 2)] += 1e-12;
    cov
}
