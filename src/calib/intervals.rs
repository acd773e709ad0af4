//! Static-interval detection for multi-position calibration (Tedaldi, Pretto &
//! Menegatti, ICRA 2014): the norm of the per-axis accelerometer variance over a
//! window, against a multiple of its value over an initial still period.

use serde::Serialize;

/// One static interval: sample indices `[start, end)` and its averages.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Interval {
    /// First sample.
    pub start: usize,
    /// One past the last sample.
    pub end: usize,
    /// Start time, s.
    pub t_start: f64,
    /// End time, s.
    pub t_end: f64,
    /// Mean accelerometer output, input units.
    pub accel: [f64; 3],
    /// Mean gyroscope output, input units (zero when the input has no gyroscope).
    pub gyro: [f64; 3],
}

/// Per-sample detector value: ‖(var ax, var ay, var az)‖ over a centred window of
/// `2·half + 1` samples (shortened at the ends), in O(N) from running sums.
pub fn variance_norm(accel: [&[f64]; 3], half: usize) -> Vec<f64> {
    let n = accel[0].len();
    let mut out = vec![0.0; n];
    for axis in accel {
        let mean = axis.iter().sum::<f64>() / n.max(1) as f64;
        let mut s1 = vec![0.0; n + 1];
        let mut s2 = vec![0.0; n + 1];
        for (i, v) in axis.iter().enumerate() {
            let d = v - mean;
            s1[i + 1] = s1[i] + d;
            s2[i + 1] = s2[i] + d * d;
        }
        for (i, o) in out.iter_mut().enumerate() {
            let (a, b) = (i.saturating_sub(half), (i + half + 1).min(n));
            let m = (b - a) as f64;
            let mu = (s1[b] - s1[a]) / m;
            let var = ((s2[b] - s2[a]) / m - mu * mu).max(0.0);
            *o += var * var;
        }
    }
    out.iter_mut().for_each(|v| *v = v.sqrt());
    out
}

/// The detector's value over the first `init` samples taken as one block: the
/// reference a threshold multiplier scales.
pub fn init_level(accel: [&[f64]; 3], init: usize) -> f64 {
    let init = init.clamp(2, accel[0].len());
    accel
        .iter()
        .map(|a| {
            let x = &a[..init];
            let m = x.iter().sum::<f64>() / init as f64;
            let var = x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / init as f64;
            var * var
        })
        .sum::<f64>()
        .sqrt()
}

/// Runs of samples with `detector < threshold` lasting at least `min_len` samples,
/// with their mean accelerometer and gyroscope outputs.
pub fn static_intervals(
    t: &[f64],
    accel: [&[f64]; 3],
    gyro: Option<[&[f64]; 3]>,
    detector: &[f64],
    threshold: f64,
    min_len: usize,
) -> Vec<Interval> {
    let mut out = Vec::new();
    let mut i = 0;
    let n = detector.len();
    while i < n {
        if detector[i] >= threshold {
            i += 1;
            continue;
        }
        let start = i;
        while i < n && detector[i] < threshold {
            i += 1;
        }
        if i - start >= min_len.max(2) {
            let mean = |x: &[f64]| x[start..i].iter().sum::<f64>() / (i - start) as f64;
            out.push(Interval {
                start,
                end: i,
                t_start: t[start],
                t_end: t[i - 1],
                accel: accel.map(mean),
                gyro: gyro.map_or([0.0; 3], |g| g.map(mean)),
            });
        }
    }
    out
}
