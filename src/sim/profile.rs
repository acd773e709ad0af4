//! Smooth motion profiles with exact derivatives.

/// The minimum-jerk blend s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ on τ ∈ [0, 1] (Flash & Hogan 1985),
/// with ds/dτ and d²s/dτ²; zero velocity and acceleration at both ends.
pub fn min_jerk(tau: f64) -> (f64, f64, f64) {
    let t = tau.clamp(0.0, 1.0);
    let t2 = t * t;
    let t3 = t2 * t;
    (
        t3 * (10.0 - 15.0 * t + 6.0 * t2),
        30.0 * t2 * (1.0 - t) * (1.0 - t),
        60.0 * t * (1.0 - t) * (1.0 - 2.0 * t),
    )
}

/// The minimum-snap blend s(τ) = 35τ⁴ − 84τ⁵ + 70τ⁶ − 20τ⁷ on τ ∈ [0, 1], with ds/dτ and
/// d²s/dτ²; zero velocity, acceleration and jerk at both ends, so a motion that starts
/// from rest has no jerk step (which second-order integrators turn into drift).
pub fn min_snap(tau: f64) -> (f64, f64, f64) {
    let t = tau.clamp(0.0, 1.0);
    let o = 1.0 - t;
    let t4 = t.powi(4);
    (
        t4 * (35.0 - 84.0 * t + 70.0 * t * t - 20.0 * t * t * t),
        140.0 * (t * o).powi(3),
        420.0 * (t * o).powi(2) * (1.0 - 2.0 * t),
    )
}

/// The bump b(τ) = 256τ⁴(1−τ)⁴ (peak 1 at τ = ½, flat to the third derivative at both
/// ends), with db/dτ and d²b/dτ².
pub fn bump(tau: f64) -> (f64, f64, f64) {
    let u = tau.clamp(0.0, 1.0);
    let o = 1.0 - u;
    let d = 1.0 - 2.0 * u;
    (
        256.0 * (u * o).powi(4),
        1024.0 * (u * o).powi(3) * d,
        1024.0 * (3.0 * (u * o).powi(2) * d * d - 2.0 * (u * o).powi(3)),
    )
}

/// The integral of [`min_jerk`]: S(τ) = 2.5τ⁴ − 3τ⁵ + τ⁶, with S(1) = 1/2; for ramps of a
/// rate that rises smoothly from 0 to full (S is the angle covered, in units of rate × T).
pub fn min_jerk_integral(tau: f64) -> f64 {
    let t = tau.clamp(0.0, 1.0);
    let t4 = t.powi(4);
    t4 * (2.5 - 3.0 * t + t * t)
}

/// A phase that is 0 before `t0`, ramps its rate smoothly from 0 to `rate` over `ramp` s,
/// runs at `rate` for `cruise` s, and ramps back to 0 over `ramp` s.
/// Returns (phase, d/dt, d²/dt²) at time `t`.
#[derive(Debug, Clone, Copy)]
pub struct RampedPhase {
    /// Start time, s.
    pub t0: f64,
    /// Ramp duration, s (> 0).
    pub ramp: f64,
    /// Duration at full rate, s.
    pub cruise: f64,
    /// Full rate, phase units per s.
    pub rate: f64,
}

impl RampedPhase {
    /// End of the motion, s.
    pub fn end(&self) -> f64 {
        self.t0 + 2.0 * self.ramp + self.cruise
    }

    /// Phase covered by the whole motion.
    pub fn total(&self) -> f64 {
        self.rate * (self.ramp + self.cruise)
    }

    /// (phase, rate, rate derivative) at time `t`.
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        let (r, w, c) = (self.ramp, self.rate, self.cruise);
        let dt = t - self.t0;
        if dt <= 0.0 {
            return (0.0, 0.0, 0.0);
        }
        if dt < r {
            let tau = dt / r;
            let (s, ds, _) = min_jerk(tau);
            return (w * r * min_jerk_integral(tau), w * s, w * ds / r);
        }
        let up = 0.5 * w * r;
        if dt < r + c {
            return (up + w * (dt - r), w, 0.0);
        }
        if dt < 2.0 * r + c {
            let tau = (dt - r - c) / r;
            let (s, ds, _) = min_jerk(tau);
            // Ramp down is the mirror of the ramp up: rate w(1 − s).
            return (
                up + w * c + w * r * (tau - min_jerk_integral(tau)),
                w * (1.0 - s),
                -w * ds / r,
            );
        }
        (self.total(), 0.0, 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn min_jerk_ends_and_derivatives() {
        assert_eq!(min_jerk(0.0), (0.0, 0.0, 0.0));
        let (s, v, a) = min_jerk(1.0);
        assert!((s - 1.0).abs() < 1e-15 && v.abs() < 1e-15 && a.abs() < 1e-12);
        let h = 1e-6;
        for tau in [0.1, 0.37, 0.5, 0.81] {
            let (s0, v0, a0) = min_jerk(tau);
            let (sp, vp, _) = min_jerk(tau + h);
            let (sm, vm, _) = min_jerk(tau - h);
            assert!(((sp - sm) / (2.0 * h) - v0).abs() < 1e-8);
            assert!(((vp - vm) / (2.0 * h) - a0).abs() < 1e-6);
            let _ = s0;
        }
        assert!((min_jerk_integral(1.0) - 0.5).abs() < 1e-15);
    }

    #[test]
    fn snap_and_bump_derivatives() {
        let h = 1e-6;
        for f in [min_snap as fn(f64) -> (f64, f64, f64), bump] {
            for tau in [0.05, 0.3, 0.5, 0.77] {
                let (_, v0, a0) = f(tau);
                let (sp, vp, _) = f(tau + h);
                let (sm, vm, _) = f(tau - h);
                assert!(((sp - sm) / (2.0 * h) - v0).abs() < 1e-7);
                assert!(((vp - vm) / (2.0 * h) - a0).abs() < 1e-5);
            }
        }
        assert!((min_snap(1.0).0 - 1.0).abs() < 1e-12);
        assert_eq!(bump(0.5).0, 1.0);
    }

    #[test]
    fn ramped_phase_is_continuous_with_consistent_derivatives() {
        let p = RampedPhase {
            t0: 1.0,
            ramp: 2.0,
            cruise: 3.0,
            rate: 1.5,
        };
        assert!((p.total() - 1.5 * 5.0).abs() < 1e-12);
        let h = 1e-6;
        let mut t = 0.5;
        while t < 9.5 {
            let (ph, w, dw) = p.at(t);
            let (php, wp, _) = p.at(t + h);
            let (phm, wm, _) = p.at(t - h);
            assert!(((php - phm) / (2.0 * h) - w).abs() < 1e-6, "rate at {t}");
            assert!(((wp - wm) / (2.0 * h) - dw).abs() < 1e-4, "accel at {t}");
            let _ = ph;
            t += 0.173;
        }
        assert!((p.at(100.0).0 - p.total()).abs() < 1e-12);
    }
}
