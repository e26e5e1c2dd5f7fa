//! [`Reader`]: the doodle read while it is drawn.

use super::grammar::{self, Context, Gesture, Step};
use super::prep::{Point, Prep};
use super::tokens::{self, Token};
use super::{Motion, Params};
use crate::sketch::{Direction, Facing, MotionKind, Sample, Sketch, Stroke};
use glam::Vec2;

/// What has been read so far: the final motions with their tokens, and the
/// gesture under the pen.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Reading {
    pub motions: Vec<Motion>,
    pub tokens: Vec<Token>,
    /// The gesture being drawn, as it reads now; it may still change.
    pub tentative: Option<Motion>,
}

/// Reads a doodle sample by sample.
///
/// ```
/// use motion_doodle::segment::Reader;
/// use motion_doodle::sketch::{Facing, Sample};
/// let mut reader = Reader::new(160.0, Facing::Right, 600.0);
/// // A walk step: a low arc from x = 100 to x = 200, drawn in 0.4 s.
/// for i in 0..=48 {
///     let u = i as f32 / 48.0;
///     let y = 600.0 - 40.0 * (std::f32::consts::PI * u).sin();
///     reader.push(Sample::new(100.0 + 100.0 * u, y, i as f64 / 120.0));
/// }
/// reader.lift();
/// let reading = reader.reading();
/// assert_eq!(reading.motions.len(), 1);
/// assert_eq!(reading.motions[0].kind.as_str(), "walk");
/// ```
#[derive(Clone, Debug)]
pub struct Reader {
    h: f32,
    facing: Facing,
    ground: f32,
    params: Params,
    reading: Reading,
    stroke: Option<Current>,
    /// Where and when the last stroke ended.
    last_end: Option<(Vec2, f64)>,
}

/// The stroke being drawn.
#[derive(Clone, Debug)]
struct Current {
    prep: Prep,
    /// Where the next parse starts: the last final landing, and the ground
    /// line's y there (None: the stroke's first point).
    from: usize,
    base: Option<f32>,
    /// Holds already read.
    holds_read: usize,
    /// Points and holds the last parse saw, so a sample that adds neither
    /// costs nothing.
    seen: (usize, usize, bool),
    ended: bool,
}

impl Reader {
    /// A reader for a character of standing height `h` px facing `facing`,
    /// standing on the ground line at y = `ground`.
    pub fn new(h: f32, facing: Facing, ground: f32) -> Self {
        Reader::with_params(h, facing, ground, Params::default())
    }

    pub fn with_params(h: f32, facing: Facing, ground: f32, params: Params) -> Self {
        let h = if h.is_finite() && h > 1.0 { h } else { 160.0 };
        Reader {
            h,
            facing,
            ground,
            params,
            reading: Reading::default(),
            stroke: None,
            last_end: None,
        }
    }

    /// The next sample of the stroke being drawn; the first sample after a
    /// [`lift`](Reader::lift) starts a new stroke.
    pub fn push(&mut self, s: Sample) {
        if !(s.x.is_finite() && s.y.is_finite() && s.t.is_finite()) {
            return;
        }
        if self.stroke.is_none() {
            self.start_stroke(s);
        }
        if let Some(cur) = self.stroke.as_mut() {
            cur.prep.push(s);
        }
        self.advance();
    }

    /// The pen lifts: the stroke ends and everything in it is final.
    pub fn lift(&mut self) {
        let Some(cur) = self.stroke.as_mut() else {
            return;
        };
        cur.prep.finish();
        cur.ended = true;
        self.advance();
        if let Some(cur) = self.stroke.take()
            && let Some(p) = cur.prep.points.last()
        {
            self.last_end = Some((p.pos, cur.prep.latest()));
        }
        self.reading.tentative = None;
    }

    /// The ground line the character stands on.
    pub fn ground(&self) -> f32 {
        self.ground
    }

    /// What has been read so far.
    pub fn reading(&self) -> &Reading {
        &self.reading
    }

    /// Ends the stroke being drawn and returns everything read.
    pub fn finish(mut self) -> Reading {
        self.lift();
        self.reading
    }

    fn start_stroke(&mut self, s: Sample) {
        let p = self.params;
        let h = self.h;
        // The pen up between two strokes is a pause; a stroke that starts
        // further away is walked to in that time (sketch-format.md).
        if let Some((end, t_end)) = self.last_end {
            let gap = (s.t - t_end).max(0.0);
            let d = s.x - end.x;
            if d.abs() > p.walk_to * h {
                self.walk_between(end.x, s.x, t_end, t_end + gap);
            } else if gap > 0.0 {
                let mut m = Motion::pause(end.x, t_end, s.t.max(t_end));
                m.height = 0.0;
                self.reading.motions.push(m);
            }
        }
        let prep = Prep::new(
            p.step * h,
            p.jitter * h,
            p.hold_radius * h,
            p.hold_time,
        );
        self.stroke = Some(Current {
            prep,
            from: 0,
            base: None,
            holds_read: 0,
            seen: (usize::MAX, 0, false),
            ended: false,
        });
    }

    /// Steps of at most 0.8 H from x0 to x1 over the pen-up time.
    fn walk_between(&mut self, x0: f32, x1: f32, t0: f64, t1: f64) {
        let n = ((x1 - x0).abs() / (0.8 * self.h)).ceil().max(1.0) as usize;
        let travel = (x1 - x0).signum();
        let direction = if travel * self.facing.sign() >= 0.0 {
            Direction::Forward
        } else {
            Direction::Backward
        };
        for i in 0..n {
            let (u0, u1) = (i as f32 / n as f32, (i + 1) as f32 / n as f32);
            let (ta, tb) = (t0 + (t1 - t0) * u0 as f64, t0 + (t1 - t0) * u1 as f64);
            let (xa, xb) = (x0 + (x1 - x0) * u0, x0 + (x1 - x0) * u1);
            let step = (xb - xa).abs();
            self.reading.motions.push(Motion {
                kind: MotionKind::Walk,
                direction,
                t0: ta,
                t1: tb,
                x0: xa,
                x1: xb,
                distance: step,
                height: 0.15 * step,
                loops: 0,
                edited: false,
                apex: (0.5 * (ta + tb), 0.5 * (xa + xb)),
                loop_centre: None,
                dip: 0.0,
                progress: vec![(ta, 0.0), (tb, step)],
            });
        }
    }

    /// Parses from the last landing as far as the pen allows.
    fn advance(&mut self) {
        let Some(cur) = self.stroke.as_mut() else {
            return;
        };
        let ongoing = cur.prep.ongoing_hold();
        let now = (cur.prep.points.len(), cur.prep.holds.len(), ongoing.is_some());
        if now == cur.seen && !cur.ended {
            return;
        }
        cur.seen = now;
        let p = self.params;
        loop {
            let pts = &cur.prep.points;
            let cx = Context {
                pts,
                holds: &cur.prep.holds[cur.holds_read..],
                ongoing_hold: ongoing,
                h: self.h,
                facing: self.facing,
                p: &p,
                pen_s: cur.prep.pen_s(),
                ended: cur.ended,
            };
            let Some(first) = pts.first() else { break };
            match cx.next(cur.from, cur.base.unwrap_or(first.pos.y)) {
                Step::Final(g) => {
                    let holds_before = cur.holds_read;
                    // Holds that ended within this gesture are read with it.
                    while cur
                        .prep
                        .holds
                        .get(cur.holds_read)
                        .is_some_and(|h| h.t1 <= g.t1 + 1e-9)
                    {
                        cur.holds_read += 1;
                    }
                    if g.b <= cur.from && cur.holds_read == holds_before {
                        // No progress: nothing more to read now.
                        self.reading.tentative = None;
                        break;
                    }
                    self.reading
                        .tokens
                        .extend(tokens::of(pts, &g, self.h, &p));
                    self.reading.motions.push(motion(pts, &g));
                    cur.from = g.b;
                    cur.base = Some(g.base);
                }
                Step::Pending(t) => {
                    self.reading.tentative = t.map(|g| motion(pts, &g));
                    break;
                }
            }
        }
    }
}

impl Motion {
    fn pause(x: f32, t0: f64, t1: f64) -> Motion {
        Motion {
            kind: MotionKind::Pause,
            direction: Direction::InPlace,
            t0,
            t1,
            x0: x,
            x1: x,
            distance: 0.0,
            height: 0.0,
            loops: 0,
            edited: false,
            apex: (t0, x),
            loop_centre: None,
            dip: 0.0,
            progress: vec![(t0, 0.0), (t1, 0.0)],
        }
    }
}

/// The motion a gesture carries into the animation.
fn motion(pts: &[Point], g: &Gesture) -> Motion {
    if g.kind == MotionKind::Pause {
        return Motion::pause(g.x0, g.t0, g.t1);
    }
    let s0 = pts[g.a].s;
    Motion {
        kind: g.kind,
        direction: g.direction,
        t0: g.t0,
        t1: g.t1,
        x0: g.x0,
        x1: g.x1,
        distance: (g.x1 - g.x0).abs(),
        height: g.height,
        loops: g.loops,
        edited: false,
        apex: (pts[g.apex].t, pts[g.apex].pos.x),
        loop_centre: grammar::loop_centre(pts, g),
        dip: g.dip,
        progress: pts[g.a..=g.b].iter().map(|p| (p.t, p.s - s0)).collect(),
    }
}

/// Reads motion strokes as one doodle, in time order; one-sample strokes
/// (taps) are ignored.
pub fn read_strokes(strokes: &[Stroke], h: f32, facing: Facing, ground: f32) -> Reading {
    let mut order: Vec<&Stroke> = strokes.iter().filter(|s| s.points.len() > 1).collect();
    order.sort_by(|a, b| a.start().unwrap_or(0.0).total_cmp(&b.start().unwrap_or(0.0)));
    let mut reader = Reader::new(h, facing, ground);
    for stroke in order {
        for &s in &stroke.points {
            reader.push(s);
        }
        reader.lift();
    }
    reader.finish()
}

/// Reads a sketch's doodle for a character of height `h` facing `facing`.
pub fn read_sketch(sketch: &Sketch, h: f32, facing: Facing) -> Reading {
    read_strokes(&sketch.motion, h, facing, sketch.ground)
}
