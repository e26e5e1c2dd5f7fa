//! The names of `docs/skeleton.md`: bones, joints and the near and far sides.
//!
//! One table of names is used everywhere a joint or bone is named (JSON,
//! CSV, glTF nodes, BVH joints, code); [`Bone::as_str`] and
//! [`Joint::as_str`] are that table.

use doodle_sketch::Link;
use std::fmt;

/// Which copy of a limb: the drawn one (near) or its copy behind (far).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Side {
    Near,
    Far,
}

impl Side {
    pub const fn as_str(self) -> &'static str {
        match self {
            Side::Near => "near",
            Side::Far => "far",
        }
    }

    /// The other side's copy.
    pub const fn other(self) -> Side {
        match self {
            Side::Near => Side::Far,
            Side::Far => Side::Near,
        }
    }
}

/// Declares a name enum in one list: the enum, `ALL` (in declaration
/// order, the order of arrays indexed by `as usize`), `COUNT`, `as_str`,
/// `from_name` and `Display`.
macro_rules! names {
    ($(#[$doc:meta])* $name:ident { $($variant:ident => $text:literal,)* }) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum $name {
            $($variant,)*
        }

        impl $name {
            /// Every one, in declaration order.
            pub const ALL: [$name; [$($text),*].len()] = [$($name::$variant),*];
            pub const COUNT: usize = $name::ALL.len();

            /// The snake_case name of `docs/skeleton.md`.
            pub const fn as_str(self) -> &'static str {
                match self {
                    $($name::$variant => $text,)*
                }
            }

            pub fn from_name(name: &str) -> Option<$name> {
                $name::ALL.into_iter().find(|v| v.as_str() == name)
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.as_str())
            }
        }
    };
}

names! {
    /// A joint (a point) of the skeleton. `Head` is the top of the head.
    Joint {
        Pelvis => "pelvis",
        Neck => "neck",
        Head => "head",
        NearShoulder => "near_shoulder",
        NearElbow => "near_elbow",
        NearWrist => "near_wrist",
        NearHip => "near_hip",
        NearKnee => "near_knee",
        NearAnkle => "near_ankle",
        NearToe => "near_toe",
        FarShoulder => "far_shoulder",
        FarElbow => "far_elbow",
        FarWrist => "far_wrist",
        FarHip => "far_hip",
        FarKnee => "far_knee",
        FarAnkle => "far_ankle",
        FarToe => "far_toe",
    }
}

impl Joint {
    /// The side of a limb joint; `None` for pelvis, neck and head.
    pub const fn side(self) -> Option<Side> {
        match self as usize {
            0..=2 => None,
            3..=9 => Some(Side::Near),
            _ => Some(Side::Far),
        }
    }
}

names! {
    /// A bone: a rigid segment from its start joint to its end joint, turning
    /// about its start joint. `Torso` is the root. [`Bone::ALL`] lists
    /// parents before children, so one pass over it is a forward-kinematics
    /// pass.
    Bone {
        Torso => "torso",
        Head => "head",
        NearUpperArm => "near_upper_arm",
        NearLowerArm => "near_lower_arm",
        NearUpperLeg => "near_upper_leg",
        NearLowerLeg => "near_lower_leg",
        NearFoot => "near_foot",
        FarUpperArm => "far_upper_arm",
        FarLowerArm => "far_lower_arm",
        FarUpperLeg => "far_upper_leg",
        FarLowerLeg => "far_lower_leg",
        FarFoot => "far_foot",
    }
}

impl Bone {
    /// The drawn link this bone stands for (both sides share one).
    pub const fn link(self) -> Link {
        use Bone::*;
        match self {
            Torso => Link::Torso,
            Head => Link::Head,
            NearUpperArm | FarUpperArm => Link::UpperArm,
            NearLowerArm | FarLowerArm => Link::LowerArm,
            NearUpperLeg | FarUpperLeg => Link::UpperLeg,
            NearLowerLeg | FarLowerLeg => Link::LowerLeg,
            NearFoot | FarFoot => Link::Foot,
        }
    }

    /// The side of a limb bone; `None` for torso and head.
    pub const fn side(self) -> Option<Side> {
        match self as usize {
            0..=1 => None,
            2..=6 => Some(Side::Near),
            _ => Some(Side::Far),
        }
    }

    /// The bone of `link` on `side` (torso and head have one side only).
    pub const fn of(link: Link, side: Side) -> Bone {
        use Bone::*;
        let near = match link {
            Link::Torso => return Torso,
            Link::Head => return Head,
            Link::UpperArm => NearUpperArm,
            Link::LowerArm => NearLowerArm,
            Link::UpperLeg => NearUpperLeg,
            Link::LowerLeg => NearLowerLeg,
            Link::Foot => NearFoot,
        };
        match side {
            Side::Near => near,
            Side::Far => Bone::ALL[near as usize + 5],
        }
    }

    /// The same limb on the other side; `None` for torso and head.
    pub const fn twin(self) -> Option<Bone> {
        match self.side() {
            None => None,
            Some(Side::Near) => Some(Bone::ALL[self as usize + 5]),
            Some(Side::Far) => Some(Bone::ALL[self as usize - 5]),
        }
    }

    /// The bone this one hangs from; `None` for the root.
    pub const fn parent(self) -> Option<Bone> {
        let side = match self.side() {
            Some(s) => s,
            None if matches!(self, Bone::Head) => return Some(Bone::Torso),
            None => return None,
        };
        match self.link() {
            Link::UpperArm | Link::UpperLeg => Some(Bone::Torso),
            Link::LowerArm => Some(Bone::of(Link::UpperArm, side)),
            Link::LowerLeg => Some(Bone::of(Link::UpperLeg, side)),
            Link::Foot => Some(Bone::of(Link::LowerLeg, side)),
            Link::Torso | Link::Head => None,
        }
    }

    /// The joint the bone turns about.
    pub const fn start(self) -> Joint {
        self.ends().0
    }

    /// The joint at the bone's far end.
    pub const fn end(self) -> Joint {
        self.ends().1
    }

    const fn ends(self) -> (Joint, Joint) {
        use Joint::*;
        match self {
            Bone::Torso => (Pelvis, Neck),
            Bone::Head => (Neck, Head),
            Bone::NearUpperArm => (NearShoulder, NearElbow),
            Bone::NearLowerArm => (NearElbow, NearWrist),
            Bone::NearUpperLeg => (NearHip, NearKnee),
            Bone::NearLowerLeg => (NearKnee, NearAnkle),
            Bone::NearFoot => (NearAnkle, NearToe),
            Bone::FarUpperArm => (FarShoulder, FarElbow),
            Bone::FarLowerArm => (FarElbow, FarWrist),
            Bone::FarUpperLeg => (FarHip, FarKnee),
            Bone::FarLowerLeg => (FarKnee, FarAnkle),
            Bone::FarFoot => (FarAnkle, FarToe),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parents_come_first_and_chains_meet_at_joints() {
        for (i, b) in Bone::ALL.into_iter().enumerate() {
            assert_eq!(b as usize, i);
            if let Some(p) = b.parent() {
                assert!((p as usize) < i, "{b} before its parent {p}");
            }
            if let Some(t) = b.twin() {
                assert_eq!(t.twin(), Some(b));
                assert_eq!(t.link(), b.link());
                assert_ne!(t.side(), b.side());
            }
            assert_eq!(Bone::of(b.link(), b.side().unwrap_or(Side::Near)), b);
            assert_eq!(Bone::from_name(b.as_str()), Some(b));
        }
        for (i, j) in Joint::ALL.into_iter().enumerate() {
            assert_eq!(j as usize, i);
            assert_eq!(Joint::from_name(j.as_str()), Some(j));
        }
        // A child starts where its parent ends, except on the torso, where
        // shoulders and hips are points along the bone.
        for b in Bone::ALL {
            match b.parent() {
                Some(p) if p != Bone::Torso => assert_eq!(p.end(), b.start()),
                _ => {}
            }
        }
    }
}
