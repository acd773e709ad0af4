//! The Ferraris protocol fitted: the six faces and three turns found in the recording
//! (or marked by a section list), then [`crate::calib::ferraris`]'s equations.

use nalgebra::{Matrix3, Vector3};

use super::multipos::sample_residuals;
use super::{FitOptions, file_of};
use crate::calib::Error as CalibError;
use crate::calib::ferraris::{self, Faces};
use crate::calib::file::{CalibFile, Protocol, TriadCalib, TriadModel, TriadStats};
use crate::calib::intervals::Interval;
use crate::calib::orient::{self, Orientation, Turn, rows};
use crate::calib::sections::Sections;
use crate::error::Result;

/// The faces in layout order.
const FACE_LABELS: [&str; 6] = ["+x", "-x", "+y", "-y", "+z", "-z"];

/// What the Ferraris fit is made from.
#[derive(Debug, Clone)]
pub struct Layout {
    /// The intervals held on each face: +x, −x, +y, −y, +z, −z up.
    pub faces: [Vec<Interval>; 6],
    /// The turns about x, y and z.
    pub turns: [Turn; 3],
}

impl Layout {
    /// The layout found in a recording: the six faces among the orientations (all the
    /// intervals of each) and one turn per axis, when both are there.
    pub fn found(
        intervals: &[Interval],
        orientations: &[Orientation],
        turns: &[Turn],
        angle: Option<f64>,
    ) -> Option<Layout> {
        let faces = orient::six_faces(orientations)?;
        let turns = orient::one_turn_per_axis(turns, angle)?;
        Some(Layout {
            faces: faces.map(|f| {
                orientations[f]
                    .intervals
                    .iter()
                    .map(|&k| intervals[k])
                    .collect()
            }),
            turns,
        })
    }

    /// The layout a section list marks, checked against the recording's length.
    pub fn marked(
        sections: &Sections,
        t: &[f64],
        accel: [&[f64]; 3],
        gyro: [&[f64]; 3],
    ) -> Result<Layout> {
        if sections.end() > t.len() {
            return Err(CalibError::SectionsOutside {
                end: sections.end(),
                rows: t.len(),
            }
            .into());
        }
        let turn = |axis: usize| {
            let (from, to) = sections.turns[axis];
            let v = orient::integrate(t, gyro, from, to, &|_, w| w);
            Turn {
                from,
                to,
                t_start: t[from],
                t_end: t[to - 1],
                axis,
                integral: [v.x, v.y, v.z],
            }
        };
        Ok(Layout {
            faces: sections
                .faces
                .map(|(a, b)| vec![Interval::over(t, accel, Some(gyro), a, b)]),
            turns: [turn(0), turn(1), turn(2)],
        })
    }

    /// All the face intervals, in face order.
    pub fn face_intervals(&self) -> Vec<Interval> {
        self.faces.iter().flatten().copied().collect()
    }

    /// The faces' mean outputs (weighted by samples) as Ferraris's U matrices.
    fn means(&self, pick: fn(&Interval) -> [f64; 3]) -> Faces {
        let col = |slot: usize| weighted_mean(&self.faces[slot], pick);
        Faces {
            plus: Matrix3::from_columns(&[col(0), col(2), col(4)]),
            minus: Matrix3::from_columns(&[col(1), col(3), col(5)]),
        }
    }
}

fn weighted_mean(intervals: &[Interval], pick: fn(&Interval) -> [f64; 3]) -> Vector3<f64> {
    let n: f64 = intervals.iter().map(|i| i.samples as f64).sum();
    intervals
        .iter()
        .map(|i| Vector3::from(pick(i)) * i.samples as f64)
        .sum::<Vector3<f64>>()
        / n.max(1.0)
}

/// The Ferraris calibration from `layout`: the accelerometer from the faces, the gyro
/// offset from the faces' samples (imucal: the mean over all of them), its acceleration
/// sensitivity, and its scale and misalignment from the turns.
pub(super) fn fit(
    t: &[f64],
    accel: [&[f64]; 3],
    gyro: [&[f64]; 3],
    layout: &Layout,
    opts: &FitOptions,
) -> Result<(CalibFile, Vec<Orientation>)> {
    let g = opts.g;
    let ferraris::Correction {
        s: s_a,
        o: o_a,
        scales: k_a,
        misalignment: r_a,
    } = ferraris::accel_from_faces(&layout.means(|i| i.accel), g)?;
    let gyro_faces = layout.means(|i| i.gyro);
    let k_ga = ferraris::g_sensitivity(&gyro_faces, g);
    let face_intervals = layout.face_intervals();
    let b_g = weighted_mean(&face_intervals, |i| i.gyro);
    let accel_at = |i: usize| s_a * (Vector3::new(accel[0][i], accel[1][i], accel[2][i]) - o_a);
    let mut w = Matrix3::zeros();
    for (j, tr) in layout.turns.iter().enumerate() {
        let integral = orient::integrate(t, gyro, tr.from, tr.to, &|i, v| {
            v - b_g - k_ga * accel_at(i)
        });
        w.set_column(j, &integral);
    }
    let ferraris::Correction {
        s: s_g,
        scales: k_g,
        misalignment: r_g,
        ..
    } = ferraris::gyro_from_turns(&w, opts.turn_angle)?;
    let mut accel_calib = TriadCalib {
        model: TriadModel::Ferraris,
        s: rows(&s_a),
        o: [o_a.x, o_a.y, o_a.z],
        g_sensitivity: None,
        stats: TriadStats {
            scale: Some([k_a.x, k_a.y, k_a.z]),
            misalignment: Some(rows(&r_a)),
            ..TriadStats::default()
        },
    };
    sample_residuals(&mut accel_calib, accel, &face_intervals, opts);
    let gyro_calib = TriadCalib {
        model: TriadModel::Ferraris,
        s: rows(&s_g),
        o: [b_g.x, b_g.y, b_g.z],
        g_sensitivity: Some(rows(&k_ga)),
        stats: TriadStats {
            scale: Some([k_g.x, k_g.y, k_g.z]),
            misalignment: Some(rows(&r_g)),
            rotations: Some(3),
            ..TriadStats::default()
        },
    };
    let faces: Vec<Orientation> = layout
        .faces
        .iter()
        .map(|ivs| {
            let g = weighted_mean(ivs, |i| i.accel).normalize();
            Orientation {
                gravity: [g.x, g.y, g.z],
                intervals: Vec::new(),
                samples: ivs.iter().map(|i| i.samples).sum(),
            }
        })
        .collect();
    let counts: Vec<usize> = layout.faces.iter().map(Vec::len).collect();
    let mut file = file_of(
        opts,
        accel_calib,
        gyro_calib,
        Protocol::Ferraris,
        &face_intervals,
        &faces,
        None,
    );
    if let Some(records) = file.orientations.as_mut() {
        // The labels, not the hardware axes: a marked session may define its own frame.
        for ((r, n), face) in records.iter_mut().zip(counts).zip(FACE_LABELS) {
            r.intervals = n;
            r.face = Some(face.to_string());
        }
    }
    Ok((file, faces))
}
