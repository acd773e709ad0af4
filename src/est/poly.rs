//! Least-squares polynomials in real sample times: the block-wise ML estimators of the
//! thesis (3.3.2–3.3.4; x = Hθ + w with AWGN, θ̂ = (HᵀH)⁻¹Hᵀx, eq. 2.23 with C = σ²I)
//! and their Cramér–Rao bounds.

use nalgebra::{DMatrix, DVector};

/// A fit design over given times: θ̂ = (HᵀH)⁻¹Hᵀx, with HᵀH built from the power sums
/// of the times, and the row h(t) that evaluates the fitted polynomial; times are
/// shifted to the block's start and scaled by its span, which keeps HᵀH well
/// conditioned (the thesis shifts to zero, 3.3.4).
#[derive(Debug, Clone)]
pub struct Design {
    t0: f64,
    scale: f64,
    degree: usize,
    /// Scaled times of the samples.
    tau: Vec<f64>,
    /// (HᵀH)⁻¹, in scaled time.
    inverse: DMatrix<f64>,
    /// The same, row-major in a fixed array, for allocation-free fits.
    inv: [[f64; MAX_COEFFS]; MAX_COEFFS],
}

/// Highest polynomial degree a [`Design`] supports, plus one.
pub const MAX_COEFFS: usize = 6;

/// Fitted coefficients (in scaled time); only the first degree + 1 are used.
pub type Coeffs = [f64; MAX_COEFFS];

impl Design {
    /// The design of a degree-`degree` polynomial over times `t`; the degree is reduced to
    /// `t.len() − 1` when there are too few points (a short last block).
    pub fn new(t: &[f64], degree: usize) -> Design {
        let n = t.len().max(1);
        let degree = degree.min(n - 1).min(MAX_COEFFS - 1);
        let t0 = t[0];
        let span = t[t.len() - 1] - t0;
        let scale = if span > 0.0 { span } else { 1.0 };
        let tau: Vec<f64> = t.iter().map(|x| (x - t0) / scale).collect();
        let mut sums = vec![0.0; 2 * degree + 1];
        for &x in &tau {
            let mut p = 1.0;
            for s in sums.iter_mut() {
                *s += p;
                p *= x;
            }
        }
        let hth = DMatrix::from_fn(degree + 1, degree + 1, |i, j| sums[i + j]);
        let inverse = hth
            .try_inverse()
            .unwrap_or_else(|| DMatrix::identity(degree + 1, degree + 1));
        let mut inv = [[0.0; MAX_COEFFS]; MAX_COEFFS];
        for (i, row) in inv.iter_mut().enumerate().take(degree + 1) {
            for (j, v) in row.iter_mut().enumerate().take(degree + 1) {
                *v = inverse[(i, j)];
            }
        }
        Design {
            t0,
            scale,
            degree,
            tau,
            inverse,
            inv,
        }
    }

    /// The degree actually fitted.
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The row h(t) = (1, τ, τ², …) with τ = (t − t0)/span.
    pub fn row(&self, t: f64) -> DVector<f64> {
        let tau = (t - self.t0) / self.scale;
        DVector::from_fn(self.degree + 1, |j, _| tau.powi(j as i32))
    }

    /// The fitted coefficients of the values `x` at the design's times.
    pub fn fit(&self, x: impl IntoIterator<Item = f64>) -> Coeffs {
        let d = self.degree + 1;
        let mut b = [0.0; MAX_COEFFS];
        for (&tau, v) in self.tau.iter().zip(x) {
            let mut p = v;
            for bj in b.iter_mut().take(d) {
                *bj += p;
                p *= tau;
            }
        }
        let mut c = [0.0; MAX_COEFFS];
        for (ci, row) in c.iter_mut().zip(&self.inv).take(d) {
            *ci = row.iter().zip(&b).take(d).map(|(a, b)| a * b).sum();
        }
        c
    }

    /// The fitted polynomial at time `t`.
    pub fn eval(&self, coeffs: &Coeffs, t: f64) -> f64 {
        let tau = (t - self.t0) / self.scale;
        coeffs[..=self.degree]
            .iter()
            .rev()
            .fold(0.0, |acc, c| acc * tau + c)
    }

    /// CRLB of the fitted value at time `t` for white noise of standard deviation σ:
    /// σ²·h(t)ᵀ(HᵀH)⁻¹h(t), attained by this (efficient) estimator in the linear model.
    pub fn value_variance(&self, t: f64, sigma: f64) -> f64 {
        let h = self.row(t);
        sigma * sigma * (h.transpose() * &self.inverse * &h)[(0, 0)]
    }

    /// CRLB of the coefficients in physical units (value, per s, per s², …): σ²(HᵀH)⁻¹
    /// rescaled from scaled time.
    pub fn coefficient_covariance(&self, sigma: f64) -> DMatrix<f64> {
        let d = DVector::from_fn(self.degree + 1, |j, _| self.scale.powi(-(j as i32)));
        DMatrix::from_fn(self.degree + 1, self.degree + 1, |i, j| {
            sigma * sigma * self.inverse[(i, j)] * d[i] * d[j]
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fits_a_quadratic_exactly_and_reduces_the_degree() {
        let t = [0.0, 0.004, 0.011, 0.015, 0.021];
        let x: Vec<f64> = t.iter().map(|t| 1.0 - 2.0 * t + 30.0 * t * t).collect();
        let d = Design::new(&t, 2);
        let c = d.fit(x.iter().copied());
        for (ti, xi) in t.iter().zip(&x) {
            assert!((d.eval(&c, *ti) - xi).abs() < 1e-12);
        }
        assert_eq!(Design::new(&t[..2], 2).degree(), 1);
        assert_eq!(Design::new(&t[..1], 2).degree(), 0);
        // Constant model: the CRLB of the mean is σ²/n (thesis eq. 3.2).
        let d0 = Design::new(&t, 0);
        assert!((d0.value_variance(0.01, 2.0) - 4.0 / 5.0).abs() < 1e-12);
    }
}
