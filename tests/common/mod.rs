//! Helpers shared by the integration tests.

use std::path::PathBuf;

/// A file of the real recordings in `../shared/data`, or `None` (with a message) when
/// that folder is absent: it is beside the checkout in CI, not on a user's machine.
pub fn shared(rel: &str) -> Option<PathBuf> {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/data")
        .join(rel);
    if p.exists() {
        Some(p)
    } else {
        eprintln!(
            "skipped: {} is absent (it is only beside the checkout in CI)",
            p.display()
        );
        None
    }
}
