//! imu-integrate's output columns.

use std::io::Write;

use super::Plan;
use crate::error::Result;
use crate::nav::strapdown::State;
use crate::schema;
use crate::table::TableWriter;
use crate::table::layout::Layout;

const OUT: [&str; 10] = ["px", "py", "pz", "vx", "vy", "vz", "qw", "qx", "qy", "qz"];
const SD: [&str; 6] = ["px_sd", "py_sd", "pz_sd", "vx_sd", "vy_sd", "vz_sd"];
const EULER: [&str; 3] = ["roll", "pitch", "yaw"];

/// The output columns after the input's (or in place of ones of the same name): with
/// `labels`, the labeller's `still` and `stat` as imu-detect writes them, then the state.
pub(super) struct Output {
    layout: Layout,
    values: Vec<f64>,
    labels: bool,
    sd: bool,
    euler: bool,
}

impl Output {
    pub(super) fn new(plan: &Plan, headers: &[String], labels: bool) -> Output {
        let mut names: Vec<&'static str> = Vec::new();
        if labels {
            names.extend([schema::STILL, "stat"]);
        }
        names.extend(OUT);
        if plan.sd {
            names.extend(SD);
        }
        if plan.euler {
            names.extend(EULER);
        }
        Output {
            values: vec![0.0; names.len()],
            layout: Layout::new(headers, &names, &[schema::STILL]),
            labels,
            sd: plan.sd,
            euler: plan.euler,
        }
    }

    pub(super) fn header(&self) -> &[String] {
        self.layout.header()
    }

    /// One output row: the input row (its `text` when it has one, as
    /// [`TableReader::row_text`](crate::table::TableReader::row_text) gives it, else its
    /// `fields`), the labels and the state.
    pub(super) fn write<'f, W: Write>(
        &mut self,
        w: &mut TableWriter<W>,
        text: Option<&[u8]>,
        fields: impl Iterator<Item = &'f [u8]>,
        label: Option<(bool, f64)>,
        s: &State,
        sd: Option<[f64; 6]>,
    ) -> Result<()> {
        let v = &mut self.values;
        let mut k = 0;
        if self.labels {
            let (still, stat) = label.unwrap_or((false, f64::NAN));
            v[0] = f64::from(u8::from(still));
            v[1] = stat;
            k = 2;
        }
        v[k..k + 10].copy_from_slice(&[
            s.p.x, s.p.y, s.p.z, s.v.x, s.v.y, s.v.z, s.q.w, s.q.i, s.q.j, s.q.k,
        ]);
        k += 10;
        if self.sd {
            v[k..k + 6].copy_from_slice(&sd.unwrap_or([f64::NAN; 6]));
            k += 6;
        }
        if self.euler {
            let (roll, pitch, yaw) = s.q.euler_angles();
            v[k..k + 3].copy_from_slice(&[roll.to_degrees(), pitch.to_degrees(), yaw.to_degrees()]);
        }
        match text {
            Some(text) => self.layout.write_text(w, text, &self.values),
            None => self.layout.write_fields(w, fields, &self.values),
        }
    }
}
