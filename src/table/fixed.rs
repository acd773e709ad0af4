//! Reading fixed-notation numbers (`-?digits.digits`, the form of nearly every field
//! of an IMU table) without a general float parser: digits eight at a time, then
//! the value by fast_float's own two steps for that case (Clinger's exact fast path,
//! then Eisel–Lemire: Lemire, "Number parsing at a gigabyte per second", 2021), so
//! the value is fast_float's to the bit. Anything else is left to fast_float.

/// 10^p as f64 (exact) for p up to 22.
const POW10_F64: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// 5^q normalised to 128 bits (high word, low word), for q = −22 at index 0 up to
/// q = 0: the part of fast_float's table (Lemire, "Number parsing at a gigabyte per
/// second", 2021) that fixed-notation fields of at most 22 decimals need.
const POW5_128: [(u64, u64); 23] = [
    (0xf1c90080baf72cb1, 0x5324c68b12dd6339),
    (0x971da05074da7bee, 0xd3f6fc16ebca5e04),
    (0xbce5086492111aea, 0x88f4bb1ca6bcf585),
    (0xec1e4a7db69561a5, 0x2b31e9e3d06c32e6),
    (0x9392ee8e921d5d07, 0x3aff322e62439fd0),
    (0xb877aa3236a4b449, 0x09befeb9fad487c3),
    (0xe69594bec44de15b, 0x4c2ebe687989a9b4),
    (0x901d7cf73ab0acd9, 0x0f9d37014bf60a11),
    (0xb424dc35095cd80f, 0x538484c19ef38c95),
    (0xe12e13424bb40e13, 0x2865a5f206b06fba),
    (0x8cbccc096f5088cb, 0xf93f87b7442e45d4),
    (0xafebff0bcb24aafe, 0xf78f69a51539d749),
    (0xdbe6fecebdedd5be, 0xb573440e5a884d1c),
    (0x89705f4136b4a597, 0x31680a88f8953031),
    (0xabcc77118461cefc, 0xfdc20d2b36ba7c3e),
    (0xd6bf94d5e57a42bc, 0x3d32907604691b4d),
    (0x8637bd05af6c69b5, 0xa63f9a49c2c1b110),
    (0xa7c5ac471b478423, 0x0fcf80dc33721d54),
    (0xd1b71758e219652b, 0xd3c36113404ea4a9),
    (0x83126e978d4fdf3b, 0x645a1cac083126ea),
    (0xa3d70a3d70a3d70a, 0x3d70a3d70a3d70a4),
    (0xcccccccccccccccc, 0xcccccccccccccccd),
    (0x8000000000000000, 0x0000000000000000),
];

/// A fixed-notation field read: its value, and its digits as the writer would
/// see them.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Fixed {
    /// The value.
    pub value: f64,
    /// All the digits as one integer (exact: at most 19 significant).
    pub digits: u64,
    /// Digits after the point.
    pub decimals: usize,
    /// Digits before the point.
    pub int_len: usize,
    /// Leading zeros before the point.
    pub int_zeros: usize,
    /// Zeros after the point before the first significant digit (counted only when
    /// the integer part is zero).
    pub frac_zeros: usize,
    /// Significant digits.
    pub significant: usize,
    /// The integer part's value.
    pub int_value: u64,
}

/// True when the eight bytes of `v` are ASCII digits (Lemire's test).
#[inline(always)]
fn eight_digits(v: u64) -> bool {
    let a = v.wrapping_add(0x4646_4646_4646_4646);
    let b = v.wrapping_sub(0x3030_3030_3030_3030);
    (a | b) & 0x8080_8080_8080_8080 == 0
}

/// The value of eight ASCII digits, the first the most significant (little-endian
/// load; Lemire's method).
#[inline(always)]
fn eight_digits_value(mut v: u64) -> u64 {
    const MASK: u64 = 0x0000_00FF_0000_00FF;
    const MUL1: u64 = 0x000F_4240_0000_0064;
    const MUL2: u64 = 0x0000_2710_0000_0001;
    v -= 0x3030_3030_3030_3030;
    v = (v * 10) + (v >> 8);
    let v1 = (v & MASK).wrapping_mul(MUL1);
    let v2 = ((v >> 16) & MASK).wrapping_mul(MUL2);
    u64::from((v1.wrapping_add(v2) >> 32) as u32)
}

/// Reads the digits of `b` from `i` on into `w` (wrapping past 19 significant
/// digits); where they end, and `w`.
#[inline(always)]
fn digit_run(b: &[u8], mut i: usize, mut w: u64) -> (usize, u64) {
    while let Some(word) = b.get(i..i + 8) {
        let v = u64::from_le_bytes(word.try_into().expect("eight bytes"));
        if !eight_digits(v) {
            break;
        }
        w = w
            .wrapping_mul(100_000_000)
            .wrapping_add(eight_digits_value(v));
        i += 8;
    }
    while let Some(&c) = b.get(i) {
        let d = c.wrapping_sub(b'0');
        if d > 9 {
            break;
        }
        w = w.wrapping_mul(10).wrapping_add(u64::from(d));
        i += 1;
    }
    (i, w)
}

/// Eight ASCII zeros.
const ZEROS: u64 = 0x3030_3030_3030_3030;

/// Bytes `i..i + 8` of `b` as a little-endian word (the caller checked the bounds).
#[inline(always)]
fn word_at(b: &[u8], i: usize) -> u64 {
    u64::from_le_bytes(b[i..i + 8].try_into().expect("eight bytes"))
}

/// `b` read when it is a fixed-notation number with at most 19 significant digits
/// and 22 decimals; `None` for any other field.
#[inline(always)]
pub(crate) fn read(b: &[u8]) -> Option<Fixed> {
    const POW10_U64: [u64; 8] = [1, 10, 100, 1000, 10_000, 100_000, 1_000_000, 10_000_000];
    let negative = b.first() == Some(&b'-');
    let start = usize::from(negative);
    let end = b.len();
    // One integer digit is the usual case; more go through the general loop.
    let (dot, w_int) = match b.get(start..start + 2) {
        Some(&[d, b'.']) if d.is_ascii_digit() => (start + 1, u64::from(d - b'0')),
        _ => digit_run(b, start, 0),
    };
    if dot == start || b.get(dot) != Some(&b'.') {
        return None;
    }
    let frac_start = dot + 1;
    let frac_len = end - frac_start;
    if frac_len == 0 || frac_len >= POW10_F64.len() {
        return None;
    }
    // The decimals run to the field's end: whole words, then the last few digits
    // as the field's last eight bytes with those before them made zeros.
    let mut w = w_int;
    let mut i = frac_start;
    while i + 8 <= end {
        let v = word_at(b, i);
        if !eight_digits(v) {
            return None;
        }
        w = w
            .wrapping_mul(100_000_000)
            .wrapping_add(eight_digits_value(v));
        i += 8;
    }
    let rest = end - i;
    if rest > 0 {
        if end >= 8 {
            let before = u64::MAX >> (8 * rest);
            let v = (word_at(b, end - 8) & !before) | (ZEROS & before);
            if !eight_digits(v) {
                return None;
            }
            w = w
                .wrapping_mul(POW10_U64[rest])
                .wrapping_add(eight_digits_value(v));
        } else {
            let (j, tail) = digit_run(b, i, w);
            if j != end {
                return None;
            }
            w = tail;
        }
    }
    let int_len = dot - start;
    let int_zeros = match (int_len, w_int) {
        (1, 0) => 1,
        (1, _) => 0,
        _ => b[start..dot].iter().take_while(|&&c| c == b'0').count(),
    };
    // Zeros after the point before the first significant digit (leading zeros only
    // when the integer part is zero).
    let frac_zeros = if w_int == 0 {
        b[frac_start..].iter().take_while(|&&c| c == b'0').count()
    } else {
        0
    };
    let significant = int_len + frac_len - int_zeros - frac_zeros;
    if significant > 19 {
        return None;
    }
    // Clinger's fast path, then Eisel–Lemire, as fast_float takes them.
    let magnitude = if w <= 1 << 53 {
        w as f64 / POW10_F64[frac_len]
    } else {
        eisel_lemire(w, frac_len)?
    };
    let value = if negative { -magnitude } else { magnitude };
    Some(Fixed {
        value,
        digits: w,
        decimals: frac_len,
        int_len,
        int_zeros,
        frac_zeros,
        significant,
        int_value: w_int,
    })
}

/// w · 10^-p correctly rounded, for 2^53 < w < 2^64 and p ≤ 22, by fast_float's
/// `compute_float` (Eisel–Lemire); `None` where it would fall back.
#[inline]
fn eisel_lemire(w: u64, p: usize) -> Option<f64> {
    const EXPLICIT_BITS: i32 = 52;
    let q = -(p as i32);
    let lz = w.leading_zeros();
    let w = w << lz;
    let (hi5, lo5) = POW5_128[POW5_128.len() - 1 - p];
    let product = u128::from(w) * u128::from(hi5);
    let (mut lo, mut hi) = (product as u64, (product >> 64) as u64);
    let mask = u64::MAX >> (EXPLICIT_BITS + 3);
    if hi & mask == mask {
        let second_hi = ((u128::from(w) * u128::from(lo5)) >> 64) as u64;
        lo = lo.wrapping_add(second_hi);
        if second_hi > lo {
            hi += 1;
        }
    }
    // fast_float's check on `lo` being all ones matters only outside −27 ≤ q ≤ 55.
    let upperbit = (hi >> 63) as i32;
    let shift = upperbit + 64 - EXPLICIT_BITS - 3;
    let mut mantissa = hi >> shift;
    let mut power2 = ((q.wrapping_mul(152_170 + 65536) >> 16) + 63) + upperbit - lz as i32 + 1023;
    if power2 <= 0 {
        return None;
    }
    if lo <= 1 && (-4..=23).contains(&q) && mantissa & 3 == 1 && (mantissa << shift) == hi {
        mantissa &= !1;
    }
    mantissa += mantissa & 1;
    mantissa >>= 1;
    if mantissa >= 2 << EXPLICIT_BITS {
        mantissa = 1 << EXPLICIT_BITS;
        power2 += 1;
    }
    mantissa &= !(1 << EXPLICIT_BITS);
    if power2 >= 0x7ff {
        return None;
    }
    Some(f64::from_bits(mantissa | (power2 as u64) << EXPLICIT_BITS))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::parse_f64;
    use rand::{Rng, SeedableRng};

    /// fast_float's value with blanks trimmed (what `parse_f64` gave before fixed
    /// notation was read here), bit for bit, or `None` where it reads no number.
    fn fast_float(text: &[u8]) -> Option<u64> {
        fast_float2::parse::<f64, _>(text.trim_ascii())
            .ok()
            .map(f64::to_bits)
    }

    #[test]
    fn reads_what_fast_float_reads() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(29);
        let mut text = Vec::new();
        let mut read_here = 0u32;
        for k in 0..600_000 {
            text.clear();
            if rng.random_range(0..8) == 0 {
                text.push(if rng.random() { b'-' } else { b'+' });
            }
            // Integer digits (leading zeros now and then), a point, decimals: up to 24
            // digits on either side, past the 19 significant digits read here.
            let int = rng.random_range(0..if k % 3 == 0 { 24 } else { 4 });
            for _ in 0..int {
                text.push(rng.random_range(b'0'..=b'9'));
            }
            if rng.random_range(0..16) != 0 {
                text.push(b'.');
            }
            for _ in 0..rng.random_range(0..24) {
                text.push(rng.random_range(b'0'..=b'9'));
            }
            match rng.random_range(0..40) {
                0 => text.push(b'e'),
                1 => text.extend_from_slice(b"e-3"),
                2 => text.push(b' '),
                3 => text.insert(0, b' '),
                4 => text.push(b'x'),
                _ => {}
            }
            let got = parse_f64(&text);
            assert_eq!(
                got.map(f64::to_bits),
                fast_float(&text),
                "{:?}",
                String::from_utf8_lossy(&text)
            );
            read_here += u32::from(read(&text).is_some());
        }
        // A third took the path under test (the rest are too long, have no point or
        // are not numbers), not the fallback.
        assert!(read_here > 150_000, "{read_here} read here");
    }

    #[test]
    fn rounds_halfway_and_near_halfway_decimals_as_fast_float_does() {
        // Halfway between two doubles, and a last digit either side of halfway:
        // integers past 2^53 (spacing 2) and halves and quarters below it, where
        // the round-to-even correction decides.
        let mut texts = Vec::new();
        for k in 0..3000u64 {
            let big = (1u64 << 53) + 2 * k + 1;
            texts.push(format!("{big}.0"));
            texts.push(format!("{}.0", big + 1));
            let base = (1u64 << 52) + k;
            for tail in ["5", "49999", "50001", "25", "75", "5000000000000000001"] {
                texts.push(format!("{base}.{tail}"));
            }
            let quarter = (1u64 << 51) + k;
            for tail in ["25", "75", "125", "375", "2500000001"] {
                texts.push(format!("{quarter}.{tail}"));
            }
        }
        // Seventeen to nineteen digits around random doubles' shortest forms.
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(31);
        let mut ryu = ryu::Buffer::new();
        for _ in 0..200_000 {
            let v: f64 = rng.random_range(1e-5..1e16);
            let mut t = ryu.format(v).to_string();
            if !t.contains('e') {
                for _ in 0..rng.random_range(0..4) {
                    t.push(char::from(rng.random_range(b'0'..=b'9')));
                }
                texts.push(t);
            }
        }
        for t in &texts {
            assert_eq!(
                parse_f64(t.as_bytes()).map(f64::to_bits),
                fast_float(t.as_bytes()),
                "{t}"
            );
        }
    }

    #[test]
    fn the_power_table_is_five_to_the_q_normalised() {
        // c = ⌊2^b / 5^p⌋ + 1 in [2^127, 2^128) for p > 0 (fast_float's rounding up of
        // the reciprocal), and 5^0 = 2^127 for p = 0: checked as c · 5^p against 2^b
        // in 192 bits.
        for p in 0..POW5_128.len() {
            let (hi, lo) = POW5_128[POW5_128.len() - 1 - p];
            let c = u128::from(hi) << 64 | u128::from(lo);
            assert!(c >> 127 == 1, "normalised");
            let five = 5u128.pow(p as u32);
            // c · 5^p = top · 2^64 + low, with c split in 64-bit halves.
            let low_part = u128::from(lo) * five;
            let high_part = u128::from(hi) * five + (low_part >> 64);
            let (top, bottom) = (high_part, low_part as u64);
            if p == 0 {
                assert_eq!(c, 1 << 127);
                continue;
            }
            // c · 5^p is just above a power of two, 2^b, by at most 5^p:
            // top · 2^64 + bottom − 2^b in (0, 5^p].
            let b = 127 - top.leading_zeros();
            let excess = (top - (1u128 << b)) << 64 | u128::from(bottom);
            assert!(excess > 0 && excess <= five, "p = {p}: excess {excess}");
        }
    }
}
