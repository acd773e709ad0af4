//! `imu`: an interactive shell over the tools, for experiments.
//!
//! Every command is one of the tools, run in-process on in-memory tables through the
//! same `Args` and `run` as the binaries ([`crate::cli::run_on`]), so a pipeline here
//! writes the bytes the same pipeline of binaries writes in a shell.

mod complete;
pub mod line;
mod show;
mod sweep;
pub mod tools;

use std::collections::BTreeMap;
use std::io::{BufRead, IsTerminal, Read, Write};
use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::Parser;

use super::Tool;
use crate::error::{Error, Result};
use show::{help, shape, show};

const NAME: &str = "imu";

const EXAMPLES: &str = "\
Examples:
  imu                         # interactive: history, Ctrl-R, Tab completion
  imu experiment.imu          # run a script of the same commands
  imu < experiment.imu        # the same from standard input, without prompts

A session:
  sq = sim square --truth truth.csv
  load truth.csv as truth
  w = sq | est --model quad -n 5 | detect --detector aided --window 0.2 | integrate --zupt
  w | eval truth
  w | svg --plot xy --overlay truth > fig.svg
  sweep est --model const -n 2..47:5 on sq | integrate --init-rest 1.5 | eval truth
  :time sq | integrate --zupt --smooth
  show w 3";

/// The REPL's own commands, for `help` and completion.
pub const COMMANDS: [(&str, &str); 10] = [
    (
        "load",
        "load FILE [as NAME]      read a table (NAME: the file's stem)",
    ),
    ("save", "save NAME FILE           write a table"),
    (
        "tables",
        "tables                   the tables, with rows and columns",
    ),
    (
        "show",
        "show NAME [N]            the first N rows (5) and a summary per column",
    ),
    ("drop", "drop NAME                forget a table"),
    (
        "help",
        "help [TOOL]              this text, or the tool's own help",
    ),
    (
        "sweep",
        "sweep TOOL … A..B[:S] … on TABLE [| …]   the pipeline for each value, one row each",
    ),
    (
        ":time",
        ":time PIPELINE           wall time and rows per second (result kept if bound or written)",
    ),
    (
        "quit",
        "quit                     end the session (also Ctrl-D)",
    ),
    (
        "=",
        "[NAME =] TABLE|TOOL … | TOOL … [> FILE]   a pipeline; = binds, > writes",
    ),
];

/// An interactive shell over imukit's tools.
///
/// Commands: `load FILE [as NAME]`, `save NAME FILE`, `tables`, `show NAME [N]`,
/// `drop NAME`, `help [TOOL]`, `:time PIPELINE`, `sweep …`, `quit`, and pipelines
/// `[NAME =] SOURCE | TOOL ARGS | … [> FILE]`, where SOURCE is a table or a tool that
/// reads nothing (`sim square`), TOOL is any imu-* tool without its prefix, and ARGS
/// are the binary's own flags. A table's name where a tool takes a file (`eval truth`,
/// `svg --overlay truth`) stands for that table. `sweep` runs the pipeline once for
/// each value of the one `A..B[:STEP]` argument and prints one row per value: the
/// numbers of a JSON result (imu-eval's RMSE, final error …), else the row count.
/// An error prints one line and keeps the session. History is kept in the user's data
/// directory (imukit/history.txt); Tab completes commands, tools, their flags, tables
/// and file names.
///
/// With a SCRIPT, or with a standard input that is not a terminal, the commands are
/// read from it without prompts; the exit status is 1 if any command failed.
#[derive(Debug, Clone, Parser)]
#[command(name = NAME, version, after_help = EXAMPLES)]
pub struct Args {
    /// A script of commands (one per line, `#` comments).
    #[arg(value_name = "SCRIPT")]
    pub script: Option<PathBuf>,
}

impl Tool for Args {
    const NAME: &'static str = NAME;

    fn run(&self, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
        run(self, input, output)
    }
}

/// A session: the tables and a folder where tables become files for tools.
pub struct Session {
    tables: BTreeMap<String, Vec<u8>>,
    /// Private (0700, an unpredictable name made by mkdir, so no link is followed),
    /// made when first needed and removed with the session.
    scratch: std::cell::RefCell<Option<tempfile::TempDir>>,
    /// At a terminal: binding a table prints a line about it.
    interactive: bool,
}

impl Default for Session {
    fn default() -> Self {
        Self::new()
    }
}

/// What a statement asks of the loop.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Flow {
    /// Go on.
    Continue,
    /// End the session.
    Quit,
}

impl Session {
    /// Whether the session runs at a terminal (binding then prints one line: rows,
    /// columns, time span).
    pub fn set_interactive(&mut self, on: bool) {
        self.interactive = on;
    }

    /// An empty session.
    pub fn new() -> Session {
        Session {
            tables: BTreeMap::new(),
            scratch: std::cell::RefCell::new(None),
            interactive: false,
        }
    }

    /// The table names.
    pub fn names(&self) -> Vec<String> {
        self.tables.keys().cloned().collect()
    }

    /// Runs one line, writing what it prints to `out`.
    pub fn execute(&mut self, text: &str, out: &mut dyn Write) -> Result<Flow> {
        let text = text.trim();
        if text.is_empty() || text.starts_with('#') {
            return Ok(Flow::Continue);
        }
        let first = text.split_whitespace().next().unwrap_or_default();
        let rest = text[first.len()..].trim();
        let write = |out: &mut dyn Write, s: &str| {
            out.write_all(s.as_bytes())
                .map_err(|e| Error::io("writing output", e))
        };
        match first {
            "quit" | "exit" => return Ok(Flow::Quit),
            "load" => self.load(&line::words(rest)?)?,
            "save" => {
                let w = line::words(rest)?;
                let [name, file] = &w[..] else {
                    return Err(Error::usage("save NAME FILE"));
                };
                crate::cli::output::write_file(Path::new(file), self.table(name)?)?;
            }
            "tables" => {
                let mut s = String::new();
                for (name, data) in &self.tables {
                    let (rows, cols) = shape(data);
                    s.push_str(&format!("{name}\t{rows} rows\t{cols} columns\n"));
                }
                write(out, &s)?;
            }
            "show" => {
                let w = line::words(rest)?;
                let (name, n) = match &w[..] {
                    [name] => (name, 5),
                    [name, n] => (
                        name,
                        n.parse()
                            .map_err(|_| Error::usage(format!("show NAME [N], not N = {n:?}")))?,
                    ),
                    _ => return Err(Error::usage("show NAME [N]")),
                };
                write(out, &show(self.table(name)?, n)?)?;
            }
            "drop" => {
                let w = line::words(rest)?;
                for name in &w {
                    self.tables
                        .remove(name)
                        .ok_or_else(|| Error::usage(format!("no table {name:?}")))?;
                }
            }
            "help" => write(out, &help(rest)?)?,
            ":time" => {
                let start = Instant::now();
                let p = line::pipeline(rest)?;
                let rows_in = p
                    .stages
                    .first()
                    .filter(|s| s.len() == 1)
                    .and_then(|s| self.tables.get(&s[0]))
                    .map(|d| shape(d).0);
                let result = self.run_pipeline(&p.stages)?;
                let secs = start.elapsed().as_secs_f64();
                let rows = rows_in.unwrap_or_else(|| shape(&result).0);
                // The result is kept only when bound or written; timing is the point.
                if p.bind.is_some() || p.redirect.is_some() {
                    self.deliver(&p, result, out)?;
                }
                write(
                    out,
                    &format!(
                        "time: {secs:.3} s, {rows} rows, {:.0} rows/s\n",
                        rows as f64 / secs.max(1e-9)
                    ),
                )?;
            }
            "sweep" => {
                let p = line::pipeline(text)?;
                let table = self.sweep(&p.stages)?;
                self.deliver(&p, table, out)?;
            }
            _ => {
                let p = line::pipeline(text)?;
                let result = self.run_pipeline(&p.stages)?;
                self.deliver(&p, result, out)?;
            }
        }
        Ok(Flow::Continue)
    }

    /// Binds, writes or prints a pipeline's result.
    fn deliver(&mut self, p: &line::Pipeline, result: Vec<u8>, out: &mut dyn Write) -> Result<()> {
        if let Some(name) = &p.bind {
            if self.interactive {
                writeln!(out, "{}", show::bound(name, &result))
                    .map_err(|e| Error::io("writing output", e))?;
            }
            self.tables.insert(name.clone(), result);
        } else if let Some(file) = &p.redirect {
            crate::cli::output::write_file(Path::new(file), &result)?;
        } else {
            out.write_all(&result)
                .map_err(|e| Error::io("writing output", e))?;
        }
        Ok(())
    }

    fn table(&self, name: &str) -> Result<&[u8]> {
        self.tables
            .get(name)
            .map(Vec::as_slice)
            .ok_or_else(|| Error::usage(format!("no table {name:?} (`tables` lists them)")))
    }

    fn load(&mut self, w: &[String]) -> Result<()> {
        let (file, name) = match w {
            [file] => {
                let stem = Path::new(file)
                    .file_stem()
                    .and_then(|s| s.to_str())
                    .unwrap_or("table")
                    .to_string();
                (file, stem)
            }
            [file, as_, name] if as_ == "as" => (file, name.clone()),
            _ => return Err(Error::usage("load FILE [as NAME]")),
        };
        if !line::is_name(&name) {
            return Err(Error::usage(format!("{name:?} is not a table name")));
        }
        let data = std::fs::read(file).map_err(|e| Error::io(format!("cannot open {file}"), e))?;
        self.tables.insert(name, data);
        Ok(())
    }

    /// A file holding table `name`, for a tool that takes a file.
    fn as_file(&self, name: &str) -> Result<String> {
        let mut scratch = self.scratch.borrow_mut();
        if scratch.is_none() {
            let mut builder = tempfile::Builder::new();
            builder.prefix("imukit-repl-");
            #[cfg(unix)]
            {
                use std::os::unix::fs::PermissionsExt;
                builder.permissions(std::fs::Permissions::from_mode(0o700));
            }
            let dir = builder
                .tempdir()
                .map_err(|e| Error::io("cannot create the session's scratch folder", e))?;
            *scratch = Some(dir);
        }
        let dir = scratch.as_ref().expect("made above").path();
        let path = dir.join(format!("{name}.csv"));
        crate::cli::output::write_file(&path, self.table(name)?)?;
        Ok(path.to_string_lossy().into_owned())
    }

    /// Runs the stages, each on the previous one's output.
    pub fn run_pipeline(&self, stages: &[Vec<String>]) -> Result<Vec<u8>> {
        let mut data: Vec<u8> = Vec::new();
        for (i, stage) in stages.iter().enumerate() {
            let head = &stage[0];
            if i == 0 && stage.len() == 1 && self.tables.contains_key(head) {
                data = self.table(head)?.to_vec();
                continue;
            }
            let tool = tools::find(head).ok_or_else(|| {
                Error::usage(if i == 0 {
                    format!("{head:?} is neither a table nor a tool (`help` lists them)")
                } else {
                    format!("{head:?} is not a tool (`help` lists them)")
                })
            })?;
            let mut argv: Vec<String> = stage[1..].to_vec();
            let slots = tools::file_slots(&(tool.command)(), &argv);
            for (arg, is_file) in argv.iter_mut().zip(slots) {
                if is_file && self.tables.contains_key(arg.as_str()) && !Path::new(arg).exists() {
                    *arg = self.as_file(arg)?;
                }
            }
            let mut out = Vec::new();
            (tool.run)(&argv, &mut data.as_slice(), &mut out).map_err(|e| match e {
                Error::Usage(m) => Error::Usage(format!("{}: {m}", tool.name)),
                other => Error::input(format!("{}: {other}", tool.name)),
            })?;
            data = out;
        }
        Ok(data)
    }
}

/// Runs commands from `input` without prompts; returns how many failed. Errors go to
/// stderr as `imu: line N: …`.
pub fn run_script(session: &mut Session, input: &mut dyn BufRead, out: &mut dyn Write) -> usize {
    let mut failed = 0;
    for (k, text) in input.lines().enumerate() {
        let Ok(text) = text else {
            super::note(NAME, &format!("line {}: not text", k + 1));
            failed += 1;
            break;
        };
        match session.execute(&text, out) {
            Ok(Flow::Quit) => break,
            Ok(Flow::Continue) => {}
            Err(e) => {
                if e.is_broken_pipe() {
                    break;
                }
                super::note(
                    NAME,
                    &format!("line {}: {}", k + 1, crate::cli::describe(&e)),
                );
                failed += 1;
            }
        }
        let _ = out.flush();
    }
    failed
}

/// Runs `imu`.
pub fn run(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    let mut session = Session::new();
    let failed = match &args.script {
        Some(path) => {
            let file = super::open(path)?;
            run_script(&mut session, &mut std::io::BufReader::new(file), output)
        }
        None if !std::io::stdin().is_terminal() => {
            run_script(&mut session, &mut std::io::BufReader::new(input), output)
        }
        None => return complete::interactive(&mut session, output),
    };
    if failed > 0 {
        return Err(Error::input(format!("{failed} command(s) failed")));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(unix)]
    #[test]
    fn the_scratch_folder_is_private_unpredictable_and_removed() {
        use std::os::unix::fs::PermissionsExt;
        let mut a = Session::new();
        a.tables.insert("x".into(), b"t\n0\n".to_vec());
        let path = PathBuf::from(a.as_file("x").unwrap());
        let dir = path.parent().unwrap().to_path_buf();
        let mode = std::fs::metadata(&dir).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o700, "{}", dir.display());
        assert_eq!(std::fs::read(&path).unwrap(), b"t\n0\n");
        let mut b = Session::new();
        b.tables.insert("x".into(), b"t\n1\n".to_vec());
        let other = PathBuf::from(b.as_file("x").unwrap());
        assert_ne!(other.parent().unwrap(), dir, "two sessions share a folder");
        drop(a);
        assert!(!dir.exists(), "the folder outlives its session");
    }
}
