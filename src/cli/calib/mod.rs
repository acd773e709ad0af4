//! `imu-calib`: calibration from a multi-position recording, and its application.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use clap::{Args as ClapArgs, Parser, Subcommand};
use nalgebra::Vector3;

use super::{IoArgs, Tool, warn};
use crate::calib::accel::AccelModel;
use crate::calib::check::check;
use crate::calib::file::{InputUnits, TriadModel};
use crate::calib::fit::{self, FitOptions, Solver};
use crate::calib::gyro::GyroModel;
use crate::error::{Error, Result};
use crate::schema;
use crate::table::columns::{load, load_series};
use crate::table::filter::map_rows;
use crate::table::{ReadOptions, TableReader, TableWriter};

const NAME: &str = "imu-calib";

const EXAMPLES: &str = "\
Examples:
  # Calibrate from 20 static orientations (the thesis's experiment), then correct a run:
  imu-sim multipos --positions 20 --sensor mpu9250 > multipos.csv
  imu-calib fit multipos.csv > calib.json
  imu-sim square --sensor mpu9250 | imu-calib apply calib.json > square.csv

  # Gyroscope scale and misalignment too, by matching gravity across rotations:
  imu-calib fit --gyro-model full multipos.csv > calib.json

  # Positions averaged by hand (ax,ay,az per row), the thesis's fminsearch:
  imu-calib fit --positions positions.csv --solver nm > calib.json

  # How well a calibration does on another static recording:
  imu-calib check calib.json static.csv";

/// What `imu-calib` does.
#[derive(Debug, Clone, Subcommand)]
pub enum Command {
    /// Fit a calibration to a multi-position recording (or averaged positions).
    Fit(FitArgs),
    /// Correct a recording: A = S(V − O), ω = S_g(V_g − O_g), other columns unchanged.
    Apply(ApplyArgs),
    /// Residuals of |a| − g on a static recording, before and after (JSON).
    Check(ApplyArgs),
}

/// Options of `imu-calib fit`.
#[derive(Debug, Clone, ClapArgs)]
pub struct FitArgs {
    /// Input and output files.
    #[command(flatten)]
    pub io: IoArgs,
    /// Averaged positions instead of a recording: a CSV with ax,ay,az (or ax_raw,…) per row.
    #[arg(long, value_name = "FILE", conflicts_with = "input")]
    pub positions: Option<PathBuf>,
    /// Accelerometer model.
    #[arg(long, value_enum, default_value_t = AccelModel::Frosio)]
    pub accel_model: AccelModel,
    /// Gyroscope model.
    #[arg(long, value_enum, default_value_t = GyroModel::Offset)]
    pub gyro_model: GyroModel,
    /// Accelerometer solver.
    #[arg(long, value_enum, default_value_t = Solver::Lm)]
    pub solver: Solver,
    /// Local gravity, m/s².
    #[arg(long, default_value_t = schema::STANDARD_GRAVITY)]
    pub g: f64,
    /// Static-detector window, s.
    #[arg(long, default_value_t = 1.0, value_name = "SECONDS")]
    pub window: f64,
    /// Initial still period that sets the detector's reference level, s.
    #[arg(long, default_value_t = 5.0, value_name = "SECONDS")]
    pub init_static: f64,
    /// Shortest static interval kept, s.
    #[arg(long, default_value_t = 1.0, value_name = "SECONDS")]
    pub min_static: f64,
    /// Threshold as a multiple of the initial level (default: best of 2…10, as imu_tk).
    #[arg(long, value_name = "K")]
    pub threshold: Option<f64>,
}

/// Options of `imu-calib apply` and `check`.
#[derive(Debug, Clone, ClapArgs)]
pub struct ApplyArgs {
    /// The calibration file (imukit.calib.v1).
    pub calib: PathBuf,
    /// Input and output files.
    #[command(flatten)]
    pub io: IoArgs,
    /// Write floats with this many decimals.
    #[arg(long, value_name = "N")]
    pub precision: Option<usize>,
}

/// Calibrate an accelerometer and gyroscope without external equipment.
///
/// `fit` finds the static intervals of one continuous recording (the norm of the
/// per-axis accelerometer variance over `--window`, below K times its level over the
/// first `--init-static` seconds; Tedaldi, Pretto & Menegatti 2014), averages each,
/// and fits:
///
/// - accelerometer `frosio` (default; thesis 3.2.2–3.2.3, Frosio et al. 2009):
///   A = S(V − O), S symmetric, 9 parameters, residuals e_k = |S(V_k − O)|² − g²,
///   initial values of thesis Table 3.1 (S = I with 0.02 cross terms, O = 0) for SI
///   input; `full` (imu_tk): A = T·K·(V − b), T unit lower-triangular, K diagonal;
/// - gyroscope `offset` (default; thesis 3.2.4): S = I, O = mean over the static
///   intervals; `full`: ω = S(V − O) with a general S fitted so that the gravity
///   direction of each interval, carried through the next rotation by the quaternion
///   exponential of the gyro (exact for a constant rate over a sample), matches the one
///   measured after it.
///
/// The file (imukit.calib.v1) holds S and O of both sensors, each parameter's standard
/// deviation (σ² from the residuals, covariance σ²(JᵀJ)⁻¹), residual RMS of |a| − g
/// before and after, the condition number, the gravity-direction error, and the
/// intervals used. Fewer than 9 positions, or orientations that leave an axis
/// unexcited, are refused.
///
/// Units: SI columns (ax … gz, from imu-capture) give S dimensionless and O in m/s² and
/// rad/s. Raw columns (ax_raw …, from `imu-capture --raw`) give S in m/s² per count
/// (its inverse is the sensitivity in counts per m/s²) and O in counts; the thesis's
/// Table 3.2 is of this kind, at 16384 counts per g.
#[derive(Debug, Clone, Parser)]
#[command(name = NAME, version, after_help = EXAMPLES)]
pub struct Args {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

impl Tool for Args {
    const NAME: &'static str = NAME;

    fn input_path(&self) -> Option<&Path> {
        match &self.command {
            Command::Fit(a) => a.io.input.as_deref(),
            Command::Apply(a) | Command::Check(a) => a.io.input.as_deref(),
        }
    }

    fn output_path(&self) -> Option<&Path> {
        match &self.command {
            Command::Fit(a) => a.io.output.as_deref(),
            Command::Apply(a) | Command::Check(a) => a.io.output.as_deref(),
        }
    }

    fn run(&self, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
        run(self, input, output)
    }
}

/// Runs `imu-calib`.
pub fn run(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    match &args.command {
        Command::Fit(a) => run_fit(a, input, output),
        Command::Apply(a) => run_apply(a, input, output),
        Command::Check(a) => run_check(a, input, output),
    }
}

fn options(a: &FitArgs, raw: bool) -> Result<FitOptions> {
    for (v, what) in [
        (a.g, "--g"),
        (a.window, "--window"),
        (a.init_static, "--init-static"),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(Error::usage(format!("{what} must be a positive number")));
        }
    }
    Ok(FitOptions {
        accel_model: a.accel_model,
        gyro_model: a.gyro_model,
        solver: a.solver,
        g: a.g,
        window: a.window,
        init_static: a.init_static,
        min_static: a.min_static.max(0.0),
        threshold: a.threshold,
        raw,
    })
}

/// The six column names of a header: SI if present, else raw.
fn sensor_columns(headers: &[String]) -> (Vec<String>, bool) {
    let has = |n: &str| headers.iter().any(|h| h == n);
    if has("ax") {
        (
            schema::IMU6
                .iter()
                .filter(|c| has(c))
                .map(|c| c.to_string())
                .collect(),
            false,
        )
    } else {
        let raw: Vec<String> = schema::IMU6
            .map(|c| format!("{c}{}", schema::RAW_SUFFIX))
            .into_iter()
            .filter(|c| has(c))
            .collect();
        (raw, true)
    }
}

fn run_fit(a: &FitArgs, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    if a.solver == Solver::Nm && a.accel_model != AccelModel::Frosio {
        return Err(Error::usage("--solver nm fits the frosio model only"));
    }
    options(a, false)?;
    if let Some(path) = &a.positions {
        return fit_positions(a, path, output);
    }
    // The header decides SI or raw.
    let mut raw = false;
    let series = load_series(input, |headers| {
        let (names, is_raw) = sensor_columns(headers);
        if names.len() < 3 || !names[0].starts_with("ax") {
            return Err(Error::input(format!(
                "no accelerometer columns (ax, ay, az or ax_raw, ay_raw, az_raw); the input has {}",
                crate::error::NameList(headers)
            )));
        }
        raw = is_raw;
        Ok(names)
    })?;
    let opts = options(a, raw)?;
    let col = |i: usize| series.data[i].as_slice();
    let accel = [col(0), col(1), col(2)];
    let gyro = (series.data.len() == 6).then(|| [col(3), col(4), col(5)]);
    if gyro.is_none() {
        warn(
            NAME,
            "no gyroscope columns: only the accelerometer is calibrated",
        );
    }
    let fitted = fit::fit(&series.t, accel, gyro, &opts)?;
    let f = &fitted.file;
    let nan = |v: Option<f64>| v.unwrap_or(f64::NAN);
    let mut summary = format!(
        "{} static intervals (threshold {} × initial level); |a| − g RMS {:.4} → {:.4} m/s²",
        fitted.intervals.len(),
        fitted.threshold,
        nan(f.accel.stats.residual_rms_before),
        nan(f.accel.stats.residual_rms_after),
    );
    if let Some(d) = f.gyro.stats.gravity_direction_rms_deg {
        summary.push_str(&format!("; gravity direction across rotations RMS {d:.3}°"));
    }
    super::note(NAME, &summary);
    crate::document::write(f, output)
}

fn fit_positions(a: &FitArgs, path: &Path, output: &mut dyn Write) -> Result<()> {
    let mut r = TableReader::new(super::open(path)?, &ReadOptions::default())?;
    let (names, raw) = sensor_columns(r.headers());
    if names.len() < 3 || !names[0].starts_with("ax") {
        return Err(Error::input(format!(
            "{}: needs columns ax,ay,az (or ax_raw,ay_raw,az_raw); it has {}",
            path.display(),
            crate::error::NameList(r.headers())
        )));
    }
    let idx = r.require(&[&names[0], &names[1], &names[2]])?;
    let mut v = Vec::new();
    while r.read()? {
        v.push([r.f64(idx[0])?, r.f64(idx[1])?, r.f64(idx[2])?]);
    }
    let opts = options(a, raw)?;
    crate::document::write(&fit::from_positions(&v, &opts)?, output)
}

fn run_apply(a: &ApplyArgs, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    let calib = super::read_calib(&a.calib)?;
    let mut r = TableReader::new(input, &ReadOptions::default())?;
    let cols = calib.input_columns();
    let find = |names: &[String]| {
        names
            .iter()
            .map(|n| r.column(n))
            .collect::<Option<Vec<usize>>>()
    };
    let accel = find(&cols[..3]);
    let gyro = find(&cols[3..]).filter(|_| calib.gyro.model != TriadModel::None);
    if accel.is_none() && gyro.is_none() {
        return Err(Error::input(format!(
            "{} corrects {} columns ({} …), and the input has none of them: it has {}",
            a.calib.display(),
            if calib.input == InputUnits::Counts {
                "raw"
            } else {
                "SI"
            },
            cols[0],
            crate::error::NameList(r.headers())
        )));
    }
    let mut owned = Vec::new();
    let mut renames = Vec::new();
    for (k, idx) in [&accel, &gyro].into_iter().enumerate() {
        if let Some(idx) = idx {
            for (j, &i) in idx.iter().enumerate() {
                owned.push(i);
                renames.push((i, schema::IMU6[3 * k + j].to_string()));
            }
        }
    }
    let (has_a, has_g) = (accel.is_some(), gyro.is_some());
    let mut w = TableWriter::new(output, a.precision);
    map_rows(&mut r, &mut w, &owned, &renames, |v| {
        let mut at = 0;
        if has_a {
            let x = calib.accel.correct(Vector3::new(v[0], v[1], v[2]));
            v[..3].copy_from_slice(x.as_slice());
            at = 3;
        }
        if has_g {
            let x = calib
                .gyro
                .correct(Vector3::new(v[at], v[at + 1], v[at + 2]));
            v[at..at + 3].copy_from_slice(x.as_slice());
        }
        Ok(())
    })
}

fn run_check(a: &ApplyArgs, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    let calib = super::read_calib(&a.calib)?;
    let cols = calib.input_columns();
    let series = load(input, Some(&cols[..3]))?;
    let d = &series.data;
    crate::document::write(&check(&calib, [&d[0], &d[1], &d[2]]), output)
}
