//! `imu-attitude`: see `imukit::cli::attitude`.
fn main() -> std::process::ExitCode {
    imukit::cli::main::<imukit::cli::attitude::Args>()
}
