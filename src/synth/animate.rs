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

/// A sketch read but not yet synthesized: what `doodle parse` shows, and
/// what an output checks the clip's length on before the work.
#[derive(Clone, Debug)]
pub struct Read {
    pub character: Character,
    /// Motions (edits applied) and tokens.
    pub reading: Reading,
    /// As [`Animation::orphans`].
    pub orphans: Vec<usize>,
    pub settings: Settings,
}

/// Reads `sketch`: its character and its doodle, edits applied; fails only
/// when its character cannot be read.
pub fn read(sketch: &Sketch) -> Result<Read, CharacterError> {
    let character = Character::from_sketch(sketch)?;
    let mut reading = segment::read_sketch(sketch, character.height, character.facing);
    let report = segment::apply_edits(&mut reading.motions, &sketch.edits);
    let settings = Settings::for_sketch(sketch, &character);
    Ok(Read {
        character,
        reading,
        orphans: report.orphans,
        settings,
    })
}

impl Read {
    /// Where the clip will end, in clip time: the last motion's end. The
    /// synthesizer's work grows with it, so an output checks it first.
    pub fn clip_seconds(&self) -> f64 {
        self.reading
            .motions
            .iter()
            .map(|m| self.settings.clip_time(m.t1) as f64)
            .fold(0.0, f64::max)
    }

    /// The clip synthesized from the motions.
    pub fn synthesize(self) -> Animation {
        let clip = synthesize(&self.character, self.settings, &self.reading.motions).clip();
        Animation {
            character: self.character,
            reading: self.reading,
            orphans: self.orphans,
            settings: self.settings,
            clip,
        }
    }
}

/// Reads and synthesizes `sketch`; fails only when its character cannot be
/// read.
pub fn animate(sketch: &Sketch) -> Result<Animation, CharacterError> {
    Ok(read(sketch)?.synthesize())
}
