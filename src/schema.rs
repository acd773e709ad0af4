//! Column names and units of the canonical imukit table (DESIGN.md, "Data conventions").
//!
//! Every tool names its columns through these constants so that a rename happens in one place.

/// Time since the start of the recording, s.
pub const T: &str = "t";
/// Specific force (accelerometer) in the sensor frame, m/s².
pub const ACCEL: [&str; 3] = ["ax", "ay", "az"];
/// Angular rate (gyroscope) in the sensor frame, rad/s.
pub const GYRO: [&str; 3] = ["gx", "gy", "gz"];
/// Magnetic field in the sensor frame, µT (optional).
pub const MAG: [&str; 3] = ["mx", "my", "mz"];
/// Position in the navigation frame (z up), m.
pub const POS: [&str; 3] = ["px", "py", "pz"];
/// Velocity in the navigation frame, m/s.
pub const VEL: [&str; 3] = ["vx", "vy", "vz"];
/// Attitude quaternion, sensor to navigation (scalar first).
pub const QUAT: [&str; 4] = ["qw", "qx", "qy", "qz"];
/// 1 where the sensor is at rest, else 0.
pub const STILL: &str = "still";
/// The six inertial columns in their canonical order.
pub const IMU6: [&str; 6] = ["ax", "ay", "az", "gx", "gy", "gz"];

/// Standard gravity, m/s², used unless a tool is given `--g`.
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// Suffix of a column that holds raw sensor counts instead of SI units (`ax_raw`).
pub const RAW_SUFFIX: &str = "_raw";

/// The unit of a column from its name, for axis labels and summaries ("m/s²").
///
/// Multi-sensor columns (`ax.3`) and derived columns (`ax_sd`, `adev_gx`) take the
/// unit of their base column; unknown names give `None`.
pub fn unit_of(column: &str) -> Option<&'static str> {
    let base = column.split('.').next().unwrap_or(column);
    let base = base
        .strip_prefix("adev_")
        .unwrap_or(base)
        .trim_end_matches("_sd")
        .trim_end_matches("_lo")
        .trim_end_matches("_hi");
    if base.ends_with(RAW_SUFFIX) {
        return Some("counts");
    }
    Some(match base {
        "t" | "tau" | "start" | "end" | "duration" => "s",
        "ax" | "ay" | "az" => "m/s²",
        "gx" | "gy" | "gz" | "bgx" | "bgy" | "bgz" => "rad/s",
        "dgx" | "dgy" | "dgz" => "rad/s²",
        "mx" | "my" | "mz" => "µT",
        "px" | "py" | "pz" => "m",
        "vx" | "vy" | "vz" => "m/s",
        "roll" | "pitch" | "yaw" | "tilt" | "heading" => "°",
        "qw" | "qx" | "qy" | "qz" | "still" => "1",
        "f" => "Hz",
        _ => return None,
    })
}

/// The name of column `base` for sensor `k` of a multi-sensor table (`ax.3`).
pub fn indexed(base: &str, k: usize) -> String {
    format!("{base}.{k}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_follow_base_names() {
        assert_eq!(unit_of("ax"), Some("m/s²"));
        assert_eq!(unit_of("gz.31"), Some("rad/s"));
        assert_eq!(unit_of("adev_gx"), Some("rad/s"));
        assert_eq!(unit_of("px_sd"), Some("m"));
        assert_eq!(unit_of("ax_raw"), Some("counts"));
        assert_eq!(unit_of("banana"), None);
        assert_eq!(indexed("ax", 3), "ax.3");
    }
}
