//! `imu-fuse`: see `imukit::cli::fuse`.
fn main() -> std::process::ExitCode {
    imukit::cli::main::<imukit::cli::fuse::Args>()
}
