//! The Ferraris protocol (six faces, a turn about each axis) against the parameters
//! `imu-sim` used: gyro scale, misalignment and offset, accelerometer scale and offset,
//! the turns of another session after calibration; what the static detector makes of
//! a turn about the vertical axis; hand-marked sections; refusals and warnings.

use std::process::Command;

use imukit::calib::check::check;
use imukit::calib::fit::{self, FitOptions, ProtocolChoice};
use imukit::calib::sections::{FACE_NAMES, Sections, TURN_NAMES};
use imukit::sensor::{AccelRange, GyroRange};
use imukit::sim::Simulator;
use imukit::sim::motions::ferraris;
use imukit::sim::sensor::{Preset, SensorParams};
use rand::{Rng, SeedableRng};

const G: f64 = 9.80665;
const RATE: f64 = 102.4;

/// An MPU-9250 with the thesis's accelerometer errors and a gyroscope off by 0.97–1.03
/// in scale with up to 1 % misalignment, drawn from `seed`.
fn sensor(seed: u64) -> SensorParams {
    let mut p = SensorParams::preset(Preset::Mpu9250, AccelRange::G2, GyroRange::Dps500, G);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    for i in 0..3 {
        for j in 0..3 {
            p.gyro.s[i][j] = if i == j {
                rng.random_range(0.97..1.03)
            } else {
                rng.random_range(-0.01..0.01)
            };
        }
    }
    p
}

struct Session {
    t: Vec<f64>,
    cols: Vec<Vec<f64>>,
    still: Vec<bool>,
}

impl Session {
    fn col(&self, i: usize) -> &[f64] {
        &self.cols[i]
    }
    fn accel(&self) -> [&[f64]; 3] {
        [self.col(0), self.col(1), self.col(2)]
    }
    fn gyro(&self) -> [&[f64]; 3] {
        [self.col(3), self.col(4), self.col(5)]
    }
}

/// A session: the faces held `hold` s after a 3 s rest, turns of `angle`° in 4 s.
fn session(params: &SensorParams, hold: f64, angle: f64, seed: u64) -> Session {
    let motion = ferraris(3.0, hold, 2.0, 4.0, angle.to_radians());
    let mut s = Session {
        t: Vec::new(),
        cols: vec![Vec::new(); 6],
        still: Vec::new(),
    };
    for x in Simulator::new(motion, params.clone(), RATE, seed) {
        s.t.push(x.t);
        s.still.push(x.truth.still);
        for (c, v) in s.cols.iter_mut().zip(x.reading.si) {
            c.push(v);
        }
    }
    s
}

fn fit_session(s: &Session, opts: &FitOptions) -> fit::Fitted {
    fit::fit(&s.t, s.accel(), Some(s.gyro()), opts).unwrap()
}

#[test]
fn simulated_sessions_recover_the_gyro_and_accelerometer() {
    // Holds from 2 to 10 s, both senses of turning.
    for (seed, hold, angle) in [
        (1, 2.0, 360.0),
        (2, 5.0, -360.0),
        (3, 10.0, 360.0),
        (4, 3.0, -360.0),
    ] {
        let p = sensor(seed);
        let s = session(&p, hold, angle, seed);
        let f = fit_session(&s, &FitOptions::default());
        assert_eq!(
            f.protocol,
            imukit::calib::file::Protocol::Ferraris,
            "seed {seed}"
        );
        let (gyro, accel) = (&f.file.gyro, &f.file.accel);
        for i in 0..3 {
            // The scale of each axis: the row norm of S⁻¹ (V per true rate), as imucal's K.
            let truth_k = (0..3).map(|j| p.gyro.s[i][j].powi(2)).sum::<f64>().sqrt();
            let k = gyro.stats.scale.unwrap()[i];
            let s_inv = nalgebra::Matrix3::from_fn(|r, c| p.gyro.s[r][c])
                .try_inverse()
                .unwrap();
            let truth_k_inv = s_inv.row(i).norm();
            assert!(
                (k / truth_k_inv - 1.0).abs() < 0.002,
                "seed {seed} axis {i}: scale {k} vs {truth_k_inv} (S row norm {truth_k})"
            );
            for j in 0..3 {
                let e = (gyro.s[i][j] - p.gyro.s[i][j]).abs();
                assert!(
                    e < 0.002,
                    "seed {seed}: S_g[{i}][{j}] {} vs {}",
                    gyro.s[i][j],
                    p.gyro.s[i][j]
                );
                let e = (accel.s[i][j] - p.accel.s[i][j]).abs();
                assert!(
                    e < 0.002,
                    "seed {seed}: S_a[{i}][{j}] {} vs {}",
                    accel.s[i][j],
                    p.accel.s[i][j]
                );
            }
            let e = (gyro.o[i] - p.gyro.o[i]).abs().to_degrees();
            assert!(e < 0.02, "seed {seed} axis {i}: gyro offset off by {e} °/s");
            let e = (accel.o[i] - p.accel.o[i]).abs();
            assert!(
                e < 0.01,
                "seed {seed} axis {i}: accel offset off by {e} m/s²"
            );
        }
        // Another session of the same sensor, checked with this calibration: its turns.
        let other = session(&p, 4.0, angle, seed + 100);
        let report = check(&f.file, &other.t, other.accel(), Some(other.gyro()));
        assert_eq!(
            report.turns.len(),
            3,
            "seed {seed}: turns {:?}",
            report.turns
        );
        for tr in &report.turns {
            let miss = tr.angle_after_deg.abs() - 360.0;
            assert!(
                miss.abs() < 0.2 && tr.angle_after_deg.signum() == angle.signum(),
                "seed {seed}: the turn about {} integrates to {}°",
                tr.axis,
                tr.angle_after_deg
            );
        }
    }
}

#[test]
fn a_turn_about_the_vertical_is_not_static_and_orientations_are_counted() {
    let p = sensor(5);
    let s = session(&p, 3.0, 360.0, 5);
    let f = fit_session(
        &s,
        &FitOptions {
            protocol: ProtocolChoice::Multipos,
            ..FitOptions::default()
        },
    );
    // Every sample of every interval is still in truth (a window of slack at the edges).
    let slack = (0.1 * RATE) as usize;
    for iv in &f.intervals {
        let moving = (iv.start + slack..iv.end.saturating_sub(slack))
            .filter(|&i| !s.still[i])
            .count();
        assert_eq!(
            moving, 0,
            "interval {:.1}–{:.1} s holds {moving} moving samples",
            iv.t_start, iv.t_end
        );
    }
    // The six faces over more intervals (the rest and the holds around the turns).
    assert!(f.intervals.len() >= 11, "{} intervals", f.intervals.len());
    assert_eq!(f.orientations.len(), 6);
    assert_eq!(f.file.positions, Some(6));
    assert_eq!(f.file.orientations.as_ref().unwrap().len(), 6);
    // Six orientations cannot determine Frosio's nine parameters: the model is reduced.
    assert_eq!(f.reduced, Some(imukit::calib::file::TriadModel::Diagonal));
    // The gyro offset comes from rests only: the turns do not bias it.
    for i in 0..3 {
        let e = (f.file.gyro.o[i] - p.gyro.o[i]).abs().to_degrees();
        assert!(e < 0.02, "axis {i}: gyro offset off by {e} °/s");
    }
}

/// The sections of a simulated session from its truth: the longest still run on each
/// face, and for each turn the moving stretch between two still runs on one face.
fn sections_from_truth(s: &Session) -> String {
    let mut runs = Vec::new();
    let mut i = 0;
    while i < s.t.len() {
        let start = i;
        while i < s.t.len() && s.still[i] == s.still[start] {
            i += 1;
        }
        runs.push((s.still[start], start, i));
    }
    let face_of = |a: usize, b: usize| {
        let m =
            nalgebra::Vector3::from_fn(|k, _| s.cols[k][a..b].iter().sum::<f64>() / (b - a) as f64);
        let axis = m.iamax();
        2 * axis + usize::from(m[axis] < 0.0)
    };
    let mut faces: [Option<(usize, usize)>; 6] = [None; 6];
    let mut turns: [Option<(usize, usize)>; 3] = [None; 3];
    for (k, &(still, a, b)) in runs.iter().enumerate() {
        if still {
            let f = face_of(a, b);
            if faces[f].is_none_or(|(x, y)| y - x < b - a) {
                faces[f] = Some((a, b));
            }
        } else if k > 0 && k + 1 < runs.len() {
            let (before, after) = (runs[k - 1], runs[k + 1]);
            if face_of(before.1, before.2) == face_of(after.1, after.2) {
                let w = nalgebra::Vector3::from_fn(|c, _| {
                    s.cols[3 + c][a..b].iter().sum::<f64>() / RATE
                });
                turns[w.iamax()] = Some((a, b));
            }
        }
    }
    let mut text = String::from(",start,end\n");
    for (name, r) in FACE_NAMES
        .iter()
        .zip(faces)
        .chain(TURN_NAMES.iter().zip(turns))
    {
        let (a, b) = r.unwrap_or_else(|| panic!("no {name} in the truth"));
        text.push_str(&format!("{name},{a},{b}\n"));
    }
    text
}

#[test]
fn marked_sections_agree_with_the_sections_found() {
    let p = sensor(6);
    let s = session(&p, 4.0, -360.0, 6);
    let found = fit_session(&s, &FitOptions::default());
    let csv = sections_from_truth(&s);
    let sections = Sections::parse(&csv).unwrap();
    let marked = fit_session(
        &s,
        &FitOptions {
            sections: Some(sections),
            ..FitOptions::default()
        },
    );
    assert_eq!(marked.threshold, None);
    let (a, b) = (&found.file.gyro, &marked.file.gyro);
    for i in 0..3 {
        let d = (a.o[i] - b.o[i]).abs().to_degrees();
        assert!(d < 0.01, "axis {i}: offsets differ by {d} °/s");
        let (ka, kb) = (a.stats.scale.unwrap()[i], b.stats.scale.unwrap()[i]);
        assert!(
            (ka / kb - 1.0).abs() < 5e-4,
            "axis {i}: scales {ka} vs {kb}"
        );
        let d = (found.file.accel.o[i] - marked.file.accel.o[i]).abs();
        assert!(d < 0.005, "axis {i}: accel offsets differ by {d}");
    }
    // imucal's JSON section list reads the same.
    let json = format!(
        "{{{}}}",
        csv.lines()
            .skip(1)
            .map(|l| {
                let f: Vec<&str> = l.split(',').collect();
                format!("\"{}\":{{\"start\":{},\"end\":{}}}", f[0], f[1], f[2])
            })
            .collect::<Vec<_>>()
            .join(",")
    );
    assert_eq!(Sections::parse(&json).unwrap(), sections);
}

#[test]
fn section_lists_that_cannot_be_right_are_refused() {
    let base = "x_p,0,10\nx_a,10,20\ny_p,20,30\ny_a,30,40\nz_p,40,50\nz_a,50,60\nx_rot,60,70\ny_rot,70,80\n";
    let err = Sections::parse(&format!(",start,end\n{base}"))
        .unwrap_err()
        .to_string();
    assert!(err.contains("lacks z_rot"), "{err}");
    let err = Sections::parse(&format!(",start,end\n{base}z_rot,90,80\n"))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("z_rot") && err.contains("not after its start"),
        "{err}"
    );
    let err = Sections::parse(&format!(",start,end\n{base}w_rot,80,90\n"))
        .unwrap_err()
        .to_string();
    assert!(err.contains("unknown section `w_rot`"), "{err}");
    let err = Sections::parse(&format!(",start,end\n{base}z_rot,80,-1\n"))
        .unwrap_err()
        .to_string();
    assert!(err.contains("not a sample index"), "{err}");
    let err = Sections::parse("a,b\n1,2\n").unwrap_err().to_string();
    assert!(err.contains("`start` and `end`"), "{err}");

    // Through the tool: a list reaching past the recording, one line, exit 1.
    let dir = std::env::temp_dir().join(format!("imukit-sections-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let list = dir.join("sections.csv");
    std::fs::write(&list, format!(",start,end\n{base}z_rot,80,90000\n")).unwrap();
    let sim = Command::new(env!("CARGO_BIN_EXE_imu-sim"))
        .args(["static", "--duration", "5"])
        .output()
        .unwrap();
    let out = crate::calib::calib_bin(
        &["fit", "--sections", list.to_str().unwrap()],
        Some(&sim.stdout),
    );
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("reaches sample 90000") && err.contains("1001 rows"),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1, "{err}");
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn a_clipped_turn_is_said_and_a_session_without_turns_is_not_taken_for_ferraris() {
    // ±250 °/s and a 360° turn in 2 s (a peak of 340 °/s): the range clips the turns.
    let sim = Command::new(env!("CARGO_BIN_EXE_imu-sim"))
        .args([
            "--sensor",
            "mpu9250",
            "--gyro-range",
            "250",
            "ferraris",
            "--turn",
            "2",
        ])
        .output()
        .unwrap();
    let out = crate::calib::calib_bin(&["fit"], Some(&sim.stdout));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(out.status.success(), "{err}");
    assert!(err.contains("the gyroscope's range"), "{err}");

    let still = Command::new(env!("CARGO_BIN_EXE_imu-sim"))
        .args(["static", "--duration", "20"])
        .output()
        .unwrap();
    let out = crate::calib::calib_bin(&["fit", "--protocol", "ferraris"], Some(&still.stdout));
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("not a Ferraris recording: 1 of the six faces"),
        "{err}"
    );
}
