//! Streaming CSV reader: header lookup by name, typed f64 fields, error positions.

use std::io::{BufReader, Cursor, Read};

use csv::ByteRecord;

use super::header;
use super::number::parse_f64;
use super::whitespace::WhitespaceToComma;
use crate::error::{Error, NameList, Result};

/// How fields are separated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Delimiter {
    /// Chosen from the first line: `,` if present, else `;`, else tab, else runs of spaces.
    #[default]
    Auto,
    /// One byte, e.g. `b','`.
    Byte(u8),
    /// Any run of spaces and tabs; leading and trailing blanks ignored.
    Whitespace,
}

/// Options of [`TableReader::new`].
#[derive(Debug, Clone, Default)]
pub struct ReadOptions {
    /// Field separator.
    pub delimiter: Delimiter,
    /// Names to use when the input has no header row; `None` means the first row is the header.
    pub names: Option<Vec<String>>,
    /// Keep `#` lines before the header instead of skipping them (EuRoC's header starts with `#`).
    pub keep_comments: bool,
}

/// A streaming reader of one CSV table that holds one record at a time.
///
/// Header names are trimmed and a leading `#` is removed from the first one.
pub struct TableReader<'a> {
    csv: csv::Reader<Box<dyn Read + 'a>>,
    headers: Vec<String>,
    record: ByteRecord,
    skipped_lines: u64,
    rows: u64,
    last_time: std::cell::Cell<Option<f64>>,
}

impl<'a> TableReader<'a> {
    /// Opens a table over `input` and reads its header (or takes `opts.names`).
    ///
    /// Empty input is an error naming what was expected.
    pub fn new(input: impl Read + 'a, opts: &ReadOptions) -> Result<Self> {
        let mut buffered = BufReader::with_capacity(1 << 16, input);
        let Some((first, skipped_lines)) = header::first_line(&mut buffered, opts.keep_comments)?
        else {
            return Err(Error::input(match &opts.names {
                None => "empty input: expected a CSV header line".to_string(),
                Some(_) => "empty input: no data rows".to_string(),
            }));
        };
        let delimiter = match opts.delimiter {
            Delimiter::Auto => detect_delimiter(&first),
            d => d,
        };
        let chained: Box<dyn Read + 'a> = Box::new(Cursor::new(first).chain(buffered));
        let (source, byte): (Box<dyn Read + 'a>, u8) = match delimiter {
            Delimiter::Whitespace => (Box::new(WhitespaceToComma::new(chained)), b','),
            Delimiter::Byte(b) => (chained, b),
            Delimiter::Auto => unreachable!("resolved above"),
        };
        let mut csv = csv::ReaderBuilder::new()
            .delimiter(byte)
            .has_headers(opts.names.is_none())
            .from_reader(source);
        let headers = match &opts.names {
            Some(names) => names.clone(),
            None => {
                let h = csv
                    .byte_headers()
                    .map_err(|e| csv_error(e, skipped_lines))?;
                header::names(h.iter())
            }
        };
        header::unique(&headers)?;
        Ok(TableReader {
            csv,
            headers,
            record: ByteRecord::new(),
            skipped_lines,
            rows: 0,
            last_time: std::cell::Cell::new(None),
        })
    }

    /// Counts `lines` more before the header than this reader saw (a caller that read
    /// them itself), so that line numbers in errors stay those of the whole input.
    pub fn skipping(mut self, lines: u64) -> Self {
        self.skipped_lines += lines;
        self
    }

    /// Column names in input order.
    pub fn headers(&self) -> &[String] {
        &self.headers
    }

    /// Index of the column called `name`.
    pub fn column(&self, name: &str) -> Option<usize> {
        self.headers.iter().position(|h| h == name)
    }

    /// Indices of all `names`; one error naming every missing column and the ones found.
    pub fn require(&self, names: &[&str]) -> Result<Vec<usize>> {
        let missing: Vec<String> = names
            .iter()
            .filter(|n| self.column(n).is_none())
            .map(|n| n.to_string())
            .collect();
        if missing.is_empty() {
            return Ok(names.iter().filter_map(|n| self.column(n)).collect());
        }
        Err(Error::input(format!(
            "missing column{} {}; the input has {}",
            if missing.len() > 1 { "s" } else { "" },
            NameList(&missing),
            NameList(&self.headers)
        )))
    }

    /// Reads the next record; `false` at the end of the input.
    pub fn read(&mut self) -> Result<bool> {
        match self.csv.read_byte_record(&mut self.record) {
            Ok(more) => {
                if more {
                    self.rows += 1;
                    if self.rows.is_multiple_of(crate::interrupt::POLL_ROWS) {
                        crate::interrupt::check()?;
                    }
                }
                Ok(more)
            }
            Err(e) => Err(csv_error(e, self.skipped_lines)),
        }
    }

    /// The current record (valid after a successful [`read`](Self::read)).
    pub fn record(&self) -> &ByteRecord {
        &self.record
    }

    /// Raw bytes of field `idx` of the current record.
    pub fn field(&self, idx: usize) -> &[u8] {
        self.record.get(idx).unwrap_or(b"")
    }

    /// Field `idx` as a finite f64; the error names the line, column and value.
    pub fn f64(&self, idx: usize) -> Result<f64> {
        let raw = self.field(idx);
        match parse_f64(raw) {
            Some(v) if v.is_finite() => Ok(v),
            Some(_) => Err(self.field_error(idx, "is not a finite number")),
            None if raw.is_empty() => Err(self.field_error(idx, "is empty, a number is needed")),
            None => Err(self.field_error(idx, "is not a number")),
        }
    }

    /// Field `idx` as the record's time stamp, s: a finite number after the previous
    /// row's stamp (the one rule every tool applies to `t`), or the error names the line.
    pub fn time(&self, idx: usize) -> Result<f64> {
        let t = self.f64(idx)?;
        if let Some(previous) = self.last_time.get()
            && t <= previous
        {
            return Err(Error::NotIncreasing {
                line: self.line(),
                column: self.headers.get(idx).cloned().unwrap_or_else(|| "t".into()),
                value: String::from_utf8_lossy(self.field(idx)).into_owned(),
                previous,
            });
        }
        self.last_time.set(Some(t));
        Ok(t)
    }

    /// An error about field `idx` of the current record.
    pub fn field_error(&self, idx: usize, reason: &str) -> Error {
        let value = String::from_utf8_lossy(self.field(idx));
        let column = self.headers.get(idx).map(String::as_str).unwrap_or("?");
        Error::data(self.line(), column, &value, reason)
    }

    /// 1-based line number of the current record in the whole input.
    pub fn line(&self) -> u64 {
        self.record.position().map_or(0, |p| p.line()) + self.skipped_lines
    }

    /// Number of records read so far.
    pub fn rows(&self) -> u64 {
        self.rows
    }
}

fn detect_delimiter(line: &[u8]) -> Delimiter {
    for b in [b',', b';', b'\t'] {
        if line.contains(&b) {
            return Delimiter::Byte(b);
        }
    }
    Delimiter::Whitespace
}

fn csv_error(e: csv::Error, skipped_lines: u64) -> Error {
    let line = e.position().map(|p| p.line() + skipped_lines);
    match e.into_kind() {
        csv::ErrorKind::Io(io) => Error::io("reading input", io),
        csv::ErrorKind::UnequalLengths {
            expected_len, len, ..
        } => Error::Data {
            line,
            column: None,
            value: None,
            reason: format!("has {len} fields, the header has {expected_len}"),
        },
        other => Error::Data {
            line,
            column: None,
            value: None,
            reason: format!("malformed CSV ({other:?})"),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn open(text: &str) -> TableReader<'_> {
        TableReader::new(text.as_bytes(), &ReadOptions::default()).unwrap()
    }

    #[test]
    fn skips_comments_and_names_lines() {
        let mut r = open("# made by hand\n# second\nt,ax\n0,1.5\n0.01,1.2.3\n");
        assert_eq!(r.headers(), ["t", "ax"]);
        assert!(r.read().unwrap());
        assert_eq!(r.f64(1).unwrap(), 1.5);
        assert_eq!(r.line(), 4);
        assert!(r.read().unwrap());
        let e = r.f64(1).unwrap_err().to_string();
        assert_eq!(e, "line 5, column \"ax\": \"1.2.3\" is not a number");
        assert!(!r.read().unwrap());
    }

    #[test]
    fn rejects_nan_and_empty() {
        let mut r = open("t,ax\n0,NaN\n1,\n");
        r.read().unwrap();
        assert!(
            r.f64(1)
                .unwrap_err()
                .to_string()
                .contains("not a finite number")
        );
        r.read().unwrap();
        assert!(r.f64(1).unwrap_err().to_string().contains("is empty"));
    }

    #[test]
    fn missing_columns_are_listed_with_what_was_found() {
        let r = open("t,ax,ay\n");
        let e = r.require(&["t", "az", "gx"]).unwrap_err().to_string();
        assert_eq!(
            e,
            "missing columns \"az\", \"gx\"; the input has \"t\", \"ax\", \"ay\""
        );
        assert_eq!(r.require(&["ay", "t"]).unwrap(), vec![2, 0]);
    }

    #[test]
    fn whitespace_and_headerless_input() {
        let opts = ReadOptions {
            names: Some(vec!["t".into(), "ax".into()]),
            ..Default::default()
        };
        let mut r = TableReader::new("   1.0e+00   3.3e+04\n 2   5\n".as_bytes(), &opts).unwrap();
        r.read().unwrap();
        assert_eq!(r.f64(1).unwrap(), 33000.0);
        assert_eq!(r.line(), 1);
        r.read().unwrap();
        assert_eq!(r.f64(0).unwrap(), 2.0);
        assert_eq!(r.line(), 2);
    }

    #[test]
    fn euroc_header_in_a_comment() {
        let opts = ReadOptions {
            keep_comments: true,
            ..Default::default()
        };
        let r = TableReader::new(
            "#timestamp [ns],w_RS_S_x [rad s^-1]\n1,2\n".as_bytes(),
            &opts,
        )
        .unwrap();
        assert_eq!(r.headers()[0], "timestamp [ns]");
    }

    #[test]
    fn ragged_rows_and_empty_input() {
        let mut r = open("a,b\n1,2\n3\n");
        r.read().unwrap();
        let e = r.read().unwrap_err().to_string();
        assert_eq!(e, "line 3: has 1 fields, the header has 2");
        let e = TableReader::new("".as_bytes(), &ReadOptions::default());
        assert!(e.err().unwrap().to_string().starts_with("empty input"));
    }
}
