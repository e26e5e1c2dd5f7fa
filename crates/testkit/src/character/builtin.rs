//! The built-in character, drawn by the test kit's hand.

use super::{CharacterSpec, Proportions};
use crate::hand::Hand;
use doodle_sketch::{Sketch, Stroke};
use glam::Vec2;

/// The built-in character's sketch: 160 px tall, its pelvis 80 px above
/// the ground, facing right, standing at 15% of a 1280 × 720 canvas on the
/// ground line at 600, drawn by a hand. `cargo run --example make_builtin`
/// writes it to `assets/builtin-character.ron`.
///
/// The legs are lengthened until the pelvis is at half the height as the
/// reader reads it, and the drawing is then scaled about the sole so that
/// the height reads as exactly 160.
pub fn draw_builtin() -> Sketch {
    use doodle_character::{Character, Joint};
    let mut sketch = Sketch::default();
    let at = Vec2::new(0.15 * sketch.canvas.width, sketch.ground);
    let spec = |legs: f32| {
        let p = Proportions {
            lower_leg: legs,
            upper_leg: legs,
            ..Proportions::default()
        };
        // Drawn head first, down to the foot (the default order).
        CharacterSpec::new(160.0)
            .proportions(p)
            .hand(Hand {
                speed: 520.0,
                ..Hand::default()
            })
            .at(at)
            .seed(2004)
            .draw()
            .strokes
    };
    // The pelvis's share of the height, as read, for legs of length `legs`.
    let share = |strokes: &[Stroke]| {
        Character::infer(strokes, None).map_or(0.5, |c| {
            (c.skeleton.sole() - c.skeleton.rest_joint(Joint::Pelvis).y) / c.height
        })
    };
    // Secant steps on the leg length.
    let (mut a, mut b) = (0.22f32, 0.25f32);
    let (mut fa, mut fb) = (share(&spec(a)) - 0.5, share(&spec(b)) - 0.5);
    for _ in 0..6 {
        if (fb - fa).abs() < 1e-7 {
            break;
        }
        let c = b - fb * (b - a) / (fb - fa);
        (a, fa) = (b, fb);
        b = c.clamp(0.15, 0.35);
        fb = share(&spec(b)) - 0.5;
    }
    let mut strokes = spec(b);
    if let Ok(c) = Character::infer(&strokes, None) {
        let k = 160.0 / c.height;
        let origin = Vec2::new(at.x, c.skeleton.sole());
        for s in &mut strokes {
            for p in &mut s.points {
                let q = origin + (p.pos() - origin) * k;
                (p.x, p.y) = ((q.x * 100.0).round() / 100.0, (q.y * 100.0).round() / 100.0);
            }
        }
    }
    sketch.character = strokes;
    sketch
}
