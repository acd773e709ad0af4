//! Cooperative interruption: a flag that an interactive front end (the `imu` REPL's
//! Ctrl-C handler) raises and that the table reader and writer poll every
//! [`POLL_ROWS`] rows, so a long command stops with [`Error::Interrupted`] and the
//! session that ran it lives on. Nothing raises it in the one-shot tools, where Ctrl-C
//! ends the process as usual.

use std::sync::atomic::{AtomicBool, Ordering};

use crate::error::{Error, Result};

static REQUESTED: AtomicBool = AtomicBool::new(false);

/// Rows between two polls of the flag.
pub const POLL_ROWS: u64 = 1024;

/// Asks the running command to stop (async-signal-safe: one atomic store).
pub fn request() {
    REQUESTED.store(true, Ordering::Relaxed);
}

/// Lowers the flag (before a new command).
pub fn clear() {
    REQUESTED.store(false, Ordering::Relaxed);
}

/// `Err(Error::Interrupted)` when a stop was asked for.
pub fn check() -> Result<()> {
    if REQUESTED.load(Ordering::Relaxed) {
        Err(Error::Interrupted)
    } else {
        Ok(())
    }
}
