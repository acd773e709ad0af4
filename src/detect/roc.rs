//! Detector tuning against a known truth: the receiver operating characteristic of
//! the still/moving decision over the threshold γ.

/// One threshold and how the decision fares at it.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct RocPoint {
    /// γ.
    pub threshold: f64,
    /// Share of truly still samples called still (detection rate).
    pub still_detected: f64,
    /// Share of truly moving samples called still (false rests).
    pub false_still: f64,
    /// Share of all samples labelled as the truth.
    pub agreement: f64,
}

/// The ROC of decisions `stat < γ` against `truth` (true where still), for `steps + 1`
/// thresholds spaced logarithmically over the range of `stats` (the labeller's
/// [`decision_stat`](super::labeller::Labelled::decision_stat) per sample).
///
/// ```
/// use imukit::detect::roc::roc;
/// let stats = [1.0, 2.0, 50.0, 60.0];
/// let truth = [true, true, false, false];
/// let curve = roc(&stats, &truth, 10);
/// assert_eq!(curve.len(), 11);
/// // Somewhere between the still and the moving statistics, the decision is perfect.
/// assert!(curve.iter().any(|p| p.agreement == 1.0));
/// ```
pub fn roc(stats: &[f64], truth: &[bool], steps: usize) -> Vec<RocPoint> {
    let (lo, hi) = stats.iter().fold((f64::INFINITY, 0.0f64), |(a, b), &v| {
        (a.min(v.max(1e-12)), b.max(v))
    });
    (0..=steps)
        .map(|i| {
            let gamma = lo * (hi / lo).powf(i as f64 / steps.max(1) as f64);
            let (mut ts, mut tm, mut ds, mut fm, mut agree) = (0usize, 0usize, 0, 0, 0);
            for (s, still) in stats.iter().zip(truth) {
                let called = *s < gamma;
                if *still {
                    ts += 1;
                    ds += usize::from(called);
                } else {
                    tm += 1;
                    fm += usize::from(called);
                }
                agree += usize::from(called == *still);
            }
            RocPoint {
                threshold: gamma,
                still_detected: ds as f64 / ts.max(1) as f64,
                false_still: fm as f64 / tm.max(1) as f64,
                agreement: agree as f64 / stats.len().max(1) as f64,
            }
        })
        .collect()
}
