//! Finding the initial rest in the data: the longest still stretch that starts within
//! the first seconds of a record, judged against the record's own noise floor, so that
//! a 3 s, 12 s or 50 s rest is used whole and a first second that is not quite still is
//! left out. A forced length is taken as asked, and checked.
//!
//! The record is cut into windows of ~0.1 s. Each window's accelerometer and gyroscope
//! variances (summed over the axes) are compared with the noise floor — the 10th
//! percentile of the windows seen so far, a level the quiet windows of any record with
//! rests reach — and its mean rate with the rate of the quietest windows (a turn at a
//! constant rate has no variance, but a mean far from the bias). A window is still when
//! both variances are within [`FinderConfig::ratio`] of the floor and its mean rate is
//! within five per-sample σ of the bias. The rest is the longest run of still windows
//! that starts before [`FinderConfig::max_start`] and whose mean specific force is
//! within 5 % of g.
//!
//! ```
//! use imukit::nav::finder::{FinderConfig, RestFinder};
//! use imukit::sensor::Sample;
//! use nalgebra::Vector3;
//!
//! // 0.5 s of fidgeting, 7 s still, then shaking, at 100 Hz, with a little noise.
//! let noise = |k: usize| 0.01 * (((k * 7919) % 13) as f64 / 6.0 - 1.0);
//! let mut finder = RestFinder::new(FinderConfig::default());
//! for k in 0..2000 {
//!     let t = k as f64 * 0.01;
//!     let shake = if t < 0.5 || t > 7.5 { 2.0 * (t * 40.0).sin() } else { 0.0 };
//!     let f = Vector3::new(shake + noise(k), noise(k + 3), 9.80665 + noise(k + 5));
//!     let w = Vector3::new(noise(k + 1), noise(k + 2), noise(k + 4)) * 0.1;
//!     if finder.push(Sample { t, f, w }) {
//!         break;
//!     }
//! }
//! let found = finder.finish();
//! let rest = found.rest.unwrap();
//! assert!((rest.start - 0.5).abs() <= 0.1 && (rest.end - 7.5).abs() <= 0.1);
//! ```

use nalgebra::Vector3;

pub use super::found::{Found, NoiseFloor, RestWarning};
use super::rest::Rest;
use crate::sensor::Sample;
use crate::sensor::stillness::{Floor, FloorRule, WindowStats};

/// The largest gyro bias a rest may show, rad/s (8.6 °/s; the MPU-9250's zero-rate
/// output is within ±5 °/s).
pub const MAX_BIAS: f64 = 0.15;

/// How the initial rest is found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FinderConfig {
    /// Window of the stillness test, s.
    pub window: f64,
    /// The rest must start within this many seconds of the first sample.
    pub max_start: f64,
    /// A longer rest is cut at this length, s (memory: the rest is held).
    pub max_length: f64,
    /// The shortest still run that counts as a rest, s.
    pub min_length: f64,
    /// A window is quiet while its variances stay under this many times the floor;
    /// the rest's first and last windows must be quiet.
    pub ratio: f64,
    /// Inside a rest, windows may reach this many times the floor (a bump of the table,
    /// a breath) without ending it.
    pub tolerance: f64,
    /// Gravity, m/s².
    pub g: f64,
    /// A forced length, s: the rest is the first this many seconds, checked.
    pub forced: Option<f64>,
}

impl Default for FinderConfig {
    /// Windows of 0.1 s, a rest starting in the first 10 s, at least 0.3 s long and
    /// at most 120 s, its windows within 12× the floor and its ends within 4×.
    fn default() -> FinderConfig {
        FinderConfig {
            window: 0.1,
            max_start: 10.0,
            max_length: 120.0,
            min_length: 0.3,
            ratio: 4.0,
            tolerance: 12.0,
            g: crate::schema::STANDARD_GRAVITY,
            forced: None,
        }
    }
}

/// The initial rest of a record held whole.
pub fn find(samples: &[Sample], config: FinderConfig) -> Found {
    let mut finder = RestFinder::new(config);
    for s in samples {
        if finder.push(*s) {
            break;
        }
    }
    finder.finish()
}

#[derive(Debug, Clone, Copy)]
struct Window {
    /// First sample index.
    start: usize,
    var_a: f64,
    var_g: f64,
    mean_w: Vector3<f64>,
    mean_f: Vector3<f64>,
}

/// The finder, fed one sample at a time.
#[derive(Debug, Clone)]
pub struct RestFinder {
    config: FinderConfig,
    samples: Vec<Sample>,
    /// Samples per window, once the rate is known.
    w: Option<usize>,
    windows: Vec<Window>,
    done: bool,
}

impl RestFinder {
    /// A finder with `config`.
    pub fn new(config: FinderConfig) -> RestFinder {
        RestFinder {
            config,
            samples: Vec::new(),
            w: None,
            windows: Vec::new(),
            done: false,
        }
    }

    /// The samples pushed so far.
    pub fn samples(&self) -> &[Sample] {
        &self.samples
    }

    /// Takes the next sample; true once the rest is decided (more samples are not needed).
    pub fn push(&mut self, s: Sample) -> bool {
        if self.done {
            return true;
        }
        self.samples.push(s);
        let span = s.t - self.samples[0].t;
        let w = match self.w {
            Some(w) => w,
            None if span >= self.config.window => {
                let w = self.samples.len().max(8);
                self.w = Some(w);
                w
            }
            None => return false,
        };
        if self.samples.len().is_multiple_of(w) {
            let start = self.samples.len() - w;
            self.windows.push(window(&self.samples[start..], start));
            self.done = match self.config.forced {
                // The floor comes from the first seconds too, not from the forced rest alone.
                Some(forced) => span >= forced && span >= self.config.max_start,
                None => span >= self.config.max_length || self.decided(span),
            };
        }
        self.done
    }

    /// Whether no run that could still grow starts before the limit.
    fn decided(&self, span: f64) -> bool {
        if span < self.config.max_start + self.config.window {
            return false;
        }
        let Some(floor) = floor(&self.windows) else {
            return false;
        };
        let last = self.windows.len() - 1;
        if !self.calm(&self.windows[last], &floor) {
            return true;
        }
        // A run still open at the end: does it start within the limit?
        let t0 = self.samples[0].t;
        !self
            .runs(&floor)
            .iter()
            .any(|&(a, _)| self.samples[self.windows[a].start].t - t0 <= self.config.max_start)
    }

    /// A window that may be inside a rest: variances within the tolerance, mean rate
    /// near the bias.
    fn calm(&self, w: &Window, floor: &Floor) -> bool {
        let k = self.config.tolerance;
        w.var_a <= k * floor.var_a
            && w.var_g <= k * floor.var_g
            && (w.mean_w - floor.bias).norm() <= 5.0 * floor.sd_g() + 0.005
    }

    /// A window still enough to begin or end a rest.
    fn still(&self, w: &Window, floor: &Floor) -> bool {
        let k = self.config.ratio;
        w.var_a <= k * floor.var_a
            && w.var_g <= k * floor.var_g
            && (w.mean_w - floor.bias).norm() <= 5.0 * floor.sd_g()
    }

    /// The runs of calm windows whose mean specific force stays put, trimmed to their
    /// first and last still windows, as window index ranges.
    fn runs(&self, floor: &Floor) -> Vec<(usize, usize)> {
        let w = self.w.unwrap_or(1) as f64;
        let tol_f = 6.0 * floor.sd_a() / w.sqrt() + 0.05;
        let mut out = Vec::new();
        let mut i = 0;
        while i < self.windows.len() {
            if !self.calm(&self.windows[i], floor) {
                i += 1;
                continue;
            }
            // The run's orientation must stay put: the window means' spread on every
            // axis within the tolerance (a slowly building acceleration drifts out).
            let (mut lo, mut hi) = (self.windows[i].mean_f, self.windows[i].mean_f);
            let mut j = i;
            while j + 1 < self.windows.len() {
                let next = &self.windows[j + 1];
                let (l, h) = (lo.inf(&next.mean_f), hi.sup(&next.mean_f));
                if !self.calm(next, floor) || (h - l).max() > tol_f {
                    break;
                }
                (lo, hi) = (l, h);
                j += 1;
            }
            let (mut a, mut b) = (i, j);
            while a <= b && !self.still(&self.windows[a], floor) {
                a += 1;
            }
            while b > a && !self.still(&self.windows[b], floor) {
                b -= 1;
            }
            if a <= b && self.still(&self.windows[a], floor) {
                out.push((a, b));
            }
            i = j + 1;
        }
        out
    }

    /// Decides with the samples pushed so far.
    pub fn finish(&mut self) -> Found {
        self.done = true;
        if self.samples.is_empty() {
            return self.whole(None, None);
        }
        let floor = floor(&self.windows);
        if let Some(forced) = self.config.forced {
            return self.forced(forced, floor);
        }
        let Some(fl) = floor else {
            return self.whole(None, None);
        };
        let t0 = self.samples[0].t;
        let mut best: Option<(usize, usize)> = None;
        for (i, j) in self.runs(&fl) {
            let (a, b) = (self.windows[i].start, self.window_end(j));
            let starts_early = self.samples[a].t - t0 <= self.config.max_start;
            let long = self.samples[b - 1].t - self.samples[a].t >= self.config.min_length;
            let g_like = (self.mean_norm(i, j) - self.config.g).abs() <= 0.05 * self.config.g;
            // A MEMS gyro's bias is a few °/s at most: faster is a turn at a steady rate.
            let unturned = self.mean_rate(i, j).norm() <= MAX_BIAS;
            if starts_early && long && g_like && unturned && best.is_none_or(|(x, y)| b - a > y - x)
            {
                best = Some((a, b));
            }
        }
        match best {
            Some((a, b)) => {
                // A first second or two that are not quite still are ordinary; later is not.
                let late = (self.samples[a].t - t0 > 2.0).then_some(RestWarning::StartsLate {
                    start: self.samples[a].t - t0,
                });
                self.found(a..b, floor, late)
            }
            None => {
                let end = self.first_seconds(1.0);
                let seconds = self.samples[end - 1].t - t0;
                self.found(0..end, floor, Some(RestWarning::NoneFound { seconds }))
            }
        }
    }

    fn forced(&self, seconds: f64, floor: Option<Floor>) -> Found {
        let end = self.first_seconds(seconds);
        let warning = floor.and_then(|fl| {
            let w = self.w.unwrap_or(1);
            let inside = || self.windows.iter().filter(|x| x.start + w <= end);
            let moving = inside().find(|w| !self.calm(w, &fl))?;
            let ratio = inside()
                .map(|w| (w.var_a / fl.var_a).max(w.var_g / fl.var_g))
                .fold(0.0, f64::max);
            Some(RestWarning::NotStill {
                from: self.samples[moving.start].t,
                ratio,
            })
        });
        self.found(0..end, floor, warning)
    }

    fn whole(&self, floor: Option<Floor>, warning: Option<RestWarning>) -> Found {
        self.found(0..self.samples.len(), floor, warning)
    }

    fn found(
        &self,
        range: std::ops::Range<usize>,
        floor: Option<Floor>,
        warning: Option<RestWarning>,
    ) -> Found {
        Found {
            rest: Rest::of(&self.samples[range.clone()]),
            range,
            floor: floor.map(|f| NoiseFloor {
                sd_a: (f.var_a / 3.0).sqrt(),
                sd_g: (f.var_g / 3.0).sqrt(),
                bias: f.bias,
            }),
            warning,
        }
    }

    fn window_end(&self, j: usize) -> usize {
        self.windows
            .get(j + 1)
            .map_or(self.samples.len(), |w| w.start)
            .min(self.windows[j].start + self.w.unwrap_or(1))
    }

    fn mean_rate(&self, i: usize, j: usize) -> Vector3<f64> {
        let n = (j - i + 1) as f64;
        self.windows[i..=j]
            .iter()
            .map(|w| w.mean_w)
            .sum::<Vector3<f64>>()
            / n
    }

    fn mean_norm(&self, i: usize, j: usize) -> f64 {
        let n = (j - i + 1) as f64;
        (self.windows[i..=j]
            .iter()
            .map(|w| w.mean_f)
            .sum::<Vector3<f64>>()
            / n)
            .norm()
    }

    /// The number of samples in the first `seconds` (the first at or past it included).
    fn first_seconds(&self, seconds: f64) -> usize {
        let t0 = self.samples[0].t;
        self.samples
            .iter()
            .position(|s| s.t - t0 >= seconds)
            .map_or(self.samples.len(), |i| i + 1)
    }
}

/// The windows' floor: 10th percentiles of the variances (at least 1e-10 m²/s⁴ and
/// 1e-14 rad²/s²), and the bias: the mean rate of the quiet windows that turn least.
fn floor(windows: &[Window]) -> Option<Floor> {
    if windows.len() < 3 {
        return None;
    }
    let stats: Vec<WindowStats> = windows
        .iter()
        .map(|w| WindowStats {
            var_a: w.var_a,
            var_g: w.var_g,
            mean_w: w.mean_w,
        })
        .collect();
    let rule = FloorRule {
        percentile: 0.1,
        least: [1e-10, 1e-14],
        rate_slack: 0.005,
        max_bias: MAX_BIAS,
    };
    Floor::of(&stats, &stats, &rule)
}

fn window(s: &[Sample], start: usize) -> Window {
    let n = s.len() as f64;
    let mean_f = s.iter().map(|x| x.f).sum::<Vector3<f64>>() / n;
    let mean_w = s.iter().map(|x| x.w).sum::<Vector3<f64>>() / n;
    let var = |m: &Vector3<f64>, x: &dyn Fn(&Sample) -> Vector3<f64>| {
        s.iter().map(|v| (x(v) - m).norm_squared()).sum::<f64>() / (n - 1.0).max(1.0)
    };
    Window {
        start,
        var_a: var(&mean_f, &|v| v.f),
        var_g: var(&mean_w, &|v| v.w),
        mean_w,
        mean_f,
    }
}
