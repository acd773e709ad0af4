//! imukit: Unix filters for inertial data.
//!
//! Raw accelerometer and gyroscope recordings become calibrated signals, noise
//! models, detected motion events and trajectories, through small tools that read
//! and write CSV. The library holds every algorithm; `src/bin/` only wires
//! arguments to [`cli`]. Columns and units are in [`schema`]; streaming tables in
//! [`table`]; foreign formats and serial capture in [`capture`].

#![warn(missing_docs)]

pub mod attitude;
pub mod calib;
pub mod capture;
#[cfg(feature = "cli")]
pub mod cli;
pub mod collect;
pub mod detect;
pub mod document;
pub mod error;
pub mod est;
pub mod eval;
pub mod interrupt;
pub mod nav;
pub mod network;
pub mod noise;
pub mod plot;
pub mod schema;
pub mod sensor;
pub mod sim;
pub mod table;
pub mod threads;

pub use error::{Error, Result};
