//! Round trip of random sketches: load → save → load gives the same sketch,
//! for any finite numbers, times, links and edits (proptest).

use motion_doodle::sketch::{
    Canvas, Direction, Edit, Link, Links, MotionKind, Sample, Sketch, Stroke, bounds, parse,
    write_ron,
};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

fn finite32() -> impl Strategy<Value = f32> {
    prop_oneof![
        -5000.0f32..5000.0,
        proptest::num::f32::NORMAL | proptest::num::f32::SUBNORMAL | proptest::num::f32::ZERO,
    ]
}

/// Strokes whose times never decrease, within and across strokes.
fn strokes(max: usize) -> impl Strategy<Value = Vec<Vec<(f32, f32, f64)>>> {
    prop::collection::vec(
        prop::collection::vec((finite32(), finite32(), 0.0f64..0.05), 1..20),
        0..max,
    )
}

fn timed(raw: Vec<Vec<(f32, f32, f64)>>, clock: &mut f64) -> Vec<Stroke> {
    raw.into_iter()
        .map(|pts| {
            *clock += 0.5;
            Stroke::new(
                pts.into_iter()
                    .map(|(x, y, dt)| {
                        *clock += dt;
                        Sample::new(x, y, *clock)
                    })
                    .collect(),
            )
        })
        .collect()
}

fn edit() -> impl Strategy<Value = Edit> {
    (
        -10.0f64..1e4,
        prop::option::of(prop::sample::select(MotionKind::ALL.to_vec())),
        prop::option::of(0.0f32..1000.0),
        prop::option::of(0.0f32..1000.0),
        prop::option::of(0.01f64..100.0),
    )
        .prop_map(|(at, kind, height, distance, duration)| Edit {
            at,
            direction: kind.map(|k| {
                if k.allows(Direction::Forward) {
                    Direction::Forward
                } else {
                    Direction::InPlace
                }
            }),
            kind,
            height,
            distance,
            duration,
        })
}

prop_compose! {
    fn sketch()(
        width in 1.0f32..8000.0,
        height in 1.0f32..8000.0,
        ground_at in 0.0f32..=1.0,
        character in strokes(10),
        motion in strokes(4),
        terrain in prop_oneof![Just(Vec::new()), strokes(3)],
        // Every speed a file may hold (bounds.rs; the bound came after this
        // strategy, and a fresh seed drew 0.01, which files now refuse).
        speed in prop_oneof![Just(1.0), bounds::MIN_SPEED..=bounds::MAX_SPEED],
        links in any::<bool>(),
        edits in prop::collection::vec(edit(), 0..3),
        start in 0.0f64..1e5,
    ) -> Sketch {
        let mut clock = start;
        let character = timed(character, &mut clock);
        let motion = timed(motion, &mut clock);
        let terrain = timed(terrain, &mut clock);
        let links = (links && character.len() >= 7).then(|| {
            let mut l = Links([0; 7]);
            for (i, link) in Link::ALL.into_iter().enumerate() {
                l.set(link, 6 - i);
            }
            l
        });
        Sketch {
            canvas: Canvas { width, height },
            ground: (height * ground_at).min(height),
            character,
            motion,
            terrain,
            speed,
            links,
            edits,
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        // The regression files sit next to this file (tests/ has no lib.rs
        // for proptest's default to find): every recorded case runs first.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::with_cases(256)
    })]

    #[test]
    fn load_save_load_is_equal(s in sketch()) {
        prop_assert_eq!(s.validate(), Ok(()));
        let text = write_ron(&s);
        let back = parse(&text, "random.ron").map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(&back, &s);
        // Bit for bit, not only ==: -0.0 and 0.0 must stay apart.
        let bits = |s: &Sketch| s.strokes().flat_map(|st| st.points.iter().map(|p| (p.x.to_bits(), p.y.to_bits(), p.t.to_bits()))).collect::<Vec<_>>();
        prop_assert_eq!(bits(&back), bits(&s));
        prop_assert_eq!(&write_ron(&back), &text);
        // Version 2 only with terrain: a flat sketch stays readable by a
        // version-1 reader.
        let version = if s.terrain.is_empty() { "version: 1," } else { "version: 2," };
        prop_assert!(text.contains(version), "{}", &text[..text.len().min(80)]);
    }

    #[test]
    fn any_text_loads_or_is_refused_without_panic(text in ".{0,300}") {
        let _ = parse(&text, "noise.ron");
    }

    #[test]
    fn any_cut_of_a_valid_file_loads_or_is_refused(s in sketch(), cut in 0.0f64..1.0) {
        let text = write_ron(&s);
        let mut at = (text.len() as f64 * cut) as usize;
        while !text.is_char_boundary(at) { at -= 1; }
        let _ = parse(&text[..at], "cut.ron");
    }
}
