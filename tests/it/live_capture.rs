//! Live capture through a real pseudo-terminal: `imu-capture --port` reads what a
//! fake Arduino writes into the other end, including garbage, a partial first line,
//! a signal, and a disconnect in the middle of a line.

use std::ffi::CStr;
use std::fs::File;
use std::io::{BufRead, BufReader, Read, Write};
use std::os::fd::{FromRawFd, OwnedFd};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::thread;
use std::time::Duration;

/// A pty pair: the master (our fake device) and the slave's path for imu-capture.
struct Pty {
    master: File,
    _slave: OwnedFd,
    path: String,
}

fn open_pty() -> Pty {
    let mut master = 0;
    let mut slave = 0;
    let mut name = [0 as libc::c_char; 128];
    // SAFETY: openpty writes two fds and a NUL-terminated name into our buffers.
    let rc = unsafe {
        libc::openpty(
            &mut master,
            &mut slave,
            name.as_mut_ptr(),
            std::ptr::null(),
            std::ptr::null(),
        )
    };
    assert_eq!(rc, 0, "openpty failed");
    // Children must not inherit the master, or closing ours would not hang up the line.
    // SAFETY: setting a flag on fds we own.
    unsafe {
        libc::fcntl(master, libc::F_SETFD, libc::FD_CLOEXEC);
        libc::fcntl(slave, libc::F_SETFD, libc::FD_CLOEXEC);
    }
    // Raw mode on the slave, so no echo or line editing touches the stream.
    // SAFETY: slave is a valid terminal fd; termios is fully initialised by tcgetattr.
    unsafe {
        let mut t: libc::termios = std::mem::zeroed();
        assert_eq!(libc::tcgetattr(slave, &mut t), 0);
        libc::cfmakeraw(&mut t);
        assert_eq!(libc::tcsetattr(slave, libc::TCSANOW, &t), 0);
    }
    // SAFETY: both fds are fresh and owned by us from here on.
    let (master, slave) = unsafe { (File::from_raw_fd(master), OwnedFd::from_raw_fd(slave)) };
    // SAFETY: openpty wrote a NUL-terminated path.
    let path = unsafe { CStr::from_ptr(name.as_ptr()) }
        .to_string_lossy()
        .into_owned();
    Pty {
        master,
        _slave: slave,
        path,
    }
}

fn spawn_capture(path: &str, extra: &[&str]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_imu-capture"))
        .args(["--port", path, "--format", "arduino7"])
        .args(extra)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("imu-capture starts")
}

/// Reads stdout lines on a thread, so the test can wait for a given number with a timeout.
fn line_channel(child: &mut Child) -> mpsc::Receiver<String> {
    let out = child.stdout.take().unwrap();
    let (tx, rx) = mpsc::channel();
    thread::spawn(move || {
        for line in BufReader::new(out).lines() {
            let Ok(line) = line else { break };
            if tx.send(line).is_err() {
                break;
            }
        }
    });
    rx
}

fn wait_for_lines(rx: &mpsc::Receiver<String>, n: usize) -> Vec<String> {
    let mut lines = Vec::new();
    while lines.len() < n {
        match rx.recv_timeout(Duration::from_secs(20)) {
            Ok(l) => lines.push(l),
            Err(_) => panic!("only {} of {n} lines arrived: {lines:?}", lines.len()),
        }
    }
    lines
}

fn stderr_of(child: &mut Child) -> String {
    let mut s = String::new();
    child.stderr.take().unwrap().read_to_string(&mut s).unwrap();
    s
}

const STREAM: &[u8] = b"4 -131 0 5\n\
16384 0 0 131 0 0 5\n\
\xff\xfe garbage from the line\n\
-16384 8192 0 0 -131 262 5\n\
1 2 3 4 5 6 7 8\n\
40000 0 0 0 0 0 5\n\
0 0 16384 0 0 0 4\n";

const EXPECTED: [&str; 4] = [
    "t,ax,ay,az,gx,gy,gz",
    "0.0,9.80665,0.0,0.0,0.017453292519943295,0.0,0.0",
    "0.005,-9.80665,4.903325,0.0,0.0,-0.017453292519943295,0.03490658503988659",
    "0.009,0.0,0.0,9.80665,0.0,0.0,0.0",
];

#[test]
fn keeps_every_complete_sample_before_a_disconnect() {
    let mut pty = open_pty();
    pty.master.write_all(STREAM).unwrap();
    let mut child = spawn_capture(&pty.path, &[]);
    let rx = line_channel(&mut child);
    let lines = wait_for_lines(&rx, EXPECTED.len());
    assert_eq!(lines, EXPECTED);
    // The device dies in the middle of a line.
    pty.master.write_all(b"123 45").unwrap();
    thread::sleep(Duration::from_millis(500));
    drop(pty);
    let status = child.wait().unwrap();
    let err = stderr_of(&mut child);
    assert!(status.success(), "exit {status:?}, stderr: {err}");
    assert!(
        rx.recv_timeout(Duration::from_secs(5)).is_err(),
        "no further rows"
    );
    assert!(err.contains("3 samples"), "{err}");
    assert!(err.contains("5 lines rejected"), "{err}");
    assert!(err.contains("ended: device disconnected"), "{err}");
    assert!(err.contains("the stream ended inside this line"), "{err}");
}

#[test]
fn stops_after_the_requested_samples() {
    let mut pty = open_pty();
    pty.master.write_all(STREAM).unwrap();
    let mut child = spawn_capture(&pty.path, &["--samples", "2"]);
    let rx = line_channel(&mut child);
    let status = child.wait().unwrap();
    assert!(status.success());
    let lines: Vec<String> = rx.iter().collect();
    assert_eq!(lines, EXPECTED[..3]);
    assert!(stderr_of(&mut child).contains("ended: limit reached"));
}

#[test]
fn ctrl_c_ends_cleanly_with_the_rows_read() {
    let mut pty = open_pty();
    pty.master.write_all(STREAM).unwrap();
    let mut child = spawn_capture(&pty.path, &[]);
    let rx = line_channel(&mut child);
    assert_eq!(wait_for_lines(&rx, EXPECTED.len()), EXPECTED);
    // SAFETY: sending a signal to our own child process.
    unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGINT) };
    let status = child.wait().unwrap();
    assert!(status.success());
    let err = stderr_of(&mut child);
    assert!(err.contains("ended: interrupted"), "{err}");
    drop(pty);
}

#[test]
fn a_missing_device_is_one_line_and_exit_1() {
    let out = Command::new(env!("CARGO_BIN_EXE_imu-capture"))
        .args(["--port", "/dev/imukit-no-such-device"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.starts_with("imu-capture: cannot open serial port /dev/imukit-no-such-device"));
}

fn spawn_with(path: &str, args: &[&str]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_imu-capture"))
        .args(["--port", path])
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("imu-capture starts")
}

#[test]
fn a_sketch_that_prints_floats_in_g_and_degrees_per_second() {
    // A header, then samples without time (the computer's clock gives it), CR LF line
    // ends, and a garbled line among them.
    let mut pty = open_pty();
    pty.master
        .write_all(b"ax,ay,az,gx,gy,gz\r\n0.0,0.0,1.0,0.0,0.0,0.0\r\ngar,bage\r\n0.5,0.0,1.0,90.0,0.0,0.0\r\n")
        .unwrap();
    let scale = "ax=g,ay=g,az=g,gx=deg/s,gy=deg/s,gz=deg/s";
    let mut child = spawn_with(&pty.path, &["--format", "csv", "--scale", scale]);
    let rx = line_channel(&mut child);
    let lines = wait_for_lines(&rx, 3);
    assert_eq!(lines[0], "t,ax,ay,az,gx,gy,gz");
    let row: Vec<f64> = lines[2].split(',').map(|v| v.parse().unwrap()).collect();
    assert_eq!(row[1], 0.5 * 9.80665);
    assert!((row[4] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    drop(pty);
    assert!(child.wait().unwrap().success());
    let err = stderr_of(&mut child);
    assert!(err.contains("2 samples"), "{err}");
    assert!(err.contains("1 lines rejected"), "{err}");
    assert!(err.contains("computer's clock"), "{err}");
}

#[test]
fn an_x_io_stream_is_recognised_by_its_header() {
    let mut pty = open_pty();
    pty.master
        .write_all(
            b"Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),\
Accelerometer X (g),Accelerometer Y (g),Accelerometer Z (g)\n\
10.000,0,0,0,0,0,1\n10.010,0,0,180,0,0,1\n",
        )
        .unwrap();
    let mut child = spawn_with(&pty.path, &[]);
    let rx = line_channel(&mut child);
    let lines = wait_for_lines(&rx, 3);
    assert_eq!(lines[0], "t,ax,ay,az,gx,gy,gz");
    assert_eq!(lines[1], "0.0,0.0,0.0,9.80665,0.0,0.0,0.0");
    assert!(lines[2].starts_with("0.01"), "{}", lines[2]);
    assert!(
        lines[2].ends_with(&format!(",{}", std::f64::consts::PI)),
        "{}",
        lines[2]
    );
    drop(pty);
    assert!(child.wait().unwrap().success());
}

#[test]
fn arduino_counts_whose_first_interval_is_zero_keep_every_sample() {
    let mut pty = open_pty();
    pty.master
        .write_all(b"0 0 16384 0 0 0 0\n0 0 16384 0 0 0 5\n0 0 16384 0 0 0 0\n0 0 16384 0 0 0 5\n")
        .unwrap();
    let mut child = spawn_capture(&pty.path, &[]);
    let rx = line_channel(&mut child);
    let lines = wait_for_lines(&rx, 5);
    let t: Vec<&str> = lines[1..]
        .iter()
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(t, ["0.0", "0.005", "0.005", "0.01"]);
    drop(pty);
    child.wait().unwrap();
    let err = stderr_of(&mut child);
    assert!(err.contains("1 duplicated timestamps (kept"), "{err}");
}
