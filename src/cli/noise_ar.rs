//! `imu-noise ar`: an AR(p) model per column (noise::ar), as JSON (`imukit.ar.v1`) or
//! the order criterion's curve as CSV.

use std::collections::BTreeMap;
use std::io::Write;

use serde::Serialize;

use crate::error::{Error, Result};
use crate::noise::ar::{self, ArFit, Criterion, Method};
use crate::table::TableWriter;
use crate::table::columns::Series;

/// The document.
#[derive(Debug, Serialize)]
struct ArReport<'a> {
    format: &'static str,
    method: Method,
    criterion: Criterion,
    max_order: usize,
    samples: usize,
    columns: BTreeMap<&'a str, ArFit>,
}

/// Fits every column of `s`; `curve` writes the criterion per order instead.
pub(super) fn ar_mode(
    s: &Series,
    method: Method,
    criterion: Criterion,
    max_order: usize,
    order: Option<usize>,
    curve: bool,
    output: &mut dyn Write,
) -> Result<()> {
    let n = s.t.len();
    let mut columns = BTreeMap::new();
    for (name, x) in s.names.iter().zip(&s.data) {
        let f = ar::fit(x, max_order, method, criterion, order).ok_or_else(|| {
            Error::input(format!(
                "column {name}: {n} samples without variance, or too few for order {}: \
                 an AR fit needs at least order + 2 samples of a varying signal",
                order.unwrap_or(max_order)
            ))
        })?;
        columns.insert(name.as_str(), f);
    }
    if curve {
        let mut w = TableWriter::new(output, None);
        let mut header = vec!["order".to_string()];
        let prefix = clap::ValueEnum::to_possible_value(&criterion)
            .map_or_else(String::new, |v| v.get_name().to_string());
        header.extend(columns.keys().map(|k| format!("{prefix}_{k}")));
        w.header(&header)?;
        let len = columns
            .values()
            .map(|f| f.criterion.len())
            .max()
            .unwrap_or(0);
        for p in 0..len {
            w.text(p.to_string().as_bytes());
            for f in columns.values() {
                w.f64(f.criterion.get(p).copied().unwrap_or(f64::NAN));
            }
            w.end_row()?;
        }
        return w.flush();
    }
    let doc = ArReport {
        format: "imukit.ar.v1",
        method,
        criterion,
        max_order: order.unwrap_or(max_order),
        samples: n,
        columns,
    };
    crate::document::write(&doc, output)
}
