//! The settings of [`Vqf`](super::vqf::Vqf), with the defaults of the paper (Laidig & Seel
//! 2023) and its reference code.

/// The filter's settings; the defaults are the paper's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VqfParams {
    /// Time constant of the accelerometer low-pass in the almost-inertial frame, s.
    pub tau_acc: f64,
    /// Time constant of the magnetometer heading correction, s.
    pub tau_mag: f64,
    /// Time constant of the accelerometer low-pass that the motion bias measurement
    /// uses once the bias is learnt, s (a departure from the paper, which uses
    /// `tau_acc`'s; at most `tau_acc` restores that). The inclination error that a
    /// slow, sustained acceleration leaves in the `tau_acc` low-pass (a figure-eight's
    /// or a turntable's centripetal one) turns with the sensor, and the bias
    /// measurement rectifies it: its mean over a lap is ω × e, not zero. On imu-sim's
    /// level figure-eight by an ideal sensor the paper's measurement invented 0.09 °/s
    /// of bias in 90 s and 1.4 °/s in 8 minutes (the `vqf` package 0.23 °/s in 90 s);
    /// low-passed twice as long, 0.006 and 0.15 °/s. The default is twice the default
    /// `tau_acc`.
    pub tau_bias: f64,
    /// The bias σ in the horizontal directions, °/s, below which the motion
    /// measurement moves from `tau_acc`'s low-pass to `tau_bias`'s for good. The
    /// shorter one sees a bias more strongly (the longer averages the rotations
    /// further), so an unknown bias (a record with no initial rest) is learnt at the
    /// paper's pace; a rest or a seed makes it known from the start.
    pub bias_learnt: f64,
    /// Estimate the gyro bias during motion.
    pub motion_bias: bool,
    /// Detect rests and estimate the gyro bias during them.
    pub rest_bias: bool,
    /// Detect and reject magnetic disturbances.
    pub mag_rejection: bool,
    /// Initial bias uncertainty, °/s.
    pub bias_sigma_init: f64,
    /// Time in which the bias uncertainty grows from 0 to 0.1 °/s, s.
    pub bias_forgetting_time: f64,
    /// Largest bias estimate, and largest low-passed rate a rest may have, °/s.
    pub bias_clip: f64,
    /// Largest bias disagreement a measurement may carry, °/s. The paper clips it at
    /// `bias_clip`; but clipping a zero-mean, skewed disagreement (a foot's stride)
    /// shifts its mean — on a simulated walk by an ideal sensor that invented 0.19 °/s
    /// of bias — so the default does not clip. The large disagreements the clip guarded
    /// against come from the accelerometer low-pass's warm-up, and the motion
    /// measurement waits for that instead.
    pub bias_disagreement_clip: f64,
    /// Uncertainty of the motion bias measurement, °/s.
    pub bias_sigma_motion: f64,
    /// How much less the vertical bias is observed in motion (a factor on its weight).
    pub bias_vertical_forgetting: f64,
    /// Uncertainty of the rest bias measurement, °/s.
    pub bias_sigma_rest: f64,
    /// Shortest rest, s.
    pub rest_min_t: f64,
    /// Time constant of the rest detection low-pass, s.
    pub rest_filter_tau: f64,
    /// Rest threshold on the rate's deviation from its low-pass, °/s.
    pub rest_th_gyr: f64,
    /// Rest threshold on the specific force's deviation from its low-pass, m/s².
    pub rest_th_acc: f64,
    /// Time constant of the current field's norm and dip low-pass, s.
    pub mag_current_tau: f64,
    /// Time constant of the reference field's update, s.
    pub mag_ref_tau: f64,
    /// Relative norm difference beyond which the field is disturbed.
    pub mag_norm_th: f64,
    /// Dip difference beyond which the field is disturbed, degrees.
    pub mag_dip_th: f64,
    /// Time a new field must be held while turning to be accepted, s.
    pub mag_new_time: f64,
    /// The same for the first field, s.
    pub mag_new_first_time: f64,
    /// Rate that counts as turning for the new-field test, °/s.
    pub mag_new_min_gyr: f64,
    /// Undisturbed time after which the field is used again, s.
    pub mag_min_undisturbed_time: f64,
    /// Longest full rejection of a disturbed field, s.
    pub mag_max_rejection_time: f64,
    /// Gain divisor after the longest rejection.
    pub mag_rejection_factor: f64,
    /// The gyro's samples are instantaneous rates (a simulator's), integrated by the
    /// trapezoid with the coning term, instead of each being the mean rate over the
    /// interval it ends (a real sensor's after its digital low-pass; the paper's).
    pub instant_rates: bool,
}

impl Default for VqfParams {
    fn default() -> VqfParams {
        VqfParams {
            tau_acc: 3.0,
            tau_mag: 9.0,
            tau_bias: 6.0,
            bias_learnt: 0.15,
            motion_bias: true,
            rest_bias: true,
            mag_rejection: true,
            bias_sigma_init: 0.5,
            bias_forgetting_time: 100.0,
            bias_clip: 2.0,
            bias_disagreement_clip: f64::INFINITY,
            bias_sigma_motion: 0.1,
            bias_vertical_forgetting: 0.0001,
            bias_sigma_rest: 0.03,
            rest_min_t: 1.5,
            rest_filter_tau: 0.5,
            rest_th_gyr: 2.0,
            rest_th_acc: 0.5,
            mag_current_tau: 0.05,
            mag_ref_tau: 20.0,
            mag_norm_th: 0.1,
            mag_dip_th: 10.0,
            mag_new_time: 20.0,
            mag_new_first_time: 5.0,
            mag_new_min_gyr: 20.0,
            mag_min_undisturbed_time: 0.5,
            mag_max_rejection_time: 60.0,
            mag_rejection_factor: 2.0,
            instant_rates: false,
        }
    }
}
