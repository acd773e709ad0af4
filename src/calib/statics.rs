//! Static intervals of a calibration recording, from the accelerometer and the
//! gyroscope both, against noise floors estimated from the recording itself.
//!
//! The record is cut into windows of [`StaticConfig::window`]. A window is still when
//! its accelerometer and gyroscope variances (summed over the axes) are within `k` times
//! their floors — the 10th percentile over all windows, reached by the quiet windows of
//! any recording that is mostly holds — and its mean rate is within five per-sample σ of
//! the bias (the mean rate of the quiet windows that turn least): a turn about the
//! vertical axis leaves the accelerometer still, not the gyroscope. Runs of still
//! windows at least [`StaticConfig::min_static`] long are the intervals; consecutive
//! ones whose gravity directions agree within [`StaticConfig::merge_deg`] are merged
//! (a hold split by a bump). Works in raw counts as in SI units: every level is
//! relative to the recording's own.

use nalgebra::Vector3;

use super::intervals::Interval;
use crate::sensor::stillness::{Floor, FloorRule, WindowStats};

/// How the intervals are found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticConfig {
    /// Window of the stillness test, s.
    pub window: f64,
    /// Shortest interval kept, s.
    pub min_static: f64,
    /// Consecutive intervals closer than this in gravity direction are one, degrees.
    pub merge_deg: f64,
    /// The noise floors from the first this many seconds only (a known initial rest),
    /// instead of the whole recording.
    pub floor_span: Option<f64>,
    /// The accelerometer columns are raw counts (gravity directions are taken from the
    /// centre of the means, [`super::orient::centre`]).
    pub raw: bool,
}

impl Default for StaticConfig {
    /// Windows of 0.1 s, intervals of at least 1 s, merged within 2°.
    fn default() -> StaticConfig {
        StaticConfig {
            window: 0.1,
            min_static: 1.0,
            merge_deg: 2.0,
            floor_span: None,
            raw: false,
        }
    }
}

/// Intervals closer than this, s, may be one hold split by a bump.
pub const MERGE_GAP: f64 = 1.0;

#[derive(Debug, Clone, Copy)]
struct Window {
    start: usize,
    end: usize,
    var_a: f64,
    var_g: f64,
    mean_w: Vector3<f64>,
}

/// The windows of a recording and their floors, ready to be thresholded.
#[derive(Debug, Clone)]
pub struct Windows {
    windows: Vec<Window>,
    floor_a: f64,
    floor_g: f64,
    bias: Vector3<f64>,
}

fn column_means(cols: [&[f64]; 3], a: usize, b: usize) -> Vector3<f64> {
    let n = (b - a) as f64;
    Vector3::from_fn(|i, _| cols[i][a..b].iter().sum::<f64>() / n)
}

fn variance(cols: [&[f64]; 3], a: usize, b: usize, m: &Vector3<f64>) -> f64 {
    let n = (b - a) as f64;
    (0..3)
        .map(|i| {
            cols[i][a..b]
                .iter()
                .map(|v| (v - m[i]).powi(2))
                .sum::<f64>()
        })
        .sum::<f64>()
        / (n - 1.0).max(1.0)
}

/// Σ q²/12 over the axes, q the smallest step between consecutive samples: the variance
/// quantisation alone gives a still window when the noise is below one step (a floor of
/// zero would make every flip of the last bit motion).
fn quantisation_variance(cols: [&[f64]; 3]) -> f64 {
    cols.iter()
        .map(|c| {
            let q = c
                .windows(2)
                .map(|w| (w[1] - w[0]).abs())
                .filter(|d| *d > 0.0)
                .fold(f64::INFINITY, f64::min);
            if q.is_finite() { q * q / 12.0 } else { 0.0 }
        })
        .sum()
}

impl Windows {
    /// The windows of samples at times `t` (s), with the gyroscope when there is one.
    pub fn new(
        t: &[f64],
        accel: [&[f64]; 3],
        gyro: Option<[&[f64]; 3]>,
        config: &StaticConfig,
    ) -> Windows {
        let rate = crate::sensor::sample_rate(t).unwrap_or(1.0);
        let w = ((config.window * rate).round() as usize).max(4);
        let n = t.len();
        let windows: Vec<Window> = (0..n / w)
            .map(|k| {
                let (a, b) = (k * w, (k + 1) * w);
                let mf = column_means(accel, a, b);
                let (var_g, mean_w) = match gyro {
                    Some(g) => {
                        let mw = column_means(g, a, b);
                        (variance(g, a, b, &mw), mw)
                    }
                    None => (0.0, Vector3::zeros()),
                };
                Window {
                    start: a,
                    end: b,
                    var_a: variance(accel, a, b, &mf),
                    var_g,
                    mean_w,
                }
            })
            .collect();
        let stats = |w: &Window| WindowStats {
            var_a: w.var_a,
            var_g: w.var_g,
            mean_w: w.mean_w,
        };
        let all: Vec<WindowStats> = windows.iter().map(stats).collect();
        let reference: Vec<WindowStats> = match config.floor_span {
            Some(span) => windows
                .iter()
                .filter(|w| t[w.end - 1] - t[0] <= span)
                .map(stats)
                .collect(),
            None => Vec::new(),
        };
        let rule = FloorRule {
            // With a known rest the median of its windows; else the 10th percentile of all.
            percentile: if reference.is_empty() { 0.1 } else { 0.5 },
            least: [
                quantisation_variance(accel).max(1e-300),
                gyro.map_or(0.0, quantisation_variance).max(1e-300),
            ],
            rate_slack: 0.0,
            max_bias: f64::INFINITY,
        };
        let reference = if reference.is_empty() {
            &all
        } else {
            &reference
        };
        let floor = Floor::of(reference, &all, &rule).unwrap_or(Floor {
            var_a: 0.0,
            var_g: 0.0,
            bias: Vector3::zeros(),
        });
        Windows {
            windows,
            floor_a: floor.var_a,
            floor_g: floor.var_g,
            bias: floor.bias,
        }
    }

    /// The recording's accelerometer noise floor: σ per sample, mean over the axes.
    pub fn sd_a(&self) -> f64 {
        (self.floor_a / 3.0).sqrt()
    }

    /// The recording's gyroscope noise floor: σ per sample, mean over the axes.
    pub fn sd_g(&self) -> f64 {
        (self.floor_g / 3.0).sqrt()
    }

    fn still(&self, w: &Window, k: f64) -> bool {
        w.var_a <= k * self.floor_a
            && w.var_g <= k * self.floor_g
            && (w.mean_w - self.bias).norm() <= 5.0 * self.sd_g()
    }

    /// The static intervals at `k` times the floors.
    pub fn intervals(
        &self,
        t: &[f64],
        accel: [&[f64]; 3],
        gyro: Option<[&[f64]; 3]>,
        k: f64,
        config: &StaticConfig,
    ) -> Vec<Interval> {
        let mut runs: Vec<(usize, usize)> = Vec::new();
        let mut i = 0;
        while i < self.windows.len() {
            if !self.still(&self.windows[i], k) {
                i += 1;
                continue;
            }
            let a = self.windows[i].start;
            while i < self.windows.len() && self.still(&self.windows[i], k) {
                i += 1;
            }
            let b = self.windows[i - 1].end;
            // The first and last windows may hold the slow start or end of a move (a
            // smooth move begins with almost no acceleration): dropped where the run is
            // long enough to spare them.
            let w = self.windows[i - 1].end - self.windows[i - 1].start;
            let (a, b) = if b - a > 4 * w {
                (a + w, b - w)
            } else {
                (a, b)
            };
            if t[b - 1] - t[a] >= config.min_static {
                runs.push((a, b));
            }
        }
        let pieces: Vec<Interval> = runs
            .into_iter()
            .map(|(a, b)| Interval::over(t, accel, gyro, a, b))
            .collect();
        let centre = super::orient::centre(&pieces, config.raw);
        let mut out: Vec<Interval> = Vec::new();
        for next in pieces {
            if let Some(last) = out.last_mut() {
                // A hold split by a bump: same direction, a short gap (a full turn
                // returns to the same direction too, after seconds).
                let angle = (Vector3::from(last.accel) - centre)
                    .angle(&(Vector3::from(next.accel) - centre));
                if angle.to_degrees() < config.merge_deg && next.t_start - last.t_end <= MERGE_GAP {
                    *last = merge(last, &next);
                    continue;
                }
            }
            out.push(next);
        }
        out
    }
}

/// Two intervals of the same orientation as one: the span of both, means weighted by
/// their lengths.
fn merge(a: &Interval, b: &Interval) -> Interval {
    let (na, nb) = (a.samples as f64, b.samples as f64);
    let w = |x: [f64; 3], y: [f64; 3]| std::array::from_fn(|i| (x[i] * na + y[i] * nb) / (na + nb));
    Interval {
        start: a.start,
        end: b.end,
        samples: a.samples + b.samples,
        t_start: a.t_start,
        t_end: b.t_end,
        accel: w(a.accel, b.accel),
        gyro: w(a.gyro, b.gyro),
    }
}
