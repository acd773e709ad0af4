//! The inclination and heading uncertainty of a VQF estimate.
//!
//! VQF keeps a covariance for its gyro bias only (Laidig & Seel 2023, 3.3), not for the
//! attitude. This model carries that covariance, and the data's own noise, to the two
//! angles users ask about:
//!
//! - inclination: a bias error b (horizontal, navigation frame) tilts the almost-inertial
//!   frame at rate b, and the accelerometer low-pass (second-order Butterworth, time
//!   constant τ_acc) follows a ramp with a lag of exactly τ_acc, so the bias leaves an
//!   error b·τ_acc; the low-passed specific force itself departs from gravity by what
//!   the low-pass lets through — measured on the data as the spread of a τ_acc low-pass
//!   about a 10·τ_acc one, horizontal, over g (noise and motion alike, correlated
//!   motion included);
//! - heading, 6D: the vertical bias error integrates (fully correlated: σ grows as
//!   ∫σ_bz dt) and the gyro's white noise walks (σ_g² dt² per sample);
//! - heading, 9D: the same, shrunk each sample by the magnetometer gain (1 − k) while
//!   the field is accepted, with the heading measurements' own spread let in as k².
//!
//! The σ are of the angle errors: inclination as the RMS of the angle between the true
//! and estimated verticals (what `imu-eval --attitude` scores), heading as its σ, rad.

use nalgebra::{Matrix3, Vector3};

use super::lowpass::first_order_gain;
use super::vqf::Vqf;

/// The propagated uncertainties.
#[derive(Debug, Clone)]
pub struct AttitudeSd {
    tau_acc: f64,
    gyro_sd: f64,
    k_short: f64,
    k_long: f64,
    short: Option<Vector3<f64>>,
    long: Vector3<f64>,
    spread: f64,
    heading_bias: f64,
    heading_walk: f64,
    k_mag: f64,
    mag_n: f64,
    innovation_var: Option<f64>,
}

impl AttitudeSd {
    /// The model for `vqf`'s settings at interval `ts` s, with the gyro's white noise
    /// `gyro_sd` (rad/s per sample, e.g. the rest finder's noise floor).
    pub fn new(vqf: &Vqf, ts: f64, gyro_sd: f64) -> AttitudeSd {
        let p = vqf.params();
        AttitudeSd {
            tau_acc: p.tau_acc,
            gyro_sd,
            k_short: first_order_gain(p.tau_acc, ts),
            k_long: first_order_gain(10.0 * p.tau_acc, ts),
            short: None,
            long: Vector3::zeros(),
            spread: 0.0,
            heading_bias: 0.0,
            heading_walk: 0.0,
            k_mag: first_order_gain(p.tau_mag, ts),
            mag_n: 0.0,
            innovation_var: None,
        }
    }

    /// Takes the sample `vqf` has just been updated with: interval `dt` s, specific
    /// force `acc` (m/s²) and, in 9D, the field `mag` (any unit).
    pub fn update(&mut self, vqf: &Vqf, dt: f64, acc: &Vector3<f64>, mag: Option<&Vector3<f64>>) {
        let r6 = vqf.attitude_6d();
        let f = r6 * acc;
        let short = self.short.get_or_insert_with(|| {
            self.long = f;
            f
        });
        *short += self.k_short * (f - *short);
        self.long += self.k_long * (f - self.long);
        let d = *short - self.long;
        self.spread += self.k_short * (d.x * d.x + d.y * d.y - self.spread);

        let pn = nav_covariance(vqf);
        let sd_bz = pn[(2, 2)].max(0.0).sqrt();
        self.heading_bias += sd_bz * dt;
        self.heading_walk += (self.gyro_sd * dt).powi(2);
        let Some(m) = mag.filter(|m| m.iter().any(|&v| v != 0.0)) else {
            return;
        };
        let north = vqf.attitude_9d() * m;
        let innovation = north.x.atan2(north.y);
        let var = self.innovation_var.get_or_insert(innovation * innovation);
        *var += self.k_mag * (innovation * innovation - *var);
        if vqf.mag_disturbed() && self.mag_n > 0.0 {
            return;
        }
        // VQF's start-up gain: 1/N for the N-th field until it falls below k_mag.
        self.mag_n += 1.0;
        let k = self.k_mag.max(1.0 / self.mag_n);
        self.heading_bias *= 1.0 - k;
        self.heading_walk = (1.0 - k).powi(2) * self.heading_walk + k * k * *var;
    }

    /// The RMS inclination error, rad.
    pub fn tilt(&self, vqf: &Vqf) -> f64 {
        let pn = nav_covariance(vqf);
        let bias = (pn[(0, 0)] + pn[(1, 1)]).max(0.0) * self.tau_acc.powi(2);
        let g2 = self.long.norm_squared().max(f64::MIN_POSITIVE);
        (bias + self.spread / g2).sqrt()
    }

    /// The heading error's σ, rad: from the start in 6D, from the field in 9D
    /// (π/√3, a uniform heading, before any field).
    pub fn heading(&self, nine_d: bool) -> f64 {
        if nine_d && self.mag_n == 0.0 {
            return std::f64::consts::PI / 3f64.sqrt();
        }
        (self.heading_bias.powi(2) + self.heading_walk).sqrt()
    }
}

/// The bias covariance in the navigation frame, rad²/s².
fn nav_covariance(vqf: &Vqf) -> Matrix3<f64> {
    let r = vqf.attitude_6d().to_rotation_matrix().into_inner();
    r * vqf.bias_covariance_si() * r.transpose()
}
