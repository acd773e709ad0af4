//! Overlapping Allan deviation from a cumulative sum, its confidence bounds, and the
//! fit of the IEEE Std 952 noise terms.

use serde::{Deserialize, Serialize};

use super::special::chi2_quantile;

/// One point of an Allan deviation curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AllanPoint {
    /// Averaging time τ = m/rate, s.
    pub tau: f64,
    /// Cluster size m, samples.
    pub m: usize,
    /// Overlapping Allan deviation, units of the input.
    pub adev: f64,
    /// Lower 68.3 % confidence bound.
    pub lo: f64,
    /// Upper 68.3 % confidence bound.
    pub hi: f64,
    /// Equivalent degrees of freedom used for the bounds.
    pub edf: f64,
}

/// Cluster sizes from 1 to `n/10`, `per_decade` per decade, log-spaced and distinct.
pub fn cluster_sizes(n: usize, per_decade: usize) -> Vec<usize> {
    let max = n / 10;
    let mut out: Vec<usize> = Vec::new();
    let mut k = 0;
    loop {
        let m = 10f64.powf(k as f64 / per_decade.max(1) as f64).round() as usize;
        if m > max {
            break;
        }
        if out.last() != Some(&m) {
            out.push(m);
        }
        k += 1;
    }
    out
}

/// Fills `cum` with the running sum of `x − mean(x)` (with a leading 0): the phase of
/// the rate signal in units of samples, from which every τ is an O(N) pass.
pub fn cumulative(x: &[f64], cum: &mut Vec<f64>) {
    let mean = x.iter().sum::<f64>() / x.len().max(1) as f64;
    cum.clear();
    cum.reserve(x.len() + 1);
    cum.push(0.0);
    let mut s = 0.0;
    for v in x {
        s += v - mean;
        cum.push(s);
    }
}

/// Turns `x` itself into its [`cumulative`] sum (one value longer), so a long
/// series needs no second buffer.
pub fn cumulative_in_place(x: &mut Vec<f64>) {
    let mean = x.iter().sum::<f64>() / x.len().max(1) as f64;
    x.reserve_exact(1);
    let mut s = 0.0;
    for v in x.iter_mut() {
        let value = *v;
        *v = s;
        s += value - mean;
    }
    x.push(s);
}

/// Equivalent degrees of freedom of the overlapping Allan variance for white FM noise
/// (Howe, Allan & Barnes 1981; IEEE Std 1139): [3(N−1)/(2m) − 2(N−2)/N]·4m²/(4m² + 5).
pub fn edf_white(n: usize, m: usize) -> f64 {
    let (nf, mf) = (n as f64, m as f64);
    ((3.0 * (nf - 1.0) / (2.0 * mf) - 2.0 * (nf - 2.0) / nf) * 4.0 * mf * mf
        / (4.0 * mf * mf + 5.0))
        .max(1.0)
}

/// Overlapping Allan deviation at cluster sizes `ms` of a rate series whose
/// [`cumulative`] sum is `cum` (N + 1 values), sampled at `rate` Hz:
/// σ²(τ) = Σ_k (c_{k+2m} − 2c_{k+m} + c_k)² / (2 (N + 1 − 2m) m²) (IEEE Std 1554).
/// Sizes with fewer than one term are left out.
pub fn overlapping_adev(cum: &[f64], rate: f64, ms: &[usize]) -> Vec<AllanPoint> {
    let n = cum.len().saturating_sub(1);
    let valid: Vec<usize> = ms
        .iter()
        .copied()
        .filter(|&m| m > 0 && 2 * m <= n)
        .collect();
    let Some(&smallest) = valid.iter().min() else {
        return Vec::new();
    };
    // One pass over the data in blocks serves every τ: a block of the sum stays in
    // cache while each τ reads it, and octave τ share their shifted streams (2m of one
    // is m of the next), so memory is read a few times instead of 3 × (number of τ).
    const BLOCK: usize = 4096;
    let mut sums = vec![0.0; valid.len()];
    let longest = n + 1 - 2 * smallest;
    for k0 in (0..longest).step_by(BLOCK) {
        for (sum, &m) in sums.iter_mut().zip(&valid) {
            let terms = n + 1 - 2 * m;
            if k0 >= terms {
                continue;
            }
            let k1 = (k0 + BLOCK).min(terms);
            *sum += second_difference_energy(
                &cum[k0..k1],
                &cum[k0 + m..k1 + m],
                &cum[k0 + 2 * m..k1 + 2 * m],
            );
        }
    }
    valid
        .iter()
        .zip(sums)
        .map(|(&m, sum)| {
            let terms = n + 1 - 2 * m;
            let adev = (sum / (2.0 * terms as f64 * (m * m) as f64)).sqrt();
            let edf = edf_white(n, m);
            AllanPoint {
                tau: m as f64 / rate,
                m,
                adev,
                lo: adev * (edf / chi2_quantile(0.841_344_746, edf)).sqrt(),
                hi: adev * (edf / chi2_quantile(0.158_655_254, edf)).sqrt(),
                edf,
            }
        })
        .collect()
}

/// Σ (c_i − 2b_i + a_i)² over equally long slices.
fn second_difference_energy(a: &[f64], b: &[f64], c: &[f64]) -> f64 {
    // Four partial sums let the compiler use SIMD lanes (f64 addition is not
    // reassociated on its own).
    let mut acc = [0.0f64; 4];
    let (a4, b4, c4) = (a.chunks_exact(4), b.chunks_exact(4), c.chunks_exact(4));
    let tail = a4.remainder().len();
    for ((x, y), z) in a4.zip(b4).zip(c4) {
        for l in 0..4 {
            let d = z[l] - 2.0 * y[l] + x[l];
            acc[l] += d * d;
        }
    }
    let mut sum = (acc[0] + acc[1]) + (acc[2] + acc[3]);
    for i in a.len() - tail..a.len() {
        let d = c[i] - 2.0 * b[i] + a[i];
        sum += d * d;
    }
    sum
}

/// A noise coefficient read off the Allan curve, with its standard deviation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Coefficient {
    /// Value.
    pub value: f64,
    /// Standard deviation.
    pub sd: f64,
    /// Averaging times used, s.
    pub tau_range: [f64; 2],
}

/// The IEEE Std 952 terms fitted to an Allan curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct AllanFit {
    /// Quantisation noise Q (slope −1, σ = √3·Q/τ), units·s.
    pub quantization: Option<Coefficient>,
    /// Angle/velocity random walk N (slope −½, σ(1 s)), units/√Hz.
    pub random_walk_white: Option<Coefficient>,
    /// Bias instability B = σ at the flattest point / 0.664, units.
    pub bias_instability: Option<Coefficient>,
    /// Rate random walk K (slope +½, σ(3 s)), units/s/√Hz.
    pub rate_random_walk: Option<Coefficient>,
}

impl AllanFit {
    /// The model curve σ(τ) of the fitted terms (IEEE Std 952, eq. C.1 without drift);
    /// a term not fitted counts as zero.
    pub fn model_adev(&self, tau: f64) -> f64 {
        let q = self.quantization.map_or(0.0, |c| c.value);
        let n = self.random_walk_white.map_or(0.0, |c| c.value);
        let b = self.bias_instability.map_or(0.0, |c| c.value);
        let k = self.rate_random_walk.map_or(0.0, |c| c.value);
        (3.0 * q * q / (tau * tau)
            + n * n / tau
            + 2.0 * std::f64::consts::LN_2 / std::f64::consts::PI * b * b
            + k * k * tau / 3.0)
            .sqrt()
    }
}

/// The Allan curves of several columns at the cluster sizes `ms`, the columns split
/// between two threads; each column is turned into its own cumulative sum in place
/// (no second buffer). `progress` is told of each column's samples × τ done.
pub fn curves(
    columns: &mut [Vec<f64>],
    rate: f64,
    ms: &[usize],
    progress: &(dyn Fn(u64) + Sync),
) -> Vec<Vec<AllanPoint>> {
    let curve_of = |x: &mut Vec<f64>| {
        let n = x.len();
        cumulative_in_place(x);
        let curve = overlapping_adev(x, rate, ms);
        progress((ms.len() * n) as u64);
        curve
    };
    let half = columns.len().div_ceil(2);
    let (first, second) = columns.split_at_mut(half);
    std::thread::scope(|scope| {
        let other = scope.spawn(|| second.iter_mut().map(curve_of).collect::<Vec<_>>());
        let mut curves: Vec<_> = first.iter_mut().map(curve_of).collect();
        curves.extend(other.join().expect("the Allan thread does not panic"));
        curves
    })
}

fn slopes(points: &[AllanPoint]) -> Vec<f64> {
    (0..points.len())
        .map(|i| {
            let (a, b) = (i.saturating_sub(1), (i + 1).min(points.len() - 1));
            if a == b {
                return 0.0;
            }
            (points[b].adev / points[a].adev).ln() / (points[b].tau / points[a].tau).ln()
        })
        .collect()
}

/// Weighted mean of ln(σ·g(τ)) over a region, weights = EDF: the coefficient of a line
/// of known slope through the region, and its standard deviation.
fn line_fit(
    points: &[AllanPoint],
    region: &[usize],
    g: impl Fn(f64) -> f64,
) -> Option<Coefficient> {
    if region.is_empty() {
        return None;
    }
    let (mut sw, mut s) = (0.0, 0.0);
    for &i in region {
        let p = points[i];
        sw += p.edf;
        s += p.edf * (p.adev * g(p.tau)).ln();
    }
    let value = (s / sw).exp();
    // ln σ has variance ≈ 1/(2·edf) per point; neighbouring τ share data, so the
    // points are not independent: the spread uses the best single point's EDF.
    let best_edf = region.iter().map(|&i| points[i].edf).fold(0.0, f64::max);
    Some(Coefficient {
        value,
        sd: value / (2.0 * best_edf).sqrt(),
        tau_range: [points[region[0]].tau, points[*region.last().unwrap()].tau],
    })
}

/// Reads the noise terms off an Allan curve: the leading points of local slope < −0.8
/// give Q, the run after them of slope < −0.35 gives N, the points after the curve's
/// minimum of slope > 0.3 give K, and the point of smallest |slope| between the N and
/// K regions gives B (σ/0.664).
pub fn fit(points: &[AllanPoint]) -> AllanFit {
    if points.len() < 3 {
        return AllanFit::default();
    }
    let s = slopes(points);
    let i_min = (0..points.len())
        .min_by(|&a, &b| points[a].adev.total_cmp(&points[b].adev))
        .unwrap_or(0);
    let quant: Vec<usize> = (0..i_min).take_while(|&i| s[i] < -0.8).collect();
    let white: Vec<usize> = (quant.len()..s.len())
        .take_while(|&i| s[i] < -0.35)
        .collect();
    let rrw: Vec<usize> = (i_min + 1..points.len()).filter(|&i| s[i] > 0.3).collect();
    let lo = white.last().or(quant.last()).map_or(0, |&i| i + 1);
    let hi = rrw.first().copied().unwrap_or(s.len());
    let flat = (lo..hi)
        .filter(|&i| i > 0 && i + 1 < s.len())
        .min_by(|&a, &b| s[a].abs().total_cmp(&s[b].abs()));
    AllanFit {
        quantization: line_fit(points, &quant, |t| t / 3f64.sqrt()),
        random_walk_white: line_fit(points, &white, f64::sqrt),
        bias_instability: flat.and_then(|i| {
            (s[i].abs() < 0.25).then(|| {
                let p = points[i];
                Coefficient {
                    value: p.adev / 0.664,
                    sd: p.adev / 0.664 / (2.0 * p.edf).sqrt(),
                    tau_range: [p.tau, p.tau],
                }
            })
        }),
        rate_random_walk: line_fit(points, &rrw, |t| (3.0 / t).sqrt()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The definition, term by term, for small inputs.
    fn brute_force(x: &[f64], m: usize, rate: f64) -> f64 {
        let tau0 = 1.0 / rate;
        let mut phase = vec![0.0];
        for v in x {
            phase.push(phase.last().unwrap() + v * tau0);
        }
        let tau = m as f64 * tau0;
        let n = phase.len();
        let mut s = 0.0;
        for k in 0..n - 2 * m {
            s += (phase[k + 2 * m] - 2.0 * phase[k + m] + phase[k]).powi(2);
        }
        (s / (2.0 * (n - 2 * m) as f64 * tau * tau)).sqrt()
    }

    #[test]
    fn equals_the_definition() {
        let mut state = 12345u64;
        let x: Vec<f64> = (0..1000)
            .map(|i| {
                state = state.wrapping_mul(6364136223846793005).wrapping_add(1);
                ((state >> 11) as f64 / (1u64 << 53) as f64) - 0.5 + 9.8 + 1e-3 * i as f64
            })
            .collect();
        let mut cum = Vec::new();
        cumulative(&x, &mut cum);
        let mut in_place = x.clone();
        cumulative_in_place(&mut in_place);
        assert_eq!(in_place, cum);
        let ms = [1, 2, 3, 5, 10, 50, 100, 333, 500];
        for p in overlapping_adev(&cum, 100.0, &ms) {
            let b = brute_force(&x, p.m, 100.0);
            assert!(
                (p.adev / b - 1.0).abs() < 1e-12,
                "m {}: {} vs {b}",
                p.m,
                p.adev
            );
            assert!(p.lo < p.adev && p.adev < p.hi);
        }
        assert_eq!(overlapping_adev(&cum, 100.0, &[501]).len(), 0);
        assert_eq!(cluster_sizes(1000, 10).last(), Some(&100));
    }
}
