//! `imu-capture`: foreign logs, CSVs and live serial streams into the canonical table.

use std::io::{BufReader, Read, Write};
use std::path::PathBuf;

use clap::{Parser, ValueEnum};

use super::{IoArgs, WARN_LIMIT, warn};
use crate::capture::columns::{Layout, UNITS, unit_factor};
use crate::capture::sniff::{self, Sniffed};
use crate::capture::table::{Converter, Mapping, MappingSpec, RowOutcome};
use crate::capture::timing::Step;
use crate::error::{Error, Result};
use crate::schema;
use crate::sensor::{AccelRange, GyroRange};
use crate::table::{Delimiter, ReadOptions, TableReader, TableWriter};

mod arduino;
mod live;

use arduino::capture_arduino;
use live::capture_live;

const NAME: &str = "imu-capture";

const EXAMPLES: &str = "\
Examples:
  # The thesis's Arduino log (counts, dt in ms) at ±2 g and ±250 °/s:
  imu-capture --format arduino7 SQUARE.TXT > square.csv

  # Live from the logger, saved and processed at once (Ctrl-C ends it cleanly):
  imu-capture --port /dev/ttyUSB0 --baud 115200 --duration 60 | tee run.csv | imu-noise

  # x-io Fusion / Gait-Tracking CSV (°/s and g), dropping duplicated time stamps:
  imu-capture --format xio --dedup short_walk.csv > walk.csv

  # Any CSV, by mapping its columns and giving their units:
  imu-capture --format csv --map t=Time,ax=AccX,ay=AccY,az=AccZ --scale ax=g,ay=g,az=g log.csv

  # IMU-TK's headerless raw-count files, accelerometer and gyroscope joined on time:
  imu-capture --columns t,ax,ay,az xsens_acc.mat --join xsens_gyro.mat \\
      --join-columns t,gx,gy,gz --raw > xsens.csv";

/// Input formats `imu-capture` reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Tell from the first line: arduino7, x-io, EuRoC, or a CSV with canonical names.
    Auto,
    /// The thesis's logger: `ax ay az gx gy gz dt` (counts, ms), no header.
    Arduino7,
    /// A CSV with a header (or `--columns`); `--map` and `--scale` adapt it.
    Csv,
    /// x-io Technologies' CSV: `Time (s)`, `Gyroscope X (deg/s)`, `Accelerometer X (g)`, …
    Xio,
    /// ASL/EuRoC `imu0/data.csv`: `#timestamp [ns]`, `w_RS_S_x [rad s^-1]`, `a_RS_S_x [m s^-2]`, …
    Euroc,
}

/// Field separators for CSV inputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DelimiterArg {
    /// Comma, semicolon or tab if the first line has one, else runs of blanks.
    Auto,
    /// `,`
    Comma,
    /// `;`
    Semicolon,
    /// Tab.
    Tab,
    /// Runs of spaces and tabs.
    Whitespace,
}

/// Turn recordings into imukit's canonical CSV: `t,ax,ay,az,gx,gy,gz` in s, m/s², rad/s.
///
/// Arduino logs (`--format arduino7`): t starts at 0 with the first sample and
/// accumulates each later sample's dt (the first sample's dt is the time before
/// logging began and is not used). Counts are converted with the nominal MPU-9250
/// sensitivity of the chosen range; `--raw` keeps counts in columns named `ax_raw`…
/// Garbled lines (partial, wrong field count, out of int16, not numbers) are skipped,
/// counted and reported on stderr; `--strict` stops at the first one.
///
/// CSV inputs: foreign layouts (x-io, EuRoC, `--map`) get t relative to the first
/// sample; a canonical CSV passes through with its values checked and re-written.
/// Duplicated time stamps are kept by default (nothing is dropped silently; a
/// warning counts them) and removed by `--dedup`.
///
/// Live (`--port`): each complete sample is written and flushed as it arrives; Ctrl-C,
/// end of stream, `--samples`, `--duration` or an unplugged device end the capture,
/// keeping every complete sample already read. A summary goes to stderr.
#[derive(Debug, Clone, Parser)]
#[command(name = NAME, version, after_help = EXAMPLES)]
pub struct Args {
    /// Input and output files.
    #[command(flatten)]
    pub io: IoArgs,
    /// Input format.
    #[arg(short, long, value_enum, default_value_t = Format::Auto)]
    pub format: Format,
    /// Accelerometer range of an Arduino log: 2g, 4g, 8g or 16g (16384/8192/4096/2048 LSB per g).
    #[arg(long, default_value = "2g", value_parser = clap::value_parser!(AccelRange))]
    pub accel_range: AccelRange,
    /// Gyroscope range of an Arduino log in °/s: 250, 500, 1000 or 2000 (131/65.5/32.8/16.4 LSB per °/s).
    #[arg(long, default_value = "250", value_parser = clap::value_parser!(GyroRange))]
    pub gyro_range: GyroRange,
    /// Gravity in m/s², for the g in ranges and in `--scale …=g`.
    #[arg(long, default_value_t = schema::STANDARD_GRAVITY, value_parser = crate::cli::parse::above_zero)]
    pub g: f64,
    /// Keep sensor values in counts, in columns named `ax_raw` … `gz_raw`.
    #[arg(long)]
    pub raw: bool,
    /// Output columns from input columns: `t=Time,ax=AccX,…` (only these are written).
    #[arg(long, value_name = "OUT=IN,…")]
    pub map: Option<String>,
    /// Factors to SI per output column, numbers or units: `ax=g,gx=deg/s,t=ms`.
    #[arg(long, value_name = "COL=FACTOR,…")]
    pub scale: Option<String>,
    /// The input has no header row (give the names with `--columns`).
    #[arg(long)]
    pub no_header: bool,
    /// Names of the columns of a headerless input, in order (implies `--no-header`).
    #[arg(long, value_name = "NAMES")]
    pub columns: Option<String>,
    /// Field separator of CSV inputs.
    #[arg(long, value_enum, default_value_t = DelimiterArg::Auto)]
    pub delimiter: DelimiterArg,
    /// A second file with the same time stamps whose columns are added (IMU-TK's gyro file).
    #[arg(long, value_name = "FILE")]
    pub join: Option<PathBuf>,
    /// Names of the columns of a headerless `--join` file (default: it has a header).
    #[arg(long, value_name = "NAMES")]
    pub join_columns: Option<String>,
    /// Drop samples whose time equals the previous sample's.
    #[arg(long)]
    pub dedup: bool,
    /// Stop at the first garbled Arduino line instead of skipping it.
    #[arg(long)]
    pub strict: bool,
    /// Write floats with this many decimals instead of shortest round-trip form.
    #[arg(long, value_name = "N", value_parser = crate::cli::parse::precision)]
    pub precision: Option<usize>,
    /// No summary and no warnings on stderr.
    #[arg(short, long)]
    pub quiet: bool,
    /// Capture live from this serial device (Arduino format) instead of a file.
    #[arg(long, value_name = "DEVICE")]
    pub port: Option<String>,
    /// Baud rate of `--port`.
    #[arg(long, default_value_t = 115_200)]
    pub baud: u32,
    /// Stop after this many samples.
    #[arg(long, value_name = "N")]
    pub samples: Option<u64>,
    /// Stop a live capture after this many seconds.
    #[arg(long, value_name = "SECONDS", value_parser = crate::cli::parse::seconds)]
    pub duration: Option<f64>,
}

crate::cli::io_tool!(Args, NAME, |a| [a.join.as_deref()]);

/// Runs `imu-capture` on `input` (ignored with `--port`), writing the canonical table to `output`.
pub fn run(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    let spec = validate(args)?;
    if let Some(port) = &args.port {
        return capture_live(args, spec, port, output);
    }
    let (format, head) = match args.format {
        Format::Auto => detect_format(args, input)?,
        f => (f, Vec::new()),
    };
    // The bytes the detection read come first again, then the rest of the input.
    let mut joined = std::io::Cursor::new(head).chain(input);
    let mut input = BufReader::with_capacity(1 << 16, &mut joined as &mut dyn Read);
    match format {
        Format::Arduino7 => capture_arduino(args, &mut input, output),
        _ => capture_table(args, spec, format, &mut input, output),
    }
}

/// The most bytes of blank and `#` comment lines read before the first meaningful line.
const MAX_PREAMBLE: usize = 16 << 20;

/// Characters of a line quoted in an error.
const QUOTED_CHARS: usize = 120;

/// Checks the flags and turns the CSV options into a mapping spec.
fn validate(args: &Args) -> Result<MappingSpec> {
    super::parse::positive(args.g, "--g").map_err(|_| {
        Error::usage(format!(
            "--g must be a positive number of m/s², not {}",
            args.g
        ))
    })?;
    if args.no_header && args.columns.is_none() {
        return Err(Error::usage(
            "--no-header needs --columns to name the columns",
        ));
    }
    if args.format == Format::Arduino7 && (args.map.is_some() || args.columns.is_some()) {
        return Err(Error::usage(
            "--map and --columns are for CSV inputs, not --format arduino7",
        ));
    }
    if let Some(d) = args.duration
        && !(d.is_finite() && d > 0.0)
    {
        return Err(Error::usage(
            "--duration must be a positive number of seconds",
        ));
    }
    let map = args
        .map
        .as_deref()
        .map(|m| super::parse::pairs(m, "--map"))
        .transpose()?;
    let mut scales = Vec::new();
    if let Some(scale) = &args.scale {
        for (name, unit) in super::parse::pairs(scale, "--scale")? {
            let factor = unit_factor(&unit, args.g).ok_or_else(|| {
                Error::usage(format!(
                    "--scale: {:?} is neither a non-zero number nor a known unit ({UNITS})",
                    unit.trim()
                ))
            })?;
            scales.push((name, factor));
        }
    }
    Ok(MappingSpec {
        layout: None,
        map,
        scales,
        raw: args.raw,
        named_columns: args.columns.is_some(),
        g: args.g,
    })
}

/// The format told by the first meaningful line, and every byte read to find it.
fn detect_format(args: &Args, input: &mut dyn Read) -> Result<(Format, Vec<u8>)> {
    if args.columns.is_some() || args.map.is_some() {
        return Ok((Format::Csv, Vec::new()));
    }
    let mut head = Vec::new();
    let mut chunk = [0u8; 1 << 16];
    while !sniff::has_first_line(&head) {
        if head.len() > MAX_PREAMBLE {
            return Err(Error::input(format!(
                "no header or data line in the first {} MiB (only blank or # lines, or one \
                 line longer than that): give --format",
                MAX_PREAMBLE >> 20
            )));
        }
        let n = loop {
            match input.read(&mut chunk) {
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                r => break r.map_err(|e| Error::io("reading input", e))?,
            }
        };
        if n == 0 {
            break;
        }
        head.extend_from_slice(&chunk[..n]);
    }
    let first = sniff::first_line(&head);
    if first.is_empty() {
        return Err(Error::input(
            "empty input: expected an Arduino log or a CSV table",
        ));
    }
    let format = match sniff::sniff(first) {
        Some(Sniffed::Arduino7) => Format::Arduino7,
        Some(Sniffed::Csv) => Format::Csv,
        Some(Sniffed::Xio) => Format::Xio,
        Some(Sniffed::Euroc) => Format::Euroc,
        None => {
            let text = String::from_utf8_lossy(first);
            let quoted: String = text.trim_end().chars().take(QUOTED_CHARS).collect();
            let more = if text.chars().count() > QUOTED_CHARS {
                "…"
            } else {
                ""
            };
            return Err(Error::input(format!(
                "cannot tell the input format from its first line {quoted:?}{more}: give \
                 --format (arduino7, csv with --map, xio, euroc)"
            )));
        }
    };
    Ok((format, head))
}

/// What became of the duplicated time stamps, for the summary.
pub(super) fn duplicates_note(dedup: bool, dropped: u64) -> String {
    if dedup {
        format!(" ({dropped} dropped by --dedup)")
    } else {
        " (kept; --dedup drops them)".to_string()
    }
}

pub(super) fn read_options(args: &Args, names: Option<&str>, keep_comments: bool) -> ReadOptions {
    ReadOptions {
        delimiter: match args.delimiter {
            DelimiterArg::Auto => Delimiter::Auto,
            DelimiterArg::Comma => Delimiter::Byte(b','),
            DelimiterArg::Semicolon => Delimiter::Byte(b';'),
            DelimiterArg::Tab => Delimiter::Byte(b'\t'),
            DelimiterArg::Whitespace => Delimiter::Whitespace,
        },
        names: names.map(|n| n.split(',').map(|s| s.trim().to_string()).collect()),
        keep_comments,
    }
}

/// A CSV table, mapped, scaled and converted.
fn capture_table(
    args: &Args,
    mut spec: MappingSpec,
    format: Format,
    input: &mut dyn Read,
    output: &mut dyn Write,
) -> Result<()> {
    spec.layout = match format {
        Format::Xio => Some(Layout::Xio),
        Format::Euroc => Some(Layout::Euroc),
        _ => None,
    };
    let mut main = TableReader::new(
        input,
        &read_options(args, args.columns.as_deref(), format == Format::Euroc),
    )?;
    let mut join = match &args.join {
        Some(path) => {
            let file = super::open(path)?;
            Some(TableReader::new(
                file,
                &read_options(args, args.join_columns.as_deref(), false),
            )?)
        }
        None => None,
    };
    let mapping = Mapping::new(&spec, &main, join.as_ref())?;
    let mut writer = TableWriter::new(output, args.precision);
    writer.header(&mapping.names())?;
    let all_numeric = mapping.columns.iter().all(|c| c.numeric);
    let mut conv = Converter::new(mapping).dedup(args.dedup);
    // Numbers written as they came: a text that is the writer's own is copied.
    let unchanged = match conv.unchanged() {
        Some(idx) if all_numeric && writer.copies_shortest() => Some(idx.to_vec()),
        _ => None,
    };
    let whole_rows = unchanged.as_ref().is_some_and(|idx| {
        idx.len() == main.headers().len() && idx.iter().enumerate().all(|(k, &i)| k == i)
    });
    if unchanged.is_some() {
        main.note_shortest();
    }
    let mut stopped = false;
    while main.read()? {
        let step = match conv.convert(&main, join.as_mut())? {
            RowOutcome::Dropped => continue,
            RowOutcome::Row(step) => step,
        };
        if let Some(tc) = conv.mapping().t {
            let t = conv.values()[tc];
            let timing = conv.timing();
            match step {
                Step::Backwards if !args.quiet && timing.backwards() <= WARN_LIMIT => {
                    warn(
                        NAME,
                        &format!("line {}: time steps back to {t} s", main.line()),
                    );
                }
                Step::Gap(dt) if !args.quiet && timing.gaps() <= WARN_LIMIT => {
                    warn(
                        NAME,
                        &format!(
                            "line {}: gap of {:.1} ms before t = {t:.3} s",
                            main.line(),
                            dt * 1e3
                        ),
                    );
                }
                _ => {}
            }
        }
        if let Some(idx) = &unchanged {
            match main.shortest_row() {
                Some(row) if whole_rows => writer.joined(row, idx.len()),
                _ => {
                    for (k, &i) in idx.iter().enumerate() {
                        match main.shortest(i) {
                            Some(s) => writer.shortest(s),
                            None => writer.f64(conv.values()[k]),
                        }
                    }
                }
            }
        } else if all_numeric {
            writer.f64s(conv.values());
        } else {
            for (k, c) in conv.mapping().columns.iter().enumerate() {
                if c.numeric {
                    writer.f64(conv.values()[k]);
                } else {
                    writer.text(conv.field(k, &main, join.as_ref()));
                }
            }
        }
        writer.end_row()?;
        if args.samples.is_some_and(|n| conv.timing().samples() >= n) {
            stopped = true;
            break;
        }
    }
    if let (Some(j), Some(path), false) = (join.as_mut(), &args.join, stopped) {
        let first = j.line() + 1;
        let mut extra = 0usize;
        while j.read()? {
            extra += 1;
        }
        if extra > 0 {
            warn(
                NAME,
                &format!(
                    "{}: {extra} {} from line {first} on {} no row of the input to join and {} left out",
                    path.display(),
                    if extra == 1 { "row" } else { "rows" },
                    if extra == 1 { "has" } else { "have" },
                    if extra == 1 { "is" } else { "are" },
                ),
            );
        }
    }
    if !args.quiet {
        let dropped = conv.dropped();
        let timing = conv.timing();
        let mut s = timing.summary();
        if timing.duplicates() > 0 {
            s.push_str(&duplicates_note(args.dedup, dropped));
        }
        super::note(NAME, &s);
    }
    Ok(())
}
