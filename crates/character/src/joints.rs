//! Where the joints are, from the oriented links of a reading.
//!
//! A joint sits between the facing ends of the two links it connects (Thorne
//! et al.: "joints come from where boxes meet"): the midpoint of the child's
//! near end and the nearest point of the parent. The shoulder and the ankle
//! meet their parent along its length, not at an end; the neck meets the
//! head's outline. Ends are those of each box's centre line.

use super::names::Joint;
use super::part::{Scene, nearest_on_segment};
use super::terms::{Frame, head_base};
use doodle_sketch::Link;
use glam::Vec2;

/// The rest joints and what the skeleton needs beside them.
pub(crate) struct Placed {
    pub joints: [Vec2; Joint::COUNT],
    /// The lowest y of the foot stroke: the sole.
    pub sole: f32,
    /// Per link (`Link as usize`): mass and mass centre.
    pub masses: [(f32, Vec2); 7],
}

pub(crate) fn place(scene: &Scene, f: &Frame) -> Placed {
    let part = |l: Link| &scene.parts[f.links.get(l)];
    let mid = |a: Vec2, b: Vec2| (a + b) * 0.5;

    let head = f.links.get(Link::Head);
    let neck = mid(f.torso.dist, head_base(scene, head, f.torso.dist));
    let c = part(Link::Head).obb().centre;
    let up = (c - neck).normalize_or(-Vec2::Y);
    let head_top = c + up * part(Link::Head).reach(c, up);

    let pelvis = mid(f.torso.prox, f.upper_leg.prox);
    let knee = mid(f.upper_leg.dist, f.lower_leg.prox);
    let foot = part(Link::Foot);
    let [a, b] = foot.obb().ends();
    let ankle = mid(
        f.lower_leg.dist,
        nearest_on_segment(f.lower_leg.dist, a, b).0,
    );
    let toe_end = if a.distance_squared(ankle) > b.distance_squared(ankle) {
        a
    } else {
        b
    };
    let sole = if foot.max_y.is_finite() {
        foot.max_y
    } else {
        toe_end.y
    };
    let toe = down_to(toe_end, foot.obb().minor(), sole);

    let (q, _) = nearest_on_segment(f.upper_arm.prox, f.torso.prox, f.torso.dist);
    let shoulder = mid(f.upper_arm.prox, q);
    let elbow = mid(f.upper_arm.dist, f.lower_arm.prox);
    let wrist = f.lower_arm.dist;

    let mut joints = [Vec2::ZERO; Joint::COUNT];
    let mut set = |near: Joint, far: Option<Joint>, p: Vec2| {
        joints[near as usize] = p;
        if let Some(far) = far {
            joints[far as usize] = p;
        }
    };
    use Joint::*;
    set(Pelvis, None, pelvis);
    set(Neck, None, neck);
    set(Head, None, head_top);
    set(NearHip, Some(FarHip), pelvis);
    set(NearKnee, Some(FarKnee), knee);
    set(NearAnkle, Some(FarAnkle), ankle);
    set(NearToe, Some(FarToe), toe);
    set(NearShoulder, Some(FarShoulder), shoulder);
    set(NearElbow, Some(FarElbow), elbow);
    set(NearWrist, Some(FarWrist), wrist);

    let masses = Link::ALL.map(|l| {
        let b = part(l).obb();
        // A limb drawn as a single line still has flesh: the width counts
        // as at least 15% of the length.
        let (len, wid) = (b.length(), b.width());
        (len * wid.max(0.15 * len), b.centre)
    });
    Placed {
        joints,
        sole,
        masses,
    }
}

/// The toe: the foot's toe end moved across the foot, along its minor
/// axis, down to the sole line, so that a foot standing on the ground has
/// its toe on it (`docs/skeleton.md`, Contact).
fn down_to(end: Vec2, minor: Vec2, sole: f32) -> Vec2 {
    let down = if minor.y < 0.0 { -minor } else { minor };
    if down.y > 0.2 {
        end + down * ((sole - end.y) / down.y)
    } else {
        Vec2::new(end.x, sole)
    }
}
