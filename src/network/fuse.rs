//! Maximum-likelihood fusion of an IMU array (Skog, Nilsson, Händel & Nehorai,
//! "Inertial Sensor Arrays, Maximum Likelihood, and Cramér–Rao Bound", IEEE TSP 2016).
//!
//! In the body frame, sensor k at r_k measures
//! yᵃ_k = s + ω × (ω × r_k) + ω̇ × r_k + nᵃ_k and yᵍ_k = ω + nᵍ_k, with white noises of
//! σᵃ_k, σᵍ_k per sample. θ = [ω, ω̇, s] (rad/s, rad/s², m/s²) is found by Gauss–Newton
//! from the gyros' weighted mean; the model is linear in ω̇ and s, so each iteration is a
//! weighted least-squares solve. The Fisher information is JᵀQ⁻¹J at θ, its inverse the
//! Cramér–Rao bound; directions the geometry cannot observe (ω̇ of co-located or
//! collinear sensors) are left at zero with an infinite bound.

use nalgebra::{Matrix3, SMatrix, SVector, SymmetricEigen, Vector3};

use crate::sensor::Geometry;

/// 9×9 matrix over θ = [ω, ω̇, s].
pub type Mat9 = SMatrix<f64, 9, 9>;
/// A vector over θ.
pub type Vec9 = SVector<f64, 9>;

/// One sample of every sensor, already rotated into the body frame; `None` for a
/// measurement that is not used (saturated, missing).
#[derive(Debug, Clone, Default)]
pub struct Readings {
    /// Specific force per sensor, m/s².
    pub accel: Vec<Option<Vector3<f64>>>,
    /// Angular rate per sensor, rad/s.
    pub gyro: Vec<Option<Vector3<f64>>>,
}

impl Readings {
    /// Room for `n` sensors, none read yet.
    pub fn new(n: usize) -> Readings {
        Readings {
            accel: vec![None; n],
            gyro: vec![None; n],
        }
    }

    /// Sets sensor `k`'s sample (sensor frame) rotated into the body frame by its
    /// mounting `c`; a triad at or beyond its full scale (m/s², rad/s; `None`: no
    /// limit) is left out. Returns how many triads were left out (0, 1 or 2).
    pub fn set(
        &mut self,
        k: usize,
        c: &nalgebra::Rotation3<f64>,
        accel: Vector3<f64>,
        gyro: Vector3<f64>,
        full_scale: (Option<f64>, Option<f64>),
    ) -> u32 {
        let saturated = |v: &Vector3<f64>, fs: Option<f64>| fs.is_some_and(|fs| v.amax() >= fs);
        let (sa, sg) = (
            saturated(&accel, full_scale.0),
            saturated(&gyro, full_scale.1),
        );
        self.accel[k] = (!sa).then(|| c * accel);
        self.gyro[k] = (!sg).then(|| c * gyro);
        u32::from(sa) + u32::from(sg)
    }
}

/// White-noise σ per sample of each sensor.
#[derive(Debug, Clone, PartialEq)]
pub struct Noise {
    /// Accelerometer σ per sensor, m/s².
    pub accel: Vec<f64>,
    /// Gyroscope σ per sensor, rad/s.
    pub gyro: Vec<f64>,
}

impl Noise {
    /// The same σ for all `n` sensors.
    pub fn uniform(n: usize, accel: f64, gyro: f64) -> Noise {
        Noise {
            accel: vec![accel; n],
            gyro: vec![gyro; n],
        }
    }
}

/// The fused estimate at the body origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// Angular rate, rad/s.
    pub w: Vector3<f64>,
    /// Angular acceleration, rad/s².
    pub dw: Vector3<f64>,
    /// Specific force at the origin, m/s².
    pub s: Vector3<f64>,
    /// Cramér–Rao bound of [ω, ω̇, s] at the estimate (infinite where unobservable).
    pub crlb: Mat9,
}

impl Estimate {
    /// σ of the nine components from the bound.
    pub fn sd(&self) -> [f64; 9] {
        std::array::from_fn(|i| self.crlb[(i, i)].max(0.0).sqrt())
    }
}

/// ∂/∂ω of ω × (ω × r) = ω(ω·r) − r|ω|²: (ω·r)I + ωrᵀ − 2rωᵀ.
fn centripetal_jacobian(w: &Vector3<f64>, r: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::identity() * w.dot(r) + w * r.transpose() - r * w.transpose() * 2.0
}

/// Adds J ᵀJ/σ² and Jᵀe/σ² of one accelerometer: e = y − (s + ω×(ω×r) + ω̇×r).
fn add_accel(
    m: &mut Mat9,
    b: &mut Vec9,
    theta: &Vec9,
    r: &Vector3<f64>,
    y: Option<&Vector3<f64>>,
    var: f64,
) {
    let w = theta.fixed_rows::<3>(0).into_owned();
    let dw = theta.fixed_rows::<3>(3).into_owned();
    let s = theta.fixed_rows::<3>(6).into_owned();
    let mut j = SMatrix::<f64, 3, 9>::zeros();
    j.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&centripetal_jacobian(&w, r));
    // ω̇ × r = −[r]× ω̇
    j.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(-r.cross_matrix()));
    j.fixed_view_mut::<3, 3>(0, 6)
        .copy_from(&Matrix3::identity());
    *m += j.transpose() * j / var;
    if let Some(y) = y {
        let e = y - (s + w.cross(&w.cross(r)) + dw.cross(r));
        *b += j.transpose() * e / var;
    }
}

/// Adds a gyro's terms: e = y − ω.
fn add_gyro(m: &mut Mat9, b: &mut Vec9, theta: &Vec9, y: Option<&Vector3<f64>>, var: f64) {
    for i in 0..3 {
        m[(i, i)] += 1.0 / var;
    }
    if let Some(y) = y {
        let w = theta.fixed_rows::<3>(0).into_owned();
        b.fixed_rows_mut::<3>(0).add_assign(&((y - w) / var));
    }
}

use std::ops::AddAssign;

/// The pseudo-inverse of a symmetric positive semi-definite matrix: eigenvalues below
/// 1e-12 of the largest are treated as zero (and their directions as unobservable).
fn pseudo_inverse(m: &Mat9) -> (Mat9, Vec<Vector3<f64>>) {
    let e = SymmetricEigen::new(*m);
    let top = e.eigenvalues.iter().cloned().fold(0.0, f64::max);
    let mut inv = Mat9::zeros();
    let mut null = Vec::new();
    for i in 0..9 {
        let v = e.eigenvectors.column(i);
        let l = e.eigenvalues[i];
        if l > top * 1e-12 {
            inv += v * v.transpose() / l;
        } else {
            null.push(Vector3::new(v[3], v[4], v[5]));
        }
    }
    (inv, null)
}

/// The Fisher information of θ for `geometry` with `noise`, at rate `w`, over the
/// sensors whose accelerometer (`accel[k]`) and gyro (`gyro[k]`) are used.
pub fn fisher(
    geometry: &Geometry,
    noise: &Noise,
    w: &Vector3<f64>,
    accel: &[bool],
    gyro: &[bool],
) -> Mat9 {
    let mut theta = Vec9::zeros();
    theta.fixed_rows_mut::<3>(0).copy_from(w);
    let mut m = Mat9::zeros();
    let mut b = Vec9::zeros();
    for (k, mount) in geometry.sensors.iter().enumerate() {
        if accel[k] {
            add_accel(
                &mut m,
                &mut b,
                &theta,
                &mount.r,
                None,
                noise.accel[k].powi(2),
            );
        }
        if gyro[k] {
            add_gyro(&mut m, &mut b, &theta, None, noise.gyro[k].powi(2));
        }
    }
    m
}

/// The Cramér–Rao bound of θ (the pseudo-inverse of [`fisher`], infinite variance
/// along unobservable directions).
pub fn crlb(geometry: &Geometry, noise: &Noise, w: &Vector3<f64>) -> Mat9 {
    let all = vec![true; geometry.len()];
    bound(&fisher(geometry, noise, w, &all, &all))
}

fn bound(info: &Mat9) -> Mat9 {
    let (mut inv, null) = pseudo_inverse(info);
    for v in null {
        for i in 0..3 {
            if v[i].abs() > 1e-6 {
                inv[(3 + i, 3 + i)] = f64::INFINITY;
            }
        }
    }
    inv
}

/// Gauss–Newton iterations at most; it converges in two or three from the gyro mean.
const ITERATIONS: usize = 8;

/// The ML estimate of θ from one sample of the array; `None` when no gyro or fewer
/// than one accelerometer is usable.
pub fn fuse(geometry: &Geometry, noise: &Noise, y: &Readings) -> Option<Estimate> {
    let n = geometry.len();
    // Start: the gyros' weighted mean, the accelerometers' weighted mean for s.
    let (mut wsum, mut wn) = (Vector3::zeros(), 0.0);
    let (mut ssum, mut sn) = (Vector3::zeros(), 0.0);
    for k in 0..n {
        if let Some(g) = y.gyro[k] {
            let inv = 1.0 / noise.gyro[k].powi(2);
            wsum += g * inv;
            wn += inv;
        }
        if let Some(a) = y.accel[k] {
            let inv = 1.0 / noise.accel[k].powi(2);
            ssum += a * inv;
            sn += inv;
        }
    }
    if wn == 0.0 || sn == 0.0 {
        return None;
    }
    if geometry.radius() == 0.0 {
        // Co-located sensors: the ML estimate is the weighted mean; ω̇ is unobservable.
        let mut crlb = Mat9::zeros();
        for i in 0..3 {
            crlb[(i, i)] = 1.0 / wn;
            crlb[(3 + i, 3 + i)] = f64::INFINITY;
            crlb[(6 + i, 6 + i)] = 1.0 / sn;
        }
        return Some(Estimate {
            w: wsum / wn,
            dw: Vector3::zeros(),
            s: ssum / sn,
            crlb,
        });
    }
    let mut theta = Vec9::zeros();
    theta.fixed_rows_mut::<3>(0).copy_from(&(wsum / wn));
    theta.fixed_rows_mut::<3>(6).copy_from(&(ssum / sn));
    let mut info = Mat9::zeros();
    for _ in 0..ITERATIONS {
        let mut m = Mat9::zeros();
        let mut b = Vec9::zeros();
        for (k, mount) in geometry.sensors.iter().enumerate() {
            if let Some(a) = &y.accel[k] {
                add_accel(
                    &mut m,
                    &mut b,
                    &theta,
                    &mount.r,
                    Some(a),
                    noise.accel[k].powi(2),
                );
            }
            if let Some(g) = &y.gyro[k] {
                add_gyro(&mut m, &mut b, &theta, Some(g), noise.gyro[k].powi(2));
            }
        }
        let (inv, _) = pseudo_inverse(&m);
        let step = inv * b;
        theta += step;
        info = m;
        let scale = 1.0 + theta.norm();
        if step.norm() < 1e-12 * scale {
            break;
        }
    }
    let v = |i: usize| theta.fixed_rows::<3>(i).into_owned();
    Some(Estimate {
        w: v(0),
        dw: v(3),
        s: v(6),
        crlb: bound(&info),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn noiseless_readings_give_the_motion_back() {
        let g = Geometry::preset("tetra", Some(0.2)).unwrap();
        let (w, dw, s) = (
            Vector3::new(3.0, -2.0, 5.0),
            Vector3::new(10.0, 4.0, -7.0),
            Vector3::new(0.5, 9.0, 1.0),
        );
        let y = Readings {
            accel: g
                .sensors
                .iter()
                .map(|m| Some(s + w.cross(&w.cross(&m.r)) + dw.cross(&m.r)))
                .collect(),
            gyro: vec![Some(w); 4],
        };
        let e = fuse(&g, &Noise::uniform(4, 0.04, 0.002), &y).unwrap();
        assert!((e.w - w).norm() < 1e-9);
        assert!((e.dw - dw).norm() < 1e-7);
        assert!((e.s - s).norm() < 1e-9);
    }

    #[test]
    fn co_located_sensors_average_and_leave_the_angular_acceleration_unobserved() {
        let g = Geometry::preset("point:4", None).unwrap();
        let y = Readings {
            accel: (0..4)
                .map(|k| Some(Vector3::new(k as f64, 0.0, 9.8)))
                .collect(),
            gyro: (0..4)
                .map(|k| Some(Vector3::new(0.0, k as f64, 0.0)))
                .collect(),
        };
        let e = fuse(&g, &Noise::uniform(4, 0.04, 0.002), &y).unwrap();
        assert!((e.s - Vector3::new(1.5, 0.0, 9.8)).norm() < 1e-12);
        assert!((e.w - Vector3::new(0.0, 1.5, 0.0)).norm() < 1e-12);
        let sd = e.sd();
        assert!((sd[0] - 0.001).abs() < 1e-12 && (sd[6] - 0.02).abs() < 1e-12);
        assert!(sd[3].is_infinite());
    }
}
