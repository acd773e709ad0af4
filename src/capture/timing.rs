//! Sample-timing bookkeeping for a capture: rate, duplicated stamps, steps back, gaps.

use std::hash::{BuildHasherDefault, Hasher};

/// How many leading intervals set the reference dt for gap detection.
const REFERENCE_INTERVALS: usize = 255;
/// An interval longer than this many reference dts is reported as a gap.
pub const GAP_FACTOR: f64 = 5.0;

/// Counts of the intervals, exact to a quantum that coarsens (×10) whenever more than
/// [`DISTINCT`] different values are held: the median of a whole capture in bounded
/// memory, exact for the few distinct intervals a logger loop produces.
#[derive(Debug, Clone, Default)]
pub struct Intervals {
    counts: std::collections::HashMap<i64, u64, BuildHasherDefault<KeyHasher>>,
    /// Quantum, ns.
    quantum: i64,
    total: u64,
    /// The latest run of equal keys, not yet in `counts`: (key, intervals). A logger's
    /// intervals mostly repeat, and counting a run costs a comparison where the map
    /// costs a hash and a probe (a tenth of a canonical passthrough's calling thread).
    run: (i64, u64),
}

/// Hashes an interval key (ns over the quantum) with one multiplication: the keys
/// are few and come from a clock, not an adversary, and SipHash cost 4 % of a capture.
#[derive(Debug, Clone, Copy, Default)]
struct KeyHasher(u64);

impl Hasher for KeyHasher {
    fn finish(&self) -> u64 {
        // The product's high bits are its well-mixed ones; the table indexes by
        // the low ones.
        self.0.rotate_left(26)
    }

    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b));
        }
    }

    fn write_u64(&mut self, v: u64) {
        self.0 = (self.0.rotate_left(5) ^ v).wrapping_mul(0x9e37_79b9_7f4a_7c15);
    }

    fn write_i64(&mut self, v: i64) {
        self.write_u64(v as u64);
    }
}

/// Distinct interval values held before the quantum coarsens.
pub const DISTINCT: usize = 4096;

impl Intervals {
    /// Counts one interval (s, positive).
    pub fn push(&mut self, dt: f64) {
        if self.quantum == 0 {
            self.quantum = 1;
        }
        let ns = round_non_negative(dt * 1e9);
        self.total += 1;
        if self.run.1 > 0 && ns / self.quantum == self.run.0 {
            self.run.1 += 1;
            return;
        }
        self.end_run();
        self.run = (ns / self.quantum, 1);
    }

    /// Moves the run into the counts, coarsening them if they grow too many. Adding a
    /// run at once leaves the counts and the quantum as adding its intervals one by one
    /// would: the run's later intervals only add to the entry the first one made, and
    /// keys are non-negative, so `ns / (10 q) == (ns / q) / 10`.
    fn end_run(&mut self) {
        let (key, n) = std::mem::take(&mut self.run);
        if n == 0 {
            return;
        }
        *self.counts.entry(key).or_default() += n;
        while self.counts.len() > DISTINCT {
            self.quantum *= 10;
            let old = std::mem::take(&mut self.counts);
            for (k, c) in old {
                *self.counts.entry(k / 10).or_default() += c;
            }
        }
    }

    /// The median interval, s (the mean of the two middle ones for an even count).
    pub fn median(&self) -> Option<f64> {
        if self.total == 0 {
            return None;
        }
        if self.run.1 > 0 {
            // The run may be the value that coarsens the counts.
            let mut all = self.clone();
            all.end_run();
            return all.median();
        }
        let mut keys: Vec<(&i64, &u64)> = self.counts.iter().collect();
        keys.sort_unstable();
        let value = |k: i64| ((k * self.quantum) as f64 + (self.quantum - 1) as f64 / 2.0) * 1e-9;
        // The (total + 1)/2-th and (total + 2)/2-th smallest, counting from 1.
        let (lo, hi) = (self.total.div_ceil(2), (self.total + 2) / 2);
        let (mut at_lo, mut at_hi) = (None, None);
        let mut seen = 0;
        for (k, c) in keys {
            seen += c;
            if at_lo.is_none() && seen >= lo {
                at_lo = Some(value(*k));
            }
            if seen >= hi {
                at_hi = Some(value(*k));
                break;
            }
        }
        Some((at_lo? + at_hi?) / 2.0)
    }
}

/// `x.round() as i64` for `x >= 0`, without the library call `round` is on a
/// processor without SSE4.1 (half the cost of counting an interval): the integer
/// part and the fraction are exact below 2⁵³, and above it `x` has no fraction.
#[inline]
fn round_non_negative(x: f64) -> i64 {
    debug_assert!(x >= 0.0 || x.is_nan(), "{x}");
    let whole = x as i64;
    whole.saturating_add(i64::from(x - whole as f64 >= 0.5))
}

/// Running statistics of the sample times of one capture (constant memory).
#[derive(Debug, Clone, Default)]
pub struct Timing {
    intervals: Intervals,
    samples: u64,
    first_t: f64,
    last_t: f64,
    leading: Vec<f64>,
    reference_dt: Option<f64>,
    duplicates: u64,
    backwards: u64,
    gaps: u64,
    longest_gap: f64,
    longest_gap_at: f64,
}

/// What one new sample time says about the timing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Step {
    /// The first sample, or a regular interval.
    Regular,
    /// Same time as the previous sample.
    Duplicate,
    /// Earlier than the previous sample.
    Backwards,
    /// Longer than [`GAP_FACTOR`] reference intervals (s).
    Gap(f64),
}

impl Timing {
    /// Records a sample at time `t` (s) and classifies its interval.
    pub fn push(&mut self, t: f64) -> Step {
        self.samples += 1;
        if self.samples == 1 {
            self.first_t = t;
            self.last_t = t;
            return Step::Regular;
        }
        let dt = t - self.last_t;
        if dt == 0.0 {
            self.duplicates += 1;
            return Step::Duplicate;
        }
        if dt < 0.0 {
            self.backwards += 1;
            self.last_t = t;
            return Step::Backwards;
        }
        self.last_t = t;
        self.intervals.push(dt);
        if dt > self.longest_gap {
            self.longest_gap = dt;
            self.longest_gap_at = t - dt;
        }
        match self.reference_dt {
            None => {
                self.leading.push(dt);
                if self.leading.len() == REFERENCE_INTERVALS {
                    self.reference_dt = Some(median(&mut self.leading));
                    self.leading = Vec::new();
                }
                Step::Regular
            }
            Some(r) if dt > GAP_FACTOR * r => {
                self.gaps += 1;
                Step::Gap(dt)
            }
            Some(_) => Step::Regular,
        }
    }

    /// Forgets the last sample (when the caller drops it, e.g. a duplicate with `--dedup`).
    pub fn unpush(&mut self) {
        self.samples = self.samples.saturating_sub(1);
    }

    /// Samples recorded.
    pub fn samples(&self) -> u64 {
        self.samples
    }

    /// Median interval of the first samples (s), the reference for gaps.
    pub fn reference_dt(&mut self) -> Option<f64> {
        if self.reference_dt.is_none() && !self.leading.is_empty() {
            return Some(median(&mut self.leading.clone()));
        }
        self.reference_dt
    }

    /// Mean sample rate (Hz) over the whole capture.
    pub fn mean_rate(&self) -> Option<f64> {
        crate::sensor::rate_over(self.samples as usize, self.last_t - self.first_t)
    }

    /// Samples whose time equalled the previous one.
    pub fn duplicates(&self) -> u64 {
        self.duplicates
    }

    /// Samples earlier than the previous one.
    pub fn backwards(&self) -> u64 {
        self.backwards
    }

    /// Intervals longer than [`GAP_FACTOR`] times the reference dt.
    pub fn gaps(&self) -> u64 {
        self.gaps
    }

    /// The longest interval (s) and the time (s) at which it started.
    pub fn longest_gap(&self) -> (f64, f64) {
        (self.longest_gap, self.longest_gap_at)
    }

    /// One line for stderr: samples, rate, longest interval and irregularities.
    pub fn summary(&mut self) -> String {
        let mut s = format!("{} samples", self.samples);
        if let Some(rate) = self.mean_rate() {
            s.push_str(&format!(", mean rate {rate:.2} Hz"));
        }
        if let Some(m) = self.intervals.median() {
            s.push_str(&format!(", median dt {:.3} ms", m * 1e3));
        }
        if self.samples > 1 {
            s.push_str(&format!(
                ", longest dt {:.3} ms at t = {:.3} s",
                self.longest_gap * 1e3,
                self.longest_gap_at
            ));
        }
        if self.gaps > 0 {
            s.push_str(&format!(", {} gaps > {GAP_FACTOR}× median dt", self.gaps));
        }
        if self.duplicates > 0 {
            s.push_str(&format!(", {} duplicated timestamps", self.duplicates));
        }
        if self.backwards > 0 {
            s.push_str(&format!(", {} steps back in time", self.backwards));
        }
        s
    }
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_median_covers_the_whole_capture() {
        let mut t = Timing::default();
        // 300 intervals of 5 ms, then 1000 of 10 ms: the first 255 alone say 5 ms.
        let mut now = 0.0;
        for k in 0..1300 {
            t.push(now);
            now += if k < 300 { 0.005 } else { 0.010 };
        }
        assert!(
            t.summary().contains("median dt 10.000 ms"),
            "{}",
            t.summary()
        );
        let mut i = Intervals::default();
        for k in 0..20_000 {
            i.push(0.005 + k as f64 * 1e-9);
        }
        let m = i.median().unwrap();
        assert!((m - 0.00501).abs() < 2e-6, "{m}");
    }

    #[test]
    fn rounds_as_round_does() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let specials = [
            0.0,
            0.5,
            1.5,
            2.5,
            0.49999999999999994,
            4503599627370495.5,
            4503599627370497.0,
            9007199254740993.0,
            1e300,
            f64::INFINITY,
            f64::MAX,
        ];
        for x in specials.into_iter().chain((0..100_000).map(|k| {
            let v: f64 = rng.random();
            match k % 3 {
                // Halves, where rounding turns.
                0 => rng.random_range(0..5_000_000_000u64) as f64 + 0.5,
                _ => v * 10f64.powi(k % 20) * 5.0,
            }
        })) {
            assert_eq!(round_non_negative(x), x.round() as i64, "{x:e}");
        }
    }

    #[test]
    fn counting_runs_at_once_is_counting_one_by_one() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for case in 0..20 {
            let (mut runs, mut single) = (Intervals::default(), Intervals::default());
            // Runs of repeated intervals among jittered ones, enough distinct values
            // to coarsen the quantum several times in the later cases.
            let distinct = 10u64.pow(case % 5 + 1);
            let mut dt = 0.005;
            let mut quantum = 1;
            for _ in 0..30_000 {
                if rng.random_bool(0.3) {
                    dt = 0.005 + rng.random_range(0..distinct) as f64 * 1e-9;
                }
                runs.push(dt);
                single.push(dt);
                single.end_run();
                // Whenever the counts coarsen, and now and then.
                if single.quantum != quantum || rng.random_bool(0.001) {
                    assert_eq!(runs.median(), single.median());
                    quantum = single.quantum;
                }
            }
            assert_eq!(runs.median(), single.median(), "case {case}");
            runs.end_run();
            assert_eq!(runs.quantum, single.quantum, "case {case}");
            assert_eq!(runs.counts, single.counts, "case {case}");
            assert_eq!(runs.total, single.total);
        }
    }

    #[test]
    fn classifies_steps() {
        let mut t = Timing::default();
        let mut now = 0.0;
        for _ in 0..300 {
            assert_eq!(t.push(now), Step::Regular);
            now += 0.005;
        }
        assert_eq!(t.push(now - 0.005), Step::Duplicate);
        assert!(matches!(t.push(now + 0.1), Step::Gap(d) if (d - 0.105).abs() < 1e-9));
        assert_eq!(t.push(0.0), Step::Backwards);
        assert_eq!(t.duplicates(), 1);
        assert_eq!(t.gaps(), 1);
        assert_eq!(t.backwards(), 1);
        assert!((t.reference_dt().unwrap() - 0.005).abs() < 1e-12);
        assert!((t.longest_gap().0 - 0.105).abs() < 1e-9);
    }
}
