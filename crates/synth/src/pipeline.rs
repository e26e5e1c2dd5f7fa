//! The whole pipeline in one type, fed sample by sample: the character,
//! the [`Reader`] of the doodle, the file's edits and the [`Synth`].
//!
//! [`animate`] is a [`Pipeline`] fed every stroke of the file and then
//! finished, and the window's session feeds the same type each sample as
//! the pen moves. So the live reading *is* the file reading by
//! construction, not because two copies are kept in step.
//!
//! ```text
//! Sample ──push──► Reader ──final motions──► edits ──append──► Synth ──► Clip
//! ```

use super::{Settings, Span, Synth, synthesize_over};
use doodle_character::{Character, CharacterError};
use doodle_curves::Clip;
use doodle_segment::{self as segment, Motion, Reader, Reading};
use doodle_sketch::{Edit, Sample, Sketch, Stroke, Surface};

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
    /// The world the character moves over (`docs/terrain.md`): the ground
    /// line alone on a sketch without terrain.
    pub surface: Surface,
    pub clip: Clip,
}

/// Reads and synthesizes `sketch`: a [`Pipeline`] fed the whole doodle,
/// then finished. Fails only when its character cannot be read.
pub fn animate(sketch: &Sketch) -> Result<Animation, CharacterError> {
    let mut pipeline = Pipeline::new(sketch)?;
    pipeline.feed(&sketch.motion);
    Ok(pipeline.finish())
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
    /// As [`Animation::surface`].
    pub surface: Surface,
    /// The doodle's first sample's y, where the character starts.
    pub start_y: Option<f32>,
}

/// Reads `sketch` without synthesizing: a [`Pipeline`] that only reads,
/// fed the whole doodle. Fails only when its character cannot be read.
pub fn read(sketch: &Sketch) -> Result<Read, CharacterError> {
    let mut pipeline = Pipeline::new(sketch)?;
    pipeline.synthesizing = false;
    pipeline.feed(&sketch.motion);
    pipeline.lift();
    pipeline.update();
    let start_y = pipeline.start_y;
    let Animation {
        character,
        reading,
        orphans,
        settings,
        surface,
        ..
    } = pipeline.animation();
    Ok(Read {
        character,
        reading,
        orphans,
        settings,
        surface,
        start_y,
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

    /// The clip synthesized from the motions: what a synthesizing
    /// pipeline appends motion by motion, appended at once.
    pub fn synthesize(self) -> Animation {
        let clip = synthesize_over(
            &self.character,
            self.settings,
            &self.surface,
            self.start_y,
            &self.reading.motions,
        )
        .clip();
        Animation {
            character: self.character,
            reading: self.reading,
            orphans: self.orphans,
            settings: self.settings,
            surface: self.surface,
            clip,
        }
    }
}

/// A sketch's pipeline, fed its doodle one sample at a time; see the
/// module docs.
#[derive(Clone, Debug)]
pub struct Pipeline {
    character: Character,
    reader: Reader,
    edits: Vec<Edit>,
    /// Clip time 0 and the character's first place come from the doodle's
    /// first sample: `started` is false until there is one.
    settings: Settings,
    started: bool,
    /// The terrain, and the doodle's first sample's y (where the
    /// character starts standing: on the surface under it).
    surface: Surface,
    start_y: Option<f32>,
    /// The synthesizer of `motions`; None before the first final motion.
    synth: Option<Synth>,
    /// How many of the reader's final motions `motions` holds.
    taken: usize,
    /// The final motions, the file's edits applied.
    motions: Vec<Motion>,
    orphans: Vec<usize>,
    /// False for [`read`]: motions are read and edited, not synthesized.
    synthesizing: bool,
}

impl Pipeline {
    /// The pipeline of `sketch`'s character, ground, speed and edits, with
    /// nothing of its doodle read yet (see [`feed`](Pipeline::feed)).
    pub fn new(sketch: &Sketch) -> Result<Pipeline, CharacterError> {
        let character = Character::from_sketch(sketch)?;
        let reader = Reader::over(character.height, character.facing, sketch.surface());
        Ok(Pipeline {
            settings: Settings::for_sketch(sketch, &character),
            started: sketch.doodle_start().is_some(),
            surface: sketch.surface(),
            start_y: sketch.doodle_start().map(|s| s.y),
            character,
            reader,
            edits: sketch.edits.clone(),
            synth: None,
            taken: 0,
            motions: Vec::new(),
            orphans: Vec::new(),
            synthesizing: true,
        })
    }

    /// The next sample of the stroke being drawn; the first after a
    /// [`lift`](Pipeline::lift) starts a new stroke. Nothing is
    /// synthesized until [`update`](Pipeline::update).
    pub fn push(&mut self, sample: Sample) {
        if !self.started {
            self.settings.origin = sample.t;
            self.settings.start_x = sample.x;
            self.start_y = Some(sample.y);
            self.started = true;
        }
        self.reader.push(sample);
    }

    /// The pen lifts: everything in the stroke is final.
    pub fn lift(&mut self) {
        self.reader.lift();
    }

    /// Feeds whole strokes as a file holds them: in time order, each
    /// lifted at its end; one-sample strokes (taps) are not read.
    pub fn feed(&mut self, strokes: &[Stroke]) {
        let mut order: Vec<&Stroke> = strokes.iter().filter(|s| s.points.len() > 1).collect();
        order.sort_by(|a, b| {
            a.start()
                .unwrap_or(0.0)
                .total_cmp(&b.start().unwrap_or(0.0))
        });
        for stroke in order {
            for &s in &stroke.points {
                self.push(s);
            }
            self.lift();
        }
    }

    /// Hands the reader's newly final motions to the synthesizer; returns
    /// whether there were any. Without edits each is appended; an edit may
    /// move every later motion, so with edits all are synthesized again.
    pub fn update(&mut self) -> bool {
        let read = self.reader.motions();
        if read.len() == self.taken {
            return false;
        }
        if !self.synthesizing {
            let mut motions = read.to_vec();
            self.orphans = segment::apply_edits(&mut motions, &self.edits).orphans;
            self.motions = motions;
        } else if self.edits.is_empty() {
            let synth = self.synth.get_or_insert_with(|| {
                Synth::over(&self.character, self.settings, &self.surface, self.start_y)
            });
            synth.extend(&read[self.taken..]);
            self.motions.extend_from_slice(&read[self.taken..]);
        } else {
            let mut motions = read.to_vec();
            self.orphans = segment::apply_edits(&mut motions, &self.edits).orphans;
            self.synth = Some(synthesize_over(
                &self.character,
                self.settings,
                &self.surface,
                self.start_y,
                &motions,
            ));
            self.motions = motions;
        }
        self.taken = read.len();
        true
    }

    pub fn character(&self) -> &Character {
        &self.character
    }

    /// The synthesizer's settings (clip time of a sketch time).
    pub fn settings(&self) -> Settings {
        self.settings
    }

    /// The final motions synthesized so far, edits applied.
    pub fn motions(&self) -> &[Motion] {
        &self.motions
    }

    /// The final motions as read, before edits (their `t0` names an edit).
    pub fn read_motions(&self) -> &[Motion] {
        self.reader.motions()
    }

    /// The gesture under the pen, not final yet.
    pub fn tentative(&self) -> Option<Motion> {
        self.reader.tentative()
    }

    /// The motions' places in the clip.
    pub fn spans(&self) -> &[Span] {
        self.synth.as_ref().map_or(&[], Synth::spans)
    }

    /// The clip of the motions synthesized so far: before the first, the
    /// character standing where it starts.
    pub fn clip(&self) -> Clip {
        match &self.synth {
            Some(synth) => synth.clip(),
            None => Synth::over(&self.character, self.settings, &self.surface, self.start_y).clip(),
        }
    }

    /// What has been synthesized so far, as an [`Animation`] (the gesture
    /// under the pen left out).
    pub fn animation(&self) -> Animation {
        let mut reading = self.reader.reading();
        reading.tentative = None;
        reading.motions = self.motions.clone();
        Animation {
            character: self.character.clone(),
            reading,
            orphans: self.orphans.clone(),
            settings: self.settings,
            surface: self.surface.clone(),
            clip: self.clip(),
        }
    }

    /// Ends the stroke being drawn, synthesizes what it made final, and
    /// returns the whole animation.
    pub fn finish(mut self) -> Animation {
        self.lift();
        self.update();
        self.animation()
    }
}
