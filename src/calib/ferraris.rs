//! The Ferraris calibration (Ferraris, Grimaldi & Parvis, "Procedure for effortless
//! in-field calibration of three-axis rate gyros and accelerometers", Sensors and
//! Materials 7, 1995), as imucal (Küderle et al., JOSS 2022) computes it: six static
//! faces (each axis up and down) and one turn of known angle about each axis.
//!
//! Accelerometer (eq. 19–23): with U₊, U₋ the 3×3 matrices whose columns are the mean
//! outputs with +x, +y, +z (resp. −x, −y, −z) up, the offset is diag((U₊ + U₋)/2) and
//! U_d = U₊ − U₋ = 2g·K·R, so A = (U_d / 2g)⁻¹(V − O); K is the diagonal of U_d's row
//! norms over 2g (the scales), R = K⁻¹U_d/2g the misalignment.
//! Gyroscope: the offset is the mean over the six faces; the acceleration sensitivity
//! K_ga = (U_g₊ − U_g₋)/2g (eq. 9); over each turn the rate less the offset and K_ga·A
//! is integrated (eq. 13–14), giving W whose column j is turn j's integral; with the
//! known angles Θ (sign from the data), M = W·Θ⁻¹ = K_g·R_g (eq. 12, 15) and
//! ω = M⁻¹(V − O − K_ga·A).
//!
//! ```
//! use imukit::calib::ferraris::{Faces, accel_from_faces};
//! use nalgebra::{Matrix3, Vector3};
//!
//! // A sensor reading 1 % high on every axis with a 0.1 m/s² offset on x.
//! let g = 9.81;
//! let read = |a: Vector3<f64>| a * 1.01 + Vector3::new(0.1, 0.0, 0.0);
//! let faces = Faces {
//!     plus: Matrix3::from_columns(&[read(Vector3::x() * g), read(Vector3::y() * g), read(Vector3::z() * g)]),
//!     minus: Matrix3::from_columns(&[read(-Vector3::x() * g), read(-Vector3::y() * g), read(-Vector3::z() * g)]),
//! };
//! let a = accel_from_faces(&faces, g).unwrap();
//! assert!((a.o - Vector3::new(0.1, 0.0, 0.0)).norm() < 1e-12);
//! assert!((a.scales - Vector3::repeat(1.01)).norm() < 1e-12);
//! assert!((a.s * (read(Vector3::z() * g) - a.o) - Vector3::z() * g).norm() < 1e-9);
//! ```

use nalgebra::{Matrix3, Vector3};

use super::Error as CalibError;

/// The mean outputs of the six faces: column j of `plus` with axis j up, of `minus`
/// with it down.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Faces {
    /// +x, +y, +z up.
    pub plus: Matrix3<f64>,
    /// −x, −y, −z up.
    pub minus: Matrix3<f64>,
}

/// A triad's correction and its factors: S = (K·R)⁻¹, K the scales, R the misalignment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Correction {
    /// The correction S: A = S(V − O), or ω = S(V − O − K_ga·A); SI units per input unit.
    pub s: Matrix3<f64>,
    /// The offset O, input units (zero for the gyroscope, whose offset comes from rests).
    pub o: Vector3<f64>,
    /// The scales K (diagonal), input units per SI unit.
    pub scales: Vector3<f64>,
    /// The misalignment R (rows of unit norm).
    pub misalignment: Matrix3<f64>,
}

/// The accelerometer from the faces (eq. 19–23).
pub fn accel_from_faces(faces: &Faces, g: f64) -> Result<Correction, CalibError> {
    let offset = ((faces.plus + faces.minus) / 2.0).diagonal();
    let d = (faces.plus - faces.minus) / (2.0 * g);
    let k = Vector3::from_fn(|i, _| d.row(i).norm());
    let s = d
        .try_inverse()
        .ok_or(CalibError::Singular("accelerometer"))?;
    let r = Matrix3::from_diagonal(&k.map(|x| 1.0 / x)) * d;
    Ok(Correction {
        s,
        o: offset,
        scales: k,
        misalignment: r,
    })
}

/// The gyroscope's acceleration sensitivity K_ga from the faces' mean rates, input units
/// per m/s² (eq. 9).
pub fn g_sensitivity(gyro_faces: &Faces, g: f64) -> Matrix3<f64> {
    (gyro_faces.plus - gyro_faces.minus) / (2.0 * g)
}

/// The gyroscope from the turns' integrals W (column j: turn about axis j, input
/// units·s) and the turn angle (rad), eq. 12–15; O is left zero. Each turn's sign is
/// its integral's.
pub fn gyro_from_turns(w: &Matrix3<f64>, angle: f64) -> Result<Correction, CalibError> {
    let theta = Vector3::from_fn(|j, _| angle.abs() * w[(j, j)].signum());
    let m = w * Matrix3::from_diagonal(&theta.map(|x| 1.0 / x));
    let k = Vector3::from_fn(|i, _| m.row(i).norm());
    let s = m.try_inverse().ok_or(CalibError::Singular("gyroscope"))?;
    let r = Matrix3::from_diagonal(&k.map(|x| 1.0 / x)) * m;
    Ok(Correction {
        s,
        o: Vector3::zeros(),
        scales: k,
        misalignment: r,
    })
}
