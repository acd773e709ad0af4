//! Zero-velocity detectors over a sliding window (Skog, Händel, Nilsson & Rantakokko,
//! "Zero-velocity detection — an algorithm evaluation", IEEE TBME 2010), computed in
//! O(1) per sample from running sums, and their distributions when the sensor is still.

use nalgebra::{UnitQuaternion, Vector3};

use crate::noise::special::chi2_quantile;

/// The test statistics.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[serde(rename_all = "lowercase")]
pub enum Detector {
    /// SHOE: T = (1/W) Σ [‖yᵃ − g ȳᵃ/‖ȳᵃ‖‖²/σₐ² + ‖yᵍ‖²/σ_g²].
    Glrt,
    /// Acceleration moving variance: (1/(σₐ² W)) Σ ‖yᵃ − ȳᵃ‖².
    Mv,
    /// Acceleration magnitude: (1/(σₐ² W)) Σ (‖yᵃ‖ − g)².
    Mag,
    /// Angular-rate energy: (1/(σ_g² W)) Σ ‖yᵍ‖².
    Are,
    /// GLRT against the gravity direction carried by the gyro from the last rest.
    Aided,
}

impl Detector {
    /// Degrees of freedom of W·T under white Gaussian noise at rest: the terms are
    /// squares of unit normals, less one per estimated quantity — mv 3(W−1) (the window
    /// mean), mag W (the along-gravity noise), are 3W, glrt 6W − 2 (the mean direction
    /// takes two), aided 6W (the direction is given).
    pub fn dof(self, w: usize) -> f64 {
        let w = w as f64;
        match self {
            Detector::Glrt => 6.0 * w - 2.0,
            Detector::Mv => 3.0 * (w - 1.0),
            Detector::Mag => w,
            Detector::Are => 3.0 * w,
            Detector::Aided => 6.0 * w,
        }
    }

    /// The threshold γ with P(T > γ | still) = `pfa`: χ²_{1−pfa}(dof)/W.
    pub fn threshold_for_pfa(self, w: usize, pfa: f64) -> f64 {
        chi2_quantile(1.0 - pfa, self.dof(w)) / w as f64
    }
}

/// Per-sample quantities the window sums.
#[derive(Debug, Clone, Copy, Default)]
struct Terms {
    acc: Vector3<f64>,
    acc_sq: f64,
    mag: f64,
    gyro_sq: f64,
    aided: f64,
}

/// A centred-window detector fed one sample at a time; the statistic of sample k is
/// known once sample k + W/2 has been read.
pub struct Window {
    detector: Detector,
    w: usize,
    g: f64,
    inv_var_a: f64,
    inv_var_g: f64,
    terms: std::collections::VecDeque<Terms>,
    sum: Terms,
    /// Gravity direction in the sensor frame carried by the gyro (aided).
    up: Vector3<f64>,
}

impl Window {
    /// A detector over windows of `w` samples with noise σₐ, σ_g and gravity `g`.
    pub fn new(
        detector: Detector,
        w: usize,
        sigma_a: f64,
        sigma_g: f64,
        g: f64,
        up: Vector3<f64>,
    ) -> Window {
        Window {
            detector,
            w: w.max(1),
            g,
            inv_var_a: 1.0 / (sigma_a * sigma_a),
            inv_var_g: 1.0 / (sigma_g * sigma_g),
            terms: std::collections::VecDeque::with_capacity(w + 1),
            sum: Terms::default(),
            up: up.normalize(),
        }
    }

    /// Re-levels the carried gravity direction (at a detected rest).
    pub fn relevel(&mut self, up: Vector3<f64>) {
        if up.norm() > 0.0 {
            self.up = up.normalize();
        }
    }

    /// The mean specific force of the current window.
    pub fn mean_acc(&self) -> Vector3<f64> {
        self.sum.acc / self.terms.len().max(1) as f64
    }

    /// Adds a sample (bias-free rate `gyro`, interval `dt` to the previous one); returns
    /// the statistic of the window's centre once the window is full.
    pub fn push(&mut self, acc: Vector3<f64>, gyro: Vector3<f64>, dt: f64) -> Option<f64> {
        if self.detector == Detector::Aided && dt > 0.0 {
            // Body-frame gravity turns opposite to the body: u ← R(ω dt)ᵀ u.
            self.up =
                UnitQuaternion::from_scaled_axis(gyro * dt).inverse_transform_vector(&self.up);
        }
        let term = Terms {
            acc,
            acc_sq: acc.norm_squared(),
            mag: (acc.norm() - self.g).powi(2),
            gyro_sq: gyro.norm_squared(),
            aided: (acc - self.up * self.g).norm_squared(),
        };
        self.add(term, 1.0);
        self.terms.push_back(term);
        if self.terms.len() > self.w {
            let old = self.terms.pop_front().expect("non-empty");
            self.add(old, -1.0);
        }
        (self.terms.len() == self.w).then(|| self.statistic())
    }

    fn add(&mut self, t: Terms, sign: f64) {
        self.sum.acc += t.acc * sign;
        self.sum.acc_sq += t.acc_sq * sign;
        self.sum.mag += t.mag * sign;
        self.sum.gyro_sq += t.gyro_sq * sign;
        self.sum.aided += t.aided * sign;
    }

    /// T over the current window.
    pub fn statistic(&self) -> f64 {
        let w = self.terms.len().max(1) as f64;
        let s = &self.sum;
        let t = match self.detector {
            // Σ‖y − g ū‖² = Σ‖y‖² − 2g‖Σy‖ + W g², with ū = Σy/‖Σy‖.
            Detector::Glrt => {
                (s.acc_sq - 2.0 * self.g * s.acc.norm() + w * self.g * self.g) * self.inv_var_a
                    + s.gyro_sq * self.inv_var_g
            }
            Detector::Mv => (s.acc_sq - s.acc.norm_squared() / w) * self.inv_var_a,
            Detector::Mag => s.mag * self.inv_var_a,
            Detector::Are => s.gyro_sq * self.inv_var_g,
            Detector::Aided => s.aided * self.inv_var_a + s.gyro_sq * self.inv_var_g,
        };
        (t / w).max(0.0)
    }
}
