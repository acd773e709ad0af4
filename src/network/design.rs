//! Sizing an array for a target precision: the budget of every term for one sensor and
//! for N, the smallest N that meets the target or why none does and what would, the
//! geometry's Cramér–Rao bound, and a Monte Carlo check — the `imukit.design.v1` report
//! and its text form.
//!
//! ```
//! use imukit::network::budget::NoiseModel;
//! use imukit::network::design::{Design, Quantity};
//! use imukit::sensor::{MPU9250_ACCEL_DENSITY, MPU9250_GYRO_DENSITY};
//!
//! let design = Design {
//!     model: NoiseModel {
//!         na: MPU9250_ACCEL_DENSITY,
//!         ng: MPU9250_GYRO_DENSITY,
//!         ka: 0.0,
//!         kg: 0.0,
//!         ba: 0.0,
//!         bg: 0.0,
//!         shared_bias: false,
//!     },
//!     horizon: 10.0,
//!     g: 9.80665,
//!     quantity: Quantity::Position,
//!     target: Some(0.01),
//!     n: None,
//! };
//! let report = design.report();
//! // 13 cm for one MPU-9250 after 10 s; 176 of them for 1 cm.
//! assert!((report.total_one - 0.1324).abs() < 1e-3);
//! assert_eq!(report.smallest_n, Some(Some(176)));
//! assert!(report.to_string().contains("smallest N meeting 0.01 m: 176"));
//! ```

use std::fmt;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::budget::{NoiseModel, Term, budget, smallest_n};
use super::fuse::{Noise, crlb};
use crate::document::Document;
use crate::sensor::Geometry;

/// What the target is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Horizontal position, m.
    Position,
    /// Tilt, shown in degrees (SI inside: rad).
    Tilt,
}

impl Quantity {
    /// Its name in the report.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Position => "horizontal position",
            Quantity::Tilt => "tilt",
        }
    }

    /// The unit it is shown in.
    pub fn unit(self) -> &'static str {
        match self {
            Quantity::Position => "m",
            Quantity::Tilt => "°",
        }
    }

    /// From the SI σ to the unit shown.
    pub fn scale(self) -> f64 {
        match self {
            Quantity::Position => 1.0,
            Quantity::Tilt => 1f64.to_degrees(),
        }
    }
}

/// The question: a noise model, a horizon, and a target (SI: m, or rad for tilt).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Design {
    /// One sensor's noise and residual biases.
    pub model: NoiseModel,
    /// Horizon of free inertial navigation, s.
    pub horizon: f64,
    /// Gravity, m/s².
    pub g: f64,
    /// What the target is about.
    pub quantity: Quantity,
    /// Target σ, SI.
    pub target: Option<f64>,
    /// Array size to show; `None`: the smallest that meets the target (1 without one).
    pub n: Option<usize>,
}

/// One term of the report, in the unit shown.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TermLine {
    /// The term.
    pub term: Term,
    /// σ for one sensor.
    pub one: f64,
    /// σ for N sensors.
    pub array: f64,
}

/// What would meet a target no N meets.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Advice {
    /// σ of the terms that do not average, in the unit shown.
    pub shared_terms: f64,
    /// Factor the biases must be scaled by.
    pub bias_scale_needed: f64,
    /// The accelerometer bias that would do, m/s².
    pub ba_needed: f64,
    /// The gyro bias that would do, rad/s.
    pub bg_needed: f64,
    /// The longest horizon that meets the target, s.
    pub longest_horizon_s: f64,
}

/// The geometry's Cramér–Rao bound per sample of [ω, ω̇, s] (σ of each component).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CrlbSummary {
    /// Sensors in the array.
    pub sensors: usize,
    /// Largest distance of a sensor from the origin, m.
    pub radius_m: f64,
    /// The angular rate of the bound, rad/s.
    pub omega: [f64; 3],
    /// Sampling rate, Hz.
    pub rate_hz: f64,
    /// σ of ω, rad/s.
    pub w_sd: Vec<f64>,
    /// σ of ω̇, rad/s².
    pub dw_sd: Vec<f64>,
    /// σ of the specific force, m/s².
    pub s_sd: Vec<f64>,
    /// σ_g/√N, rad/s.
    pub w_sd_gyro_average: f64,
    /// Information about ω beyond the gyros' (0: only the √N averaging counts).
    pub w_accel_information_gain: f64,
    /// σ_a/√N, m/s².
    pub s_sd_average: f64,
}

/// A Monte Carlo check of the position budget.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct McSummary {
    /// Runs.
    pub runs: usize,
    /// Sensors per run.
    pub n: usize,
    /// The budget's σ, m.
    pub predicted: f64,
    /// The runs' RMS error, m.
    pub observed: f64,
    /// observed / predicted.
    pub ratio: f64,
}

/// The `imukit.design.v1` report (written with its keys in alphabetical order).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignReport {
    /// Always `imukit.design.v1`.
    pub format: String,
    /// What the numbers are about.
    pub quantity: String,
    /// Their unit.
    pub unit: String,
    /// Horizon used, s.
    pub horizon_s: f64,
    /// Array size of the `array` column.
    pub n: usize,
    /// The noise model.
    pub noise: NoiseModel,
    /// Every term.
    pub terms: Vec<TermLine>,
    /// Root sum of squares for one sensor.
    pub total_one: f64,
    /// Root sum of squares for N.
    pub total_array: f64,
    /// The largest term at N.
    pub dominant: Term,
    /// The target, in the unit shown.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub target: Option<f64>,
    /// With a target: the smallest N meeting it, `null` when none does.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "crate::document::double_option"
    )]
    pub smallest_n: Option<Option<usize>>,
    /// When no N meets the target: what would.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub advice: Option<Advice>,
    /// With a geometry: its bound.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub crlb: Option<CrlbSummary>,
    /// With a Monte Carlo check: its result.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mc: Option<McSummary>,
}

impl Document for DesignReport {
    const FORMAT: &'static str = "imukit.design.v1";
}

impl Design {
    /// σ of each term after `t` seconds for one sensor, in SI.
    pub fn term_sd(&self, t: f64) -> impl Fn(Term) -> f64 + use<> {
        let (model, g, quantity) = (self.model, self.g, self.quantity);
        move |term: Term| match quantity {
            Quantity::Tilt => term.attitude_sd(&model, t),
            Quantity::Position => term.position_sd(&model, g, t),
        }
    }

    /// The budget, the smallest N and, when no N will do, what would.
    pub fn report(&self) -> DesignReport {
        let sd = self.term_sd(self.horizon);
        let needed = self.target.map(|t| smallest_n(&self.model, t, &sd));
        let n = self.n.or(needed.flatten()).unwrap_or(1);
        let (lines, one, array) = budget(&self.model, n, &sd);
        let dominant = lines
            .iter()
            .max_by(|a, b| a.array.total_cmp(&b.array))
            .map(|l| l.term)
            .expect("six terms");
        let scale = self.quantity.scale();
        let advice = match (self.target, needed) {
            (Some(target), Some(None)) => Some(self.advice(target)),
            _ => None,
        };
        DesignReport {
            format: <DesignReport as Document>::FORMAT.to_string(),
            quantity: self.quantity.name().to_string(),
            unit: self.quantity.unit().to_string(),
            horizon_s: self.horizon,
            n,
            noise: self.model,
            terms: lines
                .iter()
                .map(|l| TermLine {
                    term: l.term,
                    one: l.one * scale,
                    array: l.array * scale,
                })
                .collect(),
            total_one: one * scale,
            total_array: array * scale,
            dominant,
            target: self.target.map(|t| t * scale),
            smallest_n: needed,
            advice,
            crlb: None,
            mc: None,
        }
    }

    /// What would meet `target` (SI) when no N does.
    pub fn advice(&self, target: f64) -> Advice {
        let sd = self.term_sd(self.horizon);
        let shared: f64 = Term::ALL
            .iter()
            .filter(|t| !t.averages(&self.model))
            .map(|&t| sd(t).powi(2))
            .sum::<f64>()
            .sqrt();
        let factor = target / shared;
        Advice {
            shared_terms: shared * self.quantity.scale(),
            bias_scale_needed: factor,
            ba_needed: self.model.ba * factor,
            bg_needed: self.model.bg * factor,
            longest_horizon_s: self.longest_horizon(1_000_000, target),
        }
    }

    /// The longest horizon whose total for `n` sensors stays under `target` (bisection).
    pub fn longest_horizon(&self, n: usize, target: f64) -> f64 {
        let total = |t: f64| budget(&self.model, n, self.term_sd(t)).2;
        let (mut lo, mut hi) = (0.0, 1e6);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if total(mid) <= target {
                lo = mid
            } else {
                hi = mid
            }
        }
        lo
    }

    /// The total and every term (unit shown) at `n` sensors after `t` seconds.
    pub fn row(&self, n: usize, t: f64) -> (f64, [f64; 6]) {
        let (lines, _, total) = budget(&self.model, n, self.term_sd(t));
        let scale = self.quantity.scale();
        (
            total * scale,
            std::array::from_fn(|k| lines[k].array * scale),
        )
    }
}

/// The Cramér–Rao bound of `geometry` at rate `omega` (rad/s) for white noise of
/// `model` sampled at `rate` Hz.
pub fn crlb_summary(
    geometry: &Geometry,
    model: &NoiseModel,
    omega: Vector3<f64>,
    rate: f64,
) -> CrlbSummary {
    let root = rate.sqrt();
    let (sa, sg) = (model.na * root, model.ng * root);
    let b = crlb(geometry, &Noise::uniform(geometry.len(), sa, sg), &omega);
    let k = geometry.len() as f64;
    let sd: Vec<f64> = (0..9).map(|i| b[(i, i)].max(0.0).sqrt()).collect();
    let best_w = sd[0..3].iter().cloned().fold(f64::INFINITY, f64::min);
    CrlbSummary {
        sensors: geometry.len(),
        radius_m: geometry.radius(),
        omega: [omega.x, omega.y, omega.z],
        rate_hz: rate,
        w_sd: sd[0..3].to_vec(),
        dw_sd: sd[3..6].to_vec(),
        s_sd: sd[6..9].to_vec(),
        w_sd_gyro_average: sg / k.sqrt(),
        w_accel_information_gain: (sg / k.sqrt() / best_w).powi(2) - 1.0,
        s_sd_average: sa / k.sqrt(),
    }
}

/// A number as JSON writes it (`10.0`, not `10`), for text that always showed it so.
fn json_number(x: f64) -> String {
    serde_json::to_string(&x).unwrap_or_else(|_| x.to_string())
}

impl fmt::Display for DesignReport {
    /// The report as text: the budget table, the dominant term, the smallest N or the
    /// advice, and the bound and the Monte Carlo check when present.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (n, unit) = (self.n, &self.unit);
        writeln!(
            f,
            "{} error after {} s of free inertial navigation ({unit}, 1σ):",
            self.quantity,
            json_number(self.horizon_s)
        )?;
        writeln!(
            f,
            "  {:<40} {:>12} {:>12}",
            "term",
            "1 sensor",
            format!("N = {n}")
        )?;
        for l in &self.terms {
            writeln!(
                f,
                "  {:<40} {:>12.4e} {:>12.4e}",
                l.term.name(),
                l.one,
                l.array
            )?;
        }
        writeln!(
            f,
            "  {:<40} {:>12.4e} {:>12.4e}",
            "total (root sum of squares)", self.total_one, self.total_array
        )?;
        writeln!(f, "dominant at N = {n}: {}", self.dominant.name())?;
        if let Some(target) = self.target {
            match (self.smallest_n.flatten(), &self.advice) {
                (Some(k), _) => writeln!(f, "smallest N meeting {target} {unit}: {k}")?,
                (None, Some(a)) => writeln!(
                    f,
                    "no N meets {target} {unit}: the shared biases alone give {:.4e} {unit}.\n\
                     What would: biases {:.3}× smaller (b_a {:.3e} m/s², b_g {:.3e} rad/s), \
                     or a horizon of at most {:.3} s (--zupt-every bounds it).",
                    a.shared_terms,
                    1.0 / a.bias_scale_needed,
                    a.ba_needed,
                    a.bg_needed,
                    a.longest_horizon_s,
                )?,
                (None, None) => {}
            }
        }
        if let Some(c) = &self.crlb {
            let v = |x: &[f64]| -> String {
                x.iter()
                    .map(|x| format!("{x:.4e}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            writeln!(
                f,
                "Cramér–Rao bound per sample, {} sensors within {:.4} m, ω = ({}) rad/s, {} Hz:\n\
                 \x20 ω   {} rad/s   (gyro average σ_g/√N = {:.4e}; the accelerometers add up to {:.1} % information)\n\
                 \x20 ω̇   {} rad/s²\n\
                 \x20 s   {} m/s²   (average σ_a/√N = {:.4e})",
                c.sensors,
                c.radius_m,
                v(&c.omega),
                json_number(c.rate_hz),
                v(&c.w_sd),
                c.w_sd_gyro_average,
                100.0 * c.w_accel_information_gain,
                v(&c.dw_sd),
                v(&c.s_sd),
                c.s_sd_average,
            )?;
        }
        if let Some(m) = &self.mc {
            writeln!(
                f,
                "Monte Carlo, {} runs of N = {}: predicted {:.4e} m, observed {:.4e} m (ratio {:.3})",
                m.runs, m.n, m.predicted, m.observed, m.ratio,
            )?;
        }
        Ok(())
    }
}
