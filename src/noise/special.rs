//! Distribution functions the tests need: normal, chi-square.

use statrs::function::{erf, gamma};

/// Standard normal CDF Φ(x).
pub fn normal_cdf(x: f64) -> f64 {
    0.5 * erf::erfc(-x / std::f64::consts::SQRT_2)
}

/// Upper tail P(χ²_k > x) of the chi-square distribution with `k` degrees of freedom.
pub fn chi2_sf(x: f64, k: f64) -> f64 {
    if x <= 0.0 {
        return 1.0;
    }
    gamma::gamma_ur(k / 2.0, x / 2.0)
}

/// The `p` quantile of χ²_k (lower tail), by bisection on the CDF.
pub fn chi2_quantile(p: f64, k: f64) -> f64 {
    let cdf = |x: f64| 1.0 - chi2_sf(x, k);
    let (mut lo, mut hi) = (0.0, k.max(1.0));
    while cdf(hi) < p {
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if cdf(mid) < p {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo < 1e-12 * hi {
            break;
        }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_values() {
        assert!((normal_cdf(1.96) - 0.975002).abs() < 1e-6);
        assert!((chi2_sf(3.841459, 1.0) - 0.05).abs() < 1e-6);
        assert!((chi2_sf(5.991465, 2.0) - 0.05).abs() < 1e-6);
        assert!((chi2_quantile(0.95, 10.0) - 18.307038).abs() < 1e-5);
    }
}
