//! Estimation: the thesis's ML estimators in the linear model x = Hθ + w (point-wise
//! and block-wise polynomial), Savitzky–Golay windows, Kalman filtering and RTS
//! smoothing, with their Cramér–Rao bounds.

pub mod block;
pub mod crlb;
pub mod filtering;
pub mod kalman;
pub mod poly;
