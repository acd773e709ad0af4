//! `imu-detect`: see `imukit::cli::detect`.
fn main() -> std::process::ExitCode {
    imukit::cli::main::<imukit::cli::detect::Args>()
}
