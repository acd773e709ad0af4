//! Man pages from the tools' clap definitions (`cargo xtask man` writes them to `man/`).

use clap::CommandFactory;

/// Every tool's name and clap command, in pipeline order.
pub fn commands() -> Vec<clap::Command> {
    vec![
        super::capture::Args::command(),
        super::sim::Args::command(),
        super::noise::Args::command(),
        super::calib::Args::command(),
        super::svg::Args::command(),
        super::est::Args::command(),
        super::detect::Args::command(),
        super::integrate::Args::command(),
        super::eval::Args::command(),
        super::fuse::Args::command(),
        super::design::Args::command(),
        super::repl::Args::command(),
    ]
}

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
    commands()
        .into_iter()
        .map(|c| (format!("{}.1", c.get_name()), render(c)))
        .collect()
}
