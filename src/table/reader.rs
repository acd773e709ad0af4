//! Streaming CSV reader: header lookup by name, typed f64 fields, error positions.

use std::io::{BufReader, Cursor, Read};

use csv::ByteRecord;

use super::ahead::{Block, ReadAhead};
use super::header;
use super::number::parse_f64;
use super::shortest::Shortest;
use super::splitter::{SplitError, Splitter};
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

/// Records read before the rest are cut and parsed on the helper thread: a small table
/// is read without handing it any.
const AHEAD_AFTER: u64 = 4096;

/// Where the records come from.
// One per reader, matched on every field read: boxing a variant would only add a
// pointer to follow.
#[allow(clippy::large_enum_variant)]
enum Rows<'a> {
    /// Cut here, one at a time, into `TableReader::record`.
    Here(Splitter<'a>),
    /// Cut and parsed on the helper thread: the current block and the next record's
    /// index in it.
    Ahead {
        ahead: ReadAhead<'a>,
        block: Block,
        next: usize,
    },
    /// Switching between the two, or stopped at an error.
    Stopped,
}

/// A streaming reader of one CSV table that holds one record at a time.
///
/// Header names are trimmed and a leading `#` is removed from the first one. Past
/// the first few thousand records, and where [`crate::threads::second_core`] allows,
/// the records are cut and parsed on the helper thread ahead of the caller; the
/// records, values and errors are the same.
pub struct TableReader<'a> {
    rows_from: Rows<'a>,
    delimiter: u8,
    /// The records are cut from the input's own bytes (its delimiter is not whitespace,
    /// which is read as commas).
    verbatim: bool,
    /// Records read before reading ahead; `None`: never.
    ahead_after: Option<u64>,
    /// Columns (bit i: column i) the tool does not read as numbers, left unparsed
    /// when read ahead (see [`parse_only`](Self::parse_only)).
    unparsed: u64,
    /// Whether the helper thread notes the fields whose text is the writer's own
    /// (see [`note_shortest`](Self::note_shortest)).
    mark_shortest: bool,
    headers: Vec<String>,
    /// The current record when cut here.
    record: ByteRecord,
    /// The current record when read ahead, made when asked for.
    made: std::cell::OnceCell<ByteRecord>,
    /// The buffers of the last one made.
    spare: std::cell::Cell<Option<ByteRecord>>,
    /// Line of the current record, counted from the header line.
    record_line: u64,
    skipped_lines: u64,
    rows: u64,
    last_time: std::cell::Cell<Option<f64>>,
    gaps: std::cell::RefCell<super::gaps::Gaps>,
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
        let mut split = Splitter::new(source, byte);
        split.start().map_err(|e| split_error(e, skipped_lines))?;
        let mut record = ByteRecord::new();
        let headers = match &opts.names {
            Some(names) => names.clone(),
            None => {
                // The first line is not blank, so it is a record.
                split
                    .next_record(&mut record)
                    .map_err(|e| split_error(e, skipped_lines))?;
                header::names(record.iter())
            }
        };
        header::unique(&headers)?;
        Ok(TableReader {
            rows_from: Rows::Here(split),
            delimiter: byte,
            verbatim: !matches!(delimiter, Delimiter::Whitespace),
            ahead_after: crate::threads::second_core().then_some(AHEAD_AFTER),
            unparsed: 0,
            mark_shortest: false,
            headers,
            record,
            made: std::cell::OnceCell::new(),
            spare: std::cell::Cell::new(None),
            record_line: 0,
            skipped_lines,
            rows: 0,
            last_time: std::cell::Cell::new(None),
            gaps: Default::default(),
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
        if let Some(made) = self.made.take() {
            self.spare.set(Some(made));
        }
        let line = self
            .next_line()
            .map_err(|e| split_error(e, self.skipped_lines))?;
        let Some(line) = line else {
            return Ok(false);
        };
        self.record_line = line;
        self.rows += 1;
        if self.rows.is_multiple_of(crate::interrupt::POLL_ROWS) {
            crate::interrupt::check()?;
        }
        Ok(true)
    }

    /// Moves to the next record, wherever it comes from; its line.
    fn next_line(&mut self) -> std::result::Result<Option<u64>, SplitError> {
        loop {
            match &mut self.rows_from {
                Rows::Here(split) => {
                    if self.ahead_after.is_some_and(|n| self.rows >= n) {
                        self.ahead_after = None;
                        self.read_ahead();
                        continue;
                    }
                    return split.next_record(&mut self.record);
                }
                Rows::Ahead { ahead, block, next } => {
                    if *next < block.len() {
                        *next += 1;
                        return Ok(Some(block.line(*next - 1)));
                    }
                    if let Some(e) = block.take_error() {
                        self.rows_from = Rows::Stopped;
                        return Err(e);
                    }
                    if let Some(b) = ahead.next_block() {
                        ahead.recycle(std::mem::replace(block, b));
                        *next = 0;
                        continue;
                    }
                    // No more from the thread: the end, or a quote to cut here.
                    let Rows::Ahead { ahead, .. } =
                        std::mem::replace(&mut self.rows_from, Rows::Stopped)
                    else {
                        unreachable!("matched above")
                    };
                    self.rows_from = Rows::Here(ahead.finish()?);
                }
                Rows::Stopped => return Ok(None),
            }
        }
    }

    /// Goes on cutting and parsing on the helper thread (if there is one).
    fn read_ahead(&mut self) {
        let Rows::Here(split) = std::mem::replace(&mut self.rows_from, Rows::Stopped) else {
            return;
        };
        self.rows_from = match ReadAhead::start(split.into_parts(), self.delimiter) {
            Ok(mut ahead) => {
                ahead.leave_unparsed(self.unparsed);
                ahead.mark_shortest(self.mark_shortest);
                Rows::Ahead {
                    ahead,
                    block: Block::default(),
                    next: 0,
                }
            }
            Err((leftover, source, eof, at)) => {
                Rows::Here(Splitter::resume(leftover, source, eof, self.delimiter, at))
            }
        };
    }

    /// Says that the tool reads numbers only from `columns` (indices): the others
    /// are not parsed when read ahead, the work a passthrough column costs. Reading one
    /// of them as a number all the same gives the same value, parsed then.
    pub fn parse_only(&mut self, columns: &[usize]) {
        let read = columns
            .iter()
            .filter(|&&c| c < 64)
            .fold(0u64, |bits, &c| bits | 1 << c);
        let width = self.headers.len().min(64);
        let all = if width == 64 {
            u64::MAX
        } else {
            (1 << width) - 1
        };
        self.unparsed = all & !read;
        if let Rows::Ahead { ahead, .. } = &mut self.rows_from {
            ahead.leave_unparsed(self.unparsed);
        }
    }

    /// Says that the tool writes some fields' values unchanged, through
    /// [`shortest`](Self::shortest): when read ahead, the helper then notes
    /// which fields' texts are what the writer writes for their value.
    pub fn note_shortest(&mut self) {
        self.mark_shortest = true;
        if let Rows::Ahead { ahead, .. } = &mut self.rows_from {
            ahead.mark_shortest(true);
        }
    }

    /// Field `idx` when its text is byte for byte what the writer writes for its value
    /// (see [`crate::table::shortest`]): a tool writing that value unchanged copies the
    /// text with [`TableWriter::shortest`](super::TableWriter::shortest) instead of
    /// formatting it. Read ahead after [`note_shortest`](Self::note_shortest), the
    /// helper has looked; otherwise this looks now.
    #[inline]
    pub fn shortest(&self, idx: usize) -> Option<Shortest<'_>> {
        match self.ahead() {
            Some((block, r)) if self.mark_shortest => (idx < 64
                && block.shortest_of(r) >> idx & 1 == 1)
                .then(|| Shortest::known(block.field(r, idx), block.numbers_of(r)[idx])),
            _ => Shortest::read(self.field(idx)),
        }
    }

    /// The current record's [`row_text`](Self::row_text) when every one of its fields
    /// is [`shortest`](Self::shortest): the row the writer would write for its values,
    /// in one slice. `None` when the helper has not looked.
    #[inline]
    pub fn shortest_row(&self) -> Option<&[u8]> {
        let (block, r) = self.ahead()?;
        let width = block.width();
        let all = match width {
            0 => return None,
            1..64 => (1u64 << width) - 1,
            _ => return None,
        };
        (self.mark_shortest && block.shortest_of(r) == all)
            .then(|| self.row_text())
            .flatten()
    }

    /// The record being read ahead, and its index in its block.
    fn ahead(&self) -> Option<(&Block, usize)> {
        match &self.rows_from {
            Rows::Ahead { block, next, .. } if *next > 0 => Some((block, *next - 1)),
            _ => None,
        }
    }

    /// The current record (valid after a successful [`read`](Self::read)).
    pub fn record(&self) -> &ByteRecord {
        let Some((block, r)) = self.ahead() else {
            return &self.record;
        };
        self.made.get_or_init(|| {
            let mut record = self.spare.take().unwrap_or_default();
            record.clear();
            for field in block.fields(r) {
                record.push_field(field);
            }
            record
        })
    }

    /// The fields of the current record, in order (without making a `ByteRecord`
    /// of a record read ahead, as [`record`](Self::record) does).
    pub fn fields(&self) -> impl Iterator<Item = &[u8]> {
        let width = match self.ahead() {
            Some((block, _)) => block.width(),
            None => self.record.len(),
        };
        (0..width).map(|i| self.field(i))
    }

    /// The current record as the writer writes its fields (each with
    /// [`TableWriter::text`](super::TableWriter::text)): their bytes with a comma
    /// between, none needing quotes, when the record was read ahead from
    /// comma-separated text; `None` otherwise (then take [`fields`](Self::fields)).
    /// A whole row in one slice, for tools that keep or pass rows through unchanged.
    pub fn row_text(&self) -> Option<&[u8]> {
        match self.ahead() {
            Some((block, r)) if self.delimiter == b',' => Some(block.text(r)),
            _ => None,
        }
    }

    /// Whether the current record has a [`row_text`](Self::row_text), so that none of
    /// its fields needs quotes (without making the text).
    pub fn has_row_text(&self) -> bool {
        self.delimiter == b',' && self.ahead().is_some()
    }

    /// True when every [`row_text`](Self::row_text) is the input's line itself, its line
    /// end left off: the line [`line`](Self::line) says, byte for byte (false for a
    /// whitespace-delimited input, whose text has commas for the whitespace).
    pub fn text_is_verbatim(&self) -> bool {
        self.verbatim
    }

    /// The current record as a filter passes it through: its
    /// [`row_text`](Self::row_text) when it has one, else its [`record`](Self::record).
    pub fn row(&self) -> super::layout::Row<'_> {
        match self.row_text() {
            Some(text) => super::layout::Row::Text(text),
            None => super::layout::Row::Record(self.record()),
        }
    }

    /// Raw bytes of field `idx` of the current record.
    pub fn field(&self, idx: usize) -> &[u8] {
        match self.ahead() {
            Some((block, r)) => block.field(r, idx),
            None => self.record.get(idx).unwrap_or(b""),
        }
    }

    /// Field `idx` as a finite f64; the error names the line, column and value.
    pub fn f64(&self, idx: usize) -> Result<f64> {
        let parsed = match self.ahead() {
            Some((block, r)) => block.number(r, idx),
            None => parse_f64(self.field(idx)),
        };
        match parsed {
            Some(v) if v.is_finite() => Ok(v),
            _ => Err(self.number_error(idx, parsed)),
        }
    }

    /// Fields `idx` as finite f64s into `out`, one for each index in order; the
    /// error as [`f64`](Self::f64) gives it for the first that is not one (and `out`
    /// then holds no promised values). A row at a time instead of a field at a time:
    /// one look at where the record is.
    pub fn f64s(&self, idx: &[usize], out: &mut [f64]) -> Result<()> {
        debug_assert_eq!(idx.len(), out.len());
        if let Some((block, r)) = self.ahead() {
            let row = block.numbers_of(r);
            if gather_finite(row, idx, out) {
                return Ok(());
            }
            for (o, &i) in out.iter_mut().zip(idx) {
                match row.get(i) {
                    Some(&v) if v.is_finite() => *o = v,
                    // Not a number, or not parsed: the text says which.
                    _ => match block.number(r, i) {
                        Some(v) if v.is_finite() => *o = v,
                        parsed => return Err(self.number_error(i, parsed)),
                    },
                }
            }
            return Ok(());
        }
        for (o, &i) in out.iter_mut().zip(idx) {
            *o = self.f64(i)?;
        }
        Ok(())
    }

    /// Why field `idx`, read as `parsed`, is not a finite number.
    #[cold]
    fn number_error(&self, idx: usize, parsed: Option<f64>) -> Error {
        let raw = self.field(idx);
        match parsed {
            Some(_) => self.field_error(idx, "is not a finite number"),
            None if raw.is_empty() => self.field_error(idx, "is empty, a number is needed"),
            None => self.field_error(idx, "is not a number"),
        }
    }

    /// Field `idx` as the record's time stamp, s: a finite number after the previous
    /// row's stamp (the one rule every tool applies to `t`), or the error names the line.
    pub fn time(&self, idx: usize) -> Result<f64> {
        let t = self.f64(idx)?;
        self.step_time(idx, t)?;
        Ok(t)
    }

    /// [`time`](Self::time) of field `t_idx`, then [`f64s`](Self::f64s) of `idx`
    /// into `out`: the same results and errors, in one look at the record.
    pub fn time_and_f64s(&self, t_idx: usize, idx: &[usize], out: &mut [f64]) -> Result<f64> {
        debug_assert_eq!(idx.len(), out.len());
        if let Some((block, r)) = self.ahead() {
            let row = block.numbers_of(r);
            let t = row.get(t_idx).copied().unwrap_or(f64::NAN);
            if gather_finite(row, idx, out) & t.is_finite() {
                self.step_time(t_idx, t)?;
                return Ok(t);
            }
        }
        let t = self.time(t_idx)?;
        self.f64s(idx, out)?;
        Ok(t)
    }

    /// Checks that `t`, read from field `idx`, comes after the previous row's time
    /// stamp, and takes it as the latest.
    fn step_time(&self, idx: usize, t: f64) -> Result<()> {
        if let Some(previous) = self.last_time.get() {
            if t <= previous {
                return Err(Error::NotIncreasing {
                    line: self.line(),
                    column: self.headers.get(idx).cloned().unwrap_or_else(|| "t".into()),
                    value: String::from_utf8_lossy(self.field(idx)).into_owned(),
                    previous,
                });
            }
            self.gaps.borrow_mut().step(t - previous, t);
        }
        self.last_time.set(Some(t));
        Ok(())
    }

    /// The gaps among the time stamps read by [`time`](Self::time) so far.
    pub fn gaps(&self) -> super::gaps::Gaps {
        *self.gaps.borrow()
    }

    /// An error about field `idx` of the current record.
    pub fn field_error(&self, idx: usize, reason: &str) -> Error {
        let value = String::from_utf8_lossy(self.field(idx));
        let column = self.headers.get(idx).map(String::as_str).unwrap_or("?");
        Error::data(self.line(), column, &value, reason)
    }

    /// 1-based line number of the current record in the whole input.
    pub fn line(&self) -> u64 {
        self.record_line + self.skipped_lines
    }

    /// Number of records read so far.
    pub fn rows(&self) -> u64 {
        self.rows
    }
}

/// The parsed numbers `row[i]` of the fields `idx` into `out` (NaN past the row's
/// end); whether all are finite. Without a branch a field: the row is finite almost
/// always.
#[inline]
fn gather_finite(row: &[f64], idx: &[usize], out: &mut [f64]) -> bool {
    let mut finite = true;
    for (o, &i) in out.iter_mut().zip(idx) {
        let v = row.get(i).copied().unwrap_or(f64::NAN);
        finite &= v.is_finite();
        *o = v;
    }
    finite
}

fn detect_delimiter(line: &[u8]) -> Delimiter {
    for b in [b',', b';', b'\t'] {
        if line.contains(&b) {
            return Delimiter::Byte(b);
        }
    }
    Delimiter::Whitespace
}

fn split_error(e: SplitError, skipped_lines: u64) -> Error {
    match e {
        SplitError::Io(io) => Error::io("reading input", io),
        SplitError::Ragged {
            line,
            expected,
            found,
        } => Error::Data {
            line: Some(line + skipped_lines),
            column: None,
            value: None,
            reason: format!("has {found} fields, the header has {expected}"),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::TableWriter;

    /// Every record's line, fields and numbers, and the error that ended the
    /// reading, read ahead after `ahead_after` rows (`None`: never).
    /// Every record of `text` as the reader gives it, the error it stopped at, and how
    /// many records came with their text ([`TableReader::row_text`]).
    fn everything(text: &[u8], ahead_after: Option<u64>) -> (Vec<String>, Option<String>, usize) {
        // A pipe's way: a few hundred bytes at a time.
        struct Trickle<'t>(&'t [u8]);
        impl Read for Trickle<'_> {
            fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
                let n = buf.len().min(self.0.len()).min(777);
                buf[..n].copy_from_slice(&self.0[..n]);
                self.0 = &self.0[n..];
                Ok(n)
            }
        }
        let source: Box<dyn Read> = match ahead_after {
            Some(1) => Box::new(Trickle(text)),
            _ => Box::new(text),
        };
        let mut r = TableReader::new(source, &ReadOptions::default()).unwrap();
        r.ahead_after = ahead_after;
        let mut seen = Vec::new();
        let with_text = std::cell::Cell::new(0usize);
        loop {
            match r.read() {
                Ok(true) => {}
                Ok(false) => return (seen, None, with_text.get()),
                Err(e) => return (seen, Some(e.to_string()), with_text.get()),
            }
            let numbers: Vec<String> = (0..r.headers().len() + 1)
                .map(|i| match r.f64(i) {
                    Ok(v) => v.to_string(),
                    Err(e) => e.to_string(),
                })
                .collect();
            // A row at a time: the same values, or the first field's error.
            let columns: Vec<usize> = (0..r.headers().len()).collect();
            let mut row = vec![0.0; columns.len()];
            let one_by_one: Result<Vec<f64>, String> = columns
                .iter()
                .map(|&i| r.f64(i).map_err(|e| e.to_string()))
                .collect();
            let at_once = r.f64s(&columns, &mut row).map_err(|e| e.to_string());
            assert_eq!(at_once.map(|()| row), one_by_one, "line {}", r.line());
            let fields: Vec<String> = r
                .record()
                .iter()
                .map(|f| String::from_utf8_lossy(f).into_owned())
                .collect();
            assert!(r.fields().eq(r.record().iter()));
            if let Some(text) = r.row_text() {
                // The writer's bytes for the fields, a field at a time.
                let mut w = TableWriter::with_pipeline(Vec::new(), None, false);
                for f in r.fields() {
                    w.text(f);
                }
                w.end_row().unwrap();
                let mut expected = w.into_inner().unwrap();
                expected.pop();
                assert_eq!(text, &expected[..], "line {}", r.line());
                with_text.set(with_text.get() + 1);
            }
            assert_eq!(r.has_row_text(), r.row_text().is_some());
            assert_eq!(fields.len(), r.headers().len());
            for (i, f) in fields.iter().enumerate() {
                assert_eq!(r.field(i), f.as_bytes());
            }
            seen.push(format!("{} {fields:?} {numbers:?}", r.line()));
        }
    }

    #[test]
    fn columns_left_unparsed_read_as_they_would_parsed() {
        let mut text = String::from("t,a,b,c\n");
        for i in 0..20_000 {
            let b = match i % 5 {
                0 => "x".to_string(),
                1 => String::new(),
                2 => "NaN".into(),
                3 => "-inf".into(),
                _ => (i as f64 * 0.25).to_string(),
            };
            text.push_str(&format!("{i},{},{b},{}\n", (i as f64).sin(), -i));
        }
        // Every value and error as f64 and f64s give them, with `only` declared after
        // `after` rows (before or after the reading ahead starts).
        let read = |only: Option<&[usize]>, after: u64| -> Vec<String> {
            let mut r = TableReader::new(text.as_bytes(), &ReadOptions::default()).unwrap();
            r.ahead_after = Some(100);
            let mut out = Vec::new();
            while r.read().unwrap() {
                if r.rows() == after
                    && let Some(only) = only
                {
                    r.parse_only(only);
                }
                // Declared before the reading ahead started: no block parses column 1.
                if only == Some(&[0][..]) && after == 1 && r.rows() == 10_000 {
                    let (block, k) = r.ahead().expect("read ahead by now");
                    assert!(block.numbers_of(k)[1].is_nan(), "column 1 was parsed");
                }
                for i in 0..4 {
                    out.push(format!("{:?}", r.f64(i).map_err(|e| e.to_string())));
                }
                let mut row = [0.0; 4];
                // After an error `row` holds no promised values.
                match r.f64s(&[0, 1, 2, 3], &mut row) {
                    Ok(()) => out.push(format!("{row:?}")),
                    Err(e) => out.push(e.to_string()),
                }
            }
            out
        };
        let all = read(None, 0);
        for only in [&[0][..], &[1, 3], &[], &[2, 70]] {
            for after in [1, 5_000] {
                assert!(read(Some(only), after) == all, "{only:?} after {after}");
            }
        }
    }

    #[test]
    fn rows_from_a_slow_pipe_do_not_wait_for_more() {
        use std::cell::Cell;
        use std::rc::Rc;
        // A pipe that holds only the bytes released so far: a read with nothing
        // there would wait for the writer, which waits for the row asked for.
        struct Pipe {
            text: Vec<u8>,
            at: usize,
            released: Rc<Cell<usize>>,
        }
        impl Read for Pipe {
            fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
                let available = self.released.get() - self.at;
                assert!(
                    available > 0 || self.at == self.text.len(),
                    "read at byte {} with the rows asked for already there",
                    self.at
                );
                let n = buf.len().min(available).min(777);
                buf[..n].copy_from_slice(&self.text[self.at..self.at + n]);
                self.at += n;
                Ok(n)
            }
        }
        let mut text = b"t,ax\n".to_vec();
        let mut ends = Vec::new();
        for i in 0..20_000 {
            text.extend_from_slice(format!("{i},{}\n", i % 7).as_bytes());
            ends.push(text.len());
        }
        let released = Rc::new(Cell::new(ends[0]));
        let pipe = Pipe {
            text: text.clone(),
            at: 0,
            released: released.clone(),
        };
        let mut r = TableReader::new(pipe, &ReadOptions::default()).unwrap();
        r.ahead_after = Some(AHEAD_AFTER);
        for (k, &end) in ends.iter().enumerate() {
            released.set(end.max(released.get()));
            assert!(r.read().unwrap());
            assert_eq!(r.f64(0).unwrap(), k as f64);
            if k == 10_000 {
                assert!(matches!(r.rows_from, Rows::Ahead { .. }));
            }
        }
        released.set(text.len());
        assert!(!r.read().unwrap());
    }

    #[test]
    fn reading_ahead_reads_what_reading_here_reads() {
        // Many chunks of rows, with what the helper must hand back: blank
        // lines, CRLF and lone CR line ends, text, then a quote (the rest is cut
        // here), or a ragged row.
        let mut body = String::from("# comment\nt,ax,note\n");
        for i in 0..30_000 {
            let end = match i % 7 {
                0 => "\r\n",
                3 => "\r",
                _ => "\n",
            };
            let note = if i % 11 == 0 { "NaN" } else { "x" };
            body.push_str(&format!(
                "{},{},{note}{end}",
                i as f64 * 0.005,
                (i as f64).sin()
            ));
            if i % 1000 == 5 {
                body.push_str("\n\n");
            }
        }
        let quoted = format!("{body}9,\"1,5\",\"two\nlines\"\n10,2,y\n11,,z\n");
        let ragged = format!("{body}9,1\n10,2,y\n");
        let cases = [(body, None), (quoted, Some("11,,z")), (ragged, None)];
        for (i, (text, last)) in cases.into_iter().enumerate() {
            let here = everything(text.as_bytes(), None);
            assert!(here.0.len() >= 30_000);
            if let Some(last) = last {
                let fields = last.split(',').collect::<Vec<_>>();
                assert!(here.0.last().unwrap().contains(&format!("{fields:?}")));
            }
            assert_eq!(here.1.is_some(), i == 2, "{:?}", here.1);
            for after in [0, 1, 4096] {
                let ahead = everything(text.as_bytes(), Some(after));
                assert_eq!(ahead.1, here.1, "read ahead after {after}");
                // Read here, no record has its text; read ahead, all but the first
                // `after` and those in the chunk with a quote (read here) do.
                assert_eq!(here.2, 0);
                let missing = 30_000 - after as usize - ahead.2;
                if i == 1 {
                    // The chunk holding the quote (rows of 20 bytes or more).
                    assert!(missing < super::super::ahead::CHUNK / 20, "{missing}");
                } else {
                    assert_eq!(missing, 0);
                }
                assert!(
                    ahead.0 == here.0,
                    "read ahead after {after}: the records differ"
                );
            }
        }
    }

    #[test]
    fn readers_on_several_threads_share_the_helper_and_keep_their_records() {
        // Each reader's chunks come back to it, in order, while the others' go
        // through the same helper.
        let texts: Vec<String> = (0..4)
            .map(|k| {
                let mut body = format!("t,v{k}\n");
                for i in 0..40_000 {
                    body.push_str(&format!(
                        "{},{}\n",
                        i as f64 * 0.005,
                        (i * (k + 1)) as f64 / 7.0
                    ));
                }
                body
            })
            .collect();
        let ahead: Vec<_> = std::thread::scope(|scope| {
            let readers: Vec<_> = texts
                .iter()
                .map(|text| scope.spawn(|| everything(text.as_bytes(), Some(0))))
                .collect();
            readers.into_iter().map(|r| r.join().unwrap()).collect()
        });
        for (k, (text, got)) in texts.iter().zip(&ahead).enumerate() {
            let here = everything(text.as_bytes(), None);
            assert_eq!(here.0.len(), 40_000);
            assert!(got.0 == here.0, "reader {k}: the records differ");
            assert_eq!(got.1, here.1);
            if crate::threads::helper_ready() {
                // All of them read ahead.
                assert_eq!(got.2, 40_000, "reader {k}");
            }
        }
    }

    #[test]
    fn time_and_values_at_once_are_time_then_values() {
        // Good rows among bad ones: a time that does not increase, a time or a value
        // not a number or not finite, an empty one; read here and read ahead.
        let mut text = String::from("a,t,b,c\n");
        for i in 0..9000 {
            let t = match i % 97 {
                5 => "x".to_string(),
                9 => (i as f64 * 0.005 - 1.0).to_string(),
                13 => String::new(),
                _ => (i as f64 * 0.005).to_string(),
            };
            let b = match i % 89 {
                3 => "NaN".to_string(),
                4 => "1e999".to_string(),
                7 => String::new(),
                _ => format!("{}", (i as f64).cos()),
            };
            text.push_str(&format!("{i},{t},{b},{}\n", -(i as f64)));
        }
        for ahead_after in [None, Some(0), Some(100)] {
            let mut at_once = open(&text);
            let mut apart = open(&text);
            at_once.ahead_after = ahead_after;
            apart.ahead_after = ahead_after;
            let (mut ok, mut failed) = (0, 0);
            while at_once.read().unwrap() {
                assert!(apart.read().unwrap());
                let (mut v1, mut v2) = ([0.0; 2], [0.0; 2]);
                let one = at_once.time_and_f64s(1, &[3, 2], &mut v1);
                let two = apart
                    .time(1)
                    .and_then(|t| apart.f64s(&[3, 2], &mut v2).map(|()| t));
                match (one, two) {
                    (Ok(a), Ok(b)) => {
                        assert_eq!((a.to_bits(), v1), (b.to_bits(), v2));
                        ok += 1;
                    }
                    (Err(a), Err(b)) => {
                        assert_eq!(a.to_string(), b.to_string());
                        failed += 1;
                    }
                    (a, b) => panic!("{a:?} against {b:?}"),
                }
            }
            assert!(ok > 8000 && failed > 300, "{ok} {failed}");
        }
    }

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
