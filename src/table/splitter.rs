//! Cutting a byte stream into CSV records, the same records the `csv` crate reads
//! (RFC 4180 quoting, LF, CRLF or a lone CR ending a record, empty lines skipped, a
//! leading UTF-8 byte-order mark dropped), several times faster on the lines a
//! numeric table is made of.
//!
//! A line without a quote is cut at its separators with `memchr`; only a record
//! holding a quote goes through `csv_core`'s state machine, which reads byte by
//! byte (it took a fifth of a passthrough's time when it read every line).

use std::io::Read;

use csv::ByteRecord;
use csv_core::{ReadRecordResult, Reader as CoreReader};

/// Bytes read from the source at a time (the buffer grows for a longer record).
const CHUNK: usize = 1 << 17;

/// What can go wrong while cutting records.
#[derive(Debug)]
pub enum SplitError {
    /// The source failed.
    Io(std::io::Error),
    /// A record with another number of fields than the first (the header).
    Ragged {
        /// 1-based line the record starts on.
        line: u64,
        /// Fields of the first record.
        expected: usize,
        /// Fields of this one.
        found: usize,
    },
}

/// Where a splitter is in its input, at a record boundary: what the next record's
/// line is and what the records before it fixed. A reader that cuts records itself
/// (on another thread) carries it on and hands it back.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Position {
    /// 1-based line of the next byte.
    pub line: u64,
    /// The last byte cut was a CR (so that a LF right after it ends no other line).
    pub after_cr: bool,
    /// Fields every record must have: the first record's count, once there is one.
    pub width: Option<usize>,
}

impl Default for Position {
    fn default() -> Self {
        Self::start()
    }
}

impl Position {
    /// At the start of the input.
    pub fn start() -> Self {
        Position {
            line: 1,
            after_cr: false,
            width: None,
        }
    }

    /// Passes a line ended by `terminator` (LF or CR) that was `empty`; the line a
    /// record on it starts on.
    #[inline]
    pub fn end_line(&mut self, terminator: u8, empty: bool) -> u64 {
        let line = self.line;
        if terminator == b'\r' || !(self.after_cr && empty) {
            self.line += 1;
        }
        self.after_cr = terminator == b'\r';
        line
    }

    /// Checks a record of `found` fields starting on `line` against the first's.
    #[inline]
    pub fn check_width(&mut self, found: usize, line: u64) -> Result<(), SplitError> {
        match self.width {
            None => {
                self.width = Some(found);
                Ok(())
            }
            Some(expected) if expected != found => Err(SplitError::Ragged {
                line,
                expected,
                found,
            }),
            Some(_) => Ok(()),
        }
    }
}

/// Line ends in `bytes` (LF, CRLF or a lone CR), `after_cr` carrying whether the
/// bytes before ended in a CR.
fn line_ends(bytes: &[u8], after_cr: &mut bool) -> u64 {
    let mut n = 0;
    for at in memchr::memchr2_iter(b'\n', b'\r', bytes) {
        let cr = bytes[at] == b'\r';
        let previous_cr = if at == 0 {
            *after_cr
        } else {
            bytes[at - 1] == b'\r'
        };
        if cr || !previous_cr {
            n += 1;
        }
    }
    if let Some(&last) = bytes.last() {
        *after_cr = last == b'\r';
    }
    n
}

/// Records out of a byte stream, one at a time into a reused [`ByteRecord`].
pub struct Splitter<'a> {
    source: Box<dyn Read + 'a>,
    buf: Vec<u8>,
    /// Start of the bytes not cut yet.
    pos: usize,
    /// End of the bytes read.
    end: usize,
    eof: bool,
    started: bool,
    delimiter: u8,
    at: Position,
    core: CoreReader,
    fields: Vec<u8>,
    ends: Vec<usize>,
}

impl<'a> Splitter<'a> {
    /// Records of `source` with fields separated by `delimiter`.
    pub fn new(source: Box<dyn Read + 'a>, delimiter: u8) -> Self {
        Self::resume(Vec::new(), source, false, delimiter, Position::start())
    }

    /// A splitter going on from `at`: `leftover` holds the bytes read from `source`
    /// and not cut yet (all of them if `eof`). The start's byte-order mark is dropped
    /// only at line 1.
    pub fn resume(
        leftover: Vec<u8>,
        source: Box<dyn Read + 'a>,
        eof: bool,
        delimiter: u8,
        at: Position,
    ) -> Self {
        let mut core = csv_core::ReaderBuilder::new().delimiter(delimiter).build();
        // The mark is dropped here, at the start only: csv_core would drop one at the
        // start of the first record it is given, wherever that is.
        let _ = core.read_record(b"\n", &mut [0; 1], &mut [0; 1]);
        let end = leftover.len();
        let mut buf = leftover;
        buf.resize(end.max(CHUNK), 0);
        Splitter {
            source,
            buf,
            pos: 0,
            end,
            eof,
            started: at.line > 1,
            delimiter,
            at,
            core,
            fields: vec![0; 1024],
            ends: vec![0; 64],
        }
    }

    /// Drops a byte-order mark at the start of the input (done by the first
    /// [`next_record`](Self::next_record) if not before).
    pub fn start(&mut self) -> Result<(), SplitError> {
        if !self.started {
            self.started = true;
            self.fill_at_least(3)?;
            if self.buf[self.pos..self.end].starts_with(b"\xef\xbb\xbf") {
                self.pos += 3;
            }
        }
        Ok(())
    }

    /// The bytes read and not cut yet, the source, whether it has ended, and the
    /// position: what [`resume`](Self::resume) goes on from.
    pub fn into_parts(mut self) -> (Vec<u8>, Box<dyn Read + 'a>, bool, Position) {
        self.buf.truncate(self.end);
        self.buf.drain(..self.pos);
        (self.buf, self.source, self.eof, self.at)
    }

    /// Reads the next record into `record`; the 1-based line it starts on, or `None`
    /// at the end of the input.
    pub fn next_record(&mut self, record: &mut ByteRecord) -> Result<Option<u64>, SplitError> {
        self.start()?;
        loop {
            let rest = &self.buf[self.pos..self.end];
            let Some(i) = memchr::memchr3(b'\n', b'\r', b'"', rest) else {
                if self.eof {
                    if rest.is_empty() {
                        return Ok(None);
                    }
                    // The last line, without a line end.
                    let (start, end, line) = (self.pos, self.end, self.at.line);
                    self.pos = end;
                    self.cut_at(start, end, line, record)?;
                    return Ok(Some(line));
                }
                self.refill()?;
                continue;
            };
            if rest[i] == b'"' {
                return self.quoted(record);
            }
            let (start, end) = (self.pos, self.pos + i);
            self.pos = end + 1;
            let line = self.at.end_line(rest[i], start == end);
            if start < end {
                self.cut_at(start, end, line, record)?;
                return Ok(Some(line));
            }
        }
    }

    /// Cuts `buf[start..end]`, a line without quotes, at the separators.
    fn cut_at(
        &mut self,
        start: usize,
        end: usize,
        line: u64,
        record: &mut ByteRecord,
    ) -> Result<(), SplitError> {
        record.clear();
        let text = &self.buf[start..end];
        let mut from = 0;
        for at in memchr::memchr_iter(self.delimiter, text) {
            record.push_field(&text[from..at]);
            from = at + 1;
        }
        record.push_field(&text[from..]);
        self.at.check_width(record.len(), line)
    }

    /// A record holding a quote, through csv_core from its first byte.
    fn quoted(&mut self, record: &mut ByteRecord) -> Result<Option<u64>, SplitError> {
        let line = self.at.line;
        let (mut nout, mut nends) = (0, 0);
        loop {
            let input = &self.buf[self.pos..self.end];
            let (result, nin, out, ends) =
                self.core
                    .read_record(input, &mut self.fields[nout..], &mut self.ends[nends..]);
            self.at.line += line_ends(&input[..nin], &mut self.at.after_cr);
            self.pos += nin;
            nout += out;
            nends += ends;
            match result {
                ReadRecordResult::InputEmpty => {
                    if self.eof {
                        // Given no input, csv_core ends the record at the end of the data.
                        continue;
                    }
                    self.refill()?;
                }
                ReadRecordResult::OutputFull => {
                    let n = self.fields.len();
                    self.fields.resize(2 * n, 0);
                }
                ReadRecordResult::OutputEndsFull => {
                    let n = self.ends.len();
                    self.ends.resize(2 * n, 0);
                }
                ReadRecordResult::Record => break,
                ReadRecordResult::End => return Ok(None),
            }
        }
        record.clear();
        let mut from = 0;
        for &to in &self.ends[..nends] {
            record.push_field(&self.fields[from..to]);
            from = to;
        }
        self.at.check_width(nends, line)?;
        Ok(Some(line))
    }

    /// Keeps the bytes not cut yet and reads more after them (the buffer grows when
    /// they fill it); sets `eof` when the source has no more.
    fn refill(&mut self) -> Result<(), SplitError> {
        self.buf.copy_within(self.pos..self.end, 0);
        self.end -= self.pos;
        self.pos = 0;
        if self.end + CHUNK / 2 > self.buf.len() {
            let n = self.buf.len();
            self.buf.resize(2 * n, 0);
        }
        let room = self.buf.len();
        match super::ahead::read_more(&mut self.source, &mut self.buf, &mut self.end, room) {
            Ok(0) => self.eof = true,
            Ok(_) => {}
            Err(e) => return Err(SplitError::Io(e)),
        }
        Ok(())
    }

    /// Reads until `n` bytes are buffered or the source ends.
    fn fill_at_least(&mut self, n: usize) -> Result<(), SplitError> {
        while self.end - self.pos < n && !self.eof {
            self.refill()?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// Every record the csv crate reads from `text`, with its line, or its error.
    fn by_csv(text: &[u8]) -> Records {
        let mut r = csv::ReaderBuilder::new()
            .has_headers(false)
            .from_reader(text);
        let mut out = Vec::new();
        let mut rec = ByteRecord::new();
        loop {
            match r.read_byte_record(&mut rec) {
                Ok(true) => out.push(Ok((
                    rec.position().unwrap().line(),
                    rec.iter().map(<[u8]>::to_vec).collect(),
                ))),
                Ok(false) => break,
                Err(e) => {
                    let line = e.position().unwrap().line();
                    match e.into_kind() {
                        csv::ErrorKind::UnequalLengths {
                            expected_len, len, ..
                        } => out.push(Err((line, expected_len as usize, len as usize))),
                        k => panic!("{k:?}"),
                    }
                    break;
                }
            }
        }
        out
    }

    fn by_splitter(text: &[u8], chunk: usize) -> Records {
        // A source handing out `chunk` bytes at a time, to cut records across reads.
        struct Trickle<'t>(&'t [u8], usize);
        impl Read for Trickle<'_> {
            fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
                let n = self.1.min(buf.len()).min(self.0.len());
                buf[..n].copy_from_slice(&self.0[..n]);
                self.0 = &self.0[n..];
                Ok(n)
            }
        }
        let mut s = Splitter::new(Box::new(Trickle(text, chunk)), b',');
        let mut out = Vec::new();
        let mut rec = ByteRecord::new();
        loop {
            match s.next_record(&mut rec) {
                Ok(Some(line)) => out.push(Ok((line, rec.iter().map(<[u8]>::to_vec).collect()))),
                Ok(None) => break,
                Err(SplitError::Ragged {
                    line,
                    expected,
                    found,
                }) => {
                    out.push(Err((line, expected, found)));
                    break;
                }
                Err(SplitError::Io(e)) => panic!("{e}"),
            }
        }
        out
    }

    type Records = Vec<Result<(u64, Vec<Vec<u8>>), (u64, usize, usize)>>;

    /// The records with their lines where the csv crate's lines are right: it counts
    /// a CRLF's LF on the next record's line, a lone CR not at all, and skips blank
    /// lines without counting them.
    fn comparable(mut records: Records, text: &[u8]) -> Records {
        let blank = text.starts_with(b"\n") || text.windows(2).any(|w| w == b"\n\n");
        if text.contains(&b'\r') || blank {
            for r in &mut records {
                match r {
                    Ok((line, _)) | Err((line, _, _)) => *line = 0,
                }
            }
        }
        records
    }

    #[test]
    fn lines_are_counted_at_every_kind_of_line_end() {
        let text = b"a,b\r\n1,2\r\n\r\n3,\"x\r\ny\"\r5,6\n\r\n7,8";
        let lines: Vec<u64> = by_splitter(text, 1)
            .into_iter()
            .map(|r| r.unwrap().0)
            .collect();
        assert_eq!(lines, [1, 2, 4, 6, 8]);
    }

    #[test]
    fn the_same_records_as_the_csv_crate() {
        let cases: [&[u8]; 12] = [
            b"t,ax\n0,1.5\n0.01,2\n",
            b"t,ax\r\n0,1.5\r\n\r\n0.01,2",
            b"\xef\xbb\xbft,ax\n1,2\n",
            b"t,note\n1,\"a,b\"\n2,\"say \"\"hi\"\"\"\n3,\"two\nlines\"\n4,x\n",
            b"a,b\r1,2\r\r3,4\n\n\n5,6",
            b"a,b\n1,2\n3\n",
            b"a\n\n\n\n1\n",
            b"a,b\n,\n\" \",\n",
            b"a,b\n1,2\"x\n3,4\n",
            b"",
            b"\n\n",
            b"x,\"unclosed\n1,2\n",
        ];
        for text in cases {
            for chunk in [1, 2, 3, 7, 1 << 20] {
                assert_eq!(
                    comparable(by_splitter(text, chunk), text),
                    comparable(by_csv(text), text),
                    "{:?} read {chunk} bytes at a time",
                    String::from_utf8_lossy(text)
                );
            }
        }
    }

    #[test]
    fn random_text_splits_as_the_csv_crate_does() {
        // Bytes drawn from the ones that matter to the grammar.
        let alphabet = b"a1,,\"\r\n\n ";
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        for case in 0..3000 {
            let len = case % 60;
            let text: Vec<u8> = (0..len)
                .map(|_| alphabet[rng.random_range(0..alphabet.len())])
                .collect();
            for chunk in [1, 5, 1 << 20] {
                assert_eq!(
                    comparable(by_splitter(&text, chunk), &text),
                    comparable(by_csv(&text), &text),
                    "{:?} read {chunk} at a time",
                    String::from_utf8_lossy(&text)
                );
            }
        }
    }

    #[test]
    fn a_record_longer_than_the_buffer() {
        let long = "9".repeat(3 * CHUNK);
        let text = format!("a,b\n1,{long}\n2,3\n");
        let got = by_splitter(text.as_bytes(), 1 << 20);
        assert_eq!(got, by_csv(text.as_bytes()));
        assert_eq!(got.len(), 3);
    }
}
