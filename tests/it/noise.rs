//! `imu-noise`: the tests reject what they should at the rate they should, and the
//! fitted noise terms recover the parameters `imu-sim` was given.

use std::process::Command;

use crate::common::{output, run};
use imukit::noise::moments::Moments;
use imukit::noise::normality::{anderson_darling, jarque_bera};
use imukit::noise::report::{Options, analyze};
use imukit::sensor::{AccelRange, GyroRange};
use imukit::sim::Simulator;
use imukit::sim::motions::StaticPose;
use imukit::sim::sensor::{Preset, SensorParams};
use nalgebra::UnitQuaternion;
use rand::{Rng, SeedableRng};
use rand_distr::{Distribution, Normal, StandardNormal};

/// Rejection rates of (JB, AD) at α = 0.01 over `trials` samples of `n` from `draw`.
fn rejection_rates(
    trials: usize,
    n: usize,
    seed: u64,
    draw: impl Fn(&mut rand_chacha::ChaCha8Rng) -> f64,
) -> (f64, f64) {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut scratch = Vec::new();
    let (mut jb, mut ad) = (0, 0);
    for _ in 0..trials {
        let x: Vec<f64> = (0..n).map(|_| draw(&mut rng)).collect();
        let m = Moments::of(&x);
        jb += usize::from(jarque_bera(&m).p_value < 0.01);
        ad += usize::from(anderson_darling(&x, &m, &mut scratch).p_value < 0.01);
    }
    (jb as f64 / trials as f64, ad as f64 / trials as f64)
}

#[test]
fn normality_tests_have_their_nominal_size_and_reject_other_noise() {
    // 500 trials of 2000 samples: under H0 the rejection rate is 1 % (sd 0.45 %).
    let (jb, ad) = rejection_rates(500, 2000, 1, |r| {
        r.sample::<f64, _>(StandardNormal) * 0.3 + 9.8
    });
    assert!(jb <= 0.02, "JB rejects Gaussian noise {jb}");
    assert!(ad <= 0.02, "AD rejects Gaussian noise {ad}");
    let (jb, ad) = rejection_rates(200, 2000, 2, |r| r.random_range(-1.0..1.0));
    assert!(jb > 0.95 && ad > 0.95, "uniform: JB {jb}, AD {ad}");
    let (jb, ad) = rejection_rates(200, 2000, 3, |r| {
        let u: f64 = r.random_range(-0.5..0.5);
        -u.signum() * (1.0 - 2.0 * u.abs()).ln()
    });
    assert!(jb > 0.95 && ad > 0.95, "Laplace: JB {jb}, AD {ad}");
}

fn static_series(params: SensorParams, rate: f64, seconds: f64, seed: u64) -> Vec<Vec<f64>> {
    let motion = StaticPose {
        q: UnitQuaternion::identity(),
        duration: seconds,
    };
    let mut cols = vec![Vec::new(); 6];
    for s in Simulator::new(motion, params, rate, seed) {
        for (c, v) in cols.iter_mut().zip(s.reading.si) {
            c.push(v);
        }
    }
    cols
}

const OPTS: Options = Options {
    lags: 20,
    per_decade: 10,
    segment: 1024,
};

#[test]
fn white_density_and_bias_instability_of_the_mpu9250_preset() {
    // 30 min at 200 Hz of the mpu9250 preset: white density within 5 % of the datasheet
    // figure by both the PSD and the Allan fit; Gauss–Markov bias instability (σ_B, τ = 100 s)
    // within a factor of 1.5 (the ADEV peak of a Gauss–Markov process is 0.62 σ_B).
    let p = SensorParams::preset(Preset::Mpu9250, AccelRange::G2, GyroRange::Dps250, 9.80665);
    let cols = static_series(p.clone(), 200.0, 1800.0, 21);
    let mut scratch = Vec::new();
    for (k, x) in cols.iter().enumerate() {
        let t = if k < 3 { &p.accel } else { &p.gyro };
        let r = analyze(x, 200.0, &OPTS, &mut scratch);
        let n = r.allan.random_walk_white.expect("white region").value;
        assert!((n / t.noise_density - 1.0).abs() < 0.05, "col {k}: N {n}");
        let psd = r.white_density_psd.unwrap();
        assert!(
            (psd / t.noise_density - 1.0).abs() < 0.05,
            "col {k}: PSD N {psd}"
        );
        let b = r.allan.bias_instability.expect("flat region").value;
        let ratio = b / t.bias_instability;
        assert!(
            (1.0 / 1.5..1.5).contains(&ratio),
            "col {k}: B {b} vs {}",
            t.bias_instability
        );
    }
}

#[test]
fn rate_random_walk_is_recovered_from_a_long_record() {
    // White noise N and a bias random walk K only; the record is long enough that the
    // +½ slope spans more than a decade: 2 h at 50 Hz, crossover τ = √3·N/K ≈ 30 s.
    let mut p = SensorParams::preset(Preset::Ideal, AccelRange::G2, GyroRange::Dps250, 9.80665);
    p.gyro.noise_density = 1.745e-4;
    p.gyro.random_walk = 1e-5;
    let mut scratch = Vec::new();
    let mut ratios = Vec::new();
    for seed in 1..=3 {
        let cols = static_series(p.clone(), 50.0, 7200.0, seed);
        let r = analyze(&cols[3], 50.0, &OPTS, &mut scratch);
        let n = r.allan.random_walk_white.unwrap().value;
        assert!((n / 1.745e-4 - 1.0).abs() < 0.05, "N {n}");
        ratios.push(r.allan.rate_random_walk.expect("+1/2 region").value / 1e-5);
    }
    for r in &ratios {
        assert!((r - 1.0).abs() < 0.25, "K ratios {ratios:?}");
    }
}

#[test]
fn a_gaussian_white_series_gets_the_plain_verdict() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(8);
    let d = Normal::new(0.0, 0.01).unwrap();
    let x: Vec<f64> = (0..20_000).map(|_| d.sample(&mut rng)).collect();
    let r = analyze(&x, 100.0, &OPTS, &mut Vec::new());
    assert!(
        r.verdict
            .starts_with("consistent with white Gaussian noise"),
        "{}",
        r.verdict
    );
    assert!(r.acf_outside_share.unwrap() < 0.2);
    // A random walk is not white.
    let mut s = 0.0;
    let walk: Vec<f64> = x
        .iter()
        .map(|v| {
            s += v;
            s
        })
        .collect();
    let r = analyze(&walk, 100.0, &OPTS, &mut Vec::new());
    assert!(r.verdict.contains("Ljung–Box"), "{}", r.verdict);
}

/// allantools' `oadev` at the same τ, when a Python with allantools is at hand
/// (`IMUKIT_PEER_PY`, or `.peer-venv/bin/python`; .ci/run installs one).
#[test]
fn allan_deviation_matches_allantools() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let py = std::env::var("IMUKIT_PEER_PY")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|_| root.join(".peer-venv/bin/python"));
    let ok = Command::new(&py)
        .args(["-c", "import allantools, numpy"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        crate::common::skip(&format!(
            "no Python with allantools at {} (set IMUKIT_PEER_PY)",
            py.display()
        ));
        return;
    }
    let dir = std::env::temp_dir().join(format!("imukit-allan-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("static.csv");
    let sim = Command::new(env!("CARGO_BIN_EXE_imu-sim"))
        .args([
            "static",
            "--duration",
            "300",
            "--sensor",
            "mpu9250",
            "--seed",
            "4",
            "-o",
            csv.to_str().unwrap(),
        ])
        .status()
        .unwrap();
    assert!(sim.success());
    let script = r#"
import sys, json, numpy as np, allantools
d = np.genfromtxt(sys.argv[1], delimiter=',', names=True)
out = {}
for c in ['ax', 'gz']:
    taus, adev, _, _ = allantools.oadev(d[c], rate=200.0, data_type='freq', taus='octave')
    out[c] = [list(map(float, taus)), list(map(float, adev))]
print(json.dumps(out))
"#;
    let out = Command::new(&py)
        .args(["-c", script, csv.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let peer: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for c in ["ax", "gz"] {
        let taus: Vec<f64> = serde_json::from_value(peer[c][0].clone()).unwrap();
        let adev: Vec<f64> = serde_json::from_value(peer[c][1].clone()).unwrap();
        let list = taus
            .iter()
            .map(|t| t.to_string())
            .collect::<Vec<_>>()
            .join(",");
        let ours = Command::new(env!("CARGO_BIN_EXE_imu-noise"))
            .args([
                "allan",
                "--columns",
                c,
                "--taus",
                &list,
                csv.to_str().unwrap(),
            ])
            .output()
            .unwrap();
        assert!(
            ours.status.success(),
            "{}",
            String::from_utf8_lossy(&ours.stderr)
        );
        let text = String::from_utf8(ours.stdout).unwrap();
        let rows: Vec<Vec<f64>> = text
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(|f| f.parse().unwrap()).collect())
            .collect();
        assert_eq!(rows.len(), taus.len(), "{c}: τ count");
        for (row, (t, a)) in rows.iter().zip(taus.iter().zip(&adev)) {
            assert!((row[0] - t).abs() < 1e-12 * t, "{c}: τ {} vs {t}", row[0]);
            assert!(
                (row[1] / a - 1.0).abs() < 1e-9,
                "{c} at τ {t}: {} vs {a}",
                row[1]
            );
        }
    }
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn imu_noise_ar_finds_the_order_and_coefficients_of_an_ar2_column() {
    // x_t = 0.6 x_{t-1} − 0.3 x_{t-2} + e_t (σ 0.02) on ax, white noise on gx: AICc picks
    // 2 and 0, and the coefficients lie within 3 standard errors of the truth.
    let mut state = 12345u64;
    let mut gauss = || {
        // Box–Muller on a 64-bit LCG: enough for a test series.
        let mut u = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 11) as f64 + 0.5) / (1u64 << 53) as f64
        };
        let (a, b) = (u(), u());
        (-2.0 * a.ln()).sqrt() * (2.0 * std::f64::consts::PI * b).cos()
    };
    let mut csv = String::from("t,ax,gx\n");
    let (mut x1, mut x2) = (0.0, 0.0);
    for k in 0..6000 {
        let x = 0.6 * x1 - 0.3 * x2 + 0.02 * gauss();
        (x2, x1) = (x1, x);
        csv += &format!("{},{},{}\n", k as f64 * 0.005, x, 0.001 * gauss());
    }
    let out = run(
        env!("CARGO_BIN_EXE_imu-noise"),
        &["ar", "--columns", "ax,gx"],
        Some(csv.as_bytes()),
    );
    let doc: serde_json::Value = serde_json::from_slice(&out).unwrap();
    assert_eq!(doc["format"], "imukit.ar.v1");
    let ax = &doc["columns"]["ax"];
    assert_eq!(ax["order"], 2, "{ax}");
    for (k, truth) in [0.6, -0.3].iter().enumerate() {
        let (a, se) = (
            ax["coefficients"][k].as_f64().unwrap(),
            ax["standard_errors"][k].as_f64().unwrap(),
        );
        assert!((a - truth).abs() < 3.0 * se, "a{}: {a} ± {se}", k + 1);
    }
    assert!((ax["innovation_sd"].as_f64().unwrap() / 0.02 - 1.0).abs() < 0.05);
    assert_eq!(doc["columns"]["gx"]["order"], 0);
    // The criterion curve as CSV, one row per order.
    let curve = run(
        env!("CARGO_BIN_EXE_imu-noise"),
        &[
            "ar",
            "--curve",
            "--max-order",
            "5",
            "--criterion",
            "bic",
            "--columns",
            "ax",
        ],
        Some(csv.as_bytes()),
    );
    let text = String::from_utf8(curve).unwrap();
    assert_eq!(text.lines().next(), Some("order,bic_ax"));
    assert_eq!(text.lines().count(), 7);
}

#[test]
fn exact_likelihood_fits_an_arma_and_an_ar_in_white_noise() {
    // ARMA(1,1) (φ 0.7, θ 0.4, σ 0.5) in ax and an AR(2) (1.2, −0.5, σ 1) plus white
    // noise of σ 0.7 in gx, 6000 samples: each coefficient within 3 reported σ, σ within
    // 5 %, and BIC choosing order 2 for the AR in noise (which Burg, blind to the
    // noise, overfits).
    use rand::SeedableRng;
    use rand_distr::{Distribution, StandardNormal};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(31);
    let mut gauss = || -> f64 { StandardNormal.sample(&mut rng) };
    let mut csv = String::from("t,ax,gx\n");
    let (mut s, mut e0, mut g1, mut g2) = (0.0, 0.0, 0.0, 0.0);
    for k in 0..6200 {
        let e = 0.5 * gauss();
        s = 0.7 * s + e + 0.4 * e0;
        e0 = e;
        let g = 1.2 * g1 - 0.5 * g2 + gauss();
        (g2, g1) = (g1, g);
        if k >= 200 {
            csv += &format!("{},{},{}\n", k as f64 * 0.01, s, g + 0.7 * gauss());
        }
    }
    let bin = env!("CARGO_BIN_EXE_imu-noise");
    let within = |col: &serde_json::Value, key: &str, se: &str, truth: &[f64]| {
        for (k, t) in truth.iter().enumerate() {
            let (a, s) = (col[key][k].as_f64().unwrap(), col[se][k].as_f64().unwrap());
            assert!((a - t).abs() < 3.0 * s, "{key}[{k}]: {a} ± {s}, truth {t}");
        }
    };
    let out = run(
        bin,
        &["ar", "--arma", "1,1", "--columns", "ax"],
        Some(csv.as_bytes()),
    );
    let doc: serde_json::Value = serde_json::from_slice(&out).unwrap();
    assert_eq!(doc["method"], "exact-ml");
    let ax = &doc["columns"]["ax"];
    within(ax, "coefficients", "standard_errors", &[0.7]);
    within(ax, "ma_coefficients", "ma_standard_errors", &[0.4]);
    assert!(
        (ax["innovation_sd"].as_f64().unwrap() / 0.5 - 1.0).abs() < 0.05,
        "{ax}"
    );
    assert_eq!(ax["invertible"], true);
    let out = run(
        bin,
        &["ar", "--white", "--criterion", "bic", "--columns", "gx"],
        Some(csv.as_bytes()),
    );
    let doc: serde_json::Value = serde_json::from_slice(&out).unwrap();
    let gx = &doc["columns"]["gx"];
    assert_eq!(gx["order"], 2, "{gx}");
    within(gx, "coefficients", "standard_errors", &[1.2, -0.5]);
    assert!(
        (gx["innovation_sd"].as_f64().unwrap() - 1.0).abs() < 0.1,
        "{gx}"
    );
    assert!(
        (gx["measurement_sd"].as_f64().unwrap() / 0.7 - 1.0).abs() < 0.1,
        "{gx}"
    );
    let burg = run(
        bin,
        &["ar", "--criterion", "bic", "--columns", "gx"],
        Some(csv.as_bytes()),
    );
    let doc: serde_json::Value = serde_json::from_slice(&burg).unwrap();
    assert!(doc["columns"]["gx"]["order"].as_u64().unwrap() > 2);
    // The criterion curves of two columns whose order searches stop at different
    // orders: one table, the shorter column's cells empty past its last order.
    let o = output(
        bin,
        &["ar", "--white", "--criterion", "bic", "--curve"],
        csv.as_bytes(),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8(o.stdout).unwrap();
    assert_eq!(text.lines().next(), Some("order,bic_ax,bic_gx"));
    let cells: Vec<Vec<&str>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert!(
        cells
            .iter()
            .all(|r| r.len() == 3 && (!r[1].is_empty() || !r[2].is_empty()))
    );
    assert!(
        cells.iter().any(|r| r[1].is_empty() != r[2].is_empty()),
        "{text}"
    );
    // A malformed --arma is a usage error that names the form.
    let o = output(bin, &["ar", "--arma", "2"], csv.as_bytes());
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("P,Q"));
}

#[test]
fn histogram_bins_of_quantised_data_hold_whole_levels() {
    // imu-sim's MPU-9250 preset quantises to its LSB: every bin edge falls half-way
    // between two levels and every bin is a whole number of levels wide.
    let data = run(
        env!("CARGO_BIN_EXE_imu-sim"),
        &["static", "--duration", "60"],
        None,
    );
    let table = run(
        env!("CARGO_BIN_EXE_imu-noise"),
        &["hist", "--bins", "25"],
        Some(&data),
    );
    let text = String::from_utf8(data).unwrap();
    let hist = String::from_utf8(table).unwrap();
    let col = |csv: &str, k: usize| -> Vec<f64> {
        csv.lines()
            .skip(1)
            .map(|l| l.split(',').nth(k).unwrap().parse().unwrap())
            .collect()
    };
    for axis in 0..6 {
        let x = col(&text, axis + 1);
        let q = imukit::noise::hist::quantisation_step(&x).expect("quantised column");
        let centres = col(&hist, 3 * axis);
        let counts = col(&hist, 3 * axis + 1);
        let width = centres[1] - centres[0];
        let levels = width / q;
        assert!(
            (levels - levels.round()).abs() < 1e-6,
            "axis {axis}: {levels} levels per bin"
        );
        assert!(centres.len() <= 25, "axis {axis}: {} bins", centres.len());
        for c in &centres {
            let edge = (c - 0.5 * width - x[0]) / q;
            assert!(
                ((edge - edge.floor()) - 0.5).abs() < 1e-6,
                "axis {axis}: an edge {edge} levels from a sample"
            );
        }
        assert_eq!(counts.iter().sum::<f64>() as usize, x.len(), "axis {axis}");
    }
}
