//! The whole calibration from one multi-position recording: intervals, accelerometer,
//! gyroscope, and the file that records them.

use nalgebra::{Matrix3, Vector3};

use super::Error as CalibError;
use super::accel::{self, AccelModel, Positions};
use super::file::{
    CALIB_FORMAT, CalibFile, InputUnits, IntervalRecord, ModelParams, TriadCalib, TriadModel,
    TriadStats,
};
use super::gyro::{self, GyroModel, Rotations};
use super::intervals::{self, Interval};
use super::lm;
use crate::document::Real;
use crate::error::{Error, Result};

/// Which solver fits the accelerometer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum Solver {
    /// Levenberg–Marquardt (converges in a handful of iterations).
    Lm,
    /// Nelder–Mead, as the thesis's fminsearch (Frosio model only).
    Nm,
}

/// Options of [`fit`].
#[derive(Debug, Clone, Copy)]
pub struct FitOptions {
    /// Accelerometer model.
    pub accel_model: AccelModel,
    /// Gyroscope model.
    pub gyro_model: GyroModel,
    /// Accelerometer solver.
    pub solver: Solver,
    /// Gravity, m/s².
    pub g: f64,
    /// Detector window, s.
    pub window: f64,
    /// Initial still period that sets the detector's reference level, s.
    pub init_static: f64,
    /// Shortest static interval kept, s.
    pub min_static: f64,
    /// Threshold multiplier; `None` tries 2…10 and keeps the best accelerometer fit (imu_tk).
    pub threshold: Option<f64>,
    /// True when the columns are raw counts.
    pub raw: bool,
}

/// The fit and what it was made from.
#[derive(Debug, Clone)]
pub struct Fitted {
    /// The calibration file.
    pub file: CalibFile,
    /// The static intervals used.
    pub intervals: Vec<Interval>,
    /// The threshold multiplier used.
    pub threshold: f64,
}

/// Smallest number of orientations the nine-parameter models need.
pub const MIN_POSITIONS: usize = 9;
/// Above this scaled condition number the orientations do not separate the parameters.
pub const MAX_CONDITION: f64 = 1e8;

fn rms(v: &[f64]) -> f64 {
    (v.iter().map(|x| x * x).sum::<f64>() / v.len().max(1) as f64).sqrt()
}

fn real_rows(m: &Matrix3<f64>) -> [[Real; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| Real(m[(i, j)])))
}

fn rows(m: &Matrix3<f64>) -> [[f64; 3]; 3] {
    [
        [m[(0, 0)], m[(0, 1)], m[(0, 2)]],
        [m[(1, 0)], m[(1, 1)], m[(1, 2)]],
        [m[(2, 0)], m[(2, 1)], m[(2, 2)]],
    ]
}

/// An accelerometer fit on averaged positions.
#[derive(Debug, Clone)]
pub struct AccelFit {
    /// The correction with its statistics.
    pub calib: TriadCalib,
    /// RMS of |a| − g after the fit, m/s².
    pub rms_after: f64,
}

/// Fits the accelerometer to averaged positions `v` (input units), weighted by
/// `weights` (samples per position) when given.
pub fn fit_accel(v: &[[f64; 3]], weights: Option<&[f64]>, opts: &FitOptions) -> Result<AccelFit> {
    if v.len() < MIN_POSITIONS {
        return Err(CalibError::TooFewPositions {
            found: v.len(),
            needed: MIN_POSITIONS,
        }
        .into());
    }
    let problem = Positions {
        v,
        g: opts.g,
        model: opts.accel_model,
        weights,
    };
    let p0 = accel::initial(v, opts.g, opts.accel_model, opts.raw);
    let before = rms(&problem.norm_errors(&p0));
    let lm = accel::fit_lm(&problem, &p0);
    let (p, iterations, solver) = match opts.solver {
        Solver::Lm => (lm.p.clone(), lm.iterations, "levenberg-marquardt"),
        Solver::Nm => {
            if opts.accel_model != AccelModel::Frosio {
                return Err(CalibError::SolverNeedsFrosio.into());
            }
            let p = accel::fit_nelder_mead(&problem, &p0).map_err(CalibError::Solver)?;
            (p, 0, "nelder-mead")
        }
    };
    // Statistics at the optimum found (the LM Jacobian describes either solver's point).
    let at = lm::solve(&problem, &p, 0);
    let cond = at.condition_number();
    if cond.is_nan() || cond >= MAX_CONDITION {
        return Err(CalibError::Unexcited {
            positions: v.len(),
            condition: cond,
        }
        .into());
    }
    let sd = at.std_devs().unwrap_or_else(|| vec![f64::NAN; 9]);
    let (s, o) = problem.matrices(&p);
    let (s_sd, o_sd) = match opts.accel_model {
        AccelModel::Frosio => accel::frosio_matrix(&sd),
        // The full model's parameters are not S's elements: report them as they are.
        AccelModel::Full => (
            Matrix3::from_element(f64::NAN),
            Vector3::new(sd[6], sd[7], sd[8]),
        ),
    };
    let after = rms(&problem.norm_errors(&p));
    let mut stats = TriadStats::default();
    if opts.accel_model == AccelModel::Frosio {
        stats.s_sd = Some(real_rows(&s_sd));
    } else {
        let names = [
            "a_yx", "a_zx", "a_zy", "k_x", "k_y", "k_z", "b_x", "b_y", "b_z",
        ];
        stats.params = Some(ModelParams {
            names: names.map(String::from).to_vec(),
            sd: sd.iter().map(|v| Real(*v)).collect(),
            values: p.clone(),
        });
    }
    stats.o_sd = Some([Real(o_sd[0]), Real(o_sd[1]), Real(o_sd[2])]);
    stats.residual_rms_before = Some(before);
    stats.residual_rms_after = Some(after);
    stats.residual_sigma = Some(at.sigma2().sqrt());
    stats.condition_number = Some(cond);
    stats.solver = Some(solver.to_string());
    stats.iterations = Some(iterations);
    Ok(AccelFit {
        calib: TriadCalib {
            model: match opts.accel_model {
                AccelModel::Frosio => TriadModel::Frosio,
                AccelModel::Full => TriadModel::Full,
            },
            s: rows(&s),
            o: [o[0], o[1], o[2]],
            stats,
        },
        rms_after: after,
    })
}

/// The calibration file of an accelerometer fit on averaged positions `v` (no gyroscope).
pub fn from_positions(v: &[[f64; 3]], opts: &FitOptions) -> Result<CalibFile> {
    let accel = fit_accel(v, None, opts)?;
    Ok(CalibFile {
        format: CALIB_FORMAT.into(),
        g: opts.g,
        input: if opts.raw {
            InputUnits::Counts
        } else {
            InputUnits::Si
        },
        accel: accel.calib,
        gyro: TriadCalib::none(),
        intervals: None,
        positions: Some(v.len()),
        threshold_multiplier: None,
    })
}

/// Detects the static intervals at threshold multiplier `k`.
pub fn detect(
    t: &[f64],
    accel: [&[f64]; 3],
    gyro: Option<[&[f64]; 3]>,
    k: f64,
    opts: &FitOptions,
) -> Vec<Interval> {
    let rate = crate::sensor::sample_rate(t).unwrap_or(1.0);
    let half = ((opts.window * rate / 2.0).round() as usize).max(1);
    let det = intervals::variance_norm(accel, half);
    let init = ((opts.init_static * rate) as usize).max(2);
    let level = intervals::init_level(accel, init);
    let min_len = (opts.min_static * rate).round() as usize;
    intervals::static_intervals(t, accel, gyro, &det, k * level, min_len)
}

/// Calibrates from one continuous multi-position recording.
pub fn fit(
    t: &[f64],
    accel: [&[f64]; 3],
    gyro: Option<[&[f64]; 3]>,
    opts: &FitOptions,
) -> Result<Fitted> {
    if t.len() < 10 {
        return Err(CalibError::TooFewSamples(t.len()).into());
    }
    let candidates: Vec<f64> = match opts.threshold {
        Some(k) => vec![k],
        None => (2..=10).map(f64::from).collect(),
    };
    let mut best: Option<(f64, Vec<Interval>, AccelFit)> = None;
    let mut most = 0;
    let mut last_err = None;
    for k in candidates {
        let found = detect(t, accel, gyro, k, opts);
        most = most.max(found.len());
        let v: Vec<[f64; 3]> = found.iter().map(|i| i.accel).collect();
        let w: Vec<f64> = found.iter().map(|i| (i.end - i.start) as f64).collect();
        match fit_accel(&v, Some(&w), opts) {
            Ok(a) => {
                if best.as_ref().is_none_or(|b| a.rms_after < b.2.rms_after) {
                    best = Some((k, found, a));
                }
            }
            Err(e) => last_err = Some(e),
        }
    }
    let Some((threshold, found, accel_fit)) = best else {
        return Err(
            last_err.unwrap_or_else(|| Error::input(format!("{most} static intervals found")))
        );
    };
    // Per-sample |a| − g over the intervals: the noise floor the fit should reach.
    let (mut before, mut after) = (Vec::new(), Vec::new());
    for iv in &found {
        let range = iv.start..iv.end;
        let (x, y, z) = (
            &accel[0][range.clone()],
            &accel[1][range.clone()],
            &accel[2][range],
        );
        for ((&x, &y), &z) in x.iter().zip(y).zip(z) {
            let v = Vector3::new(x, y, z);
            before.push(v.norm() - opts.g);
            after.push(accel_fit.calib.correct(v).norm() - opts.g);
        }
    }
    let mut accel_fit = accel_fit;
    if !opts.raw {
        accel_fit.calib.stats.sample_residual_rms_before = Some(rms(&before));
    }
    accel_fit.calib.stats.sample_residual_rms_after = Some(rms(&after));
    let gyro_calib = match gyro {
        None => TriadCalib::none(),
        Some(g) => fit_gyro(t, g, &found, &accel_fit.calib, opts)?,
    };
    let intervals = found
        .iter()
        .map(|i| IntervalRecord {
            samples: i.end - i.start,
            t_end: i.t_end,
            t_start: i.t_start,
        })
        .collect();
    Ok(Fitted {
        file: CalibFile {
            format: CALIB_FORMAT.into(),
            g: opts.g,
            input: if opts.raw {
                InputUnits::Counts
            } else {
                InputUnits::Si
            },
            accel: accel_fit.calib,
            gyro: gyro_calib,
            intervals: Some(intervals),
            positions: Some(found.len()),
            threshold_multiplier: Some(threshold),
        },
        intervals: found,
        threshold,
    })
}

fn fit_gyro(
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
                stats,
            })
        }
    }
}
