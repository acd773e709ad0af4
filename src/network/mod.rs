//! The sensor network: the geometry of an IMU array, the maximum-likelihood fusion of
//! its sensors with its Cramér–Rao bound, and the error budget that says how many
//! sensors a target precision needs.

pub mod budget;
pub mod design;
pub mod fuse;
pub mod montecarlo;
