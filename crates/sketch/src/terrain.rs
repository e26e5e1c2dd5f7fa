//! The world the doodle moves over (format version 2, `docs/terrain.md`):
//! the ground line and the terrain strokes, read as surfaces seen from the
//! side.
//!
//! Each terrain stroke is a height function over its x-span: at each x, the
//! stroke's top-most point (smallest y, as y grows down). A stroke drawn in
//! either direction, or doubling back on itself, is read the same. Surfaces
//! are solid from above only, as in a platformer: the **surface under** a
//! point is the highest surface at its x that is at or below it, within a
//! tolerance, so a pen touching down a few pixels into a platform's line is
//! on that platform, and a pen under a platform is over the floor beneath.
//!
//! A run steeper than [`STEP_FACE_DEG`] is a step face; one up to
//! [`WALKABLE_DEG`] is a walkable slope.

use super::Stroke;
use glam::Vec2;

/// A run of a surface up to this steep is walked on as on level ground
/// (terrain.md: "walkable slopes are those up to 35°").
pub const WALKABLE_DEG: f32 = 35.0;

/// A run of a surface steeper than this is a step face (terrain.md).
pub const STEP_FACE_DEG: f32 = 60.0;

/// The surface under a point is found within this many H above it
/// (terrain.md: 0.1 H, so a pen touching down into a line stays on it).
pub const UNDER_TOLERANCE: f32 = 0.1;

/// How steep a run of a surface is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SurfaceKind {
    /// Up to [`WALKABLE_DEG`].
    Walkable,
    /// Between walkable and a step face: climbed only by a jump.
    Steep,
    /// Steeper than [`STEP_FACE_DEG`].
    StepFace,
}

impl SurfaceKind {
    /// The kind of a run climbing `dy` over `dx` (any signs).
    pub fn of(dx: f32, dy: f32) -> SurfaceKind {
        let deg = dy.abs().atan2(dx.abs()).to_degrees();
        if deg <= WALKABLE_DEG {
            SurfaceKind::Walkable
        } else if deg <= STEP_FACE_DEG {
            SurfaceKind::Steep
        } else {
            SurfaceKind::StepFace
        }
    }
}

/// One terrain stroke as a height function: its pieces and x-span.
#[derive(Clone, Debug, PartialEq)]
struct Profile {
    /// The x-span the stroke covers.
    lo: f32,
    hi: f32,
    /// Its pieces, each from its left end to its right end.
    pieces: Vec<(Vec2, Vec2)>,
}

impl Profile {
    fn new(stroke: &Stroke) -> Option<Profile> {
        let pts: Vec<Vec2> = stroke.points.iter().map(|s| s.pos()).collect();
        let pieces: Vec<(Vec2, Vec2)> = match pts.len() {
            0 => return None,
            // A tap is a surface one point wide.
            1 => vec![(pts[0], pts[0])],
            _ => pts
                .windows(2)
                .map(|w| {
                    if w[0].x <= w[1].x {
                        (w[0], w[1])
                    } else {
                        (w[1], w[0])
                    }
                })
                .collect(),
        };
        let lo = pieces.iter().map(|p| p.0.x).fold(f32::INFINITY, f32::min);
        let hi = pieces
            .iter()
            .map(|p| p.1.x)
            .fold(f32::NEG_INFINITY, f32::max);
        Some(Profile { lo, hi, pieces })
    }

    /// The top at x, with the piece it lies on, if x is inside the span.
    fn top(&self, x: f32) -> Option<(f32, (Vec2, Vec2))> {
        if !(self.lo..=self.hi).contains(&x) {
            return None;
        }
        let mut best: Option<(f32, (Vec2, Vec2))> = None;
        for &(a, b) in &self.pieces {
            if x < a.x || x > b.x {
                continue;
            }
            let dx = b.x - a.x;
            // A vertical piece (a step face drawn straight down) tops out
            // at its upper end.
            let y = if dx <= f32::EPSILON * a.x.abs().max(1.0) {
                a.y.min(b.y)
            } else {
                a.y + (b.y - a.y) * ((x - a.x) / dx)
            };
            if best.is_none_or(|(top, _)| y < top) {
                best = Some((y, (a, b)));
            }
        }
        best
    }
}

/// Which surface a point stands over.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Under {
    /// The surface's y at the point's x (canvas px, y down).
    pub y: f32,
    /// The terrain stroke it is, or `None` for the ground line.
    pub stroke: Option<usize>,
    /// Its slope there, dy/dx in canvas px (y down: negative climbs to the
    /// right); 0 on the ground line.
    pub slope: f32,
}

/// The ground line and the terrain strokes over it.
#[derive(Clone, Debug, PartialEq)]
pub struct Surface {
    ground: f32,
    profiles: Vec<Profile>,
}

impl Surface {
    /// The surfaces of `terrain` over the ground line at y = `ground`.
    pub fn new(terrain: &[Stroke], ground: f32) -> Surface {
        Surface {
            ground,
            profiles: terrain.iter().filter_map(Profile::new).collect(),
        }
    }

    /// The ground line alone.
    pub fn flat(ground: f32) -> Surface {
        Surface {
            ground,
            profiles: Vec::new(),
        }
    }

    /// Whether there is no terrain: the ground line is the whole floor, and
    /// every stage works exactly as it did before terrain.
    pub fn is_flat(&self) -> bool {
        self.profiles.is_empty()
    }

    /// The ground line's y.
    pub fn ground(&self) -> f32 {
        self.ground
    }

    /// The y at x of one surface: the ground line (`None`) everywhere, a
    /// terrain stroke (`Some(i)`) within its span.
    pub fn height(&self, surface: Option<usize>, x: f32) -> Option<f32> {
        match surface {
            None => Some(self.ground),
            Some(i) => self.top(i, x),
        }
    }

    /// Terrain stroke `i`'s top at x, if x is in its span.
    pub fn top(&self, i: usize, x: f32) -> Option<f32> {
        self.profiles.get(i)?.top(x).map(|t| t.0)
    }

    /// The surface under `p`: the highest surface at p's x whose y is at
    /// least `p.y − tolerance` (terrain.md; `tolerance` is
    /// [`UNDER_TOLERANCE`] H where a pen or foot is placed). The ground
    /// line is under everything, at every x.
    pub fn under(&self, p: Vec2, tolerance: f32) -> Under {
        let floor = p.y - tolerance;
        let ground = Under {
            y: self.ground,
            stroke: None,
            slope: 0.0,
        };
        let mut best = (self.ground >= floor).then_some(ground);
        for (i, profile) in self.profiles.iter().enumerate() {
            let Some((y, (a, b))) = profile.top(p.x) else {
                continue;
            };
            if y >= floor && best.is_none_or(|best| y < best.y) {
                let dx = b.x - a.x;
                let slope = if dx > 0.0 { (b.y - a.y) / dx } else { 0.0 };
                best = Some(Under {
                    y,
                    stroke: Some(i),
                    slope,
                });
            }
        }
        // A point more than the tolerance below everything (under the
        // ground line) is over the ground line still.
        best.unwrap_or(ground)
    }

    /// The surface under `p`'s y alone (see [`Surface::under`]).
    pub fn y_under(&self, p: Vec2, tolerance: f32) -> f32 {
        self.under(p, tolerance).y
    }

    /// The highest surface at x, whatever lies above it.
    pub fn highest(&self, x: f32) -> f32 {
        self.under(Vec2::new(x, f32::NEG_INFINITY), f32::INFINITY).y
    }

    /// Whether a step face or steep run lies on terrain stroke `i` between
    /// x = a and x = b (either order): the largest such rise in y, px.
    pub fn face_between(&self, i: usize, a: f32, b: f32) -> f32 {
        let (lo, hi) = (a.min(b), a.max(b));
        let Some(profile) = self.profiles.get(i) else {
            return 0.0;
        };
        profile
            .pieces
            .iter()
            .filter(|(p, q)| q.x >= lo && p.x <= hi)
            .filter(|(p, q)| SurfaceKind::of(q.x - p.x, q.y - p.y) != SurfaceKind::Walkable)
            .map(|(p, q)| (q.y - p.y).abs())
            .fold(0.0, f32::max)
    }

    /// Each terrain stroke's outline as drawn, for pictures.
    pub fn outlines(&self) -> impl Iterator<Item = &[(Vec2, Vec2)]> {
        self.profiles.iter().map(|p| p.pieces.as_slice())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Sample;

    fn stroke(pts: &[(f32, f32)]) -> Stroke {
        Stroke::new(
            pts.iter()
                .enumerate()
                .map(|(i, &(x, y))| Sample::new(x, y, i as f64 * 0.1))
                .collect(),
        )
    }

    #[test]
    fn a_platform_is_under_what_is_above_it_and_not_what_is_below() {
        let s = Surface::new(&[stroke(&[(100.0, 400.0), (300.0, 400.0)])], 600.0);
        // Above the platform, and a few px into its line: on it.
        assert_eq!(s.y_under(Vec2::new(200.0, 300.0), 10.0), 400.0);
        assert_eq!(s.y_under(Vec2::new(200.0, 405.0), 10.0), 400.0);
        // Under it: the floor.
        assert_eq!(s.y_under(Vec2::new(200.0, 450.0), 10.0), 600.0);
        // Beside it: the floor.
        assert_eq!(s.y_under(Vec2::new(350.0, 300.0), 10.0), 600.0);
        assert_eq!(s.highest(200.0), 400.0);
    }

    #[test]
    fn a_stroke_is_its_top_most_point_at_each_x_in_either_direction() {
        // A zigzag doubling back: the top is the upper run.
        let z = stroke(&[(300.0, 500.0), (100.0, 500.0), (300.0, 450.0)]);
        let s = Surface::new(&[z], 600.0);
        assert!((s.top(0, 200.0).unwrap() - 475.0).abs() < 1e-3);
        let under = s.under(Vec2::new(200.0, 0.0), 10.0);
        assert_eq!(under.stroke, Some(0));
        assert!((under.slope + 0.25).abs() < 1e-6, "{}", under.slope);
    }

    #[test]
    fn step_faces_and_slopes_are_told_apart() {
        assert_eq!(SurfaceKind::of(10.0, 5.0), SurfaceKind::Walkable);
        assert_eq!(SurfaceKind::of(10.0, -10.0), SurfaceKind::Steep);
        assert_eq!(SurfaceKind::of(1.0, 30.0), SurfaceKind::StepFace);
        assert_eq!(SurfaceKind::of(0.0, 30.0), SurfaceKind::StepFace);
        let stairs = stroke(&[(0.0, 600.0), (100.0, 600.0), (100.0, 570.0), (200.0, 570.0)]);
        let s = Surface::new(&[stairs], 600.0);
        assert_eq!(s.face_between(0, 50.0, 150.0), 30.0);
        assert_eq!(s.face_between(0, 120.0, 190.0), 0.0);
        // The vertical riser tops out at the upper tread.
        assert_eq!(s.top(0, 100.0), Some(570.0));
    }
}
