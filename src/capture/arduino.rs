//! The thesis's Arduino logger format (thesis 3.1.3): one sample per line,
//! `ax ay az gx gy gz dt` as signed 16-bit counts and the milliseconds since the
//! previous read, separated by blanks, commas, semicolons or tabs.

/// One parsed logger line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArduinoSample {
    /// ax ay az gx gy gz in counts.
    pub counts: [i16; 6],
    /// Milliseconds since the previous read.
    pub dt_ms: f64,
    /// The same interval in whole nanoseconds, when the text has at most 6 decimals
    /// (so that times can be accumulated without rounding).
    pub dt_ns: Option<i64>,
}

/// Why a logger line was rejected.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reject {
    /// Not exactly 7 fields (a partial or merged line).
    FieldCount(usize),
    /// A count that is not an integer.
    NotInteger(usize),
    /// A count outside −32768..32767.
    OutOfRange(usize),
    /// dt that is not a number of milliseconds from 0 to [`MAX_DT_MS`].
    BadDt,
    /// The stream ended inside the line (this many bytes of it were read).
    Incomplete(usize),
}

impl std::fmt::Display for Reject {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        const NAMES: [&str; 7] = ["ax", "ay", "az", "gx", "gy", "gz", "dt"];
        match *self {
            Reject::FieldCount(n) => {
                write!(f, "has {n} fields, 7 are expected (ax ay az gx gy gz dt)")
            }
            Reject::NotInteger(i) => {
                write!(f, "field {} ({}) is not an integer count", i + 1, NAMES[i])
            }
            Reject::OutOfRange(i) => write!(
                f,
                "field {} ({}) is outside the signed 16-bit range",
                i + 1,
                NAMES[i]
            ),
            Reject::BadDt => write!(
                f,
                "field 7 (dt) is not a number of milliseconds from 0 to {MAX_DT_MS}"
            ),
            Reject::Incomplete(n) => write!(
                f,
                "the stream ended inside this line ({n} bytes of it were read)"
            ),
        }
    }
}

/// The longest interval a logger line may give, ms (an hour): a longer one is a
/// corrupted field, not a pause.
pub const MAX_DT_MS: f64 = 3.6e6;

/// True for an empty line or one holding only blanks (skipped, not counted as garbled).
pub fn is_blank(line: &[u8]) -> bool {
    line.iter().all(|b| b.is_ascii_whitespace())
}

/// Parses one logger line (without or with its line ending).
pub fn parse_line(line: &[u8]) -> Result<ArduinoSample, Reject> {
    let mut fields: [&[u8]; 7] = [b""; 7];
    let mut n = 0usize;
    for field in line
        .split(|b| matches!(b, b' ' | b'\t' | b',' | b';' | b'\r' | b'\n'))
        .filter(|f| !f.is_empty())
    {
        if n < 7 {
            fields[n] = field;
        }
        n += 1;
    }
    if n != 7 {
        return Err(Reject::FieldCount(n));
    }
    let mut counts = [0i16; 6];
    for (i, c) in counts.iter_mut().enumerate() {
        let v = parse_int(fields[i]).ok_or(Reject::NotInteger(i))?;
        *c = i16::try_from(v).map_err(|_| Reject::OutOfRange(i))?;
    }
    let dt_ms = std::str::from_utf8(fields[6])
        .ok()
        .and_then(|s| s.parse::<f64>().ok())
        .filter(|d| (0.0..=MAX_DT_MS).contains(d))
        .ok_or(Reject::BadDt)?;
    Ok(ArduinoSample {
        counts,
        dt_ms,
        dt_ns: decimal_ms_to_ns(fields[6]),
    })
}

/// `"4.75"` (ms) → 4 750 000 ns; `None` past 6 decimals or for other forms.
fn decimal_ms_to_ns(text: &[u8]) -> Option<i64> {
    let (int, frac) = match text.iter().position(|&b| b == b'.') {
        Some(p) => (&text[..p], &text[p + 1..]),
        None => (text, &b""[..]),
    };
    if frac.len() > 6 || int.is_empty() && frac.is_empty() {
        return None;
    }
    let whole = if int.is_empty() { 0 } else { parse_int(int)? };
    let mut f: i64 = 0;
    for &d in frac {
        if !d.is_ascii_digit() {
            return None;
        }
        f = f * 10 + i64::from(d - b'0');
    }
    f *= 10i64.pow(6 - frac.len() as u32);
    whole.checked_mul(1_000_000)?.checked_add(f)
}

/// Parses a decimal integer with an optional sign; `None` past ±2⁶³ or on any other byte.
fn parse_int(s: &[u8]) -> Option<i64> {
    let (neg, digits) = match s.first()? {
        b'-' => (true, &s[1..]),
        b'+' => (false, &s[1..]),
        _ => (false, s),
    };
    if digits.is_empty() || digits.len() > 18 {
        return None;
    }
    let mut v: i64 = 0;
    for &d in digits {
        if !d.is_ascii_digit() {
            return None;
        }
        v = v * 10 + i64::from(d - b'0');
    }
    Some(if neg { -v } else { v })
}

/// Formats a sample as a logger line (tab separated, as the thesis's logger wrote).
pub fn format_line(out: &mut Vec<u8>, counts: &[i16; 6], dt_ms: f64) {
    use std::io::Write;
    for c in counts {
        let _ = write!(out, "{c}\t");
    }
    let _ = writeln!(out, "{dt_ms}");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_any_separator() {
        let s = parse_line(b"16384, -131;0\t1 2 -32768 5\r\n").unwrap();
        assert_eq!(s.counts, [16384, -131, 0, 1, 2, -32768]);
        assert_eq!(s.dt_ms, 5.0);
        let s = parse_line(b"1 2 3 4 5 6 4.75").unwrap();
        assert_eq!((s.dt_ms, s.dt_ns), (4.75, Some(4_750_000)));
        assert_eq!(parse_line(b"1 2 3 4 5 6 5").unwrap().dt_ns, Some(5_000_000));
        assert_eq!(parse_line(b"1 2 3 4 5 6 3.3333333").unwrap().dt_ns, None);
    }

    #[test]
    fn rejects_garbage() {
        assert_eq!(parse_line(b"1 2 3 4 5 6"), Err(Reject::FieldCount(6)));
        assert_eq!(parse_line(b"1 2 3 4 5 6 7 8"), Err(Reject::FieldCount(8)));
        assert_eq!(parse_line(b"1 2 x 4 5 6 7"), Err(Reject::NotInteger(2)));
        assert_eq!(parse_line(b"1 2 3 40000 5 6 7"), Err(Reject::OutOfRange(3)));
        assert_eq!(parse_line(b"1 2 3 4 5 6 -1"), Err(Reject::BadDt));
        assert_eq!(parse_line(b"1 2 3 4 5 6 abc"), Err(Reject::BadDt));
        assert_eq!(parse_line(b"1.5 2 3 4 5 6 5"), Err(Reject::NotInteger(0)));
    }

    #[test]
    fn format_parses_back() {
        let mut out = Vec::new();
        format_line(&mut out, &[1, -2, 3, -4, 5, -32768], 5.25);
        let s = parse_line(&out).unwrap();
        assert_eq!(s.counts, [1, -2, 3, -4, 5, -32768]);
        assert_eq!(s.dt_ms, 5.25);
    }
}

/// The logger's counts of SI values `si` (ax … gz) at `a_lsb` m/s² and `g_lsb` rad/s per
/// count, rounded and saturated at the 16-bit range.
pub fn counts(si: &[f64; 6], a_lsb: f64, g_lsb: f64) -> [i16; 6] {
    std::array::from_fn(|k| {
        let lsb = if k < 3 { a_lsb } else { g_lsb };
        (si[k] / lsb).round().clamp(-32768.0, 32767.0) as i16
    })
}

/// Logger lines into canonical samples: counts converted with the nominal sensitivity
/// of the ranges (or kept with `raw`), time accumulated from each later sample's dt
/// (the first sample's dt is the time before logging began), and the timing kept.
#[derive(Debug, Clone)]
pub struct Decoder {
    accel_scale: f64,
    gyro_scale: f64,
    raw: bool,
    clock: super::timebase::IntervalClock,
    timing: super::timing::Timing,
    line: u64,
    rejected: u64,
}

/// What one line was.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Decoded {
    /// Blank: skipped, not counted.
    Blank,
    /// Garbled: the reason.
    Rejected(Reject),
    /// A sample: time (s), the six values (SI, or counts with `raw`) and its time step.
    Sample {
        /// Time since the first sample, s.
        t: f64,
        /// ax ay az gx gy gz.
        values: [f64; 6],
        /// What the interval before it was.
        step: super::timing::Step,
    },
}

impl Decoder {
    /// A decoder for the given ranges and gravity (m/s²).
    pub fn new(
        accel: crate::sensor::AccelRange,
        gyro: crate::sensor::GyroRange,
        g: f64,
        raw: bool,
    ) -> Decoder {
        Decoder {
            accel_scale: accel.si_per_count(g),
            gyro_scale: gyro.si_per_count(),
            raw,
            clock: Default::default(),
            timing: Default::default(),
            line: 0,
            rejected: 0,
        }
    }

    /// Decodes the next line.
    pub fn decode(&mut self, text: &[u8]) -> Decoded {
        self.line += 1;
        if is_blank(text) {
            return Decoded::Blank;
        }
        let sample = match parse_line(text) {
            Ok(s) => s,
            Err(reason) => {
                self.rejected += 1;
                return Decoded::Rejected(reason);
            }
        };
        if self.timing.samples() > 0 {
            self.clock.add(sample.dt_ns, sample.dt_ms * 1e-3);
        }
        let t = self.clock.seconds();
        let step = self.timing.push(t);
        let values = std::array::from_fn(|i| {
            let v = f64::from(sample.counts[i]);
            match (self.raw, i < 3) {
                (true, _) => v,
                (false, true) => v * self.accel_scale,
                (false, false) => v * self.gyro_scale,
            }
        });
        Decoded::Sample { t, values, step }
    }

    /// Counts a line that could not be read whole (the end of a stream inside it).
    pub fn incomplete(&mut self) {
        self.line += 1;
        self.rejected += 1;
    }

    /// Lines seen so far (1-based number of the last one).
    pub fn line(&self) -> u64 {
        self.line
    }

    /// Lines rejected so far.
    pub fn rejected(&self) -> u64 {
        self.rejected
    }

    /// The timing of the samples so far.
    pub fn timing(&mut self) -> &mut super::timing::Timing {
        &mut self.timing
    }
}
