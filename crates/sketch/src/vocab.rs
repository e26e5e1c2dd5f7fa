//! The product's vocabulary, as far as a sketch file names it: the seven
//! links of a drawn character (`docs/skeleton.md`) and the motion kinds and
//! directions an edit may set (`gestures.md`).
//!
//! They live in the sketch layer because the file stores them; every later
//! stage uses these same types.

use serde::{Deserialize, Serialize};
use std::fmt;

/// One of the seven links a character is drawn with, one stroke each.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Link {
    Head,
    Torso,
    UpperArm,
    LowerArm,
    UpperLeg,
    LowerLeg,
    Foot,
}

impl Link {
    /// All seven, in the order of [`Links`](super::Links)' array.
    pub const ALL: [Link; 7] = [
        Link::Head,
        Link::Torso,
        Link::UpperArm,
        Link::LowerArm,
        Link::UpperLeg,
        Link::LowerLeg,
        Link::Foot,
    ];

    /// The snake_case key used in files and JSON.
    pub const fn as_str(self) -> &'static str {
        match self {
            Link::Head => "head",
            Link::Torso => "torso",
            Link::UpperArm => "upper_arm",
            Link::LowerArm => "lower_arm",
            Link::UpperLeg => "upper_leg",
            Link::LowerLeg => "lower_leg",
            Link::Foot => "foot",
        }
    }

    pub fn from_name(name: &str) -> Option<Link> {
        Link::ALL.into_iter().find(|l| l.as_str() == name)
    }

    /// The seven keys, comma separated, for messages.
    pub fn names() -> String {
        Link::ALL.map(Link::as_str).join(", ")
    }
}

impl fmt::Display for Link {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The thirteen motion kinds of the gesture vocabulary (`gestures.md`); the
/// last, `fall`, is read only over terrain (`docs/terrain.md`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MotionKind {
    Walk,
    Tiptoe,
    Stomp,
    Shuffle,
    Hop,
    Jump,
    Leap,
    FrontFlip,
    BackFlip,
    JumpInPlace,
    StompInPlace,
    Pause,
    Fall,
}

impl MotionKind {
    pub const ALL: [MotionKind; 13] = [
        MotionKind::Walk,
        MotionKind::Tiptoe,
        MotionKind::Stomp,
        MotionKind::Shuffle,
        MotionKind::Hop,
        MotionKind::Jump,
        MotionKind::Leap,
        MotionKind::FrontFlip,
        MotionKind::BackFlip,
        MotionKind::JumpInPlace,
        MotionKind::StompInPlace,
        MotionKind::Pause,
        MotionKind::Fall,
    ];

    pub const fn as_str(self) -> &'static str {
        match self {
            MotionKind::Walk => "walk",
            MotionKind::Tiptoe => "tiptoe",
            MotionKind::Stomp => "stomp",
            MotionKind::Shuffle => "shuffle",
            MotionKind::Hop => "hop",
            MotionKind::Jump => "jump",
            MotionKind::Leap => "leap",
            MotionKind::FrontFlip => "front_flip",
            MotionKind::BackFlip => "back_flip",
            MotionKind::JumpInPlace => "jump_in_place",
            MotionKind::StompInPlace => "stomp_in_place",
            MotionKind::Pause => "pause",
            MotionKind::Fall => "fall",
        }
    }

    pub fn from_name(name: &str) -> Option<MotionKind> {
        MotionKind::ALL.into_iter().find(|k| k.as_str() == name)
    }

    /// Whether this kind may be drawn with `direction` (`gestures.md`,
    /// Direction): the nine travelling kinds go forward or backward, flips
    /// also in place, and the three in-place kinds only in place.
    pub const fn allows(self, direction: Direction) -> bool {
        use MotionKind::*;
        match self {
            JumpInPlace | StompInPlace | Pause => matches!(direction, Direction::InPlace),
            FrontFlip | BackFlip => true,
            Walk | Tiptoe | Stomp | Shuffle | Hop | Jump | Leap | Fall => {
                !matches!(direction, Direction::InPlace)
            }
        }
    }

    /// Whether the character leaves the ground (the take-off, flight and
    /// landing kinds). A fall leaves it too, but without a take-off: see
    /// [`MotionKind::leaves_the_ground`].
    pub const fn is_airborne(self) -> bool {
        use MotionKind::*;
        matches!(self, Hop | Jump | Leap | FrontFlip | BackFlip | JumpInPlace)
    }

    /// Whether the character is in the air for part of the motion: the
    /// airborne kinds and a fall off an edge.
    pub const fn leaves_the_ground(self) -> bool {
        self.is_airborne() || matches!(self, MotionKind::Fall)
    }
}

impl fmt::Display for MotionKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Which way a motion travels, against the way the character faces.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    Forward,
    Backward,
    InPlace,
}

impl Direction {
    pub const fn as_str(self) -> &'static str {
        match self {
            Direction::Forward => "forward",
            Direction::Backward => "backward",
            Direction::InPlace => "in_place",
        }
    }
}

impl fmt::Display for Direction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The way a character faces: the way its foot points (`docs/skeleton.md`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Facing {
    Left,
    Right,
}

impl Facing {
    /// +1 for right (+x), −1 for left.
    pub const fn sign(self) -> f32 {
        match self {
            Facing::Left => -1.0,
            Facing::Right => 1.0,
        }
    }

    pub const fn as_str(self) -> &'static str {
        match self {
            Facing::Left => "left",
            Facing::Right => "right",
        }
    }

    pub const fn flipped(self) -> Facing {
        match self {
            Facing::Left => Facing::Right,
            Facing::Right => Facing::Left,
        }
    }
}

impl fmt::Display for Facing {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}
