//! `imu-eval`: an estimated trajectory against the truth.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use clap::Parser;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};

use super::Tool;
use crate::error::{Error, Result};
use crate::eval::{Trajectory, compare};
use crate::table::columns::load_selected;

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

    fn run(&self, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
        run(self, input, output)
    }
}

fn trajectory(input: impl Read, what: &str) -> Result<Trajectory> {
    let (names, data, _) = load_selected(input, |h| {
        let mut w: Vec<String> = ["t", "px", "py", "pz"].map(String::from).to_vec();
        if ["qw", "qx", "qy", "qz"]
            .iter()
            .all(|q| h.iter().any(|x| x == q))
        {
            w.extend(["qw", "qx", "qy", "qz"].map(String::from));
        }
        Ok(w)
    })
    .map_err(|e| Error::input(format!("{what}: {e}")))?;
    let n = data[0].len();
    if n == 0 {
        return Err(Error::input(format!("{what}: no rows")));
    }
    let p = (0..n)
        .map(|i| Vector3::new(data[1][i], data[2][i], data[3][i]))
        .collect();
    let q = (names.len() == 8).then(|| {
        (0..n)
            .map(|i| {
                UnitQuaternion::from_quaternion(Quaternion::new(
                    data[4][i], data[5][i], data[6][i], data[7][i],
                ))
            })
            .collect()
    });
    Ok(Trajectory {
        t: data[0].clone(),
        p,
        q,
    })
}

/// Runs `imu-eval`.
pub fn run(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    let truth = trajectory(super::open(&args.truth)?, &args.truth.display().to_string())?;
    let est = trajectory(input, "estimate")?;
    let report = compare(&truth, &est, args.align);
    serde_json::to_writer_pretty(&mut *output, &report)?;
    writeln!(output).map_err(|e| Error::io("writing output", e))
}
