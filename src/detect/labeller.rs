//! The stillness labeller: samples in, each sample out again with its statistic and a
//! still/moving label, in order, after a fixed delay.
//!
//! Each sample's statistic is the one of the window centred on it (W samples, Skog et
//! al. 2010; the first and last W/2 samples take the nearest full window's). A sample
//! is still when any window that contains it is — the smallest statistic of the windows
//! centred within W/2 of it is below γ — so that rests keep their edges (a centred
//! window alone calls W/2 still samples moving at each end of every rest). Runs
//! shorter than the minimum still or moving time then take the other label, except the
//! first run. The aided detector re-levels its gravity direction at every still centre.
//!
//! The delay is W samples (W/2 for the centred window, W/2 for the neighbourhood), plus
//! the hysteresis's minimum run when one is set.
//!
//! ```
//! use imukit::detect::labeller::{Config, Labeller, Threshold, WindowLength};
//! use imukit::detect::stats::Detector;
//! use imukit::nav::rest::Rest;
//! use imukit::sensor::Sample;
//! use nalgebra::Vector3;
//!
//! // One second still, one second shaken along x, one second still, at 100 Hz.
//! let noise = |k: usize| 0.01 * (((k * 7919) % 13) as f64 / 6.0 - 1.0);
//! let samples: Vec<Sample> = (0..300)
//!     .map(|k| {
//!         let shake = if (100..200).contains(&k) { 3.0 * (k as f64 * 0.7).sin() } else { 0.0 };
//!         Sample {
//!             t: k as f64 * 0.01,
//!             f: Vector3::new(shake + noise(k), noise(k + 1), 9.80665 + noise(k + 2)),
//!             w: Vector3::new(noise(k + 3), noise(k + 4), noise(k + 5)) * 0.1,
//!         }
//!     })
//!     .collect();
//! let rest = Rest::of(&samples[..100]).unwrap();
//! let config = Config {
//!     detector: Detector::Glrt,
//!     window: WindowLength::Samples(5),
//!     threshold: Threshold::FalseAlarm(1e-3),
//!     ..Config::default()
//! };
//! let mut labeller = Labeller::new(&config, &rest, rest.gyro_bias()).unwrap();
//! let mut labels = Vec::new();
//! for s in &samples {
//!     labeller.push(*s, ());
//!     while let Some(l) = labeller.pop() {
//!         labels.push(l.still);
//!     }
//! }
//! labeller.finish();
//! while let Some(l) = labeller.pop() {
//!     labels.push(l.still);
//! }
//! assert_eq!(labels.len(), 300);
//! assert!(labels[..95].iter().all(|&s| s) && labels[205..].iter().all(|&s| s));
//! assert!(labels[110..190].iter().all(|&s| !s));
//! ```

use std::collections::VecDeque;

use nalgebra::Vector3;

use super::stats::{Detector, Window};
use crate::nav::rest::Rest;
use crate::sensor::Sample;

/// The window's length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WindowLength {
    /// In seconds, turned into samples at the rest's rate.
    Seconds(f64),
    /// In samples.
    Samples(usize),
}

/// How the threshold γ on the statistic is set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Threshold {
    /// γ itself.
    Gamma(f64),
    /// The probability of calling a still window moving (χ², see [`Detector::dof`]).
    FalseAlarm(f64),
}

/// What the labeller is asked to do; unset noise levels come from the rest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Config {
    /// The test statistic.
    pub detector: Detector,
    /// The window.
    pub window: WindowLength,
    /// The threshold.
    pub threshold: Threshold,
    /// Accelerometer white-noise σ per sample, m/s²; `None`: the rest's.
    pub sigma_a: Option<f64>,
    /// Gyroscope white-noise σ per sample, rad/s; `None`: the rest's.
    pub sigma_g: Option<f64>,
    /// Gravity, m/s².
    pub g: f64,
    /// Still runs shorter than this are called moving, s.
    pub min_still: f64,
    /// Moving runs shorter than this are called still, s.
    pub min_move: f64,
}

impl Default for Config {
    /// The glrt over 0.05 s at a false-alarm rate of 10⁻³, noise from the rest.
    fn default() -> Config {
        Config {
            detector: Detector::Glrt,
            window: WindowLength::Seconds(0.05),
            threshold: Threshold::FalseAlarm(1e-3),
            sigma_a: None,
            sigma_g: None,
            g: crate::schema::STANDARD_GRAVITY,
            min_still: 0.0,
            min_move: 0.0,
        }
    }
}

impl Config {
    /// Foot-mounted walking: the glrt over 0.025 s with σₐ = 0.01 m/s², σ_g = 0.1 °/s and
    /// γ = 3·10⁵ (OpenShoe's values, γ raised for the micro-motion of real stances).
    pub fn foot() -> Config {
        Config {
            detector: Detector::Glrt,
            window: WindowLength::Seconds(0.025),
            threshold: Threshold::Gamma(3e5),
            sigma_a: Some(0.01),
            sigma_g: Some(0.1f64.to_radians()),
            ..Config::default()
        }
    }
}

/// Why a labeller cannot start.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum Error {
    /// The noise levels were to come from a rest that is not still.
    #[error(
        "the initial rest is not still (|a| − g = {gravity_error:.3} m/s², rate σ = {rate_sd:.4} rad/s)"
    )]
    NotStill {
        /// Length of the rest, s.
        seconds: f64,
        /// |‖f̄‖ − g| over it, m/s².
        gravity_error: f64,
        /// Its gyro σ, rad/s.
        rate_sd: f64,
    },
}

impl From<Error> for crate::Error {
    fn from(e: Error) -> crate::Error {
        crate::Error::input(e.to_string())
    }
}

/// The settings after the rest: what the windows run with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// The test statistic.
    pub detector: Detector,
    /// Window, samples.
    pub w: usize,
    /// Threshold on the statistic.
    pub gamma: f64,
    /// Accelerometer σ per sample, m/s².
    pub sigma_a: f64,
    /// Gyroscope σ per sample, rad/s.
    pub sigma_g: f64,
    /// Sampling rate of the rest, Hz (1 when it spans no time).
    pub rate: f64,
}

impl Settings {
    /// Resolves `config` against `rest`: noise levels, window in samples, γ. Refuses a
    /// rest that is not still when the noise levels are to come from it.
    pub fn new(config: &Config, rest: &Rest) -> Result<Settings, Error> {
        if config.sigma_a.is_none() && config.sigma_g.is_none() {
            let (gravity_error, rate_sd) = (rest.gravity_error(config.g), rest.sd_g());
            if gravity_error > 0.05 * config.g || rate_sd > 0.05 || rest.sd_a() > 0.5 {
                return Err(Error::NotStill {
                    seconds: rest.duration(),
                    gravity_error,
                    rate_sd,
                });
            }
        }
        let rate = rest.rate().unwrap_or(1.0);
        let w = match config.window {
            WindowLength::Samples(n) => n,
            WindowLength::Seconds(s) => ((s * rate).round() as usize).max(1),
        }
        .max(1);
        let gamma = match config.threshold {
            Threshold::Gamma(g) => g,
            Threshold::FalseAlarm(p) => config.detector.threshold_for_pfa(w, p),
        };
        Ok(Settings {
            detector: config.detector,
            w,
            gamma,
            sigma_a: config.sigma_a.unwrap_or(rest.sd_a()).max(1e-9),
            sigma_g: config.sigma_g.unwrap_or(rest.sd_g()).max(1e-12),
            rate,
        })
    }
}

/// A sample with its label, and whatever the caller attached to it.
#[derive(Debug, Clone, PartialEq)]
pub struct Labelled<P> {
    /// The sample, its rate with the gyro bias removed.
    pub sample: Sample,
    /// The statistic of the window centred on it.
    pub stat: f64,
    /// The smallest statistic of the windows within W/2 of it: the one decided on.
    pub decision_stat: f64,
    /// True when the sample is called still.
    pub still: bool,
    /// The caller's data (the input row, for a filter that writes it back out).
    pub payload: P,
}

/// Labels samples as still or moving, one at a time (see the module documentation).
pub struct Labeller<P> {
    settings: Settings,
    bias: Vector3<f64>,
    window: Window,
    half: usize,
    min_still: usize,
    min_move: usize,
    last_t: Option<f64>,
    started: bool,
    /// Samples waiting for the statistic of the window centred on them.
    pending: VecDeque<Labelled<P>>,
    /// Samples waiting for the statistics of their neighbours.
    around: VecDeque<Labelled<P>>,
    /// Statistics of the last W/2 samples decided.
    recent: VecDeque<f64>,
    /// The current run, held until it is long enough to keep its label.
    held: VecDeque<Labelled<P>>,
    /// Label and length of the current run.
    run: Option<(bool, usize)>,
    first_run: bool,
    ready: VecDeque<Labelled<P>>,
}

impl<P> Labeller<P> {
    /// A labeller for `config`, with noise levels and the first gravity direction from
    /// `rest` and `bias` (rad/s) removed from every rate.
    pub fn new(config: &Config, rest: &Rest, bias: Vector3<f64>) -> Result<Labeller<P>, Error> {
        let settings = Settings::new(config, rest)?;
        let samples = |s: f64| (s * settings.rate).round() as usize;
        Ok(Labeller {
            window: Window::new(
                settings.detector,
                settings.w,
                settings.sigma_a,
                settings.sigma_g,
                config.g,
                rest.mean_f,
            ),
            half: (settings.w - 1) / 2,
            min_still: samples(config.min_still),
            min_move: samples(config.min_move),
            settings,
            bias,
            last_t: None,
            started: false,
            pending: VecDeque::new(),
            around: VecDeque::new(),
            recent: VecDeque::new(),
            held: VecDeque::new(),
            run: None,
            first_run: true,
            ready: VecDeque::new(),
        })
    }

    /// The resolved settings.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// Takes the next sample (in time order) with its payload.
    pub fn push(&mut self, mut sample: Sample, payload: P) {
        sample.w -= self.bias;
        let dt = self.last_t.map_or(0.0, |p| sample.t - p);
        self.last_t = Some(sample.t);
        let stat = self.window.push(sample.f, sample.w, dt);
        self.pending.push_back(Labelled {
            sample,
            stat: 0.0,
            decision_stat: 0.0,
            still: false,
            payload,
        });
        let Some(stat) = stat else { return };
        if !self.started {
            self.started = true;
            // The samples before the first full window's centre take its statistic.
            let early = self.pending.len().saturating_sub(self.half + 1);
            for _ in 0..early {
                let mut p = self.pending.pop_front().expect("counted");
                p.stat = stat;
                self.decide(p);
            }
        }
        if self.pending.len() > self.half {
            let mut c = self.pending.pop_front().expect("non-empty");
            c.stat = stat;
            if stat < self.settings.gamma && self.settings.detector == Detector::Aided {
                self.window.relevel(self.window.mean_acc());
            }
            self.decide(c);
        }
    }

    /// Ends the input: every sample still held becomes ready.
    pub fn finish(&mut self) {
        let last = self.window.statistic();
        while let Some(mut p) = self.pending.pop_front() {
            p.stat = last;
            self.decide(p);
        }
        while !self.around.is_empty() {
            self.decide_front();
        }
        self.release_held();
    }

    /// The next labelled sample, in input order, once it is decided.
    pub fn pop(&mut self) -> Option<Labelled<P>> {
        self.ready.pop_front()
    }

    fn decide(&mut self, s: Labelled<P>) {
        self.around.push_back(s);
        if self.around.len() > self.half {
            self.decide_front();
        }
    }

    fn decide_front(&mut self) {
        let ahead = (self.half + 1).min(self.around.len());
        let min = self
            .recent
            .iter()
            .copied()
            .chain(self.around.iter().take(ahead).map(|s| s.stat))
            .fold(f64::INFINITY, f64::min);
        let mut s = self.around.pop_front().expect("non-empty");
        self.recent.push_back(s.stat);
        if self.recent.len() > self.half {
            self.recent.pop_front();
        }
        s.decision_stat = min;
        s.still = min < self.settings.gamma;
        self.hysteresis(s);
    }

    fn min_len(&self, still: bool) -> usize {
        if still { self.min_still } else { self.min_move }
    }

    fn hysteresis(&mut self, s: Labelled<P>) {
        if let Some((label, len)) = self.run
            && label != s.still
        {
            // The run ends here: too short (and not the first), it takes the other label.
            if len < self.min_len(label) && !self.first_run {
                for h in self.held.iter_mut() {
                    h.still = !label;
                }
            }
            self.first_run = false;
            self.release_held();
            self.run = None;
        }
        let len = self.run.map_or(0, |r| r.1) + 1;
        self.run = Some((s.still, len));
        self.held.push_back(s);
        if len >= self.min_len(self.held.back().expect("pushed").still) {
            self.release_held();
        }
    }

    fn release_held(&mut self) {
        self.ready.extend(self.held.drain(..));
    }
}
