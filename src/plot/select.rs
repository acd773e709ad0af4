//! Which columns of a table each kind of figure draws.

use crate::error::{Error, Result};
use crate::schema;

/// The kinds of figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum Kind {
    /// Trajectory in the horizontal plane (px, py).
    Xy,
    /// Trajectory in the x–z plane (px, pz).
    Xz,
    /// Trajectory in the y–z plane (py, pz).
    Yz,
    /// Columns against t.
    Time,
    /// Roll, pitch and yaw (degrees) of `t,qw,qx,qy,qz` against t, one panel each,
    /// the `--overlay` table's (the truth) drawn in the same panels.
    Attitude,
    /// `imu-noise hist` output: bars and the fitted normal.
    Hist,
    /// `imu-noise acf` output, with the ±1.96/√N band.
    Acf,
    /// `imu-noise psd` output, log–log.
    Psd,
    /// `imu-noise allan` output, log–log, with bounds and fitted lines when present.
    Allan,
    /// Any table, log–log: the first column against the others (or --columns), e.g.
    /// `imu-design --sweep n`.
    Loglog,
}

impl Kind {
    /// The kind's name (`xy`, `allan`).
    pub fn name(self) -> String {
        format!("{self:?}").to_lowercase()
    }
}

/// What the user asked to draw beyond a figure's own columns.
#[derive(Debug, Clone, Copy, Default)]
pub struct Selection<'a> {
    /// Columns to draw (time: default the ax … gz present; the noise figures: all).
    pub columns: Option<&'a [String]>,
    /// A 0/1 column shading a time series.
    pub shade: Option<&'a str>,
}

fn need(kind: Kind, wanted: &[&str], headers: &[String]) -> Result<()> {
    let missing: Vec<String> = wanted
        .iter()
        .filter(|w| !headers.iter().any(|h| h == *w))
        .map(|w| w.to_string())
        .collect();
    if missing.is_empty() {
        return Ok(());
    }
    Err(Error::FigureColumns {
        figure: kind.name().to_string(),
        missing,
        found: headers.to_vec(),
    })
}

/// The columns a figure of `kind` reads from a table with `headers`: the ones it needs
/// and the ones asked for, in the order it draws them.
pub fn columns_for(kind: Kind, headers: &[String], asked: &Selection) -> Result<Vec<String>> {
    let has = |n: &str| headers.iter().any(|h| h == n);
    let with_prefix = |p: &str| -> Vec<String> {
        headers
            .iter()
            .filter_map(|h| h.strip_prefix(p))
            .filter(|c| !c.ends_with("_lo") && !c.ends_with("_hi"))
            .map(str::to_string)
            .filter(|c| asked.columns.as_ref().is_none_or(|w| w.contains(c)))
            .collect()
    };
    let axes = |a: &str, b: &str| -> Result<Vec<String>> {
        need(kind, &[a, b], headers)?;
        Ok(vec![a.into(), b.into()])
    };
    let wanted: Vec<String> = match kind {
        Kind::Xy => axes("px", "py")?,
        Kind::Xz => axes("px", "pz")?,
        Kind::Yz => axes("py", "pz")?,
        Kind::Time => {
            need(kind, &["t"], headers)?;
            let cols = match &asked.columns {
                Some(c) => c.to_vec(),
                None => {
                    let imu: Vec<String> = schema::IMU6
                        .iter()
                        .filter(|c| has(c))
                        .map(|c| c.to_string())
                        .collect();
                    if imu.is_empty() {
                        headers.iter().filter(|h| *h != "t").cloned().collect()
                    } else {
                        imu
                    }
                }
            };
            let mut w = vec!["t".to_string()];
            w.extend(cols);
            if let Some(s) = &asked.shade {
                w.push(s.to_string());
            }
            let refs: Vec<&str> = w.iter().map(String::as_str).collect();
            need(kind, &refs, headers)?;
            w
        }
        Kind::Attitude => {
            let mut w = vec!["t".to_string()];
            w.extend(schema::QUAT.iter().map(|c| c.to_string()));
            let refs: Vec<&str> = w.iter().map(String::as_str).collect();
            need(kind, &refs, headers)?;
            w
        }
        Kind::Hist => {
            let cols = with_prefix("count_");
            if cols.is_empty() {
                need(kind, &["x_<col>", "count_<col>", "gauss_<col>"], headers)?;
            }
            cols.iter()
                .flat_map(|c| [format!("x_{c}"), format!("count_{c}"), format!("gauss_{c}")])
                .collect()
        }
        Kind::Loglog => {
            let first = headers
                .first()
                .cloned()
                .ok_or_else(|| Error::input("a table without columns"))?;
            let mut w = vec![first.clone()];
            match &asked.columns {
                Some(c) => w.extend(c.iter().filter(|c| **c != first).cloned()),
                None => w.extend(headers.iter().skip(1).cloned()),
            }
            let refs: Vec<&str> = w.iter().map(String::as_str).collect();
            need(kind, &refs, headers)?;
            w
        }
        Kind::Acf | Kind::Psd | Kind::Allan => {
            let (x, prefix) = match kind {
                Kind::Acf => ("lag", "acf_"),
                Kind::Psd => ("f", "psd_"),
                _ => ("tau", "adev_"),
            };
            let cols = with_prefix(prefix);
            if cols.is_empty() {
                need(kind, &[x, &format!("{prefix}<col>")], headers)?;
            }
            need(kind, &[x], headers)?;
            let mut w = vec![x.to_string()];
            for c in &cols {
                w.push(format!("{prefix}{c}"));
                for extra in [
                    format!("{prefix}{c}_lo"),
                    format!("{prefix}{c}_hi"),
                    format!("fit_{c}"),
                ] {
                    if has(&extra) {
                        w.push(extra);
                    }
                }
            }
            if kind == Kind::Acf && has("band") {
                w.push("band".into());
            }
            w
        }
    };
    Ok(wanted)
}
