//! Test doodles and test characters drawn like a hand, each with its truth.
//!
//! Every stage's tests, the benchmarks and the sample sketches in
//! `sketches/` are made with this module, so that what a reader is asked to
//! read is always what a person might draw, and what it should read is
//! known exactly.
//!
//! - [`hand`]: a seeded pen that times and samples a path like a hand.
//! - [`character`]: seven-link characters, well formed or not.
//! - [`doodle`]: every gesture of the vocabulary, and sequences of them.
//! - [`cheat_sheet`]: the window's gesture pictures, drawn by that hand.
//! - [`quirks`]: what a tense hand and a cheap device add to a stroke.
//! - [`hands`]: the hands the segmenter is measured on (clean, hasty,
//!   mouse, tablet, trackpad), each a documented parameter set.

pub mod character;
pub mod cheat_sheet;
pub mod doodle;
pub mod hand;
pub mod hands;
pub mod picture;
pub mod pipeline_case;
pub mod quirks;
pub mod rng;
pub mod samples;
pub mod scene;
pub mod score;
pub mod spikes;
pub mod tally;

pub use character::{
    CharacterSpec, CharacterTruth, Details, DrawnCharacter, DrawnJoints, Malformation, Proportions,
    Stance,
};
pub use doodle::{Doodle, DoodleSpec, Gesture, GestureTruth, Variety};
pub use hand::{Hand, Pen, Rng, Slant};
