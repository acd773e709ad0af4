//! Sample times: a nominal rate, optionally with the jitter of a polled logger loop.

use rand::Rng;
use rand_distr::StandardNormal;

/// Produces sample times. Without jitter t_k = k/rate; with jitter the intervals are
/// whole microseconds accumulated as integers. Either way `imu-capture` accumulates the
/// written dt column to the same times (exactly when 1000/rate ms has at most 6
/// decimals, e.g. 200 or 400 Hz).
#[derive(Debug, Clone)]
pub struct SampleClock {
    nominal_ms: f64,
    jitter_ms: f64,
}

impl SampleClock {
    /// `rate` Hz with interval standard deviation `jitter` s (0: none).
    pub fn new(rate: f64, jitter: f64) -> Self {
        SampleClock {
            nominal_ms: 1000.0 / rate,
            jitter_ms: jitter * 1000.0,
        }
    }

    /// The nominal interval, ms.
    pub fn nominal_ms(&self) -> f64 {
        self.nominal_ms
    }

    /// True when intervals are drawn at random.
    pub fn jittered(&self) -> bool {
        self.jitter_ms > 0.0
    }

    /// The next jittered interval in whole microseconds, drawn from `rng` and kept
    /// within [0.25, 4] × nominal (a `micros()` clock of a polled loop).
    pub fn next_us(&self, rng: &mut impl Rng) -> i64 {
        let n: f64 = rng.sample(StandardNormal);
        let dt = (self.nominal_ms + self.jitter_ms * n)
            .clamp(0.25 * self.nominal_ms, 4.0 * self.nominal_ms);
        (dt * 1000.0).round().max(1.0) as i64
    }
}
