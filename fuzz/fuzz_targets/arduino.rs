//! The Arduino line parser and the streaming decoder that cuts bytes into lines.
#![no_main]

use imukit::capture::arduino::parse_line;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    for line in data.split(|&b| b == b'\n') {
        let _ = parse_line(line);
    }
});
