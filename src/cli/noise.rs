//! `imu-noise`: noise inspection and the sensor noise model.

use std::io::{Read, Write};
use std::path::Path;

use std::collections::BTreeMap;

use clap::{Args as ClapArgs, Parser, Subcommand};

use super::{IoArgs, Tool};
use crate::error::{Error, Result};
use crate::noise::NoiseReport;
use crate::noise::acf::autocorrelation;
use crate::noise::allan::{self, AllanFit};
use crate::noise::ar::{Criterion, Method};
use crate::noise::hist::{Bin, histogram};
use crate::noise::kalibr::KalibrModel;
use crate::noise::psd::welch;
use crate::noise::report::{self, Options, Timing};
use crate::sensor::units::{self, UnitProblem};
use crate::table::TableWriter;
use crate::table::columns::{Series, load};

pub(super) const NAME: &str = "imu-noise";

/// Samples from the start whose units are checked (100 s at 200 Hz).
const UNITS_HEAD: usize = 20_000;

const EXAMPLES: &str = "\
Examples:
  # The report of a static recording (JSON, imukit.noise.v1):
  imu-sim static --duration 600 | imu-noise > noise.json

  # Allan deviation with confidence bounds and the fitted N, B, K:
  imu-noise allan --fit static.csv > allan.csv

  # The Kalibr / allan_variance_ros imu.yaml:
  imu-noise --kalibr static.csv > imu.yaml

  # The thesis's figures 3.6 and 3.7 as data:
  imu-noise hist --bins 40 static.csv > hist.csv
  imu-noise acf --lags 200 static.csv > acf.csv";

/// Options every mode shares.
#[derive(Debug, Clone, ClapArgs)]
pub struct Common {
    /// Input and output files.
    #[command(flatten)]
    pub io: IoArgs,
    /// Columns to analyse (default: the ax … gz present).
    #[arg(long, value_delimiter = ',', value_name = "COLS")]
    pub columns: Option<Vec<String>>,
    /// Sample rate, Hz (default: 1 / median dt of the t column).
    #[arg(long, value_name = "HZ", value_parser = crate::cli::parse::above_zero)]
    pub rate: Option<f64>,
}

/// The report's own options.
#[derive(Debug, Clone, ClapArgs)]
pub struct ReportArgs {
    /// The options every mode shares.
    #[command(flatten)]
    pub common: Common,
    /// Lags of the Ljung–Box test and the autocorrelation band count.
    #[arg(long, default_value_t = 20, value_parser = crate::cli::parse::count::<1, 1000000>)]
    pub lags: usize,
    /// Allan τ per decade.
    #[arg(long, default_value_t = 10, value_parser = crate::cli::parse::count::<1, 1000>)]
    pub per_decade: usize,
    /// Welch segment length, samples.
    #[arg(long, default_value_t = 1024, value_parser = crate::cli::parse::count::<4, 16777216>)]
    pub segment: usize,
    /// Write Kalibr's imu.yaml instead of the JSON report.
    #[arg(long)]
    pub kalibr: bool,
}

/// The modes besides the report.
#[derive(Debug, Clone, Subcommand)]
pub enum Mode {
    /// Overlapping Allan deviation: tau, adev_<col>, adev_<col>_lo, adev_<col>_hi.
    Allan {
        /// The options every mode shares.
        #[command(flatten)]
        common: Common,
        /// τ per decade, from one sample period to a tenth of the record.
        #[arg(long, default_value_t = 10, value_parser = crate::cli::parse::count::<1, 1000>)]
        per_decade: usize,
        /// Explicit τ values in s instead (rounded to whole samples).
        #[arg(long, value_delimiter = ',', value_name = "SECONDS")]
        taus: Option<Vec<f64>>,
        /// Add the fitted noise terms: `#` comment lines before the header and fit_<col> columns.
        #[arg(long)]
        fit: bool,
    },
    /// Histogram: x_<col> (bin centre), count_<col>, gauss_<col> (expected count of the fitted normal).
    Hist {
        /// The options every mode shares.
        #[command(flatten)]
        common: Common,
        /// Number of bins.
        #[arg(long, default_value_t = 50, value_parser = crate::cli::parse::count::<1, 1000000>)]
        bins: usize,
    },
    /// Autocorrelation: lag, acf_<col>, and band (±1.96/√N).
    Acf {
        /// The options every mode shares.
        #[command(flatten)]
        common: Common,
        /// Largest lag.
        #[arg(long, default_value_t = 100, value_parser = crate::cli::parse::count::<1, 1000000>)]
        lags: usize,
    },
    /// AR(p) model per column (JSON imukit.ar.v1): coefficients, standard errors,
    /// innovation σ, roots, the order chosen by --criterion; --curve: the criterion per
    /// order as CSV.
    Ar {
        /// The options every mode shares.
        #[command(flatten)]
        common: Common,
        /// Estimator: Burg, or Yule–Walker (Levinson–Durbin).
        #[arg(long, value_enum, default_value_t = Method::Burg)]
        method: Method,
        /// Order selection.
        #[arg(long, value_enum, default_value_t = Criterion::Aicc)]
        criterion: Criterion,
        /// Largest order tried.
        #[arg(long, default_value_t = 20, value_parser = crate::cli::parse::count::<1, 1000>)]
        max_order: usize,
        /// Fit this order instead of choosing one.
        #[arg(long, value_parser = crate::cli::parse::count::<0, 1000>)]
        order: Option<usize>,
        /// Write `order,<criterion>_<col>` (CSV) instead of the models.
        #[arg(long)]
        curve: bool,
        /// Fit ARMA(P,Q) by exact maximum likelihood (Kalman filter) instead.
        #[arg(long, value_name = "P,Q", value_parser = arma_orders)]
        arma: Option<(usize, usize)>,
        /// Fit AR(p) plus white measurement noise by exact maximum likelihood, the order by
        /// --criterion (adds measurement_sd).
        #[arg(long)]
        white: bool,
    },
    /// Welch PSD (Hann, 50 % overlap, one-sided): f, psd_<col> in units²/Hz.
    Psd {
        /// The options every mode shares.
        #[command(flatten)]
        common: Common,
        /// Segment length, samples.
        #[arg(long, default_value_t = 1024, value_parser = crate::cli::parse::count::<4, 16777216>)]
        segment: usize,
    },
}

/// Inspect sensor noise: moments, normality and whiteness tests, PSD, Allan deviation.
///
/// The report (no mode) is JSON (`imukit.noise.v1`) with, per column: n, mean (thesis
/// eq. 3.2) and its standard error, std, min, max, skewness, excess kurtosis;
/// Jarque–Bera and Anderson–Darling (D'Agostino & Stephens) p-values; Ljung–Box at
/// `--lags` and the share of autocorrelation lags outside ±1.96/√N; the white-noise
/// density from the Welch PSD (N = √(S/2), σ = N·√rate, the Kalibr convention) and
/// from the Allan deviation; the fitted IEEE 952 terms — quantisation Q (slope −1),
/// random walk N (slope −½, read at τ = 1 s), bias instability B (σ at the flattest
/// point / 0.664), rate random walk K (slope +½, read at τ = 3 s) — each with its
/// standard deviation; and a verdict at α = 0.01.
///
/// Allan deviation: fully overlapping, O(N) per τ from a cumulative sum; 68.3 %
/// bounds from χ² with the equivalent degrees of freedom for white FM noise (Howe,
/// Allan & Barnes 1981, as in IEEE Std 1139). τ with fewer than one term are omitted.
///
/// Kalibr (`--kalibr`): accelerometer_noise_density (m/s²/√Hz), accelerometer_random_walk
/// (m/s³/√Hz), gyroscope_noise_density (rad/s/√Hz), gyroscope_random_walk (rad/s²/√Hz),
/// the means over the three axes of N and K, and update_rate (Hz).
///
/// Units are checked on the first 20 000 samples (100 s at 200 Hz): t in ms (unless
/// `--rate` is given), a specific force in g or counts, rates in °/s or counts get a
/// one-line warning (counts have noise too: the statistics are then in the table's
/// units), and `--kalibr`, whose model is in m/s² and rad/s, stops with that line.
///
/// Needs the whole series in memory (the f64 columns); t must increase.
#[derive(Debug, Clone, Parser)]
#[command(name = NAME, version, after_help = EXAMPLES, args_conflicts_with_subcommands = true)]
pub struct Args {
    /// A mode other than the report.
    #[command(subcommand)]
    pub mode: Option<Mode>,
    /// The report's own options.
    #[command(flatten)]
    pub report: ReportArgs,
}

impl Args {
    fn common(&self) -> &Common {
        match &self.mode {
            None => &self.report.common,
            Some(
                Mode::Allan { common, .. }
                | Mode::Hist { common, .. }
                | Mode::Acf { common, .. }
                | Mode::Ar { common, .. }
                | Mode::Psd { common, .. },
            ) => common,
        }
    }
}

impl Tool for Args {
    const NAME: &'static str = NAME;

    fn input_path(&self) -> Option<&Path> {
        self.common().io.input.as_deref()
    }

    fn output_path(&self) -> Option<&Path> {
        self.common().io.output.as_deref()
    }

    fn run(&self, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
        run(self, input, output)
    }
}

fn load_series(common: &Common, input: &mut dyn Read) -> Result<(Series, Timing)> {
    if let Some(r) = common.rate
        && !(r.is_finite() && r > 0.0)
    {
        return Err(Error::usage("--rate must be a positive number of Hz"));
    }
    let series = load(input, common.columns.as_deref())?;
    if series.t.len() < 2 {
        return Err(Error::input("need at least 2 samples"));
    }
    let timing = Timing::of(&series.t, common.rate);
    let gaps = crate::noise::report::gaps(&series.t, timing.dt_median);
    if gaps > 0 {
        let s = if gaps == 1 { "" } else { "s" };
        super::warn(
            NAME,
            &format!(
                "{gaps} gap{s} in t (steps over {} median intervals), the longest {:.3} s: \
                 the statistics take the samples as evenly spaced at {:.6} Hz",
                crate::table::gaps::GAP_FACTOR,
                timing.dt_max,
                timing.rate
            ),
        );
    }
    Ok((series, timing))
}

/// Runs `imu-noise`.
pub fn run(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    if let Some(Mode::Hist { bins: 0, .. }) = &args.mode {
        return Err(Error::usage("--bins must be at least 1"));
    }
    let (mut series, timing) = load_series(args.common(), input)?;
    if let Some(problem) = units_problem(&series, args.common().rate.is_none()) {
        // Kalibr's model is in m/s² and rad/s by definition; the statistics are not.
        if args.mode.is_none() && args.report.kalibr {
            return Err(Error::input(format!(
                "{problem}; Kalibr's densities are in m/s² and rad/s"
            )));
        }
        super::warn(
            NAME,
            &format!("{problem}; the statistics are in the table's units"),
        );
    }
    match &args.mode {
        None => report_mode(&args.report, &series, &timing, output),
        Some(Mode::Allan {
            per_decade,
            taus,
            fit,
            ..
        }) => {
            // Only the columns are needed from here: the time stamps go, and each
            // column becomes its own cumulative sum.
            series.t = Vec::new();
            allan_mode(
                &mut series,
                &timing,
                *per_decade,
                taus.as_deref(),
                *fit,
                output,
            )
        }
        Some(Mode::Hist { bins, .. }) => hist_mode(&series, *bins, output),
        Some(Mode::Acf { lags, .. }) => acf_mode(&series, *lags, output),
        Some(Mode::Psd { segment, .. }) => psd_mode(&series, &timing, *segment, output),
        Some(Mode::Ar {
            method,
            criterion,
            max_order,
            order,
            curve,
            arma,
            white,
            ..
        }) => {
            let fit = super::noise_ar::Fit {
                method: *method,
                criterion: *criterion,
                max_order: *max_order,
                order: *order,
                arma: *arma,
                white: *white,
            };
            super::noise_ar::ar_mode(&series, fit, *curve, output)
        }
    }
}

/// What is wrong with the units of `series`'s first [`UNITS_HEAD`] samples: the
/// clock's (when `clock`: not with `--rate`, which takes the rate from the user), the
/// accelerometer's when it has ax, ay and az, the gyro's from whichever of gx, gy,
/// gz it has.
fn units_problem(series: &Series, clock: bool) -> Option<UnitProblem> {
    let head = series.t.len().min(UNITS_HEAD);
    let column = |name: &str| {
        series
            .names
            .iter()
            .position(|n| n == name)
            .map(|i| &series.data[i][..head])
    };
    let accel = match (column("ax"), column("ay"), column("az")) {
        (Some(x), Some(y), Some(z)) => Some([x, y, z]),
        _ => None,
    };
    let gyro = ["gx", "gy", "gz"].map(|n| column(n).unwrap_or(&[]));
    let gyro = gyro.iter().any(|c| !c.is_empty()).then_some(gyro);
    let t = &series.t[..head];
    if clock {
        units::problem_of_columns(t, accel, gyro)
    } else {
        units::sensor_problem(t, accel, gyro)
    }
}

fn report_mode(
    args: &ReportArgs,
    s: &Series,
    timing: &Timing,
    output: &mut dyn Write,
) -> Result<()> {
    let opts = Options {
        lags: args.lags.max(1),
        per_decade: args.per_decade.max(1),
        segment: args.segment.max(16),
    };
    let mut scratch = Vec::new();
    let bar = super::progress::bar((s.data.len() * timing.n) as u64, NAME);
    let mut columns = BTreeMap::new();
    for (name, x) in s.names.iter().zip(&s.data) {
        columns.insert(
            name.clone(),
            report::analyze(x, timing.rate, &opts, &mut scratch),
        );
        bar.inc(timing.n as u64);
    }
    bar.finish_and_clear();
    let doc = NoiseReport::new(*timing, columns);
    if args.kalibr {
        return output
            .write_all(KalibrModel::of(&doc).to_string().as_bytes())
            .map_err(|e| Error::io("writing output", e));
    }
    crate::document::write(&doc, output)
}

fn allan_mode(
    s: &mut Series,
    timing: &Timing,
    per_decade: usize,
    taus: Option<&[f64]>,
    fit: bool,
    output: &mut dyn Write,
) -> Result<()> {
    let n = timing.n;
    let ms: Vec<usize> = match taus {
        Some(t) => t
            .iter()
            .map(|tau| (tau * timing.rate).round().max(1.0) as usize)
            .collect(),
        None => allan::cluster_sizes(n, per_decade.max(1)),
    };
    let bar = super::progress::bar((s.data.len() * ms.len() * n) as u64, NAME);
    let curves = allan::curves(&mut s.data, timing.rate, &ms, &|k| bar.inc(k));
    bar.finish_and_clear();
    let omitted = ms.iter().filter(|&&m| m == 0 || 2 * m > n).count();
    if omitted > 0 {
        super::warn(
            NAME,
            &format!("{omitted} τ omitted: a τ needs at least 2τ of data ({n} samples)"),
        );
    }
    let fits: Vec<AllanFit> = curves.iter().map(|c| allan::fit(c)).collect();
    let io = |e| Error::io("writing output", e);
    if fit {
        for (name, f) in s.names.iter().zip(&fits) {
            let line = serde_json::to_string(f)?;
            writeln!(output, "# fit adev_{name}: {line}").map_err(io)?;
        }
    }
    let mut w = TableWriter::new(&mut *output, None);
    let mut header = vec!["tau".to_string()];
    for name in &s.names {
        header.extend([
            format!("adev_{name}"),
            format!("adev_{name}_lo"),
            format!("adev_{name}_hi"),
        ]);
        if fit {
            header.push(format!("fit_{name}"));
        }
    }
    w.header(&header)?;
    let rows = curves.first().map_or(0, Vec::len);
    for i in 0..rows {
        w.f64(curves[0][i].tau);
        for (c, f) in curves.iter().zip(&fits) {
            let p = c[i];
            w.f64(p.adev);
            w.f64(p.lo);
            w.f64(p.hi);
            if fit {
                w.f64(f.model_adev(p.tau));
            }
        }
        w.end_row()?;
    }
    Ok(())
}

fn hist_mode(s: &Series, bins: usize, output: &mut dyn Write) -> Result<()> {
    if bins == 0 {
        return Err(Error::usage("--bins must be at least 1"));
    }
    let mut w = TableWriter::new(output, None);
    let mut header = Vec::new();
    for name in &s.names {
        header.extend([
            format!("x_{name}"),
            format!("count_{name}"),
            format!("gauss_{name}"),
        ]);
    }
    // Quantised columns have whole levels per bin, so fewer bins than asked, perhaps.
    let mut tables: Vec<Vec<Bin>> = s.data.iter().map(|x| histogram(x, bins)).collect();
    let rows = tables.iter().map(Vec::len).max().unwrap_or(0);
    for (t, x) in tables.iter_mut().zip(&s.data) {
        crate::noise::hist::pad(t, x, rows);
    }
    w.header(&header)?;
    for b in 0..rows {
        for t in &tables {
            w.f64(t[b].centre);
            w.int(t[b].count as i64);
            w.f64(t[b].expected);
        }
        w.end_row()?;
    }
    Ok(())
}
fn acf_mode(s: &Series, lags: usize, output: &mut dyn Write) -> Result<()> {
    let n = s.t.len();
    let acfs: Vec<Vec<f64>> = s.data.iter().map(|x| autocorrelation(x, lags)).collect();
    let mut w = TableWriter::new(output, None);
    let mut header = vec!["lag".to_string()];
    header.extend(s.names.iter().map(|c| format!("acf_{c}")));
    header.push("band".to_string());
    w.header(&header)?;
    let band = 1.96 / (n as f64).sqrt();
    for k in 0..acfs.first().map_or(0, Vec::len) {
        w.int(k as i64);
        for a in &acfs {
            w.f64(a[k]);
        }
        w.f64(band);
        w.end_row()?;
    }
    Ok(())
}

fn psd_mode(s: &Series, timing: &Timing, segment: usize, output: &mut dyn Write) -> Result<()> {
    let spectra: Vec<(Vec<f64>, Vec<f64>)> = s
        .data
        .iter()
        .map(|x| welch(x, timing.rate, segment.max(16)))
        .collect();
    let mut w = TableWriter::new(output, None);
    let mut header = vec!["f".to_string()];
    header.extend(s.names.iter().map(|c| format!("psd_{c}")));
    w.header(&header)?;
    let freqs = spectra.first().map(|s| s.0.clone()).unwrap_or_default();
    for (k, f) in freqs.iter().enumerate() {
        w.f64(*f);
        for (_, p) in &spectra {
            w.f64(p[k]);
        }
        w.end_row()?;
    }
    Ok(())
}

/// `P,Q` of `--arma`: two orders, each 0 to 20.
fn arma_orders(s: &str) -> std::result::Result<(usize, usize), String> {
    let (p, q) = s
        .split_once(',')
        .ok_or_else(|| format!("{s:?} is not P,Q (two orders, as 1,1)"))?;
    Ok((
        crate::cli::parse::count::<0, 20>(p)?,
        crate::cli::parse::count::<0, 20>(q)?,
    ))
}
