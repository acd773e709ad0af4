//! The second threads (the table reader reading ahead, the pipelined table writer,
//! imu-integrate's filter and smoother threads, imu-est rts's columns): the same bytes
//! as on one thread, for the tools that write most, on inputs many blocks long; and
//! rows that come slowly (a live capture's) leave the writer without waiting for a
//! block to fill.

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
        // Its columns on two threads, each reusing one buffer of steps.
        (env!("CARGO_BIN_EXE_imu-est"), &["--model", "rts", "--sd"]),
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

/// Data rows that `bin args` wrote while its input, the first 400 rows of `input` fed
/// at 1000 rows a second on a pipe, stayed open (up to 1 s after the last).
fn rows_out_while_open(bin: &str, args: &[&str], input: &[u8]) -> usize {
    use std::io::{BufRead, BufReader, Write};
    use std::process::Stdio;
    use std::time::{Duration, Instant};
    let mut child = Command::new(bin)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("the tool starts");
    let stdout = child.stdout.take().expect("piped");
    let (tx, rx) = std::sync::mpsc::channel();
    let reader = std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines() {
            if line.is_err() || tx.send(()).is_err() {
                break;
            }
        }
    });
    let mut stdin = child.stdin.take().expect("piped");
    let lines: Vec<&[u8]> = input.split_inclusive(|&b| b == b'\n').collect();
    for chunk in lines[..401].chunks(10) {
        stdin.write_all(&chunk.concat()).unwrap();
        stdin.flush().unwrap();
        std::thread::sleep(Duration::from_millis(10));
    }
    let start = Instant::now();
    let mut seen = 0usize;
    while let Some(left) = Duration::from_secs(1).checked_sub(start.elapsed()) {
        match rx.recv_timeout(left) {
            Ok(()) => seen += 1,
            Err(_) => break,
        }
        if seen == 401 {
            break;
        }
    }
    drop(stdin);
    child.wait().unwrap();
    reader.join().unwrap();
    // Less the header.
    seen.saturating_sub(1)
}

#[test]
fn a_live_stream_flows_through_without_waiting_for_a_block() {
    // A writer that held rows for a block of 1024 (or a 64 KiB buffer) would show none
    // of the 400 before the pipe closes; this one lets a row wait ~100 ms at most while
    // rows keep coming (the last ~100 ms of them wait for the next rows or the end).
    let data = run(
        env!("CARGO_BIN_EXE_imu-sim"),
        &["static", "--duration", "3", "--seed", "5"],
        None,
    );
    for (bin, args) in [
        (
            env!("CARGO_BIN_EXE_imu-capture"),
            &["-q", "--format", "csv"][..],
        ),
        (env!("CARGO_BIN_EXE_imu-est"), &["--model", "point"][..]),
    ] {
        let seen = rows_out_while_open(bin, args, &data);
        assert!(
            seen >= 200,
            "{bin} {args:?}: {seen} of 400 rows out while its input was open"
        );
    }
}

#[test]
fn a_passthrough_copies_a_number_only_where_formatting_it_writes_the_same() {
    // Enough rows to be read ahead, where the helper marks the texts that
    // are the writer's own; the others (padded, too long, exponents, a plus sign,
    // blanks, integers ending in zero) must come out as the writer formats them.
    use imukit::table::{parse_f64, write_f64};
    let mut digits = zmij::Buffer::new();
    let mut own = |v: f64| {
        let mut out = Vec::new();
        write_f64(&mut out, &mut digits, v, None);
        String::from_utf8(out).expect("ascii")
    };
    let mut input = String::from("t,ax,ay,az,gx,gy,gz\n");
    for i in 0..20_000 {
        let v = (i as f64 * 0.731).sin() * 10f64.powi(i % 7 - 3);
        let others = match i % 6 {
            0 => format!("{}0", own(v)),
            1 => format!("{v:.20}"),
            2 => format!("{v:e}"),
            3 => format!("+{}", own(v.abs())),
            4 => format!(" {} ", own(v)),
            _ => ["10.0", "-0.0", "0.0", "100.0", "3.0", "1e16"][(i / 6 % 6) as usize].to_string(),
        };
        input.push_str(&format!(
            "{},{},{others},{},{},{others},{}\n",
            own(i as f64 * 0.005),
            own(v),
            own(v * 1e-3),
            own(-v / 3.0),
            own(v + 1e-9)
        ));
    }
    let mut expected = String::from("t,ax,ay,az,gx,gy,gz\n");
    for line in input.lines().skip(1) {
        let fields: Vec<String> = line
            .split(',')
            .map(|f| own(parse_f64(f.as_bytes()).expect("a number")))
            .collect();
        expected.push_str(&fields.join(","));
        expected.push('\n');
    }
    for one in [false, true] {
        let out = with_threads(
            env!("CARGO_BIN_EXE_imu-capture"),
            &["-q", "--format", "csv"],
            input.as_bytes(),
            one,
        );
        let out = String::from_utf8(out).expect("utf-8");
        let first_difference = out.lines().zip(expected.lines()).position(|(a, b)| a != b);
        assert_eq!(first_difference, None, "one thread: {one}");
        assert_eq!(out.len(), expected.len(), "one thread: {one}");
    }
}
