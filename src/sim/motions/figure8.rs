//! `figure8`: a level figure-eight (lemniscate of Gerono) with the sensor heading along the path.

use nalgebra::{UnitQuaternion, Vector3};

use super::Motion;
use crate::sim::kinematics::Kinematics;
use crate::sim::profile::RampedPhase;

/// x = A sin u, y = (A/2) sin 2u with u(t) ramped smoothly; yaw follows the tangent,
/// which never vanishes on this curve, so the heading is defined even at rest.
#[derive(Debug, Clone)]
pub struct Figure8 {
    size: f64,
    phase: RampedPhase,
    rest: f64,
}

impl Figure8 {
    /// Half-width `size` m, `laps` at full speed of `period` s each, `ramp` s ramps, `rest` s at both ends.
    pub fn new(size: f64, laps: f64, period: f64, ramp: f64, rest: f64) -> Self {
        let phase = RampedPhase {
            t0: rest,
            ramp,
            cruise: laps * period,
            rate: 2.0 * std::f64::consts::PI / period,
        };
        Figure8 { size, phase, rest }
    }
}

impl Motion for Figure8 {
    fn duration(&self) -> f64 {
        self.phase.end() + self.rest
    }

    fn at(&self, t: f64) -> Kinematics {
        let (u, du, ddu) = self.phase.at(t);
        let a = self.size;
        let (su, cu) = u.sin_cos();
        let (s2, c2) = (2.0 * u).sin_cos();
        // Derivatives with respect to u.
        let (x, y) = (a * su, 0.5 * a * s2);
        let (xu, yu) = (a * cu, a * c2);
        let (xuu, yuu) = (-a * su, -2.0 * a * s2);
        let (xuuu, yuuu) = (-a * cu, -4.0 * a * c2);
        let n = xu * yuu - yu * xuu;
        let d = xu * xu + yu * yu;
        let nu = xu * yuuu - yu * xuuu;
        let d_u = 2.0 * (xu * xuu + yu * yuu);
        let yaw = yu.atan2(xu);
        let yaw_u = n / d;
        let yaw_uu = (nu * d - n * d_u) / (d * d);
        let w = yaw_u * du;
        let dw = yaw_uu * du * du + yaw_u * ddu;
        Kinematics {
            p: Vector3::new(x, y, 0.0),
            v: Vector3::new(xu * du, yu * du, 0.0),
            a: Vector3::new(xuu * du * du + xu * ddu, yuu * du * du + yu * ddu, 0.0),
            q: UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw),
            w_b: Vector3::new(0.0, 0.0, w),
            dw_b: Vector3::new(0.0, 0.0, dw),
            still: du == 0.0,
        }
    }
}
