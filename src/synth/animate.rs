//! A sketch's whole pipeline in one call: its character, the doodle read
//! with the file's edits applied, and the clip synthesized from the
//! motions. `doodle parse`, `export`, `render` and the window all start
//! here, so they always agree.

use super::{Settings, synthesize};
use crate::character::{Character, CharacterError};
use crate::curves::Clip;
use crate::segment::{self, Reading};
use crate::sketch::Sketch;

/// What a sketch animates as.
#[derive(Clone, Debug)]
pub struct Animation {
    pub character: Character,
    /// Motions (edits applied) and tokens.
    pub reading: Reading,
    /// Indices into the sketch's `edits` whose motion no longer exists:
    /// kept in the file, not applied; the caller reports them.
    pub orphans: Vec<usize>,
    pub settings: Settings,
    pub clip: Clip,
}

/// Reads and synthesizes `sketch`; fails only when its character cannot be
/// read.
pub fn animate(sketch: &Sketch) -> Result<Animation, CharacterError> {
    let character = Character::from_sketch(sketch)?;
    let mut reading = segment::read_sketch(sketch, character.height, character.facing);
    let report = segment::apply_edits(&mut reading.motions, &sketch.edits);
    let settings = Settings::for_sketch(sketch, &character);
    let clip = synthesize(&character, settings, &reading.motions).clip();
    Ok(Animation {
        character,
        reading,
        orphans: report.orphans,
        settings,
        clip,
    })
}
