//! `doodle check` and `doodle render --strip` as a user runs them: exit
//! statuses, the report's lines and JSON, the contact sheet's size.

use std::path::Path;

mod common;

fn sketch(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("sketches")
        .join(name)
        .display()
        .to_string()
}

#[test]
fn a_plausible_walk_checks_ok_and_says_why() {
    let (code, out, _) = common::doodle(&["check", &sketch("walk.ron")]);
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("ok  joint limits: 0 of"), "{out}");
    for figure in [
        "foot skate",
        "ground penetration",
        "landing off x1",
        "apex off the drawn height",
        "centre of mass off its parabola",
        "largest key-to-key step",
    ] {
        assert!(out.contains(figure), "{figure} missing from\n{out}");
    }
}

#[test]
fn the_json_report_holds_every_figure() {
    let (code, out, _) = common::doodle(&["check", &sketch("walk.ron"), "--json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    assert_eq!(v["ok"], true);
    assert_eq!(v["outside"], 0);
    assert_eq!(v["figures"].as_array().map(Vec::len), Some(6));
    assert!(v["worst"]["joint"].is_string());
}

/// Every file in `sketches/` passes, as the command reports it (issue 14).
#[test]
fn every_sample_checks_ok() {
    for name in common::samples() {
        let (code, out, err) = common::doodle(&["check", &sketch(&format!("{name}.ron"))]);
        assert_eq!(code, 0, "{name}:\n{out}{err}");
        assert!(!out.contains("OUT"), "{name}:\n{out}");
    }
}

#[test]
fn something_out_is_exit_1_naming_it_and_a_missing_file_exit_2() {
    // Every sample passes now (the sample mixed, used here before, and the
    // sample jump before it), so a generated doodle whose front flip's
    // centre of mass leaves its parabola by 0.13 H (limit 0.08 H: the
    // flip bends its path through the drawn loop's centre) stands in.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("flip.ron");
    doodle_testkit::samples::generated(55, None)
        .save(&path)
        .expect("the sketch saves");
    let (code, out, err) = common::doodle(&["check", &path.display().to_string()]);
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("OUT"), "{out}");
    assert!(err.contains("not within its limits"), "{err}");
    let (code, _, err) = common::doodle(&["check", "no-such-sketch.ron"]);
    assert_eq!(code, 2, "{err}");
}

#[test]
fn strip_is_png_only() {
    let dir = tempfile::tempdir().unwrap();
    let gif = dir.path().join("s.gif").display().to_string();
    let (code, _, err) =
        common::doodle(&["render", &sketch("walk.ron"), "-o", &gif, "--strip", "4"]);
    assert_eq!(code, 2);
    assert!(err.contains("--strip"), "{err}");
}

#[test]
fn a_strip_holds_n_cells_side_by_side() {
    if std::env::var_os("DOODLE_SKIP_GPU").is_some() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("s.png");
    let (code, _, err) = common::doodle(&[
        "render",
        &sketch("walk.ron"),
        "-o",
        &png.display().to_string(),
        "--strip",
        "5",
    ]);
    assert_eq!(code, 0, "{err}");
    let img = image::open(&png).unwrap();
    // Cells of 1.2 H for the built-in character (H = 160 px): 192 px.
    assert_eq!(img.width(), 5 * 192);
    assert!(img.height() > 160);
}
