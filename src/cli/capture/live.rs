//! Live capture from a serial port, in every line format the file readers take: the
//! Arduino counts, or CSV lines (a header from the device or `--columns`, mapped and
//! scaled as files are), each complete sample written and flushed as it arrives.

use std::io::Write;
use std::time::{Duration, Instant};

use super::arduino::ArduinoRows;
use super::{Args, Format, NAME, read_options};
use crate::capture::arduino::{self, Reject};
use crate::capture::columns::Layout;
use crate::capture::interrupt;
use crate::capture::serial::{self, End};
use crate::capture::sniff::{self, Sniffed};
use crate::capture::table::{Converter, Mapping, MappingSpec, RowOutcome};
use crate::cli::{WARN_LIMIT, warn};
use crate::error::{Error, Result};
use crate::schema;
use crate::table::{TableReader, TableWriter};

/// Captures from `port` until the stream ends, a limit is reached or Ctrl-C.
pub(super) fn capture_live(
    args: &Args,
    spec: MappingSpec,
    port: &str,
    output: &mut dyn Write,
) -> Result<()> {
    let mut device = serial::open(port, args.baud)?;
    interrupt::install();
    let deadline = args
        .duration
        .map(|d| Instant::now() + Duration::from_secs_f64(d));
    let mut output = Some(output);
    let mut sink: Option<Sink> = None;
    let (end, partial) =
        serial::for_each_line(&mut device, deadline, &interrupt::interrupted, |line| {
            if sink.is_none() {
                if arduino::is_blank(line) {
                    return Ok(true);
                }
                let out = output.take().expect("taken once");
                sink = Some(Sink::for_first_line(args, &spec, line, out)?);
                if let Some(Sink::Csv(_)) = &sink
                    && args.columns.is_none()
                {
                    // The first line was the header.
                    return Ok(true);
                }
            }
            sink.as_mut().expect("made above").push(line)
        })?;
    match sink {
        Some(mut s) => {
            if partial > 0 {
                s.incomplete(partial)?;
            }
            s.summary(&end);
        }
        None => {
            if !args.quiet {
                crate::cli::note(NAME, &format!("no samples; ended: {end}"));
            }
        }
    }
    Ok(())
}

/// Where the lines go, decided by the first one.
enum Sink<'w> {
    Arduino(Box<ArduinoRows<'w>>),
    Csv(Box<CsvRows<'w>>),
}

impl<'w> Sink<'w> {
    fn for_first_line(
        args: &Args,
        spec: &MappingSpec,
        line: &[u8],
        output: &'w mut dyn Write,
    ) -> Result<Sink<'w>> {
        let arduino = match args.format {
            Format::Arduino7 => true,
            Format::Auto => {
                args.columns.is_none()
                    && args.map.is_none()
                    && sniff::sniff(line) == Some(Sniffed::Arduino7)
            }
            _ => false,
        };
        if arduino {
            return Ok(Sink::Arduino(Box::new(ArduinoRows::new(
                args, output, true,
            )?)));
        }
        let layout = match (args.format, sniff::sniff(line)) {
            (Format::Xio, _) | (Format::Auto, Some(Sniffed::Xio)) => Some(Layout::Xio),
            (Format::Euroc, _) | (Format::Auto, Some(Sniffed::Euroc)) => Some(Layout::Euroc),
            _ => None,
        };
        let header = match &args.columns {
            Some(_) => None,
            None => Some(line.to_vec()),
        };
        Ok(Sink::Csv(Box::new(CsvRows {
            // Row by row, flushed: the helper thread would only add a hand-over.
            writer: TableWriter::with_pipeline(output, args.precision, false),
            header,
            args: args.clone(),
            spec: MappingSpec {
                layout,
                ..spec.clone()
            },
            conv: None,
            host_clock: None,
            line: 1,
            rejected: 0,
        })))
    }

    fn push(&mut self, line: &[u8]) -> Result<bool> {
        match self {
            Sink::Arduino(rows) => rows.push(line),
            Sink::Csv(rows) => rows.push(line),
        }
    }

    fn incomplete(&mut self, bytes: usize) -> Result<()> {
        match self {
            Sink::Arduino(rows) => {
                rows.decoder().incomplete();
                rows.reject(Reject::Incomplete(bytes))
            }
            Sink::Csv(rows) => {
                rows.line += 1;
                rows.reject(&format!(
                    "the stream ended inside this line ({bytes} bytes of it were read)"
                ))
            }
        }
    }

    fn summary(&mut self, end: &End) {
        match self {
            Sink::Arduino(rows) => rows.summary(Some(end)),
            Sink::Csv(rows) => rows.summary(end),
        }
    }
}

/// CSV lines written as canonical rows.
struct CsvRows<'w> {
    writer: TableWriter<&'w mut dyn Write>,
    /// The device's header line, or `None` with `--columns`.
    header: Option<Vec<u8>>,
    args: Args,
    spec: MappingSpec,
    /// Made from the first data line.
    conv: Option<Converter>,
    /// Without a time column: time from the host's clock, since the first sample.
    host_clock: Option<Instant>,
    line: u64,
    rejected: u64,
}

impl CsvRows<'_> {
    fn push(&mut self, text: &[u8]) -> Result<bool> {
        self.line += 1;
        if arduino::is_blank(text) {
            return Ok(true);
        }
        match self.convert(text) {
            Ok(limit_reached) => Ok(!limit_reached),
            Err(e) if !self.args.strict && !e.is_broken_pipe() && e.exit_code() == 1 => {
                self.reject(&crate::cli::describe(&e))?;
                Ok(true)
            }
            Err(e) => Err(e),
        }
    }

    /// Converts and writes one data line; true once the sample limit is reached.
    fn convert(&mut self, text: &[u8]) -> Result<bool> {
        let mut bytes = Vec::with_capacity(text.len() + 256);
        if let Some(h) = &self.header {
            bytes.extend_from_slice(h);
            bytes.push(b'\n');
        }
        bytes.extend_from_slice(text);
        bytes.push(b'\n');
        let opts = read_options(&self.args, self.args.columns.as_deref(), false);
        let mut r = TableReader::new(&bytes[..], &opts)?;
        if !r.read()? {
            return Ok(false);
        }
        if self.conv.is_none() {
            let mapping = Mapping::new(&self.spec, &r, None)?;
            let mut names: Vec<&str> = Vec::new();
            if mapping.t.is_none() {
                names.push(schema::T);
            }
            names.extend(mapping.names());
            self.writer.header(&names)?;
            self.writer.flush()?;
            self.conv = Some(Converter::new(mapping).dedup(self.args.dedup));
        }
        let conv = self.conv.as_mut().expect("made above");
        if conv.convert(&r, None)? == RowOutcome::Dropped {
            return Ok(false);
        }
        if conv.mapping().t.is_none() {
            let start = *self.host_clock.get_or_insert_with(Instant::now);
            let t = start.elapsed().as_secs_f64();
            conv.timing().push(t);
            self.writer.f64(t);
        }
        for (k, c) in conv.mapping().columns.iter().enumerate() {
            if c.numeric {
                self.writer.f64(conv.values()[k]);
            } else {
                self.writer.text(conv.field(k, &r, None));
            }
        }
        self.writer.end_row()?;
        self.writer.flush()?;
        let samples = conv.timing().samples();
        Ok(self.args.samples.is_some_and(|n| samples >= n))
    }

    fn reject(&mut self, reason: &str) -> Result<()> {
        if self.args.strict {
            return Err(Error::at_line(self.line, reason.to_string()));
        }
        self.rejected += 1;
        if !self.args.quiet && self.rejected <= WARN_LIMIT {
            warn(NAME, &format!("line {} skipped: {reason}", self.line));
        }
        Ok(())
    }

    fn summary(&mut self, end: &End) {
        if self.args.quiet {
            return;
        }
        let clock = if self.host_clock.is_some() {
            " (times from this computer's clock: the device sends none)"
        } else {
            ""
        };
        let mut s = match self.conv.as_mut() {
            Some(c) => {
                let dropped = c.dropped();
                let timing = c.timing();
                let mut s = timing.summary();
                if timing.duplicates() > 0 {
                    s.push_str(&super::duplicates_note(self.args.dedup, dropped));
                }
                s
            }
            None => "0 samples".to_string(),
        };
        s.push_str(&format!(
            "{clock}, {} lines rejected; ended: {end}",
            self.rejected
        ));
        crate::cli::note(NAME, &s);
    }
}
