//! `walk`: a foot-mounted gait, stance phases at zero velocity and swings with lift and
//! pitch (the case zero-velocity updates exist for: Skog et al. 2010, OpenShoe).

use nalgebra::{UnitQuaternion, Vector3};

use super::{Motion, locate};
use crate::sim::kinematics::Kinematics;
use crate::sim::profile::{bump, min_snap};

/// Straight walk along `heading`: each step is a swing (forward by `stride` with a
/// minimum-snap profile, lift h·b(τ), pitch θm·sin 2πτ·b(τ) about the foot's lateral
/// axis, with b the [`bump`]) followed by a stance at rest. Every profile is flat to
/// the third derivative at the ends of the swing, so the truth has no jerk steps.
#[derive(Debug, Clone)]
pub struct Walk {
    steps: usize,
    stride: f64,
    swing: f64,
    lift: f64,
    pitch: f64,
    heading: UnitQuaternion<f64>,
    segments: Vec<f64>,
}

/// Parameters of [`Walk::new`].
#[derive(Debug, Clone, Copy)]
pub struct WalkParams {
    /// Number of steps of this foot.
    pub steps: usize,
    /// Forward distance per step, m.
    pub stride: f64,
    /// Swing duration, s.
    pub swing: f64,
    /// Stance duration, s.
    pub stance: f64,
    /// Peak foot lift, m.
    pub lift: f64,
    /// Peak pitch, rad.
    pub pitch: f64,
    /// Walking direction from +x, rad.
    pub heading: f64,
    /// Rest before the first and after the last step, s.
    pub rest: f64,
}

impl Walk {
    /// A walk as `p` describes it.
    pub fn new(p: WalkParams) -> Self {
        let mut segments = vec![p.rest];
        for i in 0..p.steps {
            segments.push(p.swing);
            segments.push(if i + 1 == p.steps { p.rest } else { p.stance });
        }
        Walk {
            steps: p.steps,
            stride: p.stride,
            swing: p.swing,
            lift: p.lift,
            pitch: p.pitch,
            heading: UnitQuaternion::from_axis_angle(&Vector3::z_axis(), p.heading),
            segments,
        }
    }

    /// Distance walked, m.
    pub fn distance(&self) -> f64 {
        self.steps as f64 * self.stride
    }
}

impl Motion for Walk {
    fn duration(&self) -> f64 {
        self.segments.iter().sum()
    }

    fn at(&self, t: f64) -> Kinematics {
        let (seg, dt) = locate(&self.segments, t);
        let done = seg / 2;
        if seg % 2 == 0 || self.steps == 0 {
            let p = self.heading * Vector3::new(done as f64 * self.stride, 0.0, 0.0);
            return Kinematics::at_rest(p, self.heading);
        }
        let tt = self.swing;
        let tau = (dt / tt).clamp(0.0, 1.0);
        let (s, ds, dds) = min_snap(tau);
        let x0 = done as f64 * self.stride;
        let (b, db, ddb) = bump(tau);
        let (z, dz, ddz) = (self.lift * b, self.lift * db, self.lift * ddb);
        let two_pi = 2.0 * std::f64::consts::PI;
        let (sn, cs) = (two_pi * tau).sin_cos();
        let th = self.pitch * sn * b;
        let dth = self.pitch * (two_pi * cs * b + sn * db);
        let ddth = self.pitch * (-two_pi * two_pi * sn * b + 2.0 * two_pi * cs * db + sn * ddb);
        let local = |x: f64, z: f64| self.heading * Vector3::new(x, 0.0, z);
        Kinematics {
            p: local(x0 + self.stride * s, z),
            v: local(self.stride * ds / tt, dz / tt),
            a: local(self.stride * dds / (tt * tt), ddz / (tt * tt)),
            q: self.heading * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), th),
            w_b: Vector3::new(0.0, dth / tt, 0.0),
            dw_b: Vector3::new(0.0, ddth / (tt * tt), 0.0),
            still: false,
        }
    }
}
