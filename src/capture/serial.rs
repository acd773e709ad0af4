//! Live capture from a serial port: complete lines as they arrive, and why it ended.

use std::io::{self, Read};
use std::time::{Duration, Instant};

use crate::error::{Error, Result};

/// How a live stream ended.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum End {
    /// The device signalled end of stream.
    EndOfStream,
    /// The device went away (unplugged, or the other end of a pty closed).
    Disconnected(String),
    /// Ctrl-C or SIGTERM.
    Interrupted,
    /// `--samples` or `--duration` was reached, or the consumer asked to stop.
    Done,
}

impl std::fmt::Display for End {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            End::EndOfStream => f.write_str("end of stream"),
            End::Disconnected(why) => write!(f, "device disconnected ({why})"),
            End::Interrupted => f.write_str("interrupted"),
            End::Done => f.write_str("limit reached"),
        }
    }
}

/// Opens `path` at `baud` with a short read timeout, so stop conditions are polled.
pub fn open(path: &str, baud: u32) -> Result<Box<dyn serialport::SerialPort>> {
    serialport::new(path, baud)
        .timeout(Duration::from_millis(50))
        .open()
        .map_err(|e| Error::input(format!("cannot open serial port {path}: {}", e.description)))
}

/// The longest line kept, bytes: a device that never ends a line is not buffered
/// without limit (the first [`MAX_LINE`] bytes are handed on, as a line to reject).
pub const MAX_LINE: usize = 4096;

/// Reads `port` and calls `on_line` with each complete line (without its end: `\n`,
/// `\r\n` or a lone `\r`), until the stream ends, `stop` says so, `deadline` passes, or
/// `on_line` returns `Ok(false)`. Returns how it ended and how many bytes of an
/// unfinished last line were dropped.
pub fn for_each_line(
    port: &mut dyn Read,
    deadline: Option<Instant>,
    stop: &dyn Fn() -> bool,
    mut on_line: impl FnMut(&[u8]) -> Result<bool>,
) -> Result<(End, usize)> {
    let mut chunk = [0u8; 4096];
    let mut pending: Vec<u8> = Vec::with_capacity(256);
    // Inside a line past MAX_LINE: its rest is dropped up to its end.
    let mut overlong = false;
    let end = loop {
        if stop() {
            break End::Interrupted;
        }
        if deadline.is_some_and(|d| Instant::now() >= d) {
            break End::Done;
        }
        let n = match port.read(&mut chunk) {
            Ok(0) => break End::EndOfStream,
            Ok(n) => n,
            Err(e)
                if matches!(
                    e.kind(),
                    io::ErrorKind::TimedOut | io::ErrorKind::WouldBlock
                ) =>
            {
                continue;
            }
            Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
            Err(e) => break End::Disconnected(e.to_string()),
        };
        let mut rest = &chunk[..n];
        let mut keep_going = true;
        while let Some(pos) = rest.iter().position(|&b| b == b'\n' || b == b'\r') {
            pending.extend_from_slice(&rest[..pos]);
            rest = &rest[pos + 1..];
            // The \n of a \r\n gives an empty line, which consumers skip as blank; the
            // end of an overlong line only ends its dropping.
            if overlong {
                overlong = false;
            } else {
                keep_going = on_line(&pending)?;
            }
            pending.clear();
            if !keep_going {
                break;
            }
        }
        if !keep_going {
            return Ok((End::Done, 0));
        }
        if !overlong {
            pending.extend_from_slice(rest);
            if pending.len() > MAX_LINE {
                keep_going = on_line(&pending[..MAX_LINE])?;
                pending.clear();
                overlong = true;
                if !keep_going {
                    return Ok((End::Done, 0));
                }
            }
        }
    };
    Ok((end, pending.len()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splits_lines_across_chunks_and_reports_the_partial_tail() {
        let data = b"a b\nc d\npartial";
        let mut lines = Vec::new();
        let (end, partial) = for_each_line(&mut &data[..], None, &|| false, |l| {
            lines.push(String::from_utf8(l.to_vec()).unwrap());
            Ok(true)
        })
        .unwrap();
        assert_eq!(lines, ["a b", "c d"]);
        assert_eq!(end, End::EndOfStream);
        assert_eq!(partial, 7);
    }

    #[test]
    fn carriage_returns_end_lines_and_a_line_without_end_is_bounded() {
        let mut data = b"a\rb\r\nc\n".to_vec();
        data.extend(std::iter::repeat_n(b'x', 3 * MAX_LINE));
        data.extend(b"\nd\n");
        let mut lines = Vec::new();
        for_each_line(&mut &data[..], None, &|| false, |l| {
            lines.push(l.len().min(9));
            Ok(true)
        })
        .unwrap();
        // a, b, (the empty line of \r\n), c, the first MAX_LINE bytes, d.
        assert_eq!(lines, [1, 1, 0, 1, 9, 1]);
    }
}
