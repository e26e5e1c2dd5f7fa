//! Motion doodles drawn like a hand, every gesture of `gestures.md`, with
//! the truth of what was drawn.
//!
//! Each gesture is built as an ideal path in a *local frame*: `u` along the
//! way of travel from its take-off, `v` up from its baseline. The frame is
//! mirrored for travel toward −x, set on the ground at the pen's place,
//! leaned by a [`Slant`], and handed to a [`Pen`], which times and samples
//! it. The truth is taken from the ideal path (the touch-downs after the
//! slant, the heights before it), so a reader is judged against what the
//! person meant, not against their tremor.
//!
//! Sizes are drawn *well inside* each class of `gestures.md` (a doodle
//! drawn well inside a class must never be misread).

use super::hand::{Hand, Pen, Rng, Slant};
use super::quirks::Quirks;
use doodle_sketch::{Direction, Facing, MotionKind, Stroke};
use glam::Vec2;
use std::f32::consts::{PI, TAU};

/// One gesture to draw, its sizes in canvas px (multiples of H chosen by
/// [`Gesture::random`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gesture {
    pub kind: MotionKind,
    pub direction: Direction,
    /// L: along the ground from take-off to landing.
    pub length: f32,
    /// h: the apex above the baseline (for flips, the top of the loop).
    pub height: f32,
    /// A stomp's dip below the baseline.
    pub dip: f32,
    /// Loops of a flip.
    pub loops: u32,
    /// Loop radius of a flip.
    pub radius: f32,
    /// How long a pause holds, s.
    pub hold: f64,
    /// How far the landing lies above the take-off, px (a baseline that
    /// wanders off the ground line; negative: below). The whole gesture is
    /// sheared vertically to reach it, so its heights over its own chord
    /// are unchanged.
    pub rise: f32,
    /// The gesture leans the way of travel by this many px per px above its
    /// baseline (negative: back); its touch-downs stay put.
    pub lean: f32,
    /// A flip's loop as an ellipse: its axes' ratio (1: a circle; the area
    /// kept) and the tilt of its axes, radians.
    pub loop_aspect: f32,
    pub loop_tilt: f32,
    /// A jump in place drawn fast: the down stroke crosses the up stroke,
    /// landing this many px behind the take-off (0: a plain spike).
    pub cross: f32,
    /// A stomp in place drawn after an arc: the pen first runs this far
    /// along the ground (too short for a shuffle), so that the V is not the
    /// arc's own. Its take-off is at the end of the run. A fall runs this
    /// far along the top before it goes over the edge, and takes off there.
    pub lead: f32,
    /// Over terrain ([`crate::scene`]): a hop, jump or leap between two
    /// levels, drawn through `rise` itself with its apex `height` above the
    /// higher end (terrain.md), not sheared.
    pub between: bool,
}

/// What a gesture is, as the reader should read it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GestureTruth {
    pub kind: MotionKind,
    pub direction: Direction,
    /// Sketch times of take-off and landing touch-downs.
    pub t0: f64,
    pub t1: f64,
    /// x of take-off and landing.
    pub x0: f32,
    pub x1: f32,
    /// Apex above the baseline; 0 for shuffle, stomp_in_place and pause.
    pub height: f32,
    /// A stomp's dip below the baseline (0 otherwise).
    pub dip: f32,
    pub loops: u32,
    /// Where the apex was drawn (canvas px).
    pub apex: Vec2,
    /// Where a flip's loop was centred (canvas px).
    pub loop_centre: Option<Vec2>,
}

impl GestureTruth {
    pub fn distance(&self) -> f32 {
        (self.x1 - self.x0).abs()
    }
}

/// A whole doodle to draw.
#[derive(Clone, Debug, PartialEq)]
pub struct DoodleSpec {
    /// The character's standing height H, px.
    pub h: f32,
    pub facing: Facing,
    /// Where the pen first touches the ground.
    pub start: Vec2,
    /// Sketch time of the first sample.
    pub t0: f64,
    pub gestures: Vec<Gesture>,
    pub hand: Hand,
    /// Italic shear and baseline drift of the whole doodle.
    pub shear: f32,
    pub drift: f32,
    /// After which gestures the pen lifts and comes down again at the same
    /// place, the lift lasting `lift_time` s (a pause in the truth).
    pub lifts: Vec<usize>,
    pub lift_time: f64,
}

/// A drawn doodle: its strokes and the truth, one entry per gesture.
#[derive(Clone, Debug, PartialEq)]
pub struct Doodle {
    pub strokes: Vec<Stroke>,
    pub truth: Vec<GestureTruth>,
}

/// The bow c of the path v(s) = rise·s + 4c·s(1 − s) whose highest point
/// is `top` (above its start, ≥ max(0, rise)): found by bisection, the top
/// growing with c.
fn bow_for(rise: f32, top: f32) -> f32 {
    let peak = |c: f32| {
        let s = if c > 0.0 {
            (0.5 + rise / (8.0 * c)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        rise * s + 4.0 * c * s * (1.0 - s)
    };
    let (mut lo, mut hi) = (0.0f32, 4.0 * (rise.abs() + top.abs()) + 1.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if peak(mid) < top { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}

/// The kinds with the directions they may be drawn in: every gesture of the
/// vocabulary on level ground, forward and backward where it travels. A
/// fall needs an edge to fall from, so it is drawn only in terrain scenes
/// ([`crate::scene`]).
pub fn vocabulary() -> Vec<(MotionKind, Direction)> {
    let dirs = [Direction::Forward, Direction::Backward, Direction::InPlace];
    MotionKind::ALL
        .into_iter()
        .filter(|k| *k != MotionKind::Fall)
        .flat_map(|k| dirs.into_iter().map(move |d| (k, d)))
        .filter(|(k, d)| k.allows(*d))
        .collect()
}

impl Gesture {
    /// A gesture of `kind` and `direction` sized well inside its class of
    /// `gestures.md` for a character of height `h`.
    pub fn random(kind: MotionKind, direction: Direction, h: f32, rng: &mut Rng) -> Gesture {
        use MotionKind::*;
        let mut g = Gesture {
            kind,
            direction,
            length: 0.0,
            height: 0.0,
            dip: 0.0,
            loops: 0,
            radius: 0.0,
            hold: 0.0,
            rise: 0.0,
            lean: 0.0,
            loop_aspect: 1.0,
            loop_tilt: 0.0,
            cross: 0.0,
            lead: 0.0,
            between: false,
        };
        let in_place = direction == Direction::InPlace;
        match kind {
            // Walk-like arcs rise at least 0.1 H: lower, they would stand
            // within 0.1 H of the baseline, where a shuffle is drawn.
            Walk => {
                g.length = h * rng.range(0.35, 0.95);
                g.height = (g.length * rng.range(0.15, 0.4)).max(0.12 * h);
            }
            Tiptoe => {
                g.length = h * rng.range(0.3, 0.6);
                g.height = (g.length * rng.range(0.25, 0.5)).max(0.12 * h);
            }
            Stomp => {
                g.length = h * rng.range(0.45, 0.95);
                g.height = (g.length * rng.range(0.15, 0.4)).max(0.12 * h);
                g.dip = h * rng.range(0.13, 0.22);
            }
            Shuffle => g.length = h * rng.range(0.45, 1.2),
            Hop => {
                g.length = h * rng.range(0.25, 0.5);
                g.height = g.length * rng.range(0.85, 1.4);
            }
            Jump => {
                g.length = h * rng.range(0.75, 1.4);
                g.height = g.length * rng.range(0.75, 1.1);
            }
            Leap => {
                g.length = h * rng.range(1.4, 2.2);
                g.height = g.length * rng.range(0.2, 0.42);
            }
            FrontFlip | BackFlip => {
                g.length = if in_place {
                    h * rng.range(0.0, 0.1)
                } else {
                    h * rng.range(0.8, 1.5)
                };
                g.height = h * rng.range(0.85, 1.3);
                g.radius = h * rng.range(0.15, 0.24);
                g.loops = if rng.chance(0.2) { 2 } else { 1 };
            }
            JumpInPlace => {
                g.length = h * rng.range(0.0, 0.1);
                g.height = h * rng.range(0.45, 0.9);
            }
            StompInPlace => {
                g.length = h * rng.range(0.03, 0.1);
                g.dip = h * rng.range(0.13, 0.22);
            }
            Pause => g.hold = rng.range(0.4, 0.8) as f64,
            // Off an edge: a run along the top, then down (the drop is the
            // terrain's: `rise`, set by the scene).
            Fall => g.length = h * rng.range(0.5, 0.9),
        }
        g
    }

    /// The ideal path in the local frame (u along travel, v up), from
    /// (0, 0) to (L, 0), as dense points; a flip's loop centre too.
    fn local_path(&self, loop_left_turn: bool, rng: &mut Rng) -> (Vec<Vec2>, Option<Vec2>) {
        use MotionKind::*;
        let (l, h) = (self.length, self.height);
        let n = ((l + 2.0 * h + 2.0 * self.dip) as usize).clamp(8, 4000);
        let along = |f: &dyn Fn(f32) -> Vec2| (0..=n).map(|i| f(i as f32 / n as f32)).collect();
        match self.kind {
            // A rounded low arc: half a sine.
            Walk => (along(&|s| Vec2::new(l * s, h * (PI * s).sin())), None),
            // A pointed arc: two slightly bowed lines meeting at a corner.
            Tiptoe => (
                along(&|s| {
                    let a = 1.0 - (2.0 * s - 1.0).abs();
                    Vec2::new(l * s, h * a * (1.0 + 0.15 * (1.0 - a)))
                }),
                None,
            ),
            // A walk arc landing in a small V below the baseline.
            Stomp => {
                let w = (self.dip * 0.35).max(2.0);
                let arc = l - 2.0 * w;
                let mut pts: Vec<Vec2> = along(&|s| Vec2::new(arc * s, h * (PI * s).sin()));
                let m = (self.dip as usize).max(6);
                for i in 1..=m {
                    let s = i as f32 / m as f32;
                    pts.push(Vec2::new(arc + w * s, -self.dip * s));
                }
                for i in 1..=m {
                    let s = i as f32 / m as f32;
                    pts.push(Vec2::new(arc + w + w * s, -self.dip * (1.0 - s)));
                }
                (pts, None)
            }
            // Along the ground, with the small waver of a hand.
            Shuffle => {
                let (a, ph) = (rng.range(0.5, 2.0), rng.range(0.0, TAU));
                (
                    along(&|s| Vec2::new(l * s, a * (TAU * 1.5 * s + ph).sin() * (PI * s).sin())),
                    None,
                )
            }
            Hop | Jump | Leap if self.between => {
                let c = bow_for(self.rise, self.rise.max(0.0) + h);
                let v = |s: f32| self.rise * s + 4.0 * c * s * (1.0 - s);
                (along(&|s| Vec2::new(l * s, v(s))), None)
            }
            // Tall and long arcs: parabolas.
            Hop | Jump | Leap => (along(&|s| Vec2::new(l * s, 4.0 * h * s * (1.0 - s))), None),
            JumpInPlace if self.cross > 0.0 => (self.crossed_spike(), None),
            JumpInPlace => (
                vec![Vec2::ZERO, Vec2::new(l * 0.5, h), Vec2::new(l, 0.0)],
                None,
            ),
            StompInPlace => {
                let r = self.lead;
                let mut v = vec![Vec2::ZERO];
                if r > 0.0 {
                    v.push(Vec2::new(r, 0.0));
                }
                v.extend([Vec2::new(r + l * 0.5, -self.dip), Vec2::new(r + l, 0.0)]);
                (v, None)
            }
            Pause => (vec![Vec2::ZERO], None),
            FrontFlip | BackFlip => self.flip_path(loop_left_turn, n),
            // Along the top for `lead`, over the edge, then down as a thrown
            // ball falls, to `rise` (negative) at the end. It is drawn with
            // its drop, so [`Gesture::wander`] leaves it be.
            Fall => {
                let run = self.lead.clamp(0.0, l);
                let mut v = vec![Vec2::ZERO];
                v.extend(along(&|s| {
                    let u = run + (l - run) * s;
                    Vec2::new(u, self.rise * s * s)
                }));
                (v, None)
            }
        }
    }

    /// Leans the path by `lean` and shears it vertically so that it lands
    /// `rise` above its take-off: both keep every height over the chord.
    fn wander(&self, path: &mut [Vec2], centre: &mut Option<Vec2>) {
        if (self.lean == 0.0 && self.rise == 0.0) || self.kind == MotionKind::Fall || self.between {
            return;
        }
        let n = path.len();
        let u_end = path.last().map_or(0.0, |p| p.x);
        let lean = self.lean;
        let rise = self.rise;
        // In place (no length to shear along): by the pen's progress.
        let frac = |i: usize, p: Vec2| {
            if u_end.abs() >= 1.0 {
                p.x / u_end
            } else {
                i as f32 / (n.max(2) - 1) as f32
            }
        };
        for (i, p) in path.iter_mut().enumerate() {
            p.x += lean * p.y;
            p.y += rise * frac(i, *p);
        }
        if let Some(c) = centre {
            c.x += lean * c.y;
            c.y += rise * frac(n / 2, *c);
        }
    }

    /// A spike flicked up and down: the up stroke leans forward, the pen
    /// turns over a small round tip and comes down across the up stroke to
    /// land `cross` behind the take-off.
    fn crossed_spike(&self) -> Vec<Vec2> {
        let (h, e) = (self.height, self.cross);
        let lean = self.length.max(0.3 * e);
        let tip_r = (0.06 * h).max(2.0);
        let top = Vec2::new(lean, h - tip_r);
        let mut pts = vec![Vec2::ZERO, top];
        // Over the tip: half a turn and a little, clockwise in (u, v).
        for i in 1..=12 {
            let a = PI - PI * 1.1 * i as f32 / 12.0;
            pts.push(top + Vec2::new(tip_r, 0.0) + tip_r * Vec2::new(a.cos(), a.sin()));
        }
        pts.push(Vec2::new(-e, 0.0));
        pts
    }

    /// An arc with `loops` loops at its apex. The loop sits on top of the
    /// arc when it turns left (counter-clockwise in u, v) and hangs below
    /// the apex when it turns right; `height` is the loop's top either way.
    fn flip_path(&self, left_turn: bool, n: usize) -> (Vec<Vec2>, Option<Vec2>) {
        let (l, r) = (self.length, self.radius);
        let arc_top = if left_turn {
            self.height - 2.0 * r
        } else {
            self.height
        };
        let arc = |s: f32| Vec2::new(l * s, 4.0 * arc_top * s * (1.0 - s));
        let mut pts: Vec<Vec2> = (0..=n / 2).map(|i| arc(i as f32 / n as f32)).collect();
        let apex = arc(0.5);
        // The tangent at the apex is +u; the loop starts and ends there.
        let side = if left_turn { 1.0 } else { -1.0 };
        // An ellipse of the circle's area, its axes tilted; it starts and
        // ends at the apex, so its centre sits off the apex along the
        // tilted minor axis.
        let (ax, ay) = (r * self.loop_aspect.sqrt(), r / self.loop_aspect.sqrt());
        let tilt = Vec2::from_angle(self.loop_tilt);
        let centre = apex + tilt.rotate(Vec2::new(0.0, side * ay));
        let steps = (TAU * r).max(24.0) as usize * self.loops as usize;
        let creep = 0.25 * r; // each turn moves on a little, as drawn
        for i in 1..=steps {
            let phi = TAU * self.loops as f32 * i as f32 / steps as f32;
            let c = centre + Vec2::new(creep * phi / TAU, 0.0);
            pts.push(c + tilt.rotate(Vec2::new(ax * phi.sin(), -side * ay * phi.cos())));
        }
        let shift = Vec2::new(creep * self.loops as f32, 0.0);
        // Down from where the loop ended to the landing at (L, 0).
        pts.extend((n / 2..=n).map(|i| {
            let s = i as f32 / n as f32;
            arc(s) + shift * (2.0 - 2.0 * s)
        }));
        let centre_mid = centre + shift * 0.5;
        (pts, Some(centre_mid))
    }
}

/// Whether `kind`'s loop turns clockwise on screen for a character facing
/// `facing` (`gestures.md`, Loops and flips).
pub fn flip_is_clockwise(kind: MotionKind, facing: Facing) -> bool {
    (kind == MotionKind::FrontFlip) == (facing == Facing::Right)
}

/// Draws a doodle with its truth.
pub fn draw(spec: &DoodleSpec, rng: &mut Rng) -> Doodle {
    draw_with(spec, Quirks::NONE, rng)
}

/// Draws a doodle with its truth, the pen with `quirks`.
pub fn draw_with(spec: &DoodleSpec, quirks: Quirks, rng: &mut Rng) -> Doodle {
    let mut strokes = Vec::new();
    let mut truth = Vec::new();
    let slant = Slant {
        origin: spec.start,
        shear: spec.shear,
        drift: spec.drift,
    };
    let mut pen = Pen::new(spec.hand, rng.fork()).with_quirks(quirks);
    let mut t = spec.t0;
    // The pen's place on the ideal (unslanted) ground.
    let mut at = spec.start;
    pen.point(slant.apply(at));
    // Marks of each gesture: (take-off mark, landing mark), filled in when
    // the stroke is finished and the marks have times.
    let mut pending: Vec<(GestureTruth, usize, usize)> = Vec::new();
    let finish = |pen: Pen,
                  pending: &mut Vec<(GestureTruth, usize, usize)>,
                  strokes: &mut Vec<Stroke>,
                  truth: &mut Vec<GestureTruth>,
                  t: f64|
     -> f64 {
        let (stroke, times) = pen.finish(t);
        let end = stroke.end().unwrap_or(t);
        for (mut g, a, b) in pending.drain(..) {
            g.t0 = times[a];
            g.t1 = times[b];
            truth.push(g);
        }
        strokes.push(stroke);
        end
    };
    for (i, g) in spec.gestures.iter().enumerate() {
        let travel = match g.direction {
            Direction::Backward => -spec.facing.sign(),
            _ => spec.facing.sign(),
        };
        let mirrored = travel < 0.0;
        let clockwise = flip_is_clockwise(g.kind, spec.facing);
        // Clockwise on screen is clockwise in (u, v) seen normally; the
        // mirror for −x travel flips it.
        let left_turn = !clockwise ^ mirrored;
        let (mut local, mut centre) = g.local_path(left_turn, rng);
        // The apex and a flip's height (its loop's top) as meant, over the
        // gesture's own chord, before it leans and wanders.
        let (apex_at, top) =
            local.iter().enumerate().fold(
                (0, 0.0f32),
                |b, (i, p)| if p.y > b.1 { (i, p.y) } else { b },
            );
        g.wander(&mut local, &mut centre);
        let to_world = |p: Vec2| at + Vec2::new(travel * p.x, -p.y);
        let start_mark = pen.mark();
        if g.kind == MotionKind::Pause {
            // Held still: the mark above is the pen's arrival; it rests a
            // hair further on, so the landing mark comes after the hold.
            pen.point(slant.apply(at) + Vec2::new(0.3 * travel, 0.0));
            pen.hold(g.hold);
        }
        for p in local.iter().skip(1) {
            pen.line_to(slant.apply(to_world(*p)), 1.0);
        }
        let end_mark = pen.mark();
        let end = to_world(*local.last().unwrap_or(&Vec2::ZERO));
        let apex_local = local[apex_at];
        let flip = matches!(g.kind, MotionKind::FrontFlip | MotionKind::BackFlip);
        let flat = matches!(
            g.kind,
            MotionKind::Shuffle | MotionKind::StompInPlace | MotionKind::Pause
        );
        // A stomp in place takes off where its lead along the ground ends.
        let x0 = slant.apply(to_world(Vec2::new(g.lead, 0.0))).x;
        let x1 = slant.apply(end).x;
        pending.push((
            GestureTruth {
                kind: g.kind,
                direction: g.direction,
                t0: 0.0,
                t1: 0.0,
                x0,
                x1,
                height: match (flat, flip) {
                    (true, _) => 0.0,
                    (false, true) => top,
                    (false, false) => g.height,
                },
                dip: g.dip,
                loops: g.loops,
                apex: slant.apply(to_world(apex_local)),
                loop_centre: centre.map(|c| slant.apply(to_world(c))),
            },
            start_mark,
            end_mark,
        ));
        at = end;
        if spec.lifts.contains(&i) && i + 1 < spec.gestures.len() {
            let fresh = Pen::new(spec.hand, rng.fork()).with_quirks(quirks);
            let done = std::mem::replace(&mut pen, fresh);
            let end_t = finish(done, &mut pending, &mut strokes, &mut truth, t);
            // The lift is a pause at the place the pen left.
            let x = slant.apply(at).x;
            truth.push(GestureTruth {
                kind: MotionKind::Pause,
                direction: Direction::InPlace,
                t0: end_t,
                t1: end_t + spec.lift_time,
                x0: x,
                x1: x,
                height: 0.0,
                dip: 0.0,
                loops: 0,
                apex: slant.apply(at),
                loop_centre: None,
            });
            t = end_t + spec.lift_time;
            pen.point(slant.apply(at));
        }
    }
    finish(pen, &mut pending, &mut strokes, &mut truth, t);
    Doodle { strokes, truth }
}

/// Settings for random doodles: the ranges a corpus varies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variety {
    pub h: (f32, f32),
    /// Pen speed in multiples of H per second.
    pub speed: (f32, f32),
    /// Tremor and wobble scale, px.
    pub unsteadiness: f32,
    /// Largest italic shear and baseline drift.
    pub shear: f32,
    pub drift: f32,
    /// Chance of a pen lift after a gesture.
    pub lift_chance: f64,
}

impl Default for Variety {
    fn default() -> Self {
        Variety {
            h: (100.0, 240.0),
            speed: (2.5, 6.0),
            unsteadiness: 1.0,
            shear: 0.15,
            drift: 0.02,
            lift_chance: 0.0,
        }
    }
}

/// Whether `b` may follow `a` in a doodle and still be read as drawn: two
/// straight lines along the ground, or two holds, run into one; and a V
/// drawn straight out of an arc's landing is that arc's stomp, so a stomp in
/// place follows only what ends on the ground without coming down into it.
pub fn may_follow(a: MotionKind, b: MotionKind) -> bool {
    use MotionKind::*;
    match (a, b) {
        (Shuffle, Shuffle) | (Pause, Pause) => false,
        (_, StompInPlace) => matches!(a, Shuffle | Pause | Stomp | StompInPlace),
        _ => true,
    }
}

/// A random doodle spec of the given gestures for a character of height in
/// `variety.h`, facing `facing`, starting at `start` on the ground.
pub fn spec_for(
    gestures: &[(MotionKind, Direction)],
    facing: Facing,
    start: Vec2,
    t0: f64,
    variety: &Variety,
    rng: &mut Rng,
) -> DoodleSpec {
    let h = rng.range(variety.h.0, variety.h.1);
    let speed = (variety.speed.0 * h, variety.speed.1 * h);
    let hand = Hand::varied(rng, speed, variety.unsteadiness);
    let gestures: Vec<Gesture> = gestures
        .iter()
        .map(|&(k, d)| Gesture::random(k, d, h, rng))
        .collect();
    let lifts = (0..gestures.len())
        .filter(|_| rng.chance(variety.lift_chance))
        .collect();
    DoodleSpec {
        h,
        facing,
        start: start + Vec2::new(0.0, rng.range(-0.03, 0.03) * h),
        t0,
        gestures,
        hand,
        shear: rng.range(-variety.shear, variety.shear),
        drift: rng.range(-variety.drift, variety.drift),
        lifts,
        lift_time: rng.range(0.3, 0.7) as f64,
    }
}

/// A random sequence of `n` gestures from the whole vocabulary, in legal
/// directions, no two that would run into one.
pub fn random_sequence(n: usize, rng: &mut Rng) -> Vec<(MotionKind, Direction)> {
    let vocab = vocabulary();
    let mut out: Vec<(MotionKind, Direction)> = Vec::with_capacity(n);
    while out.len() < n {
        let next = vocab[rng.below(vocab.len())];
        if out.last().is_none_or(|last| may_follow(last.0, next.0)) {
            out.push(next);
        }
    }
    out
}

/// One case of the segmenter's corpus: seed `seed` draws either one gesture
/// of the vocabulary (`single`, cycling through it by seed) or a mixed
/// sequence of 1 to 8, for a random H from 100 to 240 and facing, starting
/// at x = 2000 on a ground line at y = 600, with a pen lift now and then.
pub fn corpus_case(seed: u64, single: bool) -> (DoodleSpec, Doodle) {
    let mut rng = Rng::new(seed);
    let facing = if rng.chance(0.5) {
        Facing::Right
    } else {
        Facing::Left
    };
    let seq = if single {
        let vocab = vocabulary();
        vec![vocab[seed as usize % vocab.len()]]
    } else {
        let n = 1 + rng.below(8);
        random_sequence(n, &mut rng)
    };
    let variety = Variety {
        lift_chance: if single { 0.0 } else { 0.05 },
        ..Variety::default()
    };
    let spec = spec_for(
        &seq,
        facing,
        Vec2::new(2000.0, 600.0),
        1.0,
        &variety,
        &mut rng,
    );
    let drawn = draw(&spec, &mut rng);
    (spec, drawn)
}

/// A minute of doodling for the benchmarks: mixed gestures in one stroke
/// for the built-in character's H, cut at 60 s (about 7,200 samples).
pub fn minute_doodle() -> Stroke {
    let mut rng = Rng::new(2024);
    let seq = random_sequence(400, &mut rng);
    let variety = Variety {
        h: (160.0, 160.0),
        speed: (2.0, 3.0),
        ..Variety::default()
    };
    let spec = spec_for(
        &seq,
        Facing::Right,
        Vec2::new(200.0, 600.0),
        0.0,
        &variety,
        &mut rng,
    );
    let drawn = draw(&spec, &mut rng);
    let points = drawn.strokes[0]
        .points
        .iter()
        .copied()
        .take_while(|s| s.t <= 60.0)
        .collect();
    Stroke::new(points)
}
