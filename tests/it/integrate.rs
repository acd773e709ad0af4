//! `imu-integrate` and `imu-eval`: an ideal sensor integrates back to the truth, and
//! the evaluation measures what it should.

use crate::common;

use std::path::Path;

use common::{TempPath, run};
use serde_json::Value;

const SIM: &str = env!("CARGO_BIN_EXE_imu-sim");
const DETECT: &str = env!("CARGO_BIN_EXE_imu-detect");
const INTEGRATE: &str = env!("CARGO_BIN_EXE_imu-integrate");
const EVAL: &str = env!("CARGO_BIN_EXE_imu-eval");

fn temp(name: &str) -> TempPath {
    TempPath::new("imukit-integrate-", name)
}

/// Simulates `motion` (imu-sim's arguments); returns the truth file and the data.
fn simulate(motion: &[&str]) -> (TempPath, Vec<u8>) {
    let truth = temp("truth.csv");
    let mut args = motion.to_vec();
    args.extend(["--truth", truth.to_str().unwrap()]);
    let data = run(SIM, &args, None);
    (truth, data)
}

/// imu-eval's report of trajectory `traj` against `truth`.
fn eval(truth: &Path, traj: &[u8], extra: &[&str]) -> Value {
    let mut args = extra.to_vec();
    args.push(truth.to_str().unwrap());
    serde_json::from_slice(&run(EVAL, &args, Some(traj))).unwrap()
}

fn eval_of(motion: &[&str], integrate: &[&str], extra: &[&str]) -> Value {
    let (truth, data) = simulate(motion);
    eval(&truth, &run(INTEGRATE, integrate, Some(&data)), extra)
}

fn num(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} missing in {v}"))
}

#[test]
fn an_ideal_sensor_integrates_to_within_a_millimetre() {
    for motion in [
        &["square", "--sensor", "ideal"][..],
        &["circle", "--sensor", "ideal"][..],
    ] {
        let r = eval_of(motion, &["--init-rest", "1.5"], &[]);
        let max = r["max_error"].as_f64().unwrap();
        assert!(max < 1e-3, "{motion:?}: max error {max} m");
        assert!(r["attitude_rmse_deg"].as_f64().unwrap() < 0.01);
    }
    // The thesis's planar scheme on the level square: exact to first order only.
    let r = eval_of(
        &["square", "--sensor", "ideal"],
        &["--method", "thesis", "--2d"],
        &[],
    );
    assert!(r["max_error"].as_f64().unwrap() < 0.01, "{r}");
}

#[test]
fn eval_reports_distances_and_aligns_by_yaw() {
    // The figure-eight starts heading 45°: levelling gives yaw 0, so the trajectory is
    // rotated by 45° about z, which --align removes.
    let r = eval_of(&["figure8", "--sensor", "ideal"], &[], &[]);
    assert!(r["rmse"].as_f64().unwrap() > 0.1);
    let a = eval_of(&["figure8", "--sensor", "ideal"], &[], &["--align"]);
    assert!(a["rmse"].as_f64().unwrap() < 1e-3, "{a}");
    assert!(
        (a["alignment"]["yaw_deg"].as_f64().unwrap() - 45.0).abs() < 0.1,
        "{a}"
    );
    // Path length of the square: 4 × 0.6 m.
    let s = eval_of(&["square", "--sensor", "ideal"], &[], &[]);
    assert!((s["path_length"].as_f64().unwrap() - 2.4).abs() < 1e-3);
    assert!(s["closing_error"].as_f64().unwrap() < 1e-3);
}

/// The last data row of a CSV table as a map from column to value.
fn last_row(table: &[u8]) -> std::collections::HashMap<String, f64> {
    let text = std::str::from_utf8(table).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let last = text.lines().last().unwrap();
    header
        .iter()
        .zip(last.split(','))
        .filter_map(|(h, v)| Some((h.to_string(), v.parse().ok()?)))
        .collect()
}

const CALIBRATED: [&str; 2] = ["--sensor", "mpu9250-calibrated"];

#[test]
fn zero_velocity_updates_hold_the_square_to_the_noise_floor() {
    // The thesis's square (0.6 m, 1 s pauses) at 200 Hz: aided detection, filter and
    // smoother. A reference error-state filter reaches ~1 cm final, 0.6-1.3 cm RMSE.
    for seed in ["1", "2", "3"] {
        let mut motion = vec!["--seed", seed];
        motion.extend(CALIBRATED);
        motion.push("square");
        let (truth, data) = simulate(&motion);
        let labelled = run(
            DETECT,
            &["--detector", "aided", "--window", "0.2"],
            Some(&data),
        );
        let smoothed = run(INTEGRATE, &["--zupt", "--smooth"], Some(&labelled));
        let ours = eval(&truth, &smoothed, &[]);
        let thesis = eval(
            &truth,
            &run(INTEGRATE, &["--method", "thesis", "--2d"], Some(&data)),
            &[],
        );
        let (final_error, rmse) = (num(&ours, "final_error"), num(&ours, "rmse"));
        eprintln!(
            "square seed {seed}: --zupt --smooth final {final_error:.4} m, RMSE {rmse:.4} m; \
             the thesis's pipeline final {:.3} m, RMSE {:.3} m",
            num(&thesis, "final_error"),
            num(&thesis, "rmse")
        );
        assert!(final_error < 0.02, "seed {seed}: {ours}");
        assert!(rmse < 0.02, "seed {seed}: {ours}");
        assert!(num(&thesis, "rmse") > 5.0 * rmse);
        // The smoother cannot change the last state: it is the filter's.
        let filtered = run(INTEGRATE, &["--zupt"], Some(&labelled));
        let (a, b) = (last_row(&filtered), last_row(&smoothed));
        for k in ["px", "py", "pz", "vx", "vy", "vz", "qw", "qx", "qy", "qz"] {
            assert_eq!(a[k], b[k], "{k}");
        }
    }
}

#[test]
fn the_circle_between_two_rests_stays_within_eight_centimetres() {
    // Radius 0.22 m on a turntable, 10 s of motion between the rests at start and end;
    // the built-in detector labels the rests.
    for seed in ["1", "2"] {
        let mut motion = vec!["--seed", seed];
        motion.extend(CALIBRATED);
        motion.push("circle");
        let (truth, data) = simulate(&motion);
        let r = eval(
            &truth,
            &run(INTEGRATE, &["--zupt", "--smooth"], Some(&data)),
            &[],
        );
        eprintln!("circle seed {seed}: RMSE {:.4} m", num(&r, "rmse"));
        assert!(num(&r, "rmse") < 0.08, "seed {seed}: {r}");
    }
}

#[test]
fn a_fifty_step_walk_ends_within_one_percent_of_its_length() {
    let mut motion = vec!["--seed", "1"];
    motion.extend(CALIBRATED);
    motion.extend(["walk", "--steps", "50"]);
    let (truth, data) = simulate(&motion);
    let labelled = run(DETECT, &["--preset", "foot"], Some(&data));
    let r = eval(&truth, &run(INTEGRATE, &["--zupt"], Some(&labelled)), &[]);
    eprintln!(
        "walk, 50 steps: final error {:.3} m, {:.2} % of {:.1} m",
        num(&r, "final_error"),
        num(&r, "final_error_pct"),
        num(&r, "path_length")
    );
    assert!(num(&r, "path_length") > 34.0);
    assert!(num(&r, "final_error_pct") < 1.0, "{r}");
}

#[test]
fn the_real_closed_walk_ends_near_its_start() {
    // x-io's Gait-Tracking recording: a foot-mounted loop of ~25 m that ends where it
    // started. Their Fusion + zero-velocity pipeline ends 82 mm away.
    let Some(path) = common::shared("gait-tracking/short_walk.csv") else {
        return;
    };
    let data = run(
        env!("CARGO_BIN_EXE_imu-capture"),
        &["-q", "--dedup", path.to_str().unwrap()],
        None,
    );
    let labelled = run(DETECT, &["--preset", "foot"], Some(&data));
    let displacement = |args: &[&str]| {
        let r = last_row(&run(INTEGRATE, args, Some(&labelled)));
        (r["px"].powi(2) + r["py"].powi(2) + r["pz"].powi(2)).sqrt()
    };
    let level = displacement(&["--zupt", "--smooth", "--level"]);
    let free = displacement(&["--zupt", "--smooth"]);
    eprintln!("short_walk: final displacement {level:.3} m with --level, {free:.3} m without");
    assert!(level < 0.082, "{level} m");
    assert!(free > level);
}

/// The mpu9250-calibrated sensor without its fixed errors: white noise, Gauss–Markov
/// and random-walk biases, quantisation — the errors the filter models.
fn modelled_sensor() -> TempPath {
    let params = temp("params.json");
    run(
        SIM,
        &[
            "--sensor",
            "mpu9250-calibrated",
            "--params",
            params.to_str().unwrap(),
            "static",
            "--duration",
            "0.1",
        ],
        None,
    );
    let mut p: Value = serde_json::from_str(&std::fs::read_to_string(&params).unwrap()).unwrap();
    for triad in ["accel", "gyro"] {
        p[triad]["S"] = serde_json::json!([[1, 0, 0], [0, 1, 0], [0, 0, 1]]);
        p[triad]["O"] = serde_json::json!([0, 0, 0]);
    }
    p.as_object_mut().unwrap().remove("simulation");
    std::fs::write(&params, p.to_string()).unwrap();
    params
}

/// The data with the truth's `still` column, so that the test is of the filter alone.
fn with_true_rests(data: &[u8], truth: &Path) -> Vec<u8> {
    let truth = std::fs::read_to_string(truth).unwrap();
    let mut lines = truth.lines();
    let col = lines
        .next()
        .unwrap()
        .split(',')
        .position(|h| h == "still")
        .unwrap();
    let mut out = String::new();
    let text = std::str::from_utf8(data).unwrap();
    for (k, (row, t)) in text
        .lines()
        .zip(std::iter::once("").chain(lines))
        .enumerate()
    {
        out.push_str(row);
        out.push(',');
        out.push_str(if k == 0 {
            "still"
        } else {
            t.split(',').nth(col).unwrap()
        });
        out.push('\n');
    }
    out.into_bytes()
}

#[test]
fn the_reported_standard_deviations_match_the_errors() {
    // NEES over 30 seeds of the square, at instants in motion (3, 6.5, 9.5, 12.5 s):
    // Σ e²/σ² over the three axes has expectation 3 when --sd is the error's σ. The
    // zero-velocity pseudo-measurement is exact here (the truth's rests), so its σ is
    // set small; the sensor's σ and bias model are the simulated ones.
    let sensor = modelled_sensor();
    let seeds = 30;
    let rows = [600usize, 1300, 1900, 2500];
    let mut nees = [[0.0f64; 4]; 2];
    for mode in [0, 1] {
        for seed in 1..=seeds {
            let seed = seed.to_string();
            let (truth, data) = simulate(&[
                "--seed",
                &seed,
                "--sensor",
                sensor.to_str().unwrap(),
                "square",
            ]);
            let mut args = vec![
                "--zupt",
                "--sd",
                "--zupt-sd",
                "0.001",
                "--sigma-a",
                "0.0416",
                "--sigma-g",
                "0.00247",
                "--accel-bias-sd",
                "0.001",
            ];
            if mode == 1 {
                args.push("--smooth");
            }
            let est = run(INTEGRATE, &args, Some(&with_true_rests(&data, &truth)));
            let est = String::from_utf8(est).unwrap();
            let truth = std::fs::read_to_string(&truth).unwrap();
            let parse = |text: &str| -> (Vec<String>, Vec<Vec<f64>>) {
                let mut l = text.lines();
                let h = l.next().unwrap().split(',').map(String::from).collect();
                (
                    h,
                    l.map(|r| r.split(',').map(|v| v.parse().unwrap()).collect())
                        .collect(),
                )
            };
            let (eh, e) = parse(&est);
            let (th, t) = parse(&truth);
            let at = |h: &[String], name: &str| h.iter().position(|x| x == name).unwrap();
            for (i, &row) in rows.iter().enumerate() {
                for axis in ["px", "py", "pz"] {
                    let err = e[row][at(&eh, axis)] - t[row][at(&th, axis)];
                    let sd = e[row][at(&eh, &format!("{axis}_sd"))];
                    nees[mode][i] += err * err / (sd * sd) / (3.0 * seeds as f64);
                }
            }
        }
    }
    eprintln!(
        "NEES/3 of position, filter {:?}, smoother {:?}",
        nees[0], nees[1]
    );
    for per_mode in nees {
        for v in per_mode {
            assert!((0.5..2.0).contains(&v), "{nees:?}");
        }
    }
}

#[test]
fn aiding_options_are_checked() {
    let out = std::process::Command::new(INTEGRATE)
        .args(["--smooth"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let out = std::process::Command::new(INTEGRATE)
        .args(["--zupt", "--2d"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
}

#[test]
fn the_readme_pipeline_runs_as_written_and_lands_near_the_truth() {
    // The README's first pipeline on the files `make -C examples demo` writes: the
    // thesis's Arduino log of the square, captured, calibrated, smoothed by the quadratic
    // block estimator, integrated with the built-in rest labelling.
    let truth = temp("square-truth.csv");
    let log = run(
        SIM,
        &[
            "square",
            "--sensor",
            "mpu9250",
            "--format",
            "arduino7",
            "--jitter",
            "0.5",
            "--truth",
            truth.to_str().unwrap(),
        ],
        None,
    );
    let multipos = run(
        SIM,
        &[
            "multipos",
            "--positions",
            "20",
            "--hold",
            "2",
            "--sensor",
            "mpu9250",
            "--seed",
            "2",
        ],
        None,
    );
    let calib = temp("calib.json");
    let fitted = run(
        env!("CARGO_BIN_EXE_imu-calib"),
        &["fit", "--gyro-model", "full"],
        Some(&multipos),
    );
    std::fs::write(&calib, fitted).unwrap();
    let captured = run(
        env!("CARGO_BIN_EXE_imu-capture"),
        &[
            "--format",
            "arduino7",
            "--accel-range",
            "2g",
            "--gyro-range",
            "250",
        ],
        Some(&log),
    );
    let calibrated = run(
        env!("CARGO_BIN_EXE_imu-calib"),
        &["apply", calib.to_str().unwrap()],
        Some(&captured),
    );
    let smoothed = run(
        env!("CARGO_BIN_EXE_imu-est"),
        &["--model", "quad", "-n", "5"],
        Some(&calibrated),
    );
    let traj = run(INTEGRATE, &["--zupt"], Some(&smoothed));
    let svg = run(
        env!("CARGO_BIN_EXE_imu-svg"),
        &["--plot", "xy"],
        Some(&traj),
    );
    assert!(svg.starts_with(b"<svg"));
    let r = eval(&truth, &traj, &[]);
    eprintln!(
        "README pipeline: RMSE {:.4} m, final {:.4} m",
        num(&r, "rmse"),
        num(&r, "final_error")
    );
    assert!(num(&r, "rmse") < 0.03, "{r}");
    assert!(num(&r, "final_error") < 0.05, "{r}");
}

#[test]
fn without_a_still_column_the_square_and_a_walk_both_get_their_rests() {
    // The same command on a rotation-free translation and on a foot-mounted walk.
    for seed in ["1", "2"] {
        let mut motion = vec!["--seed", seed];
        motion.extend(CALIBRATED);
        motion.push("square");
        let (truth, data) = simulate(&motion);
        let r = eval(
            &truth,
            &run(INTEGRATE, &["--zupt", "--smooth"], Some(&data)),
            &[],
        );
        assert!(num(&r, "rmse") < 0.02, "square seed {seed}: {r}");
    }
    let mut motion = vec!["--seed", "3"];
    motion.extend(CALIBRATED);
    motion.extend(["walk", "--steps", "40"]);
    let (truth, data) = simulate(&motion);
    let r = eval(
        &truth,
        &run(INTEGRATE, &["--zupt", "--smooth"], Some(&data)),
        &[],
    );
    assert!(num(&r, "final_error_pct") < 1.0, "walk: {r}");
}

#[test]
fn a_file_read_again_for_its_rows_gives_what_standard_input_gives() {
    // From a file imu-integrate reads the rows back from it when it writes them
    // instead of holding them; the bytes must be the ones held from a pipe. A comment
    // before the header, CRLF line ends and a blank line, past the first few thousand
    // rows (those are held either way).
    let mut motion = vec!["--seed", "4"];
    motion.extend(CALIBRATED);
    motion.extend(["walk", "--steps", "40"]);
    let (_truth, data) = simulate(&motion);
    let labelled = run(DETECT, &["--preset", "foot"], Some(&data));
    for table in [&data, &labelled] {
        let text = String::from_utf8(table.clone()).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert!(lines.len() > 6000, "{} lines", lines.len());
        let mut odd = String::from("# a recording\r\n");
        for (k, line) in lines.iter().enumerate() {
            odd.push_str(line);
            odd.push_str("\r\n");
            if k == 5000 {
                odd.push_str("\r\n");
            }
        }
        let file = temp("odd.csv");
        std::fs::write(&file, &odd).unwrap();
        for flags in [&["--zupt", "--smooth", "--sd"][..], &["--zupt"][..]] {
            let mut args = flags.to_vec();
            let piped = run(INTEGRATE, &args, Some(odd.as_bytes()));
            args.push(file.to_str().unwrap());
            let from_file = run(INTEGRATE, &args, None);
            assert!(piped == from_file, "{flags:?}: the outputs differ");
            // Each output row starts with its input row.
            let out = String::from_utf8(from_file).unwrap();
            let rows: Vec<&str> = out.lines().skip(1).collect();
            assert_eq!(rows.len(), lines.len() - 1, "{flags:?}");
            for (row, line) in rows.iter().zip(&lines[1..]).step_by(997) {
                assert!(row.starts_with(&format!("{line},")), "{row} from {line}");
            }
        }
    }
}
