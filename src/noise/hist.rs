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
/// the maximum falls in the last bin. Quantised data (values on a lattice of step q,
/// see [`quantisation_step`]) get bins of a whole number of levels, centred on levels,
/// their edges half-way between levels, so that no bin holds one level more than its
/// neighbour: at most `bins` of them.
///
/// ```
/// use imukit::noise::hist::histogram;
/// let h = histogram(&[0.0, 1.0, 1.0, 2.0, 2.5], 2);
/// assert_eq!(h.iter().map(|b| b.count).collect::<Vec<_>>(), [3, 2]);
/// assert_eq!(h[0].centre, 0.625);
/// // Counts 0, 1, 2, 3: one level per bin, each bin centred on its level.
/// let h = histogram(&[0.0, 1.0, 1.0, 2.0, 3.0, 3.0].repeat(3), 10);
/// assert_eq!(h.iter().map(|b| b.centre).collect::<Vec<_>>(), [0.0, 1.0, 2.0, 3.0]);
/// assert_eq!(h.iter().map(|b| b.count).collect::<Vec<_>>(), [3, 6, 3, 6]);
/// ```
pub fn histogram(x: &[f64], bins: usize) -> Vec<Bin> {
    let bins = bins.max(1);
    let m = Moments::of(x);
    let (lo, width, bins) = match quantisation_step(x) {
        Some(q) => {
            let levels = ((m.max - m.min) / q).round() as usize + 1;
            let per_bin = levels.div_ceil(bins);
            let bins = levels.div_ceil(per_bin);
            // Centre the run of bins on the levels' span: the spare levels of the last
            // bin, if any, split on both sides (whole levels, so edges stay half-way).
            let spare = ((bins * per_bin - levels) / 2) as f64;
            (m.min - (0.5 + spare) * q, per_bin as f64 * q, bins)
        }
        None if m.max > m.min => (m.min, (m.max - m.min) / bins as f64, bins),
        None => (m.min - 0.5, 1.0 / bins as f64, bins),
    };
    let mut counts = vec![0u64; bins];
    for v in x {
        let b = (((v - lo) / width).max(0.0) as usize).min(bins - 1);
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

/// `bins` of `x` (from [`histogram`]) continued on the same grid with empty bins up to
/// `len`, so that columns with fewer levels than bins share one table.
pub fn pad(bins: &mut Vec<Bin>, x: &[f64], len: usize) {
    let (Some(first), Some(last)) = (bins.first().copied(), bins.last().copied()) else {
        return;
    };
    let width = if bins.len() > 1 {
        bins[1].centre - first.centre
    } else {
        1.0
    };
    let m = Moments::of(x);
    for k in 1..=len.saturating_sub(bins.len()) {
        let centre = last.centre + k as f64 * width;
        let (a, c) = (centre - 0.5 * width, centre + 0.5 * width);
        let expected = if m.std > 0.0 {
            m.n as f64 * (normal_cdf((c - m.mean) / m.std) - normal_cdf((a - m.mean) / m.std))
        } else {
            0.0
        };
        bins.push(Bin {
            centre,
            count: 0,
            expected,
        });
    }
}

/// The quantisation step of `x`, units: Some(q) when every value lies on a lattice
/// offset + k·q (to 1e-6 q) with at least two levels and at most a quarter as many
/// distinct values as samples (raw counts, or counts scaled by a calibration); None for
/// continuous data.
///
/// ```
/// use imukit::noise::hist::quantisation_step;
/// let counts: Vec<f64> = (0..100).map(|i| 0.25 + 0.5 * f64::from(i % 7)).collect();
/// assert_eq!(quantisation_step(&counts), Some(0.5));
/// let smooth: Vec<f64> = (0..100).map(|i| f64::from(i).sin()).collect();
/// assert_eq!(quantisation_step(&smooth), None);
/// ```
pub fn quantisation_step(x: &[f64]) -> Option<f64> {
    let mut v: Vec<f64> = x.iter().copied().filter(|v| v.is_finite()).collect();
    if v.len() < 8 {
        return None;
    }
    v.sort_by(f64::total_cmp);
    v.dedup();
    if v.len() < 2 || v.len() * 4 > x.len() {
        return None;
    }
    let span = v[v.len() - 1] - v[0];
    // Distinct values closer than rounding are one level.
    let gaps: Vec<f64> = v
        .windows(2)
        .map(|w| w[1] - w[0])
        .filter(|g| *g > 1e-9 * span)
        .collect();
    let q = gaps.iter().copied().fold(f64::INFINITY, f64::min);
    let on_lattice = |g: f64| {
        let k = (g / q).round();
        k >= 1.0 && (g - k * q).abs() <= 1e-6 * q * k.max(1.0)
    };
    (q.is_finite() && gaps.iter().all(|&g| on_lattice(g))).then_some(q)
}
