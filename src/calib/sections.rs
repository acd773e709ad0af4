//! A Ferraris session marked by hand: the samples of each face and each turn, as
//! imucal's section list (`ferraris_regions_from_section_list`) holds them.
//!
//! Either a CSV with a header naming `start` and `end` (sample indices counted from the
//! first data row, the end excluded) and a first column of section names — pandas'
//! `section_list.to_csv()` writes exactly this, with an empty first header — or imucal's
//! JSON, `{"x_p": {"start": 540, "end": 1271}, …}`. The names are imucal's (`x_p`, `x_a`
//! for +x and −x up, …, `x_rot`, `y_rot`, `z_rot`) or `+x`, `-x`, …, `x_turn`.
//!
//! ```
//! use imukit::calib::sections::Sections;
//!
//! let text = ",start,end\nx_p,0,10\nx_a,10,20\ny_p,20,30\ny_a,30,40\nz_p,40,50\n\
//!             z_a,50,60\nx_rot,60,70\ny_rot,70,80\nz_rot,80,90\n";
//! let s = Sections::parse(text).unwrap();
//! assert_eq!(s.faces[1], (10, 20));
//! assert_eq!(s.turns[2], (80, 90));
//! ```

use std::collections::BTreeMap;

/// The six faces in the order +x, −x, +y, −y, +z, −z, imucal's names.
pub const FACE_NAMES: [&str; 6] = ["x_p", "x_a", "y_p", "y_a", "z_p", "z_a"];
/// The three turns about x, y, z, imucal's names.
pub const TURN_NAMES: [&str; 3] = ["x_rot", "y_rot", "z_rot"];

/// Why a section list cannot be read.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SectionsError {
    /// Neither a CSV with start and end columns nor imucal's JSON.
    #[error("{0}")]
    Format(String),
    /// A section name that is neither a face nor a turn.
    #[error(
        "unknown section `{0}`: the names are x_p, x_a, y_p, y_a, z_p, z_a, x_rot, y_rot, z_rot"
    )]
    UnknownName(String),
    /// A section given twice.
    #[error("section `{0}` is given twice")]
    Duplicate(String),
    /// Sections the protocol needs that the list lacks.
    #[error("the section list lacks {0}")]
    Missing(String),
    /// A section whose end is not after its start.
    #[error("section `{name}` ends at sample {end}, not after its start {start}")]
    Empty {
        /// The section.
        name: String,
        /// Its start.
        start: usize,
        /// Its end.
        end: usize,
    },
}

/// Sample ranges `[start, end)` of the six faces and the three turns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Sections {
    /// +x, −x, +y, −y, +z, −z up.
    pub faces: [(usize, usize); 6],
    /// Turns about x, y, z.
    pub turns: [(usize, usize); 3],
}

/// The canonical name of a section name as written.
fn canonical(name: &str) -> Option<&'static str> {
    let n = name.trim().to_ascii_lowercase();
    let aliases: [(&str, &[&str]); 9] = [
        ("x_p", &["+x", "x+", "xp"]),
        ("x_a", &["-x", "x-", "xa", "x_n"]),
        ("y_p", &["+y", "y+", "yp"]),
        ("y_a", &["-y", "y-", "ya", "y_n"]),
        ("z_p", &["+z", "z+", "zp"]),
        ("z_a", &["-z", "z-", "za", "z_n"]),
        ("x_rot", &["x_turn", "rot_x", "turn_x"]),
        ("y_rot", &["y_turn", "rot_y", "turn_y"]),
        ("z_rot", &["z_turn", "rot_z", "turn_z"]),
    ];
    aliases
        .iter()
        .find(|(c, alts)| n == *c || alts.contains(&n.as_str()))
        .map(|(c, _)| *c)
}

impl Sections {
    /// Reads a section list (CSV or imucal's JSON, told apart by the first character).
    pub fn parse(text: &str) -> Result<Sections, SectionsError> {
        let text = text.trim_start_matches('\u{feff}');
        let entries = if text.trim_start().starts_with('{') {
            parse_json(text)?
        } else {
            parse_csv(text)?
        };
        let mut by_name: BTreeMap<&'static str, (usize, usize)> = BTreeMap::new();
        for (name, start, end) in entries {
            let c = canonical(&name).ok_or_else(|| SectionsError::UnknownName(name.clone()))?;
            if end <= start {
                return Err(SectionsError::Empty { name, start, end });
            }
            if by_name.insert(c, (start, end)).is_some() {
                return Err(SectionsError::Duplicate(c.to_string()));
            }
        }
        let missing: Vec<&str> = FACE_NAMES
            .iter()
            .chain(&TURN_NAMES)
            .filter(|n| !by_name.contains_key(*n))
            .copied()
            .collect();
        if !missing.is_empty() {
            return Err(SectionsError::Missing(missing.join(", ")));
        }
        Ok(Sections {
            faces: FACE_NAMES.map(|n| by_name[n]),
            turns: TURN_NAMES.map(|n| by_name[n]),
        })
    }

    /// The last sample index any section needs, plus one.
    pub fn end(&self) -> usize {
        self.faces
            .iter()
            .chain(&self.turns)
            .map(|r| r.1)
            .max()
            .unwrap_or(0)
    }
}

fn index(v: &str, what: &str, row: usize) -> Result<usize, SectionsError> {
    let v = v.trim();
    // pandas writes integer columns as integers, but a float column as "540.0".
    let x: f64 = v.parse().map_err(|_| {
        SectionsError::Format(format!("row {row}: {what} `{v}` is not a sample index"))
    })?;
    if x < 0.0 || x.fract() != 0.0 || x > 1e15 {
        return Err(SectionsError::Format(format!(
            "row {row}: {what} `{v}` is not a sample index (a whole number from 0)"
        )));
    }
    Ok(x as usize)
}

fn parse_csv(text: &str) -> Result<Vec<(String, usize, usize)>, SectionsError> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(true)
        .flexible(false)
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let header = reader
        .headers()
        .map_err(|e| SectionsError::Format(format!("the section list is not CSV: {e}")))?
        .clone();
    let col = |name: &str| header.iter().position(|h| h.eq_ignore_ascii_case(name));
    let (Some(start), Some(end)) = (col("start"), col("end")) else {
        return Err(SectionsError::Format(
            "the section list needs `start` and `end` columns (a CSV with a header, or imucal's JSON)"
                .into(),
        ));
    };
    let name = ["section", "part", "kind", "name"]
        .iter()
        .find_map(|n| col(n))
        .or_else(|| (0..header.len()).find(|&i| i != start && i != end))
        .ok_or_else(|| {
            SectionsError::Format("the section list has no column of section names".into())
        })?;
    let mut out = Vec::new();
    for (k, rec) in reader.records().enumerate() {
        let row = k + 2;
        let rec = rec.map_err(|e| SectionsError::Format(format!("row {row}: {e}")))?;
        out.push((
            rec[name].to_string(),
            index(&rec[start], "start", row)?,
            index(&rec[end], "end", row)?,
        ));
    }
    Ok(out)
}

fn parse_json(text: &str) -> Result<Vec<(String, usize, usize)>, SectionsError> {
    let value: serde_json::Value = serde_json::from_str(text)
        .map_err(|e| SectionsError::Format(format!("the section list is not JSON: {e}")))?;
    let object = value
        .as_object()
        .ok_or_else(|| SectionsError::Format("the section list is not a JSON object".into()))?;
    let mut out = Vec::new();
    for (k, (name, range)) in object.iter().enumerate() {
        let field = |f: &str| {
            let v = range
                .get(f)
                .ok_or_else(|| SectionsError::Format(format!("section `{name}` has no `{f}`")))?;
            index(&v.to_string(), f, k + 1)
        };
        out.push((name.clone(), field("start")?, field("end")?));
    }
    Ok(out)
}
