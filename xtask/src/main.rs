//! Project chores: `cargo xtask man` regenerates the man pages in `man/`, `cargo xtask
//! completions` the shell completions in `completions/`.

use std::path::PathBuf;
use std::process::ExitCode;

fn write_all(dir: &str, files: Vec<(String, Vec<u8>)>) -> ExitCode {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join(dir);
    for (name, text) in files {
        let path = root.join(&name);
        let parent = path.parent().expect("a file under the folder");
        if let Err(e) = std::fs::create_dir_all(parent).and_then(|()| std::fs::write(&path, text)) {
            eprintln!("xtask: cannot write {}: {e}", path.display());
            return ExitCode::FAILURE;
        }
        println!("wrote {dir}/{name}");
    }
    ExitCode::SUCCESS
}

fn main() -> ExitCode {
    match std::env::args().nth(1).as_deref() {
        Some("man") => write_all("man", xtask::pages()),
        Some("completions") => write_all("completions", xtask::completions()),
        _ => {
            eprintln!("usage: cargo xtask man|completions");
            ExitCode::from(2)
        }
    }
}
