//! Parsing and checking of option values, one rule per kind of value.

use crate::error::{Error, Result};

/// Comma-separated finite numbers (`0.1,-2,3e-3`); the error names the flag and what it takes.
pub fn numbers(text: &str, flag: &str, takes: &str) -> Result<Vec<f64>> {
    text.split(',')
        .map(|s| s.trim().parse::<f64>())
        .collect::<std::result::Result<Vec<f64>, _>>()
        .ok()
        .filter(|v| v.iter().all(|x| x.is_finite()))
        .ok_or_else(|| Error::usage(format!("{flag} takes {takes}, not {text:?}")))
}

/// Three comma-separated finite numbers (`r,p,y`, `x,y,z`).
pub fn vec3(text: &str, flag: &str, takes: &str) -> Result<[f64; 3]> {
    match numbers(text, flag, takes)?[..] {
        [a, b, c] => Ok([a, b, c]),
        _ => Err(Error::usage(format!("{flag} takes {takes}, not {text:?}"))),
    }
}

/// `v` when it is finite and above zero.
pub fn positive(v: f64, flag: &str) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(Error::usage(format!("{flag} must be positive, not {v}")))
    }
}

/// `v` when it is finite and not negative.
pub fn non_negative(v: f64, flag: &str) -> Result<f64> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(Error::usage(format!("{flag} must be zero or positive, not {v}")))
    }
}
