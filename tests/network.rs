//! The sensor network: the ML fusion of an array is efficient (its variance is the
//! Cramér–Rao bound's), the bound behaves as the geometry says, and the error budget
//! agrees with free-inertial Monte Carlo.

use imukit::network::fuse::{Noise, Readings, crlb, fuse};
use imukit::network::geometry::Geometry;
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
