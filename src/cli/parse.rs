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
        Err(Error::usage(format!(
            "{flag} must be zero or positive, not {v}"
        )))
    }
}

/// Splits `a=b,c=d` into pairs, with the option's name in errors.
pub fn pairs(text: &str, option: &str) -> Result<Vec<(String, String)>> {
    text.split(',')
        .filter(|p| !p.trim().is_empty())
        .map(|p| {
            let (k, v) = p.split_once('=').ok_or_else(|| {
                Error::usage(format!("{option}: {p:?} is not of the form NAME=VALUE"))
            })?;
            Ok((k.trim().to_string(), v.trim().to_string()))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pairs_and_vectors() {
        let p = pairs("ax=AccX, t=Time", "--map").unwrap();
        assert_eq!(p[1], ("t".to_string(), "Time".to_string()));
        assert!(pairs("ax", "--map").is_err());
        assert_eq!(
            vec3("1, -2,3e-1", "--x", "x,y,z").unwrap(),
            [1.0, -2.0, 0.3]
        );
        let e = vec3("1,2", "--x", "x,y,z").unwrap_err().to_string();
        assert_eq!(e, "--x takes x,y,z, not \"1,2\"");
        assert!(numbers("1,nan", "--x", "n").is_err());
    }
}
