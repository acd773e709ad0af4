//! Zero-velocity aided navigation (OpenShoe; Skog et al., "Zero-velocity detection —
//! an algorithm evaluation", IEEE TBME 2010): the error-state filter of [`super::eskf`]
//! propagated by every sample and corrected wherever the sample is labelled still by
//! pseudo-measurements — zero velocity, optionally zero angular rate, and optionally
//! the flat-floor height of gaitmap's level-walking update.

use nalgebra::{UnitQuaternion, Vector3};

use super::eskf::{Filter, Mat15, Nominal, ScalarUpdate, Transition, Vec15, idx};

/// One input sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// Specific force, sensor frame, m/s².
    pub f: Vector3<f64>,
    /// Angular rate, sensor frame, rad/s.
    pub w: Vector3<f64>,
    /// True where the sensor is at rest.
    pub still: bool,
    /// Another filter's attitude for this sample, taken as a measurement.
    pub attitude: Option<GivenAttitude>,
}

/// An attitude from another filter (imu-attitude's, say) with its uncertainty.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GivenAttitude {
    /// Sensor → navigation.
    pub q: UnitQuaternion<f64>,
    /// σ of each horizontal component of the attitude error (tilt), rad.
    pub tilt_sd: f64,
    /// σ of the heading error, rad.
    pub heading_sd: f64,
}

/// The pseudo-measurements applied at rest, with their standard deviations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aiding {
    /// Zero velocity, σ in m/s.
    pub zupt_sd: f64,
    /// Zero angular rate (the gyro reads its bias), σ in rad/s; `None` to skip.
    pub zaru_sd: Option<f64>,
    /// Flat floor: the height at a rest equals the previous rest's, σ in m; `None` to skip.
    pub level_sd: Option<f64>,
}

/// What one sample did to the filter, for the smoother.
#[derive(Debug, Clone, Copy)]
pub struct Step {
    /// The interval's transition (none for the first sample).
    pub transition: Option<Transition>,
    /// The correction the updates injected (zero without update).
    pub correction: Vec15,
}

/// The aided filter fed one sample at a time. Cloning it is a checkpoint: running the
/// clone over the same samples reproduces the same numbers bit for bit.
#[derive(Debug, Clone)]
pub struct Tracker {
    filter: Filter,
    aiding: Aiding,
    /// Height the flat-floor update holds a rest to, m.
    floor: f64,
    resting: bool,
}

impl Tracker {
    /// A tracker over `filter` with the given aiding.
    pub fn new(filter: Filter, aiding: Aiding) -> Tracker {
        let floor = filter.x.nav.p.z;
        Tracker {
            filter,
            aiding,
            floor,
            resting: false,
        }
    }

    /// The nominal state after the last sample.
    pub fn state(&self) -> &Nominal {
        &self.filter.x
    }

    /// The error covariance after the last sample.
    pub fn covariance(&self) -> &Mat15 {
        &self.filter.cov
    }

    /// Takes one sample: predicts, then applies the rest's pseudo-measurements.
    pub fn step(&mut self, s: &Sample) -> Step {
        self.step_logged(s, None)
    }

    /// [`Tracker::step`], appending the scalar updates it applied to `log` when given.
    pub fn step_logged(&mut self, s: &Sample, log: Option<&mut Vec<ScalarUpdate>>) -> Step {
        let transition = self.filter.predict(s.t, s.f, s.w);
        // Up to 10 rows: zero velocity, zero rate, height, attitude; no allocation per sample.
        let mut rows = [(0usize, 0.0f64, 0.0f64); 10];
        let mut n = 0;
        let mut push = |row: (usize, f64, f64)| {
            rows[n] = row;
            n += 1;
        };
        if let Some(given) = &s.attitude {
            // q_given = exp(δθ) ⊗ q_nominal, δθ in the navigation frame (Nominal::inject).
            let dtheta = (given.q * self.filter.x.nav.q.inverse()).scaled_axis();
            let var = [given.tilt_sd, given.tilt_sd, given.heading_sd].map(|v| v * v);
            for k in 0..3 {
                push((idx::TH + k, dtheta[k], var[k]));
            }
        }
        if s.still {
            let v = self.filter.x.nav.v;
            let zupt_var = self.aiding.zupt_sd * self.aiding.zupt_sd;
            for k in 0..3 {
                push((idx::V + k, -v[k], zupt_var));
            }
            if let (Some(sd), Some(w)) = (self.aiding.zaru_sd, self.filter.rate()) {
                for k in 0..3 {
                    // The gyro reads its bias: measured − nominal bias = the bias-free rate.
                    push((idx::BG + k, w[k], sd * sd));
                }
            }
            if let Some(sd) = self.aiding.level_sd {
                push((idx::P + 2, self.floor - self.filter.x.nav.p.z, sd * sd));
            }
        } else if self.resting {
            // A rest just ended: its height is the next rest's floor.
            self.floor = self.filter.x.nav.p.z;
        }
        let correction = if n > 0 {
            self.filter.observe(&rows[..n], log)
        } else {
            Vec15::zeros()
        };
        self.resting = s.still;
        Step {
            transition,
            correction,
        }
    }
}
