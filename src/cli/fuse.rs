//! `imu-fuse`: the maximum-likelihood estimate of a rigid body's motion from an IMU array.

use std::io::{Read, Write};

use clap::Parser;
use nalgebra::Vector3;

use super::{GeometryArgs, IoArgs, NoiseArgs, warn};
use crate::error::{Error, Result};
use crate::nav::rest::Rest;
use crate::network::fuse::{Noise, Readings, fuse};
use crate::schema;
use crate::sensor::geometry::Geometry;
use crate::sensor::{MPU9250_ACCEL_DENSITY, MPU9250_GYRO_DENSITY, Sample};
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
/// the array's table), else each sensor's own scatter over the initial rest (found in
/// the data, or `--init-rest`), else the MPU-9250's datasheet densities at the data's
/// rate. A reading at or beyond `--full-scale-a/-g` drops that sensor's triad for that
/// sample.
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
    #[arg(long, value_name = "M/S²", value_parser = crate::cli::parse::above_zero)]
    pub full_scale_a: Option<f64>,
    /// Gyroscope full scale, rad/s.
    #[arg(long, value_name = "RAD/S", value_parser = crate::cli::parse::above_zero)]
    pub full_scale_g: Option<f64>,
    /// Initial rest, s, whose scatter gives each sensor's σ (default: found in the data).
    #[arg(long, value_name = "SECONDS", value_parser = crate::cli::parse::seconds)]
    pub init_rest: Option<f64>,
    /// Write floats with this many decimals.
    #[arg(long, value_name = "N", value_parser = crate::cli::parse::precision)]
    pub precision: Option<usize>,
}

super::io_tool!(Args, NAME, |a| [a.noise.noise.as_deref()]);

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
    // The rest (found on the first sensor) gives each sensor's σ when none is given.
    let config = super::rest::config(args.init_rest, crate::schema::STANDARD_GRAVITY);
    let head = super::rest::read_head(&mut r, config, 1, |r| {
        let values = read_triads(r, &cols)?;
        let (a, g) = values[0];
        Ok((
            Sample {
                t: r.time(t_col)?,
                f: a,
                w: g,
            },
            values,
        ))
    })?;
    if sigmas.is_empty() {
        super::rest::report(NAME, &head.found);
    }
    let noise = sensor_noise(&sigmas, &ids, &head);
    let mut dropped = 0u64;
    let mut y = Readings::new(ids.len());
    let fs = (args.full_scale_a, args.full_scale_g);
    let mut fuse_row = |w: &mut TableWriter<_>, record: &csv::ByteRecord, v: &[(V3, V3)]| {
        for (k, (a, g)) in v.iter().enumerate() {
            dropped += u64::from(y.set(k, &geometry.sensors[k].c, *a, *g, fs));
        }
        write_fused(w, record, &keep, &geometry, &noise, &y, args.sd)
    };
    for (record, values) in &head.rows {
        fuse_row(&mut w, record, values)?;
    }
    while r.read()? {
        let values = read_triads(&r, &cols)?;
        fuse_row(&mut w, r.record(), &values)?;
    }
    super::warn_gaps(NAME, &r);
    if dropped > 0 {
        warn(
            NAME,
            &format!("{dropped} sensor readings at full scale were left out"),
        );
    }
    w.flush()
}

type V3 = Vector3<f64>;

/// Every sensor's specific force and rate (sensor frame) of the current row.
fn read_triads(r: &TableReader, cols: &[[usize; 6]]) -> Result<Vec<(V3, V3)>> {
    cols.iter()
        .map(|c| {
            let v = |i: usize| r.f64(c[i]);
            Ok((V3::new(v(0)?, v(1)?, v(2)?), V3::new(v(3)?, v(4)?, v(5)?)))
        })
        .collect()
}

/// σ per sensor: given, from the report's columns ax.k…, from each sensor's own
/// samples over the initial rest, or (no rest found) the datasheet's at the rest's rate.
fn sensor_noise(
    sigmas: &super::Sigmas,
    ids: &[usize],
    head: &super::rest::Head<Vec<(V3, V3)>>,
) -> Noise {
    let range = head.found.range.clone();
    let found = head.found.warning.is_none()
        || !matches!(
            head.found.warning,
            Some(crate::nav::finder::RestWarning::NoneFound { .. })
        );
    let rest_of = |k: usize| -> Option<Rest> {
        let samples: Vec<Sample> = head.rows[range.clone()]
            .iter()
            .zip(&head.samples[range.clone()])
            .map(|((_, v), s)| Sample {
                t: s.t,
                f: v[k].0,
                w: v[k].1,
            })
            .collect();
        Rest::of(&samples).filter(|_| found && samples.len() >= 20)
    };
    let root = head.rest().rate().unwrap_or(200.0).sqrt();
    let mut accel = Vec::with_capacity(ids.len());
    let mut gyro = Vec::with_capacity(ids.len());
    for (slot, &k) in ids.iter().enumerate() {
        let rest = rest_of(slot);
        accel.push(
            sigmas
                .sensor_triad('a', Some(k))
                .or(sigmas.triad('a'))
                .or(rest.map(|r| r.sd_a()))
                .unwrap_or(MPU9250_ACCEL_DENSITY * root),
        );
        gyro.push(
            sigmas
                .sensor_triad('g', Some(k))
                .or(sigmas.triad('g'))
                .or(rest.map(|r| r.sd_g()))
                .unwrap_or(MPU9250_GYRO_DENSITY * root),
        );
    }
    Noise { accel, gyro }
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
            return Err(Error::input(format!(
                "output row {}: every gyroscope or every accelerometer of the array is \
                 saturated (beyond --full-scale-a/--full-scale-g): nothing is left to fuse",
                w.row_number()
            )));
        }
    }
    w.end_row()
}
