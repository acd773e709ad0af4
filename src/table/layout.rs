//! Where a filter's own columns go in its output: a column it writes replaces the input
//! column of the same name, in place, or is appended after the input's columns; every
//! other input column passes through as text.
//!
//! ```
//! use imukit::table::layout::Layout;
//! use imukit::table::TableWriter;
//!
//! let headers = ["t".to_string(), "px".to_string(), "note".to_string()];
//! let layout = Layout::new(&headers, &["px", "py"], &[]);
//! assert_eq!(layout.header(), ["t", "px", "note", "py"]);
//! let mut w = TableWriter::new(Vec::new(), None);
//! let record = csv::ByteRecord::from(vec!["0.5", "9", "hi"]);
//! layout.write(&mut w, &record, &[1.5, 2.0]).unwrap();
//! // The rows reach the writer underneath by flush, into_inner or drop.
//! assert_eq!(w.into_inner().unwrap(), b"0.5,1.5,hi,2.0\n");
//! ```

use std::io::Write;

use csv::ByteRecord;

use super::TableWriter;
use crate::error::Result;

/// The placement of a filter's output columns over an input header.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// Per input column, the output value that replaces it.
    replace: Vec<Option<usize>>,
    /// Output values appended after the input columns.
    appended: Vec<usize>,
    /// Output values written as integers (flags such as `still`).
    integer: Vec<bool>,
    header: Vec<String>,
}

impl Layout {
    /// The layout of `outputs` over `headers`; the outputs named in `integers` are
    /// written as whole numbers.
    pub fn new(headers: &[String], outputs: &[&str], integers: &[&str]) -> Layout {
        let replace = headers
            .iter()
            .map(|h| outputs.iter().position(|e| e == h))
            .collect();
        let appended: Vec<usize> = (0..outputs.len())
            .filter(|&k| !headers.iter().any(|h| h == outputs[k]))
            .collect();
        let mut header = headers.to_vec();
        header.extend(appended.iter().map(|&k| outputs[k].to_string()));
        Layout {
            replace,
            appended,
            integer: outputs.iter().map(|o| integers.contains(o)).collect(),
            header,
        }
    }

    /// The output header.
    pub fn header(&self) -> &[String] {
        &self.header
    }

    /// Writes one row: the input `record` with `values` (one per output) in place.
    pub fn write<W: Write>(
        &self,
        w: &mut TableWriter<W>,
        record: &ByteRecord,
        values: &[f64],
    ) -> Result<()> {
        self.write_fields(w, record.iter(), values)
    }

    /// [`Layout::write`] from the input row's fields, however they are kept.
    pub fn write_fields<'f, W: Write>(
        &self,
        w: &mut TableWriter<W>,
        fields: impl Iterator<Item = &'f [u8]>,
        values: &[f64],
    ) -> Result<()> {
        for (i, field) in fields.enumerate() {
            match self.replace.get(i).copied().flatten() {
                Some(k) => self.value(w, k, values[k]),
                None => w.text(field),
            }
        }
        for &k in &self.appended {
            self.value(w, k, values[k]);
        }
        w.end_row()
    }

    fn value<W: Write>(&self, w: &mut TableWriter<W>, k: usize, v: f64) {
        if self.integer[k] {
            w.int(v as i64);
        } else {
            w.f64(v);
        }
    }
}
