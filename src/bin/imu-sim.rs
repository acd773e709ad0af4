//! `imu-sim`: see `imukit::cli::sim`.
fn main() -> std::process::ExitCode {
    imukit::cli::main::<imukit::cli::sim::Args>()
}
