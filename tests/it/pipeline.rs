//! The second threads (the table reader reading ahead, the pipelined table writer,
//! imu-integrate's filter and smoother threads): the same bytes as on one thread, for
//! the tools that write most, on inputs many blocks long.

use std::process::Command;

use crate::common::{output_of, run};

/// `bin args` on `input`, formatting on its own thread or (`IMUKIT_THREADS=1`) not.
fn with_threads(bin: &str, args: &[&str], input: &[u8], one: bool) -> Vec<u8> {
    let mut cmd = Command::new(bin);
    cmd.args(args);
    if one {
        cmd.env("IMUKIT_THREADS", "1");
    } else {
        cmd.env_remove("IMUKIT_THREADS");
    }
    let out = output_of(&mut cmd, input);
    assert!(
        out.status.success(),
        "{bin} {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

#[test]
fn every_writer_thread_count_writes_the_same_bytes() {
    // 12 s at 1 kHz: ~12 blocks of rows, a partial one at the end.
    let data = run(
        env!("CARGO_BIN_EXE_imu-sim"),
        &["--rate", "1000", "multipos", "--seed", "3"],
        None,
    );
    let data = &data[..data
        .iter()
        .enumerate()
        .filter(|(_, b)| **b == b'\n')
        .nth(12_345)
        .unwrap()
        .0
        + 1];
    let cases: &[(&str, &[&str])] = &[
        (
            env!("CARGO_BIN_EXE_imu-capture"),
            &["-q", "--format", "csv"],
        ),
        (env!("CARGO_BIN_EXE_imu-est"), &["--model", "sg", "-n", "9"]),
        (
            env!("CARGO_BIN_EXE_imu-est"),
            &["--model", "quad", "-n", "5", "--precision", "6"],
        ),
        (env!("CARGO_BIN_EXE_imu-attitude"), &["--bias"]),
        (env!("CARGO_BIN_EXE_imu-integrate"), &[]),
        (
            env!("CARGO_BIN_EXE_imu-integrate"),
            &["--zupt", "--smooth", "--sd"],
        ),
    ];
    // With a still column, imu-integrate's filter runs forward while the rest is read.
    let labelled = run(env!("CARGO_BIN_EXE_imu-detect"), &[], Some(data));
    let labelled_cases: &[(&str, &[&str])] = &[(
        env!("CARGO_BIN_EXE_imu-integrate"),
        &["--zupt", "--smooth", "--sd", "--zaru"],
    )];
    let inputs = cases
        .iter()
        .map(|c| (c, data))
        .chain(labelled_cases.iter().map(|c| (c, &labelled[..])));
    for ((bin, args), data) in inputs {
        let piped = with_threads(bin, args, data, false);
        let direct = with_threads(bin, args, data, true);
        assert!(
            piped.len() > 12_000 * 20,
            "{bin} {args:?}: {} bytes",
            piped.len()
        );
        assert!(piped == direct, "{bin} {args:?}: the outputs differ");
    }
}
