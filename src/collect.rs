//! Many reports into one table: imukit's JSON documents (any `imukit.*.v1`) flattened
//! into rows whose columns are JSON paths, with labels parsed from the file's path.
//!
//! ```
//! use imukit::collect::{Collection, flatten, labels};
//!
//! let doc: serde_json::Value =
//!     serde_json::json!({"format": "imukit.eval.v1", "rmse": 0.01, "gx": {"white": 2e-4}});
//! assert_eq!(
//!     flatten(&doc),
//!     vec![
//!         ("format".to_string(), "imukit.eval.v1".to_string()),
//!         ("gx.white".to_string(), "0.0002".to_string()),
//!         ("rmse".to_string(), "0.01".to_string()),
//!     ]
//! );
//! assert_eq!(
//!     labels("study/subject=03/session=2/eval.json"),
//!     vec![("subject".to_string(), "03".to_string()), ("session".to_string(), "2".to_string())]
//! );
//! let mut c = Collection::default();
//! c.add("subject=03/eval.json", &doc);
//! c.add("subject=04/eval.json", &serde_json::json!({"rmse": 0.02}));
//! assert_eq!(c.columns(), ["source", "subject", "format", "gx.white", "rmse"]);
//! assert_eq!(c.rows()[1], ["subject=04/eval.json", "04", "", "", "0.02"]);
//! ```

use std::collections::HashMap;

use serde_json::Value;

/// A JSON value flattened to `(path, text)` pairs: objects by key in key order
/// (`a.b`), arrays by index (`a.0`); numbers as JSON writes them, strings as they are,
/// booleans `true`/`false`, null as an empty text; an empty object or array gives
/// nothing.
pub fn flatten(value: &Value) -> Vec<(String, String)> {
    let mut out = Vec::new();
    walk(value, String::new(), &mut out);
    out
}

fn walk(value: &Value, path: String, out: &mut Vec<(String, String)>) {
    let join = |key: &str| {
        if path.is_empty() {
            key.to_string()
        } else {
            format!("{path}.{key}")
        }
    };
    match value {
        Value::Object(map) => {
            for (k, v) in map {
                walk(v, join(k), out);
            }
        }
        Value::Array(items) => {
            for (i, v) in items.iter().enumerate() {
                walk(v, join(&i.to_string()), out);
            }
        }
        Value::Null => out.push((path, String::new())),
        Value::Bool(b) => out.push((path, b.to_string())),
        Value::Number(n) => out.push((path, n.to_string())),
        Value::String(s) => out.push((path, s.clone())),
    }
}

/// The `key=value` components of a path (Hive-style partitions: `subject=03/session=2/`),
/// in order; a file name's stem counts too (`run=4.json`).
pub fn labels(path: &str) -> Vec<(String, String)> {
    let parts: Vec<&str> = path.split(['/', '\\']).collect();
    let last = parts.len().saturating_sub(1);
    parts
        .iter()
        .enumerate()
        .filter_map(|(i, part)| {
            let part = if i == last {
                part.rsplit_once('.').map_or(*part, |(stem, _)| stem)
            } else {
                part
            };
            let (k, v) = part.split_once('=')?;
            (!k.is_empty()).then(|| (k.to_string(), v.to_string()))
        })
        .collect()
}

/// One report: its source, and its label and field values by column index.
type Report = (String, Vec<(usize, String)>, Vec<(usize, String)>);

/// Rows of flattened reports under one header: `source`, the label columns in the
/// order they are first seen, then the JSON paths in the order they are first seen.
/// A field a report lacks is empty, never shifted.
#[derive(Debug, Clone, Default)]
pub struct Collection {
    label_names: Vec<String>,
    field_names: Vec<String>,
    label_index: HashMap<String, usize>,
    field_index: HashMap<String, usize>,
    rows: Vec<Report>,
}

impl Collection {
    /// Adds the report `doc` read from `source` (its path, which gives the labels).
    pub fn add(&mut self, source: &str, doc: &Value) {
        let labels = labels(source)
            .into_iter()
            .map(|(k, v)| (slot(&mut self.label_names, &mut self.label_index, k), v))
            .collect();
        let fields = flatten(doc)
            .into_iter()
            .map(|(k, v)| (slot(&mut self.field_names, &mut self.field_index, k), v))
            .collect();
        self.rows.push((source.to_string(), labels, fields));
    }

    /// The header.
    pub fn columns(&self) -> Vec<String> {
        let mut h = vec!["source".to_string()];
        h.extend(self.label_names.iter().cloned());
        h.extend(self.field_names.iter().cloned());
        h
    }

    /// The rows, each as long as the header.
    pub fn rows(&self) -> Vec<Vec<String>> {
        let (nl, nf) = (self.label_names.len(), self.field_names.len());
        self.rows
            .iter()
            .map(|(source, labels, fields)| {
                let mut row = vec![String::new(); 1 + nl + nf];
                row[0] = source.clone();
                for (i, v) in labels {
                    row[1 + i] = v.clone();
                }
                for (i, v) in fields {
                    row[1 + nl + i] = v.clone();
                }
                row
            })
            .collect()
    }

    /// The number of reports added.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// True when no report was added.
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }
}

/// The index of column `name`, added at the end when new.
fn slot(names: &mut Vec<String>, index: &mut HashMap<String, usize>, name: String) -> usize {
    *index.entry(name).or_insert_with_key(|k| {
        names.push(k.clone());
        names.len() - 1
    })
}
