//! Autocorrelation and the Ljung–Box whiteness test.

use super::normality::TestResult;
use super::special::chi2_sf;

/// Sample autocorrelation ρ_k = Σ (x_i − x̄)(x_{i+k} − x̄) / Σ (x_i − x̄)² for k = 0..=lags.
pub fn autocorrelation(x: &[f64], lags: usize) -> Vec<f64> {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let d: Vec<f64> = x.iter().map(|v| v - mean).collect();
    let c0: f64 = d.iter().map(|v| v * v).sum();
    (0..=lags.min(n.saturating_sub(1)))
        .map(|k| {
            if c0 == 0.0 {
                return if k == 0 { 1.0 } else { 0.0 };
            }
            d[..n - k]
                .iter()
                .zip(&d[k..])
                .map(|(a, b)| a * b)
                .sum::<f64>()
                / c0
        })
        .collect()
}

/// Ljung–Box: Q = N(N+2) Σ_{k=1..h} ρ_k²/(N−k), χ²_h under white noise (Ljung & Box 1978).
pub fn ljung_box(rho: &[f64], n: usize, h: usize) -> TestResult {
    let nf = n as f64;
    let h = h.min(rho.len().saturating_sub(1));
    let q = nf
        * (nf + 2.0)
        * (1..=h)
            .map(|k| rho[k] * rho[k] / (nf - k as f64))
            .sum::<f64>();
    TestResult {
        statistic: q,
        p_value: chi2_sf(q, h as f64),
    }
}

/// Share of lags 1..=L whose |ρ_k| exceeds 1.96/√N (about 5 % for white noise).
pub fn share_outside_band(rho: &[f64], n: usize) -> f64 {
    let band = 1.96 / (n as f64).sqrt();
    let lags = rho.len().saturating_sub(1);
    if lags == 0 {
        return 0.0;
    }
    rho[1..].iter().filter(|r| r.abs() > band).count() as f64 / lags as f64
}
