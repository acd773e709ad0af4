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

#[test]
fn committed_completions_are_current() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../completions");
    for (name, script) in xtask::completions() {
        let committed = std::fs::read(dir.join(&name)).unwrap_or_else(|_| {
            panic!("completions/{name} is missing: run `cargo xtask completions`")
        });
        assert!(
            committed == script,
            "completions/{name} is stale: run `cargo xtask completions` and commit the result"
        );
    }
}

#[test]
fn every_subcommand_referred_to_has_a_page() {
    let pages = xtask::pages();
    let names: Vec<&str> = pages.iter().map(|(n, _)| n.as_str()).collect();
    for (name, roff) in &pages {
        let text = String::from_utf8_lossy(roff);
        // clap_mangen lists subcommands as `\fBimu\-sim\-square\fR(1)`.
        for r in text.split("\\fB").skip(1) {
            let Some((target, rest)) = r.split_once("\\fR") else {
                continue;
            };
            if !rest.starts_with("(1)") {
                continue;
            }
            let page = format!("{}.1", target.replace("\\-", "-"));
            assert!(
                names.contains(&page.as_str()),
                "{name} refers to {page}, which is not generated"
            );
        }
    }
}
