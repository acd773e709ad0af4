//! `imu-calib`: see `imukit::cli::calib`.
fn main() -> std::process::ExitCode {
    imukit::cli::main::<imukit::cli::calib::Args>()
}
