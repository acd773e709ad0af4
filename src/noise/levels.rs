//! White-noise σ per sample of each column, from what the user knows: σ given for the
//! accelerometer and the gyroscope, else a noise report's (white density × √rate).

use super::report::NoiseReport;

/// σ per sample by column: given values first, then the report.
///
/// ```
/// use imukit::noise::levels::NoiseLevels;
/// let levels = NoiseLevels::new(Some(0.02), None, None);
/// assert_eq!(levels.column("ay"), Some(0.02));
/// assert_eq!(levels.triad('a'), Some(0.02));
/// assert_eq!(levels.column("gx"), None);
/// ```
#[derive(Debug, Clone, Default)]
pub struct NoiseLevels {
    accel: Option<f64>,
    gyro: Option<f64>,
    report: Option<NoiseReport>,
}

impl NoiseLevels {
    /// Levels from a given accelerometer σ (m/s²), gyroscope σ (rad/s) and report.
    pub fn new(accel: Option<f64>, gyro: Option<f64>, report: Option<NoiseReport>) -> Self {
        NoiseLevels {
            accel,
            gyro,
            report,
        }
    }

    /// σ of one column (`ax`, `gz_raw`, `ax.3`): the given accelerometer or gyroscope σ,
    /// else the report's white density × √rate (its std when it has no density).
    pub fn column(&self, name: &str) -> Option<f64> {
        let given = match name.chars().next() {
            Some('a') => self.accel,
            Some('g') => self.gyro,
            _ => None,
        };
        given.or_else(|| self.report.as_ref()?.white_sigma(name))
    }

    /// The mean σ of a triad (`a` for ax, ay, az; `g` for gx, gy, gz), if known.
    pub fn triad(&self, prefix: char) -> Option<f64> {
        self.sensor_triad(prefix, None)
    }

    /// The mean σ of a triad of sensor `k` of an array (`ax.k` …), or of the single
    /// sensor with `None`.
    pub fn sensor_triad(&self, prefix: char, k: Option<usize>) -> Option<f64> {
        let suffix = k.map_or(String::new(), |k| format!(".{k}"));
        let v: Vec<f64> = ["x", "y", "z"]
            .iter()
            .filter_map(|a| self.column(&format!("{prefix}{a}{suffix}")))
            .collect();
        (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
    }

    /// True when neither a σ nor a report was given.
    pub fn is_empty(&self) -> bool {
        self.accel.is_none() && self.gyro.is_none() && self.report.is_none()
    }
}
