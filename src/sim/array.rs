//! A rigid IMU array on a motion: every sensor reads the specific force at its own
//! position (f + ω̇ × r + ω × (ω × r) in the body frame) and the body's rate, through its
//! mounting rotation and its own error draw.

use nalgebra::{Matrix3, Vector3};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

use super::kinematics::Kinematics;
use super::motions::Motion;
use super::sensor::{Reading, SensorModel, SensorParams, TriadParams};
use super::{STREAM_MOTION, rng};
use crate::sensor::geometry::Geometry;

/// First random stream of the array's sensors (sensor k uses this + k; the shared
/// bias uses the one before).
pub const STREAM_ARRAY: u64 = 1000;

/// One sample of the array.
#[derive(Debug, Clone)]
pub struct ArraySample {
    /// Time, s.
    pub t: f64,
    /// The body origin's exact state.
    pub truth: Kinematics,
    /// True specific force at the body origin, body frame, m/s².
    pub f: Vector3<f64>,
    /// Each sensor's reading, in its own frame.
    pub readings: Vec<Reading>,
}

/// Simulates an array sampled synchronously at a nominal rate.
pub struct ArraySimulator<M: Motion> {
    motion: M,
    geometry: Geometry,
    sensors: Vec<SensorModel>,
    noise: Vec<ChaCha8Rng>,
    /// The shared bias (body frame) and its generator, with `--common-bias`.
    common: Option<(SensorModel, ChaCha8Rng)>,
    g: f64,
    rate: f64,
    index: u64,
}

/// A draw of a fixed offset: the preset's value times a standard normal per axis.
fn drawn(o: [f64; 3], rng: &mut ChaCha8Rng) -> [f64; 3] {
    o.map(|v| v * rng.sample::<f64, _>(StandardNormal))
}

impl<M: Motion> ArraySimulator<M> {
    /// Every sensor of `geometry` with `params`. Independently (the default), each draws
    /// its own offsets (the preset's per axis times a standard normal) and its own bias
    /// processes. With `common_bias`, one bias — the preset's offsets plus its
    /// Gauss–Markov bias, in the body frame — is added to all sensors, which keep their
    /// own white noise, bias random walk and scale errors.
    pub fn new(
        motion: M,
        geometry: Geometry,
        params: &SensorParams,
        rate: f64,
        seed: u64,
        common_bias: bool,
    ) -> Self {
        let mut draws = rng(seed, STREAM_MOTION + STREAM_ARRAY);
        let mut sensors = Vec::with_capacity(geometry.len());
        let mut noise = Vec::with_capacity(geometry.len());
        for k in 0..geometry.len() {
            let mut p = params.clone();
            if common_bias {
                for t in [&mut p.accel, &mut p.gyro] {
                    t.o = [0.0; 3];
                    t.bias_instability = 0.0;
                }
            } else {
                p.accel.o = drawn(p.accel.o, &mut draws);
                p.gyro.o = drawn(p.gyro.o, &mut draws);
            }
            let mut r = rng(seed, STREAM_ARRAY + k as u64);
            sensors.push(SensorModel::new(p, rate, &mut r));
            noise.push(r);
        }
        let common = common_bias.then(|| {
            let bias_only = |t: &TriadParams| TriadParams {
                s: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
                noise_density: 0.0,
                random_walk: 0.0,
                full_scale: 0.0,
                lsb: 0.0,
                ..t.clone()
            };
            let mut p = params.clone();
            p.accel = bias_only(&params.accel);
            p.gyro = bias_only(&params.gyro);
            let mut r = rng(seed, STREAM_ARRAY - 1);
            (SensorModel::new(p, rate, &mut r), r)
        });
        ArraySimulator {
            motion,
            geometry,
            sensors,
            noise,
            common,
            g: params.g,
            rate,
            index: 0,
        }
    }

    /// The motion.
    pub fn motion(&self) -> &M {
        &self.motion
    }

    /// The number of sensors.
    pub fn len(&self) -> usize {
        self.sensors.len()
    }

    /// True for an array without sensors.
    pub fn is_empty(&self) -> bool {
        self.sensors.is_empty()
    }
}

impl<M: Motion> Iterator for ArraySimulator<M> {
    type Item = ArraySample;

    fn next(&mut self) -> Option<ArraySample> {
        let t = self.index as f64 / self.rate;
        if t > self.motion.duration() + 1e-9 {
            return None;
        }
        self.index += 1;
        let dt = 1.0 / self.rate;
        let truth = self.motion.at(t);
        let f = truth.specific_force(self.g);
        let (w, dw) = (truth.w_b, truth.dw_b);
        let (ba, bg) = match &mut self.common {
            Some((model, r)) => {
                let b = model.read(&Vector3::zeros(), &Vector3::zeros(), dt, r).si;
                (
                    Vector3::new(b[0], b[1], b[2]),
                    Vector3::new(b[3], b[4], b[5]),
                )
            }
            None => (Vector3::zeros(), Vector3::zeros()),
        };
        let mut readings = Vec::with_capacity(self.sensors.len());
        for (k, m) in self.geometry.sensors.iter().enumerate() {
            let fk = f + dw.cross(&m.r) + w.cross(&w.cross(&m.r)) + ba;
            let ct: Matrix3<f64> = m.c.matrix().transpose();
            let reading =
                self.sensors[k].read(&(ct * fk), &(ct * (w + bg)), dt, &mut self.noise[k]);
            readings.push(reading);
        }
        Some(ArraySample {
            t,
            truth,
            f,
            readings,
        })
    }
}
