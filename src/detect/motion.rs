//! Rotation or translation: which one a stretch of motion is.
//!
//! A rigid body turning about a centre at distance r from the sensor gives it an
//! acceleration of at most r·√(ω⁴ + α²) (centripetal ω²r and tangential αr, with ω
//! the rate and α the angular acceleration). So the *effective lever arm*
//! r_eff = ‖a_free‖ / √(ω⁴ + α²), with a_free the specific force rotated into the
//! navigation frame minus gravity, says how far away the centre of a pure rotation
//! would have to be to explain the acceleration seen. Over a window of `window` s
//! (RMS of each term), motion with r_eff under `lever` is a rotation (the body turns
//! about a point near the sensor: a wrist, a joint, a turntable's arm), above it a
//! translation (the sensor is carried, whatever it turns on the way). A hand-held
//! rotation of the thesis's kind has r_eff of 3–10 cm, a hand-held translation
//! 20–50 cm; the default 0.2 m splits the two.

use nalgebra::Vector3;

/// Settings of [`split`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotionOptions {
    /// Window of the RMS terms, s.
    pub window: f64,
    /// Largest effective lever arm of a rotation, m.
    pub lever: f64,
    /// Stretches shorter than this join their longer neighbour, s.
    pub min_duration: f64,
}

impl Default for MotionOptions {
    fn default() -> Self {
        MotionOptions {
            window: 0.5,
            lever: 0.2,
            min_duration: 0.25,
        }
    }
}

/// What a stretch of motion is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// Turning about a point near the sensor.
    Rotation,
    /// Carried.
    Translation,
}

/// The effective lever arm r_eff (m) of every sample: times `t` (s), free acceleration
/// `a_free` (navigation frame, gravity removed, m/s²) and rate `w` (rad/s, bias
/// removed), each term's mean square over a centred window of `window` s.
pub fn lever_arm(t: &[f64], a_free: &[Vector3<f64>], w: &[Vector3<f64>], window: f64) -> Vec<f64> {
    let n = t.len();
    if n < 3 {
        return vec![0.0; n];
    }
    let dt = crate::sensor::mean_interval(t).unwrap_or(1e-9);
    // α from the rate smoothed over 50 ms (the raw difference is mostly noise).
    let smooth = centred_mean(
        &w.iter().map(|v| [v.x, v.y, v.z]).collect::<Vec<_>>(),
        half(0.025, dt),
    );
    let alpha2: Vec<f64> = (0..n)
        .map(|k| {
            let (a, b) = (k.saturating_sub(1), (k + 1).min(n - 1));
            let span = (t[b] - t[a]).max(1e-9);
            (0..3)
                .map(|i| ((smooth[b][i] - smooth[a][i]) / span).powi(2))
                .sum()
        })
        .collect();
    let h = half(0.5 * window, dt);
    let acc2 = centred_mean(
        &a_free
            .iter()
            .map(|v| [v.norm_squared()])
            .collect::<Vec<_>>(),
        h,
    );
    let rate2 = centred_mean(&w.iter().map(|v| [v.norm_squared()]).collect::<Vec<_>>(), h);
    let alpha2 = centred_mean(&alpha2.iter().map(|v| [*v]).collect::<Vec<_>>(), h);
    (0..n)
        .map(|k| {
            let turn = (rate2[k][0] * rate2[k][0] + alpha2[k][0]).sqrt();
            if turn > 0.0 {
                acc2[k][0].sqrt() / turn
            } else {
                f64::INFINITY
            }
        })
        .collect()
}

/// Cuts the moving samples (`moving[k]`) into rotations and translations by their
/// effective lever arm `r_eff` (from [`lever_arm`]): stretches of one kind as
/// (kind, first index, last index), in order, none crossing a still sample; stretches
/// shorter than `min_duration` join the longer of their neighbours in the same motion;
/// motions shorter than that are left out.
pub fn split(
    t: &[f64],
    moving: &[bool],
    r_eff: &[f64],
    o: &MotionOptions,
) -> Vec<(Part, usize, usize)> {
    let mut out = Vec::new();
    let n = t.len().min(moving.len()).min(r_eff.len());
    let mut k = 0;
    while k < n {
        if !moving[k] {
            k += 1;
            continue;
        }
        let start = k;
        while k < n && moving[k] {
            k += 1;
        }
        // A motion too short to measure (a knock on a resting sensor) has no kind.
        if t[k - 1] - t[start] >= o.min_duration {
            out.extend(split_motion(t, &r_eff[..k], start, k - 1, o));
        }
    }
    out
}

/// One motion, samples `first..=last`.
fn split_motion(
    t: &[f64],
    r_eff: &[f64],
    first: usize,
    last: usize,
    o: &MotionOptions,
) -> Vec<(Part, usize, usize)> {
    let kind = |k: usize| {
        if r_eff[k] < o.lever {
            Part::Rotation
        } else {
            Part::Translation
        }
    };
    let mut runs: Vec<(Part, usize, usize)> = Vec::new();
    for k in first..=last {
        match runs.last_mut() {
            Some((p, _, e)) if *p == kind(k) => *e = k,
            _ => runs.push((kind(k), k, k)),
        }
    }
    let length = |r: &(Part, usize, usize)| t[r.2] - t[r.1];
    while runs.len() > 1 {
        let (i, shortest) = runs
            .iter()
            .enumerate()
            .map(|(i, r)| (i, length(r)))
            .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
        if shortest >= o.min_duration {
            break;
        }
        // Into the longer neighbour, which keeps its kind.
        let into = match (i.checked_sub(1), runs.get(i + 1)) {
            (Some(p), Some(next)) if length(next) > length(&runs[p]) => i + 1,
            (Some(p), _) => p,
            (None, _) => i + 1,
        };
        let (a, b) = (runs[i].1.min(runs[into].1), runs[i].2.max(runs[into].2));
        runs[into].1 = a;
        runs[into].2 = b;
        runs.remove(i);
        // Neighbours of one kind are one stretch.
        let mut j = 1;
        while j < runs.len() {
            if runs[j].0 == runs[j - 1].0 {
                runs[j - 1].2 = runs[j].2;
                runs.remove(j);
            } else {
                j += 1;
            }
        }
    }
    runs
}

/// Samples either side of a centred window of `half_s` s each way.
fn half(half_s: f64, dt: f64) -> usize {
    ((half_s / dt).round() as usize).max(1)
}

/// The mean of each channel over k − h ..= k + h (cut at the ends), by running sums.
fn centred_mean<const N: usize>(x: &[[f64; N]], h: usize) -> Vec<[f64; N]> {
    let n = x.len();
    let mut sums = vec![[0.0; N]; n + 1];
    for k in 0..n {
        for c in 0..N {
            sums[k + 1][c] = sums[k][c] + x[k][c];
        }
    }
    (0..n)
        .map(|k| {
            let (a, b) = (k.saturating_sub(h), (k + h + 1).min(n));
            std::array::from_fn(|c| (sums[b][c] - sums[a][c]) / (b - a) as f64)
        })
        .collect()
}
