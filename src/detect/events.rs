//! Events of a labelled recording as a layered description: the still/moving
//! segmentation (the stillness detectors' labels), and within and across it rotations,
//! translations and taps, each with its parameters ([`describe`]).

use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use serde::Serialize;

use super::motion::{MotionOptions, Part, lever_arm, split};
use super::taps::{TapOptions, find_taps};
use super::vibration::{VibrationOptions, find_free_falls, find_vibrations};
use crate::attitude::vqf::{Vqf, VqfParams};
use crate::sensor::Sample;

/// What an event is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    /// At rest (a segment of the still/moving layer).
    Still,
    /// In motion (a segment of the still/moving layer).
    Moving,
    /// Turning about a point near the sensor, within a motion.
    Rotation,
    /// Carried, within a motion.
    Translation,
    /// Carried while turning steadily (a sensor on a turntable's long arm, a vehicle
    /// cornering): a translation whose net rotation is at least 45° at 30 °/s or more.
    Combined,
    /// A knock: a jump of the specific force within one sample.
    Tap,
    /// A tone above the body's frequencies (a phone buzzing, a motor).
    Vibration,
    /// The specific force near zero: falling.
    FreeFall,
}

impl Kind {
    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Still => "still",
            Kind::Moving => "moving",
            Kind::Rotation => "rotation",
            Kind::Translation => "translation",
            Kind::Combined => "combined",
            Kind::Tap => "tap",
            Kind::Vibration => "vibration",
            Kind::FreeFall => "free_fall",
        }
    }
}

/// One event and its parameters; None where a parameter does not apply to its kind.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Event {
    /// Start time (the first sample), s.
    pub start: f64,
    /// End time (the last sample), s.
    pub end: f64,
    /// Kind.
    pub kind: Kind,
    /// Largest free acceleration ‖q·a − g‖ (taps: largest |‖a‖ − g|), m/s².
    pub peak_acc: f64,
    /// RMS free acceleration, m/s².
    pub rms_acc: Option<f64>,
    /// Mean ‖ω‖ (gyro bias removed), rad/s.
    pub mean_rate: Option<f64>,
    /// Largest ‖ω‖, rad/s.
    pub peak_rate: Option<f64>,
    /// Angle turned, ∫‖ω‖dt, degrees.
    pub rotation_deg: Option<f64>,
    /// Principal axis of rotation (unit, sensor frame, the sign of the net rotation).
    pub axis: Option<[f64; 3]>,
    /// Translations between two rests: the distance travelled, m, from the free
    /// acceleration integrated with zero velocity at both rests.
    pub displacement: Option<f64>,
    /// Its σ from the accelerometer's white noise (the velocity error pinned to zero at
    /// both rests: σ = √3·σₐ√Δt·T^{3/2}/√12), m.
    pub displacement_sd: Option<f64>,
    /// Taps: the largest jump of ‖a‖ per second, m/s³.
    pub peak_jerk: Option<f64>,
    /// Vibration: the dominant frequency, Hz.
    pub frequency: Option<f64>,
    /// Vibration: the amplitude of that tone, m/s².
    pub amplitude: Option<f64>,
    /// Free fall: the height of a drop that long, g·T²/2, m.
    pub drop_height: Option<f64>,
}

/// Settings of [`describe`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Options {
    /// Taps.
    pub taps: TapOptions,
    /// Rotation or translation.
    pub motion: MotionOptions,
    /// Vibration and free fall.
    pub vibration: VibrationOptions,
}

/// Every event of a recording: `samples` with their still labels `still`, gravity `g`
/// (m/s²). Rows in time order, a segment before the events that start with it.
pub fn describe(samples: &[Sample], still: &[bool], g: f64, o: &Options) -> Vec<Event> {
    let n = samples.len().min(still.len());
    if n == 0 {
        return Vec::new();
    }
    let t: Vec<f64> = samples[..n].iter().map(|s| s.t).collect();
    let norm: Vec<f64> = samples[..n].iter().map(|s| s.f.norm()).collect();
    let dt = crate::sensor::mean_interval(&t).unwrap_or(0.0);
    let falls = find_free_falls(&t, &norm, g, &o.vibration);
    // The specific force drops by g within a sample at a fall's start and returns at
    // its end: those jumps are the fall, not taps.
    let taps: Vec<_> = find_taps(&t, &norm, g, &o.taps)
        .into_iter()
        .filter(|tap| {
            let near = |edge: usize| tap.first + 1 >= edge && tap.first <= edge + 1;
            !falls.iter().any(|&(a, b)| near(a) || near(b + 1))
        })
        .collect();
    let (mut a_free, w) = free_motion(&samples[..n], &t, g);
    let mut events: Vec<Event> = segments(&still[..n])
        .map(|(s, first, last)| {
            let kind = if s { Kind::Still } else { Kind::Moving };
            stretch(kind, &t, &a_free, &w, first, last)
        })
        .collect();
    for tap in &taps {
        events.push(Event {
            peak_jerk: Some(tap.peak_jerk),
            ..bare(Kind::Tap, t[tap.first], t[tap.last], tap.peak_acc)
        });
        // A knock is not motion: the sample before it stands in for it.
        let from = tap.first.saturating_sub(1);
        for k in tap.first..=(tap.last + 2).min(n - 1) {
            a_free[k] = a_free[from];
        }
    }
    for &(first, last) in &falls {
        let duration = t[last] - t[first] + dt;
        events.push(Event {
            drop_height: Some(0.5 * g * duration * duration),
            ..bare(
                Kind::FreeFall,
                t[first],
                t[last] + dt,
                norm[first..=last]
                    .iter()
                    .map(|v| (v - g).abs())
                    .fold(0.0, f64::max),
            )
        });
    }
    // A knock is broadband: it would hide a vibration's tone in its window, so the
    // samples around it are bridged by a straight line.
    let mut acc: Vec<[f64; 3]> = samples[..n].iter().map(|s| [s.f.x, s.f.y, s.f.z]).collect();
    // A fall's steps are broadband too: it is bridged the same way.
    let bridges = taps
        .iter()
        .map(|tap| (tap.first, tap.last))
        .chain(falls.iter().copied());
    for (first, last) in bridges {
        let (a, b) = (first.saturating_sub(2), (last + 2).min(n - 1));
        for k in a + 1..b {
            let f = (k - a) as f64 / (b - a) as f64;
            acc[k] = std::array::from_fn(|i| acc[a][i] + f * (acc[b][i] - acc[a][i]));
        }
    }
    for v in find_vibrations(&acc, dt, &o.vibration) {
        events.push(Event {
            frequency: Some(v.frequency),
            amplitude: Some(v.amplitude),
            ..bare(
                Kind::Vibration,
                t[v.first],
                t[v.last.min(n - 1)],
                v.amplitude,
            )
        });
    }
    let moving: Vec<bool> = still[..n].iter().map(|s| !s).collect();
    let r_eff = lever_arm(&t, &a_free, &w, o.motion.window);
    let bridged = zero_velocity_positions(&t, &a_free, &still[..n]);
    let sigma = displacement_sd_per_t32(&t, &samples[..n], &still[..n]);
    for (part, first, last) in split(&t, &moving, &r_eff, &o.motion) {
        let kind = match part {
            Part::Rotation => Kind::Rotation,
            Part::Translation if turns_steadily(&t, &w, first, last) => Kind::Combined,
            Part::Translation => Kind::Translation,
        };
        let mut e = stretch(kind, &t, &a_free, &w, first, last);
        if kind != Kind::Rotation
            && let Some(d) = bridged.displacement(first, last)
        {
            e.displacement = Some(d.norm());
            // The σ of the whole motion's bridge: an upper bound for a part of it.
            e.displacement_sd = sigma.map(|s| s * bridged.duration[first].unwrap_or(0.0).powf(1.5));
        }
        events.push(e);
    }
    events.sort_by(|a, b| a.start.total_cmp(&b.start).then(a.kind.cmp(&b.kind)));
    events
}

/// Net rotation of a combined motion: at least this angle (rad) …
const COMBINED_MIN_ANGLE: f64 = std::f64::consts::FRAC_PI_4;
/// … at this mean rate (rad/s, 30 °/s); a hand carrying a sensor wiggles it by far
/// more than it turns it (BROAD's translation trial: 3–7 °/s net).
const COMBINED_MIN_RATE: f64 = std::f64::consts::FRAC_PI_6;

/// True when samples `first..=last` turn by a net [`COMBINED_MIN_ANGLE`] or more at
/// [`COMBINED_MIN_RATE`] or more (the rate vector's integral, rad).
fn turns_steadily(t: &[f64], w: &[Vector3<f64>], first: usize, last: usize) -> bool {
    let net: Vector3<f64> = (first + 1..=last).map(|k| w[k] * (t[k] - t[k - 1])).sum();
    let duration = t[last] - t[first];
    let angle = net.norm();
    duration > 0.0 && angle >= COMBINED_MIN_ANGLE && angle / duration >= COMBINED_MIN_RATE
}

/// An event with only its span and peak acceleration (m/s²).
fn bare(kind: Kind, start: f64, end: f64, peak_acc: f64) -> Event {
    Event {
        start,
        end,
        kind,
        peak_acc,
        rms_acc: None,
        mean_rate: None,
        peak_rate: None,
        rotation_deg: None,
        axis: None,
        displacement: None,
        displacement_sd: None,
        peak_jerk: None,
        frequency: None,
        amplitude: None,
        drop_height: None,
    }
}

/// Runs of one label: (still, first index, last index).
fn segments(still: &[bool]) -> impl Iterator<Item = (bool, usize, usize)> + '_ {
    let mut k = 0;
    std::iter::from_fn(move || {
        let first = k;
        let s = *still.get(k)?;
        while k < still.len() && still[k] == s {
            k += 1;
        }
        Some((s, first, k - 1))
    })
}

/// The free acceleration q·a − g·z (navigation frame, m/s²) and the rate less the gyro
/// bias (rad/s) of every sample (times `t`, s), the attitude and bias from the VQF
/// filter started level on the first sample.
fn free_motion(samples: &[Sample], t: &[f64], g: f64) -> (Vec<Vector3<f64>>, Vec<Vector3<f64>>) {
    let n = samples.len();
    // One sample or no span: any interval will do, nothing is integrated.
    let ts = crate::sensor::mean_interval(t).unwrap_or(0.01);
    let q0: UnitQuaternion<f64> = crate::attitude::from_gravity(&samples[0].f);
    let mut filter = Vqf::new(ts, VqfParams::default(), q0);
    let mut last_t = samples[0].t - ts;
    let mut a_free = Vec::with_capacity(n);
    let mut rate = Vec::with_capacity(n);
    for s in samples {
        let dt = (s.t - last_t).max(0.0);
        last_t = s.t;
        filter.update(dt, &s.w, &s.f, None);
        a_free.push(filter.attitude() * s.f - Vector3::new(0.0, 0.0, g));
        rate.push(s.w - filter.bias());
    }
    (a_free, rate)
}

/// An event over samples `first..=last` with the free-acceleration and rate statistics.
fn stretch(
    kind: Kind,
    t: &[f64],
    a_free: &[Vector3<f64>],
    w: &[Vector3<f64>],
    first: usize,
    last: usize,
) -> Event {
    let (mut peak, mut sq, mut rate, mut peak_rate, mut angle) = (0.0f64, 0.0, 0.0, 0.0f64, 0.0);
    let mut net = Vector3::zeros();
    let mut spread = Matrix3::zeros();
    for k in first..=last {
        let dt = if k > first { t[k] - t[k - 1] } else { 0.0 };
        let a = a_free[k].norm();
        peak = peak.max(a);
        sq += a * a;
        let r = w[k].norm();
        rate += r;
        peak_rate = peak_rate.max(r);
        angle += r * dt;
        net += w[k] * dt;
        spread += w[k] * w[k].transpose() * dt;
    }
    let count = (last - first + 1) as f64;
    Event {
        rms_acc: Some((sq / count).sqrt()),
        mean_rate: Some(rate / count),
        peak_rate: Some(peak_rate),
        rotation_deg: Some(angle.to_degrees()),
        axis: Some(principal_axis(&spread, &net)),
        ..bare(kind, t[first], t[last], peak)
    }
}

/// The principal axis of ∫ωωᵀdt: a back-and-forth swing has no net rotation but one
/// axis; the sign follows the net rotation `net`; zero without any rotation.
fn principal_axis(spread: &Matrix3<f64>, net: &Vector3<f64>) -> [f64; 3] {
    let eig = spread.symmetric_eigen();
    let k = eig.eigenvalues.imax();
    if eig.eigenvalues[k] <= 0.0 {
        return [0.0; 3];
    }
    let mut axis: Vector3<f64> = eig.eigenvectors.column(k).into_owned();
    if axis.dot(net) < 0.0 {
        axis = -axis;
    }
    [axis.x, axis.y, axis.z]
}

/// Positions over the motions that have a rest on both sides, from their free
/// acceleration integrated with zero velocity at both rests (the velocity's drift
/// removed linearly in time).
struct Bridged {
    /// Per moving sample of such a motion: its position, m, from the rest before.
    position: Vec<Option<Vector3<f64>>>,
    /// Per moving sample of such a motion: the motion's position at the rest after, m.
    end: Vec<Option<Vector3<f64>>>,
    /// Per moving sample of such a motion: the motion's duration, rest to rest, s.
    duration: Vec<Option<f64>>,
}

impl Bridged {
    /// The displacement over samples `first..=last` of one motion: from the rest before
    /// when `first` starts the motion, to the rest after when `last` ends it.
    fn displacement(&self, first: usize, last: usize) -> Option<Vector3<f64>> {
        let starts = first == 0 || self.position[first - 1].is_none();
        let ends = self.position.get(last + 1).is_none_or(Option::is_none);
        let from = if starts {
            Vector3::zeros()
        } else {
            self.position[first - 1]?
        };
        let to = if ends {
            self.end[last]?
        } else {
            self.position[last + 1]?
        };
        self.position[first]?;
        Some(to - from)
    }
}

fn zero_velocity_positions(t: &[f64], a_free: &[Vector3<f64>], still: &[bool]) -> Bridged {
    let n = t.len();
    let mut out = Bridged {
        position: vec![None; n],
        end: vec![None; n],
        duration: vec![None; n],
    };
    for (s, first, last) in segments(still) {
        if s || first == 0 || last + 1 >= n {
            continue;
        }
        // From the last still sample to the first still one after.
        let (a, b) = (first - 1, last + 1);
        let mut v = vec![Vector3::zeros(); b - a + 1];
        for k in a + 1..=b {
            let dt = t[k] - t[k - 1];
            v[k - a] = v[k - a - 1] + (a_free[k] + a_free[k - 1]) * (0.5 * dt);
        }
        let duration = t[b] - t[a];
        let drift = |j: usize| v[b - a] * ((t[j] - t[a]) / duration);
        let mut pos = Vector3::zeros();
        for k in a + 1..=b {
            let dt = t[k] - t[k - 1];
            pos += (v[k - a - 1] - drift(k - 1) + v[k - a] - drift(k)) * (0.5 * dt);
            if k <= last {
                out.position[k] = Some(pos);
            }
        }
        for k in first..=last {
            out.end[k] = Some(pos);
            out.duration[k] = Some(duration);
        }
    }
    out
}

/// √3·σₐ√Δt/√12, the displacement σ per s^{3/2} of a motion pinned to zero velocity at
/// both ends (m/s^{3/2}), σₐ from successive differences of the still samples; None
/// without two successive still samples.
fn displacement_sd_per_t32(t: &[f64], samples: &[Sample], still: &[bool]) -> Option<f64> {
    let (mut sum, mut count) = (0.0, 0usize);
    for k in 1..samples.len() {
        if still[k] && still[k - 1] {
            sum += (samples[k].f - samples[k - 1].f).norm_squared();
            count += 1;
        }
    }
    let dt = crate::sensor::mean_interval(t)?;
    if count == 0 {
        return None;
    }
    let sigma_a = (sum / count as f64 / 6.0).sqrt();
    Some(3f64.sqrt() * sigma_a * dt.sqrt() / 12f64.sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn motions_either_side_of_a_one_sample_rest_keep_their_own_displacements() {
        // Two pushes of a(τ) = A sin(2πτ/T) along x, T = 0.5 s, each from rest to rest
        // (A T²/2π = 0.0398 m for A = 1), the rest between them one sample long.
        let dt = 0.01;
        let mut still = vec![true; 10];
        still.extend(vec![false; 50]);
        still.push(true);
        still.extend(vec![false; 50]);
        still.extend(vec![true; 10]);
        let t: Vec<f64> = (0..still.len()).map(|k| k as f64 * dt).collect();
        let push = |k: usize, start: usize| {
            let tau = (k as f64 - start as f64 + 1.0) * dt;
            Vector3::new((2.0 * std::f64::consts::PI * tau / 0.5).sin(), 0.0, 0.0)
        };
        let a: Vec<Vector3<f64>> = (0..still.len())
            .map(|k| match k {
                10..=59 => push(k, 10),
                61..=110 => push(k, 61),
                _ => Vector3::zeros(),
            })
            .collect();
        let bridged = zero_velocity_positions(&t, &a, &still);
        let expected = 0.5f64.powi(2) / (2.0 * std::f64::consts::PI);
        for (first, last) in [(10, 59), (61, 110)] {
            let d = bridged.displacement(first, last).unwrap();
            assert!(
                (d.x / expected - 1.0).abs() < 0.03,
                "{first}: {} m for {expected} m",
                d.x
            );
        }
        // A part of a motion: from its first sample to the middle.
        let half = bridged.displacement(10, 34).unwrap().x;
        assert!(half > 0.3 * expected && half < 0.7 * expected, "{half}");
    }
}
