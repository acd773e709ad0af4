//! `imu-calib`: recovered parameters against the ones `imu-sim` used, reported
//! uncertainties against the Monte Carlo spread, both solvers, refusals, and IMU-TK's
//! real recording.

use crate::common;
use common::shared;

use std::process::Command;

use clap::Parser;
use imukit::calib::accel::{AccelModel, Positions};
use imukit::calib::fit::{self, FitOptions};
use imukit::calib::gyro::GyroModel;
use imukit::calib::{accel, lm};
use imukit::cli::sim::{Args as SimArgs, build_motion};
use imukit::sensor::{AccelRange, GyroRange};
use imukit::sim::Simulator;
use imukit::sim::sensor::{Preset, SensorParams};

const G: f64 = 9.80665;

/// The mpu9250 preset without the drifting biases: a bias that stays put during the
/// experiment is indistinguishable from O (it is the offset at that time), so O's
/// reported σ, which comes from the scatter of the positions, cannot cover it.
fn thesis_sensor() -> SensorParams {
    let mut p = SensorParams::preset(Preset::Mpu9250, AccelRange::G2, GyroRange::Dps250, G);
    for t in [&mut p.accel, &mut p.gyro] {
        t.bias_instability = 0.0;
        t.random_walk = 0.0;
    }
    p
}

struct Run {
    t: Vec<f64>,
    cols: Vec<Vec<f64>>,
}

fn multipos(params: SensorParams, seed: u64) -> Run {
    let args = SimArgs::parse_from([
        "imu-sim",
        "multipos",
        "--positions",
        "20",
        "--hold",
        "2",
        "--seed",
        &seed.to_string(),
    ]);
    let motion = build_motion(args.motion.motion(), seed).unwrap();
    let mut run = Run {
        t: Vec::new(),
        cols: vec![Vec::new(); 6],
    };
    for s in Simulator::new(motion, params, 200.0, seed) {
        run.t.push(s.t);
        for (c, v) in run.cols.iter_mut().zip(s.reading.si) {
            c.push(v);
        }
    }
    run
}

/// The defaults, as a user who sets nothing gets them.
fn options(gyro_model: GyroModel) -> FitOptions {
    FitOptions {
        gyro_model,
        g: G,
        ..FitOptions::default()
    }
}

fn fit_run(run: &Run, gyro_model: GyroModel) -> fit::Fitted {
    let c = |i: usize| run.cols[i].as_slice();
    fit::fit(
        &run.t,
        [c(0), c(1), c(2)],
        Some([c(3), c(4), c(5)]),
        &options(gyro_model),
    )
    .unwrap()
}

#[test]
fn frosio_recovers_the_thesis_parameters_with_honest_uncertainties() {
    let truth = thesis_sensor();
    let seeds = 100;
    // Per parameter (Sxx Syy Szz Sxy Sxz Syz Ox Oy Oz): errors and reported σ.
    let mut errors = vec![Vec::new(); 9];
    let mut sigmas = vec![Vec::new(); 9];
    let mut outside = 0;
    let mut ratios2 = Vec::new();
    for seed in 1..=seeds {
        let f = fit_run(&multipos(truth.clone(), seed), GyroModel::Offset);
        assert_eq!(f.intervals.len(), 20, "seed {seed}: positions");
        let a = &f.file.accel;
        let s_sd = a.stats.s_sd.unwrap();
        let o_sd = a.stats.o_sd.unwrap();
        let pick = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)];
        for (k, (i, j)) in pick.iter().enumerate() {
            errors[k].push(a.s[*i][*j] - truth.accel.s[*i][*j]);
            sigmas[k].push(s_sd[*i][*j].0);
        }
        for i in 0..3 {
            errors[6 + i].push(a.o[i] - truth.accel.o[i]);
            sigmas[6 + i].push(o_sd[i].0);
        }
        for k in 0..9 {
            if errors[k].last().unwrap().abs() > 3.0 * sigmas[k].last().unwrap() {
                outside += 1;
            }
        }
        // The fit reaches the noise floor of the averaged positions: white noise of σ per
        // sample averages to σ/√n over an interval of n samples, and 9 of the 20 degrees
        // of freedom go into the fit. σ is the per-sample noise after calibration (the
        // sensor's white noise carried through its scale matrix S, a few % above N·√rate).
        let sigma = a.stats.sample_residual_rms_after.unwrap();
        let floor = (f
            .intervals
            .iter()
            .map(|i| sigma * sigma / (i.end - i.start) as f64)
            .sum::<f64>()
            / f.intervals.len() as f64
            * 11.0
            / 20.0)
            .sqrt();
        // (after / floor)² follows χ²₁₁/11 (mean 1, sd 0.43): each seed within its
        // 0.01 %–99.99 % quantiles, and the mean over the seeds within 4 sd of 1.
        let after = a.stats.residual_rms_after.unwrap();
        let ratio2 = (after / floor).powi(2);
        assert!(
            (0.1..3.4).contains(&ratio2),
            "seed {seed}: residual {after} vs floor {floor}"
        );
        ratios2.push(ratio2);
    }
    let mean2 = ratios2.iter().sum::<f64>() / ratios2.len() as f64;
    let sd = (2.0f64 / 11.0 / ratios2.len() as f64).sqrt();
    assert!(
        (mean2 - 1.0).abs() < 4.0 * sd,
        "mean (residual / floor)² {mean2}, expected 1 ± {sd}"
    );
    // Within 3σ element-wise. σ comes from the residuals with 20 − 9 = 11 degrees of
    // freedom, so the standardised errors follow Student's t₁₁: P(|t| > 3) = 1.2 %, about
    // 11 of the 900 checks (sd 3.3) fall outside by chance.
    assert!(
        outside <= 24,
        "{outside} of 900 estimates outside 3 reported σ"
    );
    for k in 0..9 {
        let n = errors[k].len() as f64;
        let mean = errors[k].iter().sum::<f64>() / n;
        let spread = (errors[k].iter().map(|e| (e - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
        let reported = sigmas[k].iter().sum::<f64>() / n;
        // The spread of 100 estimates is known to ±7 % (1/√(2·99)): 0.3 is over 4 of those.
        assert!(
            (spread / reported - 1.0).abs() < 0.3,
            "param {k}: spread {spread:.3e} vs reported {reported:.3e}"
        );
        assert!(
            mean.abs() < 3.0 * spread / n.sqrt() + 1e-12,
            "param {k} biased: {mean:.3e}"
        );
    }
}

#[test]
fn gravity_matching_recovers_gyro_scale_and_misalignment() {
    let mut p = thesis_sensor();
    p.gyro.s = [
        [1.02, 0.012, -0.006],
        [0.009, 0.985, 0.008],
        [-0.004, 0.011, 1.01],
    ];
    let f = fit_run(&multipos(p.clone(), 7), GyroModel::Full);
    let g = &f.file.gyro;
    for i in 0..3 {
        for j in 0..3 {
            let e = (g.s[i][j] - p.gyro.s[i][j]).abs();
            assert!(
                e < 0.005,
                "S_g[{i}][{j}] = {} vs {}",
                g.s[i][j],
                p.gyro.s[i][j]
            );
        }
    }
    let rms = g.stats.gravity_direction_rms_deg.unwrap();
    assert!(rms < 0.2, "gravity direction RMS {rms}°");
}

#[test]
fn nelder_mead_and_levenberg_marquardt_reach_the_same_optimum() {
    let run = multipos(thesis_sensor(), 3);
    let f = fit_run(&run, GyroModel::Offset);
    let v: Vec<[f64; 3]> = f.intervals.iter().map(|i| i.accel).collect();
    let problem = Positions {
        v: &v,
        g: G,
        model: AccelModel::Frosio,
        weights: None,
    };
    let p0 = accel::initial(&v, G, AccelModel::Frosio, false);
    let lm = lm::solve(&problem, &p0, 500);
    let nm = accel::fit_nelder_mead(&problem, &p0).unwrap();
    for (a, b) in lm.p.iter().zip(&nm) {
        let scale = a.abs().max(1e-2);
        assert!((a - b).abs() / scale < 1e-6, "LM {a} vs NM {b}");
    }
    assert!(lm.iterations < 20, "LM took {} iterations", lm.iterations);
}

pub fn calib_bin(args: &[&str], stdin: Option<&[u8]>) -> std::process::Output {
    use std::io::Write;
    let mut child = Command::new(env!("CARGO_BIN_EXE_imu-calib"))
        .args(args)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut input = child.stdin.take().unwrap();
    input.write_all(stdin.unwrap_or_default()).unwrap();
    drop(input);
    child.wait_with_output().unwrap()
}

#[test]
fn too_few_and_ill_conditioned_positions_are_refused() {
    let sim = Command::new(env!("CARGO_BIN_EXE_imu-sim"))
        .args(["static", "--duration", "20"])
        .output()
        .unwrap();
    let out = calib_bin(&["fit"], Some(&sim.stdout));
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("1 distinct orientation found, at least 9 are needed"),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1, "{err}");

    // Ten positions that all keep z up (tilts of a few degrees) leave S badly determined.
    let dir = std::env::temp_dir().join(format!("imukit-calib-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("positions.csv");
    let mut text = String::from("ax,ay,az\n");
    for k in 0..10 {
        let a = (k as f64 * 0.63).sin() * 0.05;
        let b = (k as f64 * 1.7).cos() * 0.05;
        text.push_str(&format!(
            "{},{},{}\n",
            G * a,
            G * b,
            G * (1.0 - a * a - b * b).sqrt()
        ));
    }
    std::fs::write(&path, text).unwrap();
    let out = calib_bin(&["fit", "--positions", path.to_str().unwrap()], None);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("do not excite all axes"), "{err}");
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn imu_tk_recording_gives_the_published_figures() {
    let (Some(acc), Some(gyro)) = (
        shared("imu_tk/xsens_acc.mat"),
        shared("imu_tk/xsens_gyro.mat"),
    ) else {
        return;
    };
    let cap = Command::new(env!("CARGO_BIN_EXE_imu-capture"))
        .args(["-q", "--columns", "t,ax,ay,az"])
        .arg(&acc)
        .arg("--join")
        .arg(&gyro)
        .args(["--join-columns", "t,gx,gy,gz", "--raw"])
        .output()
        .unwrap();
    assert!(cap.status.success());
    // The authors' local gravity.
    let out = calib_bin(
        &["fit", "--g", "9.81744", "--gyro-model", "full"],
        Some(&cap.stdout),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let c: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    // imu_tk's 38 hand-placed holds (an independent re-implementation finds 38 at
    // ≥ 100 samples); several return to an earlier orientation, so fewer are distinct.
    let intervals = c["intervals"].as_array().unwrap().len();
    assert!(
        (35..=40).contains(&intervals),
        "{intervals} static intervals"
    );
    let distinct = c["positions"].as_u64().unwrap() as usize;
    assert_eq!(c["orientations"].as_array().unwrap().len(), distinct);
    assert!(
        (9..intervals).contains(&distinct),
        "{distinct} distinct orientations of {intervals} intervals"
    );
    for i in 0..3 {
        let acc_counts = 1.0 / c["accel"]["S"][i][i].as_f64().unwrap();
        assert!(
            (405.0..425.0).contains(&acc_counts),
            "accel axis {i}: {acc_counts} counts per m/s²"
        );
        let gyro_counts = 1.0 / c["gyro"]["S"][i][i].as_f64().unwrap();
        assert!(
            (4600.0..4950.0).contains(&gyro_counts),
            "gyro axis {i}: {gyro_counts} counts per rad/s"
        );
    }
    let floor = c["accel"]["sample_residual_rms_after"].as_f64().unwrap();
    assert!(
        (0.006..0.010).contains(&floor),
        "per-sample |a| − g RMS {floor}"
    );
    let dir = c["gyro"]["gravity_direction_rms_deg"].as_f64().unwrap();
    assert!((0.3..0.7).contains(&dir), "gravity direction RMS {dir}°");
}

#[test]
fn apply_then_check_reaches_the_noise_floor() {
    let dir = std::env::temp_dir().join(format!("imukit-apply-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let calib = dir.join("calib.json");
    let sim = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_imu-sim"))
            .args(args)
            .output()
            .unwrap()
            .stdout
    };
    let mp = sim(&["multipos", "--sensor", "mpu9250", "--seed", "9"]);
    let out = calib_bin(&["fit", "-o", calib.to_str().unwrap()], Some(&mp));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let still = sim(&[
        "static",
        "--sensor",
        "mpu9250",
        "--rpy",
        "30,-40,0",
        "--duration",
        "10",
        "--seed",
        "10",
    ]);
    let out = calib_bin(&["check", calib.to_str().unwrap()], Some(&still));
    let c: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let before = c["norm_error_before"]["mean"].as_f64().unwrap().abs();
    let after = c["norm_error_after"]["mean"].as_f64().unwrap().abs();
    assert!(before > 0.3, "uncalibrated |a| − g {before}");
    assert!(after < 0.01, "calibrated |a| − g {after}");
    // apply corrects the columns and keeps the others.
    let out = calib_bin(
        &["apply", calib.to_str().unwrap()],
        Some(b"t,ax,ay,az,gx,gy,gz,note\n0,0.1,0.2,9,0,0,0,x\n"),
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.starts_with("t,ax,ay,az,gx,gy,gz,note\n0,"), "{text}");
    assert!(text.trim_end().ends_with(",x"));
    std::fs::remove_dir_all(dir).ok();
}

/// Short holds after a short initial rest, as people record them by hand: the floors
/// come from the whole record, so nothing needs setting.
#[test]
fn short_holds_after_a_short_rest_calibrate_with_default_flags() {
    let dir = std::env::temp_dir().join(format!("imukit-short-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let params = dir.join("params.json");
    for (hold, seed) in [("2", "11"), ("2.5", "12"), ("3", "13")] {
        let sim = Command::new(env!("CARGO_BIN_EXE_imu-sim"))
            .args(["--sensor", "mpu9250", "--seed", seed, "--params"])
            .arg(&params)
            .args(["multipos", "--hold", hold, "--rest", "3"])
            .output()
            .unwrap();
        assert!(sim.status.success());
        let out = calib_bin(&["fit"], Some(&sim.stdout));
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "hold {hold} s: {err}");
        let c: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let p: serde_json::Value =
            serde_json::from_slice(&std::fs::read(&params).unwrap()).unwrap();
        // A forced rest longer than the real one (3 s) is checked and said to move.
        let forced = calib_bin(&["fit", "--init-static", "6"], Some(&sim.stdout));
        let forced_err = String::from_utf8_lossy(&forced.stderr);
        assert!(
            forced.status.success()
                && forced_err.contains("--init-static: the rest is not still from 3."),
            "{forced_err}"
        );
        assert!(!err.contains("warning"), "hold {hold} s: {err}");
        assert_eq!(c["protocol"], "multipos", "hold {hold} s");
        assert_eq!(c["positions"], 20, "hold {hold} s: {err}");
        assert_eq!(
            c["intervals"].as_array().unwrap().len(),
            20,
            "hold {hold} s"
        );
        for i in 0..3 {
            let e = c["accel"]["O"][i].as_f64().unwrap() - p["accel"]["O"][i].as_f64().unwrap();
            let sd = c["accel"]["O_sd"][i].as_f64().unwrap();
            assert!(
                e.abs() < 5.0 * sd,
                "hold {hold} s: accel O[{i}] off by {e} (σ {sd})"
            );
            let e = c["gyro"]["O"][i].as_f64().unwrap() - p["gyro"]["O"][i].as_f64().unwrap();
            // The preset's bias wanders (Gauss–Markov σ 0.003 °/s); the rests average it.
            assert!(
                e.abs().to_degrees() < 0.02,
                "hold {hold} s: gyro O[{i}] off by {} °/s",
                e.to_degrees()
            );
        }
    }
    std::fs::remove_dir_all(dir).ok();
}
