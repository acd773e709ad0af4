//! The noise report (`imukit.noise.v1`): sampling, and per column the moments, the
//! normality and whiteness tests, the white-noise density and the Allan fit.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::table::gaps::GAP_FACTOR;

use super::acf::{autocorrelation, ljung_box, share_outside_band};
use super::allan::{self, AllanFit, AllanPoint};
use super::moments::Moments;
use super::normality::{TestResult, anderson_darling, jarque_bera};
use super::psd::{welch, white_density};

/// The `imukit.noise.v1` document.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NoiseReport {
    /// Always `imukit.noise.v1`.
    pub format: String,
    /// Significance level of the verdicts.
    pub alpha: f64,
    /// Sampling.
    pub timing: Timing,
    /// Per column, by name.
    #[serde(serialize_with = "columns_sorted")]
    pub columns: BTreeMap<String, ColumnReport>,
}

impl crate::document::Document for NoiseReport {
    const FORMAT: &'static str = "imukit.noise.v1";

    /// The figures the estimators and the designer read must be finite and not
    /// negative, and the rate positive.
    fn validate(&self) -> Result<(), String> {
        let rate = self.timing.rate;
        if !(rate.is_finite() && rate > 0.0) {
            return Err(format!("timing.rate is {rate}, not a positive rate in Hz"));
        }
        for (name, c) in &self.columns {
            let a = &c.allan;
            let figures = [
                ("white_density_psd", c.white_density_psd),
                ("std", Some(c.moments.std)),
                ("adev_1s", c.adev_1s),
                ("allan.quantization", a.quantization.map(|k| k.value)),
                (
                    "allan.random_walk_white",
                    a.random_walk_white.map(|k| k.value),
                ),
                (
                    "allan.bias_instability",
                    a.bias_instability.map(|k| k.value),
                ),
                (
                    "allan.rate_random_walk",
                    a.rate_random_walk.map(|k| k.value),
                ),
            ];
            for (field, v) in figures {
                if let Some(v) = v
                    && !(v.is_finite() && v >= 0.0)
                {
                    return Err(format!(
                        "columns.{name}.{field} is {v}: a noise level is a finite number ≥ 0"
                    ));
                }
            }
        }
        Ok(())
    }
}

/// Each column's fields in alphabetical order, the order the report has always had.
fn columns_sorted<S: serde::Serializer>(
    columns: &BTreeMap<String, ColumnReport>,
    s: S,
) -> Result<S::Ok, S::Error> {
    let sorted: Result<BTreeMap<&String, serde_json::Value>, _> = columns
        .iter()
        .map(|(k, c)| serde_json::to_value(c).map(|v| (k, v)))
        .collect();
    sorted.map_err(serde::ser::Error::custom)?.serialize(s)
}

impl NoiseReport {
    /// The report of the named columns.
    pub fn new(timing: Timing, columns: BTreeMap<String, ColumnReport>) -> NoiseReport {
        NoiseReport {
            format: <NoiseReport as crate::document::Document>::FORMAT.to_string(),
            alpha: ALPHA,
            timing,
            columns,
        }
    }

    /// The column of this name (a `_raw` suffix ignored).
    pub fn column(&self, name: &str) -> Option<&ColumnReport> {
        self.columns
            .get(name.trim_end_matches(crate::schema::RAW_SUFFIX))
    }

    /// White-noise σ per sample of a column: its PSD white density × √rate, or its
    /// standard deviation when it has no density (units); none when that is zero (a
    /// constant column says nothing of the noise).
    pub fn white_sigma(&self, name: &str) -> Option<f64> {
        let c = self.column(name)?;
        c.white_density_psd
            .map(|d| d * self.timing.rate.sqrt())
            .or(Some(c.moments.std))
            .filter(|&s| s > 0.0)
    }

    /// The mean over a triad (`ax ay az` for prefix `a`; `ax.3 …` with `suffix` `.3`)
    /// of what `f` gives for each of its columns present.
    pub fn triad_mean(
        &self,
        prefix: char,
        suffix: &str,
        f: impl Fn(&ColumnReport) -> Option<f64>,
    ) -> Option<f64> {
        let v: Vec<f64> = ["x", "y", "z"]
            .iter()
            .filter_map(|a| self.column(&format!("{prefix}{a}{suffix}")).and_then(&f))
            .collect();
        (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
    }
}

/// Significance level of the plain verdict.
pub const ALPHA: f64 = 0.01;

/// Sample-interval statistics of a recording.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Timing {
    /// Samples.
    pub n: usize,
    /// Duration, s.
    pub duration: f64,
    /// Rate used for densities and τ, Hz.
    pub rate: f64,
    /// Median interval, s.
    pub dt_median: f64,
    /// Smallest interval, s.
    pub dt_min: f64,
    /// Largest interval, s.
    pub dt_max: f64,
    /// Standard deviation of the intervals, s.
    pub dt_std: f64,
    /// True when the intervals spread by more than 10 % of the median: densities and
    /// Allan deviations then assume the nominal rate.
    pub non_uniform: bool,
}

impl Timing {
    /// Statistics of time stamps `t` (strictly increasing), with `rate` to override the median.
    pub fn of(t: &[f64], rate: Option<f64>) -> Timing {
        let mut dts: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
        let n = t.len();
        let duration = t.last().copied().unwrap_or(0.0) - t.first().copied().unwrap_or(0.0);
        let mean = dts.iter().sum::<f64>() / dts.len().max(1) as f64;
        let std =
            (dts.iter().map(|d| (d - mean).powi(2)).sum::<f64>() / dts.len().max(1) as f64).sqrt();
        let (min, max) = dts
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(a, b), d| (a.min(*d), b.max(*d)));
        dts.sort_unstable_by(f64::total_cmp);
        let median = dts.get(dts.len() / 2).copied().unwrap_or(f64::NAN);
        Timing {
            n,
            duration,
            // (n − 1)/duration rather than 1/median: exact for evenly spaced stamps. With
            // gaps (samples lost) that mean is below the rate the samples were taken at.
            rate: rate
                .or_else(|| {
                    if max > GAP_FACTOR * median {
                        Some(1.0 / median)
                    } else {
                        crate::sensor::sample_rate(t)
                    }
                })
                .unwrap_or(1.0 / median),
            dt_median: median,
            dt_min: min,
            dt_max: max,
            dt_std: std,
            non_uniform: (max - min) > 0.1 * median,
        }
    }
}

/// Steps of `t` longer than [`GAP_FACTOR`] median intervals `dt_median` (s): samples
/// lost, which the statistics bridge as if the record were evenly spaced.
pub fn gaps(t: &[f64], dt_median: f64) -> usize {
    t.windows(2)
        .filter(|w| w[1] - w[0] > GAP_FACTOR * dt_median)
        .count()
}

/// Ljung–Box at a stated number of lags.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LjungBox {
    /// Lags h.
    pub lags: usize,
    /// Statistic Q and p-value.
    #[serde(flatten)]
    pub test: TestResult,
}

/// Everything `imu-noise` says about one column.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ColumnReport {
    /// Moments.
    #[serde(flatten)]
    pub moments: Moments,
    /// Jarque–Bera normality test.
    pub jarque_bera: Option<TestResult>,
    /// Anderson–Darling normality test.
    pub anderson_darling: Option<TestResult>,
    /// Ljung–Box whiteness test.
    pub ljung_box: Option<LjungBox>,
    /// Share of autocorrelation lags 1..L outside ±1.96/√N.
    pub acf_outside_share: Option<f64>,
    /// White-noise density from the Welch PSD, units/√Hz (σ = N·√rate).
    pub white_density_psd: Option<f64>,
    /// Allan deviation at τ = 1 s (the white-noise density where it dominates), units/√Hz.
    pub adev_1s: Option<f64>,
    /// The fitted IEEE 952 terms.
    pub allan: AllanFit,
    /// When no rate random walk shows: the largest K the curve allows, σ(τ)·√(3/τ) at its
    /// longest τ, units/s/√Hz (a longer record lowers it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rate_random_walk_bound: Option<f64>,
    /// One sentence: consistent with white Gaussian noise, or which tests reject it.
    pub verdict: String,
}

/// Options of [`analyze`].
#[derive(Debug, Clone, Copy)]
pub struct Options {
    /// Lags of the autocorrelation and the Ljung–Box test.
    pub lags: usize,
    /// Allan τ per decade.
    pub per_decade: usize,
    /// Welch segment length, samples.
    pub segment: usize,
}

/// Analyses one column sampled at `rate` Hz; `scratch` is reused between columns.
pub fn analyze(x: &[f64], rate: f64, opts: &Options, scratch: &mut Vec<f64>) -> ColumnReport {
    let moments = Moments::of(x);
    if moments.std == 0.0 || x.len() < 8 {
        return ColumnReport {
            moments,
            jarque_bera: None,
            anderson_darling: None,
            ljung_box: None,
            acf_outside_share: None,
            white_density_psd: None,
            adev_1s: None,
            allan: AllanFit::default(),
            rate_random_walk_bound: None,
            verdict: if moments.std == 0.0 {
                "constant column (no variance): no noise to test".to_string()
            } else {
                format!("too few samples ({}) to test", x.len())
            },
        };
    }
    let jb = jarque_bera(&moments);
    let ad = anderson_darling(x, &moments, scratch);
    let rho = autocorrelation(x, opts.lags);
    let lb = ljung_box(&rho, x.len(), opts.lags);
    let share = share_outside_band(&rho, x.len());
    let (f, p) = welch(x, rate, opts.segment);
    let psd_density = white_density(&f, &p, rate);
    allan::cumulative(x, scratch);
    let ms = allan::cluster_sizes(x.len(), opts.per_decade);
    let curve = allan::overlapping_adev(scratch, rate, &ms);
    let fit = allan::fit(&curve);
    let mut rejected = Vec::new();
    if jb.p_value < ALPHA {
        rejected.push(format!("Jarque–Bera (p = {:.2e})", jb.p_value));
    }
    if ad.p_value < ALPHA {
        rejected.push(format!("Anderson–Darling (p = {:.2e})", ad.p_value));
    }
    if lb.p_value < ALPHA {
        rejected.push(format!(
            "Ljung–Box at {} lags (p = {:.2e})",
            opts.lags, lb.p_value
        ));
    }
    let verdict = if rejected.is_empty() {
        format!("consistent with white Gaussian noise at α = {ALPHA}")
    } else {
        format!(
            "not white Gaussian noise at α = {ALPHA}: rejected by {}",
            rejected.join(", ")
        )
    };
    ColumnReport {
        moments,
        jarque_bera: Some(jb),
        anderson_darling: Some(ad),
        ljung_box: Some(LjungBox {
            lags: opts.lags,
            test: lb,
        }),
        acf_outside_share: Some(share),
        white_density_psd: Some(psd_density),
        adev_1s: adev_at(&curve, 1.0),
        rate_random_walk_bound: fit
            .rate_random_walk
            .is_none()
            .then(|| curve.last().map(|p| p.adev * (3.0 / p.tau).sqrt()))
            .flatten(),
        allan: fit,
        verdict,
    }
}

/// The Allan deviation at `tau` by log-log interpolation, if the curve spans it.
pub fn adev_at(curve: &[AllanPoint], tau: f64) -> Option<f64> {
    let i = curve.iter().position(|p| p.tau >= tau)?;
    if curve[i].tau == tau || i == 0 {
        return (curve[i].tau == tau).then_some(curve[i].adev);
    }
    let (a, b) = (curve[i - 1], curve[i]);
    let w = (tau / a.tau).ln() / (b.tau / a.tau).ln();
    Some((a.adev.ln() * (1.0 - w) + b.adev.ln() * w).exp())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rate_is_the_mean_without_gaps_and_the_median_with_them() {
        let even: Vec<f64> = (0..1000).map(|k| k as f64 * 0.005).collect();
        let t = Timing::of(&even, None);
        assert!((t.rate - 200.0).abs() < 1e-9 && !t.non_uniform);
        // 2 s lost after the 500th sample: the mean rate would read 133 Hz.
        let gappy: Vec<f64> = even
            .iter()
            .map(|&s| if s >= 2.5 { s + 2.0 } else { s })
            .collect();
        let t = Timing::of(&gappy, None);
        assert!((t.rate - 200.0).abs() < 1e-6, "{}", t.rate);
        assert!(t.non_uniform && (t.dt_max - 2.005).abs() < 1e-9);
        assert_eq!(Timing::of(&gappy, Some(100.0)).rate, 100.0);
        assert_eq!((gaps(&gappy, t.dt_median), gaps(&even, 0.005)), (1, 0));
    }
}
