//! Streaming CSV writer with shortest round-trip float formatting.

use std::io::Write;

use super::number::write_f64;
use crate::error::{Error, Result};

/// The most decimals `--precision` may ask for: beyond 17 significant digits an f64
/// holds nothing more, and 30 decimals cover the smallest values the tools write.
pub const MAX_PRECISION: usize = 30;

/// Writes a CSV table one row at a time into a reused line buffer.
///
/// Nothing is allocated per row; [`end_row`](Self::end_row) hands the finished line
/// to the underlying writer, and [`flush`](Self::flush) pushes it out (live capture
/// flushes every row, files flush at the end).
///
/// A row holding NaN or ±inf is not written: [`end_row`](Self::end_row) fails naming
/// the row and column (every imukit table is finite data; a tool that can say why a
/// value cannot be computed refuses its input before it gets here).
pub struct TableWriter<W: Write> {
    out: W,
    line: Vec<u8>,
    fields: usize,
    precision: Option<usize>,
    ryu: ryu::Buffer,
    names: Vec<String>,
    rows: u64,
    non_finite: Option<(usize, f64)>,
}

impl<W: Write> TableWriter<W> {
    /// A writer over `out`; `precision` rounds floats to that many decimals.
    pub fn new(out: W, precision: Option<usize>) -> Self {
        TableWriter {
            out,
            line: Vec::with_capacity(256),
            fields: 0,
            precision: precision.map(|p| p.min(MAX_PRECISION)),
            ryu: ryu::Buffer::new(),
            names: Vec::new(),
            rows: 0,
            non_finite: None,
        }
    }

    /// Writes the header row.
    pub fn header<S: AsRef<str>>(&mut self, names: &[S]) -> Result<()> {
        for n in names {
            self.text(n.as_ref().as_bytes());
        }
        self.names = names.iter().map(|n| n.as_ref().to_string()).collect();
        self.end_row()
    }

    #[inline]
    fn sep(&mut self) {
        if self.fields > 0 {
            self.line.push(b',');
        }
        self.fields += 1;
    }

    /// Appends a float field.
    #[inline]
    pub fn f64(&mut self, v: f64) {
        self.sep();
        if !v.is_finite() && self.non_finite.is_none() {
            self.non_finite = Some((self.fields - 1, v));
        }
        write_f64(&mut self.line, &mut self.ryu, v, self.precision);
    }

    /// Appends an integer field.
    #[inline]
    pub fn int(&mut self, v: i64) {
        self.sep();
        let _ = write!(self.line, "{v}");
    }

    /// Appends a text field, quoted if it holds a comma, quote or line break.
    pub fn text(&mut self, v: &[u8]) {
        self.sep();
        if v.iter().any(|b| matches!(b, b',' | b'"' | b'\n' | b'\r')) {
            self.line.push(b'"');
            for &b in v {
                if b == b'"' {
                    self.line.push(b'"');
                }
                self.line.push(b);
            }
            self.line.push(b'"');
        } else {
            self.line.extend_from_slice(v);
        }
    }

    /// Ends the current row and passes it to the underlying writer.
    #[inline]
    pub fn end_row(&mut self) -> Result<()> {
        if let Some((column, v)) = self.non_finite.take() {
            self.line.clear();
            self.fields = 0;
            let name = self.names.get(column).map_or_else(
                || format!("field {}", column + 1),
                |n| format!("column {n}"),
            );
            return Err(Error::input(format!(
                "output row {}, {name}: the result is {v} (an overflow or a division by zero \
                 from the input); the rows before it are written",
                self.rows
            )));
        }
        self.line.push(b'\n');
        let r = self.out.write_all(&self.line);
        self.line.clear();
        self.fields = 0;
        self.rows += 1;
        r.map_err(|e| Error::io("writing output", e))?;
        if self.rows.is_multiple_of(crate::interrupt::POLL_ROWS) {
            crate::interrupt::check()?;
        }
        Ok(())
    }

    /// The number errors give the row being written (1 for the first data row after
    /// the header).
    pub fn row_number(&self) -> u64 {
        self.rows
    }

    /// Flushes the underlying writer.
    pub fn flush(&mut self) -> Result<()> {
        self.out.flush().map_err(|e| Error::io("writing output", e))
    }

    /// The underlying writer, given back.
    pub fn into_inner(self) -> W {
        self.out
    }

    /// The underlying writer.
    pub fn get_mut(&mut self) -> &mut W {
        &mut self.out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_rows_and_quotes_text() {
        let mut w = TableWriter::new(Vec::new(), None);
        w.header(&["t", "note"]).unwrap();
        w.f64(0.5);
        w.text(b"a,b");
        w.end_row().unwrap();
        w.f64(1.0);
        w.text(b"say \"hi\"");
        w.end_row().unwrap();
        let s = String::from_utf8(w.out).unwrap();
        assert_eq!(s, "t,note\n0.5,\"a,b\"\n1.0,\"say \"\"hi\"\"\"\n");
    }

    #[test]
    fn a_non_finite_row_is_refused_and_the_rows_before_it_kept() {
        let mut w = TableWriter::new(Vec::new(), Some(usize::MAX));
        w.header(&["t", "px"]).unwrap();
        w.f64(0.0);
        w.f64(1.0);
        w.end_row().unwrap();
        w.f64(0.1);
        w.f64(f64::NAN);
        let e = w.end_row().unwrap_err().to_string();
        assert!(
            e.contains("output row 2, column px: the result is NaN"),
            "{e}"
        );
        assert_eq!(
            String::from_utf8(w.out).unwrap(),
            "t,px\n0.000000000000000000000000000000,1.000000000000000000000000000000\n"
        );
    }
}
