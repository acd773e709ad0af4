//! Every JSON document a tool loads: calibration, sensor parameters, array geometry,
//! noise report, and the Ferraris section list (CSV or JSON).
#![no_main]

use imukit::calib::file::CalibFile;
use imukit::calib::sections::Sections;
use imukit::noise::NoiseReport;
use imukit::sensor::SensorParams;
use imukit::sensor::geometry::Geometry;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(c) = CalibFile::from_json(text, "fuzz") {
        let _ = c.accel.correct(nalgebra::Vector3::new(1.0, 2.0, 9.8));
    }
    let _ = SensorParams::from_json(text, "fuzz");
    let _ = Geometry::from_json(text, "fuzz");
    let _ = imukit::document::parse::<NoiseReport>(text, "fuzz");
    let _ = Sections::parse(text);
});
