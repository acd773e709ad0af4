//! `imu-eval`: see `imukit::cli::eval`.
fn main() -> std::process::ExitCode {
    imukit::cli::main::<imukit::cli::eval::Args>()
}
