//! Telling a recording's format from its first line.

use super::arduino;
use crate::schema;

/// The formats a first line can reveal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sniffed {
    /// The thesis's logger: seven numbers.
    Arduino7,
    /// A CSV with canonical names (`t`, `ax` …).
    Csv,
    /// x-io Technologies' CSV.
    Xio,
    /// ASL/EuRoC `imu0/data.csv`.
    Euroc,
}

/// The format of a recording whose first meaningful line is `line`, if it tells.
///
/// ```
/// use imukit::capture::sniff::{Sniffed, sniff};
/// assert_eq!(sniff(b"-120 33 16400 5 -3 2 5"), Some(Sniffed::Arduino7));
/// assert_eq!(sniff(b"t,ax,ay,az"), Some(Sniffed::Csv));
/// assert_eq!(sniff(b"#timestamp [ns],w_RS_S_x [rad s^-1]"), Some(Sniffed::Euroc));
/// assert_eq!(sniff(b"Time,Foo"), None);
/// ```
pub fn sniff(line: &[u8]) -> Option<Sniffed> {
    if line.starts_with(b"#timestamp") {
        return Some(Sniffed::Euroc);
    }
    if arduino::parse_line(line).is_ok() {
        return Some(Sniffed::Arduino7);
    }
    let text = String::from_utf8_lossy(line);
    if text.contains("Gyroscope X (deg/s)") {
        return Some(Sniffed::Xio);
    }
    let names: Vec<&str> = text.split([',', ';', '\t']).map(str::trim).collect();
    if names.contains(&schema::T) || schema::IMU6.iter().any(|c| names.contains(c)) {
        return Some(Sniffed::Csv);
    }
    None
}

/// The first line of `buf` that is neither blank nor a `#` comment (EuRoC's
/// `#timestamp` header counts), without its line end (LF, CRLF or CR); empty when
/// there is none.
pub fn first_line(buf: &[u8]) -> &[u8] {
    meaningful_lines(buf).next().map_or(&[], |(_, line)| line)
}

/// True when `buf` holds its first meaningful line whole: a line end follows it.
pub fn has_first_line(buf: &[u8]) -> bool {
    meaningful_lines(buf)
        .next()
        .is_some_and(|(end, _)| end < buf.len())
}

/// The lines of `buf` that are neither blank nor comments, each with the index where it ends.
fn meaningful_lines(buf: &[u8]) -> impl Iterator<Item = (usize, &[u8])> {
    let mut start = 0;
    buf.split(|&b| b == b'\n' || b == b'\r')
        .filter_map(move |line| {
            let end = start + line.len();
            start = end + 1;
            let blank = line.iter().all(|b| b.is_ascii_whitespace());
            let comment = line.first() == Some(&b'#') && !line.starts_with(b"#timestamp");
            (!blank && !comment).then_some((end, line))
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_line_past_comments_and_any_line_end() {
        assert_eq!(first_line(b"\n# c\r\n\rt,ax\r1,2"), b"t,ax");
        assert!(has_first_line(b"# c\nt,ax\n") && !has_first_line(b"# c\nt,a"));
        assert!(!has_first_line(b"# only a comment\n") && first_line(b"  \n").is_empty());
    }
}
