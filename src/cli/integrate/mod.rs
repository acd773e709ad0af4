//! `imu-integrate`: strapdown trajectory from a 6-axis recording, optionally aided by
//! zero-velocity updates and smoothed.

use std::io::{BufRead, BufReader, Read, Write};
use std::sync::mpsc::sync_channel;

use clap::Parser;
use nalgebra::UnitQuaternion;

use super::{IoArgs, NoiseArgs};
use crate::detect::labeller::{self, Threshold, WindowLength};
use crate::detect::stats::Detector;
use crate::error::{Error, Result};
use crate::nav::finder::{Found, RestFinder};
use crate::nav::navigator::{self, Aided, Navigator};
use crate::nav::rest::Rest;
use crate::nav::smooth::{SmoothedRecord, Smoother};
use crate::nav::strapdown::{Method, State};
use crate::nav::zupt::{Sample, Tracker};
use crate::schema;
use crate::sensor::Sample as Reading;
use crate::table::header;
use crate::table::records::Records;
use crate::table::{ReadOptions, TableReader, TableWriter};

mod columns;
mod labels;
mod output;

pub use columns::AttitudeSource;
use columns::{Columns, reading};
use labels::auto_labels;

use output::Output;

const NAME: &str = "imu-integrate";

const EXAMPLES: &str = "\
Examples:
  # The thesis's square, integrated from its first rest:
  imu-sim square --truth truth.csv | imu-integrate --init-rest 0.9 > traj.csv
  imu-eval truth.csv traj.csv

  # Zero-velocity updates where imu-detect says still, smoothed over the record:
  imu-detect --detector aided --window 0.2 run.csv | imu-integrate --zupt --smooth > traj.csv

  # A foot-mounted walk on level ground, with the filter's standard deviations:
  imu-detect --preset foot walk.csv | imu-integrate --zupt --smooth --level --sd

  # The thesis's own scheme, planar (eq. 3.11-3.12, z forced to zero):
  imu-integrate --method thesis --2d run.csv > traj.csv";

/// Integrate a recording into a trajectory (attitude, velocity, position).
///
/// The initial attitude levels the sensor on the initial rest (`--init-rest`): roll
/// and pitch from the mean specific force, yaw 0 (or `--init-rpy`). From the same rest
/// the gyro bias (its mean) and the accelerometer's offset along gravity (‖f̄‖ − g) are
/// removed — the thesis's offset removal (3.3), made general. Attitude by the
/// quaternion exponential map of the integrated rate (with the coning term),
/// renormalised; specific force rotated to the navigation frame (z up), gravity
/// removed. `--method quadratic` (default) is third order (rate and acceleration follow
/// the quadratic through the last three samples), `trapezoid` second order,
/// `thesis` its eq. 3.11–3.12. `--2d` forces vertical acceleration and velocity to zero.
///
/// `--zupt`: an error-state Kalman filter (position, velocity, attitude error,
/// accelerometer and gyro bias; 15 states) corrected by zero-velocity pseudo-measurements
/// wherever the `still` column is 1. Without a `still` column, imu-detect's default
/// detector (glrt, same σ options) labels the input first, which then is read whole.
/// Process noise: white σ per sample from `--sigma-a/--sigma-g`, the noise report, or
/// the initial rest's scatter; bias random walks from `--accel-bias-rw/--gyro-bias-rw`.
/// `--zaru` adds zero angular rate at rest (the gyro bias along gravity becomes
/// observable); `--level` holds the height of each rest to the previous rest's (a flat
/// floor). `--smooth`: Rauch–Tung–Striebel over the whole record (held in memory, but
/// for the rows of an input file, which are read from it again as they are written; in
/// Bierman's modified Bryson–Frazier form, with the filter checkpointed every 1024
/// samples and re-run backwards); the last smoothed state is the filtered one. `--sd`:
/// standard deviations of position and velocity from the covariance.
///
/// `--attitude columns`: the attitude is the input's qw..qz (imu-attitude's, or any
/// filter's) instead of the gyro's: the strapdown rotates the specific force by it;
/// the ZUPT filter keeps its own attitude and takes the input's as a measurement with
/// the input's tilt_sd,heading_sd (degrees; imu-attitude --sd) or `--attitude-sd`.
///
/// Output: every input column, then px,py,pz,vx,vy,vz,qw,qx,qy,qz (and
/// px_sd..vz_sd with `--sd`, roll,pitch,yaw in degrees with `--euler`). Without
/// `--smooth` it streams after the initial rest.
#[derive(Debug, Clone, Parser)]
#[command(name = NAME, version, after_help = EXAMPLES)]
pub struct Args {
    /// Input and output files.
    #[command(flatten)]
    pub io: IoArgs,
    /// Integration scheme.
    #[arg(long, value_enum, default_value_t = Method::Quadratic)]
    pub method: Method,
    /// Initial rest, s (levelling, gyro bias, accelerometer offset, σ); default: the
    /// longest still stretch starting in the first 10 s, found in the data.
    #[arg(long, value_name = "SECONDS", value_parser = crate::cli::parse::seconds)]
    pub init_rest: Option<f64>,
    /// Initial roll,pitch,yaw in degrees instead of levelling.
    #[arg(long, value_name = "R,P,Y", allow_hyphen_values = true)]
    pub init_rpy: Option<String>,
    /// Where the attitude comes from: `own` (the gyro's; with --zupt, the filter's) or
    /// `columns`, the input's qw..qz (e.g. from imu-attitude), with --zupt taken as
    /// measurements of σ tilt_sd,heading_sd (input columns) or --attitude-sd.
    #[arg(long, value_enum, default_value_t = AttitudeSource::Own)]
    pub attitude: AttitudeSource,
    /// σ of the input attitude where it has no tilt_sd,heading_sd columns: RMS tilt and
    /// heading, degrees (with --attitude columns --zupt).
    #[arg(long, value_name = "TILT,HEADING", default_value = "1,3")]
    pub attitude_sd: String,
    /// Planar: vertical acceleration and velocity forced to zero (thesis 3.3).
    #[arg(long = "2d")]
    pub planar: bool,
    /// Error-state Kalman filter with zero-velocity updates where `still` is 1.
    #[arg(long)]
    pub zupt: bool,
    /// Rauch–Tung–Striebel smoothing over the whole record (with --zupt).
    #[arg(long, requires = "zupt")]
    pub smooth: bool,
    /// Flat floor: the height at a rest equals the previous rest's (with --zupt).
    #[arg(long, requires = "zupt")]
    pub level: bool,
    /// Zero angular rate at rest as well (with --zupt).
    #[arg(long, requires = "zupt")]
    pub zaru: bool,
    /// Add px_sd..vz_sd, the filter's (or smoother's) standard deviations (with --zupt).
    #[arg(long, requires = "zupt")]
    pub sd: bool,
    /// σ of a zero-velocity pseudo-measurement, m/s.
    #[arg(long, default_value_t = 0.01, value_name = "M/S", value_parser = crate::cli::parse::above_zero)]
    pub zupt_sd: f64,
    /// σ of the flat-floor height, m.
    #[arg(long, default_value_t = 0.003, value_name = "M", value_parser = crate::cli::parse::above_zero)]
    pub level_sd: f64,
    /// The white-noise σ options.
    #[command(flatten)]
    pub noise: NoiseArgs,
    /// Initial σ of the accelerometer bias across gravity (a good calibration's), m/s².
    #[arg(long, default_value_t = 0.03, value_name = "M/S²", value_parser = crate::cli::parse::at_least_zero)]
    pub accel_bias_sd: f64,
    /// Accelerometer bias random walk, m/s²/√s.
    #[arg(long, default_value_t = 1.5e-4, value_name = "D", value_parser = crate::cli::parse::at_least_zero)]
    pub accel_bias_rw: f64,
    /// Gyroscope bias random walk, rad/s/√s.
    #[arg(long, default_value_t = 7e-6, value_name = "D", value_parser = crate::cli::parse::at_least_zero)]
    pub gyro_bias_rw: f64,
    /// Add roll, pitch, yaw (degrees).
    #[arg(long)]
    pub euler: bool,
    /// Gravity, m/s².
    #[arg(long, default_value_t = schema::STANDARD_GRAVITY, value_parser = crate::cli::parse::above_zero)]
    pub g: f64,
    /// Write floats with this many decimals.
    #[arg(long, value_name = "N", value_parser = crate::cli::parse::precision)]
    pub precision: Option<usize>,
}

crate::cli::io_tool!(Args, NAME, |a| [a.noise.noise.as_deref()]);

/// The checked configuration, from the flags alone.
struct Plan {
    nav: navigator::Config,
    /// How rests are labelled when the input has no `still` column.
    labels: labeller::Config,
    init_rest: Option<f64>,
    q0: Option<UnitQuaternion<f64>>,
    /// With `--attitude columns`: σ of the input attitude without σ columns (tilt per
    /// axis, heading), rad.
    attitude: Option<[f64; 2]>,
    smooth: bool,
    sd: bool,
    euler: bool,
    precision: Option<usize>,
}

impl TryFrom<&Args> for Plan {
    type Error = Error;

    fn try_from(args: &Args) -> Result<Plan> {
        check(args)?;
        let sigmas = args.noise.load()?;
        let aided = args.zupt.then(|| Aided {
            sigma_a: sigmas.triad('a'),
            sigma_g: sigmas.triad('g'),
            accel_bias_sd: args.accel_bias_sd,
            accel_bias_rw: args.accel_bias_rw,
            gyro_bias_rw: args.gyro_bias_rw,
            zupt_sd: args.zupt_sd,
            zaru: args.zaru,
            level_sd: args.level.then_some(args.level_sd),
        });
        Ok(Plan {
            nav: navigator::Config {
                method: args.method,
                planar: args.planar,
                g: args.g,
                aided,
            },
            labels: labeller::Config {
                detector: Detector::Aided,
                window: WindowLength::Seconds(0.2),
                threshold: Threshold::FalseAlarm(1e-3),
                sigma_a: sigmas.triad('a'),
                sigma_g: sigmas.triad('g'),
                g: args.g,
                ..labeller::Config::default()
            },
            init_rest: args.init_rest,
            q0: args
                .init_rpy
                .as_deref()
                .map(|t| super::parse::rpy(t, "--init-rpy"))
                .transpose()?,
            attitude: match args.attitude {
                AttitudeSource::Own => None,
                AttitudeSource::Columns => {
                    let [tilt, heading] = super::parse::numbers(
                        &args.attitude_sd,
                        "--attitude-sd",
                        "TILT,HEADING in degrees",
                    )?[..] else {
                        return Err(Error::usage(format!(
                            "--attitude-sd takes TILT,HEADING in degrees, not {:?}",
                            args.attitude_sd
                        )));
                    };
                    let tilt = super::parse::positive(tilt, "--attitude-sd")?;
                    let heading = super::parse::positive(heading, "--attitude-sd")?;
                    Some([(tilt / 2f64.sqrt()).to_radians(), heading.to_radians()])
                }
            },
            smooth: args.smooth,
            sd: args.sd,
            euler: args.euler,
            precision: args.precision,
        })
    }
}

/// Runs `imu-integrate`.
pub fn run(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    let plan = Plan::try_from(args)?;
    let mut input = BufReader::with_capacity(1 << 16, input);
    // The filter streams when the input says where the rests are; the built-in
    // labelling and the smoother need the whole record.
    let labelled = {
        let buf = input
            .fill_buf()
            .map_err(|e| Error::io("reading input", e))?;
        header::peek_names(buf).map(|h| h.iter().any(|c| c == schema::STILL))
    };
    if plan.smooth || (plan.nav.aided.is_some() && labelled != Some(true)) {
        let again = Reopened::open(args.io.input.as_deref());
        return whole(
            &plan,
            TableReader::new(input, &ReadOptions::default())?,
            again,
            output,
        );
    }
    stream(
        &plan,
        TableReader::new(input, &ReadOptions::default())?,
        output,
    )
}

/// The initial attitude: given, or levelled on the rest, which must then read gravity
/// (a rest of |a| ≈ 0 is free fall or empty columns, and levels to NaN).
fn initial_attitude(plan: &Plan, rest: &Rest) -> Result<nalgebra::UnitQuaternion<f64>> {
    if let Some(q) = plan.q0 {
        return Ok(q);
    }
    let norm = rest.mean_f.norm();
    let g = plan.nav.g;
    if !(0.5 * g..=1.5 * g).contains(&norm) {
        return Err(Error::input(format!(
            "the initial rest {:.3}–{:.3} s reads |a| = {norm:.4} m/s², not about g = {g}: \
             levelling needs gravity (free fall, empty accelerometer columns, or not m/s²: \
             imu-capture converts g and counts); give --init-rpy to skip levelling",
            rest.start, rest.end
        )));
    }
    Ok(rest.level())
}

/// Says which σ the ZUPT filter gives the input attitude when the input has none.
fn say_attitude_sd(plan: &Plan, cols: &Columns) {
    if let (Some([tilt, heading]), Some(_)) = (plan.attitude, &plan.nav.aided)
        && !cols.has_attitude_sd()
    {
        super::note(
            NAME,
            &format!(
                "no tilt_sd,heading_sd columns: the input attitude is taken with σ {:.2}° \
                 tilt, {:.2}° heading (--attitude-sd)",
                (tilt * 2f64.sqrt()).to_degrees(),
                heading.to_degrees()
            ),
        );
    }
}

fn found_rest(found: &Found) -> Result<&Rest> {
    found
        .rest
        .as_ref()
        .ok_or_else(|| Error::input("fewer than 2 rows: too few to integrate"))
}

/// Integrates row by row after buffering the initial rest; without a `still` column
/// under `--zupt`, the built-in labeller marks the rests on the way (a delay of its window).
fn stream(plan: &Plan, mut r: TableReader, output: &mut dyn Write) -> Result<()> {
    let cols = Columns::locate(&mut r, plan.attitude)?;
    say_attitude_sd(plan, &cols);
    let config = super::rest::config(plan.init_rest, plan.nav.g);
    let head = super::rest::read_head(&mut r, config, 2, |r| {
        let s = cols.read(r)?;
        Ok((reading(&s), s))
    })?;
    super::rest::report(NAME, &head.found);
    let rest = *head.rest();
    let held = head.rows;
    let mut nav = Navigator::new(&plan.nav, &rest, initial_attitude(plan, &rest)?);
    let mut out = Output::new(plan, r.headers(), false);
    let mut w = TableWriter::new(output, plan.precision);
    w.header(out.header())?;
    for (record, s) in &held {
        let (state, sd) = nav.step(s);
        out.write(&mut w, None, record.iter(), None, &state, sd)?;
    }
    while r.read()? {
        let (state, sd) = nav.step(&cols.read(&r)?);
        out.write(&mut w, r.row_text(), r.fields(), None, &state, sd)?;
    }
    super::warn_gaps(NAME, &r);
    w.flush()
}

/// Labels (when the input has no `still` column), filters and smooths the whole
/// record, then writes it.
fn whole(
    plan: &Plan,
    mut r: TableReader,
    again: Option<Reopened>,
    output: &mut dyn Write,
) -> Result<()> {
    // The input rows are kept to be written beside the states once all are known: as
    // where they are in the input when it can be read again.
    let by_line = again.is_some() && r.text_is_verbatim();
    let mut records = Records::new();
    let cols = Columns::locate(&mut r, plan.attitude)?;
    say_attitude_sd(plan, &cols);
    // The samples up to where the initial rest is decided.
    let mut finder = RestFinder::new(super::rest::config(plan.init_rest, plan.nav.g));
    let mut head: Vec<Sample> = Vec::new();
    while r.read()? {
        let s = cols.read(&r)?;
        keep(&mut records, &r, by_line);
        head.push(s);
        if finder.push(reading(&s)) {
            break;
        }
    }
    let found = finder.finish();
    super::rest::check_units(finder.samples())?;
    let rest = *found_rest(&found)?;
    super::rest::report(NAME, &found);
    let label = cols.still.is_none() && plan.nav.aided.is_some();
    let q0 = initial_attitude(plan, &rest)?;
    let mut labels = Vec::new();
    let out: Vec<(State, Option<[f64; 6]>)>;
    let smoothed: SmoothedRecord;
    let states: &mut dyn Iterator<Item = (State, Option<[f64; 6]>)> =
        match (&plan.nav.aided, plan.smooth) {
            (Some(aided), true) if !label => {
                // Labelled: the filter runs forward while the rest is read.
                let tracker = navigator::tracker(aided, plan.nav.g, &rest, q0);
                let smoother =
                    forward_while_reading(tracker, head, &mut r, &cols, (&mut records, by_line))?;
                smoothed = smoother.finish(plan.sd);
                &mut smoothed.iter().map(|s| (s.nav, s.sd))
            }
            _ => {
                // Read in the smoother's blocks, so they go to it without a copy.
                let mut blocks: Vec<Vec<Sample>> = Vec::new();
                read_blocks(head, &mut r, &cols, (&mut records, by_line), |b| {
                    blocks.push(b);
                    true
                })?;
                if label {
                    let readings: Vec<Reading> = blocks.iter().flatten().map(reading).collect();
                    labels = auto_labels(plan, &rest, &readings)?;
                    for (s, (still, _)) in blocks.iter_mut().flatten().zip(&labels) {
                        s.still = *still;
                    }
                }
                match (&plan.nav.aided, plan.smooth) {
                    (Some(aided), true) => {
                        let tracker = navigator::tracker(aided, plan.nav.g, &rest, q0);
                        let mut smoother = Smoother::new(tracker);
                        for block in blocks {
                            smoother.push(block);
                        }
                        smoothed = smoother.finish(plan.sd);
                        &mut smoothed.iter().map(|s| (s.nav, s.sd))
                    }
                    _ => {
                        let mut nav = Navigator::new(&plan.nav, &rest, q0);
                        out = blocks.iter().flatten().map(|s| nav.step(s)).collect();
                        &mut out.iter().copied()
                    }
                }
            }
        };
    super::warn_gaps(NAME, &r);
    let input = match again {
        Some(again) if records.left_in_input() => Some(again.unchanged()?),
        _ => None,
    };
    let mut replay = records.replay(input);
    let mut writer = Output::new(plan, r.headers(), label);
    let mut w = TableWriter::new(output, plan.precision);
    w.header(writer.header())?;
    for (k, (state, sd)) in states.enumerate() {
        let label = labels.get(k).copied();
        let text = replay.text(k)?;
        writer.write(&mut w, text, records.fields(k), label, &state, sd)?;
    }
    w.flush()
}

/// The input file opened a second time before it is read, so that the rows can be
/// read back from it when they are written instead of held in memory.
struct Reopened {
    file: std::fs::File,
    len: u64,
    modified: Option<std::time::SystemTime>,
}

impl Reopened {
    /// `path` opened again, when it is a regular file (standard input, a pipe or a
    /// device cannot be read twice; nor can a file that no longer opens).
    fn open(path: Option<&std::path::Path>) -> Option<Reopened> {
        let path = path.filter(|p| p.as_os_str() != "-")?;
        let file = std::fs::File::open(path).ok()?;
        let meta = file.metadata().ok()?;
        meta.is_file().then(|| Reopened {
            len: meta.len(),
            modified: meta.modified().ok(),
            file,
        })
    }

    /// The file to read the rows back from, at its start; an error when it is shorter
    /// than when it was opened, or as long and modified since: its rows would not be
    /// the ones read. A file that grew (a recording still being written) was only
    /// added to; each row's length and line end are checked again as it is read back.
    /// Unbuffered: the replay reads it in large pieces of its own.
    fn unchanged(self) -> Result<std::fs::File> {
        let meta = self
            .file
            .metadata()
            .map_err(|e| Error::io("reading the input again", e))?;
        let rewritten = meta.len() == self.len && meta.modified().ok() != self.modified;
        if meta.len() < self.len || rewritten {
            return Err(Error::input(
                "the input file changed while it was read (shorter, or rewritten): run \
                 again on a copy that no longer changes",
            ));
        }
        Ok(self.file)
    }
}

/// Samples per block handed to the forward pass while the rest of the record is read.
const FORWARD_BLOCK: usize = 1024;

/// Reads the rest of `r` after `head`, the filter running forward over the samples on
/// a second thread as they come (on this one without a second core).
fn forward_while_reading(
    tracker: Tracker,
    head: Vec<Sample>,
    r: &mut TableReader,
    cols: &Columns,
    records: (&mut Records, bool),
) -> Result<Smoother> {
    let mut head = head;
    if crate::threads::second_core() {
        let threaded = std::thread::scope(|scope| {
            let (to_filter, blocks) = sync_channel::<Vec<Sample>>(8);
            let mut smoother = Smoother::new(tracker.clone());
            let worker = std::thread::Builder::new()
                .name("imukit-filter".into())
                .spawn_scoped(scope, move || {
                    for block in blocks {
                        smoother.push(block);
                    }
                    smoother
                });
            // No thread: everything below runs here instead.
            let Ok(worker) = worker else { return Err(head) };
            // A send fails only when the worker has stopped (a panic, passed on below).
            let kept = (&mut *records.0, records.1);
            let read = read_blocks(head, r, cols, kept, |b| to_filter.send(b).is_ok());
            drop(to_filter);
            let smoother = worker
                .join()
                .unwrap_or_else(|p| std::panic::resume_unwind(p));
            Ok(read.map(|()| smoother))
        });
        match threaded {
            Ok(done) => return done,
            Err(back) => head = back,
        }
    }
    let mut smoother = Smoother::new(tracker);
    read_blocks(head, r, cols, records, |b| {
        smoother.push(b);
        true
    })?;
    Ok(smoother)
}

/// Hands `head`, then the rest of `r` in blocks of [`FORWARD_BLOCK`] samples, to `take`
/// (which says whether to go on), keeping each row in `records` (by its line when the
/// flag is set, see [`keep`]).
fn read_blocks(
    head: Vec<Sample>,
    r: &mut TableReader,
    cols: &Columns,
    (records, by_line): (&mut Records, bool),
    mut take: impl FnMut(Vec<Sample>) -> bool,
) -> Result<()> {
    if !take(head) {
        return Ok(());
    }
    let mut block = Vec::with_capacity(FORWARD_BLOCK);
    while r.read()? {
        block.push(cols.read(r)?);
        keep(records, r, by_line);
        if block.len() == FORWARD_BLOCK {
            let full = std::mem::replace(&mut block, Vec::with_capacity(FORWARD_BLOCK));
            if !take(full) {
                return Ok(());
            }
        }
    }
    take(block);
    Ok(())
}

/// Keeps the current row of `r` in `records`: as its text when it has one, or only as
/// where that text is (`by_line`: the input can be read again, and the text is its
/// line).
fn keep(records: &mut Records, r: &TableReader, by_line: bool) {
    if by_line && let Some(text) = r.row_text() {
        records.push_line(r.line(), text.len());
    } else {
        records.push_row(r);
    }
}

fn check(args: &Args) -> Result<()> {
    use super::parse::{non_negative, positive};
    positive(args.zupt_sd, "--zupt-sd")?;
    positive(args.level_sd, "--level-sd")?;
    positive(args.accel_bias_sd, "--accel-bias-sd")?;
    positive(args.g, "--g")?;
    non_negative(args.accel_bias_rw, "--accel-bias-rw")?;
    non_negative(args.gyro_bias_rw, "--gyro-bias-rw")?;
    if let Some(s) = args.init_rest {
        positive(s, "--init-rest")?;
    }
    if args.zupt && (args.planar || args.method != Method::Quadratic) {
        return Err(Error::usage(
            "--zupt runs the third-order scheme in 3-D: it takes neither --2d nor --method",
        ));
    }
    Ok(())
}
