//! [`Reader`]: the doodle read while it is drawn.

use super::grammar::{self, Context, Gesture, Step};
use super::ground::Label;
use super::ground::{GroundLine, Seen};
use super::prep::{Point, Prep};
use super::terrain::{self, Flatten};
use super::tokens::{self, Token};
use super::{Motion, Params};
use doodle_sketch::{Direction, Facing, MotionKind, Sample, Sketch, Stroke, Surface};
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
/// use doodle_segment::Reader;
/// use doodle_sketch::{Facing, Sample};
/// let mut reader = Reader::new(160.0, Facing::Right, 600.0);
/// // A walk step: a low arc from x = 100 to x = 200, drawn in 0.4 s.
/// for i in 0..=48 {
///     let u = i as f32 / 48.0;
///     let y = 600.0 - 40.0 * (std::f32::consts::PI * u).sin();
///     reader.push(Sample::new(100.0 + 100.0 * u, y, i as f64 / 120.0));
/// }
/// let reading = reader.finish();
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
    /// Over terrain: the pen's samples against the surfaces under them
    /// (`terrain`); `None` on the ground line alone.
    flatten: Option<Flatten>,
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
    /// The labels of the points since `from`, followed as they come, so
    /// that the parse runs only where its answer can change: where the pen
    /// meets or leaves the ground, while it is on the ground, when a hold
    /// begins or ends, and when it passes a landing's finality point.
    tracked: usize,
    track_line: GroundLine,
    track_label: Option<Label>,
    check_at: f32,
    holds_seen: (usize, bool),
    ended: bool,
}

impl Current {
    /// Follows the new points; true when one of them may change the parse.
    fn track(&mut self, h: f32, p: &Params) -> bool {
        let pts = &self.prep.points;
        let mut changed = false;
        // A parse asked for at the next point (check_at −∞) waits for one:
        // the samples between two points change nothing.
        let new_point = self.tracked < pts.len();
        while self.tracked < pts.len() {
            match self.track_line.step(pts, self.tracked, h, p) {
                Seen::At(_, label) => {
                    changed |= self.track_label != Some(label);
                    self.track_label = Some(label);
                    self.tracked += 1;
                }
                // A touch-down off the line: the parse changes there.
                Seen::LandedAt(k) => {
                    changed = true;
                    self.track_label = None;
                    self.tracked = k;
                }
            }
        }
        let holds = (self.prep.holds.len(), self.prep.ongoing_hold().is_some());
        changed |= holds != self.holds_seen;
        self.holds_seen = holds;
        let due = if self.check_at == f32::NEG_INFINITY {
            new_point
        } else {
            self.prep.pen_s() >= self.check_at
        };
        changed | due | self.ended
    }

    /// Starts following afresh from the last landing.
    fn restart(&mut self, from: usize, base: f32) {
        self.from = from;
        self.base = Some(base);
        self.tracked = from;
        self.track_line = GroundLine::new(base);
        self.track_label = None;
    }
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
            flatten: None,
        }
    }

    /// A reader over `surface`: the ground line and the terrain on it
    /// (`docs/terrain.md`). Without terrain it is [`Reader::new`] exactly.
    pub fn over(h: f32, facing: Facing, surface: Surface) -> Self {
        let mut reader = Reader::new(h, facing, surface.ground());
        if !surface.is_flat() {
            reader.flatten = Some(Flatten::new(surface, reader.h));
        }
        reader
    }

    /// The next sample of the stroke being drawn; the first sample after a
    /// [`lift`](Reader::lift) starts a new stroke.
    pub fn push(&mut self, s: Sample) {
        if !(s.x.is_finite() && s.y.is_finite() && s.t.is_finite()) {
            return;
        }
        match self.flatten.as_mut() {
            None => self.push_flat(s),
            Some(f) => {
                let mut out = Vec::new();
                f.push(s, &mut out);
                out.into_iter().for_each(|s| self.push_flat(s));
            }
        }
    }

    /// The next sample as read against the ground line.
    fn push_flat(&mut self, s: Sample) {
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
        if let Some(f) = self.flatten.as_mut() {
            let mut out = Vec::new();
            f.lift(&mut out);
            out.into_iter().for_each(|s| self.push_flat(s));
        }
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
    }

    /// The ground line the character stands on.
    pub fn ground(&self) -> f32 {
        self.ground
    }

    /// What has been read so far, the gesture under the pen included.
    pub fn reading(&self) -> Reading {
        Reading {
            tentative: self.tentative(),
            ..self.reading.clone()
        }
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
        let before = self.reading.motions.len();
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
        if let Some(f) = &self.flatten {
            for m in &mut self.reading.motions[before..] {
                terrain::settle(m, f, h);
            }
        }
        let prep = Prep::new(
            p.step * h,
            p.jitter * h,
            (
                p.hold_radius * h,
                p.hold_time,
                p.hold_smooth,
                p.hold_speed * h,
                p.hold_pace,
            ),
        );
        self.stroke = Some(Current {
            prep,
            from: 0,
            base: None,
            holds_read: 0,
            tracked: 0,
            track_line: GroundLine::new(s.y),
            track_label: None,
            check_at: f32::INFINITY,
            holds_seen: (0, false),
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
                y0: None,
                y1: None,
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
        let (h, p) = (self.h, self.params);
        let Some(cur) = self.stroke.as_mut() else {
            return;
        };
        if !cur.track(h, &p) {
            return;
        }
        cur.check_at = f32::INFINITY;
        loop {
            let pts = &cur.prep.points;
            let Some(first) = pts.first() else { break };
            let cx = context(cur, h, self.facing, &p, false);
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
                        break;
                    }
                    self.reading.tokens.extend(tokens::of(pts, &g, h, &p));
                    let mut m = motion(pts, &g);
                    if let Some(f) = &self.flatten {
                        terrain::settle(&mut m, f, h);
                    }
                    // A motion starts no earlier than the last one ended
                    // (a pause's end falls between resampled points).
                    if let Some(prev) = self.reading.motions.last() {
                        m.start_at(prev.t1);
                    }
                    self.reading.motions.push(m);
                    cur.restart(g.b, g.base);
                    cur.track(h, &p);
                }
                Step::Pending(_) => {
                    cur.check_at = cx.check_at.get();
                    break;
                }
            }
        }
    }

    /// The final motions read so far.
    pub fn motions(&self) -> &[Motion] {
        &self.reading.motions
    }

    /// The tokens of the final motions.
    pub fn tokens(&self) -> &[Token] {
        &self.reading.tokens
    }

    /// The gesture under the pen as it reads now; it may still change.
    ///
    /// Over terrain the samples since the pen last touched down wait for
    /// the next touch-down (`terrain`); the gesture under the pen is read
    /// from a copy of the reader given them now, against the surface the
    /// pen last stood on, so the window shows it while it is drawn.
    pub fn tentative(&self) -> Option<Motion> {
        let Some(f) = self.flatten.as_ref().filter(|f| f.waiting()) else {
            return self.tentative_here();
        };
        let mut ahead = self.clone();
        let mut out = Vec::new();
        let mut provisional = f.clone();
        provisional.lift(&mut out);
        ahead.flatten = Some(provisional);
        out.into_iter().for_each(|s| ahead.push_flat(s));
        let newly = ahead.reading.motions.get(self.reading.motions.len()).cloned();
        ahead.tentative_here().or(newly)
    }

    fn tentative_here(&self) -> Option<Motion> {
        let cur = self.stroke.as_ref()?;
        let first = cur.prep.points.first()?;
        let cx = context(cur, self.h, self.facing, &self.params, true);
        match cx.next(cur.from, cur.base.unwrap_or(first.pos.y)) {
            Step::Pending(Some(g)) | Step::Final(g) => {
                let mut m = motion(&cur.prep.points, &g);
                if let Some(f) = &self.flatten {
                    terrain::settle(&mut m, f, self.h);
                }
                Some(m)
            }
            Step::Pending(None) => None,
        }
    }
}

fn context<'a>(
    cur: &'a Current,
    h: f32,
    facing: Facing,
    p: &'a Params,
    tentative: bool,
) -> Context<'a> {
    Context {
        pts: &cur.prep.points,
        holds: &cur.prep.holds[cur.holds_read..],
        ongoing_hold: cur.prep.ongoing_hold(),
        h,
        facing,
        p,
        pen_s: cur.prep.pen_s(),
        ended: cur.ended,
        tentative,
        check_at: std::cell::Cell::new(f32::INFINITY),
    }
}

impl Motion {
    /// Moves the start to `t` if it lies before it.
    fn start_at(&mut self, t: f64) {
        if self.t0 >= t {
            return;
        }
        self.t0 = t.min(self.t1);
        let keep: Vec<(f64, f32)> = self
            .progress
            .iter()
            .copied()
            .filter(|p| p.0 > self.t0)
            .collect();
        let s0 = self
            .progress
            .iter()
            .rev()
            .find(|p| p.0 <= self.t0)
            .map_or(0.0, |p| p.1);
        self.progress = std::iter::once((self.t0, s0)).chain(keep).collect();
    }

    fn pause(x: f32, t0: f64, t1: f64) -> Motion {
        Motion {
            kind: MotionKind::Pause,
            direction: Direction::InPlace,
            t0,
            t1,
            x0: x,
            x1: x,
            distance: 0.0,
            y0: None,
            y1: None,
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
        y0: None,
        y1: None,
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
    read_strokes_over(strokes, h, facing, Surface::flat(ground))
}

/// Reads motion strokes over `surface` (the ground line and its terrain) as
/// one doodle, as [`read_strokes`] does.
pub fn read_strokes_over(strokes: &[Stroke], h: f32, facing: Facing, surface: Surface) -> Reading {
    let mut order: Vec<&Stroke> = strokes.iter().filter(|s| s.points.len() > 1).collect();
    order.sort_by(|a, b| {
        a.start()
            .unwrap_or(0.0)
            .total_cmp(&b.start().unwrap_or(0.0))
    });
    let mut reader = Reader::over(h, facing, surface);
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
    read_strokes_over(&sketch.motion, h, facing, sketch.surface())
}
