//! Typed JSON documents: every file imukit reads or writes says what it is in a
//! `"format": "imukit.<kind>.v1"` field, and is read into its own serde struct.
//!
//! [`parse`] names the field that does not fit (`calib.json: not an imukit.calib.v1
//! file: accel.S[2]: invalid type: string "x", expected f64`), so a user who edits a
//! file by hand learns where the mistake is, and checks the tag.
//!
//! ```
//! use imukit::document::{self, Document};
//!
//! #[derive(Debug, serde::Serialize, serde::Deserialize)]
//! struct Note {
//!     format: String,
//!     value: f64,
//! }
//! impl Document for Note {
//!     const FORMAT: &'static str = "imukit.note.v1";
//! }
//!
//! let n: Note = document::parse(r#"{"format": "imukit.note.v1", "value": 2.5}"#, "n.json").unwrap();
//! assert_eq!(n.value, 2.5);
//! let e = document::parse::<Note>(r#"{"format": "imukit.note.v1", "value": "x"}"#, "n.json");
//! assert!(e
//!     .unwrap_err()
//!     .to_string()
//!     .starts_with("n.json: not an imukit.note.v1 file: value: invalid type"));
//! let e = document::parse::<Note>(r#"{"format": "imukit.calib.v1", "value": 1}"#, "n.json");
//! assert_eq!(
//!     e.unwrap_err().to_string(),
//!     "n.json: format is \"imukit.calib.v1\", expected \"imukit.note.v1\""
//! );
//! ```

use std::io::Write;

use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::error::{Error, Result};

/// A JSON document with its format tag.
pub trait Document: Serialize + DeserializeOwned {
    /// The `format` field every document of this kind carries (`imukit.calib.v1`).
    const FORMAT: &'static str;

    /// Checks what the types cannot say (a density must be positive, a matrix invertible):
    /// the problem in one phrase, naming the field. Every document is accepted by default.
    fn validate(&self) -> std::result::Result<(), String> {
        Ok(())
    }
}

/// Reads a document of kind `T` from `text`; `origin` (a file name) starts every error,
/// which names the field that does not fit, or the format found when the fields fit
/// but the tag is another kind's.
pub fn parse<T: Document>(text: &str, origin: &str) -> Result<T> {
    let de = &mut serde_json::Deserializer::from_str(text);
    let doc: T = serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        let at = if path == "." {
            String::new()
        } else {
            format!("{path}: ")
        };
        Error::input(format!("{origin}: not an {} file: {at}{inner}", T::FORMAT))
    })?;
    #[derive(serde::Deserialize)]
    struct Head {
        format: String,
    }
    let head: Head = serde_json::from_str(text).map_err(|_| {
        Error::input(format!(
            "{origin}: no \"format\" field: not an {} file",
            T::FORMAT
        ))
    })?;
    if head.format != T::FORMAT {
        return Err(Error::input(format!(
            "{origin}: format is {:?}, expected {:?}",
            head.format,
            T::FORMAT
        )));
    }
    doc.validate()
        .map_err(|why| Error::input(format!("{origin}: {why}")))?;
    Ok(doc)
}

/// Writes `doc` as indented JSON with a final newline.
pub fn write<T: Serialize + ?Sized>(doc: &T, output: &mut dyn Write) -> Result<()> {
    serde_json::to_writer_pretty(&mut *output, doc)?;
    writeln!(output).map_err(|e| Error::io("writing output", e))
}

/// For a field `Option<Option<T>>` that is absent (`None`), `null` (`Some(None)`) or a
/// value: serde reads `null` as the outer `None` without this.
pub fn double_option<'de, D, T>(de: D) -> std::result::Result<Option<Option<T>>, D::Error>
where
    D: serde::Deserializer<'de>,
    T: serde::Deserialize<'de>,
{
    serde::Deserialize::deserialize(de).map(Some)
}

/// Writes `doc` as indented JSON with every object's keys in alphabetical order (the
/// order of the reports that have always been written so).
pub fn write_sorted<T: Serialize + ?Sized>(doc: &T, output: &mut dyn Write) -> Result<()> {
    write(&serde_json::to_value(doc)?, output)
}

/// An f64 that a document may hold as `null` (serde_json writes NaN and infinities as
/// `null`; this reads `null` back as NaN).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Real(pub f64);

impl Serialize for Real {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_f64(self.0)
    }
}

impl<'de> serde::Deserialize<'de> for Real {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Real, D::Error> {
        let v: Option<f64> = serde::Deserialize::deserialize(d)?;
        Ok(Real(v.unwrap_or(f64::NAN)))
    }
}
