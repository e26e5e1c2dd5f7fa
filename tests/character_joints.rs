//! The joints and the rest pose against the strokes: each joint read where
//! the generator meant it (the hip where the upper leg meets the torso, and
//! so on), the bones from joint to joint, masses and centre of mass where
//! the strokes are.

use doodle_testkit::{CharacterSpec, DrawnJoints, Rng};
use glam::Vec2;
use motion_doodle::character::{Bone, Character, Joint, screen_angle};

/// The truth's joints by name, near side.
fn named(t: &DrawnJoints) -> [(Joint, Vec2); 10] {
    use Joint::*;
    [
        (Pelvis, t.pelvis),
        (NearHip, t.hip),
        (NearKnee, t.knee),
        (NearAnkle, t.ankle),
        (NearToe, t.toe),
        (NearShoulder, t.shoulder),
        (NearElbow, t.elbow),
        (NearWrist, t.wrist),
        (Neck, t.neck),
        (Head, t.head),
    ]
}

/// Reads `n` random characters with links meeting `sloppiness` loosely and
/// returns the worst joint error in px beyond `slack` px + `per_h` of H
/// (twice that for the top of the head, which is found along the line from
/// the neck through the head's centre, so an error at the neck doubles
/// there).
fn worst_joint(seed: u64, n: usize, sloppiness: f32, slack: f32, per_h: f32) -> f32 {
    let mut rng = Rng::new(seed);
    let mut worst = f32::NEG_INFINITY;
    for _ in 0..n {
        let spec = CharacterSpec::random(&mut rng).sloppiness(sloppiness);
        let drawn = spec.draw();
        let c = Character::infer(&drawn.strokes, None).expect("reads");
        assert_eq!(c.links, drawn.truth.links);
        for (joint, truth) in named(&drawn.truth.joints) {
            let got = c.skeleton.rest_joint(joint);
            let k = if joint == Joint::Head { 2.0 } else { 1.0 };
            let over = got.distance(truth) - k * (slack + per_h * spec.height);
            if over > 0.0 {
                println!(
                    "{joint}: read {got}, drawn {truth} ({:.1} px) in H {:.0}",
                    got.distance(truth),
                    spec.height
                );
            }
            worst = worst.max(over);
        }
    }
    worst
}

#[test]
fn joints_are_where_the_links_meet() {
    // Links drawn to meet: every joint within 3 px + 2% of H (the hand's
    // wobble and tremor move each end a pixel or two).
    assert!(worst_joint(11, 300, 0.0, 3.0, 0.02) <= 0.0);
}

#[test]
fn joints_of_loosely_drawn_links_are_between_their_ends() {
    // Ends up to 3% of H off their joint: the joint read is between them.
    assert!(worst_joint(12, 300, 0.03, 3.0, 0.04) <= 0.0);
}

#[test]
fn the_rest_pose_runs_from_joint_to_joint() {
    let mut rng = Rng::new(13);
    for _ in 0..50 {
        let spec = CharacterSpec::random(&mut rng);
        let c = Character::infer(&spec.draw().strokes, None).unwrap();
        let s = &c.skeleton;
        for b in Bone::ALL {
            let (a, z) = (s.rest_joint(b.start()), s.rest_joint(b.end()));
            assert!((s.length(b) - a.distance(z)).abs() < 1e-3, "{b}");
            let dir = Vec2::new(s.rest_angle(b).cos(), -s.rest_angle(b).sin());
            assert!(dir.distance((z - a).normalize()) < 1e-3, "{b} angle");
            assert!(s.mass(b) > 0.0, "{b} has mass");
            if let Some(t) = b.twin() {
                assert_eq!(s.length(b), s.length(t));
                assert_eq!(s.mass(b), s.mass(t));
            }
        }
        // Standing: the torso points up, the upper leg down, the foot the
        // way it faces.
        let up = screen_angle(-Vec2::Y);
        assert!((s.rest_angle(Bone::Torso) - up).abs() < 0.5);
        assert!((s.rest_angle(Bone::NearUpperLeg) + up).abs() < 0.5);
        let foot = s.rest_angle(Bone::NearFoot).cos() * spec.facing.sign();
        assert!(foot > 0.7, "the foot points the way it faces");
        // The centre of mass is inside the body's box, around the hips.
        let com = s.com();
        let (top, sole) = (s.rest_joint(Joint::Head).y, s.sole());
        assert!(com.y > top && com.y < sole);
        assert!((com.y - s.rest_joint(Joint::Pelvis).y).abs() < 0.25 * c.height);
        assert!((s.sole() - s.rest_joint(Joint::NearToe).y).abs() < 1e-3);
    }
}
