//! What every binary shares: input/output arguments, error printing, exit codes.
//!
//! Each tool is a module here with a `clap` [`Args`](capture::Args) struct and a
//! `run(args, input, output)` over readers and writers; the binaries in `src/bin/`
//! only call [`main`]. The REPL and the man-page generator use the same `Args`.

pub mod calib;
pub mod capture;
pub mod detect;
pub mod est;
pub mod eval;
pub mod integrate;
pub mod man;
pub mod noise;
pub mod progress;
pub mod sim;
pub mod svg;

use std::fs::File;
use std::io::{self, BufWriter, IsTerminal, Read, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use crate::error::{Error, Result};

/// The input and output options every tool takes.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct IoArgs {
    /// Input file (default: standard input; `-` is standard input too).
    #[arg(value_name = "FILE")]
    pub input: Option<PathBuf>,
    /// Write to this file instead of standard output.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// A command-line tool: its arguments and what it does with an input and an output.
pub trait Tool: clap::Parser {
    /// The binary's name (`imu-capture`), used as the prefix of every message.
    const NAME: &'static str;
    /// The shared input/output options, for tools that take them.
    fn io(&self) -> Option<&IoArgs> {
        None
    }
    /// The input file, if one was given (`None` or `-`: standard input).
    fn input_path(&self) -> Option<&Path> {
        self.io().and_then(|io| io.input.as_deref())
    }
    /// The output file, if one was given (`None`: standard output).
    fn output_path(&self) -> Option<&Path> {
        self.io().and_then(|io| io.output.as_deref())
    }
    /// Runs the tool on `input`, writing its result to `output`.
    fn run(&self, input: &mut dyn Read, output: &mut dyn Write) -> Result<()>;
}

/// Parses the command line, runs tool `T`, and maps the result to an exit code:
/// 0 on success or a closed output pipe, 1 for bad data or I/O, 2 for usage errors.
pub fn main<T: Tool>() -> ExitCode {
    let args = T::parse();
    match run_with_io(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.is_broken_pipe() => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{}: {e}", T::NAME);
            ExitCode::from(e.exit_code())
        }
    }
}

fn run_with_io<T: Tool>(args: &T) -> Result<()> {
    let mut input: Box<dyn Read> = match args.input_path() {
        Some(p) if p.as_os_str() != "-" => Box::new(open(p)?),
        _ => Box::new(io::stdin().lock()),
    };
    let mut output: Box<dyn Write> = match args.output_path() {
        Some(p) => Box::new(BufWriter::with_capacity(
            1 << 16,
            File::create(p).map_err(|e| Error::io(format!("cannot create {}", p.display()), e))?,
        )),
        None => Box::new(BufWriter::with_capacity(1 << 16, io::stdout().lock())),
    };
    let result = args.run(&mut input, &mut output);
    let flushed = output.flush().map_err(|e| Error::io("writing output", e));
    result.and(flushed)
}

/// Opens a file for reading, with its name in the error.
pub fn open(path: &Path) -> Result<File> {
    File::open(path).map_err(|e| Error::io(format!("cannot open {}", path.display()), e))
}

/// Prints a warning on stderr, prefixed with the tool's name.
pub fn warn(tool: &str, msg: &str) {
    eprintln!("{tool}: warning: {msg}");
}

/// True when stderr is a terminal (progress bars are shown only then).
pub fn stderr_is_terminal() -> bool {
    io::stderr().is_terminal()
}

/// Warnings of one kind are printed this many times, then only counted.
pub const WARN_LIMIT: u64 = 10;
