//! Float parsing from bytes and shortest round-trip formatting.

use std::io::Write;

/// Parses an ASCII decimal float (surrounding blanks allowed); `None` if it is not one.
///
/// Accepts decimal and exponent forms plus `NaN` and `inf`; the caller decides whether
/// non-finite values are allowed. The whole field must be the number.
#[inline]
pub fn parse_f64(bytes: &[u8]) -> Option<f64> {
    let b = bytes.trim_ascii();
    if b.is_empty() {
        return None;
    }
    fast_float2::parse(b).ok()
}

/// Writes `v` in shortest round-trip form (ryu), or with `precision` decimals.
#[inline]
pub fn write_f64(out: &mut Vec<u8>, buf: &mut ryu::Buffer, v: f64, precision: Option<usize>) {
    match precision {
        None => {
            if v.is_finite() {
                out.extend_from_slice(buf.format_finite(v).as_bytes());
            } else {
                out.extend_from_slice(buf.format(v).as_bytes());
            }
        }
        Some(p) => {
            // Writing into a Vec cannot fail.
            let _ = write!(out, "{v:.p$}");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_and_round_trip() {
        assert_eq!(parse_f64(b" -1.25e3 "), Some(-1250.0));
        assert_eq!(parse_f64(b"1.2.3"), None);
        assert_eq!(parse_f64(b""), None);
        let mut out = Vec::new();
        let mut buf = ryu::Buffer::new();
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
