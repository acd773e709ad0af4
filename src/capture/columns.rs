//! Mapping foreign CSV columns onto canonical imukit columns, with unit scales.

use std::f64::consts::PI;

use crate::schema;

/// One output column: where it comes from and how it is scaled (`out = in × scale`).
#[derive(Debug, Clone, PartialEq)]
pub struct Mapped {
    /// Canonical output name (`ax`, or `ax_raw` for counts).
    pub name: String,
    /// Column name in the input.
    pub source: String,
    /// Factor to SI units.
    pub scale: f64,
}

/// The canonical columns a capture may produce, in output order.
pub const CANONICAL_ORDER: [&str; 10] = ["t", "ax", "ay", "az", "gx", "gy", "gz", "mx", "my", "mz"];

/// A named layout of a foreign CSV.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// x-io Technologies' CSV (Fusion, Gait-Tracking): s, °/s, g, µT.
    Xio,
    /// ASL/EuRoC `imu0/data.csv`: ns, rad/s, m/s².
    Euroc,
}

impl Layout {
    /// The columns of this layout as (canonical name, input header, scale for gravity `g`).
    pub fn columns(self, g: f64) -> Vec<Mapped> {
        let deg = PI / 180.0;
        let m = |name: &str, source: &str, scale: f64| Mapped {
            name: name.to_string(),
            source: source.to_string(),
            scale,
        };
        match self {
            Layout::Xio => vec![
                m("t", "Time (s)", 1.0),
                m("ax", "Accelerometer X (g)", g),
                m("ay", "Accelerometer Y (g)", g),
                m("az", "Accelerometer Z (g)", g),
                m("gx", "Gyroscope X (deg/s)", deg),
                m("gy", "Gyroscope Y (deg/s)", deg),
                m("gz", "Gyroscope Z (deg/s)", deg),
                m("mx", "Magnetometer X (uT)", 1.0),
                m("my", "Magnetometer Y (uT)", 1.0),
                m("mz", "Magnetometer Z (uT)", 1.0),
            ],
            Layout::Euroc => vec![
                m("t", "timestamp [ns]", 1e-9),
                m("ax", "a_RS_S_x [m s^-2]", 1.0),
                m("ay", "a_RS_S_y [m s^-2]", 1.0),
                m("az", "a_RS_S_z [m s^-2]", 1.0),
                m("gx", "w_RS_S_x [rad s^-1]", 1.0),
                m("gy", "w_RS_S_y [rad s^-1]", 1.0),
                m("gz", "w_RS_S_z [rad s^-1]", 1.0),
            ],
        }
    }

    /// Recognises a layout from a header row.
    pub fn detect(headers: &[String]) -> Option<Layout> {
        let has = |n: &str| headers.iter().any(|h| h == n);
        if has("Gyroscope X (deg/s)") && has("Accelerometer X (g)") {
            Some(Layout::Xio)
        } else if has("timestamp [ns]") && has("w_RS_S_x [rad s^-1]") {
            Some(Layout::Euroc)
        } else {
            None
        }
    }
}

/// The factor to SI of a scale: a non-zero number, or a unit name — `g` (the given
/// gravity), `mg`, `m/s2`, `deg/s` (or `dps`), `rad/s`, `mrad/s`, `s`, `ms`, `us`, `ns`,
/// `uT`, `nT`, `gauss`.
///
/// ```
/// use imukit::capture::columns::unit_factor;
/// assert_eq!(unit_factor("ms", 9.81), Some(1e-3));
/// assert_eq!(unit_factor("g", 9.81), Some(9.81));
/// assert_eq!(unit_factor("furlong", 9.81), None);
/// ```
pub fn unit_factor(text: &str, g: f64) -> Option<f64> {
    let t = text.trim();
    if let Ok(v) = t.parse::<f64>()
        && v.is_finite()
        && v != 0.0
    {
        return Some(v);
    }
    Some(match t {
        "g" => g,
        "mg" => g / 1000.0,
        "m/s2" | "m/s^2" | "rad/s" | "s" | "uT" | "1" => 1.0,
        "deg/s" | "dps" | "deg" => PI / 180.0,
        "mrad/s" => 1e-3,
        "ms" => 1e-3,
        "us" => 1e-6,
        "ns" => 1e-9,
        "nT" => 1e-3,
        "gauss" | "G" => 100.0,
        _ => return None,
    })
}

/// The unit names [`unit_factor`] knows.
pub const UNITS: &str = "g, mg, m/s2, deg/s, rad/s, mrad/s, s, ms, us, ns, uT, nT, gauss";

/// Puts mapped columns in canonical order (t, accelerometer, gyroscope, magnetometer),
/// others after them in the order given, and marks raw columns with `_raw`.
pub fn canonical_order(mut cols: Vec<Mapped>, raw: bool) -> Vec<Mapped> {
    let rank = |name: &str| {
        CANONICAL_ORDER
            .iter()
            .position(|c| *c == name)
            .unwrap_or(CANONICAL_ORDER.len())
    };
    cols.sort_by_key(|c| rank(&c.name));
    if raw {
        for c in &mut cols {
            if c.name != schema::T && rank(&c.name) < CANONICAL_ORDER.len() {
                c.name.push_str(schema::RAW_SUFFIX);
                c.scale = 1.0;
            }
        }
    }
    cols
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scales() {
        assert_eq!(unit_factor("g", 9.81), Some(9.81));
        assert_eq!(unit_factor("2.5", 9.81), Some(2.5));
        assert!((unit_factor("deg/s", 9.81).unwrap() - PI / 180.0).abs() < 1e-18);
        assert!(unit_factor("furlong", 9.81).is_none());
        assert!(unit_factor("0", 9.81).is_none());
    }

    #[test]
    fn order_puts_time_first() {
        let m = |n: &str| Mapped {
            name: n.into(),
            source: n.into(),
            scale: 2.0,
        };
        let out = canonical_order(vec![m("extra"), m("gx"), m("ax"), m("t")], true);
        let names: Vec<_> = out.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(names, ["t", "ax_raw", "gx_raw", "extra"]);
        assert_eq!(out[0].scale, 2.0);
        assert_eq!(out[1].scale, 1.0);
    }
}
