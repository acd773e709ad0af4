//! An adapter that turns blank-separated text into comma-separated text.

use std::io::{self, BufRead, BufReader, Read};

/// Reads lines of blank-separated fields and yields them comma-separated, so that one
/// CSV parser serves whitespace-delimited files too (IMU-TK's `.mat` text files).
pub struct WhitespaceToComma<R> {
    inner: BufReader<R>,
    line: Vec<u8>,
    out: Vec<u8>,
    pos: usize,
}

impl<R: Read> WhitespaceToComma<R> {
    /// Wraps `inner`.
    pub fn new(inner: R) -> Self {
        WhitespaceToComma {
            inner: BufReader::new(inner),
            line: Vec::new(),
            out: Vec::new(),
            pos: 0,
        }
    }

    fn refill(&mut self) -> io::Result<bool> {
        self.line.clear();
        self.out.clear();
        self.pos = 0;
        if self.inner.read_until(b'\n', &mut self.line)? == 0 {
            return Ok(false);
        }
        for (i, field) in self
            .line
            .split(|b| matches!(b, b' ' | b'\t' | b'\r' | b'\n'))
            .filter(|f| !f.is_empty())
            .enumerate()
        {
            if i > 0 {
                self.out.push(b',');
            }
            self.out.extend_from_slice(field);
        }
        self.out.push(b'\n');
        Ok(true)
    }
}

impl<R: Read> Read for WhitespaceToComma<R> {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        while self.pos == self.out.len() {
            if !self.refill()? {
                return Ok(0);
            }
        }
        let n = buf.len().min(self.out.len() - self.pos);
        buf[..n].copy_from_slice(&self.out[self.pos..self.pos + n]);
        self.pos += n;
        Ok(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn collapses_runs_of_blanks() {
        let mut s = String::new();
        WhitespaceToComma::new("  1.0   2\t3 \n4 5\r\n".as_bytes())
            .read_to_string(&mut s)
            .unwrap();
        assert_eq!(s, "1.0,2,3\n4,5\n");
    }
}
