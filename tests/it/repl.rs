//! `imu`, the REPL: a pipeline in it writes the bytes the same pipeline of binaries
//! writes in a shell, and in a terminal Tab completes a tool's flags.

use crate::common;

use std::process::Command;

const IMU: &str = env!("CARGO_BIN_EXE_imu");

/// A directory removed when the value is dropped.
fn temp_dir() -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix("imukit-repl-test-")
        .tempdir()
        .unwrap()
}

#[test]
fn a_pipeline_in_the_repl_is_the_same_pipeline_of_binaries() {
    let root = temp_dir();
    let dir = root.path();
    // The shell's way.
    let sq = common::run(
        env!("CARGO_BIN_EXE_imu-sim"),
        &["--seed", "3", "square"],
        None,
    );
    let est = common::run(
        env!("CARGO_BIN_EXE_imu-est"),
        &["--model", "quad", "-n", "5"],
        Some(&sq),
    );
    let labelled = common::run(
        env!("CARGO_BIN_EXE_imu-detect"),
        &["--detector", "aided", "--window", "0.2"],
        Some(&est),
    );
    let shell = common::run(
        env!("CARGO_BIN_EXE_imu-integrate"),
        &["--zupt", "--smooth"],
        Some(&labelled),
    );
    // The REPL's way, from a script on stdin.
    let out = dir.join("traj.csv");
    let script = format!(
        "sq = sim --seed 3 square\n\
         sq | est --model quad -n 5 | detect --detector aided --window 0.2 | integrate --zupt --smooth > {}\n",
        out.display()
    );
    common::run(IMU, &[], Some(script.as_bytes()));
    let repl = std::fs::read(&out).unwrap();
    assert!(shell.len() > 100_000);
    assert!(repl == shell, "the REPL's bytes differ from the shell's");
}

#[test]
fn a_failing_script_keeps_going_and_exits_1() {
    let root = temp_dir();
    let dir = root.path();
    let script = dir.join("s.imu");
    let result = dir.join("rows.txt");
    std::fs::write(
        &script,
        format!(
            "x = sim static --duration 1\nx | est --model nonsense\nx | noise hist --bins 4 > {}\n",
            result.display()
        ),
    )
    .unwrap();
    let out = Command::new(IMU).arg(&script).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("line 2: est:"), "{err}");
    // The command after the error ran, on the table bound before it.
    assert!(std::fs::read_to_string(&result).unwrap().lines().count() > 4);
}

#[test]
fn tab_completes_a_tools_flags_in_a_terminal() {
    let root = temp_dir();
    let home = root.path().join("home");
    std::fs::create_dir_all(&home).unwrap();
    let mut cmd = Command::new(IMU);
    // Keep the user's history out of the test.
    cmd.env("HOME", &home)
        .env("XDG_DATA_HOME", home.join("data"));
    let mut p = match rexpect::session::spawn_command(cmd, Some(10_000)) {
        Ok(p) => p,
        Err(e) => {
            crate::common::skip(&format!("no pseudo-terminal here ({e})"));
            return;
        }
    };
    p.exp_string("imu> ").unwrap();
    p.send("sq = sim static --dur").unwrap();
    p.send("\t").unwrap();
    p.flush().unwrap();
    // The only flag starting so is completed in place.
    p.exp_string("--duration").unwrap();
    p.send_line(" 1").unwrap();
    // Binding says what was bound.
    p.exp_regex(r"sq: 201 rows, 7 columns, t 0\.000 .+ 1\.000 s")
        .unwrap();
    p.exp_string("imu> ").unwrap();
    p.send_line("tables").unwrap();
    p.exp_regex(r"sq\s+201 rows").unwrap();
    p.send_line("quit").unwrap();
    p.exp_eof().unwrap();
    // The session was written to the history in the data directory.
    let history = std::fs::read_to_string(home.join("data/imukit/history.txt")).unwrap();
    assert!(
        history.contains("sq = sim static --duration 1"),
        "{history}"
    );
}

#[test]
fn ctrl_c_stops_a_long_command_and_keeps_the_session() {
    let root = temp_dir();
    let home = root.path().join("home-ctrl-c");
    std::fs::create_dir_all(&home).unwrap();
    let mut cmd = Command::new(IMU);
    cmd.env("HOME", &home)
        .env("XDG_DATA_HOME", home.join("data"));
    let mut p = match rexpect::session::spawn_command(cmd, Some(20_000)) {
        Ok(p) => p,
        Err(e) => {
            crate::common::skip(&format!("no pseudo-terminal here ({e})"));
            return;
        }
    };
    p.exp_string("imu> ").unwrap();
    p.send_line("small = sim static --duration 1").unwrap();
    p.exp_string("imu> ").unwrap();
    // Ten hours at 200 Hz: minutes of work, stopped after a moment.
    p.send_line("big = sim static --duration 36000").unwrap();
    std::thread::sleep(std::time::Duration::from_millis(700));
    p.send_control('c').unwrap();
    p.exp_string("interrupted").unwrap();
    p.exp_string("imu> ").unwrap();
    p.send_line("tables").unwrap();
    p.exp_regex(r"small\s+201 rows").unwrap();
    p.send_line("quit").unwrap();
    p.exp_eof().unwrap();
    let history = std::fs::read_to_string(home.join("data/imukit/history.txt")).unwrap();
    assert!(
        history.contains("big = sim static --duration 36000"),
        "{history}"
    );
}

#[test]
fn garbage_commands_never_panic() {
    let lines = [
        "| | |",
        "= = =",
        "x = ",
        "> ",
        "sweep",
        "sweep est -n 1..3 on",
        "sweep est -n 9..1 on x",
        "show",
        "show nothing 3",
        "load",
        "load /nonexistent/file.csv",
        "save x",
        ":time",
        "help nothing",
        "'unbalanced",
        "sim --rate -1 static",
        "x = sim static --duration 0.05",
        "x | est --model quad -n 5 | | eval",
        "x | eval x x x",
        "sweep est -n 1..3 on x | integrate | eval x",
        "show x nope",
        "drop x x",
        "\u{0}\u{1}\u{ff}",
    ];
    let script = lines.join("\n");
    let out = Command::new(IMU)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .and_then(|mut c| {
            use std::io::Write;
            c.stdin.take().unwrap().write_all(script.as_bytes())?;
            c.wait_with_output()
        })
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    // One line per failed command, plus the summary.
    for l in err.lines() {
        assert!(l.starts_with("imu: "), "{l}");
    }
}
