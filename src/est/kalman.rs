//! Estimators that respect the history of the signal (thesis 3.4): a Kalman filter per
//! axis on a random-walk or constant-velocity signal model, its Rauch–Tung–Striebel
//! smoother, and process noise by maximum likelihood on the innovations.

use nalgebra::{Matrix2, Vector2};

/// The signal's state-space model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[serde(rename_all = "lowercase")]
pub enum SignalModel {
    /// x_{k+1} = x_k + w, Var w = q·Δt (q in units²/s).
    Rw,
    /// Value and rate, the rate a random walk: F = [[1, Δt], [0, 1]],
    /// Q = q·[[Δt³/3, Δt²/2], [Δt²/2, Δt]] (q in units²/s³).
    Cv,
}

/// Filtered or smoothed estimate and its variance at one sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// The signal, units.
    pub value: f64,
    /// Its variance, units².
    pub variance: f64,
}

/// One axis's filter state.
#[derive(Debug, Clone)]
pub struct Filter {
    model: SignalModel,
    q: f64,
    r: f64,
    x: Vector2<f64>,
    p: Matrix2<f64>,
    last_t: Option<f64>,
    /// Σ (ln S + ν²/S) so far: −2 log-likelihood up to a constant (0 when unscored).
    pub neg2_log_likelihood: f64,
    scored: bool,
}

/// What the smoother needs from each forward step: the interval and the filtered
/// state. The smoother forms the prediction into the next step again from them, by
/// the filter's own code, so it is the filter's prediction to the bit.
#[derive(Debug, Clone, Copy)]
pub struct Step {
    dt: f64,
    x: Vector2<f64>,
    p: Matrix2<f64>,
}

/// The process noise Q over `dt` (s) for noise density `q`.
fn process_noise(model: SignalModel, dt: f64, q: f64) -> Matrix2<f64> {
    match model {
        SignalModel::Rw => Matrix2::new(q * dt, 0.0, 0.0, 0.0),
        SignalModel::Cv => Matrix2::new(dt.powi(3) / 3.0, dt * dt / 2.0, dt * dt / 2.0, dt) * q,
    }
}

/// The prediction over `dt` (s) from the filtered `x`, `p`: F x and F P Fᵀ + Q.
///
/// Written out for each F: the products by F's zeros and ones are left out, and the
/// other terms are summed in the order of the general 2×2 products (Σⱼ aᵢⱼ bⱼₖ), so
/// the bits are those of `f * p * f.transpose() + q` (a product by 1 is exact, and
/// adding a product by 0 changes nothing).
#[inline]
fn predict(
    model: SignalModel,
    dt: f64,
    q: f64,
    x: &Vector2<f64>,
    p: &Matrix2<f64>,
) -> (Vector2<f64>, Matrix2<f64>) {
    let noise = process_noise(model, dt, q);
    match model {
        // F = [[1, 0], [0, 0]].
        SignalModel::Rw => (
            Vector2::new(x[0], 0.0),
            Matrix2::new(p[(0, 0)], 0.0, 0.0, 0.0) + noise,
        ),
        // F = [[1, Δt], [0, 1]]: F P = [[p00 + Δt p10, p01 + Δt p11], [p10, p11]].
        SignalModel::Cv => {
            let (fp00, fp01) = (p[(0, 0)] + dt * p[(1, 0)], p[(0, 1)] + dt * p[(1, 1)]);
            let (fp10, fp11) = (p[(1, 0)], p[(1, 1)]);
            let fpf = Matrix2::new(fp00 + fp01 * dt, fp01, fp10 + fp11 * dt, fp11);
            (Vector2::new(x[0] + dt * x[1], x[1]), fpf + noise)
        }
    }
}

/// P Fᵀ of the constant-velocity model, for the smoother's gain, written out as
/// [`predict`] writes F P Fᵀ (the same bits as `p * f.transpose()`).
#[inline]
fn cv_times_f_transposed(dt: f64, p: &Matrix2<f64>) -> Matrix2<f64> {
    Matrix2::new(
        p[(0, 0)] + p[(0, 1)] * dt,
        p[(0, 1)],
        p[(1, 0)] + p[(1, 1)] * dt,
        p[(1, 1)],
    )
}

/// The Joseph form (I − K H) P (I − K H)ᵀ + K R Kᵀ with H = [1, 0], written out as
/// [`predict`] writes its products (the same bits as the general 2×2 products).
#[inline]
fn joseph(p: &Matrix2<f64>, k: &Vector2<f64>, r: f64) -> Matrix2<f64> {
    // I − K H = [[1 − k0, 0], [−k1, 1]].
    let (a, b) = (1.0 - k[0], -k[1]);
    let (ip00, ip01) = (a * p[(0, 0)], a * p[(0, 1)]);
    let (ip10, ip11) = (b * p[(0, 0)] + p[(1, 0)], b * p[(0, 1)] + p[(1, 1)]);
    let ipi = Matrix2::new(ip00 * a, ip00 * b + ip01, ip10 * a, ip10 * b + ip11);
    ipi + k * k.transpose() * r
}

impl Filter {
    /// A filter with process noise `q` and measurement variance `r` (units²).
    pub fn new(model: SignalModel, q: f64, r: f64) -> Filter {
        Filter {
            model,
            q,
            r,
            x: Vector2::zeros(),
            p: Matrix2::zeros(),
            last_t: None,
            neg2_log_likelihood: 0.0,
            scored: true,
        }
    }

    /// The same filter without the likelihood: the same estimates, without a
    /// logarithm per sample, for a pass that wants only the estimates
    /// (`neg2_log_likelihood` stays 0).
    pub fn unscored(mut self) -> Filter {
        self.scored = false;
        self
    }

    /// Takes measurement `z` at time `t`; returns the filtered estimate and the step.
    pub fn update(&mut self, t: f64, z: f64) -> (Estimate, Step) {
        let Some(last) = self.last_t else {
            self.last_t = Some(t);
            self.x = Vector2::new(z, 0.0);
            // The rate starts unknown: a prior wide enough not to matter.
            let rate_var = if self.model == SignalModel::Cv {
                1e6 * self.r.max(1e-30)
            } else {
                0.0
            };
            self.p = Matrix2::new(self.r, 0.0, 0.0, rate_var);
            let est = Estimate {
                value: z,
                variance: self.r,
            };
            return (
                est,
                Step {
                    dt: 0.0,
                    x: self.x,
                    p: self.p,
                },
            );
        };
        let dt = (t - last).max(0.0);
        self.last_t = Some(t);
        let (x_pred, p_pred) = predict(self.model, dt, self.q, &self.x, &self.p);
        let s = p_pred[(0, 0)] + self.r;
        let k = Vector2::new(p_pred[(0, 0)], p_pred[(1, 0)]) / s;
        let nu = z - x_pred[0];
        if self.scored {
            self.neg2_log_likelihood += s.ln() + nu * nu / s;
        }
        self.x = x_pred + k * nu;
        // Joseph form keeps P symmetric and positive.
        self.p = joseph(&p_pred, &k, self.r);
        let est = Estimate {
            value: self.x[0],
            variance: self.p[(0, 0)],
        };
        (
            est,
            Step {
                dt,
                x: self.x,
                p: self.p,
            },
        )
    }
}

/// Rauch–Tung–Striebel smoothing of forward `steps` (Rauch, Tung & Striebel 1965).
pub fn smooth(model: SignalModel, q: f64, steps: &[Step]) -> Vec<Estimate> {
    let mut out = vec![
        Estimate {
            value: 0.0,
            variance: 0.0
        };
        steps.len()
    ];
    smooth_each(model, q, steps, true, |k, e| out[k] = e);
    out
}

/// [`smooth`], handing each sample's estimate to `put(k, estimate)`, last first, instead
/// of collecting them (the caller writes them where it wants them: over the record's
/// own values, say). Without `variances` the smoothed covariance is not formed and
/// each variance is NaN; the values are the same bits either way (they never read it).
pub fn smooth_each(
    model: SignalModel,
    q: f64,
    steps: &[Step],
    variances: bool,
    mut put: impl FnMut(usize, Estimate),
) {
    let n = steps.len();
    if n == 0 {
        return;
    }
    let mut xs = steps[n - 1].x;
    let mut ps = steps[n - 1].p;
    let variance = |ps: &Matrix2<f64>| if variances { ps[(0, 0)] } else { f64::NAN };
    put(
        n - 1,
        Estimate {
            value: xs[0],
            variance: variance(&ps),
        },
    );
    for k in (0..n - 1).rev() {
        let next = &steps[k + 1];
        let (x_pred, pp) = predict(model, next.dt, q, &steps[k].x, &steps[k].p);
        let g = if model == SignalModel::Rw {
            let d = pp[(0, 0)];
            Matrix2::new(
                if d > 0.0 { steps[k].p[(0, 0)] / d } else { 0.0 },
                0.0,
                0.0,
                0.0,
            )
        } else {
            cv_times_f_transposed(next.dt, &steps[k].p)
                * pp.try_inverse().unwrap_or_else(Matrix2::zeros)
        };
        xs = steps[k].x + g * (xs - x_pred);
        if variances {
            ps = steps[k].p + g * (ps - pp) * g.transpose();
        }
        put(
            k,
            Estimate {
                value: xs[0],
                variance: variance(&ps),
            },
        );
    }
}

/// Process noise fitted by [`fit_q`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QFit {
    /// The q maximising the innovation likelihood (rw: units²/s; cv: units²/s³).
    pub q: f64,
    /// Whether the data tell it apart from the lowest q searched (10⁻¹⁴ of the
    /// scale r/Δt or r/Δt³, in effect 0): false for a still or steady signal, on
    /// which a filter with the fitted q holds its estimate and lags later motion.
    pub identified: bool,
}

/// Critical value of the likelihood-ratio test of q = 0 at 5 %. q = 0 lies on the
/// boundary of q's range, so the statistic is an equal mixture of χ²₀ and χ²₁ (Self &
/// Liang 1987, JASA 82:605), whose 95 % point is χ²₁'s 90 % point.
pub const Q_ZERO_CRITICAL: f64 = 2.705543454095404;

/// Process noise q maximising the innovation likelihood of `z` at times `t` for
/// measurement variance `r` (golden-section search on log q over twenty decades), and
/// whether it is told apart from the lowest q searched ([`Q_ZERO_CRITICAL`]).
pub fn fit_q(model: SignalModel, t: &[f64], z: &[f64], r: f64) -> QFit {
    let dt = crate::sensor::mean_interval(t).unwrap_or(1.0);
    let center = match model {
        SignalModel::Rw => r / dt,
        SignalModel::Cv => r / dt.powi(3),
    };
    let cost = |lq: f64| {
        let mut f = Filter::new(model, lq.exp(), r);
        for (ti, zi) in t.iter().zip(z) {
            f.update(*ti, *zi);
        }
        f.neg2_log_likelihood
    };
    // The search's floor, log q: in effect q = 0, and what the fitted q is tested against.
    let floor = (center * 1e-14).ln();
    let (mut a, mut b) = (floor, (center * 1e6).ln());
    let phi = 0.5 * (5f64.sqrt() - 1.0);
    let (mut c, mut d) = (b - phi * (b - a), a + phi * (b - a));
    let (mut fc, mut fd) = (cost(c), cost(d));
    for _ in 0..60 {
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - phi * (b - a);
            fc = cost(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + phi * (b - a);
            fd = cost(d);
        }
        if b - a < 1e-3 {
            break;
        }
    }
    QFit {
        q: (0.5 * (a + b)).exp(),
        identified: cost(floor) - fc.min(fd) > Q_ZERO_CRITICAL,
    }
}

/// Per-sample white-noise variance of a smooth signal from its second differences:
/// Var(x_{k+1} − 2x_k + x_{k−1}) = 6σ² when the signal's own curvature is negligible.
pub fn noise_variance_from_data(z: &[f64]) -> f64 {
    if z.len() < 3 {
        return 0.0;
    }
    let d: Vec<f64> = z.windows(3).map(|w| w[2] - 2.0 * w[1] + w[0]).collect();
    let m = d.iter().sum::<f64>() / d.len() as f64;
    d.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (d.len() as f64 - 1.0).max(1.0) / 6.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_written_out_products_are_the_general_products_to_the_bit() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand::rngs::StdRng::seed_from_u64(23);
        for _ in 0..20_000 {
            let mut v = || rng.random_range(-1.0..1.0) * 10f64.powi(rng.random_range(-9..4));
            let p = Matrix2::new(v(), v(), v(), v());
            let (x, k) = (Vector2::new(v(), v()), Vector2::new(v(), v()));
            let (dt, q, r) = (v().abs(), v().abs(), v().abs());
            let f = Matrix2::new(1.0, dt, 0.0, 1.0);
            let (x_cv, p_cv) = predict(SignalModel::Cv, dt, q, &x, &p);
            assert_eq!(x_cv, f * x);
            assert_eq!(
                p_cv,
                f * p * f.transpose() + process_noise(SignalModel::Cv, dt, q)
            );
            assert_eq!(cv_times_f_transposed(dt, &p), p * f.transpose());
            let f = Matrix2::new(1.0, 0.0, 0.0, 0.0);
            let (x_rw, p_rw) = predict(SignalModel::Rw, dt, q, &x, &p);
            assert_eq!(x_rw, f * Vector2::new(x[0], 0.0));
            assert_eq!(
                p_rw,
                f * p * f.transpose() + process_noise(SignalModel::Rw, dt, q)
            );
            let i_kh = Matrix2::new(1.0 - k[0], 0.0, -k[1], 1.0);
            let general = i_kh * p * i_kh.transpose() + k * k.transpose() * r;
            assert_eq!(joseph(&p, &k, r), general);
        }
    }

    #[test]
    fn an_unscored_filter_gives_the_same_estimates_without_the_likelihood() {
        for model in [SignalModel::Rw, SignalModel::Cv] {
            let mut scored = Filter::new(model, 1e-3, 0.01);
            let mut unscored = Filter::new(model, 1e-3, 0.01).unscored();
            for k in 0..500 {
                let t = k as f64 * 0.005 + if k % 7 == 0 { 1e-4 } else { 0.0 };
                let z = (t * 3.0).sin() + if k % 2 == 0 { 0.1 } else { -0.1 };
                let (a, _) = scored.update(t, z);
                let (b, _) = unscored.update(t, z);
                assert_eq!((a.value, a.variance), (b.value, b.variance));
            }
            assert!(scored.neg2_log_likelihood != 0.0);
            assert_eq!(unscored.neg2_log_likelihood, 0.0);
        }
    }

    #[test]
    fn smoothing_without_variances_gives_the_same_values() {
        for model in [SignalModel::Rw, SignalModel::Cv] {
            let mut f = Filter::new(model, 1e-3, 0.01).unscored();
            let steps: Vec<Step> = (0..2000)
                .map(|k| {
                    let t = k as f64 * 0.005 + if k % 7 == 0 { 1e-4 } else { 0.0 };
                    f.update(t, (t * 3.0).sin() + if k % 2 == 0 { 0.1 } else { -0.1 })
                        .1
                })
                .collect();
            let with = smooth(model, 1e-3, &steps);
            let mut seen = vec![false; steps.len()];
            smooth_each(model, 1e-3, &steps, false, |k, e| {
                assert_eq!(e.value.to_bits(), with[k].value.to_bits(), "{model:?} {k}");
                assert!(e.variance.is_nan() && with[k].variance > 0.0);
                seen[k] = true;
            });
            assert!(seen.iter().all(|&s| s));
        }
    }

    #[test]
    fn a_constant_is_smoothed_to_itself_and_the_last_state_is_the_filtered_one() {
        // The smoother forms each prediction again from the stored filtered state: on a
        // record that the filter tracks exactly (a constant), so does the smoother.
        let mut f = Filter::new(SignalModel::Cv, 1e-6, 1e-4);
        let steps: Vec<Step> = (0..200).map(|k| f.update(k as f64 * 0.01, 2.5).1).collect();
        let out = smooth(SignalModel::Cv, 1e-6, &steps);
        for e in &out {
            assert!((e.value - 2.5).abs() < 1e-12, "{}", e.value);
            assert!(e.variance > 0.0 && e.variance <= 1e-4);
        }
        // And the last smoothed state is the filtered one.
        assert_eq!(out[199].value, steps[199].x[0]);
    }

    #[test]
    fn q_is_told_from_zero_at_the_tests_level_and_not_on_a_constant() {
        // Monte Carlo, 2000 samples at 100 Hz, σ = 0.1 known, 200 seeds a case.
        // A constant in white noise: q = 0 is true, so the test at 5 % tells it apart
        // in about 5 % of the records (the boundary mixture's level; the search's
        // floor and its last bracket make it a little less): at most 10 %, 3.2
        // binomial SD above 5 %. A random walk whose spread over the record is about
        // σ (rw, q·Δt = r/2000) and a constant velocity driven by q·Δt³ = r/10⁷ (cv):
        // told apart in at least 95 % of the records.
        use rand::SeedableRng;
        use rand_distr::{Distribution, Normal};
        let (n, dt, sigma) = (2000, 0.01, 0.1);
        let r = sigma * sigma;
        let t: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
        let unit = Normal::new(0.0, 1.0).unwrap();
        let share_identified = |model: SignalModel, drive: f64| {
            let mut identified = 0;
            for seed in 0..200u64 {
                let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
                let (mut x, mut v) = (1.0, 0.0);
                let z: Vec<f64> = (0..n)
                    .map(|_| {
                        match model {
                            SignalModel::Rw => x += drive.sqrt() * unit.sample(&mut rng),
                            SignalModel::Cv => {
                                v += drive.sqrt() / dt * unit.sample(&mut rng);
                                x += v * dt;
                            }
                        }
                        x + sigma * unit.sample(&mut rng)
                    })
                    .collect();
                identified += usize::from(fit_q(model, &t, &z, r).identified);
            }
            identified as f64 / 200.0
        };
        for model in [SignalModel::Rw, SignalModel::Cv] {
            let still = share_identified(model, 0.0);
            assert!(still <= 0.10, "{model:?} constant: {still}");
        }
        let walk = share_identified(SignalModel::Rw, r / 2000.0);
        assert!(walk >= 0.95, "random walk: {walk}");
        let rate = share_identified(SignalModel::Cv, r / 1e7);
        assert!(rate >= 0.95, "constant velocity: {rate}");
    }
}
