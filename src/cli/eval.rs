//! `imu-eval`: an estimated trajectory against the truth.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use clap::Parser;

use super::Tool;
use crate::error::{Error, Result};
use crate::eval::{Trajectory, compare};

const NAME: &str = "imu-eval";

const EXAMPLES: &str = "\
Examples:
  imu-sim square --truth truth.csv | imu-integrate | imu-eval truth.csv
  imu-eval --align truth.csv traj.csv      # absolute trajectory error after yaw + shift";

/// Compare an estimated trajectory with the truth (JSON, imukit.eval.v1).
///
/// The truth is interpolated linearly (attitude by slerp) at the estimate's times.
/// Reported: position RMSE, largest and final error, closing error (start to end of
/// the estimate, for closed paths such as the square and the circle), the true path
/// length, final and RMS error as % of the distance travelled, attitude RMSE in degrees
/// when both files have qw,qx,qy,qz. `--align` first moves the estimate by the best
/// rotation about z and translation (Umeyama 1991, restricted to yaw): the absolute
/// trajectory error of the SLAM and pedestrian-navigation literature.
///
/// Attitude alone (`--attitude`, or a truth of t,qw,qx,qy,qz without positions, as
/// BROAD's): each scored truth row (`--mask`) is matched to the estimate's nearest
/// sample within half its interval, and the error rotation q_est q_truth⁻¹ split into
/// inclination (the angle between the true and estimated vertical) and heading (about
/// the vertical), the BROAD benchmark's metrics (Laidig et al., Data 6(7), 2021), after
/// removing the mean heading offset unless `--heading-offset keep`.
#[derive(Debug, Clone, Parser)]
#[command(name = NAME, version, after_help = EXAMPLES)]
pub struct Args {
    // The help text is also this field's rustdoc, where brackets are links.
    #[allow(rustdoc::broken_intra_doc_links)]
    /// The truth: t,px,py,pz[,qw,qx,qy,qz] (e.g. imu-sim --truth).
    pub truth: PathBuf,
    /// The estimate (default: standard input).
    pub estimate: Option<PathBuf>,
    /// Align the estimate by yaw and translation first.
    #[arg(long)]
    pub align: bool,
    /// Compare attitudes only (imukit.attitude-eval.v1): inclination and heading error.
    /// Chosen by itself when the truth has qw,qx,qy,qz and no px,py,pz.
    #[arg(long)]
    pub attitude: bool,
    /// Attitude: score only the truth rows where this column is not 0 (BROAD's `movement`).
    #[arg(long, value_name = "COLUMN")]
    pub mask: Option<String>,
    /// Attitude: `remove` the mean heading offset first (6D estimates, whose heading is
    /// arbitrary; the default) or `keep` it (9D estimates with a magnetometer).
    #[arg(long, value_enum, default_value_t = HeadingOffset::Remove)]
    pub heading_offset: HeadingOffset,
    /// Compare event lists (imukit.events-eval.v1): the truth `kind,start,end[,frequency]`
    /// (imu-sim --truth-events), the estimate imu-detect --events. Chosen by itself
    /// when the truth has a `kind` column.
    #[arg(long)]
    pub events: bool,
    /// Events: a found point event (a tap) matches a true one within this many s.
    #[arg(long, default_value_t = 0.05, value_name = "SECONDS", value_parser = crate::cli::parse::above_zero)]
    pub tolerance: f64,
    /// Write to this file instead of standard output.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

impl Tool for Args {
    const NAME: &'static str = NAME;

    fn input_path(&self) -> Option<&Path> {
        self.estimate.as_deref()
    }

    fn output_path(&self) -> Option<&Path> {
        self.output.as_deref()
    }

    fn other_inputs(&self) -> Vec<&Path> {
        vec![&self.truth]
    }

    fn run(&self, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
        run(self, input, output)
    }
}

/// What to do with the mean heading offset between estimate and truth.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum HeadingOffset {
    /// Remove it (6D estimates).
    Remove,
    /// Keep it (9D estimates).
    Keep,
}

/// Runs `imu-eval`.
pub fn run(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    if args.events || has_column(&args.truth, "kind")? {
        let truth = crate::eval::events::load(
            super::open(&args.truth)?,
            &args.truth.display().to_string(),
        )?;
        let found = crate::eval::events::load(input, "estimate")?;
        let report = crate::eval::events::compare(&truth, &found, args.tolerance);
        return crate::document::write(&report, output);
    }
    if args.attitude || args.mask.is_some() || attitude_only(&args.truth)? {
        return run_attitude(args, input, output);
    }
    let truth = Trajectory::load(super::open(&args.truth)?, &args.truth.display().to_string())?;
    let est = Trajectory::load(input, "estimate")?;
    crate::eval::check_overlap(&truth, &est)?;
    let report = compare(&truth, &est, args.align);
    serde_json::to_writer_pretty(&mut *output, &report)?;
    writeln!(output).map_err(|e| Error::io("writing output", e))
}

/// True when the truth file's header names `column`.
fn has_column(truth: &Path, column: &str) -> Result<bool> {
    Ok(header_names(truth)?.iter().any(|n| n == column))
}

/// The names of the truth file's header.
fn header_names(truth: &Path) -> Result<Vec<String>> {
    let mut head = vec![0u8; 1 << 16];
    let mut f = super::open(truth)?;
    let n = f
        .read(&mut head)
        .map_err(|e| Error::io(format!("reading {}", truth.display()), e))?;
    Ok(crate::table::header::peek_names(&head[..n]).unwrap_or_default())
}

/// True when the truth file's header has an attitude and no position.
fn attitude_only(truth: &Path) -> Result<bool> {
    let names = header_names(truth)?;
    let has = |c: &str| names.iter().any(|n| n == c);
    Ok(crate::schema::QUAT.iter().all(|c| has(c)) && !has("px"))
}

fn run_attitude(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    use crate::eval::attitude::{Track, compare};
    let what = args.truth.display().to_string();
    let truth = Track::load(super::open(&args.truth)?, &what, args.mask.as_deref())?;
    let est = Track::load(input, "estimate", None)?;
    let report = compare(&truth, &est, args.heading_offset == HeadingOffset::Remove)?;
    crate::document::write(&report, output)
}
