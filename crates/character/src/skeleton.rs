//! The skeleton later stages stand on: rest pose, lengths, masses, centre of
//! mass, placement, and planar forward kinematics.
//!
//! # Conventions
//!
//! Positions are canvas pixels, **y down**, as drawn. Angles are radians
//! and **positive counter-clockwise as seen on the screen**: a turn about
//! the axis out of the screen by the right-hand rule, as in a y-up world
//! (glTF, BVH). So a bone pointing right has angle 0 and one pointing up on
//! the screen (towards smaller y) has angle +π/2; [`turn`] and
//! [`screen_angle`] implement this. A flip of a right-facing character
//! forward is a clockwise turn, a negative angle.
//!
//! A [`Pose`] holds one angle per bone, the turn at the bone's start joint
//! relative to its parent and relative to the rest pose (all zero: the rest
//! pose), and the root's place: where the pelvis is. The torso's angle is
//! the root's rotation.

use super::names::{Bone, Joint};
use glam::Vec2;

/// Turns `v` by `angle` radians, counter-clockwise as seen on the screen
/// (y down): `turn(Vec2::X, FRAC_PI_2)` is `-Vec2::Y`, up on the screen.
pub fn turn(v: Vec2, angle: f32) -> Vec2 {
    Vec2::from_angle(-angle).rotate(v)
}

/// The screen angle of a direction: counter-clockwise as seen from +x, so
/// up on the screen is +π/2. Inverse of `turn(Vec2::X, a)`.
pub fn screen_angle(v: Vec2) -> f32 {
    (-v.y).atan2(v.x)
}

/// A bone's frame: its start joint and the screen angle it points at.
///
/// Local coordinates put the bone along +x from the origin; they keep the
/// canvas's handedness (local +y is 90° clockwise on screen from the bone).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoneFrame {
    pub origin: Vec2,
    pub angle: f32,
}

impl BoneFrame {
    pub fn to_world(&self, local: Vec2) -> Vec2 {
        self.origin + turn(local, self.angle)
    }

    pub fn to_local(&self, world: Vec2) -> Vec2 {
        turn(world - self.origin, -self.angle)
    }
}

/// One bone at rest.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoneRest {
    /// Rest frame: the start joint as drawn and the bone's screen angle.
    pub frame: BoneFrame,
    /// Start joint to end joint, px.
    pub length: f32,
    /// Mass, from the area of the link's box (px², density 1); a far limb
    /// weighs what its near twin does.
    pub mass: f32,
    /// The link's centre of mass (its box's centre), in the bone's frame.
    pub centre: Vec2,
}

/// Per-bone joint angles and the root's place; see the module docs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// World position of the pelvis (the torso's start joint).
    pub root: Vec2,
    /// Indexed by `Bone as usize`: the turn at each bone's start joint,
    /// relative to its parent and to rest. `angles[Torso]` turns the root.
    pub angles: [f32; Bone::COUNT],
}

impl Pose {
    /// The rest pose with the pelvis at `root`.
    pub const fn at(root: Vec2) -> Pose {
        Pose {
            root,
            angles: [0.0; Bone::COUNT],
        }
    }

    pub fn angle(&self, bone: Bone) -> f32 {
        self.angles[bone as usize]
    }

    pub fn set_angle(&mut self, bone: Bone, angle: f32) {
        self.angles[bone as usize] = angle;
    }
}

/// A posed skeleton: every joint and bone frame in world coordinates, and
/// the centre of mass.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Posed {
    pub joints: [Vec2; Joint::COUNT],
    pub frames: [BoneFrame; Bone::COUNT],
    pub com: Vec2,
}

impl Posed {
    pub fn joint(&self, joint: Joint) -> Vec2 {
        self.joints[joint as usize]
    }

    pub fn frame(&self, bone: Bone) -> BoneFrame {
        self.frames[bone as usize]
    }
}

/// What forward kinematics needs of one bone, worked out once from the
/// rest pose: [`Skeleton::forward`] runs every frame of playback, and
/// looking up the hierarchy (`Bone::parent`, `start`, `end` are matches)
/// and re-deriving rest offsets there cost more than its arithmetic.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Chain {
    /// The parent's index in [`Bone::ALL`]; `None` for the root.
    parent: Option<usize>,
    /// The start joint's rest offset from the parent's start joint.
    offset: Vec2,
    /// The start and end joints' indices.
    start: usize,
    end: usize,
    /// Whether some bone hangs from this one, so that its accumulated turn
    /// is needed as a rotation (the leaves' is not).
    has_children: bool,
}

/// The skeleton at rest, as drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct Skeleton {
    joints: [Vec2; Joint::COUNT],
    bones: [BoneRest; Bone::COUNT],
    /// The hierarchy and rest offsets, indexed like `bones`.
    chain: [Chain; Bone::COUNT],
    /// Every bone's mass summed in `Bone::ALL` order (the order, and so
    /// the rounding, that the centre of mass sums in).
    total_mass: f32,
    /// y of the lowest point of the foot stroke as drawn (the sole).
    sole: f32,
}

impl Skeleton {
    /// A skeleton from its rest joints, each link's mass and mass centre
    /// (world, as drawn; indexed by `Link as usize`), and the sole's y.
    pub(crate) fn new(joints: [Vec2; Joint::COUNT], masses: [(f32, Vec2); 7], sole: f32) -> Self {
        let bones = Bone::ALL.map(|b| {
            let (start, end) = (joints[b.start() as usize], joints[b.end() as usize]);
            let d = end - start;
            let length = d.length();
            let angle = if length > 1e-6 { screen_angle(d) } else { 0.0 };
            let frame = BoneFrame {
                origin: start,
                angle,
            };
            let (mass, centre) = masses[b.link() as usize];
            BoneRest {
                frame,
                length,
                mass,
                centre: frame.to_local(centre),
            }
        });
        let chain = Bone::ALL.map(|b| {
            let parent = b.parent().map(|p| p as usize);
            let origin = |i: usize| bones[i].frame.origin;
            Chain {
                parent,
                offset: parent.map_or(Vec2::ZERO, |p| origin(b as usize) - origin(p)),
                start: b.start() as usize,
                end: b.end() as usize,
                has_children: Bone::ALL.iter().any(|c| c.parent() == Some(b)),
            }
        });
        let total_mass = bones.iter().fold(0.0f32, |sum, b| sum + b.mass);
        Skeleton {
            joints,
            bones,
            chain,
            total_mass,
            sole,
        }
    }

    /// A joint at rest, canvas px as drawn.
    pub fn rest_joint(&self, joint: Joint) -> Vec2 {
        self.joints[joint as usize]
    }

    /// Every rest joint, indexed by `Joint as usize`.
    pub fn rest_joints(&self) -> &[Vec2; Joint::COUNT] {
        &self.joints
    }

    pub fn bone(&self, bone: Bone) -> &BoneRest {
        &self.bones[bone as usize]
    }

    pub fn length(&self, bone: Bone) -> f32 {
        self.bone(bone).length
    }

    /// The bone's screen angle at rest.
    pub fn rest_angle(&self, bone: Bone) -> f32 {
        self.bone(bone).frame.angle
    }

    pub fn mass(&self, bone: Bone) -> f32 {
        self.bone(bone).mass
    }

    pub fn total_mass(&self) -> f32 {
        self.bones.iter().map(|b| b.mass).sum()
    }

    /// y of the sole (the foot stroke's lowest point) as drawn.
    pub fn sole(&self) -> f32 {
        self.sole
    }

    /// The rest pose where it was drawn.
    pub fn rest_pose(&self) -> Pose {
        Pose::at(self.rest_joint(Joint::Pelvis))
    }

    /// The centre of mass at rest, as drawn.
    pub fn com(&self) -> Vec2 {
        self.forward(&self.rest_pose()).com
    }

    /// Forward kinematics: each bone's start joint is carried rigidly by its
    /// parent's frame (where it sat on the parent at rest), and the bone is
    /// turned by the sum of the angles from the root down to it.
    ///
    /// For bone b with parent p and accumulated turn Δ: start_b = start_p +
    /// turn(rest_start_b − rest_start_p, Δ_p), Δ_b = Δ_p + angle_b, and each
    /// point q of b at rest goes to start_b + turn(q − rest_start_b, Δ_b).
    ///
    /// Each turn's rotation is computed once and reused for everything it
    /// turns (a bone's end and centre, its children's start joints): the
    /// same arithmetic as [`turn`] each time, with 19 sine–cosine pairs
    /// (23 before, with the compiler's own reuse).
    pub fn forward(&self, pose: &Pose) -> Posed {
        // Filled in place (the result, not locals copied into it at the
        // end: two copies of its arrays a call). Joints no bone moves stay
        // at rest.
        let mut posed = Posed {
            joints: self.joints,
            frames: [BoneFrame {
                origin: pose.root,
                angle: 0.0,
            }; Bone::COUNT],
            com: Vec2::ZERO,
        };
        let Posed { joints, frames, .. } = &mut posed;
        // Each bone's accumulated turn Δ, and the rotation `turn` makes of
        // it where a child needs it (the leaves' is never read). Bone::ALL
        // lists parents first, so a parent's entries are set before its
        // children read them.
        let mut delta = [0.0f32; Bone::COUNT];
        let mut delta_turn = [Vec2::X; Bone::COUNT];
        let mut com = Vec2::ZERO;
        for (i, (rest, chain)) in self.bones.iter().zip(&self.chain).enumerate() {
            let (start, d) = match chain.parent {
                None => (pose.root, pose.angles[i]),
                Some(p) => (
                    frames[p].origin + delta_turn[p].rotate(chain.offset),
                    delta[p] + pose.angles[i],
                ),
            };
            delta[i] = d;
            if chain.has_children {
                delta_turn[i] = Vec2::from_angle(-d);
            }
            let frame = BoneFrame {
                origin: start,
                angle: rest.frame.angle + d,
            };
            let rotation = Vec2::from_angle(-frame.angle);
            frames[i] = frame;
            joints[chain.start] = start;
            joints[chain.end] = start + rotation.rotate(Vec2::new(rest.length, 0.0));
            com += (start + rotation.rotate(rest.centre)) * rest.mass;
        }
        posed.com = if self.total_mass > 0.0 {
            com / self.total_mass
        } else {
            posed.joint(Joint::Pelvis)
        };
        posed
    }

    /// The rest pose moved so that both ankles are at `x` and the sole (the
    /// foot's lowest point) is on the ground line `ground_y`: the
    /// character's place at clip time 0 (`docs/skeleton.md`, Placement).
    pub fn placement(&self, ground_y: f32, x: f32) -> Pose {
        let ankle = self.rest_joint(Joint::NearAnkle);
        let shift = Vec2::new(x - ankle.x, ground_y - self.sole);
        Pose::at(self.rest_joint(Joint::Pelvis) + shift)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::FRAC_PI_2;

    #[test]
    fn screen_angles_turn_counter_clockwise_on_screen() {
        assert!(turn(Vec2::X, FRAC_PI_2).distance(-Vec2::Y) < 1e-6);
        assert!((screen_angle(-Vec2::Y) - FRAC_PI_2).abs() < 1e-6);
        let f = BoneFrame {
            origin: Vec2::new(5.0, 7.0),
            angle: 0.7,
        };
        let p = Vec2::new(-3.0, 11.0);
        assert!(f.to_world(f.to_local(p)).distance(p) < 1e-4);
    }
}
