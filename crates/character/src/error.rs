//! Why a drawing does not read as a character.

use doodle_sketch::Link;
use std::fmt;

/// A character the inference cannot read, or a `links` override that does
/// not fit the strokes. The sketch itself stays valid and loads.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum CharacterError {
    #[error(
        "the character has {found} stroke{} that could be links; it needs seven, one stroke each \
         ({})", if *found == 1 { "" } else { "s" }, Link::names()
    )]
    TooFewStrokes { found: usize },
    #[error("the {link} is doubtful: {doubt}")]
    Doubtful { link: Link, doubt: Doubt },
    #[error("the character has two heads (strokes {first} and {second})")]
    TwoHeads { first: usize, second: usize },
    #[error("links: the {link} is stroke {stroke}, but the character has {count} strokes")]
    LinkOutOfRange {
        link: Link,
        stroke: usize,
        count: usize,
    },
    #[error("links: stroke {stroke} is given for both the {first} and the {second}")]
    LinkRepeated {
        stroke: usize,
        first: Link,
        second: Link,
    },
    #[error("links: the {link} is stroke {stroke}, which has no points")]
    LinkEmpty { link: Link, stroke: usize },
}

/// What is doubtful about the stroke read as a link.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Doubt {
    /// A head is a round blob.
    NotRound,
    /// A torso or limb is elongated.
    NotElongated,
    /// A torso stands up, within about 45° of vertical.
    NotUpright,
    /// A foot lies roughly horizontal.
    NotHorizontal,
    /// A foot is the lowest link.
    NotLowest,
    /// Too small against the whole drawing.
    TooSmall,
    /// Too large against the whole drawing.
    TooLarge,
    /// The head sits on top of the torso.
    NotOnTop,
    /// It does not meet the link it joins.
    Detached { from: Link },
}

impl fmt::Display for Doubt {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Doubt::NotRound => f.write_str("its stroke is not round (a head is a round blob)"),
            Doubt::NotElongated => f.write_str("its stroke is round, not elongated"),
            Doubt::NotUpright => f.write_str("its stroke lies down (a torso stands up)"),
            Doubt::NotHorizontal => f.write_str("its stroke does not lie flat (a foot does)"),
            Doubt::NotLowest => f.write_str("its stroke is not at the bottom (a foot is lowest)"),
            Doubt::TooSmall => f.write_str("its stroke is too small for the drawing"),
            Doubt::TooLarge => f.write_str("its stroke is too large for the drawing"),
            Doubt::NotOnTop => f.write_str("its stroke is not on top of the torso"),
            Doubt::Detached { from } => write!(f, "its stroke does not meet the {from}"),
        }
    }
}
