//! What a simulation writes beside the sensor output: the truth table's rows, and the
//! parameters file that records how the recording was made.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::kinematics::Kinematics;
use crate::sensor::SensorParams;

/// Column names of the truth table.
pub const COLUMNS: [&str; 18] = [
    "t", "px", "py", "pz", "vx", "vy", "vz", "qw", "qx", "qy", "qz", "still", "ax", "ay", "az",
    "gx", "gy", "gz",
];

/// Index of `still` (0 or 1) in [`COLUMNS`].
pub const STILL: usize = 11;

/// One truth row at time `t` (s): position (m), velocity (m/s), attitude (sensor to
/// navigation), still, the true specific force `f` (m/s²) and rate (rad/s), body frame.
pub fn row(t: f64, k: &Kinematics, f: &Vector3<f64>) -> [f64; 18] {
    let q = &k.q;
    [
        t,
        k.p.x,
        k.p.y,
        k.p.z,
        k.v.x,
        k.v.y,
        k.v.z,
        q.w,
        q.i,
        q.j,
        q.k,
        f64::from(u8::from(k.still)),
        f.x,
        f.y,
        f.z,
        k.w_b.x,
        k.w_b.y,
        k.w_b.z,
    ]
}

/// How a recording was simulated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Simulation {
    /// The motion and its parameters, as given.
    pub motion: String,
    /// Sampling rate, Hz.
    pub rate_hz: f64,
    /// Seed of every random choice.
    pub seed: u64,
    /// Length of the motion, s.
    pub duration_s: f64,
    /// Accelerometer range (`2g`).
    pub accel_range: String,
    /// Gyroscope range (`250`, °/s).
    pub gyro_range: String,
}

/// The `imukit.sensor.v1` file `imu-sim --params` writes: the sensor's parameters and
/// the simulation's; readable as a sensor file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ParamsFile {
    /// The sensor.
    #[serde(flatten)]
    pub params: SensorParams,
    /// The simulation.
    pub simulation: Simulation,
}

impl crate::document::Document for ParamsFile {
    const FORMAT: &'static str = crate::sensor::SENSOR_FORMAT;
}
