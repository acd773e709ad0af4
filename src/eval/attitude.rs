//! Attitude against an optical truth, as the BROAD benchmark scores it (Laidig,
//! Caruso, Cereatti & Seel, "BROAD — a benchmark for robust inertial orientation
//! estimation", Data 6(7), 2021, section 4): the error rotation in the navigation
//! frame split into inclination (the angle between true and estimated vertical) and
//! heading (about the vertical); for a 6D estimate the mean heading offset is removed
//! first, since its heading is arbitrary.

use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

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
        let offset =
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), -heading_offset(est, truth))
                .into_inner();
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

/// An attitude track: times (s, increasing), attitudes (sensor → navigation) and,
/// optionally, which rows are scored.
#[derive(Debug, Clone, Default)]
pub struct Track {
    /// Times, s.
    pub t: Vec<f64>,
    /// Attitudes.
    pub q: Vec<UnitQuaternion<f64>>,
    /// Rows to score (all when absent).
    pub mask: Option<Vec<bool>>,
}

impl Track {
    /// Reads `t,qw,qx,qy,qz` (and the column `mask`, scored where it is not 0) from a
    /// table; `what` names it in errors.
    pub fn load(input: impl std::io::Read, what: &str, mask: Option<&str>) -> crate::Result<Track> {
        let (names, data, _) = crate::table::columns::load_selected(input, |_| {
            let mut w: Vec<String> = ["t", "qw", "qx", "qy", "qz"].map(String::from).to_vec();
            w.extend(mask.map(String::from));
            Ok(w)
        })
        .map_err(|e| crate::Error::input(format!("{what}: {e}")))?;
        let n = data[0].len();
        if n == 0 {
            return Err(crate::Error::input(format!("{what}: no rows")));
        }
        for i in 0..n {
            if let Some(c) = (0..data.len()).find(|&c| !data[c][i].is_finite()) {
                return Err(crate::Error::input(format!(
                    "{what}: data row {}, column {}: {} is not a finite number",
                    i + 1,
                    names[c],
                    data[c][i]
                )));
            }
            if i > 0 && data[0][i] <= data[0][i - 1] {
                return Err(crate::Error::input(format!(
                    "{what}: data row {}: t = {} does not increase (the previous is {})",
                    i + 1,
                    data[0][i],
                    data[0][i - 1]
                )));
            }
            let norm = (1..5).map(|c| data[c][i] * data[c][i]).sum::<f64>().sqrt();
            if !(0.5..=1.5).contains(&norm) {
                return Err(crate::Error::input(format!(
                    "{what}: data row {}: qw,qx,qy,qz has norm {norm:.3}, not a unit quaternion",
                    i + 1
                )));
            }
        }
        Ok(Track {
            t: data[0].clone(),
            q: (0..n)
                .map(|i| {
                    UnitQuaternion::new_normalize(Quaternion::new(
                        data[1][i], data[2][i], data[3][i], data[4][i],
                    ))
                })
                .collect(),
            mask: mask.map(|_| data[5].iter().map(|&v| v != 0.0).collect()),
        })
    }
}

/// The attitude errors of an estimate (imukit.attitude-eval.v1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AttitudeReport {
    /// Always `imukit.attitude-eval.v1`.
    pub format: String,
    /// Truth rows scored (masked in, with an estimate sample within half an interval).
    pub samples: usize,
    /// RMSE of the inclination error (angle between true and estimated vertical), °.
    pub inclination_rmse_deg: f64,
    /// Largest inclination error, °.
    pub inclination_max_deg: f64,
    /// RMSE of the heading error (about the vertical), °.
    pub heading_rmse_deg: f64,
    /// The mean heading offset removed before the errors were taken, ° (6D estimates).
    pub heading_offset_deg: Option<f64>,
}

impl crate::document::Document for AttitudeReport {
    const FORMAT: &'static str = "imukit.attitude-eval.v1";
}

/// Scores `est` against `truth` at the truth's scored rows, each matched to the
/// estimate's nearest sample when it is within half the estimate's median interval
/// (BROAD's rule), removing the mean heading offset when `remove_heading_offset`.
pub fn compare(
    truth: &Track,
    est: &Track,
    remove_heading_offset: bool,
) -> crate::Result<AttitudeReport> {
    let mut dts: Vec<f64> = est.t.windows(2).map(|w| w[1] - w[0]).collect();
    dts.sort_unstable_by(f64::total_cmp);
    let half = dts.get(dts.len() / 2).map_or(f64::INFINITY, |d| d / 2.0);
    let (mut e, mut r) = (Vec::new(), Vec::new());
    for (i, &t) in truth.t.iter().enumerate() {
        if truth.mask.as_ref().is_some_and(|m| !m[i]) {
            continue;
        }
        let k = est.t.partition_point(|&x| x < t);
        let nearest = [k.checked_sub(1), (k < est.t.len()).then_some(k)]
            .into_iter()
            .flatten()
            .min_by(|&a, &b| (est.t[a] - t).abs().total_cmp(&(est.t[b] - t).abs()));
        if let Some(j) = nearest.filter(|&j| (est.t[j] - t).abs() <= half) {
            e.push(est.q[j]);
            r.push(truth.q[i]);
        }
    }
    if e.is_empty() {
        return Err(crate::Error::input(
            "no scored truth row has an estimate sample within half an interval of it",
        ));
    }
    let offset = remove_heading_offset.then(|| heading_offset(&e, &r).to_degrees());
    let errs = errors(&e, &r, remove_heading_offset);
    Ok(AttitudeReport {
        format: <AttitudeReport as crate::document::Document>::FORMAT.to_string(),
        samples: errs.len(),
        inclination_rmse_deg: rmse(errs.iter().map(|x| x.0)),
        inclination_max_deg: errs.iter().map(|x| x.0).fold(0.0, f64::max),
        heading_rmse_deg: rmse(errs.iter().map(|x| x.1)),
        heading_offset_deg: offset,
    })
}

/// The circular mean of the heading (yaw) of the error rotations q_est q_truth⁻¹, rad.
fn heading_offset(est: &[UnitQuaternion<f64>], truth: &[UnitQuaternion<f64>]) -> f64 {
    let (s, c) = est.iter().zip(truth).fold((0.0, 0.0), |(s, c), (q, r)| {
        let q = (q * r.inverse()).into_inner();
        let yaw = (2.0 * (q.w * q.k + q.i * q.j)).atan2(1.0 - 2.0 * (q.j * q.j + q.k * q.k));
        (s + yaw.sin(), c + yaw.cos())
    });
    s.atan2(c)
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
