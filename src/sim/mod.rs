//! Simulation: reference motions with exact ground truth, and the sensor error model.
//!
//! A [`Simulator`] walks a [`Motion`] at the sample times of a
//! [`SampleClock`] and reads each true state through a
//! [`SensorModel`]. Every random choice comes from one seed,
//! in separate streams for the sensor noise, the clock and the motion.

pub mod array;
pub mod clock;
pub mod inject;
pub mod kinematics;
pub mod motions;
pub mod profile;
pub mod sensor;
pub mod truth;

use nalgebra::Vector3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use clock::SampleClock;
use kinematics::Kinematics;
use motions::Motion;
use sensor::{Reading, SensorModel, SensorParams};

/// Random-number stream of the sensor noise.
pub const STREAM_NOISE: u64 = 1;
/// Random-number stream of the sample clock.
pub const STREAM_CLOCK: u64 = 2;
/// Random-number stream of motion choices (orientations of `multipos`).
pub const STREAM_MOTION: u64 = 3;
/// Random-number stream of injected events (tap times and directions); the next one
/// draws the vibration's direction.
pub const STREAM_EVENTS: u64 = 4;

/// A seeded generator for one stream.
pub fn rng(seed: u64, stream: u64) -> ChaCha8Rng {
    let mut r = ChaCha8Rng::seed_from_u64(seed);
    r.set_stream(stream);
    r
}

/// A direction uniform on the sphere (rejection sampling in the unit ball).
pub fn random_unit(rng: &mut impl rand::Rng) -> Vector3<f64> {
    loop {
        let v = Vector3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        let n = v.norm();
        if n > 0.1 && n <= 1.0 {
            return v / n;
        }
    }
}

/// One simulated sample: its time, the truth, and the reading.
#[derive(Debug, Clone, Copy)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// Interval since the previous sample (the nominal interval for the first), ms.
    pub dt_ms: f64,
    /// Exact state.
    pub truth: Kinematics,
    /// True specific force in the sensor frame, m/s².
    pub f: Vector3<f64>,
    /// What the sensor reported.
    pub reading: Reading,
}

/// Iterates the samples of a motion read by a sensor, in constant memory.
pub struct Simulator<M: Motion> {
    motion: M,
    sensor: SensorModel,
    clock: SampleClock,
    noise: ChaCha8Rng,
    timing: ChaCha8Rng,
    rate: f64,
    index: u64,
    elapsed_us: i64,
    t: f64,
    dt_ms: f64,
    end: f64,
}

impl<M: Motion> Simulator<M> {
    /// Simulates `motion` at `rate` Hz with `params`, from `seed`.
    pub fn new(motion: M, params: SensorParams, rate: f64, seed: u64) -> Self {
        let mut noise = rng(seed, STREAM_NOISE);
        let clock = SampleClock::new(rate, params.jitter);
        let sensor = SensorModel::new(params, rate, &mut noise);
        let end = motion.duration();
        Simulator {
            motion,
            sensor,
            dt_ms: clock.nominal_ms(),
            clock,
            noise,
            timing: rng(seed, STREAM_CLOCK),
            rate,
            index: 0,
            elapsed_us: 0,
            t: 0.0,
            end,
        }
    }

    /// The motion.
    pub fn motion(&self) -> &M {
        &self.motion
    }

    /// The sensor parameters.
    pub fn params(&self) -> &SensorParams {
        self.sensor.params()
    }
}

impl<M: Motion> Iterator for Simulator<M> {
    type Item = Sample;

    fn next(&mut self) -> Option<Sample> {
        if self.index > 0 {
            if self.clock.jittered() {
                let us = self.clock.next_us(&mut self.timing);
                self.elapsed_us += us;
                self.t = self.elapsed_us as f64 / 1e6;
                self.dt_ms = us as f64 / 1e3;
            } else {
                self.t = self.index as f64 / self.rate;
            }
        }
        self.index += 1;
        if self.t > self.end + 1e-9 {
            return None;
        }
        let truth = self.motion.at(self.t);
        let g = self.sensor.params().g;
        let f = truth.specific_force(g);
        // The biases evolve over the interval to the next sample; the nominal one is
        // used here, since the next interval is drawn only when that sample comes.
        let dt = self.clock.nominal_ms() * 1e-3;
        let reading = self.sensor.read(&f, &truth.w_b, dt, &mut self.noise);
        Some(Sample {
            t: self.t,
            dt_ms: self.dt_ms,
            truth,
            f,
            reading,
        })
    }
}
