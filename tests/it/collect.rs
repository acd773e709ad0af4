//! imu-collect on mixed, nested and partly missing reports, and on real ones.

use crate::common::{output, run};

const COLLECT: &str = env!("CARGO_BIN_EXE_imu-collect");

/// A study folder with reports written by hand: two eval reports (one lacking a
/// field, one with an extra nested array), a noise report, under `key=value` folders.
fn study(tag: &str) -> std::path::PathBuf {
    let root = std::env::temp_dir().join(format!("imukit-collect-{tag}-{}", std::process::id()));
    let put = |rel: &str, text: &str| {
        let p = root.join(rel);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(p, text).unwrap();
    };
    put(
        "subject=01/session=1/eval.json",
        r#"{"format":"imukit.eval.v1","rmse":0.25,"final_error":0.5,"alignment":{"yaw_deg":3.5,"shift":[1,2,3]}}"#,
    );
    put(
        "subject=02/session=1/eval.json",
        r#"{"format":"imukit.eval.v1","rmse":0.125}"#,
    );
    put(
        "subject=02/noise.json",
        r#"{"format":"imukit.noise.v1","gx":{"white_density":1e-4,"ok":true},"note":null}"#,
    );
    root
}

fn table(text: &[u8]) -> (Vec<String>, Vec<Vec<String>>) {
    let text = String::from_utf8(text.to_vec()).unwrap();
    let mut lines = text
        .lines()
        .map(|l| l.split(',').map(String::from).collect::<Vec<_>>());
    let header = lines.next().unwrap();
    (header, lines.collect())
}

#[test]
fn reports_flatten_into_stable_columns_without_shifting() {
    let root = study("mixed");
    let p = |rel: &str| root.join(rel).to_string_lossy().into_owned();
    let files = [
        p("subject=02/session=1/eval.json"),
        p("subject=02/noise.json"),
        p("subject=01/session=1/eval.json"),
    ];
    let args: Vec<&str> = files.iter().map(String::as_str).collect();
    let (header, rows) = table(&run(COLLECT, &args, None));
    // The same files in another order, and as names on stdin: the same bytes.
    let reversed: Vec<&str> = args.iter().rev().copied().collect();
    assert_eq!(run(COLLECT, &reversed, None), run(COLLECT, &args, None));
    let names = files.join("\n");
    assert_eq!(
        run(COLLECT, &[], Some(names.as_bytes())),
        run(COLLECT, &args, None)
    );
    assert_eq!(rows.len(), 3);
    assert!(
        rows.iter().all(|r| r.len() == header.len()),
        "{header:?} {rows:?}"
    );
    let col = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("{name} in {header:?}"))
    };
    let cell = |row: usize, name: &str| rows[row][col(name)].as_str();
    // Sorted by path: subject=01 eval, subject=02 noise, subject=02 eval.
    assert!(cell(0, "source").ends_with("subject=01/session=1/eval.json"));
    assert_eq!((cell(0, "subject"), cell(0, "session")), ("01", "1"));
    assert_eq!((cell(0, "rmse"), cell(0, "final_error")), ("0.25", "0.5"));
    assert_eq!(
        (cell(0, "alignment.yaw_deg"), cell(0, "alignment.shift.2")),
        ("3.5", "3")
    );
    assert_eq!((cell(1, "subject"), cell(1, "session")), ("02", ""));
    assert_eq!(
        (cell(1, "gx.white_density"), cell(1, "gx.ok")),
        ("0.0001", "true")
    );
    assert_eq!((cell(1, "rmse"), cell(1, "note")), ("", ""));
    assert_eq!(
        (
            cell(2, "rmse"),
            cell(2, "final_error"),
            cell(2, "alignment.shift.0")
        ),
        ("0.125", "", "")
    );
    assert_eq!(cell(2, "gx.white_density"), "");
    // One kind only.
    let out = output(
        COLLECT,
        &["--format", "eval", &files[0], &files[1], &files[2]],
        b"",
    );
    assert!(out.status.success());
    let (h, r) = table(&out.stdout);
    assert_eq!(r.len(), 2);
    assert!(!h.iter().any(|c| c.starts_with("gx.")), "{h:?}");
    assert!(String::from_utf8_lossy(&out.stderr).contains("1 of 3 reports are not eval"));
    std::fs::remove_dir_all(root).ok();
}

#[test]
fn a_bad_report_is_named_in_one_line() {
    let root = study("bad");
    let bad = root.join("subject=03/eval.json");
    std::fs::create_dir_all(bad.parent().unwrap()).unwrap();
    std::fs::write(&bad, "{\"rmse\": 0.1,").unwrap();
    let good = root.join("subject=01/session=1/eval.json");
    let out = output(
        COLLECT,
        &[good.to_str().unwrap(), bad.to_str().unwrap()],
        b"",
    );
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("subject=03/eval.json") && err.contains("not JSON"),
        "{err}"
    );
    let out = output(COLLECT, &["--format", "calib", good.to_str().unwrap()], b"");
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("none of the 1 reports is calib"));
    let out = output(COLLECT, &[], b"");
    assert_eq!(out.status.code(), Some(1));
    std::fs::remove_dir_all(root).ok();
}
