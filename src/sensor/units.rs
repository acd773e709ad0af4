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
    let t: Vec<f64> = samples.iter().map(|s| s.t).collect();
    let norms: Vec<f64> = samples.iter().map(|s| s.f.norm()).collect();
    let peak = samples
        .iter()
        .map(|s| (s.w.amax(), s.t))
        .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a });
    clock_problem(&t)
        .or_else(|| accel_problem(norms))
        .or_else(|| gyro_problem(peak))
}

/// [`problem`] for a table read as columns: its time stamps and, when it has them,
/// its specific force (ax, ay, az) and rates (gx, gy, gz), each in time order.
pub fn problem_of_columns(
    t: &[f64],
    f: Option<[&[f64]; 3]>,
    w: Option<[&[f64]; 3]>,
) -> Option<UnitProblem> {
    clock_problem(t).or_else(|| sensor_problem(t, f, w))
}

/// [`problem_of_columns`] without the clock's test (for a table whose rate is given
/// apart from its time stamps).
pub fn sensor_problem(
    t: &[f64],
    f: Option<[&[f64]; 3]>,
    w: Option<[&[f64]; 3]>,
) -> Option<UnitProblem> {
    let norms = f.map(|[x, y, z]| {
        (0..t.len().min(x.len()).min(y.len()).min(z.len()))
            .map(|k| (x[k] * x[k] + y[k] * y[k] + z[k] * z[k]).sqrt())
            .collect()
    });
    let peak = w.map(|axes| {
        (0..t.len()).fold((0.0, 0.0), |a, k| {
            let r = axes
                .iter()
                .filter_map(|c| c.get(k))
                .fold(0.0f64, |m, v| m.max(v.abs()));
            if r > a.0 { (r, t[k]) } else { a }
        })
    });
    norms
        .and_then(accel_problem)
        .or_else(|| peak.and_then(gyro_problem))
}

/// Time stamps that step by more than [`MAX_INTERVAL`] a sample (median): not in
/// seconds.
pub fn clock_problem(t: &[f64]) -> Option<UnitProblem> {
    if t.len() < 2 {
        return None;
    }
    let interval = percentile(t.windows(2).map(|p| p[1] - p[0]).collect(), 0.5);
    (interval > MAX_INTERVAL).then_some(UnitProblem::SlowClock { interval })
}

/// A median specific-force magnitude near 1 (g) or above 30 g (counts).
fn accel_problem(norms: Vec<f64>) -> Option<UnitProblem> {
    if norms.is_empty() {
        return None;
    }
    let m = percentile(norms, 0.5);
    if (0.5..=2.0).contains(&m) {
        return Some(UnitProblem::AccelInG { median: m });
    }
    (m > 30.0 * G).then_some(UnitProblem::AccelCounts { median: m })
}

/// The largest |rate| and when it was reached, beyond [`GYRO_RANGE`].
fn gyro_problem((peak, t): (f64, f64)) -> Option<UnitProblem> {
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
    fn the_columns_tell_what_the_samples_tell() {
        let cases = [
            record(3.0, 1.0, 1.0, 1.0),
            record(3.0, 1000.0, 1.0, 1.0),
            record(3.0, 1.0, 1.0 / G, 1.0),
            record(3.0, 1.0, 16384.0 / G, 1.0),
            record(3.0, 1.0, 1.0, 1.0f64.to_degrees()),
        ];
        for samples in &cases {
            let t: Vec<f64> = samples.iter().map(|s| s.t).collect();
            let axis = |i: usize, of: fn(&Sample) -> Vector3<f64>| -> Vec<f64> {
                samples.iter().map(|s| of(s)[i]).collect()
            };
            let f: [Vec<f64>; 3] = std::array::from_fn(|i| axis(i, |s| s.f));
            let w: [Vec<f64>; 3] = std::array::from_fn(|i| axis(i, |s| s.w));
            let f = [&f[0][..], &f[1][..], &f[2][..]];
            let w = [&w[0][..], &w[1][..], &w[2][..]];
            assert_eq!(problem_of_columns(&t, Some(f), Some(w)), problem(samples));
        }
        // Without the accelerometer's columns, only the clock and the rates are told.
        let deg = &cases[4];
        let t: Vec<f64> = deg.iter().map(|s| s.t).collect();
        let gz: Vec<f64> = deg.iter().map(|s| s.w.z).collect();
        let zero = vec![0.0; t.len()];
        let told = problem_of_columns(&t, None, Some([&zero, &zero, &gz]));
        assert!(
            matches!(told, Some(UnitProblem::GyroTooFast { .. })),
            "{told:?}"
        );
        assert_eq!(problem_of_columns(&t, None, None), None);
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
