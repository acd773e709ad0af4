//! Every capture format through imu-capture's engine: the first byte picks the format
//! (and whether counts are kept raw), the rest is the input.
#![no_main]

use clap::Parser;
use imukit::cli::capture::Args;
use libfuzzer_sys::fuzz_target;

const FORMATS: [&str; 5] = ["auto", "arduino7", "csv", "xio", "euroc"];

fuzz_target!(|data: &[u8]| {
    let Some((&pick, input)) = data.split_first() else {
        return;
    };
    let format = FORMATS[usize::from(pick) % FORMATS.len()];
    let mut argv = vec!["imu-capture", "-q", "--format", format];
    if pick & 0x80 != 0 {
        argv.push("--raw");
    }
    if pick & 0x40 != 0 && format == "csv" {
        argv.extend(["--map", "ax=a,ay=b,az=c", "--scale", "ax=g"]);
    }
    let Ok(args) = Args::try_parse_from(argv) else {
        return;
    };
    let mut out = Vec::new();
    let _ = imukit::cli::run_on(&args, &mut &input[..], &mut out);
});
