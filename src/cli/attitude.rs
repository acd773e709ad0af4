//! `imu-attitude`: orientation from gyroscope, accelerometer and magnetometer, the
//! rows passed through with `qw,qx,qy,qz` added.

use std::io::{Read, Write};

use clap::Parser;
use nalgebra::{UnitQuaternion, Vector3};

use super::IoArgs;
use super::rest::Head;
use crate::attitude::uncertainty::AttitudeSd;
use crate::attitude::vqf::{Vqf, VqfParams};
use crate::attitude::{AttitudeFilter, FilterKind, madgwick, mahony};
use crate::error::{Error, Result};
use crate::nav::finder::{Found, RestWarning};
use crate::nav::rest::Rest;
use crate::schema;
use crate::sensor::Sample;
use crate::table::imu::ImuColumns;
use crate::table::layout::{Layout, Row};
use crate::table::records::Records;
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
/// and in motion (from the inclination corrections, unclipped: a departure from the
/// paper, whose clip biases the estimate on strides; and, once the bias is known to
/// 0.15 °/s, toward the accelerometer low-passed over `--tau-bias`, twice --tau-acc:
/// another, since a sustained acceleration, a figure-eight's, left in the shorter
/// low-pass turns into a bias), and seeded with the initial rest's mean rate when that
/// rest is too short for VQF's own rest estimate to settle;
/// with `--mag` the heading corrected with time constant `--tau-mag`, a field whose
/// norm or dip departs from the accepted one rejected, and a new field held while
/// turning accepted. `--offline`: the filter forward and backward over the whole
/// record, the biases fused by their covariances, the accelerometer filtered with zero
/// phase (the record is held in memory). `--filter madgwick` (Madgwick 2010; gain
/// `--beta`, rad/s, default 0.033 in 6D and 0.041 in 9D, the `ahrs` package's) and
/// `--filter mahony` (Mahony, Hamel & Pflimlin 2008; `--kp` 1/s, `--ki` 1/s², default 1
/// and 0.3).
///
/// Every filter starts levelled on the initial rest (the same finder as imu-integrate's,
/// said on stderr; on the first sample when the record starts moving), yaw 0, or at
/// `--init-rpy`. The sample interval of the filters' coefficients is the mean interval
/// of the rows read to find the rest (or 1/`--rate`); the gyro is integrated over each
/// row's own interval.
///
/// Output: every input column, then qw,qx,qy,qz (replacing columns of those names);
/// with `--bias` the gyro bias estimate bgx,bgy,bgz in rad/s (VQF and Mahony); with
/// `--sd` (causal VQF) tilt_sd, the RMS inclination error, and heading_sd, the heading
/// error's σ, in degrees, from VQF's bias covariance and the data's own spread
/// (attitude::uncertainty). Streams, except with `--offline`.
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
    /// Add the filter's inclination and heading uncertainty tilt_sd,heading_sd, degrees
    /// (VQF, causal).
    #[arg(long)]
    pub sd: bool,
    /// Initial rest, s (default: the longest still stretch starting in the first 10 s,
    /// found in the data; the initial attitude is levelled on it).
    #[arg(long, value_name = "SECONDS", value_parser = crate::cli::parse::seconds)]
    pub init_rest: Option<f64>,
    /// Initial roll,pitch,yaw in degrees (default: levelled on the initial rest, yaw 0).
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
    /// VQF: time constant of the accelerometer low-pass behind the gyro-bias estimate in
    /// motion once the bias is learnt, s (default: 2 × --tau-acc; at most --tau-acc:
    /// the paper's, the same one).
    #[arg(long, value_name = "SECONDS", value_parser = crate::cli::parse::seconds)]
    pub tau_bias: Option<f64>,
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

/// Where the inputs are.
struct Columns {
    imu: ImuColumns,
    mag: Option<[usize; 3]>,
}

impl Columns {
    /// Finds the columns and declares them the only ones read as numbers.
    fn locate(r: &mut TableReader, mag: bool) -> Result<Columns> {
        let cols = Columns {
            imu: ImuColumns::locate(r)?,
            mag: if mag {
                let idx = r.require(&schema::MAG)?;
                Some([idx[0], idx[1], idx[2]])
            } else {
                None
            },
        };
        let mut read = cols.imu.indices().to_vec();
        read.extend(cols.mag.into_iter().flatten());
        r.parse_only(&read);
        Ok(cols)
    }

    fn read(&self, r: &TableReader) -> Result<(Sample, Option<Vector3<f64>>)> {
        let s = self.imu.sample(r)?;
        let mag = match self.mag {
            Some(m) => Some(Vector3::new(r.f64(m[0])?, r.f64(m[1])?, r.f64(m[2])?)),
            None => None,
        };
        Ok((s, mag))
    }
}

/// The checked settings.
struct Plan {
    filter: FilterKind,
    params: VqfParams,
    q0: Option<UnitQuaternion<f64>>,
    init_rest: Option<f64>,
    outputs: Vec<&'static str>,
}

impl TryFrom<&Args> for Plan {
    type Error = Error;

    fn try_from(args: &Args) -> Result<Plan> {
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
        if args.sd && (args.filter != FilterKind::Vqf || args.offline) {
            return Err(Error::usage(
                "--sd: only the causal VQF has an uncertainty (its bias covariance); \
                 drop --filter/--offline or --sd",
            ));
        }
        let mut outputs: Vec<&'static str> = schema::QUAT.to_vec();
        if args.bias {
            outputs.extend(BIAS);
        }
        if args.sd {
            outputs.extend(SD);
        }
        Ok(Plan {
            filter: args.filter,
            params: VqfParams {
                tau_acc: args.tau_acc,
                tau_bias: args.tau_bias.unwrap_or(2.0 * args.tau_acc),
                tau_mag: args.tau_mag,
                instant_rates: args.rates == Rates::Instant,
                ..VqfParams::default()
            },
            q0: args
                .init_rpy
                .as_deref()
                .map(|t| super::parse::rpy(t, "--init-rpy"))
                .transpose()?,
            init_rest: args.init_rest,
            outputs,
        })
    }
}

/// The gyro bias columns, rad/s.
const BIAS: [&str; 3] = ["bgx", "bgy", "bgz"];
/// The uncertainty columns, degrees.
const SD: [&str; 2] = ["tilt_sd", "heading_sd"];

/// Runs `imu-attitude`.
pub fn run(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    let plan = Plan::try_from(args)?;
    let mut r = TableReader::new(input, &ReadOptions::default())?;
    let cols = Columns::locate(&mut r, args.mag)?;
    let layout = Layout::new(r.headers(), &plan.outputs, &[]);
    let mut w = TableWriter::new(output, args.precision);
    w.header(layout.header())?;
    let config = super::rest::config(plan.init_rest, schema::STANDARD_GRAVITY);
    let mut head = super::rest::read_head(&mut r, config, 1, |r| cols.read(r))?;
    say_what_reads_nothing(&head);
    let mut later = Later::default();
    if args.offline {
        while r.read()? {
            let (s, mag) = cols.read(&r)?;
            later.rows.push_row(&r);
            later.mags.push(mag);
            head.samples.push(s);
        }
    }
    let span = head.samples.last().map_or(0.0, |l| l.t - head.samples[0].t);
    let ts = match args.rate {
        Some(hz) => 1.0 / hz,
        None => crate::sensor::rate_over(head.samples.len(), span)
            .map(|hz| 1.0 / hz)
            .ok_or_else(|| {
                Error::input(
                    "the first rows span no time: the sample interval is unknown (give --rate)",
                )
            })?,
    };
    let start = plan
        .q0
        .unwrap_or_else(|| initial_attitude(&head.found, &head.samples, plan.filter));
    if args.offline {
        super::warn_gaps(NAME, &r);
        let all = (&head, &later);
        return write_offline(args, &layout, &mut w, all, ts, plan.params, start);
    }
    let mut filter = match plan.filter {
        FilterKind::Vqf => {
            let mut vqf = Vqf::new(ts, plan.params, start);
            // An initial rest too short for VQF's own rest estimate to settle in still
            // tells the bias: without it the vertical bias stays unobserved until a long
            // rest (in motion VQF sees it only weakly). Longer rests VQF takes itself,
            // causally.
            let settle = vqf.rest_settling_time();
            let short = |r: &&Rest| r.duration() < settle;
            if let Some(rest) = accepted_rest(&head.found).filter(short) {
                let n = rest.samples.max(1) as f64;
                vqf.seed_bias(rest.gyro_bias_at_end(), rest.var_w.map(|v| (v / n).sqrt()));
            }
            AttitudeFilter::Vqf(Box::new(vqf))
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
    let mut sd = match (&filter, args.sd) {
        (AttitudeFilter::Vqf(v), true) => {
            let gyro_sd = match head.found.floor {
                Some(f) => f.sd_g,
                None => {
                    super::note(
                        NAME,
                        "too few rows for a noise floor: heading_sd leaves out the gyro's white noise",
                    );
                    0.0
                }
            };
            Some(AttitudeSd::new(v, ts, gyro_sd))
        }
        _ => None,
    };
    let mut last_t: Option<f64> = None;
    let mut values = Vec::with_capacity(plan.outputs.len());
    let mut step = |s: &Sample,
                    mag: Option<&Vector3<f64>>,
                    row: Row<'_>,
                    w: &mut TableWriter<_>|
     -> Result<()> {
        // The classic filters start at the initial attitude, as `ahrs` does at its first sample.
        let first = last_t.is_none();
        let dt = last_t.map_or(ts, |l| s.t - l);
        last_t = Some(s.t);
        if !(first && plan.filter != FilterKind::Vqf) {
            filter.update(dt, &s.w, &s.f, mag);
        }
        values.clear();
        let q = filter.attitude();
        values.extend([q.w, q.i, q.j, q.k]);
        if args.bias {
            values.extend(filter.bias().unwrap_or_default().iter());
        }
        if let (Some(sd), AttitudeFilter::Vqf(v)) = (sd.as_mut(), &filter) {
            sd.update(v, dt, &s.f, mag);
            values.extend([sd.tilt(v).to_degrees(), sd.heading(args.mag).to_degrees()]);
        }
        layout.write_row(w, row, &values)
    };
    for ((record, mag), s) in head.rows.iter().zip(&head.samples) {
        step(s, mag.as_ref(), Row::Record(record), &mut w)?;
    }
    while r.read()? {
        let (s, mag) = cols.read(&r)?;
        step(&s, mag.as_ref(), r.row(), &mut w)?;
    }
    super::warn_gaps(NAME, &r);
    Ok(())
}

/// Warns when the accelerometer, or the magnetometer given with `--mag`, reads only
/// zeros over the first seconds (empty columns): the filters then skip its correction.
fn say_what_reads_nothing(head: &super::rest::Head<Option<Vector3<f64>>>) {
    if head.samples.iter().all(|s| s.f == Vector3::zeros()) {
        super::warn(
            NAME,
            "the accelerometer reads 0 over the first seconds (empty columns?): \
             the inclination is not corrected while it does, only the gyro turns the attitude",
        );
    }
    let mags = head.rows.iter().filter_map(|(_, m)| m.as_ref());
    if head.rows.iter().any(|(_, m)| m.is_some()) && mags.clone().all(|m| *m == Vector3::zeros()) {
        super::warn(
            NAME,
            "the magnetometer reads 0 over the first seconds (empty columns?): \
             the heading is not corrected while it does",
        );
    }
}

/// The initial rest when the finder accepted one (possibly late or not quite still:
/// still the best levelling there is).
fn accepted_rest(found: &Found) -> Option<&Rest> {
    match (&found.rest, &found.warning) {
        (
            Some(rest),
            None | Some(RestWarning::StartsLate { .. } | RestWarning::NotStill { .. }),
        ) => Some(rest),
        _ => None,
    }
}

/// The attitude levelled on the initial rest, said on stderr; on the first sample when
/// the record starts moving, and then the gyro bias is unknown too, which `filter`
/// learns in motion or not at all.
fn initial_attitude(found: &Found, samples: &[Sample], filter: FilterKind) -> UnitQuaternion<f64> {
    match accepted_rest(found) {
        Some(rest) => {
            super::rest::report(NAME, found);
            rest.level()
        }
        None => {
            let bias = match filter {
                // At the pace bias_sigma_motion sets: about a minute to within a tenth
                // of the error it starts with (Laidig & Seel 2023, 3.3).
                FilterKind::Vqf => "VQF learns it in motion, over minutes",
                FilterKind::Mahony => "Mahony's integral term takes it up in motion",
                FilterKind::Madgwick => "Madgwick does not estimate it",
            };
            super::note(
                NAME,
                &format!(
                    "no initial rest: the first sample's specific force is taken as gravity, \
                     and the gyro bias starts at 0 ({bias})"
                ),
            );
            crate::attitude::from_gravity(&samples[0].f)
        }
    }
}

fn write_offline<W: Write>(
    args: &Args,
    layout: &Layout,
    w: &mut TableWriter<W>,
    (head, later): (&Head<Option<Vector3<f64>>>, &Later),
    ts: f64,
    params: VqfParams,
    start: UnitQuaternion<f64>,
) -> Result<()> {
    let gyr: Vec<Vector3<f64>> = head.samples.iter().map(|s| s.w).collect();
    let acc: Vec<Vector3<f64>> = head.samples.iter().map(|s| s.f).collect();
    let mag: Option<Vec<Vector3<f64>>> = (head.rows.iter().map(|r| r.1))
        .chain(later.mags.iter().copied())
        .collect();
    let est = crate::attitude::offline::offline(ts, params, &gyr, &acc, mag.as_deref());
    // 6D: the heading turned so that the first sample's is the initial one (0 by default).
    let turn = if args.mag {
        UnitQuaternion::identity()
    } else {
        let yaw = |q: &UnitQuaternion<f64>| q.euler_angles().2;
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw(&start) - yaw(&est.q[0]))
    };
    let mut values = Vec::with_capacity(7);
    for i in 0..head.samples.len() {
        let q = turn * est.q[i];
        values.clear();
        values.extend([q.w, q.i, q.j, q.k]);
        if args.bias {
            values.extend(est.bias[i].iter());
        }
        match head.rows.get(i) {
            Some((record, _)) => layout.write(w, record, &values)?,
            None => {
                let k = i - head.rows.len();
                match later.rows.text(k) {
                    Some(text) => layout.write_text(w, text, &values)?,
                    None => layout.write_fields(w, later.rows.fields(k), &values)?,
                }
            }
        }
    }
    Ok(())
}

/// The rows after the head, kept for `--offline` (which needs them all before it
/// writes the first): compactly, their text as it was read, and their magnetometer
/// readings.
#[derive(Default)]
struct Later {
    rows: Records,
    mags: Vec<Option<Vector3<f64>>>,
}
