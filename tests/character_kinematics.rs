//! Forward kinematics, angles counter-clockwise as seen on screen (y down
//! canvas): the rest pose gives the rest joints, bones keep their lengths,
//! a joint turns only what hangs from it, and bound strokes follow.

use doodle_testkit::{CharacterSpec, Details, Rng};
use glam::Vec2;
use motion_doodle::character::{Bone, Character, Joint, Pose, turn};
use std::f32::consts::FRAC_PI_2;

fn close(a: Vec2, b: Vec2) -> bool {
    a.distance(b) < 1e-3
}

#[test]
fn the_rest_pose_is_the_drawing() {
    let c = Character::builtin();
    let posed = c.skeleton.forward(&c.skeleton.rest_pose());
    for j in Joint::ALL {
        assert!(close(posed.joint(j), c.skeleton.rest_joint(j)), "{j}");
    }
    assert!(close(posed.com, c.skeleton.com()));
}

#[test]
fn turning_the_root_turns_the_body_about_the_pelvis() {
    let c = Character::builtin();
    let rest = c.skeleton.rest_pose();
    let mut pose = rest;
    pose.set_angle(Bone::Torso, FRAC_PI_2);
    let posed = c.skeleton.forward(&pose);
    let pelvis = rest.root;
    for j in Joint::ALL {
        let want = pelvis + turn(c.skeleton.rest_joint(j) - pelvis, FRAC_PI_2);
        assert!(close(posed.joint(j), want), "{j}");
    }
    // Counter-clockwise on screen: the head, above the pelvis, goes left.
    let head = posed.joint(Joint::Head) - pelvis;
    assert!(head.x < -70.0 && head.y.abs() < 20.0, "{head}");
}

#[test]
fn a_joint_turns_only_what_hangs_from_it() {
    let c = Character::builtin();
    let rest = c.skeleton.forward(&c.skeleton.rest_pose());
    let mut pose = c.skeleton.rest_pose();
    pose.set_angle(Bone::NearLowerLeg, 0.8);
    let posed = c.skeleton.forward(&pose);
    let knee = rest.joint(Joint::NearKnee);
    for j in Joint::ALL {
        let moved = !close(posed.joint(j), rest.joint(j));
        let below_knee = matches!(j, Joint::NearAnkle | Joint::NearToe);
        assert_eq!(moved, below_knee, "{j}");
        if below_knee {
            let want = knee + turn(rest.joint(j) - knee, 0.8);
            assert!(close(posed.joint(j), want), "{j}");
        }
    }
}

#[test]
fn random_poses_keep_bone_lengths_and_bound_strokes_follow() {
    let mut rng = Rng::new(31);
    for _ in 0..40 {
        let spec = CharacterSpec::random(&mut rng).details(Details::ALL);
        let drawn = spec.draw();
        let c = Character::infer(&drawn.strokes, None).unwrap();
        let mut pose = Pose::at(Vec2::new(rng.range(0.0, 1000.0), rng.range(0.0, 700.0)));
        for b in Bone::ALL {
            pose.set_angle(b, rng.range(-3.0, 3.0));
        }
        let posed = c.skeleton.forward(&pose);
        assert!(close(posed.joint(Joint::Pelvis), pose.root));
        for b in Bone::ALL {
            let (a, z) = (posed.joint(b.start()), posed.joint(b.end()));
            assert!((a.distance(z) - c.skeleton.length(b)).abs() < 1e-2, "{b}");
            if let Some(p) = b.parent().filter(|&p| p != Bone::Torso) {
                assert!(close(posed.joint(p.end()), a), "{b} hangs from {p}'s end");
            }
            let f = posed.frame(b);
            assert!(f.to_world(Vec2::new(c.skeleton.length(b), 0.0)).distance(z) < 1e-2);
        }
        // At rest, every binding gives back the stroke as drawn; posed, a
        // bound point keeps its distance to its bone's start joint.
        let rest = c.skeleton.forward(&c.skeleton.rest_pose());
        for binding in &c.bindings {
            let stroke = &drawn.strokes[binding.stroke];
            assert_eq!(stroke.points.len(), binding.points.len());
            let (at_rest, moved) = (rest.frame(binding.bone), posed.frame(binding.bone));
            for (s, &local) in stroke.points.iter().zip(&binding.points) {
                assert!(at_rest.to_world(local).distance(s.pos()) < 1e-2);
                let r0 = s.pos().distance(at_rest.origin);
                assert!((moved.to_world(local).distance(moved.origin) - r0).abs() < 1e-2);
            }
        }
        // Limbs and what is drawn on them are bound twice, near and far.
        let far = c
            .bindings
            .iter()
            .filter(|b| b.bone.twin().is_some())
            .count();
        let limb_strokes = c
            .bindings
            .iter()
            .filter(|b| b.bone.side() == Some(motion_doodle::character::Side::Near))
            .count();
        assert_eq!(far, 2 * limb_strokes);
        assert_eq!(c.bindings.len(), drawn.strokes.len() + limb_strokes);
    }
}
