//! The sketch being drawn and everything read from it, kept up to date
//! sample by sample: the window's state without the window.
//!
//! A [`Session`] owns the document (the [`Sketch`]), the undo history and
//! the stroke under the pen. Everything read from the sketch is one
//! [`Pipeline`], fed each motion sample as it arrives, so the character
//! starts performing a gesture as soon as it is read. [`synth::animate`]
//! is the same pipeline fed the whole file, so the live reading is the
//! file's reading by construction; every change that is not a new sample
//! (undo, an edit, a new character stroke) starts a new pipeline.

use crate::character::{Character, CharacterError};
use crate::curves::Clip;
use crate::segment::Motion;
use crate::sketch::{Edit, Link, Links, Sample, Sketch, Stroke};
use crate::synth::{self, Animation, Pipeline, Settings};
use std::path::PathBuf;

/// What a stroke draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// The character's links and details.
    Character,
    /// The motion doodle.
    Motion,
    /// The world: terrain strokes, surfaces seen from the side
    /// (`docs/terrain.md`).
    World,
}

/// The sketch's pipeline, or why its character cannot be read.
type Live = Result<Pipeline, CharacterError>;

/// A new pipeline fed all of `sketch`'s doodle, left open for the next
/// stroke.
fn read(sketch: &Sketch) -> Live {
    let mut pipeline = Pipeline::new(sketch)?;
    pipeline.feed(&sketch.motion);
    pipeline.update();
    Ok(pipeline)
}

/// The stroke under the pen.
struct Pen {
    mode: Mode,
    stroke: Stroke,
}

/// The sketch being drawn; see the module docs.
pub struct Session {
    sketch: Sketch,
    path: Option<PathBuf>,
    /// Unsaved changes.
    dirty: bool,
    pub mode: Mode,
    pen: Option<Pen>,
    undo: Vec<Sketch>,
    redo: Vec<Sketch>,
    live: Live,
    /// The pipeline's clip, taken when it changes.
    clip: Clip,
    /// Bumped whenever the clip, the character or the finished strokes
    /// change, so the window knows to rebuild what it drew from them.
    generation: u64,
}

impl Session {
    /// A session on `sketch`, saved to `path` when there is one. It opens in
    /// Motion mode: the first stroke animates the character at once.
    pub fn new(sketch: Sketch, path: Option<PathBuf>) -> Session {
        let live = read(&sketch);
        Session {
            clip: live
                .as_ref()
                .map_or_else(|_| Clip::new(0.0), Pipeline::clip),
            sketch,
            path,
            dirty: false,
            mode: Mode::Motion,
            pen: None,
            undo: Vec::new(),
            redo: Vec::new(),
            live,
            generation: 0,
        }
    }

    pub fn sketch(&self) -> &Sketch {
        &self.sketch
    }

    pub fn path(&self) -> Option<&PathBuf> {
        self.path.as_ref()
    }

    pub fn set_path(&mut self, path: PathBuf) {
        self.path = Some(path);
    }

    pub fn is_dirty(&self) -> bool {
        self.dirty
    }

    /// After a save: nothing is unsaved.
    pub fn mark_saved(&mut self) {
        self.dirty = false;
    }

    /// Marks restored or otherwise unsaved content.
    pub fn mark_dirty(&mut self) {
        self.dirty = true;
    }

    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// The character, or why the drawn one cannot be read.
    pub fn character(&self) -> Result<&Character, &CharacterError> {
        self.live.as_ref().map(Pipeline::character)
    }

    /// The final motions read so far (edits applied).
    pub fn motions(&self) -> &[Motion] {
        self.live.as_ref().map_or(&[], Pipeline::motions)
    }

    /// The gesture under the pen, not final yet.
    pub fn tentative(&self) -> Option<Motion> {
        self.live.as_ref().ok().and_then(Pipeline::tentative)
    }

    /// The clip so far.
    pub fn clip(&self) -> &Clip {
        &self.clip
    }

    /// The synthesizer's settings (clip time of a sketch time).
    pub fn settings(&self) -> Option<Settings> {
        self.live.as_ref().ok().map(Pipeline::settings)
    }

    /// The motions' places in the clip.
    pub fn spans(&self) -> &[synth::Span] {
        self.live.as_ref().map_or(&[], Pipeline::spans)
    }

    /// The live state as an [`Animation`], for export and for comparing
    /// with [`synth::animate`] of the saved file.
    pub fn animation(&self) -> Option<Animation> {
        self.live.as_ref().ok().map(Pipeline::animation)
    }

    /// The stroke under the pen, if any.
    pub fn pen_stroke(&self) -> Option<(Mode, &Stroke)> {
        self.pen.as_ref().map(|p| (p.mode, &p.stroke))
    }

    pub fn is_drawing(&self) -> bool {
        self.pen.is_some()
    }

    /// The sketch time a new sample may carry at the earliest: strokes are
    /// ordered by time, and within a stroke time never goes back.
    pub fn earliest_time(&self) -> f64 {
        let pen = self
            .pen
            .as_ref()
            .and_then(|p| p.stroke.end())
            .unwrap_or(f64::NEG_INFINITY);
        self.sketch
            .last_time()
            .unwrap_or(f64::NEG_INFINITY)
            .max(pen)
    }

    /// The pen touches down at canvas point (x, y) at sketch time t.
    pub fn pen_down(&mut self, x: f32, y: f32, t: f64) {
        self.pen = Some(Pen {
            mode: self.mode,
            stroke: Stroke::default(),
        });
        self.pen_move(x, y, t);
    }

    /// The pen moves while down. A sample earlier than the last is taken at
    /// the last one's time.
    pub fn pen_move(&mut self, x: f32, y: f32, t: f64) {
        if !(x.is_finite() && y.is_finite() && t.is_finite()) {
            return;
        }
        let t = t.max(self.earliest_time()).max(0.0);
        let Some(pen) = self.pen.as_mut() else {
            return;
        };
        let sample = Sample::new(x, y, t);
        if pen
            .stroke
            .points
            .last()
            .is_some_and(|p| p.x == x && p.y == y)
        {
            return;
        }
        pen.stroke.points.push(sample);
        if pen.mode != Mode::Motion {
            return;
        }
        let Ok(pipeline) = self.live.as_mut() else {
            return;
        };
        // A tap (one sample) is not read, so the first sample waits for
        // the second.
        match pen.stroke.points.len() {
            1 => {}
            2 => {
                pipeline.push(pen.stroke.points[0]);
                pipeline.push(sample);
            }
            _ => pipeline.push(sample),
        }
        self.take_new_motions();
    }

    /// The pen lifts: the stroke joins the sketch. Returns whether the
    /// sketch changed (and should be autosaved).
    pub fn pen_up(&mut self) -> bool {
        let Some(pen) = self.pen.take() else {
            return false;
        };
        if pen.stroke.points.is_empty() {
            return false;
        }
        self.remember();
        match pen.mode {
            Mode::Motion => {
                let read = pen.stroke.points.len() > 1;
                self.sketch.motion.push(pen.stroke);
                if read && let Ok(pipeline) = self.live.as_mut() {
                    pipeline.lift();
                    self.take_new_motions();
                }
            }
            Mode::Character => {
                self.sketch.character.push(pen.stroke);
                self.rebuild();
            }
            Mode::World => {
                // The doodle is read over the terrain: read it all again.
                self.sketch.terrain.push(pen.stroke);
                self.rebuild();
            }
        }
        self.changed();
        true
    }

    /// Drops the stroke under the pen (a cancelled touch).
    pub fn pen_cancel(&mut self) {
        if self.pen.take().is_some() {
            self.rebuild();
            self.generation += 1;
        }
    }

    /// Undoes the last change (a stroke of any mode, a cut, an edit, a
    /// link).
    pub fn undo(&mut self) -> bool {
        self.swap_history(true)
    }

    pub fn redo(&mut self) -> bool {
        self.swap_history(false)
    }

    fn swap_history(&mut self, undo: bool) -> bool {
        self.pen = None;
        let (from, to) = if undo {
            (&mut self.undo, &mut self.redo)
        } else {
            (&mut self.redo, &mut self.undo)
        };
        let Some(sketch) = from.pop() else {
            return false;
        };
        to.push(std::mem::replace(&mut self.sketch, sketch));
        self.rebuild();
        self.changed();
        true
    }

    /// Undoes the last gesture: the doodle cut back to the touch-down where
    /// it began (strokes after it removed).
    pub fn cut_last_gesture(&mut self) -> bool {
        let Some(at) = self.read_motions().last().map(|m| m.t0) else {
            return false;
        };
        self.remember();
        for stroke in &mut self.sketch.motion {
            stroke.points.retain(|p| p.t <= at);
        }
        // A stroke cut to one sample would be a tap: drop it.
        self.sketch.motion.retain(|s| s.points.len() > 1);
        self.rebuild();
        self.changed();
        true
    }

    /// Sets the correction of the motion whose `t0` (as read) is `edit.at`,
    /// replacing any earlier one; an edit with no override removes it.
    pub fn set_edit(&mut self, edit: Edit) {
        self.remember();
        let same = |e: &Edit| (e.at - edit.at).abs() < 1e-6;
        let empty = edit.kind.is_none()
            && edit.direction.is_none()
            && edit.height.is_none()
            && edit.distance.is_none()
            && edit.duration.is_none();
        match self.sketch.edits.iter_mut().find(|e| same(e)) {
            Some(e) if !empty => *e = edit,
            Some(_) => self.sketch.edits.retain(|e| !same(e)),
            None if !empty => self.sketch.edits.push(edit),
            None => {}
        }
        self.rebuild();
        self.changed();
    }

    /// The edit for the motion read at `t0`, if any.
    pub fn edit_at(&self, t0: f64) -> Option<&Edit> {
        self.sketch.edits.iter().find(|e| (e.at - t0).abs() < 1e-6)
    }

    /// The motions as read, before edits (their `t0` names an edit).
    pub fn read_motions(&self) -> &[Motion] {
        self.live.as_ref().map_or(&[], Pipeline::read_motions)
    }

    /// Says that character stroke `stroke` draws `link`: the person's
    /// correction, saved as the file's `links`. The stroke that drew the
    /// link before takes the clicked stroke's old link, so the seven stay
    /// distinct.
    pub fn assign_link(&mut self, stroke: usize, link: Link) -> bool {
        let Ok(character) = self.character() else {
            return false;
        };
        if character.builtin || stroke >= self.sketch.character.len() {
            return false;
        }
        let mut links: Links = self.sketch.links.unwrap_or(character.links);
        let before = links.get(link);
        if let Some(old) = Link::ALL.into_iter().find(|&l| links.get(l) == stroke) {
            links.set(old, before);
        }
        links.set(link, stroke);
        self.remember();
        self.sketch.links = Some(links);
        self.rebuild();
        self.changed();
        true
    }

    /// The file's `speed`, a saved setting.
    pub fn set_speed(&mut self, speed: f64) {
        if speed.is_finite() && speed > 0.0 && speed != self.sketch.speed {
            self.remember();
            self.sketch.speed = speed;
            self.rebuild();
            self.changed();
        }
    }

    /// Replaces the sketch (a file opened, a recovery restored).
    pub fn replace(&mut self, sketch: Sketch, path: Option<PathBuf>) {
        // The generation goes on from the old session's: a new one counting
        // from 0 again could match what the window last drew and leave the
        // old drawing on screen.
        let generation = self.generation + 1;
        *self = Session::new(sketch, path);
        self.generation = generation;
    }

    fn remember(&mut self) {
        self.undo.push(self.sketch.clone());
        self.redo.clear();
    }

    fn changed(&mut self) {
        self.dirty = true;
        self.generation += 1;
    }

    /// A new pipeline for the whole sketch.
    fn rebuild(&mut self) {
        self.live = read(&self.sketch);
        self.clip = self
            .live
            .as_ref()
            .map_or_else(|_| Clip::new(0.0), Pipeline::clip);
    }

    /// Synthesizes the pipeline's newly final motions.
    fn take_new_motions(&mut self) {
        if let Ok(pipeline) = self.live.as_mut()
            && pipeline.update()
        {
            self.clip = pipeline.clip();
            self.generation += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_replaced_session_is_a_new_generation() {
        let mut session = Session::new(Sketch::default(), None);
        session.pen_down(300.0, 600.0, 0.0);
        session.pen_move(340.0, 560.0, 0.1);
        session.pen_up();
        let before = session.generation();
        session.replace(Sketch::default(), None);
        assert!(session.generation() > before);
    }
    use crate::sketch::{Direction, Facing, MotionKind};
    use doodle_testkit::doodle::{DoodleSpec, Gesture, draw};
    use doodle_testkit::hand::{Hand, Rng};
    use glam::Vec2;

    /// A doodle of walk, jump, walk from the built-in character's feet.
    fn doodle() -> Vec<Stroke> {
        let mut rng = Rng::new(7);
        let h = 160.0;
        let g = |kind| Gesture::random(kind, Direction::Forward, h, &mut Rng::new(3));
        let spec = DoodleSpec {
            h,
            facing: Facing::Right,
            start: Vec2::new(192.0, 600.0),
            t0: 1.0,
            gestures: vec![
                g(MotionKind::Walk),
                g(MotionKind::Jump),
                g(MotionKind::Walk),
            ],
            hand: Hand::default(),
            shear: 0.0,
            drift: 0.0,
            lifts: vec![1],
            lift_time: 0.4,
        };
        draw(&spec, &mut rng).strokes
    }

    fn draw_into(session: &mut Session, strokes: &[Stroke]) {
        for stroke in strokes {
            let first = stroke.points[0];
            session.pen_down(first.x, first.y, first.t);
            for p in &stroke.points[1..] {
                session.pen_move(p.x, p.y, p.t);
            }
            assert!(session.pen_up());
        }
    }

    #[test]
    fn live_reading_is_the_file_reading() {
        let mut session = Session::new(Sketch::default(), None);
        let strokes = doodle();
        draw_into(&mut session, &strokes);
        let anim = synth::animate(session.sketch()).unwrap();
        assert!(anim.reading.motions.len() >= 3);
        assert_eq!(session.motions(), &anim.reading.motions[..]);
        assert_eq!(session.clip(), &anim.clip);
        let live = session.animation().unwrap();
        assert_eq!(live.reading.tokens, anim.reading.tokens);
    }

    #[test]
    fn motions_arrive_while_drawing() {
        let mut session = Session::new(Sketch::default(), None);
        let strokes = doodle();
        let stroke = &strokes[0];
        session.pen_down(stroke.points[0].x, stroke.points[0].y, stroke.points[0].t);
        let mut seen_before_lift = 0;
        for p in &stroke.points[1..] {
            session.pen_move(p.x, p.y, p.t);
            seen_before_lift = session.motions().len();
        }
        assert!(seen_before_lift >= 1, "a gesture is final before pen-up");
        assert!(session.clip().duration > 0.0);
    }

    #[test]
    fn a_tap_is_kept_and_not_read() {
        let mut session = Session::new(Sketch::default(), None);
        session.pen_down(300.0, 600.0, 0.5);
        assert!(session.pen_up());
        draw_into(&mut session, &doodle());
        let anim = synth::animate(session.sketch()).unwrap();
        assert_eq!(session.sketch().motion.len(), 3);
        assert_eq!(session.motions(), &anim.reading.motions[..]);
    }

    #[test]
    fn undo_and_redo_strokes() {
        let mut session = Session::new(Sketch::default(), None);
        let strokes = doodle();
        draw_into(&mut session, &strokes);
        let whole = session.sketch().clone();
        let motions = session.motions().len();
        assert!(session.undo());
        assert_eq!(session.sketch().motion.len(), strokes.len() - 1);
        assert!(session.motions().len() < motions);
        assert!(session.redo());
        assert_eq!(session.sketch(), &whole);
        assert_eq!(session.motions().len(), motions);
        // Drawing after an undo forgets the redo.
        assert!(session.undo());
        session.pen_down(900.0, 600.0, 40.0);
        session.pen_move(910.0, 600.0, 40.1);
        session.pen_up();
        assert!(!session.redo());
    }

    #[test]
    fn cutting_the_last_gesture_goes_back_to_its_touch_down() {
        let mut session = Session::new(Sketch::default(), None);
        draw_into(&mut session, &doodle());
        let before: Vec<Motion> = session.read_motions().to_vec();
        let last = before.last().unwrap().clone();
        assert!(session.cut_last_gesture());
        let end = session.sketch().last_time().unwrap();
        assert!(end <= last.t0, "nothing drawn after the touch-down");
        // What was read before the touch-down stays as it was (a pause
        // made by a pen lift just before it goes with the lift's stroke).
        let after = session.read_motions();
        assert!(!after.is_empty() && after.len() < before.len());
        assert_eq!(after, &before[..after.len()]);
        assert!(session.undo());
        assert_eq!(session.read_motions(), &before[..]);
    }

    #[test]
    fn edits_resynthesize_and_are_saved() {
        let mut session = Session::new(Sketch::default(), None);
        draw_into(&mut session, &doodle());
        let first = session.read_motions()[0].clone();
        session.set_edit(Edit {
            at: first.t0,
            kind: Some(MotionKind::Jump),
            height: Some(120.0),
            ..Default::default()
        });
        assert_eq!(session.sketch().edits.len(), 1);
        assert_eq!(session.motions()[0].kind, MotionKind::Jump);
        assert!(session.motions()[0].edited);
        let anim = synth::animate(session.sketch()).unwrap();
        assert_eq!(session.clip(), &anim.clip);
        // Clearing every override removes the edit.
        session.set_edit(Edit {
            at: first.t0,
            ..Default::default()
        });
        assert!(session.sketch().edits.is_empty());
        assert_eq!(session.motions()[0].kind, first.kind);
    }

    #[test]
    fn a_new_sketch_stands_the_builtin_character_at_fifteen_percent() {
        let session = Session::new(Sketch::default(), None);
        let s = session.settings().unwrap();
        assert!((s.start_x - 0.15 * 1280.0).abs() < 1.0, "{}", s.start_x);
        assert_eq!(session.mode, Mode::Motion);
        assert_eq!(session.clip().duration, 0.0);
    }

    /// Draws a character stroke by stroke in Character mode.
    fn draw_character(session: &mut Session) -> Vec<Stroke> {
        let drawn = doodle_testkit::character::CharacterSpec::new(160.0).draw();
        session.mode = Mode::Character;
        draw_into(session, &drawn.strokes);
        session.mode = Mode::Motion;
        drawn.strokes
    }

    #[test]
    fn a_drawn_character_is_read_stroke_by_stroke() {
        let mut session = Session::new(Sketch::default(), None);
        let strokes = draw_character(&mut session);
        assert_eq!(session.sketch().character, strokes);
        let c = session.character().unwrap();
        assert!(!c.builtin);
        let direct = Character::from_sketch(session.sketch()).unwrap();
        assert_eq!(c.links, direct.links);
        // Six strokes do not make a character: undo says why.
        assert!(session.undo());
        assert!(session.character().is_err());
        assert!(session.redo());
        assert!(session.character().is_ok());
    }

    #[test]
    fn a_misread_link_is_reassigned_and_saved_as_links() {
        let mut session = Session::new(Sketch::default(), None);
        draw_character(&mut session);
        let links = session.character().unwrap().links;
        let (head, foot) = (links.get(Link::Head), links.get(Link::Foot));
        // Say the head stroke is the foot: the two swap.
        assert!(session.assign_link(head, Link::Foot));
        let saved = session.sketch().links.unwrap();
        assert_eq!(saved.get(Link::Foot), head);
        assert_eq!(saved.get(Link::Head), foot);
        // The file's reading takes the person's word.
        let c = Character::from_sketch(session.sketch());
        if let Ok(c) = c {
            assert_eq!(c.links, saved);
        }
        assert!(session.undo());
        assert_eq!(session.sketch().links, None);
        // The built-in character has no strokes to reassign.
        let mut builtin = Session::new(Sketch::default(), None);
        assert!(!builtin.assign_link(0, Link::Head));
    }

    #[test]
    fn world_strokes_are_terrain_with_undo() {
        let mut session = Session::new(Sketch::default(), None);
        session.mode = Mode::World;
        let platform = Stroke::new(vec![
            Sample::new(700.0, 450.0, 0.0),
            Sample::new(900.0, 450.0, 0.3),
        ]);
        let ramp = Stroke::new(vec![
            Sample::new(300.0, 600.0, 1.0),
            Sample::new(500.0, 500.0, 1.3),
        ]);
        draw_into(&mut session, &[platform.clone(), ramp.clone()]);
        assert_eq!(session.sketch().terrain, vec![platform.clone(), ramp]);
        assert!(session.sketch().motion.is_empty() && session.sketch().character.is_empty());
        // A doodle drawn after the world is read over it, as the file is.
        session.mode = Mode::Motion;
        draw_into(&mut session, &doodle());
        let anim = synth::animate(session.sketch()).unwrap();
        assert_eq!(session.motions(), &anim.reading.motions[..]);
        assert_eq!(session.clip(), &anim.clip);
        // Undo takes back the doodle's strokes, then the ramp.
        for _ in 0..doodle().len() {
            assert!(session.undo());
        }
        assert!(session.undo());
        assert_eq!(session.sketch().terrain, vec![platform]);
        assert!(session.redo());
        assert_eq!(session.sketch().terrain.len(), 2);
        // Saved as format version 2.
        let text = crate::sketch::write_ron(session.sketch());
        assert!(text.contains("version: 2"), "{text}");
    }

    #[test]
    fn dirty_until_saved() {
        let mut session = Session::new(Sketch::default(), None);
        assert!(!session.is_dirty());
        draw_into(&mut session, &doodle()[..1]);
        assert!(session.is_dirty());
        session.mark_saved();
        assert!(!session.is_dirty());
    }
}
