//! Time series and histograms.

use plotters::prelude::*;

use super::decimate::min_max_envelope;
use super::*;
use crate::error::Result;

/// Time series of `columns` against `t`: one panel per unit, or one per column with
/// `stack`;
/// `shade` marks the spans where that 0/1 column is 1.
pub fn time_series(
    t: &Column,
    columns: &[Column],
    stack: bool,
    shade: Option<&Column>,
    marks: &[Mark],
    fig: &Figure,
) -> Result<String> {
    let groups: Vec<Vec<&Column>> = if stack {
        columns.iter().map(|c| vec![c]).collect()
    } else {
        // Never two units on one axis: one panel per unit, in the columns' order.
        group_by(columns, |c| crate::schema::unit_of(&c.name))
    };
    marked_panels(t, &groups, shade, marks, fig)
}

/// An event drawn over time series: a span shaded in its kind's colour, or a vertical
/// line where it has no length (a tap).
#[derive(Debug, Clone, PartialEq)]
pub struct Mark {
    /// Kind, the legend label.
    pub kind: String,
    /// Start, s.
    pub start: f64,
    /// End, s.
    pub end: f64,
}

/// The colour of a kind of event.
fn mark_colour(kind: &str) -> RGBColor {
    match kind {
        "rotation" => color(0),
        "tap" => color(1),
        "translation" => color(2),
        "vibration" => color(3),
        "free_fall" => color(4),
        "combined" => color(5),
        _ => REFERENCE,
    }
}

/// Columns against `t` in panels, one per group (one axis each), the last with the
/// time axis, optionally shaded where `shade` is 1.
pub fn panels(
    t: &Column,
    groups: &[Vec<&Column>],
    shade: Option<&Column>,
    fig: &Figure,
) -> Result<String> {
    marked_panels(t, groups, shade, &[], fig)
}

/// [`panels`] with events drawn under the series (spans translucent, taps as lines),
/// each kind once in the legend.
pub fn marked_panels(
    t: &Column,
    groups: &[Vec<&Column>],
    shade: Option<&Column>,
    marks: &[Mark],
    fig: &Figure,
) -> Result<String> {
    let all: Vec<&Column> = groups.iter().flatten().copied().collect();
    let colour_of = |c: &&Column| color(all.iter().position(|x| x.name == c.name).unwrap_or(0));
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
            let x_label = if last { X_LABEL_AREA } else { 24 };
            let envelopes: Vec<Vec<(f64, f64)>> = group
                .iter()
                .map(|c| min_max_envelope(&t.values, &c.values, bins))
                .collect();
            // The legend's entries: each kind of event once, then the columns.
            let mut entries: Vec<legend::Entry> = Vec::new();
            for m in marks {
                if !entries.iter().any(|e| e.0 == m.kind) {
                    entries.push((m.kind.clone(), mark_colour(&m.kind), 6, false));
                }
            }
            entries.extend(
                group
                    .iter()
                    .map(|c| (c.name.clone(), colour_of(c), 2, false)),
            );
            let with_legend = group.len() > 1 || shade.is_some() || !marks.is_empty();
            let (w, h) = legend::plot_size(panel, MARGIN, x_label, Y_LABEL_AREA);
            let placed = if with_legend {
                let mut drawn = legend::Drawn::default();
                envelopes.iter().for_each(|e| drawn.line(e));
                let frame = legend::Frame {
                    x: tr,
                    y: yr,
                    log_x: false,
                    log_y: false,
                    w,
                    h,
                };
                Some(legend::place(
                    frame,
                    &drawn,
                    legend::box_size(entries.iter().map(|e| e.0.as_str()), 13),
                ))
            } else {
                None
            };
            let yr = placed.map_or(yr, |p| p.y);
            let mut chart = ChartBuilder::on(panel)
                .margin(MARGIN)
                .x_label_area_size(x_label)
                .y_label_area_size(Y_LABEL_AREA)
                .margin_right(MARGIN + placed.map_or(0, |p| p.right))
                .build_cartesian_2d(tr.0..tr.1, yr.0..yr.1)
                .map_err(draw_err)?;
            let names: Vec<&str> = group.iter().map(|c| c.name.as_str()).collect();
            let x_fmt = |v: &f64| tick_on(*v, tr.1 - tr.0);
            let y_fmt = |v: &f64| tick_on(*v, yr.1 - yr.0);
            let mut mesh = chart.configure_mesh();
            mesh.y_desc(joint_label(&names))
                .x_labels(8)
                // A label every 30 px at most: short panels would overprint them.
                .y_labels((h / 30).clamp(2, 6) as usize)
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
            let mut kinds: Vec<&str> = Vec::new();
            for m in marks {
                let colour = mark_colour(&m.kind);
                let first = !kinds.contains(&m.kind.as_str());
                let drawn = if m.end > m.start {
                    chart
                        .draw_series([Rectangle::new(
                            [(m.start, yr.0), (m.end, yr.1)],
                            colour.mix(0.18).filled(),
                        )])
                        .map_err(draw_err)?
                } else {
                    chart
                        .draw_series([PathElement::new(
                            vec![(m.start, yr.0), (m.start, yr.1)],
                            colour.mix(0.6).stroke_width(1),
                        )])
                        .map_err(draw_err)?
                };
                if first {
                    kinds.push(&m.kind);
                    drawn.label(m.kind.clone()).legend(move |(x, y)| {
                        Rectangle::new([(x, y - 4), (x + 20, y + 4)], colour.mix(0.5).filled())
                    });
                }
            }
            for (c, envelope) in group.iter().zip(envelopes) {
                let col = colour_of(c);
                chart
                    .draw_series(LineSeries::new(envelope, col.stroke_width(1)))
                    .map_err(draw_err)?
                    .label(c.name.clone())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(2))
                    });
            }
            match placed {
                Some(p) if p.right > 0 => legend::draw_beside(panel, &entries, 13, p.at)?,
                Some(p) => legend::draw(&mut chart, 13, p.at)?,
                None => {}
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
