//! Detected events against a truth list (`imu-sim --truth-events`): per kind, matching
//! one to one — point events (a tap: start = end in the truth) by the nearest start
//! within a tolerance, spans (vibration, free fall, …) by the largest overlap — then
//! precision, recall and the parameter errors of the matched pairs.

use std::io::Read;

use serde::Serialize;

use crate::error::{Error, Result};

/// One event of either list.
#[derive(Debug, Clone, PartialEq)]
pub struct Span {
    /// Kind (`tap`, `vibration`, `free_fall`, …).
    pub kind: String,
    /// Start, s.
    pub start: f64,
    /// End, s.
    pub end: f64,
    /// Frequency, Hz, where the list has one.
    pub frequency: Option<f64>,
}

/// Reads a list with columns `kind,start,end` (and optionally `frequency`; other
/// columns are ignored); `what` names it in errors.
pub fn load(input: impl Read, what: &str) -> Result<Vec<Span>> {
    let mut r = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .from_reader(input);
    let header = r
        .headers()
        .map_err(|e| Error::input(format!("{what}: {e}")))?
        .clone();
    let col = |name: &str| header.iter().position(|h| h == name);
    let (Some(k), Some(s), Some(e)) = (col("kind"), col("start"), col("end")) else {
        return Err(Error::input(format!(
            "{what}: an event list needs columns kind, start, end; it has {:?}",
            header.iter().collect::<Vec<_>>()
        )));
    };
    let f = col("frequency");
    let mut out = Vec::new();
    for (i, row) in r.records().enumerate() {
        let row = row.map_err(|e| Error::input(format!("{what}: {e}")))?;
        let num = |j: usize| -> Result<f64> {
            let text = row.get(j).unwrap_or("");
            text.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    Error::input(format!("{what}, row {}: {:?} is not a number", i + 2, text))
                })
        };
        out.push(Span {
            kind: row.get(k).unwrap_or("").to_string(),
            start: num(s)?,
            end: num(e)?,
            frequency: f
                .and_then(|j| row.get(j)?.trim().parse().ok())
                .filter(|v: &f64| *v > 0.0),
        });
    }
    Ok(out)
}

/// The scores of one kind.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct KindScore {
    /// The kind.
    pub kind: String,
    /// Events of the kind in the truth.
    pub truth: usize,
    /// Events of the kind found.
    pub found: usize,
    /// Pairs matched.
    pub matched: usize,
    /// matched / found (1 when nothing was found).
    pub precision: f64,
    /// matched / truth.
    pub recall: f64,
    /// Largest |start error| of a matched pair, s.
    pub start_error_max: Option<f64>,
    /// Largest |duration error| of a matched span, s.
    pub duration_error_max: Option<f64>,
    /// Largest |frequency error| / frequency of a matched pair.
    pub frequency_error_max: Option<f64>,
}

/// The report (`imukit.events-eval.v1`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    /// Schema name.
    pub schema: &'static str,
    /// Tolerance of point events, s.
    pub tolerance: f64,
    /// Per kind of the truth.
    pub kinds: Vec<KindScore>,
}

/// Scores `found` against `truth`, point events within `tolerance` s.
pub fn compare(truth: &[Span], found: &[Span], tolerance: f64) -> Report {
    let mut kinds: Vec<&str> = Vec::new();
    for s in truth {
        if !kinds.contains(&s.kind.as_str()) {
            kinds.push(&s.kind);
        }
    }
    let kinds = kinds
        .into_iter()
        .map(|kind| {
            let t: Vec<&Span> = truth.iter().filter(|s| s.kind == kind).collect();
            let f: Vec<&Span> = found.iter().filter(|s| s.kind == kind).collect();
            let point = t.iter().all(|s| s.end == s.start);
            let pairs = if point {
                match_points(&t, &f, tolerance)
            } else {
                match_spans(&t, &f)
            };
            let max = |v: Vec<f64>| {
                v.into_iter()
                    .fold(None, |m: Option<f64>, x| Some(m.map_or(x, |m| m.max(x))))
            };
            KindScore {
                kind: kind.to_string(),
                truth: t.len(),
                found: f.len(),
                matched: pairs.len(),
                precision: if f.is_empty() {
                    1.0
                } else {
                    pairs.len() as f64 / f.len() as f64
                },
                recall: if t.is_empty() {
                    1.0
                } else {
                    pairs.len() as f64 / t.len() as f64
                },
                start_error_max: max(pairs
                    .iter()
                    .map(|(a, b)| (a.start - b.start).abs())
                    .collect()),
                duration_error_max: if point {
                    None
                } else {
                    max(pairs
                        .iter()
                        .map(|(a, b)| ((a.end - a.start) - (b.end - b.start)).abs())
                        .collect())
                },
                frequency_error_max: max(pairs
                    .iter()
                    .filter_map(|(a, b)| Some((b.frequency? / a.frequency? - 1.0).abs()))
                    .collect()),
            }
        })
        .collect();
    Report {
        schema: "imukit.events-eval.v1",
        tolerance,
        kinds,
    }
}

/// One-to-one pairs of points, the closest pairs first, within `tolerance`.
fn match_points<'a>(
    truth: &[&'a Span],
    found: &[&'a Span],
    tolerance: f64,
) -> Vec<(&'a Span, &'a Span)> {
    let mut candidates: Vec<(f64, usize, usize)> = Vec::new();
    for (i, a) in truth.iter().enumerate() {
        for (j, b) in found.iter().enumerate() {
            let d = (a.start - b.start).abs();
            if d <= tolerance {
                candidates.push((d, i, j));
            }
        }
    }
    greedy(candidates, truth, found, f64::total_cmp)
}

/// One-to-one pairs of spans, the largest overlaps first.
fn match_spans<'a>(truth: &[&'a Span], found: &[&'a Span]) -> Vec<(&'a Span, &'a Span)> {
    let mut candidates: Vec<(f64, usize, usize)> = Vec::new();
    for (i, a) in truth.iter().enumerate() {
        for (j, b) in found.iter().enumerate() {
            let overlap = a.end.min(b.end) - a.start.max(b.start);
            if overlap > 0.0 {
                candidates.push((overlap, i, j));
            }
        }
    }
    greedy(candidates, truth, found, |a, b| b.total_cmp(a))
}

fn greedy<'a>(
    mut candidates: Vec<(f64, usize, usize)>,
    truth: &[&'a Span],
    found: &[&'a Span],
    order: impl Fn(&f64, &f64) -> std::cmp::Ordering,
) -> Vec<(&'a Span, &'a Span)> {
    candidates.sort_by(|a, b| order(&a.0, &b.0));
    let (mut used_t, mut used_f) = (vec![false; truth.len()], vec![false; found.len()]);
    let mut pairs = Vec::new();
    for (_, i, j) in candidates {
        if !used_t[i] && !used_f[j] {
            used_t[i] = true;
            used_f[j] = true;
            pairs.push((truth[i], found[j]));
        }
    }
    pairs
}

#[cfg(test)]
mod tests {
    use super::*;

    fn span(kind: &str, start: f64, end: f64) -> Span {
        Span {
            kind: kind.into(),
            start,
            end,
            frequency: None,
        }
    }

    #[test]
    fn points_and_spans_match_one_to_one() {
        let truth = [
            span("tap", 1.0, 1.0),
            span("tap", 2.0, 2.0),
            span("free_fall", 5.0, 5.3),
        ];
        let found = [
            span("tap", 1.004, 1.004),
            span("tap", 1.006, 1.006),
            span("tap", 2.2, 2.2),
            span("free_fall", 4.99, 5.305),
        ];
        let r = compare(&truth, &found, 0.05);
        let tap = &r.kinds[0];
        assert_eq!((tap.truth, tap.found, tap.matched), (2, 3, 1));
        assert!((tap.start_error_max.unwrap() - 0.004).abs() < 1e-12);
        let fall = &r.kinds[1];
        assert_eq!(fall.matched, 1);
        assert!((fall.duration_error_max.unwrap() - 0.015).abs() < 1e-12);
    }
}
