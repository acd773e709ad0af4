//! imu-attitude: scored on simulated motions with exact truth, and on the BROAD trials
//! in `../shared/data/broad` (optical truth; skipped with a message when absent)
//! against the figures the peers reach there.

use imukit::eval::attitude::{errors, rmse};
use nalgebra::{Quaternion, UnitQuaternion};

use crate::common::{run, shared};

const ATTITUDE: &str = env!("CARGO_BIN_EXE_imu-attitude");
const SIM: &str = env!("CARGO_BIN_EXE_imu-sim");

/// The named columns of a CSV table, by row.
fn columns(text: &[u8], names: &[&str]) -> Vec<Vec<f64>> {
    let text = std::str::from_utf8(text).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let idx: Vec<usize> = names
        .iter()
        .map(|n| {
            header
                .iter()
                .position(|h| h == n)
                .unwrap_or_else(|| panic!("no {n}"))
        })
        .collect();
    lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            idx.iter().map(|&i| f[i].parse().unwrap()).collect()
        })
        .collect()
}

fn quaternions(rows: &[Vec<f64>], at: usize) -> Vec<UnitQuaternion<f64>> {
    rows.iter()
        .map(|r| {
            UnitQuaternion::new_normalize(Quaternion::new(r[at], r[at + 1], r[at + 2], r[at + 3]))
        })
        .collect()
}

/// A simulated session with its truth, by `sensor` (a preset or a file).
fn simulate(sensor: &str, motion: &[&str], tag: &str) -> (Vec<u8>, Vec<UnitQuaternion<f64>>) {
    let truth = std::env::temp_dir().join(format!("imukit-att-{tag}-{}.csv", std::process::id()));
    let mut args = vec!["--sensor", sensor, "--truth", truth.to_str().unwrap()];
    args.extend(motion);
    let data = run(SIM, &args, None);
    let t = std::fs::read(&truth).unwrap();
    std::fs::remove_file(&truth).ok();
    (
        data,
        quaternions(&columns(&t, &["qw", "qx", "qy", "qz"]), 0),
    )
}

#[test]
fn an_ideal_sensor_turning_in_place_keeps_its_attitude() {
    // Rotations about the sensor's centre between holds: no acceleration to mislead
    // the inclination correction, so what is left is the integration's error.
    let (data, truth) = simulate("ideal", &["multipos"], "ideal");
    for filter in ["vqf", "madgwick", "mahony"] {
        let out = run(
            ATTITUDE,
            &["--filter", filter, "--rates", "instant"],
            Some(&data),
        );
        let est = quaternions(&columns(&out, &["qw", "qx", "qy", "qz"]), 0);
        let e = errors(&est, &truth, true);
        let worst = e.iter().map(|x| x.0).fold(0.0, f64::max);
        // The classics integrate q̇ by Euler's rule: exact only to first order.
        let bound = if filter == "vqf" { 0.01 } else { 2.0 };
        assert!(
            worst < bound,
            "{filter}: inclination error up to {worst:.4}°"
        );
    }
}

#[test]
fn vqf_finds_a_constant_gyro_bias_from_the_rests() {
    // 0.5, −0.3 and 0.4 °/s, with white noise; the session's holds are rests.
    let dir = std::env::temp_dir().join(format!("imukit-att-bias-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let params = dir.join("ideal.json");
    run(
        SIM,
        &[
            "--sensor",
            "ideal",
            "--params",
            params.to_str().unwrap(),
            "static",
            "--duration",
            "0.1",
        ],
        None,
    );
    let mut p: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&params).unwrap()).unwrap();
    let bias = [0.5f64, -0.3, 0.4];
    p["gyro"]["O"] = serde_json::json!(bias.map(f64::to_radians));
    p["gyro"]["noise_density"] = serde_json::json!(1e-4);
    p["accel"]["noise_density"] = serde_json::json!(2e-3);
    let sensor = dir.join("biased.json");
    std::fs::write(&sensor, serde_json::to_vec(&p).unwrap()).unwrap();
    let (data, _) = simulate(
        sensor.to_str().unwrap(),
        &["multipos", "--seed", "4"],
        "bias",
    );
    let out = run(ATTITUDE, &["--bias", "--rates", "instant"], Some(&data));
    let rows = columns(&out, &["t", "bgx", "bgy", "bgz"]);
    for r in rows.iter().filter(|r| r[0] >= 60.0) {
        for k in 0..3 {
            let err = (r[k + 1].to_degrees() - bias[k]).abs();
            assert!(
                err < 0.05,
                "t = {}: axis {k} bias off by {err:.3} °/s",
                r[0]
            );
        }
    }
    assert!(rows.last().unwrap()[0] > 60.0);
    std::fs::remove_dir_all(dir).ok();
}

/// The BROAD trials here, and the peers' inclination RMSE (°) on each as
/// `../shared/data/broad/README.txt` gives them (vqf 2.x, ahrs 0.4, library defaults):
/// VQF, offline VQF, VQF 9D heading, offline VQF 9D heading, ahrs Madgwick, ahrs Mahony.
const BROAD: [(&str, [f64; 6]); 5] = [
    (
        "02_undisturbed_slow_rotation_B",
        [0.43, 0.31, 1.31, 0.97, 0.61, 0.46],
    ),
    (
        "09_undisturbed_fast_rotation_with_breaks_B",
        [0.87, 0.84, 1.20, 1.26, 1.36, 3.05],
    ),
    (
        "15_undisturbed_fast_translation_A",
        [0.47, 0.56, 2.26, 2.75, 3.27, 22.49],
    ),
    (
        "25_disturbed_tapping_B",
        [0.38, 0.27, 1.57, 1.22, 1.92, 2.89],
    ),
    (
        "31_disturbed_stationary_magnet_D",
        [1.14, 0.92, 3.00, 3.87, 2.64, 15.97],
    ),
];

/// (inclination RMSE, heading RMSE) in degrees of `imu-attitude ARGS` on a trial, over
/// its scored rows, the heading offset removed unless `nine`.
fn score(imu: &std::path::Path, truth: &[Vec<f64>], args: &[&str], nine: bool) -> (f64, f64) {
    let mut argv = args.to_vec();
    argv.push(imu.to_str().unwrap());
    let out = run(ATTITUDE, &argv, None);
    let rows = columns(&out, &["t", "qw", "qx", "qy", "qz"]);
    let fs = (rows.len() - 1) as f64 / (rows[rows.len() - 1][0] - rows[0][0]);
    let est_q = quaternions(&rows, 1);
    let (mut est, mut tru) = (Vec::new(), Vec::new());
    for r in truth.iter().filter(|r| r[5] == 1.0) {
        let k = ((r[0] - rows[0][0]) * fs).round() as usize;
        if k < rows.len() && (rows[k][0] - r[0]).abs() < 0.5 / fs {
            est.push(est_q[k]);
            tru.push(UnitQuaternion::new_normalize(Quaternion::new(
                r[1], r[2], r[3], r[4],
            )));
        }
    }
    assert!(est.len() > truth.len() / 2, "too few matched rows");
    let e = errors(&est, &tru, !nine);
    (rmse(e.iter().map(|x| x.0)), rmse(e.iter().map(|x| x.1)))
}

#[test]
fn broad_trials_score_as_the_peers_or_better() {
    // Figures are printed to two decimals: 0.005 is their rounding.
    let within = |got: f64, peer: f64, factor: f64| got <= peer * factor + 0.005;
    for (trial, [vqf, offline, vqf9, offline9, madgwick, mahony]) in BROAD {
        let Some(imu) = shared(&format!("broad/{trial}.imu.csv")) else {
            return;
        };
        let truth_text = std::fs::read(imu.with_file_name(format!("{trial}.truth.csv"))).unwrap();
        let truth = columns(&truth_text, &["t", "qw", "qx", "qy", "qz", "movement"]);
        let (i, _) = score(&imu, &truth, &[], false);
        assert!(
            within(i, vqf, 1.0),
            "{trial}: VQF inclination {i:.3}° (peer {vqf})"
        );
        let (i, h) = score(&imu, &truth, &["--mag"], true);
        assert!(
            within(i, vqf, 1.0) && within(h, vqf9, 1.0),
            "{trial}: 9D {i:.3}° / heading {h:.3}° (peer {vqf9})"
        );
        let (i, h) = score(&imu, &truth, &["--offline", "--mag"], true);
        assert!(
            within(i, offline, 1.0),
            "{trial}: offline {i:.3}° (peer {offline})"
        );
        assert!(
            within(h, offline9, 1.0),
            "{trial}: offline heading {h:.3}° (peer {offline9})"
        );
        let (i, _) = score(&imu, &truth, &["--filter", "madgwick"], false);
        assert!(
            (i - madgwick).abs() <= 0.1 * madgwick,
            "{trial}: Madgwick {i:.3}° (ahrs {madgwick})"
        );
        let (i, _) = score(&imu, &truth, &["--filter", "mahony"], false);
        assert!(
            (i - mahony).abs() <= 0.1 * mahony,
            "{trial}: Mahony {i:.3}° (ahrs {mahony})"
        );
    }
}

#[test]
fn imu_eval_scores_attitude_as_broad_does() {
    let trial = "25_disturbed_tapping_B";
    let Some(imu) = shared(&format!("broad/{trial}.imu.csv")) else {
        return;
    };
    let truth_path = imu.with_file_name(format!("{trial}.truth.csv"));
    let truth = columns(
        &std::fs::read(&truth_path).unwrap(),
        &["t", "qw", "qx", "qy", "qz", "movement"],
    );
    let dir = std::env::temp_dir().join(format!("imukit-att-eval-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (args, nine) in [(vec![], false), (vec!["--mag"], true)] {
        let (incl, head) = score(&imu, &truth, &args, nine);
        let mut argv = args.clone();
        argv.push(imu.to_str().unwrap());
        let est = dir.join("est.csv");
        std::fs::write(&est, run(ATTITUDE, &argv, None)).unwrap();
        let offset = if nine { "keep" } else { "remove" };
        let report = run(
            env!("CARGO_BIN_EXE_imu-eval"),
            &[
                "--mask",
                "movement",
                "--heading-offset",
                offset,
                truth_path.to_str().unwrap(),
                est.to_str().unwrap(),
            ],
            None,
        );
        let r: serde_json::Value = serde_json::from_slice(&report).unwrap();
        assert_eq!(r["format"], "imukit.attitude-eval.v1");
        let got = (
            r["inclination_rmse_deg"].as_f64().unwrap(),
            r["heading_rmse_deg"].as_f64().unwrap(),
        );
        assert!((got.0 - incl).abs() < 1e-9, "{got:?} vs {incl}");
        if nine {
            assert!((got.1 - head).abs() < 1e-9, "{got:?} vs {head}");
        }
    }
    std::fs::remove_dir_all(dir).ok();
}
