//! Terrain scenes drawn with their truth (`docs/terrain.md`): ramps of 10°
//! to 30°, stairs with risers of 0.05 to 0.2 H, platforms 0.3 to 1 H up,
//! and a doodle across them by any hand of [`hands`].
//!
//! The scene is laid out in *travel coordinates*: u along the way the
//! character faces from the doodle's start, v up from the ground line. Each
//! gesture takes off on the surface and lands on the surface `length`
//! further on; the truth follows terrain.md's rules by construction:
//!
//! - a ground kind is drawn only where a foot can walk: its chord at most
//!   35° and its ends at most 0.2 H apart across a step face (the hand's
//!   arc sheared onto the chord, so its height over the chord is kept);
//! - elsewhere a hop, jump or leap is drawn between the two levels, its apex
//!   the class's height above the higher end ([`Gesture::between`]);
//! - off an edge, a fall: a short run along the top (shorter than a
//!   shuffle), over the edge, and down at least 0.2 H.

use super::doodle::{self, Doodle, DoodleSpec, Gesture};
use super::hand::Rng;
use super::hands::{self, Style};
use super::quirks::Quirks;
use doodle_sketch::{Direction, Facing, MotionKind, Sample, Sketch, Stroke};
use glam::Vec2;

/// The three layouts of the held-out set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    Ramp,
    Stairs,
    Platform,
}

impl Layout {
    pub const ALL: [Layout; 3] = [Layout::Ramp, Layout::Stairs, Layout::Platform];

    pub fn name(self) -> &'static str {
        match self {
            Layout::Ramp => "ramp",
            Layout::Stairs => "stairs",
            Layout::Platform => "platform",
        }
    }
}

/// One terrain scene: the world, the doodle across it and its truth.
#[derive(Clone, Debug)]
pub struct Scene {
    pub layout: Layout,
    pub h: f32,
    pub facing: Facing,
    /// The ground line's y, canvas px.
    pub ground: f32,
    pub terrain: Vec<Stroke>,
    pub spec: DoodleSpec,
    pub drawn: Doodle,
}

impl Scene {
    /// The scene as a sketch file holds it: the built-in character, the
    /// ground line, the terrain and the doodle.
    pub fn sketch(&self) -> Sketch {
        Sketch {
            ground: self.ground,
            terrain: self.terrain.clone(),
            motion: self.drawn.strokes.clone(),
            ..Sketch::default()
        }
    }
}

/// Where the doodle starts (x) and the ground line (y), canvas px.
const START: Vec2 = Vec2::new(200.0, 600.0);

/// A landing is kept at least this many H from a step face, so that the
/// surface it lands on is never in doubt.
const FACE_CLEAR: f32 = 0.12;

/// The world is drawn this many H wider than the doodle on either side, as
/// a person draws the ground past where the character goes.
const WIDER: f32 = 1.0;

/// The most a foot walks up or down across a step face, H (terrain.md).
const MAX_STEP: f32 = 0.2;

/// The world in travel coordinates: pieces (u, v) of polylines, and the u
/// of every step face.
#[derive(Clone, Debug, Default)]
struct World {
    strokes: Vec<Vec<Vec2>>,
    faces: Vec<f32>,
    /// Where the world ends, u.
    end: f32,
}

impl World {
    /// The top-most surface at u (the ground line at v = 0 under all).
    fn top(&self, u: f32) -> f32 {
        let mut best = 0.0f32;
        for s in &self.strokes {
            for w in s.windows(2) {
                let (a, b) = if w[0].x <= w[1].x {
                    (w[0], w[1])
                } else {
                    (w[1], w[0])
                };
                if u < a.x || u > b.x {
                    continue;
                }
                let v = if b.x - a.x < 1e-3 {
                    a.y.max(b.y)
                } else {
                    a.y + (b.y - a.y) * (u - a.x) / (b.x - a.x)
                };
                best = best.max(v);
            }
        }
        best
    }

    /// The nearest step face to u, and how far it is.
    fn face_near(&self, u: f32) -> Option<(f32, f32)> {
        self.faces
            .iter()
            .map(|&f| (f, (f - u).abs()))
            .min_by(|a, b| a.1.total_cmp(&b.1))
    }

    fn faces_between(&self, a: f32, b: f32) -> bool {
        self.faces.iter().any(|&f| f > a.min(b) && f < a.max(b))
    }

    /// Whether a foot can walk from a to b (terrain.md).
    fn walkable(&self, a: f32, b: f32, h: f32) -> bool {
        let dv = self.top(b) - self.top(a);
        let steep = dv.abs() > (b - a).abs() * 35f32.to_radians().tan();
        let climbs = dv.abs() > MAX_STEP * h && self.faces_between(a, b);
        !(steep || climbs)
    }
}

fn ramp(rng: &mut Rng, h: f32) -> World {
    let mut pts = vec![Vec2::new(-WIDER * h, 0.0)];
    let mut u = h * rng.range(0.6, 1.2);
    pts.push(Vec2::new(u, 0.0));
    let up = rng.range(10.0, 30.0).to_radians().tan();
    let run = h * rng.range(2.0, 3.5);
    u += run;
    let top = run * up;
    pts.push(Vec2::new(u, top));
    u += h * rng.range(1.0, 2.0);
    pts.push(Vec2::new(u, top));
    if rng.chance(0.5) {
        let down = rng.range(10.0, 30.0).to_radians().tan();
        let run = (top / down).min(h * 3.5);
        u += run;
        pts.push(Vec2::new(u, (top - run * down).max(0.0)));
    }
    u += 2.0 * h;
    pts.push(Vec2::new(u + WIDER * h, pts.last().unwrap().y));
    World {
        strokes: vec![pts],
        faces: Vec::new(),
        end: u,
    }
}

fn stairs(rng: &mut Rng, h: f32) -> World {
    let n = 3 + rng.below(3);
    let riser = h * rng.range(0.05, 0.2);
    let tread = h * rng.range(0.6, 1.0);
    let down = rng.chance(0.5);
    let mut v = if down { riser * n as f32 } else { 0.0 };
    let mut u = h * rng.range(0.8, 1.4);
    let mut pts = vec![Vec2::new(-WIDER * h, v), Vec2::new(u, v)];
    let mut faces = Vec::new();
    for _ in 0..n {
        v += if down { -riser } else { riser };
        faces.push(u);
        pts.push(Vec2::new(u, v));
        u += tread;
        pts.push(Vec2::new(u, v));
    }
    u += 1.5 * h;
    pts.push(Vec2::new(u + WIDER * h, v));
    World {
        strokes: vec![pts],
        faces,
        end: u,
    }
}

fn platform(rng: &mut Rng, h: f32) -> World {
    let at = h * rng.range(1.2, 2.0);
    let width = h * rng.range(2.0, 3.0);
    let up = h * rng.range(0.3, 1.0);
    World {
        strokes: vec![vec![Vec2::new(at, up), Vec2::new(at + width, up)]],
        faces: vec![at, at + width],
        end: at + width + 2.5 * h,
    }
}

/// The ground kinds and the rest a scene draws where the ground is level
/// enough (flips and the in-place kinds too, away from faces).
const ON_GROUND: [MotionKind; 12] = {
    use MotionKind::*;
    [
        Walk,
        Walk,
        Walk,
        Tiptoe,
        Stomp,
        Shuffle,
        Hop,
        Jump,
        Leap,
        Pause,
        FrontFlip,
        JumpInPlace,
    ]
};

/// A scene of `layout` drawn by `style`'s hand from `seed`.
pub fn case(style: Style, layout: Layout, seed: u64) -> Scene {
    let mut rng = Rng::new(seed ^ ((style as u64 + 1) << 52) ^ ((layout as u64 + 1) << 44));
    let facing = if rng.chance(0.5) {
        Facing::Right
    } else {
        Facing::Left
    };
    let hp = style.params();
    let h = rng.range(hp.h.0, hp.h.1);
    let world = match layout {
        Layout::Ramp => ramp(&mut rng, h),
        Layout::Stairs => stairs(&mut rng, h),
        Layout::Platform => platform(&mut rng, h),
    };
    // One scene in four is drawn backward (the character facing away from
    // where it goes), decided apart so the forward scenes stay as drawn.
    let backward = Rng::new(seed ^ BACKWARD_SALT).chance(0.25);
    let way = Way {
        facing,
        x0: START.x,
        backward,
    };
    drawn(style, layout, world, h, way, &mut rng)
}

/// Mixed into a scene's seed to decide whether it is drawn backward.
const BACKWARD_SALT: u64 = 0xBAC4_3A4D;

/// A scene for `sketches/`: the built-in character's H (160 px), facing
/// right, a clean hand, across a 1280 px canvas from x = 120.
pub fn sample(layout: Layout, seed: u64) -> Scene {
    let mut rng = Rng::new(seed);
    let h = 160.0;
    let mut world = match layout {
        Layout::Ramp => ramp(&mut rng, h),
        Layout::Stairs => stairs(&mut rng, h),
        Layout::Platform => platform(&mut rng, h),
    };
    // What fits the canvas: the world cut at 7.2 H (1150 px) past the start.
    let end = 7.2 * h;
    world.end = world.end.min(end);
    for stroke in &mut world.strokes {
        stroke.retain(|p| p.x <= end + WIDER * h);
    }
    world.faces.retain(|&f| f < end);
    let way = Way {
        facing: Facing::Right,
        x0: 120.0,
        backward: false,
    };
    drawn(Style::Clean, layout, world, h, way, &mut rng)
}

/// Which way a scene goes: the way it travels across the canvas (the
/// character's facing when drawn forward), from which x, and whether the
/// character faces away from it (backward gestures).
#[derive(Clone, Copy, Debug)]
struct Way {
    facing: Facing,
    x0: f32,
    backward: bool,
}

fn drawn(
    style: Style,
    layout: Layout,
    world: World,
    h: f32,
    Way {
        facing,
        x0,
        backward,
    }: Way,
    rng: &mut Rng,
) -> Scene {
    let hp = style.params();
    let rng = &mut *rng;
    let mut gestures = plan(&world, h, &hp, rng);
    // The way the doodle goes across the canvas.
    let sign = facing.sign();
    // Backward: every travelling gesture goes the other way from the way
    // the character faces, so it faces away from where the doodle goes.
    let facing = if backward {
        for g in &mut gestures {
            if g.direction == Direction::Forward {
                g.direction = Direction::Backward;
            }
        }
        facing.flipped()
    } else {
        facing
    };
    let variety = doodle::Variety {
        h: (h, h),
        speed: match hp.speed {
            hands::Speed::PerH(lo, hi) => (lo, hi),
            hands::Speed::Px(..) => (1.0, 1.0),
        },
        unsteadiness: hp.unsteadiness,
        shear: 0.0,
        drift: 0.0,
        lift_chance: 0.0,
    };
    let y = START.y - world.top(0.0);
    let start = Vec2::new(if sign > 0.0 { x0 } else { x0 + world.end }, y);
    let seq: Vec<(MotionKind, Direction)> =
        gestures.iter().map(|g| (g.kind, g.direction)).collect();
    let mut spec = doodle::spec_for(&seq, facing, start, 2.0, &variety, rng);
    spec.start = start;
    spec.gestures = gestures;
    if let hands::Speed::Px(lo, hi) = hp.speed {
        spec.hand.speed = rng.range(lo, hi);
    }
    spec.hand.rate = hp.rate.0 + (hp.rate.1 - hp.rate.0) * rng.unit();
    let quirks = Quirks {
        swing_period: (hp.quirks.swing_period.0 * h, hp.quirks.swing_period.1 * h),
        ..hp.quirks
    };
    let drawn = doodle::draw_with(&spec, quirks, rng);
    let to_canvas = |p: Vec2| Vec2::new(start.x + sign * p.x, START.y - p.y);
    // The world is drawn first, from t = 0, a stroke a second.
    let terrain = world
        .strokes
        .iter()
        .enumerate()
        .map(|(i, s)| drawn_stroke(s, i as f64 * 0.5, to_canvas))
        .collect();
    Scene {
        layout,
        h,
        facing,
        ground: START.y,
        terrain,
        spec,
        drawn,
    }
}

/// A terrain stroke drawn along its polyline every 4 px, in 0.4 s.
fn drawn_stroke(pts: &[Vec2], t0: f64, to_canvas: impl Fn(Vec2) -> Vec2) -> Stroke {
    let mut out: Vec<Vec2> = vec![to_canvas(pts[0])];
    for w in pts.windows(2) {
        let (a, b) = (to_canvas(w[0]), to_canvas(w[1]));
        let n = (a.distance(b) / 4.0).ceil().max(1.0) as usize;
        out.extend((1..=n).map(|i| a.lerp(b, i as f32 / n as f32)));
    }
    let n = out.len().max(2) - 1;
    Stroke::new(
        out.iter()
            .enumerate()
            .map(|(i, p)| Sample::new(p.x, p.y, t0 + 0.4 * i as f64 / n as f64))
            .collect(),
    )
}

/// The gestures across the world, each landing on the surface.
fn plan(world: &World, h: f32, hp: &hands::HandParams, rng: &mut Rng) -> Vec<Gesture> {
    let mut out: Vec<Gesture> = Vec::new();
    let mut u = 0.0f32;
    // The pen's height off the surface, px (the hand's wander).
    let mut off = 0.0f32;
    let fwd = Direction::Forward;
    while u < world.end - 2.5 * h && out.len() < 12 {
        let kind = ON_GROUND[rng.below(ON_GROUND.len())];
        if out
            .last()
            .is_some_and(|g| !doodle::may_follow(g.kind, kind))
        {
            continue;
        }
        let in_place = matches!(kind, MotionKind::Pause | MotionKind::JumpInPlace);
        let dir = if in_place { Direction::InPlace } else { fwd };
        let mut g = Gesture::random(kind, dir, h, rng);
        styled(&mut g, hp, h, rng);
        let mut land = u + g.length;
        // Keep landings off step faces: move on past a face just ahead.
        if let Some((f, d)) = world.face_near(land)
            && d < FACE_CLEAR * h
        {
            land = f + FACE_CLEAR * h;
        }
        if in_place {
            // Only away from faces, on level enough ground.
            if world.face_near(u).is_some_and(|(_, d)| d < 0.3 * h) {
                continue;
            }
            g.rise = world.top(u + g.length) - world.top(u);
            wander(&mut g, hp, h, &mut off, rng);
            out.push(g);
            u += g.length;
            continue;
        }
        let drop = world.top(u) - world.top(land);
        if world.walkable(u, land, h) {
            g.length = land - u;
            hands::keep_in_class(&mut g, h);
            let land = u + g.length;
            if world
                .face_near(land)
                .is_some_and(|(_, d)| d < FACE_CLEAR * h)
                || !world.walkable(u, land, h)
            {
                continue;
            }
            g.rise = world.top(land) - world.top(u);
            wander(&mut g, hp, h, &mut off, rng);
            out.push(g);
            u = land;
            continue;
        }
        // The ground changes level ahead: off an edge, a fall when the
        // edge is close enough for a run shorter than a shuffle.
        let edge = world.faces.iter().copied().find(|&f| f > u);
        if drop > MAX_STEP * h
            && let Some(edge) = edge
            && edge - u <= 0.22 * h
            && rng.chance(0.6)
        {
            let mut fall = Gesture::random(MotionKind::Fall, fwd, h, rng);
            fall.lead = (edge - u).max(0.02 * h);
            fall.length = fall.lead + h * rng.range(0.3, 0.7);
            fall.rise = world.top(u + fall.length) - world.top(u);
            if fall.rise <= -MAX_STEP * h
                && world
                    .face_near(u + fall.length)
                    .is_none_or(|(_, d)| d >= FACE_CLEAR * h)
            {
                wander(&mut fall, hp, h, &mut off, rng);
                out.push(fall);
                u += fall.length;
                continue;
            }
        }
        // Or walk up to the edge first, to fall from it.
        if drop > MAX_STEP * h
            && let Some(edge) = edge
            && rng.chance(0.5)
        {
            let lead = h * rng.range(0.05, 0.2);
            let mut walk = Gesture::random(MotionKind::Walk, fwd, h, rng);
            walk.length = edge - lead - u;
            if (0.35 * h..=0.95 * h).contains(&walk.length) {
                walk.height = walk.height.min(0.4 * walk.length).max(0.12 * h);
                walk.rise = 0.0;
                wander(&mut walk, hp, h, &mut off, rng);
                out.push(walk);
                u += walk.length;
                continue;
            }
        }
        // A hop, jump or leap between the levels.
        let airborne = [MotionKind::Hop, MotionKind::Jump, MotionKind::Leap];
        let kind = airborne[rng.below(3)];
        let mut g = Gesture::random(kind, fwd, h, rng);
        styled(&mut g, hp, h, rng);
        let land = u + g.length;
        if world
            .face_near(land)
            .is_some_and(|(_, d)| d < FACE_CLEAR * h)
        {
            continue;
        }
        // Where it lands where a foot could have walked, it is drawn as on
        // the ground, sheared onto its chord.
        g.between = !world.walkable(u, land, h);
        g.rise = world.top(land) - world.top(u);
        wander(&mut g, hp, h, &mut off, rng);
        out.push(g);
        u = land;
    }
    out
}

/// The hand's wander off the surface (as [`hands`] draws it off the ground
/// line): each landing up to `wander` H above or below the surface, the
/// gesture sheared to reach it. The clean hand does not wander.
fn wander(g: &mut Gesture, hp: &hands::HandParams, h: f32, off: &mut f32, rng: &mut Rng) {
    if hp.wander <= 0.0 || g.kind == MotionKind::Pause {
        return;
    }
    let max = hp.wander * h;
    let next = (*off + rng.range(-max, max) * 5.0 / 6.0).clamp(-max, max);
    g.rise += next - *off;
    *off = next;
}

/// The hand's stretch of a gesture, kept in its class (as [`hands`] does
/// for a doodle on level ground; the hand's own wander is left out, the
/// terrain gives each gesture its rise).
fn styled(g: &mut Gesture, hp: &hands::HandParams, h: f32, rng: &mut Rng) {
    let sx = 1.0 + rng.range(-hp.stretch.0, hp.stretch.0);
    let sy = 1.0 + rng.range(-hp.stretch.1, hp.stretch.1);
    g.length *= sx;
    g.height *= sy;
    g.dip *= sy;
    hands::keep_in_class(g, h);
}
