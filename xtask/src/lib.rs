//! Project chores shared by the `xtask` binary and its tests: the man pages and the
//! shell completions.

use clap_complete::Shell;

/// Renders the man page of `cmd` (roff).
pub fn render(cmd: clap::Command) -> Vec<u8> {
    let mut out = Vec::new();
    clap_mangen::Man::new(cmd)
        .render(&mut out)
        .expect("rendering into memory cannot fail");
    out
}

/// `(file name, roff)` of every tool's page, e.g. `("imu-capture.1", …)`, and one page
/// per subcommand, named as the parent's SUBCOMMANDS section refers to it
/// (`imu-sim-square.1`).
pub fn pages() -> Vec<(String, Vec<u8>)> {
    let mut out = Vec::new();
    for c in imukit::cli::man::commands() {
        let mut c = c;
        c.build();
        add_pages(&c, &mut out);
    }
    out
}

fn add_pages(cmd: &clap::Command, out: &mut Vec<(String, Vec<u8>)>) {
    let name = cmd.get_name().to_string();
    out.push((format!("{name}.1"), render(cmd.clone())));
    for sub in cmd.get_subcommands().filter(|s| s.get_name() != "help") {
        let full = format!("{name}-{}", sub.get_name());
        let bin = format!("{} {}", cmd.get_bin_name().unwrap_or(&name), sub.get_name());
        // clap keeps names as &'static str; the xtask runs once, so leaking is fine.
        let full: &'static str = Box::leak(full.into_boxed_str());
        let sub = sub.clone().name(full).bin_name(bin);
        add_pages(&sub, out);
    }
}

/// `(path under completions/, script)` of every tool's completion for bash, zsh and
/// fish, e.g. `("bash/imu-capture", …)`, `("zsh/_imu-capture", …)`.
pub fn completions() -> Vec<(String, Vec<u8>)> {
    let mut out = Vec::new();
    for mut c in imukit::cli::man::commands() {
        let name = c.get_name().to_string();
        for (shell, file) in [
            (Shell::Bash, format!("bash/{name}")),
            (Shell::Zsh, format!("zsh/_{name}")),
            (Shell::Fish, format!("fish/{name}.fish")),
        ] {
            let mut script = Vec::new();
            clap_complete::generate(shell, &mut c, name.clone(), &mut script);
            out.push((file, script));
        }
    }
    out
}
