//! A filter of the VQF class (Laidig & Seel, "VQF: Highly accurate IMU orientation
//! estimation with bias estimation and magnetic disturbance rejection", Information
//! Fusion 91, 2023; section numbers below are the paper's).
//!
//! The attitude is split in three (3.1): a strapdown quaternion q_g from the gyroscope
//! alone (sensor → an almost-inertial frame I), an inclination correction q_a (I → a 6D
//! earth frame E_i, z up) and a heading offset δ about z (E_i → E, from the
//! magnetometer). The accelerometer is rotated into I and low-passed there
//! (second-order Butterworth, τ_acc): in an almost-inertial frame the mean of the
//! specific force is gravity even while the sensor moves, so a low-pass removes the
//! motion and not the attitude. Each sample, q_a turns the filtered vertical onto z in
//! one step. The gyro bias is a Kalman filter (3.3): at rest (3.2; gyro and
//! accelerometer within thresholds of their low-passed values for `rest_min_t`) the
//! measurement is the low-passed rate; in motion it is the inclination correction
//! rate, which a bias would have caused, with the vertical axis weakly observed (from
//! the moment the low-passes have settled, and without the paper's clip on that
//! disagreement: see [`VqfParams::bias_disagreement_clip`]). Once the bias is learnt
//! that correction is its own: a second inclination (I → E_b) corrected toward the
//! specific force low-passed over `tau_bias`, longer than `tau_acc`, so that a
//! sustained acceleration is not rectified into a bias (see [`VqfParams::tau_bias`]
//! and [`VqfParams::bias_learnt`]). The
//! magnetometer (3.4) corrects δ by a first-order filter (τ_mag) while its norm and dip
//! agree with the accepted reference; a disturbed field is rejected (for at most
//! `mag_max_rejection_time`), and a new field held long enough while turning is
//! accepted as the reference.

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector2, Vector3};

use super::lowpass::{LowPass, first_order_gain};
pub use super::vqf_params::VqfParams;

/// Bias variances are kept in (0.01 °/s)², the paper's scaling.
const BIAS_SCALE: f64 = 100.0;

/// The magnetometer's state (3.4).
#[derive(Debug, Clone)]
struct MagState {
    k_init: f64,
    disturbed: bool,
    ref_norm: f64,
    ref_dip: f64,
    undisturbed_t: f64,
    reject_t: f64,
    candidate_norm: f64,
    candidate_dip: f64,
    candidate_t: f64,
    norm_dip_lp: LowPass<2>,
}

/// The filter.
#[derive(Debug, Clone)]
pub struct Vqf {
    params: VqfParams,
    ts: f64,
    /// 1/ts, Hz.
    rate: f64,
    q_gyr: UnitQuaternion<f64>,
    q_acc: UnitQuaternion<f64>,
    last_gyr: Option<Vector3<f64>>,
    delta: f64,
    acc_lp: LowPass<3>,
    rest: bool,
    rest_t: f64,
    rest_gyr_lp: LowPass<3>,
    rest_acc_lp: LowPass<3>,
    bias: Vector3<f64>,
    bias_p: Matrix3<f64>,
    /// The bias measurement in motion over `tau_bias`.
    motion: MotionFrame,
    /// The paper's, over `tau_acc`, used instead while the bias is still being learnt
    /// (see `VqfParams::bias_learnt`); `None` once it is, or when `tau_bias` is the
    /// paper's anyway.
    learning: Option<MotionFrame>,
    mag: MagState,
    mag_seen: bool,
    /// Accelerometer updates so far (for the periodic renormalisation).
    steps: u64,
    // Coefficients.
    bias_p0: f64,
    bias_v: f64,
    bias_motion_w: f64,
    bias_vertical_w: f64,
    bias_rest_w: f64,
    k_mag: f64,
    k_mag_ref: f64,
}

impl Vqf {
    /// A filter for samples every `ts` s (the coefficients' interval), at rest
    /// attitude `q0` (sensor → navigation; its heading is kept in 6D).
    pub fn new(ts: f64, params: VqfParams, q0: UnitQuaternion<f64>) -> Vqf {
        let p = params;
        let bias_p0 = (p.bias_sigma_init * BIAS_SCALE).powi(2);
        // The variance grows from 0 to (0.1 °/s)² in the forgetting time.
        let bias_v = (0.1 * BIAS_SCALE).powi(2) * ts / p.bias_forgetting_time;
        let p_motion = (p.bias_sigma_motion * BIAS_SCALE).powi(2);
        let bias_motion_w = p_motion * p_motion / bias_v + p_motion;
        let p_rest = (p.bias_sigma_rest * BIAS_SCALE).powi(2);
        Vqf {
            params,
            ts,
            rate: 1.0 / ts,
            q_gyr: q0,
            q_acc: UnitQuaternion::identity(),
            last_gyr: None,
            delta: 0.0,
            acc_lp: LowPass::new(p.tau_acc, ts),
            rest: false,
            rest_t: 0.0,
            rest_gyr_lp: LowPass::new(p.rest_filter_tau, ts),
            rest_acc_lp: LowPass::new(p.rest_filter_tau, ts),
            bias: Vector3::zeros(),
            bias_p: Matrix3::identity() * bias_p0,
            motion: MotionFrame::new(p.tau_acc, p.tau_bias, ts),
            learning: (p.tau_bias > p.tau_acc).then(|| MotionFrame::new(p.tau_acc, 0.0, ts)),
            mag: MagState {
                k_init: 1.0,
                disturbed: true,
                ref_norm: 0.0,
                ref_dip: 0.0,
                undisturbed_t: 0.0,
                reject_t: p.mag_max_rejection_time,
                candidate_norm: -1.0,
                candidate_dip: 0.0,
                candidate_t: 0.0,
                norm_dip_lp: LowPass::new(p.mag_current_tau.max(1e-9), ts),
            },
            mag_seen: false,
            steps: 0,
            bias_p0,
            bias_v,
            bias_motion_w,
            bias_vertical_w: bias_motion_w / p.bias_vertical_forgetting.max(1e-10),
            bias_rest_w: p_rest * p_rest / bias_v + p_rest,
            k_mag: first_order_gain(p.tau_mag, ts),
            k_mag_ref: first_order_gain(p.mag_ref_tau, ts),
        }
    }

    /// Takes one sample: rate `gyr` (rad/s) over the `dt` s since the last sample,
    /// specific force `acc` (m/s²), and the magnetic field `mag` (any unit) for 9D.
    pub fn update(
        &mut self,
        dt: f64,
        gyr: &Vector3<f64>,
        acc: &Vector3<f64>,
        mag: Option<&Vector3<f64>>,
    ) {
        self.update_gyr(dt, gyr);
        self.update_acc(acc);
        if let Some(m) = mag {
            self.mag_seen = true;
            self.update_mag(m);
        }
    }

    fn update_gyr(&mut self, dt: f64, gyr: &Vector3<f64>) {
        let p = &self.params;
        if p.rest_bias || p.mag_rejection {
            let lp = Vector3::from(self.rest_gyr_lp.step((*gyr).into()));
            let clip = p.bias_clip.to_radians();
            if (gyr - lp).norm_squared() >= p.rest_th_gyr.to_radians().powi(2) || lp.amax() > clip {
                self.rest_t = 0.0;
                self.rest = false;
            }
        }
        let w = gyr - self.bias;
        let phi = if self.params.instant_rates {
            // Both ends of the interval, with the coning term: exact to third order
            // when the rate changes.
            let prev = self.last_gyr.map_or(w, |g| g - self.bias);
            prev * (0.5 * dt) + w * (0.5 * dt) + prev.cross(&w) * (dt * dt / 12.0)
        } else {
            // The paper's: the sample is the mean rate over the interval that it ends.
            w * dt
        };
        self.last_gyr = Some(*gyr);
        if phi.norm_squared() > (f64::EPSILON * dt).powi(2) {
            self.q_gyr = UnitQuaternion::new_unchecked(self.q_gyr.into_inner() * rotation_of(&phi));
        }
    }

    fn update_acc(&mut self, acc: &Vector3<f64>) {
        if acc.iter().all(|&v| v == 0.0) {
            return;
        }
        let ts = self.ts;
        if self.params.rest_bias {
            let lp = Vector3::from(self.rest_acc_lp.step((*acc).into()));
            if (acc - lp).norm_squared() >= self.params.rest_th_acc.powi(2) {
                self.rest_t = 0.0;
                self.rest = false;
            } else {
                self.rest_t += ts;
                if self.rest_t >= self.params.rest_min_t {
                    self.rest = true;
                }
            }
        }
        // The specific force low-passed in the almost-inertial frame, then in E_i.
        let inertial = self.q_gyr * acc;
        let lp = Vector3::from(self.acc_lp.step(inertial.into()));
        let vertical = self.q_acc * lp;
        let (tilt, up) = tilt_of(&vertical);
        self.q_acc = UnitQuaternion::new_unchecked(tilt * self.q_acc.into_inner());
        // Products of unit quaternions drift from the sphere by rounding alone, ~1e-16 a
        // step as a random walk: renormalising every 1024 samples keeps them within
        // 1e-14 and takes the renormalisation off the sample-to-sample dependency chain.
        self.steps = self.steps.wrapping_add(1);
        if self.steps.is_multiple_of(1024) {
            self.q_acc = renormalized(self.q_acc.into_inner());
            self.q_gyr = renormalized(self.q_gyr.into_inner());
            self.motion.renormalize();
        }
        if self.params.motion_bias || self.params.rest_bias {
            let at = Inclination {
                inertial: &inertial,
                q_acc: &self.q_acc,
                up: &up,
                q_gyr: &self.q_gyr,
            };
            let slow = self.motion.step(&at, &self.bias);
            let fast = self.learning.as_mut().map(|f| f.step(&at, &self.bias));
            self.update_bias(&fast.unwrap_or(slow));
            if self.learning.is_some() && self.horizontal_sd() < self.params.bias_learnt {
                self.learning = None;
            }
        }
    }

    /// The bias estimate's σ in the worst horizontal direction of the navigation frame
    /// (the directions the accelerometer corrects), °/s.
    fn horizontal_sd(&self) -> f64 {
        let r = self.attitude_6d().to_rotation_matrix().into_inner();
        // Rows x and y of R P Rᵀ's diagonal: (rᵢ P rᵢᵀ).
        let along = |i: usize| (r.row(i) * self.bias_p).dot(&r.row(i));
        along(0).max(along(1)).sqrt() / BIAS_SCALE
    }

    /// The bias Kalman filter (3.3), with `m` the motion measurement's pieces.
    fn update_bias(&mut self, m: &MotionSample) {
        let clip = self.params.bias_clip.to_radians();
        let b = self.bias;
        let measurement = if self.rest && self.params.rest_bias {
            let gyr_lp = Vector3::from(self.rest_gyr_lp.last());
            Some((
                gyr_lp - b,
                Matrix3::identity(),
                Vector3::repeat(self.bias_rest_w),
            ))
        } else if self.params.motion_bias && self.acc_lp.settled() && m.settled {
            // The correction rate a bias b would have caused, against what it did.
            let rb_lp = m.r_lp * b;
            let rate = self.rate;
            let e = Vector3::new(
                -m.up.y * rate + m.b_lp.x - rb_lp.x,
                m.up.x * rate + m.b_lp.y - rb_lp.y,
                -rb_lp.z,
            );
            Some((
                e,
                m.r_lp,
                Vector3::new(self.bias_motion_w, self.bias_motion_w, self.bias_vertical_w),
            ))
        } else {
            None
        };
        for i in 0..3 {
            if self.bias_p[(i, i)] < self.bias_p0 {
                self.bias_p[(i, i)] += self.bias_v;
            }
        }
        if let Some((e, r, w)) = measurement {
            let c = self.params.bias_disagreement_clip.to_radians();
            let e = e.map(|v| v.clamp(-c, c));
            if kalman_update(&mut self.bias_p, &mut self.bias, &r, &e, &w) {
                self.bias = self.bias.map(|v| v.clamp(-clip, clip));
            }
        }
    }

    fn update_mag(&mut self, mag: &Vector3<f64>) {
        if mag.iter().all(|&v| v == 0.0) {
            return;
        }
        let ts = self.ts;
        let p = self.params;
        let earth = self.attitude_6d() * mag;
        let m = &mut self.mag;
        if p.mag_rejection {
            let norm = earth.norm();
            let mut nd = [norm, -(earth.z / norm).asin()];
            if p.mag_current_tau > 0.0 {
                nd = m.norm_dip_lp.step(nd);
            }
            let dip_th = p.mag_dip_th.to_radians();
            let near = |n: f64, d: f64| {
                (nd[0] - n).abs() < p.mag_norm_th * n && (nd[1] - d).abs() < dip_th
            };
            if near(m.ref_norm, m.ref_dip) {
                m.undisturbed_t += ts;
                if m.undisturbed_t >= p.mag_min_undisturbed_time {
                    m.disturbed = false;
                    m.ref_norm += self.k_mag_ref * (nd[0] - m.ref_norm);
                    m.ref_dip += self.k_mag_ref * (nd[1] - m.ref_dip);
                }
            } else {
                m.undisturbed_t = 0.0;
                m.disturbed = true;
            }
            // A new field, held while turning, becomes the reference.
            if near(m.candidate_norm, m.candidate_dip) {
                let turning = Vector3::from(self.rest_gyr_lp.last()).norm();
                if turning >= p.mag_new_min_gyr.to_radians() {
                    m.candidate_t += ts;
                }
                m.candidate_norm += self.k_mag_ref * (nd[0] - m.candidate_norm);
                m.candidate_dip += self.k_mag_ref * (nd[1] - m.candidate_dip);
                if m.disturbed
                    && (m.candidate_t >= p.mag_new_time
                        || (m.ref_norm == 0.0 && m.candidate_t >= p.mag_new_first_time))
                {
                    m.ref_norm = m.candidate_norm;
                    m.ref_dip = m.candidate_dip;
                    m.disturbed = false;
                    m.undisturbed_t = p.mag_min_undisturbed_time;
                }
            } else {
                m.candidate_t = 0.0;
                m.candidate_norm = nd[0];
                m.candidate_dip = nd[1];
            }
        }
        // The heading that puts the field's horizontal part on +y (north, ENU).
        let disagreement = wrap(earth.x.atan2(earth.y) - self.delta);
        let mut k = self.k_mag;
        if p.mag_rejection {
            if m.disturbed {
                if m.reject_t <= p.mag_max_rejection_time {
                    m.reject_t += ts;
                    k = 0.0;
                } else {
                    k /= p.mag_rejection_factor;
                }
            } else {
                m.reject_t = (m.reject_t - p.mag_rejection_factor * ts).max(0.0);
            }
        }
        // Converge fast at first: a gain of at least 1/N for the N-th sample.
        if m.k_init != 0.0 {
            k = k.max(m.k_init);
            m.k_init /= m.k_init + 1.0;
            if m.k_init * p.tau_mag < ts {
                m.k_init = 0.0;
            }
        }
        self.delta = wrap(self.delta + k * disagreement);
    }

    /// The attitude: 9D once a field has been taken, else 6D.
    pub fn attitude(&self) -> UnitQuaternion<f64> {
        if self.mag_seen {
            self.attitude_9d()
        } else {
            self.attitude_6d()
        }
    }

    /// The 6D attitude q_a ⊗ q_g, sensor → a z-up frame of arbitrary heading.
    pub fn attitude_6d(&self) -> UnitQuaternion<f64> {
        self.q_acc * self.q_gyr
    }

    /// The 9D attitude (heading from the magnetometer: x east, y north, z up).
    pub fn attitude_9d(&self) -> UnitQuaternion<f64> {
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), self.delta) * self.attitude_6d()
    }

    /// Starts the bias estimate at `bias` (rad/s) with per-axis σ `sd` (rad/s), e.g. a
    /// rest's mean rate and its standard error; σ is taken no smaller than
    /// `bias_sigma_rest`, the uncertainty VQF's own rest estimate settles at (3.3).
    pub fn seed_bias(&mut self, bias: Vector3<f64>, sd: Vector3<f64>) {
        let clip = self.params.bias_clip.to_radians();
        self.bias = bias.map(|v| v.clamp(-clip, clip));
        let floor = self.params.bias_sigma_rest * BIAS_SCALE;
        self.bias_p = Matrix3::from_diagonal(&sd.map(|v| {
            (v.to_degrees() * BIAS_SCALE)
                .max(floor)
                .powi(2)
                .min(self.bias_p0)
        }));
    }

    /// How long a rest must last for VQF's own rest estimate to settle, s: the
    /// detector's `rest_min_t`, then the samples for the bias variance to fall from its
    /// initial value to twice its rest floor (n ≈ p_rest / (2 V) at information 1/w_rest
    /// a sample; 4.5 s with the defaults, whatever the rate).
    pub fn rest_settling_time(&self) -> f64 {
        let p_rest = (self.params.bias_sigma_rest * BIAS_SCALE).powi(2);
        self.params.rest_min_t + p_rest / (2.0 * self.bias_v) * self.ts
    }

    /// The gyro bias estimate, rad/s.
    pub fn bias(&self) -> Vector3<f64> {
        self.bias
    }

    /// The bias estimate's σ in its worst direction (a Gershgorin bound on P's largest
    /// eigenvalue, at most the initial σ), rad/s.
    pub fn bias_sd(&self) -> f64 {
        self.sd_of(&self.bias_p)
    }

    /// The bias covariance, ((0.01 °/s)²: the paper's scaling).
    pub fn bias_covariance(&self) -> Matrix3<f64> {
        self.bias_p
    }

    /// The bias covariance in rad²/s² (sensor frame).
    pub fn bias_covariance_si(&self) -> Matrix3<f64> {
        self.bias_p * (1f64.to_radians() / BIAS_SCALE).powi(2)
    }

    /// The bias σ of a covariance `p` in the scaling of [`bias_covariance`](Self::bias_covariance):
    /// a Gershgorin bound on its largest eigenvalue, at most the initial σ, rad/s.
    pub fn sd_of(&self, p: &Matrix3<f64>) -> f64 {
        let worst = (0..3)
            .map(|i| (0..3).map(|j| p[(i, j)].abs()).sum::<f64>())
            .fold(0.0f64, f64::max)
            .min(self.bias_p0);
        (worst.sqrt() / BIAS_SCALE).to_radians()
    }

    /// The settings.
    pub fn params(&self) -> &VqfParams {
        &self.params
    }

    /// True while a rest is detected.
    pub fn at_rest(&self) -> bool {
        self.rest
    }

    /// True while the magnetic field is taken as disturbed.
    pub fn mag_disturbed(&self) -> bool {
        self.mag.disturbed
    }
}

/// The attitude's inclination after a sample's correction, for the motion frames.
struct Inclination<'a> {
    /// The specific force in the almost-inertial frame I, m/s².
    inertial: &'a Vector3<f64>,
    /// I → E_i.
    q_acc: &'a UnitQuaternion<f64>,
    /// The direction the correction turned onto z.
    up: &'a Vector3<f64>,
    /// Sensor → I.
    q_gyr: &'a UnitQuaternion<f64>,
}

/// One way of measuring the bias in motion (3.3): an inclination correction, and the
/// low-passed R and R b that model what a bias would have caused in it.
#[derive(Debug, Clone)]
struct MotionFrame {
    /// Its own inclination (I → E_b) and accelerometer low-pass; `None`: the
    /// attitude's.
    own: Option<(UnitQuaternion<f64>, LowPass<3>)>,
    rot_lp: LowPass<9>,
    bias_lp: LowPass<2>,
}

/// What a [`MotionFrame`] gives the bias filter for one sample.
#[derive(Debug, Clone, Copy)]
struct MotionSample {
    /// The direction its correction turned onto z.
    up: Vector3<f64>,
    /// The low-passed sensor → E rotation.
    r_lp: Matrix3<f64>,
    /// The low-passed horizontal part of R b (rad/s).
    b_lp: Vector2<f64>,
    /// Its low-passes are past their warm-up.
    settled: bool,
}

impl MotionFrame {
    /// A frame low-passing over `tau` s (its own inclination when longer than the
    /// attitude's `tau_acc`), at sample interval `ts` s.
    fn new(tau_acc: f64, tau: f64, ts: f64) -> MotionFrame {
        let tau_lp = tau.max(tau_acc);
        MotionFrame {
            own: (tau > tau_acc).then(|| (UnitQuaternion::identity(), LowPass::new(tau, ts))),
            rot_lp: LowPass::new(tau_lp, ts),
            bias_lp: LowPass::new(tau_lp, ts),
        }
    }

    /// Steps the frame by one sample at the attitude's inclination `at`, with the bias
    /// estimate `b` (rad/s).
    #[inline(always)]
    fn step(&mut self, at: &Inclination<'_>, b: &Vector3<f64>) -> MotionSample {
        let (up, q_e, own_settled) = match self.own.as_mut() {
            Some((q, lp)) => {
                let v = Vector3::from(lp.step((*at.inertial).into()));
                let (tilt, up) = tilt_of(&(*q * v));
                *q = UnitQuaternion::new_unchecked(tilt * q.into_inner());
                (up, *q, lp.settled())
            }
            None => (*at.up, *at.q_acc, true),
        };
        let r6 = (q_e * at.q_gyr).to_rotation_matrix().into_inner();
        let rb = r6 * b;
        let r_flat: [f64; 9] = std::array::from_fn(|k| r6[(k / 3, k % 3)]);
        let r_lp = self.rot_lp.step(r_flat);
        MotionSample {
            up,
            r_lp: Matrix3::from_fn(|i, j| r_lp[3 * i + j]),
            b_lp: Vector2::from(self.bias_lp.step([rb.x, rb.y])),
            settled: own_settled && self.rot_lp.settled(),
        }
    }

    /// Puts its own inclination back on the unit sphere.
    fn renormalize(&mut self) {
        if let Some((q, _)) = self.own.as_mut() {
            *q = renormalized(q.into_inner());
        }
    }
}

/// One Kalman measurement update of the bias (3.3) written out for 3 × 3: innovation
/// `e` = H b's residual with H = `r`, measurement variances `w` (diagonal), P symmetric.
/// S = r P rᵀ + W, K = P rᵀ S⁻¹, b += K e, P −= K (P rᵀ)ᵀ. False when S is singular.
fn kalman_update(
    p: &mut Matrix3<f64>,
    b: &mut Vector3<f64>,
    r: &Matrix3<f64>,
    e: &Vector3<f64>,
    w: &Vector3<f64>,
) -> bool {
    let p0 = *p;
    let p_ = |i: usize, j: usize| p0[(i, j)];
    let r_ = |i: usize, j: usize| r[(i, j)];
    let pr: [[f64; 3]; 3] = std::array::from_fn(|i| {
        std::array::from_fn(|j| p_(i, 0) * r_(j, 0) + p_(i, 1) * r_(j, 1) + p_(i, 2) * r_(j, 2))
    });
    let s = |i: usize, j: usize| r_(i, 0) * pr[0][j] + r_(i, 1) * pr[1][j] + r_(i, 2) * pr[2][j];
    let (s00, s01, s02) = (s(0, 0) + w[0], s(0, 1), s(0, 2));
    let (s11, s12, s22) = (s(1, 1) + w[1], s(1, 2), s(2, 2) + w[2]);
    let c00 = s11 * s22 - s12 * s12;
    let c01 = s02 * s12 - s01 * s22;
    let c02 = s01 * s12 - s02 * s11;
    let det = s00 * c00 + s01 * c01 + s02 * c02;
    if det == 0.0 || !det.is_finite() {
        return false;
    }
    let d = 1.0 / det;
    let inv = [
        [c00 * d, c01 * d, c02 * d],
        [
            c01 * d,
            (s00 * s22 - s02 * s02) * d,
            (s01 * s02 - s00 * s12) * d,
        ],
        [
            c02 * d,
            (s01 * s02 - s00 * s12) * d,
            (s00 * s11 - s01 * s01) * d,
        ],
    ];
    let k: [[f64; 3]; 3] = std::array::from_fn(|i| {
        std::array::from_fn(|j| pr[i][0] * inv[0][j] + pr[i][1] * inv[1][j] + pr[i][2] * inv[2][j])
    });
    for i in 0..3 {
        b[i] += k[i][0] * e[0] + k[i][1] * e[1] + k[i][2] * e[2];
        for j in i..3 {
            let v = p_(i, j) - (k[i][0] * pr[j][0] + k[i][1] * pr[j][1] + k[i][2] * pr[j][2]);
            p[(i, j)] = v;
            p[(j, i)] = v;
        }
    }
    true
}

/// The unit quaternion exp(φ/2) of the rotation vector `phi` (rad). A sample's angle is
/// small: below 0.1 rad the series of cos(θ/2) and sin(θ/2)/θ to θ⁸ (truncation under
/// 1e-17) replaces the square root, the division and sin/cos.
fn rotation_of(phi: &Vector3<f64>) -> Quaternion<f64> {
    let t2 = phi.norm_squared();
    if t2 < 0.01 {
        let h2 = 0.25 * t2;
        // Horner in h² with the factorials' reciprocals folded at compile time (a
        // division by 12.0 at run time costs as much as the rest of the series).
        const W: [f64; 4] = [-1.0 / 2.0, 1.0 / 24.0, -1.0 / 720.0, 1.0 / 40320.0];
        const S: [f64; 4] = [-1.0 / 6.0, 1.0 / 120.0, -1.0 / 5040.0, 1.0 / 362880.0];
        let w = 1.0 + h2 * (W[0] + h2 * (W[1] + h2 * (W[2] + h2 * W[3])));
        let s = 0.5 * (1.0 + h2 * (S[0] + h2 * (S[1] + h2 * (S[2] + h2 * S[3]))));
        Quaternion::new(w, s * phi.x, s * phi.y, s * phi.z)
    } else {
        UnitQuaternion::from_scaled_axis(*phi).into_inner()
    }
}

/// `q`, a product of unit quaternions whose norm has drifted by rounding only, back on
/// the unit sphere by one Newton step of 1/|q| (error O(ε²), no square root).
fn renormalized(q: Quaternion<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::new_unchecked(q * (1.5 - 0.5 * q.norm_squared()))
}

/// The smallest rotation taking the unit vector `up` to z (about a horizontal axis),
/// the inclination correction applied in one step; about x when `up` is −z.
pub(crate) fn tilt_to_vertical(up: &Vector3<f64>) -> Quaternion<f64> {
    let qw = ((up.z + 1.0) / 2.0).sqrt();
    if qw > 1e-6 {
        Quaternion::new(qw, 0.5 * up.y / qw, -0.5 * up.x / qw, 0.0)
    } else {
        Quaternion::new(0.0, 1.0, 0.0, 0.0)
    }
}

/// The inclination correction [`tilt_to_vertical`] for the vertical `v` of any length,
/// and `v`'s direction. A sample's correction is small: below 0.01 rad the quaternion is
/// (f(s), b g(s), −a g(s), 0) with a, b = v_x/v_z, v_y/v_z, s = a² + b² = tan²θ,
/// f = cos(θ/2) and g = sin(θ/2)/tanθ as series in s to s⁴ (truncation under 1e-21):
/// one division instead of two square roots and two divisions. The direction (for the
/// bias filter) comes from the same series.
#[inline(always)]
fn tilt_of(v: &Vector3<f64>) -> (Quaternion<f64>, Vector3<f64>) {
    if v.z > 0.0 {
        let r = 1.0 / v.z;
        let (a, b) = (v.x * r, v.y * r);
        let s = a * a + b * b;
        if s < 1e-4 {
            let f = 1.0
                + s * (-1.0 / 8.0
                    + s * (11.0 / 128.0 + s * (-69.0 / 1024.0 + s * (1843.0 / 32768.0))));
            let g = 0.5
                + s * (-3.0 / 16.0
                    + s * (31.0 / 256.0 + s * (-187.0 / 2048.0 + s * (4859.0 / 65536.0))));
            // cos θ = (1 + s)^(−1/2), to s⁴.
            let c = 1.0 + s * (-0.5 + s * (3.0 / 8.0 + s * (-5.0 / 16.0 + s * (35.0 / 128.0))));
            return (
                Quaternion::new(f, b * g, -a * g, 0.0),
                Vector3::new(a * c, b * c, c),
            );
        }
    }
    let up = v.normalize();
    (tilt_to_vertical(&up), up)
}

/// `a` in (−π, π].
pub(crate) fn wrap(a: f64) -> f64 {
    use std::f64::consts::PI;
    if a > PI {
        a - 2.0 * PI
    } else if a < -PI {
        a + 2.0 * PI
    } else {
        a
    }
}
