//! Helpers shared by the integration tests (each test crate uses some of them).

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

/// Runs `bin` with `args` and `input` on its stdin; returns its stdout, failing the
/// test with its stderr when it does not succeed.
pub fn run(bin: &str, args: &[&str], input: Option<&[u8]>) -> Vec<u8> {
    let out = output(bin, args, input.unwrap_or_default());
    assert!(
        out.status.success(),
        "{bin} {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

/// Runs `bin` with `args` and `input` on its stdin (written from a thread, so a tool
/// that writes before it has read everything cannot block); returns what it did.
pub fn output(bin: impl AsRef<std::ffi::OsStr>, args: &[&str], input: &[u8]) -> Output {
    let mut cmd = Command::new(bin);
    cmd.args(args);
    output_of(&mut cmd, input)
}

/// Runs `cmd` (its environment set by the caller) with `input` on its stdin, as
/// [`output`] does.
pub fn output_of(cmd: &mut Command, input: &[u8]) -> Output {
    let mut child = cmd
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let data = input.to_vec();
    let writer = std::thread::spawn(move || stdin.write_all(&data));
    let out = child.wait_with_output().unwrap();
    let _ = writer.join();
    out
}

/// Says that a cross-check is skipped and why, in the test run's output (written to
/// the process's stderr, which the harness does not capture, so the line shows without
/// `--nocapture`); with `IMUKIT_NO_SKIP=1` (CI sets it) the skip is a failure instead, so
/// a run cannot pass having checked nothing.
pub fn skip(why: &str) {
    use std::io::Write as _;
    if std::env::var_os("IMUKIT_NO_SKIP").is_some_and(|v| v == "1") {
        panic!("{why}: IMUKIT_NO_SKIP=1 forbids skipping this check");
    }
    let _ = writeln!(std::io::stderr(), "skipped: {why}");
}

/// A file of the real recordings in `../shared/data`, or `None` (with a message) when
/// that folder is absent: it is beside the checkout in CI, not on a user's machine.
pub fn shared(rel: &str) -> Option<PathBuf> {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/data")
        .join(rel);
    if p.exists() {
        Some(p)
    } else {
        skip(&format!(
            "{} is absent (it is only beside the checkout in CI)",
            p.display()
        ));
        None
    }
}

/// A path named `name` in a fresh temporary directory that is removed with everything
/// in it when the value is dropped, so that a test's files do not outlive it (a
/// failing test's included).
pub struct TempPath {
    path: PathBuf,
    _dir: tempfile::TempDir,
}

impl TempPath {
    /// `name` in a new directory whose name starts with `prefix`.
    pub fn new(prefix: &str, name: &str) -> TempPath {
        let dir = tempfile::Builder::new().prefix(prefix).tempdir().unwrap();
        TempPath {
            path: dir.path().join(name),
            _dir: dir,
        }
    }
}

impl std::ops::Deref for TempPath {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.path
    }
}

impl AsRef<Path> for TempPath {
    fn as_ref(&self) -> &Path {
        &self.path
    }
}
