//! The exact state of a rigid body at one instant, and what an ideal IMU on it measures.

use nalgebra::{UnitQuaternion, Vector3};

/// Position, velocity, acceleration (navigation frame, z up) and attitude of the sensor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kinematics {
    /// Position, m.
    pub p: Vector3<f64>,
    /// Velocity, m/s.
    pub v: Vector3<f64>,
    /// Acceleration, m/s².
    pub a: Vector3<f64>,
    /// Attitude, sensor to navigation frame.
    pub q: UnitQuaternion<f64>,
    /// Angular rate in the sensor frame, rad/s.
    pub w_b: Vector3<f64>,
    /// Angular acceleration in the sensor frame, rad/s².
    pub dw_b: Vector3<f64>,
    /// True while the sensor is at rest (zero velocity and rate by construction).
    pub still: bool,
}

impl Kinematics {
    /// At rest at `p` with attitude `q`.
    pub fn at_rest(p: Vector3<f64>, q: UnitQuaternion<f64>) -> Self {
        Kinematics {
            p,
            v: Vector3::zeros(),
            a: Vector3::zeros(),
            q,
            w_b: Vector3::zeros(),
            dw_b: Vector3::zeros(),
            still: true,
        }
    }

    /// Specific force in the sensor frame, m/s²: f_b = Rᵀ(a_n − g_n) with g_n = (0, 0, −g).
    pub fn specific_force(&self, g: f64) -> Vector3<f64> {
        self.q
            .inverse_transform_vector(&(self.a + Vector3::new(0.0, 0.0, g)))
    }
}

/// Attitude from ZYX Euler angles (roll φ, pitch θ, yaw ψ, rad): R = Rz(ψ)·Ry(θ)·Rx(φ).
pub fn from_euler(roll: f64, pitch: f64, yaw: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_euler_angles(roll, pitch, yaw)
}

/// Body rate (rad/s) from ZYX Euler angles and their rates:
/// ω_b = (φ̇ − ψ̇ sin θ, θ̇ cos φ + ψ̇ sin φ cos θ, −θ̇ sin φ + ψ̇ cos φ cos θ).
pub fn euler_rates_to_body(angles: [f64; 3], rates: [f64; 3]) -> Vector3<f64> {
    let [phi, theta, _] = angles;
    let [dphi, dtheta, dpsi] = rates;
    let (sf, cf) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    Vector3::new(
        dphi - dpsi * st,
        dtheta * cf + dpsi * sf * ct,
        -dtheta * sf + dpsi * cf * ct,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn level_rest_measures_plus_g_on_z() {
        let k = Kinematics::at_rest(Vector3::zeros(), UnitQuaternion::identity());
        assert_eq!(k.specific_force(9.8), Vector3::new(0.0, 0.0, 9.8));
        // Rolled 90° about x: gravity appears on +y... of the sensor frame.
        let k = Kinematics::at_rest(
            Vector3::zeros(),
            from_euler(std::f64::consts::FRAC_PI_2, 0.0, 0.0),
        );
        let f = k.specific_force(9.8);
        assert!((f - Vector3::new(0.0, 9.8, 0.0)).norm() < 1e-12, "{f}");
    }

    #[test]
    fn euler_rates_match_a_numerical_derivative() {
        let ang = |t: f64| [0.3 * t.sin(), 0.5 * t, -0.2 + t * t];
        let rate = |t: f64| [0.3 * t.cos(), 0.5, 2.0 * t];
        let t = 0.7;
        let h = 1e-6;
        let q = |t: f64| {
            let a = ang(t);
            from_euler(a[0], a[1], a[2])
        };
        // ω_b ≈ log(q(t)⁻¹ q(t+h)) / h
        let dq = q(t - h).inverse() * q(t + h);
        let numeric = dq.scaled_axis() / (2.0 * h);
        let exact = euler_rates_to_body(ang(t), rate(t));
        assert!((numeric - exact).norm() < 1e-6, "{numeric} vs {exact}");
    }
}
