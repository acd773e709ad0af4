//! Line figures: autocorrelation, PSD, Allan deviation and any log–log table.

use plotters::prelude::*;

use super::*;
use crate::error::Result;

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

/// The legend label of the autocorrelation's ±band.
const PLUS_MINUS: &str = "±1.96/√N";

/// Draws [`Lines`].
pub fn lines(spec: &Lines, fig: &Figure) -> Result<String> {
    stacked_lines(std::slice::from_ref(spec), fig)
}

/// Draws several [`Lines`] in panels one above the other (one unit per panel), the
/// shared x axis labelled on the last.
pub fn stacked_lines(specs: &[Lines], fig: &Figure) -> Result<String> {
    if specs.is_empty() {
        return Err(Error::input("no columns to draw"));
    }
    render(fig, |area| {
        let panels = area.split_evenly((specs.len(), 1));
        for (k, (spec, panel)) in specs.iter().zip(&panels).enumerate() {
            lines_panel(spec, panel, k + 1 == specs.len())?;
        }
        Ok(())
    })
}

fn lines_panel(
    spec: &Lines,
    area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    last: bool,
) -> Result<()> {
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
    let (xr, yr) = if spec.log {
        ((xr.0 / 1.2, xr.1 * 1.2), (yr.0 / 1.5, yr.1 * 1.5))
    } else {
        (xr, padded(yr))
    };
    // Everything the panel draws, for the legend's place, and the legend's entries.
    let mut drawn = legend::Drawn::default();
    let mut entries: Vec<legend::Entry> = Vec::new();
    for (k, y) in spec.y.iter().enumerate() {
        drawn.line(&pairs(y));
        entries.push((y.name.clone(), color(k), 2, false));
        if let Some(Some((lo, hi))) = spec.bands.get(k) {
            drawn.band(&pairs(lo), &pairs(hi));
        }
        if let Some(Some(f)) = spec.fits.get(k) {
            drawn.line(&pairs(f));
            entries.push((f.name.clone(), color(k), 1, true));
        }
    }
    if let Some(b) = spec.plus_minus {
        for v in [b, -b] {
            drawn.line(&[(xr.0, v), (xr.1, v)]);
        }
        entries.push((PLUS_MINUS.into(), REFERENCE, 1, true));
    }
    let x_label = if last { X_LABEL_AREA } else { 24 };
    let (w, h) = legend::plot_size(area, MARGIN, x_label, Y_LABEL_AREA);
    let frame = legend::Frame {
        x: xr,
        y: yr,
        log_x: spec.log,
        log_y: spec.log,
        w,
        h,
    };
    let placed = legend::place(
        frame,
        &drawn,
        legend::box_size(entries.iter().map(|e| e.0.as_str()), 13),
    );
    let yr = placed.y;
    macro_rules! body {
        ($chart:expr) => {{
            let mut chart = $chart;
            let mut mesh = chart.configure_mesh();
            mesh.y_desc(spec.y_label.clone())
                .x_label_formatter(&|v| tick(*v))
                .y_label_formatter(&|v| tick(*v))
                .label_style(("sans-serif", 14));
            if last {
                mesh.x_desc(label(&spec.x.name));
            }
            mesh.draw().map_err(draw_err)?;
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
                        .map_err(draw_err)?
                        .label(f.name.clone())
                        .legend(move |p| legend::dashed_sample(p, c.stroke_width(1)));
                }
            }
            if let Some(b) = spec.plus_minus {
                for (i, v) in [b, -b].into_iter().enumerate() {
                    let drawn = chart
                        .draw_series(DashedLineSeries::new(
                            [(xr.0, v), (xr.1, v)],
                            6,
                            4,
                            REFERENCE.stroke_width(1),
                        ))
                        .map_err(draw_err)?;
                    if i == 0 {
                        drawn
                            .label(PLUS_MINUS)
                            .legend(|p| legend::dashed_sample(p, REFERENCE.stroke_width(1)));
                    }
                }
            }
            if placed.right == 0 {
                legend::draw(&mut chart, 13, placed.at)?;
            }
        }};
    }
    let mut builder = ChartBuilder::on(area);
    builder
        .margin(MARGIN)
        .x_label_area_size(x_label)
        .y_label_area_size(Y_LABEL_AREA)
        .margin_right(MARGIN + placed.right);
    if spec.log {
        body!(
            builder
                .build_cartesian_2d((xr.0..xr.1).log_scale(), (yr.0..yr.1).log_scale())
                .map_err(draw_err)?
        );
    } else {
        body!(
            builder
                .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
                .map_err(draw_err)?
        );
    }
    if placed.right > 0 {
        legend::draw_beside(area, &entries, 13, placed.at)?;
    }
    Ok(())
}

/// The figures of `imu-noise`'s tables.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NoiseFigure {
    /// `lag, acf_<col>…, band`: linear, with the ±band.
    Acf,
    /// `f, psd_<col>…`: log–log.
    Psd,
    /// `tau, adev_<col>[_lo, _hi]…, fit_<col>…`: log–log, with bounds and fitted curves.
    Allan,
}

/// The figure of a noise table: `columns[0]` is the x column; the y axis is labelled
/// with the columns' shared unit.
pub fn noise_lines(kind: NoiseFigure, columns: &[Column], fig: &Figure) -> Result<String> {
    let (prefix, log) = match kind {
        NoiseFigure::Acf => ("acf_", false),
        NoiseFigure::Psd => ("psd_", true),
        NoiseFigure::Allan => ("adev_", true),
    };
    let get = |name: &str| columns.iter().find(|c| c.name == name);
    let ys: Vec<&Column> = columns
        .iter()
        .filter(|c| {
            c.name.starts_with(prefix) && !c.name.ends_with("_lo") && !c.name.ends_with("_hi")
        })
        .collect();
    let base = |c: &Column| c.name.trim_start_matches(prefix).to_string();
    // The autocorrelation has no unit: one panel.
    let unit_of = |c: &Column| match kind {
        NoiseFigure::Acf => None,
        _ => crate::schema::unit_of(&base(c)),
    };
    // One panel per unit, in the columns' order (accelerometer, then gyroscope).
    let groups = group_by(ys, |c| unit_of(c));
    let specs: Vec<Lines> = groups
        .into_iter()
        .map(|ys| {
            let y_label = match (kind, unit_of(ys[0])) {
                (NoiseFigure::Acf, _) => "autocorrelation".to_string(),
                (NoiseFigure::Psd, Some(u)) => format!("PSD (({u})²/Hz)"),
                (NoiseFigure::Psd, None) => "PSD (units²/Hz)".to_string(),
                (_, Some(u)) => format!("Allan deviation ({u})"),
                (_, None) => "Allan deviation".to_string(),
            };
            Lines {
                x: &columns[0],
                bands: ys
                    .iter()
                    .map(|c| get(&format!("{}_lo", c.name)).zip(get(&format!("{}_hi", c.name))))
                    .collect(),
                fits: ys
                    .iter()
                    .map(|c| get(&format!("fit_{}", base(c))))
                    .collect(),
                y: ys,
                plus_minus: get("band").and_then(|b| b.values.first().copied()),
                log,
                y_label,
            }
        })
        .collect();
    stacked_lines(&specs, fig)
}
