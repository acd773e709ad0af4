//! Detection of motion events: stillness (zero-velocity) detectors with thresholds from
//! a false-alarm rate, hysteresis, and event segmentation with measured parameters.

pub mod events;
pub mod stats;
