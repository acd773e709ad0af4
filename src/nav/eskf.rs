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
        self.nav.q = rotation_of(&block(idx::TH)) * self.nav.q;
        self.nav.q.renormalize();
        self.ba += block(idx::BA);
        self.bg += block(idx::BG);
    }
}

/// exp(θ) as a unit quaternion for a rotation vector θ (rad). The corrections the
/// filter and smoother inject are small, and there cos(|θ|/2) and sin(|θ|/2)/|θ| come
/// from their series to h⁸ (h = |θ|/2 ≤ 0.05: the next terms are below 10⁻¹⁸), which
/// costs a tenth of libm's sincos; larger angles go to nalgebra's exact map.
#[inline]
fn rotation_of(theta: &Vector3<f64>) -> UnitQuaternion<f64> {
    let h2 = theta.norm_squared() * 0.25;
    if h2 > 0.0025 {
        return UnitQuaternion::from_scaled_axis(*theta);
    }
    let cos = 1.0 - h2 * (0.5 - h2 * (1.0 / 24.0 - h2 * (1.0 / 720.0 - h2 / 40320.0)));
    let sinc_half =
        0.5 * (1.0 - h2 * (1.0 / 6.0 - h2 * (1.0 / 120.0 - h2 * (1.0 / 5040.0 - h2 / 362880.0))));
    let v = theta * sinc_half;
    UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(cos, v.x, v.y, v.z))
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

    /// Φ c for one column `c` of 15, in place: E adds multiples of c's blocks (p from v
    /// first, then v from θ and bₐ, then θ from b_g, so each reads values not yet changed).
    #[inline(always)]
    fn apply(&self, c: &mut [f64]) {
        self.apply_to_p(c);
        let add_v = self.v_increment(c);
        let b = &self.minus_hr;
        let add_th: [f64; 3] =
            std::array::from_fn(|r| (0..3).fold(0.0, |acc, l| acc + b[(r, l)] * c[idx::BG + l]));
        for r in 0..3 {
            c[idx::V + r] += add_v[r];
            c[idx::TH + r] += add_th[r];
        }
    }

    /// The p rows of [`Transition::apply`]: p += h v.
    #[inline(always)]
    fn apply_to_p(&self, c: &mut [f64]) {
        for r in 0..3 {
            c[idx::P + r] += self.h * c[idx::V + r];
        }
    }

    /// What [`Transition::apply`] adds to the v rows: E[v, θ] θ + E[v, bₐ] bₐ.
    #[inline(always)]
    fn v_increment(&self, c: &[f64]) -> [f64; 3] {
        let (a, b) = (&self.v_th, &self.minus_hr);
        std::array::from_fn(|r| {
            (0..3).fold(0.0, |acc, l| {
                acc + a[(r, l)] * c[idx::TH + l] + b[(r, l)] * c[idx::BA + l]
            })
        })
    }

    /// Φᵀ c for one column `c` of 15, in place (b_g, bₐ and θ from the old v and θ first,
    /// then v from p).
    #[inline(always)]
    fn apply_transposed(&self, c: &mut [f64]) {
        let (h, a, b) = (self.h, &self.v_th, &self.minus_hr);
        let dot = |m: &Matrix3<f64>, col: usize, from: usize| {
            (0..3).fold(0.0, |acc, l| acc + m[(l, col)] * c[from + l])
        };
        let add_bg: [f64; 3] = std::array::from_fn(|r| dot(b, r, idx::TH));
        let add_ba: [f64; 3] = std::array::from_fn(|r| dot(b, r, idx::V));
        let add_th: [f64; 3] = std::array::from_fn(|r| dot(a, r, idx::V));
        for r in 0..3 {
            c[idx::BG + r] += add_bg[r];
            c[idx::BA + r] += add_ba[r];
            c[idx::TH + r] += add_th[r];
            c[idx::V + r] += h * c[idx::P + r];
        }
    }

    /// Φ M, from the blocks, column by column.
    pub fn times(&self, p: &Mat15) -> Mat15 {
        let mut m = *p;
        for c in m.as_mut_slice().chunks_exact_mut(N) {
            self.apply(c);
        }
        m
    }

    /// P ← Φ P Φᵀ in place for a symmetric P, exactly symmetric again.
    ///
    /// P is symmetric, so its row j is its column j: each of the rows of M = ΦP that
    /// Φ changes (p, v and θ) is a sum of P's columns, four lanes at a time, where
    /// applying Φ to each column would go three rows at a time. The rows go into the
    /// columns' upper parts; then MΦᵀ adds multiples of M's columns to the upper parts
    /// of its p, v and θ columns, and the lower triangle is the upper mirrored. Each
    /// element takes the terms, in the order, of applying Φ column by column
    /// (`propagate_by_columns` in the tests, which this equals bit for bit, at a third
    /// fewer instructions).
    pub fn propagate_in_place(&self, p: &mut Mat15) {
        super::wide::avx2(
            #[inline(always)]
            || self.propagate_kernel(p),
        );
    }

    #[inline(always)]
    fn propagate_kernel(&self, p: &mut Mat15) {
        let (h, a, b) = (self.h, &self.v_th, &self.minus_hr);
        let m = p.as_mut_slice();
        let col = |j: usize| -> [f64; N] {
            let mut c = [0.0; N];
            c.copy_from_slice(&m[j * N..(j + 1) * N]);
            c
        };
        // Rows 0..9 of M; rows v and θ only from column 3 on (their entries left of
        // it lie below the diagonal).
        let mut rows = [[0.0; N]; idx::BA];
        for r in 0..3 {
            let (pc, vc) = (col(idx::P + r), col(idx::V + r));
            for k in 0..N {
                rows[idx::P + r][k] = pc[k] + h * vc[k];
            }
        }
        for r in 0..3 {
            let mut acc = [0.0; N];
            for l in 0..3 {
                let (th, ba) = (col(idx::TH + l), col(idx::BA + l));
                for k in idx::V..N {
                    // Added one product at a time, as `v_increment` adds them.
                    acc[k] = acc[k] + a[(r, l)] * th[k] + b[(r, l)] * ba[k];
                }
            }
            let vc = col(idx::V + r);
            for k in idx::V..N {
                rows[idx::V + r][k] = vc[k] + acc[k];
            }
        }
        for r in 0..3 {
            let mut acc = [0.0; N];
            for l in 0..3 {
                let bg = col(idx::BG + l);
                for k in idx::V..N {
                    acc[k] += b[(r, l)] * bg[k];
                }
            }
            let thc = col(idx::TH + r);
            for k in idx::V..N {
                rows[idx::TH + r][k] = thc[k] + acc[k];
            }
        }
        // M's rows into the upper parts of the columns (what lies below the diagonal
        // there is mirrored over at the end), and their bias places, which MΦᵀ does
        // not change, into the lower parts of the first nine columns.
        for (k, c) in m.chunks_exact_mut(N).enumerate() {
            for (i, row) in rows.iter().enumerate() {
                c[i] = row[k];
            }
        }
        for (c, row) in m.chunks_exact_mut(N).zip(&rows) {
            c[idx::BA..].copy_from_slice(&row[idx::BA..]);
        }
        self.times_transposed_upper(m);
        // Columns 9.. are M's own, which are ΦPΦᵀ's (Φ is the identity there).
        mirror_upper(m, idx::BA, idx::BA);
    }

    /// M ← MΦᵀ in the upper parts of a column-major 15×15 `m`'s p, v and θ columns:
    /// multiples of M's columns added to them (in the order of `Transition::apply`, so
    /// each reads columns not yet changed).
    #[inline(always)]
    fn times_transposed_upper(&self, m: &mut [f64]) {
        let (h, a, b) = (self.h, &self.v_th, &self.minus_hr);
        for r in 0..3 {
            add_columns(m, idx::P + r, &[(idx::V + r, h)]);
        }
        for r in 0..3 {
            add_columns(
                m,
                idx::V + r,
                &[
                    (idx::TH, a[(r, 0)]),
                    (idx::TH + 1, a[(r, 1)]),
                    (idx::TH + 2, a[(r, 2)]),
                    (idx::BA, b[(r, 0)]),
                    (idx::BA + 1, b[(r, 1)]),
                    (idx::BA + 2, b[(r, 2)]),
                ],
            );
        }
        for r in 0..3 {
            add_columns(
                m,
                idx::TH + r,
                &[
                    (idx::BG, b[(r, 0)]),
                    (idx::BG + 1, b[(r, 1)]),
                    (idx::BG + 2, b[(r, 2)]),
                ],
            );
        }
    }

    /// Φ P Φᵀ of a symmetric P.
    pub fn propagate(&self, p: &Mat15) -> Mat15 {
        let mut m = *p;
        self.propagate_in_place(&mut m);
        m
    }

    /// Λ ← Φᵀ Λ Φ in place for a symmetric Λ (the smoother's adjoint covariance),
    /// exactly symmetric again: Φᵀ applied to Λ's columns gives M = ΦᵀΛ; then MΦ adds
    /// multiples of M's columns to the upper parts of its v, θ, bₐ and b_g columns (b_g,
    /// bₐ and θ first: they read the v and θ columns not yet changed), mirrored below.
    pub fn propagate_transposed_in_place(&self, l: &mut Mat15) {
        super::wide::avx2(
            #[inline(always)]
            || self.propagate_transposed_kernel(l),
        );
    }

    #[inline(always)]
    fn propagate_transposed_kernel(&self, l: &mut Mat15) {
        for c in l.as_mut_slice().chunks_exact_mut(N) {
            self.apply_transposed(c);
        }
        let m = l.as_mut_slice();
        let (h, a, b) = (self.h, &self.v_th, &self.minus_hr);
        let from = |block: usize, w: &Matrix3<f64>, c: usize| {
            [
                (block, w[(0, c)]),
                (block + 1, w[(1, c)]),
                (block + 2, w[(2, c)]),
            ]
        };
        for c in 0..3 {
            add_columns(m, idx::BG + c, &from(idx::TH, b, c));
        }
        for c in 0..3 {
            add_columns(m, idx::BA + c, &from(idx::V, b, c));
        }
        for c in 0..3 {
            add_columns(m, idx::TH + c, &from(idx::V, a, c));
        }
        for c in 0..3 {
            add_columns(m, idx::V + c, &[(idx::P + c, h)]);
        }
        mirror_upper(m, N, N);
    }

    /// Φᵀ y.
    pub fn transpose_times(&self, y: &Vec15) -> Vec15 {
        let mut z = *y;
        self.apply_transposed(z.as_mut_slice());
        z
    }
}

/// One scalar update of [`Filter::observe`] (H = eᵢᵀ), as the smoother replays it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScalarUpdate {
    /// The observed error-state component i.
    pub index: usize,
    /// Innovation variance s = P\[i,i\] + R.
    pub s: f64,
    /// Innovation: the residual less the correction earlier updates made to component i.
    pub innovation: f64,
    /// Kalman gain P\[:,i\] / s.
    pub gain: Vec15,
}

/// Rows 0..=`to` of column `to` of a column-major 15×15 `m` plus Σ w·(column `from`),
/// for each `(from, w)`; no `from` may be `to`. Only the upper triangle is formed: the
/// products this feeds are symmetric, and [`mirror_upper`] fills the rest.
#[inline(always)]
fn add_columns<const K: usize>(m: &mut [f64], to: usize, from: &[(usize, f64); K]) {
    let rows = to + 1;
    let mut sum = [0.0; N];
    sum[..rows].copy_from_slice(&m[to * N..to * N + rows]);
    for &(j, w) in from {
        for (s, x) in sum[..rows].iter_mut().zip(&m[j * N..j * N + rows]) {
            *s += w * x;
        }
    }
    m[to * N..to * N + rows].copy_from_slice(&sum[..rows]);
}

/// Column `i` of a 15×15 M (a copy; nalgebra's `column(i).into_owned()` goes through
/// its generic iterator constructor, ten times the cost).
#[inline(always)]
pub fn column_of(m: &Mat15, i: usize) -> Vec15 {
    let mut c = [0.0; N];
    c.copy_from_slice(&m.as_slice()[i * N..(i + 1) * N]);
    Vec15::from(c)
}

/// M x for a 15×15 M, as a sum of M's columns (four lanes at a time where the
/// caller is compiled for them; nalgebra's generic product is several times slower).
#[inline(always)]
pub fn times_vector(m: &Mat15, x: &Vec15) -> Vec15 {
    let mut out = [0.0; N];
    for (col, &w) in m.as_slice().chunks_exact(N).zip(x.as_slice()) {
        for (o, c) in out.iter_mut().zip(col) {
            *o += w * c;
        }
    }
    Vec15::from(out)
}

/// Copies the upper triangle of a column-major 15×15 `m` onto its lower one, in the
/// first `rows` rows of the first `columns` columns (the rest of the lower triangle is
/// already right), so a product known to be symmetric is exactly symmetric.
fn mirror_upper(m: &mut [f64], columns: usize, rows: usize) {
    for j in 0..columns {
        for i in j + 1..rows {
            m[j * N + i] = m[i * N + j];
        }
    }
}

/// P ← P − Σ g gᵀ over the first `K` of `g`, each element taking its terms in order.
/// Rows go in pieces of four, a piece per register in the AVX2 kernel (written as a
/// loop over rows, it was compiled to scalar code).
#[inline(always)]
fn downdate<const K: usize>(cov: &mut [f64], g: &[[f64; N]; FUSED]) {
    for (c, p) in cov.chunks_exact_mut(N).enumerate() {
        let gc: [f64; K] = std::array::from_fn(|k| g[k][c]);
        for (rows, p) in p.chunks_mut(4).enumerate() {
            let from = 4 * rows;
            let mut x = [0.0; 4];
            x[..p.len()].copy_from_slice(p);
            for k in 0..K {
                let mut gr = [0.0; 4];
                gr[..p.len()].copy_from_slice(&g[k][from..from + p.len()]);
                for l in 0..4 {
                    x[l] -= gr[l] * gc[k];
                }
            }
            let n = p.len();
            p.copy_from_slice(&x[..n]);
        }
    }
}

/// Scalar updates applied in one pass over the covariance (see `Filter::update_kernel`).
const FUSED: usize = 4;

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
        tr.propagate_in_place(&mut self.cov);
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
    /// then reset to zero. Each update applied is appended to `log` when given (the
    /// smoother replays them backwards).
    pub fn observe(
        &mut self,
        rows: &[(usize, f64, f64)],
        log: Option<&mut Vec<ScalarUpdate>>,
    ) -> Vec15 {
        let dx = super::wide::avx2(
            #[inline(always)]
            || self.update_kernel(rows, log),
        );
        self.x.inject(&dx);
        self.refresh_knots();
        dx
    }

    /// The updates of [`Filter::observe`] on the covariance: the correction δx.
    ///
    /// Each update is P ← P − g gᵀ with g = P[:,i]/√s, in turn. Up to [`FUSED`] of them
    /// share one pass over P: each g is found first from P's column less the earlier
    /// g's terms, then every element takes its terms in the same order as one update
    /// after another would: the same numbers, with one load and store of P instead of
    /// one per update.
    #[inline(always)]
    fn update_kernel(
        &mut self,
        rows: &[(usize, f64, f64)],
        mut log: Option<&mut Vec<ScalarUpdate>>,
    ) -> Vec15 {
        let mut dx = Vec15::zeros();
        for chunk in rows.chunks(FUSED) {
            let mut downdates = [[0.0; N]; FUSED];
            let mut used = 0;
            for &(i, residual, var) in chunk {
                let mut col = [0.0; N];
                col.copy_from_slice(&self.cov.as_slice()[i * N..(i + 1) * N]);
                for g in &downdates[..used] {
                    let gi = g[i];
                    for (c, gr) in col.iter_mut().zip(g) {
                        *c -= gr * gi;
                    }
                }
                let s = col[i] + var;
                if s <= 0.0 {
                    continue;
                }
                let col = Vec15::from(col);
                let inv_s = 1.0 / s;
                let gain: Vec15 = col * inv_s;
                let innovation = residual - dx[i];
                dx += gain * innovation;
                // g_r g_c is the same number at (r, c) and (c, r): P stays exactly
                // symmetric.
                downdates[used].copy_from_slice((col * inv_s.sqrt()).as_slice());
                used += 1;
                if let Some(log) = log.as_deref_mut() {
                    log.push(ScalarUpdate {
                        index: i,
                        s,
                        innovation,
                        gain,
                    });
                }
            }
            let cov = self.cov.as_mut_slice();
            match used {
                1 => downdate::<1>(cov, &downdates),
                2 => downdate::<2>(cov, &downdates),
                3 => downdate::<3>(cov, &downdates),
                4 => downdate::<4>(cov, &downdates),
                _ => {}
            }
        }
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
        let mut l = p;
        tr.propagate_transposed_in_place(&mut l);
        assert!((l - phi.transpose() * p * phi).abs().max() < 1e-13);
    }

    /// The propagation as it was first written: M = ΦP column by column, then MΦᵀ
    /// adding columns, the lower triangle mirrored.
    fn propagate_by_columns(tr: &Transition, p: &mut Mat15) {
        // M = ΦP is needed only where the second pass reads it: the upper parts of
        // the p, v and θ columns and all of rows p, v, θ in the others. So M's p
        // columns get only their p rows and its v columns their p and v rows; the
        // rest of those columns lies below the diagonal and is mirrored over.
        let (pv, rest) = p.as_mut_slice().split_at_mut(idx::TH * N);
        let (p_columns, v_columns) = pv.split_at_mut(idx::V * N);
        for c in p_columns.chunks_exact_mut(N) {
            tr.apply_to_p(c);
        }
        for c in v_columns.chunks_exact_mut(N) {
            tr.apply_to_p(c);
            let add_v = tr.v_increment(c);
            for r in 0..3 {
                c[idx::V + r] += add_v[r];
            }
        }
        for c in rest.chunks_exact_mut(N) {
            tr.apply(c);
        }
        let m = p.as_mut_slice();
        tr.times_transposed_upper(m);
        // Columns 9.. are M's own, which are ΦPΦᵀ's (Φ is the identity there).
        mirror_upper(m, idx::BA, N);
    }

    #[test]
    fn the_row_kernel_gives_the_column_kernel_bit_for_bit() {
        for seed in 0..20 {
            let (roll, pitch, yaw) = (0.3 * seed as f64, -0.2, 1.1 - 0.4 * seed as f64);
            let r = UnitQuaternion::from_euler_angles(roll, pitch, yaw)
                .to_rotation_matrix()
                .into_inner();
            let tr = Transition::new(0.005, &r, &Vector3::new(0.4, -1.2, 9.9 + seed as f64));
            let p = random_spd(seed);
            assert_eq!(p, p.transpose(), "the test needs an exactly symmetric P");
            let mut by_columns = p;
            propagate_by_columns(&tr, &mut by_columns);
            let by_rows = tr.propagate(&p);
            for (x, y) in by_rows.iter().zip(by_columns.iter()) {
                assert_eq!(x.to_bits(), y.to_bits(), "seed {seed}");
            }
        }
    }

    #[test]
    fn the_small_angle_series_is_the_exponential_map() {
        for &angle in &[0.0, 1e-9, 1e-4, 0.01, 0.0999, 0.1001, 0.5, 3.0] {
            let theta = Vector3::new(0.3, -0.8, 0.52).normalize() * angle;
            let exact = UnitQuaternion::from_scaled_axis(theta);
            let ours = rotation_of(&theta);
            assert!(
                (ours.coords - exact.coords).norm() < 4e-16,
                "{angle}: {ours:?} against {exact:?}"
            );
        }
    }

    /// A filter at rest, level, with covariance `p` and no process noise.
    fn at_rest_without_noise(p: Mat15) -> Filter {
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
        Filter::new(x, p, noise, 9.8)
    }

    /// Scalar updates one after another, each a full pass over P: the filter's
    /// arithmetic before its updates shared a pass.
    fn one_by_one(cov: &mut Mat15, rows: &[(usize, f64, f64)]) -> (Vec15, Vec<ScalarUpdate>) {
        let mut dx = Vec15::zeros();
        let mut log = Vec::new();
        for &(i, residual, var) in rows {
            let s = cov[(i, i)] + var;
            if s <= 0.0 {
                continue;
            }
            let col = column_of(cov, i);
            let inv_s = 1.0 / s;
            let gain: Vec15 = col * inv_s;
            let innovation = residual - dx[i];
            dx += gain * innovation;
            let g = col * inv_s.sqrt();
            for (c, p) in cov.as_mut_slice().chunks_exact_mut(N).enumerate() {
                for (p, gr) in p.iter_mut().zip(g.as_slice()) {
                    *p -= gr * g[c];
                }
            }
            log.push(ScalarUpdate {
                index: i,
                s,
                innovation,
                gain,
            });
        }
        (dx, log)
    }

    #[test]
    fn updates_sharing_a_pass_give_the_one_by_one_numbers() {
        // Three, six (two passes), one, and one skipped for a negative s.
        let cases: [&[(usize, f64, f64)]; 4] = [
            &[(3, 0.1, 0.01), (4, -0.2, 0.02), (5, 0.05, 0.03)],
            &[
                (3, 0.1, 0.01),
                (4, -0.2, 0.02),
                (5, 0.05, 0.03),
                (12, 0.01, 1e-4),
                (13, -0.02, 1e-4),
                (14, 0.003, 1e-4),
            ],
            &[(2, 0.4, 1e-5)],
            &[(3, 0.1, 0.01), (7, 0.2, -1e3), (8, -0.1, 0.02)],
        ];
        for (seed, rows) in cases.iter().enumerate() {
            let p = random_spd(10 + seed as u64);
            let mut f = at_rest_without_noise(p);
            let mut log = Vec::new();
            let dx = f.update_kernel(rows, Some(&mut log));
            let mut cov = p;
            let (dx_ref, log_ref) = one_by_one(&mut cov, rows);
            assert_eq!(dx, dx_ref, "case {seed}");
            assert_eq!(f.cov, cov, "case {seed}");
            assert_eq!(log, log_ref, "case {seed}");
            assert_eq!(
                log.len(),
                rows.len() - usize::from(seed == 3),
                "case {seed}"
            );
        }
    }

    #[test]
    fn a_scalar_sequence_equals_the_batch_update() {
        let p = random_spd(3);
        let mut f = at_rest_without_noise(p);
        let rows = [(3, 0.1, 0.01), (4, -0.2, 0.02), (5, 0.05, 0.03)];
        let dx = f.observe(&rows, None);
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
