//! The real recordings in `../shared/data` read into the canonical table with the right
//! units. These tests need that folder (present in CI beside the checkout) and skip
//! with a message when it is absent.

use crate::common;
use common::shared;

use std::process::Command;

/// Runs imu-capture and returns (header, rows as numbers, stderr).
fn capture(args: &[&str]) -> (Vec<String>, Vec<Vec<f64>>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_imu-capture"))
        .args(args)
        .output()
        .unwrap();
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(out.status.success(), "{err}");
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|f| f.parse().unwrap()).collect())
        .collect();
    (header, rows, err)
}

fn mean_of(rows: &[Vec<f64>], col: usize, t_max: f64) -> f64 {
    let sel: Vec<f64> = rows
        .iter()
        .filter(|r| r[0] < t_max)
        .map(|r| r[col])
        .collect();
    sel.iter().sum::<f64>() / sel.len() as f64
}

#[test]
fn xio_fusion_reads_in_si_units() {
    let Some(path) = shared("fusion/sensor_data.csv") else {
        return;
    };
    let (header, rows, _) = capture(&[path.to_str().unwrap()]);
    assert_eq!(
        header,
        ["t", "ax", "ay", "az", "gx", "gy", "gz", "mx", "my", "mz"]
    );
    assert_eq!(rows.len(), 13_514);
    // README: first 2 s acc mean (0.000, -0.021, 0.993) g, |mag| about 42.8 µT.
    let g = 9.80665;
    assert!((mean_of(&rows, 3, 2.0) - 0.993 * g).abs() < 0.002 * g);
    assert!((mean_of(&rows, 2, 2.0) + 0.021 * g).abs() < 0.002 * g);
    let gz = mean_of(&rows, 6, 2.0);
    assert!(
        (gz - 0.043f64.to_radians()).abs() < 0.02f64.to_radians(),
        "gz {gz}"
    );
    let mag: f64 = rows
        .iter()
        .map(|r| (r[7] * r[7] + r[8] * r[8] + r[9] * r[9]).sqrt())
        .sum::<f64>()
        / rows.len() as f64;
    assert!((mag - 42.8).abs() < 0.5, "|m| {mag}");
}

#[test]
fn gait_tracking_duplicates_are_kept_or_dropped() {
    let Some(path) = shared("gait-tracking/short_walk.csv") else {
        return;
    };
    let p = path.to_str().unwrap();
    let (_, kept, err) = capture(&[p]);
    assert_eq!(kept.len(), 16_539);
    assert!(err.contains("205 duplicated timestamps (kept"), "{err}");
    let (_, dropped, _) = capture(&[p, "--dedup"]);
    assert_eq!(dropped.len(), 16_539 - 205);
    assert!(dropped.windows(2).all(|w| w[1][0] > w[0][0]));
    // At rest in the first 15 s the specific force is gravity.
    let norm = |r: &Vec<f64>| (r[1] * r[1] + r[2] * r[2] + r[3] * r[3]).sqrt();
    let rest: Vec<f64> = dropped
        .iter()
        .filter(|r| r[0] > 1.0 && r[0] < 15.0)
        .map(norm)
        .collect();
    let m = rest.iter().sum::<f64>() / rest.len() as f64;
    assert!((m - 9.80665).abs() < 0.1, "|a| at rest {m}");
}

#[test]
fn imu_tk_halves_join_into_one_raw_table() {
    let (Some(acc), Some(gyro)) = (
        shared("imu_tk/xsens_acc.mat"),
        shared("imu_tk/xsens_gyro.mat"),
    ) else {
        return;
    };
    let (header, rows, _) = capture(&[
        "--columns",
        "t,ax,ay,az",
        acc.to_str().unwrap(),
        "--join",
        gyro.to_str().unwrap(),
        "--join-columns",
        "t,gx,gy,gz",
        "--raw",
    ]);
    assert_eq!(
        header,
        [
            "t", "ax_raw", "ay_raw", "az_raw", "gx_raw", "gy_raw", "gz_raw"
        ]
    );
    assert_eq!(rows.len(), 51_175);
    assert_eq!(rows[0][0], 0.0);
    assert!((rows.last().unwrap()[0] - (511.718 - 0.0298)).abs() < 0.01);
    // README: static first 50 s, gyro mean 32777.1/32459.8/32511.8 counts.
    assert!((mean_of(&rows, 4, 45.0) - 32777.1).abs() < 1.0);
    assert!((mean_of(&rows, 6, 45.0) - 32511.8).abs() < 1.0);
}
