//! Numbers read and copied: `parse_f64` gives fast_float's value to the bit (blanks
//! trimmed), and a text the reader vouches for is what the writer writes for it.
#![no_main]

use imukit::table::shortest::is_shortest;
use imukit::table::{parse_f64, write_f64};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let want = fast_float2::parse::<f64, _>(data.trim_ascii()).ok();
    let got = parse_f64(data);
    assert_eq!(got.map(f64::to_bits), want.map(f64::to_bits));
    if let Some(v) = got
        && is_shortest(data, v)
    {
        let mut out = Vec::new();
        write_f64(&mut out, &mut zmij::Buffer::new(), v, None);
        assert_eq!(out, data);
    }
});
