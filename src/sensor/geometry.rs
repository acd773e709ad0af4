//! The geometry of an IMU array: where each sensor sits on the rigid body and how it is
//! mounted (`imukit.array.v1`), with the presets of the literature.

use nalgebra::{Rotation3, Vector3};
use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::document::{self, Document};
use crate::error::{Error, Result};

/// The format tag of a geometry file.
pub const FORMAT: &str = "imukit.array.v1";

/// The `imukit.array.v1` file: one entry per sensor, in column order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ArrayFile {
    /// Always `imukit.array.v1`.
    pub format: String,
    /// Units of the fields, for the reader of the file.
    #[serde(default)]
    pub units: BTreeMap<String, String>,
    /// The sensors.
    pub sensors: Vec<MountFile>,
}

impl Document for ArrayFile {
    const FORMAT: &'static str = FORMAT;
}

/// One sensor of an [`ArrayFile`]: its position and, optionally, its mounting as a
/// rotation matrix (sensor to body) or as roll, pitch, yaw.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MountFile {
    /// Position in the body frame, m (three numbers).
    pub position: Vec<f64>,
    /// Mounting rotation, sensor to body, three rows of three.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotation: Option<Vec<Vec<f64>>>,
    /// Mounting as roll, pitch, yaw (ZYX), degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rpy_deg: Option<Vec<f64>>,
}

/// One sensor of the array.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mount {
    /// Position of the sensor in the body frame, m.
    pub r: Vector3<f64>,
    /// Mounting rotation, sensor frame to body frame.
    pub c: Rotation3<f64>,
}

/// The sensors of an array, in the order of their column index k (`ax.k`).
#[derive(Debug, Clone, PartialEq)]
pub struct Geometry {
    /// The sensors.
    pub sensors: Vec<Mount>,
}

/// Where the body origin of an array is put.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Origin {
    /// At the centroid of the sensors used.
    Centroid,
    /// At this point of the array's frame, m.
    At(Vector3<f64>),
}

/// The presets, with their default spacing (m).
pub const PRESETS: &str = "grid4x4x2 (OpenShoe's 32 IMUs: 4×4 grid of 6.3 mm pitch on both faces, z = ±1 mm, \
the lower face turned 180° about x), tetra (4 at the vertices of a regular tetrahedron, edge 0.05 m), \
cube (8 at the corners, edge 0.05 m), line:N (N along x, pitch 0.05 m; N = 4 when omitted), \
point:N (N co-located sensors)";

impl Geometry {
    /// The number of sensors.
    pub fn len(&self) -> usize {
        self.sensors.len()
    }

    /// True for an array without sensors.
    pub fn is_empty(&self) -> bool {
        self.sensors.is_empty()
    }

    /// A preset (see [`PRESETS`]); `spacing` (m) replaces its pitch or edge.
    pub fn preset(name: &str, spacing: Option<f64>) -> Result<Geometry> {
        let (kind, count) = match name.split_once(':') {
            Some((k, n)) => {
                let n: usize = n.parse().ok().filter(|&n| n > 0).ok_or_else(|| {
                    Error::usage(format!(
                        "{name:?}: the count after ':' must be a positive integer"
                    ))
                })?;
                (k, Some(n))
            }
            None => (name, None),
        };
        let level = Rotation3::identity();
        let mount = |r: Vector3<f64>| Mount { r, c: level };
        let sensors = match (kind, count) {
            ("grid4x4x2", None) => {
                let pitch = spacing.unwrap_or(0.0063);
                let flipped = Rotation3::from_euler_angles(std::f64::consts::PI, 0.0, 0.0);
                let mut v = Vec::with_capacity(32);
                for (z, c) in [(0.001, level), (-0.001, flipped)] {
                    for i in 0..4 {
                        for j in 0..4 {
                            let x = (i as f64 - 1.5) * pitch;
                            let y = (j as f64 - 1.5) * pitch;
                            v.push(Mount {
                                r: Vector3::new(x, y, z),
                                c,
                            });
                        }
                    }
                }
                v
            }
            ("tetra", None) => {
                // Vertices of a regular tetrahedron with edge a: (±1, ±1, ±1) with an even
                // number of minus signs, scaled by a/(2√2).
                let a = spacing.unwrap_or(0.05) / (2.0 * 2f64.sqrt());
                [(1., 1., 1.), (1., -1., -1.), (-1., 1., -1.), (-1., -1., 1.)]
                    .iter()
                    .map(|&(x, y, z)| mount(Vector3::new(x, y, z) * a))
                    .collect()
            }
            ("cube", None) => {
                let h = spacing.unwrap_or(0.05) / 2.0;
                let mut v = Vec::with_capacity(8);
                for x in [-h, h] {
                    for y in [-h, h] {
                        for z in [-h, h] {
                            v.push(mount(Vector3::new(x, y, z)));
                        }
                    }
                }
                v
            }
            ("line", n) => {
                let n = n.unwrap_or(4);
                let pitch = spacing.unwrap_or(0.05);
                (0..n)
                    .map(|i| {
                        mount(Vector3::new(
                            (i as f64 - (n - 1) as f64 / 2.0) * pitch,
                            0.0,
                            0.0,
                        ))
                    })
                    .collect()
            }
            ("point", Some(n)) => vec![mount(Vector3::zeros()); n],
            _ => {
                return Err(Error::usage(format!(
                    "{name:?} is not a geometry preset: {PRESETS}"
                )));
            }
        };
        Ok(Geometry { sensors })
    }

    /// Reads an `imukit.array.v1` document; `origin` names it in errors.
    pub fn from_json(text: &str, origin: &str) -> Result<Geometry> {
        let file: ArrayFile = document::parse(text, origin)?;
        let bad = |why: String| Error::input(format!("{origin}: {why}"));
        let numbers = |x: &[f64], n: usize, what: &str, k: usize| -> Result<()> {
            if x.len() == n && x.iter().all(|v| v.is_finite()) {
                Ok(())
            } else {
                Err(bad(format!("sensor {k}: \"{what}\" must be {n} numbers")))
            }
        };
        let mut sensors = Vec::with_capacity(file.sensors.len());
        for (k, s) in file.sensors.iter().enumerate() {
            numbers(&s.position, 3, "position", k)?;
            let p = &s.position;
            let c = if let Some(rows) = &s.rotation {
                if rows.len() != 3 {
                    return Err(bad(format!("sensor {k}: \"rotation\" must be 3 rows")));
                }
                let mut m = nalgebra::Matrix3::zeros();
                for (i, row) in rows.iter().enumerate() {
                    numbers(row, 3, "rotation", k)?;
                    for j in 0..3 {
                        m[(i, j)] = row[j];
                    }
                }
                let err = (m.transpose() * m - nalgebra::Matrix3::identity())
                    .abs()
                    .max();
                if err > 1e-6 || m.determinant() < 0.0 {
                    return Err(bad(format!(
                        "sensor {k}: \"rotation\" is not a rotation matrix"
                    )));
                }
                Rotation3::from_matrix_unchecked(m)
            } else if let Some(a) = &s.rpy_deg {
                numbers(a, 3, "rpy_deg", k)?;
                Rotation3::from_euler_angles(
                    a[0].to_radians(),
                    a[1].to_radians(),
                    a[2].to_radians(),
                )
            } else {
                Rotation3::identity()
            };
            sensors.push(Mount {
                r: Vector3::new(p[0], p[1], p[2]),
                c,
            });
        }
        if sensors.is_empty() {
            return Err(bad("the array has no sensors".into()));
        }
        Ok(Geometry { sensors })
    }

    /// The `imukit.array.v1` document of this array (mountings as roll, pitch, yaw).
    pub fn to_document(&self) -> ArrayFile {
        let sensors = self
            .sensors
            .iter()
            .map(|m| {
                let (r, p, y) = m.c.euler_angles();
                MountFile {
                    position: vec![m.r.x, m.r.y, m.r.z],
                    rotation: None,
                    rpy_deg: Some(vec![r.to_degrees(), p.to_degrees(), y.to_degrees()]),
                }
            })
            .collect();
        ArrayFile {
            format: FORMAT.to_string(),
            units: [
                ("position", "m, body frame"),
                ("rpy_deg", "degrees, sensor to body"),
            ]
            .into_iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect(),
            sensors,
        }
    }

    /// The mean position of the sensors, m.
    pub fn centroid(&self) -> Vector3<f64> {
        self.sensors.iter().map(|m| m.r).sum::<Vector3<f64>>() / self.len().max(1) as f64
    }

    /// The same sensors with the body origin moved to `origin` (positions become r − origin).
    pub fn with_origin(&self, origin: &Vector3<f64>) -> Geometry {
        Geometry {
            sensors: self
                .sensors
                .iter()
                .map(|m| Mount {
                    r: m.r - origin,
                    c: m.c,
                })
                .collect(),
        }
    }

    /// The sensors at the given indices, in that order.
    pub fn subset(&self, indices: &[usize]) -> Result<Geometry> {
        let sensors = indices
            .iter()
            .map(|&k| {
                self.sensors.get(k).copied().ok_or_else(|| {
                    Error::usage(format!("sensor {k} is not in an array of {}", self.len()))
                })
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Geometry { sensors })
    }

    /// The sensors at `subset` (all of them with `None`) with the body origin moved to
    /// `origin`, and, per sensor kept, its index in this array (its column `ax.k`).
    pub fn arrange(
        &self,
        subset: Option<&[usize]>,
        origin: Option<Origin>,
    ) -> Result<(Geometry, Vec<usize>)> {
        let ids: Vec<usize> = match subset {
            Some(ids) => ids.to_vec(),
            None => (0..self.len()).collect(),
        };
        for (j, id) in ids.iter().enumerate() {
            if ids[..j].contains(id) {
                return Err(Error::usage(format!(
                    "the subset lists sensor {id} twice: each sensor counts once"
                )));
            }
        }
        let g = self.subset(&ids)?;
        let g = match origin {
            None => g,
            Some(Origin::Centroid) => g.with_origin(&g.centroid()),
            Some(Origin::At(p)) => g.with_origin(&p),
        };
        Ok((g, ids))
    }

    /// The largest distance of a sensor from the origin, m.
    pub fn radius(&self) -> f64 {
        self.sensors.iter().map(|m| m.r.norm()).fold(0.0, f64::max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_have_their_shapes() {
        let g = Geometry::preset("grid4x4x2", None).unwrap();
        assert_eq!(g.len(), 32);
        assert!(g.centroid().norm() < 1e-15);
        let xs: Vec<f64> = g.sensors.iter().map(|m| m.r.x).collect();
        assert!((xs.iter().cloned().fold(f64::MIN, f64::max) - 1.5 * 0.0063).abs() < 1e-15);
        let t = Geometry::preset("tetra", Some(0.1)).unwrap();
        let d = (t.sensors[0].r - t.sensors[1].r).norm();
        assert!((d - 0.1).abs() < 1e-12, "edge {d}");
        assert_eq!(Geometry::preset("cube", None).unwrap().len(), 8);
        assert_eq!(Geometry::preset("line:6", None).unwrap().len(), 6);
        assert_eq!(Geometry::preset("point:9", None).unwrap().radius(), 0.0);
        assert!(Geometry::preset("hexagon", None).is_err());
        assert!(Geometry::preset("line:0", None).is_err());
    }

    #[test]
    fn the_file_round_trips() {
        let g = Geometry::preset("grid4x4x2", None).unwrap();
        let back =
            Geometry::from_json(&serde_json::to_string(&g.to_document()).unwrap(), "test").unwrap();
        for (a, b) in g.sensors.iter().zip(&back.sensors) {
            assert!((a.r - b.r).norm() < 1e-15);
            assert!((a.c.matrix() - b.c.matrix()).abs().max() < 1e-12);
        }
        assert!(Geometry::from_json("{\"format\":\"x\"}", "f").is_err());
        let bad = r#"{"format":"imukit.array.v1","sensors":[{"position":[0,0]}]}"#;
        let e = Geometry::from_json(bad, "f.json").unwrap_err().to_string();
        assert!(e.contains("sensor 0") && e.contains("position"), "{e}");
    }
}
