//! `imu-integrate`: see `imukit::cli::integrate`.
fn main() -> std::process::ExitCode {
    imukit::cli::main::<imukit::cli::integrate::Args>()
}
