//! Noise inspection (thesis 3.2.1, done with tests instead of looks): moments,
//! normality and whiteness tests, Welch PSD, Allan deviation and the noise-model fit.

pub mod acf;
pub mod allan;
pub mod moments;
pub mod normality;
pub mod psd;
pub mod report;
pub mod special;
