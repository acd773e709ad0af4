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
