//! Taps and impacts: a knock on the sensor's case changes the specific force within one
//! sample, which no hand or body motion does (its acceleration is band-limited to a
//! few Hz, so its change per sample is a small fraction of its size). The test is the
//! jump of ‖a‖ from one sample to the next against two floors: its own local level
//! (the median jump over the `floor_window` block it falls in, 1 s, times
//! `floor_factor`, the factor white
//! noise exceeds with a false-alarm probability P per sample — [`floor_factor`], 10⁻⁹ by
//! default — so vibration or noise that raises every jump raises the threshold with
//! it) and the smallest impact
//! worth the name (`min_jump`, 1 g in one sample by default: smaller jolts come from
//! setting the sensor down or from the hand, and their size does not tell them apart).
//! Jumps closer than `merge` are one tap (its rise, fall and ringing); taps further
//! apart are counted separately.

/// Settings of [`find_taps`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TapOptions {
    /// Smallest jump of ‖a‖ in one sample that is a tap, m/s².
    pub min_jump: f64,
    /// A jump must also exceed this many times the median jump of its block (from a
    /// false-alarm probability by [`floor_factor`]).
    pub floor_factor: f64,
    /// Length of the blocks the median jump is taken over, s.
    pub floor_window: f64,
    /// Jumps closer than this are one tap, s.
    pub merge: f64,
}

impl Default for TapOptions {
    fn default() -> Self {
        TapOptions {
            min_jump: crate::schema::STANDARD_GRAVITY,
            floor_factor: floor_factor(DEFAULT_PFA),
            floor_window: 1.0,
            merge: 0.05,
        }
    }
}

/// The default probability per sample that white noise alone passes the local-floor
/// test.
pub const DEFAULT_PFA: f64 = 1e-9;

/// The factor over the median jump that white Gaussian noise exceeds with probability
/// `pfa` per sample: a jump of ‖a‖ between two samples of noise σ is |N(0, 2σ²)|, whose
/// median is 0.6745·√2σ, so the threshold √(2σ²·χ²₁(1 − pfa)) is
/// √χ²₁(1 − pfa)/0.6745 medians.
///
/// ```
/// use imukit::detect::taps::floor_factor;
/// assert!((floor_factor(0.05) - 1.96 / 0.6745).abs() < 1e-3);
/// ```
pub fn floor_factor(pfa: f64) -> f64 {
    crate::noise::special::chi2_quantile(1.0 - pfa, 1.0).sqrt() / 0.674_489_75
}

/// One tap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tap {
    /// Index of the first sample after the first jump.
    pub first: usize,
    /// Index of the last sample of the last jump.
    pub last: usize,
    /// Largest |‖a‖ − g| from the sample before the first jump to the last, m/s².
    pub peak_acc: f64,
    /// Largest jump of ‖a‖ divided by its interval, m/s³.
    pub peak_jerk: f64,
}

/// The taps in a recording: sample times `t` (s) and the specific force's norm `norm`
/// (m/s²) with gravity `g` (m/s²).
///
/// ```
/// use imukit::detect::taps::{TapOptions, find_taps};
/// let t: Vec<f64> = (0..1000).map(|i| i as f64 * 0.005).collect();
/// let mut norm: Vec<f64> = t.iter().map(|s| 9.81 + 2.0 * (3.0 * s).sin()).collect();
/// norm[500] += 40.0; // a knock at 2.5 s, inside a slow motion of ±2 m/s²
/// let taps = find_taps(&t, &norm, 9.81, &TapOptions::default());
/// assert_eq!(taps.len(), 1);
/// assert_eq!(taps[0].first, 500);
/// ```
pub fn find_taps(t: &[f64], norm: &[f64], g: f64, o: &TapOptions) -> Vec<Tap> {
    let n = t.len().min(norm.len());
    if n < 3 {
        return Vec::new();
    }
    let jump: Vec<f64> = (0..n)
        .map(|k| {
            if k == 0 {
                0.0
            } else {
                (norm[k] - norm[k - 1]).abs()
            }
        })
        .collect();
    let dt = crate::sensor::mean_interval(&t[..n]).unwrap_or(1e-9);
    let block = ((o.floor_window / dt).round() as usize).clamp(8, n);
    let floors: Vec<f64> = jump
        .chunks(block)
        .map(|c| {
            let mut v: Vec<f64> = c.iter().copied().filter(|x| x.is_finite()).collect();
            v.sort_by(f64::total_cmp);
            v.get(v.len() / 2).copied().unwrap_or(0.0)
        })
        .collect();
    let mut taps: Vec<Tap> = Vec::new();
    for k in 1..n {
        let threshold = o.min_jump.max(o.floor_factor * floors[k / block]);
        if jump[k].is_nan() || jump[k] <= threshold {
            continue;
        }
        let interval = (t[k] - t[k - 1]).max(1e-9);
        let jerk = jump[k] / interval;
        let peak = (norm[k] - g).abs().max((norm[k - 1] - g).abs());
        match taps.last_mut() {
            Some(tap) if t[k] - t[tap.last] <= o.merge => {
                tap.last = k;
                tap.peak_acc = tap.peak_acc.max(peak);
                tap.peak_jerk = tap.peak_jerk.max(jerk);
            }
            _ => taps.push(Tap {
                first: k,
                last: k,
                peak_acc: peak,
                peak_jerk: jerk,
            }),
        }
    }
    taps
}
