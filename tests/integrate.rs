//! `imu-integrate` and `imu-eval`: an ideal sensor integrates back to the truth, and
//! the evaluation measures what it should.

use std::process::Command;

static CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

fn temp(name: &str) -> std::path::PathBuf {
    let k = CALLS.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
    let dir = std::env::temp_dir().join(format!("imukit-integrate-{}-{k}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn eval_of(motion: &[&str], integrate: &[&str], eval: &[&str]) -> serde_json::Value {
    let truth = temp("truth.csv");
    let data = temp("data.csv");
    let traj = temp("traj.csv");
    let mut sim_args = motion.to_vec();
    sim_args.extend([
        "--truth",
        truth.to_str().unwrap(),
        "-o",
        data.to_str().unwrap(),
    ]);
    assert!(
        Command::new(env!("CARGO_BIN_EXE_imu-sim"))
            .args(&sim_args)
            .status()
            .unwrap()
            .success()
    );
    let mut i_args = integrate.to_vec();
    i_args.extend([data.to_str().unwrap(), "-o", traj.to_str().unwrap()]);
    assert!(
        Command::new(env!("CARGO_BIN_EXE_imu-integrate"))
            .args(&i_args)
            .status()
            .unwrap()
            .success()
    );
    let mut e_args = eval.to_vec();
    e_args.extend([truth.to_str().unwrap(), traj.to_str().unwrap()]);
    let out = Command::new(env!("CARGO_BIN_EXE_imu-eval"))
        .args(&e_args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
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
