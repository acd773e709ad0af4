//! Loading whole f64 columns from a comma-separated table on two threads.
//!
//! The reader cuts the input into blocks at line ends; two workers parse blocks into
//! column pieces; the pieces are joined in input order, so errors name the first bad
//! line exactly as the streaming [`TableReader`](super::TableReader) would.

use std::collections::BTreeMap;
use std::io::Read;
use std::sync::mpsc;
use std::sync::{Arc, Mutex};

use super::number::parse_f64;
use crate::error::{Error, Result};

/// Bytes per block handed to a worker.
const BLOCK: usize = 1 << 22;

/// Which input columns go where.
#[derive(Debug, Clone)]
pub struct Plan {
    /// Input column names (for error messages), in order.
    pub headers: Vec<String>,
    /// For each input column, the output slot it fills, if any.
    pub slots: Vec<Option<usize>>,
    /// Number of output slots.
    pub outputs: usize,
    /// Line number of the header (1-based), so data lines can be numbered.
    pub header_line: u64,
}

struct Piece {
    lines: u64,
    columns: Vec<Vec<f64>>,
    error: Option<Error>,
}

fn parse_block(block: &[u8], plan: &Plan) -> Piece {
    let mut columns: Vec<Vec<f64>> = (0..plan.outputs)
        .map(|_| Vec::with_capacity(block.len() / (8 * plan.headers.len()).max(1)))
        .collect();
    let mut lines = 0u64;
    let ncols = plan.headers.len();
    let mut bounds = Vec::with_capacity(ncols + 1);
    let mut start = 0;
    // The block ends with a line end, so every line is followed by one.
    for end in memchr::memchr_iter(b'\n', block) {
        let raw = &block[start..end];
        start = end + 1;
        lines += 1;
        let line = raw.strip_suffix(b"\r").unwrap_or(raw);
        if line.iter().all(|b| b.is_ascii_whitespace()) {
            continue;
        }
        let fields = match split_fields(line, ncols, &mut bounds) {
            Ok(f) => f,
            Err(n) => {
                return Piece {
                    lines,
                    columns,
                    error: Some(Error::at_line(
                        lines,
                        format!("has {n} fields, the header has {ncols}"),
                    )),
                };
            }
        };
        for (i, slot) in plan.slots.iter().enumerate() {
            let Some(slot) = slot else { continue };
            let text = fields.get(i);
            match parse_f64(text) {
                Some(v) if v.is_finite() => columns[*slot].push(v),
                parsed => {
                    let reason = match parsed {
                        Some(_) => "is not a finite number",
                        None if text.trim_ascii().is_empty() => "is empty, a number is needed",
                        None => "is not a number",
                    };
                    let value = String::from_utf8_lossy(text.trim_ascii());
                    return Piece {
                        lines,
                        columns,
                        error: Some(Error::data(lines, &plan.headers[i], &value, reason)),
                    };
                }
            }
        }
    }
    Piece {
        lines,
        columns,
        error: None,
    }
}

/// Field boundaries of one line (quotes honoured, as RFC 4180).
struct Fields<'a> {
    line: &'a [u8],
    bounds: &'a [(usize, usize)],
}

impl<'a> Fields<'a> {
    fn get(&self, i: usize) -> &'a [u8] {
        let (a, b) = self.bounds[i];
        let f = &self.line[a..b];
        f.strip_prefix(b"\"")
            .and_then(|f| f.strip_suffix(b"\""))
            .unwrap_or(f)
    }
}

fn split_fields<'a>(
    line: &'a [u8],
    expected: usize,
    bounds: &'a mut Vec<(usize, usize)>,
) -> std::result::Result<Fields<'a>, usize> {
    bounds.clear();
    if memchr::memchr(b'"', line).is_none() {
        let mut start = 0;
        for pos in memchr::memchr_iter(b',', line) {
            bounds.push((start, pos));
            start = pos + 1;
        }
        bounds.push((start, line.len()));
    } else {
        let (mut start, mut quoted) = (0, false);
        for (i, &b) in line.iter().enumerate() {
            match b {
                b'"' => quoted = !quoted,
                b',' if !quoted => {
                    bounds.push((start, i));
                    start = i + 1;
                }
                _ => {}
            }
        }
        bounds.push((start, line.len()));
    }
    if bounds.len() == expected {
        Ok(Fields { line, bounds })
    } else {
        Err(bounds.len())
    }
}

/// Parses every data line of `input` (positioned after the header) by `plan`; returns
/// one vector per output slot. An input of one block is parsed on this thread; a
/// longer one is read here, parsed by two workers and joined by a third thread.
pub fn load_columns(input: &mut dyn Read, plan: &Plan) -> Result<Vec<Vec<f64>>> {
    let mut head = Vec::new();
    input
        .take(BLOCK as u64)
        .read_to_end(&mut head)
        .map_err(|e| Error::io("reading input", e))?;
    if head.len() < BLOCK {
        if head.last().is_some_and(|&b| b != b'\n') {
            head.push(b'\n');
        }
        let piece = parse_block(&head, plan);
        return match piece.error {
            Some(e) => Err(shift_line(e, plan.header_line)),
            None => Ok(piece.columns),
        };
    }
    let mut rest = std::io::Cursor::new(head).chain(input);
    load_blocks(&mut rest, plan)
}

/// [`load_columns`] on threads.
fn load_blocks(input: &mut dyn Read, plan: &Plan) -> Result<Vec<Vec<f64>>> {
    let (job_tx, job_rx) = mpsc::sync_channel::<Job>(4);
    let job_rx = Arc::new(Mutex::new(job_rx));
    let (piece_tx, piece_rx) = mpsc::channel::<(usize, Piece)>();
    // Parsed blocks come back for reuse, so the input is not allocated block by block.
    let (free_tx, free_rx) = mpsc::channel::<Vec<u8>>();
    std::thread::scope(|scope| {
        for _ in 0..2 {
            let rx = Arc::clone(&job_rx);
            let tx = piece_tx.clone();
            let free = free_tx.clone();
            scope.spawn(move || {
                loop {
                    let job = rx.lock().map(|r| r.recv());
                    let Ok(Ok(job)) = job else { break };
                    let piece = parse_block(&job.block[..job.len], plan);
                    let _ = free.send(job.block);
                    if tx.send((job.index, piece)).is_err() {
                        break;
                    }
                }
            });
        }
        drop(piece_tx);
        drop(job_rx);
        drop(free_tx);
        let joiner = scope.spawn(move || join_pieces(piece_rx, plan));
        let read = read_blocks(input, &job_tx, &free_rx);
        drop(job_tx);
        let joined = joiner
            .join()
            .unwrap_or_else(|_| Err(Error::input("a parser thread failed")));
        // A data error comes before a read error that happened after it.
        match (joined, read) {
            (Err(e), _) => Err(e),
            (Ok(_), Err(e)) => Err(e),
            (Ok(out), Ok(())) => Ok(out),
        }
    })
}

/// A block of whole lines: the first `len` bytes of `block`.
struct Job {
    index: usize,
    block: Vec<u8>,
    len: usize,
}

/// Cuts `input` into blocks that end at a line end and sends them in order, reusing
/// the blocks the workers give back.
fn read_blocks(
    input: &mut dyn Read,
    jobs: &mpsc::SyncSender<Job>,
    free: &mpsc::Receiver<Vec<u8>>,
) -> Result<()> {
    let mut carry: Vec<u8> = Vec::new();
    let mut index = 0;
    loop {
        let mut block = free.try_recv().unwrap_or_else(|_| vec![0u8; BLOCK]);
        if block.len() < carry.len() + BLOCK {
            block.resize(carry.len() + BLOCK, 0);
        }
        block[..carry.len()].copy_from_slice(&carry);
        let start = carry.len();
        carry.clear();
        let mut filled = start;
        while filled < block.len() {
            match input.read(&mut block[filled..]) {
                Ok(0) => break,
                Ok(n) => filled += n,
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
                Err(e) => return Err(Error::io("reading input", e)),
            }
        }
        let at_end = filled < block.len();
        let mut len = filled;
        if !at_end {
            match memchr::memrchr(b'\n', &block[..filled]) {
                Some(p) => {
                    carry.extend_from_slice(&block[p + 1..filled]);
                    len = p + 1;
                }
                None => {
                    // One line longer than a block: keep it all and read on.
                    carry.extend_from_slice(&block[..filled]);
                    continue;
                }
            }
        } else if len > 0 && block[len - 1] != b'\n' {
            if len == block.len() {
                block.push(b'\n');
            } else {
                block[len] = b'\n';
            }
            len += 1;
        }
        if len > 0 && jobs.send(Job { index, block, len }).is_err() {
            // The joiner stopped at an error; it reports it.
            return Ok(());
        }
        index += 1;
        if at_end {
            return Ok(());
        }
    }
}

/// Joins the pieces in input order, numbering lines from the header; stops at the
/// first piece with an error.
fn join_pieces(pieces: mpsc::Receiver<(usize, Piece)>, plan: &Plan) -> Result<Vec<Vec<f64>>> {
    let mut out: Vec<Vec<f64>> = vec![Vec::new(); plan.outputs];
    let mut waiting: BTreeMap<usize, Piece> = BTreeMap::new();
    let mut next = 0usize;
    let mut line_base = plan.header_line;
    for (index, piece) in pieces.iter() {
        waiting.insert(index, piece);
        while let Some(piece) = waiting.remove(&next) {
            next += 1;
            for (o, mut c) in out.iter_mut().zip(piece.columns) {
                o.append(&mut c);
            }
            if let Some(e) = piece.error {
                return Err(shift_line(e, line_base));
            }
            line_base += piece.lines;
        }
    }
    Ok(out)
}

fn shift_line(e: Error, base: u64) -> Error {
    match e {
        Error::Data {
            line,
            column,
            value,
            reason,
        } => Error::Data {
            line: line.map(|l| l + base),
            column,
            value,
            reason,
        },
        other => other,
    }
}
