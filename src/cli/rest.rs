//! The initial rest as the tools find it: rows read until the library's finder has
//! decided, and the one line that says which rest was used.

use csv::ByteRecord;

use crate::error::{Error, Result};
use crate::nav::finder::{FinderConfig, Found, RestFinder, RestWarning};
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
    check_units(finder.samples())?;
    Ok(Head {
        samples: finder.samples().to_vec(),
        rows,
        found,
    })
}

/// An input error when the first seconds `samples` are not in the canonical units (t
/// in ms, specific force in g, rates in °/s: `sensor::units`).
pub fn check_units(samples: &[Sample]) -> Result<()> {
    match crate::sensor::units::problem(samples) {
        Some(p) => Err(Error::input(p.to_string())),
        None => Ok(()),
    }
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
    // Only a rest found still says what the gyro's noise is.
    let still = matches!(found.warning, None | Some(RestWarning::StartsLate { .. }));
    if let Some(d) = r
        .rate()
        .filter(|_| still)
        .and_then(|rate| crate::sensor::units::suspect_gyro_density(r.sd_g(), rate))
    {
        super::warn(
            tool,
            &format!(
                "the gyro's noise at rest, {d:.2} °/s/√Hz, is 30× or more a MEMS gyro's \
                 (~0.01): are the rates in °/s, not rad/s? \
                 (imu-capture --scale gx=deg/s,gy=deg/s,gz=deg/s converts)"
            ),
        );
    }
}
