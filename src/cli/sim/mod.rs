//! `imu-sim`: reference motions read by a modelled sensor, with exact ground truth.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use clap::{Parser, Subcommand, ValueEnum};

use super::{Tool, progress};
use crate::capture::arduino;
use crate::error::{Error, Result};
use crate::schema;
use crate::sensor::{AccelRange, GyroRange};
use crate::sim::array::ArraySimulator;
use crate::sim::inject::{FreeFall, Injection, NoiseBand, Vibration};
use crate::sim::motions::Motion;
use crate::sim::sensor::{Preset, SensorParams};
use crate::sim::{Simulator, truth};
use crate::table::TableWriter;

mod motion;

pub use motion::{MotionArgs, build_motion};
use motion::{non_negative, positive};

const NAME: &str = "imu-sim";

const EXAMPLES: &str = "\
Examples:
  # The thesis's square, with its truth and the sensor parameters used:
  imu-sim square --truth square-truth.csv --params sensor.json > square.csv

  # What the thesis's Arduino logger would have written for the turntable:
  imu-sim circle --sensor mpu9250 --format arduino7 --jitter 0.5 > CIRCLE.TXT

  # 20 static orientations for calibration, then 24 h static for Allan deviation:
  imu-sim multipos --positions 20 --hold 2 --sensor mpu9250 > multipos.csv
  imu-sim static --duration 86400 --seed 7 > static.csv

  # A foot-mounted walk of 50 steps, ideal sensor, at 400 Hz:
  imu-sim walk --steps 50 --sensor ideal --rate 400 > walk.csv";

/// Output formats of `imu-sim`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SimFormat {
    /// The canonical table `t,ax,ay,az,gx,gy,gz` (s, m/s², rad/s).
    Si,
    /// The thesis's Arduino log: `ax ay az gx gy gz dt` in counts and ms.
    Arduino7,
}

/// What `imu-sim` simulates: one sensor on a motion, or an array of them.
#[derive(Debug, Clone, Subcommand)]
pub enum SimCommand {
    /// One sensor on a motion.
    #[command(flatten)]
    Single(MotionArgs),
    // The help text is also this variant's rustdoc, which reads <k> as a tag.
    #[allow(rustdoc::invalid_html_tags)]
    /// An IMU array on a rigid body: every sensor of --geometry on the motion that
    /// follows, each with its own error draw; one wide table ax.0…gz.(N−1) (DESIGN's
    /// <col>.<k>), the truth for the body origin. Sampled at the nominal rate (no jitter).
    Array {
        /// The array.
        #[command(flatten)]
        geometry: super::GeometryArgs,
        /// Share one bias among all sensors (the preset's offsets and Gauss–Markov bias, in
        /// the body frame); each sensor keeps its white noise and bias random walk.
        /// Default: each sensor draws its own offsets (the preset's per axis times a
        /// standard normal) and biases.
        #[arg(long)]
        common_bias: bool,
        /// The motion of the body.
        #[command(subcommand)]
        motion: MotionArgs,
    },
}

impl SimCommand {
    /// The motion, of the single sensor or of the array's body.
    pub fn motion(&self) -> &MotionArgs {
        match self {
            SimCommand::Single(m) | SimCommand::Array { motion: m, .. } => m,
        }
    }
}

/// Simulate what an IMU logs on a reference motion, with the exact truth behind it.
///
/// The truth comes from analytic derivatives of each motion: specific force
/// f_b = Rᵀ(a_n − g_n) with g_n = (0, 0, −g), navigation frame z up, and the body rate.
/// The sensor outputs V = S⁻¹A + O + b(t) + w per triad (thesis eq. 3.3 inverted), with
/// white noise of the given density (σ per sample = density·√rate, the Kalibr
/// convention), a Gauss–Markov bias and a bias random walk, saturation at full scale
/// and quantisation to the LSB of the range. `--params` writes every parameter used
/// (`imukit.sensor.v1`, units inside); `--sensor FILE.json` reads such a file back.
///
/// Defaults: sensor `mpu9250-calibrated`, 200 Hz, seed 1, ranges ±2 g and ±250 °/s
/// (±16 g and ±2000 °/s for `walk`, whose foot sees several g).
#[derive(Debug, Clone, Parser)]
#[command(name = NAME, version, after_help = EXAMPLES)]
pub struct Args {
    /// The motion.
    #[command(subcommand)]
    pub motion: SimCommand,
    /// Sample rate, Hz.
    #[arg(long, global = true, default_value_t = 200.0, value_parser = crate::cli::parse::above_zero)]
    pub rate: f64,
    /// Seed of every random choice (noise, clock jitter, orientations).
    #[arg(long, global = true, default_value_t = 1)]
    pub seed: u64,
    /// The sensor: ideal, mpu9250, mpu9250-calibrated, or an imukit.sensor.v1 JSON file.
    #[arg(
        long,
        global = true,
        default_value = "mpu9250-calibrated",
        value_name = "PRESET|FILE"
    )]
    pub sensor: String,
    /// Output format.
    #[arg(long, global = true, value_enum, default_value_t = SimFormat::Si)]
    pub format: SimFormat,
    /// Write the truth here: t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,still and the true ax…gz.
    #[arg(long, global = true, value_name = "FILE")]
    pub truth: Option<PathBuf>,
    /// Write the sensor parameters used here (JSON, imukit.sensor.v1).
    #[arg(long, global = true, value_name = "FILE")]
    pub params: Option<PathBuf>,
    /// Accelerometer range of the presets and of `--format arduino7`: 2g, 4g, 8g, 16g.
    #[arg(long, global = true, value_parser = clap::value_parser!(AccelRange))]
    pub accel_range: Option<AccelRange>,
    /// Gyroscope range in °/s: 250, 500, 1000, 2000.
    #[arg(long, global = true, value_parser = clap::value_parser!(GyroRange))]
    pub gyro_range: Option<GyroRange>,
    /// Gravity, m/s².
    #[arg(long, global = true, default_value_t = schema::STANDARD_GRAVITY, value_parser = crate::cli::parse::above_zero)]
    pub g: f64,
    /// Standard deviation of the sample interval, ms (a polled logger loop; 0: none).
    #[arg(long, global = true, value_name = "MS", value_parser = crate::cli::parse::seconds_or_zero)]
    pub jitter: Option<f64>,
    /// Write floats with this many decimals.
    #[arg(long, global = true, value_name = "N", value_parser = crate::cli::parse::precision)]
    pub precision: Option<usize>,
    /// Write to this file instead of standard output.
    #[arg(short, long, global = true, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Travel the motion's path at this many times its speed (0.5: half as fast, twice
    /// as long; velocities and rates scale by it, accelerations by its square).
    #[arg(long, global = true, default_value_t = 1.0, value_parser = crate::cli::parse::above_zero)]
    pub speed: f64,
    /// Taps to add: a count N (at random times, 1 s from either end, 0.3 s apart) or a
    /// list of times T1,T2,… (s; a list has a comma or a decimal point). Each is a
    /// one-sample impulse of --tap-amplitude in a random direction.
    #[arg(long, global = true, value_name = "N|T1,T2,…")]
    pub taps: Option<String>,
    /// Size of each tap's impulse, m/s².
    #[arg(long, global = true, default_value_t = 29.42, value_name = "M/S²", value_parser = crate::cli::parse::above_zero)]
    pub tap_amplitude: f64,
    /// A phone-like vibration: fundamental FREQ (Hz) of AMP (m/s²; harmonics 2 and 3 at
    /// 1/3 and 1/5, 30 % amplitude modulation at 0.5 Hz, 0.02 rad/s per m/s² on the
    /// gyroscope), from START to END (s; default: the whole record). Repeatable.
    #[arg(long, global = true, value_name = "FREQ,AMP[,START,END]")]
    pub vibration: Vec<String>,
    /// Coloured noise: Gaussian, flat from LO to HI Hz, of RMS m/s² along the vibration's
    /// direction (0.02 rad/s per m/s² on the gyroscope), from START to END (s; default:
    /// the whole record). Repeatable.
    #[arg(long, global = true, value_name = "LO,HI,RMS[,START,END]")]
    pub vibration_band: Vec<String>,
    /// A free fall from T for DURATION (s): the specific force removed, the sensor's
    /// own errors kept. Repeatable.
    #[arg(long, global = true, value_name = "T,DURATION")]
    pub free_fall: Vec<String>,
    /// Write the injected events here: kind,start,end,amplitude,frequency (CSV; s,
    /// m/s², Hz) — the truth `imu-eval --events` scores a detection against.
    #[arg(long, global = true, value_name = "FILE")]
    pub truth_events: Option<PathBuf>,
}

/// The START,END that may follow `n` numbers of an option: the whole record without
/// them; `None` for any other count.
fn window(v: &[f64], n: usize, duration: f64) -> Option<(f64, f64)> {
    match v.len().checked_sub(n) {
        Some(0) => Some((0.0, duration)),
        Some(2) => Some((v[n], v[n + 1])),
        _ => None,
    }
}

/// The events to inject, from `--taps`, `--vibration` and `--free-fall`.
fn injection(args: &Args, duration: f64) -> Result<Injection> {
    let mut rng = crate::sim::rng(args.seed, crate::sim::STREAM_EVENTS);
    let mut inj = Injection::default();
    if let Some(spec) = &args.taps {
        inj.taps = if spec.contains(',') || spec.contains('.') {
            let times = super::parse::numbers(spec, "--taps", "a count or a list of times")?;
            if times.iter().any(|t| !(0.0..=duration).contains(t)) {
                return Err(Error::usage(format!(
                    "--taps: every time must lie within the record (0–{duration} s)"
                )));
            }
            Injection::taps_at(&times, args.tap_amplitude, &mut rng)
        } else {
            let n: usize = spec.parse().map_err(|_| {
                Error::usage(format!(
                    "--taps takes a count or a list of times, not {spec:?}"
                ))
            })?;
            let taps = Injection::random_taps(n, duration, args.tap_amplitude, &mut rng);
            if taps.len() < n {
                super::warn(
                    NAME,
                    &format!(
                        "--taps {n}: only {} fit 0.3 s apart and 1 s from the ends of this {duration} s record",
                        taps.len()
                    ),
                );
            }
            taps
        };
    }
    for spec in &args.vibration {
        let v = super::parse::numbers(spec, "--vibration", "FREQ,AMP[,START,END]")?;
        let (start, end) = window(&v, 2, duration)
            .ok_or_else(|| Error::usage("--vibration takes FREQ,AMP or FREQ,AMP,START,END"))?;
        if !(v[0] > 0.0 && v[1] > 0.0 && end > start) {
            return Err(Error::usage(
                "--vibration: FREQ and AMP must be positive and END after START",
            ));
        }
        if v[0] >= 0.5 * args.rate {
            return Err(Error::usage(format!(
                "--vibration: {} Hz is above the Nyquist frequency of --rate {} Hz",
                v[0], args.rate
            )));
        }
        inj.vibrations.push(Vibration {
            freq: v[0],
            amp: v[1],
            start,
            end,
        });
    }
    for spec in &args.vibration_band {
        let v = super::parse::numbers(spec, "--vibration-band", "LO,HI,RMS[,START,END]")?;
        let (start, end) = window(&v, 3, duration).ok_or_else(|| {
            Error::usage("--vibration-band takes LO,HI,RMS or LO,HI,RMS,START,END")
        })?;
        if !(v[0] > 0.0 && v[1] > v[0] && v[2] > 0.0 && end > start) {
            return Err(Error::usage(
                "--vibration-band: LO positive, HI above LO, RMS positive, END after START",
            ));
        }
        if v[1] >= 0.5 * args.rate {
            return Err(Error::usage(format!(
                "--vibration-band: {} Hz is above the Nyquist frequency of --rate {} Hz",
                v[1], args.rate
            )));
        }
        inj.bands
            .push(NoiseBand::new(v[0], v[1], v[2], start, end, &mut rng));
    }
    for spec in &args.free_fall {
        let v = super::parse::numbers(spec, "--free-fall", "T,DURATION")?;
        if v.len() != 2 || v[1] <= 0.0 || v[0] < 0.0 {
            return Err(Error::usage(
                "--free-fall takes T,DURATION (s, DURATION positive)",
            ));
        }
        inj.falls.push(FreeFall {
            start: v[0],
            duration: v[1],
        });
    }
    Ok(inj)
}

/// Writes the event truth to `path` (CSV).
fn write_truth_events(path: &Path, inj: &Injection) -> Result<()> {
    let mut w = TableWriter::new(create(path)?, None);
    w.header(&["kind", "start", "end", "amplitude", "frequency"])?;
    for e in inj.truth() {
        w.text(e.kind.as_bytes());
        for v in [e.start, e.end, e.amplitude, e.frequency] {
            w.f64(v);
        }
        w.end_row()?;
    }
    w.into_inner()?.commit()
}

impl Tool for Args {
    const NAME: &'static str = NAME;

    fn input_path(&self) -> Option<&Path> {
        None
    }

    fn output_path(&self) -> Option<&Path> {
        self.output.as_deref()
    }

    fn run(&self, _input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
        run(self, output)
    }
}

/// The ranges: given, or the motion's defaults.
fn ranges(args: &Args) -> (AccelRange, GyroRange) {
    let walk = matches!(args.motion.motion(), MotionArgs::Walk { .. });
    (
        args.accel_range.unwrap_or(if walk {
            AccelRange::G16
        } else {
            AccelRange::G2
        }),
        args.gyro_range.unwrap_or(if walk {
            GyroRange::Dps2000
        } else {
            GyroRange::Dps250
        }),
    )
}

/// The sensor parameters from `--sensor`, `--g`, the ranges and `--jitter`.
pub fn sensor_params(args: &Args) -> Result<SensorParams> {
    let (ar, gr) = ranges(args);
    let mut p = match Preset::from_str(&args.sensor, true) {
        Ok(preset) => SensorParams::preset(preset, ar, gr, args.g),
        Err(_) => {
            let path = Path::new(&args.sensor);
            if !path.exists() {
                return Err(Error::usage(format!(
                    "--sensor {:?} is neither a preset (ideal, mpu9250, mpu9250-calibrated) nor a file",
                    args.sensor
                )));
            }
            let text = super::read_text(path)?;
            SensorParams::from_json(&text, &args.sensor)?
        }
    };
    if let Some(j) = args.jitter {
        p.jitter = non_negative(j, "--jitter")? * 1e-3;
    }
    Ok(p)
}

/// One truth row: time, state, the true specific force `f` and rate (body frame).
fn write_truth(
    w: &mut TableWriter<impl Write>,
    t: f64,
    k: &crate::sim::kinematics::Kinematics,
    f: &nalgebra::Vector3<f64>,
) -> Result<()> {
    let row = truth::row(t, k, f);
    for (i, v) in row.iter().enumerate() {
        if i == truth::STILL {
            w.int(*v as i64);
        } else {
            w.f64(*v);
        }
    }
    w.end_row()
}

fn create(path: &Path) -> Result<crate::cli::output::SafeFile> {
    crate::cli::output::SafeFile::create(path)
}

/// Runs `imu-sim`, writing the sensor output to `output` and the side files it was asked for.
pub fn run(args: &Args, output: &mut dyn Write) -> Result<()> {
    positive(args.rate, "--rate")?;
    positive(args.g, "--g")?;
    let params = sensor_params(args)?;
    let motion = build_motion(args.motion.motion(), args.seed)?;
    let motion: Box<dyn Motion> = if args.speed == 1.0 {
        motion
    } else {
        Box::new(crate::sim::motions::AtSpeed {
            inner: motion,
            speed: args.speed,
        })
    };
    let (ar, gr) = ranges(args);
    if let Some(path) = &args.params {
        let doc = truth::ParamsFile {
            params: params.clone(),
            simulation: truth::Simulation {
                motion: format!("{:?}", args.motion),
                rate_hz: args.rate,
                seed: args.seed,
                duration_s: motion.duration(),
                accel_range: ar.to_string(),
                gyro_range: gr.to_string(),
            },
        };
        let mut f = create(path)?;
        crate::document::write_sorted(&doc, &mut f)?;
        f.commit()?;
    }
    let mut truth = match &args.truth {
        Some(p) => {
            let mut w = TableWriter::new(create(p)?, args.precision);
            w.header(&truth::COLUMNS)?;
            Some(w)
        }
        None => None,
    };
    if let SimCommand::Array {
        geometry,
        common_bias,
        ..
    } = &args.motion
    {
        let (geometry, _) = geometry.require()?;
        if args.taps.is_some()
            || !args.vibration.is_empty()
            || !args.vibration_band.is_empty()
            || !args.free_fall.is_empty()
        {
            return Err(Error::usage(
                "imu-sim array does not inject events (--taps, --vibration, --vibration-band, --free-fall)",
            ));
        }
        if args.format != SimFormat::Si {
            return Err(Error::usage("imu-sim array writes only --format si"));
        }
        let sim = ArraySimulator::new(
            motion,
            geometry,
            &params,
            args.rate,
            args.seed,
            *common_bias,
        );
        return write_array(args, sim, truth, output);
    }
    let inj = injection(args, motion.duration())?;
    if let Some(p) = &args.truth_events {
        write_truth_events(p, &inj)?;
    }
    let vibration_axis = crate::sim::random_unit(&mut crate::sim::rng(
        args.seed,
        crate::sim::STREAM_EVENTS + 1,
    ));
    let total = (motion.duration() * args.rate) as u64 + 1;
    let bar = progress::bar(total, NAME);
    let mut out = TableWriter::new(output, args.precision);
    let (a_lsb, g_lsb) = (ar.si_per_count(params.g), gr.si_per_count());
    match args.format {
        SimFormat::Si => {
            let mut names = vec![schema::T];
            names.extend(schema::IMU6);
            out.header(&names)?;
        }
        SimFormat::Arduino7 => {}
    }
    let mut line = Vec::with_capacity(64);
    let mut prev_t = f64::NEG_INFINITY;
    for (i, mut s) in Simulator::new(motion, params, args.rate, args.seed).enumerate() {
        if !inj.is_empty() {
            inj.apply(s.t, prev_t, &s.f, &vibration_axis, &mut s.reading.si);
        }
        prev_t = s.t;
        match args.format {
            SimFormat::Si => {
                out.f64(s.t);
                for v in s.reading.si {
                    out.f64(v);
                }
                out.end_row()?;
            }
            SimFormat::Arduino7 => {
                let counts = arduino::counts(&s.reading.si, a_lsb, g_lsb);
                line.clear();
                arduino::format_line(&mut line, &counts, s.dt_ms);
                out.get_mut()?
                    .write_all(&line)
                    .map_err(|e| Error::io("writing output", e))?;
            }
        }
        if let Some(w) = truth.as_mut() {
            write_truth(w, s.t, &s.truth, &s.f)?;
        }
        if i % 65_536 == 0 {
            bar.set_position(i as u64);
        }
    }
    bar.finish_and_clear();
    if let Some(w) = truth {
        w.into_inner()?.commit()?;
    }
    Ok(())
}

/// Writes an array simulation: t, then ax.k … gz.k for every sensor k.
fn write_array(
    args: &Args,
    sim: ArraySimulator<Box<dyn Motion>>,
    mut truth: Option<TableWriter<crate::cli::output::SafeFile>>,
    output: &mut dyn Write,
) -> Result<()> {
    let n = sim.len();
    let mut names = vec![schema::T.to_string()];
    for k in 0..n {
        names.extend(schema::IMU6.iter().map(|c| schema::indexed(c, k)));
    }
    let mut out = TableWriter::new(output, args.precision);
    out.header(&names)?;
    for s in sim {
        out.f64(s.t);
        for r in &s.readings {
            for v in r.si {
                out.f64(v);
            }
        }
        out.end_row()?;
        if let Some(w) = truth.as_mut() {
            write_truth(w, s.t, &s.truth, &s.f)?;
        }
    }
    if let Some(w) = truth {
        w.into_inner()?.commit()?;
    }
    Ok(())
}
