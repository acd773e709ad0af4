//! `imu-est`: see `imukit::cli::est`.
fn main() -> std::process::ExitCode {
    imukit::cli::main::<imukit::cli::est::Args>()
}
