//! SVG figures (plotters' SVG backend): trajectories, time series, histograms,
//! autocorrelation, PSD and Allan deviation. Functions take columns and return the SVG
//! text; large inputs are decimated to the drawing's resolution.

pub mod decimate;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::{Error, Result};
use decimate::{min_max_envelope, thin_path};

/// Size and title of a figure.
#[derive(Debug, Clone)]
pub struct Figure {
    /// Width, px.
    pub width: u32,
    /// Height, px.
    pub height: u32,
    /// Title drawn above the plot.
    pub title: String,
}

/// A named series of values.
#[derive(Debug, Clone)]
pub struct Column {
    /// Name (drives the label and unit).
    pub name: String,
    /// Values.
    pub values: Vec<f64>,
}

/// A path in a plane: label, coordinates, and whether it is the reference (truth).
#[derive(Debug, Clone)]
pub struct Path {
    /// Legend label.
    pub label: String,
    /// Horizontal coordinates.
    pub x: Vec<f64>,
    /// Vertical coordinates.
    pub y: Vec<f64>,
    /// Drawn in grey, dashed, under the others.
    pub reference: bool,
}

const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];
const REFERENCE: RGBColor = RGBColor(120, 120, 120);
const TITLE_HEIGHT: u32 = 36;
const MARGIN: u32 = 12;
const X_LABEL_AREA: u32 = 44;
const Y_LABEL_AREA: u32 = 72;

fn color(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

fn draw_err<E: std::fmt::Debug>(e: E) -> Error {
    Error::input(format!("drawing the figure failed: {e:?}"))
}

/// Draws the series labels of `chart`: a white box with a black border, text of
/// `size` px.
fn legend<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    size: u32,
) -> Result<()> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", size))
        .draw()
        .map_err(draw_err)
}

/// An axis label from a column name and its unit (`ax (m/s²)`).
pub fn label(name: &str) -> String {
    match crate::schema::unit_of(name) {
        Some(u) => format!("{name} ({u})"),
        None => name.to_string(),
    }
}

/// The shared label of several columns: `ax, ay, az (m/s²)` when they share a unit.
fn joint_label(names: &[&str]) -> String {
    let units: Vec<Option<&str>> = names.iter().map(|n| crate::schema::unit_of(n)).collect();
    match units.first() {
        Some(Some(u)) if units.iter().all(|v| *v == Some(*u)) => {
            format!("{} ({u})", names.join(", "))
        }
        _ => names.join(", "),
    }
}

/// Compact tick text: round decimals, exponents only for very large or small values.
pub fn tick(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if !(1e-3..1e5).contains(&a) {
        let s = format!("{v:.1e}");
        return s.replace(".0e", "e");
    }
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

/// [`tick`] on a linear axis of width `span`: values within 1e-9 of the span from
/// zero are zero (an axis through 0 otherwise shows "-5.6e-17").
fn tick_on(v: f64, span: f64) -> String {
    tick(if v.abs() < 1e-9 * span.abs() { 0.0 } else { v })
}

fn range(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    (lo <= hi).then_some((lo, hi))
}

fn padded((lo, hi): (f64, f64)) -> (f64, f64) {
    let span = hi - lo;
    let pad = if span > 0.0 {
        0.05 * span
    } else {
        0.05 * lo.abs().max(1e-9)
    };
    (lo - pad, hi + pad)
}

fn render(
    fig: &Figure,
    draw: impl FnOnce(&DrawingArea<SVGBackend, Shift>) -> Result<()>,
) -> Result<String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (fig.width, fig.height)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let (top, body) = root.split_vertically(TITLE_HEIGHT);
        if !fig.title.is_empty() {
            top.titled(&fig.title, ("sans-serif", 20))
                .map_err(draw_err)?;
        }
        draw(&body)?;
        root.present().map_err(draw_err)?;
    }
    Ok(svg)
}

/// Trajectories in one plane with equal scale on both axes, start (●) and end (■)
/// markers, references drawn dashed in grey under the others.
pub fn trajectory(paths: &[Path], axes: (&str, &str), fig: &Figure) -> Result<String> {
    let xr = range(paths.iter().flat_map(|p| p.x.iter().copied()))
        .ok_or_else(|| Error::input("no points to draw"))?;
    let yr = range(paths.iter().flat_map(|p| p.y.iter().copied()))
        .ok_or_else(|| Error::input("no points to draw"))?;
    let (xr, yr) = (padded(xr), padded(yr));
    // Equal scale: the pixel area is known exactly, so widen the tighter axis.
    let pw = f64::from(fig.width.saturating_sub(2 * MARGIN + Y_LABEL_AREA).max(10));
    let ph = f64::from(
        fig.height
            .saturating_sub(TITLE_HEIGHT + 2 * MARGIN + X_LABEL_AREA)
            .max(10),
    );
    let scale = ((xr.1 - xr.0) / pw).max((yr.1 - yr.0) / ph);
    let (cx, cy) = (0.5 * (xr.0 + xr.1), 0.5 * (yr.0 + yr.1));
    let xr = (cx - 0.5 * scale * pw, cx + 0.5 * scale * pw);
    let yr = (cy - 0.5 * scale * ph, cy + 0.5 * scale * ph);
    let min_step = 0.5 * scale;
    render(fig, |area| {
        let mut chart = ChartBuilder::on(area)
            .margin(MARGIN)
            .x_label_area_size(X_LABEL_AREA)
            .y_label_area_size(Y_LABEL_AREA)
            .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
            .map_err(draw_err)?;
        chart
            .configure_mesh()
            .x_desc(label(axes.0))
            .y_desc(label(axes.1))
            .x_label_formatter(&|v| tick_on(*v, xr.1 - xr.0))
            .y_label_formatter(&|v| tick_on(*v, yr.1 - yr.0))
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(draw_err)?;
        let mut order: Vec<&Path> = paths.iter().collect();
        order.sort_by_key(|p| !p.reference);
        let mut k = 0;
        for p in order {
            let pts = thin_path(&p.x, &p.y, min_step);
            let c = if p.reference {
                REFERENCE
            } else {
                k += 1;
                color(k - 1)
            };
            let style = c.stroke_width(if p.reference { 1 } else { 2 });
            if p.reference {
                chart
                    .draw_series(DashedLineSeries::new(pts.clone(), 6, 4, style))
                    .map_err(draw_err)?
                    .label(p.label.clone())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c));
            } else {
                chart
                    .draw_series(LineSeries::new(pts.clone(), style))
                    .map_err(draw_err)?
                    .label(p.label.clone())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                    });
            }
            if let (Some(first), Some(last)) = (pts.first(), pts.last()) {
                chart
                    .draw_series([Circle::new(*first, 5, c.filled())])
                    .map_err(draw_err)?;
                let (x, y) = *last;
                let d = 4.0 * scale;
                chart
                    .draw_series([Rectangle::new([(x - d, y - d), (x + d, y + d)], c.filled())])
                    .map_err(draw_err)?;
            }
        }
        legend(&mut chart, 14)?;
        Ok(())
    })
}

/// Spans of x where `flag` is 1, as (start, end) pairs.
fn spans(x: &[f64], flag: &[f64]) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, (&t, &f)) in x.iter().zip(flag).enumerate() {
        match (start, f >= 0.5) {
            (None, true) => start = Some(t),
            (Some(s), false) => {
                out.push((s, x[i.saturating_sub(1)]));
                start = None;
            }
            _ => {}
        }
    }
    if let (Some(s), Some(&e)) = (start, x.last()) {
        out.push((s, e));
    }
    out
}

/// Time series of `columns` against `t`: one panel, or one per column with `stack`;
/// `shade` marks the spans where that 0/1 column is 1.
pub fn time_series(
    t: &Column,
    columns: &[Column],
    stack: bool,
    shade: Option<&Column>,
    fig: &Figure,
) -> Result<String> {
    let groups: Vec<Vec<&Column>> = if stack {
        columns.iter().map(|c| vec![c]).collect()
    } else {
        vec![columns.iter().collect()]
    };
    let tr = range(t.values.iter().copied()).ok_or_else(|| Error::input("no rows to draw"))?;
    let bins = fig.width.saturating_sub(2 * MARGIN + Y_LABEL_AREA).max(50) as usize;
    let shaded = shade
        .map(|s| spans(&t.values, &s.values))
        .unwrap_or_default();
    render(fig, |area| {
        let panels = area.split_evenly((groups.len(), 1));
        for (gi, (group, panel)) in groups.iter().zip(&panels).enumerate() {
            let yr =
                range(group.iter().flat_map(|c| c.values.iter().copied())).unwrap_or((0.0, 1.0));
            let yr = padded(yr);
            let last = gi + 1 == groups.len();
            let mut chart = ChartBuilder::on(panel)
                .margin(MARGIN)
                .x_label_area_size(if last { X_LABEL_AREA } else { 24 })
                .y_label_area_size(Y_LABEL_AREA)
                .build_cartesian_2d(tr.0..tr.1, yr.0..yr.1)
                .map_err(draw_err)?;
            let names: Vec<&str> = group.iter().map(|c| c.name.as_str()).collect();
            let x_fmt = |v: &f64| tick_on(*v, tr.1 - tr.0);
            let y_fmt = |v: &f64| tick_on(*v, yr.1 - yr.0);
            let mut mesh = chart.configure_mesh();
            mesh.y_desc(joint_label(&names))
                .x_labels(8)
                .y_labels(6)
                .x_label_formatter(&x_fmt)
                .y_label_formatter(&y_fmt)
                .label_style(("sans-serif", 13));
            if last {
                mesh.x_desc(label(&t.name));
            }
            mesh.draw().map_err(draw_err)?;
            chart
                .draw_series(shaded.iter().map(|&(a, b)| {
                    Rectangle::new(
                        [(a, yr.0), (b, yr.1)],
                        RGBColor(200, 200, 200).mix(0.5).filled(),
                    )
                }))
                .map_err(draw_err)?;
            for c in group {
                let k = columns.iter().position(|x| x.name == c.name).unwrap_or(0);
                let col = color(k);
                chart
                    .draw_series(LineSeries::new(
                        min_max_envelope(&t.values, &c.values, bins),
                        col.stroke_width(1),
                    ))
                    .map_err(draw_err)?
                    .label(c.name.clone())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(2))
                    });
            }
            if group.len() > 1 || shade.is_some() {
                legend(&mut chart, 13)?;
            }
        }
        Ok(())
    })
}

/// Histograms (bars) with the fitted normal's expected counts (line), one panel per
/// column: `x` bin centres, `count` and `gauss` as `imu-noise hist` writes them.
pub fn histogram(panels: &[(String, Column, Column, Column)], fig: &Figure) -> Result<String> {
    render(fig, |area| {
        let cols = (panels.len() as f64).sqrt().ceil().max(1.0) as usize;
        let rows = panels.len().div_ceil(cols).max(1);
        let areas = area.split_evenly((rows, cols));
        for (k, ((name, x, count, gauss), a)) in panels.iter().zip(&areas).enumerate() {
            let width = if x.values.len() > 1 {
                x.values[1] - x.values[0]
            } else {
                1.0
            };
            let xr = range(x.values.iter().copied()).unwrap_or((0.0, 1.0));
            let xr = (xr.0 - width, xr.1 + width);
            let ymax = range(count.values.iter().chain(&gauss.values).copied())
                .map_or(1.0, |r| r.1)
                * 1.08;
            let mut chart = ChartBuilder::on(a)
                .margin(MARGIN)
                .x_label_area_size(X_LABEL_AREA)
                .y_label_area_size(Y_LABEL_AREA)
                .build_cartesian_2d(xr.0..xr.1, 0.0..ymax.max(1.0))
                .map_err(draw_err)?;
            chart
                .configure_mesh()
                .x_desc(label(name))
                .y_desc("count")
                .x_labels(if panels.len() > 2 { 4 } else { 8 })
                .x_label_formatter(&|v| tick_on(*v, xr.1 - xr.0))
                .y_label_formatter(&|v| tick(*v))
                .label_style(("sans-serif", 13))
                .draw()
                .map_err(draw_err)?;
            let c = color(k);
            chart
                .draw_series(x.values.iter().zip(&count.values).map(|(&cx, &n)| {
                    Rectangle::new(
                        [(cx - 0.5 * width, 0.0), (cx + 0.5 * width, n)],
                        c.mix(0.45).filled(),
                    )
                }))
                .map_err(draw_err)?;
            chart
                .draw_series(LineSeries::new(
                    x.values.iter().copied().zip(gauss.values.iter().copied()),
                    BLACK.stroke_width(2),
                ))
                .map_err(draw_err)?;
        }
        Ok(())
    })
}

/// Lines of several columns against `x`, optionally on log–log axes, with optional
/// bands (lo, hi per column), dashed fit lines, and horizontal ±band lines.
pub struct Lines<'a> {
    /// The shared x column.
    pub x: &'a Column,
    /// The y columns.
    pub y: Vec<&'a Column>,
    /// Per y column, a (lo, hi) band.
    pub bands: Vec<Option<(&'a Column, &'a Column)>>,
    /// Per y column, a fitted curve drawn dashed.
    pub fits: Vec<Option<&'a Column>>,
    /// A ±value drawn dashed (the autocorrelation's 1.96/√N).
    pub plus_minus: Option<f64>,
    /// Log scale on both axes.
    pub log: bool,
    /// Vertical axis label.
    pub y_label: String,
}

/// Draws [`Lines`].
pub fn lines(spec: &Lines, fig: &Figure) -> Result<String> {
    let keep = |v: f64| v.is_finite() && (!spec.log || v > 0.0);
    let xr = range(spec.x.values.iter().copied().filter(|v| keep(*v)))
        .ok_or_else(|| Error::input("no rows to draw"))?;
    let all_y = spec
        .y
        .iter()
        .flat_map(|c| c.values.iter())
        .chain(
            spec.bands
                .iter()
                .flatten()
                .flat_map(|(a, b)| a.values.iter().chain(&b.values)),
        )
        .copied()
        .filter(|v| keep(*v));
    let mut yr = range(all_y).ok_or_else(|| Error::input("no values to draw"))?;
    if let Some(b) = spec.plus_minus {
        yr = (yr.0.min(-b), yr.1.max(b));
    }
    let pairs = |y: &Column| -> Vec<(f64, f64)> {
        spec.x
            .values
            .iter()
            .zip(&y.values)
            .filter(|(a, b)| keep(**a) && keep(**b))
            .map(|(a, b)| (*a, *b))
            .collect()
    };
    render(fig, |area| {
        macro_rules! body {
            ($chart:expr) => {{
                let mut chart = $chart;
                chart
                    .configure_mesh()
                    .x_desc(label(&spec.x.name))
                    .y_desc(spec.y_label.clone())
                    .x_label_formatter(&|v| tick(*v))
                    .y_label_formatter(&|v| tick(*v))
                    .label_style(("sans-serif", 14))
                    .draw()
                    .map_err(draw_err)?;
                for (k, y) in spec.y.iter().enumerate() {
                    let c = color(k);
                    if let Some(Some((lo, hi))) = spec.bands.get(k) {
                        let mut poly = pairs(lo);
                        let mut upper = pairs(hi);
                        upper.reverse();
                        poly.extend(upper);
                        chart
                            .draw_series([Polygon::new(poly, c.mix(0.2).filled())])
                            .map_err(draw_err)?;
                    }
                    chart
                        .draw_series(LineSeries::new(pairs(y), c.stroke_width(2)))
                        .map_err(draw_err)?
                        .label(y.name.clone())
                        .legend(move |(x, yy)| {
                            PathElement::new(vec![(x, yy), (x + 20, yy)], c.stroke_width(2))
                        });
                    if let Some(Some(f)) = spec.fits.get(k) {
                        chart
                            .draw_series(DashedLineSeries::new(pairs(f), 6, 4, c.stroke_width(1)))
                            .map_err(draw_err)?;
                    }
                }
                if let Some(b) = spec.plus_minus {
                    for v in [b, -b] {
                        chart
                            .draw_series(DashedLineSeries::new(
                                [(xr.0, v), (xr.1, v)],
                                6,
                                4,
                                REFERENCE.stroke_width(1),
                            ))
                            .map_err(draw_err)?;
                    }
                }
                legend(&mut chart, 13)?;
            }};
        }
        let mut builder = ChartBuilder::on(area);
        builder
            .margin(MARGIN)
            .x_label_area_size(X_LABEL_AREA)
            .y_label_area_size(Y_LABEL_AREA);
        if spec.log {
            let (x0, x1) = (xr.0 / 1.2, xr.1 * 1.2);
            let (y0, y1) = (yr.0 / 1.5, yr.1 * 1.5);
            body!(
                builder
                    .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
                    .map_err(draw_err)?
            );
        } else {
            let yr = padded(yr);
            body!(
                builder
                    .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
                    .map_err(draw_err)?
            );
        }
        Ok(())
    })
}
