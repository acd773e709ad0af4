//! The tools' clap commands, for the man-page generator (`cargo xtask man`).

use clap::CommandFactory;

/// Every tool's clap command, in pipeline order.
pub fn commands() -> Vec<clap::Command> {
    vec![
        super::capture::Args::command(),
        super::sim::Args::command(),
        super::noise::Args::command(),
        super::calib::Args::command(),
        super::svg::Args::command(),
        super::est::Args::command(),
        super::detect::Args::command(),
        super::attitude::Args::command(),
        super::integrate::Args::command(),
        super::eval::Args::command(),
        super::fuse::Args::command(),
        super::design::Args::command(),
        super::collect::Args::command(),
        super::repl::Args::command(),
    ]
}
