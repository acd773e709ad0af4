//! `imu`: see `imukit::cli::repl`.
fn main() -> std::process::ExitCode {
    imukit::cli::main::<imukit::cli::repl::Args>()
}
