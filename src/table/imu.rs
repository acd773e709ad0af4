//! The canonical inertial columns of a table, located once and read as samples.

use super::TableReader;
use crate::error::Result;
use crate::schema;
use crate::sensor::Sample;

/// No accelerometer reads beyond this, m/s² (10 000 g: the widest MEMS ranges are
/// ±400 g); a larger value is a wrong unit or a corrupt row.
pub const MAX_ACCEL: f64 = 1e5;

/// No gyroscope reads beyond this, rad/s (the widest MEMS ranges are ±70 rad/s).
pub const MAX_RATE: f64 = 1e4;

/// Where `t, ax … gz` are in a table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ImuColumns {
    t: usize,
    imu: [usize; 6],
}

impl ImuColumns {
    /// Finds the seven columns; the error lists every missing one.
    pub fn locate(r: &TableReader) -> Result<ImuColumns> {
        let mut wanted = vec![schema::T];
        wanted.extend(schema::IMU6);
        let idx = r.require(&wanted)?;
        Ok(ImuColumns {
            t: idx[0],
            imu: std::array::from_fn(|k| idx[k + 1]),
        })
    }

    /// The seven columns' indices: t, then ax..gz.
    pub fn indices(&self) -> [usize; 7] {
        let i = self.imu;
        [self.t, i[0], i[1], i[2], i[3], i[4], i[5]]
    }

    /// The current row as a sample, its time after the previous row's; the error names
    /// the line, column and value.
    ///
    /// ```
    /// use imukit::table::imu::ImuColumns;
    /// use imukit::table::{ReadOptions, TableReader};
    /// let text = "gz,t,ax,ay,az,gx,gy\n3,0.5,0,0,9.8,1,2\n";
    /// let mut r = TableReader::new(text.as_bytes(), &ReadOptions::default()).unwrap();
    /// let cols = ImuColumns::locate(&r).unwrap();
    /// r.read().unwrap();
    /// let s = cols.sample(&r).unwrap();
    /// assert_eq!((s.t, s.f.z, s.w.z), (0.5, 9.8, 3.0));
    /// ```
    pub fn sample(&self, r: &TableReader) -> Result<Sample> {
        let mut v = [0.0; 6];
        r.f64s(&self.imu, &mut v)?;
        for (k, &i) in self.imu.iter().enumerate() {
            let (max, unit) = if k < 3 {
                (MAX_ACCEL, "m/s²")
            } else {
                (MAX_RATE, "rad/s")
            };
            if v[k].abs() > max {
                return Err(r.field_error(
                    i,
                    &format!("is beyond any inertial sensor's range (±{max:e} {unit}): a wrong unit or a corrupt row"),
                ));
            }
        }
        Ok(Sample::from_row(r.time(self.t)?, v))
    }
}
