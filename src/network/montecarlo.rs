//! A Monte Carlo check of the error budget: N co-located sensors held level and still
//! for the horizon, simulated with the noise model, fused, and integrated by
//! imu-integrate's strapdown from the true initial state without aiding.

use nalgebra::{UnitQuaternion, Vector3};
use rand::Rng;
use rand_distr::StandardNormal;

use super::budget::NoiseModel;
use super::fuse::{Noise, Readings, fuse};
use crate::nav::strapdown::{Method, Strapdown};
use crate::sensor::Geometry;
use crate::sensor::{AccelRange, GyroRange};
use crate::sim::array::ArraySimulator;
use crate::sim::motions::StaticPose;
use crate::sim::rng;
use crate::sim::sensor::{Preset, SensorParams};

/// What to simulate.
#[derive(Debug, Clone, Copy)]
pub struct Config {
    /// The sensors' noise model.
    pub model: NoiseModel,
    /// Number of sensors.
    pub n: usize,
    /// Horizon, s.
    pub horizon: f64,
    /// Sampling rate, Hz.
    pub rate: f64,
    /// Number of runs.
    pub runs: usize,
    /// Seed of the first run (run i uses seed + i).
    pub seed: u64,
    /// Gravity, m/s².
    pub g: f64,
}

/// The sensor of one run: white noise, bias random walks, and residual offsets of σ
/// b_a, b_g — drawn per sensor by the array simulator, or once per run when shared.
fn params(c: &Config, run_seed: u64) -> SensorParams {
    let mut p = SensorParams::preset(Preset::Ideal, AccelRange::G16, GyroRange::Dps2000, c.g);
    let m = &c.model;
    let mut draws = rng(run_seed, 7);
    let mut offset = |b: f64| -> [f64; 3] {
        if m.shared_bias {
            std::array::from_fn(|_| b * draws.sample::<f64, _>(StandardNormal))
        } else {
            [b; 3]
        }
    };
    p.accel.noise_density = m.na;
    p.accel.random_walk = m.ka;
    p.accel.o = offset(m.ba);
    p.gyro.noise_density = m.ng;
    p.gyro.random_walk = m.kg;
    p.gyro.o = offset(m.bg);
    p
}

/// The horizontal position errors (x and y of every run) after the horizon, m.
pub fn position_errors(c: &Config) -> Vec<f64> {
    let geometry =
        Geometry::preset(&format!("point:{}", c.n.max(1)), None).expect("point:N is a preset");
    let root = c.rate.sqrt();
    let noise = Noise::uniform(
        geometry.len(),
        (c.model.na * root).max(1e-12),
        (c.model.ng * root).max(1e-12),
    );
    let mut out = Vec::with_capacity(2 * c.runs);
    for run in 0..c.runs {
        let seed = c.seed + run as u64;
        let motion = StaticPose {
            q: UnitQuaternion::identity(),
            duration: c.horizon,
        };
        let sim = ArraySimulator::new(
            motion,
            geometry.clone(),
            &params(c, seed),
            c.rate,
            seed,
            c.model.shared_bias,
        );
        let mut nav = Strapdown::new(Method::Quadratic, c.g, UnitQuaternion::identity(), false);
        let mut y = Readings {
            accel: vec![None; geometry.len()],
            gyro: vec![None; geometry.len()],
        };
        let mut p = Vector3::zeros();
        for s in sim {
            for (k, r) in s.readings.iter().enumerate() {
                y.accel[k] = Some(Vector3::new(r.si[0], r.si[1], r.si[2]));
                y.gyro[k] = Some(Vector3::new(r.si[3], r.si[4], r.si[5]));
            }
            let e = fuse(&geometry, &noise, &y).expect("every sensor is read");
            p = nav.step(s.t, e.s, e.w).p;
        }
        out.push(p.x);
        out.push(p.y);
    }
    out
}

/// The root mean square of `v`.
pub fn rms(v: &[f64]) -> f64 {
    (v.iter().map(|x| x * x).sum::<f64>() / v.len().max(1) as f64).sqrt()
}
