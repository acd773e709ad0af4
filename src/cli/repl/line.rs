//! Splitting a REPL line: `[NAME =] STAGE | STAGE … [> FILE]`, each stage split into
//! words like a shell (quotes, backslashes), and the `A..B[:STEP]` ranges of `sweep`.

use crate::error::{Error, Result};

/// A pipeline statement.
#[derive(Debug, Clone, PartialEq)]
pub struct Pipeline {
    /// The table to bind the result to (`w = …`).
    pub bind: Option<String>,
    /// The stages, each a list of words.
    pub stages: Vec<Vec<String>>,
    /// The file to write the result to (`… > fig.svg`).
    pub redirect: Option<String>,
}

/// True for a table name: a letter or `_`, then letters, digits, `_`, `-`, `.`.
pub fn is_name(s: &str) -> bool {
    let mut c = s.chars();
    c.next().is_some_and(|f| f.is_alphabetic() || f == '_')
        && c.all(|ch| ch.is_alphanumeric() || "_-.".contains(ch))
}

/// Splits `text` at the unquoted occurrences of `sep`.
pub fn split_unquoted(text: &str, sep: char) -> Vec<&str> {
    let mut parts = Vec::new();
    let (mut start, mut quote, mut escaped) = (0, None::<char>, false);
    for (i, ch) in text.char_indices() {
        if escaped {
            escaped = false;
            continue;
        }
        match (ch, quote) {
            ('\\', q) if q != Some('\'') => escaped = true,
            ('"' | '\'', None) => quote = Some(ch),
            (c, Some(q)) if c == q => quote = None,
            (c, None) if c == sep => {
                parts.push(&text[start..i]);
                start = i + c.len_utf8();
            }
            _ => {}
        }
    }
    parts.push(&text[start..]);
    parts
}

/// Shell-like words of `text`.
pub fn words(text: &str) -> Result<Vec<String>> {
    shlex::split(text).ok_or_else(|| Error::usage(format!("unbalanced quotes in {text:?}")))
}

/// Parses a pipeline statement.
pub fn pipeline(line: &str) -> Result<Pipeline> {
    let mut body = line.trim();
    let mut bind = None;
    if let Some((left, right)) = body.split_once('=') {
        let left = left.trim();
        // `NAME = …`, not an option's `--x=1` (a name has no spaces or dashes first).
        if is_name(left) && !right.starts_with('=') {
            bind = Some(left.to_string());
            body = right.trim();
        }
    }
    let mut redirect = None;
    let pieces = split_unquoted(body, '>');
    if pieces.len() > 2 {
        return Err(Error::usage("one `> FILE` at most, at the end"));
    }
    if pieces.len() == 2 {
        let target = words(pieces[1])?;
        let [file] = &target[..] else {
            return Err(Error::usage("`>` takes one file name"));
        };
        redirect = Some(file.clone());
        body = pieces[0];
    }
    let stages = split_unquoted(body, '|')
        .into_iter()
        .map(words)
        .collect::<Result<Vec<_>>>()?;
    if stages.iter().any(Vec::is_empty) {
        return Err(Error::usage("an empty stage in the pipeline"));
    }
    if bind.is_some() && redirect.is_some() {
        return Err(Error::usage(
            "bind the result (`NAME =`) or write it (`>`), not both",
        ));
    }
    Ok(Pipeline {
        bind,
        stages,
        redirect,
    })
}

/// Most values a `sweep` range may have.
pub const MAX_RANGE_VALUES: usize = 10_000;

/// The values of a `sweep` range `A..B` or `A..B:STEP` (inclusive, STEP default 1):
/// `None` when `token` is not a range, an error when it is one that gives no values
/// or too many.
pub fn range(token: &str) -> Option<Result<Vec<String>, String>> {
    let (span, step) = match token.split_once(':') {
        Some((s, st)) => (s, st.parse::<f64>().ok()?),
        None => (token, 1.0),
    };
    let (a, b) = span.split_once("..")?;
    let (a, b) = (a.parse::<f64>().ok()?, b.parse::<f64>().ok()?);
    if !(step > 0.0 && step.is_finite() && a.is_finite() && b.is_finite() && a <= b) {
        return Some(Err(format!(
            "range {token}: needs A ≤ B and a positive STEP"
        )));
    }
    let count = ((b - a) / step + 1e-9).floor() + 1.0;
    if count > MAX_RANGE_VALUES as f64 {
        return Some(Err(format!(
            "range {token} has {count:.0} values, more than {MAX_RANGE_VALUES}"
        )));
    }
    let integers = [a, b, step].iter().all(|v| v.fract() == 0.0);
    Some(Ok((0..count as usize)
        .map(|k| {
            let v = a + k as f64 * step;
            if integers {
                format!("{}", v as i64)
            } else {
                format!("{v}")
            }
        })
        .collect()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pipelines_bind_redirect_and_quote() {
        let p = pipeline("w = sq | est --model quad -n 5 | integrate --zupt").unwrap();
        assert_eq!(p.bind.as_deref(), Some("w"));
        assert_eq!(p.stages.len(), 3);
        assert_eq!(p.stages[1], ["est", "--model", "quad", "-n", "5"]);
        let p = pipeline("w | svg --plot xy --title 'a | b > c' > fig.svg").unwrap();
        assert_eq!(p.redirect.as_deref(), Some("fig.svg"));
        assert_eq!(p.stages[1].last().unwrap(), "a | b > c");
        let p = pipeline("est --g=9.81 sq.csv").unwrap();
        assert_eq!(p.bind, None);
        assert!(pipeline("a | | b").is_err());
        assert!(pipeline("x = a > f").is_err());
    }

    #[test]
    fn ranges() {
        assert_eq!(range("2..12:5").unwrap().unwrap(), ["2", "7", "12"]);
        assert_eq!(range("1..3").unwrap().unwrap(), ["1", "2", "3"]);
        assert_eq!(range("0.1..0.3:0.1").unwrap().unwrap().len(), 3);
        assert!(range("5..1").unwrap().is_err() && range("quad").is_none());
        let e = range("1..2:1e-300").unwrap().unwrap_err();
        assert!(e.contains("more than 10000"), "{e}");
    }
}
