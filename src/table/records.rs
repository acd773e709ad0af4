//! A table's records kept in memory compactly, for tools that must read a whole record
//! before they write it (imu-integrate's smoother): every record's bytes back to back,
//! about the size of the CSV text itself, instead of the text kept and parsed twice or
//! a `ByteRecord` (three allocations) per row. A record whose fields need no quotes
//! is kept as the writer writes it (its fields with a comma between), so that it goes
//! back out in one copy ([`Records::text`]); any other as its fields and where each
//! ends. A record whose text is a line of an input file that can be read again need
//! not be kept at all: its line number and length are, and [`Replay`] reads it back
//! from the file when it is written (a tenth of the memory, and no page to fault in
//! for it).

use std::io::Read;

use csv::ByteRecord;

use super::TableReader;
use super::layout::Row;
use super::number::append_short;

/// Records in one chunk of a [`Records`].
const CHUNK: usize = 4096;

/// Records appended one at a time and read back by index or in order. They are kept
/// in chunks of a few thousand, so that growing never copies what is stored (a
/// doubling vector would copy, and for a moment hold, the whole table twice).
#[derive(Debug, Clone, Default)]
pub struct Records {
    chunks: Vec<Chunk>,
    /// Some record was left in the input ([`Records::push_line`]).
    left_in_input: bool,
}

#[derive(Debug, Clone, Default)]
struct Chunk {
    bytes: Vec<u8>,
    /// Per field of a record kept as fields, its end relative to its record's first
    /// byte.
    ends: Vec<u32>,
    /// Per record, its first byte and its first entry in `ends`; one more at the end.
    starts: Vec<(usize, usize)>,
    /// Per record, what its bytes are.
    kinds: Vec<Kind>,
}

/// What a record's bytes in its chunk are.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    /// Its fields back to back, their ends in `ends`.
    Fields,
    /// Its text: fields with commas between, none needing quotes; no entries in `ends`.
    Text,
    /// Where its text is in the input: [`LINE_BYTES`] bytes, the line (u64) and the
    /// text's length (u32), little-endian.
    Line,
}

/// Bytes a [`Kind::Line`] record takes.
const LINE_BYTES: usize = 12;

impl Chunk {
    /// An empty chunk sized like `like` (the previous one), so it does not regrow.
    fn sized_like(like: Option<&Chunk>) -> Chunk {
        let (bytes, ends) = like.map_or((0, 0), |c| (c.bytes.len(), c.ends.len()));
        let mut starts = Vec::with_capacity(CHUNK + 1);
        starts.push((0, 0));
        Chunk {
            bytes: Vec::with_capacity(bytes + bytes / 8),
            ends: Vec::with_capacity(ends + ends / 8),
            starts,
            kinds: Vec::with_capacity(CHUNK),
        }
    }

    fn len(&self) -> usize {
        self.kinds.len()
    }

    /// The bytes of record `i`.
    fn bytes_of(&self, i: usize) -> &[u8] {
        &self.bytes[self.starts[i].0..self.starts[i + 1].0]
    }
}

impl Records {
    /// No records.
    pub fn new() -> Records {
        Records::default()
    }

    /// The chunk to append to.
    fn open_chunk(&mut self) -> &mut Chunk {
        if self.chunks.last().is_none_or(|c| c.len() == CHUNK) {
            let next = Chunk::sized_like(self.chunks.last());
            self.chunks.push(next);
        }
        let Some(c) = self.chunks.last_mut() else {
            unreachable!("a chunk was just made")
        };
        c
    }

    /// Appends a copy of `record`.
    ///
    /// Panics if one record's fields hold 4 GiB or more.
    pub fn push(&mut self, record: &ByteRecord) {
        self.push_fields(record.iter());
    }

    /// Appends a record made of `fields`.
    ///
    /// Panics if one record's fields hold 4 GiB or more.
    pub fn push_fields<'f>(&mut self, fields: impl Iterator<Item = &'f [u8]>) {
        let c = self.open_chunk();
        let start = c.bytes.len();
        for field in fields {
            append_short(&mut c.bytes, field);
            c.ends
                .push(u32::try_from(c.bytes.len() - start).expect("a record under 4 GiB"));
        }
        c.starts.push((c.bytes.len(), c.ends.len()));
        c.kinds.push(Kind::Fields);
    }

    /// Appends the current record of `r`: as its text when it has one, else as its
    /// fields.
    pub fn push_row(&mut self, r: &super::TableReader) {
        match r.row_text() {
            Some(text) => self.push_text(text),
            None => self.push_fields(r.fields()),
        }
    }

    /// Appends a record given as its text: its fields with a comma between, none
    /// holding a comma, quote or line end (a
    /// [`TableReader::row_text`](super::TableReader::row_text)).
    pub fn push_text(&mut self, text: &[u8]) {
        let c = self.open_chunk();
        c.bytes.extend_from_slice(text);
        c.starts.push((c.bytes.len(), c.ends.len()));
        c.kinds.push(Kind::Text);
    }

    /// [`push_text`](Self::push_text) of the text `fields` make with a comma between
    /// each (none holding a comma, quote or line end), without making it first.
    pub fn push_joined<'f>(&mut self, fields: impl Iterator<Item = &'f [u8]>) {
        let c = self.open_chunk();
        for (k, field) in fields.enumerate() {
            if k > 0 {
                c.bytes.push(b',');
            }
            append_short(&mut c.bytes, field);
        }
        c.starts.push((c.bytes.len(), c.ends.len()));
        c.kinds.push(Kind::Text);
    }

    /// Appends a record left in the input: its text (a
    /// [`TableReader::row_text`](super::TableReader::row_text) that
    /// [`is verbatim`](super::TableReader::text_is_verbatim)) is line `line` of the input
    /// (1-based, as [`TableReader::line`](super::TableReader::line) counts), `len` bytes
    /// long. Only a [`Replay`] of the input gives it back.
    ///
    /// Panics if the text is 4 GiB or more.
    pub fn push_line(&mut self, line: u64, len: usize) {
        let len = u32::try_from(len).expect("a record under 4 GiB");
        let c = self.open_chunk();
        c.bytes.extend_from_slice(&line.to_le_bytes());
        c.bytes.extend_from_slice(&len.to_le_bytes());
        c.starts.push((c.bytes.len(), c.ends.len()));
        c.kinds.push(Kind::Line);
        self.left_in_input = true;
    }

    /// True when some record was left in the input: only a [`Replay`] of it writes
    /// them all.
    pub fn left_in_input(&self) -> bool {
        self.left_in_input
    }

    /// Where record `i` is in the input, when it was left there: its line and length.
    fn line_of(&self, i: usize) -> Option<(u64, usize)> {
        let c = &self.chunks[i / CHUNK];
        let i = i % CHUNK;
        (c.kinds[i] == Kind::Line).then(|| {
            let b = c.bytes_of(i);
            let mut line = [0; 8];
            line.copy_from_slice(&b[..8]);
            let mut len = [0; 4];
            len.copy_from_slice(&b[8..LINE_BYTES]);
            (u64::from_le_bytes(line), u32::from_le_bytes(len) as usize)
        })
    }

    /// The records in order, with those left in the input read back from `input` (the
    /// same input from its start; `None` when no record was left there).
    pub fn replay<R: Read>(&self, input: Option<R>) -> Replay<'_, R> {
        Replay {
            records: self,
            input: input.map(Lines::new),
        }
    }

    /// Number of records.
    pub fn len(&self) -> usize {
        self.chunks.iter().map(Chunk::len).sum()
    }

    /// True without records.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Record `i` as its text (fields with a comma between, none needing quotes),
    /// when it was kept so; `None` for one kept as fields.
    pub fn text(&self, i: usize) -> Option<&[u8]> {
        let c = &self.chunks[i / CHUNK];
        let i = i % CHUNK;
        (c.kinds[i] == Kind::Text).then(|| c.bytes_of(i))
    }

    /// The fields of record `i` (none for one left in the input: [`Replay::text`] has
    /// its text).
    pub fn fields(&self, i: usize) -> impl Iterator<Item = &[u8]> {
        let c = &self.chunks[i / CHUNK];
        let i = i % CHUNK;
        let row = match c.kinds[i] {
            Kind::Line => &[][..],
            _ => c.bytes_of(i),
        };
        let joined = (c.kinds[i] == Kind::Text).then(|| row.split(|&b| b == b','));
        let (first, last) = (c.starts[i].1, c.starts[i + 1].1);
        let mut from = 0;
        let kept = c.ends[first..last].iter().map(move |&end| {
            let field = &row[from..end as usize];
            from = end as usize;
            field
        });
        joined.into_iter().flatten().chain(kept)
    }
}

/// [`Records`] written back in order: each record's text, from memory or, for one
/// left in the input, read again from it.
pub struct Replay<'r, R> {
    records: &'r Records,
    input: Option<Lines<R>>,
}

impl<R: Read> Replay<'_, R> {
    /// Record `i`'s text when it has one ([`Records::text`], or its line read back),
    /// `None` for one kept as fields. Records left in the input must be asked for in
    /// order. An error when the input no longer has the line as it was.
    pub fn text(&mut self, i: usize) -> crate::error::Result<Option<&[u8]>> {
        let Some((line, len)) = self.records.line_of(i) else {
            return Ok(self.records.text(i));
        };
        let changed = |why: &str| {
            crate::error::Error::input(format!(
                "the input changed while it was read: its line {line} {why}"
            ))
        };
        let Some(input) = self.input.as_mut() else {
            return Err(changed("cannot be read again"));
        };
        match input.line(line, len) {
            Ok(Some(text)) => Ok(Some(text)),
            Ok(None) => Err(changed("is not as it was")),
            Err(e) => Err(crate::error::Error::io("reading the input again", e)),
        }
    }
}

/// The lines of an input, read forward: LF, CRLF and a lone CR each end one, as
/// [`Position`](super::splitter::Position) counts them.
struct Lines<R> {
    input: R,
    buf: Vec<u8>,
    /// `buf[start..end]` is read and not yet passed.
    start: usize,
    end: usize,
    /// The line that starts at `start`, 1-based.
    line: u64,
    /// The last line passed ended in a CR: an LF at `start` belongs to it.
    after_cr: bool,
    eof: bool,
}

impl<R: Read> Lines<R> {
    fn new(input: R) -> Lines<R> {
        Lines {
            input,
            buf: vec![0; 1 << 16],
            start: 0,
            end: 0,
            line: 1,
            after_cr: false,
            eof: false,
        }
    }

    /// Line `n` without its line end, passing the lines before it, when it is `len`
    /// bytes long; `None` when it is not, the input ends first or line `n` is already
    /// passed. The line wanted is found by its line end; the lines before it, by
    /// searching.
    fn line(&mut self, n: u64, len: usize) -> std::io::Result<Option<&[u8]>> {
        loop {
            if self.after_cr {
                if self.start == self.end && !self.eof {
                    self.read_more()?;
                    continue;
                }
                self.after_cr = false;
                if self.start < self.end && self.buf[self.start] == b'\n' {
                    self.start += 1;
                }
            }
            if self.line > n {
                return Ok(None);
            }
            if self.line == n {
                let stop = self.start + len;
                if self.end <= stop && !self.eof {
                    self.read_more()?;
                    continue;
                }
                let from = self.start;
                let ended = match self.buf[from..self.end].get(len) {
                    None => stop == self.end,
                    Some(&b'\n') => true,
                    Some(&b'\r') => {
                        self.after_cr = true;
                        true
                    }
                    Some(_) => false,
                };
                if !ended {
                    return Ok(None);
                }
                self.line += 1;
                self.start = (stop + 1).min(self.end);
                return Ok(Some(&self.buf[from..stop]));
            }
            // A line before the one wanted: passed.
            match memchr::memchr2(b'\n', b'\r', &self.buf[self.start..self.end]) {
                Some(k) => {
                    self.after_cr = self.buf[self.start + k] == b'\r';
                    self.line += 1;
                    self.start += k + 1;
                }
                None if self.eof => return Ok(None),
                None => self.read_more()?,
            }
        }
    }

    /// Moves what is not yet passed to the front and reads after it (the buffer
    /// doubles for a line longer than it).
    fn read_more(&mut self) -> std::io::Result<()> {
        self.buf.copy_within(self.start..self.end, 0);
        self.end -= self.start;
        self.start = 0;
        let want = if self.end == self.buf.len() {
            2 * self.buf.len()
        } else {
            self.buf.len()
        };
        let read = super::ahead::read_more(&mut self.input, &mut self.buf, &mut self.end, want)?;
        self.eof = read == 0;
        Ok(())
    }
}

/// A row held while a filter decides it: its text when the reader had it
/// ([`TableReader::row_text`](super::TableReader::row_text)), else its fields.
#[derive(Debug, Clone, PartialEq)]
pub enum HeldRow {
    /// The fields with a comma between, none needing quotes.
    Text(Vec<u8>),
    /// The fields as a record.
    Record(ByteRecord),
}

impl HeldRow {
    /// The row as a [`Layout`](super::layout::Layout) writes it.
    pub fn as_row(&self) -> Row<'_> {
        match self {
            HeldRow::Text(text) => Row::Text(text),
            HeldRow::Record(record) => Row::Record(record),
        }
    }
}

/// Spent records kept for reuse, for tools that hold rows while a filter decides
/// them (imu-detect's labeller, imu-est's estimators): a copy into a spent record
/// reuses its buffers, where `ByteRecord::clone` allocates three times a row.
#[derive(Debug, Default)]
pub struct RecordPool {
    spent: Vec<ByteRecord>,
    spent_text: Vec<Vec<u8>>,
}

impl RecordPool {
    /// An empty pool.
    pub fn new() -> RecordPool {
        RecordPool::default()
    }

    /// A copy of `record`, in a spent record's buffers when there is one.
    pub fn copy_of(&mut self, record: &ByteRecord) -> ByteRecord {
        self.record_of(record.iter())
    }

    /// A record made of `fields`, in a spent record's buffers when there is one.
    pub fn record_of<'f>(&mut self, fields: impl Iterator<Item = &'f [u8]>) -> ByteRecord {
        let mut record = self.spent.pop().unwrap_or_default();
        record.clear();
        for field in fields {
            record.push_field(field);
        }
        record
    }

    /// Takes back a record that is no longer needed.
    pub fn give_back(&mut self, record: ByteRecord) {
        self.spent.push(record);
    }

    /// The reader's current row to hold: a copy of its text when it has one (one copy
    /// in, one out), else of its fields; in spent buffers when there are some.
    pub fn hold(&mut self, r: &TableReader) -> HeldRow {
        match r.row_text() {
            Some(text) => {
                let mut held = self.spent_text.pop().unwrap_or_default();
                held.clear();
                held.extend_from_slice(text);
                HeldRow::Text(held)
            }
            None => HeldRow::Record(self.record_of(r.fields())),
        }
    }

    /// Takes back a held row that is no longer needed.
    pub fn give_back_row(&mut self, row: HeldRow) {
        match row {
            HeldRow::Text(text) => self.spent_text.push(text),
            HeldRow::Record(record) => self.spent.push(record),
        }
    }
}

/// Rows' fields waiting in the order they came, for a filter that holds a few rows
/// while it computes what goes beside them (imu-est's block estimators): every row's
/// fields back to back in one buffer with a comma between, so that no row allocates
/// and a run of fields that need no quotes goes out in one copy
/// ([`QueuedRow::joined`]). The buffer is reused once the queue empties (or, held
/// long, once most of it has left).
#[derive(Debug, Default)]
pub struct FieldQueue {
    bytes: Vec<u8>,
    /// Per field, where it ends after its row's start in `bytes`.
    ends: Vec<u32>,
    /// Per row: where it starts in `bytes`, its first field in `ends`, and whether no
    /// field of it needs quotes.
    rows: Vec<(usize, usize, bool)>,
    /// Rows before this one have left.
    front: usize,
}

/// Rows that have left before a [`FieldQueue`] that never empties moves the rest
/// down, at the least.
const QUEUE_RECLAIM_AFTER: usize = 1024;

/// A row at the front of a [`FieldQueue`].
#[derive(Debug, Clone, Copy)]
pub struct QueuedRow<'q> {
    text: &'q [u8],
    ends: &'q [u32],
    plain: bool,
}

impl QueuedRow<'_> {
    /// The number of fields.
    pub fn len(&self) -> usize {
        self.ends.len()
    }

    /// Whether the row has no fields.
    pub fn is_empty(&self) -> bool {
        self.ends.is_empty()
    }

    /// The bytes of fields `from..from + count` with a comma between each, when none
    /// of the row's fields needs quotes: what [`TableWriter::joined`](super::TableWriter::joined)
    /// takes.
    pub fn joined(&self, from: usize, count: usize) -> Option<&[u8]> {
        if !self.plain || count == 0 {
            return None;
        }
        let start = match from {
            0 => 0,
            f => self.ends[f - 1] as usize + 1,
        };
        Some(&self.text[start..self.ends[from + count - 1] as usize])
    }

    /// Field `i`.
    pub fn field(&self, i: usize) -> &[u8] {
        let start = match i {
            0 => 0,
            f => self.ends[f - 1] as usize + 1,
        };
        &self.text[start..self.ends[i] as usize]
    }
}

impl FieldQueue {
    /// An empty queue.
    pub fn new() -> FieldQueue {
        FieldQueue::default()
    }

    /// Rows waiting.
    pub fn len(&self) -> usize {
        self.rows.len() - self.front
    }

    /// Whether no row waits.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Appends a row made of `fields`.
    ///
    /// Panics if one row's fields hold 4 GiB or more.
    pub fn push<'f>(&mut self, fields: impl Iterator<Item = &'f [u8]>) {
        self.push_checked(fields, true);
    }

    /// [`push`](Self::push) of fields known to need no quotes (a record that has a
    /// [`row_text`](super::TableReader::row_text)): not looked at for them.
    pub fn push_unquoted<'f>(&mut self, fields: impl Iterator<Item = &'f [u8]>) {
        self.push_checked(fields, false);
    }

    #[inline]
    fn push_checked<'f>(&mut self, fields: impl Iterator<Item = &'f [u8]>, check: bool) {
        let (start, first) = (self.bytes.len(), self.ends.len());
        let mut plain = true;
        for field in fields {
            if self.ends.len() > first {
                self.bytes.push(b',');
            }
            if check {
                plain &= !super::writer::needs_quotes(field);
            } else {
                debug_assert!(!super::writer::needs_quotes(field), "{field:?}");
            }
            append_short(&mut self.bytes, field);
            self.ends
                .push(u32::try_from(self.bytes.len() - start).expect("a row under 4 GiB"));
        }
        self.rows.push((start, first, plain));
    }

    /// The oldest row waiting.
    pub fn front(&self) -> Option<QueuedRow<'_>> {
        let &(start, first, plain) = self.rows.get(self.front)?;
        let (end, last) = match self.rows.get(self.front + 1) {
            Some(&(next, next_first, _)) => (next, next_first),
            None => (self.bytes.len(), self.ends.len()),
        };
        Some(QueuedRow {
            text: &self.bytes[start..end],
            ends: &self.ends[first..last],
            plain,
        })
    }

    /// Lets the oldest row go.
    pub fn pop_front(&mut self) {
        if self.front >= self.rows.len() {
            return;
        }
        self.front += 1;
        if self.front == self.rows.len() {
            self.bytes.clear();
            self.ends.clear();
            self.rows.clear();
            self.front = 0;
        } else if self.front >= QUEUE_RECLAIM_AFTER && 2 * self.front >= self.rows.len() {
            let (start, first, _) = self.rows[self.front];
            self.bytes.drain(..start);
            self.ends.drain(..first);
            self.rows.drain(..self.front);
            for row in &mut self.rows {
                row.0 -= start;
                row.1 -= first;
            }
            self.front = 0;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn queued_rows_come_back_in_order_as_their_fields_and_joined_where_plain() {
        let mut q = FieldQueue::new();
        let row = |k: usize| -> Vec<Vec<u8>> {
            let odd = if k % 7 == 3 { "a,b" } else { "x" };
            vec![
                format!("{k}").into_bytes(),
                odd.as_bytes().to_vec(),
                Vec::new(),
                format!("{}", k * k).into_bytes(),
            ]
        };
        let (mut next, mut most) = (0, 0);
        for k in 0..5000 {
            let fields = row(k);
            q.push(fields.iter().map(Vec::as_slice));
            // Hold up to 40 rows, emptying the queue now and then.
            let keep = if k % 3000 < 2500 { 40 } else { 0 };
            while q.len() > keep {
                let front = q.front().expect("a row waits");
                let want = row(next);
                assert_eq!(front.len(), 4);
                for (i, f) in want.iter().enumerate() {
                    assert_eq!(front.field(i), f.as_slice(), "row {next} field {i}");
                }
                let plain = next % 7 != 3;
                assert_eq!(front.joined(0, 4).is_some(), plain);
                if plain {
                    assert_eq!(front.joined(1, 2), Some(&b"x,"[..]));
                    assert_eq!(front.joined(0, 4).unwrap(), want.join(&b","[..]).as_slice());
                }
                q.pop_front();
                next += 1;
            }
            most = most.max(q.bytes.len());
        }
        assert!(q.front().is_some() || next == 5000);
        // The space of the rows gone is reclaimed: a few thousand rows' bytes at most.
        assert!(most < 2 * QUEUE_RECLAIM_AFTER * 20, "{most}");
    }

    #[test]
    fn a_pooled_copy_is_the_record() {
        let mut pool = RecordPool::new();
        let first = ByteRecord::from(vec!["1.0", "2.0", "three"]);
        let copy = pool.copy_of(&first);
        assert_eq!(copy, first);
        pool.give_back(copy);
        let second = ByteRecord::from(vec!["4", ""]);
        assert_eq!(pool.copy_of(&second), second);
    }

    #[test]
    fn records_come_back_as_they_went_in() {
        let rows = [
            vec!["0.0", "1.5", ""],
            vec!["a,b", "\"q\"", "x"],
            vec![],
            vec!["last"],
        ];
        // Enough to fill more than two chunks.
        let many = (0..2 * CHUNK + 7).map(|i| &rows[i % rows.len()]);
        let mut store = Records::new();
        for row in many.clone() {
            store.push(&ByteRecord::from(row.clone()));
        }
        assert_eq!(store.len(), 2 * CHUNK + 7);
        assert!(!store.left_in_input());
        for (i, row) in many.enumerate() {
            let back = ByteRecord::from(store.fields(i).collect::<Vec<_>>());
            assert_eq!(back, ByteRecord::from(row.clone()), "record {i}");
            assert_eq!(store.text(i), None);
        }
    }

    #[test]
    fn a_held_row_is_its_text_read_ahead_and_its_record_before() {
        use crate::table::ReadOptions;
        let mut body = String::from("t,note\n");
        for i in 0..6000 {
            body.push_str(&format!("{i},n{}\n", i % 7));
        }
        let mut r = TableReader::new(body.as_bytes(), &ReadOptions::default()).unwrap();
        let mut pool = RecordPool::new();
        let (mut texts, mut records) = (0, 0);
        while r.read().unwrap() {
            let held = pool.hold(&r);
            let fields: Vec<Vec<u8>> = r.fields().map(<[u8]>::to_vec).collect();
            match &held {
                HeldRow::Text(text) => {
                    texts += 1;
                    assert_eq!(text, &fields.join(&b','));
                }
                HeldRow::Record(record) => {
                    records += 1;
                    assert!(record.iter().eq(fields.iter().map(Vec::as_slice)));
                }
            }
            pool.give_back_row(held);
        }
        // The first 4096 rows are read here, the rest ahead.
        assert!(records > 0 && texts > 0, "{records} records, {texts} texts");
        assert_eq!(records + texts, 6000);
    }

    #[test]
    fn records_kept_as_text_come_back_as_text_and_as_fields() {
        // Texts given whole and texts joined from their fields (empty ones too) are
        // the same records.
        let texts: [&[u8]; 4] = [b"0.0,1.5,", b"x", b"", b"-2,a b,3e5"];
        let mut store = Records::new();
        // Text and fields mixed, over more than one chunk.
        for i in 0..CHUNK + 9 {
            let text = texts[i % texts.len()];
            match i % 3 {
                0 => store.push_fields(text.split(|&b| b == b',')),
                1 => store.push_text(text),
                _ => store.push_joined(text.split(|&b| b == b',')),
            }
        }
        for i in 0..CHUNK + 9 {
            let text = texts[i % texts.len()];
            let fields: Vec<&[u8]> = store.fields(i).collect();
            assert_eq!(
                fields,
                text.split(|&b| b == b',').collect::<Vec<_>>(),
                "{i}"
            );
            assert_eq!(store.text(i), (i % 3 != 0).then_some(text), "{i}");
        }
    }

    /// A reader that gives at most `most` bytes a read, to cut lines (and CRLFs)
    /// across reads.
    struct Trickle<'a> {
        bytes: &'a [u8],
        most: usize,
    }

    impl Read for Trickle<'_> {
        fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
            let k = self.bytes.len().min(self.most).min(buf.len());
            buf[..k].copy_from_slice(&self.bytes[..k]);
            self.bytes = &self.bytes[k..];
            Ok(k)
        }
    }

    #[test]
    fn rows_left_in_the_input_are_read_back_by_line_through_any_line_end() {
        // A comment and the header, then rows ended by LF, CRLF and a lone CR, a blank
        // line, a line longer than the replay's first buffer, and a last line without
        // an end. Lines: 1 comment, 2 header, 3.. rows.
        let long = "9,".repeat(40_000) + "9";
        let rows = ["0,1.5", "1,2.5", "2,x", "3,4", "", long.as_str(), "5,6"];
        let ends = ["\n", "\r\n", "\r", "\n", "\r\n", "\n", ""];
        let mut input = String::from("# note\nt,v\r\n");
        for (row, end) in rows.iter().zip(ends) {
            input.push_str(row);
            input.push_str(end);
        }
        let mut store = Records::new();
        // The first row kept as text, the second as fields, the rest left in the input.
        store.push_text(rows[0].as_bytes());
        store.push_fields(rows[1].split(',').map(str::as_bytes));
        let mut kept = vec![0, 1];
        for (k, row) in rows.iter().enumerate().skip(2) {
            if !row.is_empty() {
                store.push_line(3 + k as u64, row.len());
                kept.push(k);
            }
        }
        assert!(store.left_in_input());
        for most in [1, 2, 3, 7, 1 << 20] {
            let mut replay = store.replay(Some(Trickle {
                bytes: input.as_bytes(),
                most,
            }));
            for (i, &k) in kept.iter().enumerate() {
                let text = replay.text(i).unwrap();
                match i {
                    1 => assert_eq!(text, None),
                    _ => assert_eq!(text, Some(rows[k].as_bytes()), "row {k}, reads of {most}"),
                }
            }
        }
    }

    #[test]
    fn a_row_changed_in_the_input_is_an_error_not_another_row() {
        let mut store = Records::new();
        store.push_line(2, 5);
        store.push_line(3, 5);
        for changed in ["t,v\n0,1.5\n1,2.55\n", "t,v\n0,1.5\n", "t,v\n0,1.5\n1,2\n"] {
            let mut replay = store.replay(Some(changed.as_bytes()));
            assert_eq!(replay.text(0).unwrap(), Some(&b"0,1.5"[..]));
            let e = replay.text(1).unwrap_err().to_string();
            assert!(e.contains("input changed") && e.contains("line 3"), "{e}");
        }
        let mut no_input = store.replay(None::<&[u8]>);
        assert!(no_input.text(0).is_err());
    }
}
