//! `imu-est`: the thesis's ML estimators and the ones that respect history.

use std::collections::VecDeque;
use std::io::{Read, Write};
use std::path::PathBuf;

use clap::{Parser, ValueEnum};
use csv::ByteRecord;
use nalgebra::Vector3;
use serde_json::json;

use super::{IoArgs, NoiseArgs, Tool};
use crate::calib::file::CalibFile;
use crate::error::{Error, NameList, Result};
use crate::est::kalman::{self, Filter, SignalModel, Step};
use crate::est::poly::Design;
use crate::schema;
use crate::table::{ReadOptions, TableReader, TableWriter};

const NAME: &str = "imu-est";

const EXAMPLES: &str = "\
Examples:
  # The thesis's best block estimator: quadratic over 5 samples, angular rate per sample:
  imu-est --model quad --n-accel 5 --n-gyro 1 run.csv > smooth.csv

  # Calibrated point estimate (thesis 3.3.1), then a Kalman filter with its σ column:
  imu-est --model kalman --calib calib.json --sd run.csv

  # Offline smoothing of the whole record, process noise fitted by maximum likelihood:
  imu-est --model rts --noise noise.json run.csv

  # What a quadratic over 5 samples buys before running it (CRLB, JSON):
  imu-est --model quad -n 5 --sigma-a 0.04 --crlb run.csv";

/// The estimators.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Model {
    /// Per sample: θ̂ = (HᵀC⁻¹H)⁻¹HᵀC⁻¹(x − O) with H = S⁻¹ from the calibration (thesis 3.3.1).
    Point,
    /// Constant over blocks of n samples (thesis 3.3.2).
    Const,
    /// Line At + B over blocks of n samples, in the real times (thesis 3.3.3).
    Line,
    /// Quadratic At² + Bt + C over blocks of n samples (thesis 3.3.4).
    Quad,
    /// Savitzky–Golay: a centred sliding polynomial fit of --degree over n samples, no block edges.
    Sg,
    /// Kalman filter per axis (streaming).
    Kalman,
    /// Rauch–Tung–Striebel smoother over the whole series.
    Rts,
}

/// Smooth and estimate inertial signals (a per-row filter; other columns pass through).
///
/// The linear model x = Hθ + w with white Gaussian noise and the ML estimator
/// θ̂ = (HᵀC⁻¹H)⁻¹HᵀC⁻¹x (thesis eq. 2.23). With a calibration, H = S⁻¹ and the
/// offset is removed (thesis eq. 3.8/3.9); because H is square and the same for every
/// sample of a block, the block ML estimate is the calibrated signal fitted per axis.
/// Blocks start at the first row; the fitted polynomial is evaluated at each row's own
/// time (times are shifted to the block's start); the short last block is fitted with
/// what it has, its degree reduced when it has fewer than degree + 1 samples.
///
/// Kalman and RTS: a random-walk (`--signal rw`) or constant-velocity (`cv`, default)
/// model per axis. The measurement σ comes from `--sigma-a/--sigma-g`, else from the
/// noise report (white density × √rate), else from the data (second differences). The
/// process noise is `--q`, else fitted by maximum likelihood on the innovations: over
/// the first `--fit-window` seconds for `kalman` (which then streams), over the whole
/// series for `rts` (which holds the whole series in memory).
///
/// `--sd` adds `<col>_sd`: the estimate's standard deviation (the CRLB of the fitted
/// value for the polynomial models, the filter's covariance for kalman/rts).
/// `--crlb` prints the bound of each block position instead (JSON).
#[derive(Debug, Clone, Parser)]
#[command(name = NAME, version, after_help = EXAMPLES)]
pub struct Args {
    #[command(flatten)]
    pub io: IoArgs,
    /// The estimator.
    #[arg(long, value_enum)]
    pub model: Model,
    /// Samples per block or window (both sensors).
    #[arg(short, long, default_value_t = 5)]
    pub n: usize,
    /// Samples per block for the accelerometer (default -n).
    #[arg(long, value_name = "N")]
    pub n_accel: Option<usize>,
    /// Samples per block for the gyroscope (default -n).
    #[arg(long, value_name = "N")]
    pub n_gyro: Option<usize>,
    /// Polynomial degree of `sg`.
    #[arg(long, default_value_t = 2)]
    pub degree: usize,
    /// A calibration file (imukit.calib.v1): H = S⁻¹ and the offsets O.
    #[arg(long, value_name = "FILE")]
    pub calib: Option<PathBuf>,
    #[command(flatten)]
    pub noise: NoiseArgs,
    /// Columns to estimate (default: the ax … gz present).
    #[arg(long, value_delimiter = ',', value_name = "COLS")]
    pub columns: Option<Vec<String>>,
    /// Signal model of kalman/rts.
    #[arg(long, value_enum, default_value_t = SignalModel::Cv)]
    pub signal: SignalModel,
    /// Process noise of kalman/rts (rw: units²/s; cv: units²/s³); default: fitted.
    #[arg(long, value_name = "Q")]
    pub q: Option<f64>,
    /// Seconds at the start over which kalman fits σ and q.
    #[arg(long, default_value_t = 10.0, value_name = "SECONDS")]
    pub fit_window: f64,
    /// Add <col>_sd columns.
    #[arg(long)]
    pub sd: bool,
    /// Print the Cramér–Rao bound of the model for the first block's times (JSON) and stop.
    #[arg(long)]
    pub crlb: bool,
    /// Write floats with this many decimals.
    #[arg(long, value_name = "N")]
    pub precision: Option<usize>,
}

impl Tool for Args {
    const NAME: &'static str = NAME;

    fn io(&self) -> Option<&IoArgs> {
        Some(&self.io)
    }

    fn run(&self, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
        run(self, input, output)
    }
}

/// One estimated column: where it is, what it is called on output, its block size and σ.
#[derive(Debug, Clone)]
struct Target {
    input: usize,
    output_name: String,
    n: usize,
    sigma: Option<f64>,
}

/// A buffered input row.
struct Row {
    record: ByteRecord,
    t: f64,
    values: Vec<f64>,
    est: Vec<f64>,
    sd: Vec<f64>,
    done: Vec<bool>,
}

fn degree_of(model: Model, sg_degree: usize) -> usize {
    match model {
        Model::Const => 0,
        Model::Line => 1,
        Model::Quad => 2,
        _ => sg_degree,
    }
}

/// Runs `imu-est`.
pub fn run(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    let calib = match &args.calib {
        Some(p) => Some(super::read_calib(p)?),
        None => None,
    };
    let sigmas = args.noise.load()?;
    let mut r = TableReader::new(input, &ReadOptions::default())?;
    let t_col = r.require(&[schema::T])?[0];
    let names: Vec<String> = match (&args.columns, &calib) {
        (Some(c), _) => c.clone(),
        (None, Some(c)) => c
            .input_columns()
            .into_iter()
            .filter(|n| r.column(n).is_some())
            .collect(),
        (None, None) => schema::IMU6
            .iter()
            .filter(|c| r.column(c).is_some())
            .map(|c| c.to_string())
            .collect(),
    };
    if names.is_empty() {
        return Err(Error::input(format!(
            "no columns to estimate: the input has no ax … gz (name them with --columns); it has {}",
            NameList(r.headers())
        )));
    }
    let idx = r.require(&names.iter().map(String::as_str).collect::<Vec<_>>())?;
    let degree = degree_of(args.model, args.degree);
    let mut targets = Vec::new();
    for (name, &i) in names.iter().zip(&idx) {
        if args.model == Model::Sg && args.degree >= crate::est::poly::MAX_COEFFS {
            return Err(Error::usage(format!(
                "--degree {} is above the highest supported, {}",
                args.degree,
                crate::est::poly::MAX_COEFFS - 1
            )));
        }
        let is_gyro = name.starts_with('g');
        let n = if is_gyro { args.n_gyro } else { args.n_accel }.unwrap_or(args.n);
        if matches!(
            args.model,
            Model::Const | Model::Line | Model::Quad | Model::Sg
        ) && n < degree + 1
        {
            return Err(Error::usage(format!(
                "{name}: n = {n} is too small for a degree-{degree} fit (need at least {})",
                degree + 1
            )));
        }
        let sigma = sigmas.column(name);
        targets.push(Target {
            input: i,
            output_name: name.trim_end_matches(schema::RAW_SUFFIX).to_string(),
            n: n.max(1),
            sigma,
        });
    }
    if args.crlb {
        return write_crlb(args, &mut r, t_col, &targets, degree, output);
    }
    let mut header: Vec<String> = r.headers().to_vec();
    for tg in &targets {
        header[tg.input] = tg.output_name.clone();
    }
    if args.sd {
        header.extend(targets.iter().map(|tg| format!("{}_sd", tg.output_name)));
    }
    let mut w = TableWriter::new(output, args.precision);
    w.header(&header)?;
    let mut engine = Engine {
        args,
        targets: &targets,
        calib: calib.as_ref(),
        degree,
        rows: VecDeque::new(),
        base: 0,
        read: 0,
        next: 0,
        block_start: vec![0; targets.len()],
        last_t: None,
        designs: Vec::new(),
        slots: {
            let mut s = vec![None; r.headers().len()];
            for (k, tg) in targets.iter().enumerate() {
                s[tg.input] = Some(k);
            }
            s
        },
    };
    engine.run(&mut r, t_col, &mut w)
}

struct Engine<'a> {
    args: &'a Args,
    targets: &'a [Target],
    calib: Option<&'a CalibFile>,
    degree: usize,
    rows: VecDeque<Row>,
    /// Absolute index of rows[0].
    base: usize,
    /// Rows read so far.
    read: usize,
    /// Next row to write.
    next: usize,
    /// Per target, the first row of its open block.
    block_start: Vec<usize>,
    last_t: Option<f64>,
    /// Designs of recent windows, shared by the columns that use the same rows.
    designs: Vec<(usize, usize, Design)>,
    /// For each input column, the estimated column it is, if any.
    slots: Vec<Option<usize>>,
}

impl Engine<'_> {
    fn run<W: Write>(
        &mut self,
        r: &mut TableReader,
        t_col: usize,
        w: &mut TableWriter<W>,
    ) -> Result<()> {
        match self.args.model {
            Model::Kalman | Model::Rts => return self.run_kalman(r, t_col, w),
            _ => {}
        }
        while let Some(row) = self.read_row(r, t_col)? {
            self.rows.push_back(row);
            self.read += 1;
            self.process(false);
            self.emit(w, false)?;
        }
        self.process(true);
        self.emit(w, true)
    }

    /// Reads, checks and calibrates one row.
    fn read_row(&mut self, r: &mut TableReader, t_col: usize) -> Result<Option<Row>> {
        if !r.read()? {
            return Ok(None);
        }
        let t = r.f64(t_col)?;
        if let Some(prev) = self.last_t
            && t <= prev
        {
            return Err(r.field_error(
                t_col,
                &format!("does not increase from the previous time {prev} s"),
            ));
        }
        self.last_t = Some(t);
        let mut values = Vec::with_capacity(self.targets.len());
        for tg in self.targets {
            values.push(r.f64(tg.input)?);
        }
        if let Some(c) = self.calib {
            self.calibrate(c, &mut values);
        }
        let k = self.targets.len();
        Ok(Some(Row {
            record: r.record().clone(),
            t,
            values,
            est: vec![0.0; k],
            sd: vec![f64::NAN; k],
            done: vec![false; k],
        }))
    }

    /// The point estimator: θ̂ = S(x − O) per sensor triad (H = S⁻¹ is square, so
    /// (HᵀC⁻¹H)⁻¹HᵀC⁻¹ = H⁻¹ whatever C is).
    fn calibrate(&self, c: &CalibFile, values: &mut [f64]) {
        let cols = c.input_columns();
        for (triad, names) in [(&c.accel, &cols[..3]), (&c.gyro, &cols[3..])] {
            let pos: Option<Vec<usize>> = names
                .iter()
                .map(|n| {
                    self.targets
                        .iter()
                        .position(|t| t.output_name == n.trim_end_matches(schema::RAW_SUFFIX))
                })
                .collect();
            if let Some(p) = pos {
                let v = triad.correct(Vector3::new(values[p[0]], values[p[1]], values[p[2]]));
                for (k, &i) in p.iter().enumerate() {
                    values[i] = v[k];
                }
            }
        }
    }

    fn row(&mut self, abs: usize) -> &mut Row {
        &mut self.rows[abs - self.base]
    }

    /// Computes every estimate that the rows read so far (all of them at `eof`) allow.
    fn process(&mut self, eof: bool) {
        let model = self.args.model;
        for (k, tg) in self.targets.iter().enumerate() {
            match model {
                Model::Point => {
                    for i in self.next.max(self.base)..self.read {
                        let row = self.row(i);
                        if !row.done[k] {
                            row.est[k] = row.values[k];
                            row.sd[k] = tg.sigma.unwrap_or(f64::NAN);
                            row.done[k] = true;
                        }
                    }
                }
                Model::Const | Model::Line | Model::Quad => {
                    while self.read - self.block_start[k] >= tg.n
                        || (eof && self.block_start[k] < self.read)
                    {
                        let a = self.block_start[k];
                        let b = (a + tg.n).min(self.read);
                        self.fit_range(k, a, b, a..b);
                        self.block_start[k] = b;
                    }
                }
                Model::Sg => {
                    let left = (tg.n - 1) / 2;
                    let right = tg.n - 1 - left;
                    for i in self.next..self.read {
                        if self.row(i).done[k] {
                            continue;
                        }
                        // The window needs n rows: at the start more than i + right.
                        if (i + right + 1).max(tg.n) > self.read && !eof {
                            break;
                        }
                        // A window of n rows centred on i, shifted inward at the ends.
                        let start = i.saturating_sub(left).min(self.read.saturating_sub(tg.n));
                        let end = (start + tg.n).min(self.read);
                        self.fit_range(k, start, end, i..i + 1);
                    }
                }
                Model::Kalman | Model::Rts => unreachable!("handled by run_kalman"),
            }
        }
    }

    /// Fits target `k` over rows `[a, b)` and writes the fit at the rows of `at`.
    fn fit_range(&mut self, k: usize, a: usize, b: usize, at: std::ops::Range<usize>) {
        let d = match self
            .designs
            .iter()
            .position(|(da, db, _)| *da == a && *db == b)
        {
            Some(d) => d,
            None => {
                let times: Vec<f64> = (a..b).map(|i| self.rows[i - self.base].t).collect();
                if self.designs.len() >= 8 {
                    self.designs.remove(0);
                }
                self.designs.push((a, b, Design::new(&times, self.degree)));
                self.designs.len() - 1
            }
        };
        let design = &self.designs[d].2;
        let coeffs = design.fit((a..b).map(|i| self.rows[i - self.base].values[k]));
        let sigma = self.targets[k].sigma;
        for i in at {
            let row = &mut self.rows[i - self.base];
            row.est[k] = design.eval(&coeffs, row.t);
            row.sd[k] = sigma.map_or(f64::NAN, |s| design.value_variance(row.t, s).sqrt());
            row.done[k] = true;
        }
    }

    fn write_row<W: Write>(&self, w: &mut TableWriter<W>, row: &Row) -> Result<()> {
        for (i, s) in self.slots.iter().enumerate() {
            match s {
                Some(k) => w.f64(row.est[*k]),
                None => w.text(row.record.get(i).unwrap_or(b"")),
            }
        }
        if self.args.sd {
            for v in &row.sd {
                w.f64(*v);
            }
        }
        w.end_row()
    }

    /// Writes the finished rows in order and drops those no window needs any more.
    fn emit<W: Write>(&mut self, w: &mut TableWriter<W>, eof: bool) -> Result<()> {
        let keep = if self.args.model == Model::Sg {
            self.targets.iter().map(|t| t.n).max().unwrap_or(1)
        } else {
            0
        };
        while self.next < self.read {
            let row = &self.rows[self.next - self.base];
            if !row.done.iter().all(|d| *d) {
                break;
            }
            self.write_row(w, row)?;
            self.next += 1;
            while self.base + keep < self.next {
                self.rows.pop_front();
                self.base += 1;
            }
        }
        if eof {
            debug_assert_eq!(self.next, self.read);
        }
        Ok(())
    }

    /// Kalman (streaming after a fit window) and RTS (whole series).
    fn run_kalman<W: Write>(
        &mut self,
        r: &mut TableReader,
        t_col: usize,
        w: &mut TableWriter<W>,
    ) -> Result<()> {
        let whole = self.args.model == Model::Rts;
        // Buffer the fit window (or everything for RTS).
        while let Some(row) = self.read_row(r, t_col)? {
            let t0 = self.rows.front().map_or(row.t, |f| f.t);
            let past = row.t - t0 > self.args.fit_window;
            self.rows.push_back(row);
            self.read += 1;
            if past && !whole {
                break;
            }
        }
        if self.rows.is_empty() {
            return Ok(());
        }
        let times: Vec<f64> = self.rows.iter().map(|r| r.t).collect();
        let mut filters = Vec::new();
        let mut params = Vec::new();
        for (k, tg) in self.targets.iter().enumerate() {
            let z: Vec<f64> = self.rows.iter().map(|r| r.values[k]).collect();
            let var = tg
                .sigma
                .map_or_else(|| kalman::noise_variance_from_data(&z), |s| s * s)
                .max(1e-30);
            let q = self
                .args
                .q
                .unwrap_or_else(|| kalman::fit_q(self.args.signal, &times, &z, var));
            filters.push(Filter::new(self.args.signal, q, var));
            params.push(q);
        }
        if whole {
            let mut steps: Vec<Vec<Step>> =
                vec![Vec::with_capacity(self.rows.len()); self.targets.len()];
            for row in &self.rows {
                for (k, f) in filters.iter_mut().enumerate() {
                    steps[k].push(f.update(row.t, row.values[k]).1);
                }
            }
            for (k, s) in steps.iter().enumerate() {
                for (row, e) in
                    self.rows
                        .iter_mut()
                        .zip(kalman::smooth(self.args.signal, params[k], s))
                {
                    row.est[k] = e.value;
                    row.sd[k] = e.variance.sqrt();
                }
            }
            for row in &self.rows {
                self.write_row(w, row)?;
            }
            return Ok(());
        }
        let mut pending: Vec<Row> = self.rows.drain(..).collect();
        loop {
            for mut row in pending.drain(..) {
                for (k, f) in filters.iter_mut().enumerate() {
                    let e = f.update(row.t, row.values[k]).0;
                    row.est[k] = e.value;
                    row.sd[k] = e.variance.sqrt();
                }
                self.write_row(w, &row)?;
            }
            match self.read_row(r, t_col)? {
                Some(row) => pending.push(row),
                None => return Ok(()),
            }
        }
    }
}

fn write_crlb(
    args: &Args,
    r: &mut TableReader,
    t_col: usize,
    targets: &[Target],
    degree: usize,
    output: &mut dyn Write,
) -> Result<()> {
    if !matches!(
        args.model,
        Model::Point | Model::Const | Model::Line | Model::Quad | Model::Sg
    ) {
        return Err(Error::usage(
            "--crlb covers the linear models: point, const, line, quad and sg",
        ));
    }
    let n_max = targets.iter().map(|t| t.n).max().unwrap_or(1);
    let mut times = Vec::new();
    while times.len() < n_max && r.read()? {
        times.push(r.f64(t_col)?);
    }
    if times.is_empty() {
        return Err(Error::input(
            "--crlb needs the sample times of at least one row",
        ));
    }
    let mut columns = serde_json::Map::new();
    for tg in targets {
        let Some(sigma) = tg.sigma else {
            return Err(Error::usage(format!(
                "--crlb needs σ of {}: give --sigma-a/--sigma-g or --noise",
                tg.output_name
            )));
        };
        let n = if args.model == Model::Point {
            1
        } else {
            tg.n.min(times.len())
        };
        let d = Design::new(
            &times[..n],
            if args.model == Model::Point {
                0
            } else {
                degree
            },
        );
        let var: Vec<f64> = times[..n]
            .iter()
            .map(|&t| d.value_variance(t, sigma))
            .collect();
        let cov = d.coefficient_covariance(sigma);
        let mean_var = var.iter().sum::<f64>() / var.len() as f64;
        let names: Vec<&str> = [
            "value at block start",
            "per s",
            "per s^2",
            "per s^3",
            "per s^4",
            "per s^5",
        ]
        .into_iter()
        .take(d.degree() + 1)
        .collect();
        columns.insert(
            tg.output_name.clone(),
            json!({
                "n": n,
                "degree": d.degree(),
                "sigma": sigma,
                "times": &times[..n],
                "value_variance": var,
                "value_sd": var.iter().map(|v| v.sqrt()).collect::<Vec<f64>>(),
                "coefficient_covariance": (0..cov.nrows()).map(|i| (0..cov.ncols()).map(|j| cov[(i, j)]).collect::<Vec<f64>>()).collect::<Vec<_>>(),
                "coefficient_names": names,
                "variance_reduction": mean_var / (sigma * sigma),
            }),
        );
    }
    let doc = json!({
        "format": "imukit.crlb.v1",
        "model": format!("{:?}", args.model).to_lowercase(),
        "note": "CRLB of the fitted value at each position of a block: sigma^2 h(t)^T (H^T H)^-1 h(t); the ML estimator attains it in the linear Gaussian model",
        "columns": columns,
    });
    serde_json::to_writer_pretty(&mut *output, &doc)?;
    writeln!(output).map_err(|e| Error::io("writing output", e))
}
