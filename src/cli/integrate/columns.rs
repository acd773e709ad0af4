//! The columns imu-integrate reads: the inertial ones, the optional `still` label and,
//! with `--attitude columns`, another filter's `qw..qz` (and its `tilt_sd,heading_sd`).

use nalgebra::{Quaternion, UnitQuaternion};

use crate::error::{Error, Result};
use crate::nav::zupt::{GivenAttitude, Sample};
use crate::schema;
use crate::sensor::Sample as Reading;
use crate::table::TableReader;
use crate::table::imu::ImuColumns;

/// Where the attitude comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum AttitudeSource {
    /// Propagated from the gyro (and, with --zupt, corrected by the filter).
    Own,
    /// The input's qw,qx,qy,qz (imu-attitude's or any filter's, sensor → navigation);
    /// with --zupt they are the filter's attitude measurements.
    Columns,
}

/// The columns, located once.
pub(super) struct Columns {
    imu: ImuColumns,
    /// The `still` column, if any.
    pub(super) still: Option<usize>,
    quat: Option<[usize; 4]>,
    sd: Option<[usize; 2]>,
    /// Tilt (per axis) and heading σ when the input has no σ columns, rad.
    default_sd: [f64; 2],
}

impl Columns {
    /// Finds the columns, and tells `r` that only they are read as numbers;
    /// `attitude` with the σ (tilt per axis, heading; rad) to assume when the input
    /// gives none.
    pub(super) fn locate(r: &mut TableReader, attitude: Option<[f64; 2]>) -> Result<Columns> {
        let quat = match attitude {
            Some(_) => {
                let idx = r.require(&schema::QUAT).map_err(|e| {
                    Error::input(format!(
                        "--attitude columns: {e} (pipe imu-attitude's output in)"
                    ))
                })?;
                Some([idx[0], idx[1], idx[2], idx[3]])
            }
            None => None,
        };
        let sd = match (r.column("tilt_sd"), r.column("heading_sd")) {
            (Some(a), Some(b)) if quat.is_some() => Some([a, b]),
            _ => None,
        };
        let columns = Columns {
            imu: ImuColumns::locate(r)?,
            still: r.column(schema::STILL),
            quat,
            sd,
            default_sd: attitude.unwrap_or_default(),
        };
        r.parse_only(&columns.indices());
        Ok(columns)
    }

    /// Every column [`read`](Self::read) reads a number from.
    fn indices(&self) -> Vec<usize> {
        let mut all = self.imu.indices().to_vec();
        all.extend(self.still);
        all.extend(self.quat.iter().flatten());
        all.extend(self.sd.iter().flatten());
        all
    }

    /// True when the attitude σ come from the input's tilt_sd,heading_sd columns.
    pub(super) fn has_attitude_sd(&self) -> bool {
        self.sd.is_some()
    }

    /// The sample of the current row; not still when the table has no `still` column.
    pub(super) fn read(&self, r: &TableReader) -> Result<Sample> {
        let s = self.imu.sample(r)?;
        let still = match self.still {
            Some(i) => r.f64(i)? > 0.5,
            None => false,
        };
        let attitude = match self.quat {
            Some(c) => Some(self.given(r, c)?),
            None => None,
        };
        Ok(Sample {
            t: s.t,
            f: s.f,
            w: s.w,
            still,
            attitude,
        })
    }

    fn given(&self, r: &TableReader, c: [usize; 4]) -> Result<GivenAttitude> {
        let raw = Quaternion::new(r.f64(c[0])?, r.f64(c[1])?, r.f64(c[2])?, r.f64(c[3])?);
        if (raw.norm() - 1.0).abs() > 1e-3 {
            return Err(r.field_error(
                c[0],
                &format!("qw..qz has norm {:.6}, not a unit quaternion", raw.norm()),
            ));
        }
        let [tilt_sd, heading_sd] = match self.sd {
            // tilt_sd is the RMS of the inclination angle (two axes), in degrees.
            Some([a, b]) => [
                (r.f64(a)? / 2f64.sqrt()).to_radians(),
                r.f64(b)?.to_radians(),
            ],
            None => self.default_sd,
        };
        Ok(GivenAttitude {
            q: UnitQuaternion::new_normalize(raw),
            tilt_sd: tilt_sd.max(1e-6),
            heading_sd: heading_sd.max(1e-6),
        })
    }
}

/// The inertial part of a sample.
pub(super) fn reading(s: &Sample) -> Reading {
    Reading {
        t: s.t,
        f: s.f,
        w: s.w,
    }
}
