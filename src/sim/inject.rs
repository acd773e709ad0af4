//! Events added to a simulated sensor's output, with their truth: taps (a one-sample
//! impulse of the specific force), vibration (a phone-like tone with harmonics and
//! amplitude modulation on the accelerometer and the gyroscope, and bands of coloured
//! noise) and free fall (the specific force gone: the reading keeps only the sensor's
//! own errors). The motion's truth is unchanged; [`Injection::truth`] lists the events
//! (a noise band is noise, not an event: it is not listed).

use nalgebra::Vector3;
use rand::Rng;
use serde::Serialize;

/// One injected tap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TapSpec {
    /// Time, s (the first sample at or after it takes the impulse).
    pub t: f64,
    /// Impulse, m/s² (sensor frame), added to one sample.
    pub impulse: Vector3<f64>,
}

/// A vibration while it lasts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vibration {
    /// Fundamental frequency, Hz.
    pub freq: f64,
    /// Amplitude of the fundamental on the accelerometer, m/s² (the 2nd and 3rd
    /// harmonics at 1/3 and 1/5 of it).
    pub amp: f64,
    /// Start, s.
    pub start: f64,
    /// End, s.
    pub end: f64,
}

/// Band-limited Gaussian noise while it lasts: a sum of [`BAND_COMPONENTS`] sinusoids
/// of random frequencies in the band and random phases (by the central limit theorem
/// Gaussian, its spectrum flat over the band), a deterministic function of time so
/// jittered sample times see the same process.
#[derive(Debug, Clone, PartialEq)]
pub struct NoiseBand {
    /// RMS on the accelerometer, m/s².
    pub rms: f64,
    /// Start, s.
    pub start: f64,
    /// End, s.
    pub end: f64,
    /// (frequency Hz, phase rad) of each component.
    pub components: Vec<(f64, f64)>,
}

/// Sinusoids in a [`NoiseBand`].
pub const BAND_COMPONENTS: usize = 64;

impl NoiseBand {
    /// A band from `lo` to `hi` Hz of `rms` m/s², from `start` to `end` s, from `rng`.
    pub fn new(lo: f64, hi: f64, rms: f64, start: f64, end: f64, rng: &mut impl Rng) -> Self {
        let components = (0..BAND_COMPONENTS)
            .map(|_| {
                (
                    rng.random_range(lo..=hi),
                    rng.random_range(0.0..std::f64::consts::TAU),
                )
            })
            .collect();
        NoiseBand {
            rms,
            start,
            end,
            components,
        }
    }

    /// The band's value at `t` (m/s²; 0 outside it).
    pub fn at(&self, t: f64) -> f64 {
        if t < self.start || t > self.end {
            return 0.0;
        }
        // Each component of amplitude √(2/K)·rms: the sum's variance is rms².
        let a = self.rms * (2.0 / self.components.len() as f64).sqrt();
        a * self
            .components
            .iter()
            .map(|(f, phase)| (std::f64::consts::TAU * f * t + phase).sin())
            .sum::<f64>()
    }
}

/// A free fall.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeFall {
    /// Start, s.
    pub start: f64,
    /// Duration, s.
    pub duration: f64,
}

/// One row of the event truth (`--truth-events`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TruthEvent {
    /// `tap`, `vibration` or `free_fall`.
    pub kind: &'static str,
    /// Start, s.
    pub start: f64,
    /// End, s.
    pub end: f64,
    /// Taps: ‖impulse‖; vibration: the fundamental's amplitude; m/s².
    pub amplitude: f64,
    /// Vibration: the fundamental, Hz (0 otherwise).
    pub frequency: f64,
}

/// Everything injected into one recording.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Injection {
    /// Taps, in time order.
    pub taps: Vec<TapSpec>,
    /// Vibrations.
    pub vibrations: Vec<Vibration>,
    /// Bands of coloured noise, along the vibration's direction.
    pub bands: Vec<NoiseBand>,
    /// Free falls.
    pub falls: Vec<FreeFall>,
}

/// Adds `a` m/s² along `axis` to the accelerometer of `si`, and its share
/// [`VIBRATION_GYRO_PER_ACC`] to the gyroscope about the next axis.
fn add_along(a: f64, axis: &Vector3<f64>, si: &mut [f64; 6]) {
    for i in 0..3 {
        si[i] += a * axis[i];
        si[3 + i] += a * VIBRATION_GYRO_PER_ACC * axis[(i + 1) % 3];
    }
}

/// Gyroscope amplitude of a vibration per m/s² of its acceleration, rad/s per m/s²
/// (a phone buzzing against a sensor shakes it a little in rotation too).
pub const VIBRATION_GYRO_PER_ACC: f64 = 0.02;
/// Depth of the vibration's amplitude modulation, and its rate (Hz).
const MODULATION: (f64, f64) = (0.3, 0.5);
/// Length of the vibration's raised-cosine ramps, s.
const RAMP: f64 = 0.02;

impl Injection {
    /// `n` taps at random times in [1 s, `duration` − 1 s], at least 0.3 s apart, each of
    /// `amplitude` m/s² in a random direction, from `rng`.
    pub fn random_taps(
        n: usize,
        duration: f64,
        amplitude: f64,
        rng: &mut impl Rng,
    ) -> Vec<TapSpec> {
        let (lo, hi) = (1.0, (duration - 1.0).max(1.0));
        let mut times: Vec<f64> = Vec::with_capacity(n);
        let mut tries = 0;
        while times.len() < n && tries < 100 * n.max(1) {
            tries += 1;
            let t = rng.random_range(lo..=hi);
            if times.iter().all(|s| (s - t).abs() >= 0.3) {
                times.push(t);
            }
        }
        times.sort_by(f64::total_cmp);
        times
            .into_iter()
            .map(|t| TapSpec {
                t,
                impulse: crate::sim::random_unit(rng) * amplitude,
            })
            .collect()
    }

    /// Taps at the given times, `amplitude` m/s² in random directions from `rng`.
    pub fn taps_at(times: &[f64], amplitude: f64, rng: &mut impl Rng) -> Vec<TapSpec> {
        let mut v: Vec<TapSpec> = times
            .iter()
            .map(|&t| TapSpec {
                t,
                impulse: crate::sim::random_unit(rng) * amplitude,
            })
            .collect();
        v.sort_by(|a, b| a.t.total_cmp(&b.t));
        v
    }

    /// True when nothing is injected.
    pub fn is_empty(&self) -> bool {
        self.taps.is_empty()
            && self.vibrations.is_empty()
            && self.bands.is_empty()
            && self.falls.is_empty()
    }

    /// Adds the events to a reading `si` (ax ay az m/s², gx gy gz rad/s) of the sample at
    /// `t` s, after `prev_t` (the previous sample's time), whose true specific force is
    /// `f` (sensor frame); `axis` is the vibration's direction (unit).
    pub fn apply(
        &self,
        t: f64,
        prev_t: f64,
        f: &Vector3<f64>,
        axis: &Vector3<f64>,
        si: &mut [f64; 6],
    ) {
        for fall in &self.falls {
            if t >= fall.start && t < fall.start + fall.duration {
                for i in 0..3 {
                    si[i] -= f[i];
                }
            }
        }
        // Taps are in time order: only those after the previous sample can fall here.
        let from = self.taps.partition_point(|tap| tap.t <= prev_t);
        for tap in self.taps[from..].iter().take_while(|tap| tap.t <= t) {
            for (v, d) in si.iter_mut().zip(tap.impulse.iter()) {
                *v += d;
            }
        }
        for v in &self.vibrations {
            if t < v.start || t > v.end {
                continue;
            }
            let ramp = |x: f64| 0.5 - 0.5 * (std::f64::consts::PI * (x / RAMP).min(1.0)).cos();
            let envelope = ramp(t - v.start) * ramp(v.end - t);
            let w = 2.0 * std::f64::consts::PI * v.freq * t;
            let tone = w.sin() + (2.0 * w).sin() / 3.0 + (3.0 * w).sin() / 5.0;
            let m = 1.0 + MODULATION.0 * (2.0 * std::f64::consts::PI * MODULATION.1 * t).sin();
            let a = v.amp * envelope * m * tone;
            add_along(a, axis, si);
        }
        for b in &self.bands {
            add_along(b.at(t), axis, si);
        }
    }

    /// The event truth, in time order.
    pub fn truth(&self) -> Vec<TruthEvent> {
        let mut rows: Vec<TruthEvent> = self
            .taps
            .iter()
            .map(|t| TruthEvent {
                kind: "tap",
                start: t.t,
                end: t.t,
                amplitude: t.impulse.norm(),
                frequency: 0.0,
            })
            .chain(self.vibrations.iter().map(|v| TruthEvent {
                kind: "vibration",
                start: v.start,
                end: v.end,
                amplitude: v.amp,
                frequency: v.freq,
            }))
            .chain(self.falls.iter().map(|f| TruthEvent {
                kind: "free_fall",
                start: f.start,
                end: f.start + f.duration,
                amplitude: 0.0,
                frequency: 0.0,
            }))
            .collect();
        rows.sort_by(|a, b| a.start.total_cmp(&b.start));
        rows
    }
}
