//! The character generator itself: every drawing order is reachable, what
//! it draws is a valid sketch timed like a hand, and its truth says what
//! was drawn.

use doodle_testkit::character::{ORDERS, order_from_index};
use doodle_testkit::{CharacterSpec, Details, Malformation, Rng};
use motion_doodle::sketch::{Link, Sketch};
use std::collections::HashSet;

#[test]
fn every_order_is_reachable() {
    let orders: HashSet<[Link; 7]> = (0..ORDERS).map(order_from_index).collect();
    assert_eq!(orders.len(), ORDERS);
    let spec = CharacterSpec::new(120.0).order_index(77);
    let drawn = spec.draw();
    for (k, &link) in spec.order.iter().enumerate() {
        assert_eq!(
            drawn.truth.links.get(link),
            k,
            "no details: stroke k is the k-th link"
        );
    }
}

#[test]
fn drawn_characters_are_valid_sketches_timed_like_a_hand() {
    let mut rng = Rng::new(41);
    for _ in 0..100 {
        let spec = CharacterSpec::random(&mut rng).details(Details::ALL);
        let drawn = spec.draw();
        assert_eq!(drawn.strokes.len(), 11);
        let sketch = Sketch {
            character: drawn.strokes.clone(),
            ..Sketch::default()
        };
        sketch.validate().unwrap();
        for pair in drawn.strokes.windows(2) {
            let gap = pair[1].start().unwrap() - pair[0].end().unwrap();
            assert!(gap >= 0.1, "strokes follow one another with a pause");
        }
        for s in &drawn.strokes {
            for w in s.points.windows(2) {
                let dt = w[1].t - w[0].t;
                assert!((0.0..1.5 / 120.0).contains(&dt), "about 120 Hz: {dt}");
            }
        }
        let h = (drawn.truth.height - spec.height).abs() / spec.height;
        assert!(
            h < 0.05,
            "drawn H {} for {}",
            drawn.truth.height,
            spec.height
        );
        // Each detail comes after the link it is drawn on.
        for &(stroke, link) in &drawn.truth.details {
            assert!(stroke > drawn.truth.links.get(link));
        }
        // The foot points the way the character faces.
        let j = drawn.truth.joints;
        assert_eq!((j.toe.x - j.ankle.x).signum(), spec.facing.sign());
    }
}

#[test]
fn malformed_characters_are_drawn_as_asked() {
    let spec = CharacterSpec::new(150.0).seed(8);
    assert_eq!(
        spec.draw_malformed(Malformation::MissingLink(Link::Foot))
            .len(),
        6
    );
    assert_eq!(spec.draw_malformed(Malformation::TooFewStrokes(3)).len(), 3);
    assert_eq!(spec.draw_malformed(Malformation::TwoHeads).len(), 8);
    assert_eq!(spec.draw_malformed(Malformation::NoTorso).len(), 10);
    assert_eq!(spec.draw().strokes, spec.draw().strokes, "seeded");
}
