//! Segmentation of a labelled recording into events, with the parameters of each.

use nalgebra::{Matrix3, Vector3};
use serde::Serialize;

/// What an event is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    /// At rest.
    Still,
    /// Translation, or motion of both kinds.
    Moving,
    /// Turning with little dynamic acceleration (rotation dominant).
    Rotating,
    /// A short spike of acceleration.
    Impact,
}

impl Kind {
    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Still => "still",
            Kind::Moving => "moving",
            Kind::Rotating => "rotating",
            Kind::Impact => "impact",
        }
    }
}

/// One event and its measured parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Event {
    /// Start time, s.
    pub start: f64,
    /// End time (time of the last sample), s.
    pub end: f64,
    /// Kind.
    pub kind: Kind,
    /// Largest |‖a‖ − g|, m/s².
    pub peak_acc: f64,
    /// RMS of ‖a‖ − g, m/s².
    pub rms_acc: f64,
    /// Mean ‖ω‖, rad/s.
    pub mean_rate: f64,
    /// Angle turned, ∫‖ω‖dt, degrees.
    pub rotation_deg: f64,
    /// Principal axis of rotation (unit, sensor frame; the sign of the net rotation),
    /// zero when there is none.
    pub axis: [f64; 3],
}

/// Above this angle with RMS dynamic acceleration below [`ROTATING_MAX_RMS`], a motion
/// is rotating.
pub const ROTATING_MIN_DEG: f64 = 30.0;
/// m/s².
pub const ROTATING_MAX_RMS: f64 = 1.0;
/// A motion shorter than this (s) whose peak exceeds [`IMPACT_MIN_PEAK`] is an impact.
pub const IMPACT_MAX_DURATION: f64 = 0.1;
/// m/s² (2 g).
pub const IMPACT_MIN_PEAK: f64 = 19.6;

/// Accumulates samples into the current event and closes it when the label changes.
#[derive(Debug, Clone)]
pub struct Segmenter {
    g: f64,
    current: Option<(bool, Acc)>,
}

#[derive(Debug, Clone, Copy)]
struct Acc {
    start: f64,
    last: f64,
    n: usize,
    peak: f64,
    sq: f64,
    rate: f64,
    angle: f64,
    axis: Vector3<f64>,
    spread: Matrix3<f64>,
}

impl Segmenter {
    /// A segmenter for gravity `g`.
    pub fn new(g: f64) -> Self {
        Segmenter { g, current: None }
    }

    /// Adds a sample; returns the event that the sample closed, if any.
    pub fn push(
        &mut self,
        t: f64,
        still: bool,
        acc: Vector3<f64>,
        gyro: Vector3<f64>,
    ) -> Option<Event> {
        let closed = match &self.current {
            Some((s, _)) if *s != still => self.finish(),
            _ => None,
        };
        let dyn_acc = acc.norm() - self.g;
        let entry = self.current.get_or_insert((
            still,
            Acc {
                start: t,
                last: t,
                n: 0,
                peak: 0.0,
                sq: 0.0,
                rate: 0.0,
                angle: 0.0,
                axis: Vector3::zeros(),
                spread: Matrix3::zeros(),
            },
        ));
        let a = &mut entry.1;
        let dt = (t - a.last).max(0.0);
        a.last = t;
        a.n += 1;
        a.peak = a.peak.max(dyn_acc.abs());
        a.sq += dyn_acc * dyn_acc;
        a.rate += gyro.norm();
        a.angle += gyro.norm() * dt;
        a.axis += gyro * dt;
        a.spread += gyro * gyro.transpose() * dt;
        closed
    }

    /// Closes the current event (at the end of the input).
    pub fn finish(&mut self) -> Option<Event> {
        let (still, a) = self.current.take()?;
        let duration = a.last - a.start;
        let rms = (a.sq / a.n as f64).sqrt();
        let rotation_deg = a.angle.to_degrees();
        let kind = if still {
            Kind::Still
        } else if duration < IMPACT_MAX_DURATION && a.peak > IMPACT_MIN_PEAK {
            Kind::Impact
        } else if rotation_deg >= ROTATING_MIN_DEG && rms < ROTATING_MAX_RMS {
            Kind::Rotating
        } else {
            Kind::Moving
        };
        // The principal axis of ωωᵀ: a back-and-forth swing has no net rotation but one
        // axis; the sign follows the net rotation.
        let eig = a.spread.symmetric_eigen();
        let k = eig.eigenvalues.imax();
        let mut axis: Vector3<f64> = eig.eigenvectors.column(k).into_owned();
        if axis.dot(&a.axis) < 0.0 {
            axis = -axis;
        }
        if eig.eigenvalues[k] <= 0.0 {
            axis = Vector3::zeros();
        }
        Some(Event {
            start: a.start,
            end: a.last,
            kind,
            peak_acc: a.peak,
            rms_acc: rms,
            mean_rate: a.rate / a.n as f64,
            rotation_deg,
            axis: [axis[0], axis[1], axis[2]],
        })
    }
}
