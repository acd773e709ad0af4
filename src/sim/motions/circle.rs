//! `circle`: a turntable (the thesis's 0.22 m centrifuge, thesis 3.3): the sensor on an
//! arm rotating about the vertical axis, turning with it.

use nalgebra::{UnitQuaternion, Vector3};

use super::Motion;
use crate::sim::kinematics::Kinematics;
use crate::sim::profile::RampedPhase;

/// Arm angle φ(t) spins up smoothly, turns at constant rate, spins down; the sensor sits
/// at radius r with its x axis radial, so p = r(cos φ − 1, sin φ, 0) and R = Rz(φ).
#[derive(Debug, Clone)]
pub struct Circle {
    radius: f64,
    phase: RampedPhase,
    rest: f64,
}

impl Circle {
    /// `radius` m, `turns` at full speed of `period` s each, `spin` s ramps, `rest` s at both ends.
    pub fn new(radius: f64, turns: f64, period: f64, spin: f64, rest: f64) -> Self {
        let phase = RampedPhase {
            t0: rest,
            ramp: spin,
            cruise: turns * period,
            rate: 2.0 * std::f64::consts::PI / period,
        };
        Circle {
            radius,
            phase,
            rest,
        }
    }
}

impl Motion for Circle {
    fn duration(&self) -> f64 {
        self.phase.end() + self.rest
    }

    fn at(&self, t: f64) -> Kinematics {
        let (phi, w, dw) = self.phase.at(t);
        let (s, c) = phi.sin_cos();
        let r = self.radius;
        Kinematics {
            p: Vector3::new(r * (c - 1.0), r * s, 0.0),
            v: Vector3::new(-r * w * s, r * w * c, 0.0),
            a: Vector3::new(-r * (w * w * c + dw * s), r * (-w * w * s + dw * c), 0.0),
            q: UnitQuaternion::from_axis_angle(&Vector3::z_axis(), phi),
            w_b: Vector3::new(0.0, 0.0, w),
            dw_b: Vector3::new(0.0, 0.0, dw),
            still: w == 0.0,
        }
    }
}
