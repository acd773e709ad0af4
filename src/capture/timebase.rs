//! Time relative to the first sample, exact for integer stamps (EuRoC's nanoseconds).

/// Converts raw time stamps to seconds since the first one.
///
/// Integer stamps are subtracted as integers before scaling, so 19-digit nanosecond
/// stamps keep their resolution (an f64 alone would round them to ~256 ns).
#[derive(Debug, Clone, Default)]
pub struct RelativeTime {
    first_int: Option<i128>,
    first_float: Option<f64>,
}

impl RelativeTime {
    /// Seconds since the first stamp for the raw field `text`, with `scale` s per unit;
    /// `None` when `text` is not a number.
    pub fn convert(&mut self, text: &[u8], scale: f64) -> Option<f64> {
        let s = std::str::from_utf8(text.trim_ascii()).ok()?;
        if let Ok(i) = s.parse::<i128>()
            && self.first_float.is_none()
        {
            let first = *self.first_int.get_or_insert(i);
            let units = (i - first) as f64;
            // Dividing by an exact integer rate (1e9 for ns) rounds once, not twice.
            let per_second = (1.0 / scale).round();
            if per_second >= 1.0 && (per_second * scale - 1.0).abs() < 1e-12 {
                return Some(units / per_second);
            }
            return Some(units * scale);
        }
        let v: f64 = s.parse().ok().filter(|v: &f64| v.is_finite())?;
        let first = match (self.first_float, self.first_int) {
            (Some(f), _) => f,
            (None, Some(i)) => i as f64,
            (None, None) => v,
        };
        self.first_float = Some(first);
        Some((v - first) * scale)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_nanosecond_resolution() {
        let mut r = RelativeTime::default();
        assert_eq!(r.convert(b"1403636579758555392", 1e-9), Some(0.0));
        let t = r.convert(b"1403636579763555329", 1e-9).unwrap();
        assert!((t - 0.004999937).abs() < 1e-15);
        let mut f = RelativeTime::default();
        assert_eq!(f.convert(b"0.5", 1.0), Some(0.0));
        assert_eq!(f.convert(b"1.25", 2.0), Some(1.5));
        assert_eq!(f.convert(b"x", 1.0), None);
    }
}

/// Accumulates sample intervals into times: exactly in integer nanoseconds while every
/// interval is a whole number of nanoseconds, in floating point after that.
#[derive(Debug, Clone, Default)]
pub struct IntervalClock {
    ns: i128,
    extra: f64,
}

impl IntervalClock {
    /// Adds one interval: `ns` when exact, else `seconds`.
    pub fn add(&mut self, ns: Option<i64>, seconds: f64) {
        match ns {
            Some(n) => self.ns += i128::from(n),
            None => self.extra += seconds,
        }
    }

    /// The time so far, s.
    pub fn seconds(&self) -> f64 {
        self.ns as f64 / 1e9 + self.extra
    }
}

#[cfg(test)]
mod interval_tests {
    use super::*;

    #[test]
    fn whole_nanoseconds_add_up_exactly() {
        let mut c = IntervalClock::default();
        for _ in 0..798 {
            c.add(Some(5_000_000), 0.005);
        }
        assert_eq!(c.seconds(), 3.99);
        assert_eq!(c.seconds(), 798.0 / 200.0);
    }
}
