//! The character seen from the command line: `doodle parse --json` fills
//! its `character` block (`commands.md`), `doodle info` says whether the
//! character reads, and a character that does not read is refused with
//! exit 2 while the file still loads.

use doodle_testkit::{CharacterSpec, Details, Malformation};
use motion_doodle::character::Joint;
use motion_doodle::sketch::{Link, Sketch};
use serde_json::Value;

mod common;
use common::doodle;

fn saved(dir: &tempfile::TempDir, name: &str, sketch: &Sketch) -> String {
    let path = dir.path().join(name);
    sketch.save(&path).unwrap();
    path.to_str().unwrap().to_owned()
}

#[test]
fn parse_json_reports_a_drawn_character() {
    let dir = tempfile::tempdir().unwrap();
    let spec = CharacterSpec::new(150.0)
        .order_index(1234)
        .details(Details::ALL)
        .seed(9)
        .at(glam::Vec2::new(400.0, 600.0));
    let drawn = spec.draw();
    let sketch = Sketch {
        character: drawn.strokes.clone(),
        ..Sketch::default()
    };
    let file = saved(&dir, "drawn.ron", &sketch);
    let (code, out, err) = doodle(&["parse", &file, "--json"]);
    assert_eq!(code, 0, "{err}");
    let json: Value = serde_json::from_str(&out).unwrap();
    let c = &json["character"];
    assert_eq!(c["builtin"], false);
    assert_eq!(c["facing"], "right");
    let h = c["height"].as_f64().unwrap() as f32;
    assert!((h - drawn.truth.height).abs() < 0.01, "{h}");
    for link in Link::ALL {
        assert_eq!(
            c["links"][link.as_str()],
            drawn.truth.links.get(link),
            "{link}"
        );
    }
    let details: Vec<(usize, String)> = c["details"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| {
            (
                d["stroke"].as_u64().unwrap() as usize,
                d["link"].as_str().unwrap().into(),
            )
        })
        .collect();
    let truth: Vec<(usize, String)> = drawn
        .truth
        .details
        .iter()
        .map(|(s, l)| (*s, l.as_str().into()))
        .collect();
    assert_eq!(details, truth);
    let joints = c["joints"].as_object().unwrap();
    assert_eq!(joints.len(), Joint::COUNT + 1, "every joint and com");
    let pelvis = &joints["pelvis"];
    let p = drawn.truth.joints.pelvis;
    assert!((pelvis[0].as_f64().unwrap() as f32 - p.x).abs() < 5.0);
    assert!((pelvis[1].as_f64().unwrap() as f32 - p.y).abs() < 5.0);
    assert!(joints.contains_key("com"));
    assert_eq!(json["motions"], Value::Array(vec![]));
    assert_eq!(json["tokens"], Value::Array(vec![]));

    let (code, out, _) = doodle(&["info", &file]);
    assert_eq!(code, 0);
    assert!(
        out.contains("reads as a character H = ") && out.contains("facing right"),
        "{out}"
    );
    assert!(out.contains("4 details"), "{out}");
}

#[test]
fn parse_json_reports_the_builtin_character() {
    let dir = tempfile::tempdir().unwrap();
    let file = saved(&dir, "empty.ron", &Sketch::default());
    let (code, out, err) = doodle(&["parse", &file, "--json"]);
    assert_eq!(code, 0, "{err}");
    let json: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(json["character"]["builtin"], true);
    assert_eq!(json["character"]["height"], 160.0);
    assert_eq!(json["character"]["facing"], "right");
    let (_, out, _) = doodle(&["info", &file]);
    assert!(
        out.contains("built-in; reads as a character H = 160.0 px facing right"),
        "{out}"
    );
}

#[test]
fn a_character_that_does_not_read_is_refused_but_the_file_loads() {
    let dir = tempfile::tempdir().unwrap();
    let spec = CharacterSpec::new(140.0).seed(3);
    let sketch = Sketch {
        character: spec.draw_malformed(Malformation::TwoHeads),
        ..Sketch::default()
    };
    let file = saved(&dir, "two-heads.ron", &sketch);
    let (code, out, err) = doodle(&["info", &file]);
    assert_eq!(code, 0, "the file loads: {err}");
    assert!(
        out.contains("does not read as a character: the character has two heads"),
        "{out}"
    );
    let (code, out, err) = doodle(&["parse", &file, "--json"]);
    assert_eq!(code, 2, "{out}");
    assert!(err.contains(&file) && err.contains("two heads"), "{err}");
    assert!(!err.contains("panicked"));
}
