//! The glTF export checked by the Khronos glTF validator (npm
//! `gltf-validator`, pinned in package.json, run through Node by
//! `tests/js/validate.mjs`): 0 errors and 0 warnings on every sample, as
//! `.glb` and as `.gltf`, baked and `--cubic`.

mod common;

use common::{doodle, sample, samples};
use std::path::Path;
use std::process::Command;

#[test]
fn the_khronos_validator_passes_every_sample_with_no_errors_or_warnings() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    assert!(
        root.join("node_modules/gltf-validator").is_dir(),
        "run `npm ci` first (gltf-validator from package.json)"
    );
    let dir = tempfile::tempdir().unwrap();
    let mut files = Vec::new();
    for name in samples() {
        for (ext, extra) in [
            (".glb", "--fps=30"),
            (".gltf", "--fps=24"),
            ("-cubic.glb", "--cubic"),
        ] {
            let out = dir.path().join(format!("{name}{ext}"));
            let (code, _, err) = doodle(&[
                "export",
                sample(&name).to_str().unwrap(),
                "-o",
                out.to_str().unwrap(),
                extra,
            ]);
            assert_eq!(code, 0, "{name}{ext}: {err}");
            files.push(out);
        }
    }
    let reports = validated(root, &files);
    println!("{} files valid: 0 errors, 0 warnings", reports.len());
}

#[test]
fn cubic_writes_the_clips_own_hermite_keys_and_bakes_the_rest() {
    let dir = tempfile::tempdir().unwrap();
    let read = |name: &str, extra: &str| {
        let out = dir.path().join(format!("{name}{extra}.gltf"));
        let (code, _, err) = doodle(&[
            "export",
            sample(name).to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            extra,
        ]);
        assert_eq!(code, 0, "{err}");
        let json: serde_json::Value = serde_json::from_slice(&std::fs::read(out).unwrap()).unwrap();
        json["animations"][0]["samplers"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["interpolation"].as_str().unwrap().to_owned())
            .collect::<Vec<_>>()
    };
    // A back flip, a pause and a jump are Hermite throughout (a pause's
    // flat): every sampler is cubic.
    for name in ["back-flip", "pause", "jump"] {
        let samplers = read(name, "--cubic");
        assert!(
            samplers.iter().all(|i| i == "CUBICSPLINE"),
            "{name}: {samplers:?}"
        );
        assert!(read(name, "--fps=30").iter().all(|i| i == "LINEAR"));
    }
    // In the mixed doodle some joint holds its pose across a gap between
    // two motions (a held key, then a different one): no cubic is that, so
    // those tracks are baked; the path and most joints stay cubic.
    let mixed = read("mixed", "--cubic");
    assert_eq!(mixed[0], "CUBICSPLINE", "the pelvis's path: {mixed:?}");
    assert!(mixed.iter().any(|i| i == "LINEAR"), "{mixed:?}");
    assert!(
        mixed.iter().filter(|i| *i == "CUBICSPLINE").count() >= 9,
        "{mixed:?}"
    );
}

#[test]
fn export_refuses_what_it_does_not_write_and_leaves_no_half_file() {
    let dir = tempfile::tempdir().unwrap();
    let walk = sample("walk");
    let walk = walk.to_str().unwrap();
    let (code, _, err) = doodle(&[
        "export",
        walk,
        "-o",
        dir.path().join("a.fbx").to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("a.fbx") && err.contains(".glb, .gltf, .bvh"),
        "{err}"
    );
    let (code, _, err) = doodle(&[
        "export",
        walk,
        "-o",
        dir.path().join("a.gif").to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("use doodle render"), "{err}");
    // A sketch that cannot be read leaves an existing export as it was.
    let out = dir.path().join("keep.glb");
    std::fs::write(&out, b"previous").unwrap();
    let bad = dir.path().join("bad.ron");
    std::fs::write(
        &bad,
        "(version: 1, canvas: (width: 1280.0, height: 720.0), ground: nan",
    )
    .unwrap();
    let (code, _, err) = doodle(&["export", bad.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("bad.ron"), "{err}");
    assert_eq!(std::fs::read(&out).unwrap(), b"previous");
    // A good export replaces it whole, with nothing left beside it.
    let (code, _, err) = doodle(&["export", walk, "-o", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(&std::fs::read(&out).unwrap()[..4], b"glTF");
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name())
        .collect();
    assert_eq!(left.len(), 2, "only keep.glb and bad.ron: {left:?}");
    // BVH starts as BVH does.
    let bvh = dir.path().join("walk.bvh");
    let (code, _, err) = doodle(&["export", walk, "-o", bvh.to_str().unwrap(), "--fps", "0"]);
    assert_eq!(code, 2, "{err}");
    let (code, _, _) = doodle(&["export", walk, "-o", bvh.to_str().unwrap()]);
    assert_eq!(code, 0);
    assert!(
        std::fs::read_to_string(&bvh)
            .unwrap()
            .starts_with("HIERARCHY\nROOT pelvis\n")
    );
}

#[test]
fn terrain_is_a_node_of_line_strips_the_validator_passes() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    assert!(
        root.join("node_modules/gltf-validator").is_dir(),
        "run `npm ci` first (gltf-validator from package.json)"
    );
    let dir = tempfile::tempdir().unwrap();
    let sketch = common::terrain_sketch();
    let file = dir.path().join("terrain.ron");
    sketch.save(&file).unwrap();
    let mut files = Vec::new();
    for (name, extra) in [
        ("terrain.glb", "--fps=30"),
        ("terrain.gltf", "--fps=24"),
        ("terrain-cubic.glb", "--cubic"),
    ] {
        let out = dir.path().join(name);
        let (code, _, err) = doodle(&[
            "export",
            file.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            extra,
        ]);
        assert_eq!(code, 0, "{name}: {err}");
        files.push(out);
    }
    validated(root, &files);

    // The node: one line strip a stroke, every sample a vertex, in the
    // character's space (x from the doodle's first sample, y up from the
    // ground line, metres).
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&files[1]).unwrap()).unwrap();
    let nodes = json["nodes"].as_array().unwrap();
    let at = nodes
        .iter()
        .position(|n| n["name"] == "terrain")
        .expect("a terrain node");
    assert!(
        json["scenes"][0]["nodes"]
            .as_array()
            .unwrap()
            .contains(&serde_json::json!(at)),
        "the terrain node is in the scene"
    );
    assert!(nodes.iter().any(|n| n["name"] == "character"));
    let mesh = &json["meshes"][nodes[at]["mesh"].as_u64().unwrap() as usize];
    let primitives = mesh["primitives"].as_array().unwrap();
    assert_eq!(primitives.len(), sketch.terrain.len());
    let x0 = sketch.doodle_start().unwrap().x;
    for (p, stroke) in primitives.iter().zip(&sketch.terrain) {
        assert_eq!(p["mode"], 3, "a line strip");
        let accessor = &json["accessors"][p["attributes"]["POSITION"].as_u64().unwrap() as usize];
        assert_eq!(accessor["count"], stroke.points.len());
        let (lo, hi) = stroke.bounds().unwrap();
        let want_min = [(lo.x - x0) * 0.01, (sketch.ground - hi.y) * 0.01, 0.0];
        let want_max = [(hi.x - x0) * 0.01, (sketch.ground - lo.y) * 0.01, 0.0];
        for c in 0..3 {
            let min = accessor["min"][c].as_f64().unwrap() as f32;
            let max = accessor["max"][c].as_f64().unwrap() as f32;
            assert!((min - want_min[c]).abs() < 1e-4, "{accessor}");
            assert!((max - want_max[c]).abs() < 1e-4, "{accessor}");
        }
    }

    // The skeleton's formats carry no terrain: the same bytes with it as
    // without it.
    let anim = motion_doodle::synth::animate(&sketch).unwrap();
    let options = motion_doodle::export::ExportOptions::default();
    for ext in ["csv", "bvh", "clip.ron", "clip.json", "glb"] {
        let with = dir.path().join(format!("with.{ext}"));
        let without = dir.path().join(format!("without.{ext}"));
        motion_doodle::export::write_file_with_terrain(&with, &anim, &sketch.terrain, &options)
            .unwrap();
        motion_doodle::export::write_file(&without, &anim, &options).unwrap();
        let same = std::fs::read(&with).unwrap() == std::fs::read(&without).unwrap();
        assert_eq!(same, ext != "glb", "{ext}");
    }
}

/// The Khronos validator's reports on `files` (`tests/js/validate.mjs`),
/// each asserted free of errors and warnings, with one animation and a
/// skin.
fn validated(root: &std::path::Path, files: &[std::path::PathBuf]) -> Vec<serde_json::Value> {
    let run = Command::new("node")
        .arg(root.join("tests/js/validate.mjs"))
        .args(files)
        .output()
        .expect("node runs");
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let reports: Vec<serde_json::Value> = String::from_utf8_lossy(&run.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).expect("one JSON report per line"))
        .collect();
    assert_eq!(reports.len(), files.len(), "a report per file");
    for r in &reports {
        assert_eq!(r["errors"], 0, "{r:#}");
        assert_eq!(r["warnings"], 0, "{r:#}");
        assert_eq!(r["animations"], 1, "{r:#}");
        assert_eq!(r["skins"], true, "{r:#}");
    }
    reports
}
