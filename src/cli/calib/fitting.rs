//! `imu-calib fit`: the options, the fit, and what the summary says about it.

use std::io::{Read, Write};
use std::path::Path;

use super::{FitArgs, NAME};
use crate::calib::accel::AccelModel;
use crate::calib::file::Protocol;
use crate::calib::fit::{self, FitOptions, ProtocolChoice, Solver};
use crate::calib::sections::Sections;
use crate::cli::warn;
use crate::error::{Error, Result};
use crate::schema;
use crate::table::columns::load_series;
use crate::table::{ReadOptions, TableReader};

fn options(a: &FitArgs, raw: bool) -> Result<FitOptions> {
    for (v, what) in [
        (Some(a.g), "--g"),
        (Some(a.window), "--window"),
        (a.init_static, "--init-static"),
        (a.threshold, "--threshold"),
        (Some(a.turn_angle.abs()), "--turn-angle"),
    ] {
        if let Some(v) = v
            && !(v.is_finite() && v > 0.0)
        {
            return Err(Error::usage(format!("{what} must be a positive number")));
        }
    }
    crate::cli::parse::non_negative(a.min_static, "--min-static")?;
    let sections = match &a.sections {
        None => None,
        Some(path) => {
            let text = crate::cli::read_text(path)?;
            Some(
                Sections::parse(&text)
                    .map_err(|e| Error::input(format!("{}: {e}", path.display())))?,
            )
        }
    };
    if sections.is_some() && a.protocol == ProtocolChoice::Multipos {
        return Err(Error::usage(
            "--sections marks a Ferraris session: it cannot go with --protocol multipos",
        ));
    }
    Ok(FitOptions {
        sections,
        accel_model: a.accel_model,
        gyro_model: a.gyro_model,
        solver: a.solver,
        g: a.g,
        window: a.window,
        min_static: a.min_static,
        init_static: a.init_static,
        threshold: a.threshold,
        raw,
        protocol: a.protocol,
        turn_angle: a.turn_angle.to_radians(),
    })
}

/// The six column names of a header: SI if present, else raw.
fn sensor_columns(headers: &[String]) -> (Vec<String>, bool) {
    let has = |n: &str| headers.iter().any(|h| h == n);
    if has("ax") {
        (
            schema::IMU6
                .iter()
                .filter(|c| has(c))
                .map(|c| c.to_string())
                .collect(),
            false,
        )
    } else {
        let raw: Vec<String> = schema::IMU6
            .map(|c| format!("{c}{}", schema::RAW_SUFFIX))
            .into_iter()
            .filter(|c| has(c))
            .collect();
        (raw, true)
    }
}

pub(super) fn run_fit(a: &FitArgs, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    if a.solver == Solver::Nm && a.accel_model != AccelModel::Frosio {
        return Err(Error::usage("--solver nm fits the frosio model only"));
    }
    options(a, false)?;
    if let Some(path) = &a.positions {
        return fit_positions(a, path, output);
    }
    // The header decides SI or raw.
    let mut raw = false;
    let series = load_series(input, |headers| {
        let (names, is_raw) = sensor_columns(headers);
        if names.len() < 3 || !names[0].starts_with("ax") {
            return Err(Error::input(format!(
                "no accelerometer columns (ax, ay, az or ax_raw, ay_raw, az_raw); the input has {}",
                crate::error::NameList(headers)
            )));
        }
        raw = is_raw;
        Ok(names)
    })?;
    let opts = options(a, raw)?;
    let col = |i: usize| series.data[i].as_slice();
    let accel = [col(0), col(1), col(2)];
    let gyro = (series.data.len() == 6).then(|| [col(3), col(4), col(5)]);
    if gyro.is_none() {
        warn(
            NAME,
            "no gyroscope columns: only the accelerometer is calibrated",
        );
    }
    let fitted = fit::fit(&series.t, accel, gyro, &opts)?;
    let f = &fitted.file;
    let nan = |v: Option<f64>| v.unwrap_or(f64::NAN);
    let protocol = match fitted.protocol {
        Protocol::Ferraris => "Ferraris (six faces, three turns)",
        _ => "multi-position",
    };
    let mut summary = match fitted.threshold {
        Some(k) => format!(
            "{protocol}: {} orientations in {} static intervals (threshold {k} × noise floor)",
            fitted.orientations.len(),
            fitted.intervals.len(),
        ),
        None => format!("{protocol}: the faces and turns of the section list"),
    };
    if let Some(b) = f.accel.stats.residual_rms_before {
        summary.push_str(&format!(
            "; |a| − g RMS {b:.4} → {:.4} m/s²",
            nan(f.accel.stats.residual_rms_after)
        ));
    }
    if let Some(d) = f.gyro.stats.gravity_direction_rms_deg {
        summary.push_str(&format!("; gravity direction across rotations RMS {d:.3}°"));
    }
    for tr in f.turns.iter().flatten() {
        summary.push_str(&format!(
            "; turn about {} {:.2}°",
            tr.axis, tr.angle_after_deg
        ));
    }
    if let Some(w) = &fitted.init_warning {
        warn(
            NAME,
            &format!("--init-static: {w}; the stillness levels come from it all the same"),
        );
    }
    if !fitted.missing_turns.is_empty() && gyro.is_some() {
        let axes: Vec<&str> = fitted
            .missing_turns
            .iter()
            .map(|&a| ["x", "y", "z"][a])
            .collect();
        warn(
            NAME,
            &format!(
                "the six faces are here but no whole turn about {}: calibrated as multi-position \
                 (a Ferraris turn starts and ends in holds of one orientation and reaches 85 % of \
                 --turn-angle; --sections marks them by hand)",
                axes.join(", ")
            ),
        );
    }
    crate::cli::note(NAME, &summary);
    if fitted.protocol == Protocol::Ferraris {
        warn_far_turns(f, a.turn_angle.abs());
    }
    if let Some(model) = fitted.reduced {
        crate::cli::warn(
            NAME,
            &format!(
                "{} orientations cannot determine the {:?} model's nine parameters: fitted \
                 {model:?} (per-axis scale and offset) instead; 9 or more orientations, or \
                 --protocol ferraris with its turns, give the full model",
                fitted.orientations.len(),
                a.accel_model
            )
            .to_lowercase(),
        );
    }
    crate::document::write(f, output)
}

/// A turn whose rate in rad/s integrates far from the turn angle was not that angle:
/// a wrong --turn-angle, an incomplete turn, or a wrong section.
fn warn_far_turns(f: &crate::calib::file::CalibFile, angle_deg: f64) {
    for tr in f.turns.iter().flatten() {
        if let Some(before) = tr.angle_before_deg
            && (before.abs() / angle_deg - 1.0).abs() > 0.1
        {
            let why = match tr.clipped_at {
                // A turn angle before calibration exists for SI input only: rad/s.
                Some(v) => format!(
                    "the rate sits at {:.1}°/s (the gyroscope's range) during it: turn slower or \
                     record with a wider range",
                    v.to_degrees()
                ),
                None => "check --turn-angle and that the turn was whole".to_string(),
            };
            warn(
                NAME,
                &format!(
                    "the turn about {} integrates to {before:.1}° before calibration, not ±{angle_deg}°, \
                     and its scale is forced to fit: {why}",
                    tr.axis
                ),
            );
        }
    }
}

fn fit_positions(a: &FitArgs, path: &Path, output: &mut dyn Write) -> Result<()> {
    let mut r = TableReader::new(crate::cli::open(path)?, &ReadOptions::default())?;
    let (names, raw) = sensor_columns(r.headers());
    if names.len() < 3 || !names[0].starts_with("ax") {
        return Err(Error::input(format!(
            "{}: needs columns ax,ay,az (or ax_raw,ay_raw,az_raw); it has {}",
            path.display(),
            crate::error::NameList(r.headers())
        )));
    }
    let idx = r.require(&[&names[0], &names[1], &names[2]])?;
    let mut v = Vec::new();
    while r.read()? {
        v.push([r.f64(idx[0])?, r.f64(idx[1])?, r.f64(idx[2])?]);
    }
    let opts = options(a, raw)?;
    crate::document::write(&fit::from_positions(&v, &opts)?, output)
}
