//! What the REPL prints about tables and results, and its help.

use super::{COMMANDS, tools};
use crate::error::{Error, Result};
use crate::table::summary::summarize;
use crate::table::{ReadOptions, TableReader};

/// The numbers of a result, as written: a JSON object's numeric fields in order, or
/// the row count.
pub(super) fn numbers(out: &[u8]) -> Vec<(String, String)> {
    match serde_json::from_slice::<serde_json::Value>(out) {
        Ok(serde_json::Value::Object(map)) => {
            let mut v: Vec<(String, String)> = map
                .iter()
                .filter(|(_, x)| x.is_number())
                .map(|(k, x)| (k.clone(), x.to_string()))
                .collect();
            // imu-eval's headline numbers first.
            let rank = |k: &str| {
                ["rmse", "final_error", "max_error", "final_error_pct"]
                    .iter()
                    .position(|x| *x == k)
                    .unwrap_or(99)
            };
            v.sort_by_key(|(k, _)| rank(k));
            v
        }
        _ => vec![("rows".to_string(), shape(out).0.to_string())],
    }
}

/// Rows (lines after the header) and columns of a CSV table.
pub(super) fn shape(data: &[u8]) -> (usize, usize) {
    let mut lines = data
        .split(|&b| b == b'\n')
        .filter(|l| !l.is_empty() && l[0] != b'#');
    let cols = lines
        .next()
        .map_or(0, |h| h.iter().filter(|&&b| b == b',').count() + 1);
    (lines.count(), cols)
}

/// The first `n` rows and a per-column summary with units.
pub(super) fn show(data: &[u8], n: usize) -> Result<String> {
    let text = String::from_utf8_lossy(data);
    let mut s = String::new();
    for l in text.lines().filter(|l| !l.starts_with('#')).take(n + 1) {
        s.push_str(l);
        s.push('\n');
    }
    let mut r = TableReader::new(data, &ReadOptions::default())?;
    let (cols, rows) = summarize(&mut r)?;
    s.push_str(&format!(
        "{rows} rows\n{:<12} {:>8} {:>14} {:>14} {:>14}\n",
        "column", "unit", "min", "mean", "max"
    ));
    for c in &cols {
        let (name, unit) = (&c.name, c.unit.unwrap_or(""));
        if c.numbers == 0 {
            s.push_str(&format!("{name:<12} {unit:>8} {:>14}\n", "(text)"));
        } else {
            s.push_str(&format!(
                "{name:<12} {unit:>8} {:>14} {:>14} {:>14}\n",
                plain(c.min),
                plain(c.mean),
                plain(c.max)
            ));
        }
    }
    Ok(s)
}

/// A number for a column of figures: six significant digits in plain notation where
/// that stays short (1e-4 ≤ |v| < 1e7, or 0), scientific otherwise.
fn plain(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".to_string()
    } else if (1e-4..1e7).contains(&a) {
        let decimals = (5 - a.log10().floor() as i32).clamp(0, 9) as usize;
        format!("{v:.decimals$}")
    } else {
        format!("{v:.5e}")
    }
}

/// One line about a table just bound: rows, columns and the time it spans.
pub(super) fn bound(name: &str, data: &[u8]) -> String {
    let (rows, cols) = shape(data);
    let mut line = format!("{name}: {rows} rows, {cols} columns");
    let mut r = match TableReader::new(data, &ReadOptions::default()) {
        Ok(r) => r,
        Err(_) => return line,
    };
    if let Some(t) = r.column("t") {
        let (mut first, mut last) = (None, None);
        while let Ok(true) = r.read() {
            if let Ok(v) = r.f64(t) {
                first.get_or_insert(v);
                last = Some(v);
            }
        }
        if let (Some(a), Some(b)) = (first, last) {
            line.push_str(&format!(", t {a:.3} – {b:.3} s"));
        }
    }
    line
}

pub(super) fn help(topic: &str) -> Result<String> {
    if topic.is_empty() {
        let mut s = String::from("Commands:\n");
        for (_, text) in COMMANDS {
            s.push_str(&format!("  {text}\n"));
        }
        s.push_str("Tools (help TOOL for its flags):\n ");
        for t in tools::all() {
            s.push_str(&format!(" {}", t.name));
        }
        s.push('\n');
        return Ok(s);
    }
    let tool = tools::find(topic)
        .ok_or_else(|| Error::usage(format!("no tool {topic:?} (`help` lists them)")))?;
    Ok((tool.command)().render_long_help().to_string())
}
