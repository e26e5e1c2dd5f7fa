//! `doodle parse` on the samples and on edited and multi-stroke sketches.

use doodle_testkit::samples;
use motion_doodle::segment::{apply_edits, read_sketch, read_strokes};
use motion_doodle::sketch::{Direction, Edit, Facing, MotionKind, Sample, Sketch, Stroke};

mod common;
use common::doodle;

#[test]
fn every_sample_reads_as_drawn() {
    for s in samples::doodle_samples() {
        let character = motion_doodle::character::Character::from_sketch(&s.sketch).unwrap();
        let (h, facing) = (character.height, character.facing);
        let read = read_sketch(&s.sketch, h, facing);
        let got: Vec<_> = read.motions.iter().map(|m| (m.kind, m.direction)).collect();
        let want: Vec<_> = s
            .doodle
            .truth
            .iter()
            .map(|g| (g.kind, g.direction))
            .collect();
        assert_eq!(got, want, "{}", s.name);
        for (m, g) in read.motions.iter().zip(&s.doodle.truth) {
            assert!(
                (m.x1 - g.x1).abs() < 0.05 * h,
                "{}: landing {} vs {}",
                s.name,
                m.x1,
                g.x1
            );
        }
    }
}

#[test]
fn parse_json_is_the_documented_document() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/sketches/front-flip.ron");
    let (code, out, err) = doodle(&["parse", "--json", path]);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(doc["character"]["builtin"], true);
    assert_eq!(doc["character"]["facing"], "right");
    let m = &doc["motions"][0];
    assert_eq!(m["kind"], "front_flip");
    assert_eq!(m["direction"], "forward");
    assert_eq!(m["loops"], 1);
    for key in ["t0", "t1", "x0", "x1", "distance", "height"] {
        assert!(m[key].is_number(), "{key} in {m}");
    }
    let kinds: Vec<_> = doc["tokens"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t["kind"].as_str().unwrap().to_owned())
        .collect();
    assert!(kinds.contains(&"loop_cw".to_owned()), "{kinds:?}");
    let (code, table, _) = doodle(&["parse", path]);
    assert_eq!(code, 0);
    assert!(
        table.contains("front_flip") && table.contains("forward"),
        "{table}"
    );
}

#[test]
fn edits_override_what_was_read_and_orphans_are_reported() {
    let mut sketch =
        Sketch::load(concat!(env!("CARGO_MANIFEST_DIR"), "/sketches/walk.ron")).unwrap();
    let read = read_sketch(&sketch, 160.0, Facing::Right);
    let second = read.motions[1].t0;
    sketch.edits = vec![
        Edit {
            at: second,
            kind: Some(MotionKind::Jump),
            height: Some(140.0),
            ..Edit::default()
        },
        Edit {
            at: 999.0,
            distance: Some(10.0),
            ..Edit::default()
        },
    ];
    let mut motions = read.motions.clone();
    let report = apply_edits(&mut motions, &sketch.edits);
    assert_eq!(report.applied, vec![0]);
    assert_eq!(report.orphans, vec![1]);
    assert_eq!(motions[1].kind, MotionKind::Jump);
    assert_eq!(motions[1].height, 140.0);
    assert!(motions[1].edited && !motions[0].edited);

    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("edited.ron");
    sketch.save(&path).unwrap();
    let (code, out, err) = doodle(&["parse", "--json", path.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(doc["motions"][1]["kind"], "jump");
    assert_eq!(doc["motions"][1]["edited"], true);
    assert!(doc["motions"][0].get("edited").is_none());
    assert!(
        err.contains("edits[1]") && err.contains("kept, not applied"),
        "{err}"
    );
}

fn arc(x0: f32, x1: f32, h: f32, t0: f64) -> Stroke {
    let n = 60;
    Stroke::new(
        (0..=n)
            .map(|i| {
                let u = i as f32 / n as f32;
                Sample::new(
                    x0 + (x1 - x0) * u,
                    600.0 - h * (std::f32::consts::PI * u).sin(),
                    t0 + i as f64 / 120.0,
                )
            })
            .collect(),
    )
}

#[test]
fn strokes_read_as_one_doodle_with_pauses_and_walks_between() {
    // Two steps; the pen lifts for 0.5 s and comes down at the same place:
    // a pause. Then it lifts again and comes down 200 px further on: the
    // character walks there in the pen-up time.
    let strokes = [
        arc(100.0, 200.0, 30.0, 0.0),
        arc(200.0, 300.0, 30.0, 1.0),
        arc(500.0, 600.0, 30.0, 2.0),
    ];
    let read = read_strokes(&strokes, 160.0, Facing::Right, 600.0);
    let kinds: Vec<_> = read.motions.iter().map(|m| (m.kind, m.direction)).collect();
    use Direction::*;
    use MotionKind::*;
    assert_eq!(
        kinds,
        vec![
            (Walk, Forward),
            (Pause, InPlace),
            (Walk, Forward),
            (Walk, Forward),
            (Walk, Forward),
            (Walk, Forward)
        ],
        "{:#?}",
        read.motions
    );
    let pause = &read.motions[1];
    assert!((pause.t0 - 0.5).abs() < 1e-9 && (pause.t1 - 1.0).abs() < 1e-9);
    // 200 px in steps of at most 0.8 H: two steps, in the 0.5 s pen-up.
    let (a, b) = (&read.motions[3], &read.motions[4]);
    assert!((a.x0 - 300.0).abs() < 1.0 && (b.x1 - 500.0).abs() < 1.0 && a.x1 == b.x0);
    assert!((a.t0 - 1.5).abs() < 1e-9 && (b.t1 - 2.0).abs() < 1e-9);
}

#[test]
fn later_motions_follow_an_edited_distance_and_duration() {
    let sketch = Sketch::load(concat!(env!("CARGO_MANIFEST_DIR"), "/sketches/walk.ron")).unwrap();
    let read = read_sketch(&sketch, 160.0, Facing::Right);
    let mut motions = read.motions.clone();
    let first = &read.motions[0];
    let edits = [Edit {
        at: first.t0,
        distance: Some(first.distance + 40.0),
        duration: Some(first.duration() + 0.5),
        ..Edit::default()
    }];
    apply_edits(&mut motions, &edits);
    assert!((motions[0].x1 - (first.x1 + 40.0)).abs() < 1e-3);
    for (m, r) in motions.iter().zip(&read.motions).skip(1) {
        assert!(
            (m.x1 - r.x1 - 40.0).abs() < 1e-3,
            "later landings move with the edit"
        );
        assert!(
            (m.t0 - r.t0 - 0.5).abs() < 1e-9,
            "later motions start later"
        );
    }
    let last = motions[0].progress.last().unwrap();
    assert!((last.0 - motions[0].t1).abs() < 1e-9);
}
