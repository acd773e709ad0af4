//! Accelerometer calibration from static orientations.
//!
//! Frosio, Pedersini & Borghese, "Autocalibration of MEMS accelerometers" (IEEE TIM
//! 2009), as the thesis uses it (3.2.2–3.2.3): A = S(V − O) with S symmetric, nine
//! parameters, fitted so that |S(V_k − O)| = g over N ≥ 9 orientations; residuals
//! e_k = |S(V_k − O)|² − g² (thesis eq. 3.5–3.7 with the square explicit).
//! The `full` model is imu_tk's: A = T·K·(V − b) with T unit lower-triangular
//! misalignment, K diagonal scale.

use nalgebra::{DMatrix, Matrix3, Vector3};

use super::lm::{self, Problem, Solution};

/// Which accelerometer model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[serde(rename_all = "lowercase")]
pub enum AccelModel {
    /// Symmetric S and offset O (thesis eq. 3.3; Frosio 2009).
    Frosio,
    /// Lower-triangular misalignment × diagonal scale, and bias (imu_tk).
    Full,
    /// Per-axis scale and offset (S diagonal): six parameters, which six orientations
    /// (each axis up and down) determine.
    Diagonal,
}

/// Parameter vector of the Frosio model, in the thesis's order
/// (Sxx, Syy, Szz, Sxy, Sxz, Syz, Ox, Oy, Oz).
pub fn frosio_matrix(p: &[f64]) -> (Matrix3<f64>, Vector3<f64>) {
    let s = Matrix3::new(p[0], p[3], p[4], p[3], p[1], p[5], p[4], p[5], p[2]);
    (s, Vector3::new(p[6], p[7], p[8]))
}

/// Parameter vector of the full model (αyx, αzx, αzy, kx, ky, kz, bx, by, bz) as (T·K, b).
pub fn full_matrix(p: &[f64]) -> (Matrix3<f64>, Vector3<f64>) {
    let t = Matrix3::new(1.0, 0.0, 0.0, p[0], 1.0, 0.0, p[1], p[2], 1.0);
    let k = Matrix3::from_diagonal(&Vector3::new(p[3], p[4], p[5]));
    (t * k, Vector3::new(p[6], p[7], p[8]))
}

/// The fit problem over averaged positions `v` (input units) for gravity `g`.
pub struct Positions<'a> {
    /// Averaged outputs.
    pub v: &'a [[f64; 3]],
    /// Gravity, m/s².
    pub g: f64,
    /// Model.
    pub model: AccelModel,
    /// Relative weight of each position (its sample count: the variance of an average
    /// falls as 1/n), or `None` for equal weights. Residuals are scaled by √(w/w̄).
    pub weights: Option<&'a [f64]>,
}

impl Positions<'_> {
    /// √(w_k / w̄) for position k.
    fn scale(&self, k: usize) -> f64 {
        match self.weights {
            None => 1.0,
            Some(w) => {
                let mean = w.iter().sum::<f64>() / w.len() as f64;
                (w[k] / mean).sqrt()
            }
        }
    }

    /// (S, O) of parameters `p` for this model.
    pub fn matrices(&self, p: &[f64]) -> (Matrix3<f64>, Vector3<f64>) {
        match self.model {
            AccelModel::Frosio => frosio_matrix(p),
            AccelModel::Full => full_matrix(p),
            AccelModel::Diagonal => (
                Matrix3::from_diagonal(&Vector3::new(p[0], p[1], p[2])),
                Vector3::new(p[3], p[4], p[5]),
            ),
        }
    }

    /// |S(V_k − O)| − g per position, m/s².
    pub fn norm_errors(&self, p: &[f64]) -> Vec<f64> {
        let (s, o) = self.matrices(p);
        self.v
            .iter()
            .map(|v| (s * (Vector3::from(*v) - o)).norm() - self.g)
            .collect()
    }
}

impl Problem for Positions<'_> {
    fn residuals(&self, p: &[f64], r: &mut Vec<f64>) {
        let (s, o) = self.matrices(p);
        r.clear();
        r.extend(self.v.iter().enumerate().map(|(k, v)| {
            ((s * (Vector3::from(*v) - o)).norm_squared() - self.g * self.g) * self.scale(k)
        }));
    }

    fn jacobian(&self, p: &[f64], r_len: usize) -> DMatrix<f64> {
        if self.model != AccelModel::Frosio {
            return numeric(self, p, r_len);
        }
        let (s, o) = frosio_matrix(p);
        let mut j = DMatrix::zeros(r_len, 9);
        for (k, v) in self.v.iter().enumerate() {
            let u = Vector3::from(*v) - o;
            let a = s * u;
            // ∂|a|²/∂S_ii = 2 a_i u_i; ∂/∂S_ij (= S_ji) = 2(a_i u_j + a_j u_i); ∂/∂O = −2 Sᵀa.
            j[(k, 0)] = 2.0 * a[0] * u[0];
            j[(k, 1)] = 2.0 * a[1] * u[1];
            j[(k, 2)] = 2.0 * a[2] * u[2];
            j[(k, 3)] = 2.0 * (a[0] * u[1] + a[1] * u[0]);
            j[(k, 4)] = 2.0 * (a[0] * u[2] + a[2] * u[0]);
            j[(k, 5)] = 2.0 * (a[1] * u[2] + a[2] * u[1]);
            let d = -2.0 * s.transpose() * a;
            j[(k, 6)] = d[0];
            j[(k, 7)] = d[1];
            j[(k, 8)] = d[2];
            let w = self.scale(k);
            for c in 0..9 {
                j[(k, c)] *= w;
            }
        }
        j
    }
}

fn numeric(p: &impl Problem, x: &[f64], r_len: usize) -> DMatrix<f64> {
    struct Wrap<'a, P: Problem>(&'a P);
    impl<P: Problem> Problem for Wrap<'_, P> {
        fn residuals(&self, p: &[f64], r: &mut Vec<f64>) {
            self.0.residuals(p, r)
        }
    }
    Wrap(p).jacobian(x, r_len)
}

/// Initial values: the thesis's Table 3.1 for SI input (S = I with 0.02 cross terms,
/// O = 0); for raw counts, O at the centre of the positions and S = I·g/mean radius.
pub fn initial(v: &[[f64; 3]], g: f64, model: AccelModel, raw: bool) -> Vec<f64> {
    let (scale, o) = if raw {
        let n = v.len() as f64;
        let c: [f64; 3] = std::array::from_fn(|i| v.iter().map(|p| p[i]).sum::<f64>() / n);
        let r = v
            .iter()
            .map(|p| (Vector3::from(*p) - Vector3::from(c)).norm())
            .sum::<f64>()
            / n;
        (g / r, c)
    } else {
        (1.0, [0.0; 3])
    };
    match model {
        AccelModel::Frosio => {
            let cross = if raw { 0.0 } else { 0.02 };
            vec![scale, scale, scale, cross, cross, cross, o[0], o[1], o[2]]
        }
        AccelModel::Full => vec![0.0, 0.0, 0.0, scale, scale, scale, o[0], o[1], o[2]],
        AccelModel::Diagonal => vec![scale, scale, scale, o[0], o[1], o[2]],
    }
}

/// Fits the model by Levenberg–Marquardt.
pub fn fit_lm(problem: &Positions, p0: &[f64]) -> Solution {
    lm::solve(problem, p0, 500)
}

/// Fits the Frosio model by Nelder–Mead on E = (1/N) Σ e_k² (thesis eq. 3.7, as
/// MATLAB's fminsearch), from `p0`; returns the parameters.
pub fn fit_nelder_mead(problem: &Positions, p0: &[f64]) -> Result<Vec<f64>, String> {
    use argmin::core::{CostFunction, Executor};
    use argmin::solver::neldermead::NelderMead;

    struct Cost<'a, 'b>(&'a Positions<'b>);
    impl CostFunction for Cost<'_, '_> {
        type Param = Vec<f64>;
        type Output = f64;
        fn cost(&self, p: &Vec<f64>) -> Result<f64, argmin::core::Error> {
            let mut r = Vec::new();
            self.0.residuals(p, &mut r);
            Ok(r.iter().map(|e| e * e).sum::<f64>() / r.len() as f64)
        }
    }
    let mut p = p0.to_vec();
    // Restarts from the last optimum, as fminsearch users do, until it stops moving.
    for _ in 0..6 {
        let mut simplex = vec![p.clone()];
        for i in 0..p.len() {
            let mut q = p.clone();
            q[i] += if q[i].abs() > 1e-9 { 0.05 * q[i] } else { 1e-3 };
            simplex.push(q);
        }
        let solver = NelderMead::new(simplex)
            .with_sd_tolerance(1e-30)
            .map_err(|e| e.to_string())?;
        let res = Executor::new(Cost(problem), solver)
            .configure(|s| s.max_iters(40_000))
            .run()
            .map_err(|e| e.to_string())?;
        let best = res
            .state()
            .best_param
            .clone()
            .ok_or("Nelder–Mead found no point")?;
        let moved = best
            .iter()
            .zip(&p)
            .map(|(a, b)| (a - b).abs() / b.abs().max(1e-9))
            .fold(0.0, f64::max);
        p = best;
        if moved < 1e-12 {
            break;
        }
    }
    Ok(p)
}
