//! Trajectories in a plane.

use plotters::prelude::*;

use super::decimate::thin_path;
use super::*;
use crate::error::Result;

/// Trajectories in one plane with equal scale on both axes, start (●) and end (■)
/// markers, references drawn dashed in grey under the others.
pub fn trajectory(paths: &[Path], axes: (&str, &str), fig: &Figure) -> Result<String> {
    let xr = range(paths.iter().flat_map(|p| p.x.iter().copied()))
        .ok_or_else(|| Error::input("no points to draw"))?;
    let yr = range(paths.iter().flat_map(|p| p.y.iter().copied()))
        .ok_or_else(|| Error::input("no points to draw"))?;
    let (xr, mut yr) = (padded(xr), padded(yr));
    // Equal scale: the pixel area is known exactly, so widen the tighter axis.
    let pw = f64::from(fig.width.saturating_sub(2 * MARGIN + Y_LABEL_AREA).max(10));
    let ph = f64::from(
        fig.height
            .saturating_sub(TITLE_HEIGHT + 2 * MARGIN + X_LABEL_AREA)
            .max(10),
    );
    let equal = |xr: (f64, f64), yr: (f64, f64)| {
        let scale = ((xr.1 - xr.0) / pw).max((yr.1 - yr.0) / ph);
        let (cx, cy) = (0.5 * (xr.0 + xr.1), 0.5 * (yr.0 + yr.1));
        (
            scale,
            (cx - 0.5 * scale * pw, cx + 0.5 * scale * pw),
            (cy - 0.5 * scale * ph, cy + 0.5 * scale * ph),
        )
    };
    let mut order: Vec<&Path> = paths.iter().collect();
    order.sort_by_key(|p| !p.reference);
    let dim = legend::box_size(order.iter().map(|p| p.label.as_str()), 14);
    // Room for the legend: the data's range grows upwards (equal scale kept) until a
    // place is free; the paths are thinned at the final scale.
    let (mut scale, mut fx, mut fy) = equal(xr, yr);
    for _ in 0..8 {
        let mut drawn = legend::Drawn::default();
        for p in &order {
            drawn.line(&thin_path(&p.x, &p.y, 0.5 * scale));
        }
        let frame = legend::Frame {
            x: fx,
            y: fy,
            log_x: false,
            log_y: false,
            w: pw as i32,
            h: ph as i32,
        };
        if legend::fits(frame, &drawn, dim) {
            break;
        }
        yr.1 += f64::from(dim.1 + 20) * scale;
        (scale, fx, fy) = equal(xr, yr);
    }
    let (xr, yr) = (fx, fy);
    let min_step = 0.5 * scale;
    let thinned: Vec<Vec<(f64, f64)>> = order
        .iter()
        .map(|p| thin_path(&p.x, &p.y, min_step))
        .collect();
    let mut drawn = legend::Drawn::default();
    thinned.iter().for_each(|p| drawn.line(p));
    let frame = legend::Frame {
        x: xr,
        y: yr,
        log_x: false,
        log_y: false,
        w: pw as i32,
        h: ph as i32,
    };
    let at = legend::place(frame, &drawn, dim).at;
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
        let mut k = 0;
        for (p, pts) in order.iter().zip(thinned) {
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
                    .legend(move |p| legend::dashed_sample(p, c.stroke_width(1)));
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
        legend::draw(&mut chart, 14, at)?;
        Ok(())
    })
}
