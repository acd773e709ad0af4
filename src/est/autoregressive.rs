//! The Kalman filter and smoother with an AR(p) or ARMA(p, q) signal model per column
//! (est::arma): the signal's parameters fitted by maximum likelihood on the data, with
//! the measurement noise known (σ given) or fitted with them, or given whole.
//!
//! The model is per sample, so it assumes a steady sample rate (the times are carried
//! through, not used). The streaming filter fits on its first `fit_window` seconds;
//! the smoother holds the record and fits on its first [`FIT_SAMPLES`] samples.

use super::arma::{self, ArmaModel, Noise, StreamFilter};
use crate::noise::ar::Criterion;

use super::FIT_SAMPLES;

/// How the signal model of each column is found.
#[derive(Debug, Clone, PartialEq)]
pub struct ArSetup {
    /// AR order; `None`: chosen by BIC up to `max_order`.
    pub order: Option<usize>,
    /// Highest AR order tried when choosing.
    pub max_order: usize,
    /// MA order.
    pub ma_order: usize,
    /// Seconds at the start over which the streaming filter fits.
    pub fit_window: f64,
}

/// Fits one column's model on `z`: measurement variance known when `sigma` is, else
/// fitted. `None` when the series is too short or has no variance.
pub fn fit_column(setup: &ArSetup, sigma: Option<f64>, z: &[f64]) -> Option<ArmaModel> {
    let noise = sigma.map_or(Noise::Free, |s| Noise::Known(s * s));
    let (order, max, q) = (setup.order, setup.max_order, setup.ma_order);
    arma::select(z, order, max, q, noise, Criterion::Bic, false).map(|(f, _)| f.model)
}

/// A column's model: the one given (its measurement variance, when NaN, σ² or else
/// from the data's second differences), else fitted on `z`; `None` for a series that
/// cannot be fitted.
fn model_for(
    setup: &ArSetup,
    given: Option<&ArmaModel>,
    sigma: Option<f64>,
    z: &[f64],
) -> Option<ArmaModel> {
    if let Some(m) = given {
        let mut m = m.clone();
        if m.measurement_var.is_nan() {
            m.measurement_var =
                sigma.map_or_else(|| super::kalman::noise_variance_from_data(z), |s| s * s);
        }
        return Some(m);
    }
    fit_column(setup, sigma, z)
}

/// White noise about the mean of `z` with no measurement noise: the filter and the
/// smoother return the data unchanged (for a column that cannot be fitted).
fn pass_through(z: &[f64]) -> ArmaModel {
    ArmaModel {
        ar: Vec::new(),
        ma: Vec::new(),
        innovation_var: 1.0,
        measurement_var: 0.0,
        mean: z.iter().sum::<f64>() / z.len().max(1) as f64,
    }
}

/// The streaming AR filter per column, once its fit window is read.
pub struct ArFilter<P> {
    setup: ArSetup,
    sigmas: Vec<Option<f64>>,
    given: Vec<Option<ArmaModel>>,
    filters: Option<Vec<StreamFilter>>,
    unfitted: Vec<usize>,
    held: std::collections::VecDeque<(f64, Vec<f64>, P)>,
    est: Vec<f64>,
    sd: Vec<f64>,
}

impl<P> ArFilter<P> {
    /// A filter per column, with its σ when known and its model when given.
    pub fn new(
        setup: ArSetup,
        sigmas: &[Option<f64>],
        given: Vec<Option<ArmaModel>>,
    ) -> ArFilter<P> {
        ArFilter {
            setup,
            sigmas: sigmas.to_vec(),
            given,
            filters: None,
            unfitted: Vec::new(),
            held: Default::default(),
            est: vec![0.0; sigmas.len()],
            sd: vec![0.0; sigmas.len()],
        }
    }

    fn fit(&mut self) {
        let mut filters = Vec::new();
        for k in 0..self.sigmas.len() {
            let z: Vec<f64> = self.held.iter().map(|h| h.1[k]).collect();
            let m = model_for(&self.setup, self.given[k].as_ref(), self.sigmas[k], &z)
                .unwrap_or_else(|| {
                    self.unfitted.push(k);
                    pass_through(&z)
                });
            filters.push(StreamFilter::new(&m));
        }
        self.filters = Some(filters);
    }
}

impl<P> super::Estimator<P> for ArFilter<P> {
    fn push(&mut self, t: f64, values: &[f64], payload: P) {
        let past = self
            .held
            .front()
            .is_some_and(|f| t - f.0 > self.setup.fit_window);
        self.held.push_back((t, values.to_vec(), payload));
        if self.filters.is_none() && past {
            self.fit();
        }
    }

    fn finish(&mut self) {
        if self.filters.is_none() && !self.held.is_empty() {
            self.fit();
        }
    }

    fn drain(&mut self, mut f: impl FnMut(P, &[f64], &[f64])) {
        let Some(filters) = self.filters.as_mut() else {
            return;
        };
        while let Some((_, values, payload)) = self.held.pop_front() {
            for (k, filter) in filters.iter_mut().enumerate() {
                let (v, var) = filter.update(values[k]);
                self.est[k] = v;
                self.sd[k] = var.sqrt();
            }
            f(payload, &self.est, &self.sd);
        }
    }

    fn unfitted(&self) -> &[usize] {
        &self.unfitted
    }
}

/// The AR smoother per column over the whole record.
pub struct ArSmoother<P> {
    setup: ArSetup,
    sigmas: Vec<Option<f64>>,
    given: Vec<Option<ArmaModel>>,
    variances: bool,
    unfitted: Vec<usize>,
    z: Vec<Vec<f64>>,
    payloads: Vec<P>,
    smoothed: Vec<Vec<(f64, f64)>>,
}

impl<P> ArSmoother<P> {
    /// A smoother per column; `variances`: compute the smoothed variances (the `--sd`
    /// columns), which cost O(m²) a sample where the estimates cost O(m).
    pub fn new(
        setup: ArSetup,
        sigmas: &[Option<f64>],
        given: Vec<Option<ArmaModel>>,
        variances: bool,
    ) -> ArSmoother<P> {
        ArSmoother {
            setup,
            sigmas: sigmas.to_vec(),
            given,
            variances,
            unfitted: Vec::new(),
            z: vec![Vec::new(); sigmas.len()],
            payloads: Vec::new(),
            smoothed: Vec::new(),
        }
    }
}

impl<P> super::Estimator<P> for ArSmoother<P> {
    fn push(&mut self, _t: f64, values: &[f64], payload: P) {
        for (z, v) in self.z.iter_mut().zip(values) {
            z.push(*v);
        }
        self.payloads.push(payload);
    }

    fn finish(&mut self) {
        let mut smoothed = Vec::new();
        for k in 0..self.sigmas.len() {
            let z = &self.z[k];
            let head = &z[..z.len().min(FIT_SAMPLES)];
            let m = model_for(&self.setup, self.given[k].as_ref(), self.sigmas[k], head)
                .unwrap_or_else(|| {
                    self.unfitted.push(k);
                    pass_through(z)
                });
            smoothed.push(
                arma::smooth(&m, z, self.variances)
                    .into_iter()
                    .map(|(v, var)| (v, var.sqrt()))
                    .collect(),
            );
        }
        self.smoothed = smoothed;
        self.z = Vec::new();
    }

    fn drain(&mut self, f: impl FnMut(P, &[f64], &[f64])) {
        let (smoothed, columns) = (&self.smoothed, self.sigmas.len());
        // Nothing before the columns are smoothed.
        if smoothed.len() == columns {
            super::drain_smoothed(&mut self.payloads, columns, f, |c, i| smoothed[c][i]);
        }
    }

    fn unfitted(&self) -> &[usize] {
        &self.unfitted
    }
}
