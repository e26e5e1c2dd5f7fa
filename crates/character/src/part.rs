//! Each character stroke measured once: its finite points, its oriented box
//! and its vertical range; and the drawing's scale.

use super::obb::Obb;
use doodle_sketch::Stroke;
use glam::Vec2;

/// A stroke's geometry.
#[derive(Clone, Debug)]
pub(crate) struct Part {
    /// The finite samples (NaN and infinities dropped).
    pub pts: Vec<Vec2>,
    pub obb: Option<Obb>,
    pub min_y: f32,
    pub max_y: f32,
}

impl Part {
    pub fn of(stroke: &Stroke) -> Part {
        let pts: Vec<Vec2> = stroke
            .points
            .iter()
            .map(|s| s.pos())
            .filter(|p| p.is_finite())
            .collect();
        let (min_y, max_y) = pts
            .iter()
            .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p.y), hi.max(p.y))
            });
        Part {
            obb: Obb::of(&pts),
            pts,
            min_y,
            max_y,
        }
    }

    /// The box, or a point box at the origin for a stroke with no finite
    /// point (only reachable through a `links` override, which refuses such
    /// strokes first).
    pub fn obb(&self) -> Obb {
        self.obb.unwrap_or(Obb {
            centre: Vec2::ZERO,
            axis: Vec2::X,
            half: Vec2::ZERO,
        })
    }

    /// How far the stroke reaches from `from` in the unit direction `dir`:
    /// the support function max over points of (p − from)·dir.
    pub fn reach(&self, from: Vec2, dir: Vec2) -> f32 {
        let r = self
            .pts
            .iter()
            .map(|&p| (p - from).dot(dir))
            .fold(f32::NEG_INFINITY, f32::max);
        if r.is_finite() { r } else { 0.0 }
    }
}

/// All strokes of a drawing, measured, with its scale.
pub(crate) struct Scene {
    pub parts: Vec<Part>,
    /// The vertical extent of every stroke (details too), at least 1 px: the
    /// unit in which sizes and gaps are judged, so the reading does not
    /// depend on how big the character is drawn.
    pub scale: f32,
    /// The largest y of any stroke: where the foot should be.
    pub bottom: f32,
}

impl Scene {
    pub fn new(strokes: &[Stroke]) -> Scene {
        let parts: Vec<Part> = strokes.iter().map(Part::of).collect();
        let lo = parts.iter().map(|p| p.min_y).fold(f32::INFINITY, f32::min);
        let hi = parts
            .iter()
            .map(|p| p.max_y)
            .fold(f32::NEG_INFINITY, f32::max);
        let extent = hi - lo;
        Scene {
            parts,
            scale: if extent.is_finite() {
                extent.max(1.0)
            } else {
                1.0
            },
            bottom: if hi.is_finite() { hi } else { 0.0 },
        }
    }

    /// Whether stroke `i` could be a link: two finite points at least and
    /// a length of a few percent of the drawing (a dot or a tap is detail).
    pub fn plausible(&self, i: usize) -> bool {
        let p = &self.parts[i];
        p.pts.len() >= 2
            && p.obb
                .is_some_and(|b| b.length() >= (0.04 * self.scale).max(2.0))
    }
}

/// The point of segment a–b nearest to p, and its parameter in [0, 1].
pub(crate) fn nearest_on_segment(p: Vec2, a: Vec2, b: Vec2) -> (Vec2, f32) {
    let d = b - a;
    let l2 = d.length_squared();
    let s = if l2 > 1e-12 {
        ((p - a).dot(d) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let s = if s.is_finite() { s } else { 0.0 };
    (a + d * s, s)
}
