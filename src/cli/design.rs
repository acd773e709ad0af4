//! `imu-design`: how many sensors, which geometry, for a target precision.

use std::io::{Read, Write};

use clap::{Parser, ValueEnum};
use nalgebra::Vector3;
use serde_json::{Value, json};

use super::{GeometryArgs, Tool};
use crate::error::{Error, Result};
use crate::network::budget::{NoiseModel, Term, budget, smallest_n};
use crate::noise::report::ColumnReport;
use crate::network::fuse::{Noise, crlb};
use crate::network::montecarlo::{self, Config};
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
    #[arg(long, default_value_t = 10.0, value_name = "SECONDS")]
    pub horizon: f64,
    /// Target σ of the horizontal position error, m.
    #[arg(long, value_name = "M")]
    pub target_pos: Option<f64>,
    /// Target σ of the tilt error, degrees.
    #[arg(long, value_name = "DEG")]
    pub target_att: Option<f64>,
    /// Zero-velocity updates every S seconds: the horizon becomes min(T, S).
    #[arg(long, value_name = "S")]
    pub zupt_every: Option<f64>,
    /// Array size to show beside one sensor (default: the smallest meeting the target).
    #[arg(short = 'n', long, value_name = "N")]
    pub n: Option<usize>,
    /// Accelerometer white noise, m/s²/√Hz.
    #[arg(long, value_name = "D")]
    pub na: Option<f64>,
    /// Gyroscope white noise, rad/s/√Hz.
    #[arg(long, value_name = "D")]
    pub ng: Option<f64>,
    /// Accelerometer rate random walk, m/s³/√Hz.
    #[arg(long, value_name = "D")]
    pub ka: Option<f64>,
    /// Gyroscope rate random walk, rad/s²/√Hz.
    #[arg(long, value_name = "D")]
    pub kg: Option<f64>,
    /// Residual accelerometer bias after calibration (σ), m/s².
    #[arg(long, default_value_t = 0.0, value_name = "M/S²")]
    pub ba: f64,
    /// Residual gyroscope bias after calibration (σ), rad/s.
    #[arg(long, default_value_t = 0.0, value_name = "RAD/S")]
    pub bg: f64,
    /// The residual biases are common to all sensors (they do not average).
    #[arg(long)]
    pub shared_bias: bool,
    /// An imu-noise report (imukit.noise.v1): white densities and rate random walks.
    #[arg(long, value_name = "FILE")]
    pub noise: Option<std::path::PathBuf>,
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
    #[arg(long, default_value_t = 200.0)]
    pub rate: f64,
    /// Monte Carlo runs checking the prediction.
    #[arg(long, value_name = "RUNS")]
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
    #[arg(long, default_value_t = schema::STANDARD_GRAVITY)]
    pub g: f64,
}

impl Tool for Args {
    const NAME: &'static str = NAME;

    fn run(&self, _input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
        run(self, output)
    }
}

fn check_positive(v: f64, what: &str) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(Error::usage(format!("{what} must be positive, not {v}")))
    }
}

fn check_density(v: Option<f64>, what: &str) -> Result<Option<f64>> {
    match v {
        Some(x) if !(x.is_finite() && x >= 0.0) => Err(Error::usage(format!(
            "{what} must be zero or positive, not {x}"
        ))),
        v => Ok(v),
    }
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
    let white = |c: &ColumnReport| c.white_density_psd;
    let walk = |c: &ColumnReport| c.allan.rate_random_walk.map(|k| k.value);
    let na = check_density(args.na, "--na")?
        .or_else(|| from_report('a', &white))
        .unwrap_or(MPU9250_ACCEL_DENSITY);
    let ng = check_density(args.ng, "--ng")?
        .or_else(|| from_report('g', &white))
        .unwrap_or(MPU9250_GYRO_DENSITY);
    let ka = check_density(args.ka, "--ka")?
        .or_else(|| from_report('a', &walk))
        .unwrap_or(0.0);
    let kg = check_density(args.kg, "--kg")?
        .or_else(|| from_report('g', &walk))
        .unwrap_or(0.0);
    let ba = check_density(Some(args.ba), "--ba")?.unwrap_or(0.0);
    let bg = check_density(Some(args.bg), "--bg")?.unwrap_or(0.0);
    Ok(NoiseModel {
        na,
        ng,
        ka,
        kg,
        ba,
        bg,
        shared_bias: args.shared_bias,
    })
}

/// The target: (σ, quantity name, unit) and the σ of each term for one sensor.
struct Goal {
    target: Option<f64>,
    quantity: &'static str,
    unit: &'static str,
    /// Display factor from the SI σ (1 for m, degrees per radian).
    scale: f64,
}

fn goal(args: &Args) -> Result<Goal> {
    match (args.target_pos, args.target_att) {
        (Some(_), Some(_)) => Err(Error::usage("give --target-pos or --target-att, not both")),
        (None, Some(deg)) => Ok(Goal {
            target: Some(check_positive(deg, "--target-att")?.to_radians()),
            quantity: "tilt",
            unit: "°",
            scale: 1f64.to_degrees(),
        }),
        (p, None) => Ok(Goal {
            target: p.map(|v| check_positive(v, "--target-pos")).transpose()?,
            quantity: "horizontal position",
            unit: "m",
            scale: 1.0,
        }),
    }
}

fn term_sd(goal: &Goal, model: &NoiseModel, g: f64, t: f64) -> impl Fn(Term) -> f64 {
    let attitude = goal.quantity == "tilt";
    let model = *model;
    move |term: Term| {
        if attitude {
            term.attitude_sd(&model, t)
        } else {
            term.position_sd(&model, g, t)
        }
    }
}

fn parse_omega(text: &str) -> Result<Vector3<f64>> {
    let v: Vec<f64> = text
        .split(',')
        .map(|s| s.trim().parse::<f64>())
        .collect::<std::result::Result<_, _>>()
        .ok()
        .filter(|v: &Vec<f64>| v.iter().all(|x| x.is_finite()))
        .ok_or_else(|| Error::usage(format!("--omega takes W or x,y,z in rad/s, not {text:?}")))?;
    match v[..] {
        [w] => Ok(Vector3::new(0.0, 0.0, w)),
        [x, y, z] => Ok(Vector3::new(x, y, z)),
        _ => Err(Error::usage(format!(
            "--omega takes W or x,y,z in rad/s, not {text:?}"
        ))),
    }
}

/// The longest horizon whose non-averaging terms stay under the target (bisection).
fn longest_horizon(goal: &Goal, model: &NoiseModel, g: f64, n: usize, target: f64) -> f64 {
    let total = |t: f64| {
        let (_, _, array) = budget(model, n, term_sd(goal, model, g, t));
        array
    };
    let (mut lo, mut hi) = (0.0, 1e6);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if total(mid) <= target {
            lo = mid
        } else {
            hi = mid
        }
    }
    lo
}

/// Runs `imu-design`.
pub fn run(args: &Args, output: &mut dyn Write) -> Result<()> {
    check_positive(args.horizon, "--horizon")?;
    check_positive(args.rate, "--rate")?;
    check_positive(args.g, "--g")?;
    if let Some(s) = args.zupt_every {
        check_positive(s, "--zupt-every")?;
    }
    if args.n == Some(0) {
        return Err(Error::usage("-n must be at least 1"));
    }
    let model = noise_model(args)?;
    let goal = goal(args)?;
    let horizon = args
        .zupt_every
        .map_or(args.horizon, |s| s.min(args.horizon));
    if let Some(kind) = args.sweep {
        return sweep(args, &model, &goal, horizon, kind, output);
    }
    let sd = term_sd(&goal, &model, args.g, horizon);
    let needed = goal.target.map(|t| smallest_n(&model, t, &sd));
    let n = args.n.or(needed.flatten()).unwrap_or(1);
    let (lines, one, array) = budget(&model, n, &sd);
    let dominant = lines
        .iter()
        .max_by(|a, b| a.array.total_cmp(&b.array))
        .map(|l| l.term)
        .expect("six terms");
    let mut report = json!({
        "format": "imukit.design.v1",
        "quantity": goal.quantity,
        "unit": goal.unit,
        "horizon_s": horizon,
        "n": n,
        "noise": model,
        "terms": lines.iter().map(|l| json!({
            "term": l.term,
            "one": l.one * goal.scale,
            "array": l.array * goal.scale,
        })).collect::<Vec<_>>(),
        "total_one": one * goal.scale,
        "total_array": array * goal.scale,
        "dominant": dominant,
    });
    if let (Some(target), Some(needed)) = (goal.target, needed) {
        report["target"] = json!(target * goal.scale);
        report["smallest_n"] = json!(needed);
        if needed.is_none() {
            report["advice"] = json!(advice(args, &model, &goal, horizon, target));
        }
    }
    if let Some((geometry, _)) = args.geometry.load()? {
        let w = parse_omega(&args.omega)?;
        let root = args.rate.sqrt();
        let (sa, sg) = (model.na * root, model.ng * root);
        let b = crlb(&geometry, &Noise::uniform(geometry.len(), sa, sg), &w);
        let k = geometry.len() as f64;
        let sd: Vec<f64> = (0..9).map(|i| b[(i, i)].max(0.0).sqrt()).collect();
        report["crlb"] = json!({
            "sensors": geometry.len(),
            "radius_m": geometry.radius(),
            "omega": [w.x, w.y, w.z],
            "rate_hz": args.rate,
            "w_sd": &sd[0..3],
            "dw_sd": &sd[3..6],
            "s_sd": &sd[6..9],
            "w_sd_gyro_average": sg / k.sqrt(),
            // Information about ω beyond the gyros' (0: only the √N averaging counts).
            "w_accel_information_gain": (sg / k.sqrt() / sd[0..3].iter().cloned().fold(f64::INFINITY, f64::min)).powi(2) - 1.0,
            "s_sd_average": sa / k.sqrt(),
        });
    }
    if let Some(runs) = args.mc {
        if runs < 2 {
            return Err(Error::usage("--mc needs at least 2 runs"));
        }
        if goal.quantity == "tilt" {
            return Err(Error::usage(
                "--mc checks the position budget (--target-pos)",
            ));
        }
        let cfg = Config {
            model,
            n,
            horizon,
            rate: args.rate,
            runs,
            seed: args.seed,
            g: args.g,
        };
        let observed = montecarlo::rms(&montecarlo::position_errors(&cfg));
        report["mc"] = json!({
            "runs": runs,
            "n": n,
            "predicted": array,
            "observed": observed,
            "ratio": observed / array,
        });
    }
    if args.json {
        let mut text = serde_json::to_string_pretty(&report)?;
        text.push('\n');
        return output
            .write_all(text.as_bytes())
            .map_err(|e| Error::io("writing output", e));
    }
    write_text(&report, &goal, output)
}

/// What would meet an unreachable target.
fn advice(args: &Args, model: &NoiseModel, goal: &Goal, horizon: f64, target: f64) -> Value {
    let sd = term_sd(goal, model, args.g, horizon);
    let shared: f64 = Term::ALL
        .iter()
        .filter(|t| !t.averages(model))
        .map(|&t| sd(t).powi(2))
        .sum::<f64>()
        .sqrt();
    let factor = target / shared;
    let big = 1_000_000;
    json!({
        "shared_terms": shared * goal.scale,
        "bias_scale_needed": factor,
        "ba_needed": model.ba * factor,
        "bg_needed": model.bg * factor,
        "longest_horizon_s": longest_horizon(goal, model, args.g, big, target),
    })
}

fn write_text(report: &Value, goal: &Goal, output: &mut dyn Write) -> Result<()> {
    let mut s = String::new();
    let n = report["n"].as_u64().unwrap_or(1);
    let unit = goal.unit;
    s.push_str(&format!(
        "{} error after {} s of free inertial navigation ({unit}, 1σ):\n",
        goal.quantity, report["horizon_s"]
    ));
    s.push_str(&format!(
        "  {:<40} {:>12} {:>12}\n",
        "term",
        "1 sensor",
        format!("N = {n}")
    ));
    for l in report["terms"].as_array().into_iter().flatten() {
        let name = serde_json::from_value::<Term>(l["term"].clone())
            .map(Term::name)
            .unwrap_or("?");
        s.push_str(&format!(
            "  {:<40} {:>12.4e} {:>12.4e}\n",
            name,
            l["one"].as_f64().unwrap_or(f64::NAN),
            l["array"].as_f64().unwrap_or(f64::NAN)
        ));
    }
    s.push_str(&format!(
        "  {:<40} {:>12.4e} {:>12.4e}\n",
        "total (root sum of squares)",
        report["total_one"].as_f64().unwrap_or(f64::NAN),
        report["total_array"].as_f64().unwrap_or(f64::NAN)
    ));
    if let Ok(t) = serde_json::from_value::<Term>(report["dominant"].clone()) {
        s.push_str(&format!("dominant at N = {n}: {}\n", t.name()));
    }
    if let Some(target) = report["target"].as_f64() {
        match report["smallest_n"].as_u64() {
            Some(k) => s.push_str(&format!("smallest N meeting {target} {unit}: {k}\n")),
            None => {
                let a = &report["advice"];
                s.push_str(&format!(
                    "no N meets {target} {unit}: the shared biases alone give {:.4e} {unit}.\n\
                     What would: biases {:.3}× smaller (b_a {:.3e} m/s², b_g {:.3e} rad/s), \
                     or a horizon of at most {:.3} s (--zupt-every bounds it).\n",
                    a["shared_terms"].as_f64().unwrap_or(f64::NAN),
                    1.0 / a["bias_scale_needed"].as_f64().unwrap_or(f64::NAN),
                    a["ba_needed"].as_f64().unwrap_or(f64::NAN),
                    a["bg_needed"].as_f64().unwrap_or(f64::NAN),
                    a["longest_horizon_s"].as_f64().unwrap_or(f64::NAN),
                ));
            }
        }
    }
    if let Some(c) = report.get("crlb") {
        let v = |k: &str| -> String {
            c[k].as_array()
                .map(|a| {
                    a.iter()
                        .map(|x| format!("{:.4e}", x.as_f64().unwrap_or(f64::NAN)))
                        .collect::<Vec<_>>()
                        .join(", ")
                })
                .unwrap_or_default()
        };
        s.push_str(&format!(
            "Cramér–Rao bound per sample, {} sensors within {:.4} m, ω = ({}) rad/s, {} Hz:\n\
             \x20 ω   {} rad/s   (gyro average σ_g/√N = {:.4e}; the accelerometers add up to {:.1} % information)\n\
             \x20 ω̇   {} rad/s²\n\
             \x20 s   {} m/s²   (average σ_a/√N = {:.4e})\n",
            c["sensors"],
            c["radius_m"].as_f64().unwrap_or(f64::NAN),
            v("omega"),
            c["rate_hz"],
            v("w_sd"),
            c["w_sd_gyro_average"].as_f64().unwrap_or(f64::NAN),
            100.0 * c["w_accel_information_gain"].as_f64().unwrap_or(f64::NAN),
            v("dw_sd"),
            v("s_sd"),
            c["s_sd_average"].as_f64().unwrap_or(f64::NAN),
        ));
    }
    if let Some(m) = report.get("mc") {
        s.push_str(&format!(
            "Monte Carlo, {} runs of N = {}: predicted {:.4e} m, observed {:.4e} m (ratio {:.3})\n",
            m["runs"],
            m["n"],
            m["predicted"].as_f64().unwrap_or(f64::NAN),
            m["observed"].as_f64().unwrap_or(f64::NAN),
            m["ratio"].as_f64().unwrap_or(f64::NAN),
        ));
    }
    output
        .write_all(s.as_bytes())
        .map_err(|e| Error::io("writing output", e))
}

/// The budget as a table over N or the horizon.
fn sweep(
    args: &Args,
    model: &NoiseModel,
    goal: &Goal,
    horizon: f64,
    kind: Sweep,
    output: &mut dyn Write,
) -> Result<()> {
    let mut w = TableWriter::new(output, None);
    let mut header = vec![
        match kind {
            Sweep::N => "n".to_string(),
            Sweep::Horizon => "horizon".to_string(),
        },
        "total".to_string(),
    ];
    header.extend(Term::ALL.iter().map(|t| {
        serde_json::to_value(t)
            .ok()
            .and_then(|v| v.as_str().map(String::from))
            .unwrap_or_default()
    }));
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
            .map(|i| 0.1 * (horizon / 0.1).powf(i as f64 / 60.0))
            .collect(),
    };
    for x in points {
        let (n, t) = match kind {
            Sweep::N => (x as usize, horizon),
            Sweep::Horizon => (args.n.unwrap_or(1), x),
        };
        let (lines, _, total) = budget(model, n, term_sd(goal, model, args.g, t));
        w.f64(x);
        w.f64(total * goal.scale);
        for l in lines {
            w.f64(l.array * goal.scale);
        }
        w.end_row()?;
    }
    w.flush()
}
