//! Histograms with the expected counts of the fitted normal (thesis fig. 3.6).

use super::moments::Moments;
use super::special::normal_cdf;

/// One bin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bin {
    /// Centre of the bin, units.
    pub centre: f64,
    /// Values that fell in it.
    pub count: u64,
    /// Expected count under the normal with the sample's mean and σ.
    pub expected: f64,
}

/// `bins` equal bins over [min, max] of `x` (one unit wide around a constant column);
/// the maximum falls in the last bin.
///
/// ```
/// use imukit::noise::hist::histogram;
/// let h = histogram(&[0.0, 1.0, 1.0, 2.0], 2);
/// assert_eq!(h.iter().map(|b| b.count).collect::<Vec<_>>(), [1, 3]);
/// assert_eq!(h[0].centre, 0.5);
/// ```
pub fn histogram(x: &[f64], bins: usize) -> Vec<Bin> {
    let bins = bins.max(1);
    let m = Moments::of(x);
    let (lo, hi) = if m.max > m.min {
        (m.min, m.max)
    } else {
        (m.min - 0.5, m.max + 0.5)
    };
    let width = (hi - lo) / bins as f64;
    let mut counts = vec![0u64; bins];
    for v in x {
        let b = (((v - lo) / width) as usize).min(bins - 1);
        counts[b] += 1;
    }
    (0..bins)
        .map(|b| {
            let (a, c) = (lo + b as f64 * width, lo + (b + 1) as f64 * width);
            let expected = if m.std > 0.0 {
                m.n as f64 * (normal_cdf((c - m.mean) / m.std) - normal_cdf((a - m.mean) / m.std))
            } else {
                0.0
            };
            Bin {
                centre: 0.5 * (a + c),
                count: counts[b],
                expected,
            }
        })
        .collect()
}
