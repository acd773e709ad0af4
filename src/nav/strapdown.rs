//! Strapdown integration: attitude from the gyro, specific force rotated to the
//! navigation frame (z up), gravity removed, velocity and position integrated.

use nalgebra::{UnitQuaternion, Vector3};

/// The integration scheme.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Method {
    /// Second order: attitude by the exponential map of the mean rate over each
    /// interval, trapezoidal velocity, position exact for a linearly varying acceleration.
    Trapezoid,
    /// The thesis's eq. 3.11–3.12 in its own order: v_n = a_n Δt + v_{n−1}, then
    /// x_n = ½ a_n Δt² + v_n Δt + x_{n−1}, with the sample's own acceleration.
    Thesis,
}

/// The navigation state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// Attitude, sensor to navigation.
    pub q: UnitQuaternion<f64>,
    /// Velocity, m/s.
    pub v: Vector3<f64>,
    /// Position, m.
    pub p: Vector3<f64>,
}

/// What the next step needs from the previous sample.
#[derive(Debug, Clone, Copy)]
struct Previous {
    t: f64,
    w: Vector3<f64>,
    a: Vector3<f64>,
}

/// A strapdown integrator fed one sample at a time.
#[derive(Debug, Clone)]
pub struct Strapdown {
    method: Method,
    g: f64,
    planar: bool,
    state: State,
    /// The previous sample: time, rate, navigation-frame acceleration.
    prev: Option<Previous>,
}

impl Strapdown {
    /// Starts at rest at the origin with attitude `q`; `planar` forces the vertical
    /// acceleration and velocity to zero (the thesis's 2-D case).
    pub fn new(method: Method, g: f64, q: UnitQuaternion<f64>, planar: bool) -> Self {
        Strapdown {
            method,
            g,
            planar,
            state: State {
                q,
                v: Vector3::zeros(),
                p: Vector3::zeros(),
            },
            prev: None,
        }
    }

    /// The state.
    pub fn state(&self) -> &State {
        &self.state
    }

    fn nav_acc(&self, q: &UnitQuaternion<f64>, f: &Vector3<f64>) -> Vector3<f64> {
        let mut a = q * f - Vector3::new(0.0, 0.0, self.g);
        if self.planar {
            a.z = 0.0;
        }
        a
    }

    /// Takes the bias-free sample (specific force `f`, m/s², rate `w`, rad/s) at time `t`.
    pub fn step(&mut self, t: f64, f: Vector3<f64>, w: Vector3<f64>) -> &State {
        let Some(Previous {
            t: t0,
            w: w0,
            a: a0,
        }) = self.prev
        else {
            let a = self.nav_acc(&self.state.q, &f);
            self.prev = Some(Previous { t, w, a });
            return &self.state;
        };
        let dt = (t - t0).max(0.0);
        let s = &mut self.state;
        match self.method {
            Method::Trapezoid => {
                s.q *= UnitQuaternion::from_scaled_axis((w0 + w) * (0.5 * dt));
                s.q.renormalize();
                let q = s.q;
                let a = self.nav_acc(&q, &f);
                let s = &mut self.state;
                s.p += s.v * dt + (a0 * 2.0 + a) * (dt * dt / 6.0);
                s.v += (a0 + a) * (0.5 * dt);
                self.prev = Some(Previous { t, w, a });
            }
            Method::Thesis => {
                s.q *= UnitQuaternion::from_scaled_axis(w * dt);
                let q = s.q;
                let a = self.nav_acc(&q, &f);
                let s = &mut self.state;
                s.v += a * dt;
                s.p += a * (0.5 * dt * dt) + s.v * dt;
                self.prev = Some(Previous { t, w, a });
            }
        }
        if self.planar {
            self.state.v.z = 0.0;
            self.state.p.z = 0.0;
        }
        &self.state
    }
}

/// Roll and pitch (rad) that level a sensor whose mean specific force at rest is `f`:
/// roll = atan2(f_y, f_z), pitch = atan2(−f_x, √(f_y² + f_z²)).
pub fn level(f: &Vector3<f64>) -> (f64, f64) {
    (f.y.atan2(f.z), (-f.x).atan2((f.y * f.y + f.z * f.z).sqrt()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn levelling_makes_gravity_vertical() {
        let q0 = UnitQuaternion::from_euler_angles(0.3, -0.4, 0.0);
        let f = q0.inverse_transform_vector(&Vector3::new(0.0, 0.0, 9.8));
        let (r, p) = level(&f);
        let q = UnitQuaternion::from_euler_angles(r, p, 0.0);
        assert!((q * f - Vector3::new(0.0, 0.0, 9.8)).norm() < 1e-12);
    }
}
