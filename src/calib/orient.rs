//! What a calibration recording holds: its distinct orientations (static intervals
//! grouped by gravity direction), which of them are the six faces of the Ferraris
//! protocol, and the turns between two holds of one orientation (a full turn ends where
//! it began).

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use super::intervals::Interval;

/// Intervals whose gravity directions are within this angle are one orientation, degrees.
pub const SAME_ORIENTATION_DEG: f64 = 10.0;

/// A face is an orientation within this angle of a sensor axis, degrees.
pub const FACE_DEG: f64 = 15.0;

/// One distinct orientation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Orientation {
    /// Mean gravity direction, sensor frame (unit; the sign of the accelerometer).
    pub gravity: [f64; 3],
    /// Indices of its static intervals.
    pub intervals: Vec<usize>,
    /// Samples over those intervals.
    pub samples: usize,
}

impl Orientation {
    /// The face this orientation is, if it is one: (axis 0–2, true for +).
    pub fn face(&self) -> Option<(usize, bool)> {
        let g = Vector3::from(self.gravity);
        let axis = g.iamax();
        let sign = g[axis] > 0.0;
        let ideal = Vector3::ith(axis, if sign { 1.0 } else { -1.0 });
        (g.angle(&ideal).to_degrees() <= FACE_DEG).then_some((axis, sign))
    }
}

/// Where the accelerometer reads zero, input units: the centre of the sphere through the
/// intervals' means (linear least squares, |v|² = 2v·c + r² − |c|²) for raw counts,
/// whose offset may be as large as gravity itself, so that directions from it are
/// gravity's; zero for SI input, whose offset is small beside g. Falls back to the
/// per-axis midrange where the means do not span the sphere (fewer than four, or close
/// to a plane).
pub fn centre(intervals: &[Interval], raw: bool) -> Vector3<f64> {
    if !raw || intervals.is_empty() {
        return Vector3::zeros();
    }
    let points: Vec<Vector3<f64>> = intervals.iter().map(|iv| Vector3::from(iv.accel)).collect();
    let n = points.len() as f64;
    let mean = points.iter().sum::<Vector3<f64>>() / n;
    let midrange = Vector3::from_fn(|i, _| {
        let (lo, hi) = points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p[i]), hi.max(p[i]))
            });
        (lo + hi) / 2.0
    });
    if points.len() < 4 {
        return midrange;
    }
    // Shifted by the mean so that the squares stay well inside f64 for 16-bit counts.
    let h = nalgebra::DMatrix::from_fn(points.len(), 4, |r, c| {
        let q = points[r] - mean;
        if c < 3 { 2.0 * q[c] } else { 1.0 }
    });
    let y = nalgebra::DVector::from_fn(points.len(), |r, _| (points[r] - mean).norm_squared());
    let svd = h.clone().svd(true, true);
    let sv = &svd.singular_values;
    let spread = sv.min() / sv.max().max(f64::MIN_POSITIVE);
    match svd.solve(&y, 1e-12) {
        Ok(x) if spread > 1e-3 && x.iter().all(|v| v.is_finite()) => {
            mean + Vector3::new(x[0], x[1], x[2])
        }
        _ => midrange,
    }
}

/// Groups `intervals` by gravity direction seen from `centre` (see [`centre`]), in the
/// order first seen.
pub fn orientations(intervals: &[Interval], centre: Vector3<f64>) -> Vec<Orientation> {
    let mut out: Vec<(Vector3<f64>, Orientation)> = Vec::new();
    for (k, iv) in intervals.iter().enumerate() {
        let a = Vector3::from(iv.accel) - centre;
        let dir = a.normalize();
        match out
            .iter_mut()
            .find(|(sum, _)| sum.normalize().angle(&dir).to_degrees() <= SAME_ORIENTATION_DEG)
        {
            Some((sum, o)) => {
                *sum += dir * iv.samples as f64;
                o.intervals.push(k);
                o.samples += iv.samples;
                let g = sum.normalize();
                o.gravity = [g.x, g.y, g.z];
            }
            None => out.push((
                dir * iv.samples as f64,
                Orientation {
                    gravity: [dir.x, dir.y, dir.z],
                    intervals: vec![k],
                    samples: iv.samples,
                },
            )),
        }
    }
    out.into_iter().map(|(_, o)| o).collect()
}

/// The orientations that are the six faces, in the order +x, −x, +y, −y, +z, −z, when
/// all six are there (the one with the most samples where a face has several).
pub fn six_faces(orientations: &[Orientation]) -> Option<[usize; 6]> {
    let mut best: [Option<usize>; 6] = [None; 6];
    for (k, o) in orientations.iter().enumerate() {
        if let Some((axis, positive)) = o.face() {
            let slot = 2 * axis + usize::from(!positive);
            if best[slot].is_none_or(|b| orientations[b].samples < o.samples) {
                best[slot] = Some(k);
            }
        }
    }
    let mut out = [0; 6];
    for (o, b) in out.iter_mut().zip(best) {
        *o = b?;
    }
    Some(out)
}

/// A turn between two holds of one orientation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Turn {
    /// Samples integrated: `[from, to)`.
    pub from: usize,
    /// One past the last sample integrated.
    pub to: usize,
    /// Start time, s.
    pub t_start: f64,
    /// End time, s.
    pub t_end: f64,
    /// The axis turned about most (0–2).
    pub axis: usize,
    /// The rate less the bias, integrated: input units · s.
    pub integral: [f64; 3],
}

/// The rate integrated over `[from, to)` after `correct` (trapezoid, real times).
pub fn integrate(
    t: &[f64],
    gyro: [&[f64]; 3],
    from: usize,
    to: usize,
    correct: &dyn Fn(usize, Vector3<f64>) -> Vector3<f64>,
) -> Vector3<f64> {
    let at = |i: usize| correct(i, Vector3::new(gyro[0][i], gyro[1][i], gyro[2][i]));
    let mut sum = Vector3::zeros();
    for i in from..to.saturating_sub(1) {
        sum += (at(i) + at(i + 1)) * (0.5 * (t[i + 1] - t[i]));
    }
    sum
}

/// A piece of a turn reaches the whole when it covers this share of the turn angle (a
/// hand-made turn is rarely paused; a piece short of this is a wobble).
pub const TURN_SHARE: f64 = 0.85;

/// What [`turns`] looks for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TurnSearch {
    /// The bias taken from the rate before integrating, input units.
    pub bias: Vector3<f64>,
    /// The gyroscope's noise floor, σ per sample, input units.
    pub sd: f64,
    /// The angle of a whole turn, rad, when the rate is in rad/s (raw counts: `None`):
    /// pieces of one turn split by a pause are joined, and pieces short of
    /// [`TURN_SHARE`] of it dropped.
    pub angle: Option<f64>,
}

/// The turns: gaps between consecutive intervals of one orientation in which the gyro,
/// less the bias, turned mostly about one axis through far more than its noise could;
/// with a known turn angle, consecutive pieces about one axis in one sense are joined
/// until they make a turn.
pub fn turns(
    t: &[f64],
    gyro: [&[f64]; 3],
    intervals: &[Interval],
    orientations: &[Orientation],
    search: &TurnSearch,
) -> Vec<Turn> {
    let cluster = |k: usize| orientations.iter().position(|o| o.intervals.contains(&k));
    let integral = |from: usize, to: usize| integrate(t, gyro, from, to, &|_, w| w - search.bias);
    let is_turn = |from: usize, to: usize, v: &Vector3<f64>| {
        let dt = (t[to - 1] - t[from]).max(1e-9);
        // σ of the integral of white noise of σ `sd` per sample over the gap.
        let noise = search.sd * dt / ((to - from).max(1) as f64).sqrt();
        v[v.iamax()].abs() > 0.9 * v.norm() && v.norm() > 1000.0 * noise.max(1e-12)
    };
    // Per gap after interval k − 1: its samples, when both ends are one orientation.
    let gap = |k: usize| {
        (k < intervals.len() && cluster(k - 1) == cluster(k))
            .then(|| (intervals[k - 1].end - 1, intervals[k].start + 1))
    };
    let mut out = Vec::new();
    let mut k = 1;
    while k < intervals.len() {
        let Some((from, mut to)) = gap(k) else {
            k += 1;
            continue;
        };
        let mut sum = integral(from, to);
        k += 1;
        if !is_turn(from, to, &sum) {
            continue;
        }
        let axis = sum.iamax();
        if let Some(full) = search.angle {
            while sum[axis].abs() < TURN_SHARE * full {
                let Some((a, b)) = gap(k) else { break };
                let piece = integral(a, b);
                if !is_turn(a, b, &piece)
                    || piece.iamax() != axis
                    || piece[axis].signum() != sum[axis].signum()
                {
                    break;
                }
                to = b;
                sum = integral(from, to);
                k += 1;
            }
            if sum[axis].abs() < TURN_SHARE * full {
                continue;
            }
        }
        out.push(Turn {
            from,
            to,
            t_start: t[from],
            t_end: t[to - 1],
            axis,
            integral: [sum.x, sum.y, sum.z],
        });
    }
    out
}

/// Per axis, the turn about it closest to `angle` (rad, when the rate is in rad/s) or
/// else the longest, when every axis has one.
pub fn one_turn_per_axis(turns: &[Turn], angle: Option<f64>) -> Option<[Turn; 3]> {
    let pick = |axis: usize| {
        let of_axis = turns.iter().filter(|tr| tr.axis == axis);
        match angle {
            Some(a) => of_axis
                .min_by(|x, y| {
                    let miss = |tr: &Turn| (tr.integral[axis].abs() - a).abs();
                    miss(x).total_cmp(&miss(y))
                })
                .copied(),
            None => of_axis.max_by_key(|tr| tr.to - tr.from).copied(),
        }
    };
    Some([pick(0)?, pick(1)?, pick(2)?])
}

/// A matrix as rows.
pub fn rows(m: &Matrix3<f64>) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}
