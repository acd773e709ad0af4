//! `imu-integrate`: strapdown trajectory from a 6-axis recording.

use std::io::{Read, Write};

use clap::Parser;
use nalgebra::{UnitQuaternion, Vector3};

use super::{IoArgs, Tool};
use crate::error::{Error, Result};
use crate::nav::strapdown::{Method, Strapdown, level};
use crate::schema;
use crate::table::{ReadOptions, TableReader, TableWriter};

const NAME: &str = "imu-integrate";

const EXAMPLES: &str = "\
Examples:
  # The thesis's square, integrated from a rest of 2 s:
  imu-sim square | imu-integrate --init-rest 1.5 > traj.csv
  imu-eval truth.csv traj.csv

  # The thesis's own scheme, planar (eq. 3.11-3.12, z forced to zero):
  imu-integrate --method thesis --2d run.csv > traj.csv";

/// Integrate a recording into a trajectory (attitude, velocity, position).
///
/// The initial attitude levels the sensor on the initial rest (`--init-rest`): roll
/// and pitch from the mean specific force, yaw 0 (or `--init-rpy`). From the same rest
/// the gyro bias (its mean) and the accelerometer's offset along gravity
/// (‖f̄‖ − g) are removed — the thesis's offset removal (3.3), made general. Attitude by
/// the quaternion exponential map (exact for a constant rate over a sample),
/// renormalised; specific force rotated to the navigation frame (z up) and gravity
/// removed. `--method trapezoid` (default) is second order; `--method thesis` is its
/// eq. 3.11–3.12. `--2d` forces vertical acceleration and velocity to zero.
///
/// Output: every input column, then t-aligned px,py,pz,vx,vy,vz,qw,qx,qy,qz (and
/// roll,pitch,yaw in degrees with `--euler`). Streams after the initial rest.
/// Zero-velocity updates and smoothing are not part of this tool yet.
#[derive(Debug, Clone, Parser)]
#[command(name = NAME, version, after_help = EXAMPLES)]
pub struct Args {
    #[command(flatten)]
    pub io: IoArgs,
    /// Integration scheme.
    #[arg(long, value_enum, default_value_t = Method::Trapezoid)]
    pub method: Method,
    /// Initial rest, s (levelling, gyro bias, accelerometer offset).
    #[arg(long, default_value_t = 1.0, value_name = "SECONDS")]
    pub init_rest: f64,
    /// Initial roll,pitch,yaw in degrees instead of levelling.
    #[arg(long, value_name = "R,P,Y")]
    pub init_rpy: Option<String>,
    /// Planar: vertical acceleration and velocity forced to zero (thesis 3.3).
    #[arg(long = "2d")]
    pub planar: bool,
    /// Add roll, pitch, yaw (degrees).
    #[arg(long)]
    pub euler: bool,
    /// Gravity, m/s².
    #[arg(long, default_value_t = schema::STANDARD_GRAVITY)]
    pub g: f64,
    /// Write floats with this many decimals.
    #[arg(long, value_name = "N")]
    pub precision: Option<usize>,
}

impl Tool for Args {
    const NAME: &'static str = NAME;

    fn io(&self) -> Option<&IoArgs> {
        Some(&self.io)
    }

    fn run(&self, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
        run(self, input, output)
    }
}

const OUT: [&str; 10] = ["px", "py", "pz", "vx", "vy", "vz", "qw", "qx", "qy", "qz"];
const EULER: [&str; 3] = ["roll", "pitch", "yaw"];

/// Runs `imu-integrate`.
pub fn run(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    let mut r = TableReader::new(input, &ReadOptions::default())?;
    let mut wanted = vec![schema::T];
    wanted.extend(schema::IMU6);
    let idx = r.require(&wanted)?;
    let mut rows: Vec<(csv::ByteRecord, [f64; 7])> = Vec::new();
    let read = |r: &mut TableReader| -> Result<Option<(csv::ByteRecord, [f64; 7])>> {
        if !r.read()? {
            return Ok(None);
        }
        let mut v = [0.0; 7];
        for (k, &i) in idx.iter().enumerate() {
            v[k] = r.f64(i)?;
        }
        Ok(Some((r.record().clone(), v)))
    };
    while let Some(row) = read(&mut r)? {
        let done = rows
            .first()
            .is_some_and(|f| row.1[0] - f.1[0] >= args.init_rest);
        rows.push(row);
        if done {
            break;
        }
    }
    if rows.len() < 2 {
        return Err(Error::input(format!(
            "{} rows: too few to integrate",
            rows.len()
        )));
    }
    let n = rows.len() as f64;
    let f_mean = rows
        .iter()
        .map(|r| Vector3::new(r.1[1], r.1[2], r.1[3]))
        .sum::<Vector3<f64>>()
        / n;
    let bias_g = rows
        .iter()
        .map(|r| Vector3::new(r.1[4], r.1[5], r.1[6]))
        .sum::<Vector3<f64>>()
        / n;
    let bias_a = f_mean - f_mean.normalize() * args.g;
    let q0 = match &args.init_rpy {
        Some(text) => {
            let v: Vec<f64> = text
                .split(',')
                .map(|s| s.trim().parse::<f64>())
                .collect::<std::result::Result<_, _>>()
                .map_err(|_| {
                    Error::usage(format!(
                        "--init-rpy takes roll,pitch,yaw in degrees, not {text:?}"
                    ))
                })?;
            let [a, b, c] = v[..] else {
                return Err(Error::usage(format!(
                    "--init-rpy takes three angles, not {text:?}"
                )));
            };
            UnitQuaternion::from_euler_angles(a.to_radians(), b.to_radians(), c.to_radians())
        }
        None => {
            let (roll, pitch) = level(&f_mean);
            UnitQuaternion::from_euler_angles(roll, pitch, 0.0)
        }
    };
    let mut nav = Strapdown::new(args.method, args.g, q0, args.planar);
    let headers = r.headers().to_vec();
    let mut extra: Vec<&str> = OUT.to_vec();
    if args.euler {
        extra.extend(EULER);
    }
    let replace: Vec<Option<usize>> = headers
        .iter()
        .map(|h| extra.iter().position(|e| e == h))
        .collect();
    let mut out_header = headers.clone();
    let appended: Vec<&str> = extra
        .iter()
        .copied()
        .filter(|e| !headers.iter().any(|h| h == e))
        .collect();
    out_header.extend(appended.iter().map(|s| s.to_string()));
    let mut w = TableWriter::new(output, args.precision);
    w.header(&out_header)?;
    let mut values = [0.0f64; 13];
    let mut emit = |w: &mut TableWriter<&mut dyn Write>,
                    record: &csv::ByteRecord,
                    v: &[f64; 7],
                    nav: &mut Strapdown|
     -> Result<()> {
        let f = Vector3::new(v[1], v[2], v[3]) - bias_a;
        let g = Vector3::new(v[4], v[5], v[6]) - bias_g;
        let s = *nav.step(v[0], f, g);
        let (roll, pitch, yaw) = s.q.euler_angles();
        values[..10].copy_from_slice(&[
            s.p.x, s.p.y, s.p.z, s.v.x, s.v.y, s.v.z, s.q.w, s.q.i, s.q.j, s.q.k,
        ]);
        values[10..].copy_from_slice(&[roll.to_degrees(), pitch.to_degrees(), yaw.to_degrees()]);
        for (i, field) in record.iter().enumerate() {
            match replace[i] {
                Some(k) => w.f64(values[k]),
                None => w.text(field),
            }
        }
        for name in &appended {
            let k = extra.iter().position(|e| e == name).expect("listed");
            w.f64(values[k]);
        }
        w.end_row()
    };
    for (record, v) in &rows {
        emit(&mut w, record, v, &mut nav)?;
    }
    while let Some((record, v)) = read(&mut r)? {
        emit(&mut w, &record, &v, &mut nav)?;
    }
    Ok(())
}
