//! Behaviour every tool shares: a closed stdout ends quietly, garbage never panics.

use std::io::{BufRead, BufReader, Write};
use std::process::{Command, Stdio};

const TOOLS: &[(&str, &str)] = &[("imu-capture", env!("CARGO_BIN_EXE_imu-capture"))];
// imu-sim reads no data input; its hostile inputs are its options and waypoint files (tests/cmd).

fn arduino_log(rows: usize) -> Vec<u8> {
    let mut s = Vec::new();
    for i in 0..rows {
        writeln!(s, "{} {} 16384 {} 0 -3 5", i % 100, -(i as i64 % 50), i % 7).unwrap();
    }
    s
}

#[test]
fn a_closed_stdout_ends_quietly_with_exit_0() {
    let mut child = Command::new(TOOLS[0].1)
        .args(["--format", "arduino7"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || {
        let _ = stdin.write_all(&arduino_log(300_000));
    });
    let mut first = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    assert_eq!(first, "t,ax,ay,az,gx,gy,gz\n");
    // stdout is dropped here: the next write fails with EPIPE.
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// A small deterministic generator of hostile inputs.
fn garbage(seed: u64) -> Vec<u8> {
    let mut s = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    let mut next = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 33) as usize
    };
    let pieces: [&[u8]; 14] = [
        b"t,ax,ay,az,gx,gy,gz\n",
        b"0,1,2,3,4,5,6\n",
        b"1 2 3 4 5 6 7\n",
        b"NaN",
        b"-32769",
        b"1e400",
        b",,,\n",
        b"\"unterminated",
        b"\xff\xfe\x00",
        b"#timestamp [ns],w_RS_S_x [rad s^-1]\n",
        b"Time (s),Gyroscope X (deg/s),Accelerometer X (g)\n",
        b"\n",
        b" ; \t",
        b"99999999999999999999999",
    ];
    let mut out = Vec::new();
    for _ in 0..(next() % 40) {
        out.extend_from_slice(pieces[next() % pieces.len()]);
    }
    out
}

/// Every tool that reads a table, with the arguments it is fuzzed with.
const READERS: &[(&str, &str, &[&str])] = &[
    ("imu-noise", env!("CARGO_BIN_EXE_imu-noise"), &[]),
    ("imu-noise", env!("CARGO_BIN_EXE_imu-noise"), &["allan"]),
    ("imu-calib", env!("CARGO_BIN_EXE_imu-calib"), &["fit"]),
    (
        "imu-svg",
        env!("CARGO_BIN_EXE_imu-svg"),
        &["--plot", "time"],
    ),
    ("imu-svg", env!("CARGO_BIN_EXE_imu-svg"), &["--plot", "xy"]),
    (
        "imu-est",
        env!("CARGO_BIN_EXE_imu-est"),
        &["--model", "quad"],
    ),
    (
        "imu-est",
        env!("CARGO_BIN_EXE_imu-est"),
        &["--model", "rts"],
    ),
    ("imu-detect", env!("CARGO_BIN_EXE_imu-detect"), &[]),
    ("imu-integrate", env!("CARGO_BIN_EXE_imu-integrate"), &[]),
    (
        "imu-integrate",
        env!("CARGO_BIN_EXE_imu-integrate"),
        &["--zupt", "--smooth", "--sd"],
    ),
    (
        "imu-fuse",
        env!("CARGO_BIN_EXE_imu-fuse"),
        &["--geometry", "tetra", "--sd"],
    ),
];

#[test]
fn no_table_makes_a_reader_panic() {
    let mut inputs: Vec<Vec<u8>> = (0..40u64).map(garbage).collect();
    // Well-formed tables that are too short, constant, or have non-finite values.
    inputs.push(b"t,ax,ay,az,gx,gy,gz\n".to_vec());
    inputs.push(b"t,ax,ay,az,gx,gy,gz\n0,0,0,9.8,0,0,0\n".to_vec());
    inputs.push(b"t,ax,ay,az,gx,gy,gz,px,py\n0,0,0,9.8,0,0,0,0,0\n0.01,0,0,9.8,0,0,0,0,0\n0.02,0,0,9.8,0,0,0,0,0\n".to_vec());
    inputs.push(b"t,ax,ay,az,gx,gy,gz\n0,inf,0,9.8,0,0,0\n".to_vec());
    for input in &inputs {
        for (name, bin, args) in READERS {
            let mut child = Command::new(bin)
                .args(*args)
                .stdin(Stdio::piped())
                .stdout(Stdio::piped())
                .stderr(Stdio::piped())
                .spawn()
                .unwrap();
            let mut stdin = child.stdin.take().unwrap();
            let data = input.clone();
            let writer = std::thread::spawn(move || {
                let _ = stdin.write_all(&data);
            });
            let out = child.wait_with_output().unwrap();
            writer.join().unwrap();
            let err = String::from_utf8_lossy(&out.stderr);
            assert!(
                matches!(out.status.code(), Some(0..=2)),
                "{name} {args:?} exited {:?} on {:?}: {err}",
                out.status.code(),
                String::from_utf8_lossy(input)
            );
            assert!(!err.contains("panicked"), "{name} {args:?}: {err}");
        }
    }
}

#[test]
fn no_input_makes_a_tool_panic() {
    let formats = ["auto", "arduino7", "csv", "xio", "euroc"];
    for seed in 0..150u64 {
        let input = garbage(seed);
        let format = formats[seed as usize % formats.len()];
        for (name, bin) in TOOLS {
            let mut child = Command::new(bin)
                .args(["--format", format])
                .stdin(Stdio::piped())
                .stdout(Stdio::piped())
                .stderr(Stdio::piped())
                .spawn()
                .unwrap();
            child.stdin.take().unwrap().write_all(&input).unwrap();
            let out = child.wait_with_output().unwrap();
            let err = String::from_utf8_lossy(&out.stderr);
            assert!(
                matches!(out.status.code(), Some(0 | 1)),
                "{name} --format {format} exited {:?} on {:?}: {err}",
                out.status.code(),
                String::from_utf8_lossy(&input)
            );
            assert!(!err.contains("panicked"), "{name}: {err}");
            if out.status.code() == Some(1) {
                let last = err.lines().last().unwrap_or("");
                assert!(last.starts_with(&format!("{name}: ")), "{err}");
            }
        }
    }
}
