//! The initial rest as the tools find it: rows read until the library's finder has
//! decided, and the one line that says which rest was used.

use csv::ByteRecord;

use crate::error::{Error, Result};
use crate::nav::finder::{FinderConfig, Found, RestFinder};
use crate::nav::rest::Rest;
use crate::sensor::Sample;
use crate::table::TableReader;

/// The rows read while looking for the rest, and the rest found.
pub struct Head<T> {
    /// Every row read so far: the record and what the tool parsed from it.
    pub rows: Vec<(ByteRecord, T)>,
    /// The samples of those rows.
    pub samples: Vec<Sample>,
    /// The rest.
    pub found: Found,
}

impl<T> Head<T> {
    /// The rest's statistics (there are at least two samples).
    pub fn rest(&self) -> &Rest {
        self.found.rest.as_ref().expect("checked by read_head")
    }
}

/// The finder's configuration for `--init-rest` (`None`: found in the data).
pub fn config(init_rest: Option<f64>, g: f64) -> FinderConfig {
    FinderConfig {
        forced: init_rest,
        g,
        ..FinderConfig::default()
    }
}

/// Reads rows of `r` until the initial rest is decided; `read` parses each row into its
/// sample and whatever else the tool keeps. Fewer than `min_rows` rows (at least one)
/// is an error.
pub fn read_head<T>(
    r: &mut TableReader,
    config: FinderConfig,
    min_rows: usize,
    mut read: impl FnMut(&TableReader) -> Result<(Sample, T)>,
) -> Result<Head<T>> {
    let mut finder = RestFinder::new(config);
    let mut rows = Vec::new();
    while r.read()? {
        let (s, extra) = read(r)?;
        rows.push((r.record().clone(), extra));
        if finder.push(s) {
            break;
        }
    }
    if rows.len() < min_rows.max(1) {
        return Err(Error::input(format!(
            "{} rows are too few: an initial rest needs at least {}",
            rows.len(),
            min_rows.max(1)
        )));
    }
    let found = finder.finish();
    Ok(Head {
        samples: finder.samples().to_vec(),
        rows,
        found,
    })
}

/// Says on stderr which rest `tool` uses, and what is wrong with it.
pub fn report(tool: &str, found: &Found) {
    let Some(r) = &found.rest else { return };
    let b = r.gyro_bias();
    super::note(
        tool,
        &format!(
            "initial rest {:.3}–{:.3} s ({} samples): σa {:.3e} m/s², σg {:.3e} rad/s, \
             gyro bias {:.2e},{:.2e},{:.2e} rad/s",
            r.start,
            r.end,
            r.samples,
            r.sd_a(),
            r.sd_g(),
            b.x,
            b.y,
            b.z
        ),
    );
    if let Some(w) = &found.warning {
        super::warn(tool, &w.to_string());
    }
}
