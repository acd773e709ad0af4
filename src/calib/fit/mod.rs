//! The whole calibration from one recording: static intervals and orientations, the
//! protocol (imu_tk's multi-position, or Ferraris's six faces and three turns), the
//! accelerometer and gyroscope fits, and the file that records them.

use nalgebra::Vector3;

use super::Error as CalibError;
use super::accel::AccelModel;
use super::file::{
    CALIB_FORMAT, CalibFile, InputUnits, IntervalRecord, NoiseFloorRecord, OrientationRecord,
    Protocol, TriadCalib, TriadModel, TurnRecord,
};
use super::gyro::GyroModel;
use super::intervals::Interval;
use super::orient::{self, Orientation, Turn, TurnSearch};
use super::sections::Sections;
use super::statics::{StaticConfig, Windows};
use crate::error::Result;

mod ferraris;
mod gyrofit;
mod multipos;

pub use ferraris::Layout;
pub use multipos::{AccelFit, fit_accel, from_positions};

/// Which solver fits the accelerometer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum Solver {
    /// Levenberg–Marquardt (converges in a handful of iterations).
    Lm,
    /// Nelder–Mead, as the thesis's fminsearch (Frosio model only).
    Nm,
}

/// Which protocol a recording follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum ProtocolChoice {
    /// Recognised from the recording: Ferraris when it holds the six faces and a turn
    /// about each axis, multi-position otherwise.
    Auto,
    /// Static orientations joined by rotations (imu_tk; at least 9 orientations).
    Multipos,
    /// Six faces (each axis up and down) and a turn of known angle about each axis.
    Ferraris,
}

/// Options of [`fit`].
#[derive(Debug, Clone, Copy)]
pub struct FitOptions {
    /// Accelerometer model (multi-position protocol).
    pub accel_model: AccelModel,
    /// Gyroscope model (multi-position protocol).
    pub gyro_model: GyroModel,
    /// Accelerometer solver.
    pub solver: Solver,
    /// Gravity, m/s².
    pub g: f64,
    /// Window of the stillness test, s.
    pub window: f64,
    /// Shortest static interval kept, s.
    pub min_static: f64,
    /// The noise floors from the first this many seconds (a known initial rest).
    pub init_static: Option<f64>,
    /// Threshold multiplier on the noise floor; `None` tries several and keeps the best
    /// accelerometer fit (imu_tk's search).
    pub threshold: Option<f64>,
    /// True when the columns are raw counts.
    pub raw: bool,
    /// The protocol.
    pub protocol: ProtocolChoice,
    /// Angle of each Ferraris turn, rad (its sign comes from the data).
    pub turn_angle: f64,
    /// The faces and turns marked by hand (forces the Ferraris protocol).
    pub sections: Option<Sections>,
}

impl Default for FitOptions {
    /// Frosio's accelerometer, gyro offsets, Levenberg–Marquardt, standard gravity,
    /// 1 s shortest hold, the protocol recognised, 360° turns.
    fn default() -> FitOptions {
        FitOptions {
            accel_model: AccelModel::Frosio,
            gyro_model: GyroModel::Offset,
            solver: Solver::Lm,
            g: crate::schema::STANDARD_GRAVITY,
            window: 0.1,
            min_static: 1.0,
            init_static: None,
            threshold: None,
            raw: false,
            protocol: ProtocolChoice::Auto,
            turn_angle: std::f64::consts::TAU,
            sections: None,
        }
    }
}

/// The fit and what it was made from.
#[derive(Debug, Clone)]
pub struct Fitted {
    /// The calibration file.
    pub file: CalibFile,
    /// The static intervals used.
    pub intervals: Vec<Interval>,
    /// The distinct orientations.
    pub orientations: Vec<Orientation>,
    /// The threshold multiplier used (none when a section list marked the session).
    pub threshold: Option<f64>,
    /// The protocol followed.
    pub protocol: Protocol,
    /// A model the orientations could not determine was reduced to this one.
    pub reduced: Option<TriadModel>,
    /// The six faces were there but no turn about these axes (0–2) was: the recording
    /// was taken as multi-position.
    pub missing_turns: Vec<usize>,
    /// What is wrong with a forced initial rest (`init_static`), if anything.
    pub init_warning: Option<crate::nav::finder::RestWarning>,
}

/// Orientations the nine-parameter models need.
pub const MIN_POSITIONS: usize = 9;
/// Orientations the per-axis scale and offset model needs.
pub const MIN_DIAGONAL: usize = 6;
/// Above this scaled condition number the orientations do not separate the parameters.
pub const MAX_CONDITION: f64 = 1e8;

/// The root mean square of `v`.
pub fn rms(v: &[f64]) -> f64 {
    (v.iter().map(|x| x * x).sum::<f64>() / v.len().max(1) as f64).sqrt()
}

pub(super) fn input_units(raw: bool) -> InputUnits {
    if raw {
        InputUnits::Counts
    } else {
        InputUnits::Si
    }
}

/// The default stillness threshold, times the noise floor.
pub const THRESHOLD: f64 = 4.0;

/// A forced initial rest checked by the library's rest finder (its variances against
/// the record's own floor; units do not matter, raw counts are checked too).
fn forced_rest_warning(
    t: &[f64],
    accel: [&[f64]; 3],
    gyro: Option<[&[f64]; 3]>,
    seconds: f64,
) -> Option<crate::nav::finder::RestWarning> {
    use crate::nav::finder::{self, FinderConfig};
    let samples: Vec<crate::sensor::Sample> = (0..t.len())
        .map(|i| crate::sensor::Sample {
            t: t[i],
            f: Vector3::new(accel[0][i], accel[1][i], accel[2][i]),
            w: gyro.map_or_else(Vector3::zeros, |g| Vector3::new(g[0][i], g[1][i], g[2][i])),
        })
        .collect();
    let config = FinderConfig {
        forced: Some(seconds),
        ..FinderConfig::default()
    };
    finder::find(&samples, config)
        .warning
        .filter(|w| matches!(w, finder::RestWarning::NotStill { .. }))
}

/// Calibrates from one continuous recording.
pub fn fit(
    t: &[f64],
    accel: [&[f64]; 3],
    gyro: Option<[&[f64]; 3]>,
    opts: &FitOptions,
) -> Result<Fitted> {
    if t.len() < 10 {
        return Err(CalibError::TooFewSamples(t.len()).into());
    }
    let config = StaticConfig {
        window: opts.window,
        min_static: opts.min_static,
        floor_span: opts.init_static,
        raw: opts.raw,
        ..StaticConfig::default()
    };
    let windows = Windows::new(t, accel, gyro, &config);
    let k0 = opts.threshold.unwrap_or(THRESHOLD);
    let intervals = windows.intervals(t, accel, gyro, k0, &config);
    let orientations = orient::orientations(&intervals, orient::centre(&intervals, opts.raw));
    let search = |bias: Vector3<f64>| TurnSearch {
        bias,
        sd: windows.sd_g(),
        angle: (!opts.raw).then_some(opts.turn_angle.abs()),
    };
    let turns = gyro.map_or_else(Vec::new, |g| {
        let bias = super::gyro::static_offset(&intervals);
        orient::turns(t, g, &intervals, &orientations, &search(bias))
    });
    let mut missing_turns = Vec::new();
    let layout = match (opts.sections, opts.protocol, gyro) {
        (Some(_), _, None) | (None, ProtocolChoice::Ferraris, None) => {
            return Err(CalibError::FerrarisNeedsGyro.into());
        }
        (Some(sections), _, Some(g)) => Some(Layout::marked(&sections, t, accel, g)?),
        (None, ProtocolChoice::Multipos, _) => None,
        (None, choice, _) => {
            let found = Layout::found(
                &intervals,
                &orientations,
                &turns,
                search(Vector3::zeros()).angle,
            );
            if found.is_none() && choice == ProtocolChoice::Ferraris {
                return Err(CalibError::NotFerraris {
                    faces: orientations.iter().filter(|o| o.face().is_some()).count(),
                    turns: turns.len(),
                }
                .into());
            }
            if found.is_none() && orient::six_faces(&orientations).is_some() {
                missing_turns = (0..3)
                    .filter(|a| !turns.iter().any(|t| t.axis == *a))
                    .collect();
            }
            found
        }
    };
    let mut fitted = match (layout, gyro) {
        (Some(layout), Some(g)) => {
            let (file, faces) = ferraris::fit(t, accel, g, &layout, opts)?;
            let mut file = file;
            let threshold = opts.sections.is_none().then_some(k0);
            file.threshold_multiplier = threshold;
            file.turns = Some(turn_records(&file, t, accel, g, &layout.turns, opts.raw));
            Fitted {
                file,
                intervals: layout.face_intervals(),
                orientations: faces,
                threshold,
                protocol: Protocol::Ferraris,
                reduced: None,
                missing_turns: Vec::new(),
                init_warning: None,
            }
        }
        _ => {
            let mut fitted = multipos::fit_multipos(t, accel, gyro, &windows, &config, opts)?;
            if let Some(g) = gyro {
                let bias = Vector3::from(fitted.file.gyro.o);
                let turns =
                    orient::turns(t, g, &fitted.intervals, &fitted.orientations, &search(bias));
                if !turns.is_empty() {
                    fitted.file.turns =
                        Some(turn_records(&fitted.file, t, accel, g, &turns, opts.raw));
                }
            }
            fitted
        }
    };
    fitted.missing_turns = missing_turns;
    fitted.init_warning = opts
        .init_static
        .and_then(|seconds| forced_rest_warning(t, accel, gyro, seconds));
    fitted.file.noise_floor = Some(NoiseFloorRecord {
        accel_sd: windows.sd_a(),
        gyro_sd: windows.sd_g(),
    });
    Ok(fitted)
}

pub(super) fn file_of(
    opts: &FitOptions,
    accel: TriadCalib,
    gyro: TriadCalib,
    protocol: Protocol,
    found: &[Interval],
    orientations: &[Orientation],
    threshold: Option<f64>,
) -> CalibFile {
    let face_name = |o: &Orientation| {
        o.face().map(|(axis, plus)| {
            format!("{}{}", if plus { '+' } else { '-' }, ['x', 'y', 'z'][axis])
        })
    };
    CalibFile {
        format: CALIB_FORMAT.into(),
        g: opts.g,
        input: input_units(opts.raw),
        accel,
        gyro,
        protocol: Some(protocol),
        orientations: Some(
            orientations
                .iter()
                .map(|o| OrientationRecord {
                    gravity: o.gravity,
                    face: face_name(o),
                    intervals: o.intervals.len(),
                    samples: o.samples,
                })
                .collect(),
        ),
        turns: None,
        noise_floor: None,
        intervals: Some(
            found
                .iter()
                .map(|i| IntervalRecord {
                    samples: i.samples,
                    t_end: i.t_end,
                    t_start: i.t_start,
                })
                .collect(),
        ),
        positions: Some(orientations.len()),
        threshold_multiplier: threshold,
    }
}

/// What each turn integrates to, before (SI input only) and after calibration.
pub fn turn_records(
    calib: &CalibFile,
    t: &[f64],
    accel: [&[f64]; 3],
    gyro: [&[f64]; 3],
    turns: &[Turn],
    raw: bool,
) -> Vec<TurnRecord> {
    let o = Vector3::from(calib.gyro.o);
    turns
        .iter()
        .map(|tr| {
            let before = orient::integrate(t, gyro, tr.from, tr.to, &|_, v| v - o);
            let after = orient::integrate(t, gyro, tr.from, tr.to, &|i, v| {
                let a = Vector3::new(accel[0][i], accel[1][i], accel[2][i]);
                calib.correct_pair(a, v).1
            });
            TurnRecord {
                axis: ["x", "y", "z"][tr.axis].to_string(),
                t_start: tr.t_start,
                t_end: tr.t_end,
                angle_before_deg: (!raw).then(|| before[tr.axis].to_degrees()),
                angle_after_deg: after[tr.axis].to_degrees(),
                clipped_at: crate::sensor::clipping::clipped(&gyro[tr.axis][tr.from..tr.to], 0.0),
            }
        })
        .collect()
}
