//! The clip file format seen from outside: RON and JSON round trips
//! (property-tested), deterministic output, versioning and errors that say
//! where.

use std::f32::consts::TAU;

use glam::{Quat, Vec2};
use motion_doodle::curves::{
    AnyTrack, Clip, ClipError, ClipFormat, Curve, EaseFamily, EaseMode, Easing, Interp, Key, Track,
};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

fn interp() -> impl Strategy<Value = Interp> {
    prop_oneof![
        Just(Interp::Constant),
        Just(Interp::Linear),
        Just(Interp::Hermite),
        Just(Interp::CatmullRom),
        (0usize..11, 0usize..3).prop_map(|(f, m)| {
            let mode = [EaseMode::In, EaseMode::Out, EaseMode::InOut][m];
            Interp::Ease(Easing::Penner(EaseFamily::ALL[f], mode))
        }),
        Just(Interp::Ease(
            "cubic-bezier(0.25, 0.1, 0.25, 1)".parse().unwrap()
        )),
    ]
}

fn keys<T: std::fmt::Debug + Clone>(
    value: impl Strategy<Value = T>,
) -> impl Strategy<Value = Vec<Key<T>>> {
    prop::collection::vec((0.001..1.0_f32, value, interp()), 1..8).prop_map(|v| {
        let mut t = 0.0;
        v.into_iter()
            .map(|(dt, value, interp)| {
                t += dt;
                Key::new(t, value, interp)
            })
            .collect()
    })
}

fn any_track() -> impl Strategy<Value = AnyTrack> {
    let f = -1e3..1e3_f32;
    prop_oneof![
        keys(f.clone()).prop_map(|k| AnyTrack::Scalar(Track::new(k).unwrap())),
        keys((f.clone(), f.clone()).prop_map(|(x, y)| Vec2::new(x, y)))
            .prop_map(|k| AnyTrack::Vec2(Track::new(k).unwrap())),
        keys(f.prop_map(Quat::from_rotation_z))
            .prop_map(|k| AnyTrack::Quat(Track::new(k).unwrap())),
    ]
}

fn clip() -> impl Strategy<Value = Clip> {
    (
        0.0..100.0_f32,
        prop::collection::btree_map("[a-z_]{1,12}", any_track(), 0..6),
    )
        .prop_map(|(duration, tracks)| Clip { duration, tracks })
}

proptest! {
    #![proptest_config(ProptestConfig {
        // The regression files sit next to this file (tests/ has no lib.rs
        // for proptest's default to find): every recorded case runs first.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::with_cases(256)
    })]

    #[test]
    fn clips_round_trip_through_ron_and_json(c in clip()) {
        let ron = c.to_ron().unwrap();
        let back = Clip::from_ron_str(&ron).unwrap();
        prop_assert_eq!(&back, &c);
        prop_assert_eq!(back.to_ron().unwrap(), ron, "RON output is deterministic");
        let json = c.to_json().unwrap();
        let back = Clip::from_json_str(&json).unwrap();
        prop_assert_eq!(&back, &c);
        prop_assert_eq!(back.to_json().unwrap(), json);
    }
}

fn sample_clip() -> Clip {
    let mut clip = Clip::new(1.0);
    let knee = Track::new(vec![
        Key::new(0.0, 0.0, Interp::Hermite),
        Key::new(0.5, 1.2, Interp::Ease("quad-in-out".parse().unwrap())),
        Key::new(1.0, 0.0, Interp::Linear),
    ])
    .unwrap();
    clip.tracks
        .insert("near_knee".into(), AnyTrack::Scalar(knee));
    let flip = Track::from_values(&[0.0, 1.0], &[0.0, TAU], Interp::Linear).unwrap();
    clip.tracks.insert("torso".into(), AnyTrack::Scalar(flip));
    let root = Track::from_values(
        &[0.0, 1.0],
        &[Vec2::ZERO, Vec2::new(120.0, 0.0)],
        Interp::Linear,
    )
    .unwrap();
    clip.tracks
        .insert("root_translation".into(), AnyTrack::Vec2(root));
    clip
}

#[test]
fn ron_layout_is_the_documented_one() {
    let text = sample_clip().to_ron().unwrap();
    assert!(
        text.starts_with("(\n    version: 1,\n    duration: 1.0,\n"),
        "{text}"
    );
    assert!(text.contains(r#"interp: Ease("quad-in-out")"#), "{text}");
    assert!(text.contains("tangent: Some("), "{text}");
    // Tracks in name order.
    let (a, b, c) = (
        text.find("near_knee").unwrap(),
        text.find("root_translation").unwrap(),
        text.find("torso").unwrap(),
    );
    assert!(a < b && b < c);
    // A flip stays a 2π turn.
    let back = Clip::from_ron_str(&text).unwrap();
    assert_eq!(back.scalar("torso").unwrap().sample(1.0), TAU);
}

#[test]
fn other_versions_are_refused() {
    let ron = sample_clip()
        .to_ron()
        .unwrap()
        .replace("version: 1", "version: 2");
    assert!(matches!(
        Clip::from_ron_str(&ron),
        Err(ClipError::Version { found: 2 })
    ));
    let json = sample_clip()
        .to_json()
        .unwrap()
        .replace("\"version\": 1", "\"version\": 7");
    let err = Clip::from_json_str(&json).unwrap_err();
    assert!(matches!(err, ClipError::Version { found: 7 }));
    assert!(err.to_string().contains("version 7"), "{err}");
}

#[test]
fn parse_errors_name_line_and_column() {
    let ron = "(\n    version: 1,\n    duration: 1.0,\n    tracks: {\n        \"a\": Scalar((keys: [(time: 0.0, value: oops, interp: Linear)])),\n    },\n)\n";
    match Clip::from_ron_str(ron) {
        Err(ClipError::Parse {
            format: ClipFormat::Ron,
            line,
            column,
            ..
        }) => {
            assert_eq!(line, 5);
            assert!(column > 20, "column {column}");
        }
        other => panic!("{other:?}"),
    }
    let json = "{\n  \"version\": 1,\n  \"duration\": 1.0,\n  \"tracks\": {\n    \"a\": {\"Scalar\": {\"keys\": []}}\n  }\n}";
    match Clip::from_json_str(json) {
        Err(ClipError::Parse {
            format: ClipFormat::Json,
            line,
            message,
            ..
        }) => {
            assert_eq!(line, 5, "{message}");
            assert!(message.contains("at least one key"), "{message}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn invalid_tracks_are_errors_not_panics() {
    for bad in [
        // Times not increasing.
        r#"(version: 1, duration: 1.0, tracks: {"a": Scalar((keys: [(time: 1.0, value: 0.0, interp: Linear), (time: 0.5, value: 1.0, interp: Linear)]))})"#,
        // Unknown easing.
        r#"(version: 1, duration: 1.0, tracks: {"a": Scalar((keys: [(time: 0.0, value: 0.0, interp: Ease("wobbly"))]))})"#,
        // Negative duration.
        r#"(version: 1, duration: -1.0, tracks: {})"#,
        // No version.
        r#"(duration: 1.0, tracks: {})"#,
        "",
    ] {
        assert!(
            matches!(Clip::from_ron_str(bad), Err(ClipError::Parse { .. })),
            "{bad}"
        );
    }
}

#[test]
fn save_and_load_by_extension() {
    use motion_doodle::export::{ClipFileError, load_clip};
    let dir = tempfile::tempdir().unwrap();
    let clip = sample_clip();
    for (name, format) in [
        ("walk.clip.ron", ClipFormat::Ron),
        ("walk.clip.json", ClipFormat::Json),
    ] {
        let path = dir.path().join(name);
        std::fs::write(&path, clip.to_string_as(format).unwrap()).unwrap();
        assert_eq!(load_clip(&path).unwrap(), clip);
    }
    let gif = dir.path().join("walk.gif");
    assert!(matches!(load_clip(&gif), Err(ClipFileError::Extension(_))));
    let missing = dir.path().join("none.clip.ron");
    let err = load_clip(&missing).unwrap_err();
    assert!(err.to_string().contains("none.clip.ron"), "{err}");
    let broken = dir.path().join("broken.clip.json");
    std::fs::write(&broken, "{").unwrap();
    let err = load_clip(&broken).unwrap_err();
    assert!(
        err.to_string().contains("broken.clip.json") && err.to_string().contains("line 1"),
        "{err}"
    );
}
