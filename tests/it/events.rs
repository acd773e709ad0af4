//! `imu-detect --events` on the BROAD trials (optical truth in `../shared/data/broad`):
//! taps against the unambiguous spikes (a single-sample jump of ‖a‖ above 10 m/s²),
//! and the moving time inside rotation and translation events.

use crate::common;

/// Rows of a CSV as name → column maps, values as text.
fn table(csv: &[u8]) -> (Vec<String>, Vec<Vec<String>>) {
    let text = String::from_utf8(csv.to_vec()).unwrap();
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    (header, rows)
}

fn numbers(header: &[String], rows: &[Vec<String>], name: &str) -> Vec<f64> {
    let i = header.iter().position(|h| h == name).unwrap();
    rows.iter()
        .map(|r| r[i].parse().unwrap_or(f64::NAN))
        .collect()
}

/// The events of a file: (kind, start, end).
fn events(path: &std::path::Path) -> Vec<(String, f64, f64)> {
    let out = common::run(
        env!("CARGO_BIN_EXE_imu-detect"),
        &["--events", path.to_str().unwrap()],
        None,
    );
    let (h, rows) = table(&out);
    let (start, end) = (numbers(&h, &rows, "start"), numbers(&h, &rows, "end"));
    let kind = h.iter().position(|c| c == "kind").unwrap();
    rows.iter()
        .zip(start.iter().zip(end))
        .map(|(r, (s, e))| (r[kind].clone(), *s, e))
        .collect()
}

/// The unambiguous spikes: samples whose ‖a‖ jumped by more than 10 m/s² from the one
/// before, those within 0.1 s of the previous spike counted with it.
fn spikes(t: &[f64], norm: &[f64]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::new();
    let mut last = f64::NEG_INFINITY;
    for k in 1..t.len() {
        if (norm[k] - norm[k - 1]).abs() > 10.0 {
            if t[k] - last >= 0.1 {
                out.push(t[k]);
            }
            last = t[k];
        }
    }
    out
}

/// Matches detections to truths one to one within `tol` s, nearest first: (hits,
/// detections, truths).
fn matched(truth: &[f64], found: &[f64], tol: f64) -> usize {
    let mut used = vec![false; found.len()];
    let mut hits = 0;
    for &x in truth {
        let best = found
            .iter()
            .enumerate()
            .filter(|(i, f)| !used[*i] && (**f - x).abs() <= tol)
            .min_by(|a, b| (a.1 - x).abs().total_cmp(&(b.1 - x).abs()));
        if let Some((i, _)) = best {
            used[i] = true;
            hits += 1;
        }
    }
    hits
}

#[test]
fn broad_taps_rotations_and_translations() {
    let trials = [
        ("02_undisturbed_slow_rotation_B", Some("rotation")),
        (
            "09_undisturbed_fast_rotation_with_breaks_B",
            Some("rotation"),
        ),
        ("15_undisturbed_fast_translation_A", Some("translation")),
        ("25_disturbed_tapping_B", None),
        ("31_disturbed_stationary_magnet_D", None),
    ];
    let (mut hits, mut found_all, mut truth_all) = (0, 0, 0);
    for (trial, motion) in trials {
        let Some(imu) = common::shared(&format!("broad/{trial}.imu.csv")) else {
            return;
        };
        let truth_path = common::shared(&format!("broad/{trial}.truth.csv")).unwrap();
        let (h, rows) = table(&std::fs::read(&imu).unwrap());
        let t = numbers(&h, &rows, "t");
        let a: Vec<[f64; 3]> = {
            let (x, y, z) = (
                numbers(&h, &rows, "ax"),
                numbers(&h, &rows, "ay"),
                numbers(&h, &rows, "az"),
            );
            (0..t.len()).map(|k| [x[k], y[k], z[k]]).collect()
        };
        let norm: Vec<f64> = a
            .iter()
            .map(|v| v.iter().map(|c| c * c).sum::<f64>().sqrt())
            .collect();
        let found = events(&imu);
        let taps: Vec<f64> = found.iter().filter(|e| e.0 == "tap").map(|e| e.1).collect();
        let truth = spikes(&t, &norm);
        let hit = matched(&truth, &taps, 0.05);
        eprintln!(
            "{trial}: {} spikes, {} taps, {hit} within 50 ms",
            truth.len(),
            taps.len()
        );
        if truth.len() >= 5 {
            let (r, p) = (
                hit as f64 / truth.len() as f64,
                hit as f64 / taps.len().max(1) as f64,
            );
            assert!(
                r >= 0.8 && p >= 0.8,
                "{trial}: tap recall {r:.2}, precision {p:.2}"
            );
        } else {
            assert!(
                taps.len() <= truth.len() + 1,
                "{trial}: {} taps, {} spikes",
                taps.len(),
                truth.len()
            );
        }
        hits += hit;
        found_all += taps.len();
        truth_all += truth.len();
        // The moving time (the truth's movement mask) inside each kind of event.
        let (th, trows) = table(&std::fs::read(&truth_path).unwrap());
        let (tt, mv) = (numbers(&th, &trows, "t"), numbers(&th, &trows, "movement"));
        let moving: Vec<f64> = tt
            .iter()
            .zip(&mv)
            .filter(|(_, m)| **m > 0.5)
            .map(|(t, _)| *t)
            .collect();
        let inside = |kind: &str| {
            let spans: Vec<(f64, f64)> = found
                .iter()
                .filter(|e| e.0 == kind)
                .map(|e| (e.1, e.2))
                .collect();
            moving
                .iter()
                .filter(|t| spans.iter().any(|(a, b)| *t >= a && *t <= b))
                .count() as f64
                / moving.len() as f64
        };
        let (rot, tra) = (inside("rotation"), inside("translation"));
        eprintln!("{trial}: moving time in rotations {rot:.3}, in translations {tra:.3}");
        match motion {
            Some("rotation") => assert!(rot >= 0.8, "{trial}: {rot:.3} of the motion in rotations"),
            Some(_) => {
                assert!(
                    tra >= 0.8,
                    "{trial}: {tra:.3} of the motion in translations"
                );
                assert!(rot <= 0.1, "{trial}: {rot:.3} of the motion in rotations");
            }
            None => {}
        }
    }
    let (recall, precision) = (
        hits as f64 / truth_all as f64,
        hits as f64 / found_all.max(1) as f64,
    );
    assert!(
        recall >= 0.8 && precision >= 0.8,
        "taps: recall {recall:.2}, precision {precision:.2} ({hits} of {truth_all} spikes, {found_all} found)"
    );
}

#[test]
fn square_legs_are_translations_of_their_length() {
    // The thesis's square: four 0.6 m legs between rests at the corners, each one
    // translation whose zero-velocity displacement is within 10 % of 0.6 m.
    for (seed, sensor) in [
        ("1", "mpu9250-calibrated"),
        ("2", "mpu9250-calibrated"),
        ("3", "ideal"),
    ] {
        let data = common::run(
            env!("CARGO_BIN_EXE_imu-sim"),
            &["square", "--seed", seed, "--sensor", sensor],
            None,
        );
        let out = common::run(
            env!("CARGO_BIN_EXE_imu-detect"),
            &["--detector", "aided", "--window", "0.2", "--events"],
            Some(&data),
        );
        let (h, rows) = table(&out);
        let kind = h.iter().position(|c| c == "kind").unwrap();
        let d = numbers(&h, &rows, "displacement");
        let legs: Vec<f64> = rows
            .iter()
            .zip(&d)
            .filter(|(r, _)| r[kind] == "translation")
            .map(|(_, d)| *d)
            .collect();
        assert_eq!(legs.len(), 4, "seed {seed}: {legs:?}");
        assert!(
            !rows
                .iter()
                .any(|r| r[kind] == "rotation" || r[kind] == "tap"),
            "seed {seed}: {}",
            String::from_utf8_lossy(&out)
        );
        for leg in legs {
            assert!(
                (leg / 0.6 - 1.0).abs() < 0.1,
                "seed {seed} ({sensor}): a leg of {leg} m"
            );
        }
    }
}

#[test]
fn simulated_taps_vibrations_and_falls_are_found_with_their_parameters() {
    // imu-sim injects 8 taps (3 g, random times and directions), a vibration of
    // 0.3 m/s² at a different frequency each run and a 0.25 s free fall; imu-eval
    // scores the events imu-detect finds against the list imu-sim wrote.
    let dir = std::env::temp_dir().join(format!("imukit-events-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let truth = dir.join("truth-events.csv");
    let found = dir.join("events.csv");
    let (mut hits, mut taps_true, mut taps_found) = (0usize, 0usize, 0usize);
    let motions: [&[&str]; 4] = [
        &["square"],
        &["figure8"],
        &["walk", "--steps", "20"],
        &["multipos"],
    ];
    for (m, motion) in motions.iter().enumerate() {
        for (s, sensor) in ["mpu9250-calibrated", "ideal"].iter().enumerate() {
            let seed = (1 + m * 2 + s).to_string();
            let freq = format!("{},0.3,4,9", 20 + 9 * (m * 2 + s));
            let mut args: Vec<&str> = motion.to_vec();
            args.extend([
                "--seed",
                &seed,
                "--sensor",
                sensor,
                "--taps",
                "8",
                "--vibration",
                &freq,
                "--free-fall",
                "2.5,0.25",
                "--truth-events",
                truth.to_str().unwrap(),
            ]);
            let data = common::run(env!("CARGO_BIN_EXE_imu-sim"), &args, None);
            let events = common::run(env!("CARGO_BIN_EXE_imu-detect"), &["--events"], Some(&data));
            std::fs::write(&found, &events).unwrap();
            let report = common::run(
                env!("CARGO_BIN_EXE_imu-eval"),
                &[
                    "--tolerance",
                    "0.01",
                    truth.to_str().unwrap(),
                    found.to_str().unwrap(),
                ],
                None,
            );
            let r: serde_json::Value = serde_json::from_slice(&report).unwrap();
            let kind = |k: &str| {
                r["kinds"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .find(|x| x["kind"] == k)
                    .unwrap()
                    .clone()
            };
            let case = format!("{motion:?} seed {seed} {sensor}");
            let tap = kind("tap");
            hits += tap["matched"].as_u64().unwrap() as usize;
            taps_true += tap["truth"].as_u64().unwrap() as usize;
            taps_found += tap["found"].as_u64().unwrap() as usize;
            let vib = kind("vibration");
            assert_eq!(vib["matched"], 1, "{case}: {vib}");
            let fe = vib["frequency_error_max"].as_f64().unwrap();
            assert!(
                fe < 0.02,
                "{case}: vibration frequency off by {:.2} %",
                100.0 * fe
            );
            let fall = kind("free_fall");
            assert_eq!(fall["matched"], 1, "{case}: {fall}");
            let de = fall["duration_error_max"].as_f64().unwrap();
            assert!(de <= 0.01, "{case}: free fall {de} s too long or short");
            eprintln!(
                "{case}: vibration frequency off by {:.4} %, fall duration by {de:.4} s",
                100.0 * fe
            );
        }
    }
    let (recall, precision) = (
        hits as f64 / taps_true as f64,
        hits as f64 / taps_found as f64,
    );
    eprintln!("simulated taps within 10 ms: {hits} of {taps_true}, {taps_found} found");
    assert!(
        recall >= 0.95 && precision >= 0.95,
        "taps within 10 ms: recall {recall:.3}, precision {precision:.3} ({hits}/{taps_true}, {taps_found} found)"
    );
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn multipos_turns_are_rotations_of_their_angle_about_their_axis() {
    // imu-sim multipos turns between static orientations about fixed axes: each turn
    // is one rotation event whose angle is within 2 % (or 1°) of the true one and whose
    // axis is within 3° of the true axis (sensor frame).
    use nalgebra::{Quaternion, UnitQuaternion, Vector3};
    let dir = std::env::temp_dir().join(format!("imukit-multipos-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let truth = dir.join("truth.csv");
    let (mut turns, mut worst_angle, mut worst_axis) = (0, 0.0f64, 0.0f64);
    for (seed, sensor) in [
        ("3", "mpu9250-calibrated"),
        ("4", "ideal"),
        ("5", "mpu9250-calibrated"),
    ] {
        let data = common::run(
            env!("CARGO_BIN_EXE_imu-sim"),
            &[
                "multipos",
                "--seed",
                seed,
                "--sensor",
                sensor,
                "--truth",
                truth.to_str().unwrap(),
            ],
            None,
        );
        let (th, trows) = table(&std::fs::read(&truth).unwrap());
        let tt = numbers(&th, &trows, "t");
        let q: Vec<UnitQuaternion<f64>> = {
            let c: Vec<Vec<f64>> = ["qw", "qx", "qy", "qz"]
                .iter()
                .map(|n| numbers(&th, &trows, n))
                .collect();
            (0..tt.len())
                .map(|k| {
                    UnitQuaternion::from_quaternion(Quaternion::new(
                        c[0][k], c[1][k], c[2][k], c[3][k],
                    ))
                })
                .collect()
        };
        let at = |t: f64| q[tt.iter().position(|x| *x >= t - 1e-9).unwrap()];
        let out = common::run(env!("CARGO_BIN_EXE_imu-detect"), &["--events"], Some(&data));
        let (h, rows) = table(&out);
        let kind = h.iter().position(|c| c == "kind").unwrap();
        let cols: Vec<Vec<f64>> = ["start", "end", "rotation_deg", "axis_x", "axis_y", "axis_z"]
            .iter()
            .map(|n| numbers(&h, &rows, n))
            .collect();
        for (i, r) in rows.iter().enumerate() {
            if r[kind] != "rotation" {
                continue;
            }
            // The turn from the rest before to the rest after, in the sensor frame.
            let (a, b) = (at(cols[0][i] - 0.05), at(cols[1][i] + 0.05));
            let turn = a.inverse() * b;
            let (true_angle, true_axis) =
                (turn.angle().to_degrees(), turn.axis().unwrap().into_inner());
            let angle = cols[2][i];
            let axis = Vector3::new(cols[3][i], cols[4][i], cols[5][i]);
            let case = format!("seed {seed} {sensor}, turn at {:.2} s", cols[0][i]);
            assert!(
                (angle - true_angle).abs() <= (0.02 * true_angle).max(1.0),
                "{case}: {angle:.2}° for {true_angle:.2}°"
            );
            let off = axis.angle(&true_axis).to_degrees();
            assert!(off <= 3.0, "{case}: axis {off:.2}° off");
            worst_angle = worst_angle.max((angle / true_angle - 1.0).abs());
            worst_axis = worst_axis.max(off);
            turns += 1;
        }
    }
    eprintln!(
        "multipos: {turns} turns, angles within {:.2} %, axes within {worst_axis:.2}°",
        100.0 * worst_angle
    );
    assert!(turns >= 15, "only {turns} turns checked");
    std::fs::remove_dir_all(dir).ok();
}
