//! Labelling rests without being told how: the detector chosen from the record, and the
//! stretches it calls still checked for being at rest.
//!
//! A foot's stance rolls a little and a thesis-square leg glides smoothly: the first
//! needs a threshold far above the noise floor (OpenShoe's foot settings), the second a
//! window long enough to see the leg's acceleration and a threshold from the noise
//! floor (the attitude-aided test over 0.2 s). [`kind_of`] tells them apart by the
//! record's dynamics: a foot strikes the ground (more than 1 g of dynamic acceleration)
//! and swings (more than 2 rad/s), each on more than 2 % of the samples.
//!
//! An accelerometer cannot tell a constant velocity from rest, so [`verify`] checks each
//! stretch called still: its own velocity excursion (the specific force less gravity,
//! integrated, less the straight line a tilt error makes) stays within
//! [`MAX_EXCURSION`], and the velocity it is entered with — the strapdown integral of
//! the motion before it, started at rest and levelled on the rest before that — stays
//! within [`entry_tolerance`]. A stretch that fails is called moving.
//!
//! ```
//! use imukit::detect::auto::{excursion, verify};
//! use imukit::sensor::Sample;
//! use nalgebra::Vector3;
//!
//! // Level and still for 1 s, then gliding at 0.3 m/s (no acceleration) for 1 s, after
//! // 0.5 s at 0.6 m/s², at 100 Hz.
//! let s: Vec<Sample> = (0..250)
//!     .map(|k| Sample {
//!         t: k as f64 * 0.01,
//!         f: Vector3::new(if (100..150).contains(&k) { 0.6 } else { 0.0 }, 0.0, 9.81),
//!         w: Vector3::zeros(),
//!     })
//!     .collect();
//! assert!(excursion(&s[..100], 9.81) < 1e-9);
//! // A detector that sees no acceleration calls the glide still: it is entered at 0.3 m/s.
//! let mut still: Vec<bool> = (0..250).map(|k| k < 100 || k >= 150).collect();
//! assert_eq!(verify(&s, &mut still, 9.81, Vector3::zeros()), 1);
//! assert!(still[..100].iter().all(|&x| x) && still[100..].iter().all(|&x| !x));
//! ```

use nalgebra::{UnitQuaternion, Vector3};

use crate::nav::strapdown::{Method, Strapdown, level};
use crate::sensor::Sample;

/// The largest velocity excursion inside a still stretch, m/s.
pub const MAX_EXCURSION: f64 = 0.08;

/// Still stretches are judged in pieces of at most this long, s: a long rest's slow
/// accelerometer drift integrates to more than its motion would.
pub const PIECE: f64 = 2.0;

/// The velocity (m/s) a still stretch may be entered with after `seconds` of motion:
/// 0.15 m/s, and 0.05 m/s more per second for the drift of a free integration.
pub fn entry_tolerance(seconds: f64) -> f64 {
    0.15 + 0.05 * seconds
}

/// The velocity excursion of `s` taken as one rest, m/s: v(t) = Σ(f − g·ū)Δt with ū the
/// stretch's mean specific-force direction, less the straight line from its first to
/// its last value; the largest norm left.
pub fn excursion(s: &[Sample], g: f64) -> f64 {
    if s.len() < 3 {
        return 0.0;
    }
    let mean = s.iter().map(|x| x.f).sum::<Vector3<f64>>() / s.len() as f64;
    let up = mean.normalize() * g;
    let mut v = Vector3::zeros();
    let mut vs = Vec::with_capacity(s.len());
    vs.push(v);
    for k in 1..s.len() {
        let dt = s[k].t - s[k - 1].t;
        v += (0.5 * (s[k].f + s[k - 1].f) - up) * dt;
        vs.push(v);
    }
    let (t0, t1) = (s[0].t, s[s.len() - 1].t);
    let end = vs[vs.len() - 1];
    s.iter()
        .zip(&vs)
        .map(|(x, v)| (v - end * ((x.t - t0) / (t1 - t0).max(f64::MIN_POSITIVE))).norm())
        .fold(0.0, f64::max)
}

/// What a record looks like to the rest labelling.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Foot-mounted walking or running: strikes and swings.
    FootMounted,
    /// Anything gentler (a hand-moved sensor, a turntable, a cart).
    Other,
}

/// The kind of a record from its dynamics (see the module documentation).
pub fn kind_of(samples: &[Sample], g: f64) -> Kind {
    let n = samples.len().max(1) as f64;
    let strikes = samples
        .iter()
        .filter(|s| (s.f.norm() - g).abs() > g)
        .count() as f64;
    let swings = samples.iter().filter(|s| s.w.norm() > 2.0).count() as f64;
    if strikes / n > 0.02 && swings / n > 0.02 {
        Kind::FootMounted
    } else {
        Kind::Other
    }
}

/// Calls moving every stretch of `still` that is not at rest (see the module
/// documentation); returns how many stretches it dropped. `bias` (rad/s) is removed
/// from the rates of the entry check.
pub fn verify(samples: &[Sample], still: &mut [bool], g: f64, bias: Vector3<f64>) -> usize {
    let mut dropped = 0;
    let mut last_rest: Option<(usize, usize)> = None;
    let mut k = 0;
    while k < still.len() {
        if !still[k] {
            k += 1;
            continue;
        }
        let start = k;
        while k < still.len() && still[k] {
            k += 1;
        }
        let ok = at_rest(&samples[start..k], g)
            && last_rest.is_none_or(|prev| entered_at_rest(samples, prev, start, g, bias));
        if ok {
            last_rest = Some((start, k));
        } else {
            dropped += 1;
            still[start..k].iter_mut().for_each(|s| *s = false);
        }
    }
    dropped
}

/// The stretch's excursion, piece by piece, within [`MAX_EXCURSION`].
fn at_rest(s: &[Sample], g: f64) -> bool {
    let mut a = 0;
    while a < s.len() {
        let b = (a..s.len())
            .find(|&i| s[i].t - s[a].t > PIECE)
            .unwrap_or(s.len());
        if excursion(&s[a..b], g) > MAX_EXCURSION {
            return false;
        }
        a = b;
    }
    true
}

/// Whether the still stretch starting at `start` is entered at rest, integrating from
/// the end of the rest `prev` (levelled on its last samples).
fn entered_at_rest(
    samples: &[Sample],
    prev: (usize, usize),
    start: usize,
    g: f64,
    bias: Vector3<f64>,
) -> bool {
    let (a, b) = prev;
    let tail = &samples[a.max(b.saturating_sub(50))..b];
    let f = tail.iter().map(|s| s.f).sum::<Vector3<f64>>() / tail.len() as f64;
    let (roll, pitch) = level(&f);
    let q = UnitQuaternion::from_euler_angles(roll, pitch, 0.0);
    let mut nav = Strapdown::new(Method::Trapezoid, g, q, false);
    let offset = f - f.normalize() * g;
    for s in &samples[b - 1..=start] {
        nav.step(s.t, s.f - offset, s.w - bias);
    }
    let seconds = samples[start].t - samples[b - 1].t;
    nav.state().v.norm() <= entry_tolerance(seconds)
}
