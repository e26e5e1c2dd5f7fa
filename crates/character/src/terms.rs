//! The terms of a reading's cost: each link's own shape, and each joint's
//! gap, in units of the drawing's height. A term is 0 while the link is
//! clearly fine and reaches 1 where it is doubtful; see [`super::identify`].

use super::error::Doubt;
use super::part::{Scene, nearest_on_segment};
use doodle_sketch::{Link, Links};
use glam::Vec2;

/// A link's ends as the reading orients it: towards the torso, and away.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Ends {
    pub prox: Vec2,
    pub dist: Vec2,
}

/// The seven links of a reading with their ends oriented.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Frame {
    pub links: Links,
    /// The torso's bottom (pelvis) and top (neck) ends.
    pub torso: Ends,
    pub upper_arm: Ends,
    pub lower_arm: Ends,
    pub upper_leg: Ends,
    pub lower_leg: Ends,
}

#[derive(Clone, Copy, Debug)]
pub(super) struct Term {
    pub cost: f32,
    pub link: Link,
    /// The other link of a joint term.
    pub other: Option<Link>,
    pub doubt: Doubt,
}

/// Sums terms; keeps them too when a reading is being explained.
pub(super) struct Tally {
    pub total: f32,
    pub terms: Option<Vec<Term>>,
}

impl Tally {
    pub(super) fn sum() -> Tally {
        Tally {
            total: 0.0,
            terms: None,
        }
    }

    pub(super) fn explain() -> Tally {
        Tally {
            total: 0.0,
            terms: Some(Vec::new()),
        }
    }

    fn add(&mut self, cost: f32, link: Link, doubt: Doubt) {
        self.push(cost, cost, link, None, doubt);
    }

    /// A joint term for a gap of `gap` drawing heights between `link` and
    /// `other`. A small share of the raw gap breaks ties between readings
    /// that are both fine: the tighter fit wins.
    fn gap(&mut self, gap: f32, link: Link, other: Link) {
        let cost = ramp(gap, 0.03, 0.18);
        let score = cost + 0.2 * gap.min(5.0);
        self.push(
            cost,
            score,
            link,
            Some(other),
            Doubt::Detached { from: other },
        );
    }

    fn push(&mut self, cost: f32, score: f32, link: Link, other: Option<Link>, doubt: Doubt) {
        self.total += if score.is_finite() { score } else { 5.0 };
        if let Some(terms) = &mut self.terms {
            terms.push(Term {
                cost,
                link,
                other,
                doubt,
            });
        }
    }
}

/// 0 at `ok`, 1 at `bad`, linear between and beyond (capped at 5; NaN is
/// the worst).
fn ramp(x: f32, ok: f32, bad: f32) -> f32 {
    let r = (x - ok) / (bad - ok);
    if r.is_nan() { 5.0 } else { r.clamp(0.0, 5.0) }
}

pub(super) fn head_shape(t: &mut Tally, scene: &Scene, i: usize) {
    let b = scene.parts[i].obb();
    let l = b.length() / scene.scale;
    t.add(ramp(b.aspect(), 0.55, 0.3), Link::Head, Doubt::NotRound);
    t.add(ramp(l, 0.08, 0.03), Link::Head, Doubt::TooSmall);
    t.add(ramp(l, 0.45, 0.7), Link::Head, Doubt::TooLarge);
}

pub(super) fn torso_shape(t: &mut Tally, scene: &Scene, i: usize) {
    let b = scene.parts[i].obb();
    let l = b.length() / scene.scale;
    t.add(
        ramp(b.aspect(), 0.75, 0.95),
        Link::Torso,
        Doubt::NotElongated,
    );
    // |axis.x| is the sine of the lean from vertical: 45° fine, 70° not.
    t.add(
        ramp(b.axis.x.abs(), 0.71, 0.94),
        Link::Torso,
        Doubt::NotUpright,
    );
    t.add(ramp(l, 0.12, 0.06), Link::Torso, Doubt::TooSmall);
    t.add(ramp(l, 0.7, 0.95), Link::Torso, Doubt::TooLarge);
}

pub(super) fn foot_shape(t: &mut Tally, scene: &Scene, i: usize) {
    let part = &scene.parts[i];
    let b = part.obb();
    let l = b.length() / scene.scale;
    // |axis.y| is the sine of the tilt from horizontal: 30° fine, 55° not.
    t.add(
        ramp(b.axis.y.abs(), 0.5, 0.82),
        Link::Foot,
        Doubt::NotHorizontal,
    );
    t.add(ramp(b.aspect(), 0.7, 0.95), Link::Foot, Doubt::NotElongated);
    t.add(ramp(l, 0.05, 0.02), Link::Foot, Doubt::TooSmall);
    t.add(ramp(l, 0.45, 0.7), Link::Foot, Doubt::TooLarge);
    let above = (scene.bottom - part.max_y) / scene.scale;
    t.add(ramp(above, 0.04, 0.15), Link::Foot, Doubt::NotLowest);
}

pub(super) fn limb_shape(t: &mut Tally, scene: &Scene, i: usize, link: Link) {
    let b = scene.parts[i].obb();
    let l = b.length() / scene.scale;
    t.add(ramp(b.aspect(), 0.55, 0.85), link, Doubt::NotElongated);
    t.add(ramp(l, 0.07, 0.03), link, Doubt::TooSmall);
    t.add(ramp(l, 0.5, 0.8), link, Doubt::TooLarge);
}

/// The torso's ends: the one nearer the head's centre is its top.
pub(super) fn torso_ends(scene: &Scene, torso: usize, head: usize) -> Ends {
    let [a, b] = scene.parts[torso].obb().ends();
    let c = scene.parts[head].obb().centre;
    if a.distance_squared(c) < b.distance_squared(c) {
        Ends { prox: b, dist: a }
    } else {
        Ends { prox: a, dist: b }
    }
}

/// Where the head's outline meets the way to the torso's top: the head's
/// reach from its centre towards `top`.
pub(crate) fn head_base(scene: &Scene, head: usize, top: Vec2) -> Vec2 {
    let c = scene.parts[head].obb().centre;
    let dir = (top - c).normalize_or(Vec2::Y);
    c + dir * scene.parts[head].reach(c, dir)
}

pub(super) fn neck_terms(t: &mut Tally, scene: &Scene, head: usize, torso: Ends) {
    let s = scene.scale;
    let top = torso.dist;
    let c = scene.parts[head].obb().centre;
    let base = head_base(scene, head, top);
    // Signed along the centre line, so a head drawn over the torso's top
    // and one floating above it both count their distance.
    let gap = (top.distance(c) - base.distance(c)).abs() / s;
    t.gap(gap, Link::Head, Link::Torso);
    t.add(
        ramp((c.y - top.y) / s, 0.0, 0.1),
        Link::Head,
        Doubt::NotOnTop,
    );
}

/// The two orientations of a stroke's centre line.
fn both_ways(scene: &Scene, i: usize) -> [Ends; 2] {
    let [a, b] = scene.parts[i].obb().ends();
    [Ends { prox: a, dist: b }, Ends { prox: b, dist: a }]
}

/// Raw gaps (px) of a leg chain: hip, knee, ankle.
fn leg_gaps(scene: &Scene, torso: Ends, ul: Ends, ll: Ends, foot: usize) -> [f32; 3] {
    let [a, b] = scene.parts[foot].obb().ends();
    let (on_foot, _) = nearest_on_segment(ll.dist, a, b);
    [
        ul.prox.distance(torso.prox),
        ul.dist.distance(ll.prox),
        ll.dist.distance(on_foot),
    ]
}

/// Raw gaps (px) of an arm chain: shoulder, elbow. The shoulder is on the
/// torso's centre line or its outline, in its upper half: distance from the
/// line beyond the torso's half width counts, and so does distance along
/// it below the middle.
fn arm_gaps(torso: (Ends, f32), ua: Ends, la: Ends) -> [f32; 2] {
    let (ends, half_width) = torso;
    let (q, s) = nearest_on_segment(ua.prox, ends.prox, ends.dist);
    let across = (ua.prox.distance(q) - half_width).max(0.0);
    let below = (0.5 - s).max(0.0) * ends.prox.distance(ends.dist);
    [across + below, ua.dist.distance(la.prox)]
}

/// The orientation of a chain's two strokes with the smallest summed gap.
fn orient<const N: usize>(
    scene: &Scene,
    upper: usize,
    lower: usize,
    gaps: impl Fn(Ends, Ends) -> [f32; N],
) -> (Ends, Ends, [f32; N]) {
    let (ups, lows) = (both_ways(scene, upper), both_ways(scene, lower));
    let mut best = (f32::INFINITY, ups[0], lows[0], gaps(ups[0], lows[0]));
    for u in ups {
        for l in lows {
            let g = gaps(u, l);
            let sum: f32 = g.iter().sum();
            if sum < best.0 {
                best = (sum, u, l, g);
            }
        }
    }
    let (_, u, l, g) = best;
    (u, l, g)
}

pub(super) fn leg_terms(
    t: &mut Tally,
    scene: &Scene,
    torso: Ends,
    ul: usize,
    ll: usize,
    foot: usize,
) {
    let (_, _, [hip, knee, ankle]) =
        orient(scene, ul, ll, |u, l| leg_gaps(scene, torso, u, l, foot));
    let s = scene.scale;
    t.gap(hip / s, Link::UpperLeg, Link::Torso);
    t.gap(knee / s, Link::LowerLeg, Link::UpperLeg);
    t.gap(ankle / s, Link::Foot, Link::LowerLeg);
}

pub(super) fn arm_terms(t: &mut Tally, scene: &Scene, torso: (Ends, f32), ua: usize, la: usize) {
    let (_, _, [shoulder, elbow]) = orient(scene, ua, la, |u, l| arm_gaps(torso, u, l));
    let s = scene.scale;
    t.gap(shoulder / s, Link::UpperArm, Link::Torso);
    t.gap(elbow / s, Link::LowerArm, Link::UpperArm);
}

pub(super) fn torso_half_width(scene: &Scene, torso: usize) -> f32 {
    let b = scene.parts[torso].obb();
    b.half.y.min(b.half.x)
}

/// Orients the links of a reading (found or given by the person).
pub(crate) fn frame(scene: &Scene, links: Links) -> Frame {
    let torso = torso_ends(scene, links.get(Link::Torso), links.get(Link::Head));
    let foot = links.get(Link::Foot);
    let (upper_leg, lower_leg, _) = orient(
        scene,
        links.get(Link::UpperLeg),
        links.get(Link::LowerLeg),
        |u, l| leg_gaps(scene, torso, u, l, foot),
    );
    let tw = (torso, torso_half_width(scene, links.get(Link::Torso)));
    let (upper_arm, lower_arm, _) = orient(
        scene,
        links.get(Link::UpperArm),
        links.get(Link::LowerArm),
        |u, l| arm_gaps(tw, u, l),
    );
    Frame {
        links,
        torso,
        upper_arm,
        lower_arm,
        upper_leg,
        lower_leg,
    }
}

/// Every term of a reading.
pub(super) fn explain(scene: &Scene, links: Links) -> Tally {
    let mut t = Tally::explain();
    let g = |l: Link| links.get(l);
    head_shape(&mut t, scene, g(Link::Head));
    torso_shape(&mut t, scene, g(Link::Torso));
    foot_shape(&mut t, scene, g(Link::Foot));
    for l in [
        Link::UpperArm,
        Link::LowerArm,
        Link::UpperLeg,
        Link::LowerLeg,
    ] {
        limb_shape(&mut t, scene, g(l), l);
    }
    let torso = torso_ends(scene, g(Link::Torso), g(Link::Head));
    neck_terms(&mut t, scene, g(Link::Head), torso);
    leg_terms(
        &mut t,
        scene,
        torso,
        g(Link::UpperLeg),
        g(Link::LowerLeg),
        g(Link::Foot),
    );
    let tw = (torso, torso_half_width(scene, g(Link::Torso)));
    arm_terms(&mut t, scene, tw, g(Link::UpperArm), g(Link::LowerArm));
    t
}
