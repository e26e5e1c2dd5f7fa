//! Seven-link characters drawn like a hand, with the truth of what was
//! drawn: which stroke is which link, the details and what they sit on, the
//! height, the facing, and the joints.
//!
//! The figure is built in a *body frame* in units of its height: `x` the
//! way it faces, `y` up, the origin on the ground under the ankle. Each link
//! is drawn as a person would: the head a closed oval, the torso an
//! elongated oval or a thin, line-ish loop, each limb a thin loop or a single
//! stroke, the foot a flat loop (a shoe) or a stroke pointing the way the
//! character faces. Loops start anywhere, run either way and overshoot or
//! fall a little short of closing; a [`Pen`] times and samples every stroke
//! with a hand's tremor and wobble. The figure is then mirrored to its
//! facing, scaled so the top of the head is `height` above the soles, and
//! set on the canvas.
//!
//! The truth's joints follow the reader's definitions (`skeleton.md`): a
//! joint where two links meet, the toe at the toe end of the foot on the
//! sole line, `head` the top of the head.

use super::hand::{Hand, Pen, Rng};
use crate::sketch::{Facing, Link, Links, Sketch, Stroke};
use glam::Vec2;
use std::f32::consts::{PI, TAU};

/// The number of drawing orders of seven links.
pub const ORDERS: usize = 5040;

/// The `index`-th permutation of the seven links (any of [`ORDERS`];
/// taken modulo it), by its Lehmer code.
pub fn order_from_index(index: usize) -> [Link; 7] {
    let mut left: Vec<Link> = Link::ALL.to_vec();
    let mut i = index % ORDERS;
    let mut out = [Link::Head; 7];
    for (k, slot) in out.iter_mut().enumerate() {
        let base = 7 - k;
        *slot = left.remove(i % base);
        i /= base;
    }
    out
}

/// Which details are drawn.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Details {
    /// Spiky hair over the top of the head.
    pub hair: bool,
    /// A small loop at the wrist.
    pub hand: bool,
    /// A hat with a brim on the head.
    pub hat: bool,
    /// A bump on the side of the head the character faces.
    pub nose: bool,
}

impl Details {
    pub const NONE: Details = Details {
        hair: false,
        hand: false,
        hat: false,
        nose: false,
    };
    pub const ALL: Details = Details {
        hair: true,
        hand: true,
        hat: true,
        nose: true,
    };

    /// Each detail with probability `p`.
    pub fn random(rng: &mut Rng, p: f64) -> Details {
        Details {
            hair: rng.chance(p),
            hand: rng.chance(p),
            hat: rng.chance(p),
            nose: rng.chance(p),
        }
    }

    fn kinds(self) -> Vec<Detail> {
        [
            (self.hair, Detail::Hair),
            (self.hand, Detail::Hand),
            (self.hat, Detail::Hat),
            (self.nose, Detail::Nose),
        ]
        .into_iter()
        .filter_map(|(on, d)| on.then_some(d))
        .collect()
    }
}

/// One detail stroke.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Detail {
    Hair,
    Hand,
    Hat,
    Nose,
}

impl Detail {
    /// The link it is drawn on.
    pub const fn link(self) -> Link {
        match self {
            Detail::Hand => Link::LowerArm,
            Detail::Hair | Detail::Hat | Detail::Nose => Link::Head,
        }
    }
}

/// Sizes in units of the figure's height before it is scaled (the figure
/// is then scaled so that its head's top is at `height`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Proportions {
    /// Toe ahead of the ankle, and heel behind it.
    pub toe: f32,
    pub heel: f32,
    /// Thickness of a foot drawn as a loop; 0: a single stroke.
    pub foot_thickness: f32,
    pub lower_leg: f32,
    pub upper_leg: f32,
    pub torso: f32,
    /// Width of the torso's loop (small: a line-ish loop).
    pub torso_width: f32,
    /// Where the shoulder is along the torso, from the pelvis (0..1).
    pub shoulder: f32,
    /// Half the head's height, and its width against its height.
    pub head_radius: f32,
    pub head_roundness: f32,
    pub upper_arm: f32,
    pub lower_arm: f32,
    /// Width of each limb's loop (upper arm, lower arm, upper leg, lower
    /// leg); 0: a single stroke.
    pub limb_width: [f32; 4],
}

impl Default for Proportions {
    fn default() -> Self {
        Proportions {
            toe: 0.14,
            heel: 0.03,
            foot_thickness: 0.04,
            lower_leg: 0.235,
            upper_leg: 0.235,
            torso: 0.29,
            torso_width: 0.11,
            shoulder: 0.88,
            head_radius: 0.095,
            head_roundness: 0.9,
            upper_arm: 0.165,
            lower_arm: 0.155,
            limb_width: [0.04; 4],
        }
    }
}

impl Proportions {
    pub fn random(rng: &mut Rng) -> Proportions {
        let limb = |rng: &mut Rng| {
            if rng.chance(0.35) {
                0.0
            } else {
                rng.range(0.03, 0.055)
            }
        };
        Proportions {
            toe: rng.range(0.12, 0.16),
            heel: rng.range(0.02, 0.04),
            foot_thickness: if rng.chance(0.4) {
                0.0
            } else {
                rng.range(0.03, 0.045)
            },
            lower_leg: rng.range(0.21, 0.25),
            upper_leg: rng.range(0.21, 0.25),
            torso: rng.range(0.27, 0.31),
            torso_width: if rng.chance(0.3) {
                rng.range(0.03, 0.05)
            } else {
                rng.range(0.09, 0.14)
            },
            shoulder: rng.range(0.84, 0.92),
            head_radius: rng.range(0.085, 0.1),
            head_roundness: rng.range(0.85, 1.05),
            upper_arm: rng.range(0.15, 0.18),
            lower_arm: rng.range(0.14, 0.17),
            limb_width: [limb(rng), limb(rng), limb(rng), limb(rng)],
        }
    }
}

/// How the figure stands, angles in radians: swings from hanging straight
/// down, positive towards the way it faces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stance {
    /// The torso's lean forward.
    pub lean: f32,
    /// The upper arm's swing from hanging down (±; at least 20° either way
    /// keeps the hand off the body).
    pub arm_swing: f32,
    /// The elbow's bend, forward.
    pub elbow_bend: f32,
    pub leg_swing: f32,
    /// The knee's bend (the lower leg swings back by this much).
    pub knee_bend: f32,
    /// The head's tilt beside the torso's lean.
    pub head_tilt: f32,
}

impl Default for Stance {
    fn default() -> Self {
        Stance {
            lean: 0.05,
            arm_swing: 0.55,
            elbow_bend: 0.3,
            leg_swing: 0.03,
            knee_bend: 0.08,
            head_tilt: 0.0,
        }
    }
}

impl Stance {
    pub fn random(rng: &mut Rng) -> Stance {
        let side = if rng.chance(0.5) { 1.0 } else { -1.0 };
        Stance {
            lean: rng.range(-0.09, 0.17),
            arm_swing: side * rng.range(0.44, 0.96),
            elbow_bend: rng.range(0.0, 0.6),
            leg_swing: rng.range(-0.1, 0.1),
            knee_bend: rng.range(0.0, 0.26),
            head_tilt: rng.range(-0.09, 0.09),
        }
    }
}

/// A character to draw; build with [`CharacterSpec::new`] and its setters
/// or [`CharacterSpec::random`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CharacterSpec {
    /// H: soles to the top of the head, px.
    pub height: f32,
    pub facing: Facing,
    /// The order the links are drawn in; details follow the link they sit
    /// on, somewhere later.
    pub order: [Link; 7],
    pub details: Details,
    pub proportions: Proportions,
    pub stance: Stance,
    /// Canvas position of the ground under the ankle.
    pub at: Vec2,
    /// Sketch time of the first sample.
    pub t0: f64,
    /// Seeds the hand, the loops' starts and the gaps between strokes.
    pub seed: u64,
    /// The hand; `None`: a varied one drawn from the seed.
    pub hand: Option<Hand>,
    /// How loosely the links meet, in units of H: each end of a link is
    /// drawn up to this far along it (short of its joint or past it) and
    /// half as far across. The truth's joints stay where they were meant.
    pub sloppiness: f32,
}

/// The joints as drawn (canvas px), by the reader's definitions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrawnJoints {
    /// The pelvis, where the hips are.
    pub pelvis: Vec2,
    pub hip: Vec2,
    pub knee: Vec2,
    pub ankle: Vec2,
    /// The toe end of the foot, on the sole line.
    pub toe: Vec2,
    pub shoulder: Vec2,
    pub elbow: Vec2,
    pub wrist: Vec2,
    pub neck: Vec2,
    /// The top of the head.
    pub head: Vec2,
}

/// What was drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct CharacterTruth {
    /// The stroke index of each link.
    pub links: Links,
    /// Each detail's stroke index and the link it was drawn on.
    pub details: Vec<(usize, Link)>,
    /// The vertical extent of the seven link strokes as drawn.
    pub height: f32,
    pub facing: Facing,
    pub joints: DrawnJoints,
}

/// A drawn character: its strokes in the order drawn, and the truth.
#[derive(Clone, Debug, PartialEq)]
pub struct DrawnCharacter {
    pub strokes: Vec<Stroke>,
    pub truth: CharacterTruth,
}

/// Ways to draw a character the reader must refuse.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Malformation {
    /// Six links: this one is not drawn (and no details).
    MissingLink(Link),
    /// A second head beside the first, both on the neck.
    TwoHeads,
    /// Every link but the torso, with every detail.
    NoTorso,
    /// Only the first n (< 7) strokes of the drawing.
    TooFewStrokes(usize),
}

/// One stroke to draw.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Item {
    Link(Link),
    Detail(Detail),
    SecondHead,
}

impl CharacterSpec {
    /// A right-facing character of height `height` drawn in the links'
    /// order, no details, typical proportions and stance, standing on
    /// (640, 600).
    pub fn new(height: f32) -> CharacterSpec {
        CharacterSpec {
            height,
            facing: Facing::Right,
            order: Link::ALL,
            details: Details::NONE,
            proportions: Proportions::default(),
            stance: Stance::default(),
            at: Vec2::new(640.0, 600.0),
            t0: 0.0,
            seed: 0,
            hand: None,
            sloppiness: 0.015,
        }
    }

    /// Everything drawn from `rng`: H from 90 to 260 px, either facing, any
    /// order, details half the time, varied proportions and stance,
    /// somewhere on a 1280 × 720 canvas.
    pub fn random(rng: &mut Rng) -> CharacterSpec {
        let height = rng.range(90.0, 260.0);
        let details = if rng.chance(0.5) {
            Details::NONE
        } else {
            Details::random(rng, 0.5)
        };
        CharacterSpec {
            height,
            facing: if rng.chance(0.5) {
                Facing::Right
            } else {
                Facing::Left
            },
            order: order_from_index(rng.below(ORDERS)),
            details,
            proportions: Proportions::random(rng),
            stance: Stance::random(rng),
            at: Vec2::new(rng.range(150.0, 1130.0), rng.range(height + 60.0, 715.0)),
            t0: rng.range(0.0, 5.0) as f64,
            seed: rng.next_u64(),
            hand: None,
            sloppiness: rng.range(0.0, 0.035),
        }
    }

    pub fn facing(mut self, facing: Facing) -> Self {
        self.facing = facing;
        self
    }

    pub fn order(mut self, order: [Link; 7]) -> Self {
        self.order = order;
        self
    }

    /// The `index`-th of the 5040 drawing orders.
    pub fn order_index(self, index: usize) -> Self {
        self.order(order_from_index(index))
    }

    pub fn details(mut self, details: Details) -> Self {
        self.details = details;
        self
    }

    pub fn proportions(mut self, proportions: Proportions) -> Self {
        self.proportions = proportions;
        self
    }

    pub fn stance(mut self, stance: Stance) -> Self {
        self.stance = stance;
        self
    }

    pub fn at(mut self, at: Vec2) -> Self {
        self.at = at;
        self
    }

    pub fn start(mut self, t0: f64) -> Self {
        self.t0 = t0;
        self
    }

    pub fn seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    pub fn hand(mut self, hand: Hand) -> Self {
        self.hand = Some(hand);
        self
    }

    pub fn sloppiness(mut self, sloppiness: f32) -> Self {
        self.sloppiness = sloppiness;
        self
    }

    /// Draws the character.
    pub fn draw(&self) -> DrawnCharacter {
        let mut rng = Rng::new(self.seed);
        let items = self.items(
            &mut rng,
            self.order.iter().map(|&l| Item::Link(l)).collect(),
        );
        let figure = Figure::new(self);
        let strokes = self.draw_items(&figure, &items, &mut rng);
        let index = |pred: &dyn Fn(&Item) -> bool| items.iter().position(pred).unwrap_or(0);
        let links = Links(Link::ALL.map(|l| index(&|i| *i == Item::Link(l))));
        let details = items
            .iter()
            .enumerate()
            .filter_map(|(k, i)| match i {
                Item::Detail(d) => Some((k, d.link())),
                _ => None,
            })
            .collect();
        let (lo, hi) = Link::ALL
            .iter()
            .flat_map(|&l| &strokes[links.get(l)].points)
            .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), s| {
                (lo.min(s.y), hi.max(s.y))
            });
        DrawnCharacter {
            strokes,
            truth: CharacterTruth {
                links,
                details,
                height: hi - lo,
                facing: self.facing,
                joints: figure.truth(),
            },
        }
    }

    /// Draws a character the reader must refuse.
    pub fn draw_malformed(&self, how: Malformation) -> Vec<Stroke> {
        let mut rng = Rng::new(self.seed);
        let links = self.order.iter().map(|&l| Item::Link(l));
        let items = match how {
            Malformation::MissingLink(gone) => links.filter(|&i| i != Item::Link(gone)).collect(),
            Malformation::TwoHeads => {
                let mut v: Vec<Item> = links.collect();
                let at = rng.below(v.len() + 1);
                v.insert(at, Item::SecondHead);
                self.details(Details::NONE).items(&mut rng, v)
            }
            Malformation::NoTorso => self.details(Details::ALL).items(
                &mut rng,
                links.filter(|&i| i != Item::Link(Link::Torso)).collect(),
            ),
            Malformation::TooFewStrokes(n) => links.take(n.min(6)).collect(),
        };
        let mut spec = *self;
        if how == Malformation::TwoHeads {
            // The two heads lean apart, each on the neck.
            spec.stance.head_tilt = 0.5;
        }
        spec.draw_items(&Figure::new(&spec), &items, &mut rng)
    }

    /// `links` with each detail inserted somewhere after the link it sits
    /// on.
    fn items(&self, rng: &mut Rng, mut items: Vec<Item>) -> Vec<Item> {
        let mut rng = rng.fork();
        for d in self.details.kinds() {
            let after = items
                .iter()
                .position(|&i| i == Item::Link(d.link()))
                .map_or(0, |p| p + 1);
            let at = after + rng.below(items.len() - after + 1);
            items.insert(at, Item::Detail(d));
        }
        items
    }

    fn draw_items(&self, figure: &Figure, items: &[Item], rng: &mut Rng) -> Vec<Stroke> {
        let mut hand_rng = rng.fork();
        let hand = self.hand.unwrap_or_else(|| {
            let unsteadiness = hand_rng.range(0.5, 2.0);
            Hand::varied(&mut hand_rng, (350.0, 900.0), unsteadiness)
        });
        let mut t = self.t0;
        let mut strokes = Vec::with_capacity(items.len());
        for &item in items {
            let mut shape_rng = rng.fork();
            let mut pen = Pen::new(hand, rng.fork());
            figure.trace(item, &mut pen, &mut shape_rng);
            let (stroke, _) = pen.finish(t);
            t = stroke.end().unwrap_or(t) + rng.range(0.15, 0.6) as f64;
            strokes.push(stroke);
        }
        strokes
    }
}

/// The figure's ideal geometry, in the body frame (units of H before
/// scaling), and its mapping onto the canvas.
struct Figure {
    p: Proportions,
    /// Foot: heel and toe ends of its centre line, and the ankle.
    heel: Vec2,
    toe: Vec2,
    ankle: Vec2,
    knee: Vec2,
    pelvis: Vec2,
    neck: Vec2,
    shoulder: Vec2,
    elbow: Vec2,
    wrist: Vec2,
    /// The head's up direction (neck to top).
    head_up: Vec2,
    /// Second head's up direction, tilted the other way.
    other_head_up: Vec2,
    /// Canvas = at + (sign·x, −y)·scale.
    at: Vec2,
    sign: f32,
    scale: f32,
    sloppiness: f32,
}

/// Straight down, swung forward by `a`.
fn down(a: f32) -> Vec2 {
    Vec2::new(a.sin(), -a.cos())
}

/// Straight up, leaned forward by `a`.
fn up(a: f32) -> Vec2 {
    Vec2::new(a.sin(), a.cos())
}

impl Figure {
    fn new(spec: &CharacterSpec) -> Figure {
        let (p, s) = (spec.proportions, spec.stance);
        let ankle_height = p.foot_thickness / 2.0;
        let ankle = Vec2::new(0.0, ankle_height);
        let thigh = down(s.leg_swing);
        let shin = down(s.leg_swing - s.knee_bend);
        let knee = ankle - shin * p.lower_leg;
        let pelvis = knee - thigh * p.upper_leg;
        let spine = up(s.lean);
        let neck = pelvis + spine * p.torso;
        let shoulder = pelvis + spine * (p.torso * p.shoulder);
        // Arms swing out at least 20° from the body so the hand is clear of
        // it; the forearm bends forward but not back across the torso.
        let swing = s.arm_swing;
        let forearm = if swing >= 0.0 {
            swing + s.elbow_bend
        } else {
            (swing + s.elbow_bend).min(-0.35)
        };
        let elbow = shoulder + down(swing) * p.upper_arm;
        let wrist = elbow + down(forearm) * p.lower_arm;
        let head_up = up(s.lean + s.head_tilt);
        let other_head_up = up(s.lean - s.head_tilt);
        let top = (neck + head_up * 2.0 * p.head_radius).y;
        Figure {
            p,
            heel: Vec2::new(-p.heel, ankle_height),
            toe: Vec2::new(p.toe, ankle_height),
            ankle,
            knee,
            pelvis,
            neck,
            shoulder,
            elbow,
            wrist,
            head_up,
            other_head_up,
            at: spec.at,
            sign: spec.facing.sign(),
            scale: spec.height / top.max(0.1),
            sloppiness: spec.sloppiness,
        }
    }

    fn canvas(&self, p: Vec2) -> Vec2 {
        self.at + Vec2::new(self.sign * p.x, -p.y) * self.scale
    }

    fn truth(&self) -> DrawnJoints {
        let c = |p| self.canvas(p);
        DrawnJoints {
            pelvis: c(self.pelvis),
            hip: c(self.pelvis),
            knee: c(self.knee),
            ankle: c(self.ankle),
            toe: c(Vec2::new(self.toe.x, 0.0)),
            shoulder: c(self.shoulder),
            elbow: c(self.elbow),
            wrist: c(self.wrist),
            neck: c(self.neck),
            head: c(self.neck + self.head_up * 2.0 * self.p.head_radius),
        }
    }

    /// Puts the path of one stroke into the pen, canvas coordinates.
    fn trace(&self, item: Item, pen: &mut Pen, rng: &mut Rng) {
        let p = &self.p;
        let [ua, la, ul, ll] = p.limb_width;
        let head = |up: Vec2| (self.neck, self.neck + up * 2.0 * p.head_radius);
        let mut loose = |a: Vec2, b: Vec2, s: f32| {
            let along = (b - a).normalize_or(Vec2::X);
            let mut off = || along * rng.range(-s, s) + along.perp() * rng.range(-s, s) * 0.5;
            // A shin stops at the foot: no end goes below the ankle.
            let floor = |p: Vec2| Vec2::new(p.x, p.y.max(self.ankle.y));
            (floor(a + off()), floor(b + off()))
        };
        let s = self.sloppiness;
        let path: Vec<Vec2> = match item {
            Item::Link(Link::Head) => {
                // A head is a closed shape: only where it sits is loose,
                // and only sideways, so the drawn height stays H.
                let (a, b) = head(self.head_up);
                let (a2, _) = loose(a, b, s);
                let shift = Vec2::new(a2.x - a.x, 0.0);
                oval(a + shift, b + shift, p.head_radius * p.head_roundness, rng)
            }
            Item::SecondHead => {
                let (a, b) = head(self.other_head_up);
                oval(a, b, p.head_radius * p.head_roundness, rng)
            }
            Item::Link(Link::Torso) => {
                let (a, b) = loose(self.pelvis, self.neck, s);
                oval(a, b, p.torso_width / 2.0, rng)
            }
            Item::Link(Link::UpperArm) => {
                let (a, b) = loose(self.shoulder, self.elbow, s);
                limb(a, b, ua, rng)
            }
            Item::Link(Link::LowerArm) => {
                let (a, b) = loose(self.elbow, self.wrist, s);
                limb(a, b, la, rng)
            }
            Item::Link(Link::UpperLeg) => {
                let (a, b) = loose(self.pelvis, self.knee, s);
                limb(a, b, ul, rng)
            }
            Item::Link(Link::LowerLeg) => {
                let (a, b) = loose(self.knee, self.ankle, s);
                limb(a, b, ll, rng)
            }
            Item::Link(Link::Foot) => {
                // The sole stays on the ground: a foot is loose along
                // itself, and less, so the shin still meets it near the heel
                // (where it meets mid-foot, no one could tell its facing).
                let (a, b) = loose(self.heel, self.toe, s / 2.0);
                let (a, b) = (Vec2::new(a.x, self.heel.y), Vec2::new(b.x, self.toe.y));
                match p.foot_thickness {
                    t if t > 0.0 => oval(a, b, t / 2.0, rng),
                    _ => line(a, b, rng),
                }
            }
            Item::Detail(Detail::Hair) => self.hair(rng),
            Item::Detail(Detail::Hat) => self.hat(rng),
            Item::Detail(Detail::Nose) => self.nose(rng),
            Item::Detail(Detail::Hand) => {
                let r = rng.range(0.022, 0.032);
                let dir = (self.wrist - self.elbow).normalize_or(Vec2::NEG_Y);
                oval(self.wrist, self.wrist + dir * 2.0 * r, r * 0.9, rng)
            }
        };
        for q in path {
            pen.point(self.canvas(q));
        }
    }

    /// A point on the head's outline at `angle` from straight ahead (body
    /// frame, counter-clockwise: π/2 is the top), pushed out by `out`.
    fn on_head(&self, angle: f32, out: f32) -> Vec2 {
        let r = self.p.head_radius;
        let up = self.head_up;
        let ahead = Vec2::new(up.y, -up.x);
        let centre = self.neck + up * r;
        let w = r * self.p.head_roundness;
        centre + ahead * (angle.cos() * (w + out)) + up * (angle.sin() * (r + out))
    }

    fn hair(&self, rng: &mut Rng) -> Vec<Vec2> {
        let spikes = 5 + rng.below(4);
        let (from, to) = (rng.range(2.4, 2.8), rng.range(0.35, 0.75));
        let r = self.p.head_radius;
        let n = 2 * spikes;
        let corners: Vec<Vec2> = (0..=n)
            .map(|k| {
                let a = from + (to - from) * k as f32 / n as f32;
                let out = if k % 2 == 1 {
                    r * rng.range(0.3, 0.55)
                } else {
                    0.0
                };
                self.on_head(a, out - 0.05 * r)
            })
            .collect();
        polyline(&corners, 0.004)
    }

    fn hat(&self, rng: &mut Rng) -> Vec<Vec2> {
        let r = self.p.head_radius;
        let up = self.head_up;
        let ahead = Vec2::new(up.y, -up.x);
        let base = self.neck + up * (2.0 * r * rng.range(0.82, 0.9));
        let at = |x: f32, y: f32| base + ahead * (x * r) + up * (y * r);
        let (brim, crown, tall) = (
            rng.range(1.2, 1.45),
            rng.range(0.7, 0.85),
            rng.range(0.7, 1.0),
        );
        polyline(
            &[
                at(-brim, 0.0),
                at(brim, 0.0),
                at(crown, 0.05),
                at(crown * 0.95, tall),
                at(-crown * 0.95, tall),
                at(-crown, 0.05),
            ],
            0.004,
        )
    }

    fn nose(&self, rng: &mut Rng) -> Vec<Vec2> {
        let r = self.p.head_radius;
        let a = rng.range(-0.25, 0.15);
        polyline(
            &[
                self.on_head(a + 0.3, -0.02 * r),
                self.on_head(a, r * rng.range(0.3, 0.45)),
                self.on_head(a - 0.25, -0.02 * r),
            ],
            0.003,
        )
    }
}

/// A limb: a thin loop of width `width`, or a single stroke when it is 0.
fn limb(a: Vec2, b: Vec2, width: f32, rng: &mut Rng) -> Vec<Vec2> {
    if width > 0.0 {
        oval(a, b, width / 2.0, rng)
    } else {
        line(a, b, rng)
    }
}

/// A closed oval whose long axis runs from `a` to `b`, `half_width` across:
/// it starts anywhere, runs either way, and ends a little short of or past
/// where it began.
fn oval(a: Vec2, b: Vec2, half_width: f32, rng: &mut Rng) -> Vec<Vec2> {
    let centre = (a + b) / 2.0;
    let along = (b - a) / 2.0;
    let across = along.perp().normalize_or(Vec2::X) * half_width;
    let start = rng.range(0.0, TAU);
    let turn = TAU * rng.range(0.97, 1.12) * if rng.chance(0.5) { 1.0 } else { -1.0 };
    let n = 96;
    (0..=n)
        .map(|k| {
            let t = start + turn * k as f32 / n as f32;
            centre + along * t.cos() + across * t.sin()
        })
        .collect()
}

/// A single stroke from one end to the other, either way, slightly bowed.
fn line(a: Vec2, b: Vec2, rng: &mut Rng) -> Vec<Vec2> {
    let (a, b) = if rng.chance(0.5) { (a, b) } else { (b, a) };
    let bow = (b - a).perp() * rng.range(-0.04, 0.04);
    let n = 32;
    (0..=n)
        .map(|k| {
            let u = k as f32 / n as f32;
            a.lerp(b, u) + bow * (PI * u).sin()
        })
        .collect()
}

/// Straight lines through `corners`, in steps of at most `step`.
fn polyline(corners: &[Vec2], step: f32) -> Vec<Vec2> {
    let mut out = corners.first().copied().into_iter().collect::<Vec<_>>();
    for w in corners.windows(2) {
        let n = (w[0].distance(w[1]) / step).ceil().max(1.0) as usize;
        out.extend((1..=n).map(|k| w[0].lerp(w[1], k as f32 / n as f32)));
    }
    out
}

/// The built-in character's sketch: 160 px tall, its pelvis 80 px above
/// the ground, facing right, standing at 15% of a 1280 × 720 canvas on the
/// ground line at 600, drawn by a hand. `cargo run --example make_builtin`
/// writes it to `assets/builtin-character.ron`.
///
/// The legs are lengthened until the pelvis is at half the height as the
/// reader reads it, and the drawing is then scaled about the sole so that
/// the height reads as exactly 160.
pub fn draw_builtin() -> Sketch {
    use crate::character::{Character, Joint};
    let mut sketch = Sketch::default();
    let at = Vec2::new(0.15 * sketch.canvas.width, sketch.ground);
    let spec = |legs: f32| {
        let p = Proportions {
            lower_leg: legs,
            upper_leg: legs,
            ..Proportions::default()
        };
        CharacterSpec::new(160.0)
            .proportions(p)
            .order([
                Link::Head,
                Link::Torso,
                Link::UpperArm,
                Link::LowerArm,
                Link::UpperLeg,
                Link::LowerLeg,
                Link::Foot,
            ])
            .hand(Hand {
                speed: 520.0,
                ..Hand::default()
            })
            .at(at)
            .seed(2004)
            .draw()
            .strokes
    };
    // The pelvis's share of the height, as read, for legs of length `legs`.
    let share = |strokes: &[Stroke]| {
        Character::infer(strokes, None).map_or(0.5, |c| {
            (c.skeleton.sole() - c.skeleton.rest_joint(Joint::Pelvis).y) / c.height
        })
    };
    // Secant steps on the leg length.
    let (mut a, mut b) = (0.22f32, 0.25f32);
    let (mut fa, mut fb) = (share(&spec(a)) - 0.5, share(&spec(b)) - 0.5);
    for _ in 0..6 {
        if (fb - fa).abs() < 1e-7 {
            break;
        }
        let c = b - fb * (b - a) / (fb - fa);
        (a, fa) = (b, fb);
        b = c.clamp(0.15, 0.35);
        fb = share(&spec(b)) - 0.5;
    }
    let mut strokes = spec(b);
    if let Ok(c) = Character::infer(&strokes, None) {
        let k = 160.0 / c.height;
        let origin = Vec2::new(at.x, c.skeleton.sole());
        for s in &mut strokes {
            for p in &mut s.points {
                let q = origin + (p.pos() - origin) * k;
                (p.x, p.y) = ((q.x * 100.0).round() / 100.0, (q.y * 100.0).round() / 100.0);
            }
        }
    }
    sketch.character = strokes;
    sketch
}
