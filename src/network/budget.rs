//! The dead-reckoning error budget of free inertial navigation, per error term, for one
//! sensor and for an array of N (single axis, small angles, no Schuler feedback; e.g.
//! Groves, "Principles of GNSS, Inertial, and Multisensor Integrated Navigation
//! Systems", 2nd ed., §14.2; Woodman, "An introduction to inertial navigation", 2007).
//!
//! After T seconds the horizontal position error has the σ of each independent term:
//! velocity random walk N_a·T^1.5/√3, accelerometer bias b_a·T²/2, angle random walk
//! through tilt g·N_g·T^2.5/√20, gyro bias through tilt g·b_g·T³/6, accelerometer
//! rate random walk K_a·T^2.5/√20, gyro rate random walk through tilt g·K_g·T^3.5/√252.
//! Averaging N sensors divides the white and random-walk terms by √N; a bias shared by
//! all sensors does not average away.

use serde::{Deserialize, Serialize};

/// The noise model of one sensor (densities and residual biases).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct NoiseModel {
    /// Accelerometer white noise N_a, m/s²/√Hz.
    pub na: f64,
    /// Gyroscope white noise N_g, rad/s/√Hz.
    pub ng: f64,
    /// Accelerometer rate random walk K_a, m/s³/√Hz.
    pub ka: f64,
    /// Gyroscope rate random walk K_g, rad/s²/√Hz.
    pub kg: f64,
    /// Residual accelerometer bias b_a (σ), m/s².
    pub ba: f64,
    /// Residual gyroscope bias b_g (σ), rad/s.
    pub bg: f64,
    /// True when the biases are common to all sensors of an array.
    pub shared_bias: bool,
}

/// The error terms, in the order of [`Term::ALL`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Term {
    /// Accelerometer white noise.
    VelocityRandomWalk,
    /// Accelerometer bias.
    AccelBias,
    /// Gyro white noise, through tilt.
    AngleRandomWalk,
    /// Gyro bias, through tilt.
    GyroBias,
    /// Accelerometer bias random walk.
    AccelRateRandomWalk,
    /// Gyro bias random walk, through tilt.
    GyroRateRandomWalk,
}

impl Term {
    /// Every term.
    pub const ALL: [Term; 6] = [
        Term::VelocityRandomWalk,
        Term::AccelBias,
        Term::AngleRandomWalk,
        Term::GyroBias,
        Term::AccelRateRandomWalk,
        Term::GyroRateRandomWalk,
    ];

    /// The term's key in reports and table headers (`velocity_random_walk`).
    pub fn key(self) -> &'static str {
        match self {
            Term::VelocityRandomWalk => "velocity_random_walk",
            Term::AccelBias => "accel_bias",
            Term::AngleRandomWalk => "angle_random_walk",
            Term::GyroBias => "gyro_bias",
            Term::AccelRateRandomWalk => "accel_rate_random_walk",
            Term::GyroRateRandomWalk => "gyro_rate_random_walk",
        }
    }

    /// A short name for tables.
    pub fn name(self) -> &'static str {
        match self {
            Term::VelocityRandomWalk => "velocity random walk (N_a)",
            Term::AccelBias => "accelerometer bias (b_a)",
            Term::AngleRandomWalk => "angle random walk via tilt (N_g)",
            Term::GyroBias => "gyro bias via tilt (b_g)",
            Term::AccelRateRandomWalk => "accelerometer rate random walk (K_a)",
            Term::GyroRateRandomWalk => "gyro rate random walk via tilt (K_g)",
        }
    }

    /// True for the terms an array averages (white noise and random walks; biases only
    /// when independent).
    pub fn averages(self, model: &NoiseModel) -> bool {
        !matches!(self, Term::AccelBias | Term::GyroBias) || !model.shared_bias
    }

    /// σ of the horizontal position error of one sensor after `t` seconds, m.
    pub fn position_sd(self, m: &NoiseModel, g: f64, t: f64) -> f64 {
        match self {
            Term::VelocityRandomWalk => m.na * t.powf(1.5) / 3f64.sqrt(),
            Term::AccelBias => m.ba * t * t / 2.0,
            Term::AngleRandomWalk => g * m.ng * t.powf(2.5) / 20f64.sqrt(),
            Term::GyroBias => g * m.bg * t.powi(3) / 6.0,
            Term::AccelRateRandomWalk => m.ka * t.powf(2.5) / 20f64.sqrt(),
            Term::GyroRateRandomWalk => g * m.kg * t.powf(3.5) / 252f64.sqrt(),
        }
    }

    /// σ of the tilt (attitude) error of one sensor after `t` seconds, rad; the
    /// accelerometer terms do not enter it.
    pub fn attitude_sd(self, m: &NoiseModel, t: f64) -> f64 {
        match self {
            Term::AngleRandomWalk => m.ng * t.sqrt(),
            Term::GyroBias => m.bg * t,
            Term::GyroRateRandomWalk => m.kg * t.powf(1.5) / 3f64.sqrt(),
            _ => 0.0,
        }
    }
}

/// One line of the budget.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Line {
    /// The term.
    pub term: Term,
    /// σ for one sensor.
    pub one: f64,
    /// σ for N sensors.
    pub array: f64,
}

/// The budget of every term for one sensor and for `n`, with their root sum of squares.
pub fn budget(model: &NoiseModel, n: usize, sd: impl Fn(Term) -> f64) -> (Vec<Line>, f64, f64) {
    let root_n = (n.max(1) as f64).sqrt();
    let lines: Vec<Line> = Term::ALL
        .iter()
        .map(|&term| {
            let one = sd(term);
            let array = if term.averages(model) {
                one / root_n
            } else {
                one
            };
            Line { term, one, array }
        })
        .collect();
    let rss = |f: fn(&Line) -> f64| lines.iter().map(|l| f(l).powi(2)).sum::<f64>().sqrt();
    let one = rss(|l| l.one);
    let array = rss(|l| l.array);
    (lines, one, array)
}

/// The smallest N whose total σ meets `target`, or `None` when the terms that do not
/// average already exceed it. Total² = S/N + C, so N = ⌈S/(target² − C)⌉.
pub fn smallest_n(model: &NoiseModel, target: f64, sd: impl Fn(Term) -> f64) -> Option<usize> {
    let (mut s, mut c) = (0.0, 0.0);
    for term in Term::ALL {
        let v = sd(term).powi(2);
        if term.averages(model) { s += v } else { c += v }
    }
    let room = target * target - c;
    if room <= 0.0 {
        return None;
    }
    Some(((s / room).ceil() as usize).max(1))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mpu() -> NoiseModel {
        NoiseModel {
            na: 300e-6 * 9.80665,
            ng: 0.01f64.to_radians(),
            ka: 0.0,
            kg: 0.0,
            ba: 0.0,
            bg: 0.0,
            shared_bias: false,
        }
    }

    #[test]
    fn the_mpu9250_white_noise_budget_of_the_issue() {
        let m = mpu();
        let g = 9.80665;
        let (lines, one, _) = budget(&m, 1, |t| t.position_sd(&m, g, 10.0));
        assert!((lines[0].one - 0.0537).abs() < 5e-4, "{}", lines[0].one);
        assert!((lines[2].one - 0.121).abs() < 1e-3, "{}", lines[2].one);
        assert!((one - 0.132).abs() < 1e-3, "{one}");
        let n = smallest_n(&m, 0.01, |t| t.position_sd(&m, g, 10.0)).unwrap();
        assert!((170..=180).contains(&n), "{n}");
    }

    #[test]
    fn keys_are_the_serialised_names() {
        for t in Term::ALL {
            assert_eq!(serde_json::to_value(t).unwrap(), t.key());
        }
    }

    #[test]
    fn a_shared_bias_can_make_the_target_unreachable() {
        let mut m = mpu();
        m.ba = 0.01; // 1 mg: 0.5 m after 10 s
        m.shared_bias = true;
        let g = 9.80665;
        assert_eq!(smallest_n(&m, 0.1, |t| t.position_sd(&m, g, 10.0)), None);
        m.shared_bias = false;
        assert!(smallest_n(&m, 0.1, |t| t.position_sd(&m, g, 10.0)).is_some());
    }
}
