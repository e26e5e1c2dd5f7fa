//! A real client: the `.glb` export loaded by three.js's GLTFLoader and
//! played by its AnimationMixer in Debian's headless Chromium (WebGL on
//! SwiftShader), driven by `tests/js/browser.mjs` through playwright-core.
//! At two clip times per sample, the joints three.js computes must be
//! within 0.5 px of the baked CSV, and its screenshot must show the
//! character's ink where the CSV puts the joints.
//!
//! Needs `npm ci` (the repository's package.json) and `/usr/bin/chromium`;
//! `.ci/run` provides both. `DOODLE_SKIP_BROWSER=1` skips it on a machine
//! without them. The screenshots stay in `target/export-browser/` to look
//! at.

mod common;

use common::{doodle, read_csv, sample};
use motion_doodle::sketch::Sketch;
use std::path::Path;
use std::process::Command;

fn skip() -> bool {
    std::env::var_os("DOODLE_SKIP_BROWSER").is_some_and(|v| v == "1")
}

/// Ink: any pixel clearly darker than the white page (both shades are).
fn ink(p: &image::Rgba<u8>) -> bool {
    let [r, g, b, _] = p.0;
    (r as u32 + g as u32 + b as u32) < 3 * 215
}

#[test]
fn three_js_plays_the_glb_where_the_csv_says() {
    if skip() {
        common::say_skipped(
            "three_js_plays_the_glb_where_the_csv_says",
            "DOODLE_SKIP_BROWSER=1 (no Chromium on this machine)",
        );
        return;
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    assert!(
        root.join("node_modules/three").is_dir()
            && root.join("node_modules/playwright-core").is_dir(),
        "run `npm ci` first (three and playwright-core from package.json)"
    );
    let out_root = root.join("target/export-browser");
    let dir = tempfile::tempdir().unwrap();
    for name in ["mixed", "back-flip", "drawn-small-left"] {
        let sketch = Sketch::load(sample(name)).unwrap();
        let x0 = sketch.doodle_start().unwrap().x;
        let (w, h) = (sketch.canvas.width as u32, sketch.canvas.height as u32);
        let glb = dir.path().join(format!("{name}.glb"));
        let csv_path = dir.path().join(format!("{name}.csv"));
        for out in [&glb, &csv_path] {
            let (code, _, err) = doodle(&[
                "export",
                sample(name).to_str().unwrap(),
                "-o",
                out.to_str().unwrap(),
            ]);
            assert_eq!(code, 0, "{err}");
        }
        let csv = read_csv(&csv_path);
        // Two frames: a quarter and three fifths of the way through.
        let frames = [csv.len() / 4, csv.len() * 3 / 5];
        let times: Vec<String> = frames.iter().map(|&k| format!("{}", csv[k].0)).collect();
        let shots = out_root.join(name);
        let run = Command::new("node")
            .arg(root.join("tests/js/browser.mjs"))
            .arg(&glb)
            .arg(&shots)
            .args([
                w.to_string(),
                h.to_string(),
                x0.to_string(),
                sketch.ground.to_string(),
            ])
            .args(&times)
            .output()
            .expect("node runs");
        let said = String::from_utf8_lossy(&run.stdout);
        assert!(
            run.status.success(),
            "{name}: the browser run failed:\n{said}\n{}",
            String::from_utf8_lossy(&run.stderr)
        );
        let result: serde_json::Value =
            serde_json::from_slice(&std::fs::read(shots.join("three.json")).unwrap()).unwrap();
        let errors = result["errors"].as_array().unwrap();
        assert!(errors.is_empty(), "{name}: the page reported {errors:?}");
        for (i, &k) in frames.iter().enumerate() {
            let frame = &result["frames"][i];
            let joints = &csv[k].1;
            // The joints, as three.js poses them.
            let mut worst = 0.0f32;
            for (joint, x, y) in joints.iter().filter(|(n, ..)| n != "com") {
                let p = &frame["joints"][joint];
                assert!(p.is_array(), "{name}: three.js has no node {joint}");
                let (tx, ty) = (
                    p[0].as_f64().unwrap() as f32 * 100.0 + x0,
                    sketch.ground - p[1].as_f64().unwrap() as f32 * 100.0,
                );
                let d = ((tx - x).powi(2) + (ty - y).powi(2)).sqrt();
                worst = worst.max(d);
                assert!(
                    d <= 0.5,
                    "{name} frame {k}: three.js puts {joint} at ({tx:.2}, {ty:.2}), the CSV at ({x}, {y})"
                );
            }
            // The pixels: ink near every joint, and the ink's extent that
            // of the joints (give or take the pen and the drawn strokes'
            // ends beyond their joints).
            let shot = image::open(frame["screenshot"].as_str().unwrap())
                .unwrap()
                .to_rgba8();
            assert_eq!(shot.dimensions(), (w, h), "{name}: screenshot size");
            let inked = |cx: f32, cy: f32, r: i32| {
                (-r..=r).any(|dy| {
                    (-r..=r).any(|dx| {
                        let (px, py) = (cx.round() as i32 + dx, cy.round() as i32 + dy);
                        px >= 0
                            && py >= 0
                            && (px as u32) < w
                            && (py as u32) < h
                            && ink(shot.get_pixel(px as u32, py as u32))
                    })
                })
            };
            for (joint, x, y) in joints.iter().filter(|(n, ..)| n != "com") {
                assert!(
                    inked(*x, *y, 6),
                    "{name} frame {k}: no ink within 6 px of {joint} ({x}, {y})"
                );
            }
            let (mut lo, mut hi) = ((u32::MAX, u32::MAX), (0, 0));
            for (px, py, p) in shot.enumerate_pixels() {
                if ink(p) {
                    lo = (lo.0.min(px), lo.1.min(py));
                    hi = (hi.0.max(px), hi.1.max(py));
                }
            }
            let jx = joints.iter().filter(|(n, ..)| n != "com").map(|j| j.1);
            let jy = joints.iter().filter(|(n, ..)| n != "com").map(|j| j.2);
            let (jx0, jx1) = (
                jx.clone().fold(f32::MAX, f32::min),
                jx.fold(f32::MIN, f32::max),
            );
            let (jy0, jy1) = (
                jy.clone().fold(f32::MAX, f32::min),
                jy.fold(f32::MIN, f32::max),
            );
            let margin = 0.12 * 160.0;
            for (ink_edge, joint_edge, what) in [
                (lo.0 as f32, jx0, "left"),
                (hi.0 as f32, jx1, "right"),
                (lo.1 as f32, jy0, "top"),
                (hi.1 as f32, jy1, "bottom"),
            ] {
                assert!(
                    (ink_edge - joint_edge).abs() <= margin,
                    "{name} frame {k}: the ink's {what} edge is at {ink_edge}, the joints' at {joint_edge:.1}"
                );
            }
            println!(
                "{name} t = {:.3} s: joints within {worst:.4} px; ink box {lo:?}–{hi:?}, joints ({jx0:.0}, {jy0:.0})–({jx1:.0}, {jy1:.0})",
                csv[k].0
            );
        }
    }
}

/// The terrain node in a real viewer: three.js draws the line strips on
/// the character's ground, where the sketch has them, and still poses the
/// joints where the CSV says.
#[test]
fn three_js_shows_the_terrain_under_the_character() {
    if skip() {
        common::say_skipped(
            "three_js_shows_the_terrain_under_the_character",
            "DOODLE_SKIP_BROWSER=1 (no Chromium on this machine)",
        );
        return;
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    assert!(
        root.join("node_modules/three").is_dir()
            && root.join("node_modules/playwright-core").is_dir(),
        "run `npm ci` first (three and playwright-core from package.json)"
    );
    let dir = tempfile::tempdir().unwrap();
    let sketch = common::terrain_sketch();
    let file = dir.path().join("terrain.ron");
    sketch.save(&file).unwrap();
    let x0 = sketch.doodle_start().unwrap().x;
    let (w, h) = (sketch.canvas.width as u32, sketch.canvas.height as u32);
    let glb = dir.path().join("terrain.glb");
    let csv_path = dir.path().join("terrain.csv");
    for out in [&glb, &csv_path] {
        let (code, _, err) = doodle(&[
            "export",
            file.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{err}");
    }
    let csv = read_csv(&csv_path);
    let k = csv.len() / 2;
    let shots = root.join("target/export-browser/terrain");
    let run = Command::new("node")
        .arg(root.join("tests/js/browser.mjs"))
        .arg(&glb)
        .arg(&shots)
        .args([
            w.to_string(),
            h.to_string(),
            x0.to_string(),
            sketch.ground.to_string(),
            format!("{}", csv[k].0),
        ])
        .output()
        .expect("node runs");
    assert!(
        run.status.success(),
        "the browser run failed:\n{}\n{}",
        String::from_utf8_lossy(&run.stdout),
        String::from_utf8_lossy(&run.stderr)
    );
    let result: serde_json::Value =
        serde_json::from_slice(&std::fs::read(shots.join("three.json")).unwrap()).unwrap();
    let errors = result["errors"].as_array().unwrap();
    assert!(errors.is_empty(), "the page reported {errors:?}");
    let frame = &result["frames"][0];
    for (joint, x, y) in csv[k].1.iter().filter(|(n, ..)| n != "com") {
        let p = &frame["joints"][joint];
        let (tx, ty) = (
            p[0].as_f64().unwrap() as f32 * 100.0 + x0,
            sketch.ground - p[1].as_f64().unwrap() as f32 * 100.0,
        );
        let d = ((tx - x).powi(2) + (ty - y).powi(2)).sqrt();
        assert!(
            d <= 0.5,
            "three.js puts {joint} at ({tx:.2}, {ty:.2}), the CSV at ({x}, {y})"
        );
    }
    let shot = image::open(frame["screenshot"].as_str().unwrap())
        .unwrap()
        .to_rgba8();
    let inked = |cx: f32, cy: f32| {
        (-2..=2).any(|dy: i32| {
            (-2..=2).any(|dx: i32| {
                let (px, py) = (cx.round() as i32 + dx, cy.round() as i32 + dy);
                px >= 0
                    && py >= 0
                    && (px as u32) < w
                    && (py as u32) < h
                    && ink(shot.get_pixel(px as u32, py as u32))
            })
        })
    };
    for (i, stroke) in sketch.terrain.iter().enumerate() {
        for pair in stroke.points.windows(2) {
            let (a, b) = (pair[0].pos(), pair[1].pos());
            let steps = (a.distance(b) / 4.0).ceil().max(1.0) as usize;
            for s in 0..=steps {
                let p = a.lerp(b, s as f32 / steps as f32);
                assert!(inked(p.x, p.y), "no ink on terrain stroke {i} at {p}");
            }
        }
    }
    // And none where there is no terrain (above the platform).
    assert!(!inked(1110.0, 300.0), "ink above the platform");
}
