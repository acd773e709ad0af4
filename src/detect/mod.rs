//! Detection of motion events: stillness (zero-velocity) detectors with thresholds from
//! a false-alarm rate, the streaming labeller with hysteresis, detector tuning against
//! a truth, and events (still/moving segments; rotations, translations and taps within
//! them) with measured parameters.

pub mod auto;
pub mod events;
pub mod labeller;
pub mod motion;
pub mod roc;
pub mod stats;
pub mod taps;
pub mod vibration;

pub use labeller::{Config, Labelled, Labeller};
