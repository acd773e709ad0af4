//! `square`: the thesis's 0.6 m square on a wooden frame (thesis 3.3), translation only.

use nalgebra::{UnitQuaternion, Vector3};

use super::{Motion, locate};
use crate::sim::kinematics::Kinematics;
use crate::sim::profile::min_jerk;

/// A horizontal square traversed counter-clockwise (+x, +y, −x, −y) with minimum-jerk
/// legs, pauses at the corners and rests at both ends; the frame may be tilted about x
/// (the unlevelled surface of thesis figure 3.11), and the sensor tilts with it.
#[derive(Debug, Clone)]
pub struct Square {
    side: f64,
    leg: f64,
    tilt: UnitQuaternion<f64>,
    segments: Vec<f64>,
}

impl Square {
    /// A square of `side` m, `leg` s per side, `pause` s at corners, `rest` s at each end, tilted `tilt` rad.
    pub fn new(side: f64, leg: f64, pause: f64, rest: f64, tilt: f64) -> Self {
        let segments = vec![rest, leg, pause, leg, pause, leg, pause, leg, rest];
        Square {
            side,
            leg,
            tilt: UnitQuaternion::from_axis_angle(&Vector3::x_axis(), tilt),
            segments,
        }
    }
}

const CORNERS: [[f64; 2]; 5] = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]];

impl Motion for Square {
    fn duration(&self) -> f64 {
        self.segments.iter().sum()
    }

    fn at(&self, t: f64) -> Kinematics {
        let (seg, dt) = locate(&self.segments, t);
        let corner = |i: usize| Vector3::new(CORNERS[i][0], CORNERS[i][1], 0.0) * self.side;
        if seg % 2 == 0 {
            let p = corner(seg.div_ceil(2).min(4));
            return Kinematics::at_rest(self.tilt * p, self.tilt);
        }
        let leg = seg / 2;
        let (from, to) = (corner(leg), corner(leg + 1));
        let (s, ds, dds) = min_jerk(dt / self.leg);
        let d = to - from;
        Kinematics {
            p: self.tilt * (from + d * s),
            v: self.tilt * (d * (ds / self.leg)),
            a: self.tilt * (d * (dds / (self.leg * self.leg))),
            q: self.tilt,
            w_b: Vector3::zeros(),
            dw_b: Vector3::zeros(),
            still: false,
        }
    }
}
