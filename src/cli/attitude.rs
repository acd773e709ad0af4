//! `imu-attitude`: orientation from gyroscope, accelerometer and magnetometer, the
//! rows passed through with `qw,qx,qy,qz` added.

use std::io::{Read, Write};

use clap::Parser;
use nalgebra::{UnitQuaternion, Vector3};

use super::IoArgs;
use crate::attitude::vqf::{Vqf, VqfParams};
use crate::attitude::{AttitudeFilter, FilterKind, madgwick, mahony};
use crate::error::{Error, Result};
use crate::schema;
use crate::table::imu::ImuColumns;
use crate::table::layout::Layout;
use crate::table::{ReadOptions, TableReader, TableWriter};

const NAME: &str = "imu-attitude";

const EXAMPLES: &str = "\
Examples:
  # 6D attitude (heading arbitrary) of a recording, VQF:
  imu-attitude run.csv > att.csv

  # 9D with the magnetometer (x east, y north, z up), and the gyro bias estimate:
  imu-attitude --mag --bias run.csv > att.csv

  # After the fact: forward and backward over the whole record:
  imu-attitude --offline --mag run.csv > att.csv

  # The classic baselines with their gains:
  imu-attitude --filter madgwick --beta 0.033 run.csv
  imu-attitude --filter mahony --kp 1 --ki 0.3 run.csv";

/// Rows read before the first estimate, to find the sample interval.
const HEAD_ROWS: usize = 256;

/// Estimate orientation from gyroscope, accelerometer and (with `--mag`) magnetometer.
///
/// Conventions: `qw,qx,qy,qz` is a unit quaternion (Hamilton, w first) rotating
/// sensor-frame vectors into the navigation frame, z up; with `--mag` x points east and
/// y north (ENU, heading from the magnetic field); without it (6D) the heading starts
/// at 0 (or `--init-rpy`'s yaw) and drifts with the gyro about the vertical.
///
/// `--filter vqf` (default; Laidig & Seel, Information Fusion 91, 2023): the gyro
/// integrated in an almost-inertial frame, the accelerometer low-passed there
/// (`--tau-acc`) and the inclination corrected toward it each sample; the gyro bias
/// estimated by a Kalman filter at rest (rest detected from the gyro and accelerometer)
/// and in motion (from the inclination corrections); with `--mag` the heading
/// corrected with time constant `--tau-mag`, a field whose norm or dip departs from the
/// accepted one rejected, and a new field held while turning accepted. `--offline`: the
/// filter forward and backward over the whole record, the biases fused by their
/// covariances, the accelerometer filtered with zero phase (the record is held in
/// memory). `--filter madgwick` (Madgwick 2010; gain `--beta`, rad/s, default 0.033 in
/// 6D and 0.041 in 9D, the `ahrs` package's) and `--filter mahony` (Mahony, Hamel &
/// Pflimlin 2008; `--kp` 1/s, `--ki` 1/s², default 1 and 0.3) start from the first
/// sample's gravity, as `ahrs` does.
///
/// The sample interval of the filters' coefficients is the median interval of the
/// first rows (or 1/`--rate`); the gyro is integrated over each row's own interval.
///
/// Output: every input column, then qw,qx,qy,qz (replacing columns of those names)
/// and, with `--bias`, the gyro bias estimate bgx,bgy,bgz in rad/s (VQF and Mahony).
/// Streams, except with `--offline`.
#[derive(Debug, Clone, Parser)]
#[command(name = NAME, version, after_help = EXAMPLES)]
pub struct Args {
    /// Input and output files.
    #[command(flatten)]
    pub io: IoArgs,
    /// The filter.
    #[arg(long, value_enum, default_value_t = FilterKind::Vqf)]
    pub filter: FilterKind,
    /// Use the magnetometer (mx,my,mz, any unit): 9D, heading from the field.
    #[arg(long)]
    pub mag: bool,
    /// Non-causal VQF over the whole record (VQF only).
    #[arg(long)]
    pub offline: bool,
    /// Add the gyro bias estimate bgx,bgy,bgz, rad/s.
    #[arg(long)]
    pub bias: bool,
    /// Initial roll,pitch,yaw in degrees (default: levelled on the first sample, yaw 0).
    #[arg(long, value_name = "R,P,Y", allow_hyphen_values = true)]
    pub init_rpy: Option<String>,
    /// VQF: what a gyro sample is: `mean` over the interval it ends (real sensors,
    /// after their digital low-pass; the paper's) or `instant` (simulators such as
    /// imu-sim: integrated by the trapezoid with the coning term).
    #[arg(long, value_enum, default_value_t = Rates::Mean)]
    pub rates: Rates,
    /// The sample rate of the filters' coefficients, Hz (default: from the time stamps).
    #[arg(long, value_name = "HZ", value_parser = crate::cli::parse::above_zero)]
    pub rate: Option<f64>,
    /// VQF: time constant of the accelerometer low-pass, s.
    #[arg(long, value_name = "SECONDS", default_value_t = 3.0, value_parser = crate::cli::parse::seconds)]
    pub tau_acc: f64,
    /// VQF: time constant of the magnetometer heading correction, s.
    #[arg(long, value_name = "SECONDS", default_value_t = 9.0, value_parser = crate::cli::parse::seconds)]
    pub tau_mag: f64,
    /// Madgwick: gain β, rad/s (default 0.033 in 6D, 0.041 in 9D).
    #[arg(long, value_name = "RAD_PER_S", value_parser = crate::cli::parse::at_least_zero)]
    pub beta: Option<f64>,
    /// Mahony: proportional gain, 1/s.
    #[arg(long, value_name = "PER_S", default_value_t = mahony::KP, value_parser = crate::cli::parse::at_least_zero)]
    pub kp: f64,
    /// Mahony: integral gain, 1/s².
    #[arg(long, value_name = "PER_S2", default_value_t = mahony::KI, value_parser = crate::cli::parse::at_least_zero)]
    pub ki: f64,
    /// Write floats with this many decimals.
    #[arg(long, value_name = "N", value_parser = crate::cli::parse::precision)]
    pub precision: Option<usize>,
}

crate::cli::io_tool!(Args, NAME);

/// What a gyro sample stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Rates {
    /// The mean rate over the interval the sample ends.
    Mean,
    /// The rate at the sample's instant.
    Instant,
}

/// One input row as the filters take it.
struct Row {
    record: csv::ByteRecord,
    t: f64,
    gyr: Vector3<f64>,
    acc: Vector3<f64>,
    mag: Option<Vector3<f64>>,
}

/// Where the inputs are.
struct Columns {
    imu: ImuColumns,
    mag: Option<[usize; 3]>,
}

impl Columns {
    fn locate(r: &TableReader, mag: bool) -> Result<Columns> {
        Ok(Columns {
            imu: ImuColumns::locate(r)?,
            mag: if mag {
                let idx = r.require(&schema::MAG)?;
                Some([idx[0], idx[1], idx[2]])
            } else {
                None
            },
        })
    }

    fn row(&self, r: &TableReader) -> Result<Row> {
        let s = self.imu.sample(r)?;
        let mag = match self.mag {
            Some(m) => Some(Vector3::new(r.f64(m[0])?, r.f64(m[1])?, r.f64(m[2])?)),
            None => None,
        };
        Ok(Row {
            record: r.record().clone(),
            t: s.t,
            gyr: s.w,
            acc: s.f,
            mag,
        })
    }
}

/// Runs `imu-attitude`.
pub fn run(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    if args.offline && args.filter != FilterKind::Vqf {
        return Err(Error::usage(
            "--offline is VQF's: drop --filter or --offline",
        ));
    }
    if args.bias && args.filter == FilterKind::Madgwick {
        return Err(Error::usage(
            "--bias: Madgwick's filter has no bias estimate (VQF and Mahony do)",
        ));
    }
    let q0 = args
        .init_rpy
        .as_deref()
        .map(|t| super::parse::vec3(t, "--init-rpy", "roll,pitch,yaw in degrees"))
        .transpose()?
        .map(|v| {
            UnitQuaternion::from_euler_angles(
                v[0].to_radians(),
                v[1].to_radians(),
                v[2].to_radians(),
            )
        });
    let mut r = TableReader::new(input, &ReadOptions::default())?;
    let cols = Columns::locate(&r, args.mag)?;
    let mut outputs: Vec<&str> = schema::QUAT.to_vec();
    if args.bias {
        outputs.extend(["bgx", "bgy", "bgz"]);
    }
    let layout = Layout::new(r.headers(), &outputs, &[]);
    let mut w = TableWriter::new(output, args.precision);
    w.header(layout.header())?;
    // The first rows give the interval, or all of them offline.
    let mut head = Vec::new();
    while (args.offline || head.len() < HEAD_ROWS) && r.read()? {
        head.push(cols.row(&r)?);
    }
    if head.is_empty() {
        return Err(Error::input("no data rows"));
    }
    let ts = match args.rate {
        Some(hz) => 1.0 / hz,
        None => interval(&head)?,
    };
    let params = VqfParams {
        tau_acc: args.tau_acc,
        tau_mag: args.tau_mag,
        instant_rates: args.rates == Rates::Instant,
        ..VqfParams::default()
    };
    if args.offline {
        return write_offline(args, &layout, &mut w, &head, ts, params, q0);
    }
    let start = q0.unwrap_or_else(|| crate::attitude::from_gravity(&head[0].acc));
    let mut filter = match args.filter {
        FilterKind::Vqf => {
            AttitudeFilter::Vqf(Box::new(Vqf::new(ts, params, q0.unwrap_or_default())))
        }
        FilterKind::Madgwick => {
            let beta = args.beta.unwrap_or(if args.mag {
                madgwick::BETA_9D
            } else {
                madgwick::BETA_6D
            });
            AttitudeFilter::Madgwick(madgwick::Madgwick::new(beta, start))
        }
        FilterKind::Mahony => AttitudeFilter::Mahony(mahony::Mahony::new(args.kp, args.ki, start)),
    };
    let mut last_t: Option<f64> = None;
    let mut values = Vec::with_capacity(outputs.len());
    let mut step = |row: &Row, w: &mut TableWriter<_>| -> Result<()> {
        // The classic filters start at the first sample's attitude, as `ahrs` does.
        let first = last_t.is_none();
        let dt = last_t.map_or(ts, |l| row.t - l);
        last_t = Some(row.t);
        if !(first && args.filter != FilterKind::Vqf) {
            filter.update(dt, &row.gyr, &row.acc, row.mag.as_ref());
        }
        values.clear();
        let q = filter.attitude();
        values.extend([q.w, q.i, q.j, q.k]);
        if args.bias {
            values.extend(filter.bias().unwrap_or_default().iter());
        }
        layout.write(w, &row.record, &values)
    };
    for row in &head {
        step(row, &mut w)?;
    }
    while r.read()? {
        let row = cols.row(&r)?;
        step(&row, &mut w)?;
    }
    Ok(())
}

/// The median interval of the rows, s.
fn interval(rows: &[Row]) -> Result<f64> {
    let mut dts: Vec<f64> = rows.windows(2).map(|p| p[1].t - p[0].t).collect();
    if dts.is_empty() {
        return Err(Error::input(
            "one row: the sample interval is unknown (give --rate)",
        ));
    }
    dts.sort_unstable_by(f64::total_cmp);
    Ok(dts[dts.len() / 2])
}

fn write_offline<W: Write>(
    args: &Args,
    layout: &Layout,
    w: &mut TableWriter<W>,
    rows: &[Row],
    ts: f64,
    params: VqfParams,
    q0: Option<UnitQuaternion<f64>>,
) -> Result<()> {
    let gyr: Vec<Vector3<f64>> = rows.iter().map(|r| r.gyr).collect();
    let acc: Vec<Vector3<f64>> = rows.iter().map(|r| r.acc).collect();
    let mag: Option<Vec<Vector3<f64>>> = rows.iter().map(|r| r.mag).collect();
    let est = crate::attitude::offline::offline(ts, params, &gyr, &acc, mag.as_deref());
    // 6D: the heading turned so that the first sample's is the one asked for (0 by default).
    let turn = if args.mag {
        UnitQuaternion::identity()
    } else {
        let yaw = |q: &UnitQuaternion<f64>| q.euler_angles().2;
        let want = q0.map_or(0.0, |q| yaw(&q));
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), want - yaw(&est.q[0]))
    };
    let mut values = Vec::with_capacity(7);
    for (i, row) in rows.iter().enumerate() {
        let q = turn * est.q[i];
        values.clear();
        values.extend([q.w, q.i, q.j, q.k]);
        if args.bias {
            values.extend(est.bias[i].iter());
        }
        layout.write(w, &row.record, &values)?;
    }
    Ok(())
}
