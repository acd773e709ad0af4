//! Time relative to the first sample, exact for integer stamps (EuRoC's nanoseconds).

/// Converts raw time stamps to seconds since the first one.
///
/// Decimal stamps (an integer, or up to nine decimals, no exponent) are subtracted as
/// exact fixed-point numbers before scaling, so 19-digit nanosecond stamps keep their
/// resolution (an f64 alone would round them to ~256 ns) and `10.010 − 10.000` is 0.01,
/// not 0.009999999999999787. Other forms are subtracted as floats.
#[derive(Debug, Clone, Default)]
pub struct RelativeTime {
    /// The first stamp in units of 10⁻⁹ of the stamp's unit, when it was decimal.
    first_fixed: Option<i128>,
    first_float: Option<f64>,
}

/// 10⁻⁹ of a unit per unit.
const NANO: i128 = 1_000_000_000;

/// `text` as a fixed-point count of 10⁻⁹ units: `-12.5` → −12 500 000 000.
fn fixed(text: &str) -> Option<i128> {
    let (neg, body) = match text.as_bytes().first()? {
        b'-' => (true, &text[1..]),
        b'+' => (false, &text[1..]),
        _ => (false, text),
    };
    let (int, frac) = body.split_once('.').unwrap_or((body, ""));
    if (int.is_empty() && frac.is_empty())
        || int.len() > 27
        || frac.len() > 9
        || !int.bytes().chain(frac.bytes()).all(|b| b.is_ascii_digit())
    {
        return None;
    }
    let whole: i128 = if int.is_empty() { 0 } else { int.parse().ok()? };
    let mut part: i128 = if frac.is_empty() {
        0
    } else {
        frac.parse().ok()?
    };
    part *= 10i128.pow(9 - frac.len() as u32);
    let v = whole.checked_mul(NANO)?.checked_add(part)?;
    Some(if neg { -v } else { v })
}

impl RelativeTime {
    /// Seconds since the first stamp for the raw field `text`, with `scale` s per unit;
    /// `None` when `text` is not a number.
    pub fn convert(&mut self, text: &[u8], scale: f64) -> Option<f64> {
        let s = std::str::from_utf8(text.trim_ascii()).ok()?;
        if let Some(v) = fixed(s)
            && self.first_float.is_none()
        {
            let first = *self.first_fixed.get_or_insert(v);
            let diff = v - first;
            // Dividing by an exact integer (10⁹ × units per second) rounds once.
            let per_second = (1.0 / scale).round();
            let (whole, part) = (diff / NANO, diff % NANO);
            if per_second >= 1.0 && (per_second * scale - 1.0).abs() < 1e-12 {
                if diff.unsigned_abs() < 1 << 53 {
                    return Some(diff as f64 / (1e9 * per_second));
                }
                return Some((whole as f64 + part as f64 / 1e9) / per_second);
            }
            return Some((whole as f64 + part as f64 / 1e9) * scale);
        }
        let v: f64 = s.parse().ok().filter(|v: &f64| v.is_finite())?;
        // A float stamp after decimal ones is taken against the first stamp alone: the
        // decimal stamps after it stay exact.
        let first = match (self.first_fixed, self.first_float) {
            (Some(i), _) => i as f64 / 1e9,
            (None, Some(f)) => f,
            (None, None) => *self.first_float.insert(v),
        };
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
        let mut d = RelativeTime::default();
        assert_eq!(d.convert(b"10.000", 1.0), Some(0.0));
        assert_eq!(d.convert(b"10.010", 1.0), Some(0.01));
        assert_eq!(d.convert(b"1e3", 1.0), Some(990.0));
        // One stamp in another form does not make the later ones inexact.
        let mut e = RelativeTime::default();
        assert_eq!(e.convert(b"1403636579758555392", 1e-9), Some(0.0));
        assert!(e.convert(b"1.403636579763555e18", 1e-9).is_some());
        let t = e.convert(b"1403636579768555329", 1e-9).unwrap();
        assert_eq!(t, 0.009999937);
        let mut ms = RelativeTime::default();
        ms.convert(b"1000", 1e-3);
        assert_eq!(ms.convert(b"1005", 1e-3), Some(0.005));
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
