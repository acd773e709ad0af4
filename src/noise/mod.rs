//! Noise inspection (thesis 3.2.1, done with tests instead of looks): moments,
//! normality and whiteness tests, histograms, Welch PSD, Allan deviation and the
//! noise-model fit, the report and its Kalibr form.

pub mod acf;
pub mod allan;
pub mod ar;
pub mod hist;
pub mod kalibr;
pub mod levels;
pub mod moments;
pub mod normality;
pub mod psd;
pub mod report;
pub mod special;

pub use report::NoiseReport;
