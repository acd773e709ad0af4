//! What a linear model buys before running it: the Cramér–Rao bound of the fitted
//! value at each position of a block, σ²·h(t)ᵀ(HᵀH)⁻¹h(t), which the ML estimator
//! attains in the linear Gaussian model (thesis 2.5; Kay, vol. I, thm. 3.5).
//!
//! ```
//! use imukit::est::block::LinearModel;
//! use imukit::est::crlb::column_bound;
//!
//! // The mean of 5 samples (the constant model): its variance is σ²/5.
//! let b = column_bound(LinearModel::Const, &[0.0, 0.01, 0.02, 0.03, 0.04], 5, 2.0);
//! assert!((b.variance_reduction - 0.2).abs() < 1e-12);
//! ```

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::block::LinearModel;
use super::poly::Design;
use crate::document::Document;

/// The `imukit.crlb.v1` document (fields in alphabetical order, as written).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CrlbReport {
    /// The bound per column.
    pub columns: BTreeMap<String, ColumnBound>,
    /// Always `imukit.crlb.v1`.
    pub format: String,
    /// The model's name (`quad`).
    pub model: String,
    /// What the numbers are.
    pub note: String,
}

impl Document for CrlbReport {
    const FORMAT: &'static str = "imukit.crlb.v1";
}

/// Where a column's σ came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SigmaSource {
    /// Given (flags or a noise report).
    #[default]
    Given,
    /// Estimated from the data's second differences, Var(x″) = 6σ².
    Data,
}

/// The bound of one column over the first block's times.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ColumnBound {
    /// Covariance of the coefficients in physical units (value, per s, per s², …).
    pub coefficient_covariance: Vec<Vec<f64>>,
    /// What each coefficient is.
    pub coefficient_names: Vec<String>,
    /// Degree fitted.
    pub degree: usize,
    /// Samples in the block.
    pub n: usize,
    /// Measurement σ per sample, units.
    pub sigma: f64,
    /// Where σ came from.
    #[serde(default)]
    pub sigma_from: SigmaSource,
    /// The block's sample times, s.
    pub times: Vec<f64>,
    /// σ of the fitted value at each time, units.
    pub value_sd: Vec<f64>,
    /// Variance of the fitted value at each time, units².
    pub value_variance: Vec<f64>,
    /// Mean variance of the fitted value over σ².
    pub variance_reduction: f64,
}

const COEFFICIENT_NAMES: [&str; 6] = [
    "value at block start",
    "per s",
    "per s^2",
    "per s^3",
    "per s^4",
    "per s^5",
];

/// The bound for a column of block size `n` and σ `sigma` over the block at `times`
/// (only the first n are used; the point estimator's block is one sample).
pub fn column_bound(model: LinearModel, times: &[f64], n: usize, sigma: f64) -> ColumnBound {
    let n = if model == LinearModel::Point {
        1
    } else {
        n.min(times.len())
    };
    let d = Design::new(&times[..n], model.degree());
    let var: Vec<f64> = times[..n]
        .iter()
        .map(|&t| d.value_variance(t, sigma))
        .collect();
    let cov = d.coefficient_covariance(sigma);
    let mean_var = var.iter().sum::<f64>() / var.len() as f64;
    ColumnBound {
        coefficient_covariance: (0..cov.nrows())
            .map(|i| (0..cov.ncols()).map(|j| cov[(i, j)]).collect())
            .collect(),
        coefficient_names: COEFFICIENT_NAMES
            .iter()
            .take(d.degree() + 1)
            .map(|s| s.to_string())
            .collect(),
        degree: d.degree(),
        n,
        sigma,
        sigma_from: SigmaSource::Given,
        times: times[..n].to_vec(),
        value_sd: var.iter().map(|v| v.sqrt()).collect(),
        value_variance: var,
        variance_reduction: mean_var / (sigma * sigma),
    }
}

impl CrlbReport {
    /// The report of `model` (named `name`) from its columns' bounds.
    pub fn new(name: &str, columns: BTreeMap<String, ColumnBound>) -> CrlbReport {
        CrlbReport {
            columns,
            format: <CrlbReport as Document>::FORMAT.to_string(),
            model: name.to_string(),
            note: "CRLB of the fitted value at each position of a block: sigma^2 h(t)^T (H^T H)^-1 h(t); the ML estimator attains it in the linear Gaussian model".to_string(),
        }
    }
}
