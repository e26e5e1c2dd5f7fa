//! Reading a doodle drawn over terrain (`docs/terrain.md`).
//!
//! The reader of `gestures.md` reads heights over a ground line that moves
//! only slowly. Over terrain each gesture is read against its own *chord*,
//! from its touch-down to its landing, each on the surface under it. So the
//! pen's samples are first **flattened**: where the pen is on a surface (a
//! *contact*), its y is taken relative to that surface; between two
//! contacts, relative to the straight line between them. The flattened
//! doodle runs along a level ground line wherever the pen touches down,
//! and the reader reads it as it reads any doodle: a walk along a slope, or
//! up a step of 0.2 H, reads as a walk on level ground.
//!
//! The flattening needs the next contact before it can place the samples
//! since the last: samples in the air wait in [`Flatten`] until the pen
//! touches down again (or lifts). A gesture is final only once the pen has
//! gone past its landing anyway, so nothing is read later than before; the
//! gesture under the pen shows once it has landed.
//!
//! What the chord cannot tell is then settled on the raw pen ([`settle`]):
//! a gesture between heights that no foot could walk (a chord steeper than
//! 35°, or ends more than 0.2 H apart across a step face) is a hop, jump or
//! leap by its apex above the higher end, or, if the pen went over an edge
//! without rising, a **fall**.

use super::Motion;
use doodle_sketch::terrain::{UNDER_TOLERANCE, WALKABLE_DEG};
use doodle_sketch::{MotionKind, Sample, Surface};
use glam::Vec2;

/// The pen is on a surface within this many H of it. A clean hand lands
/// within a few px (2–3 % H); the smallest arc that is a gesture rises
/// 0.07 H (`Params::min_arc`), so a walk's samples leave the band well
/// before its apex.
const CONTACT: f32 = 0.05;

/// A step face between take-off and landing makes a gesture airborne once
/// the two ends differ by more than this many H (terrain.md: a walk goes up
/// and down steps of at most 0.2 H).
const MAX_STEP: f32 = 0.2;

/// A pen not yet on a surface comes onto it only if it rises less than
/// this fraction of the contact band from one sample to the next: a hand
/// touching down comes down or runs along, a tremor's wiggle rises less.
const RISING: f32 = 0.25;

/// A pen on a surface that goes down into it by up to this many H is still
/// on it: a stomp's V digs 0.08 to 0.22 H (gestures.md, the test kit).
const DIG: f32 = 0.3;

/// A pen near a surface has touched down once it has run along it this many
/// H (a shuffle's run, a take-off rolling along), or stayed this many s
/// (a pause): longer than a steep pass through the band, which crosses its
/// 0.08 H in a few px.
const RUN_ALONG: f32 = 0.05;
const RUN_TIME: f64 = 0.1;

/// A stroke that starts within this many H of a surface starts on it, the
/// pen drawing the surface's line that far off (the flat reader takes the
/// pen's first y as its ground line for the same reason).
const CAPTURE: f32 = 0.12;

/// At each touch-down the pen's offset from the line moves this fraction of
/// the way to the touch-down's, so that a hand whose landings wander (up
/// to 0.08 H off the line, `testkit::hands`) is followed, as the flat
/// reader's ground line follows the pen (`ground`).
const FOLLOW: f32 = 0.5;

/// The pen took off from the last sample of a contact within this fraction
/// of the band of the line.
const AT_LINE: f32 = 0.5;

/// A valley up to this many H above a surface, after a descent of at least
/// `VALLEY_DESCENT` H, that the pen rises out of by `VALLEY_RISE` H, is a
/// touch-down: the flat reader's `reland`, `reland_rise` and `min_arc`
/// (`Params`), for the same hands.
const VALLEY: f32 = 0.12;
const VALLEY_RISE: f32 = 0.08;
const VALLEY_DESCENT: f32 = 0.07;

/// A fall rises at most this many H above its take-off (terrain.md).
const FALL_RISE: f32 = 0.05;

/// A fall lands at least this many H lower than it took off (terrain.md).
const FALL_DROP: f32 = 0.2;

/// The class boundaries of `gestures.md` on L and h, in H and L: hop up to
/// 0.6 H long, leap over 1.2 H, and tall arcs (hop, jump) rise at least
/// 0.6 L.
const HOP_MAX: f32 = 0.6;
const LEAP_MIN: f32 = 1.2;
const TALL: f32 = 0.6;

/// A valley above a surface the pen may have touched down in: its index in
/// `pending`, its y, and the surface under it.
#[derive(Clone, Copy, Debug)]
struct Valley {
    index: usize,
    low: f32,
    surface: f32,
    stroke: Option<usize>,
}

/// A pen near a surface that may be touching down: where the run starts in
/// `pending`, its first sample, its lowest y so far, and the surface under
/// each of its samples.
#[derive(Clone, Debug)]
struct Run {
    from: usize,
    /// Where its samples began to run along the line itself.
    level: Option<Sample>,
    low: f32,
    /// The surface's y under the lowest sample.
    low_surface: f32,
    at: Vec<(f32, Option<usize>)>,
}

/// The pen's samples relative to the surfaces under it, released once the
/// baseline under them is known.
#[derive(Clone, Debug)]
pub(crate) struct Flatten {
    surface: Surface,
    /// Contact band and the surface-under tolerance, px.
    band: f32,
    tolerance: f32,
    /// Samples since the last contact, waiting for the next.
    pending: Vec<Sample>,
    /// The samples on a surface since the pen came onto it, with the
    /// surface under each: released when it leaves (`take_off`).
    held: Vec<(Sample, f32, Option<usize>)>,
    /// The last contact: its x and surface y.
    last: Option<(f32, f32)>,
    /// The sample before the newest, and whether it was on a surface.
    prev: Option<Sample>,
    on: bool,
    /// The surface of the last contact (`None`: the ground line), and how
    /// deep a pen may go into it and stay on it, px.
    last_stroke: Option<usize>,
    dig: f32,
    /// How far above (−) or below the surfaces the pen draws their line,
    /// px: a hand rarely draws exactly on it. Taken where each stroke
    /// starts (within `capture` of a surface), then followed along the
    /// surfaces the pen runs on.
    offset: f32,
    capture: f32,
    /// Off the surfaces, the highest point since the last contact (least
    /// y), and the valley the pen may be touching down in
    /// ([`Flatten::follow_valley`]), with its sizes, px.
    peak: f32,
    valley: Option<Valley>,
    valley_band: f32,
    valley_rise: f32,
    valley_descent: f32,
    /// The samples at the end of `pending` that may be touching down.
    run: Option<Run>,
    run_along: f32,
    /// Every released sample: time, raw position, baseline y under it.
    history: Vec<(f64, Vec2, f32)>,
}

impl Flatten {
    pub fn new(surface: Surface, h: f32) -> Flatten {
        Flatten {
            surface,
            band: CONTACT * h,
            tolerance: UNDER_TOLERANCE * h,
            pending: Vec::new(),
            held: Vec::new(),
            last: None,
            prev: None,
            on: false,
            last_stroke: None,
            dig: DIG * h,
            run: None,
            run_along: RUN_ALONG * h,
            peak: f32::INFINITY,
            valley: None,
            valley_band: VALLEY * h,
            valley_rise: VALLEY_RISE * h,
            valley_descent: VALLEY_DESCENT * h,
            offset: 0.0,
            capture: CAPTURE * h,
            history: Vec::new(),
        }
    }

    /// Whether samples wait for the pen to touch down.
    pub fn waiting(&self) -> bool {
        !self.pending.is_empty() || !self.held.is_empty()
    }

    /// The surfaces read against.
    pub fn surface(&self) -> &Surface {
        &self.surface
    }

    /// Whether the pen, on a surface at its last sample, is still on one:
    /// at the surface under it, or in the one it was on (a stomp's V dug
    /// toward a tread below lands on neither).
    fn staying(&self, s: Sample) -> Option<(f32, Option<usize>)> {
        if let Some(on) = self.dug(s) {
            return Some(on);
        }
        let under = self.surface.under(s.pos(), self.tolerance);
        ((s.y - under.y).abs() <= self.band).then_some((under.y, under.stroke))
    }

    /// Whether the pen, not on a surface, may be touching down on one:
    /// near the surface under it, and not rising to it. Surfaces are solid
    /// from above only: a pen rising through a surface's level (up a step
    /// face, or up through a platform) is passing it.
    fn touching(&self, s: Sample, prev: Option<Sample>) -> Option<(f32, Option<usize>)> {
        let under = self.surface.under(s.pos(), self.tolerance);
        if (s.y - under.y).abs() > self.band {
            return None;
        }
        let passing =
            prev.is_some_and(|q| q.y - s.y > RISING * self.band || q.y > under.y + self.band);
        (!passing).then_some((under.y, under.stroke))
    }

    /// While on a surface, a pen below it by up to [`DIG`] H is in it (a
    /// stomp's V), read against it.
    fn dug(&self, s: Sample) -> Option<(f32, Option<usize>)> {
        let stroke = self.last_stroke;
        let top = self.surface.height(stroke, s.x)?;
        let depth = s.y - top;
        (depth > -self.band && depth <= self.dig).then_some((top, stroke))
    }

    /// The next raw sample; the samples whose baseline is now known are
    /// appended to `out`, flattened.
    ///
    /// A pen near a surface has touched down on it only once it settles
    /// there: it comes to its lowest point and rises again within the band,
    /// or runs along it for [`RUN_ALONG`] H, or stays [`RUN_TIME`] s. A pen
    /// that passes through the band on its way down (walking down a step,
    /// past the upper tread's level) has not.
    pub fn push(&mut self, s: Sample, out: &mut Vec<Sample>) {
        if self.prev.is_none() {
            // A stroke starts on the ground, as near it as the hand draws.
            let off = s.y - self.surface.y_under(s.pos(), self.tolerance);
            self.offset = if off.abs() <= self.capture { off } else { 0.0 };
        }
        // Everything below reads the pen as if it drew on the line.
        let s = Sample::new(s.x, s.y - self.offset, s.t);
        let prev = self.prev.replace(s);
        if self.on {
            if let Some((y, stroke)) = self.staying(s) {
                self.place(s, y, stroke, out);
                return;
            }
            self.on = false;
            self.take_off(out);
            self.pending.push(s);
            return;
        }
        let rise = RISING * self.band;
        match self.touching(s, prev) {
            Some(at) => {
                self.valley = None;
                let first = prev.is_none();
                let from = self.pending.len();
                let run = self.run.get_or_insert(Run {
                    from,
                    low: s.y,
                    low_surface: at.0,
                    level: None,
                    at: Vec::new(),
                });
                if s.y >= run.low {
                    run.low = s.y;
                    run.low_surface = at.0;
                }
                run.at.push(at);
                self.pending.push(s);
                // Running along (or staying) counts at the line itself,
                // within half the band: an arc's low top in the band is no
                // run along the ground.
                if (s.y - at.0).abs() > AT_LINE * self.band {
                    run.level = None;
                } else if run.level.is_none() {
                    run.level = Some(s);
                }
                let along = run
                    .level
                    .is_some_and(|l| (s.x - l.x).abs() >= self.run_along || s.t - l.t >= RUN_TIME);
                let settled = first || along || s.y < run.low - rise;
                if settled {
                    self.confirm(out);
                }
            }
            None => {
                // Out of the band: down into the surface the run was on is
                // a touch-down into a V; up out of it after its lowest point
                // a touch-down and take-off; down past it, where the surface
                // ends (over a step's edge), none.
                if let Some(r) = &self.run {
                    let rose = s.y < r.low - rise;
                    let stroke = r.at.last().and_then(|a| a.1);
                    let top = self.surface.height(stroke, s.x);
                    let into = top.is_some_and(|top| s.y > top && s.y - top <= self.dig);
                    if into || rose {
                        self.confirm(out);
                    }
                    if let (true, Some((y, stroke))) = (into, self.dug(s)) {
                        self.place(s, y, stroke, out);
                        return;
                    }
                    self.on = false;
                    self.take_off(out);
                }
                self.run = None;
                self.follow_valley(s, out);
                self.pending.push(s);
            }
        }
    }

    /// The candidate run has touched down: the samples before it are
    /// placed on the chord to it, and its own on the surfaces under them.
    fn confirm(&mut self, out: &mut Vec<Sample>) {
        let Some(run) = self.run.take() else {
            return;
        };
        // The hand's offset from the line follows its touch-downs.
        let dev = run.low - run.low_surface;
        if dev.abs() <= self.band {
            self.offset += FOLLOW * dev;
        }
        let mut rest = self.pending.split_off(run.from);
        let (y, _) = run.at[0];
        self.chord_to(out, rest[0].x, y);
        for (p, (y, stroke)) in rest.drain(..).zip(run.at) {
            self.place(p, y, stroke, out);
        }
        self.on = true;
        self.valley = None;
    }

    /// Releases the waiting samples on the chord from the last contact to
    /// (x, y), the next.
    fn chord_to(&mut self, out: &mut Vec<Sample>, x: f32, y: f32) {
        let (xa, ya) = self.last.unwrap_or((x, y));
        self.release(out, |p| {
            // Along the chord by x; in place (or looping back past its
            // ends), clamped to the chord's ends.
            let dx = x - xa;
            let k = if dx.abs() > f32::EPSILON {
                ((p.x - xa) / dx).clamp(0.0, 1.0)
            } else {
                0.5
            };
            ya + (y - ya) * k
        });
    }

    /// Off every surface's band: a valley the pen came down into, within
    /// [`VALLEY`] H above a surface, and rose out of again by
    /// [`VALLEY_RISE`] H, is a touch-down above the line (the flat reader's
    /// `reland`, for a hand whose landings wander off the line by more than
    /// the band). `s` is about to join the waiting samples.
    fn follow_valley(&mut self, s: Sample, out: &mut Vec<Sample>) {
        let under = self.surface.under(s.pos(), self.tolerance);
        let above = under.y - s.y;
        self.peak = self.peak.min(s.y);
        let came_down = s.y - self.peak >= self.valley_descent;
        if above > self.band && above <= self.valley_band && came_down {
            if self.valley.is_none_or(|v| s.y > v.low) {
                self.valley = Some(Valley {
                    index: self.pending.len(),
                    low: s.y,
                    surface: under.y,
                    stroke: under.stroke,
                });
            }
            return;
        }
        let Some(v) = self.valley else {
            return;
        };
        if s.y >= v.low - self.valley_rise {
            return;
        }
        let mut rest = self.pending.split_off(v.index);
        let low = rest.remove(0);
        self.chord_to(out, low.x, v.surface);
        self.emit(low, v.surface, out);
        self.last = Some((low.x, v.surface));
        self.last_stroke = v.stroke;
        self.offset += FOLLOW * (v.low - v.surface);
        self.pending = rest;
        self.valley = None;
        self.peak = s.y;
    }

    /// `s` on the surface at y: held until the pen leaves the surface,
    /// when [`Flatten::take_off`] places it.
    fn place(&mut self, s: Sample, y: f32, stroke: Option<usize>, _out: &mut Vec<Sample>) {
        self.last_stroke = stroke;
        self.held.push((s, y, stroke));
    }

    /// The pen has left the surface: it took off from the last of its
    /// samples at the line (within half the band); those up to it are
    /// released on their surfaces, the rest wait with the samples in the
    /// air for the chord to the next touch-down. A walk down a step that
    /// barely leaves the upper tread (0.05 H above it) before it drops past
    /// the edge took off where it left the line, not at the edge.
    fn take_off(&mut self, out: &mut Vec<Sample>) {
        self.peak = f32::INFINITY;
        let held = std::mem::take(&mut self.held);
        let at_line = held
            .iter()
            .rposition(|(s, y, _)| (s.y - y).abs() <= AT_LINE * self.band)
            .unwrap_or(held.len().saturating_sub(1));
        let mut rest = Vec::new();
        for (i, (s, y, _)) in held.into_iter().enumerate() {
            if i <= at_line {
                self.last = Some((s.x, y));
                self.emit(s, y, out);
            } else {
                rest.push(s);
            }
        }
        rest.append(&mut self.pending);
        self.pending = rest;
    }

    /// Releases every held sample on its surface.
    fn land_all(&mut self, out: &mut Vec<Sample>) {
        for (s, y, _) in std::mem::take(&mut self.held) {
            self.last = Some((s.x, y));
            self.emit(s, y, out);
        }
    }

    /// The pen lifts: the samples since the last contact are read against
    /// that contact's surface.
    pub fn lift(&mut self, out: &mut Vec<Sample>) {
        // A pen lifted near a surface ends on it.
        self.confirm(out);
        self.land_all(out);
        let base = self.last.map(|l| l.1).or_else(|| {
            self.pending
                .first()
                .map(|s| self.surface.y_under(s.pos(), self.tolerance))
        });
        if let Some(b) = base {
            self.release(out, |_| b);
        }
        self.last = None;
        self.prev = None;
        self.on = false;
    }

    fn release(&mut self, out: &mut Vec<Sample>, base: impl Fn(Sample) -> f32) {
        let pending = std::mem::take(&mut self.pending);
        for p in pending {
            let b = base(p);
            self.emit(p, b, out);
        }
    }

    /// `s` with its baseline `b` mapped onto the ground line.
    fn emit(&mut self, s: Sample, b: f32, out: &mut Vec<Sample>) {
        self.history.push((s.t, s.pos(), b));
        out.push(Sample::new(s.x, s.y - b + self.surface.ground(), s.t));
    }

    /// The released samples from sketch time t0 to t1.
    fn between(&self, t0: f64, t1: f64) -> &[(f64, Vec2, f32)] {
        let a = self.history.partition_point(|e| e.0 < t0);
        let b = self.history.partition_point(|e| e.0 <= t1);
        &self.history[a..b.max(a)]
    }

    /// The baseline under the pen at sketch time t (the nearest released
    /// sample's), if any sample is released.
    fn base_at(&self, t: f64) -> Option<(Vec2, f32)> {
        let i = self.history.partition_point(|e| e.0 < t);
        let i = i.min(self.history.len().checked_sub(1)?);
        let e = self.history[i];
        Some((e.1, e.2))
    }

    /// The surface under x at (or just below) the baseline y `b`, and
    /// which stroke it is.
    fn surface_at(&self, x: f32, b: f32) -> doodle_sketch::terrain::Under {
        self.surface.under(Vec2::new(x, b), self.tolerance)
    }
}

/// Settles a motion read from flattened samples against the raw pen: the
/// surfaces under its ends (`y0`, `y1`), and, where the chord is no ground
/// a foot can walk, its kind and its height above the higher end.
pub(crate) fn settle(m: &mut Motion, f: &Flatten, h: f32) {
    let (Some(b0), Some(b1)) = (f.base_at(m.t0), f.base_at(m.t1)) else {
        return;
    };
    // The baseline is the surface itself where the pen was on it; the
    // surface found at that height names which one it is (a pen may touch
    // down a hair past a stroke's end, where only the baseline knows).
    // Where the pen touched down off the band (a landing the reader found
    // above the line, `ground`), the baseline is the chord to the next
    // contact, and the surface is the one under the pen.
    let end = |x: f32, (pos, b): (Vec2, f32)| {
        let at = f.surface_at(x, b);
        if (at.y - b).abs() <= f.band {
            return (b, at.stroke);
        }
        let under = f.surface.under(Vec2::new(x, pos.y), f.tolerance);
        (under.y, under.stroke)
    };
    let (y0, stroke0) = end(m.x0, b0);
    let (y1, stroke1) = end(m.x1, b1);
    m.y0 = Some(y0);
    m.y1 = Some(y1);
    use MotionKind::*;
    let settled = matches!(m.kind, Walk | Tiptoe | Stomp | Shuffle | Hop | Jump | Leap);
    if !settled || m.edited {
        return;
    }
    let drop = y1 - y0;
    let steep = drop.abs() > m.distance.max(1e-3) * WALKABLE_DEG.to_radians().tan();
    // Two surfaces are one where either runs on to the other's end at its
    // height (a ramp drawn from the floor, on the ground line); a stroke's
    // own step faces and steep runs count as faces.
    let surface = f.surface();
    let runs_on = |s: Option<usize>, x: f32, y: f32| {
        surface
            .height(s, x)
            .is_some_and(|v| (v - y).abs() <= f.band)
    };
    let one_surface =
        stroke0 == stroke1 || runs_on(stroke0, m.x1, y1) || runs_on(stroke1, m.x0, y0);
    let faced = |s: Option<usize>| s.is_some_and(|i| surface.face_between(i, m.x0, m.x1) > 0.0);
    let across_face = !one_surface || faced(stroke0) || faced(stroke1);
    let climbs = drop.abs() > MAX_STEP * h && across_face;
    if !(steep || climbs) {
        // Ground a foot can walk: the reading over the chord stands.
        return;
    }
    // The pen's highest point over the gesture, raw: (time, position).
    let Some((t_apex, apex)) = f
        .between(m.t0, m.t1)
        .iter()
        .map(|e| (e.0, e.1))
        .reduce(|a, b| if b.1.y < a.1.y { b } else { a })
    else {
        return;
    };
    m.dip = 0.0;
    if drop >= FALL_DROP * h && y0 - apex.y <= FALL_RISE * h {
        m.kind = Fall;
        m.height = 0.0;
        return;
    }
    // Between heights: by the apex above the higher end, with the sizes of
    // gestures.md. A low arc too short to leap is the airborne kind its
    // length is (no foot can walk this).
    let height = (y0.min(y1) - apex.y).max(0.0);
    let l = m.distance;
    m.kind = if height >= TALL * l {
        if l <= HOP_MAX * h { Hop } else { Jump }
    } else if l > LEAP_MIN * h {
        Leap
    } else if l <= HOP_MAX * h {
        Hop
    } else {
        Jump
    };
    m.height = height;
    m.apex = (t_apex, apex.x);
}
