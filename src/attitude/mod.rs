//! Orientation from gyroscope, accelerometer and, optionally, magnetometer.
//!
//! Conventions, the same as everywhere in imukit: the attitude q rotates sensor-frame
//! vectors into the navigation frame (v_n = q v_s q*), Hamilton product, w first; the
//! navigation frame has z up; with a magnetometer x points east and y north (ENU),
//! without one the heading is where the filter started (its yaw is arbitrary).
//!
//! [`vqf::Vqf`] is the default (Laidig & Seel 2023); [`madgwick::Madgwick`] and
//! [`mahony::Mahony`] are the classic baselines with the `ahrs` package's gains.
//! [`AttitudeFilter`] runs any of them sample by sample.
//!
//! ```
//! use imukit::attitude::{AttitudeFilter, FilterKind};
//! use nalgebra::{UnitQuaternion, Vector3};
//!
//! // Tilted 30° about x and still: every filter finds the tilt.
//! let tilt = UnitQuaternion::from_euler_angles(30f64.to_radians(), 0.0, 0.0);
//! let f = tilt.inverse_transform_vector(&Vector3::new(0.0, 0.0, 9.81));
//! for kind in [FilterKind::Vqf, FilterKind::Madgwick, FilterKind::Mahony] {
//!     let mut filter = AttitudeFilter::new(kind, 0.01, UnitQuaternion::identity());
//!     for _ in 0..3000 {
//!         filter.update(0.01, &Vector3::zeros(), &f, None);
//!     }
//!     let (roll, pitch, _) = filter.attitude().euler_angles();
//!     assert!((roll.to_degrees() - 30.0).abs() < 0.1 && pitch.abs() < 1e-3, "{kind:?}");
//! }
//! ```

pub mod lowpass;
pub mod madgwick;
pub mod mahony;
pub mod offline;
pub mod uncertainty;
pub mod vqf;
pub mod vqf_params;

use nalgebra::{UnitQuaternion, Vector3};

/// The filters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum FilterKind {
    /// VQF: inclination from the accelerometer low-passed in an almost-inertial frame,
    /// gyro bias at rest and in motion, magnetic disturbance rejection.
    Vqf,
    /// Madgwick's gradient descent.
    Madgwick,
    /// Mahony's explicit complementary filter.
    Mahony,
}

/// Any of the filters, fed one sample at a time.
#[derive(Debug, Clone)]
pub enum AttitudeFilter {
    /// VQF.
    Vqf(Box<vqf::Vqf>),
    /// Madgwick.
    Madgwick(madgwick::Madgwick),
    /// Mahony.
    Mahony(mahony::Mahony),
}

impl AttitudeFilter {
    /// The filter of `kind` with its default settings, for samples every `ts` s, from
    /// attitude `q0` (sensor → navigation).
    pub fn new(kind: FilterKind, ts: f64, q0: UnitQuaternion<f64>) -> AttitudeFilter {
        match kind {
            FilterKind::Vqf => {
                AttitudeFilter::Vqf(Box::new(vqf::Vqf::new(ts, vqf::VqfParams::default(), q0)))
            }
            FilterKind::Madgwick => {
                AttitudeFilter::Madgwick(madgwick::Madgwick::new(madgwick::BETA_6D, q0))
            }
            FilterKind::Mahony => {
                AttitudeFilter::Mahony(mahony::Mahony::new(mahony::KP, mahony::KI, q0))
            }
        }
    }

    /// Takes one sample: rate `gyr` (rad/s) over the `dt` s since the last one,
    /// specific force `acc` (m/s²) and, for 9D, the magnetic field `mag` (any unit).
    pub fn update(
        &mut self,
        dt: f64,
        gyr: &Vector3<f64>,
        acc: &Vector3<f64>,
        mag: Option<&Vector3<f64>>,
    ) {
        match self {
            AttitudeFilter::Vqf(f) => f.update(dt, gyr, acc, mag),
            AttitudeFilter::Madgwick(f) => f.update(dt, gyr, acc, mag),
            AttitudeFilter::Mahony(f) => f.update(dt, gyr, acc, mag),
        }
    }

    /// The attitude, sensor → navigation: 9D when fed a field, else 6D.
    pub fn attitude(&self) -> UnitQuaternion<f64> {
        match self {
            AttitudeFilter::Vqf(f) => f.attitude(),
            AttitudeFilter::Madgwick(f) => f.attitude(),
            AttitudeFilter::Mahony(f) => f.attitude(),
        }
    }

    /// The filter's gyro bias estimate, rad/s, if it has one.
    pub fn bias(&self) -> Option<Vector3<f64>> {
        match self {
            AttitudeFilter::Vqf(f) => Some(f.bias()),
            AttitudeFilter::Madgwick(_) => None,
            AttitudeFilter::Mahony(f) => Some(f.bias()),
        }
    }
}

/// The attitude of a still sensor whose specific force is `f`: level (roll and pitch
/// from gravity, thesis eq. 3.9's inverse), yaw 0.
pub fn from_gravity(f: &Vector3<f64>) -> UnitQuaternion<f64> {
    let (roll, pitch) = crate::nav::strapdown::level(f);
    UnitQuaternion::from_euler_angles(roll, pitch, 0.0)
}
