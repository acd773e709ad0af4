//! What a sensor is, independent of what is done with it: the MPU-9250's ranges and
//! sensitivities (thesis 3.1), the error parameters of each triad and the built-in
//! presets with their datasheet figures, the geometry of an IMU array, and one sample
//! as the engines take it.
//!
//! A leaf of the library: `capture`, `sim`, `network` and the tools' defaults all use
//! it, and it uses none of them.

pub mod clipping;
pub mod geometry;
pub mod params;
pub mod ranges;
pub mod sample;
pub mod stillness;
pub mod units;

pub use geometry::{Geometry, Mount};
pub use params::{
    MPU9250_ACCEL_DENSITY, MPU9250_GYRO_DENSITY, Preset, SENSOR_FORMAT, SensorParams, TriadParams,
};
pub use ranges::{AccelRange, GyroRange};
pub use sample::{Sample, mean_interval, rate_over, sample_rate};
