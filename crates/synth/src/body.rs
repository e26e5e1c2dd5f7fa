//! The body at one moment, and how it becomes a [`Pose`]: the pelvis, the
//! root's turn, the upper body from the pose library, and a goal for each
//! foot; the legs are solved by two-link IK so a planted foot stays put.

use super::ik;
use super::library::Upper;
use doodle_character::{Bone, Joint, Pose, Side, Skeleton, screen_angle, turn};
use doodle_curves::planar::wrap_angle as wrap;
use glam::Vec2;

/// The soft part of a free leg's reach ([`ik::solve_soft`]).
const SOFT_REACH: f32 = 0.08;

/// What one foot is doing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FootGoal {
    /// On the ground: the toe stays where it is; the heel is raised by
    /// `heel` radians (more if the leg cannot reach the ankle otherwise).
    Planted { toe: Vec2, heel: f32 },
    /// In the air: the ankle goes to `ankle`, the foot pitched by `pitch`
    /// radians toe-down.
    Free { ankle: Vec2, pitch: f32 },
    /// Folded by angles (a flip's tuck): hip and knee flexion in radians,
    /// from the leg hanging straight down in the root's frame (not the
    /// leaning torso's), so that no flexion is the standing leg.
    Tucked { hip: f32, knee: f32 },
}

/// The body at one moment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    pub pelvis: Vec2,
    /// The root's turn from rest, radians, counter-clockwise on screen,
    /// unwrapped (a flip adds a whole turn).
    pub turn: f32,
    pub upper: Upper,
    /// The leg that swings: the arms swing against it.
    pub swing: Side,
    pub feet: [FootGoal; 2],
}

/// What the synthesizer needs to know of a skeleton, measured once: its
/// lengths, heights and rest offsets (the anatomy the plans are scaled by).
#[derive(Clone, Debug)]
pub struct Anatomy {
    pub skeleton: Skeleton,
    pub h: f32,
    /// +1 facing right, −1 facing left.
    pub fwd: f32,
    pub ground: f32,
    pub thigh: f32,
    pub shin: f32,
    /// Toe minus ankle at rest.
    pub foot: Vec2,
    /// Hip minus pelvis at rest.
    pub hip: Vec2,
    /// Pelvis minus ankle at rest.
    pub pelvis_over_ankle: Vec2,
    /// Heights above the ground when standing: pelvis, ankle, knee.
    pub stand: f32,
    pub ankle_h: f32,
    pub knee_h: f32,
}

impl Anatomy {
    pub fn new(skeleton: &Skeleton, h: f32, fwd: f32, ground: f32) -> Anatomy {
        let placed = skeleton.forward(&skeleton.placement(ground, 0.0));
        let j = |joint: Joint| placed.joint(joint);
        Anatomy {
            skeleton: skeleton.clone(),
            h,
            fwd,
            ground,
            thigh: skeleton.length(Bone::NearUpperLeg).max(1e-3),
            shin: skeleton.length(Bone::NearLowerLeg).max(1e-3),
            foot: j(Joint::NearToe) - j(Joint::NearAnkle),
            hip: j(Joint::NearHip) - j(Joint::Pelvis),
            pelvis_over_ankle: j(Joint::Pelvis) - j(Joint::NearAnkle),
            stand: ground - j(Joint::Pelvis).y,
            ankle_h: ground - j(Joint::NearAnkle).y,
            knee_h: ground - j(Joint::NearKnee).y,
        }
    }

    /// The standing pelvis over an ankle at x.
    pub fn pelvis_over(&self, ankle_x: f32) -> Vec2 {
        Vec2::new(ankle_x, self.ground - self.ankle_h) + self.pelvis_over_ankle
    }

    /// The toe of a foot standing flat with its ankle at x.
    pub fn toe_for(&self, ankle_x: f32, heel: f32) -> Vec2 {
        let toe_y = self.ground - self.ankle_h + self.foot.y;
        let lifted = turn(self.foot, -self.fwd * heel);
        Vec2::new(ankle_x + lifted.x, toe_y)
    }

    /// The ankle of a planted foot, its heel raised by `heel`.
    pub fn ankle_for(&self, toe: Vec2, heel: f32) -> Vec2 {
        toe - turn(self.foot, -self.fwd * heel)
    }

    /// The pose of `body`.
    pub fn pose(&self, body: &Body) -> Pose {
        let fwd = self.fwd;
        let u = &body.upper;
        let mut pose = Pose::at(body.pelvis);
        let torso = body.turn - fwd * u.lean;
        pose.set_angle(Bone::Torso, torso);
        pose.set_angle(Bone::Head, -fwd * u.neck);
        for side in [Side::Near, Side::Far] {
            // The arm on the swinging leg's side swings back.
            let sign = if side == body.swing { -1.0 } else { 1.0 };
            pose.set_angle(
                Bone::of(doodle_sketch::Link::UpperArm, side),
                fwd * sign * u.swing,
            );
            pose.set_angle(Bone::of(doodle_sketch::Link::LowerArm, side), fwd * u.elbow);
        }
        let hip = body.pelvis + turn(self.hip, torso);
        for (i, side) in [Side::Near, Side::Far].into_iter().enumerate() {
            self.leg(&mut pose, side, hip, torso, body.turn, body.feet[i]);
        }
        pose
    }

    /// Sets one leg's three angles for its goal.
    fn leg(&self, pose: &mut Pose, side: Side, hip: Vec2, torso: f32, root: f32, goal: FootGoal) {
        use doodle_sketch::Link;
        let sk = &self.skeleton;
        let (b_thigh, b_shin, b_foot) = (
            Bone::of(Link::UpperLeg, side),
            Bone::of(Link::LowerLeg, side),
            Bone::of(Link::Foot, side),
        );
        let (r_thigh, r_shin, r_foot) = (
            sk.rest_angle(b_thigh),
            sk.rest_angle(b_shin),
            sk.rest_angle(b_foot),
        );
        let (thigh_d, shin_d, foot_d) = match goal {
            FootGoal::Tucked { hip: flex, knee } => {
                let thigh_d = root + self.fwd * flex;
                (
                    thigh_d,
                    thigh_d - self.fwd * knee,
                    thigh_d - self.fwd * knee,
                )
            }
            FootGoal::Free { ankle, pitch } => {
                let leg = ik::solve_soft(hip, ankle, self.thigh, self.shin, self.fwd, SOFT_REACH);
                let (tw, sw) = (
                    screen_angle(leg.knee - hip),
                    screen_angle(leg.ankle - leg.knee),
                );
                (tw - r_thigh, sw - r_shin, -self.fwd * pitch)
            }
            FootGoal::Planted { toe, heel } => {
                // Raise the heel until the leg reaches the ankle (the toe
                // never moves), up to 75°.
                let reach = (self.thigh + self.shin) * 0.999;
                let mut lift = heel;
                let mut ankle = self.ankle_for(toe, lift);
                while hip.distance(ankle) > reach && lift < 75f32.to_radians() {
                    lift += 1f32.to_radians();
                    ankle = self.ankle_for(toe, lift);
                }
                let leg = ik::solve(hip, ankle, self.thigh, self.shin, self.fwd);
                let (tw, sw) = (
                    screen_angle(leg.knee - hip),
                    screen_angle(leg.ankle - leg.knee),
                );
                (tw - r_thigh, sw - r_shin, -self.fwd * lift)
            }
        };
        // Relative to the parent and to rest; the foot's rest angle is its
        // drawn one, so `foot_d` is its turn from rest.
        let _ = r_foot;
        pose.set_angle(b_thigh, wrap(thigh_d - torso));
        pose.set_angle(b_shin, wrap(shin_d - thigh_d));
        pose.set_angle(b_foot, wrap(foot_d - shin_d));
    }
}
