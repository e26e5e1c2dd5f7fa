//! Which stroke is which link: read from size, shape and position against
//! one another, never from the drawing order.
//!
//! Every assignment of strokes to the seven links gets a cost: a term for
//! each link's own shape (the head a round blob, the torso an upright
//! elongated one, the foot flat and lowest, limbs elongated; sizes against
//! the whole drawing) and a term for each joint, the gap between the ends
//! that should meet (neck, hip, knee, ankle, shoulder, elbow). Sizes and
//! gaps are measured in units of the drawing's height, so the reading does
//! not depend on how big it is drawn. Each term is 0 while the link is
//! clearly fine and reaches 1 where it is doubtful.
//!
//! The search takes the few best-shaped strokes for torso, head and foot,
//! then, for each such triple, every leg chain (torso → upper leg → lower
//! leg → foot) and every arm chain (torso top → upper arm → lower arm) of the
//! remaining strokes, and keeps the cheapest disjoint combination. Strokes
//! left over are detail. The best reading is refused when the terms that
//! touch one link (its shape and its joints) add up to doubt, naming the
//! link with the most, or when a leftover stroke is a second head.

use super::error::{CharacterError, Doubt};
use super::part::Scene;
use super::terms::{
    Tally, arm_terms, explain, foot_shape, head_base, head_shape, leg_terms, limb_shape,
    neck_terms, torso_ends, torso_half_width, torso_shape,
};
use doodle_sketch::{Link, Links};

/// Candidates kept for each of torso, head and foot.
const KEEP: usize = 6;
/// Strokes tried as limbs, the longest first.
const POOL: usize = 12;

/// The cost of one shape function for each stroke.
fn shape_costs(scene: &Scene, f: impl Fn(&mut Tally, &Scene, usize)) -> Vec<f32> {
    (0..scene.parts.len())
        .map(|i| {
            let mut t = Tally::sum();
            f(&mut t, scene, i);
            t.total
        })
        .collect()
}

/// The `KEEP` candidates of least cost.
fn best_few(candidates: &[usize], cost: &[f32]) -> Vec<usize> {
    let mut v = candidates.to_vec();
    v.sort_by(|&a, &b| cost[a].total_cmp(&cost[b]).then(a.cmp(&b)));
    v.truncate(KEEP);
    v
}

/// Reads the seven links from the strokes.
pub(crate) fn identify(scene: &Scene) -> Result<Links, CharacterError> {
    let n = scene.parts.len();
    let candidates: Vec<usize> = (0..n).filter(|&i| scene.plausible(i)).collect();
    if candidates.len() < 7 {
        return Err(CharacterError::TooFewStrokes {
            found: candidates.len(),
        });
    }
    let head_cost = shape_costs(scene, head_shape);
    let torso_cost = shape_costs(scene, torso_shape);
    let foot_cost = shape_costs(scene, foot_shape);
    let limb_cost = shape_costs(scene, |t, s, i| limb_shape(t, s, i, Link::UpperArm));
    let mut by_length = candidates.clone();
    by_length.sort_by(|&a, &b| {
        let (la, lb) = (scene.parts[a].obb().length(), scene.parts[b].obb().length());
        lb.total_cmp(&la).then(a.cmp(&b))
    });

    let mut best: Option<(f32, [usize; 7])> = None;
    let beaten = |best: &Option<(f32, [usize; 7])>, c: f32| best.is_some_and(|b| c >= b.0);
    for &torso in &best_few(&candidates, &torso_cost) {
        for &head in &best_few(&candidates, &head_cost) {
            if head == torso {
                continue;
            }
            let ends = torso_ends(scene, torso, head);
            let mut t = Tally::sum();
            neck_terms(&mut t, scene, head, ends);
            let base = torso_cost[torso] + head_cost[head] + t.total;
            if beaten(&best, base) {
                continue;
            }
            let tw = (ends, torso_half_width(scene, torso));
            for &foot in &best_few(&candidates, &foot_cost) {
                let base = base + foot_cost[foot];
                if foot == torso || foot == head || beaten(&best, base) {
                    continue;
                }
                let pool: Vec<usize> = by_length
                    .iter()
                    .copied()
                    .filter(|&i| i != torso && i != head && i != foot)
                    .take(POOL)
                    .collect();
                let chains = |f: &dyn Fn(&mut Tally, usize, usize)| {
                    let mut v = Vec::with_capacity(pool.len() * pool.len());
                    for &a in &pool {
                        for &b in &pool {
                            if a != b {
                                let mut t = Tally::sum();
                                f(&mut t, a, b);
                                v.push((t.total + limb_cost[a] + limb_cost[b], a, b));
                            }
                        }
                    }
                    v.sort_by(|x, y| x.0.total_cmp(&y.0).then((x.1, x.2).cmp(&(y.1, y.2))));
                    v
                };
                let legs = chains(&|t, a, b| leg_terms(t, scene, ends, a, b, foot));
                let arms = chains(&|t, a, b| arm_terms(t, scene, tw, a, b));
                let Some(cheapest_arm) = arms.first().map(|a| a.0) else {
                    continue;
                };
                for &(leg, ul, ll) in &legs {
                    if beaten(&best, base + leg + cheapest_arm) {
                        break;
                    }
                    for &(arm, ua, la) in &arms {
                        let total = base + leg + arm;
                        if beaten(&best, total) {
                            break;
                        }
                        if ua != ul && ua != ll && la != ul && la != ll {
                            best = Some((total, [head, torso, ua, la, ul, ll, foot]));
                            break;
                        }
                    }
                }
            }
        }
    }
    let Some((_, found)) = best else {
        return Err(CharacterError::TooFewStrokes {
            found: candidates.len(),
        });
    };
    let links = Links(found);
    check(scene, links, &candidates)?;
    Ok(links)
}

/// A link is doubtful when the terms that touch it (its shape and the
/// joints it takes part in) sum to this: one clearly bad term, or several
/// half-bad ones, as when a limb stands in for a missing torso and meets
/// neither the head, the arm nor the leg well.
const DOUBTFUL: f32 = 0.8;

/// Refuses a reading with a doubtful link, or with a second head.
fn check(scene: &Scene, links: Links, candidates: &[usize]) -> Result<(), CharacterError> {
    if let Some(second) = second_head(scene, links, candidates) {
        let first = links.get(Link::Head);
        return Err(CharacterError::TwoHeads {
            first: first.min(second),
            second: first.max(second),
        });
    }
    // Per link: the summed cost of its terms, and its worst term's doubt.
    let mut sums = [(0.0f32, 0.0f32, Doubt::TooSmall); 7];
    for t in explain(scene, links).terms.unwrap_or_default() {
        let ends = [
            Some((t.link, t.doubt)),
            t.other.map(|o| (o, Doubt::Detached { from: t.link })),
        ];
        for (link, doubt) in ends.into_iter().flatten() {
            let m = &mut sums[link as usize];
            m.0 += t.cost;
            if t.cost > m.1 {
                (m.1, m.2) = (t.cost, doubt);
            }
        }
    }
    let worst = Link::ALL
        .into_iter()
        .max_by(|&a, &b| {
            sums[a as usize]
                .0
                .total_cmp(&sums[b as usize].0)
                .then(b.cmp(&a))
        })
        .unwrap_or(Link::Torso);
    let (sum, _, doubt) = sums[worst as usize];
    if sum >= DOUBTFUL {
        return Err(CharacterError::Doubtful { link: worst, doubt });
    }
    Ok(())
}

/// A stroke left over that reads as well as the head: round, of about the
/// head's size, and sitting on the torso's top too, within 6% of the
/// drawing's height (hair and a hat sit on the head, a head's height above
/// the torso).
fn second_head(scene: &Scene, links: Links, candidates: &[usize]) -> Option<usize> {
    let head = links.get(Link::Head);
    let top = torso_ends(scene, links.get(Link::Torso), head).dist;
    let size = scene.parts[head].obb().length();
    candidates.iter().copied().find(|&i| {
        if links.0.contains(&i) {
            return false;
        }
        let mut shape = Tally::sum();
        head_shape(&mut shape, scene, i);
        let ratio = scene.parts[i].obb().length() / size.max(1e-6);
        let c = scene.parts[i].obb().centre;
        let gap = (top.distance(c) - head_base(scene, i, top).distance(c)).abs();
        shape.total < 0.5 && (0.6..1.6).contains(&ratio) && gap < 0.06 * scene.scale && c.y < top.y
    })
}
