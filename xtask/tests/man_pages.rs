//! The committed man pages are what `cargo xtask man` generates from the clap definitions.

use std::path::Path;

#[test]
fn committed_man_pages_are_current() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../man");
    for (name, roff) in xtask::pages() {
        let committed = std::fs::read(dir.join(&name))
            .unwrap_or_else(|_| panic!("man/{name} is missing: run `cargo xtask man`"));
        assert!(
            committed == roff,
            "man/{name} is stale: run `cargo xtask man` and commit the result"
        );
    }
}

#[test]
fn every_binary_has_a_page() {
    let names: Vec<String> = xtask::pages().into_iter().map(|(n, _)| n).collect();
    let bins = Path::new(env!("CARGO_MANIFEST_DIR")).join("../src/bin");
    for entry in std::fs::read_dir(bins).unwrap() {
        let file = entry.unwrap().file_name().into_string().unwrap();
        let page = file.replace(".rs", ".1");
        assert!(
            names.contains(&page),
            "{file} has no man page in cli::man::commands()"
        );
    }
}
