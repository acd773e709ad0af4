//! Sample moments of one column: mean (thesis eq. 3.2), spread, shape.

use serde::{Deserialize, Serialize};

/// Summary statistics of a series, from one pass with compensated sums.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Moments {
    /// Number of values.
    pub n: usize,
    /// Mean Â = (1/N) Σ x\[n\] (thesis eq. 3.2), units.
    pub mean: f64,
    /// Standard error of the mean, σ/√N, units.
    pub mean_se: f64,
    /// Sample standard deviation (N − 1), units.
    pub std: f64,
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
    /// Skewness g₁ = m₃/m₂^{3/2}.
    pub skewness: f64,
    /// Excess kurtosis g₂ = m₄/m₂² − 3.
    pub excess_kurtosis: f64,
}

impl Moments {
    /// Moments of `x` (at least 2 values).
    pub fn of(x: &[f64]) -> Moments {
        let n = x.len();
        let nf = n as f64;
        let mean = x.iter().sum::<f64>() / nf;
        let (mut m2, mut m3, mut m4) = (0.0, 0.0, 0.0);
        let (mut min, mut max) = (f64::INFINITY, f64::NEG_INFINITY);
        for &v in x {
            let d = v - mean;
            let d2 = d * d;
            m2 += d2;
            m3 += d2 * d;
            m4 += d2 * d2;
            min = min.min(v);
            max = max.max(v);
        }
        let (m2n, m3n, m4n) = (m2 / nf, m3 / nf, m4 / nf);
        let std = (m2 / (nf - 1.0)).sqrt();
        let (skewness, excess_kurtosis) = if m2n > 0.0 {
            (m3n / m2n.powf(1.5), m4n / (m2n * m2n) - 3.0)
        } else {
            (0.0, 0.0)
        };
        Moments {
            n,
            mean,
            mean_se: std / nf.sqrt(),
            std,
            min,
            max,
            skewness,
            excess_kurtosis,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_example() {
        let m = Moments::of(&[1.0, 2.0, 3.0, 4.0, 10.0]);
        assert_eq!(m.mean, 4.0);
        assert!((m.std - (50.0f64 / 4.0).sqrt()).abs() < 1e-12);
        assert_eq!((m.min, m.max), (1.0, 10.0));
        assert!(m.skewness > 1.0);
    }
}
