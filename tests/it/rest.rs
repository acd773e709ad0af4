//! The initial-rest finder on simulated records whose rests are known: from half a
//! second to a minute, starting at once or after a second of fidgeting.

use imukit::nav::finder::{FinderConfig, RestFinder};
use imukit::sensor::{AccelRange, GyroRange, Preset, Sample, SensorParams};
use imukit::sim::Simulator;
use imukit::sim::motions::{Waypoint, Waypoints};

const G: f64 = 9.80665;

fn wp(t: f64, x: f64, roll_deg: f64) -> Waypoint {
    Waypoint {
        t,
        p: [x, 0.0, 0.0],
        rpy: [roll_deg.to_radians(), 0.0, 0.0],
    }
}

/// A record: optional fidgeting (0–0.8 s), a rest of `rest` s, then 6 s of back and
/// forth; returns the samples and the true rest's start and end.
fn record(rest: f64, fidget: bool, seed: u64) -> (Vec<Sample>, f64, f64) {
    let mut points = vec![wp(0.0, 0.0, 0.0)];
    let start = if fidget {
        points.push(wp(0.4, 0.02, 4.0));
        points.push(wp(0.8, 0.0, 0.0));
        0.8
    } else {
        0.0
    };
    let end = start + rest;
    points.push(wp(end, 0.0, 0.0));
    for k in 0..6 {
        let x = if k % 2 == 0 { 0.3 } else { 0.0 };
        points.push(wp(end + 1.0 + k as f64, x, 10.0 * (k % 2) as f64));
    }
    let params = SensorParams::preset(
        Preset::Mpu9250Calibrated,
        AccelRange::G2,
        GyroRange::Dps250,
        G,
    );
    let motion = Waypoints::new(points).unwrap();
    let samples = Simulator::new(motion, params, 200.0, seed)
        .map(|s| Sample::from_row(s.t, s.reading.si))
        .collect();
    (samples, start, end)
}

#[test]
fn finds_rests_of_half_a_second_to_a_minute_within_one_window() {
    let window = FinderConfig::default().window;
    for (k, rest) in [0.5, 1.0, 2.0, 5.0, 12.0, 30.0, 60.0]
        .into_iter()
        .enumerate()
    {
        for fidget in [false, true] {
            let (samples, start, end) = record(rest, fidget, 1 + k as u64);
            let mut finder = RestFinder::new(FinderConfig::default());
            for s in &samples {
                if finder.push(*s) {
                    break;
                }
            }
            let found = finder.finish();
            let r = found.rest.expect("a rest");
            assert!(
                found.warning.is_none(),
                "{rest} s, fidget {fidget}: {:?}",
                found.warning
            );
            assert!(
                (r.start - start).abs() <= window && (r.end - end).abs() <= window,
                "{rest} s rest, fidget {fidget}: true {start:.3}–{end:.3} s, found {:.3}–{:.3} s",
                r.start,
                r.end
            );
        }
    }
}

#[test]
fn a_forced_rest_that_moves_is_flagged_where_it_moves() {
    let (samples, _, end) = record(2.0, false, 9);
    let config = FinderConfig {
        forced: Some(4.0),
        ..FinderConfig::default()
    };
    let mut finder = RestFinder::new(config);
    for s in &samples {
        if finder.push(*s) {
            break;
        }
    }
    let found = finder.finish();
    let r = found.rest.unwrap();
    assert!((r.end - 4.0).abs() < 0.01, "forced length kept: {}", r.end);
    match found.warning {
        Some(imukit::nav::finder::RestWarning::NotStill { from, ratio }) => {
            assert!(
                (from - end).abs() <= 0.1,
                "moves from {from} s, truth {end} s"
            );
            assert!(ratio > 10.0, "{ratio}");
        }
        other => panic!("expected a warning, got {other:?}"),
    }
}
