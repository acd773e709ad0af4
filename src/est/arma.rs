//! ARMA(p, q) signals, optionally observed through white measurement noise, in
//! state-space form: the exact Gaussian likelihood by the Kalman filter, maximum
//! likelihood fits, order selection, and the filtered and smoothed signal.
//!
//! The model: z_t = μ + s_t + v_t, Var v_t = r (r = 0 for a plain ARMA series), and
//! s_t = Σ_{i=1}^{p} φ_i s_{t−i} + e_t + Σ_{j=1}^{q} θ_j e_{t−j}, Var e_t = σ². Its state
//! space is Harvey's (Durbin & Koopman, "Time Series Analysis by State Space Methods",
//! 2nd ed. 2012, §3.4): m = max(p, q + 1), α_{t+1} = T α_t + R e_{t+1}, s_t = α_t\[0\],
//! T with φ in its first column and ones above the diagonal, R = (1, θ_1 … θ_{m−1})ᵀ.
//! The filter and the state smoother are Durbin & Koopman's §4.3 and §4.4.4 (the r_t, N_t
//! backward recursion, which needs no inverse). The model is time-invariant, so once
//! the predicted covariance stops changing the filter runs at its steady state: O(m)
//! per sample.
//!
//! Fits keep the AR part stationary and the MA part invertible by fitting their partial
//! autocorrelations through tanh (Jones 1980; Monahan 1984), by BFGS on
//! −2 log-likelihood from a Hannan–Rissanen start (Brockwell & Davis 2016, §5.1.4); the
//! standard errors come from the numerical Hessian of −2 log L in (φ, θ, σ², r), as
//! Cov = 2 H⁻¹.

use nalgebra::DMatrix;
use serde::Serialize;

/// A fitted or given model of a series.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ArmaModel {
    /// φ_1 … φ_p.
    pub ar: Vec<f64>,
    /// θ_1 … θ_q.
    pub ma: Vec<f64>,
    /// σ² of the innovations e_t, units².
    pub innovation_var: f64,
    /// r, the white measurement noise's variance, units² (0: none).
    pub measurement_var: f64,
    /// μ, the series' mean, units.
    pub mean: f64,
}

/// What is known about the measurement noise when fitting.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Noise {
    /// The series is the ARMA process itself (r = 0).
    None,
    /// r is known (units²).
    Known(f64),
    /// r is fitted with the rest.
    Free,
}

/// A maximum-likelihood fit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ArmaFit {
    /// The model.
    pub model: ArmaModel,
    /// Standard errors of φ_1 … φ_p.
    pub ar_se: Vec<f64>,
    /// Standard errors of θ_1 … θ_q.
    pub ma_se: Vec<f64>,
    /// −2 log-likelihood (exact, Gaussian).
    pub neg2_log_likelihood: f64,
    /// Free parameters counted by the criteria (φ, θ, σ², and r when fitted).
    pub parameters: usize,
    /// Samples fitted.
    pub samples: usize,
    /// How the measurement noise was treated.
    #[serde(skip)]
    pub noise: Noise,
}

impl ArmaFit {
    /// BIC = −2 log L + k ln N.
    pub fn bic(&self) -> f64 {
        self.neg2_log_likelihood + self.parameters as f64 * (self.samples as f64).ln()
    }

    /// AIC = −2 log L + 2k.
    pub fn aic(&self) -> f64 {
        self.neg2_log_likelihood + 2.0 * self.parameters as f64
    }

    /// The value of `criterion` for this fit.
    pub fn score(&self, criterion: crate::noise::ar::Criterion) -> f64 {
        use crate::noise::ar::Criterion;
        match criterion {
            Criterion::Aic => self.aic(),
            Criterion::Aicc => self.aicc(),
            Criterion::Bic => self.bic(),
        }
    }

    /// AICc = AIC + 2k(k + 1)/(N − k − 1).
    pub fn aicc(&self) -> f64 {
        let (k, n) = (self.parameters as f64, self.samples as f64);
        if n > k + 1.0 {
            self.aic() + 2.0 * k * (k + 1.0) / (n - k - 1.0)
        } else {
            f64::INFINITY
        }
    }
}

/// The state-space matrices of a model: T's first column, R, σ² and r.
#[derive(Debug, Clone)]
struct StateSpace {
    m: usize,
    phi: Vec<f64>,
    rvec: Vec<f64>,
    sigma2: f64,
    r: f64,
}

impl StateSpace {
    fn new(model: &ArmaModel) -> StateSpace {
        let m = model.ar.len().max(model.ma.len() + 1);
        let mut phi = vec![0.0; m];
        phi[..model.ar.len()].copy_from_slice(&model.ar);
        let mut rvec = vec![0.0; m];
        rvec[0] = 1.0;
        rvec[1..=model.ma.len()].copy_from_slice(&model.ma);
        StateSpace {
            m,
            phi,
            rvec,
            sigma2: model.innovation_var,
            r: model.measurement_var,
        }
    }

    /// T x: (T x)_i = φ_i x_0 + x_{i+1}.
    fn t_times(&self, x: &[f64], out: &mut [f64]) {
        let m = self.m;
        for i in 0..m {
            out[i] = self.phi[i] * x[0] + if i + 1 < m { x[i + 1] } else { 0.0 };
        }
    }

    /// Tᵀ x: (Tᵀ x)_0 = Σ φ_i x_i, (Tᵀ x)_j = x_{j−1}.
    fn tt_times(&self, x: &[f64], out: &mut [f64]) {
        out[0] = self.phi.iter().zip(x).map(|(a, b)| a * b).sum();
        out[1..self.m].copy_from_slice(&x[..self.m - 1]);
    }

    /// T P Tᵀ for a symmetric m×m `p` (row-major), through `tmp`.
    fn tpt(&self, p: &[f64], tmp: &mut [f64], out: &mut [f64]) {
        let m = self.m;
        for i in 0..m {
            for j in 0..m {
                let below = if i + 1 < m { p[(i + 1) * m + j] } else { 0.0 };
                tmp[i * m + j] = self.phi[i] * p[j] + below;
            }
        }
        for i in 0..m {
            for j in 0..m {
                let right = if j + 1 < m { tmp[i * m + j + 1] } else { 0.0 };
                out[i * m + j] = tmp[i * m] * self.phi[j] + right;
            }
        }
    }

    /// Tᵀ N T for a symmetric `n`, through `tmp`.
    fn ttnt(&self, n: &[f64], tmp: &mut [f64], out: &mut [f64]) {
        let m = self.m;
        for k in 0..m {
            tmp[k * m] = (0..m).map(|l| n[k * m + l] * self.phi[l]).sum();
            for j in 1..m {
                tmp[k * m + j] = n[k * m + j - 1];
            }
        }
        for j in 0..m {
            out[j] = (0..m).map(|k| self.phi[k] * tmp[k * m + j]).sum();
        }
        for i in 1..m {
            for j in 0..m {
                out[i * m + j] = tmp[(i - 1) * m + j];
            }
        }
    }

    /// The stationary covariance of α: P = T P Tᵀ + σ² R Rᵀ, by doubling
    /// (P ← P + A P Aᵀ, A ← A²), which converges for a stationary T.
    fn stationary_covariance(&self) -> Vec<f64> {
        let m = self.m;
        let mut a = DMatrix::from_fn(m, m, |i, j| {
            if j == 0 {
                self.phi[i]
            } else if j == i + 1 {
                1.0
            } else {
                0.0
            }
        });
        let rv = nalgebra::DVector::from_column_slice(&self.rvec);
        let mut p = &rv * rv.transpose() * self.sigma2;
        for _ in 0..64 {
            let add = &a * &p * a.transpose();
            p += &add;
            a = &a * &a;
            if add.amax() <= 1e-16 * p.amax() || a.amax() < 1e-300 {
                break;
            }
        }
        // Row-major, symmetrised.
        (0..m * m)
            .map(|k| 0.5 * (p[(k / m, k % m)] + p[(k % m, k / m)]))
            .collect()
    }
}

/// The Kalman filter over one series, in Durbin & Koopman's predicted form.
struct Filter {
    ss: StateSpace,
    a: Vec<f64>,
    p: Vec<f64>,
    k: Vec<f64>,
    f: f64,
    steady: bool,
    tmp: Vec<f64>,
    next: Vec<f64>,
    col: Vec<f64>,
}

/// Relative change of P below which the filter is taken as steady (rounding keeps a
/// long filter from ever reaching 1e-12).
const STEADY: f64 = 1e-10;

impl Filter {
    fn new(ss: StateSpace) -> Filter {
        let m = ss.m;
        let p = ss.stationary_covariance();
        Filter {
            ss,
            a: vec![0.0; m],
            p,
            k: vec![0.0; m],
            f: 0.0,
            steady: false,
            tmp: vec![0.0; m * m],
            next: vec![0.0; m * m],
            col: vec![0.0; m],
        }
    }

    /// Takes y_t (mean removed): sets K_t and F_t, returns v_t, and moves a and P to
    /// the prediction of t + 1.
    fn step(&mut self, y: f64) -> f64 {
        let (ss, m) = (&self.ss, self.ss.m);
        let v = y - self.a[0];
        if !self.steady {
            self.f = (self.p[0] + ss.r).max(f64::MIN_POSITIVE);
            for i in 0..m {
                self.col[i] = self.p[i * m];
            }
            ss.t_times(&self.col, &mut self.k);
            for k in &mut self.k {
                *k /= self.f;
            }
        }
        // a_{t+1} = T a_t + K_t v_t.
        ss.t_times(&self.a, &mut self.col);
        for i in 0..m {
            self.a[i] = self.col[i] + self.k[i] * v;
        }
        if !self.steady {
            // P_{t+1} = T P Tᵀ − K F Kᵀ + σ² R Rᵀ.
            ss.tpt(&self.p, &mut self.tmp, &mut self.next);
            let mut change: f64 = 0.0;
            for i in 0..m {
                for j in 0..m {
                    let x = self.next[i * m + j] - self.k[i] * self.f * self.k[j]
                        + ss.sigma2 * ss.rvec[i] * ss.rvec[j];
                    change = change.max((x - self.p[i * m + j]).abs());
                    self.p[i * m + j] = x;
                }
            }
            if change <= STEADY * self.p[0].abs().max(f64::MIN_POSITIVE) {
                self.steady = true;
            }
        }
        v
    }
}

/// −2 log-likelihood of `y` (mean removed) under `ss`, with the sum of v²/F apart:
/// (Σ ln F_t, Σ v_t²/F_t).
fn likelihood_terms(ss: StateSpace, y: &[f64]) -> (f64, f64) {
    let mut filter = Filter::new(ss);
    let (mut log_f, mut quad) = (0.0, 0.0);
    for &yt in y {
        let v = filter.step(yt);
        log_f += filter.f.ln();
        quad += v * v / filter.f;
    }
    (log_f, quad)
}

const LN_2PI: f64 = 1.837_877_066_409_345_5;

/// The exact −2 log-likelihood of `z` under `model`.
pub fn neg2_log_likelihood(model: &ArmaModel, z: &[f64]) -> f64 {
    let ss = StateSpace::new(model);
    let y: Vec<f64> = z.iter().map(|v| v - model.mean).collect();
    let (log_f, quad) = likelihood_terms(ss, &y);
    log_f + quad + y.len() as f64 * LN_2PI
}

/// The filtered signal s_t|t + μ and its variance at every sample of `z`.
pub fn filter(model: &ArmaModel, z: &[f64]) -> Vec<(f64, f64)> {
    let mut f = StreamFilter::new(model);
    z.iter().map(|&zt| f.update(zt)).collect()
}

/// The streaming filter of one column: one sample in, its filtered signal out.
pub struct StreamFilter {
    filter: Filter,
    mean: f64,
}

impl StreamFilter {
    /// A filter for `model`, at its stationary start.
    pub fn new(model: &ArmaModel) -> StreamFilter {
        StreamFilter {
            filter: Filter::new(StateSpace::new(model)),
            mean: model.mean,
        }
    }

    /// Takes z_t; returns the filtered signal (units) and its variance (units²).
    pub fn update(&mut self, z: f64) -> (f64, f64) {
        let f = &mut self.filter;
        let (a0, p00) = (f.a[0], f.p[0]);
        let v = f.step(z - self.mean);
        let gain = p00 / f.f;
        (self.mean + a0 + gain * v, (p00 - gain * p00).max(0.0))
    }
}

/// The smoothed signal ŝ_t + μ at every sample of `z`, and its variance when
/// `variances` (else 0): the filter forward, Durbin & Koopman's r_t/N_t recursion back.
pub fn smooth(model: &ArmaModel, z: &[f64], variances: bool) -> Vec<(f64, f64)> {
    let mut filter = Filter::new(StateSpace::new(model));
    let m = filter.ss.m;
    let n = z.len();
    // Per sample: the predicted state and the innovation; P, K, F only until steady.
    let mut a_hist = Vec::with_capacity(n * m);
    let mut v_hist = Vec::with_capacity(n);
    let mut transient: Vec<(Vec<f64>, Vec<f64>, f64)> = Vec::new();
    for &zt in z {
        a_hist.extend_from_slice(&filter.a);
        let p = (!filter.steady).then(|| filter.p.clone());
        let v = filter.step(zt - model.mean);
        v_hist.push(v);
        if let Some(p) = p {
            transient.push((p, filter.k.clone(), filter.f));
        }
    }
    let steady = (filter.p.clone(), filter.k.clone(), filter.f);
    let ss = &filter.ss;
    let mut out = vec![(0.0, 0.0); n];
    let mut r = vec![0.0; m];
    let mut r_next = vec![0.0; m];
    let mut nn = vec![0.0; m * m];
    let (mut u, mut tu) = (vec![0.0; m], vec![0.0; m]);
    let (mut tmp, mut tnt) = (vec![0.0; m * m], vec![0.0; m * m]);
    let mut n_steady = false;
    for t in (0..n).rev() {
        let (p, k, f) = transient
            .get(t)
            .map_or((&steady.0, &steady.1, steady.2), |(p, k, f)| (p, k, *f));
        // r_{t−1} = Zᵀ v/F + Tᵀ r − Zᵀ (K·r).
        let kr: f64 = k.iter().zip(&r).map(|(a, b)| a * b).sum();
        ss.tt_times(&r, &mut r_next);
        r_next[0] += v_hist[t] / f - kr;
        std::mem::swap(&mut r, &mut r_next);
        let s: f64 = (0..m).map(|j| p[j] * r[j]).sum();
        let mut var = 0.0;
        if variances {
            if !(n_steady && t >= transient.len()) {
                // N_{t−1} = Zᵀ Z/F + Lᵀ N L, L = T − K Z.
                for i in 0..m {
                    u[i] = (0..m).map(|j| nn[i * m + j] * k[j]).sum();
                }
                ss.tt_times(&u, &mut tu);
                let knk: f64 = k.iter().zip(&u).map(|(a, b)| a * b).sum();
                ss.ttnt(&nn, &mut tmp, &mut tnt);
                let mut change: f64 = 0.0;
                for i in 0..m {
                    for j in 0..m {
                        let mut x = tnt[i * m + j];
                        if j == 0 {
                            x -= tu[i];
                        }
                        if i == 0 {
                            x -= tu[j];
                        }
                        if i == 0 && j == 0 {
                            x += knk + 1.0 / f;
                        }
                        change = change.max((x - nn[i * m + j]).abs());
                        nn[i * m + j] = x;
                    }
                }
                n_steady = t >= transient.len() && change <= STEADY * nn[0].abs();
            }
            let pnp: f64 = (0..m)
                .map(|i| p[i] * (0..m).map(|j| nn[i * m + j] * p[j]).sum::<f64>())
                .sum();
            var = (p[0] - pnp).max(0.0);
        }
        out[t] = (model.mean + a_hist[t * m] + s, var);
    }
    out
}

/// φ from partial autocorrelations by the Levinson order update (Kay 1988, eq. 7.23).
fn coefficients_from_pacf(pacf: &[f64]) -> Vec<f64> {
    let mut a = Vec::with_capacity(pacf.len());
    for &k in pacf {
        crate::noise::ar::raise_order(&mut a, k);
    }
    a
}

/// The partial autocorrelations of a stationary φ (the step-down recursion), each
/// clamped inside ±0.99 so a start on the boundary can still move.
fn pacf_from_coefficients(a: &[f64]) -> Vec<f64> {
    let mut a = a.to_vec();
    let mut pacf = vec![0.0; a.len()];
    for p in (1..=a.len()).rev() {
        let k = a[p - 1].clamp(-0.99, 0.99);
        pacf[p - 1] = k;
        let prev: Vec<f64> = (0..p - 1)
            .map(|j| (a[j] + k * a[p - 2 - j]) / (1.0 - k * k))
            .collect();
        a = prev;
    }
    pacf
}

/// The free parameters of a fit and how they map to a model.
struct Layout {
    p: usize,
    q: usize,
    noise: Noise,
    mean: f64,
}

impl Layout {
    /// Free parameters, as the criteria count them.
    fn len(&self) -> usize {
        self.p + self.q + 1 + usize::from(self.noise == Noise::Free)
    }

    /// Whether σ² is concentrated out of the search: with r unknown or zero the
    /// likelihood's scale has a closed form, σ̂² = (1/N) Σ v_t²/F̃_t of the filter run
    /// with σ² = 1 (r = λ).
    fn concentrated(&self) -> bool {
        !matches!(self.noise, Noise::Known(_))
    }

    /// The model of search point `u`; concentrated, with σ² = 1 and r = λ.
    fn model(&self, u: &[f64]) -> ArmaModel {
        let (p, q) = (self.p, self.q);
        let ar = coefficients_from_pacf(&u[..p].iter().map(|x| x.tanh()).collect::<Vec<_>>());
        let ma: Vec<f64> =
            coefficients_from_pacf(&u[p..p + q].iter().map(|x| x.tanh()).collect::<Vec<_>>())
                .into_iter()
                .map(|a| -a)
                .collect();
        let (innovation_var, measurement_var) = match self.noise {
            Noise::None => (1.0, 0.0),
            Noise::Free => (1.0, u[p + q].exp()),
            Noise::Known(r) => (u[p + q].exp(), r),
        };
        ArmaModel {
            ar,
            ma,
            innovation_var,
            measurement_var,
            mean: self.mean,
        }
    }

    /// The fitted model at `u`, σ² (and r) scaled to `y` when concentrated.
    fn fitted(&self, u: &[f64], y: &[f64]) -> ArmaModel {
        let mut m = self.model(u);
        if self.concentrated() {
            let (_, quad) = likelihood_terms(StateSpace::new(&m), y);
            let scale = quad / y.len() as f64;
            m.innovation_var *= scale;
            m.measurement_var *= scale;
        }
        m
    }

    fn params(&self, model: &ArmaModel) -> Vec<f64> {
        let mut u: Vec<f64> = pacf_from_coefficients(&model.ar)
            .iter()
            .map(|k| k.atanh())
            .collect();
        let neg_ma: Vec<f64> = model.ma.iter().map(|t| -t).collect();
        u.extend(pacf_from_coefficients(&neg_ma).iter().map(|k| k.atanh()));
        match self.noise {
            Noise::None => {}
            Noise::Free => u.push(
                (model.measurement_var / model.innovation_var.max(1e-300))
                    .max(1e-300)
                    .ln(),
            ),
            Noise::Known(_) => u.push(model.innovation_var.max(1e-300).ln()),
        }
        u
    }
}

struct Objective<'a> {
    layout: &'a Layout,
    y: &'a [f64],
}

impl Objective<'_> {
    /// −2 log L at `u`, without the N ln 2π.
    fn value(&self, u: &[f64]) -> f64 {
        if u.iter().any(|x| !x.is_finite()) {
            return f64::INFINITY;
        }
        let model = self.layout.model(u);
        let (log_f, quad) = likelihood_terms(StateSpace::new(&model), self.y);
        let v = if self.layout.concentrated() {
            let n = self.y.len() as f64;
            n * (quad / n).ln() + log_f + n
        } else {
            log_f + quad
        };
        if v.is_finite() { v } else { f64::INFINITY }
    }

    /// Forward differences: BFGS needs the direction, not the last digits.
    fn gradient(&self, u: &[f64], at: f64) -> Vec<f64> {
        let mut g = vec![0.0; u.len()];
        let mut x = u.to_vec();
        for i in 0..u.len() {
            let h = 1e-6 * u[i].abs().max(1.0);
            x[i] = u[i] + h;
            g[i] = (self.value(&x) - at) / h;
            x[i] = u[i];
        }
        g
    }
}

/// Minimises the objective from `u0` by BFGS with a backtracking (Armijo) line search
/// (Nocedal & Wright 2006, Algorithm 6.1); returns the best point and its value. Written
/// out because a failed line search must keep the progress made, which argmin's BFGS
/// returns as an error without its state.
fn minimise(obj: &Objective, u0: Vec<f64>) -> (Vec<f64>, f64) {
    let n = u0.len();
    let mut x = u0;
    let mut f = obj.value(&x);
    if !f.is_finite() {
        return (x, f);
    }
    let mut g = obj.gradient(&x, f);
    let mut h = DMatrix::<f64>::identity(n, n);
    let mut fresh = true;
    let mut quiet = 0;
    for _ in 0..300 {
        let gv = nalgebra::DVector::from_column_slice(&g);
        let mut d = -(&h * &gv);
        let mut slope = d.dot(&gv);
        if slope >= 0.0 {
            h = DMatrix::identity(n, n);
            d = -gv.clone();
            slope = d.dot(&gv);
        }
        if slope.abs() < 1e-14 {
            break;
        }
        let mut step = 1.0;
        let mut trial = x.clone();
        let mut accepted = None;
        for _ in 0..50 {
            for i in 0..n {
                trial[i] = x[i] + step * d[i];
            }
            let ft = obj.value(&trial);
            if ft <= f + 1e-4 * step * slope {
                accepted = Some(ft);
                break;
            }
            step *= 0.5;
        }
        let Some(f_new) = accepted else { break };
        let g_new = obj.gradient(&trial, f_new);
        let sv = nalgebra::DVector::from_fn(n, |i, _| trial[i] - x[i]);
        let yv = nalgebra::DVector::from_fn(n, |i, _| g_new[i] - g[i]);
        let sy = sv.dot(&yv);
        if sy > 1e-12 * sv.norm() * yv.norm() {
            if fresh {
                h *= sy / yv.dot(&yv);
                fresh = false;
            }
            // H ← (I − ρ s yᵀ) H (I − ρ y sᵀ) + ρ s sᵀ.
            let rho = 1.0 / sy;
            let hy = &h * &yv;
            let yhy = yv.dot(&hy);
            h += (&sv * sv.transpose()) * (rho * (1.0 + rho * yhy))
                - (&hy * sv.transpose() + &sv * hy.transpose()) * rho;
        }
        let decrease = f - f_new;
        (x, f, g) = (trial, f_new, g_new);
        // A change of 10⁻³ in −2 log L moves the estimates by ~3 % of their standard
        // error: below that the search has nothing left to find.
        quiet = if decrease < 1e-3 { quiet + 1 } else { 0 };
        if quiet >= 2 || g.iter().all(|v| v.abs() < 1e-7) {
            break;
        }
    }
    (x, f)
}

/// Hannan–Rissanen start: a long AR's residuals as the innovations, then φ and θ by
/// least squares of y_t on y_{t−1…p} and ê_{t−1…q}.
fn hannan_rissanen(y: &[f64], p: usize, q: usize) -> (Vec<f64>, Vec<f64>, f64) {
    let n = y.len();
    let var0 = y.iter().map(|v| v * v).sum::<f64>() / n as f64;
    if p + q == 0 {
        return (Vec::new(), Vec::new(), var0);
    }
    let long = if q > 0 {
        ((n as f64).ln().ceil() as usize * 2)
            .max(p + q + 2)
            .min(n / 4)
    } else {
        0
    };
    let mut e = vec![0.0; n];
    if q > 0 {
        let Some(fit) = crate::noise::ar::fit(
            y,
            long,
            crate::noise::ar::Method::Burg,
            crate::noise::ar::Criterion::Aic,
            Some(long),
        ) else {
            return (vec![0.0; p], vec![0.0; q], var0);
        };
        for t in long..n {
            e[t] = y[t]
                - fit
                    .coefficients
                    .iter()
                    .enumerate()
                    .map(|(i, a)| a * y[t - 1 - i])
                    .sum::<f64>();
        }
    }
    let start = long + p.max(q);
    let k = p + q;
    if n <= start + k + 1 {
        return (vec![0.0; p], vec![0.0; q], var0);
    }
    let mut ata = DMatrix::<f64>::zeros(k, k);
    let mut atb = nalgebra::DVector::<f64>::zeros(k);
    let mut row = vec![0.0; k];
    for t in start..n {
        for i in 0..p {
            row[i] = y[t - 1 - i];
        }
        for j in 0..q {
            row[p + j] = e[t - 1 - j];
        }
        for i in 0..k {
            atb[i] += row[i] * y[t];
            for j in 0..k {
                ata[(i, j)] += row[i] * row[j];
            }
        }
    }
    let Some(beta) = ata.cholesky().map(|c| c.solve(&atb)) else {
        return (vec![0.0; p], vec![0.0; q], var0);
    };
    let mut rss = 0.0;
    for t in start..n {
        let mut pred = 0.0;
        for i in 0..p {
            pred += beta[i] * y[t - 1 - i];
        }
        for j in 0..q {
            pred += beta[p + j] * e[t - 1 - j];
        }
        rss += (y[t] - pred).powi(2);
    }
    let var = (rss / (n - start) as f64).max(1e-12 * var0);
    (
        beta.as_slice()[..p].to_vec(),
        beta.as_slice()[p..].to_vec(),
        var,
    )
}

/// Fits ARMA(`p`, `q`) to `z` by maximum likelihood (μ: the sample mean), with the
/// standard errors. `None` for fewer than 2(p + q) + 10 samples, a value that is not
/// finite, or a series without variance.
pub fn fit(z: &[f64], p: usize, q: usize, noise: Noise) -> Option<ArmaFit> {
    let mut f = fit_warm(z, p, q, noise, None)?;
    f.add_standard_errors(z);
    Some(f)
}

/// [`fit_from`], except that ARMA(0, 0) in free white noise, which is not identifiable
/// (two white variances), is the series' mean and all of its variance measurement
/// noise.
fn fit_warm(
    z: &[f64],
    p: usize,
    q: usize,
    noise: Noise,
    warm: Option<&ArmaModel>,
) -> Option<ArmaFit> {
    if p + q == 0 && noise == Noise::Free {
        return fit_from(z, 0, 0, Noise::None, None).map(|mut f| {
            f.model.measurement_var = f.model.innovation_var;
            f.model.innovation_var = 0.0;
            f.noise = Noise::Free;
            f
        });
    }
    fit_from(z, p, q, noise, warm)
}

/// The centred series and its variance, when it can be fitted at all.
fn centred(z: &[f64], k: usize) -> Option<(f64, Vec<f64>, f64)> {
    let n = z.len();
    if n < 2 * k + 10 || z.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let mean = z.iter().sum::<f64>() / n as f64;
    let y: Vec<f64> = z.iter().map(|v| v - mean).collect();
    let var = y.iter().map(|v| v * v).sum::<f64>() / n as f64;
    (var > 0.0).then_some((mean, y, var))
}

/// The fit without standard errors, from `warm` (a fit of lower order, its AR part
/// extended by zero partial autocorrelations) or else from Hannan–Rissanen.
fn fit_from(
    z: &[f64],
    p: usize,
    q: usize,
    noise: Noise,
    warm: Option<&ArmaModel>,
) -> Option<ArmaFit> {
    let (mean, y, var) = centred(z, p + q)?;
    let n = y.len();
    let layout = Layout { p, q, noise, mean };
    let obj = Objective {
        layout: &layout,
        y: &y,
    };
    let mut starts = Vec::new();
    let warm = warm.filter(|w| w.ar.len() <= p && w.ma.len() == q && w.innovation_var > 0.0);
    if let Some(w) = warm {
        let wl = Layout {
            p: w.ar.len(),
            q,
            noise,
            mean,
        };
        let mut w = w.clone();
        if noise == Noise::Free {
            // A lower order may have put all the variance in the signal; let r come back.
            w.measurement_var = w.measurement_var.max(0.1 * var);
        }
        let mut u = wl.params(&w);
        for _ in w.ar.len()..p {
            u.insert(w.ar.len(), 0.0);
        }
        starts.push(u);
    }
    let (ar0, ma0, var_hr) = hannan_rissanen(&y, p, q);
    // With r free, starts with a small and a large share of noise (one between them
    // beside a warm start).
    let shares: &[f64] = match (noise, warm.is_some()) {
        (Noise::Free, false) => &[0.2, 0.7],
        (Noise::Free, true) => &[0.5],
        (_, false) => &[0.0],
        (_, true) => &[],
    };
    for &share in shares {
        let (sigma2, r) = match noise {
            Noise::None => (var_hr, 0.0),
            Noise::Known(r) => ((var_hr - r).max(0.05 * var_hr), r),
            Noise::Free => (var_hr * (1.0 - share), var * share),
        };
        starts.push(layout.params(&ArmaModel {
            ar: ar0.clone(),
            ma: ma0.clone(),
            innovation_var: sigma2,
            measurement_var: r,
            mean,
        }));
    }
    let (u, c) = starts
        .into_iter()
        .map(|u| minimise(&obj, u))
        .min_by(|a, b| a.1.total_cmp(&b.1))?;
    Some(ArmaFit {
        model: layout.fitted(&u, &y),
        ar_se: Vec::new(),
        ma_se: Vec::new(),
        neg2_log_likelihood: c + n as f64 * LN_2PI,
        parameters: layout.len(),
        samples: n,
        noise,
    })
}

impl ArmaFit {
    /// Fills `ar_se` and `ma_se` from the likelihood of `z`, the series fitted.
    pub fn add_standard_errors(&mut self, z: &[f64]) {
        let y: Vec<f64> = z.iter().map(|v| v - self.model.mean).collect();
        (self.ar_se, self.ma_se) = standard_errors(&self.model, &y, self.noise);
    }
}

/// Standard errors of φ and θ: √diag(2 H⁻¹), H the central-difference Hessian of
/// −2 log L in (φ, θ, σ², r) at the fit.
fn standard_errors(model: &ArmaModel, y: &[f64], noise: Noise) -> (Vec<f64>, Vec<f64>) {
    let (p, q) = (model.ar.len(), model.ma.len());
    let mut x: Vec<f64> = model.ar.iter().chain(&model.ma).copied().collect();
    x.push(model.innovation_var);
    let free_r = noise == Noise::Free;
    if free_r {
        x.push(model.measurement_var);
    }
    let k = x.len();
    let value = |x: &[f64]| {
        let m = ArmaModel {
            ar: x[..p].to_vec(),
            ma: x[p..p + q].to_vec(),
            innovation_var: x[p + q].max(1e-300),
            measurement_var: if free_r {
                x[p + q + 1].max(0.0)
            } else {
                model.measurement_var
            },
            mean: 0.0,
        };
        let (log_f, quad) = likelihood_terms(StateSpace::new(&m), y);
        log_f + quad
    };
    let h: Vec<f64> = x.iter().map(|v| 1e-4 * v.abs().max(1e-2)).collect();
    let f0 = value(&x);
    let mut hess = DMatrix::<f64>::zeros(k, k);
    let mut pt = x.clone();
    for i in 0..k {
        for j in i..k {
            let mut at = |di: f64, dj: f64| {
                pt.copy_from_slice(&x);
                pt[i] += di * h[i];
                pt[j] += dj * h[j];
                value(&pt)
            };
            let hij = if i == j {
                (at(1.0, 0.0) - 2.0 * f0 + at(-1.0, 0.0)) / (h[i] * h[i])
            } else {
                (at(1.0, 1.0) - at(1.0, -1.0) - at(-1.0, 1.0) + at(-1.0, -1.0))
                    / (4.0 * h[i] * h[j])
            };
            hess[(i, j)] = hij;
            hess[(j, i)] = hij;
        }
    }
    let se: Vec<f64> = match hess.try_inverse() {
        Some(inv) => (0..p + q)
            .map(|i| {
                let v = 2.0 * inv[(i, i)];
                if v >= 0.0 { v.sqrt() } else { f64::NAN }
            })
            .collect(),
        None => vec![f64::NAN; p + q],
    };
    (se[..p].to_vec(), se[p..].to_vec())
}

/// The model of `z`: ARMA(`order`, `q`) when the order is given, else the AR order of
/// 0 … `max_order` that `criterion` prefers ([`fit_orders`]); with the criterion of
/// each order fitted, and standard errors when `standard_errors`. `None` when nothing
/// could be fitted (too few samples, no variance, a value that is not finite).
pub fn select(
    z: &[f64],
    order: Option<usize>,
    max_order: usize,
    q: usize,
    noise: Noise,
    criterion: crate::noise::ar::Criterion,
    standard_errors: bool,
) -> Option<(ArmaFit, Vec<f64>)> {
    let fits = match order {
        Some(p) => fit_warm(z, p, q, noise, None).into_iter().collect(),
        None => fit_orders(z, max_order, q, noise, |f| f.score(criterion)),
    };
    let curve: Vec<f64> = fits.iter().map(|f| f.score(criterion)).collect();
    let mut best = fits
        .into_iter()
        .min_by(|a, b| a.score(criterion).total_cmp(&b.score(criterion)))?;
    if standard_errors {
        best.add_standard_errors(z);
    }
    Some((best, curve))
}

/// Fits AR(p) for p = 0 … `max_order` (MA order `q` throughout) and returns every fit
/// (without standard errors: [`ArmaFit::add_standard_errors`]); each order starts from
/// the last, and the search stops two orders after the criterion last improved. A fit
/// that fails ends the list.
pub fn fit_orders(
    z: &[f64],
    max_order: usize,
    q: usize,
    noise: Noise,
    criterion: impl Fn(&ArmaFit) -> f64,
) -> Vec<ArmaFit> {
    let mut fits: Vec<ArmaFit> = Vec::new();
    let mut best = (f64::INFINITY, 0);
    for p in 0..=max_order {
        let f = fit_warm(z, p, q, noise, fits.last().map(|f| &f.model));
        let Some(f) = f else { break };
        let c = criterion(&f);
        if c < best.0 {
            best = (c, p);
        }
        fits.push(f);
        if p >= best.1 + 2 {
            break;
        }
    }
    fits
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_distr::{Distribution, StandardNormal};

    fn simulate(model: &ArmaModel, n: usize, seed: u64) -> Vec<f64> {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let (p, q) = (model.ar.len(), model.ma.len());
        let burn = 500;
        let mut s = vec![0.0; n + burn];
        let mut e = vec![0.0; n + burn];
        let sd = model.innovation_var.sqrt();
        for t in 0..n + burn {
            let g: f64 = StandardNormal.sample(&mut rng);
            e[t] = sd * g;
            let mut x = e[t];
            for i in 0..p.min(t) {
                x += model.ar[i] * s[t - 1 - i];
            }
            for j in 0..q.min(t) {
                x += model.ma[j] * e[t - 1 - j];
            }
            s[t] = x;
        }
        let rs = model.measurement_var.sqrt();
        s[burn..]
            .iter()
            .map(|v| {
                let g: f64 = StandardNormal.sample(&mut rng);
                model.mean + v + rs * g
            })
            .collect()
    }

    fn model(ar: &[f64], ma: &[f64], s2: f64, r: f64) -> ArmaModel {
        ArmaModel {
            ar: ar.to_vec(),
            ma: ma.to_vec(),
            innovation_var: s2,
            measurement_var: r,
            mean: 0.0,
        }
    }

    #[test]
    fn pacf_maps_round_trip_and_the_stationary_covariance_solves_its_equation() {
        let a = [0.5, -0.3, 0.2, 0.1];
        let k = pacf_from_coefficients(&a);
        let b = coefficients_from_pacf(&k);
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).abs() < 1e-12);
        }
        let ss = StateSpace::new(&model(&[0.6, -0.3], &[0.4], 2.0, 0.0));
        let p = ss.stationary_covariance();
        let (mut tmp, mut tpt) = (vec![0.0; 4], vec![0.0; 4]);
        ss.tpt(&p, &mut tmp, &mut tpt);
        for i in 0..2 {
            for j in 0..2 {
                let rhs = tpt[i * 2 + j] + 2.0 * ss.rvec[i] * ss.rvec[j];
                assert!((p[i * 2 + j] - rhs).abs() < 1e-10);
            }
        }
        // γ(0) of the AR(1) is σ²/(1 − φ²).
        let ss = StateSpace::new(&model(&[0.9], &[], 1.0, 0.0));
        assert!((ss.stationary_covariance()[0] - 1.0 / 0.19).abs() < 1e-9);
    }

    #[test]
    fn exact_likelihood_of_an_ar1_matches_the_closed_form() {
        // −2 log L = N ln 2πσ² − ln(1 − φ²) + [(1 − φ²) y₁² + Σ (y_t − φ y_{t−1})²]/σ².
        let m = model(&[0.7], &[], 0.5, 0.0);
        let y = simulate(&m, 300, 4);
        let n = y.len() as f64;
        let mut q = (1.0 - 0.49) * y[0] * y[0];
        for t in 1..y.len() {
            q += (y[t] - 0.7 * y[t - 1]).powi(2);
        }
        let want = n * (LN_2PI + 0.5f64.ln()) - (1.0 - 0.49f64).ln() + q / 0.5;
        assert!((neg2_log_likelihood(&m, &y) - want).abs() < 1e-8);
    }

    #[test]
    fn arma11_is_recovered_with_honest_standard_errors() {
        // 100 records of 3000 samples: the means within 0.02 of (0.7, 0.4); the truth
        // within 3 reported σ in ≥ 97 % of the 200 coefficients (a Gaussian: 99.7 %);
        // σ within 5 % on every record.
        let truth = model(&[0.7], &[0.4], 0.25, 0.0);
        let (mut phi, mut theta, mut inside) = (0.0, 0.0, 0);
        for seed in 0..100 {
            let z = simulate(&truth, 3000, 100 + seed);
            let f = fit(&z, 1, 1, Noise::None).unwrap();
            phi += f.model.ar[0] / 100.0;
            theta += f.model.ma[0] / 100.0;
            inside += usize::from((f.model.ar[0] - 0.7).abs() < 3.0 * f.ar_se[0]);
            inside += usize::from((f.model.ma[0] - 0.4).abs() < 3.0 * f.ma_se[0]);
            let sd = f.model.innovation_var.sqrt();
            assert!((sd / 0.5 - 1.0).abs() < 0.05, "seed {seed}: σ {sd}");
        }
        assert!(
            (phi - 0.7).abs() < 0.02 && (theta - 0.4).abs() < 0.02,
            "{phi} {theta}"
        );
        assert!(inside >= 194, "{inside} of 200 within 3σ");
    }

    #[test]
    fn smoother_matches_a_dense_gaussian_conditional_on_a_short_record() {
        // E[s | z] = Σ_sz Σ_zz⁻¹ (z − μ) and its variance, from the model's
        // autocovariances, on 40 samples of an AR(2) in noise.
        let m = model(&[1.2, -0.5], &[], 0.3, 0.4);
        let z = simulate(&m, 40, 8);
        let n = z.len();
        let ss = StateSpace::new(&m);
        // γ(0) from the state's covariance, γ(1) = φ₁γ(0)/(1 − φ₂).
        let g0 = ss.stationary_covariance()[0];
        let mut g = vec![g0, 1.2 * g0 / 1.5];
        for h in 2..n {
            g.push(1.2 * g[h - 1] - 0.5 * g[h - 2]);
        }
        let css = DMatrix::from_fn(n, n, |i, j| g[i.abs_diff(j)]);
        let czz = &css + DMatrix::identity(n, n) * 0.4;
        let inv = czz.try_inverse().unwrap();
        let zv = nalgebra::DVector::from_column_slice(&z);
        let mean = &css * &inv * &zv;
        let cov = &css - &css * &inv * &css;
        let sm = smooth(&m, &z, true);
        for t in 0..n {
            assert!(
                (sm[t].0 - mean[t]).abs() < 1e-8,
                "t {t}: {} {}",
                sm[t].0,
                mean[t]
            );
            assert!(
                (sm[t].1 - cov[(t, t)]).abs() < 1e-8,
                "t {t}: {} {}",
                sm[t].1,
                cov[(t, t)]
            );
        }
        let fl = filter(&m, &z);
        let last = n - 1;
        assert!((fl[last].0 - sm[last].0).abs() < 1e-9 && (fl[last].1 - sm[last].1).abs() < 1e-9);
    }

    /// 100 records of an AR(p) in white noise (r fitted): how often BIC picks p, how
    /// many coefficients lie within 3 reported σ, the mean and the worst σ̂/σ − 1.
    fn ar_in_noise(truth: &ArmaModel, n: usize, seed0: u64) -> (usize, usize, f64, f64) {
        let p = truth.ar.len();
        let (mut right, mut inside, mut mean_sd, mut worst_sd) = (0, 0, 0.0, 0.0f64);
        for seed in 0..100 {
            let z = simulate(truth, n, seed0 + seed);
            let fits = fit_orders(&z, 8, 0, Noise::Free, ArmaFit::bic);
            let best = fits
                .iter()
                .min_by(|a, b| a.bic().total_cmp(&b.bic()))
                .unwrap();
            right += usize::from(best.model.ar.len() == p);
            let mut f = fits[p].clone();
            f.add_standard_errors(&z);
            for i in 0..p {
                inside += usize::from((f.model.ar[i] - truth.ar[i]).abs() < 3.0 * f.ar_se[i]);
            }
            let sd = (f.model.innovation_var / truth.innovation_var).sqrt();
            mean_sd += (sd - 1.0) / 100.0;
            worst_sd = worst_sd.max((sd - 1.0).abs());
        }
        (right, inside, mean_sd, worst_sd)
    }

    // Measurement noise of half the innovation variance, 4000 samples a record. BIC
    // picks the true order in ≥ 90 of 100 records; ≥ 97 % of the coefficients within
    // 3 reported σ (a Gaussian: 99.7 %); σ̂ within 2 % on average and 15 % on every
    // record (σ² and r trade off: σ̂ scatters ~4 % here).
    #[test]
    fn ar2_in_white_noise_is_recovered() {
        let ar2 = model(&[1.2, -0.5], &[], 1.0, 0.5);
        let (right, inside, mean, worst) = ar_in_noise(&ar2, 4000, 1000);
        assert!(
            right >= 90 && inside >= 194,
            "AR(2): order {right}, {inside} within 3σ"
        );
        assert!(mean.abs() < 0.02 && worst < 0.15, "AR(2): σ̂ {mean} {worst}");
    }

    #[test]
    fn ar4_in_white_noise_is_recovered() {
        let ar4 = model(&[1.6928, -1.6288, 1.1027, -0.5184], &[], 1.0, 0.5);
        let (right, inside, mean, worst) = ar_in_noise(&ar4, 4000, 2000);
        assert!(
            right >= 90 && inside >= 388,
            "AR(4): order {right}, {inside} within 3σ"
        );
        assert!(mean.abs() < 0.02 && worst < 0.15, "AR(4): σ̂ {mean} {worst}");
    }
}
