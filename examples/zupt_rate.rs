//! The zero-velocity filter's and smoother's own rate, in memory: a labelled
//! recording's samples through the aided filter, the smoother and the smoother with
//! covariance, best of three, in ns per sample. Used by `benches/integrate.sh` to say
//! where `imu-integrate --zupt --smooth` spends its time beside the table I/O.
//!
//!   cargo run --release --example zupt_rate -- walk-labelled.csv

use std::time::Instant;

use imukit::nav::navigator::{Aided, tracker};
use imukit::nav::rest::Rest;
use imukit::nav::smooth::smooth;
use imukit::nav::zupt::Sample;
use imukit::sensor::Sample as Reading;
use imukit::table::columns::load_selected;
use nalgebra::Vector3;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .ok_or("usage: zupt_rate FILE.csv (with a still column)")?;
    let wanted = ["t", "ax", "ay", "az", "gx", "gy", "gz", "still"]
        .map(String::from)
        .to_vec();
    let (_, c, _) = load_selected(std::fs::File::open(&path)?, |_| Ok(wanted))?;
    let samples: Vec<Sample> = (0..c[0].len())
        .map(|i| Sample {
            t: c[0][i],
            f: Vector3::new(c[1][i], c[2][i], c[3][i]),
            w: Vector3::new(c[4][i], c[5][i], c[6][i]),
            still: c[7][i] != 0.0,
            attitude: None,
        })
        .collect();
    let readings: Vec<Reading> = samples
        .iter()
        .take(200)
        .map(|s| Reading {
            t: s.t,
            f: s.f,
            w: s.w,
        })
        .collect();
    let rest = Rest::of(&readings).ok_or("no initial samples")?;
    let start = tracker(&Aided::default(), 9.80665, &rest, rest.level());
    let n = samples.len() as f64;
    let time = |run: &dyn Fn() -> f64| {
        let mut best = f64::INFINITY;
        let mut check = 0.0;
        for _ in 0..3 {
            let clock = Instant::now();
            check = run();
            best = best.min(clock.elapsed().as_secs_f64());
        }
        (1e9 * best / n, check)
    };
    let filter = || {
        let mut t = start.clone();
        for s in &samples {
            t.step(s);
        }
        t.state().nav.p.norm()
    };
    let smoother = |covariance: bool| {
        let out = smooth(start.clone(), &samples, covariance);
        out[out.len() / 2].nav.p.norm() + out[0].sd.map_or(0.0, |sd| sd[0])
    };
    for (name, (ns, check)) in [
        ("filter", time(&filter)),
        ("smoother", time(&|| smoother(false))),
        ("smoother --sd", time(&|| smoother(true))),
    ] {
        println!("{name:<14} {ns:7.1} ns/sample  (check {check:.6})");
    }
    Ok(())
}
