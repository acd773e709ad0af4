//! `imu-design`: see `imukit::cli::design`.
fn main() -> std::process::ExitCode {
    imukit::cli::main::<imukit::cli::design::Args>()
}
