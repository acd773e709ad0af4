//! `imu-detect`: stillness detection and event segmentation.

use std::collections::VecDeque;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use clap::{Parser, ValueEnum};
use csv::ByteRecord;
use nalgebra::Vector3;

use super::{IoArgs, NoiseArgs, Tool};
use crate::detect::events::{Event, Segmenter};
use crate::detect::stats::{Detector, Window};
use crate::error::{Error, Result};
use crate::schema;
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

/// Settings tuned for a use.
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
/// window containing it is; plus `--min-still`/`--min-move` when given). `--events`: one row per
/// event (still, moving, rotating, impact) with its duration, peak and RMS dynamic
/// acceleration (|‖a‖ − g|), mean rate, angle turned and mean axis.
#[derive(Debug, Clone, Parser)]
#[command(name = NAME, version, after_help = EXAMPLES)]
pub struct Args {
    #[command(flatten)]
    pub io: IoArgs,
    /// The detector.
    #[arg(long, value_enum, default_value_t = Detector::Glrt)]
    pub detector: Detector,
    /// Window, s.
    #[arg(long, default_value_t = 0.05, value_name = "SECONDS")]
    pub window: f64,
    /// Window in samples (instead of --window).
    #[arg(short = 'w', long = "samples", value_name = "N")]
    pub samples: Option<usize>,
    /// Threshold γ on T.
    #[arg(long)]
    pub threshold: Option<f64>,
    /// False-alarm probability that sets γ (calling a still sensor moving).
    #[arg(long, default_value_t = 1e-3)]
    pub pfa: f64,
    #[command(flatten)]
    pub noise: NoiseArgs,
    /// A calibration (imukit.calib.v1) whose gyro offset is removed first.
    #[arg(long, value_name = "FILE")]
    pub calib: Option<PathBuf>,
    /// Initial rest, s: σ, gyro bias and the first gravity direction come from it.
    #[arg(long, default_value_t = 1.0, value_name = "SECONDS")]
    pub init_rest: f64,
    /// Still runs shorter than this are called moving, s.
    #[arg(long, default_value_t = 0.0, value_name = "SECONDS")]
    pub min_still: f64,
    /// Moving runs shorter than this are called still, s.
    #[arg(long, default_value_t = 0.0, value_name = "SECONDS")]
    pub min_move: f64,
    /// Settings for a use (overrides detector, window, σ and threshold).
    #[arg(long, value_enum)]
    pub preset: Option<Preset>,
    /// Write one row per event instead of the labelled rows.
    #[arg(long)]
    pub events: bool,
    /// A truth file with t and still: print detection and false-alarm rates over γ (CSV).
    #[arg(long, value_name = "TRUTH")]
    pub tune: Option<PathBuf>,
    /// Gravity, m/s².
    #[arg(long, default_value_t = schema::STANDARD_GRAVITY)]
    pub g: f64,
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

/// The settings after presets, files and the initial rest.
#[derive(Debug, Clone, Copy)]
struct Settings {
    detector: Detector,
    w: usize,
    gamma: f64,
    sigma_a: f64,
    sigma_g: f64,
    bias: Vector3<f64>,
    up: Vector3<f64>,
}

struct Sample {
    record: ByteRecord,
    t: f64,
    acc: Vector3<f64>,
    gyro: Vector3<f64>,
    stat: f64,
    still: bool,
}

/// Runs `imu-detect`.
pub fn run(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    let mut r = TableReader::new(input, &ReadOptions::default())?;
    let mut wanted = vec![schema::T];
    wanted.extend(schema::IMU6);
    let idx = r.require(&wanted)?;
    let read = |r: &mut TableReader| -> Result<Option<Sample>> {
        if !r.read()? {
            return Ok(None);
        }
        let v: Vec<f64> = idx.iter().map(|&i| r.f64(i)).collect::<Result<_>>()?;
        Ok(Some(Sample {
            record: r.record().clone(),
            t: v[0],
            acc: Vector3::new(v[1], v[2], v[3]),
            gyro: Vector3::new(v[4], v[5], v[6]),
            stat: 0.0,
            still: false,
        }))
    };
    // The initial rest.
    let mut head: Vec<Sample> = Vec::new();
    while let Some(s) = read(&mut r)? {
        let done = head.first().is_some_and(|f| s.t - f.t >= args.init_rest);
        head.push(s);
        if done {
            break;
        }
    }
    if head.len() < 3 {
        return Err(Error::input(format!(
            "{} rows are too few to detect anything",
            head.len()
        )));
    }
    let settings = settings(args, &head)?;
    if let Some(truth) = &args.tune {
        return tune(args, &settings, head, &mut r, &read, truth, output);
    }
    let still_col = r.column(schema::STILL);
    let stat_col = r.column("stat");
    let mut header: Vec<String> = r.headers().to_vec();
    if still_col.is_none() {
        header.push(schema::STILL.into());
    }
    if stat_col.is_none() {
        header.push("stat".into());
    }
    let mut sink = Sink {
        args,
        w: TableWriter::new(output, None),
        still_col,
        stat_col,
        segmenter: Segmenter::new(args.g),
        held: VecDeque::new(),
        run_len: 0,
        first_run: true,
        rate: 1.0,
        around: VecDeque::new(),
        recent: VecDeque::new(),
        half: (settings.w - 1) / 2,
        gamma: settings.gamma,
    };
    let span = head.last().map_or(0.0, |l| l.t) - head[0].t;
    sink.rate = if span > 0.0 {
        (head.len() - 1) as f64 / span
    } else {
        1.0
    };
    if args.events {
        sink.w.header(&[
            "start",
            "end",
            "duration",
            "kind",
            "peak_acc",
            "rms_acc",
            "mean_rate",
            "rotation_deg",
            "axis_x",
            "axis_y",
            "axis_z",
        ])?;
    } else {
        sink.w.header(&header)?;
    }
    let mut window = Window::new(
        settings.detector,
        settings.w,
        settings.sigma_a,
        settings.sigma_g,
        args.g,
        settings.up,
    );
    let half = (settings.w - 1) / 2;
    let mut pending: VecDeque<Sample> = VecDeque::new();
    let mut last_t: Option<f64> = None;
    let mut first_stat: Option<f64> = None;
    let mut queue = head.into_iter();
    loop {
        let s = match queue.next() {
            Some(s) => Some(s),
            None => read(&mut r)?,
        };
        let Some(mut s) = s else { break };
        s.gyro -= settings.bias;
        let dt = last_t.map_or(0.0, |p| s.t - p);
        last_t = Some(s.t);
        let stat = window.push(s.acc, s.gyro, dt);
        pending.push_back(s);
        if let Some(stat) = stat {
            if first_stat.is_none() {
                first_stat = Some(stat);
                // The first rows before a full window take its statistic.
                let early = pending.len().saturating_sub(half + 1);
                for p in pending.iter_mut().take(early) {
                    p.stat = stat;
                    p.still = stat < settings.gamma;
                }
                let ready = pending.len().saturating_sub(half + 1);
                for _ in 0..ready {
                    let p = pending.pop_front().expect("counted");
                    sink.push(p)?;
                }
            }
            // The window's centre row.
            if pending.len() > half {
                let mut c = pending.pop_front().expect("non-empty");
                c.stat = stat;
                c.still = stat < settings.gamma;
                if c.still && settings.detector == Detector::Aided {
                    window.relevel(window.mean_acc());
                }
                sink.push(c)?;
            }
        }
    }
    let last = window.statistic();
    for mut p in pending {
        p.stat = last;
        p.still = last < settings.gamma;
        sink.push(p)?;
    }
    sink.finish()
}

fn settings(args: &Args, head: &[Sample]) -> Result<Settings> {
    let n = head.len() as f64;
    let mean = |f: &dyn Fn(&Sample) -> Vector3<f64>| head.iter().map(f).sum::<Vector3<f64>>() / n;
    let ma = mean(&|s| s.acc);
    let mg = mean(&|s| s.gyro);
    let var = |f: &dyn Fn(&Sample) -> Vector3<f64>, m: Vector3<f64>| {
        head.iter()
            .map(|s| (f(s) - m).component_mul(&(f(s) - m)))
            .sum::<Vector3<f64>>()
            / (n - 1.0)
    };
    let va = var(&|s| s.acc, ma);
    let vg = var(&|s| s.gyro, mg);
    let bias = match &args.calib {
        Some(p) => Vector3::from(super::read_calib(p)?.gyro.o),
        None => mg,
    };
    let sigmas = args.noise.load()?;
    let preset = args
        .preset
        .map(|Preset::Foot| (0.025, 0.01, 0.1f64.to_radians(), 3e5));
    let sigma_a = preset
        .map(|p| p.1)
        .or_else(|| sigmas.triad('a'))
        .unwrap_or((va.sum() / 3.0).sqrt());
    let sigma_g = preset
        .map(|p| p.2)
        .or_else(|| sigmas.triad('g'))
        .unwrap_or((vg.sum() / 3.0).sqrt());
    let uses_own_rest = sigmas.is_empty() && preset.is_none();
    let acc_dev = (ma.norm() - args.g).abs();
    if uses_own_rest
        && (acc_dev > 0.05 * args.g
            || (vg.sum() / 3.0).sqrt() > 0.05
            || (va.sum() / 3.0).sqrt() > 0.5)
    {
        return Err(Error::input(format!(
            "the first {} s are not still (|a| − g = {acc_dev:.3} m/s², rate σ = {:.4} rad/s): record a rest \
             first, or give --sigma-a/--sigma-g (or --noise) and --init-rest for a shorter rest",
            args.init_rest,
            (vg.sum() / 3.0).sqrt()
        )));
    }
    let span = head.last().map_or(0.0, |l| l.t) - head[0].t;
    let rate = if span > 0.0 { (n - 1.0) / span } else { 1.0 };
    let window = preset.map_or(args.window, |p| p.0);
    let w = args
        .samples
        .unwrap_or(((window * rate).round() as usize).max(1))
        .max(1);
    let detector = if preset.is_some() {
        Detector::Glrt
    } else {
        args.detector
    };
    if !(args.pfa > 0.0 && args.pfa < 1.0) {
        return Err(Error::usage("--pfa must be between 0 and 1"));
    }
    let gamma = preset
        .map(|p| p.3)
        .or(args.threshold)
        .unwrap_or_else(|| detector.threshold_for_pfa(w, args.pfa));
    Ok(Settings {
        detector,
        w,
        gamma,
        sigma_a: sigma_a.max(1e-9),
        sigma_g: sigma_g.max(1e-12),
        bias,
        up: ma,
    })
}

/// The output end: hysteresis, then rows or events.
struct Sink<'a, W: Write> {
    args: &'a Args,
    w: TableWriter<W>,
    still_col: Option<usize>,
    stat_col: Option<usize>,
    segmenter: Segmenter,
    /// Rows of the current run, held until it is long enough to keep its label.
    held: VecDeque<Sample>,
    run_len: usize,
    first_run: bool,
    rate: f64,
    /// Samples waiting for the statistics of their neighbours.
    around: VecDeque<Sample>,
    /// Statistics of the last W/2 samples decided.
    recent: VecDeque<f64>,
    half: usize,
    gamma: f64,
}

impl<W: Write> Sink<'_, W> {
    fn min_len(&self, still: bool) -> usize {
        let s = if still {
            self.args.min_still
        } else {
            self.args.min_move
        };
        (s * self.rate).round() as usize
    }

    /// A sample is still when any window that contains it is: the smallest statistic of
    /// the windows centred within W/2 of it is below γ. A centred window alone would
    /// call W/2 still samples moving at each end of every rest.
    fn push(&mut self, s: Sample) -> Result<()> {
        self.around.push_back(s);
        if self.around.len() > self.half {
            self.decide_front()?;
        }
        Ok(())
    }

    fn decide_front(&mut self) -> Result<()> {
        let ahead = (self.half + 1).min(self.around.len());
        let min = self
            .recent
            .iter()
            .copied()
            .chain(self.around.iter().take(ahead).map(|s| s.stat))
            .fold(f64::INFINITY, f64::min);
        let mut s = self.around.pop_front().expect("non-empty");
        self.recent.push_back(s.stat);
        if self.recent.len() > self.half {
            self.recent.pop_front();
        }
        s.still = min < self.gamma;
        self.hysteresis(s)
    }

    fn hysteresis(&mut self, s: Sample) -> Result<()> {
        let run_still = self.held.back().map(|h| h.still);
        if run_still.is_some_and(|r| r != s.still) {
            // The held run ends here: too short (and not the first), it takes the other label.
            let r = run_still.expect("checked");
            if self.held.len() < self.min_len(r) && !self.first_run {
                for h in self.held.iter_mut() {
                    h.still = !r;
                }
            }
            self.first_run = false;
            self.flush_held()?;
            self.run_len = 0;
        }
        self.run_len += 1;
        let confirmed = self.run_len >= self.min_len(s.still);
        self.held.push_back(s);
        if confirmed {
            self.flush_held()?;
        }
        Ok(())
    }

    fn flush_held(&mut self) -> Result<()> {
        while let Some(s) = self.held.pop_front() {
            self.emit(s)?;
        }
        Ok(())
    }

    fn emit(&mut self, s: Sample) -> Result<()> {
        if self.args.events {
            if let Some(e) = self.segmenter.push(s.t, s.still, s.acc, s.gyro) {
                self.write_event(&e)?;
            }
            return Ok(());
        }
        for (i, f) in s.record.iter().enumerate() {
            if Some(i) == self.still_col {
                self.w.int(i64::from(s.still));
            } else if Some(i) == self.stat_col {
                self.w.f64(s.stat);
            } else {
                self.w.text(f);
            }
        }
        if self.still_col.is_none() {
            self.w.int(i64::from(s.still));
        }
        if self.stat_col.is_none() {
            self.w.f64(s.stat);
        }
        self.w.end_row()
    }

    fn write_event(&mut self, e: &Event) -> Result<()> {
        self.w.f64(e.start);
        self.w.f64(e.end);
        self.w.f64(e.end - e.start);
        self.w.text(e.kind.name().as_bytes());
        for v in [
            e.peak_acc,
            e.rms_acc,
            e.mean_rate,
            e.rotation_deg,
            e.axis[0],
            e.axis[1],
            e.axis[2],
        ] {
            self.w.f64(v);
        }
        self.w.end_row()
    }

    fn finish(&mut self) -> Result<()> {
        while !self.around.is_empty() {
            self.decide_front()?;
        }
        self.flush_held()?;
        if self.args.events
            && let Some(e) = self.segmenter.finish()
        {
            self.write_event(&e)?;
        }
        self.w.flush()
    }
}

/// The ROC table: for γ over the range of the statistic, the share of truly still
/// samples called still and of truly moving samples called still (false rests).
fn tune(
    args: &Args,
    settings: &Settings,
    head: Vec<Sample>,
    r: &mut TableReader,
    read: &dyn Fn(&mut TableReader) -> Result<Option<Sample>>,
    truth_path: &Path,
    out: &mut dyn Write,
) -> Result<()> {
    let mut all = head;
    while let Some(s) = read(r)? {
        all.push(s);
    }
    let mut window = Window::new(
        settings.detector,
        settings.w,
        settings.sigma_a,
        settings.sigma_g,
        args.g,
        settings.up,
    );
    let half = (settings.w - 1) / 2;
    let mut stats = vec![f64::NAN; all.len()];
    let mut prev = None;
    for (k, s) in all.iter().enumerate() {
        let gyro = s.gyro - settings.bias;
        let dt = prev.map_or(0.0, |p| s.t - p);
        prev = Some(s.t);
        if let Some(v) = window.push(s.acc, gyro, dt) {
            stats[k - half.min(k)] = v;
            if settings.detector == Detector::Aided && v < settings.gamma {
                window.relevel(window.mean_acc());
            }
        }
    }
    // Edges take the nearest statistic.
    let first = stats.iter().position(|v| !v.is_nan()).unwrap_or(0);
    let last = stats.iter().rposition(|v| !v.is_nan()).unwrap_or(0);
    for k in 0..stats.len() {
        if stats[k].is_nan() {
            stats[k] = stats[if k < first { first } else { last }];
        }
    }
    // The same decision as the labelled output: the smallest T of the windows within W/2.
    let stats: Vec<f64> = (0..stats.len())
        .map(|k| {
            let (a, b) = (k.saturating_sub(half), (k + half + 1).min(stats.len()));
            stats[a..b].iter().copied().fold(f64::INFINITY, f64::min)
        })
        .collect();
    let truth_text = super::read_text(truth_path)?;
    let mut tr = TableReader::new(truth_text.as_bytes(), &ReadOptions::default())?;
    let ti = tr.require(&[schema::T, schema::STILL])?;
    let mut truth = Vec::new();
    while tr.read()? {
        truth.push((tr.f64(ti[0])?, tr.f64(ti[1])? >= 0.5));
    }
    if truth.len() != all.len() {
        return Err(Error::input(format!(
            "{}: {} rows, the input has {}: the truth must have one row per sample",
            truth_path.display(),
            truth.len(),
            all.len()
        )));
    }
    let mut w = TableWriter::new(out, None);
    w.header(&["threshold", "still_detected", "false_still", "agreement"])?;
    let (lo, hi) = stats.iter().fold((f64::INFINITY, 0.0f64), |(a, b), &v| {
        (a.min(v.max(1e-12)), b.max(v))
    });
    let steps = 40;
    for i in 0..=steps {
        let gamma = lo * (hi / lo).powf(i as f64 / steps as f64);
        let (mut ts, mut tm, mut ds, mut fm, mut agree) = (0usize, 0usize, 0usize, 0usize, 0usize);
        for (s, (_, still)) in stats.iter().zip(&truth) {
            let called = *s < gamma;
            if *still {
                ts += 1;
                ds += usize::from(called);
            } else {
                tm += 1;
                fm += usize::from(called);
            }
            agree += usize::from(called == *still);
        }
        w.f64(gamma);
        w.f64(ds as f64 / ts.max(1) as f64);
        w.f64(fm as f64 / tm.max(1) as f64);
        w.f64(agree as f64 / stats.len() as f64);
        w.end_row()?;
    }
    Ok(())
}
