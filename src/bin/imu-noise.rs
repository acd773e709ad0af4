//! `imu-noise`: see `imukit::cli::noise`.
fn main() -> std::process::ExitCode {
    imukit::cli::main::<imukit::cli::noise::Args>()
}
