//! The built-in character: a sketch file in the repository, read through
//! the same inference as a drawn one; 160 px tall, pelvis 80 px above the
//! ground, facing right; placed as `skeleton.md` says.

use doodle_testkit::character::draw_builtin;
use motion_doodle::character::{BUILTIN_SKETCH, Bone, Character, Facing, Joint, builtin_sketch};
use motion_doodle::sketch::{Sketch, parse};

#[test]
fn the_builtin_reads_as_the_spec_says() {
    let c = Character::builtin();
    assert!(c.builtin);
    assert_eq!(c.facing, Facing::Right);
    assert!((c.height - 160.0).abs() < 0.05, "H = {}", c.height);
    let pose = c.placement(600.0, 300.0);
    let posed = c.skeleton.forward(&pose);
    let pelvis = 600.0 - posed.joint(Joint::Pelvis).y;
    assert!(
        (pelvis - 80.0).abs() < 0.5,
        "pelvis {pelvis} px above the ground"
    );
    let head = 600.0 - posed.joint(Joint::Head).y;
    assert!(
        (head - 160.0).abs() < 1.0,
        "head top {head} px above the ground"
    );
    assert!(c.details.is_empty());
    println!(
        "built-in: H {:.2}, pelvis {pelvis:.2}, head {head:.2}, links {:?}",
        c.height, c.links
    );
}

#[test]
fn the_builtin_takes_the_drawn_path() {
    let sketch = builtin_sketch();
    assert!(sketch.motion.is_empty() && sketch.character.len() == 7);
    let mut drawn = Character::infer(&sketch.character, None).unwrap();
    drawn.builtin = true;
    assert_eq!(drawn, Character::builtin());
    // A sketch with no character strokes uses it.
    let empty = Sketch::default();
    assert_eq!(
        Character::from_sketch(&empty).unwrap(),
        Character::builtin()
    );
}

#[test]
fn the_builtin_file_is_what_the_test_kit_draws() {
    // `cargo run --example make_builtin` writes the file again.
    let file = parse(BUILTIN_SKETCH, "builtin-character.ron").unwrap();
    let drawn = draw_builtin();
    assert_eq!(file.character.len(), drawn.character.len());
    for (a, b) in file.character.iter().zip(&drawn.character) {
        assert_eq!(a.points.len(), b.points.len());
        for (p, q) in a.points.iter().zip(&b.points) {
            assert!(p.pos().distance(q.pos()) < 0.02 && (p.t - q.t).abs() < 1e-4);
        }
    }
}

#[test]
fn placement_stands_the_feet_on_the_ground_at_x() {
    let c = Character::builtin();
    for (ground, x) in [(600.0, 192.0), (420.0, 1000.0)] {
        let posed = c.skeleton.forward(&c.placement(ground, x));
        for ankle in [Joint::NearAnkle, Joint::FarAnkle] {
            assert!((posed.joint(ankle).x - x).abs() < 1e-3);
        }
        for toe in [Joint::NearToe, Joint::FarToe] {
            assert!(
                (posed.joint(toe).y - ground).abs() < 0.5,
                "toe on the ground"
            );
        }
        // The lowest point of the foot stroke is on the ground line.
        let foot = posed.frame(Bone::NearFoot);
        let binding = c
            .bindings
            .iter()
            .find(|b| b.bone == Bone::NearFoot)
            .unwrap();
        let lowest = binding
            .points
            .iter()
            .map(|&p| foot.to_world(p).y)
            .fold(f32::NEG_INFINITY, f32::max);
        assert!((lowest - ground).abs() < 1e-3, "sole at {lowest}");
    }
    let canvas = Sketch::default().canvas;
    let standing = c.skeleton.forward(&c.standing(canvas, 600.0));
    assert!((standing.joint(Joint::NearAnkle).x - 0.15 * canvas.width).abs() < 1e-3);
}
