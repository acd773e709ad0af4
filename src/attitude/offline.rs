//! The offline counterpart of [`Vqf`], for a record processed after
//! the fact (Laidig & Seel 2023, section 3.5): the causal filter run forward and, on
//! the time-reversed record (rates negated), backward; the two bias estimates fused by
//! their covariances, b = (P₁⁻¹ + P₂⁻¹)⁻¹ (P₁⁻¹ b₁ − P₂⁻¹ b₂) (the backward run sees
//! −b); the gyro integrated with that bias; the accelerometer in the almost-inertial
//! frame low-passed forward and backward (zero phase); and the heading offset filtered
//! both ways with the forward and backward disturbance flags combined.

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

use super::lowpass::{LowPass, first_order_gain};
use super::vqf::{Vqf, VqfParams, tilt_to_vertical, wrap};

/// What the offline filter gives for each sample.
#[derive(Debug, Clone)]
pub struct OfflineEstimate {
    /// Attitude, sensor → navigation (9D when a field was given).
    pub q: Vec<UnitQuaternion<f64>>,
    /// Gyro bias, rad/s.
    pub bias: Vec<Vector3<f64>>,
    /// Its σ in the worst direction, rad/s.
    pub bias_sd: Vec<f64>,
}

/// Runs the offline filter over a whole record sampled every `ts` s: rates `gyr`
/// (rad/s), specific forces `acc` (m/s²) and, for 9D, fields `mag`.
pub fn offline(
    ts: f64,
    params: VqfParams,
    gyr: &[Vector3<f64>],
    acc: &[Vector3<f64>],
    mag: Option<&[Vector3<f64>]>,
) -> OfflineEstimate {
    let n = gyr.len();
    let mut forward = Vqf::new(ts, params, UnitQuaternion::identity());
    let mut bias = Vec::with_capacity(n);
    let mut info = Vec::with_capacity(n);
    let mut disturbed = vec![false; n];
    for i in 0..n {
        forward.update(ts, &gyr[i], &acc[i], mag.map(|m| &m[i]));
        disturbed[i] = forward.mag_disturbed();
        let p_inv = forward
            .bias_covariance()
            .try_inverse()
            .unwrap_or_else(Matrix3::zeros);
        bias.push(p_inv * forward.bias());
        info.push(p_inv);
    }
    let mut backward = Vqf::new(ts, params, UnitQuaternion::identity());
    let mut bias_sd = vec![0.0; n];
    for i in (0..n).rev() {
        backward.update(ts, &-gyr[i], &acc[i], mag.map(|m| &m[i]));
        disturbed[i] = disturbed[i] && backward.mag_disturbed();
        let p_inv = backward
            .bias_covariance()
            .try_inverse()
            .unwrap_or_else(Matrix3::zeros);
        let p = (info[i] + p_inv)
            .try_inverse()
            .unwrap_or_else(Matrix3::zeros);
        bias[i] = p * (bias[i] - p_inv * backward.bias());
        bias_sd[i] = backward.sd_of(&p);
    }
    // Strapdown with the fused bias.
    let mut q3 = Vec::with_capacity(n);
    let mut q = UnitQuaternion::identity();
    for i in 0..n {
        let w = gyr[i] - bias[i];
        if w.norm() > f64::EPSILON {
            q *= UnitQuaternion::from_scaled_axis(w * ts);
            q.renormalize();
        }
        q3.push(q);
    }
    // The specific force in the almost-inertial frame, low-passed both ways.
    let mut inertial: Vec<Vector3<f64>> = (0..n).map(|i| q3[i] * acc[i]).collect();
    let mut lp = LowPass::<3>::new(params.tau_acc, ts);
    for v in inertial.iter_mut() {
        *v = Vector3::from(lp.step((*v).into()));
    }
    if let Some(last) = inertial.last() {
        lp.settle((*last).into());
    }
    for v in inertial.iter_mut().rev() {
        *v = Vector3::from(lp.step((*v).into()));
    }
    // The inclination correction, one step per sample as in the causal filter.
    let mut q_acc = UnitQuaternion::identity();
    let q6: Vec<UnitQuaternion<f64>> = (0..n)
        .map(|i| {
            let up = (q_acc * inertial[i]).normalize();
            q_acc = UnitQuaternion::new_normalize(tilt_to_vertical(&up) * q_acc.into_inner());
            q_acc * q3[i]
        })
        .collect();
    let q = match mag {
        None => q6,
        Some(m) => {
            let mut delta: Vec<f64> = (0..n)
                .map(|i| {
                    let e = q6[i] * m[i];
                    e.x.atan2(e.y)
                })
                .collect();
            filter_delta(&mut delta, &disturbed, ts, &params, false);
            filter_delta(&mut delta, &disturbed, ts, &params, true);
            (0..n)
                .map(|i| UnitQuaternion::from_axis_angle(&Vector3::z_axis(), delta[i]) * q6[i])
                .collect()
        }
    };
    OfflineEstimate { q, bias, bias_sd }
}

/// The heading offset's first-order filter over `delta` (rad, replaced in place), one
/// direction, with the causal filter's rejection of disturbed samples.
fn filter_delta(delta: &mut [f64], disturbed: &[bool], ts: f64, p: &VqfParams, backward: bool) {
    let n = delta.len();
    if n == 0 {
        return;
    }
    let mut d = if backward { delta[n - 1] } else { delta[0] };
    let k_mag = first_order_gain(p.tau_mag, ts);
    let (mut k_init, mut reject_t) = (1.0f64, 0.0f64);
    for i in 0..n {
        let j = if backward { n - 1 - i } else { i };
        let disagreement = wrap(delta[j] - d);
        let mut k = k_mag;
        if p.mag_rejection {
            if disturbed[j] {
                if reject_t <= p.mag_max_rejection_time {
                    reject_t += ts;
                    k = 0.0;
                } else {
                    k /= p.mag_rejection_factor;
                }
            } else {
                reject_t = (reject_t - p.mag_rejection_factor * ts).max(0.0);
            }
        }
        if k_init != 0.0 {
            k = k.max(k_init);
            k_init /= k_init + 1.0;
            if k_init * p.tau_mag < ts {
                k_init = 0.0;
            }
        }
        d = wrap(d + k * disagreement);
        delta[j] = d;
    }
}
