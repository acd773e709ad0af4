//! `imu-noise ar`: an AR(p) model per column (noise::ar), or by exact maximum likelihood
//! an ARMA(p, q) or an AR(p) in white noise (est::arma), as JSON (`imukit.ar.v1`) or the
//! order criterion's curve as CSV.

use std::collections::BTreeMap;
use std::io::Write;

use serde::Serialize;

use crate::error::{Error, Result};
use crate::est::arma::{self, ArmaFit, Noise};
use crate::noise::ar::{self, Criterion, Method};
use crate::table::TableWriter;
use crate::table::columns::Series;

/// The document.
#[derive(Debug, Serialize)]
struct ArReport<'a, C> {
    format: &'static str,
    method: &'static str,
    criterion: Criterion,
    max_order: usize,
    samples: usize,
    columns: BTreeMap<&'a str, C>,
}

/// What `ar_mode` fits.
#[derive(Debug, Clone, Copy)]
pub(super) struct Fit {
    pub method: Method,
    pub criterion: Criterion,
    pub max_order: usize,
    pub order: Option<usize>,
    /// ARMA(p, q) by exact likelihood.
    pub arma: Option<(usize, usize)>,
    /// AR(p) plus white measurement noise, by exact likelihood.
    pub white: bool,
}

/// One column's maximum-likelihood model: the fields of [`ar::ArFit`] and the MA part,
/// the measurement noise and the likelihood.
#[derive(Debug, Serialize)]
struct MlColumn {
    order: usize,
    coefficients: Vec<f64>,
    standard_errors: Vec<f64>,
    innovation_sd: f64,
    mean: f64,
    roots: Vec<(f64, f64)>,
    stable: bool,
    ma_order: usize,
    ma_coefficients: Vec<f64>,
    ma_standard_errors: Vec<f64>,
    ma_roots: Vec<(f64, f64)>,
    invertible: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    measurement_sd: Option<f64>,
    neg2_log_likelihood: f64,
    /// The criterion for the AR orders tried (0 …), or the one fitted.
    criterion: Vec<f64>,
}

impl MlColumn {
    fn new(f: &ArmaFit, criterion: Vec<f64>) -> MlColumn {
        let m = &f.model;
        let roots = ar::roots(&m.ar);
        let neg_ma: Vec<f64> = m.ma.iter().map(|t| -t).collect();
        let ma_roots = ar::roots(&neg_ma);
        let inside = |r: &[(f64, f64)]| r.iter().all(|(re, im)| re.hypot(*im) < 1.0);
        MlColumn {
            order: m.ar.len(),
            coefficients: m.ar.clone(),
            standard_errors: f.ar_se.clone(),
            innovation_sd: m.innovation_var.sqrt(),
            mean: m.mean,
            stable: inside(&roots),
            roots,
            ma_order: m.ma.len(),
            ma_coefficients: m.ma.clone(),
            ma_standard_errors: f.ma_se.clone(),
            invertible: inside(&ma_roots),
            ma_roots,
            measurement_sd: (f.noise == Noise::Free).then(|| m.measurement_var.sqrt()),
            neg2_log_likelihood: f.neg2_log_likelihood,
            criterion,
        }
    }
}

/// The criterion's name as the options spell it.
fn criterion_name(c: Criterion) -> String {
    clap::ValueEnum::to_possible_value(&c).map_or_else(String::new, |v| v.get_name().to_string())
}

/// Fits every column of `s`; `curve` writes the criterion per order instead.
pub(super) fn ar_mode(s: &Series, fit: Fit, curve: bool, output: &mut dyn Write) -> Result<()> {
    if fit.arma.is_some() || fit.white {
        return ml_mode(s, fit, curve, output);
    }
    let n = s.t.len();
    let mut columns = BTreeMap::new();
    for (name, x) in s.names.iter().zip(&s.data) {
        let f =
            ar::fit(x, fit.max_order, fit.method, fit.criterion, fit.order).ok_or_else(|| {
                Error::input(format!(
                    "column {name}: {n} samples without variance, or too few for order {}: \
                 an AR fit needs at least order + 2 samples of a varying signal",
                    fit.order.unwrap_or(fit.max_order)
                ))
            })?;
        columns.insert(name.as_str(), f);
    }
    if curve {
        let curves: BTreeMap<&str, &[f64]> = columns
            .iter()
            .map(|(k, f)| (*k, f.criterion.as_slice()))
            .collect();
        return write_curve(fit.criterion, &curves, output);
    }
    let method = match fit.method {
        Method::Burg => "burg",
        Method::YuleWalker => "yule-walker",
    };
    let doc = ArReport {
        format: "imukit.ar.v1",
        method,
        criterion: fit.criterion,
        max_order: fit.order.unwrap_or(fit.max_order),
        samples: n,
        columns,
    };
    crate::document::write(&doc, output)
}

/// order,<criterion>_<col> for each column's curve.
fn write_curve(
    criterion: Criterion,
    curves: &BTreeMap<&str, &[f64]>,
    output: &mut dyn Write,
) -> Result<()> {
    let mut w = TableWriter::new(output, None);
    let prefix = criterion_name(criterion);
    let mut header = vec!["order".to_string()];
    header.extend(curves.keys().map(|k| format!("{prefix}_{k}")));
    w.header(&header)?;
    let len = curves.values().map(|c| c.len()).max().unwrap_or(0);
    for p in 0..len {
        w.text(p.to_string().as_bytes());
        for c in curves.values() {
            // Empty past a column's last order, or where the criterion is infinite
            // (AICc with too few samples).
            match c.get(p).filter(|v| v.is_finite()) {
                Some(v) => w.f64(*v),
                None => w.text(b""),
            }
        }
        w.end_row()?;
    }
    w.flush()
}

/// The exact-likelihood fits: ARMA(p, q) as given, or AR(p) in white noise with p
/// chosen by the criterion (or given).
fn ml_mode(s: &Series, fit: Fit, curve: bool, output: &mut dyn Write) -> Result<()> {
    let n = s.t.len();
    let noise = if fit.white { Noise::Free } else { Noise::None };
    let bar = super::progress::bar(s.data.len() as u64, super::noise::NAME);
    let mut columns = BTreeMap::new();
    let mut curves = BTreeMap::new();
    for (name, x) in s.names.iter().zip(&s.data) {
        let (p, q) = fit.arma.unwrap_or((fit.order.unwrap_or(0), 0));
        let order = fit.arma.map(|a| a.0).or(fit.order);
        let (best, curve_values) =
            arma::select(x, order, fit.max_order, q, noise, fit.criterion, true).ok_or_else(
                || {
                    Error::input(format!(
                        "column {name}: {n} samples without variance or with a value that is \
                         not finite, or too few for ARMA({p},{q}): the fit needs 2(p + q) + 10 \
                         samples"
                    ))
                },
            )?;
        columns.insert(name.as_str(), MlColumn::new(&best, curve_values.clone()));
        curves.insert(name.as_str(), curve_values);
        bar.inc(1);
    }
    bar.finish_and_clear();
    if curve {
        let curves: BTreeMap<&str, &[f64]> =
            curves.iter().map(|(k, c)| (*k, c.as_slice())).collect();
        return write_curve(fit.criterion, &curves, output);
    }
    let doc = ArReport {
        format: "imukit.ar.v1",
        method: if fit.white {
            "exact-ml-white"
        } else {
            "exact-ml"
        },
        criterion: fit.criterion,
        max_order: fit.arma.map_or(fit.order.unwrap_or(fit.max_order), |a| a.0),
        samples: n,
        columns,
    };
    crate::document::write(&doc, output)
}
