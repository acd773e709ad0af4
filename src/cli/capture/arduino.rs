//! Arduino logs, from a file or live from the serial port, written as rows.

use std::io::{BufRead, Write};

use super::{Args, NAME};
use crate::capture::arduino::{Decoded, Decoder, Reject};
use crate::capture::serial::End;
use crate::capture::timing::Step;
use crate::cli::{WARN_LIMIT, warn};
use crate::error::{Error, Result};
use crate::schema;
use crate::table::TableWriter;

/// Arduino lines written as rows, shared by the file and the live path.
pub(super) struct ArduinoRows<'w> {
    writer: TableWriter<&'w mut dyn Write>,
    decoder: Decoder,
    strict: bool,
    quiet: bool,
    dedup: bool,
    dropped: u64,
    flush_each_row: bool,
    limit: Option<u64>,
}

impl<'w> ArduinoRows<'w> {
    pub(super) fn new(
        args: &Args,
        output: &'w mut dyn Write,
        flush_each_row: bool,
    ) -> Result<Self> {
        // A live stream writes row by row: the helper thread would only add a
        // hand-over to every row.
        let mut writer = TableWriter::with_pipeline(output, args.precision, !flush_each_row);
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
            decoder: Decoder::new(args.accel_range, args.gyro_range, args.g, args.raw),
            strict: args.strict,
            quiet: args.quiet,
            dedup: args.dedup,
            dropped: 0,
            flush_each_row,
            limit: args.samples,
        })
    }

    /// The decoder's bookkeeping.
    pub(super) fn decoder(&mut self) -> &mut Decoder {
        &mut self.decoder
    }

    /// Handles one line; `Ok(false)` once the sample limit is reached.
    pub(super) fn push(&mut self, text: &[u8]) -> Result<bool> {
        let (t, values, step) = match self.decoder.decode(text) {
            Decoded::Blank => return Ok(true),
            Decoded::Rejected(reason) => {
                self.reject(reason)?;
                return Ok(true);
            }
            Decoded::Sample { t, values, step } => (t, values, step),
        };
        if step == Step::Duplicate && self.dedup {
            // A dt of 0: the same time as the sample before.
            self.decoder.timing().unpush();
            self.dropped += 1;
            return Ok(true);
        }
        if let Step::Gap(dt) = step
            && !self.quiet
            && self.decoder.timing().gaps() <= WARN_LIMIT
        {
            warn(
                NAME,
                &format!(
                    "line {}: gap of {:.1} ms before t = {:.3} s",
                    self.decoder.line(),
                    dt * 1e3,
                    t
                ),
            );
        }
        self.writer.f64(t);
        for v in values {
            self.writer.f64(v);
        }
        self.writer.end_row()?;
        if self.flush_each_row {
            self.writer.flush()?;
        }
        let samples = self.decoder.timing().samples();
        Ok(self.limit.is_none_or(|n| samples < n))
    }

    pub(super) fn reject(&mut self, reason: Reject) -> Result<()> {
        if self.strict {
            return Err(Error::at_line(self.decoder.line(), reason.to_string()));
        }
        if !self.quiet && self.decoder.rejected() <= WARN_LIMIT {
            warn(
                NAME,
                &format!("line {} skipped: {reason}", self.decoder.line()),
            );
        }
        Ok(())
    }

    pub(super) fn summary(&mut self, end: Option<&End>) {
        if self.quiet {
            return;
        }
        let timing = self.decoder.timing();
        let mut s = timing.summary();
        if timing.duplicates() > 0 {
            s.push_str(&super::duplicates_note(self.dedup, self.dropped));
        }
        s.push_str(&format!(", {} lines rejected", self.decoder.rejected()));
        if let Some(end) = end {
            s.push_str(&format!("; ended: {end}"));
        }
        crate::cli::note(NAME, &s);
    }
}

pub(super) fn capture_arduino(
    args: &Args,
    input: &mut dyn BufRead,
    output: &mut dyn Write,
) -> Result<()> {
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
    if rows.decoder.timing().samples() == 0 {
        return Err(Error::input(format!(
            "no valid samples in {} lines of input",
            rows.decoder.line()
        )));
    }
    Ok(())
}
