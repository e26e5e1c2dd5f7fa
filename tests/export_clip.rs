//! `doodle export` to the clip formats and the baked CSV: every sample,
//! files that load again, byte-identical on a second run, and clear errors.

use std::path::{Path, PathBuf};

mod common;

/// `doodle` with its exit code and stderr.
fn doodle(args: &[&str]) -> (i32, String) {
    let (code, _, err) = common::doodle(args);
    (code, err)
}

fn samples() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> =
        std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("sketches"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
    v.sort();
    v
}

#[test]
fn every_sample_exports_to_every_clip_format_and_loads_again() {
    let dir = tempfile::tempdir().unwrap();
    for sketch in samples() {
        let name = sketch.file_stem().unwrap().to_string_lossy().into_owned();
        for ext in ["clip.ron", "clip.json", "csv"] {
            let out = dir.path().join(format!("{name}.{ext}"));
            let (code, err) = doodle(&[
                "export",
                sketch.to_str().unwrap(),
                "-o",
                out.to_str().unwrap(),
            ]);
            assert_eq!(code, 0, "{name}.{ext}: {err}");
            let first = std::fs::read(&out).unwrap();
            // Deterministic: the same sketch gives the same bytes.
            doodle(&[
                "export",
                sketch.to_str().unwrap(),
                "-o",
                out.to_str().unwrap(),
            ]);
            assert_eq!(
                first,
                std::fs::read(&out).unwrap(),
                "{name}.{ext} differs on a second run"
            );
            if ext.starts_with("clip") {
                let clip = motion_doodle::export::load_clip(&out).unwrap();
                assert!(clip.duration > 0.0, "{name}");
                assert!(
                    clip.tracks.contains_key("root.position")
                        && clip.tracks.contains_key("near_knee")
                );
            } else {
                let text = String::from_utf8(first).unwrap();
                let mut lines = text.lines();
                assert_eq!(lines.next(), Some("frame,time,joint,x,y"));
                let rows: Vec<&str> = lines.collect();
                assert_eq!(rows.len() % 18, 0, "{name}: 17 joints and com per frame");
                assert!(rows[17].starts_with("0,0.000000,com,"), "{}", rows[17]);
                let frames = rows.len() / 18;
                let clip =
                    motion_doodle::export::load_clip(&dir.path().join(format!("{name}.clip.ron")))
                        .unwrap();
                assert_eq!(
                    frames,
                    (clip.duration as f64 * 30.0 + 1e-9).floor() as usize + 1,
                    "{name}"
                );
            }
        }
    }
}

#[test]
fn an_extension_export_does_not_write_is_a_clear_error() {
    let sketch = Path::new(env!("CARGO_MANIFEST_DIR")).join("sketches/walk.ron");
    let (code, err) = doodle(&["export", sketch.to_str().unwrap(), "-o", "/tmp/a.gif"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("use doodle render for images") && err.contains(".clip.ron"),
        "{err}"
    );
    let (code, err) = doodle(&["export", sketch.to_str().unwrap(), "-o", "/tmp/a.xyz"]);
    assert_eq!(code, 2);
    assert!(err.contains(".csv") && !err.contains("render"), "{err}");
    let (code, err) = doodle(&[
        "export",
        sketch.to_str().unwrap(),
        "-o",
        "/tmp/a.csv",
        "--fps",
        "0",
    ]);
    assert_eq!(code, 2, "{err}");
}

#[test]
fn speed_scales_every_duration() {
    let dir = tempfile::tempdir().unwrap();
    let mut sketch = motion_doodle::sketch::Sketch::load(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("sketches/jump.ron"),
    )
    .unwrap();
    let slow = dir.path().join("slow.ron");
    sketch.speed = 2.0;
    sketch.save(&slow).unwrap();
    let out = dir.path().join("slow.clip.ron");
    let (code, err) = doodle(&[
        "export",
        slow.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let normal = dir.path().join("normal.clip.ron");
    let sample = Path::new(env!("CARGO_MANIFEST_DIR")).join("sketches/jump.ron");
    doodle(&[
        "export",
        sample.to_str().unwrap(),
        "-o",
        normal.to_str().unwrap(),
    ]);
    let (a, b) = (
        motion_doodle::export::load_clip(&normal).unwrap(),
        motion_doodle::export::load_clip(&out).unwrap(),
    );
    assert!(
        (b.duration - 2.0 * a.duration).abs() < 1.0 / 60.0,
        "{} vs {}",
        a.duration,
        b.duration
    );
}

#[test]
fn info_says_a_clip_file_is_a_clip() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("walk.clip.json");
    let sketch = Path::new(env!("CARGO_MANIFEST_DIR")).join("sketches/walk.ron");
    doodle(&[
        "export",
        sketch.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    let (code, text, err) = common::doodle(&["info", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(
        text.contains("a clip") && text.contains("near_knee"),
        "{text}"
    );
    std::fs::write(&out, "{ not json").unwrap();
    let (code, _, err) = common::doodle(&["info", out.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("walk.clip.json"), "{err}");
}
