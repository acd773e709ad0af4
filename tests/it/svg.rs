//! `imu-svg`: every figure is well-formed XML, renders to a picture that is not blank
//! (when a headless Chromium is installed, as .ci/run does), and stays small.

use std::path::{Path, PathBuf};
use std::process::Command;

fn golden_svgs() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/cmd");
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            let n = p.file_name().unwrap().to_string_lossy();
            n.starts_with("svg-")
                && n.ends_with(".stdout")
                && std::fs::metadata(p).unwrap().len() > 0
        })
        .collect();
    v.sort();
    v
}

#[test]
fn every_figure_is_well_formed_svg() {
    let files = golden_svgs();
    assert!(files.len() >= 6, "golden figures: {files:?}");
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        let doc =
            roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        let root = doc.root_element();
        assert_eq!(root.tag_name().name(), "svg", "{}", f.display());
        let drawn = root
            .descendants()
            .filter(|n| {
                matches!(
                    n.tag_name().name(),
                    "polyline" | "path" | "rect" | "polygon" | "circle"
                )
            })
            .count();
        let texts = root
            .descendants()
            .filter(|n| n.tag_name().name() == "text")
            .count();
        assert!(
            drawn > 5 && texts > 5,
            "{}: {drawn} shapes, {texts} texts",
            f.display()
        );
    }
}

#[test]
fn a_long_series_becomes_a_small_svg() {
    // 300,000 rows of a noisy signal with one spike: min/max per pixel column keeps the spike.
    let mut csv = String::from("t,ax\n");
    let mut s = 1u64;
    for i in 0..300_000 {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let noise = (s >> 40) as f64 / (1u64 << 24) as f64 - 0.5;
        let v = if i == 123_456 { 50.0 } else { noise };
        csv.push_str(&format!("{},{}\n", i as f64 * 0.005, v));
    }
    let mut child = Command::new(env!("CARGO_BIN_EXE_imu-svg"))
        .args(["--plot", "time"])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    use std::io::Write;
    child
        .stdin
        .take()
        .unwrap()
        .write_all(csv.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success());
    assert!(out.stdout.len() < 200_000, "{} bytes", out.stdout.len());
    let text = String::from_utf8(out.stdout).unwrap();
    // The spike survives decimation: the signal's polyline has a point far above the rest.
    let doc = roxmltree::Document::parse(&text).unwrap();
    let line = doc
        .descendants()
        .filter(|n| n.tag_name().name() == "polyline")
        .max_by_key(|n| n.attribute("points").map_or(0, str::len))
        .expect("a polyline");
    let ys: Vec<f64> = line
        .attribute("points")
        .unwrap()
        .split_whitespace()
        .filter_map(|p| p.split(',').nth(1)?.parse().ok())
        .collect();
    assert!(ys.len() < 4000, "{} points drawn", ys.len());
    let (top, bottom) = ys
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &y| (a.min(y), b.max(y)));
    let high = ys
        .iter()
        .filter(|&&y| y < top + 0.5 * (bottom - top))
        .count();
    assert!(
        (1..=3).contains(&high),
        "{high} points in the upper half (the spike alone should be)"
    );
}

fn chromium() -> Option<PathBuf> {
    [
        "/usr/bin/chromium",
        "/usr/bin/chromium-browser",
        "/usr/bin/google-chrome",
    ]
    .iter()
    .map(PathBuf::from)
    .find(|p| p.exists())
}

#[test]
fn figures_render_in_a_browser_and_are_not_blank() {
    let Some(browser) = chromium() else {
        crate::common::skip("no chromium installed (.ci/run installs Debian's chromium)");
        return;
    };
    let dir = std::env::temp_dir().join(format!("imukit-render-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for f in golden_svgs().iter().filter(|p| {
        let n = p.to_string_lossy();
        n.contains("svg-xy") || n.contains("svg-time") || n.contains("svg-allan")
    }) {
        let png = dir.join("out.png");
        let _ = std::fs::remove_file(&png);
        let svg = dir.join("in.svg");
        std::fs::copy(f, &svg).unwrap();
        let status = Command::new(&browser)
            .args([
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--disable-quic",
                "--no-first-run",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                "--window-size=500,400",
            ])
            .arg(format!("--user-data-dir={}", dir.join("profile").display()))
            .arg(format!("--screenshot={}", png.display()))
            .arg(format!("file://{}", svg.display()))
            .output()
            .unwrap();
        assert!(
            png.exists(),
            "{}: no screenshot ({:?})",
            f.display(),
            String::from_utf8_lossy(&status.stderr)
        );
        let decoder =
            png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&png).unwrap()));
        let mut reader = decoder.read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buf).unwrap();
        let px = &buf[..info.buffer_size()];
        let dark = px
            .chunks(info.color_type.samples())
            .filter(|p| p[..3].iter().map(|&c| u32::from(c)).sum::<u32>() < 384)
            .count();
        let colored = px
            .chunks(info.color_type.samples())
            .filter(|p| {
                let (mx, mn) = (p[..3].iter().max().unwrap(), p[..3].iter().min().unwrap());
                mx - mn > 60
            })
            .count();
        let total = px.len() / info.color_type.samples();
        assert!(
            dark > total / 500,
            "{}: {dark} dark pixels of {total}",
            f.display()
        );
        assert!(
            colored > total / 1000,
            "{}: {colored} coloured pixels of {total}",
            f.display()
        );
    }
    std::fs::remove_dir_all(dir).ok();
}
