//! Legends that hide no data. The data a panel will draw are rasterised onto its
//! plotting area; the legend box goes in the first of nine places (corners first,
//! then the edges' middles, then the centre) where no drawn pixel lies. When every
//! place is taken, the vertical range grows until a band above the data holds the box.

use plotters::element::{DashedPathElement, MultiLineText};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::{Result, draw_err};

/// Gap between the box and the plotting area's edge, px (plotters' own 5 px, plus one
/// so a line along the edge does not touch the border).
const INSET: i32 = 6;
/// Clearance kept around every drawn pixel, px: stroke widths and rounding.
const CLEARANCE: i32 = 3;

/// How data coordinates map to the pixels of a plotting area `w` × `h` px.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Frame {
    /// Horizontal range, data units.
    pub x: (f64, f64),
    /// Vertical range, data units.
    pub y: (f64, f64),
    /// Log scale on x.
    pub log_x: bool,
    /// Log scale on y.
    pub log_y: bool,
    /// Plotting area width, px.
    pub w: i32,
    /// Plotting area height, px.
    pub h: i32,
}

impl Frame {
    /// The pixel of a data point (y down), None when it cannot be drawn.
    fn pixel(&self, (x, y): (f64, f64)) -> Option<(f64, f64)> {
        let along = |v: f64, (a, b): (f64, f64), log: bool| {
            if log {
                (v > 0.0).then(|| (v.ln() - a.ln()) / (b.ln() - a.ln()))
            } else {
                Some((v - a) / (b - a))
            }
        };
        let fx = along(x, self.x, self.log_x)?;
        let fy = along(y, self.y, self.log_y)?;
        (fx.is_finite() && fy.is_finite())
            .then(|| (fx * f64::from(self.w), (1.0 - fy) * f64::from(self.h)))
    }
}

/// A polyline in data coordinates.
type Points = Vec<(f64, f64)>;

/// What a panel draws, in data coordinates: polylines, and bands between two curves
/// sampled at the same x.
#[derive(Debug, Default)]
pub(crate) struct Drawn {
    lines: Vec<Points>,
    bands: Vec<(Points, Points)>,
}

impl Drawn {
    /// A polyline (also a dashed one: its gaps are not counted as free).
    pub fn line(&mut self, points: &[(f64, f64)]) {
        self.lines.push(points.to_vec());
    }

    /// A filled band from `lo` to `hi`, point for point.
    pub fn band(&mut self, lo: &[(f64, f64)], hi: &[(f64, f64)]) {
        self.bands.push((lo.to_vec(), hi.to_vec()));
    }

    /// The covered pixels of `frame`.
    fn raster(&self, frame: &Frame) -> Occupancy {
        let mut occ = Occupancy::new(frame.w, frame.h);
        for line in &self.lines {
            let px: Vec<(f64, f64)> = line.iter().filter_map(|p| frame.pixel(*p)).collect();
            if px.len() == 1 {
                occ.segment(px[0], px[0]);
            }
            for w in px.windows(2) {
                occ.segment(w[0], w[1]);
            }
        }
        for (lo, hi) in &self.bands {
            let pairs: Vec<((f64, f64), (f64, f64))> = lo
                .iter()
                .zip(hi)
                .filter_map(|(a, b)| Some((frame.pixel(*a)?, frame.pixel(*b)?)))
                .collect();
            for w in pairs.windows(2) {
                occ.trapezoid(w[0], w[1]);
            }
        }
        occ
    }
}

/// Which pixels of a plotting area are drawn on, with a 2-D prefix sum for box queries.
struct Occupancy {
    w: i32,
    h: i32,
    cells: Vec<bool>,
}

impl Occupancy {
    fn new(w: i32, h: i32) -> Occupancy {
        let (w, h) = (w.max(1), h.max(1));
        Occupancy {
            w,
            h,
            cells: vec![false; (w * h) as usize],
        }
    }

    fn mark(&mut self, x: f64, y: f64) {
        let (x, y) = (x.round() as i64, y.round() as i64);
        let c = i64::from(CLEARANCE);
        for yy in (y - c).max(0)..=(y + c).min(i64::from(self.h) - 1) {
            for xx in (x - c).max(0)..=(x + c).min(i64::from(self.w) - 1) {
                self.cells[(yy * i64::from(self.w) + xx) as usize] = true;
            }
        }
    }

    /// The pixels of the segment from `a` to `b`, clipped to the area.
    fn segment(&mut self, a: (f64, f64), b: (f64, f64)) {
        let (w, h) = (f64::from(self.w), f64::from(self.h));
        let outside = |p: (f64, f64), q: (f64, f64)| {
            (p.0 < 0.0 && q.0 < 0.0)
                || (p.0 > w && q.0 > w)
                || (p.1 < 0.0 && q.1 < 0.0)
                || (p.1 > h && q.1 > h)
        };
        if outside(a, b) {
            return;
        }
        let steps = ((b.0 - a.0).abs().max((b.1 - a.1).abs()).ceil() as usize).clamp(1, 100_000);
        for i in 0..=steps {
            let f = i as f64 / steps as f64;
            let (x, y) = (a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1));
            if (-1.0..=w + 1.0).contains(&x) && (-1.0..=h + 1.0).contains(&y) {
                self.mark(x, y);
            }
        }
    }

    /// The pixels between two vertical spans (x, lo..hi) at consecutive samples.
    fn trapezoid(
        &mut self,
        (a_lo, a_hi): ((f64, f64), (f64, f64)),
        (b_lo, b_hi): ((f64, f64), (f64, f64)),
    ) {
        let columns = ((b_lo.0 - a_lo.0).abs().ceil() as usize).clamp(1, 100_000);
        for i in 0..=columns {
            let f = i as f64 / columns as f64;
            let x = a_lo.0 + f * (b_lo.0 - a_lo.0);
            let lo = a_lo.1 + f * (b_lo.1 - a_lo.1);
            let hi = a_hi.1 + f * (b_hi.1 - a_hi.1);
            self.segment((x, lo), (x, hi));
        }
    }

    /// True when no pixel of the box at (x, y) of size `dim` is drawn on.
    fn free(&self, (x, y): (i32, i32), (bw, bh): (i32, i32)) -> bool {
        if x < 0 || y < 0 || x + bw > self.w || y + bh > self.h {
            return false;
        }
        (y..y + bh).all(|yy| {
            let row = (yy * self.w) as usize;
            !self.cells[row + x as usize..row + (x + bw) as usize].contains(&true)
        })
    }
}

/// The legend box's size in px as plotters draws it: the labels in `size` px text,
/// a 30 px sample area and 10 px margins.
pub(crate) fn box_size<'a>(labels: impl IntoIterator<Item = &'a str>, size: u32) -> (i32, i32) {
    let style: TextStyle = ("sans-serif", size).into_font().into();
    let mut text = MultiLineText::<_, &str>::new((0, 0), &style);
    for l in labels {
        text.push_line(l);
    }
    let (w, h) = text
        .estimate_dimension()
        .unwrap_or((8 * size as i32, size as i32));
    (w + 30 + 20, h + 20)
}

/// Where a panel's legend goes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Placement {
    /// The vertical range to draw with (grown when the box needs room above the data).
    pub y: (f64, f64),
    /// The box's top-left corner in the plotting area's pixels.
    pub at: (i32, i32),
    /// Width to reserve right of the plotting area, px: 0 unless the box is drawn there
    /// (a panel too short to hold it above the data).
    pub right: u32,
}

/// The legend's place in a panel whose data are `drawn` in `frame`, for a box of `dim`
/// px: the first free place inside; else a band above the data, the vertical range
/// grown to make it; else, when the box would take more than half the panel's height,
/// beside the plotting area.
pub(crate) fn place(frame: Frame, drawn: &Drawn, dim: (i32, i32)) -> Placement {
    let (w, h) = (frame.w, frame.h);
    let (bw, bh) = dim;
    if let Some(at) = free_place(&drawn.raster(&frame), dim) {
        return Placement {
            y: frame.y,
            at,
            right: 0,
        };
    }
    let need = bh + 2 * INSET + 2 * CLEARANCE;
    if 2 * need > h {
        return Placement {
            y: frame.y,
            at: (w - (bw + 2 * INSET) + INSET, 0),
            right: (bw + 2 * INSET) as u32,
        };
    }
    // Headroom: the data keep the lower part, the box the band above it.
    let grow = f64::from(h) / f64::from(h - need);
    let (a, b) = frame.y;
    let y = if frame.log_y {
        let (la, lb) = (a.ln(), b.ln());
        (a, (la + (lb - la) * grow).exp())
    } else {
        (a, a + (b - a) * grow)
    };
    Placement {
        y,
        at: (w - bw - INSET, INSET),
        right: 0,
    }
}

/// The first of nine places (corners, edges' middles, centre) where a box of `dim` px
/// covers no drawn pixel of `occ`.
fn free_place(occ: &Occupancy, dim: (i32, i32)) -> Option<(i32, i32)> {
    let (w, h) = (occ.w, occ.h);
    let (bw, bh) = dim;
    let (left, right) = (INSET, w - bw - INSET);
    let (top, bottom) = (INSET, h - bh - INSET);
    let (mid_x, mid_y) = ((w - bw) / 2, (h - bh) / 2);
    [
        (right, top),
        (left, top),
        (right, bottom),
        (left, bottom),
        (mid_x, top),
        (mid_x, bottom),
        (right, mid_y),
        (left, mid_y),
        (mid_x, mid_y),
    ]
    .into_iter()
    .find(|&p| occ.free(p, dim))
}

/// True when a box of `dim` px fits somewhere in `frame` without covering `drawn`.
pub(crate) fn fits(frame: Frame, drawn: &Drawn, dim: (i32, i32)) -> bool {
    free_place(&drawn.raster(&frame), dim).is_some()
}

/// Draws the series labels of `chart` in a white box with a black border, text of
/// `size` px, at `at` (top-left corner in the plotting area's pixels).
pub(crate) fn draw<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    size: u32,
    at: (i32, i32),
) -> Result<()> {
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::Coordinate(at.0, at.1))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", size))
        .draw()
        .map_err(draw_err)
}

/// A short dashed line, the legend sample of a dashed series, from `(x, y)`.
pub(crate) fn dashed_sample(
    (x, y): (i32, i32),
    style: ShapeStyle,
) -> DashedPathElement<std::vec::IntoIter<(i32, i32)>, i32> {
    DashedPathElement::new(vec![(x, y), (x + 20, y)], 5, 3, style)
}

/// The plotting area's size in px of a chart that will be built on `area` with these
/// label areas and margin.
pub(crate) fn plot_size<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    margin: u32,
    x_label: u32,
    y_label: u32,
) -> (i32, i32) {
    let (w, h) = area.dim_in_pixel();
    (
        w as i32 - 2 * margin as i32 - y_label as i32,
        h as i32 - 2 * margin as i32 - x_label as i32,
    )
}

/// One legend entry: label, colour, stroke width, dashed or not.
pub(crate) type Entry = (String, RGBColor, u32, bool);

/// Draws a legend box of `entries` on the panel `area` (not its plotting area, so the
/// box may stand beside the plot: [`Placement::right`]) with its top-left corner at
/// `at` in the plotting area's pixels (the panel's chart built with `MARGIN` and
/// `Y_LABEL_AREA`), laid out as plotters lays out its own (see [`box_size`]).
pub(crate) fn draw_beside<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    entries: &[Entry],
    size: u32,
    at: (i32, i32),
) -> Result<()> {
    let at = (
        (super::MARGIN + super::Y_LABEL_AREA) as i32 + at.0,
        super::MARGIN as i32 + at.1,
    );
    let (w, h) = box_size(entries.iter().map(|e| e.0.as_str()), size);
    let corners = [at, (at.0 + w, at.1 + h)];
    area.draw(&Rectangle::new(corners, WHITE.mix(0.85).filled()))
        .map_err(draw_err)?;
    area.draw(&Rectangle::new(corners, BLACK))
        .map_err(draw_err)?;
    let row = (f64::from(size) * 1.25).round() as i32;
    for (i, (label, colour, width, dashed)) in entries.iter().enumerate() {
        let y = at.1 + 10 + i as i32 * row + row / 2;
        let style = colour.stroke_width(*width);
        if *dashed {
            area.draw(&dashed_sample((at.0 + 10, y), style))
                .map_err(draw_err)?;
        } else {
            area.draw(&PathElement::new(
                vec![(at.0 + 10, y), (at.0 + 30, y)],
                style,
            ))
            .map_err(draw_err)?;
        }
        let font = TextStyle::from(("sans-serif", size).into_font())
            .pos(Pos::new(HPos::Left, VPos::Center));
        area.draw(&Text::new(label.clone(), (at.0 + 40, y), font))
            .map_err(draw_err)?;
    }
    Ok(())
}
