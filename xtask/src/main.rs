//! Project chores: `cargo xtask man` regenerates the man pages in `man/`.

use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let task = std::env::args().nth(1);
    match task.as_deref() {
        Some("man") => {
            let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../man");
            if let Err(e) = std::fs::create_dir_all(&dir) {
                eprintln!("xtask: cannot create {}: {e}", dir.display());
                return ExitCode::FAILURE;
            }
            for (name, roff) in xtask::pages() {
                let path = dir.join(&name);
                if let Err(e) = std::fs::write(&path, roff) {
                    eprintln!("xtask: cannot write {}: {e}", path.display());
                    return ExitCode::FAILURE;
                }
                println!("wrote man/{name}");
            }
            ExitCode::SUCCESS
        }
        _ => {
            eprintln!("usage: cargo xtask man");
            ExitCode::from(2)
        }
    }
}
