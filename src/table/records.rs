//! A table's records kept in memory compactly, for tools that must read a whole record
//! before they write it (imu-integrate's smoother): every field's bytes back to back
//! and where each field ends, about the size of the CSV text itself, instead of the
//! text kept and parsed twice or a `ByteRecord` (three allocations) per row.

use csv::ByteRecord;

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
    /// Per field, its end relative to its record's first byte.
    ends: Vec<u32>,
    /// Per record, its first byte and its first entry in `ends`; one more at the end.
    starts: Vec<(usize, usize)>,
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
        }
    }

    fn len(&self) -> usize {
        self.starts.len() - 1
    }
}

impl Records {
    /// No records.
    pub fn new() -> Records {
        Records::default()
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
        if self.chunks.last().is_none_or(|c| c.len() == CHUNK) {
            let next = Chunk::sized_like(self.chunks.last());
            self.chunks.push(next);
        }
        let Some(c) = self.chunks.last_mut() else {
            unreachable!("a chunk was just made")
        };
        let start = c.bytes.len();
        for field in fields {
            append_short(&mut c.bytes, field);
            c.ends
                .push(u32::try_from(c.bytes.len() - start).expect("a record under 4 GiB"));
        }
        c.starts.push((c.bytes.len(), c.ends.len()));
    }

    /// Number of records.
    pub fn len(&self) -> usize {
        self.chunks.iter().map(Chunk::len).sum()
    }

    /// True without records.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The fields of record `i` (0-based), in order.
    pub fn fields(&self, i: usize) -> impl Iterator<Item = &[u8]> {
        let c = &self.chunks[i / CHUNK];
        let i = i % CHUNK;
        let (start, first) = c.starts[i];
        let (_, last) = c.starts[i + 1];
        let row = &c.bytes[start..];
        let mut from = 0;
        c.ends[first..last].iter().map(move |&end| {
            let field = &row[from..end as usize];
            from = end as usize;
            field
        })
    }
}

/// Spent records kept for reuse, for tools that hold rows while a filter decides
/// them (imu-detect's labeller, imu-est's estimators): a copy into a spent record
/// reuses its buffers, where `ByteRecord::clone` allocates three times a row.
#[derive(Debug, Default)]
pub struct RecordPool {
    spent: Vec<ByteRecord>,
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
        }
    }
}
