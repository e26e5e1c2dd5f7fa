//! The figure of a character read by the `character` stage: its bones
//! and bound strokes as a [`Rig`], and its poses as [`RigPose`]s.

use crate::rig::{Layer, Rig, RigBone, RigPose, RigStroke, Rigid2, StrokeKind};
use doodle_character::{self as character, Bone, Character, Skeleton};

/// The rig of a character read from `strokes` (the sketch's
/// character strokes, or the built-in character's).
///
/// The character stage's angles turn counter-clockwise on screen, the
/// renderer's clockwise (a rotation about +z into the screen), hence the
/// sign.
pub fn rig_of(character: &Character) -> Rig {
    let skeleton = &character.skeleton;
    let bones = Bone::ALL
        .iter()
        .map(|&b| RigBone {
            name: b.as_str().into(),
            parent: b.parent().map(|p| p as usize),
            rest: rigid(skeleton.bone(b).frame),
        })
        .collect();
    let detail = |stroke: usize| character.details.iter().any(|d| d.stroke == stroke);
    let strokes = character
        .bindings
        .iter()
        .map(|binding| {
            let frame = skeleton.bone(binding.bone).frame;
            RigStroke {
                points: binding.points.iter().map(|&p| frame.to_world(p)).collect(),
                bone: binding.bone as usize,
                layer: match binding.bone.side() {
                    Some(character::Side::Near) => Layer::Near,
                    Some(character::Side::Far) => Layer::Far,
                    None => Layer::Center,
                },
                kind: if detail(binding.stroke) {
                    StrokeKind::Detail
                } else {
                    StrokeKind::Link
                },
            }
        })
        .collect();
    Rig { bones, strokes }
}

fn rigid(frame: character::BoneFrame) -> Rigid2 {
    Rigid2 {
        angle: -frame.angle,
        translation: frame.origin,
    }
}

/// The figure's pose of a character's pose: every bone's world frame.
pub fn pose_of(skeleton: &Skeleton, pose: &character::Pose) -> RigPose {
    let posed = skeleton.forward(pose);
    RigPose {
        bones: posed.frames.iter().map(|&f| rigid(f)).collect(),
    }
}
