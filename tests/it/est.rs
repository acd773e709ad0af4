//! `imu-est`: the block estimators are unbiased and reach the CRLB they print, the
//! sliding fit is a least-squares fit of each window, the point estimator inverts the
//! calibration, and the history-respecting estimators beat the block ones.

use crate::common;

use std::process::Command;

use rand::SeedableRng;
use rand_distr::{Distribution, Normal};

fn est(args: &[&str], input: &[u8]) -> Vec<u8> {
    // --crlb reads only the first block's times and may close its input early: the
    // helper ignores the writer's broken pipe.
    common::run(env!("CARGO_BIN_EXE_imu-est"), args, Some(input))
}

fn parse(csv: &[u8]) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = String::from_utf8(csv.to_vec()).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|f| f.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

/// Times with the jitter of the thesis's logger (about 5 ms, spread ±1 ms).
fn jittered_times(n: usize, seed: u64) -> Vec<f64> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let d = Normal::new(0.005, 0.0007).unwrap();
    let mut t = vec![0.0];
    for _ in 1..n {
        let dt: f64 = d.sample(&mut rng);
        t.push(t.last().unwrap() + dt.clamp(0.002, 0.009));
    }
    t
}

#[test]
fn block_models_are_unbiased_and_reach_the_crlb() {
    // x(t) = 0.3 + 2t − 40t² + white noise σ; 1000 trials (one per block of a long
    // table), each block model fitted over n = 5 jittered samples.
    let sigma = 0.05;
    let n = 5;
    let trials = 1000;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(42);
    let noise = Normal::new(0.0, sigma).unwrap();
    // Every block has the same relative times, so one CRLB applies to all trials.
    let block_t = jittered_times(n, 7);
    let truth = |t: f64| 0.3 + 2.0 * t - 40.0 * t * t;
    let mut csv = String::from("t,ax\n");
    let mut clean = Vec::new();
    for k in 0..trials {
        for &bt in &block_t {
            // Blocks are 1 s apart; the signal restarts in each block's own time.
            let t = k as f64 + bt;
            csv.push_str(&format!("{t},{}\n", truth(bt) + noise.sample(&mut rng)));
            clean.push(truth(bt));
        }
    }
    for (model, degree) in [("const", 0usize), ("line", 1), ("quad", 2)] {
        // A constant or a line cannot follow the quadratic: compare those with their
        // own least-squares projection of the truth; the quadratic with the truth.
        let out = est(
            &[
                "--model",
                model,
                "-n",
                "5",
                "--columns",
                "ax",
                "--sd",
                "--sigma-a",
                &sigma.to_string(),
            ],
            csv.as_bytes(),
        );
        let (header, rows) = parse(&out);
        assert_eq!(header, ["t", "ax", "ax_sd"]);
        let crlb: serde_json::Value = serde_json::from_slice(&est(
            &[
                "--model",
                model,
                "-n",
                "5",
                "--columns",
                "ax",
                "--sigma-a",
                &sigma.to_string(),
                "--crlb",
            ],
            csv.as_bytes(),
        ))
        .unwrap();
        let projected = |k: usize| -> Vec<f64> {
            let d = imukit::est::poly::Design::new(&block_t, degree);
            let c = d.fit(clean[k * n..(k + 1) * n].iter().copied());
            block_t.iter().map(|&t| d.eval(&c, t)).collect()
        };
        for pos in 0..n {
            let errors: Vec<f64> = (0..trials)
                .map(|k| rows[k * n + pos][1] - projected(k)[pos])
                .collect();
            let mean = errors.iter().sum::<f64>() / trials as f64;
            let var = errors.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / (trials - 1) as f64;
            let bound = crlb["columns"]["ax"]["value_variance"][pos]
                .as_f64()
                .unwrap();
            assert!(
                (rows[pos][2].powi(2) / bound - 1.0).abs() < 1e-9,
                "--sd disagrees with --crlb"
            );
            let se = (var / trials as f64).sqrt();
            assert!(
                mean.abs() < 3.0 * se,
                "{model} position {pos}: bias {mean:.2e} (se {se:.2e})"
            );
            // The sample variance of 1000 normal errors has a relative sd of 4.5 %.
            assert!(
                (var / bound - 1.0).abs() < 0.1,
                "{model} position {pos}: variance {var:.3e} vs CRLB {bound:.3e}"
            );
        }
    }
    // The quadratic is unbiased for the quadratic truth itself.
    let (_, rows) = parse(&est(
        &["--model", "quad", "-n", "5", "--columns", "ax"],
        csv.as_bytes(),
    ));
    let mean = rows.iter().zip(&clean).map(|(r, c)| r[1] - c).sum::<f64>() / rows.len() as f64;
    assert!(
        mean.abs() < 3.0 * sigma / (rows.len() as f64).sqrt() * 2.0,
        "quad bias {mean}"
    );
}

#[test]
fn crlb_json_matches_the_formula() {
    let csv = "t,ax\n0,1\n0.005,1\n0.01,1\n0.015,1\n0.02,1\n";
    let out = est(
        &["--model", "const", "-n", "5", "--sigma-a", "0.04", "--crlb"],
        csv.as_bytes(),
    );
    let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
    let var = v["columns"]["ax"]["value_variance"][2].as_f64().unwrap();
    // The mean of n samples: σ²/n (thesis eq. 3.2).
    assert!((var - 0.04f64.powi(2) / 5.0).abs() < 1e-15, "{var}");
    assert!((v["columns"]["ax"]["variance_reduction"].as_f64().unwrap() - 0.2).abs() < 1e-12);
}

#[test]
fn savitzky_golay_is_a_least_squares_fit_of_each_window_and_const_1_is_the_identity() {
    let t = jittered_times(60, 3);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    let noise = Normal::new(0.0, 0.1).unwrap();
    let x: Vec<f64> = t
        .iter()
        .map(|t| (8.0 * t).sin() + noise.sample(&mut rng))
        .collect();
    let mut csv = String::from("t,gx,note\n");
    for (ti, xi) in t.iter().zip(&x) {
        csv.push_str(&format!("{ti},{xi},7\n"));
    }
    let (_, rows) = parse(&est(
        &["--model", "sg", "-n", "7", "--degree", "2"],
        csv.as_bytes(),
    ));
    assert_eq!(rows.len(), 60);
    for i in 0..60usize {
        let start = i.saturating_sub(3).min(60 - 7);
        let window: Vec<f64> = t[start..start + 7].to_vec();
        // Direct least squares by the normal equations in unscaled, shifted time.
        let a = nalgebra::DMatrix::from_fn(7, 3, |r, c| (window[r] - window[0]).powi(c as i32));
        let y = nalgebra::DVector::from_column_slice(&x[start..start + 7]);
        let coef = (a.transpose() * &a).try_inverse().unwrap() * a.transpose() * y;
        let dt = t[i] - window[0];
        let direct = coef[0] + coef[1] * dt + coef[2] * dt * dt;
        assert!(
            (rows[i][1] - direct).abs() < 1e-9,
            "row {i}: {} vs {direct}",
            rows[i][1]
        );
        assert_eq!(rows[i][2], 7.0);
    }
    let out = est(&["--model", "const", "-n", "1"], csv.as_bytes());
    let (_, same) = parse(&out);
    for (r, xi) in same.iter().zip(&x) {
        assert_eq!(r[1], *xi);
    }
}

#[test]
fn point_with_a_calibration_inverts_the_forward_model() {
    let dir = std::env::temp_dir().join(format!("imukit-est-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let calib = dir.join("calib.json");
    std::fs::write(
        &calib,
        r#"{"format": "imukit.calib.v1", "g": 9.80665, "input": "si",
            "accel": {"model": "frosio", "S": [[1.0928, 0.0158, 0.0108], [0.0158, 1.04, 0.0185], [0.0108, 0.0185, 1.0893]], "O": [-0.0951, 0.002, 0.0157]},
            "gyro": {"model": "offset", "S": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "O": [0.0067, -0.0223, -0.0208]}}"#,
    )
    .unwrap();
    // The forward model of imu-sim's sensor: V = S⁻¹A + O; the point estimate must return A.
    let s = nalgebra::Matrix3::new(
        1.0928, 0.0158, 0.0108, 0.0158, 1.04, 0.0185, 0.0108, 0.0185, 1.0893,
    );
    let o = nalgebra::Vector3::new(-0.0951, 0.002, 0.0157);
    let truth = [
        nalgebra::Vector3::new(0.3, -9.7, 1.2),
        nalgebra::Vector3::new(9.81, 0.0, -0.2),
    ];
    let mut csv = String::from("t,ax,ay,az,gx,gy,gz\n");
    for (k, a) in truth.iter().enumerate() {
        let v = s.try_inverse().unwrap() * a + o;
        csv.push_str(&format!(
            "{},{},{},{},0.0067,-0.0223,-0.0208\n",
            k as f64 * 0.005,
            v[0],
            v[1],
            v[2]
        ));
    }
    let (_, rows) = parse(&est(
        &["--model", "point", "--calib", calib.to_str().unwrap()],
        csv.as_bytes(),
    ));
    for (r, a) in rows.iter().zip(&truth) {
        for i in 0..3 {
            assert!((r[1 + i] - a[i]).abs() < 1e-12, "{} vs {}", r[1 + i], a[i]);
            assert!(r[4 + i].abs() < 1e-15);
        }
    }
    // Without a calibration, point is the identity.
    let (_, same) = parse(&est(&["--model", "point"], csv.as_bytes()));
    assert_eq!(same, parse(csv.as_bytes()).1);
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn history_respecting_estimators_beat_the_block_models_on_the_square() {
    let dir = std::env::temp_dir().join(format!("imukit-est-sq-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let truth = dir.join("truth.csv");
    let sim = Command::new(env!("CARGO_BIN_EXE_imu-sim"))
        .args([
            "square",
            "--sensor",
            "mpu9250",
            "--seed",
            "4",
            "--truth",
            truth.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    let (_, true_rows) = parse(&std::fs::read(&truth).unwrap());
    // truth columns: t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,still,ax,ay,az,gx,gy,gz
    let rmse = |rows: &[Vec<f64>], col: usize, tcol: usize| -> f64 {
        // The mpu9250 preset has the thesis's offsets and scale errors: compare after
        // removing each estimate's mean error, so only the noise and lag count.
        let e: Vec<f64> = rows
            .iter()
            .zip(&true_rows)
            .map(|(r, t)| r[col] - t[tcol])
            .collect();
        let m = e.iter().sum::<f64>() / e.len() as f64;
        (e.iter().map(|x| (x - m).powi(2)).sum::<f64>() / e.len() as f64).sqrt()
    };
    let (_, raw) = parse(&sim.stdout);
    let raw_err = rmse(&raw, 1, 12);
    let mut best_block = f64::INFINITY;
    for n in ["3", "5", "9", "15"] {
        for model in ["const", "line", "quad"] {
            if model == "quad" && n == "3" {
                continue;
            }
            let (_, rows) = parse(&est(&["--model", model, "-n", n], &sim.stdout));
            best_block = best_block.min(rmse(&rows, 1, 12));
        }
    }
    for model in ["kalman", "rts"] {
        let (_, rows) = parse(&est(&["--model", model], &sim.stdout));
        let e = rmse(&rows, 1, 12);
        assert!(
            e < raw_err && e < best_block,
            "{model}: {e:.4} vs raw {raw_err:.4}, best block {best_block:.4}"
        );
    }
    std::fs::remove_dir_all(dir).ok();
}

/// z = s + v with s an AR(2) (φ 1.2, −0.5, σ 1) and v white (σ 1) at 100 Hz; columns
/// t, ax (measured) and s (truth).
fn ar2_in_noise(n: usize, seed: u64) -> (String, Vec<f64>, Vec<f64>) {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let g = Normal::new(0.0, 1.0).unwrap();
    let (mut s1, mut s2) = (0.0, 0.0);
    let mut csv = String::from("t,ax,s\n");
    let (mut z, mut truth) = (Vec::new(), Vec::new());
    for k in 0..n + 300 {
        let s = 1.2 * s1 - 0.5 * s2 + g.sample(&mut rng);
        (s2, s1) = (s1, s);
        let m = s + g.sample(&mut rng);
        if k >= 300 {
            csv += &format!("{},{m},{s}\n", (k - 300) as f64 * 0.01);
            z.push(m);
            truth.push(s);
        }
    }
    (csv, z, truth)
}

/// Mean square error of imu-est's ax against the truth column, and the mean of ax_sd²
/// when present, past the first and last 200 rows.
fn ax_error(out: &[u8]) -> (f64, f64) {
    let (h, rows) = parse(out);
    let col = |n: &str| h.iter().position(|c| c == n);
    let (ax, s) = (col("ax").unwrap(), col("s").unwrap());
    let inner = &rows[200..rows.len() - 200];
    let mse = inner.iter().map(|r| (r[ax] - r[s]).powi(2)).sum::<f64>() / inner.len() as f64;
    let var = col("ax_sd").map_or(f64::NAN, |c| {
        inner.iter().map(|r| r[c] * r[c]).sum::<f64>() / inner.len() as f64
    });
    (mse, var)
}

#[test]
fn ar_model_beats_the_random_walk_and_block_models_and_reaches_its_theory() {
    // 20000 samples of an AR(2) in as much white noise: the AR smoother (order by BIC,
    // parameters and the noise by maximum likelihood, nothing given) has a lower error
    // than the random-walk RTS smoother and than every block model at its best n; its
    // error and its --sd are within 10 % of the steady-state smoother variance of the
    // true model, and the streaming filter's within 10 % of the steady-state filter's.
    use imukit::est::arma::{self, ArmaModel};
    let (csv, z, _) = ar2_in_noise(20000, 77);
    let truth = ArmaModel {
        ar: vec![1.2, -0.5],
        ma: vec![],
        innovation_var: 1.0,
        measurement_var: 1.0,
        mean: 0.0,
    };
    let mid = z.len() / 2;
    let smoother_var = arma::smooth(&truth, &z, true)[mid].1;
    let filter_var = arma::filter(&truth, &z)[mid].1;
    let run = |args: &[&str]| ax_error(&est(args, csv.as_bytes()));
    let (ar, ar_sd) = run(&["--model", "ar", "--columns", "ax", "--sd"]);
    assert!(
        (ar / smoother_var - 1.0).abs() < 0.1,
        "AR smoother {ar} vs theory {smoother_var}"
    );
    assert!(
        (ar_sd / smoother_var - 1.0).abs() < 0.1,
        "--sd² {ar_sd} vs {smoother_var}"
    );
    let (kf, _) = run(&["--model", "kalman", "--signal", "ar", "--columns", "ax"]);
    assert!(
        (kf / filter_var - 1.0).abs() < 0.1,
        "AR filter {kf} vs theory {filter_var}"
    );
    let (rw, _) = run(&["--model", "rts", "--signal", "rw", "--columns", "ax"]);
    assert!(ar < rw, "AR {ar} vs random walk {rw}");
    let mut best_block = f64::INFINITY;
    for (model, ns) in [
        ("const", &["2", "3", "5"][..]),
        ("line", &["3", "5", "7"]),
        ("quad", &["5", "7", "9"]),
        ("sg", &["5", "7", "9", "11"]),
    ] {
        for n in ns {
            let (e, _) = run(&["--model", model, "-n", n, "--columns", "ax"]);
            best_block = best_block.min(e);
        }
    }
    assert!(ar < best_block, "AR {ar} vs best block {best_block}");
    // The same model read from imu-noise ar's JSON (fitted on the noisy series with its
    // white noise) gives the same error to 2 %.
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("ar.json");
    let doc = common::run(
        env!("CARGO_BIN_EXE_imu-noise"),
        &["ar", "--white", "--criterion", "bic", "--columns", "ax"],
        Some(csv.as_bytes()),
    );
    std::fs::write(&json, doc).unwrap();
    let path = json.to_str().unwrap();
    let (given, _) = run(&["--model", "ar", "--ar-model", path, "--columns", "ax"]);
    assert!((given / ar - 1.0).abs() < 0.02, "{given} vs {ar}");
}

#[test]
fn an_ar_model_that_cannot_be_fitted_says_so_and_passes_the_column_through() {
    // Five rows: too few for any AR fit. The values come out unchanged and stderr says
    // which column, in one line, for the smoother and for the streaming filter.
    let csv = "t,ax,gz\n0,1.5,0.1\n0.01,1.7,0.2\n0.02,1.4,0.3\n0.03,1.6,0.2\n0.04,1.5,0.1\n";
    for model in [
        &["--model", "ar"][..],
        &["--model", "kalman", "--signal", "ar"],
    ] {
        let mut args = model.to_vec();
        args.extend_from_slice(&["--columns", "ax"]);
        let o = common::output(env!("CARGO_BIN_EXE_imu-est"), &args, csv.as_bytes());
        assert!(o.status.success());
        let (_, rows) = parse(&o.stdout);
        let ax: Vec<f64> = rows.iter().map(|r| r[1]).collect();
        assert_eq!(ax, [1.5, 1.7, 1.4, 1.6, 1.5]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains("ax: too few samples"), "{err}");
    }
}

#[test]
fn a_q_the_fit_cannot_tell_from_zero_is_said_in_one_line_naming_its_columns() {
    // A level figure-eight after a 20 s rest. kalman fits on its first 10 s, all
    // still: every axis's q is told from 0 in only a few per cent of such windows, so
    // the warning names most of the six, and the estimates lag the motion (ax off the
    // truth by several times the raw reading's error). A 40 s window spans the
    // motion: the moving axes (ax, ay, gz) are told and not named, and the estimates
    // are better than the raw readings. With --q nothing is fitted and nothing said.
    let truth = common::TempPath::new("est-untold", "truth.csv");
    let sim = common::run(
        env!("CARGO_BIN_EXE_imu-sim"),
        &[
            "figure8",
            "--rest",
            "20",
            "--truth",
            truth.to_str().unwrap(),
        ],
        None,
    );
    let (_, truth) = parse(&std::fs::read(&truth).unwrap());
    let (_, raw) = parse(&sim);
    // Root mean square error of column `c` (ax: 1 in both tables, 12 in the truth's)
    // over the motion, 22-40 s.
    let moving_rms = |rows: &[Vec<f64>]| {
        let e: Vec<f64> = rows
            .iter()
            .zip(&truth)
            .filter(|(r, _)| r[0] > 22.0 && r[0] < 40.0)
            .map(|(r, t)| (r[1] - t[12]).powi(2))
            .collect();
        (e.iter().sum::<f64>() / e.len() as f64).sqrt()
    };
    let raw_rms = moving_rms(&raw);
    let named = |args: &[&str]| {
        let o = common::output(env!("CARGO_BIN_EXE_imu-est"), args, &sim);
        assert!(o.status.success());
        let err = String::from_utf8_lossy(&o.stderr).to_string();
        assert!(err.lines().count() <= 1, "{err}");
        let names: Vec<String> = err
            .lines()
            .filter_map(|l| l.strip_prefix("imu-est: warning: "))
            .flat_map(|l| l.split(':').next().unwrap().split(", ").map(String::from))
            .collect();
        if !names.is_empty() {
            assert!(err.contains("cannot be told from 0"), "{err}");
        }
        (names, moving_rms(&parse(&o.stdout).1))
    };
    let (still, still_rms) = named(&["--model", "kalman"]);
    assert!(still.len() >= 5, "{still:?}");
    assert!(still_rms > 3.0 * raw_rms, "{still_rms} vs raw {raw_rms}");
    for args in [
        &["--model", "kalman", "--fit-window", "40"][..],
        &["--model", "rts"],
    ] {
        let (names, rms) = named(args);
        for moving in ["ax", "ay", "gz"] {
            assert!(!names.iter().any(|n| n == moving), "{args:?}: {names:?}");
        }
        assert!(rms < raw_rms, "{args:?}: {rms} vs raw {raw_rms}");
    }
    assert!(named(&["--model", "kalman", "--q", "1e-3"]).0.is_empty());
}
