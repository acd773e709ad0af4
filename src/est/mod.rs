//! Estimation: the thesis's ML estimators in the linear model x = Hθ + w (point-wise
//! and block-wise polynomial), Savitzky–Golay windows, Kalman filtering and RTS
//! smoothing, with their Cramér–Rao bounds.

pub mod arma;
pub mod autoregressive;
pub mod block;
pub mod crlb;
pub mod filtering;
mod held;
pub mod kalman;
pub mod poly;

/// Samples the smoothers fit their models on (164 s at 200 Hz): the fit's cost grows
/// with them (the search runs the filter over them some twenty times) and the
/// precision of a few parameters no longer improves in any way that matters past them.
pub const FIT_SAMPLES: usize = 1 << 15;

/// A streaming estimator of several columns: rows in (time, one value per column, and
/// the caller's payload), estimates out in the same order once they are known.
pub trait Estimator<P> {
    /// Takes the next row (time in s, increasing).
    fn push(&mut self, t: f64, values: &[f64], payload: P);
    /// Ends the input.
    fn finish(&mut self);
    /// Hands out every row whose estimates are known: payload, estimates, their σ.
    /// Generic, not a trait object's callback: it runs once a row.
    fn drain(&mut self, f: impl FnMut(P, &[f64], &[f64]));
    /// Columns whose model could not be fitted and which pass through unchanged
    /// (asked once the estimates start coming out; empty for most estimators).
    fn unfitted(&self) -> &[usize] {
        &[]
    }
    /// Columns whose fitted process noise the data it was fitted on did not tell apart
    /// from 0 (a still start): their estimates barely follow later motion (asked once
    /// the estimates start coming out; empty for most estimators).
    fn unidentified(&self) -> &[usize] {
        &[]
    }
    /// Seconds of record the process noise was fitted on (0 where nothing is fitted).
    fn fitted_on(&self) -> f64 {
        0.0
    }
}

/// Hands out every held row of a smoother: its payload and, per column c of
/// `columns`, the smoothed (value, standard deviation) `at(c, i)` of row i. The
/// caller calls it once the columns are smoothed.
pub(crate) fn drain_smoothed<P>(
    payloads: &mut Vec<P>,
    columns: usize,
    mut f: impl FnMut(P, &[f64], &[f64]),
    at: impl Fn(usize, usize) -> (f64, f64),
) {
    let (mut est, mut sd) = (vec![0.0; columns], vec![0.0; columns]);
    for (i, p) in std::mem::take(payloads).into_iter().enumerate() {
        for c in 0..columns {
            (est[c], sd[c]) = at(c, i);
        }
        f(p, &est, &sd);
    }
}
