//! `waypoints FILE`: a motion through given positions and attitudes, minimum-jerk
//! between consecutive waypoints (at rest at each one).

use nalgebra::Vector3;

use super::{Motion, locate};
use crate::error::{Error, Result};
use crate::sim::kinematics::{Kinematics, euler_rates_to_body, from_euler};
use crate::sim::profile::min_jerk;

/// One waypoint: time (s), position (m), roll/pitch/yaw (rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Waypoint {
    /// Time, s.
    pub t: f64,
    /// Position, m.
    pub p: [f64; 3],
    /// Roll, pitch, yaw (ZYX), rad.
    pub rpy: [f64; 3],
}

/// Minimum-jerk blends of position and ZYX Euler angles between waypoints; the body rate
/// comes from the Euler rates, so attitude and rate are consistent to rounding.
#[derive(Debug, Clone)]
pub struct Waypoints {
    points: Vec<Waypoint>,
    segments: Vec<f64>,
}

impl Waypoints {
    /// At least two waypoints with strictly increasing times; time is shifted to start at 0.
    pub fn new(mut points: Vec<Waypoint>) -> Result<Self> {
        if points.len() < 2 {
            return Err(Error::input(format!(
                "waypoints: {} waypoint(s) given, at least 2 are needed",
                points.len()
            )));
        }
        for (i, w) in points.windows(2).enumerate() {
            if w[1].t <= w[0].t {
                return Err(Error::input(format!(
                    "waypoints: time must increase, but waypoint {} is at {} s after {} s",
                    i + 2,
                    w[1].t,
                    w[0].t
                )));
            }
        }
        let t0 = points[0].t;
        for p in &mut points {
            p.t -= t0;
        }
        let segments = points.windows(2).map(|w| w[1].t - w[0].t).collect();
        Ok(Waypoints { points, segments })
    }
}

impl Motion for Waypoints {
    fn duration(&self) -> f64 {
        self.points.last().map_or(0.0, |p| p.t)
    }

    fn at(&self, t: f64) -> Kinematics {
        let (i, dt) = locate(&self.segments, t);
        let (a, b) = (self.points[i], self.points[i + 1]);
        let len = self.segments[i];
        let (s, ds, dds) = min_jerk(dt / len);
        let blend = |x: f64, y: f64| {
            let d = y - x;
            (x + d * s, d * ds / len, d * dds / (len * len))
        };
        let mut p = [0.0; 3];
        let mut v = [0.0; 3];
        let mut acc = [0.0; 3];
        let mut ang = [0.0; 3];
        let mut rate = [0.0; 3];
        let mut drate = [0.0; 3];
        for k in 0..3 {
            (p[k], v[k], acc[k]) = blend(a.p[k], b.p[k]);
            (ang[k], rate[k], drate[k]) = blend(a.rpy[k], b.rpy[k]);
        }
        let w_b = euler_rates_to_body(ang, rate);
        // dω_b by a central difference of the exact ω_b (used only for lever arms).
        let h = 1e-6 * len;
        let w_at = |tt: f64| {
            let (s, ds, _) = min_jerk(tt / len);
            let mut an = [0.0; 3];
            let mut ra = [0.0; 3];
            for k in 0..3 {
                an[k] = a.rpy[k] + (b.rpy[k] - a.rpy[k]) * s;
                ra[k] = (b.rpy[k] - a.rpy[k]) * ds / len;
            }
            euler_rates_to_body(an, ra)
        };
        let dw_b = (w_at((dt + h).min(len)) - w_at((dt - h).max(0.0))) / (2.0 * h);
        let _ = drate;
        let moving = a.p != b.p || a.rpy != b.rpy;
        Kinematics {
            p: Vector3::from(p),
            v: Vector3::from(v),
            a: Vector3::from(acc),
            q: from_euler(ang[0], ang[1], ang[2]),
            w_b,
            dw_b,
            still: !moving || dt <= 0.0 || dt >= len,
        }
    }
}
