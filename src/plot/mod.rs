//! SVG figures (plotters' SVG backend): trajectories, time series, histograms,
//! autocorrelation, PSD and Allan deviation. Functions take columns and return the SVG
//! text; large inputs are decimated to the drawing's resolution.

pub mod attitude;
pub mod decimate;
mod legend;
mod lines;
pub mod select;
mod series;
mod trajectory;

pub use lines::{Lines, NoiseFigure, lines, noise_lines, stacked_lines};
pub use series::{Mark, histogram, marked_panels, panels, time_series};
pub use trajectory::trajectory;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::{Error, Result};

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

pub(crate) const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];
pub(crate) const REFERENCE: RGBColor = RGBColor(120, 120, 120);
pub(crate) const TITLE_HEIGHT: u32 = 36;
pub(crate) const MARGIN: u32 = 12;
pub(crate) const X_LABEL_AREA: u32 = 44;
pub(crate) const Y_LABEL_AREA: u32 = 72;

pub(crate) fn color(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

pub(crate) fn draw_err<E: std::fmt::Debug>(e: E) -> Error {
    Error::input(format!("drawing the figure failed: {e:?}"))
}

/// `items` grouped by `key` in order of first appearance (one panel per unit).
pub(crate) fn group_by<T, K: PartialEq>(
    items: impl IntoIterator<Item = T>,
    key: impl Fn(&T) -> K,
) -> Vec<Vec<T>> {
    let mut groups: Vec<(K, Vec<T>)> = Vec::new();
    for item in items {
        let k = key(&item);
        match groups.iter_mut().find(|(g, _)| *g == k) {
            Some((_, v)) => v.push(item),
            None => groups.push((k, vec![item])),
        }
    }
    groups.into_iter().map(|(_, v)| v).collect()
}

/// An axis label from a column name and its unit (`ax (m/s²)`).
pub fn label(name: &str) -> String {
    match crate::schema::unit_of(name) {
        Some(u) => format!("{name} ({u})"),
        None => name.to_string(),
    }
}

/// The shared label of several columns: `ax, ay, az (m/s²)` when they share a unit.
pub(crate) fn joint_label(names: &[&str]) -> String {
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
/// zero are zero (an axis through 0 otherwise shows "-5.6e-17"), and a narrow axis far
/// from zero gets the decimals that tell its ticks apart (a near-constant 20° is
/// 20.00012, 20.00014, … rather than 20, 20, …).
pub(crate) fn tick_on(v: f64, span: f64) -> String {
    let v = if v.abs() < 1e-9 * span.abs() { 0.0 } else { v };
    let a = v.abs();
    if v == 0.0 || !(1e-3..1e5).contains(&a) || span.is_nan() || span <= 0.0 {
        return tick(v);
    }
    let decimals = ((-(span / 10.0).log10()).ceil() + 1.0).clamp(4.0, 12.0) as usize;
    let s = format!("{v:.decimals$}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

pub(crate) fn range(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    (lo <= hi).then_some((lo, hi))
}

pub(crate) fn padded((lo, hi): (f64, f64)) -> (f64, f64) {
    let span = hi - lo;
    let pad = if span > 0.0 {
        0.05 * span
    } else {
        0.05 * lo.abs().max(1e-9)
    };
    (lo - pad, hi + pad)
}

pub(crate) fn render(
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
