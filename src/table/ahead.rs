//! Reading ahead: a table's records cut and their numbers parsed on the helper thread
//! ([`crate::threads::help`]), a block at a time, while the tool works on the block
//! before. When the tool has little to do a row (a passthrough), the helper hands
//! blocks over partly parsed and the tool's thread parses the rest, so that the
//! parsing is shared.
//!
//! The calling thread keeps the source: it reads chunks that end at a line end and
//! hands them over. A chunk holding a quote is not handed over; from there on the
//! calling thread cuts the records itself ([`Splitter`]), as a quoted field may span
//! lines. Records, lines, errors and their order are those of the [`Splitter`].

use std::io::Read;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, RecvError, SyncSender, TryRecvError, sync_channel};
use std::sync::{Arc, Mutex, PoisonError};

use super::number::parse_f64;
use super::shortest::parse_vouched;
use super::splitter::{Position, SplitError, Splitter};

/// Bytes read into a chunk before it is cut at its last line end.
pub(super) const CHUNK: usize = 1 << 17;

/// A chunk smaller than this came from a source with little in it (a live
/// recording's pipe); from a file or a busy pipe a read brings a whole chunk or a
/// pipe's 64 KiB.
const SHORT: usize = CHUNK / 8;

/// How far the share of a block's numbers parsed on the helper moves from
/// one block to the next: from all to none in twenty blocks.
const SHARE_STEP: f64 = 0.05;

/// Chunks with the helper at once (512 KiB). The calling thread hands chunks over
/// only between blocks, so with two the cutting ran dry while the caller worked on a
/// block and the caller then waited for the next: on a 10⁶-row passthrough the
/// caller waited a fifth of the run for blocks, the cutting a third for chunks (with
/// four: under 4 % and about 15 %).
const IN_FLIGHT: usize = 4;

/// The records of one chunk: field bounds and every field parsed as a number.
#[derive(Default)]
pub struct Block {
    /// The chunk's bytes are `chunk[..valid]`; the rest of the buffer stays, so
    /// that reading into it again does not zero it again.
    chunk: Vec<u8>,
    valid: usize,
    /// Start and end of each field in `chunk`.
    bounds: Vec<(usize, usize)>,
    /// Each record's line and first field (an index into `bounds`).
    records: Vec<(u64, usize)>,
    /// Fields in every record.
    width: usize,
    /// Each field as [`parse_f64`] reads it, NaN for a field that is not a number
    /// or is not parsed (8 bytes a field, not an `Option`'s 16:
    /// [`number`](Self::number) reads the text of a NaN again).
    numbers: Vec<f64>,
    /// Columns (bit i: column i, for i < 64) whose fields are not parsed: no tool reads
    /// them as numbers.
    unparsed: u64,
    /// Whether to note which fields' texts are the writer's own (see `shortest`).
    mark_shortest: bool,
    /// Each record's fields (bit i: column i, for i < 64) whose text is what the writer
    /// writes for their value ([`parse_vouched`]); all clear unless `mark_shortest`.
    shortest: Vec<u64>,
    /// Why cutting stopped after the last record, if it did.
    error: Option<SplitError>,
    /// Where the input is after this block.
    at: Position,
}

impl Block {
    /// Records in the block.
    pub fn len(&self) -> usize {
        self.records.len()
    }

    /// Fields in every record.
    pub fn width(&self) -> usize {
        self.width
    }

    /// The line record `r` starts on.
    pub fn line(&self, r: usize) -> u64 {
        self.records[r].0
    }

    /// Bytes of field `i` of record `r` (empty past the last field).
    #[inline]
    pub fn field(&self, r: usize, i: usize) -> &[u8] {
        if i >= self.width {
            return b"";
        }
        let (a, b) = self.bounds[self.records[r].1 + i];
        &self.chunk[a..b]
    }

    /// Fields of record `r`.
    pub fn fields(&self, r: usize) -> impl Iterator<Item = &[u8]> {
        let first = self.records[r].1;
        self.bounds[first..first + self.width]
            .iter()
            .map(|&(a, b)| &self.chunk[a..b])
    }

    /// Record `r`'s text from its first field's first byte to its last field's last:
    /// its fields with the delimiter between them. A chunk holding a quote is never
    /// cut here, and line ends end records, so no field holds a quote or line end.
    pub fn text(&self, r: usize) -> &[u8] {
        let first = self.records[r].1;
        match self.width {
            0 => b"",
            w => &self.chunk[self.bounds[first].0..self.bounds[first + w - 1].1],
        }
    }

    /// Field `i` of record `r` as [`parse_f64`] read it.
    #[inline]
    pub fn number(&self, r: usize, i: usize) -> Option<f64> {
        if i >= self.width {
            return None;
        }
        match self.numbers[self.records[r].1 + i] {
            // A field that is not a number, or one that reads NaN: the text says which.
            v if v.is_nan() => parse_f64(self.field(r, i)),
            v => Some(v),
        }
    }

    /// Record `r`'s fields (bit i: column i) whose text is the writer's own for their
    /// value, as [`parse_vouched`] tells; none unless the block was marked.
    #[inline]
    pub fn shortest_of(&self, r: usize) -> u64 {
        self.shortest.get(r).copied().unwrap_or(0)
    }

    /// Every field of record `r` parsed, in order: NaN where a field is not a
    /// number, reads NaN or is in a column not parsed ([`number`](Self::number)
    /// tells which).
    #[inline]
    pub fn numbers_of(&self, r: usize) -> &[f64] {
        let first = self.records[r].1;
        &self.numbers[first..first + self.width]
    }

    /// The error cutting stopped at, after the last record.
    pub fn take_error(&mut self) -> Option<SplitError> {
        self.error.take()
    }

    fn clear(&mut self) {
        self.valid = 0;
        self.bounds.clear();
        self.records.clear();
        self.numbers.clear();
        self.shortest.clear();
        self.error = None;
    }

    /// Cuts the chunk (no quotes; it ends at a line end unless it is the input's
    /// last) into records from `at` on, the rules of [`Splitter`], and parses them.
    fn cut(&mut self, delimiter: u8, at: &mut Position) {
        let text = &self.chunk[..self.valid];
        let mut cut = Cutting {
            bounds: &mut self.bounds,
            records: &mut self.records,
            field_start: 0,
            first: 0,
            error: None,
        };
        let mut line_start = 0;
        super::scan::separators(text, delimiter, |pos| {
            if text[pos] == delimiter {
                cut.bounds.push((cut.field_start, pos));
                cut.field_start = pos + 1;
                return true;
            }
            let empty = pos == line_start;
            let line = at.end_line(text[pos], empty);
            line_start = pos + 1;
            if empty {
                cut.field_start = line_start;
                return true;
            }
            cut.end_record(pos, line, at)
        });
        if cut.error.is_none() && line_start < text.len() {
            // The input's last line, without a line end.
            let line = at.line;
            cut.end_record(text.len(), line, at);
        }
        self.error = cut.error;
        self.width = at.width.unwrap_or(0);
        self.at = *at;
    }

    /// Whether every field cut is parsed.
    fn parsed(&self) -> bool {
        self.numbers.len() == self.bounds.len()
    }

    /// Parses the fields cut and not yet parsed, up to `share` of all of them
    /// counted from the first; fields of the `unparsed` columns are NaN.
    fn parse(&mut self, share: f64) {
        let text = &self.chunk[..self.valid];
        let upto = ((self.bounds.len() as f64 * share) as usize).min(self.bounds.len());
        let from = self.numbers.len();
        if upto <= from {
            return;
        }
        if self.mark_shortest && self.width > 0 {
            self.parse_marking(from, upto);
            return;
        }
        let fields = self.bounds[from..upto].iter();
        // Two loops, each with the parse inlined: behind one shared closure the
        // parse was a call a field.
        if self.unparsed == 0 || self.width == 0 {
            self.numbers
                .extend(fields.map(|&(a, b)| parse_f64(&text[a..b]).unwrap_or(f64::NAN)));
            return;
        }
        let (width, unparsed) = (self.width, self.unparsed);
        // Every record has `width` fields, so a field's column counts round.
        let mut column = from % width;
        self.numbers.extend(fields.map(|&(a, b)| {
            let skip = column < 64 && unparsed >> column & 1 == 1;
            column = if column + 1 == width { 0 } else { column + 1 };
            if skip {
                f64::NAN
            } else {
                parse_f64(&text[a..b]).unwrap_or(f64::NAN)
            }
        }));
    }

    /// [`parse`](Self::parse) of fields `from..upto`, noting in `shortest` which texts
    /// are the writer's own.
    fn parse_marking(&mut self, from: usize, upto: usize) {
        let text = &self.chunk[..self.valid];
        let (width, unparsed) = (self.width, self.unparsed);
        self.shortest.resize(self.records.len(), 0);
        let (mut column, mut record) = (from % width, from / width);
        let (numbers, shortest) = (&mut self.numbers, &mut self.shortest);
        for &(a, b) in &self.bounds[from..upto] {
            let field = &text[a..b];
            let v = if column < 64 && unparsed >> column & 1 == 1 {
                f64::NAN
            } else {
                let (v, vouched) = parse_vouched(field);
                if vouched && column < 64 {
                    shortest[record] |= 1 << column;
                }
                v.unwrap_or(f64::NAN)
            };
            numbers.push(v);
            column += 1;
            if column == width {
                column = 0;
                record += 1;
            }
        }
    }
}

/// A block's records as they are being cut.
struct Cutting<'b> {
    bounds: &'b mut Vec<(usize, usize)>,
    records: &'b mut Vec<(u64, usize)>,
    /// The current field's first byte.
    field_start: usize,
    /// The current record's first field.
    first: usize,
    error: Option<SplitError>,
}

impl Cutting<'_> {
    /// Ends the record on `line` at byte `end`; false (and the error kept) if it
    /// has another number of fields than the first.
    fn end_record(&mut self, end: usize, line: u64, at: &mut Position) -> bool {
        self.bounds.push((self.field_start, end));
        let fields = self.bounds.len() - self.first;
        match at.check_width(fields, line) {
            Ok(()) => {
                self.records.push((line, self.first));
                self.field_start = end + 1;
                self.first = self.bounds.len();
                true
            }
            Err(e) => {
                self.bounds.truncate(self.first);
                self.error = Some(e);
                false
            }
        }
    }
}

/// What one reader's cutting jobs carry from one chunk to the next, on the helper
/// thread ([`crate::threads::help`]). The helper runs a reader's jobs one after
/// another in the order they were handed over, so the blocks come back in order and
/// the lock is never waited for.
struct Cutter {
    delimiter: u8,
    /// The share of each block's numbers parsed on the helper; the calling thread
    /// parses the rest. It falls while the calling thread waits for blocks and rises
    /// while the helper waits for work, so that a tool with little to do a row takes
    /// half the parsing, and one with much to do (a filter) leaves all of it there.
    share: f64,
    /// A chunk's records could not all be cut: the chunks after it are not cut.
    failed: bool,
    /// Where the input is after the last chunk cut.
    at: Position,
    /// The blocks back to the calling thread.
    outbox: SyncSender<Block>,
}

impl Cutter {
    /// Cuts and parses `block` (the job [`ReadAhead::hand_over`] hands over) and
    /// sends it back; `idle`: the helper had nothing to do before it; `waited`: set
    /// by the calling thread when it had to wait for a block.
    fn cut(cutter: &Mutex<Cutter>, waited: &AtomicBool, mut block: Block, idle: bool) {
        // A panic is caught below, so the lock cannot be poisoned by this job.
        let mut guard = cutter.lock().unwrap_or_else(PoisonError::into_inner);
        let c = &mut *guard;
        let behind = waited.swap(false, Ordering::Relaxed);
        if behind && !idle {
            c.share = (c.share - SHARE_STEP).max(0.0);
        } else if idle && !behind {
            c.share = (c.share + SHARE_STEP).min(1.0);
        }
        if !c.failed {
            let cut = catch_unwind(AssertUnwindSafe(|| {
                block.cut(c.delimiter, &mut c.at);
                block.parse(c.share);
            }));
            if cut.is_err() {
                // A bug: the block's records are not to be trusted, and the calling
                // thread must not wait for a block that never comes.
                block.clear();
                block.error = Some(SplitError::Io(std::io::Error::other(
                    "cutting the records failed",
                )));
            }
            c.failed = block.error.is_some();
        }
        // Only a calling thread that is gone does not take it.
        let _ = c.outbox.send(block);
    }
}

/// The calling thread's end: the source, and the chunks out and back.
pub struct ReadAhead<'a> {
    source: Box<dyn Read + 'a>,
    delimiter: u8,
    cutter: Arc<Mutex<Cutter>>,
    cut: Receiver<Block>,
    /// Set when this end had to wait for a block (the helper clears it).
    waited: Arc<AtomicBool>,
    in_flight: usize,
    /// Bytes after the last chunk's last line end.
    tail: Vec<u8>,
    eof: bool,
    /// Read but kept back because it holds a quote.
    withheld: Option<Vec<u8>>,
    failed: Option<std::io::Error>,
    /// The last chunk handed over was shorter than [`SHORT`] (a pipe with little in
    /// it): the next is read only when its rows are wanted, as reading would wait
    /// for the writer at the other end with rows ready here.
    short: bool,
    spare: Vec<Block>,
    /// Where the input is after the last block received.
    at: Position,
    /// The columns not parsed in the chunks handed over from now on.
    unparsed: u64,
    /// Whether the chunks handed over from now on note their writer's-own texts.
    mark_shortest: bool,
}

impl<'a> ReadAhead<'a> {
    /// Goes on from a splitter's parts ([`Splitter::into_parts`]) with the helper
    /// thread cutting; the parts back if there is no helper.
    #[allow(clippy::type_complexity)]
    pub fn start(
        parts: (Vec<u8>, Box<dyn Read + 'a>, bool, Position),
        delimiter: u8,
    ) -> Result<Self, (Vec<u8>, Box<dyn Read + 'a>, bool, Position)> {
        if !crate::threads::helper_ready() {
            return Err(parts);
        }
        let (outbox, cut) = sync_channel::<Block>(IN_FLIGHT);
        let cutter = Arc::new(Mutex::new(Cutter {
            delimiter,
            share: 1.0,
            failed: false,
            at: parts.3,
            outbox,
        }));
        let (leftover, source, eof, at) = parts;
        Ok(ReadAhead {
            source,
            delimiter,
            cutter,
            cut,
            waited: Arc::new(AtomicBool::new(false)),
            in_flight: 0,
            tail: leftover,
            eof,
            withheld: None,
            failed: None,
            short: false,
            spare: Vec::new(),
            at,
            unparsed: 0,
            mark_shortest: false,
        })
    }

    /// Leaves the fields of columns `unparsed` (bit i: column i) unparsed in the
    /// chunks handed over from now on: they read as NaN, which
    /// [`Block::number`] reads again from the text.
    pub fn leave_unparsed(&mut self, unparsed: u64) {
        self.unparsed = unparsed;
    }

    /// Notes in the chunks handed over from now on which fields' texts are what the
    /// writer writes for their value ([`Block::shortest_of`]).
    pub fn mark_shortest(&mut self, on: bool) {
        self.mark_shortest = on;
    }

    /// The next block of records, or `None` when the helper has no more: then
    /// [`finish`](Self::finish) gives what is left.
    pub fn next_block(&mut self) -> Option<Block> {
        while self.in_flight < IN_FLIGHT && !(self.in_flight > 0 && self.short) && self.hand_over()
        {
        }
        if self.in_flight == 0 {
            return None;
        }
        let got = match self.cut.try_recv() {
            Ok(block) => Ok(block),
            Err(TryRecvError::Disconnected) => Err(RecvError),
            Err(TryRecvError::Empty) => {
                self.waited.store(true, Ordering::Relaxed);
                self.cut.recv()
            }
        };
        let Ok(mut block) = got else {
            // Cannot be while this end holds the cutter and its sender; were the
            // chunks lost, the rest must not read as if they had been cut.
            self.failed = Some(std::io::Error::other("the helper thread stopped"));
            self.in_flight = 0;
            return None;
        };
        self.in_flight -= 1;
        self.at = block.at;
        if !block.parsed() {
            // The helper's next chunk first, so that it cuts while this one parses.
            while self.in_flight < IN_FLIGHT && !self.short && self.hand_over() {}
            block.parse(1.0);
        }
        Some(block)
    }

    /// A block's buffers, for the chunks to come.
    pub fn recycle(&mut self, mut block: Block) {
        block.clear();
        self.spare.push(block);
    }

    /// Reads a chunk (a whole one from a file, what has come from a pipe) and hands
    /// it over up to its last line end; false when there is none to hand over (the
    /// input ended or failed, or the chunk holds a quote).
    fn hand_over(&mut self) -> bool {
        if self.eof || self.withheld.is_some() || self.failed.is_some() {
            return false;
        }
        let mut block = self.spare.pop().unwrap_or_default();
        let mut buf = std::mem::take(&mut block.chunk);
        // Bytes of `buf` filled; what lies past them is old.
        let mut len = self.tail.len();
        if buf.len() < len {
            buf.resize(len, 0);
        }
        buf[..len].copy_from_slice(&self.tail);
        self.tail.clear();
        let mut want = CHUNK;
        let mut fresh = false;
        let cut = loop {
            if self.eof {
                break len;
            }
            // Once something has come (a pipe hands over what it has, a file a whole
            // chunk), the rows up to the last line end go: rows that arrive slowly
            // are not held back waiting for a chunk's worth.
            if fresh || len >= want {
                if let Some(i) = memchr::memrchr2(b'\n', b'\r', &buf[..len]) {
                    self.short = len < SHORT;
                    break i + 1;
                }
                if len >= want {
                    // A line longer than the chunk.
                    want *= 2;
                }
            }
            match read_more(&mut self.source, &mut buf, &mut len, want) {
                Ok(0) => self.eof = true,
                Ok(_) => fresh = true,
                Err(e) => {
                    self.failed = Some(e);
                    break memchr::memrchr2(b'\n', b'\r', &buf[..len]).map_or(0, |i| i + 1);
                }
            }
        };
        if memchr::memchr(b'"', &buf[..cut]).is_some() {
            buf.truncate(len);
            self.withheld = Some(buf);
            return false;
        }
        self.tail.extend_from_slice(&buf[cut..len]);
        if cut == 0 {
            return false;
        }
        block.chunk = buf;
        block.valid = cut;
        block.unparsed = self.unparsed;
        block.mark_shortest = self.mark_shortest;
        let (cutter, waited) = (Arc::clone(&self.cutter), Arc::clone(&self.waited));
        let job = Box::new(move |idle| Cutter::cut(&cutter, &waited, block, idle));
        if !crate::threads::help(job) {
            // The helper is gone (a bug): the chunk went with the job.
            self.failed = Some(std::io::Error::other("the helper thread stopped"));
            return false;
        }
        self.in_flight += 1;
        true
    }

    /// The rest of the input for a splitter on the calling thread (after
    /// [`next_block`](Self::next_block) gave `None`), or the read error that ended it.
    pub fn finish(mut self) -> Result<Splitter<'a>, SplitError> {
        if let Some(e) = self.failed.take() {
            return Err(SplitError::Io(e));
        }
        let leftover = self
            .withheld
            .take()
            .unwrap_or(std::mem::take(&mut self.tail));
        let source = std::mem::replace(&mut self.source, Box::new(std::io::empty()));
        Ok(Splitter::resume(
            leftover,
            source,
            self.eof,
            self.delimiter,
            self.at,
        ))
    }
}

/// Reads into `buf` after its first `len` bytes, which it grows to hold `want`
/// (4096 more at least); bytes read, added to `len` (0 at the end of the source).
pub(super) fn read_more(
    source: &mut dyn Read,
    buf: &mut Vec<u8>,
    len: &mut usize,
    want: usize,
) -> std::io::Result<usize> {
    let room = want.max(*len + 4096);
    if buf.len() < room {
        buf.resize(room, 0);
    }
    loop {
        match source.read(&mut buf[*len..]) {
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Ok(n) => {
                *len += n;
                return Ok(n);
            }
            Err(e) => return Err(e),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_parsed_in_shares_are_the_numbers_parsed_at_once() {
        let text: String = (0..500)
            .map(|i| format!("{},{},x,{},NaN\n", i as f64 * 0.005, (i as f64).cos(), -i))
            .collect();
        let block = |shares: &[f64]| {
            let mut b = Block {
                chunk: text.clone().into_bytes(),
                valid: text.len(),
                ..Block::default()
            };
            b.cut(b',', &mut Position::start());
            for &share in shares {
                b.parse(share);
            }
            b
        };
        let whole = block(&[1.0]);
        assert_eq!((whole.len(), whole.width()), (500, 5));
        assert_eq!(whole.number(3, 1), Some(3f64.cos()));
        assert_eq!(whole.number(3, 2), None);
        assert!(whole.number(3, 4).unwrap().is_nan());
        assert_eq!(whole.number(3, 5), None);
        for shares in [&[0.0, 1.0][..], &[0.3, 0.2, 0.7, 1.0], &[0.999, 1.0]] {
            let parts = block(shares);
            assert!(parts.parsed(), "{shares:?}");
            let bits = |b: &Block| b.numbers.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&parts), bits(&whole), "{shares:?}");
        }
        assert!(!block(&[0.5]).parsed());
    }

    #[test]
    fn fields_marked_shortest_are_those_the_writer_writes_as_they_are() {
        // Stamps and readings as the writer writes them, the same padded with a zero
        // or given to 20 digits, an integer, text: marked in shares or at once, and
        // with a column left unparsed.
        let mut digits = zmij::Buffer::new();
        let mut text = String::new();
        for i in 0..400 {
            let v = (i as f64 * 0.37).sin() * 10f64.powi(i % 9 - 4);
            let mut own = Vec::new();
            super::super::write_f64(&mut own, &mut digits, v, None);
            let own = String::from_utf8(own).expect("ascii");
            text.push_str(&format!(
                "{},{own},{own}0,{v:.20},{i},x\n",
                i as f64 * 0.005
            ));
        }
        let block = |shares: &[f64], unparsed: u64| {
            let mut b = Block {
                chunk: text.clone().into_bytes(),
                valid: text.len(),
                mark_shortest: true,
                unparsed,
                ..Block::default()
            };
            b.cut(b',', &mut Position::start());
            for &share in shares {
                b.parse(share);
            }
            b
        };
        let whole = block(&[1.0], 0);
        for r in 0..whole.len() {
            let marks = whole.shortest_of(r);
            for i in 0..whole.width() {
                let field = whole.field(r, i);
                let mut written = Vec::new();
                if let Some(v) = parse_f64(field) {
                    super::super::write_f64(&mut written, &mut digits, v, None);
                }
                let marked = marks >> i & 1 == 1;
                // Marked only if written back the same; and the writer's own texts in
                // fixed notation (column 1 but for exponents) are.
                assert!(!marked || written == field, "row {r} field {i}");
                if i == 1 && !field.contains(&b'e') {
                    assert!(marked, "row {r}: {:?}", String::from_utf8_lossy(field));
                }
                if i >= 4 {
                    assert!(!marked, "row {r} field {i}");
                }
            }
        }
        for shares in [&[0.0, 1.0][..], &[0.3, 0.2, 0.7, 1.0], &[0.999, 1.0]] {
            let parts = block(shares, 0);
            let marks: Vec<u64> = (0..parts.len()).map(|r| parts.shortest_of(r)).collect();
            let want: Vec<u64> = (0..whole.len()).map(|r| whole.shortest_of(r)).collect();
            assert_eq!(marks, want, "{shares:?}");
        }
        let skipping = block(&[1.0], 1 << 1);
        assert!((0..skipping.len()).all(|r| skipping.shortest_of(r) == whole.shortest_of(r) & !2));
    }

    #[test]
    fn fields_of_columns_left_unparsed_are_nan_and_read_from_their_text() {
        let text: String = (0..500)
            .map(|i| format!("{},{},x,{},NaN\n", i as f64 * 0.005, (i as f64).cos(), -i))
            .collect();
        let block = |unparsed: u64, shares: &[f64]| {
            let mut b = Block {
                chunk: text.clone().into_bytes(),
                valid: text.len(),
                unparsed,
                ..Block::default()
            };
            b.cut(b',', &mut Position::start());
            for &share in shares {
                b.parse(share);
            }
            b
        };
        let whole = block(0, &[1.0]);
        // Columns 1 and 3 unparsed, in shares that end inside records.
        for shares in [&[1.0][..], &[0.3, 0.2, 0.7, 1.0], &[0.999, 1.0]] {
            let some = block(0b1010, shares);
            assert!(some.parsed());
            for r in 0..some.len() {
                for i in 0..5 {
                    let (kept, all) = (some.numbers_of(r)[i], whole.numbers_of(r)[i]);
                    if i == 1 || i == 3 {
                        assert!(kept.is_nan(), "{shares:?} {r} {i}");
                    } else {
                        assert_eq!(kept.to_bits(), all.to_bits(), "{shares:?} {r} {i}");
                    }
                    let bits = |v: Option<f64>| v.map(f64::to_bits);
                    assert_eq!(bits(some.number(r, i)), bits(whole.number(r, i)));
                }
            }
        }
    }
}
