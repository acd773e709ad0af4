//! Finding and reading a table's header, the same way for every reader.

use std::io::BufRead;

use crate::error::{Error, Result};

/// The first line of `input` that is neither blank nor (unless `keep_comments`) a `#`
/// comment, with its line end, and the number of lines skipped before it; `None` at
/// the end of the input.
pub fn first_line(input: &mut impl BufRead, keep_comments: bool) -> Result<Option<(Vec<u8>, u64)>> {
    let mut line = Vec::new();
    let mut skipped = 0u64;
    loop {
        line.clear();
        let n = input
            .read_until(b'\n', &mut line)
            .map_err(|e| Error::io("reading input", e))?;
        if n == 0 {
            return Ok(None);
        }
        let comment = line.first() == Some(&b'#') && !keep_comments;
        let blank = line.iter().all(|b| b.is_ascii_whitespace());
        if !comment && !blank {
            return Ok(Some((line, skipped)));
        }
        skipped += 1;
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

/// Whether `line` ends its lines with CR alone (classic Mac, some loggers): a CR not
/// followed by LF before the first LF.
pub fn cr_only(line: &[u8]) -> bool {
    line.windows(2).any(|w| w[0] == b'\r' && w[1] != b'\n')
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
    if !line.ends_with(b"\n") {
        return None;
    }
    let delimiter = [b',', b';', b'\t']
        .into_iter()
        .find(|d| line.contains(d))
        .unwrap_or(b',');
    Some(names(line.split(|&b| b == delimiter)))
}
