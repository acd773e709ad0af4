//! The integration tests, as one test binary (one link instead of one per file).

mod common;

mod attitude;
mod calib;
mod cli;
mod collect;
mod detect;
mod est;
mod events;
mod ferraris;
mod hostile;
mod integrate;
mod live_capture;
mod network;
mod noise;
mod pipeline;
mod properties;
mod real_data;
mod repl;
mod rest;
mod robustness;
mod sim;
mod svg;
