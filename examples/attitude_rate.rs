//! The attitude filters' own rate, in memory: a recording's samples through each
//! filter's update, best of three, in ns per sample — the figure to set against a
//! peer's per-sample loop (`../shared/bench/peers.py fusion` reports imufusion's
//! compute time alone). Used by `benches/attitude.sh`.
//!
//!   cargo run --release --example attitude_rate -- walk.csv

use std::time::Instant;

use imukit::attitude::{AttitudeFilter, FilterKind};
use imukit::table::columns::load_selected;
use nalgebra::{UnitQuaternion, Vector3};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .ok_or("usage: attitude_rate FILE.csv")?;
    let wanted = ["t", "ax", "ay", "az", "gx", "gy", "gz"]
        .map(String::from)
        .to_vec();
    let (_, c, _) = load_selected(std::fs::File::open(&path)?, |_| Ok(wanted))?;
    let n = c[0].len();
    let acc: Vec<Vector3<f64>> = (0..n)
        .map(|i| Vector3::new(c[1][i], c[2][i], c[3][i]))
        .collect();
    let gyr: Vec<Vector3<f64>> = (0..n)
        .map(|i| Vector3::new(c[4][i], c[5][i], c[6][i]))
        .collect();
    let ts = (c[0][n - 1] - c[0][0]) / (n - 1) as f64;
    for (name, kind) in [
        ("vqf", FilterKind::Vqf),
        ("madgwick", FilterKind::Madgwick),
        ("mahony", FilterKind::Mahony),
    ] {
        let mut best = f64::INFINITY;
        let mut check = 0.0;
        for _ in 0..3 {
            let mut f = AttitudeFilter::new(kind, ts, UnitQuaternion::identity());
            let start = Instant::now();
            for i in 0..n {
                f.update(ts, &gyr[i], &acc[i], None);
            }
            best = best.min(start.elapsed().as_secs_f64());
            check = f.attitude().w;
        }
        println!(
            "{name:<10} {:7.1} ns/sample {:10.0} samples/s  (q_w at the end {check:.6})",
            1e9 * best / n as f64,
            n as f64 / best
        );
    }
    Ok(())
}
