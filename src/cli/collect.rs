//! `imu-collect`: many JSON reports into one CSV table.

use std::io::{BufRead, BufReader, Read, Write};
use std::path::{Path, PathBuf};

use clap::Parser;

use super::Tool;
use crate::collect::Collection;
use crate::error::{Error, Result};
use crate::table::TableWriter;

const NAME: &str = "imu-collect";

const EXAMPLES: &str = "\
Examples:
  # One row per recording of a study laid out as data/subject=NN/session=M/:
  imu-collect out/subject=*/session=*/eval.json > table.csv

  # Only the noise reports of a folder of mixed reports, the names from find:
  find out -name '*.json' | imu-collect --format noise > noise.csv";

/// Flatten imukit's JSON reports into one CSV table, one row per report.
///
/// Columns: `source` (the file's path as given), the `key=value` components of that
/// path as columns of their own (`subject=03/session=2/eval.json` gives `subject` 03 and
/// `session` 2), then every value of the report named by its JSON path (`rmse`,
/// `gx.white_density`, `O.0`), objects in key order. A value a report lacks is an empty
/// cell; columns appear in the order they are first met, the reports being read in the
/// order of their paths (sorted), so the same files give the same table whatever order
/// the shell lists them in. `--format` keeps one kind of document (`eval`, or the whole
/// `imukit.eval.v1`) and says how many others it left out. Without FILE arguments the
/// paths are read from standard input, one per line.
#[derive(Debug, Clone, Parser)]
#[command(name = NAME, version, after_help = EXAMPLES)]
pub struct Args {
    /// The reports (JSON); none: their paths on standard input, one per line.
    #[arg(value_name = "REPORT")]
    pub files: Vec<PathBuf>,
    /// Keep only documents of this kind (`eval` or `imukit.eval.v1`).
    #[arg(long, value_name = "KIND")]
    pub format: Option<String>,
    /// Write the table here instead of standard output.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

impl Tool for Args {
    const NAME: &'static str = NAME;

    fn input_path(&self) -> Option<&Path> {
        None
    }

    fn output_path(&self) -> Option<&Path> {
        self.output.as_deref()
    }

    fn other_inputs(&self) -> Vec<&Path> {
        self.files.iter().map(PathBuf::as_path).collect()
    }

    fn run(&self, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
        run(self, input, output)
    }
}

/// Whether a document's `format` is the kind asked for.
fn is_kind(doc: &serde_json::Value, kind: &str) -> bool {
    let Some(f) = doc.get("format").and_then(serde_json::Value::as_str) else {
        return false;
    };
    f == kind || f.strip_prefix("imukit.").and_then(|r| r.split('.').next()) == Some(kind)
}

/// Runs `imu-collect`.
pub fn run(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    let mut paths: Vec<PathBuf> = if args.files.is_empty() {
        let mut v = Vec::new();
        for line in BufReader::new(input).lines() {
            let line = line.map_err(|e| Error::io("reading the report names", e))?;
            let line = line.trim();
            if !line.is_empty() {
                v.push(PathBuf::from(line));
            }
        }
        v
    } else {
        args.files.clone()
    };
    if paths.is_empty() {
        return Err(Error::input(
            "no reports: give their files, or their names on standard input",
        ));
    }
    paths.sort();
    let mut c = Collection::default();
    let mut skipped = 0usize;
    for p in &paths {
        let text = super::read_text(p)?;
        let doc: serde_json::Value = serde_json::from_str(&text)
            .map_err(|e| Error::input(format!("{}: not JSON: {e}", p.display())))?;
        if !doc.is_object() {
            return Err(Error::input(format!(
                "{}: not a report (a JSON object)",
                p.display()
            )));
        }
        if let Some(kind) = &args.format
            && !is_kind(&doc, kind)
        {
            skipped += 1;
            continue;
        }
        c.add(&p.to_string_lossy(), &doc);
    }
    if skipped > 0 {
        super::note(
            NAME,
            &format!(
                "{skipped} of {} reports are not {} and are left out",
                paths.len(),
                args.format.as_deref().unwrap_or_default()
            ),
        );
    }
    if c.is_empty() {
        return Err(Error::input(format!(
            "none of the {} reports is {}",
            paths.len(),
            args.format.as_deref().unwrap_or_default()
        )));
    }
    let mut w = TableWriter::new(output, None);
    w.header(&c.columns())?;
    for row in c.rows() {
        for cell in &row {
            w.text(cell.as_bytes());
        }
        w.end_row()?;
    }
    w.flush()
}
