//! The sensor network: the ML fusion of an array is efficient (its variance is the
//! Cramér–Rao bound's), the bound behaves as the geometry says, and the error budget
//! agrees with free-inertial Monte Carlo.

use imukit::network::fuse::{Noise, Readings, crlb, fuse};
use imukit::sensor::geometry::Geometry;
use nalgebra::Vector3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

/// MPU-9250 white noise at 200 Hz, σ per sample.
const SIGMA_A: f64 = 300e-6 * 9.80665 * 14.142135623730951;
const SIGMA_G: f64 = 0.01 * std::f64::consts::PI / 180.0 * 14.142135623730951;

fn normal3(rng: &mut ChaCha8Rng) -> Vector3<f64> {
    Vector3::from_fn(|_, _| StandardNormal.sample(rng))
}

/// Sample variances of the nine components of θ̂ over `runs` noisy readings of one
/// motion, and the bound's variances.
fn monte_carlo(g: &Geometry, w: Vector3<f64>, runs: usize) -> ([f64; 9], [f64; 9]) {
    let dw = Vector3::new(20.0, -10.0, 5.0);
    let s = Vector3::new(0.3, -0.2, 9.8);
    let noise = Noise::uniform(g.len(), SIGMA_A, SIGMA_G);
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    let truth = [w, dw, s];
    let mut sum_sq = [0.0; 9];
    for _ in 0..runs {
        let y = Readings {
            accel: g
                .sensors
                .iter()
                .map(|m| {
                    Some(s + w.cross(&w.cross(&m.r)) + dw.cross(&m.r) + normal3(&mut rng) * SIGMA_A)
                })
                .collect(),
            gyro: (0..g.len())
                .map(|_| Some(w + normal3(&mut rng) * SIGMA_G))
                .collect(),
        };
        let e = fuse(g, &noise, &y).unwrap();
        for (b, est) in [e.w, e.dw, e.s].iter().enumerate() {
            for i in 0..3 {
                sum_sq[3 * b + i] += (est[i] - truth[b][i]).powi(2);
            }
        }
    }
    let bound = crlb(g, &noise, &w);
    (
        sum_sq.map(|v| v / runs as f64),
        std::array::from_fn(|i| bound[(i, i)]),
    )
}

#[test]
fn the_fusion_reaches_the_cramer_rao_bound() {
    // 2000 runs: a sample variance has a relative σ of √(2/2000) = 3.2 %, so 10 % is
    // three of them.
    let runs = 2000;
    let cases = [
        // A 1 m tetrahedron spinning at ~19 rad/s: the accelerometers see ω²r ≈ 350 m/s²
        // and add to the gyros' information about ω.
        (
            Geometry::preset("tetra", Some(1.0)).unwrap(),
            Vector3::new(10.0, 5.0, 15.0),
            true,
        ),
        // The 32-IMU board at 5 rad/s: centimetre scale, the gyros alone inform ω.
        (
            Geometry::preset("grid4x4x2", None).unwrap(),
            Vector3::new(0.0, 0.0, 5.0),
            false,
        ),
    ];
    for (g, w, accel_matters) in cases {
        let (var, bound) = monte_carlo(&g, w, runs);
        for i in [0, 1, 2, 6, 7, 8] {
            let ratio = var[i] / bound[i];
            assert!(
                (0.9..1.1).contains(&ratio),
                "{} sensors, θ[{i}]: variance / CRLB = {ratio}",
                g.len()
            );
        }
        let gyro_only = SIGMA_G.powi(2) / g.len() as f64;
        let gain = gyro_only / bound[2];
        eprintln!(
            "{} sensors at |ω| = {:.1} rad/s: gyro-only / CRLB of ω_z = {gain:.3}",
            g.len(),
            w.norm()
        );
        assert_eq!(gain > 1.2, accel_matters, "gain {gain}");
    }
}

#[test]
fn on_the_32_imu_board_only_the_gyros_inform_the_rate() {
    let g = Geometry::preset("grid4x4x2", None).unwrap();
    let noise = Noise::uniform(32, SIGMA_A, SIGMA_G);
    for rate in [0.0, 5.0, 15.0, 35.0] {
        let w = Vector3::new(1.0, 2.0, 3.0).normalize() * rate;
        let b = crlb(&g, &noise, &w);
        for i in 0..3 {
            let ratio = b[(i, i)].sqrt() / (SIGMA_G / 32f64.sqrt());
            assert!(
                (0.99..=1.0 + 1e-9).contains(&ratio),
                "|ω| {rate}: σ ratio {ratio}"
            );
        }
    }
    // Four sensors off the origin: s and ω̇ are coupled, so s is worse than σₐ/√4; with
    // the origin at their centroid the penalty goes.
    let corner = g.subset(&[0, 1, 4, 5]).unwrap();
    let four = Noise::uniform(4, SIGMA_A, SIGMA_G);
    let w = Vector3::new(0.0, 0.0, 1.0);
    let s_sd = |g: &Geometry| crlb(g, &four, &w)[(6, 6)].sqrt() / (SIGMA_A / 2.0);
    let off = s_sd(&corner);
    let centred = s_sd(&corner.with_origin(&corner.centroid()));
    eprintln!("s bound / (σₐ/√4): off-centre {off:.3}, at the centroid {centred:.4}");
    assert!(off > 1.2, "{off}");
    assert!((centred - 1.0).abs() < 0.01, "{centred}");
}

use crate::common;

fn design(args: &[&str]) -> serde_json::Value {
    let mut a = args.to_vec();
    a.push("--json");
    serde_json::from_slice(&common::run(env!("CARGO_BIN_EXE_imu-design"), &a, None)).unwrap()
}

fn term(report: &serde_json::Value, name: &str) -> f64 {
    report["terms"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["term"] == name)
        .unwrap()["one"]
        .as_f64()
        .unwrap()
}

#[test]
fn the_mpu9250_needs_about_175_sensors_for_a_centimetre_in_ten_seconds() {
    let r = design(&["--horizon", "10", "--target-pos", "0.01"]);
    let one = r["total_one"].as_f64().unwrap();
    assert!((one - 0.132).abs() < 0.001, "{r}");
    assert!((term(&r, "velocity_random_walk") - 0.054).abs() < 0.001);
    assert!((term(&r, "angle_random_walk") - 0.121).abs() < 0.001);
    let n = r["smallest_n"].as_u64().unwrap();
    assert!((170..=180).contains(&n), "N = {n}");
    assert!(r["total_array"].as_f64().unwrap() <= 0.01);
    // A shared bias of 3 mg cannot be averaged away: no N meets 5 cm, and the advice
    // names a horizon that would.
    let r = design(&[
        "--horizon",
        "10",
        "--target-pos",
        "0.05",
        "--ba",
        "0.03",
        "--shared-bias",
    ]);
    assert!(r["smallest_n"].is_null(), "{r}");
    let t = r["advice"]["longest_horizon_s"].as_f64().unwrap();
    let shorter = design(&[
        "--horizon",
        &t.to_string(),
        "--target-pos",
        "0.05",
        "--ba",
        "0.03",
        "--shared-bias",
    ]);
    assert!(shorter["smallest_n"].as_u64().is_some(), "{shorter}");
}

#[test]
fn each_error_term_agrees_with_free_inertial_monte_carlo() {
    // One term at a time, one sensor, 10 s at 100 Hz, 300 runs (600 pooled x/y errors:
    // the RMS has a relative σ of ~3 %, so 10 % is three of them).
    let cases: [(&str, &str, &str); 6] = [
        ("velocity_random_walk", "--na", "0.003"),
        ("angle_random_walk", "--ng", "0.00017"),
        ("accel_bias", "--ba", "0.003"),
        ("gyro_bias", "--bg", "0.0001"),
        ("accel_rate_random_walk", "--ka", "0.0001"),
        ("gyro_rate_random_walk", "--kg", "0.00001"),
    ];
    for (name, flag, value) in cases {
        let mut args = vec!["--horizon", "10", "--rate", "100", "-n", "1", "--mc", "300"];
        for white in ["--na", "--ng"] {
            if white != flag {
                args.extend([white, "0"]);
            }
        }
        args.extend([flag, value]);
        let r = design(&args);
        let predicted = term(&r, name);
        let ratio = r["mc"]["ratio"].as_f64().unwrap();
        eprintln!("{name}: predicted {predicted:.4e} m, observed / predicted {ratio:.3}");
        assert!(predicted > 0.0);
        assert!((0.9..1.1).contains(&ratio), "{name}: {r}");
    }
}

#[test]
fn the_monte_carlo_check_of_an_array_is_within_twenty_percent() {
    // 16 sensors with every term, independent biases.
    let mut args = vec![
        "--horizon",
        "5",
        "--rate",
        "100",
        "-n",
        "16",
        "--mc",
        "60",
        "--ka",
        "1e-4",
        "--kg",
        "1e-5",
        "--ba",
        "0.003",
        "--bg",
        "5e-5",
    ];
    let r = design(&args);
    let ratio = r["mc"]["ratio"].as_f64().unwrap();
    eprintln!("16 sensors: observed / predicted {ratio:.3}");
    assert!((0.8..1.2).contains(&ratio), "{r}");
    // The same biases shared do not average: the prediction is larger, and so is the
    // observation.
    args.push("--shared-bias");
    let shared = design(&args);
    let ratio = shared["mc"]["ratio"].as_f64().unwrap();
    assert!((0.8..1.2).contains(&ratio), "{shared}");
    assert!(
        shared["mc"]["observed"].as_f64().unwrap() > 2.0 * r["mc"]["observed"].as_f64().unwrap()
    );
}

#[test]
fn the_design_bound_of_the_board_is_the_gyro_average() {
    let r = design(&["--geometry", "grid4x4x2", "--omega", "0,0,35"]);
    let c = &r["crlb"];
    let avg = c["w_sd_gyro_average"].as_f64().unwrap();
    for v in c["w_sd"].as_array().unwrap() {
        assert!((v.as_f64().unwrap() / avg - 1.0).abs() < 0.01, "{c}");
    }
}

#[test]
fn a_simulated_array_fuses_into_one_better_imu() {
    // 32 sensors at rest: the fused rate's scatter is σ_g/√32, as imu-fuse's --sd says.
    let array = common::run(
        env!("CARGO_BIN_EXE_imu-sim"),
        &[
            "--sensor",
            "mpu9250-calibrated",
            "array",
            "--geometry",
            "grid4x4x2",
            "static",
            "--duration",
            "20",
        ],
        None,
    );
    let fused = common::run(
        env!("CARGO_BIN_EXE_imu-fuse"),
        &["--geometry", "grid4x4x2", "--sd"],
        Some(&array),
    );
    let text = String::from_utf8(fused).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let col = |n: &str| header.iter().position(|h| *h == n).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    let gz: Vec<f64> = rows.iter().map(|r| r[col("gz")]).collect();
    let mean = gz.iter().sum::<f64>() / gz.len() as f64;
    let sd = (gz.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (gz.len() - 1) as f64).sqrt();
    let bound = rows[0][col("gz_sd")];
    eprintln!("fused gz: scatter {sd:.4e}, bound {bound:.4e}");
    assert!((sd / bound - 1.0).abs() < 0.1, "{sd} vs {bound}");
    assert!((bound / (SIGMA_G / 32f64.sqrt()) - 1.0).abs() < 0.01);
}
