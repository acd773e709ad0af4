//! Whole columns in memory, for the tools that need the whole series (noise, smoothing).

use std::io::{BufReader, Cursor, Read};

use super::fastload::{Plan, load_columns};
use super::header;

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
/// increase, or the error names the line. Comma-separated input is parsed on two
/// threads ([`fastload`](super::fastload)); other delimiters by the streaming reader.
pub fn load(input: impl Read, names: Option<&[String]>) -> Result<Series> {
    load_series(input, |headers| choose(headers, names))
}

/// [`load`] with the data columns picked from the header by `select` (`t` is added).
pub fn load_series(
    input: impl Read,
    select: impl FnOnce(&[String]) -> Result<Vec<String>>,
) -> Result<Series> {
    let (names, mut columns, header_line) = load_selected(input, |headers| {
        let mut wanted = vec![schema::T.to_string()];
        wanted.extend(select(headers)?);
        Ok(wanted)
    })?;
    let t = columns.remove(0);
    if let Some(k) = (1..t.len()).find(|&k| t[k] <= t[k - 1]) {
        // The line counts data rows after the header; blank lines in between would
        // shift it (canonical tables have none).
        return Err(Error::NotIncreasing {
            line: header_line + 1 + k as u64,
            column: schema::T.to_string(),
            value: t[k].to_string(),
            previous: t[k - 1],
        });
    }
    finish(t, names[1..].to_vec(), columns)
}

/// Reads the columns that `select` picks from the header into memory, as f64; returns
/// their names, their values and the header's line number.
pub fn load_selected(
    input: impl Read,
    select: impl FnOnce(&[String]) -> Result<Vec<String>>,
) -> Result<(Vec<String>, Vec<Vec<f64>>, u64)> {
    let mut buffered = BufReader::with_capacity(1 << 16, input);
    let Some((header, skipped)) = header::first_line(&mut buffered, false)? else {
        return Err(Error::input("empty input: expected a CSV header line"));
    };
    let header_line = skipped + 1;
    let comma = header.contains(&b',') || !(header.contains(&b';') || header.contains(&b'\t'));
    // The streaming reader handles quotes, other delimiters and CR-only line ends.
    if !comma || header.contains(&b'"') || header::cr_only(&header) {
        let replay = Cursor::new(header).chain(buffered);
        let (names, data) = load_streaming(replay, skipped, select)?;
        return Ok((names, data, header_line));
    }
    // The line end is trimmed with the last name.
    let headers = header::names(header.split(|&b| b == b','));
    header::unique(&headers)?;
    let names = select(&headers)?;
    let mut slots = vec![None; headers.len()];
    let mut missing = Vec::new();
    for (k, name) in names.iter().enumerate() {
        match headers.iter().position(|h| h == name) {
            Some(i) => slots[i] = Some(k),
            None => missing.push(name.clone()),
        }
    }
    if !missing.is_empty() {
        return Err(missing_columns(&missing, &headers));
    }
    let plan = Plan {
        headers,
        slots,
        outputs: names.len(),
        header_line,
    };
    let columns = load_columns(&mut buffered, &plan)?;
    Ok((names, columns, header_line))
}

fn choose(headers: &[String], names: Option<&[String]>) -> Result<Vec<String>> {
    match names {
        Some(n) => Ok(n.to_vec()),
        None => {
            let found = present_imu_columns(headers);
            if found.is_empty() {
                return Err(Error::NoInertialColumns {
                    found: headers.to_vec(),
                });
            }
            Ok(found)
        }
    }
}

fn missing_columns(missing: &[String], headers: &[String]) -> Error {
    Error::input(format!(
        "missing column{} {}; the input has {}",
        if missing.len() > 1 { "s" } else { "" },
        crate::error::NameList(missing),
        crate::error::NameList(headers)
    ))
}

fn finish(t: Vec<f64>, names: Vec<String>, data: Vec<Vec<f64>>) -> Result<Series> {
    if t.is_empty() {
        return Err(Error::input("no data rows after the header"));
    }
    Ok(Series { t, names, data })
}

/// The same as [`load_selected`] through the streaming reader (any delimiter, quoted headers).
fn load_streaming(
    input: impl Read,
    skipped: u64,
    select: impl FnOnce(&[String]) -> Result<Vec<String>>,
) -> Result<(Vec<String>, Vec<Vec<f64>>)> {
    let mut r = TableReader::new(input, &ReadOptions::default())?.skipping(skipped);
    let names = select(r.headers())?;
    let wanted: Vec<&str> = names.iter().map(String::as_str).collect();
    let idx = r.require(&wanted)?;
    let mut data = vec![Vec::new(); names.len()];
    while r.read()? {
        for (k, &i) in idx.iter().enumerate() {
            data[k].push(r.f64(i)?);
        }
    }
    Ok((names, data))
}

/// The inertial columns present in a header (`ax` … `gz`), in canonical order.
pub fn present_imu_columns(headers: &[String]) -> Vec<String> {
    schema::IMU6
        .iter()
        .filter(|c| headers.iter().any(|h| h == *c))
        .map(|c| c.to_string())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn big_table(rows: usize, bad_line: Option<usize>) -> String {
        let mut s = String::from("# comment\nt,ax,note,gz\n");
        for i in 0..rows {
            let line = 3 + i;
            if Some(line) == bad_line {
                s.push_str(&format!("{},1.2.3,x,0\n", i as f64 * 0.005));
            } else {
                s.push_str(&format!(
                    "{},{},\"a, b\",{}\r\n",
                    i as f64 * 0.005,
                    (i % 17) as f64 * 0.25,
                    -(i as f64)
                ));
            }
        }
        s
    }

    #[test]
    fn the_two_thread_loader_equals_the_streaming_one() {
        let text = big_table(300_000, None);
        let names = vec!["gz".to_string(), "ax".to_string()];
        let fast = load(text.as_bytes(), Some(&names)).unwrap();
        let (_, slow) = load_streaming(text.as_bytes(), 0, |_| {
            Ok(vec!["t".into(), "gz".into(), "ax".into()])
        })
        .unwrap();
        assert_eq!(fast.t, slow[0]);
        assert_eq!(fast.data, slow[1..]);
        assert_eq!(fast.data[0][299_999], -299_999.0);
    }

    #[test]
    fn errors_name_the_line_across_blocks() {
        // Far past the first 4 MB block.
        let text = big_table(300_000, Some(250_000));
        let e = load(text.as_bytes(), None).unwrap_err().to_string();
        assert_eq!(e, "line 250000, column \"ax\": \"1.2.3\" is not a number");
        let ragged = "t,ax\n0,1\n0.1,2,3\n";
        let e = load(ragged.as_bytes(), None).unwrap_err().to_string();
        assert_eq!(e, "line 3: has 3 fields, the header has 2");
        let back = "t,ax\n0,1\n0.1,2\n\n0.1,3\n";
        let e = load(back.as_bytes(), None).unwrap_err().to_string();
        assert!(e.contains("does not increase"), "{e}");
    }
}
