//! Least-squares polynomials in real sample times: the block-wise ML estimators of the
//! thesis (3.3.2–3.3.4; x = Hθ + w with AWGN, θ̂ = (HᵀH)⁻¹Hᵀx, eq. 2.23 with C = σ²I)
//! and their Cramér–Rao bounds.

use std::collections::VecDeque;
use std::rc::Rc;

use nalgebra::{DMatrix, DVector};

/// A fit design over given times: θ̂ = (HᵀH)⁻¹Hᵀx, with HᵀH built from the power sums
/// of the times, and the row h(t) that evaluates the fitted polynomial; times are
/// shifted to the block's start and scaled by its span, which keeps HᵀH well
/// conditioned (the thesis shifts to zero, 3.3.4).
#[derive(Debug, Clone)]
pub struct Design {
    t0: f64,
    scale: f64,
    shape: Rc<Shape>,
}

/// What a design owes to the pattern of its times alone (not their origin or span):
/// shared by every block whose scaled times match, see [`DesignCache`].
#[derive(Debug)]
struct Shape {
    degree: usize,
    /// Scaled times of the samples.
    tau: Vec<f64>,
    /// (HᵀH)⁻¹, in scaled time.
    inverse: DMatrix<f64>,
    /// The same, row-major in a fixed array, for allocation-free fits.
    inv: [[f64; MAX_COEFFS]; MAX_COEFFS],
    /// The smoothing matrix H(HᵀH)⁻¹Hᵀ (n × n, row-major), once asked for.
    smoother: std::cell::OnceCell<Vec<f64>>,
}

/// Highest polynomial degree a [`Design`] supports, plus one.
pub const MAX_COEFFS: usize = 6;

/// Fitted coefficients (in scaled time); only the first degree + 1 are used.
pub type Coeffs = [f64; MAX_COEFFS];

/// The origin, span and degree of a design over times `t` (the degree reduced to
/// `t.len() − 1` when there are too few points: a short last block).
fn frame(t: &[f64], degree: usize) -> (f64, f64, usize) {
    let n = t.len().max(1);
    let degree = degree.min(n - 1).min(MAX_COEFFS - 1);
    let t0 = t[0];
    let span = t[t.len() - 1] - t0;
    (t0, if span > 0.0 { span } else { 1.0 }, degree)
}

impl Shape {
    fn new(tau: Vec<f64>, degree: usize) -> Shape {
        let mut shape = Shape {
            degree,
            tau,
            inverse: DMatrix::zeros(0, 0),
            inv: [[0.0; MAX_COEFFS]; MAX_COEFFS],
            smoother: std::cell::OnceCell::new(),
        };
        shape.factor();
        shape
    }

    /// The same shape over new times `t` (origin `t0`, span `scale`), in the buffers
    /// of this one.
    fn refill(&mut self, t: &[f64], t0: f64, scale: f64, degree: usize) {
        self.degree = degree;
        self.tau.clear();
        self.tau.extend(t.iter().map(|x| (x - t0) / scale));
        self.smoother = std::cell::OnceCell::new();
        self.factor();
    }

    /// (HᵀH)⁻¹ over the scaled times.
    fn factor(&mut self) {
        let degree = self.degree;
        let mut sums = [0.0; 2 * MAX_COEFFS - 1];
        for &x in &self.tau {
            let mut p = 1.0;
            for s in sums.iter_mut().take(2 * degree + 1) {
                *s += p;
                p *= x;
            }
        }
        let hth = DMatrix::from_fn(degree + 1, degree + 1, |i, j| sums[i + j]);
        self.inverse = hth
            .try_inverse()
            .unwrap_or_else(|| DMatrix::identity(degree + 1, degree + 1));
        self.inv = [[0.0; MAX_COEFFS]; MAX_COEFFS];
        for (i, row) in self.inv.iter_mut().enumerate().take(degree + 1) {
            for (j, v) in row.iter_mut().enumerate().take(degree + 1) {
                *v = self.inverse[(i, j)];
            }
        }
    }

    /// W = H(HᵀH)⁻¹Hᵀ: the fitted values at the design's times are W x.
    fn smoother(&self) -> &[f64] {
        self.smoother.get_or_init(|| {
            let n = self.tau.len();
            let d = self.degree + 1;
            let h = |tau: f64| {
                let mut row = [0.0; MAX_COEFFS];
                let mut p = 1.0;
                for r in row.iter_mut().take(d) {
                    *r = p;
                    p *= tau;
                }
                row
            };
            let mut w = vec![0.0; n * n];
            for (i, &ti) in self.tau.iter().enumerate() {
                let hi = h(ti);
                // g = (HᵀH)⁻¹ h(τ_i); W_ij = g · h(τ_j).
                let mut g = [0.0; MAX_COEFFS];
                for (gk, row) in g.iter_mut().zip(&self.inv).take(d) {
                    *gk = row.iter().zip(&hi).take(d).map(|(a, b)| a * b).sum();
                }
                for (j, &tj) in self.tau.iter().enumerate() {
                    w[i * n + j] = g.iter().zip(&h(tj)).take(d).map(|(a, b)| a * b).sum();
                }
            }
            w
        })
    }
}

/// Horner's rule: c₀ + τ(c₁ + τ(c₂ + …)), from 0.
#[inline(always)]
fn horner(c: &[f64], tau: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, c| acc * tau + c)
}

/// The first of `columns` when they are neighbours in order (k, k + 1, …).
pub fn first_of_neighbours(columns: &[usize]) -> Option<usize> {
    let first = *columns.first()?;
    columns
        .iter()
        .enumerate()
        .all(|(j, &k)| k == first + j)
        .then_some(first)
}

/// Designs by the pattern of their scaled times: blocks whose scaled times agree to
/// [`PATTERN_TOLERANCE`] share one factorised HᵀH. On a steady clock every block has
/// the same pattern, so a record's designs are built once instead of once a block.
#[derive(Debug, Default)]
pub struct DesignCache {
    entries: VecDeque<(Vec<i64>, Rc<Shape>)>,
    key: Vec<i64>,
    /// The newest entry's key past its degree, as floats (see [`DesignCache::design`]).
    newest: Vec<f64>,
}

/// Scaled times closer than this are one pattern (a fraction of the block's span: on
/// a 25 ms block, 25 ps — far below any clock's jitter, above the rounding of times
/// near 10⁴ s).
pub const PATTERN_TOLERANCE: f64 = 1e-9;

/// 1.5·2⁵²: adding and taking it away rounds |v| < 2⁵¹ to the nearest integer (ties
/// to even), in hardware (`f64::round` is a software routine on baseline x86-64, a
/// fifth of a block's key).
const SHIFT: f64 = 6_755_399_441_055_744.0;

/// Below 2⁵¹ in magnitude, [`SHIFT`] rounds exactly.
const SHIFT_EXACT: f64 = 2_251_799_813_685_248.0;

/// `v` rounded to the nearest integer (ties to even) for |v| < 2⁵¹; beyond, truncated.
#[inline]
fn nearest_integer(v: f64) -> i64 {
    if v.abs() < SHIFT_EXACT {
        ((v + SHIFT) - SHIFT) as i64
    } else {
        v as i64
    }
}

/// Whether every `(x − t0)·per_unit` of `t` rounds to its key in `keys`, each below
/// 2⁵¹ in magnitude: then it is [`nearest_integer`]'s key, exactly (a key that far
/// from any float misses, and so does a time scaled past 2⁵¹, for the exact look).
/// No early exit and no conversion to integers, so the loop runs two lanes at a time:
/// a sliding window (Savitzky–Golay) asks once a row.
#[inline]
fn same_keys(keys: &[f64], t: &[f64], t0: f64, per_unit: f64) -> bool {
    keys.len() == t.len()
        && keys.iter().zip(t).fold(true, |same, (&k, &x)| {
            let v = (x - t0) * per_unit;
            same & (v.abs() < SHIFT_EXACT) & ((v + SHIFT) - SHIFT == k)
        })
}

/// Patterns a [`DesignCache`] keeps.
const CACHED_PATTERNS: usize = 16;

impl DesignCache {
    /// The design of a degree-`degree` polynomial over times `t`, from the cache when
    /// a block with the same pattern was seen.
    pub fn design(&mut self, t: &[f64], degree: usize) -> Design {
        let (t0, scale, degree) = frame(t, degree);
        let per_unit = 1.0 / (scale * PATTERN_TOLERANCE);
        let key_of = |x: &f64| nearest_integer((x - t0) * per_unit);
        // The newest pattern again (a steady clock's every block), told without
        // writing the key down.
        if let Some((key, shape)) = self.entries.back()
            && key[0] == degree as i64
            && same_keys(&self.newest, t, t0, per_unit)
        {
            return Design {
                t0,
                scale,
                shape: Rc::clone(shape),
            };
        }
        self.key.clear();
        self.key.push(degree as i64);
        self.key.extend(t.iter().map(key_of));
        // Newest first: a clock's pattern comes in runs. The keys are distinct, so the
        // order changes only how soon the one match is found.
        if let Some((_, shape)) = self.entries.iter().rev().find(|(k, _)| *k == self.key) {
            return Design {
                t0,
                scale,
                shape: Rc::clone(shape),
            };
        }
        // A full cache gives up its oldest pattern; its buffers serve the new one when
        // no design holds it any more (a jittery clock misses on most blocks).
        let evicted = if self.entries.len() >= CACHED_PATTERNS {
            self.entries.pop_front()
        } else {
            None
        };
        let reused = evicted.and_then(|(mut key, mut shape)| {
            Rc::get_mut(&mut shape)?.refill(t, t0, scale, degree);
            // The new key into the entry; the old one stays as the next call's scratch.
            std::mem::swap(&mut key, &mut self.key);
            Some((key, shape))
        });
        let entry = reused.unwrap_or_else(|| {
            let tau = t.iter().map(|x| (x - t0) / scale).collect();
            (self.key.clone(), Rc::new(Shape::new(tau, degree)))
        });
        let shape = Rc::clone(&entry.1);
        self.newest.clear();
        self.newest.extend(entry.0[1..].iter().map(|&k| k as f64));
        self.entries.push_back(entry);
        Design { t0, scale, shape }
    }
}

impl Design {
    /// The design of a degree-`degree` polynomial over times `t`; the degree is reduced to
    /// `t.len() − 1` when there are too few points (a short last block).
    pub fn new(t: &[f64], degree: usize) -> Design {
        let (t0, scale, degree) = frame(t, degree);
        let tau = t.iter().map(|x| (x - t0) / scale).collect();
        Design {
            t0,
            scale,
            shape: Rc::new(Shape::new(tau, degree)),
        }
    }

    /// The degree actually fitted.
    pub fn degree(&self) -> usize {
        self.shape.degree
    }

    /// The row h(t) = (1, τ, τ², …) with τ = (t − t0)/span.
    pub fn row(&self, t: f64) -> DVector<f64> {
        let tau = (t - self.t0) / self.scale;
        DVector::from_fn(self.shape.degree + 1, |j, _| tau.powi(j as i32))
    }

    /// The fitted coefficients of the values `x` at the design's times.
    pub fn fit(&self, x: impl IntoIterator<Item = f64>) -> Coeffs {
        let d = self.shape.degree + 1;
        let mut b = [0.0; MAX_COEFFS];
        for (&tau, v) in self.shape.tau.iter().zip(x) {
            let mut p = v;
            for bj in b.iter_mut().take(d) {
                *bj += p;
                p *= tau;
            }
        }
        let mut c = [0.0; MAX_COEFFS];
        for (ci, row) in c.iter_mut().zip(&self.shape.inv).take(d) {
            *ci = row.iter().zip(&b).take(d).map(|(a, b)| a * b).sum();
        }
        c
    }

    /// The fitted coefficients of several columns at once: `window` holds the values
    /// at the design's times row after row, `width` to a row; `out[j]` gets column
    /// `columns[j]`'s, the same sums in the same order as [`fit`](Self::fit) of that
    /// column alone (so the same bits), in one pass over the rows.
    pub fn fit_columns(&self, window: &[f64], width: usize, columns: &[usize], out: &mut [Coeffs]) {
        debug_assert_eq!(columns.len(), out.len());
        // A fixed number of coefficients for the thesis's degrees, so that the
        // loops over them unroll; the same operations as the general case.
        match self.shape.degree + 1 {
            1 => self.fit_columns_of(1, window, width, columns, out),
            2 => self.fit_columns_of(2, window, width, columns, out),
            3 => self.fit_columns_of(3, window, width, columns, out),
            d => self.fit_columns_of(d, window, width, columns, out),
        }
    }

    #[inline(always)]
    fn fit_columns_of(
        &self,
        d: usize,
        window: &[f64],
        width: usize,
        columns: &[usize],
        out: &mut [Coeffs],
    ) {
        out.fill([0.0; MAX_COEFFS]);
        let add = |b: &mut Coeffs, v: f64, tau: f64| {
            let mut p = v;
            for bj in &mut b[..d] {
                *bj += p;
                p *= tau;
            }
        };
        let rows = self.shape.tau.iter().zip(window.chunks_exact(width));
        // Neighbouring columns (all of them, mostly) without the indirection.
        if let Some(first) = first_of_neighbours(columns) {
            for (&tau, row) in rows {
                let row = &row[first..first + columns.len()];
                for (b, &v) in out.iter_mut().zip(row) {
                    add(b, v, tau);
                }
            }
        } else {
            for (&tau, row) in rows {
                for (b, &k) in out.iter_mut().zip(columns) {
                    add(b, row[k], tau);
                }
            }
        }
        for c in out.iter_mut() {
            let b = *c;
            for (ci, row) in c[..d].iter_mut().zip(&self.shape.inv) {
                *ci = row[..d].iter().zip(&b[..d]).map(|(a, b)| a * b).sum();
            }
        }
    }

    /// Row `i` of the smoothing matrix H(HᵀH)⁻¹Hᵀ: the weights that give the fitted
    /// value at the design's `i`-th time from the values at its times.
    pub fn smoothing_row(&self, i: usize) -> &[f64] {
        let n = self.shape.tau.len();
        &self.shape.smoother()[i * n..(i + 1) * n]
    }

    /// The fitted value at the design's `i`-th time from the values `x` at its times:
    /// row i of the smoothing matrix H(HᵀH)⁻¹Hᵀ applied to x (the same as [`fit`](Self::fit)
    /// then [`eval`](Self::eval) there, in n multiply-adds once the matrix is built).
    pub fn fitted_at(&self, i: usize, x: impl IntoIterator<Item = f64>) -> f64 {
        self.smoothing_row(i)
            .iter()
            .zip(x)
            .map(|(a, b)| a * b)
            .sum()
    }

    /// The fitted polynomial at time `t`.
    pub fn eval(&self, coeffs: &Coeffs, t: f64) -> f64 {
        self.eval_scaled(coeffs, self.scaled(t))
    }

    /// Time `t` (s) in the design's scaled time τ = (t − t0)/span, in which
    /// [`eval_scaled`](Self::eval_scaled) takes it (once for several columns).
    #[inline]
    pub fn scaled(&self, t: f64) -> f64 {
        (t - self.t0) / self.scale
    }

    /// The fitted polynomials `coeffs` at scaled time `tau` into `out`, one each:
    /// [`eval_scaled`](Self::eval_scaled) of each, the degree looked at once.
    #[inline]
    pub fn eval_scaled_all(&self, coeffs: &[Coeffs], tau: f64, out: &mut [f64]) {
        let each = |d: usize, out: &mut [f64]| {
            for (o, c) in out.iter_mut().zip(coeffs) {
                *o = horner(&c[..d], tau);
            }
        };
        match self.shape.degree {
            0 => each(1, out),
            1 => each(2, out),
            2 => each(3, out),
            d => each(d + 1, out),
        }
    }

    /// The fitted polynomial at scaled time `tau` ([`scaled`](Self::scaled)): the
    /// same as [`eval`](Self::eval) at that time.
    #[inline]
    pub fn eval_scaled(&self, coeffs: &Coeffs, tau: f64) -> f64 {
        // The lengths fixed for the thesis's degrees (see fit_columns).
        match self.shape.degree {
            0 => horner(&coeffs[..1], tau),
            1 => horner(&coeffs[..2], tau),
            2 => horner(&coeffs[..3], tau),
            d => horner(&coeffs[..=d], tau),
        }
    }

    /// CRLB of the fitted value at time `t` for white noise of standard deviation σ:
    /// σ²·h(t)ᵀ(HᵀH)⁻¹h(t), attained by this (efficient) estimator in the linear model.
    pub fn value_variance(&self, t: f64, sigma: f64) -> f64 {
        sigma * sigma * self.unit_value_variance(t)
    }

    /// h(t)ᵀ(HᵀH)⁻¹h(t): [`value_variance`](Design::value_variance) for σ = 1, which
    /// scales it by σ² (for several columns at one time, computed once).
    pub fn unit_value_variance(&self, t: f64) -> f64 {
        // On the stack: called for every row with --sd. The sums run in the order of
        // nalgebra's product hᵀ·M (each column's dot with h), then ·h.
        let n = self.shape.degree + 1;
        let tau = (t - self.t0) / self.scale;
        let h: [f64; MAX_COEFFS] = std::array::from_fn(|j| tau.powi(j as i32));
        let m = &self.shape.inverse;
        (0..n)
            .map(|j| (0..n).map(|i| h[i] * m[(i, j)]).sum::<f64>() * h[j])
            .sum()
    }

    /// CRLB of the coefficients in physical units (value, per s, per s², …): σ²(HᵀH)⁻¹
    /// rescaled from scaled time.
    pub fn coefficient_covariance(&self, sigma: f64) -> DMatrix<f64> {
        let d = DVector::from_fn(self.shape.degree + 1, |j, _| self.scale.powi(-(j as i32)));
        DMatrix::from_fn(self.shape.degree + 1, self.shape.degree + 1, |i, j| {
            sigma * sigma * self.shape.inverse[(i, j)] * d[i] * d[j]
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_nearest_integer_is_round_but_at_ties() {
        for v in [
            0.0,
            0.3,
            0.7,
            -0.7,
            2.4999,
            1e9 + 0.2,
            -3.6e12,
            4e15 + 1.0,
            -1e18,
        ] {
            assert_eq!(nearest_integer(v), v.round() as i64, "{v}");
        }
        // Ties go to the even neighbour.
        assert_eq!(nearest_integer(2.5), 2);
        assert_eq!(nearest_integer(3.5), 4);
        assert_eq!(nearest_integer(-0.5), 0);
    }

    #[test]
    fn the_float_look_at_keys_matches_only_where_the_integer_keys_do() {
        // Scaled times near ties, near 2⁵¹ and past it, NaN and infinite, against keys
        // that are theirs, one off, or past 2⁵³: `same_keys` says the same as comparing
        // `nearest_integer`'s keys, or misses (then the exact look finds the entry).
        let mut state = 11u64;
        let mut next = || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1);
            state >> 11
        };
        let values = [
            0.0,
            0.5,
            1.5,
            -2.5,
            0.49999999999999994,
            1e9 - 0.5,
            SHIFT_EXACT - 1.0,
            SHIFT_EXACT,
            -SHIFT_EXACT,
            3e15,
            1e19,
            f64::NAN,
            f64::INFINITY,
        ];
        let (mut matched, mut cases) = (0, 0);
        for _ in 0..20_000 {
            let n = 1 + (next() % 4) as usize;
            let v: Vec<f64> = (0..n)
                .map(|_| match next() % 3 {
                    0 => values[(next() % values.len() as u64) as usize],
                    1 => (next() % 2_000_000_000) as f64 * 0.5 - 5e8,
                    _ => (next() as f64 / (1u64 << 53) as f64 - 0.5) * 1e10,
                })
                .collect();
            let keys: Vec<i64> = v
                .iter()
                .map(|&x| {
                    let k = nearest_integer(x);
                    match next() % 6 {
                        0 => k.wrapping_add(1),
                        1 => k.wrapping_add(1 << 54),
                        _ => k,
                    }
                })
                .collect();
            let as_floats: Vec<f64> = keys.iter().map(|&k| k as f64).collect();
            // t0 = 0 and one unit a second: the scaled times are the times.
            let fast = same_keys(&as_floats, &v, 0.0, 1.0);
            let exact = keys.iter().zip(&v).all(|(&k, &x)| k == nearest_integer(x));
            assert!(!fast || exact, "{v:?} {keys:?}");
            let representable = v.iter().all(|x| x.abs() < SHIFT_EXACT);
            assert_eq!(fast, exact && representable, "{v:?} {keys:?}");
            matched += usize::from(fast);
            cases += 1;
        }
        assert!(matched > cases / 10, "{matched} of {cases}");
        assert!(!same_keys(&[0.0, 1.0], &[0.0], 0.0, 1.0));
    }

    #[test]
    fn columns_fitted_at_once_are_each_column_fitted_alone_to_the_bit() {
        let t = [0.0, 0.0051, 0.0099, 0.0152, 0.02, 0.0249, 0.03];
        let width = 5;
        let window: Vec<f64> = (0..t.len() * width)
            .map(|i| ((i * 7919) % 101) as f64 / 7.0 - 6.0 + (i as f64 * 0.3).sin())
            .collect();
        // Apart and out of order, and neighbours (the path without indirection).
        for (degree, columns) in (0..4).flat_map(|d| [(d, [4, 0, 2]), (d, [1, 2, 3])]) {
            let d = Design::new(&t, degree);
            let mut out = [[f64::NAN; MAX_COEFFS]; 3];
            d.fit_columns(&window, width, &columns, &mut out);
            for (c, &k) in out.iter().zip(&columns) {
                let alone = d.fit((0..t.len()).map(|j| window[j * width + k]));
                assert_eq!(
                    c.map(f64::to_bits),
                    alone.map(f64::to_bits),
                    "degree {degree}"
                );
                for &ti in &t {
                    let tau = d.scaled(ti);
                    assert_eq!(
                        d.eval_scaled(c, tau).to_bits(),
                        d.eval(&alone, ti).to_bits()
                    );
                }
            }
            for &ti in &t {
                let mut all = [0.0; 3];
                d.eval_scaled_all(&out, d.scaled(ti), &mut all);
                for (v, c) in all.iter().zip(&out) {
                    assert_eq!(v.to_bits(), d.eval(c, ti).to_bits());
                }
            }
        }
    }

    #[test]
    fn fits_a_quadratic_exactly_and_reduces_the_degree() {
        let t = [0.0, 0.004, 0.011, 0.015, 0.021];
        let x: Vec<f64> = t.iter().map(|t| 1.0 - 2.0 * t + 30.0 * t * t).collect();
        let d = Design::new(&t, 2);
        let c = d.fit(x.iter().copied());
        for (ti, xi) in t.iter().zip(&x) {
            assert!((d.eval(&c, *ti) - xi).abs() < 1e-12);
        }
        assert_eq!(Design::new(&t[..2], 2).degree(), 1);
        assert_eq!(Design::new(&t[..1], 2).degree(), 0);
        // Constant model: the CRLB of the mean is σ²/n (thesis eq. 3.2).
        let d0 = Design::new(&t, 0);
        assert!((d0.value_variance(0.01, 2.0) - 4.0 / 5.0).abs() < 1e-12);
    }

    #[test]
    fn cached_designs_fit_as_fresh_ones_and_a_steady_clock_builds_one() {
        // 2000 blocks of 5 at 200 Hz from t = 5000 s (times printed and parsed, as a
        // file gives them): one pattern; fits equal to fresh designs' within 1e-9 of
        // the values. Jittered blocks fit as fresh ones too.
        let mut cache = DesignCache::default();
        let mut state = 7u64;
        let mut jitter = || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1);
            ((state >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 1e-3
        };
        for steady in [true, false] {
            for b in 0..2000 {
                let t: Vec<f64> = (0..5)
                    .map(|k| {
                        let x = 5000.0 + (5 * b + k) as f64 * 0.005;
                        let x = if steady { x } else { x + jitter() };
                        format!("{x}").parse().unwrap()
                    })
                    .collect();
                let x: Vec<f64> = t.iter().map(|v| (v * 3.0).sin() * 10.0).collect();
                let (a, f) = (cache.design(&t, 2), Design::new(&t, 2));
                let (ca, cf) = (a.fit(x.iter().copied()), f.fit(x.iter().copied()));
                for (i, &ti) in t.iter().enumerate() {
                    assert!((a.eval(&ca, ti) - f.eval(&cf, ti)).abs() < 1e-9);
                    assert!((a.fitted_at(i, x.iter().copied()) - f.eval(&cf, ti)).abs() < 1e-9);
                }
            }
            if steady {
                assert_eq!(cache.entries.len(), 1);
            }
        }
    }
}
