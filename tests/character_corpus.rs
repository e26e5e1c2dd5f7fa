//! The link inference on a corpus of hand-drawn characters: every one of
//! the 5040 drawing orders, H from 90 to 260 px, facing either way, with and
//! without details, jittered as a hand draws. At least 99% must read fully
//! right (every link, H within 5%, the facing, every detail on its link);
//! each miss is printed.

use doodle_testkit::character::ORDERS;
use doodle_testkit::{CharacterSpec, Rng};
use motion_doodle::character::Character;

#[test]
fn the_corpus_reads() {
    let mut rng = Rng::new(0x5EED_C0DE);
    let (mut misses, mut worst_h, mut with_details, mut details_bound) = (0, 0.0f32, 0, 0);
    let mut sum_h = 0.0f32;
    for order in 0..ORDERS {
        let spec = CharacterSpec::random(&mut rng).order_index(order);
        let drawn = spec.draw();
        let truth = &drawn.truth;
        let what = match Character::infer(&drawn.strokes, None) {
            Err(e) => Some(format!("refused: {e}")),
            Ok(c) => {
                let h_err = (c.height - truth.height).abs() / truth.height;
                let drawn_err = (truth.height - spec.height).abs() / spec.height;
                assert!(
                    drawn_err < 0.05,
                    "the generator drew H {} for {}",
                    truth.height,
                    spec.height
                );
                worst_h = worst_h.max(h_err);
                sum_h += h_err;
                let details: Vec<(usize, _)> =
                    c.details.iter().map(|d| (d.stroke, d.link)).collect();
                if !truth.details.is_empty() {
                    with_details += 1;
                    details_bound += usize::from(details == truth.details);
                }
                if c.links != truth.links {
                    Some(format!("links {:?}, drawn {:?}", c.links, truth.links))
                } else if h_err > 0.05 {
                    Some(format!("H {} for {}", c.height, truth.height))
                } else if c.facing != truth.facing {
                    Some(format!("facing {}", c.facing))
                } else if details != truth.details {
                    Some(format!("details {details:?}, drawn {:?}", truth.details))
                } else {
                    None
                }
            }
        };
        if let Some(what) = what {
            misses += 1;
            println!(
                "miss: order {order} H {:.0} {} {:?}: {what}",
                spec.height, spec.facing, spec.details
            );
        }
    }
    let rate = 1.0 - misses as f64 / ORDERS as f64;
    println!(
        "read {:.2}% of {ORDERS}; H error mean {:.2}%, worst {:.2}%; details bound in {details_bound} of {with_details}",
        100.0 * rate,
        100.0 * sum_h / ORDERS as f32,
        100.0 * worst_h
    );
    assert!(rate >= 0.99, "only {:.2}% read", 100.0 * rate);
}
