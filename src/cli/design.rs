//! `imu-design`: how many sensors, which geometry, for a target precision.

use std::io::{Read, Write};

use clap::{Parser, ValueEnum};
use nalgebra::Vector3;

use super::parse::positive;
use super::{GeometryArgs, Tool};
use crate::error::{Error, Result};
use crate::network::budget::{NoiseModel, Term};
use crate::network::design::{Design, McSummary, Quantity, crlb_summary};
use crate::network::montecarlo::{self, Config};
use crate::noise::report::ColumnReport;
use crate::schema;
use crate::sensor::{MPU9250_ACCEL_DENSITY, MPU9250_GYRO_DENSITY};
use crate::table::TableWriter;

const NAME: &str = "imu-design";

const EXAMPLES: &str = "\
Examples:
  # MPU-9250 white noise, 10 s of free inertial navigation, a 1 cm target:
  imu-design --horizon 10 --target-pos 0.01

  # With the residual biases of a calibration, shared by all sensors:
  imu-design --horizon 10 --target-pos 0.05 --ba 0.003 --bg 1e-4 --shared-bias

  # Zero-velocity updates every second bound the horizon; checked by Monte Carlo:
  imu-design --horizon 60 --zupt-every 1 --target-pos 0.002 --mc 200

  # The Cramer-Rao bound of the 32-IMU board spinning at 20 rad/s:
  imu-design --geometry grid4x4x2 --omega 0,0,20 --horizon 10

  # Error against N as a table for imu-svg:
  imu-design --horizon 10 --sweep n > by-n.csv";

/// What a table sweep varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Sweep {
    /// N from 1 to 1000 (log spaced): columns n, total and every term.
    N,
    /// The horizon from 0.1 s to --horizon (log spaced), for N = --n.
    Horizon,
}

/// Size an IMU array for a target precision of free inertial navigation.
///
/// The dead-reckoning budget per error term after T = --horizon s (single axis, small
/// angles, no Schuler): velocity random walk N_a·T^1.5/√3, accelerometer bias b_a·T²/2,
/// angle random walk through tilt g·N_g·T^2.5/√20, gyro bias through tilt g·b_g·T³/6,
/// accelerometer rate random walk K_a·T^2.5/√20, gyro rate random walk through tilt
/// g·K_g·T^3.5/√252 (attitude: N_g√T, b_g·T, K_g·T^1.5/√3). N fused sensors divide
/// the white and random-walk terms by √N; biases only when independent
/// (--shared-bias: they do not average). Prints each term for one sensor and for N,
/// the dominant term, and the smallest N that meets the target — or that none does,
/// and what would (better biases, a shorter horizon, zero-velocity updates every S s:
/// --zupt-every bounds the horizon).
///
/// Noise: --na/--ng/--ka/--kg densities (default: the MPU-9250 datasheet's white noise,
/// 300 µg/√Hz and 0.01 °/s/√Hz, no random walk) or an imu-noise report (--noise: its
/// white densities and rate random walks).
///
/// With --geometry: the Cramér–Rao bound of [ω, ω̇, s] at rate --omega from the Fisher
/// information ΦᵀQ⁻¹Φ of the array (σ per sample = density·√--rate), beside the plain
/// √N averages — the accelerometers add information about ω that grows with
/// (size·|ω|)².
///
/// --mc RUNS simulates N co-located sensors held still with this noise model, fuses
/// them with imu-fuse's estimator and integrates with imu-integrate's strapdown
/// (no aiding), and prints the observed σ beside the predicted one.
#[derive(Debug, Clone, Parser)]
#[command(name = NAME, version, after_help = EXAMPLES, allow_negative_numbers = true)]
pub struct Args {
    /// Horizon of free inertial navigation, s.
    #[arg(long, default_value_t = 10.0, value_name = "SECONDS", value_parser = crate::cli::parse::seconds)]
    pub horizon: f64,
    /// Target σ of the horizontal position error, m.
    #[arg(long, value_name = "M", value_parser = crate::cli::parse::above_zero)]
    pub target_pos: Option<f64>,
    /// Target σ of the tilt error, degrees.
    #[arg(long, value_name = "DEG", value_parser = crate::cli::parse::above_zero)]
    pub target_att: Option<f64>,
    /// Zero-velocity updates every S seconds: the horizon becomes min(T, S).
    #[arg(long, value_name = "S", value_parser = crate::cli::parse::seconds)]
    pub zupt_every: Option<f64>,
    /// Array size to show beside one sensor (default: the smallest meeting the target).
    #[arg(short = 'n', long, value_name = "N", value_parser = crate::cli::parse::count::<1, 100000>)]
    pub n: Option<usize>,
    /// Accelerometer white noise, m/s²/√Hz.
    #[arg(long, value_name = "D", value_parser = crate::cli::parse::at_least_zero)]
    pub na: Option<f64>,
    /// Gyroscope white noise, rad/s/√Hz.
    #[arg(long, value_name = "D", value_parser = crate::cli::parse::at_least_zero)]
    pub ng: Option<f64>,
    /// Accelerometer rate random walk, m/s³/√Hz.
    #[arg(long, value_name = "D", value_parser = crate::cli::parse::at_least_zero)]
    pub ka: Option<f64>,
    /// Gyroscope rate random walk, rad/s²/√Hz.
    #[arg(long, value_name = "D", value_parser = crate::cli::parse::at_least_zero)]
    pub kg: Option<f64>,
    /// Residual accelerometer bias after calibration (σ), m/s².
    #[arg(long, default_value_t = 0.0, value_name = "M/S²", value_parser = crate::cli::parse::at_least_zero)]
    pub ba: f64,
    /// Residual gyroscope bias after calibration (σ), rad/s.
    #[arg(long, default_value_t = 0.0, value_name = "RAD/S", value_parser = crate::cli::parse::at_least_zero)]
    pub bg: f64,
    /// The residual biases are common to all sensors (they do not average).
    #[arg(long)]
    pub shared_bias: bool,
    /// An imu-noise report (imukit.noise.v1): white densities and rate random walks.
    #[arg(long, value_name = "FILE")]
    pub noise: Option<std::path::PathBuf>,
    /// The array.
    #[command(flatten)]
    pub geometry: GeometryArgs,
    /// Angular rate for the bound, rad/s: x,y,z or a magnitude about z.
    #[arg(
        long,
        default_value = "0",
        value_name = "W|X,Y,Z",
        allow_hyphen_values = true
    )]
    pub omega: String,
    /// Sampling rate, Hz (σ per sample for the bound and the Monte Carlo).
    #[arg(long, default_value_t = 200.0, value_parser = crate::cli::parse::above_zero)]
    pub rate: f64,
    /// Monte Carlo runs checking the prediction.
    #[arg(long, value_name = "RUNS", value_parser = crate::cli::parse::count::<1, 1000000>)]
    pub mc: Option<usize>,
    /// Seed of the Monte Carlo.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Write a table (CSV) over N or the horizon instead of the report.
    #[arg(long, value_enum)]
    pub sweep: Option<Sweep>,
    /// Write the report as JSON (imukit.design.v1).
    #[arg(long)]
    pub json: bool,
    /// Gravity, m/s².
    #[arg(long, default_value_t = schema::STANDARD_GRAVITY, value_parser = crate::cli::parse::above_zero)]
    pub g: f64,
}

impl Tool for Args {
    const NAME: &'static str = NAME;

    fn run(&self, _input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
        run(self, output)
    }
}

fn check_density(v: Option<f64>, what: &str) -> Result<Option<f64>> {
    v.map(|x| super::parse::non_negative(x, what)).transpose()
}

/// The noise model from the options and the report.
fn noise_model(args: &Args) -> Result<NoiseModel> {
    let report = args
        .noise
        .as_deref()
        .map(super::read_noise_report)
        .transpose()?;
    let from_report = |prefix: char, f: &dyn Fn(&ColumnReport) -> Option<f64>| {
        report.as_ref()?.triad_mean(prefix, "", f)
    };
    let white = |c: &ColumnReport| c.white_density_psd.filter(|&d| d > 0.0);
    let walk = |c: &ColumnReport| c.allan.rate_random_walk.map(|k| k.value);
    Ok(NoiseModel {
        na: check_density(args.na, "--na")?
            .or_else(|| from_report('a', &white))
            .unwrap_or(MPU9250_ACCEL_DENSITY),
        ng: check_density(args.ng, "--ng")?
            .or_else(|| from_report('g', &white))
            .unwrap_or(MPU9250_GYRO_DENSITY),
        ka: check_density(args.ka, "--ka")?
            .or_else(|| from_report('a', &walk))
            .unwrap_or(0.0),
        kg: check_density(args.kg, "--kg")?
            .or_else(|| from_report('g', &walk))
            .unwrap_or(0.0),
        ba: super::parse::non_negative(args.ba, "--ba")?,
        bg: super::parse::non_negative(args.bg, "--bg")?,
        shared_bias: args.shared_bias,
    })
}

/// The checked question, from the flags alone.
fn design(args: &Args) -> Result<Design> {
    positive(args.horizon, "--horizon")?;
    positive(args.rate, "--rate")?;
    positive(args.g, "--g")?;
    if let Some(s) = args.zupt_every {
        positive(s, "--zupt-every")?;
    }
    if args.n == Some(0) {
        return Err(Error::usage("-n must be at least 1"));
    }
    let model = noise_model(args)?;
    let (quantity, target) = match (args.target_pos, args.target_att) {
        (Some(_), Some(_)) => {
            return Err(Error::usage("give --target-pos or --target-att, not both"));
        }
        (None, Some(deg)) => (
            Quantity::Tilt,
            Some(positive(deg, "--target-att")?.to_radians()),
        ),
        (p, None) => (
            Quantity::Position,
            p.map(|v| positive(v, "--target-pos")).transpose()?,
        ),
    };
    Ok(Design {
        model,
        horizon: args
            .zupt_every
            .map_or(args.horizon, |s| s.min(args.horizon)),
        g: args.g,
        quantity,
        target,
        n: args.n,
    })
}

fn parse_omega(text: &str) -> Result<Vector3<f64>> {
    let takes = "W or x,y,z in rad/s";
    match super::parse::numbers(text, "--omega", takes)?[..] {
        [w] => Ok(Vector3::new(0.0, 0.0, w)),
        [x, y, z] => Ok(Vector3::new(x, y, z)),
        _ => Err(Error::usage(format!("--omega takes {takes}, not {text:?}"))),
    }
}

/// Runs `imu-design`.
pub fn run(args: &Args, output: &mut dyn Write) -> Result<()> {
    let mut design = design(args)?;
    let geometry = args.geometry.load()?;
    if let Some((g, _)) = &geometry
        && design.n.is_none()
        && design.target.is_none()
    {
        // The array given is the N the budget shows.
        design.n = Some(g.len());
    }
    if let Some(kind) = args.sweep {
        return sweep(&design, kind, output);
    }
    let mut report = design.report();
    if let Some((geometry, _)) = geometry {
        let w = parse_omega(&args.omega)?;
        report.crlb = Some(crlb_summary(&geometry, &design.model, w, args.rate));
    }
    if let Some(runs) = args.mc {
        if runs < 2 {
            return Err(Error::usage("--mc needs at least 2 runs"));
        }
        if design.quantity == Quantity::Tilt {
            return Err(Error::usage(
                "--mc checks the position budget (--target-pos)",
            ));
        }
        let cfg = Config {
            model: design.model,
            n: report.n,
            horizon: design.horizon,
            rate: args.rate,
            runs,
            seed: args.seed,
            g: args.g,
        };
        let observed = montecarlo::rms(&montecarlo::position_errors(&cfg));
        report.mc = Some(McSummary {
            runs,
            n: report.n,
            predicted: report.total_array,
            observed,
            ratio: observed / report.total_array,
        });
    }
    if args.json {
        return crate::document::write_sorted(&report, output);
    }
    output
        .write_all(report.to_string().as_bytes())
        .map_err(|e| Error::io("writing output", e))
}

/// The budget as a table over N or the horizon.
fn sweep(design: &Design, kind: Sweep, output: &mut dyn Write) -> Result<()> {
    let mut w = TableWriter::new(output, None);
    let mut header = vec![
        match kind {
            Sweep::N => "n".to_string(),
            Sweep::Horizon => "horizon".to_string(),
        },
        "total".to_string(),
    ];
    header.extend(Term::ALL.iter().map(|t| t.key().to_string()));
    w.header(&header)?;
    let points: Vec<f64> = match kind {
        Sweep::N => {
            let mut v: Vec<f64> = (0..=60)
                .map(|i| 10f64.powf(i as f64 * 3.0 / 60.0).round())
                .collect();
            v.dedup();
            v
        }
        Sweep::Horizon => (0..=60)
            .map(|i| 0.1 * (design.horizon / 0.1).powf(i as f64 / 60.0))
            .collect(),
    };
    for x in points {
        let (n, t) = match kind {
            Sweep::N => (x as usize, design.horizon),
            Sweep::Horizon => (design.n.unwrap_or(1), x),
        };
        let (total, terms) = design.row(n, t);
        w.f64(x);
        w.f64(total);
        for v in terms {
            w.f64(v);
        }
        w.end_row()?;
    }
    w.flush()
}
