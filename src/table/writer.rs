//! Streaming CSV writer with shortest round-trip float formatting.

use std::io::Write;

use super::number::write_f64;
use crate::error::{Error, Result};

/// Writes a CSV table one row at a time into a reused line buffer.
///
/// Nothing is allocated per row; [`end_row`](Self::end_row) hands the finished line
/// to the underlying writer, and [`flush`](Self::flush) pushes it out (live capture
/// flushes every row, files flush at the end).
pub struct TableWriter<W: Write> {
    out: W,
    line: Vec<u8>,
    fields: usize,
    precision: Option<usize>,
    ryu: ryu::Buffer,
}

impl<W: Write> TableWriter<W> {
    /// A writer over `out`; `precision` rounds floats to that many decimals.
    pub fn new(out: W, precision: Option<usize>) -> Self {
        TableWriter {
            out,
            line: Vec::with_capacity(256),
            fields: 0,
            precision,
            ryu: ryu::Buffer::new(),
        }
    }

    /// Writes the header row.
    pub fn header<S: AsRef<str>>(&mut self, names: &[S]) -> Result<()> {
        for n in names {
            self.text(n.as_ref().as_bytes());
        }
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
        self.line.push(b'\n');
        let r = self.out.write_all(&self.line);
        self.line.clear();
        self.fields = 0;
        r.map_err(|e| Error::io("writing output", e))
    }

    /// Flushes the underlying writer.
    pub fn flush(&mut self) -> Result<()> {
        self.out.flush().map_err(|e| Error::io("writing output", e))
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
}
