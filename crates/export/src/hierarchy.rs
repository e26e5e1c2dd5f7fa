//! The joint hierarchy glTF and BVH share (`docs/commands.md`, glTF and
//! BVH): one node per joint of `docs/skeleton.md`, in [`Joint::ALL`] order
//! (parents first), in the exports' space.
//!
//! # Space
//!
//! 1 canvas px = 1 cm. With x₀ the x of the doodle's first sample and the
//! ground line at y = g (canvas y down), a canvas point (x, y) is
//! (x − x₀, g − y) cm: y up, the ground at 0. Near limbs sit 1 cm toward
//! the viewer (+z), far limbs 1 cm away; the character is seen from +z, so
//! a counter-clockwise turn on screen is a positive turn about +z.
//!
//! # Nodes and angles
//!
//! The node of a joint J where bone b starts turns by b's pose angle, which
//! the character stage already keeps relative to the parent bone and to
//! rest (`character::Pose`). The rest (bind) pose therefore has every
//! rotation the identity and each node's offset is simply its rest joint
//! minus its parent's: the convention BVH requires, and the simplest
//! correct glTF skin (inverse bind matrices are pure translations). Joints
//! where no bone starts (`head`, the wrists and toes) are leaves that never
//! turn. The rest pose is the drawn character moved to its place at clip
//! time 0 (`docs/skeleton.md`, Placement).

use doodle_character::{Bone, Joint, Pose, Side, Skeleton};
use glam::{Vec2, Vec3};

/// Centimetres per canvas pixel.
pub const CM_PER_PX: f32 = 1.0;

/// How far near and far limbs stand out of the picture plane, cm.
pub const SIDE_DEPTH: f32 = 1.0;

/// The exports' space (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Space {
    /// x of the doodle's first sample, canvas px.
    pub x0: f32,
    /// The ground line's y, canvas px.
    pub ground: f32,
}

impl Space {
    /// A canvas point in cm, y up, at depth `z` cm.
    pub fn point(&self, p: Vec2, z: f32) -> Vec3 {
        Vec3::new(
            (p.x - self.x0) * CM_PER_PX,
            (self.ground - p.y) * CM_PER_PX,
            z,
        )
    }

    /// A canvas displacement (or a velocity) in cm.
    pub fn vector(&self, v: Vec2) -> Vec3 {
        Vec3::new(v.x * CM_PER_PX, -v.y * CM_PER_PX, 0.0)
    }

    /// The canvas point of an export point (the inverse of [`Space::point`]).
    pub fn canvas(&self, p: Vec3) -> Vec2 {
        Vec2::new(p.x / CM_PER_PX + self.x0, self.ground - p.y / CM_PER_PX)
    }
}

/// The depth of a joint or bone on `side`.
pub fn depth(side: Option<Side>) -> f32 {
    match side {
        Some(Side::Near) => SIDE_DEPTH,
        Some(Side::Far) => -SIDE_DEPTH,
        None => 0.0,
    }
}

/// One joint's node.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Node {
    pub joint: Joint,
    /// The parent's index in [`Hierarchy::nodes`]; `None` for the pelvis.
    pub parent: Option<usize>,
    /// The bone that turns at this joint; `None` for a leaf.
    pub bone: Option<Bone>,
    /// Rest position minus the parent's rest position, cm (the pelvis: its
    /// rest position).
    pub offset: Vec3,
    /// Rest position, cm.
    pub rest: Vec3,
}

/// Every joint's node, indexed by `Joint as usize`.
#[derive(Clone, Debug, PartialEq)]
pub struct Hierarchy {
    pub space: Space,
    pub nodes: Vec<Node>,
    /// Canvas px added to the drawn rest pose to stand it at its place.
    pub shift: Vec2,
}

impl Hierarchy {
    /// The hierarchy of `skeleton`, standing at its place for a doodle
    /// starting at `space.x0`.
    pub fn new(skeleton: &Skeleton, space: Space) -> Hierarchy {
        let placed = skeleton.placement(space.ground, space.x0);
        let shift = placed.root - skeleton.rest_joint(Joint::Pelvis);
        let rest = |j: Joint| space.point(skeleton.rest_joint(j) + shift, depth(j.side()));
        let nodes = Joint::ALL
            .into_iter()
            .map(|joint| {
                let bone = Bone::ALL.into_iter().find(|b| b.start() == joint);
                let parent_joint = match bone {
                    Some(b) => b.parent().map(Bone::start),
                    None => Bone::ALL
                        .into_iter()
                        .find(|b| b.end() == joint)
                        .map(Bone::start),
                };
                let here = rest(joint);
                Node {
                    joint,
                    parent: parent_joint.map(|p| p as usize),
                    bone,
                    offset: here - parent_joint.map_or(Vec3::ZERO, rest),
                    rest: here,
                }
            })
            .collect();
        Hierarchy {
            space,
            nodes,
            shift,
        }
    }

    /// The children of node `i`, in index order.
    pub fn children(&self, i: usize) -> impl Iterator<Item = usize> + '_ {
        (0..self.nodes.len()).filter(move |&c| self.nodes[c].parent == Some(i))
    }

    /// Node `i`'s turn about +z in `pose`, radians (0 for a leaf).
    pub fn angle(&self, i: usize, pose: &Pose) -> f32 {
        self.nodes[i].bone.map_or(0.0, |b| pose.angle(b))
    }

    /// The pelvis's position in `pose`, cm.
    pub fn root(&self, pose: &Pose) -> Vec3 {
        self.space.point(pose.root, 0.0)
    }

    /// Every joint's position in `pose` by composing the nodes' transforms
    /// (the exports' own forward kinematics, which a reader repeats).
    pub fn positions(&self, pose: &Pose) -> Vec<Vec3> {
        let mut turn = vec![0.0f32; self.nodes.len()];
        let mut at = vec![Vec3::ZERO; self.nodes.len()];
        for (i, node) in self.nodes.iter().enumerate() {
            let (base, base_turn) = match node.parent {
                None => (self.root(pose), 0.0),
                Some(p) => {
                    let r = glam::Quat::from_rotation_z(turn[p]);
                    (at[p] + r * node.offset, turn[p])
                }
            };
            at[i] = base;
            turn[i] = base_turn + self.angle(i, pose);
        }
        at
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use doodle_character::Character;

    #[test]
    fn the_nodes_compose_to_the_skeletons_own_joints() {
        let c = Character::builtin();
        let space = Space {
            x0: 200.0,
            ground: 600.0,
        };
        let h = Hierarchy::new(&c.skeleton, space);
        let mut pose = c.skeleton.placement(600.0, 260.0);
        for (i, b) in Bone::ALL.into_iter().enumerate() {
            pose.set_angle(
                b,
                0.3 * (i as f32 + 1.0).sin() + if i == 0 { 5.0 } else { 0.0 },
            );
        }
        let posed = c.skeleton.forward(&pose);
        for (j, p) in Joint::ALL.into_iter().zip(h.positions(&pose)) {
            let back = space.canvas(p);
            assert!(
                back.distance(posed.joint(j)) < 1e-3,
                "{j:?}: {back} vs {}",
                posed.joint(j)
            );
            let side = depth(j.side());
            assert!((p.z - side).abs() < 1e-6, "{j:?} depth {}", p.z);
        }
    }

    #[test]
    fn at_rest_the_ankles_stand_at_x0_on_the_ground() {
        let c = Character::builtin();
        let space = Space {
            x0: 321.0,
            ground: 600.0,
        };
        let h = Hierarchy::new(&c.skeleton, space);
        let ankle = h.nodes[Joint::NearAnkle as usize].rest;
        assert!(ankle.x.abs() < 1e-3, "{ankle}");
        assert_eq!(h.nodes[Joint::Pelvis as usize].parent, None);
        assert_eq!(
            h.nodes[Joint::NearToe as usize].parent,
            Some(Joint::NearAnkle as usize)
        );
        assert_eq!(h.nodes[Joint::Head as usize].bone, None);
        assert_eq!(h.nodes[Joint::Neck as usize].bone, Some(Bone::Head));
    }
}
