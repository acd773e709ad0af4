//! `imu-collect`: see `imukit::cli::collect`.
fn main() -> std::process::ExitCode {
    imukit::cli::main::<imukit::cli::collect::Args>()
}
