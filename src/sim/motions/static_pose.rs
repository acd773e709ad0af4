//! `static`: the sensor held still in one orientation (noise and bias studies).

use nalgebra::{UnitQuaternion, Vector3};

use super::Motion;
use crate::sim::kinematics::Kinematics;

/// At rest with a fixed attitude for `duration` s.
#[derive(Debug, Clone)]
pub struct StaticPose {
    /// Attitude, sensor to navigation.
    pub q: UnitQuaternion<f64>,
    /// Length, s.
    pub duration: f64,
}

impl Motion for StaticPose {
    fn duration(&self) -> f64 {
        self.duration
    }

    fn at(&self, _t: f64) -> Kinematics {
        Kinematics::at_rest(Vector3::zeros(), self.q)
    }
}
