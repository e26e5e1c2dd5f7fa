//! The segmenter: a motion doodle read as motions, after Thorne, Burke and
//! van de Panne (SIGGRAPH 2004), section 4.
//!
//! The paper reads the doodle in three stages, and so does this module:
//!
//! 1. **tokenise** ([`prep`], [`corners`], [`tokens`]): the pen's samples are
//!    cleaned of duplicates and jitter, resampled to even arc-length spacing
//!    (keeping the pen's time at every point) and lightly smoothed; the
//!    curve is split where the pen touches the ground and at the corners of
//!    the IPAN99 detector (Chetverikov and Szabó 1999), and each piece is
//!    classified: a line (along the ground, up, down, oblique), an arc (up or
//!    down), a loop (by its total turning, with its sense), or a pen hold;
//! 2. **parse** ([`grammar`]): the pieces between two touch-downs form one
//!    gesture, matched against the patterns of the vocabulary;
//! 3. **identify**: the gesture's sizes against the character's height H
//!    pick the motion of `gestures.md`, with its direction taken against the
//!    way the character faces.
//!
//! [`Reader`] does this while the pen moves: fed sample by sample, it reports
//! each motion as final once the pen has gone 0.1 H past its landing (or
//! lifted), and the gesture under the pen as tentative. Reading a whole file
//! is feeding it sample by sample, so the two always agree.

pub mod corners;
mod crown;
mod edits;
mod features;
mod grammar;
mod ground;
mod loop_window;
pub mod prep;
mod reader;
mod shape;
pub mod still;
mod terrain;
pub mod tokens;

pub use edits::{EditReport, apply_edits};
pub use reader::{Reader, Reading, read_sketch, read_strokes, read_strokes_over};
pub use tokens::{Token, TokenKind};

use doodle_sketch::{Direction, MotionKind};
use glam::Vec2;
use serde::Serialize;

/// The reference sizes of `gestures.md`, in multiples of H, and the
/// tolerances of the reader. The defaults are the specification's; they are
/// gathered here so that tuning against real drawing touches one place.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Resampling step along the curve.
    pub step: f32,
    /// A sample closer than this to the last one kept is jitter.
    pub jitter: f32,
    /// Above this height over the baseline the pen is off the ground.
    pub air: f32,
    /// A touch-down comes within this height of the baseline.
    pub touch: f32,
    /// A descent has touched down where the pen has gone this far past its
    /// lowest point without coming lower: longer than a tremor's wiggle
    /// (2–3 px at 7–13 Hz is a few px of path), well short of `final_after`.
    pub settle: f32,
    /// A valley at most `reland` above the ground line, after a descent of
    /// at least `min_arc`, is a touch-down off the line once the pen has
    /// risen `reland_rise` out of it (or run `final_after` along from it):
    /// a hasty hand's landings wander up to 0.05 H from one gesture to the
    /// next, 3 px of tremor on top (`ground`); a flip's loop bottoms out
    /// higher. The rise is more than a tremor's 6 px peak to peak at
    /// H = 100 px, less than the lowest arc (0.1 H).
    pub reland: f32,
    pub reland_rise: f32,
    /// The ground line follows the pen where it runs along the ground
    /// within `follow` of the line, its direction measured over `along` of
    /// path (`ground`).
    pub follow: f32,
    pub along: f32,
    /// A dip at least this deep below the baseline is a stomp's V.
    pub dip: f32,
    /// An arc at least this high is a gesture, lower it is the ground's
    /// waver (a shuffle stays within 0.1 H).
    pub min_arc: f32,
    /// A gesture is final once the pen has gone this far past its landing.
    pub final_after: f32,
    /// Take-off and landing closer than this: in place.
    pub in_place: f32,
    /// A loop's window encloses at least `loop_area` H² (a flip's loop of
    /// radius 0.15 H encloses 0.07 H²), and is at least `loop_round` round
    /// (4πA / P²: a circle 1, an ellipse three times as long as wide 0.7, a
    /// spike's tip under 0.2).
    pub loop_area: f32,
    pub loop_round: f32,
    /// Turning is measured between points at least this far apart: a loop
    /// (radius 0.13 H and more) keeps all of its, a tremor's curls of a few
    /// px where the pen slows add none.
    pub turn_scale: f32,
    /// A jump in place rises at least this high.
    pub spike: f32,
    /// A shuffle is at least this long.
    pub shuffle: f32,
    /// Walk / leap boundary, and hop / jump boundary, on L.
    pub leap: f32,
    pub jump: f32,
    /// Tiptoe steps are at most this long.
    pub tiptoe: f32,
    /// Tiptoe or walk (`Context::pointed`): an arc is pointed (a tiptoe)
    /// when two lines explain its points with less than `pointed` times
    /// the squared residual a rounded arc leaves, the ratios of the whole
    /// arc's fit (`shape`, the pen's tremor fitted with both shapes), of
    /// its crown's (the points above `crown` of its height, `crown`)
    /// and of its crown's with the tremor fitted too weighed in a geometric
    /// mean by `pointed_whole`, the rest and `crown_still`. The crown
    /// starts low enough to hold most of the arc's points, high enough to
    /// leave out its feet (0.15 against 0 to 0.45). The crown is judged
    /// both ways because with few bins a fitted tremor sometimes takes the
    /// corner itself, and unfitted it bends the shapes: each fit goes
    /// wrong on other arcs.
    ///
    /// Where the shapes leave it open (a hasty hand's 3 px tremor on a
    /// tiptoe 12–30 px high), the pen's pace and the arc's proportions
    /// weigh in, so that the mean ratio must be under `pointed` ·
    /// e^(`middle_weight` · (m − `middle_ref`)) · ((h/L) /
    /// `steep_ref`)^`steep_weight` · ((L/H) / `short_ref`)^−`short_weight`:
    ///
    /// - m is ln of the pen's time per unit of chord over the chord's
    ///   middle (`middle` to 1 − `middle`) against its flanks either side
    ///   (`shape::middle_pace`): a hand slows at a corner, and runs a round
    ///   arc's flat top faster along the chord than its sides;
    /// - a tiptoe is a short, steep step (gestures.md: L ≤ 0.7 H), a walk
    ///   a longer, lower one (up to 1.2 H): at h = 0.3 L and L = 0.5 H,
    ///   between the two, the proportions say nothing; an arc twice as
    ///   steep passes with a ratio twice as high, one 1.5 times as long
    ///   needs a ratio 0.58 times as low (1.5^−1.35).
    ///
    /// The references are the midpoints between the classes (m = 0: the
    /// pen as slow over the middle as over the flanks); `pointed` and the
    /// weights were fitted together on the tuning seeds of every hand
    /// (clean, hasty, mouse, tablet; 3000 mixed doodles each) by logistic
    /// regression of tiptoe against walk on the log-ratios, m and the
    /// log-proportions, and rounded. The clean, mouse and tablet hands'
    /// shapes speak many times louder than pace and proportions, and read
    /// as before.
    pub pointed: f32,
    pub crown: f32,
    pub pointed_whole: f32,
    pub crown_still: f32,
    pub middle: f32,
    pub middle_ref: f32,
    pub middle_weight: f32,
    pub steep_ref: f32,
    pub steep_weight: f32,
    pub short_ref: f32,
    pub short_weight: f32,
    /// Tall arcs (hop, jump) rise at least this fraction of their length.
    pub tall: f32,
    /// A pen whose position, averaged over `hold_smooth` seconds, stays in
    /// a box of half-side `hold_radius` for `hold_time` seconds is a pause.
    /// The average takes out a tremor of 7–13 Hz however large (a period
    /// is 0.08–0.14 s), and keeps a pen that moves, however slowly.
    /// And the averaged pen travels at most `hold_speed` H/s over some
    /// `hold_time` of it (fitted on the tuning seeds between the hasty
    /// hand's pauses and the tablet's slow touch-downs): a pen
    /// rounding a sharp touch-down slowly stays in a small box as long, but
    /// travels (a tablet hand at 1.2 H/s slows to 0.24 H/s there).
    pub hold_radius: f32,
    pub hold_time: f64,
    pub hold_smooth: f64,
    pub hold_speed: f32,
    /// A fast hand's tremor leaves more of a creep in the average than a
    /// slow hand's (its frequency wanders down to where 0.15 s is less
    /// than a period): the averaged pen may also travel at `hold_pace`
    /// times its own pace before the hold, where that is more than
    /// `hold_speed` (fitted on the tuning seeds: the hasty hand's pauses
    /// are found from 0.05 on, the tablet's slow touch-downs read as
    /// pauses from 0.15).
    pub hold_pace: f32,
    /// A new stroke starting further than this from where the last ended
    /// is walked to.
    pub walk_to: f32,
    /// IPAN99: arm lengths and the widest opening angle of a corner.
    pub corner_min: f32,
    pub corner_max: f32,
    pub corner_angle: f32,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            step: 0.02,
            jitter: 0.006,
            air: 0.06,
            touch: 0.03,
            settle: 0.04,
            reland: 0.12,
            reland_rise: 0.08,
            follow: 0.03,
            along: 0.02,
            dip: 0.08,
            min_arc: 0.07,
            final_after: 0.1,
            in_place: 0.2,
            spike: 0.3,
            loop_area: 0.015,
            loop_round: 0.3,
            turn_scale: 0.02,
            shuffle: 0.3,
            leap: 1.2,
            jump: 0.6,
            tiptoe: 0.7,
            pointed: 1.075,
            crown: 0.15,
            pointed_whole: 0.41,
            crown_still: 0.29,
            middle: 0.35,
            middle_ref: 0.0,
            middle_weight: 0.6,
            steep_ref: 0.3,
            steep_weight: 1.0,
            short_ref: 0.5,
            short_weight: 1.35,
            tall: 0.6,
            hold_radius: 0.02,
            hold_time: 0.25,
            hold_smooth: 0.15,
            hold_speed: 0.15,
            hold_pace: 0.1,
            walk_to: 0.2,
            corner_min: 0.02,
            corner_max: 0.05,
            corner_angle: 150f32.to_radians(),
        }
    }
}

/// One motion read from the doodle: a gesture of `gestures.md` with what it
/// carries into the animation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Motion {
    pub kind: MotionKind,
    pub direction: Direction,
    /// Sketch times of take-off and landing.
    pub t0: f64,
    pub t1: f64,
    /// x of take-off and landing.
    pub x0: f32,
    pub x1: f32,
    /// |x1 − x0|.
    pub distance: f32,
    /// Over terrain (`docs/terrain.md`), the y of the surfaces under the
    /// take-off and the landing, canvas px, y down; `None` on a sketch
    /// without terrain, where the ground line is under every motion (and
    /// `doodle parse --json` leaves them out).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub y0: Option<f32>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub y1: Option<f32>,
    /// The apex above the gesture's baseline (0 for shuffle,
    /// stomp_in_place and pause); for flips the top of the loop.
    pub height: f32,
    /// Loops of a flip (0 otherwise).
    pub loops: u32,
    /// Whether an edit of the file changed this motion.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub edited: bool,
    /// Where and when the doodle is highest: (sketch time, x).
    #[serde(skip)]
    pub apex: (f64, f32),
    /// The centre of a flip's loop: its x, and its height above the
    /// gesture's baseline (px).
    #[serde(skip)]
    pub loop_centre: Option<Vec2>,
    /// A stomp's dip below the baseline, px.
    #[serde(skip)]
    pub dip: f32,
    /// The pen's progress over the gesture: (sketch time, arc length from
    /// take-off, px), increasing in both. The synthesizer's timing curve.
    #[serde(skip)]
    pub progress: Vec<(f64, f32)>,
}

impl Motion {
    /// The motion's duration in seconds of sketch time.
    pub fn duration(&self) -> f64 {
        self.t1 - self.t0
    }
}
