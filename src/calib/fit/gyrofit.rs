//! The gyroscope of a multi-position recording: offsets from the static intervals, or
//! scale and misalignment by gravity matching across the rotations (Tedaldi, Pretto &
//! Menegatti, ICRA 2014).

use nalgebra::{Matrix3, Vector3};

use super::{FitOptions, rms};
use crate::calib::Error as CalibError;
use crate::calib::file::{TriadCalib, TriadModel, TriadStats};
use crate::calib::gyro::{self, GyroModel, Rotations};
use crate::calib::intervals::Interval;
use crate::calib::lm;
use crate::calib::orient::rows;
use crate::document::Real;
use crate::error::Result;

/// The gyroscope's correction from the static intervals `found` and the rotations
/// between them, with the accelerometer's correction for the gravity directions.
pub fn fit_gyro(
    t: &[f64],
    g: [&[f64]; 3],
    found: &[Interval],
    accel: &TriadCalib,
    opts: &FitOptions,
) -> Result<TriadCalib> {
    let offset = gyro::static_offset(found);
    let spread: Vec<f64> = (0..3)
        .map(|i| {
            let m: Vec<f64> = found.iter().map(|f| f.gyro[i]).collect();
            let mean = m.iter().sum::<f64>() / m.len() as f64;
            (m.iter().map(|x| (x - mean).powi(2)).sum::<f64>()
                / (m.len().max(2) - 1) as f64
                / m.len() as f64)
                .sqrt()
        })
        .collect();
    let mut stats = TriadStats {
        o_sd: Some([Real(spread[0]), Real(spread[1]), Real(spread[2])]),
        ..TriadStats::default()
    };
    let directions: Vec<Vector3<f64>> = found
        .iter()
        .map(|i| accel.correct(Vector3::from(i.accel)))
        .collect();
    let rots = gyro::rotations(found, &directions);
    let problem = Rotations {
        t,
        gyro: g,
        offset,
        rotations: &rots,
    };
    let identity = Matrix3::identity();
    match opts.gyro_model {
        GyroModel::Offset => {
            if opts.raw {
                return Err(CalibError::RawGyroNeedsScale.into());
            }
            let errs = problem.angle_errors(&identity);
            stats.gravity_direction_rms_deg = Some(rms(&errs));
            Ok(TriadCalib {
                model: TriadModel::Offset,
                s: rows(&identity),
                o: [offset[0], offset[1], offset[2]],
                g_sensitivity: None,
                stats,
            })
        }
        GyroModel::Full => {
            if rots.len() < 3 {
                return Err(CalibError::TooFewRotations(rots.len()).into());
            }
            let scale = if opts.raw {
                problem.initial_scale()
            } else {
                1.0
            };
            let s0 = identity * scale;
            let before = problem.angle_errors(&s0);
            let p0: Vec<f64> = rows(&s0).iter().flatten().copied().collect();
            let sol = lm::solve(&problem, &p0, 200);
            let s = gyro::matrix(&sol.p);
            let after = problem.angle_errors(&s);
            let sd = sol.std_devs().unwrap_or_else(|| vec![f64::NAN; 9]);
            stats.s_sd = Some(std::array::from_fn(|i| {
                std::array::from_fn(|j| Real(sd[3 * i + j]))
            }));
            stats.gravity_direction_rms_deg_before = Some(rms(&before));
            stats.gravity_direction_rms_deg = Some(rms(&after));
            stats.gravity_direction_max_deg = Some(after.iter().fold(0.0f64, |a, b| a.max(*b)));
            stats.rotations = Some(rots.len());
            stats.iterations = Some(sol.iterations);
            stats.condition_number = Some(sol.condition_number());
            Ok(TriadCalib {
                model: TriadModel::Full,
                s: rows(&s),
                o: [offset[0], offset[1], offset[2]],
                g_sensitivity: None,
                stats,
            })
        }
    }
}
