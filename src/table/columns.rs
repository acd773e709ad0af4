//! Whole columns in memory, for the tools that need the whole series (noise, smoothing).

use std::io::Read;

use super::reader::{ReadOptions, TableReader};
use crate::error::{Error, Result};
use crate::schema;

/// Named f64 columns with the time column apart.
#[derive(Debug, Clone, Default)]
pub struct Series {
    /// Time, s, strictly increasing.
    pub t: Vec<f64>,
    /// Names of the data columns.
    pub names: Vec<String>,
    /// One vector per name.
    pub data: Vec<Vec<f64>>,
}

/// Reads `t` and the columns `names` (all of them must exist; `None`: the inertial
/// columns present) into memory; every value must be a finite number and t must
/// increase, or the error names the line.
pub fn load(input: impl Read, names: Option<&[String]>) -> Result<Series> {
    let mut r = TableReader::new(input, &ReadOptions::default())?;
    let names = match names {
        Some(n) => n.to_vec(),
        None => {
            let found = present_imu_columns(r.headers());
            if found.is_empty() {
                return Err(Error::input(format!(
                    "no inertial columns (ax … gz) in the input: name them with --columns; it has {}",
                    crate::error::NameList(r.headers())
                )));
            }
            found
        }
    };
    let names = &names[..];
    let mut wanted: Vec<&str> = vec![schema::T];
    wanted.extend(names.iter().map(String::as_str));
    let idx = r.require(&wanted)?;
    let mut s = Series {
        t: Vec::new(),
        names: names.to_vec(),
        data: vec![Vec::new(); names.len()],
    };
    while r.read()? {
        let t = r.f64(idx[0])?;
        if let Some(&prev) = s.t.last()
            && t <= prev
        {
            return Err(r.field_error(
                    idx[0],
                    &format!("does not increase from the previous time {prev} s (sort it, or drop duplicates with imu-capture --dedup)"),
                ));
        }
        s.t.push(t);
        for (k, &i) in idx[1..].iter().enumerate() {
            s.data[k].push(r.f64(i)?);
        }
    }
    if s.t.is_empty() {
        return Err(Error::input("no data rows after the header"));
    }
    Ok(s)
}

/// The inertial columns present in a header (`ax` … `gz`), in canonical order.
pub fn present_imu_columns(headers: &[String]) -> Vec<String> {
    schema::IMU6
        .iter()
        .filter(|c| headers.iter().any(|h| h == *c))
        .map(|c| c.to_string())
        .collect()
}
