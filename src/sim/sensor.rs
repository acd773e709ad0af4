//! The sensor error model (thesis 3.2): a stateful [`SensorModel`] that turns the true
//! specific force and rate into what an IMU with the parameters of
//! [`SensorParams`] reports.
//!
//! Each triad outputs V = S⁻¹A + O + b(t) + w, i.e. the thesis's A = S(V − O)
//! (eq. 3.3) plus a drifting bias and white noise:
//! - w: white noise of density N (units/√Hz); discrete σ = N·√rate (the Kalibr convention);
//! - b(t) = b_GM + b_RW: a first-order Gauss–Markov bias (steady-state σ_B, correlation
//!   time τ) and a random walk of density K (units/s/√Hz, "rate random walk");
//! - then saturation at ±full scale and quantisation to the LSB of the range.

use nalgebra::{Matrix3, Vector3};
use rand::Rng;
use rand_distr::StandardNormal;

pub use crate::sensor::{Preset, SensorParams, TriadParams};

/// The running state of one triad's errors.
#[derive(Debug, Clone)]
struct TriadState {
    s_inv: Matrix3<f64>,
    o: Vector3<f64>,
    sigma: f64,
    gm: Vector3<f64>,
    rw: Vector3<f64>,
}

/// A stateful sensor: turns true specific force and rate into what the IMU reports.
#[derive(Debug, Clone)]
pub struct SensorModel {
    params: SensorParams,
    accel: TriadState,
    gyro: TriadState,
}

/// One simulated reading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reading {
    /// ax ay az (m/s²) and gx gy gz (rad/s), after saturation and quantisation.
    pub si: [f64; 6],
    /// True where that value hit the full scale.
    pub saturated: [bool; 6],
}

fn normal3(rng: &mut impl Rng) -> Vector3<f64> {
    Vector3::new(
        rng.sample(StandardNormal),
        rng.sample(StandardNormal),
        rng.sample(StandardNormal),
    )
}

impl SensorModel {
    /// A sensor with `params`, sampled at nominal `rate` Hz; the stationary
    /// Gauss–Markov biases are drawn from `rng`.
    pub fn new(params: SensorParams, rate: f64, rng: &mut impl Rng) -> Self {
        let state = |t: &TriadParams, rng: &mut _| TriadState {
            s_inv: Matrix3::from_fn(|i, j| t.s[i][j])
                .try_inverse()
                .expect("S was checked to be invertible"),
            o: Vector3::from(t.o),
            sigma: t.noise_density * rate.sqrt(),
            gm: normal3(rng) * t.bias_instability,
            rw: Vector3::zeros(),
        };
        let accel = state(&params.accel, rng);
        let gyro = state(&params.gyro, rng);
        SensorModel {
            params,
            accel,
            gyro,
        }
    }

    /// The parameters.
    pub fn params(&self) -> &SensorParams {
        &self.params
    }

    /// Reads true specific force `f` (m/s²) and rate `w` (rad/s), then lets the biases
    /// evolve over `dt` s to the next sample. Draws 18 normals from `rng` per call, always,
    /// so changing one noise term leaves the others' realisations unchanged.
    pub fn read(
        &mut self,
        f: &Vector3<f64>,
        w: &Vector3<f64>,
        dt: f64,
        rng: &mut impl Rng,
    ) -> Reading {
        let mut si = [0.0; 6];
        let mut saturated = [false; 6];
        for (k, (state, params, truth)) in [
            (&mut self.accel, &self.params.accel, f),
            (&mut self.gyro, &self.params.gyro, w),
        ]
        .into_iter()
        .enumerate()
        {
            let white = normal3(rng);
            let v = state.s_inv * truth + state.o + state.gm + state.rw + white * state.sigma;
            for i in 0..3 {
                let mut x = v[i];
                if params.full_scale > 0.0 && x.abs() >= params.full_scale {
                    x = params.full_scale.copysign(x);
                    saturated[3 * k + i] = true;
                }
                if params.lsb > 0.0 {
                    // Counts of a signed 16-bit converter, times the LSB, the way imu-capture converts.
                    // `+ 0.0` turns −0 into +0, as an integer count has no sign of zero.
                    let counts = (x / params.lsb).round().clamp(-32768.0, 32767.0) + 0.0;
                    x = counts * params.lsb;
                }
                si[3 * k + i] = x;
            }
            let phi = (-dt / params.bias_tau).exp();
            state.gm = state.gm * phi
                + normal3(rng) * (params.bias_instability * (1.0 - phi * phi).sqrt());
            state.rw += normal3(rng) * (params.random_walk * dt.sqrt());
        }
        Reading { si, saturated }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sensor::{AccelRange, GyroRange};
    use rand::SeedableRng;

    #[test]
    fn thesis_values_in_the_mpu9250_preset() {
        let p = SensorParams::preset(Preset::Mpu9250, AccelRange::G2, GyroRange::Dps250, 9.80665);
        assert_eq!(p.accel.s[0][0], 1.0928);
        assert_eq!(p.accel.s[1][2], p.accel.s[2][1]);
        assert!((p.accel.o[0] - (-158.9248 * 9.80665 / 16384.0)).abs() < 1e-12);
        assert!((p.gyro.o[1] - (-167.16 / 131.0f64).to_radians()).abs() < 1e-12);
        let back = SensorParams::from_json(&serde_json::to_string(&p).unwrap(), "x").unwrap();
        assert_eq!(back, p);
    }

    #[test]
    fn ideal_sensor_is_exact_and_errors_follow_the_model() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        let ideal = SensorParams::preset(Preset::Ideal, AccelRange::G2, GyroRange::Dps250, 9.8);
        let mut m = SensorModel::new(ideal, 200.0, &mut rng);
        let f = Vector3::new(0.1, -0.2, 9.8);
        let w = Vector3::new(0.01, 0.02, -0.03);
        let r = m.read(&f, &w, 0.005, &mut rng);
        assert_eq!(r.si, [0.1, -0.2, 9.8, 0.01, 0.02, -0.03]);

        let mut p = SensorParams::preset(Preset::Mpu9250, AccelRange::G2, GyroRange::Dps250, 9.8);
        p.accel.noise_density = 0.0;
        p.accel.bias_instability = 0.0;
        p.accel.random_walk = 0.0;
        p.accel.lsb = 0.0;
        let mut m = SensorModel::new(p.clone(), 200.0, &mut rng);
        let r = m.read(&f, &w, 0.005, &mut rng);
        // V = S⁻¹A + O exactly, so S(V − O) gives the truth back (thesis eq. 3.3).
        let s = Matrix3::from_fn(|i, j| p.accel.s[i][j]);
        let a = s * (Vector3::new(r.si[0], r.si[1], r.si[2]) - Vector3::from(p.accel.o));
        assert!((a - f).norm() < 1e-12);
    }

    #[test]
    fn saturation_and_quantisation() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2);
        let mut p = SensorParams::preset(Preset::Ideal, AccelRange::G2, GyroRange::Dps250, 9.80665);
        p.accel.full_scale = 2.0 * 9.80665;
        p.accel.lsb = AccelRange::G2.si_per_count(9.80665);
        let mut m = SensorModel::new(p, 200.0, &mut rng);
        let r = m.read(
            &Vector3::new(30.0, 1.0, -30.0),
            &Vector3::zeros(),
            0.005,
            &mut rng,
        );
        assert!(r.saturated[0] && r.saturated[2] && !r.saturated[1]);
        assert_eq!(r.si[0], 32767.0 * AccelRange::G2.si_per_count(9.80665));
        assert_eq!(
            r.si[1],
            (1.0f64 / (9.80665 / 16384.0)).round() * (9.80665 / 16384.0)
        );
    }
}
