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

/// The boxes plotters draws legends in (white, 0.85 opacity), as (x0, y0, x1, y1) px.
fn legend_boxes(doc: &roxmltree::Document) -> Vec<(f64, f64, f64, f64)> {
    let num = |n: &roxmltree::Node, a: &str| n.attribute(a).and_then(|v| v.parse::<f64>().ok());
    doc.descendants()
        .filter(|n| {
            n.tag_name().name() == "rect"
                && n.attribute("fill") == Some("#FFFFFF")
                && n.attribute("opacity") == Some("0.85")
        })
        .filter_map(|n| {
            let (x, y) = (num(&n, "x")?, num(&n, "y")?);
            Some((x, y, x + num(&n, "width")?, y + num(&n, "height")?))
        })
        .collect()
}

/// Every data element's vertices (polylines, polygons, lines in a series colour; the
/// mesh is black or grey at low opacity, and is not data).
fn data_shapes(doc: &roxmltree::Document) -> Vec<Vec<(f64, f64)>> {
    let series = [
        "#1F77B4", "#D62728", "#2CA02C", "#FF7F0E", "#9467BD", "#8C564B", "#E377C2", "#17BECF",
        "#787878",
    ];
    let colour = |n: &roxmltree::Node| {
        n.attribute("stroke")
            .or(n.attribute("fill"))
            .is_some_and(|c| series.contains(&c))
    };
    let mut shapes = Vec::new();
    for n in doc.descendants().filter(colour) {
        let pts: Vec<(f64, f64)> = match n.tag_name().name() {
            "polyline" | "polygon" => n
                .attribute("points")
                .unwrap_or("")
                .split_whitespace()
                .filter_map(|p| {
                    let (a, b) = p.split_once(',')?;
                    Some((a.parse().ok()?, b.parse().ok()?))
                })
                .collect(),
            "line" => ["1", "2"]
                .iter()
                .filter_map(|k| {
                    Some((
                        n.attribute(format!("x{k}").as_str())?.parse().ok()?,
                        n.attribute(format!("y{k}").as_str())?.parse().ok()?,
                    ))
                })
                .collect(),
            _ => continue,
        };
        shapes.push(pts);
    }
    shapes
}

/// The first place where a data shape enters a legend box (its samples, drawn inside
/// the box, excepted), sampled every half pixel along each segment.
fn legend_overlap(svg: &str) -> Option<String> {
    let doc = roxmltree::Document::parse(svg).unwrap();
    let boxes = legend_boxes(&doc);
    let inside = |(x, y): (f64, f64), b: &(f64, f64, f64, f64)| {
        x > b.0 + 1.0 && x < b.2 - 1.0 && y > b.1 + 1.0 && y < b.3 - 1.0
    };
    for shape in data_shapes(&doc) {
        for b in &boxes {
            // A legend sample lies within the box, border included.
            let within = |(x, y): (f64, f64)| x >= b.0 && x <= b.2 && y >= b.1 && y <= b.3;
            if shape.iter().all(|p| within(*p)) {
                continue;
            }
            let segments: Vec<((f64, f64), (f64, f64))> = if shape.len() == 1 {
                vec![(shape[0], shape[0])]
            } else {
                shape.windows(2).map(|w| (w[0], w[1])).collect()
            };
            for (a, c) in segments {
                let n = (2.0 * (c.0 - a.0).abs().max((c.1 - a.1).abs()))
                    .ceil()
                    .max(1.0) as usize;
                for i in 0..=n {
                    let f = i as f64 / n as f64;
                    let p = (a.0 + f * (c.0 - a.0), a.1 + f * (c.1 - a.1));
                    if inside(p, b) {
                        return Some(format!("data at {p:?} inside the legend {b:?}"));
                    }
                }
            }
        }
    }
    None
}

/// `imu-svg` on `input` with `args`: the SVG text.
fn svg_of(args: &[&str], input: &[u8]) -> String {
    String::from_utf8(crate::common::run(
        env!("CARGO_BIN_EXE_imu-svg"),
        args,
        Some(input),
    ))
    .unwrap()
}

#[test]
fn no_legend_hides_data() {
    let sim = env!("CARGO_BIN_EXE_imu-sim");
    let noise = env!("CARGO_BIN_EXE_imu-noise");
    let run = crate::common::run;
    let mut figures: Vec<(String, String)> = golden_svgs()
        .iter()
        .map(|f| (f.display().to_string(), std::fs::read_to_string(f).unwrap()))
        .collect();
    // Signals that fill their panels: every corner is taken and the legend needs room.
    let walk = run(sim, &["walk", "--steps", "12", "--seed", "3"], None);
    figures.push(("walk, time".into(), svg_of(&["--plot", "time"], &walk)));
    let only = |cols: &str| {
        let text = String::from_utf8_lossy(&walk).into_owned();
        let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
        let keep: Vec<usize> = cols
            .split(',')
            .map(|c| header.iter().position(|h| h == &c).unwrap())
            .collect();
        text.lines()
            .map(|l| {
                let f: Vec<&str> = l.split(',').collect();
                keep.iter().map(|&k| f[k]).collect::<Vec<_>>().join(",")
            })
            .collect::<Vec<_>>()
            .join("\n")
    };
    let gyro = only("t,gx,gy,gz");
    figures.push((
        "walk gyro, time".into(),
        svg_of(&["--plot", "time"], gyro.as_bytes()),
    ));
    let still = run(sim, &["static", "--duration", "600", "--seed", "5"], None);
    for (mode, plot) in [("allan", "allan"), ("psd", "psd"), ("acf", "acf")] {
        let table = run(noise, &[mode], Some(&still));
        figures.push((format!("static, {plot}"), svg_of(&["--plot", plot], &table)));
    }
    let square = run(sim, &["square", "--seed", "2"], None);
    let path = run(env!("CARGO_BIN_EXE_imu-integrate"), &[], Some(&square));
    figures.push(("square, xy".into(), svg_of(&["--plot", "xy"], &path)));
    let mut checked = 0;
    for (name, svg) in &figures {
        let doc = roxmltree::Document::parse(svg).unwrap();
        checked += legend_boxes(&doc).len();
        if let Some(e) = legend_overlap(svg) {
            panic!("{name}: {e}");
        }
    }
    assert!(checked >= 10, "only {checked} legends checked");
}

#[test]
fn noise_figures_give_each_unit_its_own_panel() {
    let sim = env!("CARGO_BIN_EXE_imu-sim");
    let still = crate::common::run(sim, &["static", "--duration", "120"], None);
    for (mode, unit_a, unit_g) in [("allan", "(m/s²)", "(rad/s)"), ("psd", "(m/s²)", "(rad/s)")] {
        let table = crate::common::run(env!("CARGO_BIN_EXE_imu-noise"), &[mode], Some(&still));
        let svg = svg_of(&["--plot", mode], &table);
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let labels: Vec<String> = doc
            .descendants()
            .filter(|n| n.tag_name().name() == "text")
            .filter_map(|n| n.text().map(|t| t.trim().to_string()))
            .filter(|t| t.starts_with("Allan") || t.starts_with("PSD"))
            .collect();
        assert_eq!(labels.len(), 2, "{mode}: axis labels {labels:?}");
        assert!(
            labels[0].contains(unit_a) && labels[1].contains(unit_g),
            "{mode}: {labels:?}"
        );
    }
}
