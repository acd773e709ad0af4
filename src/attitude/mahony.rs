//! Mahony's explicit complementary filter (R. Mahony, T. Hamel, J.-M. Pflimlin,
//! "Nonlinear complementary filters on the special orthogonal group", IEEE TAC 53(5),
//! 2008, section V): the gyro corrected by k_P times the cross product of the measured
//! and predicted gravity (and field) directions, plus k_I times its integral (a bias).

use nalgebra::{Quaternion, UnitQuaternion, Vector3};

/// The `ahrs` package's proportional gain, 1/s.
pub const KP: f64 = 1.0;

/// The `ahrs` package's integral gain, 1/s².
pub const KI: f64 = 0.3;

/// The filter.
#[derive(Debug, Clone)]
pub struct Mahony {
    kp: f64,
    ki: f64,
    q: Quaternion<f64>,
    /// The integral term: minus the gyro bias estimate, rad/s.
    integral: Vector3<f64>,
}

impl Mahony {
    /// A filter of gains `kp` (1/s) and `ki` (1/s²) from attitude `q0` (sensor → ENU).
    pub fn new(kp: f64, ki: f64, q0: UnitQuaternion<f64>) -> Mahony {
        Mahony {
            kp,
            ki,
            q: q0.into_inner(),
            integral: Vector3::zeros(),
        }
    }

    /// Takes one sample: rate `gyr` (rad/s) over `dt` s, specific force `acc`, field `mag`.
    pub fn update(
        &mut self,
        dt: f64,
        gyr: &Vector3<f64>,
        acc: &Vector3<f64>,
        mag: Option<&Vector3<f64>>,
    ) {
        let mut omega = *gyr;
        let an = acc.norm();
        if an > 0.0 {
            let r = UnitQuaternion::new_normalize(self.q);
            // Gravity and, in 9D, north as the sensor should see them.
            let mut error = (acc / an).cross(&r.inverse_transform_vector(&Vector3::z()));
            if let Some(m) = mag.filter(|m| m.norm() > 0.0) {
                let m = m / m.norm();
                let h = r * m;
                let b = Vector3::new(0.0, (h.x * h.x + h.y * h.y).sqrt(), h.z);
                error += m.cross(&r.inverse_transform_vector(&b));
            }
            self.integral += error * (self.ki * dt);
            omega += self.integral + error * self.kp;
        }
        let q_dot = self.q * Quaternion::from_imag(omega) * 0.5;
        self.q = (self.q + q_dot * dt).normalize();
    }

    /// The attitude, sensor → navigation (ENU; the heading arbitrary in 6D).
    pub fn attitude(&self) -> UnitQuaternion<f64> {
        UnitQuaternion::new_normalize(self.q)
    }

    /// The gyro bias the integral term has taken out, rad/s.
    pub fn bias(&self) -> Vector3<f64> {
        Vector3::zeros() - self.integral
    }
}
