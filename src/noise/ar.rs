//! Autoregressive models of a noise series: x_t − μ = Σ_{k=1}^{p} a_k (x_{t−k} − μ) + e_t,
//! e_t white with variance σ², fitted for every order up to a maximum by Burg's method
//! (Burg 1975; the recursion of Kay, "Modern Spectral Estimation", 1988, §7.3) or by the
//! Yule–Walker equations solved by the Levinson–Durbin recursion (Kay §7.2), the order
//! chosen by AIC, AICc or BIC (Brockwell & Davis, "Introduction to Time Series and
//! Forecasting", 2016, §5.5). The coefficients' standard errors are the asymptotic ones,
//! σ² Γ_p⁻¹ / N with Γ_p the p×p autocovariance matrix (Brockwell & Davis §5.1.1), the
//! roots those of z^p − a_1 z^{p−1} − … − a_p (the model is stationary when every root
//! is inside the unit circle).

use nalgebra::DMatrix;
use serde::Serialize;

/// How the coefficients are estimated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum Method {
    /// Burg: forward and backward prediction errors minimised together (stable, good on
    /// short series).
    Burg,
    /// Yule–Walker: the sample autocovariances (biased estimator) and Levinson–Durbin.
    YuleWalker,
}

/// How the order is chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum Criterion {
    /// Akaike: N ln σ̂²_p + 2p.
    Aic,
    /// AIC corrected for small samples: AIC + 2p(p + 1)/(N − p − 1).
    Aicc,
    /// Bayesian (Schwarz): N ln σ̂²_p + p ln N.
    Bic,
}

/// One fitted model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ArFit {
    /// Order p.
    pub order: usize,
    /// a_1 … a_p.
    pub coefficients: Vec<f64>,
    /// Their asymptotic standard errors.
    pub standard_errors: Vec<f64>,
    /// Innovation σ, in the series' unit.
    pub innovation_sd: f64,
    /// The series' mean, removed before fitting.
    pub mean: f64,
    /// Roots of z^p − a_1 z^{p−1} − … − a_p as (re, im).
    pub roots: Vec<(f64, f64)>,
    /// True when every root lies inside the unit circle.
    pub stable: bool,
    /// The criterion for orders 0 … max, the chosen one smallest.
    pub criterion: Vec<f64>,
}

/// Innovation variances σ̂²_p and coefficient vectors for p = 0 … `max` (index p).
fn all_orders(x: &[f64], max: usize, method: Method) -> Vec<(f64, Vec<f64>)> {
    match method {
        Method::Burg => burg(x, max),
        Method::YuleWalker => yule_walker(x, max),
    }
}

/// Burg's recursion on the centred series `x`.
fn burg(x: &[f64], max: usize) -> Vec<(f64, Vec<f64>)> {
    let n = x.len();
    let mut f: Vec<f64> = x.to_vec();
    let mut b: Vec<f64> = x.to_vec();
    let mut var = x.iter().map(|v| v * v).sum::<f64>() / n as f64;
    let mut a: Vec<f64> = Vec::new();
    let mut out = vec![(var, Vec::new())];
    for p in 1..=max {
        // Reflection coefficient from the errors of the last order (Kay eq. 7.38).
        let (mut num, mut den) = (0.0, 0.0);
        for t in p..n {
            num += f[t] * b[t - 1];
            den += f[t] * f[t] + b[t - 1] * b[t - 1];
        }
        let k = if den > 0.0 { 2.0 * num / den } else { 0.0 };
        for t in (p..n).rev() {
            let ft = f[t];
            f[t] = ft - k * b[t - 1];
            b[t] = b[t - 1] - k * ft;
        }
        raise_order(&mut a, k);
        var *= 1.0 - k * k;
        out.push((var, a.clone()));
    }
    out
}

/// The Levinson order update with reflection coefficient `k`: a_j ← a_j − k a_{p−j}
/// for j < p, and a_p = k (Kay eq. 7.23).
pub(crate) fn raise_order(a: &mut Vec<f64>, k: f64) {
    let prev = a.clone();
    let p = prev.len() + 1;
    a.push(k);
    for j in 0..p - 1 {
        a[j] = prev[j] - k * prev[p - 2 - j];
    }
}

/// The biased sample autocovariances γ̂(0) … γ̂(max) of the centred series `x`.
fn autocovariance(x: &[f64], max: usize) -> Vec<f64> {
    let n = x.len() as f64;
    (0..=max)
        .map(|h| x.iter().zip(&x[h..]).map(|(a, b)| a * b).sum::<f64>() / n)
        .collect()
}

/// Levinson–Durbin on the sample autocovariances.
fn yule_walker(x: &[f64], max: usize) -> Vec<(f64, Vec<f64>)> {
    let g = autocovariance(x, max);
    let mut var = g[0];
    let mut a: Vec<f64> = Vec::new();
    let mut out = vec![(var, Vec::new())];
    for p in 1..=max {
        let acc: f64 = (1..p).map(|j| a[j - 1] * g[p - j]).sum();
        let k = if var > 0.0 { (g[p] - acc) / var } else { 0.0 };
        raise_order(&mut a, k);
        var *= 1.0 - k * k;
        out.push((var, a.clone()));
    }
    out
}

/// The criterion of order `p` with innovation variance `var` on `n` samples.
fn score(criterion: Criterion, n: usize, p: usize, var: f64) -> f64 {
    let (nf, pf) = (n as f64, p as f64);
    let base = nf * var.max(f64::MIN_POSITIVE).ln();
    match criterion {
        Criterion::Aic => base + 2.0 * pf,
        Criterion::Aicc => {
            base + 2.0 * pf
                + if n > p + 1 {
                    2.0 * pf * (pf + 1.0) / (nf - pf - 1.0)
                } else {
                    f64::INFINITY
                }
        }
        Criterion::Bic => base + pf * nf.ln(),
    }
}

/// Fits AR models of every order up to `max_order` to `series` and returns the one
/// `criterion` chooses, or the one of order `order` when given. `None` for a series
/// shorter than `max_order + 2` samples or without variance.
pub fn fit(
    series: &[f64],
    max_order: usize,
    method: Method,
    criterion: Criterion,
    order: Option<usize>,
) -> Option<ArFit> {
    let max = order.unwrap_or(max_order);
    let n = series.len();
    if n < max + 2 {
        return None;
    }
    let mean = series.iter().sum::<f64>() / n as f64;
    let x: Vec<f64> = series.iter().map(|v| v - mean).collect();
    let fits = all_orders(&x, max, method);
    if fits[0].0.is_nan() || fits[0].0 <= 0.0 {
        return None;
    }
    let curve: Vec<f64> = fits
        .iter()
        .enumerate()
        .map(|(p, (var, _))| score(criterion, n, p, *var))
        .collect();
    let p = order.unwrap_or_else(|| {
        (0..curve.len())
            .min_by(|&i, &j| curve[i].total_cmp(&curve[j]))
            .unwrap_or(0)
    });
    let (var, a) = fits[p].clone();
    let standard_errors = standard_errors(&x, &a, var);
    let roots = roots(&a);
    let stable = roots.iter().all(|(re, im)| re.hypot(*im) < 1.0);
    Some(ArFit {
        order: p,
        coefficients: a,
        standard_errors,
        innovation_sd: var.sqrt(),
        mean,
        roots,
        stable,
        criterion: curve,
    })
}

/// √diag(σ² Γ_p⁻¹ / N).
fn standard_errors(x: &[f64], a: &[f64], var: f64) -> Vec<f64> {
    let p = a.len();
    if p == 0 {
        return Vec::new();
    }
    let g = autocovariance(x, p);
    let gamma = DMatrix::from_fn(p, p, |i, j| g[i.abs_diff(j)]);
    match gamma.try_inverse() {
        Some(inv) => (0..p)
            .map(|i| (var * inv[(i, i)] / x.len() as f64).max(0.0).sqrt())
            .collect(),
        None => vec![f64::NAN; p],
    }
}

/// Roots of z^p − a_1 z^{p−1} − … − a_p: the eigenvalues of its companion matrix.
pub(crate) fn roots(a: &[f64]) -> Vec<(f64, f64)> {
    let p = a.len();
    if p == 0 {
        return Vec::new();
    }
    let c = DMatrix::from_fn(p, p, |i, j| {
        if i == 0 {
            a[j]
        } else if j + 1 == i {
            1.0
        } else {
            0.0
        }
    });
    let mut r: Vec<(f64, f64)> = c
        .complex_eigenvalues()
        .iter()
        .map(|z| (z.re, z.im))
        .collect();
    r.sort_by(|x, y| (y.0.hypot(y.1)).total_cmp(&x.0.hypot(x.1)));
    r
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_distr::{Distribution, StandardNormal};

    fn ar2(seed: u64, n: usize) -> Vec<f64> {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let (a1, a2) = (0.6, -0.3);
        let mut x = vec![0.0; n + 200];
        for t in 2..x.len() {
            let e: f64 = StandardNormal.sample(&mut rng);
            x[t] = a1 * x[t - 1] + a2 * x[t - 2] + 0.5 * e + 0.0;
        }
        x.drain(..200);
        x.iter().map(|v| v + 3.0).collect()
    }

    #[test]
    fn both_methods_recover_an_ar2_with_honest_standard_errors() {
        // 200 series of 4000 samples: the estimates' mean within 0.01 of (0.6, −0.3), their
        // scatter within 20 % of the reported standard error, σ within 1 %, and BIC
        // choosing order 2 in at least 95 % of the runs.
        for method in [Method::Burg, Method::YuleWalker] {
            let runs = 200;
            let mut est = vec![Vec::new(); 2];
            let (mut se, mut sd, mut right) = ([0.0; 2], 0.0, 0);
            for seed in 0..runs {
                let x = ar2(seed, 4000);
                let f = fit(&x, 20, method, Criterion::Bic, Some(2)).unwrap();
                for k in 0..2 {
                    est[k].push(f.coefficients[k]);
                    se[k] += f.standard_errors[k] / runs as f64;
                }
                sd += f.innovation_sd / runs as f64;
                assert!(f.stable && (f.mean - 3.0).abs() < 0.1);
                if fit(&x, 20, method, Criterion::Bic, None).unwrap().order == 2 {
                    right += 1;
                }
            }
            for (k, truth) in [0.6, -0.3].iter().enumerate() {
                let m = est[k].iter().sum::<f64>() / runs as f64;
                let s = (est[k].iter().map(|v| (v - m).powi(2)).sum::<f64>() / (runs - 1) as f64)
                    .sqrt();
                assert!((m - truth).abs() < 0.01, "{method:?} a{}: mean {m}", k + 1);
                assert!(
                    (s / se[k] - 1.0).abs() < 0.2,
                    "{method:?} a{}: scatter {s} vs se {}",
                    k + 1,
                    se[k]
                );
            }
            assert!((sd / 0.5 - 1.0).abs() < 0.01, "{method:?}: σ {sd}");
            assert!(right >= 190, "{method:?}: BIC chose 2 in {right} of {runs}");
        }
    }

    #[test]
    fn white_noise_is_order_zero_and_an_explosive_model_is_unstable() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let x: Vec<f64> = (0..3000).map(|_| StandardNormal.sample(&mut rng)).collect();
        let f = fit(&x, 10, Method::Burg, Criterion::Bic, None).unwrap();
        assert_eq!(f.order, 0);
        assert!(f.coefficients.is_empty() && (f.innovation_sd - 1.0).abs() < 0.05);
        let r = roots(&[2.5, -1.0]);
        assert!((r[0].0 - 2.0).abs() < 1e-12 && (r[1].0 - 0.5).abs() < 1e-12);
        assert!(fit(&[1.0; 50], 5, Method::Burg, Criterion::Aic, None).is_none());
        assert!(fit(&x[..4], 5, Method::Burg, Criterion::Aic, None).is_none());
    }

    /// Conditional least squares: x_t on x_{t−1} … x_{t−p}, t = p … N − 1.
    fn least_squares(x: &[f64], p: usize) -> Vec<f64> {
        let mean = x.iter().sum::<f64>() / x.len() as f64;
        let c: Vec<f64> = x.iter().map(|v| v - mean).collect();
        let rows = c.len() - p;
        let h = DMatrix::from_fn(rows, p, |i, j| c[i + p - 1 - j]);
        let y = nalgebra::DVector::from_fn(rows, |i, _| c[i + p]);
        let ht = h.transpose();
        (&ht * &h)
            .cholesky()
            .unwrap()
            .solve(&(&ht * y))
            .as_slice()
            .to_vec()
    }

    #[test]
    fn burg_yule_walker_and_least_squares_agree_within_their_precision() {
        // On 20 AR(2) records of 4000 samples the three estimates of each coefficient lie
        // within 0.2 reported standard errors of each other: their differences are
        // O(1/N), the standard error O(1/√N).
        for seed in 0..20 {
            let x = ar2(500 + seed, 4000);
            let b = fit(&x, 2, Method::Burg, Criterion::Bic, Some(2)).unwrap();
            let y = fit(&x, 2, Method::YuleWalker, Criterion::Bic, Some(2)).unwrap();
            let l = least_squares(&x, 2);
            for (k, &lk) in l.iter().enumerate() {
                let se = b.standard_errors[k];
                let (bk, yk) = (b.coefficients[k], y.coefficients[k]);
                assert!(
                    (bk - lk).abs() < 0.2 * se
                        && (yk - lk).abs() < 0.2 * se
                        && (bk - yk).abs() < 0.2 * se,
                    "seed {seed} a{}: burg {bk} yw {yk} ls {lk} se {se}",
                    k + 1
                );
            }
        }
    }
}
