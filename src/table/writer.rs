//! Streaming CSV writer with shortest round-trip float formatting, pipelined: the
//! rows' values are collected in blocks and formatted on the helper thread
//! ([`crate::threads::help`]) where the machine has a second core, so that a tool's
//! parsing and work overlap its formatting.

use std::collections::VecDeque;
use std::io::Write;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::mpsc::{Receiver, SyncSender, TryRecvError, sync_channel};
use std::time::{Duration, Instant};

use super::number::{append_short, write_f64};
use super::shortest::Shortest;
use crate::error::{Error, Result};

/// The most decimals `--precision` may ask for: beyond 17 significant digits an f64
/// holds nothing more, and 30 decimals cover the smallest values the tools write.
pub const MAX_PRECISION: usize = 30;

/// Rows a block carries to the helper thread.
const BLOCK_ROWS: usize = 1024;

/// Blocks with the helper at once.
const IN_FLIGHT: usize = 2;

/// The longest a row waits in the writer before it is written and flushed, checked
/// every [`FLUSH_POLL_ROWS`] rows: downstream of a live capture the rows arrive as they
/// come instead of a block (1024 rows, 5 s at 200 Hz) at a time. A file being
/// processed at millions of rows a second gets a few flushes a second.
const FLUSH_AFTER: Duration = Duration::from_millis(100);

/// Rows between two looks at the clock (each look is ~20 ns).
const FLUSH_POLL_ROWS: u64 = 16;

/// Blocks formatted or being formatted and not yet written: with the block being
/// filled, the memory held is five blocks whatever the table's length.
const QUEUED: usize = 4;

/// One field, as the helper receives it.
#[derive(Clone, Copy)]
enum Cell {
    /// A float, formatted there.
    Float(f64),
    /// Bytes already rendered here (text quoted, integers): a range of the block's `raw`.
    Raw(u32, u32),
}

/// True when `v` holds a byte that makes a text field need quotes: separator, quote,
/// line break. Eight bytes a step: a passthrough's text fields are most of what a
/// filter writes, and a byte at a time this test was most of writing them.
#[inline]
pub(crate) fn needs_quotes(v: &[u8]) -> bool {
    const ONES: u64 = 0x0101_0101_0101_0101;
    const HIGHS: u64 = 0x8080_8080_8080_8080;
    // The high bit of a byte of x set when there is a zero byte in x (exact as a
    // yes/no; Hacker's Delight 6-1), for each byte sought.
    let zeros = |x: u64| x.wrapping_sub(ONES) & !x & HIGHS;
    let special = |w: u64| {
        (zeros(w ^ (ONES * u64::from(b',')))
            | zeros(w ^ (ONES * u64::from(b'"')))
            | zeros(w ^ (ONES * u64::from(b'\n')))
            | zeros(w ^ (ONES * u64::from(b'\r'))))
            != 0
    };
    let Some(last) = v.last_chunk::<8>() else {
        return v.iter().any(|b| matches!(b, b',' | b'"' | b'\n' | b'\r'));
    };
    let mut chunks = v.chunks_exact(8);
    if chunks.any(|c| special(u64::from_le_bytes(c.try_into().expect("8 bytes")))) {
        return true;
    }
    // The last eight bytes cover the remainder (overlapping what was seen).
    !chunks.remainder().is_empty() && special(u64::from_le_bytes(*last))
}

/// Rows on their way to the helper thread, and their text on the way back.
#[derive(Default)]
struct Block {
    cells: Vec<Cell>,
    /// Cells in each row.
    widths: Vec<u32>,
    /// Cells in the row being filled.
    open: u32,
    raw: Vec<u8>,
    text: Vec<u8>,
    /// Formatting it on the helper thread failed (a bug): `text` is not to be written.
    lost: bool,
}

impl Block {
    fn clear(&mut self) {
        self.lost = false;
        self.cells.clear();
        self.widths.clear();
        self.open = 0;
        self.raw.clear();
        self.text.clear();
    }

    /// Appends a float cell to the open row.
    #[inline]
    fn push_float(&mut self, v: f64) {
        self.cells.push(Cell::Float(v));
        self.open += 1;
    }

    /// Appends float cells to the open row.
    #[inline]
    fn push_floats(&mut self, vs: &[f64]) {
        self.cells.extend(vs.iter().map(|&v| Cell::Float(v)));
        self.open += vs.len() as u32;
    }

    /// Appends rendered bytes to the open row. Right after another raw cell of the
    /// row they join it, comma and all: a run of passed-through text fields is then one
    /// copy for the formatter instead of one a field.
    #[inline]
    fn push_raw(&mut self, bytes: &[u8]) {
        if self.open > 0
            && let Some(Cell::Raw(_, len)) = self.cells.last_mut()
        {
            // Only raw cells write to `raw`, so the last one ends where `raw` does.
            self.raw.push(b',');
            append_short(&mut self.raw, bytes);
            *len += 1 + bytes.len() as u32;
            return;
        }
        let at = self.raw.len() as u32;
        append_short(&mut self.raw, bytes);
        self.cells.push(Cell::Raw(at, bytes.len() as u32));
        self.open += 1;
    }

    /// Closes the open row.
    #[inline]
    fn end_row(&mut self) {
        self.widths.push(self.open);
        self.open = 0;
    }

    /// Formats the rows into `text`: the same bytes as the direct path writes. A row
    /// at a time, a comma after every cell and the last one turned into the line end
    /// (the per-cell bookkeeping of a loop that asked whether a comma was due cost
    /// about 50 instructions a cell).
    fn format(&mut self, digits: &mut zmij::Buffer, precision: Option<usize>) {
        let mut first = 0;
        for &width in &self.widths {
            let row = &self.cells[first..first + width as usize];
            first += width as usize;
            for cell in row {
                match *cell {
                    Cell::Float(v) => write_f64(&mut self.text, digits, v, precision),
                    Cell::Raw(start, len) => append_short(
                        &mut self.text,
                        &self.raw[start as usize..(start + len) as usize],
                    ),
                }
                self.text.push(b',');
            }
            match self.text.last_mut() {
                Some(last) if width > 0 => *last = b'\n',
                _ => self.text.push(b'\n'),
            }
        }
    }
}

/// A block handed over and not yet written, in row order.
enum Pending {
    /// With the helper: it comes back through `formatted`, in order.
    Away,
    /// Formatted here while the helper had its hands full.
    Here(Block),
}

/// The blocks between the helper thread and the writer.
///
/// When the helper already holds `IN_FLIGHT` of them, the next one is formatted on
/// the calling thread instead of waiting, so a tool that reads faster than the helper
/// can format (or whose reader keeps the helper busy) shares the formatting between
/// both cores; the blocks are written in order either way.
struct Pipeline {
    outbox: SyncSender<Block>,
    formatted: Receiver<Block>,
    queue: VecDeque<Pending>,
    in_flight: usize,
    filling: Block,
    spare: Vec<Block>,
    precision: Option<usize>,
    digits: zmij::Buffer,
}

impl Pipeline {
    /// Formatting on the helper thread, or `None` on a single core, when
    /// `IMUKIT_THREADS=1` asks for one thread, or when the helper cannot start.
    fn start(precision: Option<usize>) -> Option<Pipeline> {
        if !crate::threads::helper_ready() {
            return None;
        }
        let (outbox, formatted) = sync_channel::<Block>(IN_FLIGHT);
        Some(Pipeline {
            outbox,
            formatted,
            queue: VecDeque::with_capacity(QUEUED + 1),
            in_flight: 0,
            filling: Block::default(),
            spare: Vec::new(),
            precision,
            digits: zmij::Buffer::new(),
        })
    }

    /// Writes the oldest pending block if it is formatted (waiting for the helper's
    /// when `wait`), keeping its buffers; whether one was written.
    fn write_front(&mut self, out: &mut dyn Write, wait: bool) -> Result<bool> {
        let mut block = match self.queue.front_mut() {
            None => return Ok(false),
            Some(Pending::Here(block)) => std::mem::take(block),
            Some(Pending::Away) if wait => self.formatted.recv().map_err(|_| lost())?,
            Some(Pending::Away) => match self.formatted.try_recv() {
                Ok(block) => block,
                Err(TryRecvError::Empty) => return Ok(false),
                Err(TryRecvError::Disconnected) => return Err(lost()),
            },
        };
        if let Some(Pending::Away) = self.queue.pop_front() {
            self.in_flight -= 1;
        }
        if block.lost {
            return Err(lost());
        }
        let r = out.write_all(&block.text);
        block.clear();
        self.spare.push(block);
        r.map_err(|e| Error::io("writing output", e))?;
        Ok(true)
    }

    /// Passes the block being filled on: to the helper, or formatted here when the
    /// helper holds `IN_FLIGHT` already; then writes what is ready, waiting only when
    /// `QUEUED` blocks are pending.
    fn dispatch(&mut self, out: &mut dyn Write) -> Result<()> {
        if self.filling.widths.is_empty() {
            return Ok(());
        }
        while self.write_front(out, false)? {}
        let next = self.spare.pop().unwrap_or_default();
        let mut block = std::mem::replace(&mut self.filling, next);
        if self.in_flight < IN_FLIGHT {
            let (outbox, precision) = (self.outbox.clone(), self.precision);
            let job = Box::new(move |_idle| {
                let formatted = catch_unwind(AssertUnwindSafe(|| {
                    block.format(&mut zmij::Buffer::new(), precision);
                }));
                // A bug: the text is not to be written, and the writer must not wait
                // for a block that never comes.
                block.lost = formatted.is_err();
                // Only a writer that is gone does not take it.
                let _ = outbox.send(block);
            });
            if !crate::threads::help(job) {
                return Err(lost());
            }
            self.in_flight += 1;
            self.queue.push_back(Pending::Away);
        } else {
            block.format(&mut self.digits, self.precision);
            self.queue.push_back(Pending::Here(block));
        }
        while self.queue.len() > QUEUED {
            self.write_front(out, true)?;
        }
        Ok(())
    }

    /// Every row so far formatted and written, in order.
    fn drain(&mut self, out: &mut dyn Write) -> Result<()> {
        self.dispatch(out)?;
        while self.write_front(out, true)? {}
        Ok(())
    }
}

/// The helper thread is gone or failed a block (it cannot, short of a bug).
fn lost() -> Error {
    Error::io(
        "writing output",
        std::io::Error::other("formatting on the helper thread failed"),
    )
}

/// Writes a CSV table one row at a time.
///
/// Nothing is allocated per row. With a second core the rows' values go to a
/// helper thread in blocks of `BLOCK_ROWS` (bounded: five blocks in memory) and
/// come back as text in order, the same bytes as formatting them here, which happens
/// on one core or with `IMUKIT_THREADS=1` (and for a block now and then when the
/// helper is busy). [`flush`](Self::flush) writes everything
/// out (live capture flushes every row), and a row never waits much longer than
/// 100 ms for it, so that the rows of a live recording flow through a pipeline of
/// tools as they come; dropping the writer writes what is pending, so that the rows
/// before an error are kept.
///
/// A row holding NaN or ±inf is not written: [`end_row`](Self::end_row) fails naming
/// the row and column (every imukit table is finite data; a tool that can say why a
/// value cannot be computed refuses its input before it gets here).
pub struct TableWriter<W: Write> {
    /// Always `Some` but in `into_inner`.
    out: Option<W>,
    line: Vec<u8>,
    fields: usize,
    precision: Option<usize>,
    digits: zmij::Buffer,
    names: Vec<String>,
    rows: u64,
    non_finite: Option<(usize, f64)>,
    pipeline: Option<Pipeline>,
    flushed: Instant,
}

impl<W: Write> TableWriter<W> {
    /// A writer over `out`; `precision` rounds floats to that many decimals.
    pub fn new(out: W, precision: Option<usize>) -> Self {
        Self::with_pipeline(out, precision, true)
    }

    /// The same, formatting on the calling thread (`pipelined` false) or, where
    /// there is a second core, on the helper thread.
    pub fn with_pipeline(out: W, precision: Option<usize>, pipelined: bool) -> Self {
        let precision = precision.map(|p| p.min(MAX_PRECISION));
        TableWriter {
            out: Some(out),
            line: Vec::with_capacity(256),
            fields: 0,
            precision,
            digits: zmij::Buffer::new(),
            names: Vec::new(),
            rows: 0,
            non_finite: None,
            flushed: Instant::now(),
            pipeline: if pipelined {
                Pipeline::start(precision)
            } else {
                None
            },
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
        if self.fields > 0 && self.pipeline.is_none() {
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
        match &mut self.pipeline {
            Some(p) => p.filling.push_float(v),
            None => write_f64(&mut self.line, &mut self.digits, v, self.precision),
        }
    }

    /// Appends float fields, the same as [`f64`](Self::f64) for each in turn.
    #[inline]
    pub fn f64s(&mut self, vs: &[f64]) {
        let Some(p) = &mut self.pipeline else {
            for &v in vs {
                self.f64(v);
            }
            return;
        };
        if self.non_finite.is_none()
            && let Some(k) = vs.iter().position(|v| !v.is_finite())
        {
            self.non_finite = Some((self.fields + k, vs[k]));
        }
        self.fields += vs.len();
        p.filling.push_floats(vs);
    }

    /// Whether [`shortest`](Self::shortest) copies texts (no `--precision`): then a row
    /// of them may also go in one [`joined`](Self::joined).
    pub fn copies_shortest(&self) -> bool {
        self.precision.is_none()
    }

    /// Appends a float field given as its text, which is what [`f64`](Self::f64)
    /// writes for it: copied, not formatted again (formatted with `--precision`).
    #[inline]
    pub fn shortest(&mut self, s: Shortest<'_>) {
        if self.precision.is_some() {
            self.f64(s.value());
            return;
        }
        self.sep();
        match &mut self.pipeline {
            Some(p) => p.filling.push_raw(s.text()),
            None => append_short(&mut self.line, s.text()),
        }
    }

    /// Appends an integer field.
    #[inline]
    pub fn int(&mut self, v: i64) {
        self.sep();
        let line = &mut self.line;
        let start = line.len();
        let _ = write!(line, "{v}");
        self.raw_from(start);
    }

    /// Appends a text field, quoted if it holds a comma, quote or line break.
    pub fn text(&mut self, v: &[u8]) {
        self.sep();
        let plain = !needs_quotes(v);
        if plain && let Some(p) = &mut self.pipeline {
            // Straight to the block: no staging in `line`.
            p.filling.push_raw(v);
            return;
        }
        let line = &mut self.line;
        let start = line.len();
        if !plain {
            line.push(b'"');
            for &b in v {
                if b == b'"' {
                    line.push(b'"');
                }
                line.push(b);
            }
            line.push(b'"');
        } else {
            line.extend_from_slice(v);
        }
        self.raw_from(start);
    }

    /// Appends `fields` text fields given as `joined`, their bytes with a comma
    /// between each: the same bytes as [`text`](Self::text) for each in turn, when
    /// none needs quotes (the caller's word: a record's
    /// [`TableReader::row_text`](super::TableReader::row_text) is such a run). One
    /// copy for a row's passed-through fields instead of one a field.
    pub fn joined(&mut self, joined: &[u8], fields: usize) {
        if fields == 0 {
            return;
        }
        debug_assert_eq!(
            memchr::memchr_iter(b',', joined).count(),
            fields - 1,
            "{fields} fields in {joined:?}"
        );
        debug_assert!(memchr::memchr3(b'"', b'\n', b'\r', joined).is_none());
        self.sep();
        self.fields += fields - 1;
        match &mut self.pipeline {
            Some(p) => p.filling.push_raw(joined),
            None => self.line.extend_from_slice(joined),
        }
    }

    /// With the pipeline, moves the bytes just rendered into `line` from `start` on to
    /// the block as one raw cell.
    #[inline]
    fn raw_from(&mut self, start: usize) {
        if let Some(p) = &mut self.pipeline {
            p.filling.push_raw(&self.line[start..]);
            self.line.truncate(start);
        }
    }

    /// Ends the current row and passes it on.
    #[inline]
    pub fn end_row(&mut self) -> Result<()> {
        if let Some((column, v)) = self.non_finite.take() {
            self.line.clear();
            if let Some(p) = &mut self.pipeline {
                let b = &mut p.filling;
                let kept: usize = b.widths.iter().map(|&w| w as usize).sum();
                b.cells.truncate(kept);
                b.open = 0;
            }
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
        let r = match &mut self.pipeline {
            Some(p) => {
                p.filling.end_row();
                if p.filling.widths.len() >= BLOCK_ROWS {
                    p.dispatch(self.out.as_mut().expect("writer in use"))
                } else {
                    Ok(())
                }
            }
            None => {
                self.line.push(b'\n');
                let r = self
                    .out
                    .as_mut()
                    .expect("writer in use")
                    .write_all(&self.line);
                self.line.clear();
                r.map_err(|e| Error::io("writing output", e))
            }
        };
        self.fields = 0;
        self.rows += 1;
        r?;
        if self.rows.is_multiple_of(FLUSH_POLL_ROWS) && self.flushed.elapsed() >= FLUSH_AFTER {
            self.flush()?;
        }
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

    /// Every row so far written to the underlying writer (not flushed).
    fn drain(&mut self) -> Result<()> {
        match (&mut self.pipeline, &mut self.out) {
            (Some(p), Some(out)) => p.drain(out),
            _ => Ok(()),
        }
    }

    /// Writes every row so far and flushes the underlying writer.
    pub fn flush(&mut self) -> Result<()> {
        self.flushed = Instant::now();
        self.drain()?;
        let out = self.out.as_mut().expect("writer in use");
        out.flush().map_err(|e| Error::io("writing output", e))
    }

    /// The underlying writer, given back after every row so far is written to it.
    pub fn into_inner(mut self) -> Result<W> {
        self.drain()?;
        self.pipeline = None;
        Ok(self.out.take().expect("writer in use"))
    }

    /// The underlying writer, after every row so far is written to it (to write
    /// something else in between).
    pub fn get_mut(&mut self) -> Result<&mut W> {
        self.drain()?;
        Ok(self.out.as_mut().expect("writer in use"))
    }
}

impl<W: Write> Drop for TableWriter<W> {
    fn drop(&mut self) {
        // What was ended before an error or an early return is kept, as a direct
        // writer would have written it already. A write that fails here has no caller
        // to tell: it is kept for `take_dropped_failure`, which the tools' runner asks.
        if let Err(e) = self.drain()
            && let Ok(mut first) = DROPPED_FAILURE.lock()
        {
            first.get_or_insert(e);
        }
    }
}

/// The first write that failed while a writer was dropped with rows pending.
static DROPPED_FAILURE: std::sync::Mutex<Option<Error>> = std::sync::Mutex::new(None);

/// Takes the first output error met while dropping a writer (see [`TableWriter`]'s
/// `Drop`): a run that returned `Ok` with its last rows unwritten has failed.
pub fn take_dropped_failure() -> Option<Error> {
    DROPPED_FAILURE.lock().ok()?.take()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    #[test]
    fn quotes_are_needed_where_a_byte_loop_says() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(31);
        let plain = b"0123456789.-eabc \t";
        let special = b",\"\n\r";
        for _ in 0..50_000 {
            let n = rng.random_range(0..40);
            // Mostly plain text, a special byte now and then, anywhere.
            let v: Vec<u8> = (0..n)
                .map(|_| match rng.random_range(0..30) {
                    0 => special[rng.random_range(0..special.len())],
                    _ => plain[rng.random_range(0..plain.len())],
                })
                .collect();
            let want = v.iter().any(|b| matches!(b, b',' | b'"' | b'\n' | b'\r'));
            assert_eq!(needs_quotes(&v), want, "{:?}", String::from_utf8_lossy(&v));
        }
        for b in 0..=255u8 {
            let want = matches!(b, b',' | b'"' | b'\n' | b'\r');
            for at in [0, 7, 8, 12, 16] {
                let mut v = vec![b'x'; 17];
                v[at] = b;
                assert_eq!(needs_quotes(&v), want, "byte {b} at {at}");
            }
        }
    }

    /// Rows of every kind of cell, many blocks' worth, through a writer.
    fn table(pipelined: bool, precision: Option<usize>) -> (Vec<u8>, bool) {
        let mut w = TableWriter::with_pipeline(Vec::new(), precision, pipelined);
        let threaded = w.pipeline.is_some();
        w.header(&["t", "v", "note", "k"]).unwrap();
        for i in 0..(3 * BLOCK_ROWS + 17) {
            w.f64(i as f64 * 0.005);
            w.f64((i as f64).sin() * 1e-7);
            w.text(if i % 3 == 0 { b"a,\"b\"" } else { b"plain" });
            w.int(i as i64 - 100);
            w.end_row().unwrap();
        }
        (w.into_inner().unwrap(), threaded)
    }

    #[test]
    fn the_pipeline_writes_the_same_bytes() {
        for precision in [None, Some(4)] {
            let (direct, _) = table(false, precision);
            let (piped, threaded) = table(true, precision);
            assert!(threaded || std::thread::available_parallelism().map_or(1, |n| n.get()) < 2);
            assert_eq!(direct.len(), piped.len());
            assert!(direct == piped, "precision {precision:?}: the bytes differ");
            assert_eq!(
                direct.iter().filter(|&&b| b == b'\n').count(),
                3 * BLOCK_ROWS + 18
            );
        }
    }

    #[test]
    fn writers_on_several_threads_share_the_helper_and_keep_their_bytes() {
        let (direct, _) = table(false, None);
        let piped: Vec<Vec<u8>> = std::thread::scope(|scope| {
            let writers: Vec<_> = (0..4)
                .map(|_| scope.spawn(|| table(true, None).0))
                .collect();
            writers.into_iter().map(|w| w.join().unwrap()).collect()
        });
        for (k, p) in piped.iter().enumerate() {
            assert!(*p == direct, "writer {k}: the bytes differ");
        }
    }

    #[test]
    fn rows_without_fields_and_long_texts_are_formatted_as_written_directly() {
        // Empty rows, texts past the short copy's 24 bytes, and floats of every length
        // (the line end replaces the last comma of a row, or stands alone).
        for precision in [None, Some(3)] {
            let write = |pipelined: bool| {
                let mut w = TableWriter::with_pipeline(Vec::new(), precision, pipelined);
                for i in 0..2 * BLOCK_ROWS + 3 {
                    match i % 5 {
                        0 => {}
                        1 => w.text(b"a note well past twenty-four bytes, quoted"),
                        2 => w.joined(b"one,two,three-and-more-than-twenty-four", 3),
                        _ => w.f64s(&[-(i as f64) * 1.1e-9, 1e16 * i as f64, 0.5]),
                    }
                    w.end_row().unwrap();
                }
                w.into_inner().unwrap()
            };
            let (direct, piped) = (write(false), write(true));
            assert!(direct == piped, "precision {precision:?}: the bytes differ");
            assert!(
                direct.starts_with(b"\n\"a note well"),
                "{:?}",
                &direct[..20]
            );
        }
    }

    #[test]
    fn a_row_of_floats_at_once_is_the_row_a_float_at_a_time() {
        let rows: Vec<[f64; 3]> = (0..3 * BLOCK_ROWS + 5)
            .map(|i| {
                let x = i as f64;
                [x * 0.005, x.sin() * 1e-7, 1e16 + x]
            })
            .chain([[1.0, f64::NAN, 2.0]])
            .collect();
        for pipelined in [false, true] {
            let write = |at_once: bool| {
                let mut w = TableWriter::with_pipeline(Vec::new(), None, pipelined);
                w.header(&["t", "a", "b"]).unwrap();
                let mut refused = None;
                for row in &rows {
                    if at_once {
                        w.f64s(row);
                    } else {
                        row.iter().for_each(|&v| w.f64(v));
                    }
                    if let Err(e) = w.end_row() {
                        refused = Some(e.to_string());
                    }
                }
                (w.into_inner().unwrap(), refused)
            };
            let (one, one_refused) = write(false);
            let (all, all_refused) = write(true);
            assert!(one == all, "pipelined {pipelined}: the bytes differ");
            assert_eq!(all_refused, one_refused);
            assert!(all_refused.unwrap().contains("column a: the result is NaN"));
        }
    }

    #[test]
    fn dropping_the_writer_writes_what_is_pending() {
        let mut out = Vec::new();
        {
            let mut w = TableWriter::new(&mut out, None);
            w.header(&["t"]).unwrap();
            for i in 0..10 {
                w.f64(i as f64);
                w.end_row().unwrap();
            }
            // A row refused: the ten before it stay, whichever thread formats them.
            w.f64(f64::INFINITY);
            assert!(w.end_row().is_err());
        }
        let text = String::from_utf8(out).unwrap();
        assert_eq!(text.lines().count(), 11);
        assert!(text.ends_with("9.0\n"), "{text}");
    }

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
        let s = String::from_utf8(w.into_inner().unwrap()).unwrap();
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
            String::from_utf8(w.into_inner().unwrap()).unwrap(),
            "t,px\n0.000000000000000000000000000000,1.000000000000000000000000000000\n"
        );
    }

    #[test]
    fn joined_fields_are_the_fields_one_at_a_time_and_count_as_fields() {
        for pipelined in [false, true] {
            let mut a = TableWriter::with_pipeline(Vec::new(), None, pipelined);
            let mut b = TableWriter::with_pipeline(Vec::new(), None, pipelined);
            a.header(&["t", "note", "px", "py"]).unwrap();
            b.header(&["t", "note", "px", "py"]).unwrap();
            a.joined(b"0.5,x", 2);
            a.joined(b"", 0);
            a.f64s(&[1.0, 2.5]);
            a.end_row().unwrap();
            for f in [&b"0.5"[..], b"x"] {
                b.text(f);
            }
            b.f64s(&[1.0, 2.5]);
            b.end_row().unwrap();
            // After a joined run the fields are counted: the error names column py.
            a.joined(b"0.6,y,3", 3);
            a.f64(f64::INFINITY);
            let e = a.end_row().unwrap_err().to_string();
            assert!(e.contains("output row 2, column py"), "{e}");
            assert_eq!(a.into_inner().unwrap(), b.into_inner().unwrap());
        }
    }
}
