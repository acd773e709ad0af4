//! `imu-capture`: see `imukit::cli::capture`.
fn main() -> std::process::ExitCode {
    imukit::cli::main::<imukit::cli::capture::Args>()
}
