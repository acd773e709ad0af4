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

/// A sensor file: imu-sim's ideal sensor with gyro bias `bias` (°/s) that random-walks
/// with density `drift` (°/s/√s) and a little white noise, written under `dir`.
fn biased_sensor(dir: &std::path::Path, bias: [f64; 3], drift: f64) -> std::path::PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    let params = dir.join("ideal.json");
    let p = params.to_str().unwrap();
    run(
        SIM,
        &[
            "--sensor",
            "ideal",
            "--params",
            p,
            "static",
            "--duration",
            "0.1",
        ],
        None,
    );
    let mut p: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&params).unwrap()).unwrap();
    p["gyro"]["O"] = serde_json::json!(bias.map(f64::to_radians));
    p["gyro"]["noise_density"] = serde_json::json!(1e-4);
    p["gyro"]["random_walk"] = serde_json::json!(drift.to_radians());
    p["accel"]["noise_density"] = serde_json::json!(2e-3);
    let sensor = dir.join("biased.json");
    std::fs::write(&sensor, serde_json::to_vec(&p).unwrap()).unwrap();
    sensor
}

/// The largest error of `imu-attitude --bias` (with `extra` arguments) on `data` against
/// the gyro bias `bias` (°/s), over every axis from 60 s on, °/s; the record must last
/// beyond that.
fn bias_error_from_60_s(data: &[u8], bias: [f64; 3], extra: &[&str], what: &str) -> f64 {
    let mut args = vec!["--bias", "--rates", "instant"];
    args.extend(extra);
    let out = run(ATTITUDE, &args, Some(data));
    let rows = columns(&out, &["t", "bgx", "bgy", "bgz"]);
    assert!(rows.last().unwrap()[0] > 65.0, "{what}: too short");
    rows.iter()
        .filter(|r| r[0] >= 60.0)
        .flat_map(|r| (0..3).map(move |k| (r[k + 1].to_degrees() - bias[k]).abs()))
        .fold(0.0, f64::max)
}

/// Asserts that `imu-attitude --bias` on `data` has every axis of the gyro bias within
/// 0.05 °/s of `bias` (°/s) from 60 s on, and that the record lasts beyond that.
fn bias_found_by_60_s(data: &[u8], bias: [f64; 3], what: &str) {
    let err = bias_error_from_60_s(data, bias, &[], what);
    assert!(err < 0.05, "{what}: bias off by {err:.3} °/s after 60 s");
}

#[test]
fn vqf_finds_a_constant_gyro_bias_from_the_rests() {
    // 0.5, −0.3 and 0.4 °/s, with white noise; the session's holds are rests.
    let dir = std::env::temp_dir().join(format!("imukit-att-bias-{}", std::process::id()));
    let bias = [0.5f64, -0.3, 0.4];
    let sensor = biased_sensor(&dir, bias, 0.0);
    let (data, _) = simulate(
        sensor.to_str().unwrap(),
        &["multipos", "--seed", "4"],
        "bias",
    );
    bias_found_by_60_s(&data, bias, "multipos");
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn vqf_finds_the_gyro_bias_while_walking() {
    // A foot-mounted walk has no rest long enough for VQF's detector after the first,
    // and its strides make a skewed bias disagreement: the paper's clip on it shifted
    // the estimate by 0.19 °/s here. At 1.5× speed the initial rest (1.26 s) is too
    // short for VQF's own rest estimate, and the vertical bias comes from the seed.
    let dir = std::env::temp_dir().join(format!("imukit-att-walk-{}", std::process::id()));
    let bias = [-1.2f64, 0.8, 1.5];
    let sensor = biased_sensor(&dir, bias, 0.0);
    for speed in ["1", "1.5"] {
        let (data, _) = simulate(
            sensor.to_str().unwrap(),
            &["walk", "--steps", "100", "--speed", speed],
            &format!("walk-{speed}"),
        );
        bias_found_by_60_s(&data, bias, &format!("walk at speed {speed}"));
    }
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn vqf_finds_the_gyro_bias_on_a_level_figure_eight() {
    // Ten laps of 8 s: the centripetal acceleration turns with the sensor and is slow
    // enough to leave a tilt in the 3 s low-pass. Measured through that low-pass, as
    // the paper does (`--tau-bias 3`), the tilt is rectified into a bias about y that
    // grows past 0.05 °/s; through the default 6 s one (the bias is seeded from the rest,
    // so known from the start) it stays near the seed's error.
    let dir = std::env::temp_dir().join(format!("imukit-att-f8-{}", std::process::id()));
    let bias = [-1.2f64, 0.8, 1.5];
    let sensor = biased_sensor(&dir, bias, 0.0);
    let (data, _) = simulate(sensor.to_str().unwrap(), &["figure8", "--laps", "10"], "f8");
    bias_found_by_60_s(&data, bias, "figure-eight");
    let paper = bias_error_from_60_s(&data, bias, &["--tau-bias", "3"], "figure-eight");
    assert!(paper > 0.07, "the paper's measurement: {paper:.3} °/s");
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn a_slow_start_out_of_rest_is_not_taken_for_the_rest() {
    // At half speed the figure-eight's yaw rate ramps up so slowly that some of its
    // first windows are as quiet as the rest, at a rate nearer zero than the bias
    // (1.5 °/s about z). The rest is still the first 4 s, and the bias seeded from it
    // is the truth; with the ramp's windows taken for the bias, the rest found was
    // 0.5 s inside the ramp and the seed 0.4 °/s off on z.
    let dir = std::env::temp_dir().join(format!("imukit-att-slow-{}", std::process::id()));
    let bias = [-1.2f64, 0.8, 1.5];
    let sensor = biased_sensor(&dir, bias, 0.0);
    let (data, _) = simulate(
        sensor.to_str().unwrap(),
        &["figure8", "--speed", "0.5", "--laps", "1"],
        "slow",
    );
    let out = crate::common::output(ATTITUDE, &["--bias"], &data);
    assert!(out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("initial rest 0.000–4."), "{err}");
    let rows = columns(&out.stdout, &["t", "bgx", "bgy", "bgz"]);
    let first_motion = rows.iter().find(|r| r[0] >= 4.0).unwrap();
    for k in 0..3 {
        let off = (first_motion[k + 1].to_degrees() - bias[k]).abs();
        assert!(off < 0.02, "axis {k}: seed off by {off:.3} °/s; {err}");
    }
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn a_gap_in_the_time_stamps_is_counted_once() {
    // 100 rows (0.5 s at 200 Hz) cut out of a still record: the filter joins the two
    // sides, and says so once at the end, with the gap's length and where it ends.
    let data = run(SIM, &["static", "--duration", "3"], None);
    let text = String::from_utf8(data).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let cut: String = lines
        .iter()
        .enumerate()
        .filter(|(k, _)| !(300..400).contains(k))
        .map(|(_, l)| format!("{l}\n"))
        .collect();
    for tool in [ATTITUDE, env!("CARGO_BIN_EXE_imu-integrate")] {
        let out = crate::common::output(tool, &[], cut.as_bytes());
        assert!(out.status.success());
        let err = String::from_utf8_lossy(&out.stderr);
        let gaps: Vec<&str> = err.lines().filter(|l| l.contains("gap")).collect();
        assert_eq!(gaps.len(), 1, "{err}");
        assert!(gaps[0].contains("1 gap in t"), "{err}");
        assert!(
            gaps[0].contains("the longest 0.505 s ending at t = 1.995 s"),
            "{err}"
        );
    }
    let whole = crate::common::output(ATTITUDE, &[], text.as_bytes());
    assert!(!String::from_utf8_lossy(&whole.stderr).contains("gap"));
}

#[test]
fn a_record_with_no_initial_rest_says_what_is_unknown() {
    // Moving from the first sample: neither the attitude nor the gyro bias can come
    // from a rest, and the one line says which filter learns the bias.
    let data = run(SIM, &["figure8", "--rest", "0", "--laps", "1"], None);
    for (filter, learns) in [
        ("vqf", "VQF learns it in motion"),
        ("madgwick", "Madgwick does not estimate it"),
    ] {
        let out = crate::common::output(ATTITUDE, &["--filter", filter], &data);
        assert!(out.status.success());
        let err = String::from_utf8_lossy(&out.stderr);
        let lines: Vec<&str> = err
            .lines()
            .filter(|l| l.contains("no initial rest"))
            .collect();
        assert_eq!(lines.len(), 1, "{err}");
        assert!(lines[0].contains("gyro bias starts at 0"), "{err}");
        assert!(lines[0].contains(learns), "{err}");
    }
}

/// imu-sim's record and truth of a 90 s hand-held tumble (±50° roll, ±40° pitch, ±120°
/// yaw, a few cm of sway) after `rest` s held still, by `sensor`; the waypoints go in
/// `dir`.
fn tumble(
    dir: &std::path::Path,
    sensor: &std::path::Path,
    rest: f64,
) -> (Vec<u8>, Vec<UnitQuaternion<f64>>) {
    let mut waypoints = String::from("t,px,py,pz,roll,pitch,yaw\n");
    for k in 0..=180 {
        let t = k as f64 * 0.5;
        let a = if t < rest { 0.0 } else { 1.0 };
        waypoints += &format!(
            "{t},{},{},0,{},{},{}\n",
            0.05 * a * (0.7 * t).sin(),
            0.05 * a * (0.9 * t + 1.0).sin(),
            a * 50.0 * (0.31 * t).sin(),
            a * 40.0 * (0.23 * t + 0.5).sin(),
            a * 120.0 * (0.11 * t + 0.2).sin(),
        );
    }
    let path = dir.join("tumble.csv");
    std::fs::write(&path, waypoints).unwrap();
    let tag = format!("tumble-{rest}");
    simulate(
        sensor.to_str().unwrap(),
        &["waypoints", path.to_str().unwrap()],
        &tag,
    )
}

#[test]
fn a_bias_unknown_at_the_start_is_learnt_at_the_papers_pace() {
    // Tumbling from the first sample: no rest, so the bias starts unknown. While it is
    // (σ above 0.15 °/s) the motion measurement is the paper's, which sees a bias more
    // strongly than the longer low-pass; through the longer one alone the error after
    // 60 s was twice the paper's (0.17 against 0.08 °/s from 0.5 °/s).
    let dir = std::env::temp_dir().join(format!("imukit-att-unknown-{}", std::process::id()));
    let bias = [0.5f64, -0.3, 0.4];
    let sensor = biased_sensor(&dir, bias, 0.0);
    let (data, _) = tumble(&dir, &sensor, 0.0);
    let ours = bias_error_from_60_s(&data, bias, &[], "tumble");
    let paper = bias_error_from_60_s(&data, bias, &["--tau-bias", "3"], "tumble");
    assert!(
        ours <= 1.1 * paper && ours < 0.1,
        "{ours:.3} °/s against the paper's {paper:.3} °/s"
    );
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn vqf_uncertainty_covers_its_errors() {
    // A hand-held tumble (±50° roll, ±40° pitch, ±120° yaw, a few cm of sway) after a
    // 3 s rest, by a biased sensor: the inclination error stays within 3 tilt_sd and
    // the heading error from the start within 3 heading_sd, on 95 % of the samples,
    // and neither σ is idle (more than 10× the RMS error).
    let dir = std::env::temp_dir().join(format!("imukit-att-sd-{}", std::process::id()));
    // The bias drifts as VQF's model has it, (0.1 °/s)² of variance in its 100 s
    // forgetting time: a constant bias, seeded from the initial rest, would leave the
    // heading error far inside a σ that assumes the drift.
    let sensor = biased_sensor(&dir, [0.5, -0.3, 0.4], 0.01);
    let (data, truth) = tumble(&dir, &sensor, 3.0);
    let (roll, pitch, yaw) = truth[0].euler_angles();
    let init = format!(
        "{},{},{}",
        roll.to_degrees(),
        pitch.to_degrees(),
        yaw.to_degrees()
    );
    let out = run(
        ATTITUDE,
        &["--sd", "--rates", "instant", "--init-rpy", &init],
        Some(&data),
    );
    let rows = columns(
        &out,
        &["t", "qw", "qx", "qy", "qz", "tilt_sd", "heading_sd"],
    );
    let est = quaternions(&rows, 1);
    let e = errors(&est, &truth, false);
    let scored: Vec<usize> = (0..rows.len()).filter(|&i| rows[i][0] >= 5.0).collect();
    for (name, err, sd) in [("inclination", 0usize, 5usize), ("heading", 1, 6)] {
        let pick = |k: usize| -> (f64, f64) {
            let i = scored[k];
            (if err == 0 { e[i].0 } else { e[i].1 }, rows[i][sd])
        };
        let covered = (0..scored.len())
            .filter(|&k| {
                let (x, s) = pick(k);
                x <= 3.0 * s
            })
            .count() as f64
            / scored.len() as f64;
        let rms = |f: &dyn Fn(usize) -> f64| {
            ((0..scored.len()).map(|k| f(k).powi(2)).sum::<f64>() / scored.len() as f64).sqrt()
        };
        let (rms_err, rms_sd) = (rms(&|k| pick(k).0), rms(&|k| pick(k).1));
        assert!(
            covered >= 0.95 && rms_sd <= 10.0 * rms_err,
            "{name}: {:.1} % within 3σ, RMS error {rms_err:.3}°, RMS σ {rms_sd:.3}°",
            100.0 * covered
        );
    }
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

#[test]
fn imu_integrate_takes_its_attitude_from_columns() {
    // An ideal figure-eight with the true attitude pasted in as qw..qz: the strapdown
    // then only integrates acceleration, exactly to the quadrature's error; its own
    // attitude starts at yaw 0 and misses the truth's 45° heading.
    let integrate = env!("CARGO_BIN_EXE_imu-integrate");
    let truth_path =
        std::env::temp_dir().join(format!("imukit-att-cols-{}.csv", std::process::id()));
    let data = run(
        SIM,
        &[
            "--sensor",
            "ideal",
            "--truth",
            truth_path.to_str().unwrap(),
            "figure8",
        ],
        None,
    );
    let truth_text = std::fs::read(&truth_path).unwrap();
    std::fs::remove_file(&truth_path).ok();
    let truth = columns(&truth_text, &["px", "py", "pz", "qw", "qx", "qy", "qz"]);
    let mut input = String::new();
    for (k, line) in String::from_utf8(data).unwrap().lines().enumerate() {
        input += line;
        match k {
            0 => input += ",qw,qx,qy,qz\n",
            _ => {
                let q = &truth[k - 1][3..];
                input += &format!(",{},{},{},{}\n", q[0], q[1], q[2], q[3]);
            }
        }
    }
    let worst = |args: &[&str]| {
        let out = run(integrate, args, Some(input.as_bytes()));
        let est = columns(&out, &["px", "py", "pz"]);
        assert_eq!(est.len(), truth.len());
        est.iter()
            .zip(&truth)
            .map(|(e, t)| (0..3).map(|k| (e[k] - t[k]).powi(2)).sum::<f64>().sqrt())
            .fold(0.0, f64::max)
    };
    let given = worst(&["--attitude", "columns"]);
    let own = worst(&[]);
    assert!(given < 1e-6, "with the true attitude: {given:.3e} m");
    assert!(
        own > 0.1,
        "its own attitude should miss the heading: {own:.3e} m"
    );
}

/// `--offline` holds every row until the whole recording is read. Rows kept as their
/// text and rows with a quoted field (kept as fields) must come out as the streaming
/// run writes them: each input row, then the attitude.
#[test]
fn offline_writes_every_input_row_as_it_came() {
    let data = run(SIM, &["figure8", "--laps", "2", "--seed", "3"], None);
    let text = String::from_utf8(data).unwrap();
    let mut lines = text.lines();
    let mut input = format!("{},note\n", lines.next().unwrap());
    for (k, line) in lines.enumerate() {
        // Every seventh row's note needs quotes.
        let note = if k % 7 == 0 {
            format!("\"n{k},x\"")
        } else {
            format!("n{k}")
        };
        input.push_str(&format!("{line},{note}\n"));
    }
    let input_rows: Vec<&str> = input.lines().skip(1).collect();
    for args in [&["--offline"][..], &[]] {
        let out = String::from_utf8(run(ATTITUDE, args, Some(input.as_bytes()))).unwrap();
        let rows: Vec<&str> = out.lines().skip(1).collect();
        assert_eq!(rows.len(), input_rows.len(), "{args:?}");
        for (k, (row, want)) in rows.iter().zip(&input_rows).enumerate() {
            // The attitude is the last four fields; none holds a comma.
            let kept = row.rsplitn(5, ',').nth(4).unwrap();
            assert_eq!(kept, *want, "{args:?}: row {k}");
        }
    }
}
