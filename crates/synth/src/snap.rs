//! Key-to-key snaps of a leg eased over a few keys where its foot is in
//! the air.
//!
//! Each key of a leg is solved on its own from that key's goal (a free
//! foot's reach, a planted foot's IK, a clamp at a joint's limit), so where
//! the goal changes regime between two keys (a foot taking off or touching
//! down, the first keys of a jump after a walk, a clamp that engages) the
//! solution can switch in one key: a snap, issue 14's key-to-key spike (a
//! key step over [`SNAP_STEP`] and more than [`SNAP_RATIO`] times both of
//! its neighbours). A body does not switch so: the leg turns from the one
//! solution to the other over a few keys. So, after a motion's keys are
//! solved, a snap of a leg's angles is spread over the keys on the side of
//! the snap where the foot is in the air, the leg cross-faded in joint space
//! from the pose before the snap to the poses after it (or from the poses
//! before it to the pose after). The side where the foot is on the ground is
//! never touched, so a planted foot keeps its contact (no skate), and a
//! cross-fade of two poses within the joint limits is within them (a
//! joint's reading is linear in its bone's angle, docs/motion.md).
//!
//! Only this motion's keys change, and never its last (the next motion
//! starts from it), so appending motions one by one still gives the same
//! clip as synthesizing them at once.

use super::body::Anatomy;
use doodle_character::{Bone, Joint, Pose, Side, screen_angle};
use doodle_curves::planar::wrap_angle as wrap;
use doodle_sketch::Link;
use glam::Vec2;

/// Issue 14's spike: a key step over this many degrees…
const SNAP_STEP: f32 = 30.0;
/// …and more than this many times each of the steps beside it.
const SNAP_RATIO: f32 = 2.5;

/// The most an eased snap turns a joint in one key, degrees a second: the
/// fastest a swinging knee bends and straightens (the plan's `KNEE_RATE`,
/// about a sprint's, Mann & Hagy 1980), so an eased snap is as fast as a
/// leg turns and no faster.
const EASED_RATE: f32 = 1350.0;

/// The fewest key steps a snap is spread over: two halves it.
const LEAST_STEPS: usize = 2;

/// How far above the floor a foot's toe and ankle must be, px, for the leg
/// to count as in the air: over the half pixel that counts as on the
/// ground (`tests/synth_bar.rs`'s skate) and the free foot's 0.6 px
/// clearance (`body.rs`), so no key that stands on the ground, or nearly,
/// is eased, and none is eased onto it.
const AIRBORNE: f32 = 1.0;

/// Halvings of an eased key's cross-fade tried when the full one would
/// bring its foot within [`AIRBORNE`] of the floor.
const GUARD_HALVINGS: usize = 3;

/// The most the pelvis rises to ease a stance leg's snap, in legs
/// ([`pitch_toward`]): 2–3 px for the built-in character, a rise onto the
/// toe too small to read as a bob. (Measured over the synthesizer bar's
/// corpus and, apart, the motion bar's held-out doodles: spikes 32 / 57
/// without the rise, 18 / 44 at 0.02–0.03, 19 / 45 at 0.05, 24 / 53 at
/// 0.1: a bigger rise, needed at once in one key, moves the other leg's
/// angles by as much.)
const RISE: f32 = 0.03;

/// Halvings of the search for the least rise: 2⁻⁸ of it, a small part
/// of a pixel.
const RISE_STEPS: usize = 8;

/// Passes over a motion's keys: easing one snap can leave a smaller one
/// beside it.
const PASSES: usize = 4;

/// A leg's three bones: thigh, shank, foot.
fn bones(side: Side) -> [Bone; 3] {
    [
        Bone::of(Link::UpperLeg, side),
        Bone::of(Link::LowerLeg, side),
        Bone::of(Link::Foot, side),
    ]
}

/// `a` turned toward `b` by the share `w` (the shorter way).
fn lerp(a: f32, b: f32, w: f32) -> f32 {
    a + w * wrap(b - a)
}

/// A leg's joints: hip, knee, ankle, toe (where its three bones start
/// and end).
fn joints(side: Side) -> [Joint; 4] {
    let [thigh, shank, foot] = bones(side);
    [thigh.start(), thigh.end(), shank.end(), foot.end()]
}

/// The leg's angles at one key.
fn leg(pose: &Pose, side: Side) -> [f32; 3] {
    bones(side).map(|b| pose.angle(b))
}

/// How far the foot of `side` is above the floor under it, px (the lower
/// of its toe and ankle).
fn clearance(rig: &Anatomy, pose: &Pose, side: Side) -> f32 {
    let [_, _, ankle, toe] = joints(side);
    let posed = rig.skeleton.forward(pose);
    [ankle, toe]
        .map(|j| {
            let p = posed.joint(j);
            rig.floor_under(p) - p.y
        })
        .into_iter()
        .fold(f32::INFINITY, f32::min)
}

/// Eases the snaps of both legs in `poses`, a motion's keys (1 / `rate`
/// apart) from index `first` on (those before are the clip's keys
/// already, kept as they are).
pub(crate) fn ease(rig: &Anatomy, rate: f32, poses: &mut [Pose], first: usize) {
    for side in [Side::Near, Side::Far] {
        for _ in 0..PASSES {
            if !ease_leg(rig, rate, poses, first, side) {
                break;
            }
        }
    }
}

/// One pass over one leg; returns whether a snap was eased.
fn ease_leg(rig: &Anatomy, rate: f32, poses: &mut [Pose], first: usize, side: Side) -> bool {
    let n = poses.len();
    let step = |poses: &[Pose], k: usize| -> [f32; 3] {
        let (a, b) = (leg(&poses[k - 1], side), leg(&poses[k], side));
        [0, 1, 2].map(|j| wrap(b[j] - a[j]).abs().to_degrees())
    };
    let most_per_key = EASED_RATE / rate.max(1.0);
    let mut eased = false;
    // Step k runs from key k - 1 to key k; it needs a step on each side.
    for k in 2..n.saturating_sub(1) {
        let (before, at, after) = (step(poses, k - 1), step(poses, k), step(poses, k + 1));
        let snap =
            (0..3).any(|j| at[j] > SNAP_STEP && at[j] > SNAP_RATIO * before[j].max(after[j]));
        if !snap {
            continue;
        }
        let size = at.into_iter().fold(0.0f32, f32::max);
        let steps = ((size / most_per_key).ceil() as usize).max(LEAST_STEPS);
        let air = |poses: &[Pose], i: usize| clearance(rig, &poses[i], side) >= AIRBORNE;
        // After the snap: keys k..k+steps-2 fade from key k-1's leg to
        // their own; the last key of the motion is never changed.
        let after_keys = (k..(k + steps - 1).min(n - 1))
            .take_while(|&i| i >= first && air(poses, i))
            .count();
        // Before it: keys k-1 down to k-steps+1 fade from their own leg to
        // key k's.
        let before_keys = (0..steps - 1)
            .map_while(|i| (k - 1).checked_sub(i))
            .take_while(|&i| i >= first && air(poses, i))
            .count();
        if after_keys.max(before_keys) == 0 {
            eased |= ease_planted(rig, poses, first, side, k, steps);
            continue;
        }
        if after_keys >= before_keys {
            let held = leg(&poses[k - 1], side);
            let m = after_keys + 1;
            for i in 0..after_keys {
                let w = (i + 1) as f32 / m as f32;
                fade(rig, &mut poses[k + i], side, held, 1.0 - w);
            }
        } else {
            let held = leg(&poses[k], side);
            let m = before_keys + 1;
            for i in 0..before_keys {
                let w = (m - 1 - i) as f32 / m as f32;
                fade(rig, &mut poses[k - 1 - i], side, held, w);
            }
        }
        eased = true;
    }
    eased
}

/// Turns the leg of `pose` toward `toward` by the share `w`, by less where
/// the whole turn would bring its foot within [`AIRBORNE`] of the floor
/// (it is above it before) or a joint further outside its range than it
/// reads (a cross-fade of two poses within their ranges is within them,
/// but over terrain a pose may stand outside, docs/terrain.md).
fn fade(rig: &Anatomy, pose: &mut Pose, side: Side, toward: [f32; 3], w: f32) {
    let own = leg(pose, side);
    let mut w = w;
    for _ in 0..=GUARD_HALVINGS {
        let mut tried = *pose;
        for (j, b) in bones(side).into_iter().enumerate() {
            tried.set_angle(b, wrap(lerp(own[j], toward[j], w)));
        }
        let (now, was) = (rig.leg_excess(&tried, side), rig.leg_excess(pose, side));
        if clearance(rig, &tried, side) >= AIRBORNE && no_further_out(now, was) {
            *pose = tried;
            return;
        }
        w *= 0.5;
    }
}

/// A leg's hip and toe and the foot's direction on screen (ankle to
/// toe), radians.
fn planted_at(rig: &Anatomy, pose: &Pose, side: Side) -> (Vec2, Vec2, f32) {
    let [hip, _, ankle, toe] = joints(side);
    let posed = rig.skeleton.forward(pose);
    let (a, t) = (posed.joint(ankle), posed.joint(toe));
    (posed.joint(hip), t, screen_angle(t - a))
}

/// A snap of a leg whose foot is on the ground on both sides of it (a
/// stance leg whose heel lift settles on another solution from one key to
/// the next, the first keys of a take-off's crouch, a shuffle's sliding
/// foot): the foot's pitch about its toe is eased instead, over the keys
/// on one side of the snap whose foot is on the ground, each key's leg
/// solved by IK to the ankle its own toe then gives, so no toe moves
/// (no skate, none through the floor). A key is eased by less where the
/// whole would take the leg out of reach or a joint further out of its
/// range;
/// the side that eases the snap further is kept.
fn ease_planted(
    rig: &Anatomy,
    poses: &mut [Pose],
    first: usize,
    side: Side,
    k: usize,
    steps: usize,
) -> bool {
    let n = poses.len();
    let grounded = |poses: &[Pose], i: usize| clearance(rig, &poses[i], side) < AIRBORNE;
    if !grounded(poses, k - 1) || !grounded(poses, k) {
        return false;
    }
    let after_keys = (k..(k + steps - 1).min(n - 1))
        .take_while(|&i| i >= first && grounded(poses, i))
        .count();
    let before_keys = (0..steps - 1)
        .map_while(|i| (k - 1).checked_sub(i))
        .take_while(|&i| i >= first && grounded(poses, i))
        .count();
    let snap_of = |poses: &[Pose]| {
        let (a, b) = (leg(&poses[k - 1], side), leg(&poses[k], side));
        (0..3)
            .map(|j| wrap(b[j] - a[j]).abs())
            .fold(0.0f32, f32::max)
    };
    let mut best: Option<(f32, Vec<Pose>)> = None;
    if after_keys > 0 {
        let mut tried = poses.to_vec();
        let held = planted_at(rig, &tried[k - 1], side).2;
        let m = after_keys + 1;
        for i in 0..after_keys {
            let w = (i + 1) as f32 / m as f32;
            pitch_toward(rig, &mut tried[k + i], side, held, 1.0 - w);
        }
        best = Some((snap_of(&tried), tried));
    }
    if before_keys > 0 {
        let mut tried = poses.to_vec();
        let held = planted_at(rig, &tried[k], side).2;
        let m = before_keys + 1;
        for i in 0..before_keys {
            let w = (m - 1 - i) as f32 / m as f32;
            pitch_toward(rig, &mut tried[k - 1 - i], side, held, w);
        }
        let size = snap_of(&tried);
        if best.as_ref().is_none_or(|b| size < b.0) {
            best = Some((size, tried));
        }
    }
    match best {
        Some((size, tried)) if size < snap_of(poses) - 1e-4 => {
            poses.copy_from_slice(&tried);
            true
        }
        _ => false,
    }
}

/// Turns the foot of `pose` about its toe toward the direction `toward`
/// by the share `w`, the leg solved to the ankle it then has (by less,
/// halving, where the leg would not reach, a joint would read further
/// outside its range than it does, or the ankle would come within
/// [`AIRBORNE`] of the floor). A planted ankle is the usual limit: its
/// heel lift is what keeps it within its dorsiflexion (`Anatomy::plant`),
/// so most stance snaps that remain are that lift settling. Where the
/// turn reads past a limit only because the hip is too low for the leg
/// to straighten (a leg near full reach bends its knee fastest as its
/// heel first rises, and the bent knee tilts the shank past the ankle's
/// dorsiflexion), the body rises onto that toe instead, as little as
/// suffices and at most [`RISE`] of the leg, the other leg solved again
/// to its own toe if it stands.
fn pitch_toward(rig: &Anatomy, pose: &mut Pose, side: Side, toward: f32, w: f32) {
    let (_, toe, own) = planted_at(rig, pose, side);
    let posed = rig.skeleton.forward(pose);
    let ankle0 = posed.joint(joints(side)[2]);
    let foot = toe.distance(ankle0);
    let reach = (rig.thigh + rig.shin) * 0.999;
    let was = [Side::Near, Side::Far].map(|s| rig.leg_excess(pose, s));
    let other = side.other();
    // The other foot, if it stands: kept where it is as the pelvis rises.
    let other_foot = (clearance(rig, pose, other) < AIRBORNE).then(|| {
        let (_, _, dir) = planted_at(rig, pose, other);
        (posed.joint(joints(other)[2]), dir)
    });
    let mut w = w;
    for _ in 0..=GUARD_HALVINGS {
        let dir = lerp(own, toward, w);
        let ankle = toe - foot * Vec2::new(dir.cos(), -dir.sin());
        let lowest = ankle0.y.max(rig.floor_under(ankle) - AIRBORNE);
        if ankle.y > lowest + 1e-3 {
            w *= 0.5;
            continue;
        }
        // The pose eased by `w` with the pelvis raised by `dy`, where
        // both legs reach and read no further outside their ranges.
        let eased = |dy: f32| -> Option<Pose> {
            let mut tried = *pose;
            tried.root.y -= dy;
            solve_to(rig, &mut tried, side, ankle, dir, reach)?;
            if dy > 0.0
                && let Some((o_ankle, o_dir)) = other_foot
            {
                solve_to(rig, &mut tried, other, o_ankle, o_dir, reach)?;
            }
            [Side::Near, Side::Far]
                .into_iter()
                .enumerate()
                .all(|(i, s)| no_further_out(rig.leg_excess(&tried, s), was[i]))
                .then_some(tried)
        };
        if let Some(p) = eased(0.0) {
            *pose = p;
            return;
        }
        // The least rise that passes, by bisection, where the most does.
        let most = RISE * reach;
        if eased(most).is_some() {
            let rise = super::search::least(0.0, most, RISE_STEPS, |dy| eased(dy).is_some());
            if let Some(p) = eased(rise) {
                *pose = p;
                return;
            }
        }
        w *= 0.5;
    }
}

/// Sets the leg of `side` in `pose` so its ankle is at `ankle` and its
/// foot points along `dir` on screen, solved by IK from its hip; `None`
/// where the ankle is further than `reach` from the hip.
fn solve_to(
    rig: &Anatomy,
    pose: &mut Pose,
    side: Side,
    ankle: Vec2,
    dir: f32,
    reach: f32,
) -> Option<()> {
    let [hip_j, knee_j, ankle_j, toe_j] = joints(side);
    let posed = rig.skeleton.forward(pose);
    let (hip, knee0, ankle0, toe0) = (
        posed.joint(hip_j),
        posed.joint(knee_j),
        posed.joint(ankle_j),
        posed.joint(toe_j),
    );
    if hip.distance(ankle) > reach {
        return None;
    }
    let leg = super::ik::solve(hip, ankle, rig.thigh, rig.shin, rig.fwd);
    let turned = |now: Vec2, was: Vec2| wrap(screen_angle(now) - screen_angle(was));
    let dt = turned(leg.knee - hip, knee0 - hip);
    let ds = turned(leg.ankle - leg.knee, ankle0 - knee0);
    let df = wrap(dir - screen_angle(toe0 - ankle0));
    let [b_thigh, b_shin, b_foot] = bones(side);
    pose.set_angle(b_thigh, wrap(pose.angle(b_thigh) + dt));
    pose.set_angle(b_shin, wrap(pose.angle(b_shin) + ds - dt));
    pose.set_angle(b_foot, wrap(pose.angle(b_foot) + df - ds));
    Some(())
}

/// Whether a leg whose joints read `now` outside their kept ranges reads
/// no further outside than `was`, or within the limits themselves (the
/// kept range is the limit less [`MARGIN`](super::limits::MARGIN)).
fn no_further_out(now: [f32; 3], was: [f32; 3]) -> bool {
    (0..3).all(|j| now[j] <= was[j].max(super::limits::MARGIN) + 1e-6)
}
