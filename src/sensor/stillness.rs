//! A recording's noise floor from its own quietest windows, and the gyro bias of those
//! windows: the one rule the rest finder (`nav::finder`) and the calibration's static
//! detector (`calib::statics`) both threshold against.
//!
//! The floor of each sensor is a percentile of the windows' variances (the 10th over a
//! whole record: any record that is mostly holds reaches it in its quiet windows; the
//! median over a known rest). The bias is the median mean rate of the quiet windows
//! (both variances within twice the floors) whose rate is near the least rate of a
//! *hold*: a turn at a constant rate is quiet too, and must not be taken for the bias;
//! nor must the few quiet windows a slow turn passes through on its way from rest (a
//! rate near zero, when the bias is not). A hold is a cluster of quiet windows at one
//! rate holding at least half as many windows as the largest cluster of plausible rates.

use nalgebra::Vector3;

/// What one window of samples says of stillness.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindowStats {
    /// Accelerometer variance summed over the axes, (input units)².
    pub var_a: f64,
    /// Gyroscope variance summed over the axes, (input units)²; 0 without a gyroscope.
    pub var_g: f64,
    /// Mean rate over the window, input units.
    pub mean_w: Vector3<f64>,
}

/// A recording's noise floors and gyro bias.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Floor {
    /// Accelerometer floor: variance summed over the axes, (input units)².
    pub var_a: f64,
    /// Gyroscope floor: variance summed over the axes, (input units)².
    pub var_g: f64,
    /// Gyro bias, input units.
    pub bias: Vector3<f64>,
}

/// How a floor is taken.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FloorRule {
    /// Percentile of the reference windows' variances, 0–1.
    pub percentile: f64,
    /// The least accelerometer and gyroscope floors (variances): ideal or coarsely
    /// quantised sensors would otherwise give a floor of zero, which nothing stays under.
    pub least: [f64; 2],
    /// A rate this far (input units) beyond five per-sample σ from the least quiet rate
    /// still counts as near it when the bias is taken.
    pub rate_slack: f64,
    /// The largest rate a gyro bias can have (input units; infinite when unknown):
    /// quiet windows turning faster are a turn, never the bias.
    pub max_bias: f64,
}

impl Floor {
    /// The floor of `reference` windows (a known rest, or all of them) by `rule`, and
    /// the bias among `all` windows; `None` without windows.
    pub fn of(reference: &[WindowStats], all: &[WindowStats], rule: &FloorRule) -> Option<Floor> {
        if reference.is_empty() || all.is_empty() {
            return None;
        }
        let p = rule.percentile;
        let var_a = percentile(reference.iter().map(|w| w.var_a).collect(), p).max(rule.least[0]);
        let var_g = percentile(reference.iter().map(|w| w.var_g).collect(), p).max(rule.least[1]);
        let quiet: Vec<&WindowStats> = all
            .iter()
            .filter(|w| w.var_a <= 2.0 * var_a && w.var_g <= 2.0 * var_g)
            .collect();
        let near = 5.0 * (var_g / 3.0).sqrt() + rule.rate_slack;
        let mut plausible: Vec<Vector3<f64>> = quiet
            .iter()
            .map(|w| w.mean_w)
            .filter(|w| w.norm() <= rule.max_bias)
            .collect();
        if plausible.is_empty() {
            plausible = quiet.iter().map(|w| w.mean_w).collect();
        }
        let company = company(&plausible, near);
        let most = company.iter().copied().max().unwrap_or(0);
        let least = plausible
            .iter()
            .zip(&company)
            .filter(|&(_, &c)| 2 * c >= most)
            .map(|(w, _)| *w)
            .min_by(|a, b| a.norm().total_cmp(&b.norm()))
            .unwrap_or_else(Vector3::zeros);
        let mut close: Vec<&WindowStats> = quiet
            .into_iter()
            .filter(|w| (w.mean_w - least).norm() <= near)
            .collect();
        if close.is_empty() {
            close = all.iter().collect();
        }
        let bias =
            Vector3::from_fn(|i, _| percentile(close.iter().map(|w| w.mean_w[i]).collect(), 0.5));
        Some(Floor { var_a, var_g, bias })
    }

    /// The accelerometer floor as σ per sample, mean over the axes.
    pub fn sd_a(&self) -> f64 {
        (self.var_a / 3.0).sqrt()
    }

    /// The gyroscope floor as σ per sample, mean over the axes.
    pub fn sd_g(&self) -> f64 {
        (self.var_g / 3.0).sqrt()
    }
}

/// How many of `rates` lie within `near` of each of them (itself included). A grid of
/// side `near` keeps it linear in the windows (the rest finder takes a floor after every
/// window): only the 27 cells around a rate can hold its neighbours.
fn company(rates: &[Vector3<f64>], near: f64) -> Vec<usize> {
    if near <= 0.0 || !near.is_finite() {
        return rates
            .iter()
            .map(|w| rates.iter().filter(|v| *v == w).count())
            .collect();
    }
    let key =
        |w: &Vector3<f64>| -> [i64; 3] { std::array::from_fn(|i| (w[i] / near).floor() as i64) };
    let mut cells: std::collections::HashMap<[i64; 3], Vec<usize>> =
        std::collections::HashMap::new();
    for (i, w) in rates.iter().enumerate() {
        cells.entry(key(w)).or_default().push(i);
    }
    // The cells beside `v` on one axis: saturated keys (rates huge against `near`)
    // have fewer, and each is counted once.
    let beside = |v: i64| {
        let (lo, hi) = (v.saturating_sub(1), v.saturating_add(1));
        let mut keys = [lo, v, hi];
        let len = if lo == v || v == hi { 2 } else { 3 };
        if lo == v {
            keys[1] = hi;
        }
        (keys, len)
    };
    rates
        .iter()
        .map(|w| {
            let k = key(w);
            let mut n = 0;
            let ((bx, nx), (by, ny), (bz, nz)) = (beside(k[0]), beside(k[1]), beside(k[2]));
            for &x in &bx[..nx] {
                for &y in &by[..ny] {
                    for &z in &bz[..nz] {
                        if let Some(members) = cells.get(&[x, y, z]) {
                            n += members
                                .iter()
                                .filter(|&&j| (rates[j] - w).norm() <= near)
                                .count();
                        }
                    }
                }
            }
            n
        })
        .collect()
}

/// The `p` quantile (0–1) of `v` by the nearest rank; `v` must not be empty.
pub fn percentile(mut v: Vec<f64>, p: f64) -> f64 {
    v.sort_unstable_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * p).round() as usize]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn window(var: f64, w: [f64; 3]) -> WindowStats {
        WindowStats {
            var_a: var,
            var_g: var,
            mean_w: Vector3::from(w),
        }
    }

    #[test]
    fn a_quiet_turn_is_not_the_bias() {
        // Holds at bias 0.01 rad/s, and as many quiet windows turning at 1 rad/s.
        let mut all: Vec<WindowStats> = (0..20).map(|_| window(1e-6, [0.01, 0.0, 0.0])).collect();
        all.extend((0..20).map(|_| window(1e-6, [0.0, 0.0, 1.0])));
        all.extend((0..10).map(|_| window(1.0, [0.0, 3.0, 0.0])));
        let rule = FloorRule {
            percentile: 0.1,
            least: [0.0, 0.0],
            rate_slack: 0.0,
            max_bias: f64::INFINITY,
        };
        let f = Floor::of(&all, &all, &rule).unwrap();
        assert_eq!((f.var_a, f.var_g), (1e-6, 1e-6));
        assert_eq!(f.bias, Vector3::new(0.01, 0.0, 0.0));
        let floored = FloorRule {
            least: [1e-3, 1e-4],
            ..rule
        };
        let f = Floor::of(&all, &all, &floored).unwrap();
        assert_eq!((f.var_a, f.var_g), (1e-3, 1e-4));
        assert!(Floor::of(&[], &all, &rule).is_none());
        assert_eq!(percentile(vec![3.0, 1.0, 2.0], 0.5), 2.0);
    }

    #[test]
    fn a_slow_turn_out_of_rest_is_not_the_bias() {
        // 40 windows at rest with bias (0, 0, 0.026) rad/s, then a turn about z ramping
        // down through zero slowly enough for six of its windows to be quiet: their rates
        // are smaller than the bias, but they are a passage, not a hold.
        let bias = [0.0, 0.0, 0.026];
        let mut all: Vec<WindowStats> = (0..40).map(|_| window(1e-6, bias)).collect();
        all.extend((0..6).map(|k| window(1e-6, [0.0, 0.0, 0.012 - 0.004 * k as f64])));
        all.extend((0..40).map(|k| window(1.0, [0.0, 0.0, -0.1 * k as f64])));
        let rule = FloorRule {
            percentile: 0.1,
            least: [0.0, 0.0],
            rate_slack: 0.0,
            max_bias: 0.15,
        };
        let f = Floor::of(&all, &all, &rule).unwrap();
        assert_eq!(f.bias, Vector3::from(bias));
        // A hold turning faster than any bias is not a candidate however long it is.
        let mut turntable: Vec<WindowStats> = (0..10).map(|_| window(1e-6, bias)).collect();
        turntable.extend((0..90).map(|_| window(1e-6, [0.0, 0.0, 1.0])));
        let f = Floor::of(&turntable, &turntable, &rule).unwrap();
        assert_eq!(f.bias, Vector3::from(bias));
        assert_eq!(
            company(&[Vector3::zeros(), Vector3::zeros()], 0.0),
            vec![2, 2]
        );
        // An ideal sensor's floor makes `near` tiny: the cells saturate, the counts hold.
        let huge = [
            Vector3::new(1.0, -1.0, 0.5),
            Vector3::new(1.0, -1.0, 0.5),
            Vector3::zeros(),
        ];
        assert_eq!(company(&huge, 1e-300), vec![2, 2, 1]);
    }
}
