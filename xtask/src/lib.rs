//! Project chores shared by the `xtask` binary and its tests: the man pages.

/// Renders the man page of `cmd` (roff).
pub fn render(cmd: clap::Command) -> Vec<u8> {
    let mut out = Vec::new();
    clap_mangen::Man::new(cmd)
        .render(&mut out)
        .expect("rendering into memory cannot fail");
    out
}

/// `(file name, roff)` of every tool's page, e.g. `("imu-capture.1", …)`.
pub fn pages() -> Vec<(String, Vec<u8>)> {
    imukit::cli::man::commands()
        .into_iter()
        .map(|c| (format!("{}.1", c.get_name()), render(c)))
        .collect()
}
