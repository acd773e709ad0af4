//! MPU-9250 full-scale ranges and their nominal sensitivities (thesis 3.1.1–3.1.2).

use std::f64::consts::PI;
use std::fmt;
use std::str::FromStr;

/// Accelerometer full-scale range.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AccelRange {
    /// ±2 g, 16384 LSB/g (the thesis's choice).
    #[default]
    G2,
    /// ±4 g, 8192 LSB/g.
    G4,
    /// ±8 g, 4096 LSB/g.
    G8,
    /// ±16 g, 2048 LSB/g.
    G16,
}

impl AccelRange {
    /// Counts per g.
    pub fn lsb_per_g(self) -> f64 {
        match self {
            AccelRange::G2 => 16384.0,
            AccelRange::G4 => 8192.0,
            AccelRange::G8 => 4096.0,
            AccelRange::G16 => 2048.0,
        }
    }

    /// m/s² per count for gravity `g` (m/s²).
    pub fn si_per_count(self, g: f64) -> f64 {
        g / self.lsb_per_g()
    }

    /// Full scale in g.
    pub fn full_scale_g(self) -> f64 {
        match self {
            AccelRange::G2 => 2.0,
            AccelRange::G4 => 4.0,
            AccelRange::G8 => 8.0,
            AccelRange::G16 => 16.0,
        }
    }
}

impl FromStr for AccelRange {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s.trim().to_ascii_lowercase().trim_end_matches('g') {
            "2" => Ok(AccelRange::G2),
            "4" => Ok(AccelRange::G4),
            "8" => Ok(AccelRange::G8),
            "16" => Ok(AccelRange::G16),
            _ => Err(format!(
                "{s:?} is not an accelerometer range: use 2g, 4g, 8g or 16g"
            )),
        }
    }
}

impl fmt::Display for AccelRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}g", self.full_scale_g())
    }
}

/// Gyroscope full-scale range.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum GyroRange {
    /// ±250 °/s, 131 LSB/(°/s) (the thesis's choice).
    #[default]
    Dps250,
    /// ±500 °/s, 65.5 LSB/(°/s).
    Dps500,
    /// ±1000 °/s, 32.8 LSB/(°/s).
    Dps1000,
    /// ±2000 °/s, 16.4 LSB/(°/s).
    Dps2000,
}

impl GyroRange {
    /// Counts per °/s.
    pub fn lsb_per_dps(self) -> f64 {
        match self {
            GyroRange::Dps250 => 131.0,
            GyroRange::Dps500 => 65.5,
            GyroRange::Dps1000 => 32.8,
            GyroRange::Dps2000 => 16.4,
        }
    }

    /// rad/s per count.
    pub fn si_per_count(self) -> f64 {
        PI / 180.0 / self.lsb_per_dps()
    }

    /// Full scale in °/s.
    pub fn full_scale_dps(self) -> f64 {
        match self {
            GyroRange::Dps250 => 250.0,
            GyroRange::Dps500 => 500.0,
            GyroRange::Dps1000 => 1000.0,
            GyroRange::Dps2000 => 2000.0,
        }
    }
}

impl FromStr for GyroRange {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s.trim().to_ascii_lowercase().trim_end_matches("dps") {
            "250" => Ok(GyroRange::Dps250),
            "500" => Ok(GyroRange::Dps500),
            "1000" => Ok(GyroRange::Dps1000),
            "2000" => Ok(GyroRange::Dps2000),
            _ => Err(format!(
                "{s:?} is not a gyroscope range: use 250, 500, 1000 or 2000 (°/s)"
            )),
        }
    }
}

impl fmt::Display for GyroRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}dps", self.full_scale_dps())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nominal_sensitivities() {
        assert_eq!(16384.0 * AccelRange::G2.si_per_count(9.80665), 9.80665);
        assert!((131.0 * GyroRange::Dps250.si_per_count() - PI / 180.0).abs() < 1e-18);
        assert_eq!("16g".parse::<AccelRange>().unwrap(), AccelRange::G16);
        assert_eq!("2000dps".parse::<GyroRange>().unwrap(), GyroRange::Dps2000);
        assert!("3g".parse::<AccelRange>().is_err());
    }
}
