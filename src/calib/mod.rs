//! Calibration: static-interval detection, accelerometer (Frosio, imu_tk) and
//! gyroscope (offsets, gravity matching) models, and the calibration file.

pub mod accel;
pub mod file;
pub mod fit;
pub mod gyro;
pub mod intervals;
pub mod lm;
