//! Saturation seen in a recording: a channel that sits at its largest magnitude for
//! several samples in a row has hit the end of its range (a real peak is not flat).

/// Samples in a row at the extreme that make a clip.
pub const FLAT_SAMPLES: usize = 3;

/// The magnitude at which `column` clips, if it does: runs of at least
/// [`FLAT_SAMPLES`] samples at its largest magnitude, which is above `floor` (a level
/// the quiet signal stays well below, so a still, quantised record is not "clipped").
///
/// ```
/// use imukit::sensor::clipping::clipped;
///
/// let mut x: Vec<f64> = (0..100).map(|i| (i as f64 * 0.1).sin() * 5.0).collect();
/// assert_eq!(clipped(&x, 1.0), None);
/// x.iter_mut().for_each(|v| *v = v.clamp(-4.0, 4.0));
/// assert_eq!(clipped(&x, 1.0), Some(4.0));
/// ```
pub fn clipped(column: &[f64], floor: f64) -> Option<f64> {
    let peak = column
        .iter()
        .filter(|v| v.is_finite())
        .fold(0.0_f64, |m, v| m.max(v.abs()));
    if peak <= floor {
        return None;
    }
    let at_peak = |v: &f64| (v.abs() - peak).abs() <= peak * 1e-9;
    let mut run = 0;
    for v in column {
        run = if at_peak(v) { run + 1 } else { 0 };
        if run >= FLAT_SAMPLES {
            return Some(peak);
        }
    }
    None
}
