//! Detail strokes bound to the link they were drawn on, and every stroke
//! bound to its bone in the bone's local frame, for skinning.

use super::names::{Bone, Side};
use super::part::{Scene, nearest_on_segment};
use super::skeleton::Skeleton;
use doodle_sketch::{Link, Links};
use glam::Vec2;
use serde::Serialize;

/// A stroke beyond the seven links (hair, a hand, a hat, a nose), carried
/// rigidly with the link nearest to it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Detail {
    pub stroke: usize,
    pub link: Link,
}

/// A stroke carried by a bone: its points in the bone's rest frame
/// ([`BoneFrame::to_local`](super::BoneFrame::to_local)), so that posing is
/// `posed.frame(bone).to_world(p)` for each point.
///
/// Each stroke of a limb (and each detail on one) is bound twice: to the
/// near bone, and as the far copy drawn behind, to the far bone.
#[derive(Clone, Debug, PartialEq)]
pub struct Binding {
    pub stroke: usize,
    pub bone: Bone,
    pub points: Vec<Vec2>,
}

/// At most this many points of a detail are measured.
const DETAIL_POINTS: usize = 16;
/// At most this many segments of a link are measured against.
const LINK_SEGMENTS: usize = 48;

/// Binds each stroke that is not a link to the link nearest to it: the
/// least mean distance from the detail's points to the link's polyline.
pub(crate) fn details(scene: &Scene, links: Links) -> Vec<Detail> {
    let outlines: Vec<(Link, Vec<Vec2>)> = Link::ALL
        .iter()
        .map(|&l| {
            (
                l,
                every_nth(&scene.parts[links.get(l)].pts, LINK_SEGMENTS + 1),
            )
        })
        .collect();
    (0..scene.parts.len())
        .filter(|i| !links.0.contains(i))
        .map(|stroke| {
            let pts = every_nth(&scene.parts[stroke].pts, DETAIL_POINTS);
            let link = outlines
                .iter()
                .map(|(l, outline)| (*l, mean_distance(&pts, outline)))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .map_or(Link::Torso, |(l, _)| l);
            Detail { stroke, link }
        })
        .collect()
}

/// Every stroke bound to its bone, the far copies after the near ones.
pub(crate) fn bindings(
    scene: &Scene,
    skeleton: &Skeleton,
    links: Links,
    details: &[Detail],
) -> Vec<Binding> {
    let owner = |stroke: usize| {
        Link::ALL
            .into_iter()
            .find(|&l| links.get(l) == stroke)
            .or_else(|| details.iter().find(|d| d.stroke == stroke).map(|d| d.link))
            .unwrap_or(Link::Torso)
    };
    let bind = |stroke: usize, bone: Bone| {
        let frame = skeleton.bone(bone).frame;
        Binding {
            stroke,
            bone,
            points: scene.parts[stroke]
                .pts
                .iter()
                .map(|&p| frame.to_local(p))
                .collect(),
        }
    };
    let n = scene.parts.len();
    let near = (0..n).map(|i| bind(i, Bone::of(owner(i), Side::Near)));
    let far = (0..n)
        .map(|i| (i, Bone::of(owner(i), Side::Far)))
        .filter(|(_, bone)| bone.side().is_some())
        .map(|(i, bone)| bind(i, bone));
    near.chain(far).collect()
}

/// About `n` points spread evenly over `pts` (all of them if fewer).
fn every_nth(pts: &[Vec2], n: usize) -> Vec<Vec2> {
    if pts.len() <= n {
        return pts.to_vec();
    }
    let last = pts.len() - 1;
    (0..n).map(|k| pts[k * last / (n - 1).max(1)]).collect()
}

/// Mean over `pts` of the distance to the polyline `outline`.
fn mean_distance(pts: &[Vec2], outline: &[Vec2]) -> f32 {
    if pts.is_empty() || outline.is_empty() {
        return f32::INFINITY;
    }
    let to_outline = |p: Vec2| {
        if outline.len() == 1 {
            return p.distance(outline[0]);
        }
        outline
            .windows(2)
            .map(|w| p.distance(nearest_on_segment(p, w[0], w[1]).0))
            .fold(f32::INFINITY, f32::min)
    };
    pts.iter().map(|&p| to_outline(p)).sum::<f32>() / pts.len() as f32
}
