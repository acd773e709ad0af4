//! The table reader, both ways a tool reads a table: row by row (every field as a
//! number and as the time stamp) and whole columns into memory.
#![no_main]

use imukit::table::columns::load;
use imukit::table::{ReadOptions, TableReader};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(mut r) = TableReader::new(data, &ReadOptions::default()) {
        let n = r.headers().len();
        while let Ok(true) = r.read() {
            for i in 0..n {
                let _ = r.f64(i);
            }
            let _ = r.time(0);
        }
    }
    let _ = load(data, None);
});
