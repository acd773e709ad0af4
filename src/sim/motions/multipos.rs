//! `multipos`: static orientations joined by smooth rotations (thesis 3.2.3; the
//! static/rotation sequence of imu_tk-style calibration, Tedaldi et al. 2014).

use nalgebra::{Unit, UnitQuaternion, Vector3};
use rand::Rng;

use super::{Motion, locate};
use crate::sim::kinematics::Kinematics;
use crate::sim::profile::min_jerk;

/// Holds each orientation, then turns to the next about a fixed body axis with a
/// minimum-jerk angle profile, so the rate is exactly `u·Θ·ṡ(τ)/T`.
#[derive(Debug, Clone)]
pub struct MultiPosition {
    orientations: Vec<UnitQuaternion<f64>>,
    /// Per turn: body axis × angle (rad).
    turns: Vec<Vector3<f64>>,
    segments: Vec<f64>,
}

/// One step of a [`MultiPosition`]: a turn about a fixed body axis, then a hold.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    /// Body axis × angle of the turn, rad (a full turn ends where it began).
    pub turn: Vector3<f64>,
    /// Time of the turn, s.
    pub turn_time: f64,
    /// Time held after it, s.
    pub hold: f64,
}

impl MultiPosition {
    /// Starts with `first_hold` s at `orientations[0]`, then turns in `turn` s and holds `hold` s.
    pub fn new(
        orientations: Vec<UnitQuaternion<f64>>,
        first_hold: f64,
        hold: f64,
        turn: f64,
    ) -> Self {
        let steps = orientations
            .windows(2)
            .map(|w| Step {
                turn: (w[0].inverse() * w[1]).scaled_axis(),
                turn_time: turn,
                hold,
            })
            .collect();
        MultiPosition::from_steps(orientations[0], first_hold, steps)
    }

    /// Starts with `first_hold` s at `first`, then takes the `steps`.
    pub fn from_steps(first: UnitQuaternion<f64>, first_hold: f64, steps: Vec<Step>) -> Self {
        let mut orientations = vec![first];
        let mut segments = vec![first_hold];
        for s in &steps {
            let last = orientations[orientations.len() - 1];
            orientations.push(last * UnitQuaternion::from_scaled_axis(s.turn));
            segments.push(s.turn_time);
            segments.push(s.hold);
        }
        MultiPosition {
            orientations,
            turns: steps.iter().map(|s| s.turn).collect(),
            segments,
        }
    }

    /// The held orientations.
    pub fn orientations(&self) -> &[UnitQuaternion<f64>] {
        &self.orientations
    }
}

impl Motion for MultiPosition {
    fn duration(&self) -> f64 {
        self.segments.iter().sum()
    }

    fn at(&self, t: f64) -> Kinematics {
        let (seg, dt) = locate(&self.segments, t);
        if seg % 2 == 0 {
            return Kinematics::at_rest(Vector3::zeros(), self.orientations[seg / 2]);
        }
        let k = seg / 2;
        let time = self.segments[seg];
        let (s, ds, dds) = min_jerk(dt / time);
        let axis_angle = self.turns[k];
        let q = self.orientations[k] * UnitQuaternion::from_scaled_axis(axis_angle * s);
        let mut out = Kinematics::at_rest(Vector3::zeros(), q);
        out.w_b = axis_angle * (ds / time);
        out.dw_b = axis_angle * (dds / (time * time));
        out.still = false;
        out
    }
}

/// The Ferraris protocol (imucal's order): the six faces (+x, −x, +y, −y, +z, −z up)
/// held `hold` s each after an initial `rest` s with +z up and moves of `move_time` s,
/// then a turn of `angle` rad about each axis (x, y, z) while it points up, in
/// `turn_time` s, each followed by a hold.
pub fn ferraris(rest: f64, hold: f64, move_time: f64, turn_time: f64, angle: f64) -> MultiPosition {
    // The attitude with body direction `d` up.
    let up = |d: Vector3<f64>| {
        UnitQuaternion::rotation_between(&d, &Vector3::z()).unwrap_or_else(|| {
            UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
        })
    };
    let faces = [
        Vector3::x(),
        -Vector3::x(),
        Vector3::y(),
        -Vector3::y(),
        Vector3::z(),
        -Vector3::z(),
        Vector3::x(),
    ];
    let first = UnitQuaternion::identity();
    let mut q = first;
    let mut steps = Vec::new();
    let go = |q: &mut UnitQuaternion<f64>, next: UnitQuaternion<f64>, steps: &mut Vec<Step>| {
        steps.push(Step {
            turn: (q.inverse() * next).scaled_axis(),
            turn_time: move_time,
            hold,
        });
        *q = next;
    };
    for d in faces {
        go(&mut q, up(d), &mut steps);
    }
    for (axis, next) in [
        (Vector3::x(), Some(Vector3::y())),
        (Vector3::y(), Some(Vector3::z())),
        (Vector3::z(), None),
    ] {
        steps.push(Step {
            turn: axis * angle,
            turn_time,
            hold,
        });
        if let Some(n) = next {
            go(&mut q, up(n), &mut steps);
        }
    }
    MultiPosition::from_steps(first, rest, steps)
}

/// `n` attitudes whose gravity directions (in the sensor frame) are spread over the
/// sphere: the first is level, the others follow a randomly rotated Fibonacci lattice
/// in random order, each with a random heading.
pub fn spread_orientations(n: usize, rng: &mut impl Rng) -> Vec<UnitQuaternion<f64>> {
    let up = Vector3::z();
    let spin = UnitQuaternion::from_scaled_axis(
        crate::sim::random_unit(rng) * rng.random_range(0.0..std::f64::consts::PI),
    );
    let m = n.saturating_sub(1).max(1);
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    let mut dirs: Vec<Vector3<f64>> = (0..n.saturating_sub(1))
        .map(|i| {
            let z = 1.0 - 2.0 * (i as f64 + 0.5) / m as f64;
            let r = (1.0 - z * z).sqrt();
            let phi = golden * i as f64;
            spin * Vector3::new(r * phi.cos(), r * phi.sin(), z)
        })
        .collect();
    for i in (1..dirs.len()).rev() {
        dirs.swap(i, rng.random_range(0..=i));
    }
    let mut out = vec![UnitQuaternion::identity()];
    for d in dirs {
        // R maps the body gravity direction d to the navigation up axis: R·d = e_z.
        let tilt = UnitQuaternion::rotation_between(&d, &up).unwrap_or_else(|| {
            UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
        });
        let heading =
            UnitQuaternion::from_axis_angle(&Unit::new_unchecked(up), rng.random_range(-3.1..3.1));
        out.push(heading * tilt);
    }
    out.truncate(n);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn orientations_cover_the_sphere_and_turns_end_where_they_should() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let qs = spread_orientations(20, &mut rng);
        assert_eq!(qs.len(), 20);
        assert_eq!(qs[0], UnitQuaternion::identity());
        // Gravity in the body frame, d = Rᵀ e_z: every axis sees both signs.
        let dirs: Vec<Vector3<f64>> = qs
            .iter()
            .map(|q| q.inverse_transform_vector(&Vector3::z()))
            .collect();
        for axis in 0..3 {
            assert!(dirs.iter().any(|d| d[axis] > 0.7), "axis {axis} +");
            assert!(dirs.iter().any(|d| d[axis] < -0.7), "axis {axis} -");
        }
        let m = MultiPosition::new(qs.clone(), 5.0, 2.0, 1.5);
        assert!((m.duration() - (5.0 + 19.0 * 3.5)).abs() < 1e-12);
        let end_of_first_turn = m.at(5.0 + 1.5 - 1e-12);
        assert!(end_of_first_turn.q.angle_to(&qs[1]) < 1e-6);
        assert!(m.at(5.0 + 1.5 + 0.1).still);
        assert!(!m.at(5.0 + 0.75).still);
    }
}
