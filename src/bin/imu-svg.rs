//! `imu-svg`: see `imukit::cli::svg`.
fn main() -> std::process::ExitCode {
    imukit::cli::main::<imukit::cli::svg::Args>()
}
