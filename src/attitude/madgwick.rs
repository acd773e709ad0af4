//! Madgwick's gradient-descent filter (S. Madgwick, "An efficient orientation filter
//! for inertial and inertial/magnetic sensor arrays", 2010; eqs. 25–44 there): the
//! gyro's quaternion rate less β times the normalised gradient of the misfit between
//! the measured and the predicted gravity (and field) directions.

use nalgebra::{Matrix4x3, Matrix4x6, Quaternion, UnitQuaternion, Vector3, Vector6};

/// The gain of the `ahrs` package for 6D (gyro and accelerometer), rad/s.
pub const BETA_6D: f64 = 0.033;

/// The gain of the `ahrs` package for 9D (with the magnetometer), rad/s.
pub const BETA_9D: f64 = 0.041;

/// The filter.
#[derive(Debug, Clone)]
pub struct Madgwick {
    beta: f64,
    /// Sensor → the filter's earth frame (x along the field's horizontal part in 9D).
    q: Quaternion<f64>,
}

impl Madgwick {
    /// A filter of gain `beta` (rad/s) from attitude `q0` (sensor → navigation, ENU).
    pub fn new(beta: f64, q0: UnitQuaternion<f64>) -> Madgwick {
        Madgwick {
            beta,
            q: (north_west_from_enu() * q0).into_inner(),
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
        let q = self.q;
        let mut q_dot = q * Quaternion::from_imag(*gyr) * 0.5;
        if let Some(step) = self.gradient(acc, mag) {
            q_dot -= step * self.beta;
        }
        self.q = (q + q_dot * dt).normalize();
    }

    /// The normalised gradient of the misfit, as a quaternion rate; `None` when there
    /// is nothing to correct.
    fn gradient(&self, acc: &Vector3<f64>, mag: Option<&Vector3<f64>>) -> Option<Quaternion<f64>> {
        let an = acc.norm();
        if an == 0.0 {
            return None;
        }
        let a = acc / an;
        let q = self.q.normalize();
        let (w, x, y, z) = (q.w, q.i, q.j, q.k);
        let fa = Vector3::new(
            2.0 * (x * z - w * y) - a.x,
            2.0 * (w * x + y * z) - a.y,
            2.0 * (0.5 - x * x - y * y) - a.z,
        );
        let ja = Matrix4x3::new(
            -2.0 * y,
            2.0 * x,
            0.0, //
            2.0 * z,
            2.0 * w,
            -4.0 * x, //
            -2.0 * w,
            2.0 * z,
            -4.0 * y, //
            2.0 * x,
            2.0 * y,
            0.0,
        );
        let g = match mag.filter(|m| m.norm() > 0.0) {
            None => ja * fa,
            Some(m) => {
                let m = m / m.norm();
                // The field in the earth frame, turned onto the x–z plane.
                let h = q * Quaternion::from_imag(m) * q.conjugate();
                let (bx, bz) = ((h.i * h.i + h.j * h.j).sqrt(), h.k);
                let f = Vector6::new(
                    fa.x,
                    fa.y,
                    fa.z,
                    2.0 * bx * (0.5 - y * y - z * z) + 2.0 * bz * (x * z - w * y) - m.x,
                    2.0 * bx * (x * y - w * z) + 2.0 * bz * (w * x + y * z) - m.y,
                    2.0 * bx * (w * y + x * z) + 2.0 * bz * (0.5 - x * x - y * y) - m.z,
                );
                let j = Matrix4x6::new(
                    -2.0 * y,
                    2.0 * x,
                    0.0,
                    -2.0 * bz * y,
                    -2.0 * bx * z + 2.0 * bz * x,
                    2.0 * bx * y, //
                    2.0 * z,
                    2.0 * w,
                    -4.0 * x,
                    2.0 * bz * z,
                    2.0 * bx * y + 2.0 * bz * w,
                    2.0 * bx * z - 4.0 * bz * x, //
                    -2.0 * w,
                    2.0 * z,
                    -4.0 * y,
                    -4.0 * bx * y - 2.0 * bz * w,
                    2.0 * bx * x + 2.0 * bz * z,
                    2.0 * bx * w - 4.0 * bz * y, //
                    2.0 * x,
                    2.0 * y,
                    0.0,
                    -4.0 * bx * z + 2.0 * bz * x,
                    -2.0 * bx * w + 2.0 * bz * y,
                    2.0 * bx * x,
                );
                j * f
            }
        };
        let n = g.norm();
        (n > 0.0).then(|| Quaternion::new(g[0], g[1], g[2], g[3]) / n)
    }

    /// The attitude, sensor → navigation (ENU; the heading arbitrary in 6D).
    pub fn attitude(&self) -> UnitQuaternion<f64> {
        north_west_from_enu().inverse() * UnitQuaternion::new_normalize(self.q)
    }
}

/// The rotation from ENU to the filter's own north-west-up frame (−90° about z).
fn north_west_from_enu() -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&Vector3::z_axis(), -std::f64::consts::FRAC_PI_2)
}
