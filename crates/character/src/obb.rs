//! A stroke's principal axes and its oriented bounding box.
//!
//! The principal axes are the eigenvectors of the covariance of the stroke
//! (principal component analysis: Pearson 1901; Jolliffe, *Principal
//! Component Analysis*, 2002). Aligning a box with them is the OBB
//! construction of Gottschalk, Lin and Manocha, *OBBTree* (SIGGRAPH 1996),
//! which Thorne et al. use for each drawn link.
//!
//! The covariance is that of the stroke as a curve, not of its samples: each
//! segment counts by its length, so that a pen slowing at a bend (more
//! samples there) does not tip the axes toward the bend.

use glam::Vec2;

/// An oriented box: a centre, a unit major axis and half extents.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Obb {
    pub centre: Vec2,
    /// Unit vector of the major principal axis, pointing to +x (or +y when
    /// the axis is vertical), so a box has one description.
    pub axis: Vec2,
    /// Half the extent along `axis` (x) and along its perpendicular (y);
    /// `x >= y`-ish for an elongated stroke, but not forced.
    pub half: Vec2,
}

impl Obb {
    /// The box of `points`; `None` if none is finite. Non-finite points are
    /// skipped.
    pub fn of(points: &[Vec2]) -> Option<Obb> {
        let pts: Vec<Vec2> = points.iter().copied().filter(|p| p.is_finite()).collect();
        let first = *pts.first()?;
        let cov = covariance(&pts);
        let axis = major_axis(cov);
        let minor = axis.perp();
        // Extents about the first point, to keep the sums small.
        let (mut lo, mut hi) = (Vec2::splat(f32::INFINITY), Vec2::splat(f32::NEG_INFINITY));
        for &p in &pts {
            let d = p - first;
            let q = Vec2::new(d.dot(axis), d.dot(minor));
            lo = lo.min(q);
            hi = hi.max(q);
        }
        let mid = (lo + hi) * 0.5;
        let centre = first + axis * mid.x + minor * mid.y;
        Some(Obb {
            centre,
            axis,
            half: (hi - lo) * 0.5,
        })
    }

    /// The unit minor axis (the major turned a quarter).
    pub fn minor(&self) -> Vec2 {
        self.axis.perp()
    }

    /// Extent along the major axis.
    pub fn length(&self) -> f32 {
        2.0 * self.half.x
    }

    /// Extent across it.
    pub fn width(&self) -> f32 {
        2.0 * self.half.y
    }

    /// Width over length: near 0 for a line, near 1 for a round blob.
    pub fn aspect(&self) -> f32 {
        let (l, w) = (self.half.x.max(self.half.y), self.half.x.min(self.half.y));
        if l > 1e-6 { w / l } else { 1.0 }
    }

    pub fn area(&self) -> f32 {
        4.0 * self.half.x * self.half.y
    }

    /// The two ends of the centre line (the major axis through the centre),
    /// the `-axis` end first.
    pub fn ends(&self) -> [Vec2; 2] {
        let h = self.axis * self.half.x;
        [self.centre - h, self.centre + h]
    }

    /// Distance from `p` to the box (0 inside).
    pub fn distance(&self, p: Vec2) -> f32 {
        let d = p - self.centre;
        let q = Vec2::new(d.dot(self.axis).abs(), d.dot(self.minor()).abs());
        (q - self.half).max(Vec2::ZERO).length()
    }
}

/// The arc-length weighted covariance (xx, xy, yy) of a polyline; of the
/// points themselves when it has no length (a tap, a dot).
fn covariance(pts: &[Vec2]) -> [f32; 3] {
    let origin = pts[0];
    let mut w = 0.0f64;
    let mut m = [0.0f64; 2];
    let mut s = [0.0f64; 3];
    for seg in pts.windows(2) {
        let (a, b) = (seg[0] - origin, seg[1] - origin);
        let l = a.distance(b) as f64;
        let (c, d) = ((a + b) * 0.5, b - a);
        let (cx, cy, dx, dy) = (c.x as f64, c.y as f64, d.x as f64, d.y as f64);
        // The second moment of a uniform segment about the origin:
        // l (c cᵀ + d dᵀ / 12).
        w += l;
        m[0] += l * cx;
        m[1] += l * cy;
        s[0] += l * (cx * cx + dx * dx / 12.0);
        s[1] += l * (cx * cy + dx * dy / 12.0);
        s[2] += l * (cy * cy + dy * dy / 12.0);
    }
    // NaN-safe: a polyline of no (or no finite) length.
    if w.is_nan() || w <= 1e-9 {
        w = 0.0;
        m = [0.0; 2];
        s = [0.0; 3];
        for p in pts {
            let (x, y) = ((p.x - origin.x) as f64, (p.y - origin.y) as f64);
            w += 1.0;
            m[0] += x;
            m[1] += y;
            s[0] += x * x;
            s[1] += x * y;
            s[2] += y * y;
        }
    }
    let (mx, my) = (m[0] / w, m[1] / w);
    [
        (s[0] / w - mx * mx) as f32,
        (s[1] / w - mx * my) as f32,
        (s[2] / w - my * my) as f32,
    ]
}

/// The unit eigenvector of the larger eigenvalue of a symmetric 2×2
/// covariance: its angle θ solves tan 2θ = 2 sxy / (sxx − syy). A round
/// (isotropic) or degenerate matrix gives +x.
fn major_axis([sxx, sxy, syy]: [f32; 3]) -> Vec2 {
    let angle = 0.5 * (2.0 * sxy).atan2(sxx - syy);
    let axis = Vec2::from_angle(if angle.is_finite() { angle } else { 0.0 });
    if axis.x < -1e-6 || (axis.x.abs() <= 1e-6 && axis.y < 0.0) {
        -axis
    } else {
        axis
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tilted_ellipse_has_its_axes() {
        let tilt = 0.6f32;
        let pts: Vec<Vec2> = (0..=200)
            .map(|i| {
                let a = i as f32 / 200.0 * std::f32::consts::TAU;
                let p = Vec2::new(50.0 * a.cos(), 10.0 * a.sin());
                Vec2::new(300.0, 200.0) + Vec2::from_angle(tilt).rotate(p)
            })
            .collect();
        let b = Obb::of(&pts).unwrap();
        assert!((b.axis.y.atan2(b.axis.x) - tilt).abs() < 1e-3, "{b:?}");
        assert!((b.half.x - 50.0).abs() < 0.1 && (b.half.y - 10.0).abs() < 0.1);
        assert!(b.centre.distance(Vec2::new(300.0, 200.0)) < 0.1);
        assert!((b.aspect() - 0.2).abs() < 0.01);
        assert_eq!(b.distance(Vec2::new(300.0, 200.0)), 0.0);
    }

    #[test]
    fn degenerate_strokes_have_boxes_and_no_nan() {
        assert!(Obb::of(&[]).is_none());
        assert!(Obb::of(&[Vec2::NAN]).is_none());
        let dot = Obb::of(&[Vec2::new(3.0, 4.0), Vec2::new(3.0, 4.0)]).unwrap();
        assert_eq!(dot.centre, Vec2::new(3.0, 4.0));
        assert_eq!(dot.length(), 0.0);
        assert_eq!(dot.aspect(), 1.0);
        let line = Obb::of(&[Vec2::ZERO, Vec2::NAN, Vec2::new(0.0, 10.0)]).unwrap();
        assert!(line.axis.distance(Vec2::Y) < 1e-6, "{line:?}");
        assert!((line.length() - 10.0).abs() < 1e-5 && line.width().abs() < 1e-5);
    }
}
