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
//! The truth's joints follow the reader's definitions (`docs/skeleton.md`): a
//! joint where two links meet, the toe at the toe end of the foot on the
//! sole line, `head` the top of the head.

mod builtin;
mod figure;

pub use builtin::draw_builtin;

use super::hand::{Hand, Pen, Rng};
use doodle_sketch::{Facing, Link, Links, Stroke};
use figure::Figure;
use glam::Vec2;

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
pub(super) enum Item {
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
