//! A table at a glance: per column, its unit and the range and mean of its numbers.

use crate::error::Result;

use super::TableReader;

/// One column's summary.
#[derive(Debug, Clone, PartialEq)]
pub struct ColumnSummary {
    /// Its name.
    pub name: String,
    /// Its unit, when the name is a canonical one.
    pub unit: Option<&'static str>,
    /// Smallest number.
    pub min: f64,
    /// Mean of the numbers.
    pub mean: f64,
    /// Largest number.
    pub max: f64,
    /// Fields that were numbers (0: a text column).
    pub numbers: usize,
}

/// Reads `r` to its end and summarises each column; returns the summaries and the rows.
///
/// ```
/// use imukit::table::{ReadOptions, TableReader};
/// use imukit::table::summary::summarize;
/// let mut r = TableReader::new("t,ax,note\n0,1,a\n1,3,b\n".as_bytes(), &ReadOptions::default()).unwrap();
/// let (cols, rows) = summarize(&mut r).unwrap();
/// assert_eq!(rows, 2);
/// assert_eq!((cols[1].min, cols[1].mean, cols[1].max), (1.0, 2.0, 3.0));
/// assert_eq!(cols[1].unit, Some("m/s²"));
/// assert_eq!(cols[2].numbers, 0);
/// ```
pub fn summarize(r: &mut TableReader) -> Result<(Vec<ColumnSummary>, u64)> {
    let mut cols: Vec<ColumnSummary> = r
        .headers()
        .iter()
        .map(|name| ColumnSummary {
            name: name.clone(),
            unit: crate::schema::unit_of(name),
            min: f64::INFINITY,
            mean: 0.0,
            max: f64::NEG_INFINITY,
            numbers: 0,
        })
        .collect();
    while r.read()? {
        for (i, c) in cols.iter_mut().enumerate() {
            if let Ok(v) = r.f64(i) {
                c.min = c.min.min(v);
                c.max = c.max.max(v);
                c.mean += v;
                c.numbers += 1;
            }
        }
    }
    for c in &mut cols {
        if c.numbers > 0 {
            c.mean /= c.numbers as f64;
        }
    }
    Ok((cols, r.rows()))
}
