//! The multi-position protocol (Tedaldi, Pretto & Menegatti, ICRA 2014; thesis 3.2.3):
//! the accelerometer fitted to the static intervals' means (Frosio's |S(V − O)| = g,
//! thesis eq. 3.5), the stillness threshold searched for the best fit, the model reduced
//! when the orientations cannot determine it; the gyroscope from the same intervals.

use nalgebra::{Matrix3, Vector3};

use super::gyrofit::fit_gyro;
use super::{
    FitOptions, Fitted, MAX_CONDITION, MIN_DIAGONAL, MIN_POSITIONS, Solver, file_of, input_units,
    rms,
};
use crate::calib::Error as CalibError;
use crate::calib::accel::{self, AccelModel, Positions};
use crate::calib::file::{CalibFile, ModelParams, Protocol, TriadCalib, TriadModel, TriadStats};
use crate::calib::intervals::Interval;
use crate::calib::lm;
use crate::calib::orient::{self, Orientation, rows};
use crate::calib::statics::{StaticConfig, Windows};
use crate::document::Real;
use crate::error::Result;

fn real_rows(m: &Matrix3<f64>) -> [[Real; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| Real(m[(i, j)])))
}

/// An accelerometer fit on averaged positions.
#[derive(Debug, Clone)]
pub struct AccelFit {
    /// The correction with its statistics.
    pub calib: TriadCalib,
    /// RMS of |a| − g after the fit, m/s².
    pub rms_after: f64,
}

/// Refuses a position that cannot be a static reading of gravity: not finite, or a
/// magnitude below a thousandth of the positions' median (free fall, or a row of zeros).
fn check_magnitudes(v: &[[f64; 3]]) -> Result<()> {
    let norms: Vec<f64> = v.iter().map(|p| Vector3::from(*p).norm()).collect();
    if let Some(k) = norms.iter().position(|n| !n.is_finite()) {
        return Err(crate::error::Error::input(format!(
            "position {} is not finite",
            k + 1
        )));
    }
    let mut sorted = norms.clone();
    sorted.sort_by(f64::total_cmp);
    let median = sorted[sorted.len() / 2];
    if let Some(k) = norms.iter().position(|&n| n <= median * 1e-3) {
        return Err(crate::error::Error::input(format!(
            "position {} has magnitude {:.3e} where the median is {median:.3e}: a static \
             orientation reads gravity, not zero",
            k + 1,
            norms[k]
        )));
    }
    Ok(())
}

/// Fits the accelerometer to averaged positions `v` (input units), weighted by
/// `weights` (samples per position) when given.
pub fn fit_accel(v: &[[f64; 3]], weights: Option<&[f64]>, opts: &FitOptions) -> Result<AccelFit> {
    let needed = match opts.accel_model {
        AccelModel::Diagonal => MIN_DIAGONAL,
        _ => MIN_POSITIONS,
    };
    if v.len() < needed {
        return Err(CalibError::TooFewPositions {
            found: v.len(),
            needed,
        }
        .into());
    }
    check_magnitudes(v)?;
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
    let np = p.len();
    let sd = at.std_devs().unwrap_or_else(|| vec![f64::NAN; np]);
    let (s, o) = problem.matrices(&p);
    let o_sd = Vector3::new(sd[np - 3], sd[np - 2], sd[np - 1]);
    let after = rms(&problem.norm_errors(&p));
    let mut stats = TriadStats::default();
    match opts.accel_model {
        AccelModel::Frosio => stats.s_sd = Some(real_rows(&accel::frosio_matrix(&sd).0)),
        AccelModel::Diagonal => {
            stats.s_sd = Some(real_rows(&Matrix3::from_diagonal(&Vector3::new(
                sd[0], sd[1], sd[2],
            ))))
        }
        AccelModel::Full => {
            let names = [
                "a_yx", "a_zx", "a_zy", "k_x", "k_y", "k_z", "b_x", "b_y", "b_z",
            ];
            stats.params = Some(ModelParams {
                names: names.map(String::from).to_vec(),
                sd: sd.iter().map(|v| Real(*v)).collect(),
                values: p.clone(),
            });
        }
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
                AccelModel::Diagonal => TriadModel::Diagonal,
            },
            s: rows(&s),
            o: [o[0], o[1], o[2]],
            g_sensitivity: None,
            stats,
        },
        rms_after: after,
    })
}

/// The calibration file of an accelerometer fit on averaged positions `v` (no gyroscope).
pub fn from_positions(v: &[[f64; 3]], opts: &FitOptions) -> Result<CalibFile> {
    let accel = fit_accel(v, None, opts)?;
    let mut file = CalibFile::new(
        opts.g,
        input_units(opts.raw),
        accel.calib,
        TriadCalib::none(),
    );
    file.protocol = Some(Protocol::Positions);
    file.positions = Some(v.len());
    Ok(file)
}

/// One threshold's outcome: K, its intervals and orientations, the fit, the reduction.
type Candidate = (
    f64,
    Vec<Interval>,
    Vec<Orientation>,
    AccelFit,
    Option<TriadModel>,
);

/// The imu_tk protocol: the threshold searched (when not given) for the best
/// accelerometer fit, the model reduced when the orientations cannot determine it.
pub(super) fn fit_multipos(
    t: &[f64],
    accel: [&[f64]; 3],
    gyro: Option<[&[f64]; 3]>,
    windows: &Windows,
    config: &StaticConfig,
    opts: &FitOptions,
) -> Result<Fitted> {
    let candidates: Vec<f64> = match opts.threshold {
        Some(k) => vec![k],
        None => vec![3.0, 4.0, 6.0, 8.0, 12.0],
    };
    let mut best: Option<Candidate> = None;
    let mut most = 0;
    let mut last_err = None;
    for k in candidates {
        let found = windows.intervals(t, accel, gyro, k, config);
        let orientations = orient::orientations(&found, orient::centre(&found, config.raw));
        most = most.max(orientations.len());
        let mut o = *opts;
        let mut reduced = None;
        if orientations.len() < MIN_POSITIONS
            && orientations.len() >= MIN_DIAGONAL
            && opts.accel_model != AccelModel::Diagonal
        {
            o.accel_model = AccelModel::Diagonal;
            reduced = Some(TriadModel::Diagonal);
        }
        if orientations.len() < MIN_DIAGONAL.min(positions_needed(&o)) {
            last_err = Some(
                CalibError::TooFewPositions {
                    found: orientations.len(),
                    needed: positions_needed(&o),
                }
                .into(),
            );
            continue;
        }
        let v: Vec<[f64; 3]> = found.iter().map(|i| i.accel).collect();
        let w: Vec<f64> = found.iter().map(|i| i.samples as f64).collect();
        match fit_accel(&v, Some(&w), &o) {
            Ok(a) => {
                if best.as_ref().is_none_or(|b| a.rms_after < b.3.rms_after) {
                    best = Some((k, found, orientations, a, reduced));
                }
            }
            Err(e) => last_err = Some(e),
        }
    }
    let Some((threshold, found, orientations, mut accel_fit, reduced)) = best else {
        return Err(last_err.unwrap_or_else(|| {
            CalibError::TooFewPositions {
                found: most,
                needed: MIN_POSITIONS,
            }
            .into()
        }));
    };
    sample_residuals(&mut accel_fit.calib, accel, &found, opts);
    let gyro_calib = match gyro {
        None => TriadCalib::none(),
        Some(g) => fit_gyro(t, g, &found, &accel_fit.calib, opts)?,
    };
    Ok(Fitted {
        file: file_of(
            opts,
            accel_fit.calib,
            gyro_calib,
            Protocol::Multipos,
            &found,
            &orientations,
            Some(threshold),
        ),
        intervals: found,
        orientations,
        threshold: Some(threshold),
        protocol: Protocol::Multipos,
        reduced,
        missing_turns: Vec::new(),
        init_warning: None,
    })
}

fn positions_needed(opts: &FitOptions) -> usize {
    match opts.accel_model {
        AccelModel::Diagonal => MIN_DIAGONAL,
        _ => MIN_POSITIONS,
    }
}

/// Per-sample |a| − g over the intervals: the noise floor the fit should reach.
pub(super) fn sample_residuals(
    calib: &mut TriadCalib,
    accel: [&[f64]; 3],
    found: &[Interval],
    opts: &FitOptions,
) {
    let (mut before, mut after) = (Vec::new(), Vec::new());
    for iv in found {
        let [x, y, z] = accel.map(|c| &c[iv.start..iv.end]);
        for ((x, y), z) in x.iter().zip(y).zip(z) {
            let v = Vector3::new(*x, *y, *z);
            before.push(v.norm() - opts.g);
            after.push(calib.correct(v).norm() - opts.g);
        }
    }
    if !opts.raw {
        calib.stats.sample_residual_rms_before = Some(rms(&before));
    }
    calib.stats.sample_residual_rms_after = Some(rms(&after));
}
