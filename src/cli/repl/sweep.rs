//! The REPL's `sweep`: one tool run per value of a range, one row of numbers each.

use super::show::numbers;
use super::{Session, line};
use crate::error::{Error, Result};

impl Session {
    /// `sweep TOOL … A..B[:S] … on TABLE [| …]`: one row per value.
    pub(super) fn sweep(&self, stages: &[Vec<String>]) -> Result<Vec<u8>> {
        let first = &stages[0];
        let on = first
            .iter()
            .position(|w| w == "on")
            .ok_or_else(|| Error::usage("sweep TOOL ARGS … on TABLE [| …]"))?;
        let [source] = &first[on + 1..] else {
            return Err(Error::usage("sweep … on TABLE: one table after `on`"));
        };
        let tool: Vec<String> = first[1..on].to_vec();
        let ranged: Vec<(usize, Vec<String>)> = stages
            .iter()
            .enumerate()
            .flat_map(|(s, st)| st.iter().enumerate().map(move |(k, w)| (s, k, w)))
            .filter_map(|(s, k, w)| line::range(w).map(|v| (s * 1000 + k, v)))
            .map(|(at, v)| v.map(|v| (at, v)).map_err(Error::usage))
            .collect::<Result<_>>()?;
        let [(at, values)] = &ranged[..] else {
            return Err(Error::usage("sweep needs exactly one A..B[:STEP] argument"));
        };
        let mut rows: Vec<(String, Vec<(String, String)>)> = Vec::new();
        for v in values {
            let mut st: Vec<Vec<String>> = Vec::with_capacity(stages.len() + 1);
            st.push(vec![source.clone()]);
            st.push(tool.clone());
            st.extend(stages[1..].iter().cloned());
            // Put the value where the range was (stage 0's words shift by one: `sweep`).
            let (s, k) = (at / 1000, at % 1000);
            if s == 0 {
                st[1][k - 1] = v.clone();
            } else {
                st[s + 1][k] = v.clone();
            }
            let out = self.run_pipeline(&st)?;
            rows.push((v.clone(), numbers(&out)));
        }
        let columns: Vec<String> = rows
            .first()
            .map(|r| r.1.iter().map(|(k, _)| k.clone()).collect())
            .unwrap_or_default();
        let mut w = crate::table::TableWriter::new(Vec::new(), None);
        let mut header = vec!["value".to_string()];
        header.extend(columns.iter().cloned());
        w.header(&header)?;
        for (v, nums) in &rows {
            w.text(v.as_bytes());
            for c in &columns {
                let cell = nums
                    .iter()
                    .find(|(k, _)| k == c)
                    .map_or("NaN", |x| x.1.as_str());
                w.text(cell.as_bytes());
            }
            w.end_row()?;
        }
        w.flush()?;
        Ok(w.get_mut()?.clone())
    }
}
