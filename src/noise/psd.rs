//! Power spectral density by Welch's method (Hann window, 50 % overlap, one-sided).

use rustfft::FftPlanner;
use rustfft::num_complex::Complex;

/// One-sided PSD (units²/Hz) at frequencies k·rate/len for k = 0..=len/2, averaged over
/// Hann-windowed segments of `len` samples overlapping by half; the mean of each segment
/// is removed. Returns (frequencies in Hz, densities).
pub fn welch(x: &[f64], rate: f64, len: usize) -> (Vec<f64>, Vec<f64>) {
    let len = len.min(x.len()).max(8) & !1;
    let window: Vec<f64> = (0..len)
        .map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / len as f64).cos())
        .collect();
    let u: f64 = window.iter().map(|w| w * w).sum();
    let fft = FftPlanner::new().plan_fft_forward(len);
    let mut buf = vec![Complex::new(0.0, 0.0); len];
    let mut acc = vec![0.0; len / 2 + 1];
    let step = len / 2;
    let mut segments = 0usize;
    let mut start = 0usize;
    while start + len <= x.len() {
        let seg = &x[start..start + len];
        let mean = seg.iter().sum::<f64>() / len as f64;
        for (b, (v, w)) in buf.iter_mut().zip(seg.iter().zip(&window)) {
            *b = Complex::new((v - mean) * w, 0.0);
        }
        fft.process(&mut buf);
        for (a, b) in acc.iter_mut().zip(&buf) {
            *a += b.norm_sqr();
        }
        segments += 1;
        start += step;
    }
    let scale = 1.0 / (rate * u * segments.max(1) as f64);
    let last = acc.len() - 1;
    let psd: Vec<f64> = acc
        .iter()
        .enumerate()
        .map(|(k, a)| a * scale * if k == 0 || k == last { 1.0 } else { 2.0 })
        .collect();
    let freqs = (0..acc.len())
        .map(|k| k as f64 * rate / len as f64)
        .collect();
    (freqs, psd)
}

/// White-noise density N (units/√Hz, σ = N·√rate) from a one-sided PSD: N = √(S̄/2),
/// with S̄ the mean density between 10 % and 40 % of the sample rate.
pub fn white_density(freqs: &[f64], psd: &[f64], rate: f64) -> f64 {
    let band: Vec<f64> = freqs
        .iter()
        .zip(psd)
        .filter(|(f, _)| **f >= 0.1 * rate && **f <= 0.4 * rate)
        .map(|(_, p)| *p)
        .collect();
    (band.iter().sum::<f64>() / band.len().max(1) as f64 / 2.0).sqrt()
}
