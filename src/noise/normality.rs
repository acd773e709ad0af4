//! Normality tests: Jarque–Bera and Anderson–Darling (mean and variance estimated).

use serde::{Deserialize, Serialize};

use super::moments::Moments;
use super::special::{chi2_sf, normal_cdf};

/// A test statistic and its p-value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TestResult {
    /// The statistic.
    pub statistic: f64,
    /// Probability of a statistic at least this large under the null hypothesis.
    pub p_value: f64,
}

/// Jarque–Bera: JB = N/6 (g₁² + g₂²/4), asymptotically χ²₂ (Jarque & Bera 1987).
pub fn jarque_bera(m: &Moments) -> TestResult {
    let n = m.n as f64;
    let jb = n / 6.0 * (m.skewness.powi(2) + m.excess_kurtosis.powi(2) / 4.0);
    TestResult {
        statistic: jb,
        p_value: chi2_sf(jb, 2.0),
    }
}

/// Anderson–Darling for normality with estimated mean and variance: A² on the sorted
/// standardised values, A*² = A²(1 + 0.75/N + 2.25/N²) and its p-value from
/// D'Agostino & Stephens (1986), table 4.9. `scratch` is reused for the sorted copy.
pub fn anderson_darling(x: &[f64], m: &Moments, scratch: &mut Vec<f64>) -> TestResult {
    let n = x.len();
    if m.std == 0.0 || n < 8 {
        return TestResult {
            statistic: f64::NAN,
            p_value: f64::NAN,
        };
    }
    scratch.clear();
    scratch.extend(x.iter().map(|v| (v - m.mean) / m.std));
    scratch.sort_unstable_by(f64::total_cmp);
    let nf = n as f64;
    let mut s = 0.0;
    for i in 0..n {
        let lo = normal_cdf(scratch[i]).clamp(1e-300, 1.0 - 1e-16);
        let hi = normal_cdf(scratch[n - 1 - i]).clamp(1e-300, 1.0 - 1e-16);
        s += (2.0 * i as f64 + 1.0) * (lo.ln() + (1.0 - hi).ln());
    }
    let a2 = -nf - s / nf;
    let a = a2 * (1.0 + 0.75 / nf + 2.25 / (nf * nf));
    let p = if a >= 0.6 {
        (1.2937 - 5.709 * a + 0.0186 * a * a).exp()
    } else if a >= 0.34 {
        (0.9177 - 4.279 * a - 1.38 * a * a).exp()
    } else if a >= 0.2 {
        1.0 - (-8.318 + 42.796 * a - 59.938 * a * a).exp()
    } else {
        1.0 - (-13.436 + 101.14 * a - 223.73 * a * a).exp()
    };
    TestResult {
        statistic: a2,
        p_value: p.clamp(0.0, 1.0),
    }
}
