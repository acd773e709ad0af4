//! `imu-detect`: agreement with the true rests of simulated walks and squares, the
//! false-alarm rate each threshold promises, and the parameters of events.

use crate::common;

use common::run;

use imukit::detect::stats::{Detector, Window};
use nalgebra::{UnitQuaternion, Vector3};
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};

fn sim(args: &[&str]) -> Vec<u8> {
    run(env!("CARGO_BIN_EXE_imu-sim"), args, None)
}

fn detect(args: &[&str], input: &[u8]) -> Vec<u8> {
    run(env!("CARGO_BIN_EXE_imu-detect"), args, Some(input))
}

/// A column of a CSV by name.
fn column(csv: &[u8], name: &str) -> Vec<f64> {
    let text = String::from_utf8(csv.to_vec()).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let i = header
        .iter()
        .position(|h| *h == name)
        .unwrap_or_else(|| panic!("no {name} in {header:?}"));
    lines
        .map(|l| l.split(',').nth(i).unwrap().parse().unwrap())
        .collect()
}

fn temp(name: &str) -> common::TempPath {
    common::TempPath::new("imukit-detect-", name)
}

fn agreement(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).filter(|(x, y)| x == y).count() as f64 / a.len() as f64
}

/// The sample indices where a 0/1 column changes.
fn transitions(x: &[f64]) -> Vec<usize> {
    (1..x.len()).filter(|&i| x[i] != x[i - 1]).collect()
}

#[test]
fn glrt_finds_the_stances_of_a_simulated_walk() {
    let truth = temp("walk-truth.csv");
    let data = sim(&[
        "walk",
        "--sensor",
        "mpu9250-calibrated",
        "--truth",
        truth.to_str().unwrap(),
    ]);
    let out = detect(&[], &data);
    let (got, want) = (
        column(&out, "still"),
        column(&std::fs::read(&truth).unwrap(), "still"),
    );
    let a = agreement(&got, &want);
    assert!(a >= 0.97, "agreement {a}");
    // Every true transition has a detected one within two windows (0.1 s = 20 samples).
    let detected = transitions(&got);
    for t in transitions(&want) {
        assert!(
            detected.iter().any(|d| d.abs_diff(t) <= 20),
            "no detected transition near sample {t}"
        );
    }
}

#[test]
fn the_aided_detector_sees_the_smooth_legs_of_the_square() {
    let truth = temp("square-truth.csv");
    let data = sim(&[
        "square",
        "--sensor",
        "mpu9250-calibrated",
        "--truth",
        truth.to_str().unwrap(),
    ]);
    let t = std::fs::read(&truth).unwrap();
    let want = column(&t, "still");
    let speed: Vec<f64> = column(&t, "vx")
        .iter()
        .zip(column(&t, "vy"))
        .map(|(a, b)| a.hypot(b))
        .collect();
    let out = detect(&["--detector", "aided", "--window", "0.2"], &data);
    let got = column(&out, "still");
    assert!(
        agreement(&got, &want) >= 0.97,
        "agreement {}",
        agreement(&got, &want)
    );
    let mid_leg_false = got
        .iter()
        .zip(&speed)
        .filter(|(s, v)| **s == 1.0 && **v > 0.05)
        .count();
    assert_eq!(mid_leg_false, 0, "false rests in the middle of a leg");
    // The plain GLRT cannot tell constant velocity from rest: most of each leg looks still.
    let plain = column(&detect(&[], &data), "still");
    let fooled = plain
        .iter()
        .zip(&speed)
        .filter(|(s, v)| **s == 1.0 && **v > 0.3)
        .count();
    assert!(fooled > 100, "plain GLRT fooled on {fooled} samples only");
}

#[test]
fn an_uncalibrated_sensor_works_after_imu_calib_apply() {
    let calib = temp("calib.json");
    let mp = sim(&["multipos", "--sensor", "mpu9250", "--seed", "11"]);
    let fit = run(
        env!("CARGO_BIN_EXE_imu-calib"),
        &["fit", "--gyro-model", "full"],
        Some(&mp),
    );
    std::fs::write(&calib, fit).unwrap();
    let truth = temp("walk2-truth.csv");
    let data = sim(&[
        "walk",
        "--sensor",
        "mpu9250",
        "--seed",
        "12",
        "--truth",
        truth.to_str().unwrap(),
    ]);
    let applied = run(
        env!("CARGO_BIN_EXE_imu-calib"),
        &["apply", calib.to_str().unwrap()],
        Some(&data),
    );
    let got = column(&detect(&[], &applied), "still");
    let want = column(&std::fs::read(&truth).unwrap(), "still");
    assert!(
        agreement(&got, &want) >= 0.97,
        "agreement {}",
        agreement(&got, &want)
    );
}

#[test]
fn each_threshold_gives_the_false_alarm_rate_it_promises() {
    // Still, white Gaussian noise of known σ, gyro without bias: the fraction of windows
    // with T > γ(P) is P, for every detector (Monte Carlo, 200,000 windows each).
    let (sa, sg, g, rate) = (0.0416, 0.00247, 9.80665, 200.0);
    let q = UnitQuaternion::from_euler_angles(0.3, -0.5, 1.0);
    let f = q.inverse_transform_vector(&Vector3::new(0.0, 0.0, g));
    let w = 10;
    for det in [
        Detector::Glrt,
        Detector::Mv,
        Detector::Mag,
        Detector::Are,
        Detector::Aided,
    ] {
        for pfa in [1e-2, 1e-3] {
            let gamma = det.threshold_for_pfa(w, pfa);
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
            let na = Normal::new(0.0, sa).unwrap();
            let ng = Normal::new(0.0, sg).unwrap();
            let mut win = Window::new(det, w, sa, sg, g, f);
            let (mut n, mut over) = (0usize, 0usize);
            for _ in 0..200_000 {
                let a = f + Vector3::from_fn(|_, _| na.sample(&mut rng));
                let r = Vector3::from_fn(|_, _| ng.sample(&mut rng));
                if let Some(t) = win.push(a, r, 1.0 / rate) {
                    n += 1;
                    over += usize::from(t > gamma);
                    // As imu-detect does: re-level the carried direction at each rest.
                    if det == Detector::Aided && t < gamma {
                        win.relevel(win.mean_acc());
                    }
                }
            }
            let measured = over as f64 / n as f64;
            assert!(
                (pfa / 2.0..pfa * 2.0).contains(&measured),
                "{det:?} at P = {pfa}: measured {measured}"
            );
        }
    }
}

#[test]
fn events_of_a_turntable_run() {
    let out = detect(
        &["--events"],
        &sim(&[
            "circle",
            "--radius",
            "0.11",
            "--sensor",
            "mpu9250-calibrated",
        ]),
    );
    let text = String::from_utf8(out).unwrap();
    let rows: Vec<Vec<&str>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    let kinds: Vec<&str> = rows.iter().map(|r| r[3]).collect();
    // The spin is one motion, all of it a rotation: the arm's 0.11 m is the effective
    // lever arm, under the 0.2 m of a rotation.
    assert_eq!(kinds, ["still", "moving", "rotation", "still"], "{text}");
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let at = |name: &str| header.iter().position(|h| *h == name).unwrap();
    // 3 turns at full speed plus the two ramps (each half a ramp of full speed): 4 turns.
    let angle: f64 = rows[2][at("rotation_deg")].parse().unwrap();
    assert!((angle / 1440.0 - 1.0).abs() < 0.02, "angle {angle}°");
    let axis_z: f64 = rows[2][at("axis_z")].parse().unwrap();
    assert!(axis_z > 0.999);
    // No tap in a smooth spin, and the rotation spans the motion.
    assert_eq!(rows[1][0], rows[2][0]);
    assert_eq!(rows[1][1], rows[2][1]);
    // On a 0.3 m arm the sensor is carried round as much as it turns: combined.
    let out = detect(
        &["--events"],
        &sim(&[
            "circle",
            "--radius",
            "0.3",
            "--sensor",
            "mpu9250-calibrated",
        ]),
    );
    let text = String::from_utf8(out).unwrap();
    let kinds: Vec<&str> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(3).unwrap())
        .collect();
    assert_eq!(kinds, ["still", "moving", "combined", "still"], "{text}");
}

#[test]
fn the_foot_preset_gives_every_stance_of_the_real_walk_a_rest() {
    let Some(path) = common::shared("gait-tracking/short_walk.csv") else {
        return;
    };
    let canonical = run(
        env!("CARGO_BIN_EXE_imu-capture"),
        &["-q", "--dedup", path.to_str().unwrap()],
        None,
    );
    let out = detect(&["--preset", "foot", "--events"], &canonical);
    let text = String::from_utf8(out).unwrap();
    let moves: Vec<f64> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect::<Vec<_>>())
        .filter(|r| r[3] == "moving")
        .map(|r| r[2].parse().unwrap())
        .collect();
    // About 16 strides between the rests at 0.1–15.4 s and 33.9–41.5 s; no motion
    // longer than one swing means no stance went without a zero-velocity update.
    assert!(
        (14..=20).contains(&moves.len()),
        "{} motions: {text}",
        moves.len()
    );
    let longest = moves.iter().fold(0.0f64, |a, b| a.max(*b));
    assert!(
        longest < 1.0,
        "a motion of {longest} s: a stance was missed"
    );
}

#[test]
fn flags_given_with_a_preset_replace_its_values() {
    let data = sim(&["walk", "--steps", "8", "--sensor", "mpu9250-calibrated"]);
    let plain = detect(&["--preset", "foot"], &data);
    for extra in [
        vec!["--window", "0.1"],
        vec!["-w", "3"],
        vec!["--threshold", "1e4"],
        vec!["--pfa", "0.01"],
        vec!["--detector", "mv"],
        vec!["--sigma-a", "0.05"],
        vec!["--sigma-g", "0.01"],
    ] {
        let mut args = vec!["--preset", "foot"];
        args.extend(&extra);
        let out = detect(&args, &data);
        let changed = column(&out, "stat") != column(&plain, "stat")
            || column(&out, "still") != column(&plain, "still");
        assert!(changed, "--preset foot {extra:?} changed nothing");
    }
}

#[test]
fn an_uncalibrated_rest_is_named_as_such() {
    // The thesis's raw MPU-9250 (its Table 3.2 errors): |a| misses g by ~0.8 m/s² at
    // rest with a quiet gyro — the message says to calibrate, not to hold still.
    let data = sim(&["static", "--duration", "3", "--sensor", "mpu9250"]);
    let out = common::output(env!("CARGO_BIN_EXE_imu-detect"), &["--events"], &data);
    assert_eq!(out.status.code(), Some(1), "{out:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    let last = err.lines().last().unwrap();
    assert!(
        last.contains("uncalibrated accelerometer") && last.contains("imu-calib"),
        "{err}"
    );
}
