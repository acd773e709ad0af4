//! Whether a tool may put work on a second thread: the machine has a second core and
//! `IMUKIT_THREADS=1` does not ask for one thread (the outputs are the same bytes
//! either way; the variable is there to check that, and for machines shared with
//! other jobs).

/// True when work may go to a second thread.
pub fn second_core() -> bool {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let one = std::env::var("IMUKIT_THREADS").is_ok_and(|v| v.trim() == "1");
    cores >= 2 && !one
}
