//! Fewer points for drawing, without changing what the eye sees.

/// Min/max per bin of x: for each of `bins` equal x-intervals, the smallest and the
/// largest y in the order they occur, so spikes survive (x must increase).
pub fn min_max_envelope(x: &[f64], y: &[f64], bins: usize) -> Vec<(f64, f64)> {
    let n = x.len().min(y.len());
    if n <= 4 * bins.max(1) {
        return x.iter().zip(y).map(|(a, b)| (*a, *b)).collect();
    }
    let (x0, x1) = (x[0], x[n - 1]);
    let width = (x1 - x0) / bins as f64;
    let mut out = Vec::with_capacity(2 * bins + 2);
    let mut i = 0;
    for b in 0..bins {
        let end = if b + 1 == bins {
            x1 + 1.0
        } else {
            x0 + (b + 1) as f64 * width
        };
        let start = i;
        let (mut lo, mut hi) = (i, i);
        while i < n && x[i] < end {
            if y[i] < y[lo] {
                lo = i;
            }
            if y[i] > y[hi] {
                hi = i;
            }
            i += 1;
        }
        if i == start {
            continue;
        }
        let (a, b) = if lo <= hi { (lo, hi) } else { (hi, lo) };
        out.push((x[a], y[a]));
        if b != a {
            out.push((x[b], y[b]));
        }
    }
    out
}

/// Keeps a path's points that lie at least `min_step` from the last one kept (and the
/// last point), so a long trajectory keeps its shape at drawing resolution.
pub fn thin_path(x: &[f64], y: &[f64], min_step: f64) -> Vec<(f64, f64)> {
    let n = x.len().min(y.len());
    let mut out: Vec<(f64, f64)> = Vec::new();
    for i in 0..n {
        let p = (x[i], y[i]);
        match out.last() {
            Some(&(a, b))
                if i + 1 < n && ((p.0 - a).powi(2) + (p.1 - b).powi(2)).sqrt() < min_step => {}
            _ => out.push(p),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn envelope_keeps_extremes_and_thinning_keeps_ends() {
        let x: Vec<f64> = (0..10_000).map(f64::from).collect();
        let mut y = vec![0.0; 10_000];
        y[5_000] = 7.0;
        y[7_001] = -3.0;
        let e = min_max_envelope(&x, &y, 100);
        assert!(e.len() <= 200);
        assert!(e.contains(&(5000.0, 7.0)) && e.contains(&(7001.0, -3.0)));
        let p = thin_path(&x, &y, 100.0);
        assert!(p.len() < 120 && p[0] == (0.0, 0.0) && *p.last().unwrap() == (9999.0, 0.0));
    }
}
