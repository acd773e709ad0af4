//! Hostile and careless input, one test per finding: nothing already written is lost,
//! nothing non-finite is written with exit 0, absurd options are usage errors (exit 2)
//! before any input is read, and bad data is one line with exit 1.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn bin(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_BIN_EXE_imu-capture"))
        .parent()
        .unwrap()
        .join(name)
}

fn run(name: &str, args: &[&str], stdin: &[u8]) -> Output {
    crate::common::output(bin(name), args, stdin)
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Exit 1, one line on stderr holding `says`, and no NaN or inf on stdout.
fn refused(o: &Output, says: &str) {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.lines().last().unwrap_or("").contains(says), "{err}");
    let out = String::from_utf8_lossy(&o.stdout).to_lowercase();
    assert!(
        !out.contains("nan") && !out.contains("inf"),
        "non-finite output: {out}"
    );
}

fn scratch(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("imukit-hostile-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn square() -> Vec<u8> {
    run("imu-sim", &["--sensor", "ideal", "square"], b"").stdout
}

fn rows(samples: &[[f64; 7]]) -> Vec<u8> {
    let mut s = b"t,ax,ay,az,gx,gy,gz\n".to_vec();
    for r in samples {
        let f: Vec<String> = r.iter().map(|v| v.to_string()).collect();
        writeln!(s, "{}", f.join(",")).unwrap();
    }
    s
}

fn still(n: usize) -> Vec<[f64; 7]> {
    (0..n)
        .map(|i| [i as f64 * 0.01, 0.0, 0.0, 9.80665, 0.0, 0.0, 0.0])
        .collect()
}

#[test]
fn output_onto_the_input_is_refused_and_the_input_kept() {
    let dir = scratch("o");
    let x = dir.join("x.csv");
    std::fs::write(&x, square()).unwrap();
    let before = std::fs::read(&x).unwrap();
    let xs = x.to_str().unwrap();
    for (tool, args) in [
        ("imu-est", vec!["--model", "quad", xs, "-o", xs]),
        ("imu-integrate", vec![xs, "-o", xs]),
        ("imu-capture", vec!["-q", xs, "-o", xs]),
    ] {
        let o = run(tool, &args, b"");
        assert_eq!(o.status.code(), Some(2), "{tool}: {}", stderr(&o));
        assert!(stderr(&o).contains("is also an input"), "{}", stderr(&o));
        assert_eq!(
            std::fs::read(&x).unwrap(),
            before,
            "{tool} changed its input"
        );
    }
    // imu-eval's truth is an input too.
    let truth = dir.join("truth.csv");
    run(
        "imu-sim",
        &[
            "--sensor",
            "ideal",
            "--truth",
            truth.to_str().unwrap(),
            "square",
        ],
        b"",
    );
    let t_before = std::fs::read(&truth).unwrap();
    let o = run(
        "imu-eval",
        &[truth.to_str().unwrap(), xs, "-o", truth.to_str().unwrap()],
        b"",
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert_eq!(std::fs::read(&truth).unwrap(), t_before);
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn a_failed_run_leaves_the_old_output_whole() {
    let dir = scratch("old");
    let out = dir.join("out.csv");
    std::fs::write(&out, "the old result\n").unwrap();
    let mut bad = rows(&still(300));
    bad.extend_from_slice(b"3.0,0,0,9.8,0,0,x\n");
    let o = run("imu-integrate", &["-o", out.to_str().unwrap()], &bad);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "the old result\n");
    let names: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
    assert_eq!(names.len(), 1, "a temporary file was left behind");
    let good = run(
        "imu-integrate",
        &["-o", out.to_str().unwrap()],
        &rows(&still(300)),
    );
    assert!(good.status.success(), "{}", stderr(&good));
    assert!(std::fs::read_to_string(&out).unwrap().starts_with("t,"));
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn free_fall_and_overflow_are_said_not_written_as_nan() {
    let zero: Vec<[f64; 7]> = (0..400)
        .map(|i| [i as f64 * 0.01, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
        .collect();
    refused(
        &run("imu-integrate", &[], &rows(&zero)),
        "levelling needs gravity",
    );
    // A 5 s rest, then turning (the rest finder holds the rest until it ends).
    let mut huge = still(2000);
    for r in &mut huge[500..] {
        r[6] = 0.5;
    }
    huge[1500][1] = 1e300;
    let o = run("imu-integrate", &[], &rows(&huge));
    refused(&o, "beyond any inertial sensor's range");
    // The rows before it are kept.
    assert!(String::from_utf8_lossy(&o.stdout).lines().count() > 1400);
}

#[test]
fn time_that_does_not_increase_is_one_rule_for_every_tool() {
    let mut data = still(300);
    data[200][0] = data[199][0];
    let input = rows(&data);
    for tool in ["imu-detect", "imu-integrate", "imu-est"] {
        let args: &[&str] = if tool == "imu-est" {
            &["--model", "const"]
        } else {
            &[]
        };
        refused(&run(tool, args, &input), "does not increase");
    }
}

#[test]
fn imu_eval_refuses_a_truth_it_cannot_interpolate() {
    let dir = scratch("eval");
    let one = dir.join("one.csv");
    std::fs::write(&one, "t,px,py,pz\n0,0,0,0\n").unwrap();
    let est = b"t,px,py,pz\n0,0,0,0\n1,1,0,0\n";
    refused(
        &run("imu-eval", &[one.to_str().unwrap()], est),
        "at least 2 are needed",
    );
    let later = dir.join("later.csv");
    std::fs::write(&later, "t,px,py,pz\n100,0,0,0\n101,0,0,0\n").unwrap();
    refused(
        &run("imu-eval", &[later.to_str().unwrap()], est),
        "do not overlap",
    );
    let unsorted = dir.join("unsorted.csv");
    std::fs::write(&unsorted, "t,px,py,pz\n0,0,0,0\n2,0,0,0\n1,0,0,0\n").unwrap();
    refused(
        &run("imu-eval", &[unsorted.to_str().unwrap()], est),
        "does not increase",
    );
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn absurd_options_are_usage_errors_before_any_input_is_read() {
    let cases: &[(&str, &[&str])] = &[
        ("imu-est", &["--model", "quad", "--precision", "70000"]),
        ("imu-integrate", &["--precision", "70000"]),
        ("imu-capture", &["--precision", "70000"]),
        ("imu-calib", &["fit", "--threshold", "NaN"]),
        ("imu-detect", &["--window", "inf"]),
        ("imu-noise", &["allan", "--per-decade", "4294967297"]),
        ("imu-noise", &["hist", "--bins", "4294967297"]),
        ("imu-detect", &["--samples", "4294967297"]),
        ("imu-sim", &["multipos", "--positions", "4294967297"]),
        ("imu-design", &["--mc", "4294967297"]),
        ("imu-sim", &["walk", "--heading", "NaN"]),
        ("imu-sim", &["square", "--tilt", "inf"]),
        ("imu-est", &["--model", "kalman", "--q", "NaN"]),
        ("imu-svg", &["--width", "4294967297"]),
    ];
    for (tool, args) in cases {
        // stdin never closes: a tool that read it first would hang, not exit 2.
        let mut child = Command::new(bin(tool))
            .args(*args)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let status = child.wait().unwrap();
        assert_eq!(status.code(), Some(2), "{tool} {args:?}");
    }
}

#[test]
fn a_column_named_twice_is_refused_not_guessed() {
    let twice = b"t,ax,ay,az,gx,gy,gz,ax\n0,0,0,9.8,0,0,0,1\n0.01,0,0,9.8,0,0,0,1\n";
    for (tool, args) in [
        ("imu-integrate", vec![]),
        ("imu-noise", vec![]),
        ("imu-calib", vec!["fit"]),
    ] {
        refused(&run(tool, &args, twice), "names column \"ax\" twice");
    }
    let o = run(
        "imu-capture",
        &["--format", "csv", "--map", "ax=A,ax=B"],
        b"t,A,B\n",
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--map names ax twice"));
    let o = run(
        "imu-design",
        &["--geometry", "tetra", "--subset", "0,0,1,2"],
        b"",
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("lists sensor 0 twice"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn imu_svg_refuses_spans_no_axis_can_hold() {
    for coords in ["1e308,-1e308", "9e307,-9e307"] {
        let (a, b) = coords.split_once(',').unwrap();
        let input = format!("t,px,py\n0,{a},0\n1,{b},1\n");
        let mut child = Command::new(bin("imu-svg"))
            .args(["--plot", "xy"])
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        child
            .stdin
            .take()
            .unwrap()
            .write_all(input.as_bytes())
            .unwrap();
        let out = child.wait_with_output().unwrap();
        assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
        assert!(stderr(&out).contains("beyond what a plot can span"));
    }
}

#[cfg(unix)]
#[test]
fn side_files_are_written_whole_through_links() {
    let dir = scratch("links");
    let real = dir.join("real.json");
    std::fs::write(&real, "old").unwrap();
    let link = dir.join("params.json");
    std::os::unix::fs::symlink(&real, &link).unwrap();
    let o = run(
        "imu-sim",
        &[
            "--params",
            link.to_str().unwrap(),
            "static",
            "--duration",
            "0.1",
        ],
        b"",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        std::fs::read_to_string(&real)
            .unwrap()
            .contains("imukit.sensor.v1")
    );
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    let _ = Path::new(&dir);
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn a_byte_order_mark_and_cr_only_line_ends_are_read_by_every_reader() {
    let table = run(
        "imu-sim",
        &["--sensor", "ideal", "static", "--duration", "3"],
        b"",
    )
    .stdout;
    let mut bom = b"\xef\xbb\xbf".to_vec();
    bom.extend_from_slice(&table);
    let cr: Vec<u8> = table
        .iter()
        .map(|&b| if b == b'\n' { b'\r' } else { b })
        .collect();
    let expected = run("imu-noise", &[], &table);
    assert!(expected.status.success(), "{}", stderr(&expected));
    for (what, input) in [("BOM", &bom), ("CR-only", &cr)] {
        for tool in ["imu-noise", "imu-integrate", "imu-detect"] {
            let o = run(tool, &[], input);
            assert!(o.status.success(), "{tool} on {what}: {}", stderr(&o));
        }
        let o = run("imu-noise", &[], input);
        assert_eq!(
            o.stdout, expected.stdout,
            "imu-noise reads {what} differently"
        );
    }
}

#[test]
fn a_huge_header_gives_a_short_error() {
    // Many names: the error lists some and counts the rest.
    let mut header: Vec<u8> = (0..100_000)
        .flat_map(|k| format!("c{k},").into_bytes())
        .collect();
    header.extend_from_slice(b"x\n1\n");
    let o = run("imu-noise", &[], &header);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o).len());
    assert!(stderr(&o).len() < 2000, "a {} byte error", stderr(&o).len());
    assert!(stderr(&o).contains("more"), "{}", stderr(&o));
    // One line longer than any header: refused before it is all read, by every reader.
    let mut long = vec![b'a'; 3 << 20];
    long.extend_from_slice(b",t\n1,2\n");
    for tool in ["imu-noise", "imu-est", "imu-capture"] {
        let args: &[&str] = if tool == "imu-est" {
            &["--model", "quad"]
        } else {
            &[]
        };
        let o = run(tool, args, &long);
        assert_eq!(o.status.code(), Some(1), "{tool}: {}", stderr(&o));
        assert!(
            stderr(&o).len() < 400,
            "{tool}: a {} byte error",
            stderr(&o).len()
        );
    }
}

#[test]
fn comments_before_the_header_are_skipped_however_long_and_however_lines_end() {
    let table = run(
        "imu-sim",
        &["--sensor", "ideal", "static", "--duration", "2"],
        b"",
    )
    .stdout;
    // 200 KB of comments: more than a read buffer, so format detection must read on.
    let mut commented: Vec<u8> = (0..2000)
        .flat_map(|k| format!("# comment line {k:05} {}\n", "x".repeat(80)).into_bytes())
        .collect();
    commented.extend_from_slice(&table);
    let o = run("imu-capture", &["-q"], &commented);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(o.stdout, run("imu-capture", &["-q"], &table).stdout);
    // A comment, then the table, every line ended by a CR alone.
    let mut cr = b"# logger v2\r".to_vec();
    cr.extend(table.iter().map(|&b| if b == b'\n' { b'\r' } else { b }));
    let expected = run("imu-noise", &[], &table).stdout;
    let o = run("imu-noise", &[], &cr);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(o.stdout, expected);
    let o = run("imu-est", &["--model", "quad", "-n", "5"], &cr);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        o.stdout,
        run("imu-est", &["--model", "quad", "-n", "5"], &table).stdout
    );
}

/// A calibration fitted on an ideal multi-position session, as JSON.
fn calibration() -> serde_json::Value {
    let session = run("imu-sim", &["multipos", "--seed", "3"], b"").stdout;
    let o = run("imu-calib", &["fit"], &session);
    assert!(o.status.success(), "{}", stderr(&o));
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn a_calibration_that_cannot_be_applied_is_refused() {
    let dir = scratch("calib");
    let good = calibration();
    let table = run("imu-sim", &["static", "--duration", "1"], b"").stdout;
    let with = |edit: &dyn Fn(&mut serde_json::Value), name: &str| {
        let mut c = good.clone();
        edit(&mut c);
        let p = dir.join(name);
        std::fs::write(&p, serde_json::to_vec(&c).unwrap()).unwrap();
        p.to_str().unwrap().to_string()
    };
    let singular = with(
        &|c| c["accel"]["S"] = serde_json::json!([[1, 0, 0], [0, 1, 0], [0, 0, 0]]),
        "s.json",
    );
    refused(
        &run("imu-calib", &["apply", &singular], &table),
        "accel S is singular",
    );
    let no_gravity = with(&|c| c["g"] = serde_json::json!(0), "g.json");
    refused(
        &run("imu-calib", &["apply", &no_gravity], &table),
        "gravity must be a positive",
    );
    let model = with(
        &|c| c["gyro"]["model"] = serde_json::json!("bogus"),
        "m.json",
    );
    refused(
        &run("imu-calib", &["apply", &model], &table),
        "unknown variant `bogus`",
    );
    // A table with part of a triad: correcting the rest of it would be wrong.
    let fine = with(&|_| {}, "ok.json");
    let text = String::from_utf8(table.clone()).unwrap();
    let no_ax: String = text
        .lines()
        .map(|l| {
            l.splitn(3, ',')
                .enumerate()
                .filter(|(i, _)| *i != 1)
                .map(|(_, f)| f)
                .collect::<Vec<_>>()
                .join(",")
                + "\n"
        })
        .collect();
    refused(
        &run("imu-calib", &["apply", &fine], no_ax.as_bytes()),
        "but not ax",
    );
    // Positions of zeros are not orientations: no calibration of condition number 0.
    let zeros = dir.join("zeros.csv");
    std::fs::write(&zeros, format!("ax,ay,az\n{}", "0,0,0\n".repeat(12))).unwrap();
    refused(
        &run(
            "imu-calib",
            &["fit", "--positions", zeros.to_str().unwrap()],
            b"",
        ),
        "reads gravity, not zero",
    );
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn a_noise_report_with_impossible_levels_is_refused() {
    let dir = scratch("noise");
    let table = run("imu-sim", &["static", "--duration", "3"], b"").stdout;
    let report: serde_json::Value =
        serde_json::from_slice(&run("imu-noise", &[], &table).stdout).unwrap();
    let with = |edit: &dyn Fn(&mut serde_json::Value), name: &str| {
        let mut r = report.clone();
        edit(&mut r);
        let p = dir.join(name);
        std::fs::write(&p, serde_json::to_vec(&r).unwrap()).unwrap();
        p.to_str().unwrap().to_string()
    };
    let negative = with(
        &|r| r["columns"]["gx"]["white_density_psd"] = serde_json::json!(-1e-3),
        "neg.json",
    );
    let text = with(
        &|r| r["columns"]["gx"]["white_density_psd"] = serde_json::json!("1e-3"),
        "str.json",
    );
    let zero = with(
        &|r| {
            for c in r["columns"].as_object_mut().unwrap().values_mut() {
                c["white_density_psd"] = serde_json::json!(0.0);
                c["std"] = serde_json::json!(0.0);
            }
        },
        "zero.json",
    );
    for (file, says) in [
        (&negative, "a noise level is a finite number ≥ 0"),
        (&text, "expected f64"),
        (&zero, "no column has a noise level above zero"),
    ] {
        for (tool, args) in [
            ("imu-est", vec!["--model", "rts", "--noise", file.as_str()]),
            ("imu-detect", vec!["--noise", file.as_str()]),
            ("imu-integrate", vec!["--noise", file.as_str()]),
        ] {
            refused(&run(tool, &args, &table), says);
        }
        refused(
            &run(
                "imu-design",
                &["--noise", file, "--target-pos", "0.1", "--horizon", "10"],
                b"",
            ),
            says,
        );
    }
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn output_onto_a_side_input_is_refused() {
    let dir = scratch("side");
    let table = run("imu-sim", &["static", "--duration", "3"], b"").stdout;
    let noise = dir.join("noise.json");
    std::fs::write(&noise, run("imu-noise", &[], &table).stdout).unwrap();
    let before = std::fs::read(&noise).unwrap();
    let n = noise.to_str().unwrap();
    for (tool, args) in [
        ("imu-est", vec!["--model", "rts", "--noise", n, "-o", n]),
        ("imu-detect", vec!["--noise", n, "-o", n]),
        ("imu-integrate", vec!["--noise", n, "-o", n]),
    ] {
        let o = run(tool, &args, &table);
        assert_eq!(o.status.code(), Some(2), "{tool}: {}", stderr(&o));
        assert!(stderr(&o).contains("is also an input"), "{}", stderr(&o));
        assert_eq!(std::fs::read(&noise).unwrap(), before, "{tool} replaced it");
    }
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn an_array_with_every_sensor_saturated_stops_at_the_row() {
    let table = run(
        "imu-sim",
        &[
            "array",
            "--geometry",
            "grid4x4x2",
            "static",
            "--duration",
            "2",
        ],
        b"",
    )
    .stdout;
    let text = String::from_utf8(table).unwrap();
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let header: Vec<String> = lines[0].split(',').map(String::from).collect();
    for line in &mut lines[300..303] {
        let mut f: Vec<String> = line.split(',').map(String::from).collect();
        for (i, name) in header.iter().enumerate() {
            if name.starts_with("az.") {
                f[i] = "19.6".into();
            }
        }
        *line = f.join(",");
    }
    let input = lines.join("\n") + "\n";
    let o = run(
        "imu-fuse",
        &["--geometry", "grid4x4x2", "--full-scale-a", "19.6"],
        input.as_bytes(),
    );
    refused(&o, "output row 300: every gyroscope or every accelerometer");
    assert_eq!(o.stdout.iter().filter(|&&b| b == b'\n').count(), 300);
}
