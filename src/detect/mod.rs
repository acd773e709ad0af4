//! Detection of motion events: stillness (zero-velocity) detectors with thresholds from
//! a false-alarm rate, the streaming labeller with hysteresis, detector tuning against
//! a truth, and event segmentation with measured parameters.

pub mod auto;
pub mod events;
pub mod labeller;
pub mod roc;
pub mod stats;

pub use labeller::{Config, Labelled, Labeller};
