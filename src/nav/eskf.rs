//! The error-state Kalman filter of strapdown navigation (the "indirect" filter of
//! Skog, Nilsson & Händel's OpenShoe; Solà, "Quaternion kinematics for the error-state
//! Kalman filter", 2017, §5 with a global attitude error).
//!
//! The nominal state — position, velocity, attitude, accelerometer and gyroscope bias —
//! is integrated by [`strapdown::advance`]; the 15 error states
//! δx = [δp, δv, δθ, δbₐ, δb_g] (m, m/s, rad, m/s², rad/s) carry the covariance.
//! The true attitude is exp(δθ) applied on the navigation side of the nominal one.
//! Error dynamics (first order over a sample interval h):
//! δp += h δv; δv += −h\[a\]× δθ − h R δbₐ; δθ += −h R δb_g; biases random walks, where
//! R is the nominal attitude and a = R(f − bₐ) the navigation-frame specific force.

use nalgebra::{Matrix3, SMatrix, SVector, UnitQuaternion, Vector3};

use super::strapdown::{self, Knot, State};

/// Number of error states.
pub const N: usize = 15;
/// A 15×15 matrix over the error state.
pub type Mat15 = SMatrix<f64, N, N>;
/// A vector over the error state.
pub type Vec15 = SVector<f64, N>;

/// First index of each error-state block.
pub mod idx {
    /// Position, m.
    pub const P: usize = 0;
    /// Velocity, m/s.
    pub const V: usize = 3;
    /// Attitude, rad.
    pub const TH: usize = 6;
    /// Accelerometer bias, m/s².
    pub const BA: usize = 9;
    /// Gyroscope bias, rad/s.
    pub const BG: usize = 12;
}

/// Noise densities of the process model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProcessNoise {
    /// Accelerometer white noise, m/s²/√Hz (velocity random walk).
    pub accel: f64,
    /// Gyroscope white noise, rad/s/√Hz (angle random walk).
    pub gyro: f64,
    /// Accelerometer bias random walk, m/s²/√s.
    pub accel_bias: f64,
    /// Gyroscope bias random walk, rad/s/√s.
    pub gyro_bias: f64,
}

/// The nominal state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nominal {
    /// Attitude, velocity, position.
    pub nav: State,
    /// Accelerometer bias, sensor frame, m/s².
    pub ba: Vector3<f64>,
    /// Gyroscope bias, sensor frame, rad/s.
    pub bg: Vector3<f64>,
}

impl Nominal {
    /// Adds an error-state correction: p, v and the biases additively, the attitude by
    /// q ← exp(δθ) ⊗ q.
    pub fn inject(&mut self, dx: &Vec15) {
        let block = |i: usize| Vector3::new(dx[i], dx[i + 1], dx[i + 2]);
        self.nav.p += block(idx::P);
        self.nav.v += block(idx::V);
        self.nav.q = UnitQuaternion::from_scaled_axis(block(idx::TH)) * self.nav.q;
        self.nav.q.renormalize();
        self.ba += block(idx::BA);
        self.bg += block(idx::BG);
    }
}

/// The state-transition matrix Φ = I + E of one interval, kept as its three non-zero
/// blocks of E so that ΦPΦᵀ and Φᵀy cost a fraction of dense products.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transition {
    /// The interval, s.
    pub h: f64,
    /// E\[v, θ\] = −h\[a\]×.
    pub v_th: Matrix3<f64>,
    /// E[v, bₐ] = E[θ, b_g] = −hR.
    pub minus_hr: Matrix3<f64>,
}

impl Transition {
    /// Φ over an interval `h` (s) at attitude `r` with navigation-frame specific force `a`.
    pub fn new(h: f64, r: &Matrix3<f64>, a: &Vector3<f64>) -> Transition {
        Transition {
            h,
            v_th: -a.cross_matrix() * h,
            minus_hr: -r * h,
        }
    }

    /// Φ as a dense matrix.
    pub fn matrix(&self) -> Mat15 {
        let mut phi = Mat15::identity();
        phi.fixed_view_mut::<3, 3>(idx::P, idx::V)
            .copy_from(&(Matrix3::identity() * self.h));
        phi.fixed_view_mut::<3, 3>(idx::V, idx::TH)
            .copy_from(&self.v_th);
        phi.fixed_view_mut::<3, 3>(idx::V, idx::BA)
            .copy_from(&self.minus_hr);
        phi.fixed_view_mut::<3, 3>(idx::TH, idx::BG)
            .copy_from(&self.minus_hr);
        phi
    }

    /// Φ M, from the blocks: E adds multiples of M's rows.
    pub fn times(&self, p: &Mat15) -> Mat15 {
        let mut m = *p;
        let rows = |i: usize| p.fixed_rows::<3>(i);
        let add_p = rows(idx::V) * self.h;
        let add_v = self.v_th * rows(idx::TH) + self.minus_hr * rows(idx::BA);
        let add_th = self.minus_hr * rows(idx::BG);
        m.fixed_rows_mut::<3>(idx::P).add_assign(&add_p);
        m.fixed_rows_mut::<3>(idx::V).add_assign(&add_v);
        m.fixed_rows_mut::<3>(idx::TH).add_assign(&add_th);
        m
    }

    /// Φ P Φᵀ, from the blocks: (ΦP) adds rows, then (ΦP)Φᵀ adds columns.
    pub fn propagate(&self, p: &Mat15) -> Mat15 {
        let m = self.times(p);
        let mut out = m;
        let cols = |i: usize| m.fixed_columns::<3>(i);
        let add_p = cols(idx::V) * self.h;
        let add_v =
            cols(idx::TH) * self.v_th.transpose() + cols(idx::BA) * self.minus_hr.transpose();
        let add_th = cols(idx::BG) * self.minus_hr.transpose();
        out.fixed_columns_mut::<3>(idx::P).add_assign(&add_p);
        out.fixed_columns_mut::<3>(idx::V).add_assign(&add_v);
        out.fixed_columns_mut::<3>(idx::TH).add_assign(&add_th);
        out
    }

    /// Φᵀ y.
    pub fn transpose_times(&self, y: &Vec15) -> Vec15 {
        let mut z = *y;
        let block = |i: usize| y.fixed_rows::<3>(i).into_owned();
        let (yp, yv, yth) = (block(idx::P), block(idx::V), block(idx::TH));
        z.fixed_rows_mut::<3>(idx::V).add_assign(&(yp * self.h));
        z.fixed_rows_mut::<3>(idx::TH)
            .add_assign(&(self.v_th.transpose() * yv));
        z.fixed_rows_mut::<3>(idx::BA)
            .add_assign(&(self.minus_hr.transpose() * yv));
        z.fixed_rows_mut::<3>(idx::BG)
            .add_assign(&(self.minus_hr.transpose() * yth));
        z
    }
}

use std::ops::AddAssign;

/// The filter: nominal state, error covariance and the last two samples.
#[derive(Debug, Clone)]
pub struct Filter {
    /// The nominal state.
    pub x: Nominal,
    /// The error-state covariance.
    pub cov: Mat15,
    noise: ProcessNoise,
    g: f64,
    /// The last two samples (raw specific force kept to re-derive a after updates).
    knots: [Option<Knot>; 2],
    last_f: Vector3<f64>,
}

impl Filter {
    /// A filter starting from `x` with covariance `cov`, gravity `g` (m/s²).
    pub fn new(x: Nominal, cov: Mat15, noise: ProcessNoise, g: f64) -> Filter {
        Filter {
            x,
            cov,
            noise,
            g,
            knots: [None, None],
            last_f: Vector3::zeros(),
        }
    }

    fn nav_acc(&self, q: &UnitQuaternion<f64>, f: &Vector3<f64>) -> Vector3<f64> {
        q * (f - self.x.ba) - Vector3::new(0.0, 0.0, self.g)
    }

    /// Propagates to the sample at `t` (s) with specific force `f` (m/s²) and rate `w`
    /// (rad/s), both uncorrected; returns the interval's transition (none for the
    /// first sample, which only starts the integration).
    pub fn predict(&mut self, t: f64, f: Vector3<f64>, w: Vector3<f64>) -> Option<Transition> {
        let w = w - self.x.bg;
        let Some(last) = self.knots[1] else {
            let a = self.nav_acc(&self.x.nav.q, &f);
            self.knots[1] = Some(Knot { t, w, a });
            self.last_f = f;
            return None;
        };
        let ba = self.x.ba;
        let g = Vector3::new(0.0, 0.0, self.g);
        let acc = |q: &UnitQuaternion<f64>, f: &Vector3<f64>| q * (f - ba) - g;
        let knot = strapdown::advance(
            &mut self.x.nav,
            self.knots[0].as_ref(),
            &last,
            t,
            w,
            &f,
            acc,
        );
        self.knots = [Some(last), Some(knot)];
        self.last_f = f;
        let r = self.x.nav.q.to_rotation_matrix().into_inner();
        let tr = Transition::new(knot.t - last.t, &r, &(knot.a + g));
        self.cov = tr.propagate(&self.cov);
        let h = tr.h;
        let n = &self.noise;
        for (i, q) in [
            (idx::V, n.accel * n.accel * h),
            (idx::TH, n.gyro * n.gyro * h),
            (idx::BA, n.accel_bias * n.accel_bias * h),
            (idx::BG, n.gyro_bias * n.gyro_bias * h),
        ] {
            for k in i..i + 3 {
                self.cov[(k, k)] += q;
            }
        }
        Some(tr)
    }

    /// Sequential scalar updates of direct observations of error-state components:
    /// each `(index, residual, variance)` says that the measured value minus the
    /// nominal one is `residual` with noise `variance`. Exact for independent noises
    /// (diagonal R). Returns the correction δx, already injected; the error state is
    /// then reset to zero.
    pub fn observe(&mut self, rows: &[(usize, f64, f64)]) -> Vec15 {
        let mut dx = Vec15::zeros();
        for &(i, residual, var) in rows {
            let s = self.cov[(i, i)] + var;
            if s <= 0.0 {
                continue;
            }
            let k: Vec15 = self.cov.column(i) / s;
            dx += k * (residual - dx[i]);
            self.cov -= k * k.transpose() * s;
        }
        self.cov = (self.cov + self.cov.transpose()) * 0.5;
        self.x.inject(&dx);
        self.refresh_knots();
        dx
    }

    /// After an update the stored accelerations no longer match the state: restart the
    /// interpolation from the newest sample with the corrected attitude and bias.
    fn refresh_knots(&mut self) {
        if let Some(k) = self.knots[1] {
            let a = self.nav_acc(&self.x.nav.q, &self.last_f);
            self.knots = [None, Some(Knot { a, ..k })];
        }
    }

    /// The bias-free rate of the newest sample, rad/s.
    pub fn rate(&self) -> Option<Vector3<f64>> {
        self.knots[1].map(|k| k.w)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn random_spd(seed: u64) -> Mat15 {
        let mut x = seed;
        let mut next = || {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (x >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let a = Mat15::from_fn(|_, _| next());
        a * a.transpose() + Mat15::identity() * 0.1
    }

    #[test]
    fn the_block_products_equal_the_dense_ones() {
        let r = UnitQuaternion::from_euler_angles(0.3, -0.2, 1.1)
            .to_rotation_matrix()
            .into_inner();
        let tr = Transition::new(0.005, &r, &Vector3::new(0.4, -1.2, 9.9));
        let phi = tr.matrix();
        let p = random_spd(7);
        let dense = phi * p * phi.transpose();
        assert!((tr.propagate(&p) - dense).abs().max() < 1e-13);
        assert!((tr.times(&p) - phi * p).abs().max() < 1e-14);
        let y = p.column(3).into_owned();
        assert!((tr.transpose_times(&y) - phi.transpose() * y).abs().max() < 1e-14);
    }

    #[test]
    fn a_scalar_sequence_equals_the_batch_update() {
        let p = random_spd(3);
        let x = Nominal {
            nav: State::at_rest(UnitQuaternion::identity()),
            ba: Vector3::zeros(),
            bg: Vector3::zeros(),
        };
        let noise = ProcessNoise {
            accel: 0.0,
            gyro: 0.0,
            accel_bias: 0.0,
            gyro_bias: 0.0,
        };
        let mut f = Filter::new(x, p, noise, 9.8);
        let rows = [(3, 0.1, 0.01), (4, -0.2, 0.02), (5, 0.05, 0.03)];
        let dx = f.observe(&rows);
        // Batch: H selects 3..6, R = diag.
        let h = SMatrix::<f64, 3, N>::from_fn(|r, c| if c == 3 + r { 1.0 } else { 0.0 });
        let rm = Matrix3::from_diagonal(&Vector3::new(0.01, 0.02, 0.03));
        let s = h * p * h.transpose() + rm;
        let k = p * h.transpose() * s.try_inverse().unwrap();
        let batch = k * Vector3::new(0.1, -0.2, 0.05);
        let cov = (Mat15::identity() - k * h) * p;
        assert!((dx - batch).abs().max() < 1e-12);
        assert!((f.cov - cov).abs().max() < 1e-12);
    }
}
