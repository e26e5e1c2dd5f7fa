//! The figure's ideal geometry in the body frame, and the shapes a hand
//! draws for each link and detail.

use super::{CharacterSpec, Detail, DrawnJoints, Item, Proportions};
use crate::hand::{Pen, Rng};
use doodle_sketch::Link;
use glam::Vec2;
use std::f32::consts::{PI, TAU};

/// The figure's ideal geometry, in the body frame (units of H before
/// scaling), and its mapping onto the canvas.
pub(super) struct Figure {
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
    pub(super) fn new(spec: &CharacterSpec) -> Figure {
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

    pub(super) fn truth(&self) -> DrawnJoints {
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
    pub(super) fn trace(&self, item: Item, pen: &mut Pen, rng: &mut Rng) {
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
