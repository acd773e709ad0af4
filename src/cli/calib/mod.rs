//! `imu-calib`: calibration from a multi-position recording, and its application.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use clap::{Args as ClapArgs, Parser, Subcommand};

mod fitting;
use fitting::run_fit;

use super::{IoArgs, Tool};
use crate::calib::accel::AccelModel;
use crate::calib::check::check;
use crate::calib::file::{InputUnits, TriadModel};
use crate::calib::fit::{ProtocolChoice, Solver};
use crate::calib::gyro::GyroModel;
use crate::error::{Error, Result};
use crate::schema;
use crate::table::columns::load_series;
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

  # Ferraris's six faces and three full turns; the gyro scale from the turns:
  imu-sim ferraris --sensor mpu9250 > session.csv
  imu-calib fit session.csv > calib.json
  imu-calib check calib.json session.csv     # each turn's angle after calibration

  # The same with the faces and turns marked by hand (imucal's section names):
  imu-calib fit --sections sections.csv session.csv > calib.json

  # Positions averaged by hand (ax,ay,az per row), the thesis's fminsearch:
  imu-calib fit --positions positions.csv --solver nm > calib.json

  # How well a calibration does on another static recording:
  imu-calib check calib.json static.csv";

/// What `imu-calib` does.
#[derive(Debug, Clone, Subcommand)]
pub enum Command {
    /// Fit a calibration to a multi-position or Ferraris recording (or averaged positions).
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
    #[arg(long, default_value_t = schema::STANDARD_GRAVITY, value_parser = crate::cli::parse::above_zero)]
    pub g: f64,
    /// Window of the stillness test, s.
    #[arg(long, default_value_t = 0.1, value_name = "SECONDS", value_parser = crate::cli::parse::window)]
    pub window: f64,
    /// A known initial rest, s, whose noise sets the stillness levels (default: the
    /// quiet windows of the whole recording).
    #[arg(long, value_name = "SECONDS", value_parser = crate::cli::parse::seconds)]
    pub init_static: Option<f64>,
    /// Shortest static interval kept, s.
    #[arg(long, default_value_t = 1.0, value_name = "SECONDS", value_parser = crate::cli::parse::seconds)]
    pub min_static: f64,
    /// Stillness threshold as a multiple of the noise floor (default: the best
    /// accelerometer fit of 3, 4, 6, 8 and 12, as imu_tk searches).
    #[arg(long, value_name = "K", value_parser = crate::cli::parse::above_zero)]
    pub threshold: Option<f64>,
    /// The recording's protocol.
    #[arg(long, value_enum, default_value_t = ProtocolChoice::Auto)]
    pub protocol: ProtocolChoice,
    /// Angle of each Ferraris turn, degrees (its sign comes from the data).
    #[arg(long, default_value_t = 360.0, value_name = "DEG", value_parser = crate::cli::parse::finite)]
    pub turn_angle: f64,
    /// The Ferraris session's faces and turns marked by hand: a CSV of section,start,end
    /// (sample indices from the first data row, end excluded; imucal's names x_p, x_a, …,
    /// z_rot) or imucal's JSON section list. Implies --protocol ferraris.
    #[arg(long, value_name = "FILE", conflicts_with = "positions")]
    pub sections: Option<PathBuf>,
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
    #[arg(long, value_name = "N", value_parser = crate::cli::parse::precision)]
    pub precision: Option<usize>,
}

/// Calibrate an accelerometer and gyroscope without external equipment.
///
/// `fit` finds the static intervals of one continuous recording: windows of `--window`
/// whose accelerometer and gyroscope variances are both below K times their noise
/// floors (the quietest windows of the recording itself, or of `--init-static` seconds
/// when given) and whose rate is at the gyro bias, so a turn about the vertical axis is
/// not taken for a rest; holds split by a bump are merged. Intervals whose gravity
/// directions agree within 10° are one orientation, and orientations are what is
/// counted. The protocol is recognised from the recording (`--protocol auto`):
///
/// - multi-position (imu_tk; Tedaldi, Pretto & Menegatti 2014): at least 9 orientations
///   (6 for the per-axis `diagonal` model, to which a 9-parameter model is reduced when
///   fewer are present, saying so); K searched for the best accelerometer fit;
///   accelerometer `frosio` (default; thesis 3.2.2–3.2.3, Frosio et al. 2009):
///   A = S(V − O), S symmetric, 9 parameters, residuals e_k = |S(V_k − O)|² − g²,
///   initial values of thesis Table 3.1 for SI input; `full` (imu_tk): A = T·K·(V − b),
///   T unit lower-triangular, K diagonal; gyroscope `offset` (default; thesis 3.2.4):
///   S = I, O = mean over the static intervals; `full`: a general S fitted so that the
///   gravity direction of each interval, carried through the next rotation by the
///   quaternion exponential of the gyro, matches the one measured after it;
/// - Ferraris (Ferraris et al. 1995, as imucal computes it): the six faces (each axis
///   up and down) give the accelerometer's scale, misalignment and offset; a turn of
///   `--turn-angle` about each axis between rests (sign from the data) gives the gyro
///   scale and misalignment from the integrated angles, its offset from the rests only.
///   `--sections FILE` takes the faces and turns marked by hand instead.
///
/// The file (imukit.calib.v1) holds S and O of both sensors, each parameter's standard
/// deviation (σ² from the residuals, covariance σ²(JᵀJ)⁻¹), residual RMS of |a| − g
/// before and after, the condition number, the gravity-direction error, the protocol,
/// the orientations and intervals used, and each turn's angle before and after.
/// Orientations that leave an axis unexcited are refused.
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

    fn other_inputs(&self) -> Vec<&Path> {
        match &self.command {
            Command::Fit(a) => a
                .positions
                .iter()
                .chain(&a.sections)
                .map(|p| p.as_path())
                .collect(),
            Command::Apply(a) | Command::Check(a) => vec![&a.calib],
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
    for (triad, model, what) in [
        (&cols[..3], &calib.accel.model, "accelerometer"),
        (&cols[3..], &calib.gyro.model, "gyroscope"),
    ] {
        let (missing, present): (Vec<&String>, Vec<&String>) =
            triad.iter().partition(|n| r.column(n).is_none());
        let join = |v: &[&String]| v.iter().map(|n| n.as_str()).collect::<Vec<_>>().join(",");
        if missing.len() == 1 || missing.len() == 2 {
            return Err(Error::input(format!(
                "the input has part of the {what} ({}) but not {}: a triad is corrected whole",
                join(&present),
                join(&missing)
            )));
        }
        if missing.len() == 3 && *model != TriadModel::None {
            crate::cli::warn(
                "imu-calib",
                &format!(
                    "the input has no {}: its {what} correction is not applied",
                    triad.join(",")
                ),
            );
        }
    }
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
    // The owned values are the accelerometer's, then the gyroscope's, as present.
    let at: [Option<[usize; 3]>; 2] = match (accel.is_some(), gyro.is_some()) {
        (true, true) => [Some([0, 1, 2]), Some([3, 4, 5])],
        (true, false) => [Some([0, 1, 2]), None],
        _ => [None, Some([0, 1, 2])],
    };
    let mut w = TableWriter::new(output, a.precision);
    map_rows(&mut r, &mut w, &owned, &renames, |v| {
        calib.correct_values(&at, v);
        Ok(())
    })
}

fn run_check(a: &ApplyArgs, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    let calib = super::read_calib(&a.calib)?;
    let cols = calib.input_columns();
    let series = load_series(input, |headers| {
        let has = |c: &String| headers.iter().any(|h| h == c);
        let n = if cols.iter().all(has) { 6 } else { 3 };
        Ok(cols[..n].to_vec())
    })?;
    let d = &series.data;
    let gyro = (d.len() == 6).then(|| [&d[3][..], &d[4], &d[5]]);
    let report = check(&calib, &series.t, [&d[0], &d[1], &d[2]], gyro);
    crate::document::write(&report, output)
}
