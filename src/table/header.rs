//! Finding and reading a table's header, the same way for every reader.

use std::io::BufRead;

use crate::error::{Error, Result};

/// The longest line read while looking for the header (comments and blank lines
/// included), bytes.
pub const MAX_HEADER: usize = 1 << 20;

/// The first line of `input` that is neither blank nor (unless `keep_comments`) a `#`
/// comment, with its line end (LF, CRLF or a CR alone), and the number of lines skipped
/// before it; `None` at the end of the input. A line longer than [`MAX_HEADER`] is an error.
pub fn first_line(input: &mut impl BufRead, keep_comments: bool) -> Result<Option<(Vec<u8>, u64)>> {
    let mut skipped = 0u64;
    while let Some(line) = next_line(input)? {
        let comment = line.first() == Some(&b'#') && !keep_comments;
        let blank = line.iter().all(|b| b.is_ascii_whitespace());
        if !comment && !blank {
            return Ok(Some((line, skipped)));
        }
        skipped += 1;
    }
    Ok(None)
}

/// One line of `input` with its line end, at most [`MAX_HEADER`] bytes.
fn next_line(input: &mut impl BufRead) -> Result<Option<Vec<u8>>> {
    let mut line = Vec::new();
    loop {
        let buf = input
            .fill_buf()
            .map_err(|e| Error::io("reading input", e))?;
        if buf.is_empty() {
            return Ok((!line.is_empty()).then_some(line));
        }
        if line.last() == Some(&b'\r') {
            if buf[0] == b'\n' {
                line.push(b'\n');
                input.consume(1);
            }
            return Ok(Some(line));
        }
        let (used, done) = match memchr::memchr2(b'\n', b'\r', buf) {
            Some(i) => (i + 1, buf[i] == b'\n'),
            None => (buf.len(), false),
        };
        line.extend_from_slice(&buf[..used]);
        input.consume(used);
        if done {
            return Ok(Some(line));
        }
        if line.len() > MAX_HEADER {
            return Err(Error::input(format!(
                "no line end in the first {} MiB: not a table (or a header line longer than that)",
                MAX_HEADER >> 20
            )));
        }
    }
}

/// Column names from header fields: trimmed, and a leading `#` removed from the first
/// (EuRoC writes `#timestamp [ns]`).
pub fn names<'f>(fields: impl Iterator<Item = &'f [u8]>) -> Vec<String> {
    fields
        .enumerate()
        .map(|(i, f)| {
            let s = String::from_utf8_lossy(f);
            let s = s.trim();
            if i == 0 {
                // A byte-order mark (spreadsheet exports) is not part of the name.
                s.trim_start_matches('\u{feff}')
                    .trim_start_matches('#')
                    .trim()
                    .to_string()
            } else {
                s.to_string()
            }
        })
        .collect()
}

/// Whether `line` (from [`first_line`]) ends with a CR alone (classic Mac, some loggers).
pub fn cr_only(line: &[u8]) -> bool {
    line.ends_with(b"\r")
}

/// Refuses a header that names one column twice (which of the two is meant cannot be
/// known); empty names (a pandas index) are not compared.
pub fn unique(names: &[String]) -> Result<()> {
    let mut seen = std::collections::HashMap::with_capacity(names.len());
    for (j, name) in names.iter().enumerate() {
        if name.is_empty() {
            continue;
        }
        if let Some(&i) = seen.get(name.as_str()) {
            return Err(Error::input(format!(
                "the header names column {name:?} twice (fields {} and {}): rename one",
                i + 1,
                j + 1
            )));
        }
        seen.insert(name.as_str(), j);
    }
    Ok(())
}

/// The column names of a table whose start is `buf`, when `buf` holds its whole
/// header line (for a tool that chooses how to read before reading).
pub fn peek_names(buf: &[u8]) -> Option<Vec<String>> {
    let mut cursor = std::io::Cursor::new(buf);
    let (line, _) = first_line(&mut cursor, false).ok()??;
    if !matches!(line.last(), Some(b'\n' | b'\r')) {
        return None;
    }
    let delimiter = [b',', b';', b'\t']
        .into_iter()
        .find(|d| line.contains(d))
        .unwrap_or(b',');
    Some(names(line.split(|&b| b == delimiter)))
}
