//! Telling, from a number's text and its value, that the text is exactly what the
//! writer would write for that value, so that a tool passing the number through can
//! copy the text instead of formatting the value again.
//!
//! The writer writes the shortest decimal that reads back as the value, and of those
//! the closest to it (Ryu's digits: Adams, "Ryū: fast float-to-string conversion",
//! PLDI 2018), laid out as ryu lays it out. A text `T` of `d` significant digits, the
//! last at 10^q, that reads as `x` is those digits when, exactly:
//!
//! 1. no decimal of fewer digits reads as `x`: the two nearest, `T` with its last
//!    digit cut and with it rounded up, lie outside `x`'s rounding interval;
//! 2. `T` is the closest of its length to `x`: |T − x| < 10^q / 2, so no other
//!    `d`-digit decimal is as close (one further than 10^q / 2 cannot beat it).
//!
//! Both hold at once when decimals of `T`'s length are further apart than doubles
//! near `x` (`T` is then within half a double's gap of `x`, every other such decimal
//! a gap away or more); otherwise both are compared in 128-bit integers, after
//! scaling by 10^p · 2^(2 − e) (p = −q, x = m · 2^e), which makes every quantity an
//! integer. A text that fails either test, or has a layout other than ryu's, is
//! simply formatted.

use super::fixed;

/// A number's text that is byte for byte what [`TableWriter`](super::TableWriter)
/// writes for its value, from [`TableReader::shortest`](super::TableReader::shortest):
/// [`TableWriter::shortest`](super::TableWriter::shortest) copies it instead of
/// formatting the value, the same bytes out.
#[derive(Debug, Clone, Copy)]
pub struct Shortest<'a> {
    text: &'a [u8],
    value: f64,
}

impl<'a> Shortest<'a> {
    /// `text` read, if it is what the writer writes for its value.
    #[inline]
    pub fn read(text: &'a [u8]) -> Option<Self> {
        match fixed_point(text)? {
            (value, true) => Some(Shortest { text, value }),
            _ => None,
        }
    }

    /// One known to be, by [`is_shortest`] on the helper thread.
    #[inline]
    pub(crate) fn known(text: &'a [u8], value: f64) -> Self {
        debug_assert!(is_shortest(text, value));
        Shortest { text, value }
    }

    /// The text.
    #[inline]
    pub fn text(&self) -> &'a [u8] {
        self.text
    }

    /// The value (finite).
    #[inline]
    pub fn value(&self) -> f64 {
        self.value
    }
}

/// 10^p for p up to 21, the most decimals a shortest fixed-notation text has (four
/// zeros after the point, then 17 digits).
const POW10: [u128; 22] = {
    let mut t = [1u128; 22];
    let mut i = 1;
    while i < 22 {
        t[i] = t[i - 1] * 10;
        i += 1;
    }
    t
};

/// The largest biased exponent of a double whose gap is below 10^-p, for p up to 22:
/// 2^(biased − 1075) < 10^-p, that is biased ≤ 1075 − (bits of 10^p).
const ROOMY: [i32; 23] = {
    let mut t = [0i32; 23];
    let mut p = 0;
    let mut pow: u128 = 1;
    while p < 23 {
        t[p] = 1075 - (128 - pow.leading_zeros() as i32);
        pow *= 10;
        p += 1;
    }
    t
};

/// True when `text`, whose value is `x` (`parse_f64(text) == Some(x)`), is byte for
/// byte what [`write_f64`](super::write_f64) writes for `x` in shortest form.
///
/// Only fixed notation is recognised (`0.005`, `-9.81`, `3.0`, `0.0`), the form of
/// every value from 10^-5 to 10^16 but integers with trailing zeros (`10.0`), which
/// are left to the formatter like every other text this cannot vouch for.
#[inline]
pub fn is_shortest(text: &[u8], x: f64) -> bool {
    fixed_point(text).is_some_and(|(v, shortest)| shortest && v.to_bits() == x.to_bits())
}

/// [`parse_f64`](super::parse_f64) of `bytes`, and whether the text is what the writer
/// writes for the value ([`is_shortest`]), in one pass over the text.
///
/// Fixed-notation fields (`-?digits.digits`, at most 19 significant digits and 22
/// decimals: every number the writer writes between 10^-5 and 10^16) are read here,
/// with fast_float's own method for that case, so the value is the same to the bit;
/// any other field is left to [`parse_f64`](super::parse_f64) and not vouched for.
#[inline]
pub fn parse_vouched(bytes: &[u8]) -> (Option<f64>, bool) {
    match fixed_point(bytes) {
        Some((v, shortest)) => (Some(v), shortest),
        None => (super::number::parse_other(bytes), false),
    }
}

/// The value of a fixed-notation field and whether it is the writer's text for it;
/// `None` for any other field.
#[inline(always)]
fn fixed_point(b: &[u8]) -> Option<(f64, bool)> {
    let f = fixed::read(b)?;
    // ryu's fixed layout: no leading zero but a lone one, at most 16 integer digits.
    let laid_out = f.int_len <= 16 && (f.int_len == 1 || f.int_zeros == 0);
    let end = b.len();
    let magnitude = f.value.abs();
    let shortest = if f.decimals == 1 && b[end - 1] == b'0' {
        // An integer: `0.0`, or digits that do not end in zero.
        match f.int_value {
            0 => f.int_len == 1,
            w => laid_out && b[end - 3] != b'0' && closest_and_shortest(w, 0, magnitude),
        }
    } else {
        laid_out
            && b[end - 1] != b'0'
            && f.frac_zeros <= 4
            && f.significant <= 17
            && closest_and_shortest(f.digits, f.decimals, magnitude)
    };
    Some((f.value, shortest))
}

/// Tests 1 and 2 of the module doc for the decimal w · 10^-p, which reads as `x`
/// (w's last digit nonzero).
#[inline(always)]
fn closest_and_shortest(w: u64, p: usize, x: f64) -> bool {
    let bits = x.to_bits() & !(1 << 63);
    let biased = (bits >> 52) as i32;
    let fraction = bits & ((1 << 52) - 1);
    let Some(&pow) = POW10.get(p) else {
        return false;
    };
    // Decimals of this length further apart than doubles: the text, which reads as
    // x, is within half a double's gap of it, so within half a unit, and every other
    // decimal of its length or shorter is a unit away or more, outside x's interval.
    // One digit asks for ten times the room (0.09 is a tenth of a unit from 0.1).
    if biased > 0 && biased <= ROOMY[p + usize::from(w < 10)] {
        return true;
    }
    // x = m · 2^e, e = biased − 1075. Scaled by 10^p · 2^(2 − e), x becomes
    // a = 4m · 10^p, its rounding interval reaches 2 · 10^p either side (10^p below a
    // power of two, whose lower neighbour is half as far), and the decimal's
    // last-digit unit is 2^s, s = 2 − e: w is w · 2^s. Eleven units must fit in 128
    // bits.
    let s = 1077 - biased;
    if biased == 0 || biased == 0x7ff || !(1..=123).contains(&s) {
        return false;
    }
    let a = u128::from(4 * (fraction | 1 << 52)) * pow;
    let unit = 1u128 << s;
    let above = 2 * pow;
    // One digit: decimals of one digit at the next scale down (0.09 for 0.1) are a
    // tenth of the unit away; the interval must be far narrower than that.
    if w < 10 && 20 * above >= unit {
        return false;
    }
    // a = (w − k) units + low: the decimal is k units minus `low` above x.
    let (whole, low) = (a >> s, a & (unit - 1));
    let half = unit >> 1;
    let k: u64 = match u128::from(w) {
        w if whole == w && low < half => 0,
        w if whole + 1 == w && low > half => 1,
        // Not the closest decimal of its length (or exactly halfway).
        _ => return false,
    };
    let below = if fraction == 0 && biased > 1 {
        pow
    } else {
        above
    };
    let r = w % 10;
    // w with its last digit cut lies (r − k) units + low below x, and rounded up
    // (10 − r + k) units − low above it: both outside the interval.
    u128::from(r - k) * unit + low > below && u128::from(10 - r + k) * unit > above + low
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::{parse_f64, write_f64};
    use rand::{Rng, SeedableRng};

    /// Whether the writer writes `text` for its value: what `is_shortest` must never
    /// claim falsely.
    fn written_back(text: &[u8], buf: &mut zmij::Buffer) -> Option<bool> {
        let x = parse_f64(text)?;
        let mut out = Vec::new();
        write_f64(&mut out, buf, x, None);
        Some(out == text)
    }

    fn check(text: &[u8], buf: &mut zmij::Buffer) -> (bool, bool) {
        let Some(x) = parse_f64(text) else {
            return (false, false);
        };
        let claimed = is_shortest(text, x);
        let truth = written_back(text, buf).unwrap_or(false);
        assert!(
            !claimed || truth,
            "{:?} is not what the writer writes for {x:e}",
            String::from_utf8_lossy(text)
        );
        (claimed, truth)
    }

    #[test]
    fn recognises_the_writers_own_texts() {
        let mut buf = zmij::Buffer::new();
        for text in [
            "0.0", "-0.0", "0.005", "1.0", "-9.81", "3.0", "0.1", "0.00001",
        ] {
            assert_eq!(check(text.as_bytes(), &mut buf), (true, true), "{text}");
        }
        for text in [
            "0.10", "00.1", "+0.1", "1e-3", ".5", "5.", "10.0", "0.000001", "1.5e-7",
        ] {
            assert!(!check(text.as_bytes(), &mut buf).0, "{text}");
        }
        // Longer than the shortest: 0.1 reads the same.
        assert!(!check(b"0.10000000000000001", &mut buf).0);
        assert!(!check(b"0.1000000000000000055511151231257827", &mut buf).0);
        // A sign that does not match the value (not produced by parsing, but said).
        assert!(!is_shortest(b"0.0", -0.0));
    }

    #[test]
    fn never_vouches_for_a_text_the_writer_would_not_write() {
        let mut buf = zmij::Buffer::new();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(23);
        let (mut claimed, mut written) = (0u32, 0u32);
        let mut text = Vec::new();
        for k in 0..400_000 {
            text.clear();
            match k % 4 {
                // The writer's own texts, of readings, stamps and random bits.
                0 | 1 => {
                    let v = match k % 8 {
                        0 => f64::from_bits(rng.random()),
                        1 => rng.random_range(0..1_000_000) as f64 * 0.005,
                        4 => rng.random_range(-20.0..20.0),
                        _ => (rng.random::<f64>() - 0.5) * 10f64.powi(rng.random_range(-7..17)),
                    };
                    write_f64(&mut text, &mut buf, v, None);
                }
                // Random digits around a point: 15 to 19 significant ones, where the
                // shortest form and the text part ways.
                _ => {
                    if rng.random() {
                        text.push(b'-');
                    }
                    let int = rng.random_range(0..4);
                    let frac = rng.random_range(1..20);
                    for i in 0..int {
                        text.push(if i == 0 {
                            rng.random_range(b'1'..=b'9')
                        } else {
                            rng.random_range(b'0'..=b'9')
                        });
                    }
                    if int == 0 {
                        text.push(b'0');
                    }
                    text.push(b'.');
                    for _ in 0..frac {
                        text.push(rng.random_range(b'0'..=b'9'));
                    }
                }
            }
            let (c, t) = check(&text, &mut buf);
            claimed += u32::from(c);
            written += u32::from(t);
        }
        // It vouches for most of what it could: the rest is formatted as before.
        assert!(
            f64::from(claimed) > 0.8 * f64::from(written),
            "{claimed} claimed of {written}"
        );
    }
}
