//! Trajectory comparison against ground truth.

pub mod attitude;
pub mod events;

use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

/// A trajectory: times, positions and, when known, attitudes.
#[derive(Debug, Clone, Default)]
pub struct Trajectory {
    /// Times, s (increasing).
    pub t: Vec<f64>,
    /// Positions, m.
    pub p: Vec<Vector3<f64>>,
    /// Attitudes, sensor to navigation.
    pub q: Option<Vec<UnitQuaternion<f64>>>,
}

impl Trajectory {
    /// Reads `t,px,py,pz` (and `qw,qx,qy,qz` when all four are there) from a table;
    /// `what` names it in errors.
    pub fn load(input: impl std::io::Read, what: &str) -> crate::Result<Trajectory> {
        let (names, data, _) = crate::table::columns::load_selected(input, |h| {
            let mut w: Vec<String> = ["t", "px", "py", "pz"].map(String::from).to_vec();
            if crate::schema::QUAT.iter().all(|q| h.iter().any(|x| x == q)) {
                w.extend(crate::schema::QUAT.map(String::from));
            }
            Ok(w)
        })
        .map_err(|e| crate::Error::input(format!("{what}: {e}")))?;
        let n = data[0].len();
        if n == 0 {
            return Err(crate::Error::input(format!("{what}: no rows")));
        }
        for (i, w) in data[0].windows(2).enumerate() {
            if w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater) {
                return Err(crate::Error::input(format!(
                    "{what}: data row {}: t = {} does not increase (the previous is {}); \
                     sort the file, or drop duplicates with imu-capture --dedup",
                    i + 2,
                    w[1],
                    w[0]
                )));
            }
        }
        if let Some((c, i)) = (0..data.len())
            .flat_map(|c| (0..n).map(move |i| (c, i)))
            .find(|&(c, i)| !data[c][i].is_finite())
        {
            return Err(crate::Error::input(format!(
                "{what}: data row {}, column {}: {} is not a finite number",
                i + 1,
                names[c],
                data[c][i]
            )));
        }
        let p = (0..n)
            .map(|i| Vector3::new(data[1][i], data[2][i], data[3][i]))
            .collect();
        let q = (names.len() == 8).then(|| {
            (0..n)
                .map(|i| {
                    UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
                        data[4][i], data[5][i], data[6][i], data[7][i],
                    ))
                })
                .collect()
        });
        Ok(Trajectory {
            t: data[0].clone(),
            p,
            q,
        })
    }
}

/// Errors of an estimate against the truth.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Report {
    /// Always `imukit.eval.v1`.
    pub format: String,
    /// Samples compared.
    pub samples: usize,
    /// Position RMSE, m.
    pub rmse: f64,
    /// Largest position error, m.
    pub max_error: f64,
    /// Error at the last sample, m.
    pub final_error: f64,
    /// Distance from the estimate's start to its end, m (0 for a perfect closed path).
    pub closing_error: f64,
    /// Length of the true path, m.
    pub path_length: f64,
    /// Final error as a percentage of the distance travelled.
    pub final_error_pct: f64,
    /// RMSE as a percentage of the distance travelled.
    pub rmse_pct: f64,
    /// Attitude RMSE, degrees, when both have attitudes.
    pub attitude_rmse_deg: Option<f64>,
    /// With alignment: the yaw (degrees) and translation (m) applied to the estimate.
    pub alignment: Option<Alignment>,
}

impl crate::document::Document for Report {
    const FORMAT: &'static str = "imukit.eval.v1";
}

/// A rigid alignment about the vertical.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct Alignment {
    /// Rotation about z, degrees.
    pub yaw_deg: f64,
    /// Translation, m.
    pub translation: [f64; 3],
}

/// Linear interpolation of the truth at time `t`.
fn interp(truth: &Trajectory, t: f64) -> (Vector3<f64>, Option<UnitQuaternion<f64>>) {
    let i = truth
        .t
        .partition_point(|&x| x < t)
        .clamp(1, truth.t.len().max(2) - 1);
    let (t0, t1) = (truth.t[i - 1], truth.t[i]);
    let w = if t1 > t0 {
        ((t - t0) / (t1 - t0)).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let p = truth.p[i - 1] * (1.0 - w) + truth.p[i] * w;
    let q = truth.q.as_ref().map(|q| q[i - 1].slerp(&q[i], w));
    (p, q)
}

/// The best yaw + translation moving `est` onto `truth` in the least-squares sense
/// (Umeyama 1991 restricted to rotations about z).
pub fn align_yaw(est: &[Vector3<f64>], truth: &[Vector3<f64>]) -> Alignment {
    let n = est.len().max(1) as f64;
    let ce = est.iter().sum::<Vector3<f64>>() / n;
    let ct = truth.iter().sum::<Vector3<f64>>() / n;
    let (mut sxx, mut sxy) = (0.0, 0.0);
    for (e, t) in est.iter().zip(truth) {
        let (a, b) = (e - ce, t - ct);
        sxx += a.x * b.x + a.y * b.y;
        sxy += a.x * b.y - a.y * b.x;
    }
    let yaw = sxy.atan2(sxx);
    let r = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw);
    let tr = ct - r * ce;
    Alignment {
        yaw_deg: yaw.to_degrees(),
        translation: [tr.x, tr.y, tr.z],
    }
}

/// Checks that `truth` can be interpolated at the estimate's times: at least two rows,
/// and a time span that overlaps the estimate's.
pub fn check_overlap(truth: &Trajectory, est: &Trajectory) -> crate::Result<()> {
    if truth.t.len() < 2 {
        return Err(crate::Error::input(format!(
            "the truth has {} row: at least 2 are needed to interpolate it",
            truth.t.len()
        )));
    }
    let (t0, t1) = (truth.t[0], truth.t[truth.t.len() - 1]);
    let (e0, e1) = (est.t[0], est.t[est.t.len() - 1]);
    if e1 < t0 || e0 > t1 {
        return Err(crate::Error::input(format!(
            "the estimate's times {e0}–{e1} s do not overlap the truth's {t0}–{t1} s"
        )));
    }
    Ok(())
}

/// Compares `est` with `truth` at the estimate's times.
pub fn compare(truth: &Trajectory, est: &Trajectory, align: bool) -> Report {
    let matched: Vec<(Vector3<f64>, Option<UnitQuaternion<f64>>)> =
        est.t.iter().map(|&t| interp(truth, t)).collect();
    let truth_p: Vec<Vector3<f64>> = matched.iter().map(|m| m.0).collect();
    let alignment = align.then(|| align_yaw(&est.p, &truth_p));
    let est_p: Vec<Vector3<f64>> = match alignment {
        Some(a) => {
            let r = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), a.yaw_deg.to_radians());
            est.p
                .iter()
                .map(|p| r * p + Vector3::from(a.translation))
                .collect()
        }
        None => est.p.clone(),
    };
    let errors: Vec<f64> = est_p
        .iter()
        .zip(&truth_p)
        .map(|(e, t)| (e - t).norm())
        .collect();
    let n = errors.len().max(1) as f64;
    let rmse = (errors.iter().map(|e| e * e).sum::<f64>() / n).sqrt();
    let path_length: f64 = truth.p.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
    let final_error = errors.last().copied().unwrap_or(0.0);
    let closing_error = match (est.p.first(), est.p.last()) {
        (Some(a), Some(b)) => (b - a).norm(),
        _ => 0.0,
    };
    let pct = |x: f64| {
        if path_length > 0.0 {
            100.0 * x / path_length
        } else {
            f64::NAN
        }
    };
    let attitude_rmse_deg = match &est.q {
        Some(q) if matched.iter().all(|m| m.1.is_some()) => {
            let s: f64 = q
                .iter()
                .zip(&matched)
                .map(|(a, m)| a.angle_to(&m.1.expect("checked")).powi(2))
                .sum();
            Some((s / n).sqrt().to_degrees())
        }
        _ => None,
    };
    Report {
        format: <Report as crate::document::Document>::FORMAT.to_string(),
        samples: errors.len(),
        rmse,
        max_error: errors.iter().fold(0.0, |a, b| a.max(*b)),
        final_error,
        closing_error,
        path_length,
        final_error_pct: pct(final_error),
        rmse_pct: pct(rmse),
        attitude_rmse_deg,
        alignment,
    }
}
