//! The parse: from the last landing, the next gesture of the vocabulary.
//!
//! The curve is cut into *regions* by its height over the baseline (the
//! running ground line through the touch-downs): on the ground (`G`), up in
//! the air (`U`) and dipping below (`D`). A gesture is one of these patterns,
//! read like a regular expression over the regions, with the sizes of
//! `gestures.md` deciding among the kinds that share a pattern:
//!
//! ```text
//! shuffle         G            a run along the ground, L ≥ 0.3 H
//! pause           G·hold       the pen held still on the ground
//! arc             G? U G       walk, tiptoe, hop, jump, leap, flips (loops),
//!                              jump_in_place (L < 0.2 H, h ≥ 0.3 H)
//! stomp           G? U G? D G  a walk-like arc straight into a V
//! stomp_in_place  G? D G       a V on its own
//! ```
//!
//! A gesture is final once the pen has gone `final_after` H past its
//! landing; everything the parse looks at lies before that point, so the
//! answer cannot change as more is drawn.

use super::Params;
use super::features::{self, Loops};
use super::ground::{GroundLine, Label, Seen};
use super::prep::{Hold, Point, index_at};
use super::{crown, loop_window, shape};
use doodle_sketch::{Direction, Facing, MotionKind};
use glam::Vec2;

/// The least turning of a stretch, in turns, that is looked at for a loop
/// by its winding (`Context::wound`): a tilted loop entered and left at an
/// angle turns its pen 0.75 of a turn and more, a spike's tip half a turn.
const LOOP_CANDIDATE: f32 = 0.6;

/// What a loop found by its winding must enclose, in H², and how round it
/// must be: stricter than `Params::loop_area` and `loop_round`, as the
/// winding about a point between a spike's strokes nears a full turn too.
/// A flip's loop (radius 0.15 H and more, axes at most 1.6 to 1) encloses
/// 0.07 H², round 0.9; a crossed spike's lobe is a thin sliver (fitted on
/// the tuning seeds).
const WOUND_AREA: f32 = 0.035;
const WOUND_ROUND: f32 = 0.6;

/// A loop that encloses at least this much, in H², need only be this
/// round (`Context::wide_loop`), where it fails `Params::loop_round` or
/// `WOUND_ROUND`: a hasty hand's large, tilted loop, entered and left
/// along its strokes, is often less round than those bars, and no spike
/// encloses anything like it (on the tuning seeds of every hand, a jump
/// in place's roundest window winding a full turn encloses 0.045 H² at
/// most; the bars were fitted there, against 0.05 to 0.08 H² and 0.1 to
/// 0.15).
const WIDE_LOOP_AREA: f32 = 0.08;
const WIDE_LOOP_ROUND: f32 = 0.1;

/// How far from an excursion's stretch above the air line its feet are
/// looked for, in H of path (`Context::relief`): a low arc crosses the air
/// line a little off its feet, and a walk is at least 0.3 H long.
const FOOT_REACH: f32 = 0.25;

/// A descent comes lower only by more than this, in H (`settled`): the
/// wiggles of a pen running on along the ground do not keep its landing
/// open point after point.
const SETTLE_SLACK: f32 = 0.01;

/// The flanks the pen's pace over an arc's middle is measured against,
/// in chords (`shape::middle_pace`): from 0.15 to 0.35 of the chord and
/// from 0.65 to 0.85, clear of the feet, where a landing found a little
/// off or a pen starting from rest would sway the pace.
const MIDDLE_SIDE: f32 = 0.2;

/// What the parse sees.
pub(crate) struct Context<'a> {
    pub pts: &'a [Point],
    /// Holds not yet read, in order.
    pub holds: &'a [Hold],
    pub ongoing_hold: Option<Hold>,
    /// The character's height H, px.
    pub h: f32,
    pub facing: Facing,
    pub p: &'a Params,
    /// How far the pen has drawn, px of arc length.
    pub pen_s: f32,
    pub ended: bool,
    /// Whether to name the gesture under the pen (costs a classification;
    /// the reader asks only when someone looks).
    pub tentative: bool,
    /// Set by a pending parse: the pen's arc length at which the answer may
    /// change without anything else happening (a landing's finality; −∞:
    /// at the next point).
    pub check_at: std::cell::Cell<f32>,
}

/// A gesture found by the parse, by indices into the points.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Gesture {
    pub kind: MotionKind,
    pub direction: Direction,
    /// Take-off and landing points.
    pub a: usize,
    pub b: usize,
    pub t0: f64,
    pub t1: f64,
    pub x0: f32,
    pub x1: f32,
    pub height: f32,
    pub dip: f32,
    pub loops: u32,
    pub apex: usize,
    pub loop_window: Option<(usize, usize)>,
    /// The y of the ground line at the landing.
    pub base: f32,
}

pub(crate) enum Step {
    /// A final gesture; the next parse starts at its landing.
    Final(Gesture),
    /// Nothing final yet; what is under the pen, if anything.
    Pending(Option<Gesture>),
}

#[derive(Clone, Copy, Debug)]
struct Region {
    label: Label,
    start: usize,
    end: usize,
    closed: bool,
    /// Some point within the touch band: the pen really met the ground.
    touch: bool,
    /// Highest (U) or deepest (D, negative) height.
    peak: f32,
}

impl Context<'_> {
    fn sz(&self, multiple: f32) -> f32 {
        multiple * self.h
    }

    /// How far the pen went along the ground from point i to point j: a
    /// shuffle's L, which a trembling pen does not lengthen as it does the
    /// arc length.
    fn travel(&self, i: usize, j: usize) -> f32 {
        (self.pts[j].pos.x - self.pts[i].pos.x).abs()
    }

    /// The answer may change with the next point (a touch-down not yet
    /// settled): parse again then. Otherwise it changes only where the
    /// labels change, a hold begins or ends, or at `check_at`.
    fn more(&self) {
        self.check_at.set(f32::NEG_INFINITY);
    }

    /// Not final yet; names the gesture under the pen if asked to.
    fn pending(&self, tentative: impl FnOnce() -> Option<Gesture>) -> Step {
        Step::Pending(if self.tentative { tentative() } else { None })
    }

    /// The next gesture from point `from`, with the ground line there at
    /// y = `base`.
    pub fn next(&self, from: usize, base: f32) -> Step {
        if from >= self.pts.len() {
            return Step::Pending(None);
        }
        let (heights, mut regions) = self.regions(from, base);
        // A tiny arc is part of what it touches: relabel and parse again.
        for _ in 0..8 {
            match self.parse(from, &heights, &regions) {
                Parsed::Step(Step::Final(mut g)) => {
                    // The ground line where the gesture lands, for the next:
                    // the touch-down itself, as the doodle drifts.
                    let h = heights[g.b - from];
                    g.base = self.pts[g.b].pos.y
                        + if h.abs() < self.sz(self.p.air) {
                            0.0
                        } else {
                            h
                        };
                    return Step::Final(g);
                }
                Parsed::Step(step) => return step,
                Parsed::Ground(i) => {
                    regions[i].label = Label::Ground;
                    regions = merge(regions);
                }
            }
        }
        self.more();
        Step::Pending(None)
    }

    /// Heights over the running baseline, and the regions they form.
    fn regions(&self, from: usize, base: f32) -> (Vec<f32>, Vec<Region>) {
        let p = self.p;
        let touch = self.sz(p.touch);
        let mut heights: Vec<f32> = Vec::with_capacity(self.pts.len() - from);
        let mut regions: Vec<Region> = Vec::new();
        let mut line = GroundLine::new(base);
        let mut i = from;
        while i < self.pts.len() {
            let (h, label) = match line.step(self.pts, i, self.h, p) {
                Seen::At(h, label) => (h, label),
                Seen::LandedAt(k) => {
                    // Touched down at k, off the line: label from k again.
                    heights.truncate(k - from);
                    regions.retain(|r| r.start < k);
                    if let Some(r) = regions.last_mut() {
                        r.end = r.end.min(k - 1);
                        let hs: &[f32] = &heights[r.start - from..=r.end - from];
                        r.touch = hs.iter().any(|h| h.abs() < touch);
                        r.peak = match r.label {
                            Label::Down => hs.iter().copied().fold(f32::INFINITY, f32::min),
                            _ => hs.iter().copied().fold(f32::NEG_INFINITY, f32::max),
                        };
                    }
                    i = k;
                    continue;
                }
            };
            heights.push(h);
            match regions.last_mut() {
                Some(r) if r.label == label => {
                    r.end = i;
                    r.touch |= h.abs() < touch;
                    r.peak = if label == Label::Down {
                        r.peak.min(h)
                    } else {
                        r.peak.max(h)
                    };
                }
                _ => regions.push(Region {
                    label,
                    start: i,
                    end: i,
                    closed: true,
                    touch: h.abs() < touch,
                    peak: h,
                }),
            }
            i += 1;
        }
        if let Some(last) = regions.last_mut() {
            last.closed = self.ended;
        }
        // Bumps too low to be arcs and dips too shallow to be a V are
        // ground; so is a brush past the ground inside an excursion.
        let (min_arc, dip) = (self.sz(p.min_arc), self.sz(p.dip));
        let small = |r: &Region| {
            (r.label == Label::Up && r.peak < min_arc) || (r.label == Label::Down && -r.peak < dip)
        };
        for r in regions.iter_mut() {
            if r.closed
                && small(r)
                && !(r.label == Label::Up && self.relief(from, &heights, *r) >= min_arc)
            {
                r.label = Label::Ground;
            }
        }
        // Off a run along the ground, an excursion under way that is still
        // too small to be one is ground for now: a hasty shuffle wavers
        // past the air line and back, and the run is no shuffle ended by a
        // take-off until the pen has risen to an arc or dug a V.
        if let [first, last] = regions.as_mut_slice()
            && first.label == Label::Ground
            && !last.closed
            && small(last)
        {
            last.label = Label::Ground;
            self.more();
        }
        let regions = merge(regions);
        (heights, regions)
    }

    /// The height of an excursion's peak above the line through its feet,
    /// the lowest points within `final_after` H of path before and after
    /// it: `gestures.md` measures an arc's h over the line through its
    /// take-off and landing, and a hasty hand lands off the ground line, a
    /// low arc's landing below its take-off.
    fn relief(&self, from: usize, heights: &[f32], r: Region) -> f32 {
        let pts = self.pts;
        let reach = self.sz(FOOT_REACH);
        let h_of = |i: usize| heights[i - from];
        let lowest =
            |it: &mut dyn Iterator<Item = usize>| it.min_by(|&i, &j| h_of(i).total_cmp(&h_of(j)));
        let end = from + heights.len();
        let before = lowest(
            &mut (from..r.start)
                .rev()
                .take_while(|&i| pts[r.start].s - pts[i].s <= reach),
        );
        let after = lowest(&mut (r.end + 1..end).take_while(|&i| pts[i].s - pts[r.end].s <= reach));
        let (Some(b), Some(a)) = (before, after) else {
            return r.peak;
        };
        let top = (r.start..=r.end)
            .max_by(|&i, &j| h_of(i).total_cmp(&h_of(j)))
            .unwrap_or(r.start);
        let along = (pts[top].s - pts[b].s) / (pts[a].s - pts[b].s).max(1e-3);
        r.peak - (h_of(b) + (h_of(a) - h_of(b)) * along)
    }

    fn parse(&self, from: usize, heights: &[f32], regions: &[Region]) -> Parsed {
        let h_of = |i: usize| heights[i - from];
        let r0 = regions[0];
        let mut k = 0;
        let mut a = from;
        if r0.label == Label::Ground {
            if let Some(step) = self.ground_run(from, r0, regions.len() > 1, &h_of) {
                return Parsed::Step(step);
            }
            if regions.len() == 1 {
                return Parsed::Step(Step::Pending(None));
            }
            a = self.takeoff(&h_of, r0, regions[1].label == Label::Up);
            k = 1;
        }
        let r1 = regions[k];
        match r1.label {
            Label::Up => self.arc(a, k, regions, &h_of),
            Label::Down => self.stomp_in_place(a, k, regions, &h_of),
            Label::Ground => Parsed::Step(Step::Pending(None)),
        }
    }

    /// The first region is on the ground: a pause or a shuffle, or None
    /// when the ground run is only the take-off of what follows.
    fn ground_run(
        &self,
        from: usize,
        r0: Region,
        followed: bool,
        h_of: &dyn Fn(usize) -> f32,
    ) -> Option<Step> {
        let pts = self.pts;
        let shuffle = self.sz(self.p.shuffle);
        // A hold that began on this ground run is a pause, after a shuffle
        // if the pen slid far enough first. A hold still going on is only
        // ever tentative.
        let began_here = |h: &Hold| h.t0 <= pts[r0.end].t + 1e-9 || !followed;
        let (hold, ongoing) = match self.holds.first().filter(|h| began_here(h)) {
            Some(h) => (Some(*h), false),
            None => (self.ongoing_hold.filter(|_| !followed), true),
        };
        if let Some(hold) = hold {
            let at = index_at(pts, hold.t0).max(from);
            if self.travel(from, at) >= shuffle {
                return Some(self.finish(self.gesture(MotionKind::Shuffle, from, at, 0.0, None)));
            }
            let b = index_at(pts, hold.t1).max(from);
            let mut g = self.gesture(MotionKind::Pause, b, b, 0.0, None);
            g.direction = Direction::InPlace;
            (g.t0, g.t1, g.x0, g.x1) = (hold.t0, hold.t1, hold.pos.x, hold.pos.x);
            return Some(if ongoing {
                self.pending(|| Some(g))
            } else {
                self.finish(g)
            });
        }
        if r0.closed {
            let a = self.takeoff(h_of, r0, true);
            if self.travel(from, a) >= shuffle {
                return Some(self.finish(self.gesture(MotionKind::Shuffle, from, a, 0.0, None)));
            }
            return None;
        }
        let last = r0.end;
        Some(self.pending(|| {
            (self.travel(from, last) >= shuffle)
                .then(|| self.gesture(MotionKind::Shuffle, from, last, 0.0, None))
        }))
    }

    /// An excursion up from take-off `a`: regions[k] is the U.
    fn arc(&self, a: usize, k: usize, regions: &[Region], h_of: &dyn Fn(usize) -> f32) -> Parsed {
        let up = regions[k];
        let last = self.pts.len() - 1;
        let Some(r2) = regions.get(k + 1).copied() else {
            if !up.closed {
                // Still in the air.
                return Parsed::Step(self.pending(|| self.classify_arc(a, last)));
            }
            // Lifted in the air.
            return match self.classify_arc(a, last) {
                None => Parsed::Ground(k),
                Some(g) => Parsed::Step(self.finish(g)),
            };
        };
        let landing = match r2.label {
            Label::Ground => self.landing(h_of, r2),
            _ => Some(r2.start),
        };
        let Some(b) = landing else {
            self.more();
            return Parsed::Step(self.pending(|| self.classify_arc(a, last)));
        };
        // Nothing about this gesture is final before the pen is far enough
        // past its landing: name it only then (or when asked).
        let final_at = self.pts[b].s + self.sz(self.p.final_after);
        if !self.ended && self.pen_s < final_at {
            self.check_at.set(self.check_at.get().min(final_at));
            return Parsed::Step(self.pending(|| self.classify_arc(a, b)));
        }
        // Walk or tiptoe is decided only when neither a stomp's V nor more
        // points can change the answer (the shapes' fit is the costly part).
        let Some(arc) = self.sized_arc(a, b) else {
            return Parsed::Ground(k);
        };
        // A V straight out of a walk-like landing makes it a stomp.
        let dip = match r2.label {
            Label::Down => Some(k + 1),
            _ => regions
                .get(k + 2)
                .filter(|r| r.label == Label::Down)
                .filter(|r| self.pts[r.start].s - self.pts[b].s < self.sz(self.p.final_after))
                .map(|_| k + 2),
        };
        if let Some(d) = dip {
            match self.walk_like_into(&arc, regions[d]) {
                Some(true) => return Parsed::Step(self.stomp(arc, d, regions, h_of)),
                Some(false) => {}
                None => {
                    self.more();
                    return Parsed::Step(self.pending(|| Some(self.pointed_or_not(arc))));
                }
            }
        }
        Parsed::Step(self.finish(self.pointed_or_not(arc)))
    }

    /// Whether an arc landing straight in the V `v` is walk-like, its
    /// length measured as a stomp's, from take-off to the V's far side: the
    /// V takes part of a stomp's length, and its arc alone may rise as
    /// steeply as a hop's. None while the pen is still in the V and the
    /// answer may yet change.
    fn walk_like_into(&self, arc: &Gesture, v: Region) -> Option<bool> {
        use MotionKind::*;
        match arc.kind {
            Walk => return Some(true),
            Hop | Jump => {}
            _ => return Some(false),
        }
        let l = (self.pts[v.end].pos.x - arc.x0).abs();
        let walk_like = arc.height < self.p.tall * l && l <= self.sz(self.p.leap);
        (walk_like || v.closed).then_some(walk_like)
    }

    /// A walk-like arc landing in the V of regions[d].
    fn stomp(
        &self,
        arc: Gesture,
        d: usize,
        regions: &[Region],
        h_of: &dyn Fn(usize) -> f32,
    ) -> Step {
        let last = self.pts.len() - 1;
        let end = regions.get(d + 1).and_then(|r| self.landing(h_of, *r));
        let b = match end {
            Some(b) => b,
            None if self.ended && !self.came_up(arc.b, last) => return self.finish(arc),
            None if self.ended => last,
            None => {
                self.more();
                return self.pending(|| {
                    let mut g = arc;
                    g.kind = MotionKind::Stomp;
                    Some(g)
                });
            }
        };
        let (dip, _) = features::deepest(self.pts, arc.b, b);
        let mut g = self.gesture(MotionKind::Stomp, arc.a, b, arc.height, None);
        g.direction = arc.direction;
        g.apex = arc.apex;
        g.dip = dip;
        self.finish(g)
    }

    /// A V on its own from take-off `a`: regions[k] is the D.
    fn stomp_in_place(
        &self,
        a: usize,
        k: usize,
        regions: &[Region],
        h_of: &dyn Fn(usize) -> f32,
    ) -> Parsed {
        let last = self.pts.len() - 1;
        let b = match regions.get(k + 1).and_then(|r| self.landing(h_of, *r)) {
            Some(b) => b,
            // A stroke that ends down there without coming back up has
            // landed low (a wandering baseline): no V.
            None if self.ended && !self.came_up(a, last) => return Parsed::Ground(k),
            None if self.ended => last,
            None => {
                self.more();
                return Parsed::Step(self.pending(|| Some(self.v(a, last))));
            }
        };
        Parsed::Step(self.finish(self.v(a, b)))
    }

    /// Whether the pen came back up out of the dip in pts[a..=b] by at least
    /// half its depth: a V goes down and back up.
    fn came_up(&self, a: usize, b: usize) -> bool {
        let (depth, i) = features::deepest(self.pts, a, b);
        let rise = self.pts[i].pos.y - self.pts[b].pos.y;
        rise >= 0.5 * depth
    }

    fn v(&self, a: usize, b: usize) -> Gesture {
        let mut g = self.gesture(MotionKind::StompInPlace, a, b, 0.0, None);
        g.direction = Direction::InPlace;
        g.dip = features::deepest(self.pts, a, b).0;
        g
    }

    /// Names an arc from `a` to `b` by its sizes, or None for an arc too
    /// small to be a gesture.
    fn classify_arc(&self, a: usize, b: usize) -> Option<Gesture> {
        self.sized_arc(a, b).map(|g| self.pointed_or_not(g))
    }

    /// A walk that is pointed is a tiptoe.
    fn pointed_or_not(&self, mut g: Gesture) -> Gesture {
        let l = (g.x1 - g.x0).abs();
        if g.kind == MotionKind::Walk && l <= self.sz(self.p.tiptoe) && self.pointed(&g) {
            g.kind = MotionKind::Tiptoe;
        }
        g
    }

    /// Names an arc by its sizes and loops, as [`classify_arc`]
    /// (Self::classify_arc) does, but a tiptoe is still a walk here.
    fn sized_arc(&self, a: usize, b: usize) -> Option<Gesture> {
        use MotionKind::*;
        let p = self.p;
        let pts = self.pts;
        let l = (pts[b].pos.x - pts[a].pos.x).abs();
        let (h, apex) = features::apex(pts, a, b);
        let turn = features::turning(pts, a, b, self.sz(p.turn_scale));
        let in_place = l < self.sz(p.in_place);
        let loops = features::loops(&turn)
            .and_then(|l| self.enclosing(a, &turn, l))
            .or_else(|| in_place.then(|| self.wound(a, b, &turn)).flatten());
        let kind = if let Some(Loops { clockwise, .. }) = loops {
            // The loop's sense is the way the body turns (gestures.md).
            if clockwise == (self.facing == Facing::Right) {
                FrontFlip
            } else {
                BackFlip
            }
        } else if in_place {
            if h < self.sz(p.spike) {
                return None;
            }
            JumpInPlace
        } else if h >= p.tall * l {
            if l <= self.sz(p.jump) { Hop } else { Jump }
        } else if l > self.sz(p.leap) {
            Leap
        } else {
            Walk
        };
        let mut g = self.gesture(kind, a, b, h, loops);
        g.apex = apex;
        if in_place && kind != FrontFlip && kind != BackFlip || kind == JumpInPlace {
            g.direction = Direction::InPlace;
        }
        if loops.is_some() && in_place {
            g.direction = Direction::InPlace;
        }
        Some(g)
    }

    /// A pointed arc (a tiptoe) is two near-straight strokes meeting at the
    /// apex: it is explained better by two lines than by a rounded arc,
    /// the whole arc from take-off to landing (`shape`, its tremor fitted)
    /// and its crown alone (`crown`), weighed together (a weighted
    /// geometric mean of the two ratios of costs): the one judges the arc
    /// whole, the other holds where the arc's feet were found a little
    /// off. Where the shapes leave it open, the pen's pace over the arc's
    /// middle and the arc's proportions weigh in (`Params::pointed`): a
    /// hand slows at a corner, and a tiptoe's step is short and steep, a
    /// walk's long and low.
    fn pointed(&self, g: &Gesture) -> bool {
        let (a, b) = (g.a, g.b);
        let Some((pointed, rounded)) = shape::costs(self.pts, a, b) else {
            return false;
        };
        let whole = pointed / rounded.max(1e-6);
        let p = self.p;
        let crown = |tremor| {
            crown::costs(self.pts, a, b, p.crown, tremor)
                .map_or(whole, |(wedge, cap)| wedge / cap.max(1e-6))
        };
        let (top, top_still) = (crown(false), crown(true));
        let middle =
            shape::middle_pace(self.pts, a, b, p.middle, MIDDLE_SIDE).unwrap_or(p.middle_ref);
        let evidence = p.pointed_whole * whole.ln()
            + p.crown_still * top_still.ln()
            + (1.0 - p.pointed_whole - p.crown_still) * top.ln()
            - p.middle_weight * (middle - p.middle_ref);
        let l = (g.x1 - g.x0).abs().max(1e-3);
        let steep = (g.height.max(1e-3) / l / p.steep_ref).ln();
        let short = (l / self.h / p.short_ref).ln();
        evidence < p.pointed.ln() + p.steep_weight * steep - p.short_weight * short
    }

    /// A loop found by its turning is one where some stretch that turns a
    /// full turn encloses area, roundly: that stretch is the loop's window
    /// (`loop_window`). Tremor adds turning to a spike's tip (and a
    /// flicked spike's strokes cross), but a spike encloses next to
    /// nothing.
    fn enclosing(&self, a: usize, turn: &[f32], l: Loops) -> Option<Loops> {
        let bars = (self.p.loop_area * self.h * self.h, self.p.loop_round);
        let amount = std::f32::consts::TAU * (1.0 - features::SHORT_OF_A_TURN);
        let window = loop_window::roundest(self.pts, a, turn, l.clockwise, amount, bars)
            .or_else(|| self.wide_loop(a, turn, l.clockwise))?;
        Some(Loops { window, ..l })
    }

    /// A flip in place whose loop turns the pen short of a full turn (a
    /// tilted loop entered and left at an angle from the strokes up and
    /// down) is found by the turning about its centre instead: the centre
    /// of the stretch that turns most, the path winding about it a full
    /// turn over a window that encloses area roundly (`loop_window`, on
    /// the winding). The strokes up and down wind next to nothing about a
    /// centre above them.
    fn wound(&self, a: usize, b: usize, turn: &[f32]) -> Option<Loops> {
        let (span, _, (i, j)) = features::widest_turn(turn);
        if span < LOOP_CANDIDATE * std::f32::consts::TAU {
            return None;
        }
        let centre = features::centroid(self.pts, a + i, a + j);
        let wind = features::winding(self.pts, a, b, centre);
        let l = features::loops(&wind)?;
        let bars = (WOUND_AREA * self.h * self.h, WOUND_ROUND);
        let amount = std::f32::consts::TAU * (1.0 - features::SHORT_OF_A_TURN);
        let window = loop_window::roundest(self.pts, a, &wind, l.clockwise, amount, bars)
            .or_else(|| self.wide_loop(a, &wind, l.clockwise))?;
        Some(Loops { window, ..l })
    }

    /// A loop that encloses more than a spike ever does need not be round
    /// (`WIDE_LOOP_AREA`).
    fn wide_loop(&self, a: usize, turn: &[f32], clockwise: bool) -> Option<(usize, usize)> {
        let amount = std::f32::consts::TAU * (1.0 - features::SHORT_OF_A_TURN);
        let bars = (WIDE_LOOP_AREA * self.h * self.h, WIDE_LOOP_ROUND);
        loop_window::roundest(self.pts, a, turn, clockwise, amount, bars)
    }

    fn gesture(
        &self,
        kind: MotionKind,
        a: usize,
        b: usize,
        height: f32,
        loops: Option<Loops>,
    ) -> Gesture {
        let pts = self.pts;
        let travel = pts[b].pos.x - pts[a].pos.x;
        let direction = if travel * self.facing.sign() >= 0.0 {
            Direction::Forward
        } else {
            Direction::Backward
        };
        Gesture {
            kind,
            direction,
            a,
            b,
            t0: pts[a].t,
            t1: pts[b].t,
            x0: pts[a].pos.x,
            x1: pts[b].pos.x,
            height,
            dip: 0.0,
            loops: loops.map_or(0, |l| l.count),
            apex: a,
            loop_window: loops.map(|l| (a + l.window.0, a + l.window.1)),
            base: pts[b].pos.y,
        }
    }

    /// Final once the pen has gone far enough past the landing, or lifted.
    fn finish(&self, g: Gesture) -> Step {
        let final_at = self.pts[g.b].s + self.sz(self.p.final_after);
        if self.ended || self.pen_s >= final_at {
            Step::Final(g)
        } else {
            self.check_at.set(self.check_at.get().min(final_at));
            self.pending(|| Some(g))
        }
    }

    /// The touch-down where an excursion comes back to ground region `r`:
    /// the lowest point of the descent once the pen has gone `settle` H
    /// past it without coming lower. A tremor's pause in the descent is no
    /// touch-down, nor is the first point below the baseline: a trembling
    /// pen crosses it a few px before it bottoms out.
    fn landing(&self, h_of: &dyn Fn(usize) -> f32, r: Region) -> Option<usize> {
        if r.label != Label::Ground {
            return None;
        }
        if h_of(r.start) < 0.0 {
            return self.rise_out(h_of, r);
        }
        self.settled(h_of, r, 1.0)
    }

    /// Where the pen, coming up out of a dip, is back on the ground: the
    /// first point at the baseline, or the highest point of the rise once
    /// the pen has gone `settle` H past it without coming higher.
    fn rise_out(&self, h_of: &dyn Fn(usize) -> f32, r: Region) -> Option<usize> {
        self.settled(h_of, r, -1.0)
    }

    /// The end of a descent (`sign` 1) or a rise (−1) into ground region
    /// `r`, as [`landing`](Self::landing) and [`rise_out`](Self::rise_out)
    /// define it; None until the pen has gone far enough to tell.
    fn settled(&self, h_of: &dyn Fn(usize) -> f32, r: Region, sign: f32) -> Option<usize> {
        let (touch, settle) = (self.sz(self.p.touch), self.sz(self.p.settle));
        let slack = self.sz(SETTLE_SLACK);
        let h = |i: usize| sign * h_of(i);
        let mut low = r.start;
        let cross = sign < 0.0;
        for i in r.start..=r.end {
            if cross && h(i) <= 0.0 {
                let better = i > r.start && h(i - 1).abs() < h(i).abs();
                return Some(if better { i - 1 } else { i });
            }
            // A pen held still at its lowest point has landed there,
            // whatever it does after the hold (a V out of a pause digs
            // lower than the landing).
            if h(low) < touch && self.held_between(self.pts[low].t, self.pts[i].t) {
                return Some(low);
            }
            if h(i) < h(low) - slack {
                low = i;
            }
            if h(low) < touch && self.pts[i].s - self.pts[low].s >= settle {
                return Some(low);
            }
        }
        // A pen held still after its lowest point has settled there, though
        // it draws no more path.
        let t_low = self.pts[low].t;
        let held = self
            .ongoing_hold
            .iter()
            .chain(self.holds)
            .any(|h| h.t1 > t_low);
        (r.closed || self.ended || held).then_some(low)
    }

    /// Whether a hold ends after `t0` and begins before `t1`.
    fn held_between(&self, t0: f64, t1: f64) -> bool {
        self.ongoing_hold
            .iter()
            .chain(self.holds)
            .any(|h| h.t1 > t0 && h.t0 < t1)
    }

    /// The take-off from ground region `r` into what follows: going back
    /// from the region's end, the first point at or below the baseline (or
    /// above it, before a dip), or else the lowest point once `settle` H
    /// further back comes no lower.
    fn takeoff(&self, h_of: &dyn Fn(usize) -> f32, r: Region, rising: bool) -> usize {
        let settle = self.sz(self.p.settle);
        let sign = if rising { 1.0 } else { -1.0 };
        let h = |i: usize| sign * h_of(i);
        let mut low = r.end;
        for i in (r.start..=r.end).rev() {
            if h(i) <= 0.0 {
                return i;
            }
            if h(i) < h(low) {
                low = i;
            }
            if self.pts[low].s - self.pts[i].s >= settle {
                break;
            }
        }
        low
    }
}

enum Parsed {
    Step(Step),
    /// Region i is too small to be a gesture: read it as ground.
    Ground(usize),
}

/// Joins neighbouring regions of one label.
fn merge(regions: Vec<Region>) -> Vec<Region> {
    let mut out: Vec<Region> = Vec::with_capacity(regions.len());
    for r in regions {
        if let Some(last) = out.last_mut()
            && last.label == r.label
        {
            last.end = r.end;
            last.closed = r.closed;
            last.touch |= r.touch;
            last.peak = if r.label == Label::Down {
                last.peak.min(r.peak)
            } else {
                last.peak.max(r.peak)
            };
            continue;
        }
        out.push(r);
    }
    out
}

/// The centre of a gesture's first loop: its x, and its height above the
/// gesture's baseline.
pub(crate) fn loop_centre(pts: &[Point], g: &Gesture) -> Option<Vec2> {
    g.loop_window.map(|(i, j)| {
        let c = features::centroid(pts, i, j);
        Vec2::new(c.x, features::above(pts[g.a].pos, pts[g.b].pos, c))
    })
}
