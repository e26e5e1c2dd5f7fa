//! A hand-made stick figure in the names and proportions of
//! `docs/skeleton.md`: the rig the renderer's tests, benchmark and pictures
//! use, independent of the `character` stage.

use super::rig::{Layer, Rig, RigBone, RigPose, RigStroke, Rigid2, StrokeKind};
use glam::Vec2;
use std::f32::consts::TAU;

/// Joints of the figure standing with its soles on `ground`, the pelvis
/// at x: pelvis 80 px above the ground, the top of the head 160 px.
pub struct StickJoints {
    pub pelvis: Vec2,
    pub neck: Vec2,
    pub head: Vec2,
    pub shoulder: Vec2,
    pub elbow: Vec2,
    pub wrist: Vec2,
    pub knee: Vec2,
    pub ankle: Vec2,
    pub toe: Vec2,
}

impl StickJoints {
    pub fn standing(x: f32, ground: f32) -> Self {
        let at = |dx: f32, up: f32| Vec2::new(x + dx, ground - up);
        StickJoints {
            pelvis: at(0.0, 80.0),
            neck: at(0.0, 136.0),
            head: at(0.0, 160.0),
            shoulder: at(0.0, 128.0),
            elbow: at(8.0, 102.0),
            wrist: at(20.0, 80.0),
            knee: at(6.0, 42.0),
            ankle: at(0.0, 4.0),
            toe: at(14.0, 2.0),
        }
    }
}

/// Bone indices of [`stick_figure`], in `docs/skeleton.md`'s names.
pub const BONES: [&str; 12] = [
    "torso",
    "head",
    "near_upper_arm",
    "near_lower_arm",
    "far_upper_arm",
    "far_lower_arm",
    "near_upper_leg",
    "near_lower_leg",
    "near_foot",
    "far_upper_leg",
    "far_lower_leg",
    "far_foot",
];

/// The stick figure: one stroke per link (each running a little past its
/// distal joint, as a hand draws), a round head, far limbs as copies.
pub fn stick_figure(x: f32, ground: f32) -> Rig {
    let j = StickJoints::standing(x, ground);
    let bone = |name: &str, parent: Option<usize>, from: Vec2, to: Vec2| RigBone {
        name: name.into(),
        parent,
        rest: Rigid2::bone_frame(from, to),
    };
    let bones = vec![
        bone("torso", None, j.pelvis, j.neck),
        bone("head", Some(0), j.neck, j.head),
        bone("near_upper_arm", Some(0), j.shoulder, j.elbow),
        bone("near_lower_arm", Some(2), j.elbow, j.wrist),
        bone("far_upper_arm", Some(0), j.shoulder, j.elbow),
        bone("far_lower_arm", Some(4), j.elbow, j.wrist),
        bone("near_upper_leg", Some(0), j.pelvis, j.knee),
        bone("near_lower_leg", Some(6), j.knee, j.ankle),
        bone("near_foot", Some(7), j.ankle, j.toe),
        bone("far_upper_leg", Some(0), j.pelvis, j.knee),
        bone("far_lower_leg", Some(9), j.knee, j.ankle),
        bone("far_foot", Some(10), j.ankle, j.toe),
    ];
    // A line from a to b and `over` px on, sampled every 2 px.
    let line = |a: Vec2, b: Vec2, over: f32| -> Vec<Vec2> {
        let end = b + (b - a).normalize_or_zero() * over;
        let n = ((end - a).length() / 2.0).ceil().max(1.0) as usize;
        (0..=n).map(|i| a.lerp(end, i as f32 / n as f32)).collect()
    };
    let stroke = |points, bone, layer| RigStroke {
        points,
        bone,
        layer,
        kind: StrokeKind::Link,
    };
    let head_centre = (j.neck + j.head) * 0.5;
    let radius = (j.head - j.neck).length() * 0.5;
    let circle: Vec<Vec2> = (0..=48)
        .map(|i| head_centre + Vec2::from_angle(TAU * i as f32 / 48.0) * radius)
        .collect();
    let mut strokes = vec![
        stroke(line(j.pelvis, j.neck, 0.0), 0, Layer::Center),
        stroke(circle, 1, Layer::Center),
    ];
    for (layer, base) in [(Layer::Near, 2), (Layer::Far, 4)] {
        strokes.push(stroke(line(j.shoulder, j.elbow, 3.0), base, layer));
        strokes.push(stroke(line(j.elbow, j.wrist, 0.0), base + 1, layer));
    }
    for (layer, base) in [(Layer::Near, 6), (Layer::Far, 9)] {
        strokes.push(stroke(line(j.pelvis, j.knee, 3.0), base, layer));
        strokes.push(stroke(line(j.knee, j.ankle, 2.0), base + 1, layer));
        strokes.push(stroke(line(j.ankle, j.toe, 0.0), base + 2, layer));
    }
    // A detail: a nose on the head.
    strokes.push(RigStroke {
        points: vec![
            head_centre + Vec2::new(radius, -1.0),
            head_centre + Vec2::new(radius + 4.0, 2.0),
        ],
        bone: 1,
        layer: Layer::Center,
        kind: StrokeKind::Detail,
    });
    Rig { bones, strokes }
}

/// A walking pose of the stick figure at phase `phase` (radians; one step
/// each half turn), moved `moved`: legs and arms swing opposite, near and
/// far half a cycle apart, knees and elbows bend.
pub fn walk_pose(rig: &Rig, phase: f32, moved: Rigid2) -> RigPose {
    let s = phase.sin();
    let c = phase.cos();
    let mut turns = vec![0.0; rig.bones.len()];
    // Positive turns are clockwise on screen; the figure faces +x.
    turns[0] = 0.05 * c; // torso rocks
    turns[1] = -0.05 * c;
    turns[2] = -0.6 * s; // near upper arm swings against the near leg
    turns[3] = -0.5 - 0.3 * c.max(0.0);
    turns[4] = 0.6 * s;
    turns[5] = -0.5 - 0.3 * (-c).max(0.0);
    turns[6] = 0.5 * s; // near upper leg
    turns[7] = 0.7 * (-c).max(0.0); // knee bends on the swing
    turns[8] = -0.1 * s;
    turns[9] = -0.5 * s;
    turns[10] = 0.7 * c.max(0.0);
    turns[11] = 0.1 * s;
    RigPose::from_turns(rig, moved, &turns).unwrap_or_else(|_| RigPose::rest(rig))
}

/// A two-bone arm drawn as its outline, `width` px thick, each bone
/// `length` px from the shoulder at `shoulder` along +x: the upper half's
/// outline bound to the upper bone, the lower half's to the lower one,
/// meeting at the elbow; ribs across it every 8 px show how the skin
/// moves. Bend it with [`RigPose::from_turns`] on bone 1.
pub fn outlined_arm(shoulder: Vec2, length: f32, width: f32) -> Rig {
    let elbow = shoulder + Vec2::X * length;
    let wrist = elbow + Vec2::X * length;
    let h = width * 0.5;
    let bones = vec![
        RigBone {
            name: "upper_arm".into(),
            parent: None,
            rest: Rigid2::bone_frame(shoulder, elbow),
        },
        RigBone {
            name: "lower_arm".into(),
            parent: Some(0),
            rest: Rigid2::bone_frame(elbow, wrist),
        },
    ];
    let edge = |from: Vec2, to: Vec2, y: f32| -> Vec<Vec2> {
        let n = ((to.x - from.x) / 2.0).ceil().max(1.0) as usize;
        (0..=n)
            .map(|i| Vec2::new(from.x + (to.x - from.x) * i as f32 / n as f32, from.y + y))
            .collect()
    };
    let mut strokes = Vec::new();
    for (bone, from, to) in [(0, shoulder, elbow), (1, elbow, wrist)] {
        for y in [-h, h] {
            strokes.push(RigStroke {
                points: edge(from, to, y),
                bone,
                layer: Layer::Near,
                kind: StrokeKind::Link,
            });
        }
        let ribs = (length / 8.0).round() as usize;
        for i in 0..=ribs {
            let x = from.x + length * i as f32 / ribs.max(1) as f32;
            if (bone == 0 && i == 0) || (bone == 1 && i == ribs) || (bone == 0 && i == ribs) {
                // The shoulder and wrist ends, and the elbow rib once.
                if bone == 0 && i == ribs {
                    continue;
                }
            }
            strokes.push(RigStroke {
                points: (0..=8)
                    .map(|k| Vec2::new(x, from.y - h + width * k as f32 / 8.0))
                    .collect(),
                bone,
                layer: Layer::Near,
                kind: StrokeKind::Detail,
            });
        }
    }
    Rig { bones, strokes }
}
