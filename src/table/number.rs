//! Float parsing from bytes and shortest round-trip formatting.

use std::io::Write;

/// Parses an ASCII decimal float (surrounding blanks allowed); `None` if it is not one.
///
/// Accepts decimal and exponent forms plus `NaN` and `inf`; the caller decides whether
/// non-finite values are allowed. The whole field must be the number.
#[inline]
pub fn parse_f64(bytes: &[u8]) -> Option<f64> {
    // Fixed notation read by hand is a fifth cheaper than fast_float's general
    // parse (the same value to the bit; see `fixed`).
    match super::fixed::read(bytes) {
        Some(f) => Some(f.value),
        None => parse_other(bytes),
    }
}

/// [`parse_f64`] of a field that is not in fixed notation: fast_float's parse.
#[inline]
pub(crate) fn parse_other(bytes: &[u8]) -> Option<f64> {
    // Fields rarely have blanks: trimming only when the parse fails saved 6 % of a
    // passthrough's reading thread.
    match fast_float2::parse(bytes) {
        Ok(v) => Some(v),
        Err(_) => parse_trimmed(bytes),
    }
}

/// [`parse_f64`] of a field that is not a bare number: with its blanks cut.
#[cold]
#[inline(never)]
fn parse_trimmed(bytes: &[u8]) -> Option<f64> {
    let b = bytes.trim_ascii();
    if b.len() == bytes.len() {
        return None;
    }
    fast_float2::parse(b).ok()
}

/// Writes `v` in shortest round-trip form, or with `precision` decimals.
///
/// The shortest form is Żmij's digits (twice as fast as ryu's, the same digits)
/// laid out as ryu lays them out, the format of imukit's tables from the start:
/// `1e16`, `1.5e-7`, `0.005`, `3.0`.
#[inline(always)]
pub fn write_f64(out: &mut Vec<u8>, buf: &mut zmij::Buffer, v: f64, precision: Option<usize>) {
    match precision {
        None => {
            let text = buf.format(v).as_bytes();
            // Only a positive exponent has a sign to drop, and only |v| >= 1e16
            // has one.
            if v.abs() >= 1e15
                && let Some(plus) = memchr::memchr(b'+', text)
            {
                out.extend_from_slice(&text[..plus]);
                out.extend_from_slice(&text[plus + 1..]);
            } else {
                append_short(out, text);
            }
        }
        Some(p) => {
            // Writing into a Vec cannot fail.
            let _ = write!(out, "{v:.p$}");
        }
    }
}

/// Appends `bytes` (a number's text, say) in fixed-size pieces when it is at most
/// 24 bytes long: a copy of a length known only at run time is a call to `memcpy`,
/// which took a tenth of a passthrough's formatting thread, and going through the
/// `Vec` for each piece cost as much again as the copy.
#[inline]
pub(crate) fn append_short(out: &mut Vec<u8>, bytes: &[u8]) {
    let n = bytes.len();
    if n > 24 {
        out.extend_from_slice(bytes);
        return;
    }
    out.reserve(24);
    let len = out.len();
    let src = bytes.as_ptr();
    // SAFETY: `reserve` made room for 24 bytes past `len`, and every read below is
    // within `bytes` (n bytes): words are read at 0 and at n − 8 (n ≥ 8), or at 0
    // and n − 4 (4 ≤ n < 8), overlapping in the middle; the writes land at the same
    // offsets past `len`, so the n bytes past `len` are `bytes` and `set_len` covers
    // exactly them. Unaligned reads and writes of plain integers.
    unsafe {
        let dst = out.as_mut_ptr().add(len);
        match n {
            0..4 => {
                for k in 0..n {
                    *dst.add(k) = *src.add(k);
                }
            }
            4..8 => {
                let head = src.cast::<u32>().read_unaligned();
                let tail = src.add(n - 4).cast::<u32>().read_unaligned();
                dst.cast::<u32>().write_unaligned(head);
                dst.add(n - 4).cast::<u32>().write_unaligned(tail);
            }
            _ => {
                let head = src.cast::<u64>().read_unaligned();
                let tail = src.add(n - 8).cast::<u64>().read_unaligned();
                if n > 16 {
                    let middle = src.add(8).cast::<u64>().read_unaligned();
                    dst.add(8).cast::<u64>().write_unaligned(middle);
                }
                dst.cast::<u64>().write_unaligned(head);
                dst.add(n - 8).cast::<u64>().write_unaligned(tail);
            }
        }
        out.set_len(len + n);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    #[test]
    fn short_appends_are_whole() {
        let text: Vec<u8> = (0..30u8).collect();
        for n in 0..=30 {
            let mut out = b"ab".to_vec();
            append_short(&mut out, &text[..n]);
            assert_eq!(&out[..2], b"ab");
            assert_eq!(&out[2..], &text[..n], "{n} bytes");
        }
    }

    #[test]
    fn writes_what_ryu_writes() {
        let mut buf = zmij::Buffer::new();
        let mut ryu = ryu::Buffer::new();
        let mut out = b"x,".to_vec();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(13);
        let specials = [
            0.0, -0.0, 1.0, 1e15, 1e16, 9.999e15, 1e-5, 1e-4, 1.5e-7, 5e-324,
        ];
        let specials = specials
            .into_iter()
            .chain([f64::NAN, f64::INFINITY, -1e300]);
        for k in 0..300_000 {
            let bits: u64 = rng.random();
            // Any bits, then the kinds of numbers tables hold: time stamps, readings.
            let v = match k % 3 {
                0 => f64::from_bits(bits),
                1 => (bits % 1_000_000) as f64 * 0.005,
                _ => (bits as f64 / u64::MAX as f64 - 0.5) * 10f64.powi((k % 40) - 20),
            };
            for v in std::iter::once(v).chain(specials.clone().filter(|_| k == 0)) {
                out.truncate(2);
                write_f64(&mut out, &mut buf, v, None);
                assert_eq!(&out[2..], ryu.format(v).as_bytes(), "{v:e}");
            }
        }
    }

    #[test]
    fn parses_what_trimming_first_parses() {
        // The definition before blanks were trimmed only on failure.
        let trimmed_first = |b: &[u8]| {
            let b = b.trim_ascii();
            if b.is_empty() {
                None
            } else {
                fast_float2::parse::<f64, _>(b).ok()
            }
        };
        let alphabet = b" \t\r\n0123456789.eE+-naifNIF,x";
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(17);
        for k in 0..200_000 {
            let len = rng.random_range(0..12);
            let mut field: Vec<u8> = (0..len)
                .map(|_| alphabet[rng.random_range(0..alphabet.len())])
                .collect();
            if k % 2 == 0 {
                // Mostly numbers, with blanks around some.
                field = format!("{}", rng.random::<f64>() * 10f64.powi(k % 30 - 15)).into_bytes();
                if k % 4 == 0 {
                    field.insert(0, b' ');
                    field.push(b'\t');
                }
            }
            let (got, want) = (parse_f64(&field), trimmed_first(&field));
            assert_eq!(
                got.map(f64::to_bits),
                want.map(f64::to_bits),
                "{:?}",
                String::from_utf8_lossy(&field)
            );
        }
    }

    #[test]
    fn parse_and_round_trip() {
        assert_eq!(parse_f64(b" -1.25e3 "), Some(-1250.0));
        assert_eq!(parse_f64(b"1.2.3"), None);
        assert_eq!(parse_f64(b""), None);
        let mut out = Vec::new();
        let mut buf = zmij::Buffer::new();
        for v in [0.1, 9.80665, 1e-300, -123456.789, std::f64::consts::PI] {
            out.clear();
            write_f64(&mut out, &mut buf, v, None);
            assert_eq!(parse_f64(&out), Some(v));
        }
        out.clear();
        write_f64(&mut out, &mut buf, 2.0 / 3.0, Some(3));
        assert_eq!(out, b"0.667");
    }
}
