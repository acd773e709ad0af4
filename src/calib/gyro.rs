//! Gyroscope calibration without external equipment: offsets from the static
//! intervals (thesis 3.2.4), or scale/misalignment by carrying the gravity direction
//! of one static interval through the rotation to the next and matching the one
//! measured there (Tedaldi, Pretto & Menegatti, ICRA 2014).

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

use super::intervals::Interval;
use super::lm::Problem;

/// Which gyroscope model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[serde(rename_all = "lowercase")]
pub enum GyroModel {
    /// S = I, O = the mean over all static intervals (thesis 3.2.4).
    Offset,
    /// General 3×3 S fitted to the rotations between static intervals, O as for `offset`.
    Full,
}

/// The mean gyroscope output over static intervals, weighted by their length.
pub fn static_offset(intervals: &[Interval]) -> Vector3<f64> {
    let total: usize = intervals.iter().map(|i| i.samples).sum();
    let mut o = Vector3::zeros();
    for i in intervals {
        o += Vector3::from(i.gyro) * (i.samples as f64 / total.max(1) as f64);
    }
    o
}

/// One rotation between two static intervals.
#[derive(Debug, Clone, Copy)]
pub struct Rotation {
    /// Samples integrated: `[from, to)`.
    pub from: usize,
    /// One past the last sample integrated.
    pub to: usize,
    /// Unit gravity direction before, sensor frame.
    pub before: Vector3<f64>,
    /// Unit gravity direction after, sensor frame.
    pub after: Vector3<f64>,
}

/// The rotations between consecutive intervals, with gravity directions from the
/// calibrated accelerometer means `accel` (one per interval).
pub fn rotations(intervals: &[Interval], accel: &[Vector3<f64>]) -> Vec<Rotation> {
    intervals
        .windows(2)
        .zip(accel.windows(2))
        .map(|(w, a)| Rotation {
            from: w[0].end - 1,
            to: w[1].start,
            before: a[0].normalize(),
            after: a[1].normalize(),
        })
        .collect()
}

/// The gravity-matching problem over 9 parameters: S row by row.
pub struct Rotations<'a> {
    /// Time stamps, s.
    pub t: &'a [f64],
    /// Raw gyroscope columns.
    pub gyro: [&'a [f64]; 3],
    /// Offset removed before scaling.
    pub offset: Vector3<f64>,
    /// The rotations.
    pub rotations: &'a [Rotation],
}

impl Rotations<'_> {
    /// The gravity direction after rotation `r` predicted by the gyro with matrix `s`.
    pub fn predict(&self, s: &Matrix3<f64>, r: &Rotation) -> Vector3<f64> {
        let mut q = UnitQuaternion::identity();
        for i in r.from..r.to.min(self.t.len() - 1) {
            let raw = Vector3::new(self.gyro[0][i], self.gyro[1][i], self.gyro[2][i]);
            let w = s * (raw - self.offset);
            // Exact for a constant rate over the sample interval.
            q *= UnitQuaternion::from_scaled_axis(w * (self.t[i + 1] - self.t[i]));
        }
        q.inverse_transform_vector(&r.before)
    }

    /// Angle between predicted and measured gravity per rotation, degrees.
    pub fn angle_errors(&self, s: &Matrix3<f64>) -> Vec<f64> {
        self.rotations
            .iter()
            .map(|r| self.predict(s, r).angle(&r.after).to_degrees())
            .collect()
    }

    /// A starting scale for raw counts: the typical ratio of the gravity direction change
    /// to the integrated raw angle (an underestimate when rotations have a part about
    /// gravity, so the 80th percentile is taken).
    pub fn initial_scale(&self) -> f64 {
        let mut ratios: Vec<f64> = self
            .rotations
            .iter()
            .filter_map(|r| {
                let mut v = Vector3::zeros();
                for i in r.from..r.to.min(self.t.len() - 1) {
                    let raw = Vector3::new(self.gyro[0][i], self.gyro[1][i], self.gyro[2][i]);
                    v += (raw - self.offset) * (self.t[i + 1] - self.t[i]);
                }
                let angle = r.before.angle(&r.after);
                (v.norm() > 0.0 && angle > 0.2).then(|| angle / v.norm())
            })
            .collect();
        if ratios.is_empty() {
            return 1.0;
        }
        ratios.sort_by(f64::total_cmp);
        ratios[(ratios.len() * 4 / 5).min(ratios.len() - 1)]
    }
}

/// S from the 9 parameters, row by row.
pub fn matrix(p: &[f64]) -> Matrix3<f64> {
    Matrix3::from_row_slice(p)
}

impl Problem for Rotations<'_> {
    fn residuals(&self, p: &[f64], r: &mut Vec<f64>) {
        let s = matrix(p);
        r.clear();
        for rot in self.rotations {
            let d = self.predict(&s, rot) - rot.after;
            r.extend_from_slice(d.as_slice());
        }
    }
}
