//! Characters the inference cannot read are refused with a typed error
//! saying which link is missing or doubtful, and nothing panics.

use doodle_testkit::{CharacterSpec, Malformation, Rng};
use motion_doodle::character::{Character, CharacterError, Doubt};
use motion_doodle::sketch::{Link, Links, Sample, Stroke};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

fn specs(seed: u64, n: usize) -> Vec<CharacterSpec> {
    let mut rng = Rng::new(seed);
    (0..n).map(|_| CharacterSpec::random(&mut rng)).collect()
}

#[test]
fn too_few_strokes_are_refused() {
    for (k, spec) in specs(21, 70).into_iter().enumerate() {
        let n = k % 7;
        let strokes = spec.draw_malformed(Malformation::TooFewStrokes(n));
        assert_eq!(
            Character::infer(&strokes, None),
            Err(CharacterError::TooFewStrokes { found: n })
        );
    }
    let err = CharacterError::TooFewStrokes { found: 3 }.to_string();
    assert!(
        err.contains("3 strokes") && err.contains("upper_arm"),
        "{err}"
    );
}

#[test]
fn a_missing_link_is_refused() {
    for (k, spec) in specs(22, 70).into_iter().enumerate() {
        let gone = Link::ALL[k % 7];
        let strokes = spec.draw_malformed(Malformation::MissingLink(gone));
        assert_eq!(
            Character::infer(&strokes, None),
            Err(CharacterError::TooFewStrokes { found: 6 }),
            "without the {gone}"
        );
    }
}

#[test]
fn two_heads_are_refused() {
    for spec in specs(23, 200) {
        let strokes = spec.draw_malformed(Malformation::TwoHeads);
        match Character::infer(&strokes, None) {
            Err(CharacterError::TwoHeads { first, second }) => {
                assert!(first < second && second < strokes.len())
            }
            other => panic!("two heads read as {other:?}"),
        }
    }
}

#[test]
fn no_torso_is_refused_naming_a_link() {
    let mut torso_named = 0;
    let specs = specs(24, 200);
    for spec in &specs {
        let strokes = spec.draw_malformed(Malformation::NoTorso);
        match Character::infer(&strokes, None) {
            Err(CharacterError::Doubtful { link, doubt }) => {
                torso_named += usize::from(link == Link::Torso);
                let message = CharacterError::Doubtful { link, doubt }.to_string();
                assert!(message.contains(link.as_str()), "{message}");
            }
            other => panic!("no torso read as {other:?}"),
        }
    }
    println!("the torso named in {torso_named} of {}", specs.len());
    assert!(
        torso_named * 10 >= specs.len() * 9,
        "the torso named in {torso_named}"
    );
}

#[test]
fn a_stray_stroke_far_away_does_not_join_the_character() {
    // A foot drawn far off to the side is not the foot of this body.
    let spec = CharacterSpec::new(160.0).seed(5);
    let mut drawn = spec.draw();
    let foot = drawn.truth.links.get(Link::Foot);
    for p in &mut drawn.strokes[foot].points {
        p.x += 400.0;
    }
    match Character::infer(&drawn.strokes, None) {
        Err(CharacterError::Doubtful { doubt, .. }) => {
            assert!(matches!(doubt, Doubt::Detached { .. }), "{doubt:?}")
        }
        other => panic!("read as {other:?}"),
    }
}

#[test]
fn the_links_override_replaces_the_inference() {
    let drawn = CharacterSpec::new(150.0).seed(6).draw();
    let mut links = drawn.truth.links;
    // The person says the arms are the other way round: so be it.
    let (ua, la) = (links.get(Link::UpperArm), links.get(Link::LowerArm));
    links.set(Link::UpperArm, la);
    links.set(Link::LowerArm, ua);
    let c = Character::infer(&drawn.strokes, Some(links)).unwrap();
    assert_eq!(c.links, links);

    let n = drawn.strokes.len();
    let mut out = drawn.truth.links;
    out.set(Link::Foot, n + 2);
    assert_eq!(
        Character::infer(&drawn.strokes, Some(out)),
        Err(CharacterError::LinkOutOfRange {
            link: Link::Foot,
            stroke: n + 2,
            count: n
        })
    );
    let mut twice = drawn.truth.links;
    twice.set(Link::Foot, twice.get(Link::Head));
    assert!(matches!(
        Character::infer(&drawn.strokes, Some(twice)),
        Err(CharacterError::LinkRepeated {
            second: Link::Foot,
            ..
        })
    ));
    let mut strokes = drawn.strokes.clone();
    strokes[drawn.truth.links.get(Link::Torso)].points.clear();
    assert_eq!(
        Character::infer(&strokes, Some(drawn.truth.links)),
        Err(CharacterError::LinkEmpty {
            link: Link::Torso,
            stroke: drawn.truth.links.get(Link::Torso)
        })
    );
}

fn strokes_strategy() -> impl Strategy<Value = Vec<Stroke>> {
    let coord = prop_oneof![
        8 => -50.0f32..1300.0,
        1 => Just(f32::NAN),
        1 => Just(f32::INFINITY),
        1 => -1e30f32..1e30,
        1 => Just(100.0f32),
    ];
    let sample = (coord.clone(), coord).prop_map(|(x, y)| Sample::new(x, y, 0.0));
    let stroke = prop::collection::vec(sample, 0..40).prop_map(Stroke::new);
    prop::collection::vec(stroke, 0..14)
}

proptest! {
    #![proptest_config(ProptestConfig {
        // The regression files sit next to this file (tests/ has no lib.rs
        // for proptest's default to find): every recorded case runs first.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::with_cases(300)
    })]

    #[test]
    fn random_strokes_read_or_are_refused(strokes in strokes_strategy(), pick in any::<[u8; 7]>()) {
        if let Ok(c) = Character::infer(&strokes, None) {
            prop_assert!(c.height >= 0.0);
            let _ = c.skeleton.forward(&c.placement(600.0, 100.0));
            let _ = c.summary();
        }
        let links = Links(pick.map(|p| p as usize % (strokes.len() + 1)));
        if let Ok(c) = Character::infer(&strokes, Some(links)) {
            prop_assert_eq!(c.links, links);
            let _ = c.skeleton.forward(&c.standing(motion_doodle::sketch::Sketch::default().canvas, 600.0));
        }
    }

    #[test]
    fn drawn_characters_with_a_stroke_moved_never_panic(seed in any::<u64>(), which in 0usize..7, dx in -500.0f32..500.0, dy in -500.0f32..500.0) {
        let drawn = CharacterSpec::random(&mut Rng::new(seed)).draw();
        let mut strokes = drawn.strokes;
        let k = which % strokes.len();
        for p in &mut strokes[k].points {
            p.x += dx;
            p.y += dy;
        }
        let _ = Character::infer(&strokes, None);
    }
}
