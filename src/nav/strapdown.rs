//! Strapdown integration: attitude from the gyro, specific force rotated to the
//! navigation frame (z up), gravity removed, velocity and position integrated.

use nalgebra::{UnitQuaternion, Vector3};

/// The integration scheme.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum Method {
    /// Third order: rate and navigation-frame acceleration follow the quadratic through
    /// the last three samples (Adams–Moulton, any spacing), attitude by the exponential
    /// map of the integrated rate plus the coning term; second order on the first step
    /// and after a duplicated time stamp.
    Quadratic,
    /// Second order: rate and acceleration linear over each interval (trapezoid),
    /// attitude by the exponential map of the mean rate plus the coning term.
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

impl State {
    /// At rest at the origin with attitude `q`.
    pub fn at_rest(q: UnitQuaternion<f64>) -> State {
        State {
            q,
            v: Vector3::zeros(),
            p: Vector3::zeros(),
        }
    }
}

/// A sample the next step interpolates through: time (s), bias-free rate (rad/s) and
/// navigation-frame acceleration with gravity removed (m/s²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Knot {
    /// Time, s.
    pub t: f64,
    /// Angular rate, sensor frame, rad/s.
    pub w: Vector3<f64>,
    /// Acceleration, navigation frame, gravity removed, m/s².
    pub a: Vector3<f64>,
}

/// Half the second derivative of the quadratic through three knots' values at the
/// middle knot, times the last interval squared: the Adams–Moulton correction term
/// h²f''/2 (0 when a spacing is zero).
fn curvature(
    h0: f64,
    h: f64,
    y0: &Vector3<f64>,
    y1: &Vector3<f64>,
    y2: &Vector3<f64>,
) -> Vector3<f64> {
    if h0 <= 0.0 || h <= 0.0 {
        return Vector3::zeros();
    }
    // f'' = 2[(y2 − y1)/h − (y1 − y0)/h0]/(h + h0)
    ((y2 - y1) / h - (y1 - y0) / h0) * (2.0 / (h + h0))
}

/// One step of [`Method::Quadratic`] (or [`Method::Trapezoid`] when `before` is
/// `None`) from knot `last` to the sample at time `t` with rate `w` and specific force
/// `f`; `nav_acc` maps (attitude, specific force) to the navigation-frame acceleration.
/// Returns the new knot.
///
/// For a value y sampled at knots, ∫ over the last interval h is the trapezoid
/// minus h³y''/12 and the double integral is (2y₁ + y₂)h²/6 − h⁴y''/24, both exact for
/// a quadratic; y'' comes from the quadratic through the three knots. The rotation
/// vector adds the coning term (ω₁ × ω₂)h²/12 (Bortz's equation to third order).
pub fn advance(
    s: &mut State,
    before: Option<&Knot>,
    last: &Knot,
    t: f64,
    w: Vector3<f64>,
    f: &Vector3<f64>,
    nav_acc: impl Fn(&UnitQuaternion<f64>, &Vector3<f64>) -> Vector3<f64>,
) -> Knot {
    let h = (t - last.t).max(0.0);
    let h0 = before.map_or(0.0, |b| last.t - b.t);
    let mut phi = (last.w + w) * (0.5 * h) + last.w.cross(&w) * (h * h / 12.0);
    if let Some(b) = before {
        phi -= curvature(h0, h, &b.w, &last.w, &w) * (h * h * h / 12.0);
    }
    s.q *= UnitQuaternion::from_scaled_axis(phi);
    s.q.renormalize();
    let a = nav_acc(&s.q, f);
    translate(s, before, last, t, &a);
    Knot { t, w, a }
}

/// The velocity and position part of [`advance`]: the navigation-frame acceleration
/// `a` at time `t` integrated from knot `last` (through `before` to third order).
fn translate(s: &mut State, before: Option<&Knot>, last: &Knot, t: f64, a: &Vector3<f64>) {
    let h = (t - last.t).max(0.0);
    let h0 = before.map_or(0.0, |b| last.t - b.t);
    let a = *a;
    let mut dv = (last.a + a) * (0.5 * h);
    let mut dp = s.v * h + (last.a * 2.0 + a) * (h * h / 6.0);
    if let Some(b) = before {
        // The acceleration's curvature needs a from this step, hence after the rotation.
        let c = curvature(h0, h, &b.a, &last.a, &a);
        dv -= c * (h * h * h / 12.0);
        dp -= c * (h * h * h * h / 24.0);
    }
    s.p += dp;
    s.v += dv;
}

/// A strapdown integrator fed one sample at a time.
#[derive(Debug, Clone)]
pub struct Strapdown {
    method: Method,
    g: f64,
    planar: bool,
    state: State,
    /// The last two samples, newest last.
    knots: [Option<Knot>; 2],
}

impl Strapdown {
    /// Starts at rest at the origin with attitude `q`; `planar` forces the vertical
    /// acceleration and velocity to zero (the thesis's 2-D case).
    pub fn new(method: Method, g: f64, q: UnitQuaternion<f64>, planar: bool) -> Self {
        Strapdown {
            method,
            g,
            planar,
            state: State::at_rest(q),
            knots: [None, None],
        }
    }

    /// The state.
    pub fn state(&self) -> &State {
        &self.state
    }

    fn nav_acc(g: f64, planar: bool, q: &UnitQuaternion<f64>, f: &Vector3<f64>) -> Vector3<f64> {
        let mut a = q * f - Vector3::new(0.0, 0.0, g);
        if planar {
            a.z = 0.0;
        }
        a
    }

    /// Takes the bias-free sample (specific force `f`, m/s², rate `w`, rad/s) at time `t`.
    pub fn step(&mut self, t: f64, f: Vector3<f64>, w: Vector3<f64>) -> &State {
        let (g, planar) = (self.g, self.planar);
        let acc = |q: &UnitQuaternion<f64>, f: &Vector3<f64>| Self::nav_acc(g, planar, q, f);
        let Some(last) = self.knots[1] else {
            let a = acc(&self.state.q, &f);
            self.knots[1] = Some(Knot { t, w, a });
            return &self.state;
        };
        let s = &mut self.state;
        let knot = match self.method {
            Method::Quadratic => advance(s, self.knots[0].as_ref(), &last, t, w, &f, acc),
            Method::Trapezoid => advance(s, None, &last, t, w, &f, acc),
            Method::Thesis => {
                let dt = (t - last.t).max(0.0);
                s.q *= UnitQuaternion::from_scaled_axis(w * dt);
                let a = acc(&s.q, &f);
                s.v += a * dt;
                s.p += a * (0.5 * dt * dt) + s.v * dt;
                Knot { t, w, a }
            }
        };
        self.advance_knots(last, knot)
    }

    /// Takes a sample whose attitude `q` (sensor → navigation) another filter gave:
    /// the specific force `f` (m/s², bias-free) rotated by it and integrated as in
    /// [`step`](Self::step); no gyro involved.
    pub fn step_at(&mut self, t: f64, f: Vector3<f64>, q: UnitQuaternion<f64>) -> &State {
        let a = Self::nav_acc(self.g, self.planar, &q, &f);
        let w = Vector3::zeros();
        self.state.q = q;
        let Some(last) = self.knots[1] else {
            self.knots[1] = Some(Knot { t, w, a });
            return &self.state;
        };
        let s = &mut self.state;
        match self.method {
            Method::Quadratic => translate(s, self.knots[0].as_ref(), &last, t, &a),
            Method::Trapezoid => translate(s, None, &last, t, &a),
            Method::Thesis => {
                let dt = (t - last.t).max(0.0);
                s.v += a * dt;
                s.p += a * (0.5 * dt * dt) + s.v * dt;
            }
        }
        self.advance_knots(last, Knot { t, w, a })
    }

    fn advance_knots(&mut self, last: Knot, knot: Knot) -> &State {
        self.knots = [Some(last), Some(knot)];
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

    #[test]
    fn the_quadratic_scheme_is_exact_for_a_quadratic_acceleration() {
        // a(t) = (1 + 2t + 3t², 0, 0) with irregular steps, no rotation.
        let acc = |t: f64| Vector3::new(1.0 + 2.0 * t + 3.0 * t * t, 0.0, 0.0);
        let nav = |_: &UnitQuaternion<f64>, f: &Vector3<f64>| *f;
        let times = [0.0, 0.1, 0.25, 0.3, 0.42, 0.6];
        let mut s = State::at_rest(UnitQuaternion::identity());
        let mut knots = vec![Knot {
            t: 0.0,
            w: Vector3::zeros(),
            a: acc(0.0),
        }];
        // The first step is second order: start from the exact state after it.
        let t1: f64 = times[1];
        s.v.x = t1 + t1 * t1 + t1.powi(3);
        s.p.x = t1 * t1 / 2.0 + t1.powi(3) / 3.0 + t1.powi(4) / 4.0;
        knots.push(Knot {
            t: t1,
            w: Vector3::zeros(),
            a: acc(t1),
        });
        for &t in &times[2..] {
            let n = knots.len();
            let k = advance(
                &mut s,
                Some(&knots[n - 2]),
                &knots[n - 1],
                t,
                Vector3::zeros(),
                &acc(t),
                nav,
            );
            knots.push(k);
            let v = t + t * t + t.powi(3);
            let p = t * t / 2.0 + t.powi(3) / 3.0 + t.powi(4) / 4.0;
            assert!((s.v.x - v).abs() < 1e-14, "v at {t}: {} vs {v}", s.v.x);
            assert!((s.p.x - p).abs() < 1e-14, "p at {t}: {} vs {p}", s.p.x);
        }
    }
}
