//! `imu-integrate`: strapdown trajectory from a 6-axis recording, optionally aided by
//! zero-velocity updates and smoothed.

use std::io::{BufRead, BufReader, Read, Write};

use clap::Parser;
use nalgebra::{UnitQuaternion, Vector3};

use super::{IoArgs, NoiseArgs, Tool};
use crate::error::{Error, Result};
use crate::nav::eskf::{Filter, Mat15, Nominal, ProcessNoise, idx};
use crate::nav::smooth::{position_velocity_sd, smooth};
use crate::nav::strapdown::{Method, State, Strapdown, level};
use crate::nav::zupt::{Aiding, Sample, Tracker};
use crate::schema;
use crate::sensor::{MPU9250_ACCEL_DENSITY, MPU9250_GYRO_DENSITY};
use crate::table::{ReadOptions, TableReader, TableWriter};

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
/// floor). `--smooth`: Rauch–Tung–Striebel over the whole record (held in memory,
/// covariance checkpointed every √N samples); the last smoothed state is the filtered
/// one. `--sd`: standard deviations of position and velocity from the covariance.
///
/// Output: every input column, then px,py,pz,vx,vy,vz,qw,qx,qy,qz (and
/// px_sd..vz_sd with `--sd`, roll,pitch,yaw in degrees with `--euler`). Without
/// `--smooth` it streams after the initial rest.
#[derive(Debug, Clone, Parser)]
#[command(name = NAME, version, after_help = EXAMPLES)]
pub struct Args {
    #[command(flatten)]
    pub io: IoArgs,
    /// Integration scheme.
    #[arg(long, value_enum, default_value_t = Method::Quadratic)]
    pub method: Method,
    /// Initial rest, s (levelling, gyro bias, accelerometer offset, σ).
    #[arg(long, default_value_t = 1.0, value_name = "SECONDS")]
    pub init_rest: f64,
    /// Initial roll,pitch,yaw in degrees instead of levelling.
    #[arg(long, value_name = "R,P,Y", allow_hyphen_values = true)]
    pub init_rpy: Option<String>,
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
    #[arg(long, default_value_t = 0.01, value_name = "M/S")]
    pub zupt_sd: f64,
    /// σ of the flat-floor height, m.
    #[arg(long, default_value_t = 0.003, value_name = "M")]
    pub level_sd: f64,
    #[command(flatten)]
    pub noise: NoiseArgs,
    /// Initial σ of the accelerometer bias across gravity (a good calibration's), m/s².
    #[arg(long, default_value_t = 0.03, value_name = "M/S²")]
    pub accel_bias_sd: f64,
    /// Accelerometer bias random walk, m/s²/√s.
    #[arg(long, default_value_t = 1.5e-4, value_name = "D")]
    pub accel_bias_rw: f64,
    /// Gyroscope bias random walk, rad/s/√s.
    #[arg(long, default_value_t = 7e-6, value_name = "D")]
    pub gyro_bias_rw: f64,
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
const SD: [&str; 6] = ["px_sd", "py_sd", "pz_sd", "vx_sd", "vy_sd", "vz_sd"];
const EULER: [&str; 3] = ["roll", "pitch", "yaw"];

/// Runs `imu-integrate`.
pub fn run(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    check(args)?;
    let mut input = BufReader::with_capacity(1 << 16, input);
    if !args.zupt {
        return stream(
            args,
            TableReader::new(input, &ReadOptions::default())?,
            output,
        );
    }
    // The filter streams when the input says where the rests are; the built-in
    // detector and the smoother need the whole record.
    let labelled = peek_column(&mut input, schema::STILL)?;
    if labelled == Some(true) && !args.smooth {
        return stream(
            args,
            TableReader::new(input, &ReadOptions::default())?,
            output,
        );
    }
    let mut data = Vec::new();
    input
        .read_to_end(&mut data)
        .map_err(|e| Error::io("reading input", e))?;
    let labelled = match labelled {
        Some(l) => l,
        None => TableReader::new(&data[..], &ReadOptions::default())?
            .column(schema::STILL)
            .is_some(),
    };
    if !labelled {
        data = label_rests(args, &data)?;
    }
    if args.smooth {
        smoothed(args, &data, output)
    } else {
        stream(
            args,
            TableReader::new(&data[..], &ReadOptions::default())?,
            output,
        )
    }
}

/// Whether the header (the first line not starting with `#`) names `column`, if the
/// buffered start of the input holds the whole header line.
fn peek_column(input: &mut BufReader<&mut dyn Read>, column: &str) -> Result<Option<bool>> {
    let chunk = input
        .fill_buf()
        .map_err(|e| Error::io("reading input", e))?;
    let mut rest = chunk;
    while let Some(end) = rest.iter().position(|&b| b == b'\n') {
        let line = &rest[..end];
        rest = &rest[end + 1..];
        if line.first() == Some(&b'#') {
            continue;
        }
        let r = TableReader::new(line, &ReadOptions::default())?;
        return Ok(Some(r.column(column).is_some()));
    }
    Ok(None)
}

/// Labels the rests of `data` with imu-detect's defaults (same σ options).
fn label_rests(args: &Args, data: &[u8]) -> Result<Vec<u8>> {
    let mut detect = super::detect::Args::parse_from([<super::detect::Args as Tool>::NAME]);
    detect.noise = args.noise.clone();
    detect.init_rest = args.init_rest;
    detect.g = args.g;
    let mut out = Vec::with_capacity(data.len() + data.len() / 4);
    super::detect::run(&detect, &mut &data[..], &mut out)?;
    Ok(out)
}

/// A parsed row: t, ax, ay, az, gx, gy, gz, still (1/0; 0 when absent).
type Row = [f64; 8];

/// The numeric columns of a table, located once.
struct Columns {
    idx: Vec<usize>,
    still: Option<usize>,
}

impl Columns {
    fn locate(r: &TableReader) -> Result<Columns> {
        let mut wanted = vec![schema::T];
        wanted.extend(schema::IMU6);
        Ok(Columns {
            idx: r.require(&wanted)?,
            still: r.column(schema::STILL),
        })
    }

    fn read(&self, r: &TableReader) -> Result<Row> {
        let mut v = [0.0; 8];
        for (k, &i) in self.idx.iter().enumerate() {
            v[k] = r.f64(i)?;
        }
        if let Some(i) = self.still {
            v[7] = r.f64(i)?;
        }
        Ok(v)
    }
}

fn sample(v: &Row) -> Sample {
    Sample {
        t: v[0],
        f: Vector3::new(v[1], v[2], v[3]),
        w: Vector3::new(v[4], v[5], v[6]),
        still: v[7] > 0.5,
    }
}

/// What the initial rest gives.
struct Rest {
    q0: UnitQuaternion<f64>,
    /// Accelerometer offset along gravity, m/s².
    bias_a: Vector3<f64>,
    /// Gyro bias, rad/s.
    bias_g: Vector3<f64>,
    /// Samples in the rest.
    n: usize,
    /// Sampling rate from the rest's mean interval, Hz.
    rate: f64,
    /// Mean σ per sample of the accelerometer and gyro axes.
    sd_a: f64,
    sd_g: f64,
}

fn mean_sd(rows: &[Row], first: usize) -> (Vector3<f64>, f64) {
    let n = rows.len() as f64;
    let v = |r: &Row| Vector3::new(r[first], r[first + 1], r[first + 2]);
    let mean = rows.iter().map(v).sum::<Vector3<f64>>() / n;
    let ss: f64 = rows.iter().map(|r| (v(r) - mean).norm_squared()).sum();
    (mean, (ss / (3.0 * (n - 1.0).max(1.0))).sqrt())
}

fn initial_rest(args: &Args, rows: &[Row]) -> Result<Rest> {
    if rows.len() < 2 {
        return Err(Error::input(format!(
            "{} rows: too few to integrate",
            rows.len()
        )));
    }
    let (f_mean, sd_a) = mean_sd(rows, 1);
    let (bias_g, sd_g) = mean_sd(rows, 4);
    let q0 = match &args.init_rpy {
        Some(text) => parse_rpy(text)?,
        None => {
            let (roll, pitch) = level(&f_mean);
            UnitQuaternion::from_euler_angles(roll, pitch, 0.0)
        }
    };
    let span = rows[rows.len() - 1][0] - rows[0][0];
    Ok(Rest {
        q0,
        bias_a: f_mean - f_mean.normalize() * args.g,
        bias_g,
        n: rows.len(),
        rate: if span > 0.0 {
            (rows.len() - 1) as f64 / span
        } else {
            200.0
        },
        sd_a,
        sd_g,
    })
}

fn parse_rpy(text: &str) -> Result<UnitQuaternion<f64>> {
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
    Ok(UnitQuaternion::from_euler_angles(
        a.to_radians(),
        b.to_radians(),
        c.to_radians(),
    ))
}

/// The aided filter that starts at the initial rest.
fn tracker(args: &Args, rest: &Rest) -> Result<Tracker> {
    let sigmas = args.noise.load()?;
    // σ per sample: given, the report's, the rest's scatter, or the MPU-9250's.
    let rate_sqrt = rest.rate.sqrt();
    let from_rest = |sd: f64| (rest.n >= 20 && sd > 0.0).then_some(sd);
    let sd_a = sigmas
        .triad('a')
        .or(from_rest(rest.sd_a))
        .unwrap_or(MPU9250_ACCEL_DENSITY * rate_sqrt);
    let sd_g = sigmas
        .triad('g')
        .or(from_rest(rest.sd_g))
        .unwrap_or(MPU9250_GYRO_DENSITY * rate_sqrt);
    let noise = ProcessNoise {
        accel: sd_a / rate_sqrt,
        gyro: sd_g / rate_sqrt,
        accel_bias: args.accel_bias_rw,
        gyro_bias: args.gyro_bias_rw,
    };
    let x = Nominal {
        nav: State::at_rest(rest.q0),
        ba: rest.bias_a,
        bg: rest.bias_g,
    };
    let aiding = Aiding {
        zupt_sd: args.zupt_sd,
        zaru_sd: args.zaru.then_some(sd_g),
        level_sd: args.level.then_some(args.level_sd),
    };
    let cov = initial_covariance(args, rest, sd_a, sd_g);
    Ok(Tracker::new(Filter::new(x, cov, noise, args.g), aiding))
}

/// P₀ after levelling. A horizontal accelerometer bias u (navigation frame, σ from
/// `--accel-bias-sd`) tilts the levelled attitude so that the two cancel at rest:
/// δθ = (−u_y, u_x, 0)/g and δbₐ = Rᵀ(u_x, u_y, 0), fully correlated. The rest's mean
/// adds its own noise (σ²/n) to tilt, accelerometer and gyro bias.
fn initial_covariance(args: &Args, rest: &Rest, sd_a: f64, sd_g: f64) -> Mat15 {
    let g = args.g;
    let r = rest.q0.to_rotation_matrix().into_inner();
    let mut cov = Mat15::zeros();
    for (ux, uy) in [(1.0, 0.0), (0.0, 1.0)] {
        let mut j = crate::nav::eskf::Vec15::zeros();
        j[idx::TH] = -uy / g;
        j[idx::TH + 1] = ux / g;
        let ba = r.transpose() * Vector3::new(ux, uy, 0.0);
        j.fixed_rows_mut::<3>(idx::BA).copy_from(&ba);
        cov += j * j.transpose() * (args.accel_bias_sd * args.accel_bias_sd);
    }
    let n = rest.n as f64;
    let mean_var_a = sd_a * sd_a / n;
    for k in 0..3 {
        cov[(idx::P + k, idx::P + k)] += 1e-12;
        cov[(idx::V + k, idx::V + k)] += 1e-8;
        cov[(idx::BA + k, idx::BA + k)] += mean_var_a;
        cov[(idx::BG + k, idx::BG + k)] += sd_g * sd_g / n + 1e-14;
    }
    cov[(idx::TH, idx::TH)] += mean_var_a / (g * g);
    cov[(idx::TH + 1, idx::TH + 1)] += mean_var_a / (g * g);
    cov[(idx::TH + 2, idx::TH + 2)] += 1e-12;
    cov
}

/// What integrates the samples, one at a time: the plain strapdown or the aided
/// filter; gives the state and, for the filter, σ of position and velocity.
type Navigator = Box<dyn FnMut(&Sample) -> (State, Option<[f64; 6]>)>;

fn navigator(args: &Args, rest: &Rest) -> Result<Navigator> {
    if args.zupt {
        let mut t = tracker(args, rest)?;
        return Ok(Box::new(move |s| {
            t.step(s);
            (t.state().nav, Some(position_velocity_sd(t.covariance())))
        }));
    }
    let mut nav = Strapdown::new(args.method, args.g, rest.q0, args.planar);
    let (bias_a, bias_g) = (rest.bias_a, rest.bias_g);
    Ok(Box::new(move |s| {
        (*nav.step(s.t, s.f - bias_a, s.w - bias_g), None)
    }))
}

/// Where the output's columns go: input columns replaced in place or appended.
struct Layout {
    names: Vec<&'static str>,
    /// Per input column, the output value replacing it.
    replace: Vec<Option<usize>>,
    /// Output values appended after the input columns.
    appended: Vec<usize>,
    header: Vec<String>,
    values: Vec<f64>,
}

impl Layout {
    fn new(args: &Args, headers: &[String]) -> Layout {
        let mut names: Vec<&'static str> = OUT.to_vec();
        if args.sd {
            names.extend(SD);
        }
        if args.euler {
            names.extend(EULER);
        }
        let replace = headers
            .iter()
            .map(|h| names.iter().position(|e| e == h))
            .collect();
        let appended: Vec<usize> = (0..names.len())
            .filter(|&k| !headers.iter().any(|h| h == names[k]))
            .collect();
        let mut header = headers.to_vec();
        header.extend(appended.iter().map(|&k| names[k].to_string()));
        let values = vec![0.0; names.len()];
        Layout {
            names,
            replace,
            appended,
            header,
            values,
        }
    }

    fn set(&mut self, s: &State, sd: Option<[f64; 6]>) {
        let v = &mut self.values;
        v[..10].copy_from_slice(&[
            s.p.x, s.p.y, s.p.z, s.v.x, s.v.y, s.v.z, s.q.w, s.q.i, s.q.j, s.q.k,
        ]);
        let mut k = 10;
        if self.names.len() > k && self.names[k] == SD[0] {
            v[k..k + 6].copy_from_slice(&sd.unwrap_or([f64::NAN; 6]));
            k += 6;
        }
        if self.names.len() > k {
            let (roll, pitch, yaw) = s.q.euler_angles();
            v[k..k + 3].copy_from_slice(&[roll.to_degrees(), pitch.to_degrees(), yaw.to_degrees()]);
        }
    }

    fn write<W: Write>(&self, w: &mut TableWriter<W>, record: &csv::ByteRecord) -> Result<()> {
        for (i, field) in record.iter().enumerate() {
            match self.replace.get(i).copied().flatten() {
                Some(k) => w.f64(self.values[k]),
                None => w.text(field),
            }
        }
        for &k in &self.appended {
            w.f64(self.values[k]);
        }
        w.end_row()
    }
}

/// Integrates row by row after buffering the initial rest.
fn stream(args: &Args, mut r: TableReader, output: &mut dyn Write) -> Result<()> {
    let cols = Columns::locate(&r)?;
    let mut held: Vec<(csv::ByteRecord, Row)> = Vec::new();
    while r.read()? {
        let row = cols.read(&r)?;
        let done = held
            .first()
            .is_some_and(|f| row[0] - f.1[0] >= args.init_rest);
        held.push((r.record().clone(), row));
        if done {
            break;
        }
    }
    let rows: Vec<Row> = held.iter().map(|h| h.1).collect();
    let rest = initial_rest(args, &rows)?;
    let mut nav = navigator(args, &rest)?;
    let mut layout = Layout::new(args, r.headers());
    let mut w = TableWriter::new(output, args.precision);
    w.header(&layout.header)?;
    for (record, row) in &held {
        let (s, sd) = nav(&sample(row));
        layout.set(&s, sd);
        layout.write(&mut w, record)?;
    }
    while r.read()? {
        let (s, sd) = nav(&sample(&cols.read(&r)?));
        layout.set(&s, sd);
        layout.write(&mut w, r.record())?;
    }
    w.flush()
}

/// Filters and smooths the whole record, then writes it.
fn smoothed(args: &Args, data: &[u8], output: &mut dyn Write) -> Result<()> {
    let mut r = TableReader::new(data, &ReadOptions::default())?;
    let cols = Columns::locate(&r)?;
    let mut rows: Vec<Row> = Vec::new();
    let mut samples: Vec<Sample> = Vec::new();
    let mut resting = true;
    while r.read()? {
        let row = cols.read(&r)?;
        if resting {
            // As in `stream`: the rest ends with the first row at or past --init-rest.
            resting = !rows
                .first()
                .is_some_and(|f: &Row| row[0] - f[0] >= args.init_rest);
            rows.push(row);
        }
        samples.push(sample(&row));
    }
    let rest = initial_rest(args, &rows)?;
    let out = smooth(tracker(args, &rest)?, &samples, args.sd);
    let mut r = TableReader::new(data, &ReadOptions::default())?;
    let mut layout = Layout::new(args, r.headers());
    let mut w = TableWriter::new(output, args.precision);
    w.header(&layout.header)?;
    for s in &out {
        if !r.read()? {
            break;
        }
        layout.set(&s.x.nav, s.sd);
        layout.write(&mut w, r.record())?;
    }
    w.flush()
}

fn check(args: &Args) -> Result<()> {
    let positive = [
        (args.zupt_sd, "--zupt-sd"),
        (args.level_sd, "--level-sd"),
        (args.accel_bias_sd, "--accel-bias-sd"),
        (args.g, "--g"),
    ];
    for (v, what) in positive {
        if !(v.is_finite() && v > 0.0) {
            return Err(Error::usage(format!("{what} must be positive, not {v}")));
        }
    }
    for (v, what) in [
        (args.accel_bias_rw, "--accel-bias-rw"),
        (args.gyro_bias_rw, "--gyro-bias-rw"),
        (args.init_rest, "--init-rest"),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(Error::usage(format!(
                "{what} must be zero or positive, not {v}"
            )));
        }
    }
    if args.zupt && (args.planar || args.method != Method::Quadratic) {
        return Err(Error::usage(
            "--zupt runs the third-order scheme in 3-D: it takes neither --2d nor --method",
        ));
    }
    Ok(())
}
