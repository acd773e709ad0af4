//! A table's records kept in memory compactly, for tools that must read a whole record
//! before they write it (imu-integrate's smoother): every record's bytes back to back,
//! about the size of the CSV text itself, instead of the text kept and parsed twice or
//! a `ByteRecord` (three allocations) per row. A record whose fields need no quotes
//! is kept as the writer writes it (its fields with a comma between), so that it goes
//! back out in one copy ([`Records::text`]); any other as its fields and where each
//! ends.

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
}

#[derive(Debug, Clone, Default)]
struct Chunk {
    bytes: Vec<u8>,
    /// Per field of a record kept as fields, its end relative to its record's first
    /// byte.
    ends: Vec<u32>,
    /// Per record, its first byte and its first entry in `ends`; one more at the end.
    starts: Vec<(usize, usize)>,
    /// Per record, true when its bytes are its text (fields with commas between, none
    /// needing quotes) and it has no entries in `ends`.
    joined: Vec<bool>,
}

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
            joined: Vec::with_capacity(CHUNK),
        }
    }

    fn len(&self) -> usize {
        self.joined.len()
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
        c.joined.push(false);
    }

    /// Appends a record given as its text: its fields with a comma between, none
    /// holding a comma, quote or line end (a
    /// [`TableReader::row_text`](super::TableReader::row_text)).
    pub fn push_text(&mut self, text: &[u8]) {
        let c = self.open_chunk();
        c.bytes.extend_from_slice(text);
        c.starts.push((c.bytes.len(), c.ends.len()));
        c.joined.push(true);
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
        c.joined[i].then(|| c.bytes_of(i))
    }

    /// The fields of record `i`.
    pub fn fields(&self, i: usize) -> impl Iterator<Item = &[u8]> {
        let c = &self.chunks[i / CHUNK];
        let i = i % CHUNK;
        let row = c.bytes_of(i);
        let joined = c.joined[i].then(|| row.split(|&b| b == b','));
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

#[cfg(test)]
mod tests {
    use super::*;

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
        let texts: [&[u8]; 4] = [b"0.0,1.5,", b"x", b"", b"-2,a b,3e5"];
        let mut store = Records::new();
        // Text and fields mixed, over more than one chunk.
        for i in 0..CHUNK + 9 {
            let text = texts[i % texts.len()];
            if i % 3 == 0 {
                store.push_fields(text.split(|&b| b == b','));
            } else {
                store.push_text(text);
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
}
