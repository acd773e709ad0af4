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

/// An input row as a filter passes it through: its text when the reader has it
/// ([`TableReader::row_text`](super::TableReader::row_text)), else its record.
#[derive(Debug, Clone, Copy)]
pub enum Row<'a> {
    /// The fields with a comma between, none needing quotes.
    Text(&'a [u8]),
    /// The fields as a record.
    Record(&'a ByteRecord),
}

/// The placement of a filter's output columns over an input header.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// Per input column, the output value that replaces it.
    replace: Vec<Option<usize>>,
    /// Output values appended after the input columns.
    appended: Vec<usize>,
    /// Output values written as integers (flags such as `still`).
    integer: Vec<bool>,
    /// The appended values when they are floats in output order (a filter's usual
    /// case): written as one run.
    appended_run: Option<std::ops::Range<usize>>,
    /// No output replaces an input column.
    passes_every_column: bool,
    header: Vec<String>,
}

impl Layout {
    /// The layout of `outputs` over `headers`; the outputs named in `integers` are
    /// written as whole numbers.
    pub fn new(headers: &[String], outputs: &[&str], integers: &[&str]) -> Layout {
        let replace: Vec<Option<usize>> = headers
            .iter()
            .map(|h| outputs.iter().position(|e| e == h))
            .collect();
        let appended: Vec<usize> = (0..outputs.len())
            .filter(|&k| !headers.iter().any(|h| h == outputs[k]))
            .collect();
        let mut header = headers.to_vec();
        header.extend(appended.iter().map(|&k| outputs[k].to_string()));
        let integer: Vec<bool> = outputs.iter().map(|o| integers.contains(o)).collect();
        let appended_run = match (appended.first(), appended.last()) {
            (Some(&a), Some(&b))
                if b + 1 - a == appended.len() && !integer[a..=b].contains(&true) =>
            {
                Some(a..b + 1)
            }
            _ => None,
        };
        Layout {
            passes_every_column: replace.iter().all(Option::is_none),
            replace,
            appended,
            integer,
            appended_run,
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

    /// [`Layout::write`] from the input row, as text or as a record.
    pub fn write_row<W: Write>(
        &self,
        w: &mut TableWriter<W>,
        row: Row<'_>,
        values: &[f64],
    ) -> Result<()> {
        match row {
            Row::Text(text) => self.write_text(w, text, values),
            Row::Record(record) => self.write(w, record, values),
        }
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
        self.write_appended(w, values);
        w.end_row()
    }

    /// [`Layout::write`] from the input row's text: its fields with a comma between,
    /// none needing quotes (a [`TableReader::row_text`](super::TableReader::row_text)).
    /// Where no output replaces an input column the text goes out in one copy.
    pub fn write_text<W: Write>(
        &self,
        w: &mut TableWriter<W>,
        text: &[u8],
        values: &[f64],
    ) -> Result<()> {
        if !self.passes_every_column {
            return self.write_fields(w, text.split(|&b| b == b','), values);
        }
        w.joined(text, self.replace.len());
        self.write_appended(w, values);
        w.end_row()
    }

    /// The outputs appended after the input's columns.
    #[inline]
    fn write_appended<W: Write>(&self, w: &mut TableWriter<W>, values: &[f64]) {
        match &self.appended_run {
            Some(run) => w.f64s(&values[run.clone()]),
            None => {
                for &k in &self.appended {
                    self.value(w, k, values[k]);
                }
            }
        }
    }

    fn value<W: Write>(&self, w: &mut TableWriter<W>, k: usize, v: f64) {
        if self.integer[k] {
            w.int(v as i64);
        } else {
            w.f64(v);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The row written a field at a time, as the layout places it.
    fn reference(layout: &Layout, record: &ByteRecord, values: &[f64]) -> Vec<u8> {
        let mut w = TableWriter::new(Vec::new(), None);
        for (i, field) in record.iter().enumerate() {
            match layout.replace[i] {
                Some(k) => layout.value(&mut w, k, values[k]),
                None => w.text(field),
            }
        }
        for &k in &layout.appended {
            layout.value(&mut w, k, values[k]);
        }
        w.end_row().unwrap();
        w.into_inner().unwrap()
    }

    #[test]
    fn appended_floats_in_one_run_are_the_floats_one_at_a_time() {
        let headers: Vec<String> = ["t", "px", "note"].map(String::from).to_vec();
        let record = ByteRecord::from(vec!["0.5", "9", "hi"]);
        let values = [1.5, 2.25, 1.0, -3.0];
        let cases: [(&[&str], &[&str]); 4] = [
            (&["qw", "qx", "qy", "qz"], &[]),
            (&["px", "py", "still", "pz"], &["still"]),
            (&["py", "px", "pz", "vx"], &[]),
            (&["py", "pz", "vx", "still"], &["still"]),
        ];
        for (outputs, integers) in cases {
            let layout = Layout::new(&headers, outputs, integers);
            let mut w = TableWriter::new(Vec::new(), None);
            layout.write(&mut w, &record, &values).unwrap();
            let ours = w.into_inner().unwrap();
            assert_eq!(ours, reference(&layout, &record, &values), "{outputs:?}");
        }
        let run = |o: &[&str], i: &[&str]| Layout::new(&headers, o, i).appended_run;
        assert_eq!(run(&["qw", "qx", "qy", "qz"], &[]), Some(0..4));
        assert_eq!(run(&["py", "px", "pz"], &[]), None);
        assert_eq!(run(&["px", "py", "still"], &["still"]), None);
    }

    #[test]
    fn a_row_written_from_its_text_is_the_row_written_from_its_fields() {
        let headers: Vec<String> = ["t", "px", "note"].map(String::from).to_vec();
        let text = b"0.5,9,hi there";
        let record = ByteRecord::from(vec!["0.5", "9", "hi there"]);
        let values = [1.5, 2.25, 1.0];
        for pipelined in [false, true] {
            // Appended only (one copy), a column replaced, an integer flag appended.
            for (outputs, integers) in [
                (&["qw", "qx", "qy"][..], &[][..]),
                (&["py", "px", "pz"][..], &[][..]),
                (&["still", "py", "pz"][..], &["still"][..]),
            ] {
                let layout = Layout::new(&headers, outputs, integers);
                let mut a = TableWriter::with_pipeline(Vec::new(), None, pipelined);
                let mut b = TableWriter::with_pipeline(Vec::new(), None, pipelined);
                for _ in 0..3 {
                    layout.write_text(&mut a, text, &values).unwrap();
                    layout.write(&mut b, &record, &values).unwrap();
                }
                assert_eq!(
                    a.into_inner().unwrap(),
                    b.into_inner().unwrap(),
                    "{outputs:?}"
                );
            }
        }
    }
}
