//! Whether a table is in the canonical units at all (t in s, specific force in m/s²,
//! rates in rad/s). Three mistakes leave every value well formed: time in ms (or µs,
//! ns), specific force in g (or raw counts), rates in °/s (or counts). Each is told
//! from what no IMU in the canonical units records: fewer than one sample a second, a
//! median specific force near 1 or above 30 g, a rate beyond 4000 °/s.

use std::fmt;

use super::Sample;
use super::stillness::percentile;

/// The widest range of any gyroscope, rad/s (4000 °/s; MEMS parts stop at 2000 or
/// 4000 °/s). Rows beyond `table::imu::MAX_RATE` (10⁴ rad/s) are refused one by one as corrupt;
/// this tells a whole record's unit from its first seconds.
pub const GYRO_RANGE: f64 = 4000.0 * std::f64::consts::PI / 180.0;

/// A median sample interval above this, in the table's time unit, is not seconds.
pub const MAX_INTERVAL: f64 = 1.0;

/// A gyro's white-noise density at rest above this, °/s/√Hz, is 30× the MPU-9250's
/// (0.01 °/s/√Hz): more like rates in °/s than a gyroscope in rad/s.
pub const SUSPECT_GYRO_DENSITY: f64 = 0.3;

/// Standard gravity, m/s², for the accelerometer's bounds.
const G: f64 = crate::schema::STANDARD_GRAVITY;

/// A column group that is not in its canonical unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum UnitProblem {
    /// The median interval between samples, in the table's time unit.
    SlowClock {
        /// Median of t\[k+1\] − t\[k\].
        interval: f64,
    },
    /// The median magnitude of the specific force is near 1: g, not m/s².
    AccelInG {
        /// Median of |f| in the table's unit.
        median: f64,
    },
    /// The median magnitude of the specific force is above 30 g: raw counts.
    AccelCounts {
        /// Median of |f| in the table's unit.
        median: f64,
    },
    /// A rate beyond [`GYRO_RANGE`]: °/s or counts, not rad/s.
    GyroTooFast {
        /// The largest |rate| of any axis, in the table's unit.
        peak: f64,
        /// When it was reached, in the table's time unit.
        t: f64,
    },
}

impl fmt::Display for UnitProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            UnitProblem::SlowClock { interval } => {
                let unit = if interval <= 2e3 {
                    "ms"
                } else if interval <= 2e6 {
                    "us"
                } else {
                    "ns"
                };
                write!(
                    f,
                    "t steps by {interval} a sample (median): in seconds that is {:.3} Hz, \
                     slower than any IMU; t looks like {unit} (imu-capture --scale t={unit} converts)",
                    1.0 / interval
                )
            }
            UnitProblem::AccelInG { median } => write!(
                f,
                "the specific force has a median magnitude of {median:.4}: g, not m/s² \
                 (imu-capture --scale ax=g,ay=g,az=g converts)"
            ),
            UnitProblem::AccelCounts { median } => write!(
                f,
                "the specific force has a median magnitude of {median:.0}, above 30 g in \
                 m/s²: raw counts? (imu-capture --format arduino7, or --scale ax=…,ay=…,az=… \
                 in m/s² a count, converts)"
            ),
            UnitProblem::GyroTooFast { peak, t } => write!(
                f,
                "the rate reaches {peak:.1} rad/s at t = {t}, beyond any gyroscope's range \
                 (4000 °/s = {GYRO_RANGE:.1} rad/s): °/s or counts, not rad/s? \
                 (imu-capture --scale gx=deg/s,gy=deg/s,gz=deg/s converts)"
            ),
        }
    }
}

/// The first unit problem `samples` (a record's first seconds, in time order) show.
/// An accelerometer that reads nothing (all zeros, a gyro-only table) is not one.
pub fn problem(samples: &[Sample]) -> Option<UnitProblem> {
    if samples.len() >= 2 {
        let steps: Vec<f64> = samples.windows(2).map(|p| p[1].t - p[0].t).collect();
        let interval = percentile(steps, 0.5);
        if interval > MAX_INTERVAL {
            return Some(UnitProblem::SlowClock { interval });
        }
    }
    let norms: Vec<f64> = samples.iter().map(|s| s.f.norm()).collect();
    if !norms.is_empty() {
        let m = percentile(norms, 0.5);
        if (0.5..=2.0).contains(&m) {
            return Some(UnitProblem::AccelInG { median: m });
        }
        if m > 30.0 * G {
            return Some(UnitProblem::AccelCounts { median: m });
        }
    }
    let (peak, t) = samples
        .iter()
        .map(|s| (s.w.amax(), s.t))
        .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a });
    (peak > GYRO_RANGE).then_some(UnitProblem::GyroTooFast { peak, t })
}

/// The gyro's white-noise density, °/s/√Hz, of a rest with per-sample σ `sd` (rad/s)
/// at `rate` Hz (σ = density·√rate, the Kalibr convention), when it is above
/// [`SUSPECT_GYRO_DENSITY`]; `None` otherwise.
pub fn suspect_gyro_density(sd: f64, rate: f64) -> Option<f64> {
    let density = sd.to_degrees() / rate.sqrt();
    (density > SUSPECT_GYRO_DENSITY).then_some(density)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    /// 200 Hz at rest, level, with a turn about z at `rate` rad/s from 1 s on; times,
    /// specific force and rates multiplied by `t`, `f` and `w`.
    fn record(rate: f64, t: f64, f: f64, w: f64) -> Vec<Sample> {
        (0..400)
            .map(|k| {
                let s = k as f64 * 0.005;
                let turn = if s >= 1.0 { rate } else { 0.0 };
                Sample {
                    t: s * t,
                    f: Vector3::new(0.01, -0.02, G) * f,
                    w: Vector3::new(0.001, 0.0, turn) * w,
                }
            })
            .collect()
    }

    #[test]
    fn each_mistake_is_told_and_the_canonical_units_pass() {
        assert_eq!(problem(&record(3.0, 1.0, 1.0, 1.0)), None);
        // A gyro-only table, and one sample, are not problems.
        assert_eq!(problem(&record(3.0, 1.0, 0.0, 1.0)), None);
        assert_eq!(problem(&record(3.0, 1.0, 1.0, 1.0)[..1]), None);
        let ms = problem(&record(3.0, 1000.0, 1.0, 1.0));
        assert!(
            matches!(ms, Some(UnitProblem::SlowClock { interval }) if (interval - 5.0).abs() < 1e-9)
        );
        assert!(ms.unwrap().to_string().contains("t=ms"));
        let us = problem(&record(3.0, 1e6, 1.0, 1.0)).unwrap();
        assert!(us.to_string().contains("t=us"), "{us}");
        let g = problem(&record(3.0, 1.0, 1.0 / G, 1.0));
        assert!(matches!(g, Some(UnitProblem::AccelInG { median }) if (median - 1.0).abs() < 1e-3));
        let counts = problem(&record(3.0, 1.0, 16384.0 / G, 1.0));
        assert!(matches!(counts, Some(UnitProblem::AccelCounts { .. })));
        // 3 rad/s read in °/s is 172 "rad/s"; 1 rad/s in °/s (57) is within any range.
        let deg = problem(&record(3.0, 1.0, 1.0, 1.0f64.to_degrees()));
        assert!(
            matches!(deg, Some(UnitProblem::GyroTooFast { peak, t }) if (peak - 171.887).abs() < 1e-2 && t == 1.0),
            "{deg:?}"
        );
        assert_eq!(problem(&record(1.0, 1.0, 1.0, 1.0f64.to_degrees())), None);
    }

    #[test]
    fn a_noisy_rest_in_degrees_is_suspected() {
        // The MPU-9250's 0.01 °/s/√Hz at 200 Hz: σ = 0.141 °/s, in rad/s 2.47e-3.
        let sd = 0.01f64.to_radians() * 200f64.sqrt();
        assert_eq!(suspect_gyro_density(sd, 200.0), None);
        // The same numbers read as rad/s: 57× the density.
        let d = suspect_gyro_density(sd.to_degrees(), 200.0).unwrap();
        assert!((d - 0.573).abs() < 1e-3, "{d}");
    }
}
