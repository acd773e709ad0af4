//! Attitude against an optical truth, as the BROAD benchmark scores it (Laidig,
//! Caruso, Cereatti & Seel, "BROAD — a benchmark for robust inertial orientation
//! estimation", Data 6(7), 2021, section 4): the error rotation in the navigation
//! frame split into inclination (the angle between true and estimated vertical) and
//! heading (about the vertical); for a 6D estimate the mean heading offset is removed
//! first, since its heading is arbitrary.

use nalgebra::{Quaternion, UnitQuaternion, Vector3};

/// The inclination and heading errors, degrees, of estimates `est` against `truth`
/// (pairs sensor → navigation), after removing their mean heading offset when
/// `remove_heading_offset`.
pub fn errors(
    est: &[UnitQuaternion<f64>],
    truth: &[UnitQuaternion<f64>],
    remove_heading_offset: bool,
) -> Vec<(f64, f64)> {
    let mut e: Vec<Quaternion<f64>> = est
        .iter()
        .zip(truth)
        .map(|(q, r)| (q * r.inverse()).into_inner())
        .collect();
    if remove_heading_offset && !e.is_empty() {
        // The circular mean of the error's yaw.
        let (s, c) = e.iter().fold((0.0, 0.0), |(s, c), q| {
            let yaw = (2.0 * (q.w * q.k + q.i * q.j)).atan2(1.0 - 2.0 * (q.j * q.j + q.k * q.k));
            (s + yaw.sin(), c + yaw.cos())
        });
        let offset = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), -s.atan2(c)).into_inner();
        for q in &mut e {
            *q = offset * *q;
        }
    }
    e.iter()
        .map(|q| {
            let (w, z) = (q.w.abs(), q.k);
            let inclination = 2.0 * (w * w + z * z).sqrt().min(1.0).acos();
            let heading = 2.0 * z.abs().atan2(w);
            (inclination.to_degrees(), heading.to_degrees())
        })
        .collect()
}

/// Root mean square of `x`.
pub fn rmse(x: impl IntoIterator<Item = f64>) -> f64 {
    let (s, n) = x
        .into_iter()
        .fold((0.0, 0usize), |(s, n), v| (s + v * v, n + 1));
    (s / n.max(1) as f64).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splits_tilt_from_heading() {
        let truth = UnitQuaternion::from_euler_angles(0.2, -0.1, 1.0);
        // A 3° tilt about the navigation x axis and a 10° heading error.
        let est = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 10f64.to_radians())
            * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 3f64.to_radians())
            * truth;
        let e = errors(&[est], &[truth], false);
        assert!(
            (e[0].0 - 3.0).abs() < 1e-9 && (e[0].1 - 10.0).abs() < 0.05,
            "{e:?}"
        );
        let e = errors(&[est], &[truth], true);
        assert!((e[0].0 - 3.0).abs() < 1e-9 && e[0].1 < 1e-6, "{e:?}");
        assert!((rmse([3.0, 4.0]) - 12.5f64.sqrt()).abs() < 1e-12);
    }
}
