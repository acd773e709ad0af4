//! Levenberg–Marquardt for small nonlinear least squares (Marquardt 1963), with the
//! parameter covariance at the optimum.

use nalgebra::{DMatrix, DVector};

/// A least-squares problem: residuals r(p), minimised in Σ r².
pub trait Problem {
    /// Fills `r` with the residuals at `p`.
    fn residuals(&self, p: &[f64], r: &mut Vec<f64>);

    /// The Jacobian ∂r/∂p (rows: residuals); central differences unless overridden.
    fn jacobian(&self, p: &[f64], r_len: usize) -> DMatrix<f64> {
        let mut j = DMatrix::zeros(r_len, p.len());
        let (mut rp, mut rm) = (Vec::new(), Vec::new());
        let mut q = p.to_vec();
        for k in 0..p.len() {
            let h = 1e-6 * p[k].abs().max(1e-6);
            q[k] = p[k] + h;
            self.residuals(&q, &mut rp);
            q[k] = p[k] - h;
            self.residuals(&q, &mut rm);
            q[k] = p[k];
            for i in 0..r_len {
                j[(i, k)] = (rp[i] - rm[i]) / (2.0 * h);
            }
        }
        j
    }
}

/// What the solver found.
#[derive(Debug, Clone)]
pub struct Solution {
    /// Parameters at the optimum.
    pub p: Vec<f64>,
    /// Residuals at the optimum.
    pub residuals: Vec<f64>,
    /// Σ r² at the optimum.
    pub cost: f64,
    /// Iterations taken.
    pub iterations: usize,
    /// JᵀJ at the optimum (its inverse times σ² is the parameter covariance).
    pub jtj: DMatrix<f64>,
}

impl Solution {
    /// σ² = Σ r² / (N − P), the residual variance.
    pub fn sigma2(&self) -> f64 {
        let dof = self.residuals.len().saturating_sub(self.p.len()).max(1);
        self.cost / dof as f64
    }

    /// Standard deviations of the parameters, √diag(σ² (JᵀJ)⁻¹); `None` if singular.
    pub fn std_devs(&self) -> Option<Vec<f64>> {
        let inv = self.jtj.clone().try_inverse()?;
        Some(
            (0..self.p.len())
                .map(|i| (inv[(i, i)] * self.sigma2()).max(0.0).sqrt())
                .collect(),
        )
    }

    /// Condition number of JᵀJ after scaling each column to unit diagonal (how well the
    /// data separate the parameters, independent of their units).
    pub fn condition_number(&self) -> f64 {
        let d: Vec<f64> = (0..self.p.len())
            .map(|i| self.jtj[(i, i)].sqrt().max(1e-300))
            .collect();
        let scaled = DMatrix::from_fn(self.p.len(), self.p.len(), |i, j| {
            self.jtj[(i, j)] / (d[i] * d[j])
        });
        let ev = scaled.symmetric_eigenvalues();
        if ev.iter().any(|e| !e.is_finite()) {
            return f64::NAN;
        }
        let (lo, hi) = ev.iter().fold((f64::INFINITY, 0.0f64), |(a, b), &e| {
            (a.min(e.abs()), b.max(e.abs()))
        });
        if lo == 0.0 { f64::INFINITY } else { hi / lo }
    }
}

fn sum_sq(r: &[f64]) -> f64 {
    r.iter().map(|v| v * v).sum()
}

/// Minimises Σ r(p)² from `p0`.
pub fn solve(problem: &impl Problem, p0: &[f64], max_iter: usize) -> Solution {
    let mut p = p0.to_vec();
    let mut r = Vec::new();
    problem.residuals(&p, &mut r);
    let mut cost = sum_sq(&r);
    let mut lambda: Option<f64> = None;
    let mut iterations = 0;
    let mut trial_r = Vec::new();
    while iterations < max_iter {
        iterations += 1;
        let j = problem.jacobian(&p, r.len());
        let jtj = j.transpose() * &j;
        let g = j.transpose() * DVector::from_column_slice(&r);
        let lam = *lambda
            .get_or_insert_with(|| 1e-3 * (0..p.len()).map(|i| jtj[(i, i)]).fold(0.0, f64::max));
        let mut improved = false;
        let mut l = lam;
        for _ in 0..30 {
            let mut a = jtj.clone();
            for i in 0..p.len() {
                a[(i, i)] += l * jtj[(i, i)].max(1e-300);
            }
            let Some(step) = a.lu().solve(&(-&g)) else {
                l *= 10.0;
                continue;
            };
            let trial: Vec<f64> = p.iter().zip(step.iter()).map(|(a, b)| a + b).collect();
            problem.residuals(&trial, &mut trial_r);
            let c = sum_sq(&trial_r);
            if c.is_finite() && c < cost {
                let small = step.norm() <= 1e-14 * (1.0 + DVector::from_column_slice(&p).norm());
                let flat = (cost - c) <= 1e-15 * cost;
                p = trial;
                std::mem::swap(&mut r, &mut trial_r);
                cost = c;
                lambda = Some((l / 3.0).max(1e-15));
                improved = !(small || flat);
                break;
            }
            l *= 4.0;
        }
        if !improved {
            break;
        }
    }
    let j = problem.jacobian(&p, r.len());
    Solution {
        jtj: j.transpose() * &j,
        p,
        residuals: r,
        cost,
        iterations,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Exp {
        t: Vec<f64>,
        y: Vec<f64>,
    }

    impl Problem for Exp {
        fn residuals(&self, p: &[f64], r: &mut Vec<f64>) {
            r.clear();
            r.extend(
                self.t
                    .iter()
                    .zip(&self.y)
                    .map(|(t, y)| p[0] * (-p[1] * t).exp() - y),
            );
        }
    }

    #[test]
    fn fits_an_exponential() {
        let t: Vec<f64> = (0..30).map(|i| i as f64 * 0.1).collect();
        let y = t.iter().map(|t| 2.5 * (-1.3 * t).exp()).collect();
        let s = solve(&Exp { t, y }, &[1.0, 0.1], 200);
        assert!(
            (s.p[0] - 2.5).abs() < 1e-9 && (s.p[1] - 1.3).abs() < 1e-9,
            "{:?}",
            s.p
        );
    }
}
