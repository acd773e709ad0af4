//! CSV inputs into the canonical table: which output column comes from which input
//! column (a foreign layout, a user's map, or the canonical names themselves), unit
//! scales, a second file joined on time, time relative to the first sample, and the
//! timing bookkeeping with duplicated stamps kept or dropped.
//!
//! ```
//! use imukit::capture::table::{Mapping, MappingSpec, Converter, RowOutcome};
//! use imukit::table::{ReadOptions, TableReader};
//!
//! let csv = "Time,AccX\n10.0,1\n10.5,-1\n";
//! let mut main = TableReader::new(csv.as_bytes(), &ReadOptions::default()).unwrap();
//! let spec = MappingSpec {
//!     map: Some(vec![("t".into(), "Time".into()), ("ax".into(), "AccX".into())]),
//!     scales: vec![("ax".into(), 9.80665)],
//!     ..MappingSpec::default()
//! };
//! let mapping = Mapping::new(&spec, &main, None).unwrap();
//! let mut conv = Converter::new(mapping);
//! let mut rows = Vec::new();
//! while main.read().unwrap() {
//!     if let RowOutcome::Row(_) = conv.convert(&main, None).unwrap() {
//!         rows.push(conv.values().to_vec());
//!     }
//! }
//! assert_eq!(rows, [[0.0, 9.80665], [0.5, -9.80665]]);
//! ```

use super::columns::{self, CANONICAL_ORDER, Layout, Mapped};
use super::timebase::RelativeTime;
use super::timing::{Step, Timing};
use crate::error::{NameList, Result};
use crate::schema;
use crate::table::{TableReader, parse_f64};

/// Why a CSV cannot be captured as asked.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// A scale for a column that is not written.
    #[error("a scale is given for {0:?}, which is not an output column")]
    UnknownScaleColumn(String),
    /// None of `t, ax … gz` and no mapping.
    #[error("the input has none of the canonical columns (t, ax … gz); it has {}", NameList(.0))]
    NoCanonicalColumns(Vec<String>),
    /// The joined file ends before the main input.
    #[error("line {0}: the joined file has no row for this line")]
    JoinEnded(u64),
    /// The joined file's time differs from the main input's.
    #[error(
        "line {line}, column \"t\": {value:?} does not match the joined file's time {other} at its line {other_line}"
    )]
    JoinTimeMismatch {
        /// Line of the main input.
        line: u64,
        /// Its time as written.
        value: String,
        /// The joined file's time, s.
        other: f64,
        /// The joined file's line.
        other_line: u64,
    },
    /// A join without a time column in the main input.
    #[error("a joined file is matched on time: the main input needs a t column")]
    JoinNeedsTime,
}

impl Error {
    /// 2 for options that cannot work, 1 for data that does not fit.
    pub fn exit_code(&self) -> u8 {
        match self {
            Error::UnknownScaleColumn(_) | Error::JoinNeedsTime => 2,
            _ => 1,
        }
    }
}

/// What the user asked for.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MappingSpec {
    /// A named foreign layout (`None`: recognised from the header, if it is one).
    pub layout: Option<Layout>,
    /// Output columns from input columns, `(out, in)`; only these are written.
    pub map: Option<Vec<(String, String)>>,
    /// Factors to SI per output column.
    pub scales: Vec<(String, f64)>,
    /// Keep counts: sensor columns renamed `_raw`, unscaled.
    pub raw: bool,
    /// The input had no header and its columns were named by the user.
    pub named_columns: bool,
    /// Gravity for layouts in g, m/s².
    pub g: f64,
}

/// Where an output column's values come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// Column of the main input.
    Main(usize),
    /// Column of the joined file.
    Join(usize),
}

/// One output column.
#[derive(Debug, Clone, PartialEq)]
pub struct OutColumn {
    /// Its name.
    pub name: String,
    /// Where it comes from.
    pub source: Source,
    /// Factor applied (numeric columns).
    pub scale: f64,
    /// Parsed and re-written as a number (else passed through as text).
    pub numeric: bool,
}

/// The output columns of a capture, located in the inputs.
#[derive(Debug, Clone, PartialEq)]
pub struct Mapping {
    /// The columns, in output order.
    pub columns: Vec<OutColumn>,
    /// Index of `t` among them.
    pub t: Option<usize>,
    /// The joined file's `t` column.
    pub join_t: Option<usize>,
    /// A foreign layout: times become relative to the first sample.
    pub foreign: bool,
}

impl Mapping {
    /// The mapping of `spec` over the main input and the optional joined file.
    pub fn new(
        spec: &MappingSpec,
        main: &TableReader,
        join: Option<&TableReader>,
    ) -> Result<Mapping> {
        let mapped = mapped_columns(spec, main)?;
        let foreign = mapped.is_some() || spec.named_columns;
        let mut wanted: Vec<Mapped> = match mapped {
            Some(m) => m,
            None => main
                .headers()
                .iter()
                .map(|h| Mapped {
                    name: h.clone(),
                    source: h.clone(),
                    scale: 1.0,
                })
                .collect(),
        };
        if let Some(j) = join {
            for h in j.headers() {
                if h != schema::T && !wanted.iter().any(|w| &w.name == h) {
                    wanted.push(Mapped {
                        name: h.clone(),
                        source: h.clone(),
                        scale: 1.0,
                    });
                }
            }
        }
        for (name, factor) in &spec.scales {
            let col = wanted
                .iter_mut()
                .find(|w| &w.name == name)
                .ok_or_else(|| Error::UnknownScaleColumn(name.clone()))?;
            col.scale = *factor;
        }
        let wanted = if foreign || spec.raw || join.is_some() {
            columns::canonical_order(wanted, spec.raw)
        } else {
            wanted
        };
        let mut cols = Vec::with_capacity(wanted.len());
        for w in wanted {
            let source = match main.column(&w.source) {
                Some(i) => Source::Main(i),
                None => match join.and_then(|j| j.column(&w.source)) {
                    Some(i) => Source::Join(i),
                    None => {
                        main.require(&[w.source.as_str()])?;
                        unreachable!("require fails for a missing column")
                    }
                },
            };
            let numeric =
                foreign || CANONICAL_ORDER.contains(&w.name.trim_end_matches(schema::RAW_SUFFIX));
            cols.push(OutColumn {
                name: w.name,
                source,
                scale: w.scale,
                numeric,
            });
        }
        let t = cols.iter().position(|c| c.name == schema::T);
        let join_t = match join {
            Some(j) => Some(j.require(&[schema::T])?[0]),
            None => None,
        };
        if join.is_some() && t.is_none() {
            return Err(Error::JoinNeedsTime.into());
        }
        Ok(Mapping {
            columns: cols,
            t,
            join_t,
            foreign,
        })
    }

    /// The output header.
    pub fn names(&self) -> Vec<&str> {
        self.columns.iter().map(|c| c.name.as_str()).collect()
    }
}

/// The mapped columns for a foreign layout or a user's map; `None`: pass everything.
fn mapped_columns(spec: &MappingSpec, reader: &TableReader) -> Result<Option<Vec<Mapped>>> {
    if let Some(map) = &spec.map {
        return Ok(Some(
            map.iter()
                .map(|(name, source)| Mapped {
                    name: name.clone(),
                    source: source.clone(),
                    scale: 1.0,
                })
                .collect(),
        ));
    }
    if let Some(layout) = spec.layout.or_else(|| Layout::detect(reader.headers())) {
        let all = layout.columns(spec.g);
        // The magnetometer is optional; everything else must be there.
        let required: Vec<&str> = all
            .iter()
            .filter(|m| !m.name.starts_with('m'))
            .map(|m| m.source.as_str())
            .collect();
        reader.require(&required)?;
        return Ok(Some(
            all.into_iter()
                .filter(|m| reader.column(&m.source).is_some())
                .collect(),
        ));
    }
    if spec.named_columns {
        return Ok(None);
    }
    if reader.column(schema::T).is_none()
        && !schema::IMU6.iter().any(|c| reader.column(c).is_some())
    {
        return Err(Error::NoCanonicalColumns(reader.headers().to_vec()).into());
    }
    Ok(None)
}

/// What became of one input row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RowOutcome {
    /// A row to write, with what its time step was.
    Row(Step),
    /// A duplicated stamp dropped.
    Dropped,
}

/// Converts rows one at a time: values scaled, times relative, the join checked.
pub struct Converter {
    mapping: Mapping,
    clock: RelativeTime,
    timing: Timing,
    values: Vec<f64>,
    /// When every column is a number of the main input taken as it is written
    /// (no join, no relative time): their input columns and scales (none when
    /// every scale is 1), so that a row converts in one pass.
    plain: Option<(Vec<usize>, Vec<f64>)>,
    dedup: bool,
    dropped: u64,
}

impl Converter {
    /// A converter for `mapping` that keeps duplicated stamps.
    pub fn new(mapping: Mapping) -> Converter {
        let sources: Option<Vec<usize>> = mapping
            .columns
            .iter()
            .enumerate()
            .map(|(k, c)| match c.source {
                Source::Main(i) if c.numeric && !(mapping.foreign && Some(k) == mapping.t) => {
                    Some(i)
                }
                _ => None,
            })
            .collect();
        let plain = sources.map(|idx| {
            let scales: Vec<f64> = mapping.columns.iter().map(|c| c.scale).collect();
            // Multiplying by 1 changes nothing, so unit scales are left out.
            let scaled = scales.iter().any(|&s| s != 1.0);
            (idx, if scaled { scales } else { Vec::new() })
        });
        Converter {
            values: vec![0.0; mapping.columns.len()],
            plain,
            mapping,
            clock: RelativeTime::default(),
            timing: Timing::default(),
            dedup: false,
            dropped: 0,
        }
    }

    /// Drops samples whose time equals the previous one instead.
    pub fn dedup(mut self, on: bool) -> Converter {
        self.dedup = on;
        self
    }

    /// The mapping.
    pub fn mapping(&self) -> &Mapping {
        &self.mapping
    }

    /// The timing so far.
    pub fn timing(&mut self) -> &mut Timing {
        &mut self.timing
    }

    /// Duplicated stamps dropped.
    pub fn dropped(&self) -> u64 {
        self.dropped
    }

    /// The input columns of the output columns when every value is written as the
    /// main input has it: all numbers of the main input, unscaled, no relative time,
    /// no join (so each can be copied as its text when that is the writer's own).
    pub fn unchanged(&self) -> Option<&[usize]> {
        match &self.plain {
            Some((idx, scales)) if scales.is_empty() => Some(idx),
            _ => None,
        }
    }

    /// The numeric values of the last row converted, in output order (text columns 0).
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// Converts the current row of `main` (and reads the matching row of `join`).
    pub fn convert(
        &mut self,
        main: &TableReader,
        mut join: Option<&mut TableReader>,
    ) -> Result<RowOutcome> {
        if let (Some(j), Some(jt), Some(tc)) =
            (join.as_deref_mut(), self.mapping.join_t, self.mapping.t)
        {
            if !j.read()? {
                return Err(Error::JoinEnded(main.line()).into());
            }
            let Source::Main(mt) = self.mapping.columns[tc].source else {
                unreachable!("t comes from the main input")
            };
            let (a, b) = (parse_f64(main.field(mt)), parse_f64(j.field(jt)));
            if let (Some(a), Some(b)) = (a, b)
                && (a - b).abs() > 1e-9 * a.abs().max(1.0)
            {
                return Err(Error::JoinTimeMismatch {
                    line: main.line(),
                    value: String::from_utf8_lossy(main.field(mt)).into_owned(),
                    other: b,
                    other_line: j.line(),
                }
                .into());
            }
        }
        if let Some((idx, scales)) = &self.plain {
            main.f64s(idx, &mut self.values)?;
            for (v, s) in self.values.iter_mut().zip(scales) {
                *v *= s;
            }
            return self.timed();
        }
        let join = join.as_deref();
        for (k, c) in self.mapping.columns.iter().enumerate() {
            let (reader, idx) = match c.source {
                Source::Main(i) => (main, i),
                Source::Join(i) => (join.expect("join source"), i),
            };
            if Some(k) == self.mapping.t && self.mapping.foreign {
                self.values[k] = self
                    .clock
                    .convert(reader.field(idx), c.scale)
                    .ok_or_else(|| reader.field_error(idx, "is not a time stamp"))?;
            } else if c.numeric {
                self.values[k] = reader.f64(idx)? * c.scale;
            }
        }
        self.timed()
    }

    /// The row's outcome once its values are in: its time step, or dropped as a
    /// duplicate.
    fn timed(&mut self) -> Result<RowOutcome> {
        let Some(tc) = self.mapping.t else {
            return Ok(RowOutcome::Row(Step::Regular));
        };
        match self.timing.push(self.values[tc]) {
            Step::Duplicate if self.dedup => {
                self.timing.unpush();
                self.dropped += 1;
                Ok(RowOutcome::Dropped)
            }
            step => Ok(RowOutcome::Row(step)),
        }
    }

    /// The raw text of output column `k` of the current rows.
    pub fn field<'r>(
        &self,
        k: usize,
        main: &'r TableReader,
        join: Option<&'r TableReader>,
    ) -> &'r [u8] {
        match self.mapping.columns[k].source {
            Source::Main(i) => main.field(i),
            Source::Join(i) => join.expect("join source").field(i),
        }
    }
}
