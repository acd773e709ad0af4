//! `imu-svg`: figures of imukit's tables as SVG.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use clap::Parser;

use super::Tool;
use crate::error::{Error, Result};
use crate::plot::select::{Kind, Selection, columns_for};
use crate::plot::{self, Column, Figure, Lines, NoiseFigure};
use crate::table::columns::load_selected;

const NAME: &str = "imu-svg";

const EXAMPLES: &str = "\
Examples:
  # A trajectory against the truth (thesis figures 3.10–3.25):
  imu-svg --plot xy --overlay truth.csv --label estimate traj.csv > square.svg

  # Signals, one panel each, with the detected rests shaded:
  imu-detect run.csv | imu-svg --plot time --columns ax,ay,az --stack --shade still > signals.svg

  # The noise figures (thesis 3.6, 3.7) and the Allan deviation:
  imu-noise hist static.csv | imu-svg --plot hist > hist.svg
  imu-noise acf static.csv | imu-svg --plot acf > acf.svg
  imu-noise allan --fit static.csv | imu-svg --plot allan > allan.svg

  # Roll, pitch and yaw of an attitude estimate over the truth's:
  imu-attitude run.csv | imu-svg --plot attitude --overlay truth.csv > attitude.svg";

/// Draw any imukit CSV as a clean SVG on stdout.
///
/// Axis labels carry the units of the columns (DESIGN.md's table); trajectories keep
/// equal scale on both axes and mark the start (●) and end (■). Large inputs are
/// decimated to the drawing's resolution — min/max per pixel column for time series,
/// distance-based thinning for paths — so the SVG stays small whatever the input size.
/// Drawn with the plotters crate's SVG backend.
#[derive(Debug, Clone, Parser)]
#[command(name = NAME, version, after_help = EXAMPLES)]
pub struct Args {
    /// What to draw.
    #[arg(long, value_enum)]
    pub plot: Kind,
    /// Input files (default: standard input); several trajectories are overlaid.
    #[arg(value_name = "FILE")]
    pub files: Vec<PathBuf>,
    /// Columns to draw (time: default the ax … gz present; hist/acf/psd/allan: default all).
    #[arg(long, value_delimiter = ',', value_name = "COLS")]
    pub columns: Option<Vec<String>>,
    /// One panel per column (time).
    #[arg(long)]
    pub stack: bool,
    /// Shade the rows where this 0/1 column is 1 (time), e.g. `still`.
    #[arg(long, value_name = "COL")]
    pub shade: Option<String>,
    /// Draw these events over the signals (time): imu-detect --events output or any
    /// `kind,start,end` list; spans shaded by kind, taps as lines (still and moving
    /// segments are left to --shade).
    #[arg(long, value_name = "FILE")]
    pub events: Option<PathBuf>,
    /// Legend label of each input, in order (default: the file name).
    #[arg(long)]
    pub label: Vec<String>,
    /// A reference drawn with the others (e.g. imu-sim --truth): a trajectory (xy, xz,
    /// yz) or an attitude with t,qw..qz (attitude).
    #[arg(long, value_name = "FILE")]
    pub overlay: Option<PathBuf>,
    /// Label of the vertical axis (loglog).
    #[arg(long, value_name = "TEXT")]
    pub ylabel: Option<String>,
    /// Title.
    #[arg(long)]
    pub title: Option<String>,
    /// Width, px.
    #[arg(long, default_value_t = 800, value_parser = clap::value_parser!(u32).range(100..=20000))]
    pub width: u32,
    /// Height, px.
    #[arg(long, default_value_t = 600, value_parser = clap::value_parser!(u32).range(100..=20000))]
    pub height: u32,
    /// Write to this file instead of standard output.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

impl Tool for Args {
    const NAME: &'static str = NAME;

    fn input_path(&self) -> Option<&Path> {
        None
    }

    fn output_path(&self) -> Option<&Path> {
        self.output.as_deref()
    }

    fn other_inputs(&self) -> Vec<&Path> {
        let side = [self.overlay.as_deref(), self.events.as_deref()];
        self.files
            .iter()
            .map(PathBuf::as_path)
            .chain(side.into_iter().flatten())
            .collect()
    }

    fn run(&self, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
        run(self, input, output)
    }
}

/// Loaded columns by name.
struct Table {
    columns: Vec<Column>,
}

impl Table {
    fn get(&self, name: &str) -> Option<&Column> {
        self.columns.iter().find(|c| c.name == name)
    }
}

/// The largest magnitude drawn: twice it still fits in an f64.
const MAX_PLOTTED: f64 = 1e300;

fn read_table(args: &Args, kind: Kind, input: impl Read) -> Result<Table> {
    let wanted = Selection {
        columns: args.columns.as_deref(),
        shade: args.shade.as_deref(),
    };
    let (names, data, _) = load_selected(input, |h| columns_for(kind, h, &wanted))?;
    if data.first().is_none_or(Vec::is_empty) {
        return Err(Error::input("no data rows after the header"));
    }
    // A span between such values overflows f64 and no axis can be drawn.
    for (name, col) in names.iter().zip(&data) {
        if let Some((i, v)) = col.iter().enumerate().find(|(_, v)| v.abs() > MAX_PLOTTED) {
            return Err(Error::input(format!(
                "data row {}, column {name}: {v:e} is beyond what a plot can span (|v| ≤ {MAX_PLOTTED:e})",
                i + 1
            )));
        }
    }
    Ok(Table {
        columns: names
            .into_iter()
            .zip(data)
            .map(|(name, values)| Column { name, values })
            .collect(),
    })
}

/// Runs `imu-svg`.
pub fn run(args: &Args, input: &mut dyn Read, output: &mut dyn Write) -> Result<()> {
    if args.width < 100 || args.height < 100 {
        return Err(Error::usage("--width and --height must be at least 100 px"));
    }
    let kind = args.plot;
    let mut tables = Vec::new();
    let mut labels = Vec::new();
    if args.files.is_empty() {
        tables.push(read_table(args, kind, input)?);
        labels.push(
            args.label
                .first()
                .cloned()
                .unwrap_or_else(|| "input".into()),
        );
    } else {
        if !matches!(kind, Kind::Xy | Kind::Xz | Kind::Yz) && args.files.len() > 1 {
            return Err(Error::usage(
                "several inputs are overlaid for trajectories only (xy, xz, yz)",
            ));
        }
        for (i, f) in args.files.iter().enumerate() {
            tables.push(read_table(args, kind, super::open(f)?)?);
            let stem = f
                .file_stem()
                .map_or("input".into(), |s| s.to_string_lossy().into_owned());
            labels.push(args.label.get(i).cloned().unwrap_or(stem));
        }
    }
    let title = args.title.clone().unwrap_or_default();
    let fig = Figure {
        width: args.width,
        height: args.height,
        title,
    };
    let svg = match kind {
        Kind::Xy | Kind::Xz | Kind::Yz => {
            let (a, b) = match kind {
                Kind::Xy => ("px", "py"),
                Kind::Xz => ("px", "pz"),
                _ => ("py", "pz"),
            };
            let mut paths = Vec::new();
            if let Some(o) = &args.overlay {
                let t = read_table(args, kind, super::open(o)?)?;
                paths.push(path_of(&t, a, b, "reference".into(), true));
            }
            for (t, l) in tables.iter().zip(labels) {
                paths.push(path_of(t, a, b, l, false));
            }
            plot::trajectory(&paths, (a, b), &fig)?
        }
        Kind::Time => {
            let t = &tables[0];
            let time = t.get("t").expect("selected");
            let shade = args.shade.as_deref().and_then(|s| t.get(s));
            let cols: Vec<Column> = t
                .columns
                .iter()
                .filter(|c| c.name != "t" && Some(c.name.as_str()) != args.shade.as_deref())
                .cloned()
                .collect();
            let marks = match &args.events {
                Some(p) => crate::eval::events::load(super::open(p)?, &p.display().to_string())?
                    .into_iter()
                    .filter(|e| e.kind != "still" && e.kind != "moving")
                    .map(|e| plot::Mark {
                        kind: e.kind,
                        start: e.start,
                        end: e.end,
                    })
                    .collect(),
                None => Vec::new(),
            };
            plot::time_series(time, &cols, args.stack, shade, &marks, &fig)?
        }
        Kind::Attitude => {
            let reference = match &args.overlay {
                Some(o) => Some(read_table(args, kind, super::open(o)?)?),
                None => None,
            };
            attitude_figure(&tables[0], reference.as_ref(), &fig)?
        }
        Kind::Hist => {
            let t = &tables[0];
            let panels: Vec<(String, Column, Column, Column)> = t
                .columns
                .chunks(3)
                .map(|c| {
                    (
                        c[0].name.trim_start_matches("x_").to_string(),
                        c[0].clone(),
                        c[1].clone(),
                        c[2].clone(),
                    )
                })
                .collect();
            plot::histogram(&panels, &fig)?
        }
        Kind::Acf => plot::noise_lines(NoiseFigure::Acf, &tables[0].columns, &fig)?,
        Kind::Psd => plot::noise_lines(NoiseFigure::Psd, &tables[0].columns, &fig)?,
        Kind::Allan => plot::noise_lines(NoiseFigure::Allan, &tables[0].columns, &fig)?,
        Kind::Loglog => {
            let t = &tables[0];
            let ys: Vec<&Column> = t.columns.iter().skip(1).collect();
            let spec = Lines {
                x: &t.columns[0],
                bands: vec![None; ys.len()],
                fits: vec![None; ys.len()],
                y: ys,
                plus_minus: None,
                log: true,
                y_label: args.ylabel.clone().unwrap_or_else(|| "value".into()),
            };
            plot::lines(&spec, &fig)?
        }
    };
    output
        .write_all(svg.as_bytes())
        .map_err(|e| Error::io("writing output", e))
}

fn path_of(t: &Table, a: &str, b: &str, label: String, reference: bool) -> plot::Path {
    plot::Path {
        label,
        x: t.get(a).map(|c| c.values.clone()).unwrap_or_default(),
        y: t.get(b).map(|c| c.values.clone()).unwrap_or_default(),
        reference,
    }
}

/// Roll, pitch and yaw of `t`'s quaternions, one panel each, with `reference`'s
/// (resampled onto `t`'s times) in the same panels.
fn attitude_figure(t: &Table, reference: Option<&Table>, fig: &Figure) -> Result<String> {
    fn quat(t: &Table) -> [&Column; 4] {
        crate::schema::QUAT.map(|c| t.get(c).expect("selected"))
    }
    let time = t.get("t").expect("selected");
    let est = plot::attitude::euler_columns(quat(t), "");
    let truth = reference.map(|r| {
        let rt = &r.get("t").expect("selected").values;
        plot::attitude::euler_columns(quat(r), ".truth").map(|c| Column {
            values: plot::attitude::resample(rt, &c.values, &time.values),
            name: c.name,
        })
    });
    let groups: Vec<Vec<&Column>> = (0..3)
        .map(|k| {
            let mut g = vec![&est[k]];
            g.extend(truth.as_ref().map(|c| &c[k]));
            g
        })
        .collect();
    plot::panels(time, &groups, None, fig)
}
