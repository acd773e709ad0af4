//! `imu-capture`: foreign logs, CSVs and live serial streams into the canonical table.

use std::io::{BufRead, BufReader, Read, Write};
use std::path::PathBuf;
use std::time::{Duration, Instant};

use clap::{Parser, ValueEnum};

use super::{IoArgs, Tool, WARN_LIMIT, warn};
use crate::capture::arduino::{self, Reject};
use crate::capture::columns::{self, Layout, Mapped};
use crate::capture::serial::{self, End};
use crate::capture::timebase::{IntervalClock, RelativeTime};
use crate::capture::timing::{Step, Timing};
use crate::capture::interrupt;
use crate::sensor::{AccelRange, GyroRange};
use crate::error::{Error, Result};
use crate::schema;
use crate::table::{Delimiter, ReadOptions, TableReader, TableWriter, parse_f64};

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
    #[arg(long, default_value_t = schema::STANDARD_GRAVITY)]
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
    #[arg(long, value_name = "N")]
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
    #[arg(long, value_name = "SECONDS")]
    pub duration: Option<f64>,
}

impl Tool for Args {
    const NAME: &'static str = NAME;

    fn io(&self) -> Option<&IoArgs> {
        Some(&self.io)
    }

    fn run(&self, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
        run(self, input, output)
    }
}

/// Runs `imu-capture` on `input` (ignored with `--port`), writing the canonical table to `output`.
pub fn run(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    validate(args)?;
    if let Some(port) = &args.port {
        return capture_live(args, port, output);
    }
    let mut input = BufReader::with_capacity(1 << 16, input);
    let format = match args.format {
        Format::Auto => detect_format(args, &mut input)?,
        f => f,
    };
    match format {
        Format::Arduino7 => capture_arduino(args, &mut input, output),
        _ => capture_table(args, format, &mut input, output),
    }
}

fn validate(args: &Args) -> Result<()> {
    if !(args.g.is_finite() && args.g > 0.0) {
        return Err(Error::usage(format!(
            "--g must be a positive number of m/s², not {}",
            args.g
        )));
    }
    if args.port.is_some() && !matches!(args.format, Format::Auto | Format::Arduino7) {
        return Err(Error::usage(
            "--port reads the Arduino format only (--format arduino7)",
        ));
    }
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
    Ok(())
}

/// Looks at the first meaningful line without consuming it.
fn detect_format(args: &Args, input: &mut BufReader<&mut dyn Read>) -> Result<Format> {
    if args.columns.is_some() || args.map.is_some() {
        return Ok(Format::Csv);
    }
    let first = peek_first_line(input)?;
    if first.starts_with(b"#timestamp") {
        return Ok(Format::Euroc);
    }
    if first.is_empty() {
        return Err(Error::input(
            "empty input: expected an Arduino log or a CSV table",
        ));
    }
    if arduino::parse_line(&first).is_ok() {
        return Ok(Format::Arduino7);
    }
    let text = String::from_utf8_lossy(&first);
    if text.contains("Gyroscope X (deg/s)") {
        return Ok(Format::Xio);
    }
    let names: Vec<&str> = text.split([',', ';', '\t']).map(str::trim).collect();
    if names.contains(&schema::T) || schema::IMU6.iter().any(|c| names.contains(c)) {
        return Ok(Format::Csv);
    }
    Err(Error::input(format!(
        "cannot tell the input format from its first line {:?}: give --format \
         (arduino7, csv with --map, xio, euroc)",
        text.trim_end()
    )))
}

/// The first line that is neither blank nor a `#` comment (EuRoC's `#timestamp` header counts).
fn peek_first_line(input: &mut BufReader<&mut dyn Read>) -> Result<Vec<u8>> {
    // Look inside the buffer only: the reader keeps every byte for the real parse.
    let buf = input
        .fill_buf()
        .map_err(|e| Error::io("reading input", e))?;
    for line in buf.split(|&b| b == b'\n') {
        let blank = line.iter().all(|b| b.is_ascii_whitespace());
        let comment = line.first() == Some(&b'#') && !line.starts_with(b"#timestamp");
        if !blank && !comment {
            return Ok(line.to_vec());
        }
    }
    Ok(Vec::new())
}

/// Converts Arduino lines into rows, shared by the file and the live path.
struct ArduinoRows<'w> {
    writer: TableWriter<&'w mut dyn Write>,
    accel_scale: f64,
    gyro_scale: f64,
    raw: bool,
    clock: IntervalClock,
    timing: Timing,
    rejected: u64,
    line: u64,
    strict: bool,
    quiet: bool,
    flush_each_row: bool,
    limit: Option<u64>,
}

impl<'w> ArduinoRows<'w> {
    fn new(args: &Args, output: &'w mut dyn Write, flush_each_row: bool) -> Result<Self> {
        let mut writer = TableWriter::new(output, args.precision);
        let names: Vec<String> = std::iter::once(schema::T.to_string())
            .chain(schema::IMU6.iter().map(|c| {
                if args.raw {
                    format!("{c}{}", schema::RAW_SUFFIX)
                } else {
                    c.to_string()
                }
            }))
            .collect();
        writer.header(&names)?;
        if flush_each_row {
            writer.flush()?;
        }
        Ok(ArduinoRows {
            writer,
            accel_scale: args.accel_range.si_per_count(args.g),
            gyro_scale: args.gyro_range.si_per_count(),
            raw: args.raw,
            clock: IntervalClock::default(),
            timing: Timing::default(),
            rejected: 0,
            line: 0,
            strict: args.strict,
            quiet: args.quiet,
            flush_each_row,
            limit: args.samples,
        })
    }

    /// Handles one line; `Ok(false)` once the sample limit is reached.
    fn push(&mut self, text: &[u8]) -> Result<bool> {
        self.line += 1;
        if arduino::is_blank(text) {
            return Ok(true);
        }
        let sample = match arduino::parse_line(text) {
            Ok(s) => s,
            Err(reason) => {
                self.reject(reason)?;
                return Ok(true);
            }
        };
        if self.timing.samples() > 0 {
            self.clock.add(sample.dt_ns, sample.dt_ms * 1e-3);
        }
        let t = self.clock.seconds();
        if let Step::Gap(dt) = self.timing.push(t)
            && !self.quiet
            && self.timing.gaps() <= WARN_LIMIT
        {
            warn(
                NAME,
                &format!(
                    "line {}: gap of {:.1} ms before t = {:.3} s",
                    self.line,
                    dt * 1e3,
                    t
                ),
            );
        }
        self.writer.f64(t);
        for (i, &c) in sample.counts.iter().enumerate() {
            let v = f64::from(c);
            self.writer.f64(match (self.raw, i < 3) {
                (true, _) => v,
                (false, true) => v * self.accel_scale,
                (false, false) => v * self.gyro_scale,
            });
        }
        self.writer.end_row()?;
        if self.flush_each_row {
            self.writer.flush()?;
        }
        Ok(self.limit.is_none_or(|n| self.timing.samples() < n))
    }

    fn reject(&mut self, reason: Reject) -> Result<()> {
        if self.strict {
            return Err(Error::at_line(self.line, reason.to_string()));
        }
        self.rejected += 1;
        if !self.quiet && self.rejected <= WARN_LIMIT {
            warn(NAME, &format!("line {} skipped: {reason}", self.line));
        }
        Ok(())
    }

    fn summary(&mut self, end: Option<&End>) {
        if self.quiet {
            return;
        }
        let mut s = self.timing.summary();
        s.push_str(&format!(", {} lines rejected", self.rejected));
        if let Some(end) = end {
            s.push_str(&format!("; ended: {end}"));
        }
        eprintln!("{NAME}: {s}");
    }
}

fn capture_arduino(args: &Args, input: &mut dyn BufRead, output: &mut dyn Write) -> Result<()> {
    let mut rows = ArduinoRows::new(args, output, false)?;
    let mut line = Vec::with_capacity(128);
    loop {
        line.clear();
        let n = input
            .read_until(b'\n', &mut line)
            .map_err(|e| Error::io("reading input", e))?;
        if n == 0 || !rows.push(&line)? {
            break;
        }
    }
    rows.summary(None);
    if rows.timing.samples() == 0 {
        return Err(Error::input(format!(
            "no valid samples in {} lines of input",
            rows.line
        )));
    }
    Ok(())
}

fn capture_live(args: &Args, port: &str, output: &mut dyn Write) -> Result<()> {
    let mut device = serial::open(port, args.baud)?;
    interrupt::install();
    let deadline = args
        .duration
        .map(|d| Instant::now() + Duration::from_secs_f64(d));
    let mut rows = ArduinoRows::new(args, output, true)?;
    let (end, partial) =
        serial::for_each_line(&mut device, deadline, &interrupt::interrupted, |l| {
            rows.push(l)
        })?;
    if partial > 0 {
        rows.line += 1;
        rows.reject(Reject::Incomplete(partial))?;
    }
    rows.summary(Some(&end));
    Ok(())
}

/// Where an output column's values come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Source {
    Main(usize),
    Join(usize),
}

struct Column {
    name: String,
    source: Source,
    scale: f64,
    numeric: bool,
}

fn read_options(args: &Args, names: Option<&str>, keep_comments: bool) -> ReadOptions {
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

/// The mapped columns for a foreign layout or `--map`; `None` means pass everything through.
fn mapping(args: &Args, format: Format, reader: &TableReader) -> Result<Option<Vec<Mapped>>> {
    let layout = match format {
        Format::Xio => Some(Layout::Xio),
        Format::Euroc => Some(Layout::Euroc),
        _ => Layout::detect(reader.headers()),
    };
    if let Some(map) = &args.map {
        let cols = columns::parse_pairs(map, "--map")?
            .into_iter()
            .map(|(name, source)| Mapped {
                name,
                source,
                scale: 1.0,
            })
            .collect();
        return Ok(Some(cols));
    }
    if let Some(layout) = layout {
        let all = layout.columns(args.g);
        // The magnetometer is optional; everything else must be there.
        let required: Vec<&str> = all
            .iter()
            .filter(|m| !m.name.starts_with('m'))
            .map(|m| m.source.as_str())
            .collect();
        reader.require(&required)?;
        return Ok(Some(
            all.into_iter()
                .filter(|m| reader.column(&m.source).is_some())
                .collect(),
        ));
    }
    if format == Format::Csv && args.columns.is_some() {
        return Ok(None);
    }
    if reader.column(schema::T).is_none()
        && !schema::IMU6.iter().any(|c| reader.column(c).is_some())
    {
        return Err(Error::input(format!(
            "the input has none of the canonical columns (t, ax … gz): map them with \
             --map t=…,ax=…; it has {}",
            crate::error::NameList(reader.headers())
        )));
    }
    Ok(None)
}

fn capture_table(
    args: &Args,
    format: Format,
    input: &mut dyn Read,
    output: &mut dyn Write,
) -> Result<()> {
    let mut main = TableReader::new(
        input,
        &read_options(args, args.columns.as_deref(), format == Format::Euroc),
    )?;
    let mapped = mapping(args, format, &main)?;
    let foreign = mapped.is_some() || args.columns.is_some();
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

    let mut wanted: Vec<Mapped> = match mapped {
        Some(m) => m,
        None => main
            .headers()
            .iter()
            .map(|h| Mapped {
                name: h.clone(),
                source: h.clone(),
                scale: 1.0,
            })
            .collect(),
    };
    if let Some(j) = &join {
        for h in j.headers() {
            if h != schema::T && !wanted.iter().any(|w| &w.name == h) {
                wanted.push(Mapped {
                    name: h.clone(),
                    source: h.clone(),
                    scale: 1.0,
                });
            }
        }
    }
    if let Some(scale) = &args.scale {
        for (name, unit) in columns::parse_pairs(scale, "--scale")? {
            let col = wanted.iter_mut().find(|w| w.name == name).ok_or_else(|| {
                Error::usage(format!("--scale: there is no output column {name:?}"))
            })?;
            col.scale = columns::parse_scale(&unit, args.g)?;
        }
    }
    let wanted = if foreign || args.raw || args.join.is_some() {
        columns::canonical_order(wanted, args.raw)
    } else {
        wanted
    };

    let mut cols = Vec::with_capacity(wanted.len());
    for w in wanted {
        let source = match main.column(&w.source) {
            Some(i) => Source::Main(i),
            None => match join.as_ref().and_then(|j| j.column(&w.source)) {
                Some(i) => Source::Join(i),
                None => {
                    main.require(&[w.source.as_str()])?;
                    unreachable!("require fails for a missing column")
                }
            },
        };
        let numeric = foreign
            || columns::CANONICAL_ORDER.contains(&w.name.trim_end_matches(schema::RAW_SUFFIX));
        cols.push(Column {
            name: w.name,
            source,
            scale: w.scale,
            numeric,
        });
    }
    let t_col = cols.iter().position(|c| c.name == schema::T);
    let join_t = match &join {
        Some(j) => Some(j.require(&[schema::T])?[0]),
        None => None,
    };
    if join.is_some() && t_col.is_none() {
        return Err(Error::usage(
            "--join matches rows on time: the main input needs a t column",
        ));
    }

    let mut writer = TableWriter::new(output, args.precision);
    let names: Vec<&str> = cols.iter().map(|c| c.name.as_str()).collect();
    writer.header(&names)?;
    let mut timing = Timing::default();
    let mut clock = RelativeTime::default();
    let mut values = vec![0.0; cols.len()];
    let mut dropped = 0u64;
    while main.read()? {
        if let (Some(j), Some(jt), Some(tc)) = (join.as_mut(), join_t, t_col) {
            if !j.read()? {
                return Err(Error::at_line(
                    main.line(),
                    "the --join file has no row for this line",
                ));
            }
            let Source::Main(mt) = cols[tc].source else {
                unreachable!("t comes from the main input")
            };
            let (a, b) = (parse_f64(main.field(mt)), parse_f64(j.field(jt)));
            if let (Some(a), Some(b)) = (a, b)
                && (a - b).abs() > 1e-9 * a.abs().max(1.0)
            {
                return Err(Error::data(
                    main.line(),
                    schema::T,
                    &String::from_utf8_lossy(main.field(mt)),
                    format!(
                        "does not match the --join file's time {b} at its line {}",
                        j.line()
                    ),
                ));
            }
        }
        for (k, c) in cols.iter().enumerate() {
            let (reader, idx) = match c.source {
                Source::Main(i) => (&main, i),
                Source::Join(i) => (join.as_ref().expect("join source"), i),
            };
            if Some(k) == t_col && foreign {
                values[k] = clock
                    .convert(reader.field(idx), c.scale)
                    .ok_or_else(|| reader.field_error(idx, "is not a time stamp"))?;
            } else if c.numeric {
                values[k] = reader.f64(idx)? * c.scale;
            }
        }
        if let Some(tc) = t_col {
            let t = values[tc];
            match timing.push(t) {
                Step::Duplicate if args.dedup => {
                    timing.unpush();
                    dropped += 1;
                    continue;
                }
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
        for (k, c) in cols.iter().enumerate() {
            if c.numeric {
                writer.f64(values[k]);
            } else {
                let field = match c.source {
                    Source::Main(i) => main.field(i),
                    Source::Join(i) => join.as_ref().expect("join source").field(i),
                };
                writer.text(field);
            }
        }
        writer.end_row()?;
        if args.samples.is_some_and(|n| timing.samples() >= n) {
            break;
        }
    }
    if !args.quiet {
        let mut s = timing.summary();
        if timing.duplicates() > 0 {
            if args.dedup {
                s.push_str(&format!(" ({dropped} dropped by --dedup)"));
            } else {
                s.push_str(" (kept; --dedup drops them)");
            }
        }
        eprintln!("{NAME}: {s}");
    }
    Ok(())
}
