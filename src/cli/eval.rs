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

/// Runs `imu-eval`.
pub fn run(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    let truth = Trajectory::load(super::open(&args.truth)?, &args.truth.display().to_string())?;
    let est = Trajectory::load(input, "estimate")?;
    crate::eval::check_overlap(&truth, &est)?;
    let report = compare(&truth, &est, args.align);
    serde_json::to_writer_pretty(&mut *output, &report)?;
    writeln!(output).map_err(|e| Error::io("writing output", e))
}
