//! `imu-est`: the thesis's ML estimators and the ones that respect history.

use std::collections::BTreeMap;
use std::io::{Read, Write};
use std::path::PathBuf;

use clap::{Parser, ValueEnum};

use super::{IoArgs, NoiseArgs};
use crate::calib::file::CalibFile;
use crate::error::{Error, NameList, Result};
use crate::est::Estimator;
use crate::est::arma::ArmaModel;
use crate::est::autoregressive::{ArFilter, ArSetup, ArSmoother};
use crate::est::block::{BlockEstimator, Column, LinearModel};
use crate::est::crlb::{CrlbReport, SigmaSource, column_bound};
use crate::est::filtering::{KalmanEstimator, RtsEstimator, Setup};
use crate::est::kalman::SignalModel;
use crate::schema;
use crate::table::records::{FieldQueue, Records};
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

  # The smoother with an AR signal model, its order by BIC and its parameters (and the
  # measurement noise, without --sigma-*) by maximum likelihood:
  imu-est --model ar --order auto --sd run.csv

  # The same model fitted once on a reference recording and reused:
  imu-noise ar --white --criterion bic ref.csv > ar.json
  imu-est --model ar --ar-model ar.json run.csv

  # What a quadratic over 5 samples buys before running it (CRLB, JSON; σ from the
  # data's second differences where not given):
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
    /// The smoother with an AR(p) (or ARMA) signal model: `--model rts --signal ar`.
    Ar,
}

/// The signal model of kalman and rts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Signal {
    /// Random walk: x_{k+1} = x_k + w, Var w = q·Δt.
    Rw,
    /// Constant velocity: value and rate, the rate a random walk.
    Cv,
    /// AR(p) (ARMA(p, q) with --ma-order) per sample, fitted by maximum likelihood.
    Ar,
}

/// `--order`: an AR order, or `None` for `auto` (chosen by BIC).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ArOrder(pub Option<usize>);

fn order(s: &str) -> std::result::Result<ArOrder, String> {
    if s.trim().eq_ignore_ascii_case("auto") {
        Ok(ArOrder(None))
    } else {
        crate::cli::parse::count::<0, 20>(s)
            .map(|p| ArOrder(Some(p)))
            .map_err(|e| format!("{e} (or auto)"))
    }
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
/// Kalman and RTS: a random-walk (`--signal rw`), constant-velocity (`cv`, default) or
/// autoregressive (`ar`; `--model ar` is `--model rts --signal ar`) model per axis.
/// The measurement σ comes from `--sigma-a/--sigma-g`, else from the
/// noise report (white density × √rate), else from the data (second differences). The
/// process noise is `--q`, else fitted by maximum likelihood on the innovations: over
/// the first `--fit-window` seconds for `kalman` (which then streams), over the first
/// 32768 samples for `rts` (which holds the whole series in memory and smooths it all).
/// Where that stretch is still, q cannot be told from 0 (likelihood-ratio test at 5 %)
/// and a filter fitted there lags the motion that follows: a warning names those
/// columns; give `--q`, or a `--fit-window` that spans motion.
///
/// AR: s_t = Σ φ_i s_{t−i} + e_t (+ Σ θ_j e_{t−j} with `--ma-order`) per sample — a
/// steady rate is assumed — in Harvey's state space, the exact likelihood by the Kalman
/// filter, the order by BIC up to `--max-order` (`--order auto`) or given, the
/// parameters by maximum likelihood: with σ known (as above) it is used; without, the
/// measurement noise is fitted with the signal (an AR in white noise is identifiable).
/// The smoother fits on the first 32768 samples, the filter on its fit window.
/// `--ar-model` takes the models from `imu-noise ar`'s JSON instead (the measurement
/// noise: σ when given, else the file's measurement_sd, else the second differences).
///
/// `--sd` adds `<col>_sd`: the estimate's standard deviation (the CRLB of the fitted
/// value for the polynomial models, which need σ from --sigma-a/--sigma-g or --noise;
/// the filter's covariance for kalman/rts).
/// `--crlb` prints the bound of each block position instead (JSON).
#[derive(Debug, Clone, Parser)]
#[command(name = NAME, version, after_help = EXAMPLES)]
pub struct Args {
    /// Input and output files.
    #[command(flatten)]
    pub io: IoArgs,
    /// The estimator.
    #[arg(long, value_enum)]
    pub model: Model,
    /// Samples per block or window (both sensors).
    #[arg(short, long, default_value_t = 5, value_parser = crate::cli::parse::count::<1, 100000>)]
    pub n: usize,
    /// Samples per block for the accelerometer (default -n).
    #[arg(long, value_name = "N", value_parser = crate::cli::parse::count::<1, 100000>)]
    pub n_accel: Option<usize>,
    /// Samples per block for the gyroscope (default -n).
    #[arg(long, value_name = "N", value_parser = crate::cli::parse::count::<1, 100000>)]
    pub n_gyro: Option<usize>,
    /// Polynomial degree of `sg`.
    #[arg(long, default_value_t = 2, value_parser = crate::cli::parse::count::<0, 8>)]
    pub degree: usize,
    /// A calibration file (imukit.calib.v1): H = S⁻¹ and the offsets O.
    #[arg(long, value_name = "FILE")]
    pub calib: Option<PathBuf>,
    /// The white-noise σ options.
    #[command(flatten)]
    pub noise: NoiseArgs,
    /// Columns to estimate (default: the ax … gz present).
    #[arg(long, value_delimiter = ',', value_name = "COLS")]
    pub columns: Option<Vec<String>>,
    /// Signal model of kalman/rts.
    #[arg(long, value_enum, default_value_t = Signal::Cv)]
    pub signal: Signal,
    /// AR order of the ar signal model: a number, or auto (BIC up to --max-order).
    #[arg(long, default_value = "auto", value_name = "P|auto", value_parser = order)]
    pub order: ArOrder,
    /// Highest AR order --order auto tries.
    #[arg(long, default_value_t = 8, value_name = "P", value_parser = crate::cli::parse::count::<1, 20>)]
    pub max_order: usize,
    /// MA order of the ar signal model.
    #[arg(long, default_value_t = 0, value_name = "Q", value_parser = crate::cli::parse::count::<0, 20>)]
    pub ma_order: usize,
    /// AR models per column from `imu-noise ar` (imukit.ar.v1) instead of fitting them.
    #[arg(long, value_name = "FILE")]
    pub ar_model: Option<PathBuf>,
    /// Process noise of kalman/rts (rw: units²/s; cv: units²/s³); default: fitted.
    #[arg(long, value_name = "Q", value_parser = crate::cli::parse::above_zero)]
    pub q: Option<f64>,
    /// Seconds at the start over which kalman fits σ and q.
    #[arg(long, default_value_t = 10.0, value_name = "SECONDS", value_parser = crate::cli::parse::seconds)]
    pub fit_window: f64,
    /// Add <col>_sd columns.
    #[arg(long)]
    pub sd: bool,
    /// Print the Cramér–Rao bound of the model for the first block's times (JSON) and stop.
    #[arg(long)]
    pub crlb: bool,
    /// Write floats with this many decimals.
    #[arg(long, value_name = "N", value_parser = crate::cli::parse::precision)]
    pub precision: Option<usize>,
}

super::io_tool!(Args, NAME, |a| [
    a.calib.as_deref(),
    a.noise.noise.as_deref(),
    a.ar_model.as_deref()
]);

impl Model {
    /// The linear model, for the estimators that are one.
    fn linear(self, degree: usize) -> Option<LinearModel> {
        Some(match self {
            Model::Point => LinearModel::Point,
            Model::Const => LinearModel::Const,
            Model::Line => LinearModel::Line,
            Model::Quad => LinearModel::Quad,
            Model::Sg => LinearModel::Sg(degree),
            Model::Kalman | Model::Rts | Model::Ar => return None,
        })
    }
}

/// Rows read by `--crlb` to estimate the σ not given, from second differences.
const NOISE_ROWS: usize = 2000;

/// One estimated column: where it is, what it is called on output, its block size and σ.
#[derive(Debug, Clone)]
struct Target {
    input: usize,
    output_name: String,
    n: usize,
    sigma: Option<f64>,
}

/// Runs `imu-est`.
pub fn run(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    if args.model == Model::Sg && args.degree > LinearModel::MAX_DEGREE {
        return Err(Error::usage(format!(
            "--degree {} is above the highest supported, {}",
            args.degree,
            LinearModel::MAX_DEGREE
        )));
    }
    if args.crlb && args.model.linear(args.degree).is_none() {
        return Err(Error::usage(
            "--crlb covers the linear models: point, const, line, quad and sg",
        ));
    }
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
    let linear = args.model.linear(args.degree);
    let mut targets = Vec::new();
    for (name, &i) in names.iter().zip(&idx) {
        let is_gyro = name.starts_with('g');
        let n = if is_gyro { args.n_gyro } else { args.n_accel }.unwrap_or(args.n);
        if let Some(m) = linear.filter(|m| *m != LinearModel::Point)
            && n < m.min_samples()
        {
            return Err(Error::usage(format!(
                "{name}: n = {n} is too small for a degree-{} fit (need at least {})",
                m.degree(),
                m.min_samples()
            )));
        }
        targets.push(Target {
            input: i,
            output_name: name.trim_end_matches(schema::RAW_SUFFIX).to_string(),
            n: n.max(1),
            sigma: sigmas.column(name),
        });
    }
    if args.crlb {
        return write_crlb(args, &mut r, t_col, &targets, output);
    }
    // A bad model file stops the run before any output.
    let given = match &args.ar_model {
        Some(path) => read_ar_models(path, &targets, r.headers())?,
        None => vec![None; targets.len()],
    };
    if args.sd && linear.is_some() {
        // A fit's CRLB scales with σ; the filters find their own, these cannot.
        let unknown: Vec<&str> = targets
            .iter()
            .filter(|t| t.sigma.is_none())
            .map(|t| t.output_name.as_str())
            .collect();
        if !unknown.is_empty() {
            return Err(Error::usage(format!(
                "--sd needs σ of {}: give --sigma-a/--sigma-g or --noise (imu-noise's report)",
                unknown.join(", ")
            )));
        }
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
    let out_names: Vec<&str> = targets.iter().map(|t| t.output_name.as_str()).collect();
    let rows = Rows {
        inputs: targets.iter().map(|t| t.input).collect(),
        calib: calib.as_ref().map(|c| (c, c.triads_in(&out_names))),
        t_col,
        values: vec![0.0; targets.len()],
    };
    // The other columns pass through as text.
    r.parse_only(&[&[t_col][..], &rows.inputs].concat());
    let slots = {
        let mut s = vec![None; r.headers().len()];
        for (k, tg) in targets.iter().enumerate() {
            s[tg.input] = Some(k);
        }
        s
    };
    let sigmas: Vec<Option<f64>> = targets.iter().map(|t| t.sigma).collect();
    let smooth = matches!(args.model, Model::Rts | Model::Ar);
    let signal = match (args.model, args.signal) {
        (Model::Ar, _) | (_, Signal::Ar) => None,
        (_, Signal::Rw) => Some(SignalModel::Rw),
        (_, Signal::Cv) => Some(SignalModel::Cv),
    };
    let setup = Setup {
        signal: signal.unwrap_or(SignalModel::Cv),
        q: args.q,
        fit_window: args.fit_window,
    };
    let ar_setup = ArSetup {
        order: args.order.0,
        max_order: args.max_order,
        ma_order: args.ma_order,
        fit_window: args.fit_window,
    };
    let ops = Op::plan(&slots);
    let mut out = Out {
        w: &mut w,
        ops: &ops,
        sd: args.sd,
    };
    // The columns whose text is written: all a waiting row needs to keep.
    let kept: Vec<usize> = (0..slots.len()).filter(|&i| slots[i].is_none()).collect();
    let mut input = Input {
        r: &mut r,
        rows,
        targets: &targets,
        kept: &kept,
        to_set_q: if smooth {
            "set --q"
        } else {
            "set --q, or a --fit-window that spans motion"
        },
    };
    // A smoother holds every row to the end: their text waits compactly in one
    // store. The other estimators hold a few rows (the filters their fit window's),
    // queued in one buffer.
    let result = match linear {
        Some(model) => {
            // σ serves only the σ columns: without --sd they are not computed.
            let columns: Vec<Column> = targets
                .iter()
                .map(|t| Column {
                    n: t.n,
                    sigma: t.sigma.filter(|_| args.sd),
                })
                .collect();
            let est = BlockEstimator::new(model, &columns);
            estimate(est, Queued::default(), &mut input, &mut out)
        }
        None if signal.is_none() && smooth => {
            let est = ArSmoother::new(ar_setup, &sigmas, given, args.sd);
            estimate(est, Held::default(), &mut input, &mut out)
        }
        None if signal.is_none() => {
            let est = ArFilter::new(ar_setup, &sigmas, given);
            estimate(est, Queued::default(), &mut input, &mut out)
        }
        None if smooth => {
            let est = RtsEstimator::new(setup, &sigmas, args.sd);
            estimate(est, Held::default(), &mut input, &mut out)
        }
        None => {
            let est = KalmanEstimator::new(setup, &sigmas);
            estimate(est, Queued::default(), &mut input, &mut out)
        }
    };
    // The block models and filters take the samples as evenly spaced.
    if result.is_ok() {
        super::warn_gaps(NAME, input.r);
    }
    result
}

/// Where the rows' text waits while an estimator holds them: only the fields written
/// as they came (the estimated columns' text is never written).
trait RowStore {
    /// What the estimator carries for a row.
    type Row;
    /// Keeps the fields of the reader's current record in the columns `kept` (in
    /// order).
    fn keep(&mut self, r: &TableReader, kept: &[usize]) -> Self::Row;
    /// Writes the kept fields `from..from + count` of `row`.
    fn write<W: Write>(&self, row: &Self::Row, w: &mut TableWriter<W>, from: usize, count: usize);
    /// Forgets `row`, written.
    fn forget(&mut self, row: Self::Row);
}

/// The fields of the current record in the columns `kept`.
fn kept_fields<'r>(r: &'r TableReader, kept: &'r [usize]) -> impl Iterator<Item = &'r [u8]> {
    kept.iter().map(|&i| r.field(i))
}

/// Rows queued in one buffer and written in the order they came (the estimators
/// that stream hand their rows out in order): no allocation per row.
#[derive(Default)]
struct Queued(FieldQueue);

impl RowStore for Queued {
    /// Nothing: the row written is always the oldest kept.
    type Row = ();

    fn keep(&mut self, r: &TableReader, kept: &[usize]) {
        if r.has_row_text() {
            self.0.push_unquoted(kept_fields(r, kept));
        } else {
            self.0.push(kept_fields(r, kept));
        }
    }

    fn write<W: Write>(&self, _row: &(), w: &mut TableWriter<W>, from: usize, count: usize) {
        let Some(front) = self.0.front() else {
            unreachable!("a row is written only once kept")
        };
        match front.joined(from, count) {
            Some(joined) => w.joined(joined, count),
            None => (from..from + count).for_each(|i| w.text(front.field(i))),
        }
    }

    fn forget(&mut self, _row: ()) {
        self.0.pop_front();
    }
}

/// Every row kept in one compact store (the smoothers write nothing before the end):
/// as one text where no field needs quotes, written in one piece.
#[derive(Default)]
struct Held {
    records: Records,
    /// Fields kept a row.
    width: usize,
}

impl RowStore for Held {
    type Row = usize;

    fn keep(&mut self, r: &TableReader, kept: &[usize]) -> usize {
        self.width = kept.len();
        if r.has_row_text() {
            self.records.push_joined(kept_fields(r, kept));
        } else {
            self.records.push_fields(kept_fields(r, kept));
        }
        self.records.len() - 1
    }

    fn write<W: Write>(&self, row: &usize, w: &mut TableWriter<W>, from: usize, count: usize) {
        match self.records.text(*row) {
            Some(text) if from == 0 && count == self.width => w.joined(text, count),
            _ => self
                .records
                .fields(*row)
                .skip(from)
                .take(count)
                .for_each(|f| w.text(f)),
        }
    }

    fn forget(&mut self, _row: usize) {}
}

/// What goes into an output row, in order.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Op {
    /// The kept fields `from..from + count`, as they came.
    Texts { from: usize, count: usize },
    /// The estimates of targets `k0..k1`, in order.
    Run(usize, usize),
}

impl Op {
    /// The output row of input columns holding the targets `slots` (per column, the
    /// target it holds, if any): neighbouring columns of text as one run, neighbouring
    /// targets in order as one.
    fn plan(slots: &[Option<usize>]) -> Vec<Op> {
        let mut ops = Vec::new();
        let (mut i, mut kept) = (0, 0);
        while i < slots.len() {
            let Some(k0) = slots[i] else {
                let count = slots[i..].iter().take_while(|s| s.is_none()).count();
                ops.push(Op::Texts { from: kept, count });
                kept += count;
                i += count;
                continue;
            };
            let mut len = 1;
            while slots.get(i + len).copied().flatten() == Some(k0 + len) {
                len += 1;
            }
            ops.push(Op::Run(k0, k0 + len));
            i += len;
        }
        ops
    }
}

/// Where an estimated row goes: the estimates in their columns, the other fields as
/// they came, then the σ if asked.
struct Out<'w, 'o> {
    w: &'w mut TableWriter<&'o mut dyn Write>,
    /// The output row ([`Op::plan`]).
    ops: &'w [Op],
    sd: bool,
}

impl Out<'_, '_> {
    fn row<S: RowStore>(
        &mut self,
        store: &mut S,
        row: S::Row,
        est: &[f64],
        sd: &[f64],
    ) -> Result<()> {
        for op in self.ops {
            match *op {
                Op::Texts { from, count } => store.write(&row, self.w, from, count),
                Op::Run(k0, k1) => self.w.f64s(&est[k0..k1]),
            }
        }
        store.forget(row);
        if self.sd {
            self.w.f64s(sd);
        }
        self.w.end_row()
    }
}

/// The rows to estimate: the reader, its target columns read into values.
struct Input<'i, 'r> {
    r: &'i mut TableReader<'r>,
    rows: Rows<'i>,
    targets: &'i [Target],
    /// The columns written as they came, in order.
    kept: &'i [usize],
    /// How else to set a filter's q (for the warning that the fit could not tell it).
    to_set_q: &'static str,
}

/// Runs `est` over the input, its rows waiting in `store`.
fn estimate<S: RowStore>(
    mut est: impl Estimator<S::Row>,
    mut store: S,
    input: &mut Input,
    out: &mut Out,
) -> Result<()> {
    let Input {
        r,
        rows,
        targets,
        kept,
        to_set_q,
    } = input;
    let (mut warned, mut told) = (false, false);
    while let Some(t) = rows.next(r)? {
        let row = store.keep(r, kept);
        est.push(t, &rows.values, row);
        warn_unfitted(&est, targets, &mut warned);
        warn_unidentified(&est, targets, to_set_q, &mut told);
        drain(&mut est, &mut store, out)?;
    }
    est.finish();
    warn_unfitted(&est, targets, &mut warned);
    warn_unidentified(&est, targets, to_set_q, &mut told);
    drain(&mut est, &mut store, out)
}

/// Says once that the fitted q of some columns could not be told from 0 (the data
/// it was fitted on are still or steady): their estimates will lag any later motion,
/// which the fit had no sight of; `to_set_q` says what to do.
fn warn_unidentified<R>(
    est: &impl Estimator<R>,
    targets: &[Target],
    to_set_q: &str,
    told: &mut bool,
) {
    warn_columns_once(told, targets, est.unidentified(), |names| {
        format!(
            "{names}: q fitted on the first {:.1} s cannot be told from 0 (still there?): the estimates will lag any later motion; {to_set_q}",
            est.fitted_on(),
        )
    });
}

/// Warns once (`said` keeps track) about `columns`, when there are any: `message`
/// gets their output names, comma-separated.
fn warn_columns_once(
    said: &mut bool,
    targets: &[Target],
    columns: &[usize],
    message: impl FnOnce(String) -> String,
) {
    if *said || columns.is_empty() {
        return;
    }
    *said = true;
    let names: Vec<&str> = columns
        .iter()
        .map(|&k| targets[k].output_name.as_str())
        .collect();
    super::warn(NAME, &message(names.join(", ")));
}

/// Writes every row `est` has finished; the first error stops the writing.
fn drain<S: RowStore>(
    est: &mut impl Estimator<S::Row>,
    store: &mut S,
    out: &mut Out,
) -> Result<()> {
    let mut result = Ok(());
    est.drain(|row, e, s| {
        if result.is_ok() {
            result = out.row(store, row, e, s);
        }
    });
    result
}

/// Says once, per column, that its model could not be fitted and it passes through.
fn warn_unfitted<R>(est: &impl Estimator<R>, targets: &[Target], warned: &mut bool) {
    warn_columns_once(warned, targets, est.unfitted(), |names| {
        format!(
            "{names}: too few samples (10 at least) or no variance for an AR fit: passed through unchanged"
        )
    });
}

/// Reads the rows: time checked to increase, the targets' values, calibrated.
struct Rows<'a> {
    /// The targets' input columns, in target order.
    inputs: Vec<usize>,
    calib: Option<(&'a CalibFile, [Option<[usize; 3]>; 2])>,
    t_col: usize,
    values: Vec<f64>,
}

impl Rows<'_> {
    /// Reads the next row into `values`; returns its time.
    fn next(&mut self, r: &mut TableReader) -> Result<Option<f64>> {
        if !r.read()? {
            return Ok(None);
        }
        let t = r.time_and_f64s(self.t_col, &self.inputs, &mut self.values)?;
        if let Some((c, at)) = &self.calib {
            c.correct_values(at, &mut self.values);
        }
        Ok(Some(t))
    }
}

fn write_crlb(
    args: &Args,
    r: &mut TableReader,
    t_col: usize,
    targets: &[Target],
    output: &mut dyn Write,
) -> Result<()> {
    let Some(model) = args.model.linear(args.degree) else {
        return Err(Error::usage(
            "--crlb covers the linear models: point, const, line, quad and sg",
        ));
    };
    let n_max = targets.iter().map(|t| t.n).max().unwrap_or(1);
    // The first block's times, and enough rows to estimate the σ not given.
    let (mut times, mut values) = (Vec::new(), vec![Vec::new(); targets.len()]);
    while times.len() < n_max.max(NOISE_ROWS) && r.read()? {
        times.push(r.time(t_col)?);
        for (v, tg) in values.iter_mut().zip(targets) {
            v.push(r.f64(tg.input)?);
        }
    }
    if times.is_empty() {
        return Err(Error::input(
            "--crlb needs the sample times of at least one row",
        ));
    }
    let mut columns = BTreeMap::new();
    for (tg, v) in targets.iter().zip(&values) {
        let (sigma, from) = match tg.sigma {
            Some(s) => (s, SigmaSource::Given),
            None if v.len() >= 3 => (
                crate::est::kalman::noise_variance_from_data(v).sqrt(),
                SigmaSource::Data,
            ),
            None => {
                return Err(Error::usage(format!(
                    "--crlb needs σ of {}: give --sigma-a/--sigma-g or --noise, or 3 rows",
                    tg.output_name
                )));
            }
        };
        let mut bound = column_bound(model, &times, tg.n, sigma);
        bound.sigma_from = from;
        columns.insert(tg.output_name.clone(), bound);
    }
    let name = format!("{:?}", args.model).to_lowercase();
    crate::document::write(&CrlbReport::new(&name, columns), output)
}

/// `imu-noise ar`'s document, the fields an AR signal model needs.
#[derive(Debug, serde::Serialize, serde::Deserialize)]
struct ArFile {
    format: String,
    columns: BTreeMap<String, ArColumn>,
}

#[derive(Debug, serde::Serialize, serde::Deserialize)]
struct ArColumn {
    coefficients: Vec<f64>,
    innovation_sd: f64,
    mean: f64,
    #[serde(default)]
    ma_coefficients: Vec<f64>,
    #[serde(default)]
    measurement_sd: Option<f64>,
}

impl crate::document::Document for ArFile {
    const FORMAT: &'static str = "imukit.ar.v1";
}

/// Each target's model from `path`, by its input or output name; one that is missing or
/// not stationary is an error that names it.
fn read_ar_models(
    path: &std::path::Path,
    targets: &[Target],
    headers: &[String],
) -> Result<Vec<Option<ArmaModel>>> {
    let origin = path.display().to_string();
    let file: ArFile = crate::document::parse(&super::read_text(path)?, &origin)?;
    targets
        .iter()
        .map(|tg| {
            let input = headers[tg.input].as_str();
            let c = file
                .columns
                .get(input)
                .or_else(|| file.columns.get(&tg.output_name))
                .ok_or_else(|| {
                    Error::input(format!(
                        "{origin}: no model of {input}; it has {}",
                        NameList(&file.columns.keys().cloned().collect::<Vec<_>>())
                    ))
                })?;
            let stable = crate::noise::ar::roots(&c.coefficients)
                .iter()
                .all(|(re, im)| re.hypot(*im) < 1.0);
            if !(stable && c.innovation_sd.is_finite() && c.innovation_sd > 0.0) {
                return Err(Error::input(format!(
                    "{origin}: the model of {input} is not a stationary AR with a positive \
                     innovation σ: it cannot be a signal model"
                )));
            }
            Ok(Some(ArmaModel {
                ar: c.coefficients.clone(),
                ma: c.ma_coefficients.clone(),
                innovation_var: c.innovation_sd.powi(2),
                measurement_var: tg.sigma.or(c.measurement_sd).map_or(f64::NAN, |s| s * s),
                mean: c.mean,
            }))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::Op;

    #[test]
    fn neighbouring_texts_and_targets_in_order_are_written_as_one_run() {
        use Op::{Run, Texts};
        // t, ax..gz estimated in order, then a text column.
        let slots = [None, Some(0), Some(1), Some(2), Some(3), None];
        assert_eq!(
            Op::plan(&slots),
            [
                Texts { from: 0, count: 1 },
                Run(0, 4),
                Texts { from: 1, count: 1 }
            ]
        );
        // Out of order, or apart: runs of their own; texts together.
        let slots = [Some(1), Some(0), None, None, Some(2), Some(3), None];
        assert_eq!(
            Op::plan(&slots),
            [
                Run(1, 2),
                Run(0, 1),
                Texts { from: 0, count: 2 },
                Run(2, 4),
                Texts { from: 2, count: 1 }
            ]
        );
        assert_eq!(Op::plan(&[]), []);
    }
}
