//! A static interval of a calibration recording (found by [`super::statics`]).

use serde::Serialize;

/// One static interval: sample indices `[start, end)` and its averages.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Interval {
    /// First sample.
    pub start: usize,
    /// One past the last sample.
    pub end: usize,
    /// Samples averaged (fewer than `end − start` when two intervals were merged).
    pub samples: usize,
    /// Start time, s.
    pub t_start: f64,
    /// End time, s.
    pub t_end: f64,
    /// Mean accelerometer output, input units.
    pub accel: [f64; 3],
    /// Mean gyroscope output, input units (zero when the input has no gyroscope).
    pub gyro: [f64; 3],
}

impl Interval {
    /// The samples `[start, end)` as one interval, with their mean outputs.
    pub fn over(
        t: &[f64],
        accel: [&[f64]; 3],
        gyro: Option<[&[f64]; 3]>,
        start: usize,
        end: usize,
    ) -> Interval {
        let mean = |x: &[f64]| x[start..end].iter().sum::<f64>() / (end - start).max(1) as f64;
        Interval {
            start,
            end,
            samples: end - start,
            t_start: t[start],
            t_end: t[end - 1],
            accel: accel.map(mean),
            gyro: gyro.map_or([0.0; 3], |g| g.map(mean)),
        }
    }
}
