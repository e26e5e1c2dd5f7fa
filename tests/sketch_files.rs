//! The sketch file format seen from outside: every sample loads, broken
//! files are refused by `doodle info` with exit 2 and a message naming the
//! file and the problem, and nothing panics.

use motion_doodle::sketch::Sketch;
use std::path::{Path, PathBuf};

mod common;
use common::doodle;

fn samples() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("sketches");
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .expect("sketches/ exists")
        .map(|e| e.expect("readable").path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .collect();
    files.sort();
    files
}

#[test]
fn info_loads_every_sample() {
    let files = samples();
    assert!(
        files.len() >= 15,
        "expected the sample set, found {files:?}"
    );
    for file in files {
        let (code, out, err) = doodle(&["info", file.to_str().unwrap()]);
        assert_eq!(code, 0, "{}: {err}", file.display());
        // Version 2 is the format with terrain; a sketch without is still
        // version 1 (docs/sketch-format.md).
        let version = if out.contains("\n  terrain ") { 2 } else { 1 };
        assert!(
            out.contains(&format!("sketch, format version {version}")),
            "{out}"
        );
        assert!(out.contains("motion"), "{out}");
    }
}

const GOOD: &str = r#"(
    version: 1,
    canvas: (width: 1280.0, height: 720.0),
    ground: 600.0,
    character: [],
    motion: [
        (points: [(120.0, 598.0, 4.210), (124.0, 590.0, 4.218), (130.0, 581.0, 4.226)]),
        (points: [(140.0, 598.0, 5.0)]),
    ],
)
"#;

/// Writes `text` to a file in a fresh folder and runs `doodle info` on it;
/// returns the exit code and stderr, checking that the message names the
/// file and that nothing panicked.
fn info_of(name: &str, bytes: &[u8]) -> (i32, String) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(name);
    std::fs::write(&path, bytes).unwrap();
    let (code, _, err) = doodle(&["info", path.to_str().unwrap()]);
    assert!(!err.contains("panicked"), "{name} panicked: {err}");
    assert!(
        code == 0 || err.contains(path.to_str().unwrap()),
        "message names the file: {err}"
    );
    (code, err)
}

fn refused(name: &str, text: &str, problem: &str) -> String {
    let (code, err) = info_of(name, text.as_bytes());
    assert_eq!(code, 2, "{name}: exit 2 expected, got {code}: {err}");
    assert!(
        err.contains(problem),
        "{name}: expected «{problem}» in: {err}"
    );
    err
}

#[test]
fn the_reference_file_loads() {
    let (code, err) = info_of("good.ron", GOOD.as_bytes());
    assert_eq!(code, 0, "{err}");
}

#[test]
fn nan_and_infinity_are_refused_with_their_line() {
    let err = refused("nan.ron", &GOOD.replace("590.0", "NaN"), "y is NaN");
    assert!(err.contains("nan.ron:7:"), "line of the sample: {err}");
    refused("inf.ron", &GOOD.replace("4.218", "inf"), "t is inf");
    refused("neg-inf.ron", &GOOD.replace("124.0", "-inf"), "x is -inf");
    refused(
        "ground-nan.ron",
        &GOOD.replace("ground: 600.0", "ground: NaN"),
        "ground",
    );
    refused("huge-x.ron", &GOOD.replace("124.0", "1e39"), "x is inf");
}

#[test]
fn time_running_backward_is_refused() {
    refused(
        "back.ron",
        &GOOD.replace("4.218", "4.0"),
        "time runs backward",
    );
    // Across strokes: the second starts before the first ended.
    refused(
        "overlap.ron",
        &GOOD.replace("5.0)]", "4.22)]"),
        "before motion stroke 0 ended",
    );
}

#[test]
fn an_empty_stroke_is_refused() {
    refused(
        "empty-stroke.ron",
        &GOOD.replace("(points: [(140.0, 598.0, 5.0)])", "(points: [])"),
        "no samples",
    );
}

#[test]
fn missing_and_unknown_fields_are_refused() {
    refused(
        "missing.ron",
        &GOOD.replace("    ground: 600.0,\n", ""),
        "ground",
    );
    let err = refused("unknown.ron", &GOOD.replace("ground:", "grund:"), "grund");
    assert!(err.contains("unknown.ron:4:"), "{err}");
    refused(
        "unknown-stroke-field.ron",
        &GOOD.replace("(points: [(140", "(pressure: 1.0, points: [(140"),
        "pressure",
    );
}

#[test]
fn a_newer_version_is_refused_by_name() {
    // Version 2 (terrain) is this build's own; 3 is newer.
    let (code, err) = info_of(
        "v2.ron",
        GOOD.replace("version: 1", "version: 2").as_bytes(),
    );
    assert_eq!(code, 0, "{err}");
    refused(
        "v3.ron",
        &GOOD.replace("version: 1", "version: 3"),
        "format version 3",
    );
    // A newer file with fields this build does not know is refused by its
    // version, not by the first unknown field.
    let v3 = GOOD
        .replace("version: 1", "version: 3")
        .replace("ground:", "layers: [], ground:");
    refused("v3-fields.ron", &v3, "written by a newer Motion Doodle");
    refused(
        "v0.ron",
        &GOOD.replace("version: 1", "version: 0"),
        "version 0",
    );
}

#[test]
fn a_truncated_file_is_refused() {
    for cut in [1, 20, 60, 150, 200, GOOD.len() - 3] {
        let err = refused(&format!("cut-{cut}.ron"), &GOOD[..cut], "");
        assert!(err.contains("cut-"), "{err}");
    }
    refused("cut-mid.ron", &GOOD[..150], "truncated");
}

#[test]
fn a_binary_file_is_refused() {
    let mut bytes = GOOD.as_bytes().to_vec();
    bytes[30] = 0xff;
    let (code, err) = info_of("binary.ron", &bytes);
    assert_eq!(code, 2);
    assert!(err.contains("not a text file"), "{err}");
    let (code, err) = info_of("zeros.ron", &[0u8; 4096]);
    assert_eq!(code, 2);
    assert!(err.contains("not a text file"), "{err}");
}

#[test]
fn a_file_over_the_size_limit_is_refused_before_it_is_read() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("huge.ron");
    // A sparse file: the limit is checked from the file's size, so this
    // takes no time and no disk.
    let f = std::fs::File::create(&path).unwrap();
    f.set_len(motion_doodle::sketch::MAX_FILE_BYTES + 1)
        .unwrap();
    let (code, _, err) = doodle(&["info", path.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("huge.ron") && err.contains("at most 64 MiB"),
        "{err}"
    );
}

#[test]
fn other_broken_rules_are_refused() {
    refused(
        "canvas.ron",
        &GOOD.replace("width: 1280.0", "width: -5.0"),
        "canvas",
    );
    refused(
        "ground-out.ron",
        &GOOD.replace("ground: 600.0", "ground: 900.0"),
        "inside the canvas",
    );
    refused(
        "speed.ron",
        &GOOD.replace("ground: 600.0,", "ground: 600.0, speed: 0.0,"),
        "speed",
    );
    // Past the bounds on the work a file asks for: named with the bound.
    for (name, speed) in [("fast", "1e30"), ("quick", "20.5"), ("slow", "0.01")] {
        refused(
            &format!("{name}.ron"),
            &GOOD.replace("ground: 600.0,", &format!("ground: 600.0, speed: {speed},")),
            "speed: speed is",
        );
    }
    let err = refused(
        "speed-big.ron",
        &GOOD.replace("ground: 600.0,", "ground: 600.0, speed: 1e30,"),
        "from 0.05 to 20",
    );
    assert!(err.contains("1e30"), "{err}");
    for speed in ["0.05", "20.0"] {
        let (code, err) = info_of(
            "speed-edge.ron",
            GOOD.replace("ground: 600.0,", &format!("ground: 600.0, speed: {speed},"))
                .as_bytes(),
        );
        assert_eq!(code, 0, "speed {speed} is inside the bounds: {err}");
    }
    let links = GOOD.replace(
        "ground: 600.0,",
        r#"ground: 600.0, links: Some({"head": 0, "torso": 1, "upper_arm": 2, "lower_arm": 3, "upper_leg": 4, "lower_leg": 5, "foot": 6}),"#,
    );
    refused("links-range.ron", &links, "the character has 0 strokes");
    refused(
        "links-key.ron",
        &links.replace("\"foot\"", "\"hand\""),
        "unknown link \"hand\"",
    );
    let edit = GOOD.replace(
        "ground: 600.0,",
        "ground: 600.0, edits: [(at: 4.21, kind: Some(pause), direction: Some(forward))],",
    );
    refused("edit.ron", &edit, "pause cannot be forward");
    refused(
        "edit-kind.ron",
        &edit.replace("Some(pause)", "Some(moonwalk)"),
        "moonwalk",
    );
}

#[test]
fn the_sample_limit_is_reached_inside_the_size_limit() {
    // The shortest samples, 8 bytes each: one over the limit fits in 64 MiB.
    let n = motion_doodle::sketch::MAX_SAMPLES + 1;
    let mut text = String::from(
        "(version:1,canvas:(width:1280,height:720),ground:600,character:[],motion:[(points:[",
    );
    text.reserve(n * 8);
    for _ in 0..n {
        text.push_str("(0,0,0),");
    }
    text.push_str("])])");
    assert!(text.len() as u64 <= motion_doodle::sketch::MAX_FILE_BYTES);
    let (code, err) = info_of("many.ron", text.as_bytes());
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("4000001 samples") && err.contains("at most 4000000"),
        "{err}"
    );
}

#[test]
fn a_refused_file_is_left_as_it_was() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("fast.ron");
    let text = GOOD.replace("ground: 600.0,", "ground: 600.0, speed: 1e30,");
    std::fs::write(&path, &text).unwrap();
    let out = dir.path().join("fast.glb");
    let (code, _, err) = doodle(&[
        "export",
        path.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert_eq!(std::fs::read_to_string(&path).unwrap(), text);
    assert!(!out.exists(), "nothing written");
}

#[test]
fn a_missing_file_is_a_clear_error() {
    let (code, _, err) = doodle(&["info", "/nonexistent/sketch.ron"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("/nonexistent/sketch.ron") && err.contains("cannot read"),
        "{err}"
    );
}

#[test]
fn optional_fields_load_with_their_defaults() {
    let s = motion_doodle::sketch::parse(GOOD, "good.ron").unwrap();
    assert_eq!(s.speed, 1.0);
    assert_eq!(s.links, None);
    assert!(s.edits.is_empty());
    assert!(s.uses_builtin_character());
    assert_eq!(s.doodle_start().unwrap().t, 4.21);
    assert!((s.next_stroke_time() - 5.5).abs() < 1e-12);
}

#[test]
fn samples_round_trip_exactly() {
    let dir = tempfile::tempdir().unwrap();
    for file in samples() {
        let a = Sketch::load(&file).unwrap();
        let copy = dir.path().join(file.file_name().unwrap());
        a.save(&copy).unwrap();
        let b = Sketch::load(&copy).unwrap();
        assert_eq!(a, b, "{}", file.display());
        // And the text is stable: saving again writes the same bytes.
        assert_eq!(
            std::fs::read(&file).unwrap(),
            std::fs::read(&copy).unwrap(),
            "{}",
            file.display()
        );
    }
}

#[test]
fn saving_leaves_no_temp_file_and_replaces_the_old_one() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.ron");
    let mut s = motion_doodle::sketch::parse(GOOD, "good.ron").unwrap();
    s.save(&path).unwrap();
    s.speed = 2.0;
    s.save(&path).unwrap();
    assert_eq!(Sketch::load(&path).unwrap().speed, 2.0);
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 1, "only the sketch remains: {names:?}");
}

#[test]
fn the_samples_are_what_the_test_kit_draws() {
    for s in doodle_testkit::samples::doodle_samples() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("sketches/{}.ron", s.name));
        let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            on_disk == motion_doodle::sketch::write_ron(&s.sketch),
            "{} is stale: run `cargo run --example make_sketches`",
            path.display()
        );
    }
    let picture = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/gestures.svg");
    assert!(
        std::fs::read_to_string(picture).unwrap_or_default()
            == doodle_testkit::picture::gestures_svg(),
        "docs/gestures.svg is stale: run `cargo run --example make_sketches`"
    );
}
