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

/// The attitude of an `--init-rpy` value: roll,pitch,yaw in degrees (Z-Y-X Euler
/// angles, sensor → navigation).
pub fn rpy(text: &str, flag: &str) -> Result<nalgebra::UnitQuaternion<f64>> {
    let [r, p, y] = vec3(text, flag, "roll,pitch,yaw in degrees")?;
    Ok(nalgebra::UnitQuaternion::from_euler_angles(
        r.to_radians(),
        p.to_radians(),
        y.to_radians(),
    ))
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

// Value parsers for clap: each numeric option takes one, so an absurd value is a usage
// error (exit 2) before any input is read. Bounds on lengths and counts keep memory
// and time within what a machine has.

fn number(s: &str) -> std::result::Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("{s:?} is not a number"))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{s} is not a finite number"))
    }
}

/// Any finite number.
pub fn finite(s: &str) -> std::result::Result<f64, String> {
    number(s)
}

/// A finite number above zero.
pub fn above_zero(s: &str) -> std::result::Result<f64, String> {
    let v = number(s)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(format!("must be above zero, not {s}"))
    }
}

/// A finite number, zero or above.
pub fn at_least_zero(s: &str) -> std::result::Result<f64, String> {
    let v = number(s)?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(format!("must be zero or above, not {s}"))
    }
}

/// The longest span an option may give, s (about 11.6 days).
pub const MAX_SECONDS: f64 = 1e6;

/// The longest window of a stillness or estimation test, s.
pub const MAX_WINDOW: f64 = 600.0;

/// A length of time, s: above zero, at most [`MAX_SECONDS`].
pub fn seconds(s: &str) -> std::result::Result<f64, String> {
    let v = above_zero(s)?;
    if v <= MAX_SECONDS {
        Ok(v)
    } else {
        Err(format!("must be at most {MAX_SECONDS} s, not {s}"))
    }
}

/// A length of time that may be zero, s, at most [`MAX_SECONDS`].
pub fn seconds_or_zero(s: &str) -> std::result::Result<f64, String> {
    let v = at_least_zero(s)?;
    if v <= MAX_SECONDS {
        Ok(v)
    } else {
        Err(format!("must be at most {MAX_SECONDS} s, not {s}"))
    }
}

/// A window held in memory, s: above zero, at most [`MAX_WINDOW`].
pub fn window(s: &str) -> std::result::Result<f64, String> {
    let v = above_zero(s)?;
    if v <= MAX_WINDOW {
        Ok(v)
    } else {
        Err(format!("must be at most {MAX_WINDOW} s, not {s}"))
    }
}

/// A probability strictly between 0 and 1.
pub fn probability(s: &str) -> std::result::Result<f64, String> {
    let v = number(s)?;
    if v > 0.0 && v < 1.0 {
        Ok(v)
    } else {
        Err(format!("must be between 0 and 1, not {s}"))
    }
}

/// A count from `MIN` to `MAX`.
pub fn count<const MIN: usize, const MAX: usize>(s: &str) -> std::result::Result<usize, String> {
    let v: usize = s
        .trim()
        .parse()
        .map_err(|_| format!("{s:?} is not a whole number"))?;
    if (MIN..=MAX).contains(&v) {
        Ok(v)
    } else {
        Err(format!("must be from {MIN} to {MAX}, not {s}"))
    }
}

/// Decimals of `--precision`: 0 to [`crate::table::MAX_PRECISION`].
pub fn precision(s: &str) -> std::result::Result<usize, String> {
    count::<0, { crate::table::MAX_PRECISION }>(s)
}

/// Splits `a=b,c=d` into pairs, with the option's name in errors.
pub fn pairs(text: &str, option: &str) -> Result<Vec<(String, String)>> {
    let pairs: Vec<(String, String)> = text
        .split(',')
        .filter(|p| !p.trim().is_empty())
        .map(|p| {
            let (k, v) = p.split_once('=').ok_or_else(|| {
                Error::usage(format!("{option}: {p:?} is not of the form NAME=VALUE"))
            })?;
            Ok((k.trim().to_string(), v.trim().to_string()))
        })
        .collect::<Result<_>>()?;
    for (j, (k, _)) in pairs.iter().enumerate() {
        if pairs[..j].iter().any(|(other, _)| other == k) {
            return Err(Error::usage(format!("{option} names {k} twice")));
        }
    }
    Ok(pairs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pairs_and_vectors() {
        let p = pairs("ax=AccX, t=Time", "--map").unwrap();
        assert_eq!(p[1], ("t".to_string(), "Time".to_string()));
        assert!(pairs("ax", "--map").is_err());
        let e = pairs("ax=A,ax=B", "--map").unwrap_err().to_string();
        assert_eq!(e, "--map names ax twice");
        assert_eq!(
            vec3("1, -2,3e-1", "--x", "x,y,z").unwrap(),
            [1.0, -2.0, 0.3]
        );
        let e = vec3("1,2", "--x", "x,y,z").unwrap_err().to_string();
        assert_eq!(e, "--x takes x,y,z, not \"1,2\"");
        assert!(numbers("1,nan", "--x", "n").is_err());
    }

    #[test]
    fn value_parsers_refuse_what_cannot_be_meant() {
        assert_eq!(finite("-2.5"), Ok(-2.5));
        assert!(finite("NaN").is_err() && finite("inf").is_err() && finite("x").is_err());
        assert!(above_zero("0").is_err() && at_least_zero("0") == Ok(0.0));
        assert!(seconds("1e7").is_err() && seconds("3600") == Ok(3600.0));
        assert!(window("inf").is_err() && window("601").is_err());
        assert!(probability("1").is_err() && probability("0.01") == Ok(0.01));
        assert_eq!(count::<1, 10>("10"), Ok(10));
        assert!(count::<1, 10>("4294967297").is_err() && count::<1, 10>("0").is_err());
        assert!(precision("70000").is_err() && precision("17") == Ok(17));
    }
}
