//! The built-in character: a sketch file in the repository, drawn by the
//! test kit's hand (`cargo run --example make_builtin` draws it again),
//! embedded in the binary and read through the same inference as a drawn
//! character. It faces right, stands 160 px tall, its pelvis 80 px above
//! the ground.

use super::Character;
use doodle_sketch::{self as sketch, Sketch};
use std::sync::OnceLock;

/// The file's name in the repository, for messages.
pub const BUILTIN_FILE: &str = "assets/builtin-character.ron";

/// The file's text, embedded.
pub const BUILTIN_SKETCH: &str = include_str!("../../../assets/builtin-character.ron");

/// The built-in character's sketch: only the character drawn.
pub fn builtin_sketch() -> Sketch {
    // The file is part of the build and a test reads it; it cannot fail
    // for a user.
    sketch::parse(BUILTIN_SKETCH, BUILTIN_FILE).expect("the built-in character file loads")
}

impl Character {
    /// The built-in character, read once.
    pub fn builtin() -> Character {
        static BUILTIN: OnceLock<Character> = OnceLock::new();
        BUILTIN
            .get_or_init(|| {
                let sketch = builtin_sketch();
                let mut c = Character::infer(&sketch.character, sketch.links)
                    .expect("the built-in character reads");
                c.builtin = true;
                c
            })
            .clone()
    }
}
