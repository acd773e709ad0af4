//! What every binary shares: input/output arguments, error printing, exit codes.
//!
//! Each tool is a module here with a `clap` [`Args`](capture::Args) struct and a
//! `run(args, input, output)` over readers and writers; the binaries in `src/bin/`
//! only call [`main`]. The REPL and the man-page generator use the same `Args`.

pub mod attitude;
pub mod calib;
pub mod capture;
pub mod collect;
pub mod design;
pub mod detect;
pub mod est;
pub mod eval;
pub mod fuse;
pub mod integrate;
pub mod man;
pub mod noise;
mod noise_ar;
pub mod output;
pub mod parse;
pub mod progress;
pub mod repl;
pub mod rest;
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
    /// Files read besides the input (a truth, a calibration, a noise report).
    fn other_inputs(&self) -> Vec<&Path> {
        Vec::new()
    }
    /// Runs the tool on `input`, writing its result to `output`.
    fn run(&self, input: &mut dyn Read, output: &mut dyn Write) -> Result<()>;
}

/// Whether `a` and `b` name one existing file (links and `./` spellings included).
fn same_file(a: &Path, b: &Path) -> bool {
    match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(x), Ok(y)) => x == y,
        _ => false,
    }
}

/// Refuses an output file that is one of the tool's inputs: it would be replaced by
/// the result, and the recording lost.
fn output_is_not_an_input<T: Tool>(args: &T) -> Result<()> {
    let Some(out) = args.output_path() else {
        return Ok(());
    };
    let inputs = args.input_path().into_iter().chain(args.other_inputs());
    for input in inputs {
        if input.as_os_str() != "-" && same_file(out, input) {
            return Err(Error::usage(format!(
                "-o {} is also an input: write the result to another file",
                out.display()
            )));
        }
    }
    Ok(())
}

/// Implements [`Tool`] for a tool's `Args` with an `io: IoArgs` field and a
/// `run(args, input, output)` function in the same module.
macro_rules! io_tool {
    ($args:ty, $name:expr) => {
        $crate::cli::io_tool!($args, $name, |_a| []);
    };
    // `$inputs` maps the args to the other files read (`Option<&Path>` each).
    ($args:ty, $name:expr, |$a:ident| $inputs:expr) => {
        impl $crate::cli::Tool for $args {
            const NAME: &'static str = $name;

            fn io(&self) -> Option<&$crate::cli::IoArgs> {
                Some(&self.io)
            }

            fn other_inputs(&self) -> Vec<&std::path::Path> {
                let $a = self;
                let inputs: Vec<Option<&std::path::Path>> = Vec::from($inputs);
                inputs.into_iter().flatten().collect()
            }

            fn run(
                &self,
                input: &mut dyn std::io::Read,
                output: &mut dyn std::io::Write,
            ) -> $crate::error::Result<()> {
                run(self, input, output)
            }
        }
    };
}
pub(crate) use io_tool;

/// Parses the command line, runs tool `T`, and maps the result to an exit code:
/// 0 on success or a closed output pipe, 1 for bad data or I/O, 2 for usage errors.
pub fn main<T: Tool>() -> ExitCode {
    let args = T::parse();
    let result = run_on(
        &args,
        &mut io::stdin().lock(),
        &mut BufWriter::with_capacity(1 << 16, io::stdout().lock()),
    );
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.is_broken_pipe() => ExitCode::SUCCESS,
        Err(e) => {
            note(T::NAME, &describe(&e));
            ExitCode::from(e.exit_code())
        }
    }
}

/// The one line a user sees for `e`: the library's message, with what to do said in
/// terms of the tools' flags where the library can only say it in general.
pub fn describe(e: &Error) -> String {
    use crate::calib::Error as Calib;
    match e {
        Error::NotIncreasing {
            line,
            column,
            value,
            previous,
        } => crate::error::format_data(
            Some(*line),
            Some(column),
            Some(value),
            &format!(
                "does not increase (sort the input, or drop duplicates with imu-capture --dedup); \
                 the previous time is {previous}"
            ),
        ),
        Error::NoInertialColumns { found } => format!(
            "no inertial columns (ax … gz) in the input: name them with --columns; it has {}",
            crate::error::NameList(found)
        ),
        Error::Calib(Calib::TooFewPositions { found, needed }) => format!(
            "{found} distinct orientation{} found, at least {needed} are needed (6 for per-axis \
             scale and offset): record at least {needed} different orientations (20 in the \
             thesis), each held still for longer than --min-static, with every axis pointing \
             up and down at least once",
            if *found == 1 { "" } else { "s" }
        ),
        Error::Calib(Calib::SolverNeedsFrosio) => {
            "--solver nm fits the frosio model only".to_string()
        }
        Error::Calib(Calib::RawGyroNeedsScale) => {
            "raw gyroscope counts need a scale: use --gyro-model full, or capture in SI units"
                .to_string()
        }
        Error::Calib(Calib::TooFewRotations(n)) => format!(
            "{n} rotations between static intervals: --gyro-model full needs several, about every axis"
        ),
        Error::Capture(c) => capture_message(c),
        Error::FigureColumns {
            figure,
            missing,
            found,
        } => format!(
            "--plot {figure} needs column{} {}; the input has {}",
            if missing.len() > 1 { "s" } else { "" },
            crate::error::NameList(missing),
            crate::error::NameList(found)
        ),
        other => other.to_string(),
    }
}

fn capture_message(e: &crate::capture::table::Error) -> String {
    use crate::capture::table::Error as Capture;
    match e {
        Capture::UnknownScaleColumn(name) => {
            format!("--scale: there is no output column {name:?}")
        }
        Capture::NoCanonicalColumns(found) => format!(
            "the input has none of the canonical columns (t, ax … gz): map them with \
             --map t=…,ax=…; it has {}",
            crate::error::NameList(found)
        ),
        Capture::JoinEnded(line) => crate::error::format_data(
            Some(*line),
            None,
            None,
            "the --join file has no row for this line",
        ),
        Capture::JoinTimeMismatch {
            line,
            value,
            other,
            other_line,
        } => crate::error::format_data(
            Some(*line),
            Some(crate::schema::T),
            Some(value),
            &format!("does not match the --join file's time {other} at its line {other_line}"),
        ),
        Capture::JoinNeedsTime => {
            "--join matches rows on time: the main input needs a t column".to_string()
        }
    }
}

/// `Err` when a table writer failed writing its last rows as it was dropped.
fn dropped_failure() -> Result<()> {
    crate::table::take_dropped_failure().map_or(Ok(()), Err)
}

/// Runs a parsed tool the way its binary does: on its input file if it names one
/// (else `stdin`), writing to its `-o` file if it names one (else `stdout`), flushed.
/// The binaries and the REPL share it.
pub fn run_on<T: Tool>(args: &T, stdin: &mut dyn Read, stdout: &mut dyn Write) -> Result<()> {
    output_is_not_an_input(args)?;
    let mut file;
    let input: &mut dyn Read = match args.input_path() {
        Some(p) if p.as_os_str() != "-" => {
            file = open(p)?;
            &mut file
        }
        _ => stdin,
    };
    match args.output_path() {
        Some(p) => {
            // Whole or not at all: the input (even when it is the same file) and an old
            // output survive a failed run.
            let mut created = output::SafeFile::create(p)?;
            args.run(input, &mut created).and(dropped_failure())?;
            created.commit()
        }
        None => {
            let result = args.run(input, stdout).and(dropped_failure());
            let flushed = stdout.flush().map_err(|e| Error::io("writing output", e));
            result.and(flushed)
        }
    }
}

/// Opens a file for reading, with its name in the error.
pub fn open(path: &Path) -> Result<File> {
    File::open(path).map_err(|e| Error::io(format!("cannot open {}", path.display()), e))
}

/// The whole text of a small file (calibration, noise report, sensor file).
pub fn read_text(path: &Path) -> Result<String> {
    let mut s = String::new();
    open(path)?
        .read_to_string(&mut s)
        .map_err(|e| Error::io(format!("reading {}", path.display()), e))?;
    Ok(s)
}

/// Reads and checks a calibration file.
pub fn read_calib(path: &Path) -> Result<crate::calib::file::CalibFile> {
    crate::calib::file::CalibFile::from_json(&read_text(path)?, &path.display().to_string())
}

/// Reads and checks a noise report (imukit.noise.v1).
pub fn read_noise_report(path: &Path) -> Result<crate::noise::NoiseReport> {
    let report: crate::noise::NoiseReport =
        crate::document::parse(&read_text(path)?, &path.display().to_string())?;
    if !report
        .columns
        .keys()
        .any(|name| report.white_sigma(name).is_some())
    {
        return Err(Error::input(format!(
            "{}: no column has a noise level above zero (a report of constant columns)",
            path.display()
        )));
    }
    Ok(report)
}

/// The white-noise σ options the estimators and detectors share.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct NoiseArgs {
    /// Accelerometer white-noise σ per sample, m/s².
    #[arg(long, value_name = "S", value_parser = crate::cli::parse::above_zero)]
    pub sigma_a: Option<f64>,
    /// Gyroscope white-noise σ per sample, rad/s.
    #[arg(long, value_name = "S", value_parser = crate::cli::parse::above_zero)]
    pub sigma_g: Option<f64>,
    /// A noise report (imukit.noise.v1) giving σ per column (white density × √rate).
    #[arg(long, value_name = "FILE")]
    pub noise: Option<PathBuf>,
}

/// σ per sample from [`NoiseArgs`]: given values first, then the noise report.
pub type Sigmas = crate::noise::levels::NoiseLevels;

impl NoiseArgs {
    /// Checks the given σ and reads the report, if any.
    pub fn load(&self) -> Result<Sigmas> {
        for (v, what) in [(self.sigma_a, "--sigma-a"), (self.sigma_g, "--sigma-g")] {
            if let Some(s) = v
                && !(s.is_finite() && s > 0.0)
            {
                return Err(Error::usage(format!(
                    "{what} must be a positive number, not {s}"
                )));
            }
        }
        let report = self.noise.as_deref().map(read_noise_report).transpose()?;
        Ok(Sigmas::new(self.sigma_a, self.sigma_g, report))
    }
}

/// The labeller's refusal of an initial rest of `init_rest` s, in terms of the flags
/// that get around it.
pub fn not_still(init_rest: f64, e: crate::detect::labeller::Error) -> Error {
    match e {
        crate::detect::labeller::Error::NotStill {
            gravity_error,
            rate_sd,
            ..
        } if rate_sd < 0.01 => Error::input(format!(
            "the first {init_rest} s have |a| − g = {gravity_error:.3} m/s² with a quiet gyro \
             (rate σ = {rate_sd:.4} rad/s): an uncalibrated accelerometer? calibrate it \
             (imu-calib fit, then imu-calib apply) or give --sigma-a/--sigma-g (or --noise)"
        )),
        crate::detect::labeller::Error::NotStill {
            gravity_error,
            rate_sd,
            ..
        } => Error::input(format!(
            "the first {init_rest} s are not still (|a| − g = {gravity_error:.3} m/s², rate σ = \
             {rate_sd:.4} rad/s): record a rest first, or give --sigma-a/--sigma-g (or --noise) \
             and --init-rest for a shorter rest"
        )),
    }
}

/// Prints a warning on stderr, prefixed with the tool's name (nothing when stderr is
/// closed: a warning is never worth a panic).
pub fn warn(tool: &str, msg: &str) {
    let _ = writeln!(io::stderr(), "{tool}: warning: {msg}");
}

/// Warns once, at the end of a tool's input, of the gaps in its time stamps
/// (`table::gaps`): the tool carried its state across each.
pub fn warn_gaps(tool: &str, r: &crate::table::TableReader) {
    let g = r.gaps();
    let (Some((longest, at)), Some(interval)) = (g.longest, g.interval) else {
        return;
    };
    let (n, s) = (g.count, if g.count == 1 { "" } else { "s" });
    warn(
        tool,
        &format!(
            "{n} gap{s} in t (steps over {} of its {interval} s intervals), the longest \
             {longest:.3} s ending at t = {at:.3} s: the samples either side are joined as \
             if nothing happened between",
            crate::table::gaps::GAP_FACTOR
        ),
    );
}

/// Prints a line of information on stderr, prefixed with the tool's name.
pub fn note(tool: &str, msg: &str) {
    let _ = writeln!(io::stderr(), "{tool}: {msg}");
}

/// True when stderr is a terminal (progress bars are shown only then).
pub fn stderr_is_terminal() -> bool {
    io::stderr().is_terminal()
}

/// Warnings of one kind are printed this many times, then only counted.
pub const WARN_LIMIT: u64 = 10;

/// The options that choose an IMU array (`imu-sim array`, `imu-fuse`, `imu-design`).
#[derive(Debug, Clone, Default, clap::Args)]
pub struct GeometryArgs {
    /// The array: grid4x4x2, tetra, cube, line:N, point:N, or an imukit.array.v1 file.
    #[arg(long, value_name = "PRESET|FILE")]
    pub geometry: Option<String>,
    /// Pitch (grid, line) or edge (tetra, cube) of a preset, m.
    #[arg(long, value_name = "M", value_parser = crate::cli::parse::above_zero)]
    pub spacing: Option<f64>,
    /// Use only these sensors (indices into the array, comma separated).
    #[arg(long, value_name = "K,K,…", value_delimiter = ',')]
    pub subset: Option<Vec<usize>>,
    /// Body origin: `centroid` (of the sensors used) or x,y,z in m.
    #[arg(long, value_name = "centroid|X,Y,Z", allow_hyphen_values = true)]
    pub origin: Option<String>,
}

impl GeometryArgs {
    /// The array and, per sensor used, its index in the full array (its column `ax.k`);
    /// `None` when no `--geometry` was given.
    pub fn load(&self) -> Result<Option<(crate::sensor::geometry::Geometry, Vec<usize>)>> {
        use crate::sensor::geometry::{Geometry, Origin};
        let Some(name) = &self.geometry else {
            return Ok(None);
        };
        if let Some(s) = self.spacing
            && !(s.is_finite() && s > 0.0)
        {
            return Err(Error::usage(format!("--spacing must be positive, not {s}")));
        }
        let path = Path::new(name);
        let full = if path.exists() && !name.starts_with("point:") && !name.starts_with("line:") {
            Geometry::from_json(&read_text(path)?, name)?
        } else {
            Geometry::preset(name, self.spacing)?
        };
        let origin = match self.origin.as_deref() {
            None => None,
            Some("centroid") => Some(Origin::Centroid),
            Some(text) => Some(Origin::At(
                parse::vec3(text, "--origin", "centroid or x,y,z in m")?.into(),
            )),
        };
        Ok(Some(full.arrange(self.subset.as_deref(), origin)?))
    }

    /// [`GeometryArgs::load`] for tools that need an array.
    pub fn require(&self) -> Result<(crate::sensor::geometry::Geometry, Vec<usize>)> {
        self.load()?.ok_or_else(|| {
            Error::usage(format!(
                "--geometry is needed: {}",
                crate::sensor::geometry::PRESETS
            ))
        })
    }
}
