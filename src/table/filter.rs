//! The per-row filter every transforming tool is: some columns rewritten, every other
//! column passed through unchanged and in place.

use std::io::Write;

use super::{TableReader, TableWriter};
use crate::error::Result;

/// Streams `reader` to `writer`: the columns at `owned` are parsed into a buffer that
/// `f` rewrites in place (in the order of `owned`), every other column is copied as
/// text; `renames` renames output columns by input index.
pub fn map_rows<W: Write>(
    reader: &mut TableReader,
    writer: &mut TableWriter<W>,
    owned: &[usize],
    renames: &[(usize, String)],
    mut f: impl FnMut(&mut [f64]) -> Result<()>,
) -> Result<()> {
    let mut header: Vec<String> = reader.headers().to_vec();
    for (i, name) in renames {
        header[*i] = name.clone();
    }
    writer.header(&header)?;
    let mut slot = vec![None; header.len()];
    for (k, &i) in owned.iter().enumerate() {
        slot[i] = Some(k);
    }
    let mut values = vec![0.0; owned.len()];
    while reader.read()? {
        for (k, &i) in owned.iter().enumerate() {
            values[k] = reader.f64(i)?;
        }
        f(&mut values)?;
        for (i, s) in slot.iter().enumerate() {
            match s {
                Some(k) => writer.f64(values[*k]),
                None => writer.text(reader.field(i)),
            }
        }
        writer.end_row()?;
    }
    Ok(())
}
