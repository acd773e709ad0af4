//! Property tests (proptest, 200 cases from a fixed seed): the rotation
//! algebra the simulator and navigator share, the strapdown's exactness on motions its
//! scheme integrates without error, and the estimators' invariants.

use imukit::est::block::{BlockEstimator, Column, LinearModel};
use imukit::est::kalman::{Filter, SignalModel, smooth};
use imukit::nav::strapdown::{Method, Strapdown, level};
use imukit::sim::kinematics::{Kinematics, euler_rates_to_body, from_euler};
use nalgebra::{UnitQuaternion, Vector3};
use proptest::prelude::*;

const G: f64 = 9.80665;

fn vector(max: f64) -> impl Strategy<Value = Vector3<f64>> {
    (-max..max, -max..max, -max..max).prop_map(|(x, y, z)| Vector3::new(x, y, z))
}

/// Roll and yaw anywhere, pitch away from ±90° (where ZYX angles are singular).
fn angles() -> impl Strategy<Value = [f64; 3]> {
    (-3.1..3.1f64, -1.4..1.4f64, -3.1..3.1f64).prop_map(|(r, p, y)| [r, p, y])
}

/// Increasing time stamps from `n` intervals of 2–8 ms (uneven, as a real logger's).
fn times(n: std::ops::Range<usize>) -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec(0.002..0.008f64, n).prop_map(|dts| {
        let mut t = vec![0.0];
        for dt in dts {
            t.push(t.last().unwrap() + dt);
        }
        t
    })
}

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: 200,
        failure_persistence: None,
        // The same cases every run: a failure in CI is one anyone can reproduce.
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x1a2b_3c4d),
        ..ProptestConfig::default()
    }
}

proptest! {
    #![proptest_config(config())]

    /// The rate the simulator derives from Euler-angle rates is the derivative of the
    /// attitude: log(q(t−h)⁻¹ q(t+h)) / 2h.
    #[test]
    fn euler_rates_are_the_attitude_derivative(a in angles(), r in vector(2.0)) {
        let h = 1e-6;
        let at = |s: f64| from_euler(a[0] + r[0] * s, a[1] + r[1] * s, a[2] + r[2] * s);
        let numeric = (at(-h).inverse() * at(h)).scaled_axis() / (2.0 * h);
        let exact = euler_rates_to_body(a, [r[0], r[1], r[2]]);
        prop_assert!((numeric - exact).norm() < 1e-6 * (1.0 + exact.norm()), "{numeric} vs {exact}");
    }

    /// The specific force of a body rotated back to the navigation frame is its
    /// acceleration less gravity, for any attitude.
    #[test]
    fn specific_force_rotates_back_to_acceleration_plus_g(a in angles(), acc in vector(30.0)) {
        let mut k = Kinematics::at_rest(Vector3::zeros(), from_euler(a[0], a[1], a[2]));
        k.a = acc;
        let back = k.q * k.specific_force(G);
        prop_assert!((back - acc - Vector3::new(0.0, 0.0, G)).norm() < 1e-12 * (1.0 + acc.norm()));
    }

    /// Levelling makes any gravity reading vertical (yaw is what it cannot tell).
    #[test]
    fn levelling_makes_gravity_vertical(a in angles(), g in 0.5..20.0f64) {
        let q0 = from_euler(a[0], a[1], a[2]);
        let f = q0.inverse_transform_vector(&Vector3::new(0.0, 0.0, g));
        let (roll, pitch) = level(&f);
        let up = UnitQuaternion::from_euler_angles(roll, pitch, 0.0) * f;
        prop_assert!((up - Vector3::new(0.0, 0.0, g)).norm() < 1e-12 * g);
    }

    /// Composition and inverse: rotating by q₁q₂ is rotating by q₂ then q₁, and q⁻¹
    /// undoes q; the rotation vector round-trips below π.
    #[test]
    fn quaternions_compose_and_invert(p in vector(1.8), r in vector(1.8), v in vector(10.0)) {
        let (q1, q2) = (UnitQuaternion::from_scaled_axis(p), UnitQuaternion::from_scaled_axis(r));
        prop_assert!(((q1 * q2) * v - q1 * (q2 * v)).norm() < 1e-12 * (1.0 + v.norm()));
        prop_assert!((q1.inverse() * (q1 * v) - v).norm() < 1e-12 * (1.0 + v.norm()));
        prop_assert!((q1.scaled_axis() - p).norm() < 1e-12);
    }

    /// A constant rate about any axis is integrated exactly at any sample spacing: the
    /// exponential map of ω·Δt, no coning.
    #[test]
    fn strapdown_turns_exactly_at_a_constant_rate(
        a in angles(), w in vector(3.0), t in times(50..200), method in prop::sample::select(vec![Method::Quadratic, Method::Trapezoid])
    ) {
        let q0 = from_euler(a[0], a[1], a[2]);
        let mut s = Strapdown::new(method, G, q0, false);
        for &ti in &t {
            let q = q0 * UnitQuaternion::from_scaled_axis(w * ti);
            // At rest in translation: the specific force is gravity seen by the sensor.
            s.step(ti, q.inverse_transform_vector(&Vector3::new(0.0, 0.0, G)), w);
        }
        let end = q0 * UnitQuaternion::from_scaled_axis(w * t[t.len() - 1]);
        prop_assert!(s.state().q.angle_to(&end) < 1e-9, "{}", s.state().q.angle_to(&end));
        prop_assert!(s.state().p.norm() < 1e-9, "{}", s.state().p);
    }

    /// At a fixed attitude, a navigation acceleration quadratic in time is integrated
    /// exactly by the third-order scheme after its first interval (a linear one by the
    /// trapezoid throughout), at any spacing: v = ∫a, p = ∬a.
    #[test]
    fn strapdown_integrates_polynomial_acceleration_exactly(
        a in angles(), c0 in vector(3.0), c1 in vector(3.0), c2 in vector(3.0), t in times(20..200), quadratic in any::<bool>()
    ) {
        let q = from_euler(a[0], a[1], a[2]);
        let c2 = if quadratic { c2 } else { Vector3::zeros() };
        let method = if quadratic { Method::Quadratic } else { Method::Trapezoid };
        let acc = |t: f64| c0 + c1 * t + c2 * (t * t);
        let vel = |t: f64| c0 * t + c1 * (t * t / 2.0) + c2 * (t * t * t / 3.0);
        let pos = |t: f64| c0 * (t * t / 2.0) + c1 * (t * t * t / 6.0) + c2 * (t.powi(4) / 12.0);
        let mut s = Strapdown::new(method, G, q, false);
        for &ti in &t {
            let f = q.inverse_transform_vector(&(acc(ti) + Vector3::new(0.0, 0.0, G)));
            s.step(ti, f, Vector3::zeros());
        }
        let end = t[t.len() - 1];
        // The first interval has no sample before it: the trapezoid's h³a''/12 (and
        // h⁴a''/24 in position, carried on by its velocity error) is all that is left.
        let (h, curvature) = (t[1] - t[0], (c2 * 2.0).norm());
        let ev = h.powi(3) * curvature / 12.0;
        let ep = h.powi(4) * curvature / 24.0 + ev * (end - t[1]);
        prop_assert!((s.state().v - vel(end)).norm() < ev * 1.001 + 1e-10, "{} vs {}", s.state().v, vel(end));
        prop_assert!((s.state().p - pos(end)).norm() < ep * 1.001 + 1e-10, "{} vs {}", s.state().p, pos(end));
    }

    /// A block or Savitzky–Golay fit returns a noise-free polynomial of its degree
    /// exactly, and commutes with adding a constant and with scaling (θ̂ is linear in x).
    #[test]
    fn block_fits_are_exact_and_linear(
        t in times(10..120), model in 0usize..4, n in 3usize..12, c in prop::array::uniform3(-5.0..5.0f64),
        noise in prop::collection::vec(-1.0..1.0f64, 121), shift in -100.0..100.0f64, scale in 0.1..10.0f64
    ) {
        let model = [LinearModel::Const, LinearModel::Line, LinearModel::Quad, LinearModel::Sg(2)][model];
        let d = model.degree();
        let poly = |t: f64| c[0] + if d >= 1 { c[1] * t } else { 0.0 } + if d >= 2 { c[2] * t * t } else { 0.0 };
        let run = |x: &dyn Fn(usize, f64) -> f64| -> Vec<f64> {
            let mut e = BlockEstimator::new(model, &[Column { n, sigma: Some(0.1) }]);
            let mut out = Vec::new();
            for (i, &ti) in t.iter().enumerate() {
                e.push(ti, &[x(i, ti)], ());
                e.drain(|_, est, _| out.push(est[0]));
            }
            e.finish();
            e.drain(|_, est, _| out.push(est[0]));
            out
        };
        let exact = run(&|_, ti| poly(ti));
        prop_assert_eq!(exact.len(), t.len());
        for (e, &ti) in exact.iter().zip(&t) {
            prop_assert!((e - poly(ti)).abs() < 1e-7 * (1.0 + poly(ti).abs()), "{e} vs {}", poly(ti));
        }
        let noisy = run(&|i, ti| poly(ti) + noise[i]);
        let moved = run(&|i, ti| scale * (poly(ti) + noise[i]) + shift);
        for (a, b) in noisy.iter().zip(&moved) {
            prop_assert!((scale * a + shift - b).abs() < 1e-7 * (1.0 + b.abs()), "{a} → {b}");
        }
    }

    /// The Kalman filter and RTS smoother keep a constant signal constant and commute
    /// with adding a constant (both models, any q and r).
    #[test]
    fn kalman_smoothing_is_shift_equivariant(
        t in times(5..100), z in prop::collection::vec(-1.0..1.0f64, 101), shift in -50.0..50.0f64,
        lq in -8.0..2.0f64, lr in -6.0..0.0f64, cv in any::<bool>()
    ) {
        let model = if cv { SignalModel::Cv } else { SignalModel::Rw };
        let (q, r) = (10f64.powf(lq), 10f64.powf(lr));
        let run = |x: &dyn Fn(usize) -> f64| -> Vec<f64> {
            let mut f = Filter::new(model, q, r);
            let steps: Vec<_> = t.iter().enumerate().map(|(i, &ti)| f.update(ti, x(i)).1).collect();
            smooth(model, q, &steps).iter().map(|e| e.value).collect()
        };
        for v in run(&|_| shift) {
            prop_assert!((v - shift).abs() < 1e-9 * (1.0 + shift.abs()), "{v} vs {shift}");
        }
        let base = run(&|i| z[i]);
        let moved = run(&|i| z[i] + shift);
        for (a, b) in base.iter().zip(&moved) {
            prop_assert!((a + shift - b).abs() < 1e-8 * (1.0 + shift.abs()), "{a} + {shift} vs {b}");
        }
    }
}
