//! Reference motions: each gives the exact kinematics at any time of its span.

mod circle;
mod figure8;
mod multipos;
mod speed;
mod square;
mod static_pose;
pub mod walk;
mod waypoints;

pub use circle::Circle;
pub use figure8::Figure8;
pub use multipos::{MultiPosition, Step, ferraris, spread_orientations};
pub use speed::AtSpeed;
pub use square::Square;
pub use static_pose::StaticPose;
pub use walk::Walk;
pub use walk::WalkParams;
pub use waypoints::{Waypoint, Waypoints};

use super::kinematics::Kinematics;

/// A motion of the sensor over `[0, duration]` with exact derivatives.
pub trait Motion {
    /// Length of the motion, s.
    fn duration(&self) -> f64;
    /// The exact state at time `t` (s); times outside the span hold the end states.
    fn at(&self, t: f64) -> Kinematics;
}

impl Motion for Box<dyn Motion> {
    fn duration(&self) -> f64 {
        self.as_ref().duration()
    }

    fn at(&self, t: f64) -> Kinematics {
        self.as_ref().at(t)
    }
}

/// Finds which of consecutive segments (given by their durations) holds time `t`:
/// returns the index and the time since that segment began.
pub(crate) fn locate(durations: &[f64], t: f64) -> (usize, f64) {
    let mut start = 0.0;
    for (i, d) in durations.iter().enumerate() {
        if t < start + d || i + 1 == durations.len() {
            return (i, (t - start).max(0.0));
        }
        start += d;
    }
    (0, t.max(0.0))
}
