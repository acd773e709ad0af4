//! The same path at another speed: a motion replayed with its clock scaled, so every
//! position and attitude is visited in the same order, velocities and rates scaled by
//! the speed s and accelerations by s² (the thesis's proposed slower motions, whose
//! signal is weaker against the same sensor noise).

use super::Motion;
use crate::sim::kinematics::Kinematics;

/// `inner` travelled at `speed` times its own speed (0.5: half as fast, twice as long).
pub struct AtSpeed<M: Motion> {
    /// The motion replayed.
    pub inner: M,
    /// Speed factor, positive.
    pub speed: f64,
}

impl<M: Motion> Motion for AtSpeed<M> {
    fn duration(&self) -> f64 {
        self.inner.duration() / self.speed
    }

    fn at(&self, t: f64) -> Kinematics {
        let s = self.speed;
        let k = self.inner.at(t * s);
        Kinematics {
            v: k.v * s,
            a: k.a * (s * s),
            w_b: k.w_b * s,
            dw_b: k.dw_b * (s * s),
            ..k
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::motions::Square;

    #[test]
    fn half_speed_visits_the_same_path_with_quartered_accelerations() {
        let fast = Square::new(0.6, 2.0, 1.0, 2.0, 0.0);
        let slow = AtSpeed {
            inner: Square::new(0.6, 2.0, 1.0, 2.0, 0.0),
            speed: 0.5,
        };
        assert!((slow.duration() - 2.0 * fast.duration()).abs() < 1e-12);
        for i in 0..50 {
            let t = fast.duration() * i as f64 / 50.0;
            let (a, b) = (fast.at(t), slow.at(2.0 * t));
            assert!((a.p - b.p).norm() < 1e-12);
            assert!((a.v * 0.5 - b.v).norm() < 1e-12);
            assert!((a.a * 0.25 - b.a).norm() < 1e-12);
        }
    }
}
