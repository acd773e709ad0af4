//! The history-respecting estimators over several columns at once: a Kalman filter per
//! column that streams after a fit window, and the RTS smoother over a whole record.
//! The measurement variance of a column is its σ² when known, else estimated from the
//! data's second differences; the process noise q is given or fitted by maximum
//! likelihood on the innovations (over the fit window, or the record's first
//! [`FIT_SAMPLES`](super::FIT_SAMPLES)).
//!
//! ```
//! use imukit::est::filtering::{KalmanEstimator, Setup};
//! use imukit::est::kalman::SignalModel;
//!
//! let setup = Setup { signal: SignalModel::Rw, q: Some(1e-4), fit_window: 1.0 };
//! let mut kf = KalmanEstimator::new(setup, &[Some(0.1)]);
//! let mut last = 0.0;
//! for k in 0..500 {
//!     kf.push(k as f64 * 0.01, &[2.0 + if k % 2 == 0 { 0.1 } else { -0.1 }], ());
//!     kf.drain(|_, value, _sd| last = value[0]);
//! }
//! kf.finish();
//! kf.drain(|_, value, _sd| last = value[0]);
//! assert!((last - 2.0).abs() < 0.05);
//! ```

use std::collections::VecDeque;

use super::kalman::{self, Filter, SignalModel, Step};

/// How the filters are set up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Setup {
    /// The signal's state-space model.
    pub signal: SignalModel,
    /// Process noise (rw: units²/s; cv: units²/s³); `None`: fitted.
    pub q: Option<f64>,
    /// Seconds at the start over which the streaming filter fits σ and q.
    pub fit_window: f64,
}

/// One column's filter parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ColumnFit {
    /// Measurement variance, units².
    pub var: f64,
    /// Process noise (rw: units²/s; cv: units²/s³).
    pub q: f64,
    /// False when q was fitted and the data did not tell it apart from 0
    /// ([`kalman::QFit::identified`]).
    pub identified: bool,
}

/// The measurement variance and process noise of one column fitted on `z` at times `t`.
pub fn fit_column(setup: &Setup, sigma: Option<f64>, t: &[f64], z: &[f64]) -> ColumnFit {
    let var = sigma
        .map_or_else(|| kalman::noise_variance_from_data(z), |s| s * s)
        .max(1e-30);
    let fit = match setup.q {
        Some(q) => kalman::QFit {
            q,
            identified: true,
        },
        None => kalman::fit_q(setup.signal, t, z, var),
    };
    ColumnFit {
        var,
        q: fit.q,
        identified: fit.identified,
    }
}

struct Held<P> {
    t: f64,
    values: Vec<f64>,
    payload: P,
}

/// The Kalman filter per column, streaming once its fit window is read.
pub struct KalmanEstimator<P> {
    setup: Setup,
    sigmas: Vec<Option<f64>>,
    filters: Option<Vec<Filter>>,
    held: VecDeque<Held<P>>,
    /// Value buffers of rows handed out, refilled by the next rows: none allocated per row.
    spare: Vec<Vec<f64>>,
    est: Vec<f64>,
    sd: Vec<f64>,
    /// Columns whose fitted q the fit window did not tell apart from 0.
    unidentified: Vec<usize>,
    /// Seconds of record the filters were fitted on.
    fitted_on: f64,
}

impl<P> KalmanEstimator<P> {
    /// A filter per column, with its σ per sample when known.
    pub fn new(setup: Setup, sigmas: &[Option<f64>]) -> KalmanEstimator<P> {
        KalmanEstimator {
            setup,
            sigmas: sigmas.to_vec(),
            filters: None,
            held: VecDeque::new(),
            spare: Vec::new(),
            est: vec![0.0; sigmas.len()],
            sd: vec![0.0; sigmas.len()],
            unidentified: Vec::new(),
            fitted_on: 0.0,
        }
    }

    /// Takes the next row (time in s, one value per column).
    pub fn push(&mut self, t: f64, values: &[f64], payload: P) {
        let past = self
            .held
            .front()
            .is_some_and(|f| t - f.t > self.setup.fit_window);
        let mut buffer = self.spare.pop().unwrap_or_default();
        buffer.clear();
        buffer.extend_from_slice(values);
        self.held.push_back(Held {
            t,
            values: buffer,
            payload,
        });
        if self.filters.is_none() && past {
            self.fit();
        }
    }

    /// Ends the input (a record shorter than the fit window is fitted whole).
    pub fn finish(&mut self) {
        if self.filters.is_none() && !self.held.is_empty() {
            self.fit();
        }
    }

    /// Seconds of record the filters were fitted on (0 before they are).
    pub fn fitted_on(&self) -> f64 {
        self.fitted_on
    }

    /// Fits the filters on the rows held.
    fn fit(&mut self) {
        let t: Vec<f64> = self.held.iter().map(|h| h.t).collect();
        let fits: Vec<ColumnFit> = (0..self.sigmas.len())
            .map(|k| {
                let z: Vec<f64> = self.held.iter().map(|h| h.values[k]).collect();
                fit_column(&self.setup, self.sigmas[k], &t, &z)
            })
            .collect();
        self.unidentified = unidentified(&fits);
        self.fitted_on = t[t.len() - 1] - t[0];
        let filters = fits
            .iter()
            .map(|f| Filter::new(self.setup.signal, f.q, f.var).unscored())
            .collect();
        self.filters = Some(filters);
    }

    /// Hands out each filtered row: payload, estimates and their σ.
    pub fn drain(&mut self, mut f: impl FnMut(P, &[f64], &[f64])) {
        let Some(filters) = self.filters.as_mut() else {
            return;
        };
        while let Some(h) = self.held.pop_front() {
            for (k, filter) in filters.iter_mut().enumerate() {
                let e = filter.update(h.t, h.values[k]).0;
                self.est[k] = e.value;
                self.sd[k] = e.variance.sqrt();
            }
            f(h.payload, &self.est, &self.sd);
            self.spare.push(h.values);
        }
    }
}

impl<P> super::Estimator<P> for KalmanEstimator<P> {
    fn push(&mut self, t: f64, values: &[f64], payload: P) {
        KalmanEstimator::push(self, t, values, payload)
    }

    fn finish(&mut self) {
        KalmanEstimator::finish(self)
    }

    fn drain(&mut self, f: impl FnMut(P, &[f64], &[f64])) {
        KalmanEstimator::drain(self, f)
    }

    fn unidentified(&self) -> &[usize] {
        &self.unidentified
    }

    fn fitted_on(&self) -> f64 {
        self.fitted_on
    }
}

/// The columns of `fits` whose q is not told apart from 0.
fn unidentified(fits: &[ColumnFit]) -> Vec<usize> {
    (0..fits.len()).filter(|&k| !fits[k].identified).collect()
}

/// The RTS smoother per column over the whole record: it holds every row, and hands
/// them out after [`finish`](super::Estimator::finish). Memory: the times, the values
/// and the forward steps (56 bytes a sample, one record's worth per thread); each
/// column's smoothed values take the place of its measured ones, and the σ get their
/// own only when asked for.
pub struct RtsEstimator<P> {
    setup: Setup,
    sigmas: Vec<Option<f64>>,
    variances: bool,
    t: Vec<f64>,
    /// Per column, its measured values; once finished, its smoothed ones.
    z: Vec<Vec<f64>>,
    /// Per column, the smoothed σ (empty without `variances`).
    sd: Vec<Vec<f64>>,
    payloads: Vec<P>,
    finished: bool,
    /// Columns whose fitted q the record's start did not tell apart from 0.
    unidentified: Vec<usize>,
}

impl<P> RtsEstimator<P> {
    /// A smoother per column, with its σ per sample when known; `variances`: also the
    /// smoothed σ (the `--sd` columns; NaN without).
    pub fn new(setup: Setup, sigmas: &[Option<f64>], variances: bool) -> RtsEstimator<P> {
        RtsEstimator {
            setup,
            sigmas: sigmas.to_vec(),
            variances,
            t: Vec::new(),
            z: vec![Vec::new(); sigmas.len()],
            sd: Vec::new(),
            payloads: Vec::new(),
            finished: false,
            unidentified: Vec::new(),
        }
    }
}

/// One column as [`RtsEstimator::finish`] smooths it: its σ, and its values, measured
/// in and smoothed out.
struct Column {
    sigma: Option<f64>,
    values: Vec<f64>,
    sd: Vec<f64>,
}

impl<P> super::Estimator<P> for RtsEstimator<P> {
    fn push(&mut self, t: f64, values: &[f64], payload: P) {
        self.t.push(t);
        for (z, v) in self.z.iter_mut().zip(values) {
            z.push(*v);
        }
        self.payloads.push(payload);
    }

    fn finish(&mut self) {
        let mut columns: Vec<Column> = self
            .sigmas
            .iter()
            .zip(std::mem::take(&mut self.z))
            .map(|(&sigma, values)| Column {
                sigma,
                values,
                sd: Vec::new(),
            })
            .collect();
        let (setup, t, variances) = (&self.setup, &self.t, self.variances);
        // The columns are independent: half of them on a second thread.
        let fits = crate::threads::map_halves_mut_with(&mut columns, Vec::new, |steps, c| {
            let sd = variances.then_some(&mut c.sd);
            smooth_column_in_place(steps, setup, c.sigma, t, &mut c.values, sd)
        });
        self.unidentified = unidentified(&fits);
        for c in columns {
            self.z.push(c.values);
            if variances {
                self.sd.push(c.sd);
            }
        }
        self.finished = true;
    }

    fn drain(&mut self, f: impl FnMut(P, &[f64], &[f64])) {
        if !self.finished {
            return;
        }
        let (z, sd) = (&self.z, &self.sd);
        super::drain_smoothed(&mut self.payloads, z.len(), f, |c, i| {
            (z[c][i], sd.get(c).map_or(f64::NAN, |s| s[i]))
        });
    }

    fn unidentified(&self) -> &[usize] {
        &self.unidentified
    }

    fn fitted_on(&self) -> f64 {
        let head = self.t.len().min(super::FIT_SAMPLES);
        match head {
            0 => 0.0,
            _ => self.t[head - 1] - self.t[0],
        }
    }
}

/// The RTS-smoothed estimates of one column over a whole record: per sample, the
/// value and its standard deviation; σ and q fitted on the first
/// [`FIT_SAMPLES`](super::FIT_SAMPLES).
pub fn smooth_column(setup: &Setup, sigma: Option<f64>, t: &[f64], z: &[f64]) -> Vec<(f64, f64)> {
    let mut values = z.to_vec();
    let mut sd = Vec::new();
    smooth_column_in_place(&mut Vec::new(), setup, sigma, t, &mut values, Some(&mut sd));
    values.into_iter().zip(sd).collect()
}

/// [`smooth_column`] over `z` in place: the smoothed values replace the measured
/// ones, and their σ go to `sd` (resized to match) when it is given. The forward
/// steps go to `steps` (cleared first), whose memory the next column reuses instead of
/// asking the system for fresh pages. Returns the parameters it fitted.
fn smooth_column_in_place(
    steps: &mut Vec<Step>,
    setup: &Setup,
    sigma: Option<f64>,
    t: &[f64],
    z: &mut [f64],
    sd: Option<&mut Vec<f64>>,
) -> ColumnFit {
    let head = t.len().min(super::FIT_SAMPLES);
    let fit = fit_column(setup, sigma, &t[..head], &z[..head]);
    let mut filter = Filter::new(setup.signal, fit.q, fit.var).unscored();
    steps.clear();
    steps.extend(
        t.iter()
            .zip(z.iter())
            .map(|(&ti, &zi)| filter.update(ti, zi).1),
    );
    match sd {
        Some(sd) => {
            sd.clear();
            sd.resize(z.len(), 0.0);
            kalman::smooth_each(setup.signal, fit.q, steps, true, |k, e| {
                z[k] = e.value;
                sd[k] = e.variance.sqrt();
            });
        }
        None => kalman::smooth_each(setup.signal, fit.q, steps, false, |k, e| z[k] = e.value),
    }
    fit
}
