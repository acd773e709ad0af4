//! Gaps in a table's time stamps, watched as the rows are read: a step longer than
//! [`GAP_FACTOR`] times the record's own interval (the median of its first steps) is a
//! gap: samples lost by the logger, or two recordings joined. The tools that carry a
//! state from sample to sample (attitude, position, a filter) join its two sides as if
//! nothing happened between, so they say how many there were.

/// A step longer than this many intervals is a gap (the threshold `imu-capture` uses).
pub const GAP_FACTOR: f64 = crate::capture::timing::GAP_FACTOR;

/// Steps whose median sets the interval.
const FIRST_STEPS: usize = 15;

/// The gaps among the steps seen so far.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Gaps {
    /// The first steps, s, each with the time stamp that ends it, s.
    first: [(f64, f64); FIRST_STEPS],
    seen: usize,
    /// The record's interval, s: the median of its first steps, once there are enough.
    pub interval: Option<f64>,
    /// Gaps found.
    pub count: u64,
    /// The longest gap, s, and the time stamp that ends it, s.
    pub longest: Option<(f64, f64)>,
}

impl Gaps {
    /// Takes the step `dt` (s) that ends at time stamp `t` (s).
    #[inline]
    pub fn step(&mut self, dt: f64, t: f64) {
        match self.interval {
            Some(interval) => {
                if dt > GAP_FACTOR * interval {
                    self.gap(dt, t);
                }
            }
            None => {
                self.first[self.seen] = (dt, t);
                self.seen += 1;
                if self.seen == FIRST_STEPS {
                    let mut steps = self.first.map(|(d, _)| d);
                    steps.sort_unstable_by(f64::total_cmp);
                    let interval = steps[FIRST_STEPS / 2];
                    self.interval = Some(interval);
                    for (d, t) in self.first {
                        if d > GAP_FACTOR * interval {
                            self.gap(d, t);
                        }
                    }
                }
            }
        }
    }

    fn gap(&mut self, dt: f64, t: f64) {
        self.count += 1;
        if self.longest.is_none_or(|(d, _)| dt > d) {
            self.longest = Some((dt, t));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_beyond_five_intervals_are_counted_from_the_first() {
        let mut g = Gaps::default();
        let mut t = 0.0;
        // A gap among the first steps, at 0.02 s, before the interval is known.
        for k in 1..=300 {
            let dt = match k {
                3 => 0.05,
                100 => 2.0,
                200 => 0.024, // under 5 intervals: jitter, not a gap
                250 => 0.3,
                _ => 0.005,
            };
            t += dt;
            g.step(dt, t);
        }
        assert_eq!(g.interval, Some(0.005));
        assert_eq!(g.count, 3);
        let (d, at) = g.longest.unwrap();
        assert_eq!(d, 2.0);
        assert!((at - (99.0 * 0.005 + 0.045 + 2.0)).abs() < 1e-9, "{at}");
        let mut short = Gaps::default();
        short.step(1.0, 1.0);
        assert_eq!((short.interval, short.count), (None, 0));
    }
}
