//! `imu-fuse`: the maximum-likelihood estimate of a rigid body's motion from an IMU array.

use std::io::{Read, Write};

use clap::Parser;
use nalgebra::Vector3;

use super::{GeometryArgs, IoArgs, NoiseArgs, warn};
use crate::error::{Error, Result};
use crate::network::fuse::{Noise, Readings, fuse};
use crate::schema;
use crate::sensor::geometry::Geometry;
use crate::sensor::{MPU9250_ACCEL_DENSITY, MPU9250_GYRO_DENSITY};
use crate::table::{ReadOptions, TableReader, TableWriter};

const NAME: &str = "imu-fuse";

const EXAMPLES: &str = "\
Examples:
  # The 32-IMU board on the turntable, fused into one better IMU and integrated:
  imu-sim array --geometry grid4x4x2 circle --truth truth.csv > array.csv
  imu-fuse --geometry grid4x4x2 array.csv | imu-integrate --zupt --smooth > traj.csv

  # Four sensors of it, about their centroid, with the Cramér-Rao bound per sample:
  imu-fuse --geometry grid4x4x2 --subset 0,1,4,5 --origin centroid --sd array.csv";

/// Fuse an IMU array into one estimate of the body's motion at its origin.
///
/// Each sensor k's readings (columns ax.k … gz.k) are rotated into the body frame by
/// its mounting rotation; then per sample the model yᵃ_k = s + ω×(ω×r_k) + ω̇×r_k,
/// yᵍ_k = ω with white noise σᵃ_k, σᵍ_k gives the ML estimate of [ω, ω̇, s] by
/// Gauss–Newton from the gyros' weighted mean (Skog, Nilsson, Händel & Nehorai, IEEE TSP
/// 2016). Sensors at the origin's position add nothing about ω̇: with co-located or
/// collinear sensors the unobservable components are 0 and their bound infinite.
///
/// σ per sensor: `--sigma-a/--sigma-g`, the noise report's σ of ax.k… (imu-noise on
/// the array's table), else the MPU-9250's datasheet densities at the data's rate. A
/// reading at or beyond `--full-scale-a/-g` drops that sensor's triad for that sample.
///
/// Output: the input's other columns (t first), then ax,ay,az (s, m/s²), gx,gy,gz (ω,
/// rad/s) and dgx,dgy,dgz (ω̇, rad/s²); with `--sd` their σ from the Cramér–Rao bound
/// (`ax_sd` …). Streams.
#[derive(Debug, Clone, Parser)]
#[command(name = NAME, version, after_help = EXAMPLES)]
pub struct Args {
    /// Input and output files.
    #[command(flatten)]
    pub io: IoArgs,
    /// The array.
    #[command(flatten)]
    pub geometry: GeometryArgs,
    /// The white-noise σ options.
    #[command(flatten)]
    pub noise: NoiseArgs,
    /// Add the Cramér–Rao σ of every output column (`ax_sd` …).
    #[arg(long)]
    pub sd: bool,
    /// Accelerometer full scale, m/s²: a sensor reading this much is dropped.
    #[arg(long, value_name = "M/S²")]
    pub full_scale_a: Option<f64>,
    /// Gyroscope full scale, rad/s.
    #[arg(long, value_name = "RAD/S")]
    pub full_scale_g: Option<f64>,
    /// Write floats with this many decimals.
    #[arg(long, value_name = "N")]
    pub precision: Option<usize>,
}

super::io_tool!(Args, NAME);

const FUSED: [&str; 9] = ["ax", "ay", "az", "gx", "gy", "gz", "dgx", "dgy", "dgz"];

/// True for a column `<imu column>.<k>` of an array table.
fn is_sensor_column(name: &str) -> bool {
    name.split_once('.').is_some_and(|(base, k)| {
        schema::IMU6.contains(&base) && !k.is_empty() && k.bytes().all(|b| b.is_ascii_digit())
    })
}

/// Runs `imu-fuse`.
pub fn run(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    let (geometry, ids) = args.geometry.require()?;
    for (v, what) in [
        (args.full_scale_a, "--full-scale-a"),
        (args.full_scale_g, "--full-scale-g"),
    ] {
        v.map(|v| super::parse::positive(v, what)).transpose()?;
    }
    let sigmas = args.noise.load()?;
    let mut r = TableReader::new(input, &ReadOptions::default())?;
    let t_col = r.require(&[schema::T])?[0];
    let mut cols: Vec<[usize; 6]> = Vec::with_capacity(ids.len());
    for &k in &ids {
        let names: Vec<String> = schema::IMU6.iter().map(|c| schema::indexed(c, k)).collect();
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        let idx = r.require(&refs)?;
        cols.push(std::array::from_fn(|i| idx[i]));
    }
    let keep: Vec<usize> = (0..r.headers().len())
        .filter(|&i| !is_sensor_column(&r.headers()[i]))
        .collect();
    let mut header: Vec<String> = keep.iter().map(|&i| r.headers()[i].clone()).collect();
    header.extend(FUSED.iter().map(|s| s.to_string()));
    if args.sd {
        header.extend(FUSED.iter().map(|s| format!("{s}_sd")));
    }
    let mut w = TableWriter::new(output, args.precision);
    w.header(&header)?;
    let mut noise: Option<Noise> = None;
    let mut first_t: Option<f64> = None;
    let mut held: Vec<csv::ByteRecord> = Vec::new();
    let mut dropped = 0u64;
    let mut y = Readings::new(ids.len());
    while r.read()? {
        let t = r.f64(t_col)?;
        if noise.is_none() {
            // The default σ needs the rate: decide it at the second row.
            match first_t {
                None => {
                    first_t = Some(t);
                    held.push(r.record().clone());
                    continue;
                }
                Some(t0) => {
                    let rate = crate::sensor::sample_rate(&[t0, t]).unwrap_or(1e9);
                    noise = Some(sensor_noise(&sigmas, &ids, rate));
                }
            }
        }
        let noise = noise.as_ref().expect("set above");
        for record in held.drain(..) {
            let row = read_sensors(&r, &record, &cols, args, &geometry, &mut y, &mut dropped)?;
            write_fused(&mut w, &record, &keep, &geometry, noise, row, args.sd)?;
        }
        let record = r.record().clone();
        let row = read_sensors(&r, &record, &cols, args, &geometry, &mut y, &mut dropped)?;
        write_fused(&mut w, &record, &keep, &geometry, noise, row, args.sd)?;
    }
    if !held.is_empty() {
        // A single row: the datasheet σ at 200 Hz.
        let noise = sensor_noise(&sigmas, &ids, 200.0);
        for record in held.drain(..) {
            let row = read_sensors(&r, &record, &cols, args, &geometry, &mut y, &mut dropped)?;
            write_fused(&mut w, &record, &keep, &geometry, &noise, row, args.sd)?;
        }
    }
    if dropped > 0 {
        warn(
            NAME,
            &format!("{dropped} sensor readings at full scale were left out"),
        );
    }
    w.flush()
}

/// σ per sensor: given, from the report's columns ax.k…, or the datasheet's at `rate`.
fn sensor_noise(sigmas: &super::Sigmas, ids: &[usize], rate: f64) -> Noise {
    let root = rate.sqrt();
    let per = |prefix: char, density: f64| -> Vec<f64> {
        ids.iter()
            .map(|&k| {
                sigmas
                    .sensor_triad(prefix, Some(k))
                    .or(sigmas.triad(prefix))
                    .unwrap_or(density * root)
            })
            .collect()
    };
    Noise {
        accel: per('a', MPU9250_ACCEL_DENSITY),
        gyro: per('g', MPU9250_GYRO_DENSITY),
    }
}

/// Parses one record's sensors into `y` (body frame), leaving out saturated triads.
fn read_sensors<'y>(
    r: &TableReader,
    record: &csv::ByteRecord,
    cols: &[[usize; 6]],
    args: &Args,
    geometry: &Geometry,
    y: &'y mut Readings,
    dropped: &mut u64,
) -> Result<&'y Readings> {
    let value = |i: usize| -> Result<f64> {
        let raw = record.get(i).unwrap_or_default();
        match crate::table::number::parse_f64(raw) {
            Some(v) if v.is_finite() => Ok(v),
            _ => Err(Error::input(format!(
                "line {}, column {:?}: {:?} is not a finite number",
                r.line(),
                r.headers()[i],
                String::from_utf8_lossy(raw)
            ))),
        }
    };
    for (k, c) in cols.iter().enumerate() {
        let a = Vector3::new(value(c[0])?, value(c[1])?, value(c[2])?);
        let g = Vector3::new(value(c[3])?, value(c[4])?, value(c[5])?);
        let fs = (args.full_scale_a, args.full_scale_g);
        *dropped += u64::from(y.set(k, &geometry.sensors[k].c, a, g, fs));
    }
    Ok(y)
}

fn write_fused<W: Write>(
    w: &mut TableWriter<W>,
    record: &csv::ByteRecord,
    keep: &[usize],
    geometry: &Geometry,
    noise: &Noise,
    y: &Readings,
    sd: bool,
) -> Result<()> {
    for &i in keep {
        w.text(record.get(i).unwrap_or_default());
    }
    match fuse(geometry, noise, y) {
        Some(e) => {
            for v in [e.s, e.w, e.dw] {
                for x in v.iter() {
                    w.f64(*x);
                }
            }
            if sd {
                let s = e.sd();
                // The bound is ordered [ω, ω̇, s]; the columns [s, ω, ω̇].
                for i in [6, 7, 8, 0, 1, 2, 3, 4, 5] {
                    w.f64(s[i]);
                }
            }
        }
        None => {
            for _ in 0..if sd { 18 } else { 9 } {
                w.f64(f64::NAN);
            }
        }
    }
    w.end_row()
}
