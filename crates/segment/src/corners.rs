//! Corners by the IPAN99 detector: Chetverikov and Szabó, *A Simple and
//! Efficient Algorithm for Detection of High Curvature Points in Planar
//! Curves* (1999), which Motion Doodles cites for tokenising the doodle.
//!
//! For each point p of a densely sampled curve, triangles (p⁻, p, p⁺) are
//! tried with p⁻ before and p⁺ after p, moving outward from p, such that
//!
//! ```text
//! d_min² ≤ |p − p⁺|² ≤ d_max²,   d_min² ≤ |p − p⁻|² ≤ d_max²,   α ≤ α_max,
//! α = arccos((a² + b² − c²) / 2ab),  a = |p − p⁺|, b = |p − p⁻|, c = |p⁺ − p⁻|
//! ```
//!
//! stopping at the first violation. The smallest admissible α is p's
//! opening angle, its sharpness π − α; a point with no admissible triangle
//! is no candidate. A candidate is kept if no neighbour within d_max is
//! sharper. For pen input the distances scale with the character's height
//! (a few percent of H) after resampling.

use glam::Vec2;

/// A corner: where, how sharp, and which way it turns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Corner {
    pub index: usize,
    /// π − α, radians.
    pub sharpness: f32,
    /// The sign of (p⁺ − p) × (p⁻ − p) in canvas coordinates (y down):
    /// tells a convex corner from a concave one.
    pub convex: bool,
}

/// The detector's parameters, in px and radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ipan {
    pub d_min: f32,
    pub d_max: f32,
    pub alpha_max: f32,
}

impl Ipan {
    /// Corners of the curve through `points`, in order.
    pub fn corners(&self, points: &[Vec2]) -> Vec<Corner> {
        let candidates: Vec<Option<(f32, bool)>> =
            (0..points.len()).map(|i| self.opening(points, i)).collect();
        let mut out = Vec::new();
        for (i, c) in candidates.iter().enumerate() {
            let Some((alpha, convex)) = *c else { continue };
            let sharp = std::f32::consts::PI - alpha;
            // Non-maximum suppression among neighbours within d_max; ties go
            // to the earlier point.
            let beaten = |j: usize| {
                candidates[j].is_some_and(|(a, _)| {
                    let s = std::f32::consts::PI - a;
                    s > sharp || (s == sharp && j < i)
                })
            };
            let near = |j: usize| points[j].distance_squared(points[i]) <= self.d_max * self.d_max;
            let before = (0..i).rev().take_while(|&j| near(j)).any(beaten);
            let after = (i + 1..points.len()).take_while(|&j| near(j)).any(beaten);
            if !before && !after {
                out.push(Corner {
                    index: i,
                    sharpness: sharp,
                    convex,
                });
            }
        }
        out
    }

    /// The smallest admissible opening angle at point i, with its
    /// convexity, or None when no triangle is admissible.
    fn opening(&self, pts: &[Vec2], i: usize) -> Option<(f32, bool)> {
        let p = pts[i];
        let (min2, max2) = (self.d_min * self.d_min, self.d_max * self.d_max);
        let mut best: Option<(f32, bool)> = None;
        // Move outward on both arms together: the k-th point after p with
        // the k-th point before, as in the published algorithm, stopping at
        // the first arm longer than d_max.
        let mut k = 1;
        while k <= i && i + k < pts.len() {
            let (minus, plus) = (pts[i - k], pts[i + k]);
            let (b2, a2) = (p.distance_squared(minus), p.distance_squared(plus));
            if a2 > max2 || b2 > max2 {
                break;
            }
            if a2 >= min2 && b2 >= min2 {
                let c2 = plus.distance_squared(minus);
                let cos = ((a2 + b2 - c2) / (2.0 * (a2 * b2).sqrt())).clamp(-1.0, 1.0);
                let alpha = cos.acos();
                if alpha > self.alpha_max {
                    break;
                }
                if best.is_none_or(|(b, _)| alpha < b) {
                    best = Some((alpha, (plus - p).perp_dot(minus - p) > 0.0));
                }
            }
            k += 1;
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn polyline(corners: &[Vec2], step: f32) -> Vec<Vec2> {
        let mut out = vec![corners[0]];
        for w in corners.windows(2) {
            let n = (w[0].distance(w[1]) / step).round() as usize;
            for k in 1..=n {
                out.push(w[0].lerp(w[1], k as f32 / n as f32));
            }
        }
        out
    }

    #[test]
    fn finds_the_corner_of_a_tent_and_nothing_on_a_line() {
        let pts = polyline(
            &[Vec2::ZERO, Vec2::new(50.0, -40.0), Vec2::new(100.0, 0.0)],
            1.0,
        );
        let ipan = Ipan {
            d_min: 3.0,
            d_max: 8.0,
            alpha_max: 150f32.to_radians(),
        };
        let c = ipan.corners(&pts);
        assert_eq!(c.len(), 1, "{c:?}");
        let apex = pts.iter().position(|p| p.y <= -39.9).unwrap();
        assert!(c[0].index.abs_diff(apex) <= 1);
        let line = polyline(&[Vec2::ZERO, Vec2::new(100.0, 0.0)], 1.0);
        assert!(ipan.corners(&line).is_empty());
    }

    #[test]
    fn a_gentle_bend_is_no_corner() {
        let pts = polyline(
            &[Vec2::ZERO, Vec2::new(50.0, -10.0), Vec2::new(100.0, 0.0)],
            1.0,
        );
        let ipan = Ipan {
            d_min: 3.0,
            d_max: 8.0,
            alpha_max: 150f32.to_radians(),
        };
        assert!(ipan.corners(&pts).is_empty());
    }
}
