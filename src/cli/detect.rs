//! `imu-detect`: stillness detection and event segmentation.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use clap::{Parser, ValueEnum};
use nalgebra::Vector3;

use super::rest::Head;
use super::{IoArgs, NoiseArgs};
use crate::detect::events::{self, Event};
use crate::detect::labeller::{Config, Labelled, Labeller, Threshold, WindowLength};
use crate::detect::roc::roc;
use crate::detect::stats::Detector;
use crate::error::{Error, Result};
use crate::schema;
use crate::sensor::Sample;
use crate::table::imu::ImuColumns;
use crate::table::layout::Layout;
use crate::table::records::{HeldRow, RecordPool};
use crate::table::{ReadOptions, TableReader, TableWriter};

const NAME: &str = "imu-detect";

const EXAMPLES: &str = "\
Examples:
  # Rests of a foot-mounted walk, for zero-velocity updates:
  imu-detect --preset foot walk.csv | imu-integrate --zupt > traj.csv

  # The thesis's square (translation without rotation): the attitude-aided detector
  # with a window long enough to see through the smooth legs:
  imu-detect --detector aided --window 0.2 square.csv > square-still.csv

  # Events with their parameters, and a ROC table against a known truth:
  imu-detect --events circle.csv
  imu-detect --tune truth.csv walk.csv > roc.csv";

/// Settings tuned for a use; flags given with a preset override its values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Preset {
    /// Foot-mounted walking: glrt, 0.025 s window, σₐ = 0.01 m/s², σ_g = 0.1 °/s,
    /// γ = 3·10⁵ (OpenShoe's values, γ raised for the real stances' micro-motion).
    Foot,
}

/// Label the samples where the sensor is at rest, or cut the recording into events.
///
/// Detectors over a centred window Ω of W samples (Skog, Händel, Nilsson & Rantakokko,
/// IEEE TBME 2010), ȳᵃ the window's mean specific force:
/// glrt (SHOE) T = (1/W)Σ[‖yᵃ − gȳᵃ/‖ȳᵃ‖‖²/σₐ² + ‖yᵍ‖²/σ_g²]; mv (1/(σₐ²W))Σ‖yᵃ − ȳᵃ‖²;
/// mag (1/(σₐ²W))Σ(‖yᵃ‖ − g)²; are (1/(σ_g²W))Σ‖yᵍ‖²; aided: the glrt against the
/// gravity direction carried by the gyro from the last detected rest (the initial one
/// first). Still where T < γ.
///
/// γ from `--threshold`, or from `--pfa` P, the probability of calling a still sensor
/// moving: under white Gaussian noise at rest W·T is χ² with 6W − 2 (glrt), 3(W − 1)
/// (mv), W (mag), 3W (are) or 6W (aided) degrees of freedom, so γ = χ²_{1−P}(dof)/W.
/// σₐ, σ_g from `--sigma-a/--sigma-g`, the noise report, or the initial rest
/// (`--init-rest`, refused if it is not still); the gyro bias from the calibration or
/// the initial rest.
///
/// What the window must see: a sensor cruising at constant velocity has no
/// acceleration, so a short window calls the middle of a smooth leg still. On the
/// thesis's square (2 s legs, 0.56 m/s at mid-leg) an aided window of 0.05 s does, and
/// one false zero-velocity update there costs the trajectory ~0.4 m; 0.2 s does not.
/// `--tune` shows the trade-off on data with a known truth.
///
/// Output: every input row plus `still` (0/1) and `stat` (T), streaming with a delay of
/// W samples (W/2 for the centred window, W/2 more because a sample is still when any
/// window containing it is; plus `--min-still`/`--min-move` when given).
///
/// `--events`: one row per event, in time order, of two layers. The still/moving
/// segments; within the motions, rotations and translations by the effective lever arm
/// r_eff = ‖a_free‖/√(ω⁴ + α²) over 0.5 s (the distance from the sensor at which a pure
/// rotation's centre would explain the free acceleration a_free, from the VQF attitude):
/// under 0.2 m a rotation (a wrist, a joint, a turntable's arm), above it a translation
/// — combined when it also turns by a net 45° or more at 30 °/s or more (carried while
/// turning steadily);
/// and taps, anywhere: a jump of ‖a‖ within one sample above 1 g (`--tap-min`) and above
/// the median jump of its 1 s block times the factor white noise passes with
/// probability `--tap-pfa` per sample (hand and body motion change by a small fraction
/// of their size per sample, a knock by all of it), jumps within 50 ms one tap;
/// vibration (a tone above 15 Hz standing 20× over its 16 spectral neighbours in 1 s
/// windows) and free fall (‖a‖ under 0.2 g for 0.1 s or more).
///
/// Columns: duration; peak and RMS free acceleration (taps: peak |‖a‖ − g|); mean
/// and peak rate, angle turned and principal axis; for a translation between two rests
/// the displacement (zero velocity at both rests) with its σ from the still samples'
/// noise; for a tap its peak jerk; for a vibration its frequency and amplitude; for a
/// free fall the drop height. Empty where a parameter does not apply. The whole
/// recording is held in memory for `--events`.
#[derive(Debug, Clone, Parser)]
#[command(name = NAME, version, after_help = EXAMPLES)]
pub struct Args {
    /// Input and output files.
    #[command(flatten)]
    pub io: IoArgs,
    /// The detector (default glrt).
    #[arg(long, value_enum)]
    pub detector: Option<Detector>,
    /// Window, s (default 0.05).
    #[arg(long, value_name = "SECONDS", value_parser = crate::cli::parse::window)]
    pub window: Option<f64>,
    /// Window in samples (instead of --window).
    #[arg(short = 'w', long = "samples", value_name = "N", value_parser = crate::cli::parse::count::<2, 1000000>)]
    pub samples: Option<usize>,
    /// Threshold γ on T.
    #[arg(long, value_parser = crate::cli::parse::above_zero)]
    pub threshold: Option<f64>,
    /// False-alarm probability that sets γ (calling a still sensor moving; default 10⁻³).
    #[arg(long, value_parser = crate::cli::parse::probability)]
    pub pfa: Option<f64>,
    /// The white-noise σ options.
    #[command(flatten)]
    pub noise: NoiseArgs,
    /// A calibration (imukit.calib.v1) whose gyro offset is removed first.
    #[arg(long, value_name = "FILE")]
    pub calib: Option<PathBuf>,
    /// Initial rest, s: σ, gyro bias and the first gravity direction come from it
    /// (default: the longest still stretch starting in the first 10 s, found in the data).
    #[arg(long, value_name = "SECONDS", value_parser = crate::cli::parse::seconds)]
    pub init_rest: Option<f64>,
    /// Still runs shorter than this are called moving, s.
    #[arg(long, default_value_t = 0.0, value_name = "SECONDS", value_parser = crate::cli::parse::seconds_or_zero)]
    pub min_still: f64,
    /// Moving runs shorter than this are called still, s.
    #[arg(long, default_value_t = 0.0, value_name = "SECONDS", value_parser = crate::cli::parse::seconds_or_zero)]
    pub min_move: f64,
    /// Settings for a use: its detector, window, σ and threshold, each replaced by the
    /// flag that gives it.
    #[arg(long, value_enum)]
    pub preset: Option<Preset>,
    /// Write one row per event instead of the labelled rows: still/moving segments, and
    /// the rotations, translations and taps within them.
    #[arg(long)]
    pub events: bool,
    /// The events as JSON (`imukit.events.v1`: the same fields, nulls where one does
    /// not apply) instead of CSV.
    #[arg(long)]
    pub events_json: bool,
    /// Events: the probability per sample that white noise passes the taps' local test
    /// (a jump of ‖a‖ over its surrounding median × √χ²₁(1 − P)/0.6745).
    #[arg(long, default_value_t = crate::detect::taps::DEFAULT_PFA, value_name = "P", value_parser = crate::cli::parse::probability)]
    pub tap_pfa: f64,
    /// Events: the smallest jump of ‖a‖ in one sample that is a tap, m/s² (default g).
    #[arg(long, value_name = "M/S²", value_parser = crate::cli::parse::above_zero)]
    pub tap_min: Option<f64>,
    /// A truth file with t and still: print detection and false-alarm rates over γ (CSV).
    #[arg(long, value_name = "TRUTH")]
    pub tune: Option<PathBuf>,
    /// Gravity, m/s².
    #[arg(long, default_value_t = schema::STANDARD_GRAVITY, value_parser = crate::cli::parse::above_zero)]
    pub g: f64,
}

super::io_tool!(Args, NAME, |a| [
    a.calib.as_deref(),
    a.tune.as_deref(),
    a.noise.noise.as_deref()
]);

/// The checked configuration, from the flags alone (no input read yet).
struct Plan {
    config: Config,
    init_rest: Option<f64>,
    /// The calibration's gyro offset, when given; else the rest's mean rate.
    bias: Option<Vector3<f64>>,
}

impl TryFrom<&Args> for Plan {
    type Error = Error;

    fn try_from(args: &Args) -> Result<Plan> {
        if let Some(p) = args.pfa
            && !(p > 0.0 && p < 1.0)
        {
            return Err(Error::usage("--pfa must be between 0 and 1"));
        }
        if let Some(s) = args.init_rest {
            super::parse::positive(s, "--init-rest")?;
        }
        if let Some(w) = args.window {
            super::parse::positive(w, "--window")?;
        }
        let sigmas = args.noise.load()?;
        let bias = match &args.calib {
            Some(p) => Some(Vector3::from(super::read_calib(p)?.gyro.o)),
            None => None,
        };
        let base = match args.preset {
            Some(Preset::Foot) => Config::foot(),
            None => Config::default(),
        };
        let config = Config {
            detector: args.detector.unwrap_or(base.detector),
            window: match (args.samples, args.window) {
                (Some(n), _) => WindowLength::Samples(n),
                (None, Some(s)) => WindowLength::Seconds(s),
                (None, None) => base.window,
            },
            threshold: match (args.threshold, args.pfa) {
                (Some(g), _) => Threshold::Gamma(g),
                (None, Some(p)) => Threshold::FalseAlarm(p),
                (None, None) => base.threshold,
            },
            sigma_a: sigmas.triad('a').or(base.sigma_a),
            sigma_g: sigmas.triad('g').or(base.sigma_g),
            g: args.g,
            min_still: args.min_still,
            min_move: args.min_move,
        };
        Ok(Plan {
            config,
            init_rest: args.init_rest,
            bias,
        })
    }
}

/// The rows read while finding the initial rest, and the labeller set up from it.
fn start<P>(
    plan: &Plan,
    r: &mut TableReader,
    cols: &ImuColumns,
) -> Result<(Head<()>, Labeller<P>)> {
    let config = super::rest::config(plan.init_rest, plan.config.g);
    let head = super::rest::read_head(r, config, 3, |r| Ok((cols.sample(r)?, ())))?;
    super::rest::report(NAME, &head.found);
    let rest = head.rest();
    let bias = plan.bias.unwrap_or(rest.gyro_bias());
    let labeller = Labeller::new(&plan.config, rest, bias)
        .map_err(|e| super::not_still(plan.init_rest.unwrap_or(rest.duration()), e))?;
    Ok((head, labeller))
}

fn read_sample(r: &mut TableReader, cols: &ImuColumns) -> Result<Option<Sample>> {
    if !r.read()? {
        return Ok(None);
    }
    cols.sample(r).map(Some)
}

/// Runs `imu-detect`.
pub fn run(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    let plan = Plan::try_from(args)?;
    let mut r = TableReader::new(input, &ReadOptions::default())?;
    let cols = ImuColumns::locate(&r)?;
    // The other columns pass through as text.
    r.parse_only(&cols.indices());
    if let Some(truth) = &args.tune {
        let plan = Plan {
            config: Config {
                min_still: 0.0,
                min_move: 0.0,
                ..plan.config
            },
            ..plan
        };
        return tune(&plan, &mut r, &cols, truth, output);
    }
    let (head, mut labeller) = start(&plan, &mut r, &cols)?;
    let mut sink = Sink::new(args, &r, output)?;
    for (s, (record, ())) in head.samples.into_iter().zip(head.rows) {
        labeller.push(s, HeldRow::Record(record));
        sink.drain(&mut labeller)?;
    }
    while let Some(s) = read_sample(&mut r, &cols)? {
        labeller.push(s, sink.pool.hold(&r));
        sink.drain(&mut labeller)?;
    }
    labeller.finish();
    sink.drain(&mut labeller)?;
    super::warn_gaps(NAME, &r);
    sink.finish()
}

/// The output end: labelled rows, or the events they make.
struct Sink<W: Write> {
    w: TableWriter<W>,
    layout: Layout,
    /// In events mode, every sample and its label (events need the whole motion).
    events: Option<(Vec<Sample>, Vec<bool>)>,
    json: bool,
    g: f64,
    options: events::Options,
    /// Rows written come back here for the reader to fill: no allocation per row.
    pool: RecordPool,
}

const EVENT_COLUMNS: [&str; 18] = [
    "start",
    "end",
    "duration",
    "kind",
    "peak_acc",
    "rms_acc",
    "mean_rate",
    "peak_rate",
    "rotation_deg",
    "axis_x",
    "axis_y",
    "axis_z",
    "displacement",
    "displacement_sd",
    "peak_jerk",
    "frequency",
    "amplitude",
    "drop_height",
];

impl<W: Write> Sink<W> {
    fn new(args: &Args, r: &TableReader, output: W) -> Result<Sink<W>> {
        let mut w = TableWriter::new(output, None);
        let layout = Layout::new(r.headers(), &[schema::STILL, "stat"], &[schema::STILL]);
        let events = args.events || args.events_json;
        if args.events && !args.events_json {
            w.header(&EVENT_COLUMNS)?;
        } else if !events {
            w.header(layout.header())?;
        }
        Ok(Sink {
            w,
            layout,
            events: events.then(|| (Vec::new(), Vec::new())),
            json: args.events_json,
            g: args.g,
            options: events::Options {
                taps: crate::detect::taps::TapOptions {
                    min_jump: args.tap_min.unwrap_or(args.g),
                    floor_factor: crate::detect::taps::floor_factor(args.tap_pfa),
                    ..Default::default()
                },
                ..Default::default()
            },
            pool: RecordPool::new(),
        })
    }

    fn drain(&mut self, labeller: &mut Labeller<HeldRow>) -> Result<()> {
        while let Some(l) = labeller.pop() {
            self.emit(&l)?;
            self.pool.give_back_row(l.payload);
        }
        Ok(())
    }

    fn emit(&mut self, l: &Labelled<HeldRow>) -> Result<()> {
        if let Some((samples, still)) = self.events.as_mut() {
            samples.push(l.sample);
            still.push(l.still);
            return Ok(());
        }
        let values = [f64::from(u8::from(l.still)), l.stat];
        self.layout
            .write_row(&mut self.w, l.payload.as_row(), &values)
    }

    fn finish(&mut self) -> Result<()> {
        if let Some((samples, still)) = self.events.take() {
            let found = events::describe(&samples, &still, self.g, &self.options);
            if self.json {
                // Tagged with `format`, as every document imukit writes.
                let doc = EventsDoc {
                    format: "imukit.events.v1",
                    events: &found,
                };
                crate::document::write(&doc, self.w.get_mut()?)?;
            } else {
                for e in &found {
                    write_event(&mut self.w, e)?;
                }
            }
        }
        self.w.flush()
    }
}

/// `--events-json`'s document.
#[derive(serde::Serialize)]
struct EventsDoc<'a> {
    format: &'static str,
    events: &'a [Event],
}

fn write_event<W: Write>(w: &mut TableWriter<W>, e: &Event) -> Result<()> {
    w.f64(e.start);
    w.f64(e.end);
    w.f64(e.end - e.start);
    w.text(e.kind.name().as_bytes());
    w.f64(e.peak_acc);
    let axis = e.axis.map(|a| a.map(Some)).unwrap_or([None; 3]);
    for v in [e.rms_acc, e.mean_rate, e.peak_rate, e.rotation_deg]
        .into_iter()
        .chain(axis)
        .chain([e.displacement, e.displacement_sd, e.peak_jerk])
        .chain([e.frequency, e.amplitude, e.drop_height])
    {
        match v {
            Some(v) => w.f64(v),
            None => w.text(b""),
        }
    }
    w.end_row()
}

/// The ROC table of the labeller's decision against a truth with one row per sample.
fn tune(
    plan: &Plan,
    r: &mut TableReader,
    cols: &ImuColumns,
    truth_path: &Path,
    out: &mut dyn Write,
) -> Result<()> {
    let (head, mut labeller) = start(plan, r, cols)?;
    let mut stats = Vec::new();
    for s in head.samples {
        labeller.push(s, ());
        stats.extend(std::iter::from_fn(|| labeller.pop()).map(|l| l.decision_stat));
    }
    while let Some(s) = read_sample(r, cols)? {
        labeller.push(s, ());
        stats.extend(std::iter::from_fn(|| labeller.pop()).map(|l| l.decision_stat));
    }
    labeller.finish();
    stats.extend(std::iter::from_fn(|| labeller.pop()).map(|l| l.decision_stat));
    let truth_text = super::read_text(truth_path)?;
    let mut tr = TableReader::new(truth_text.as_bytes(), &ReadOptions::default())?;
    let ti = tr.require(&[schema::T, schema::STILL])?;
    let mut truth = Vec::new();
    while tr.read()? {
        tr.f64(ti[0])?;
        truth.push(tr.f64(ti[1])? >= 0.5);
    }
    if truth.len() != stats.len() {
        return Err(Error::input(format!(
            "{}: {} rows, the input has {}: the truth must have one row per sample",
            truth_path.display(),
            truth.len(),
            stats.len()
        )));
    }
    let mut w = TableWriter::new(out, None);
    w.header(&["threshold", "still_detected", "false_still", "agreement"])?;
    for p in roc(&stats, &truth, 40) {
        for v in [p.threshold, p.still_detected, p.false_still, p.agreement] {
            w.f64(v);
        }
        w.end_row()?;
    }
    Ok(())
}
