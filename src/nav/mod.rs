//! Navigation: strapdown integration and levelling, the error-state Kalman filter with
//! zero-velocity updates, and its smoother.

pub mod eskf;
pub mod finder;
pub mod found;
pub mod navigator;
pub mod rest;
pub mod smooth;
pub mod strapdown;
pub mod wide;
pub mod zupt;
