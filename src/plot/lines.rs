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
    let units: Vec<&str> = ys
        .iter()
        .filter_map(|c| crate::schema::unit_of(&base(c)))
        .collect();
    let unit = units
        .first()
        .copied()
        .filter(|u| units.iter().all(|v| v == u));
    let y_label = match (kind, unit) {
        (NoiseFigure::Acf, _) => "autocorrelation".to_string(),
        (NoiseFigure::Psd, Some(u)) => format!("PSD (({u})²/Hz)"),
        (NoiseFigure::Psd, None) => "PSD (units²/Hz)".to_string(),
        (_, Some(u)) => format!("Allan deviation ({u})"),
        (_, None) => "Allan deviation".to_string(),
    };
    let spec = Lines {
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
    };
    lines(&spec, fig)
}
