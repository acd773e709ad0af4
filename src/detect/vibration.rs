//! Vibration and free fall.
//!
//! Vibration: a short-time spectrum of the specific force (1 s Hann windows, half
//! overlapping, the three axes' power summed). A window vibrates when a bin above
//! `min_freq` (15 Hz: above a body's motion and its gait harmonics) stands `min_ratio` times
//! above the median of the 16 bins around it (its own noise floor: a broad motion
//! spectrum rises with its neighbours, a tone does not; a tone of amplitude A in white
//! noise of σ per sample gives a ratio of about 33 A²/σ² at 1 s); the strongest such
//! bin is the tone's fundamental.
//! The frequency is refined by a parabola through the log powers of the peak and its
//! neighbours (a few hundredths of a bin for a Hann window), the amplitude from the
//! fitted peak. Consecutive vibrating windows at one frequency (within 5 %) are one
//! event, if there are at least two of them.
//!
//! Free fall: the specific force's norm under `max_g` times g for at least
//! `min_duration` (a knock during the fall does not split it); the drop height g·T²/2.

use rustfft::FftPlanner;
use rustfft::num_complex::Complex;

/// Bins either side of a bin that make its background.
const NEIGHBOURS: usize = 8;

/// Settings of [`find_vibrations`] and [`find_free_falls`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VibrationOptions {
    /// Window length, s.
    pub window: f64,
    /// Lowest frequency that counts as vibration, Hz.
    pub min_freq: f64,
    /// Peak power over the median power that makes a window vibrate.
    pub min_ratio: f64,
    /// Free fall: largest ‖a‖ as a fraction of g.
    pub max_g: f64,
    /// Free fall: shortest duration, s (0.1 s: a 5 cm drop; a vigorous hand motion
    /// passes near zero g for tens of ms).
    pub min_duration: f64,
}

impl Default for VibrationOptions {
    fn default() -> Self {
        VibrationOptions {
            window: 1.0,
            min_freq: 15.0,
            min_ratio: 20.0,
            max_g: 0.2,
            min_duration: 0.1,
        }
    }
}

/// A vibration found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Found {
    /// First and last sample index.
    pub first: usize,
    /// Last sample index.
    pub last: usize,
    /// Dominant frequency, Hz (the median over its windows).
    pub frequency: f64,
    /// Amplitude of that tone, m/s² (the median over its windows).
    pub amplitude: f64,
}

/// The vibrations of a recording of specific force `acc` (m/s², sensor frame) sampled
/// every `dt` s.
pub fn find_vibrations(acc: &[[f64; 3]], dt: f64, o: &VibrationOptions) -> Vec<Found> {
    let len = ((o.window / dt).round() as usize).max(16);
    if acc.len() < len || dt <= 0.0 {
        return Vec::new();
    }
    let hop = len / 2;
    let fft = FftPlanner::new().plan_fft_forward(len);
    let hann: Vec<f64> = (0..len)
        .map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / len as f64).cos())
        .collect();
    let gain: f64 = hann.iter().sum();
    let df = 1.0 / (len as f64 * dt);
    let lo = ((o.min_freq / df).ceil() as usize).max(1);
    let hi = len / 2;
    if lo + 3 >= hi {
        return Vec::new();
    }
    // Per window: (first sample, frequency, amplitude) when it vibrates.
    let mut windows: Vec<(usize, Option<(f64, f64)>)> = Vec::new();
    let mut buf = vec![Complex::new(0.0, 0.0); len];
    let mut power = vec![0.0; hi];
    for start in (0..=acc.len() - len).step_by(hop) {
        power.iter_mut().for_each(|p| *p = 0.0);
        for axis in 0..3 {
            let mean = acc[start..start + len].iter().map(|a| a[axis]).sum::<f64>() / len as f64;
            for (i, b) in buf.iter_mut().enumerate() {
                *b = Complex::new((acc[start + i][axis] - mean) * hann[i], 0.0);
            }
            fft.process(&mut buf);
            for (p, b) in power.iter_mut().zip(&buf) {
                *p += b.norm_sqr();
            }
        }
        // Each bin against the median of its neighbourhood (its peak's own bins left
        // out): a tone stands out of it, a body's broad low-frequency hump does not.
        let (mut k, mut best) = (0, 0.0f64);
        let mut near = Vec::with_capacity(2 * NEIGHBOURS);
        for i in lo..hi {
            near.clear();
            let (a, b) = (
                i.saturating_sub(NEIGHBOURS).max(1),
                (i + NEIGHBOURS + 1).min(hi),
            );
            near.extend((a..b).filter(|j| j.abs_diff(i) > 1).map(|j| power[j]));
            if near.len() < 4 {
                continue;
            }
            near.sort_by(f64::total_cmp);
            let background = near[near.len() / 2];
            // Of the bins that stand out, the strongest: the fundamental, not a
            // harmonic that stands out as far from a cleaner background.
            if power[i] > o.min_ratio * background && power[i] > best {
                (k, best) = (i, power[i]);
            }
        }
        let vibrating = best > 0.0 && k > lo && k + 1 < hi;
        let tone = vibrating.then(|| {
            // A neighbour of exactly zero power (a noise-free tone on a bin) would be −∞.
            let ln = |p: f64| p.max(f64::MIN_POSITIVE).ln();
            let (a, b, c) = (ln(power[k - 1]), ln(power[k]), ln(power[k + 1]));
            let denom = a - 2.0 * b + c;
            let shift = if denom < 0.0 {
                (0.5 * (a - c) / denom).clamp(-0.5, 0.5)
            } else {
                0.0
            };
            let log_peak = b - 0.25 * (a - c) * shift;
            ((k as f64 + shift) * df, 2.0 * log_peak.exp().sqrt() / gain)
        });
        windows.push((start, tone));
    }
    let mut out: Vec<Found> = Vec::new();
    let mut run: Vec<(usize, f64, f64)> = Vec::new();
    let close = |run: &mut Vec<(usize, f64, f64)>, out: &mut Vec<Found>| {
        // One window alone is not a vibration (a knock's ringing, a burst of motion).
        if run.len() < 2 {
            run.clear();
            return;
        }
        let median = |mut v: Vec<f64>| {
            v.sort_by(f64::total_cmp);
            v[v.len() / 2]
        };
        // A window vibrates when about half of it does: the event runs from the first
        // window's first quarter to the last one's last.
        out.push(Found {
            first: run[0].0 + len / 4,
            last: run[run.len() - 1].0 + len - 1 - len / 4,
            frequency: median(run.iter().map(|r| r.1).collect()),
            amplitude: median(run.iter().map(|r| r.2).collect()),
        });
        run.clear();
    };
    for (start, tone) in windows {
        match tone {
            Some((f, a)) if run.last().is_none_or(|r| (f / r.1 - 1.0).abs() < 0.05) => {
                run.push((start, f, a))
            }
            Some((f, a)) => {
                close(&mut run, &mut out);
                run.push((start, f, a));
            }
            None => close(&mut run, &mut out),
        }
    }
    close(&mut run, &mut out);
    out
}

/// The free falls of a recording: sample times `t` (s) and the specific force's norm
/// `norm` (m/s²), gravity `g`: (first, last) sample indices.
pub fn find_free_falls(
    t: &[f64],
    norm: &[f64],
    g: f64,
    o: &VibrationOptions,
) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut k = 0;
    let n = t.len().min(norm.len());
    while k < n {
        if norm[k] >= o.max_g * g {
            k += 1;
            continue;
        }
        let first = k;
        while k < n && norm[k] < o.max_g * g {
            k += 1;
        }
        let last = k - 1;
        match out.last_mut() {
            // A knock during a fall interrupts it for a sample or two: still one fall.
            Some((_, end)) if first <= *end + 3 => *end = last,
            _ => out.push((first, last)),
        }
    }
    let dt = crate::sensor::mean_interval(&t[..n]).unwrap_or(0.0);
    out.retain(|&(first, last)| t[last] - t[first] + dt >= o.min_duration);
    out
}
