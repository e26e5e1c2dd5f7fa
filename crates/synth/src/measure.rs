//! Joint angles measured from joint positions, the way `doodle check`, the
//! tests and issue 14's bar measure them (`assets/limits.ron` defines each
//! angle): what the CSV, glTF and BVH show, not what the synthesizer meant.
//! The synthesizer keeps its poses inside the limits by the same
//! definitions ([`super::body`]).

use doodle_character::{Joint, Side, Skeleton, screen_angle};
use glam::Vec2;

/// One pose's measured angles, radians, + flexion (toward the facing).
/// Per side, `[near, far]`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Angles {
    pub hip: [f32; 2],
    pub knee: [f32; 2],
    /// From the drawn rest angle; + plantarflexion.
    pub ankle: [f32; 2],
    pub shoulder: [f32; 2],
    pub elbow: [f32; 2],
    pub neck: f32,
}

/// Measures the angles of one character (its facing, and its drawn ankle).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gauge {
    /// +1 facing right, −1 facing left.
    pub fwd: f32,
    /// The drawn foot's angle against the shank, per side, at rest.
    ankle_rest: [f32; 2],
}

/// The joints of one side's limbs.
struct Limb {
    hip: Joint,
    knee: Joint,
    ankle: Joint,
    toe: Joint,
    shoulder: Joint,
    elbow: Joint,
    wrist: Joint,
}

const LIMBS: [Limb; 2] = [
    Limb {
        hip: Joint::NearHip,
        knee: Joint::NearKnee,
        ankle: Joint::NearAnkle,
        toe: Joint::NearToe,
        shoulder: Joint::NearShoulder,
        elbow: Joint::NearElbow,
        wrist: Joint::NearWrist,
    },
    Limb {
        hip: Joint::FarHip,
        knee: Joint::FarKnee,
        ankle: Joint::FarAnkle,
        toe: Joint::FarToe,
        shoulder: Joint::FarShoulder,
        elbow: Joint::FarElbow,
        wrist: Joint::FarWrist,
    },
];

/// `child` turned from `parent`, radians in (−π, π], + toward the facing
/// for a limb hanging down (counter-clockwise on screen facing right).
fn turned(fwd: f32, parent: Vec2, child: Vec2) -> f32 {
    fwd * super::wrap(screen_angle(child) - screen_angle(parent))
}

impl Gauge {
    pub fn new(skeleton: &Skeleton, fwd: f32) -> Gauge {
        let j = skeleton.rest_joints();
        let rest = |l: &Limb| {
            let at = |x: Joint| j[x as usize];
            turned(fwd, at(l.ankle) - at(l.knee), at(l.toe) - at(l.ankle))
        };
        Gauge {
            fwd,
            ankle_rest: [rest(&LIMBS[0]), rest(&LIMBS[1])],
        }
    }

    /// The angles of a pose given by its joints (in `Joint::ALL` order; a
    /// baked frame's extra centre of mass is ignored).
    pub fn angles(&self, joints: &[Vec2]) -> Angles {
        let at = |x: Joint| joints[x as usize];
        let f = self.fwd;
        let trunk_down = at(Joint::Pelvis) - at(Joint::Neck);
        let mut a = Angles {
            neck: -turned(f, -trunk_down, at(Joint::Head) - at(Joint::Neck)),
            ..Angles::default()
        };
        for (i, l) in LIMBS.iter().enumerate() {
            let thigh = at(l.knee) - at(l.hip);
            let shank = at(l.ankle) - at(l.knee);
            let foot = at(l.toe) - at(l.ankle);
            let upper = at(l.elbow) - at(l.shoulder);
            let fore = at(l.wrist) - at(l.elbow);
            a.hip[i] = turned(f, trunk_down, thigh);
            a.knee[i] = -turned(f, thigh, shank);
            a.ankle[i] = super::wrap(self.ankle_rest[i] - turned(f, shank, foot));
            a.shoulder[i] = turned(f, trunk_down, upper);
            a.elbow[i] = turned(f, upper, fore);
        }
        a
    }
}

/// The index of a side in `[near, far]` arrays.
pub const fn side_index(side: Side) -> usize {
    match side {
        Side::Near => 0,
        Side::Far => 1,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use doodle_character::Character;
    use proptest::prelude::*;

    fn standing() -> (Character, Vec<Vec2>) {
        let c = Character::builtin();
        let pose = c.skeleton.placement(600.0, 300.0);
        let j = c.skeleton.forward(&pose).joints.to_vec();
        (c, j)
    }

    #[test]
    fn a_standing_body_is_near_zero_everywhere() {
        let (c, j) = standing();
        let a = Gauge::new(&c.skeleton, c.facing.sign()).angles(&j);
        for v in [a.hip, a.knee, a.ankle] {
            for x in v {
                assert!(x.to_degrees().abs() < 20.0, "{a:?}");
            }
        }
        assert_eq!(a.ankle, [0.0, 0.0]);
    }

    proptest! {
        /// A thigh swung forward by θ about the hip (the rest of the leg
        /// with it) reads θ more hip flexion and the same knee, whatever
        /// the facing; a mirrored body reads the same.
        #[test]
        fn hip_flexion_is_forward_and_the_knee_is_relative(theta in -1.5f32..1.5) {
            let (c, j) = standing();
            for fwd in [1.0f32, -1.0] {
                let mirror = |v: &Vec<Vec2>| v.iter().map(|p| Vec2::new(fwd * p.x, p.y)).collect::<Vec<_>>();
                let g = Gauge::new(&c.skeleton, fwd);
                let base = mirror(&j);
                let hip = base[Joint::NearHip as usize];
                let mut moved = base.clone();
                // Forward is counter-clockwise on screen for fwd = +1 (y down).
                let rot = |p: Vec2| hip + doodle_character::turn(p - hip, fwd * theta);
                for x in [Joint::NearKnee, Joint::NearAnkle, Joint::NearToe] {
                    moved[x as usize] = rot(base[x as usize]);
                }
                let (a0, a1) = (g.angles(&base), g.angles(&moved));
                prop_assert!((super::super::wrap(a1.hip[0] - a0.hip[0]) - theta).abs() < 1e-3);
                prop_assert!((a1.knee[0] - a0.knee[0]).abs() < 1e-3);
                prop_assert!((a1.ankle[0] - a0.ankle[0]).abs() < 1e-3);
            }
        }
    }
}
