//! What `doodle export` and `doodle render` are asked for is bounded
//! (`docs/commands.md`, Bounds): past a bound is exit 2 within a second,
//! naming the bound, with nothing written. On success each prints one line
//! saying what it wrote, `-q` nothing, and a render without
//! `XDG_RUNTIME_DIR` prints no driver noise.

use std::path::Path;
use std::process::{Command, Output};
use std::time::{Duration, Instant};

mod common;
use common::sample;

/// `doodle args` with XDG_RUNTIME_DIR unset, as under ssh, cron or CI.
fn run(args: &[&str]) -> (Output, Duration) {
    let start = Instant::now();
    let out = Command::new(env!("CARGO_BIN_EXE_doodle"))
        .args(args)
        .env_remove("XDG_RUNTIME_DIR")
        .output()
        .expect("doodle runs");
    (out, start.elapsed())
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// Exit 2 within a second, the message naming `bound`, no `output` left.
fn refused_fast(args: &[&str], bound: &str, output: &Path) {
    let (out, took) = run(args);
    let err = text(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(err.contains(bound), "{args:?}: expected «{bound}» in {err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(took < Duration::from_secs(1), "{args:?} took {took:?}");
    assert!(!output.exists(), "{args:?} wrote {}", output.display());
}

fn with_speed(dir: &Path, speed: &str) -> String {
    let text = std::fs::read_to_string(sample("walk")).unwrap();
    let path = dir.join(format!("speed-{speed}.ron"));
    std::fs::write(
        &path,
        text.replace("speed: 1.0", &format!("speed: {speed}")),
    )
    .unwrap();
    path.to_str().unwrap().to_owned()
}

#[test]
fn each_number_past_its_bound_is_refused_within_a_second() {
    let dir = tempfile::tempdir().unwrap();
    let walk = sample("walk");
    let walk = walk.to_str().unwrap();
    let glb = dir.path().join("out.glb");
    let png = dir.path().join("out.png");
    let gif = dir.path().join("out.gif");
    let (g, p, f) = (
        glb.to_str().unwrap(),
        png.to_str().unwrap(),
        gif.to_str().unwrap(),
    );
    let fast = with_speed(dir.path(), "1e30");
    refused_fast(&["export", &fast, "-o", g], "from 0.05 to 20", &glb);
    refused_fast(&["render", &fast, "-o", f], "from 0.05 to 20", &gif);
    for fps in ["1e9", "0.5", "241", "NaN"] {
        refused_fast(
            &["export", walk, "-o", g, "--fps", fps],
            "from 1 to 240",
            &glb,
        );
        refused_fast(
            &["render", walk, "-o", f, "--fps", fps],
            "from 1 to 240",
            &gif,
        );
    }
    refused_fast(
        &["render", walk, "-o", p, "--size", "100000x100000"],
        "from 1 to 8192",
        &png,
    );
    refused_fast(
        &["render", walk, "-o", f, "--onion", "100000"],
        "at most 32",
        &gif,
    );
}

#[test]
fn a_clip_over_an_hour_is_refused_before_the_work_but_still_parses() {
    let dir = tempfile::tempdir().unwrap();
    // A doodle of some four minutes at speed 20: 80 minutes of clip.
    let mut sketch = motion_doodle::sketch::Sketch::default();
    let points = (0..=240)
        .map(|i| motion_doodle::sketch::Sample::new(100.0 + i as f32, 598.0, i as f64))
        .collect();
    sketch
        .motion
        .push(motion_doodle::sketch::Stroke::new(points));
    sketch.speed = 20.0;
    let path = dir.path().join("long.ron");
    sketch.save(&path).unwrap();
    let path = path.to_str().unwrap();
    let glb = dir.path().join("long.glb");
    let gif = dir.path().join("long.gif");
    refused_fast(
        &["export", path, "-o", glb.to_str().unwrap()],
        "at most 3600 s (one hour)",
        &glb,
    );
    refused_fast(
        &["render", path, "-o", gif.to_str().unwrap()],
        "at most 3600 s (one hour)",
        &gif,
    );
    let (out, _) = run(&["parse", path]);
    assert!(out.status.success(), "{}", text(&out.stderr));
}

#[test]
fn export_says_what_it_wrote_in_one_line_and_nothing_with_q() {
    let dir = tempfile::tempdir().unwrap();
    let mixed = sample("mixed");
    for (name, holds) in [
        ("mixed.glb", "17 joints, "),
        ("mixed.bvh", "17 joints, "),
        ("mixed.csv", "17 joints and the centre of mass, "),
        ("mixed.clip.ron", "the clip, "),
    ] {
        let out_path = dir.path().join(name);
        let (out, _) = run(&[
            "export",
            mixed.to_str().unwrap(),
            "-o",
            out_path.to_str().unwrap(),
        ]);
        assert!(out.status.success(), "{}", text(&out.stderr));
        let said = text(&out.stdout);
        let size = std::fs::metadata(&out_path).unwrap().len();
        let kb = format!("{:.0} KB\n", size as f64 / 1e3);
        assert_eq!(said.lines().count(), 1, "{said}");
        assert!(
            said.starts_with(&format!("wrote {}: {holds}", out_path.display()))
                && said.ends_with(&kb),
            "{said} (expected {holds} … {kb})"
        );
        assert_eq!(text(&out.stderr), "");
        let (out, _) = run(&[
            "export",
            mixed.to_str().unwrap(),
            "-o",
            out_path.to_str().unwrap(),
            "-q",
        ]);
        assert!(out.status.success());
        assert_eq!(
            (text(&out.stdout), text(&out.stderr)),
            (String::new(), String::new())
        );
    }
}

#[test]
fn render_says_what_it_wrote_and_nothing_else_without_a_runtime_dir() {
    if std::env::var_os("DOODLE_SKIP_GPU").is_some() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("walk.png");
    let gif = dir.path().join("walk.gif");
    let walk = sample("walk");
    let walk = walk.to_str().unwrap();
    let (out, _) = run(&[
        "render",
        walk,
        "-o",
        png.to_str().unwrap(),
        "--size",
        "320x180",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert_eq!(text(&out.stderr), "", "no driver noise");
    let said = text(&out.stdout);
    assert!(
        said.starts_with(&format!("wrote {}: 320×180 at ", png.display()))
            && said.ends_with(" KB\n"),
        "{said}"
    );
    let (out, _) = run(&[
        "render",
        walk,
        "-o",
        gif.to_str().unwrap(),
        "--size",
        "160x90",
        "--fps",
        "10",
    ]);
    assert_eq!(text(&out.stderr), "", "no driver noise");
    let said = text(&out.stdout);
    assert!(
        said.contains(" frames of 160×90, ") && said.contains(" at 10 fps, "),
        "{said}"
    );
    let (out, _) = run(&["render", walk, "-o", png.to_str().unwrap(), "-q"]);
    assert!(out.status.success());
    assert_eq!(
        (text(&out.stdout), text(&out.stderr)),
        (String::new(), String::new())
    );
}
