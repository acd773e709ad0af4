//! `imu-sim`: the truth is consistent with itself, an ideal sensor integrates back to
//! it, the noise has the configured statistics, and the outputs are reproducible.

use std::process::Command;

use clap::Parser;
use imukit::cli::sim::{Args, build_motion};
use imukit::nav::strapdown::{Knot, State, advance};
use imukit::sensor::{AccelRange, GyroRange};
use imukit::sim::Simulator;
use imukit::sim::kinematics::Kinematics;
use imukit::sim::motions::Motion;
use imukit::sim::sensor::{Preset, SensorParams};
use nalgebra::{UnitQuaternion, Vector3};

const G: f64 = 9.80665;

fn motion(cmd: &str) -> Box<dyn Motion> {
    let args = Args::parse_from(format!("imu-sim {cmd}").split_whitespace());
    build_motion(args.motion.motion(), args.seed).unwrap()
}

const MOTIONS: [&str; 6] = [
    "square --tilt 3",
    "circle",
    "figure8",
    "walk --steps 4",
    "multipos --positions 6",
    "static --rpy 10,-20,30",
];

#[test]
fn velocity_acceleration_and_rate_are_the_derivatives_of_the_truth() {
    let h = 1e-5;
    for name in MOTIONS {
        let m = motion(name);
        let n = 997;
        for i in 1..n {
            let t = m.duration() * i as f64 / n as f64;
            let (a, k, b) = (m.at(t - h), m.at(t), m.at(t + h));
            // Skip the instants where a segment starts or ends (one-sided derivatives).
            if a.still != b.still {
                continue;
            }
            let dp = (b.p - a.p) / (2.0 * h);
            let dv = (b.v - a.v) / (2.0 * h);
            let dq = a.q.inverse() * b.q;
            let w = dq.scaled_axis() / (2.0 * h);
            let dw = (b.w_b - a.w_b) / (2.0 * h);
            assert!(
                (dp - k.v).norm() < 1e-6 * (1.0 + k.v.norm()),
                "{name} v at {t}: {dp} vs {}",
                k.v
            );
            assert!(
                (dv - k.a).norm() < 1e-4 * (1.0 + k.a.norm()),
                "{name} a at {t}: {dv} vs {}",
                k.a
            );
            assert!(
                (w - k.w_b).norm() < 1e-6 * (1.0 + k.w_b.norm()),
                "{name} w at {t}: {w} vs {}",
                k.w_b
            );
            assert!(
                (dw - k.dw_b).norm() < 1e-3 * (1.0 + k.dw_b.norm()),
                "{name} dw at {t}"
            );
            if k.still {
                assert!(
                    k.v.norm() < 1e-12 && k.w_b.norm() < 1e-12,
                    "{name} still but moving at {t}"
                );
            }
        }
    }
}

/// The library's strapdown step ([`advance`], third order) from the true initial state.
fn strapdown(
    samples: &[(f64, Vector3<f64>, Vector3<f64>)],
    start: &Kinematics,
) -> Vec<Vector3<f64>> {
    let nav = |q: &UnitQuaternion<f64>, f: &Vector3<f64>| q * f - Vector3::new(0.0, 0.0, G);
    let mut s = State {
        q: start.q,
        v: start.v,
        p: start.p,
    };
    let (t0, f0, w0) = samples[0];
    let mut knots = vec![Knot {
        t: t0,
        w: w0,
        a: nav(&s.q, &f0),
    }];
    let mut out = vec![s.p];
    for &(t, f, w) in &samples[1..] {
        let n = knots.len();
        let before = (n > 1).then(|| knots[n - 2]);
        let k = advance(&mut s, before.as_ref(), &knots[n - 1], t, w, &f, nav);
        knots.push(k);
        out.push(s.p);
    }
    out
}

fn ideal() -> SensorParams {
    SensorParams::preset(Preset::Ideal, AccelRange::G2, GyroRange::Dps250, G)
}

fn max_position_error(name: &str, rate: f64) -> f64 {
    max_error_of(motion(name), rate)
}

fn max_error_of(m: Box<dyn Motion>, rate: f64) -> f64 {
    let start = m.at(0.0);
    let sim = Simulator::new(m, ideal(), rate, 1);
    let mut samples = Vec::new();
    let mut truth = Vec::new();
    for s in sim {
        let r = s.reading.si;
        samples.push((
            s.t,
            Vector3::new(r[0], r[1], r[2]),
            Vector3::new(r[3], r[4], r[5]),
        ));
        truth.push(s.truth.p);
    }
    let est = strapdown(&samples, &start);
    est.iter()
        .zip(&truth)
        .map(|(e, t)| (e - t).norm())
        .fold(0.0, f64::max)
}

#[test]
fn an_ideal_sensor_integrates_back_to_the_truth() {
    // Numerical consistency of the truth and the signal: < 1 mm at 200 Hz.
    for name in ["square", "square --tilt 5", "circle", "figure8"] {
        let e = max_position_error(name, 200.0);
        assert!(e < 1e-3, "{name}: max position error {e} m");
    }
    // The walk's swings rotate the foot at up to ~9 rad/s while it accelerates at ~3 g.
    // A second-order strapdown's attitude error within a step follows ω̇ (h²ω̇/12) and
    // correlates with the specific force, 54 mm over 10 steps (7 m) at 200 Hz; the
    // third-order scheme leaves 2.9 mm at 200 Hz and falls as h³.
    let e200 = max_position_error("walk --steps 10", 200.0);
    let e400 = max_position_error("walk --steps 10", 400.0);
    eprintln!("walk, 10 steps: {e200} m at 200 Hz, {e400} m at 400 Hz");
    assert!(e200 < 0.005, "walk at 200 Hz: {e200} m");
    assert!(
        (6.0..10.0).contains(&(e200 / e400)),
        "not third order: {e200} / {e400}"
    );
    assert!(max_position_error("walk --steps 10 --pitch 0", 200.0) < 1e-3);
}

#[test]
fn a_path_at_another_speed_is_still_consistent() {
    // `--speed`: the same path with velocities × s and accelerations × s². An ideal
    // sensor on it still integrates back to the truth, and the file is 1/s as long.
    use imukit::sim::motions::AtSpeed;
    for name in ["square", "circle", "figure8"] {
        for speed in [0.5, 2.0] {
            let e = max_error_of(
                Box::new(AtSpeed {
                    inner: motion(name),
                    speed,
                }),
                200.0,
            );
            assert!(
                e < 1e-3,
                "{name} at speed {speed}: max position error {e} m"
            );
        }
    }
    let rows = |args: &[&str]| String::from_utf8(sim_bytes(args)).unwrap().lines().count() - 1;
    let (normal, slow) = (rows(&["square"]), rows(&["square", "--speed", "0.5"]));
    assert_eq!(
        slow,
        2 * normal - 1,
        "{normal} rows at speed 1, {slow} at 0.5"
    );
}

fn std_dev(v: &[f64]) -> f64 {
    let m = v.iter().sum::<f64>() / v.len() as f64;
    (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt()
}

#[test]
fn white_noise_has_the_configured_density() {
    let rate = 200.0;
    let p = SensorParams::preset(Preset::Mpu9250, AccelRange::G2, GyroRange::Dps250, G);
    let sim = Simulator::new(motion("static --duration 120"), p.clone(), rate, 11);
    let mut cols: Vec<Vec<f64>> = vec![Vec::new(); 6];
    for s in sim {
        for (c, v) in cols.iter_mut().zip(s.reading.si) {
            c.push(v);
        }
    }
    // σ per sample = density·√rate (Kalibr convention); the accelerometer sees S⁻¹ of it
    // too, but S acts on the signal, not on the additive noise.
    for (k, c) in cols.iter().enumerate() {
        let density = if k < 3 {
            p.accel.noise_density
        } else {
            p.gyro.noise_density
        };
        let expected = density * rate.sqrt();
        let got = std_dev(c);
        assert!(
            (got / expected - 1.0).abs() < 0.05,
            "column {k}: σ {got} vs {expected}"
        );
    }
}

/// Overlapping Allan variance at cluster size m, from cumulative sums.
fn allan_variance(x: &[f64], m: usize, dt: f64) -> f64 {
    let mut c = vec![0.0; x.len() + 1];
    for (i, v) in x.iter().enumerate() {
        c[i + 1] = c[i] + v;
    }
    let n = x.len();
    let tau = m as f64 * dt;
    let mut sum = 0.0;
    let terms = n + 1 - 2 * m;
    for k in 0..terms {
        let d = c[k + 2 * m] - 2.0 * c[k + m] + c[k];
        sum += d * d;
    }
    sum * dt * dt / (2.0 * terms as f64 * tau * tau)
}

#[test]
fn allan_deviation_shows_the_configured_random_walk() {
    // Only white noise N and bias random walk K: AVAR(τ) = N²/τ + K²τ/3 (IEEE 952).
    let rate = 50.0;
    let mut p = SensorParams::preset(Preset::Ideal, AccelRange::G2, GyroRange::Dps250, G);
    p.gyro.noise_density = 1.745e-4;
    p.gyro.random_walk = 2e-6;
    let hours = 4.0;
    let sim = Simulator::new(
        motion(&format!("static --duration {}", hours * 3600.0)),
        p.clone(),
        rate,
        5,
    );
    let x: Vec<f64> = sim.map(|s| s.reading.si[3]).collect();
    // Weighted least squares in (1/τ, τ/3) over octave τ from 1 s to T/16.
    let dt = 1.0 / rate;
    let (mut saa, mut sab, mut sbb, mut sya, mut syb) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let mut m = rate as usize;
    while (m as f64) * dt < hours * 3600.0 / 16.0 {
        let tau = m as f64 * dt;
        let y = allan_variance(&x, m, dt);
        let w = 1.0 / (y * y);
        let (a, b) = (1.0 / tau, tau / 3.0);
        saa += w * a * a;
        sab += w * a * b;
        sbb += w * b * b;
        sya += w * y * a;
        syb += w * y * b;
        m *= 2;
    }
    let det = saa * sbb - sab * sab;
    let n2 = (sya * sbb - syb * sab) / det;
    let k2 = (syb * saa - sya * sab) / det;
    let (n, k) = (n2.sqrt(), k2.sqrt());
    assert!((n / p.gyro.noise_density - 1.0).abs() < 0.05, "N {n}");
    assert!((k / p.gyro.random_walk - 1.0).abs() < 0.25, "K {k}");
}

fn sim_bytes(args: &[&str]) -> Vec<u8> {
    let out = Command::new(env!("CARGO_BIN_EXE_imu-sim"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

#[test]
fn the_arduino_format_round_trips_through_imu_capture() {
    for extra in [&[][..], &["--jitter", "1.2"][..]] {
        let mut args = vec!["circle", "--sensor", "mpu9250", "--seed", "3"];
        args.extend_from_slice(extra);
        let si = sim_bytes(&args);
        let mut raw_args = args.clone();
        raw_args.extend_from_slice(&["--format", "arduino7"]);
        let log = sim_bytes(&raw_args);
        let mut child = Command::new(env!("CARGO_BIN_EXE_imu-capture"))
            .args(["--quiet", "--format", "arduino7"])
            .stdin(std::process::Stdio::piped())
            .stdout(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        use std::io::Write;
        child.stdin.take().unwrap().write_all(&log).unwrap();
        let out = child.wait_with_output().unwrap();
        assert!(out.stdout == si, "round trip differs with {extra:?}");
    }
}

#[test]
fn same_seed_same_bytes_other_seed_other_noise() {
    let a = sim_bytes(&["square", "--seed", "4", "--jitter", "0.5"]);
    let b = sim_bytes(&["square", "--seed", "4", "--jitter", "0.5"]);
    let c = sim_bytes(&["square", "--seed", "5", "--jitter", "0.5"]);
    assert!(a == b);
    assert!(a != c);
}

#[test]
fn params_hold_the_thesis_tables() {
    let dir = std::env::temp_dir().join(format!("imukit-sim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("p.json");
    sim_bytes(&[
        "static",
        "--duration",
        "1",
        "--sensor",
        "mpu9250",
        "--params",
        path.to_str().unwrap(),
    ]);
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(doc["format"], "imukit.sensor.v1");
    // Table 3.2: Sxx Syy Szz Sxy Sxz Syz, O in counts at 16384 LSB/g (converted to m/s²).
    let s = &doc["accel"]["S"];
    for (i, j, v) in [
        (0, 0, 1.0928),
        (1, 1, 1.04),
        (2, 2, 1.0893),
        (0, 1, 0.0158),
        (0, 2, 0.0108),
        (1, 2, 0.0185),
    ] {
        assert_eq!(s[i][j].as_f64().unwrap(), v);
        assert_eq!(s[j][i].as_f64().unwrap(), v);
    }
    for (i, c) in [-158.9248, 3.2768, 26.2144].iter().enumerate() {
        assert!((doc["accel"]["O"][i].as_f64().unwrap() - c * G / 16384.0).abs() < 1e-12);
    }
    // Table 3.3: gyro offsets in counts at 131 LSB/(°/s), in rad/s.
    for (i, c) in [50.22, -167.16, -155.86].iter().enumerate() {
        let expected = (c / 131.0f64).to_radians();
        assert!((doc["gyro"]["O"][i].as_f64().unwrap() - expected).abs() < 1e-15);
    }
    // The file reads back as a sensor and gives the same bytes.
    let a = sim_bytes(&["square", "--sensor", "mpu9250"]);
    let b = sim_bytes(&["square", "--sensor", path.to_str().unwrap()]);
    assert!(a == b);
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn vibration_band_is_gaussian_noise_of_its_rms_within_its_band() {
    // An ideal sensor at rest with a 20–40 Hz band of 0.5 m/s² RMS: the accelerometer's
    // variance summed over the axes within 5 % of 0.25 m²/s⁴, 99 % of the Welch power
    // of the band's axis inside 20–40 Hz, excess kurtosis within ±0.2 (Gaussian), the
    // gyroscope's share 0.02 rad/s per m/s².
    let sim = |extra: &[&str]| {
        let mut args = vec!["--sensor", "ideal", "--seed", "4"];
        args.extend_from_slice(extra);
        args.extend_from_slice(&["static", "--duration", "120"]);
        crate::common::run(env!("CARGO_BIN_EXE_imu-sim"), &args, None)
    };
    let data = sim(&["--vibration-band", "20,40,0.5"]);
    let text = String::from_utf8(data.clone()).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    let n = rows.len() as f64;
    let var = |c: usize| {
        let m = rows.iter().map(|r| r[c]).sum::<f64>() / n;
        rows.iter().map(|r| (r[c] - m).powi(2)).sum::<f64>() / n
    };
    let acc: f64 = (1..=3).map(var).sum();
    let gyro: f64 = (4..=6).map(var).sum();
    assert!(
        (acc / 0.25 - 1.0).abs() < 0.05,
        "accelerometer variance {acc}"
    );
    assert!(
        (gyro / (0.25 * 0.02f64.powi(2)) - 1.0).abs() < 0.05,
        "gyro variance {gyro}"
    );
    // The axis that carries most of it: its spectrum and its kurtosis.
    let axis = (1..=3).max_by(|&a, &b| var(a).total_cmp(&var(b))).unwrap();
    let name = ["", "ax", "ay", "az"][axis];
    let psd = crate::common::run(
        env!("CARGO_BIN_EXE_imu-noise"),
        &["psd", "--columns", name, "--segment", "512"],
        Some(&data),
    );
    let (mut inside, mut total) = (0.0, 0.0);
    for line in String::from_utf8(psd).unwrap().lines().skip(1) {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        total += v[1];
        if (19.0..=41.0).contains(&v[0]) {
            inside += v[1];
        }
    }
    assert!(
        inside / total > 0.99,
        "{} of the power in the band",
        inside / total
    );
    let m = rows.iter().map(|r| r[axis]).sum::<f64>() / n;
    let m2 = rows.iter().map(|r| (r[axis] - m).powi(2)).sum::<f64>() / n;
    let m4 = rows.iter().map(|r| (r[axis] - m).powi(4)).sum::<f64>() / n;
    let kurtosis = m4 / (m2 * m2) - 3.0;
    assert!(kurtosis.abs() < 0.2, "excess kurtosis {kurtosis}");
    // Bad bands are usage errors.
    let o = crate::common::output(
        env!("CARGO_BIN_EXE_imu-sim"),
        &["--vibration-band", "40,20,0.5", "static"],
        b"",
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("HI above LO"));
}
