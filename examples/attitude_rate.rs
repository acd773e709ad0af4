//! The attitude filters' own rate, in memory: a recording's samples through each
//! filter's update, best of three, in ns per sample — the figure to set against a
//! peer's per-sample loop (`../shared/bench/peers.py fusion` reports imufusion's
//! compute time alone). Used by `benches/attitude.sh`.
//!
//!   cargo run --release --example attitude_rate -- walk.csv

use std::time::Instant;

use imukit::attitude::vqf::{Vqf, VqfParams};
use imukit::attitude::{AttitudeFilter, FilterKind};
use imukit::table::columns::load_selected;
use nalgebra::{UnitQuaternion, Vector3};

/// Builds a filter at its start.
type Make<'a> = dyn Fn() -> AttitudeFilter + 'a;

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
    // `vqf-paper`: the bias measured through the attitude's own low-pass, as the paper
    // does (`--tau-bias 3`), to show what the second inclination costs.
    let paper = VqfParams {
        tau_bias: 0.0,
        ..VqfParams::default()
    };
    let q0 = UnitQuaternion::identity();
    let filters: [(&str, Box<Make<'_>>); 4] = [
        (
            "vqf",
            Box::new(|| AttitudeFilter::new(FilterKind::Vqf, ts, q0)),
        ),
        (
            "vqf-paper",
            Box::new(|| AttitudeFilter::Vqf(Box::new(Vqf::new(ts, paper, q0)))),
        ),
        (
            "madgwick",
            Box::new(|| AttitudeFilter::new(FilterKind::Madgwick, ts, q0)),
        ),
        (
            "mahony",
            Box::new(|| AttitudeFilter::new(FilterKind::Mahony, ts, q0)),
        ),
    ];
    for (name, make) in filters {
        let mut best = f64::INFINITY;
        let mut check = 0.0;
        for _ in 0..3 {
            let mut f = make();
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
