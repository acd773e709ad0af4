//! The attitude figure's data: roll, pitch and yaw from quaternion columns, and a
//! reference's resampled onto the estimate's times.

use nalgebra::{Quaternion, UnitQuaternion};

use super::Column;

/// Roll, pitch and yaw in degrees (Z-Y-X Euler angles of sensor → navigation) of the
/// columns `q = [qw, qx, qy, qz]`, named `roll{suffix}` …; yaw unwrapped so a turn past
/// ±180° stays one line.
pub fn euler_columns(q: [&Column; 4], suffix: &str) -> [Column; 3] {
    let n = q[0].values.len();
    let mut out: [Vec<f64>; 3] = std::array::from_fn(|_| Vec::with_capacity(n));
    let mut turns = 0.0;
    let mut last_yaw: Option<f64> = None;
    for i in 0..n {
        let raw = Quaternion::new(
            q[0].values[i],
            q[1].values[i],
            q[2].values[i],
            q[3].values[i],
        );
        let (r, p, y) = UnitQuaternion::new_normalize(raw).euler_angles();
        let y = y.to_degrees();
        if let Some(l) = last_yaw {
            if y - l > 180.0 {
                turns -= 360.0;
            } else if l - y > 180.0 {
                turns += 360.0;
            }
        }
        last_yaw = Some(y);
        out[0].push(r.to_degrees());
        out[1].push(p.to_degrees());
        out[2].push(y + turns);
    }
    let [roll, pitch, yaw] = out;
    [("roll", roll), ("pitch", pitch), ("yaw", yaw)].map(|(name, values)| Column {
        name: format!("{name}{suffix}"),
        values,
    })
}

/// The reference's values at the times `at` (increasing), linearly interpolated
/// between its samples at times `t` and held beyond its ends.
pub fn resample(t: &[f64], values: &[f64], at: &[f64]) -> Vec<f64> {
    let mut j = 0;
    at.iter()
        .map(|&x| {
            while j + 1 < t.len() && t[j + 1] <= x {
                j += 1;
            }
            match (t.get(j), t.get(j + 1)) {
                (Some(&a), Some(&b)) if x > a && b > a => {
                    let u = (x - a) / (b - a);
                    values[j] + u * (values[j + 1] - values[j])
                }
                (Some(_), _) => values[j],
                _ => f64::NAN,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_steady_turn_unwraps_and_resamples_linearly() {
        let yaw: Vec<f64> = (0..40).map(|k| (k as f64 * 20.0).to_radians()).collect();
        let q: Vec<UnitQuaternion<f64>> = yaw
            .iter()
            .map(|&y| UnitQuaternion::from_euler_angles(0.1, -0.2, y))
            .collect();
        let col = |f: &dyn Fn(&UnitQuaternion<f64>) -> f64, name: &str| Column {
            name: name.into(),
            values: q.iter().map(f).collect(),
        };
        let (w, x, y, z) = (
            col(&|q| q.w, "qw"),
            col(&|q| q.i, "qx"),
            col(&|q| q.j, "qy"),
            col(&|q| q.k, "qz"),
        );
        let [roll, pitch, yaw_col] = euler_columns([&w, &x, &y, &z], ".truth");
        assert_eq!(yaw_col.name, "yaw.truth");
        for k in 0..40 {
            assert!((yaw_col.values[k] - k as f64 * 20.0).abs() < 1e-9);
            assert!((roll.values[k] - 0.1f64.to_degrees()).abs() < 1e-9);
            assert!((pitch.values[k] + 0.2f64.to_degrees()).abs() < 1e-9);
        }
        let r = resample(&[0.0, 1.0, 2.0], &[0.0, 10.0, 30.0], &[-1.0, 0.5, 1.5, 3.0]);
        assert_eq!(r, vec![0.0, 5.0, 20.0, 30.0]);
    }
}
