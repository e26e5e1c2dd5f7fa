//! Cubic Bézier curves, evaluated and split by de Casteljau's algorithm
//! (P. de Casteljau, *Courbes et surfaces à pôles*, Citroën, 1959/1963; see
//! Farin, *Curves and Surfaces for CAGD*, ch. 3).
//!
//! `B(t) = (1−t)³P₀ + 3(1−t)²t·P₁ + 3(1−t)t²·P₂ + t³P₃`. De Casteljau
//! computes it by repeated linear interpolation of the control polygon,
//! and the intermediate points are exactly the control points of the two
//! halves `[0, t]` and `[t, 1]`:
//!
//! ```text
//! P₀₁ = lerp(P₀,P₁,t)  P₁₂ = lerp(P₁,P₂,t)  P₂₃ = lerp(P₂,P₃,t)
//! P₀₁₂ = lerp(P₀₁,P₁₂,t)  P₁₂₃ = lerp(P₁₂,P₂₃,t)  B(t) = lerp(P₀₁₂,P₁₂₃,t)
//! left = (P₀, P₀₁, P₀₁₂, B(t))   right = (B(t), P₁₂₃, P₂₃, P₃)
//! ```

use super::clamp_param;
use super::curve::{Curve, CurveDeriv, Interval};
use super::hermite::CubicHermite;
use super::space::{Scalar, VectorSpace};

/// A cubic Bézier segment on `t ∈ [0, 1]`.
///
/// ```
/// use glam::Vec2;
/// use doodle_curves::{CubicBez, Curve};
/// let c = CubicBez::new(Vec2::ZERO, Vec2::new(0.0, 1.0), Vec2::new(1.0, 1.0), Vec2::X);
/// let (l, r) = c.subdivide(0.5);
/// assert_eq!(l.p3, c.sample(0.5));
/// assert!((l.sample(0.5) - c.sample(0.25)).length() < 1e-6);
/// assert!((r.sample(0.5) - c.sample(0.75)).length() < 1e-6);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CubicBez<V> {
    /// Start point.
    pub p0: V,
    /// First control point.
    pub p1: V,
    /// Second control point.
    pub p2: V,
    /// End point.
    pub p3: V,
}

impl<V: VectorSpace> CubicBez<V> {
    /// A segment from its four control points.
    pub fn new(p0: V, p1: V, p2: V, p3: V) -> Self {
        Self { p0, p1, p2, p3 }
    }

    /// Splits at `t` into `[0, t]` and `[t, 1]`, each reparameterised to
    /// `[0, 1]` (de Casteljau). `t` is clamped into `[0, 1]`, NaN to 0.
    pub fn subdivide(&self, t: V::Scalar) -> (Self, Self) {
        let t = clamp_param(t, V::Scalar::ZERO, V::Scalar::ONE);
        let p01 = self.p0.lerp_to(self.p1, t);
        let p12 = self.p1.lerp_to(self.p2, t);
        let p23 = self.p2.lerp_to(self.p3, t);
        let p012 = p01.lerp_to(p12, t);
        let p123 = p12.lerp_to(p23, t);
        let b = p012.lerp_to(p123, t);
        (
            Self::new(self.p0, p01, p012, b),
            Self::new(b, p123, p23, self.p3),
        )
    }

    /// The part over `[t0, t1]`, reparameterised to `[0, 1]`.
    pub fn subsegment(&self, t0: V::Scalar, t1: V::Scalar) -> Self {
        let (_, right) = self.subdivide(t0);
        if t1 <= t0 {
            return Self::new(right.p0, right.p0, right.p0, right.p0);
        }
        let span = V::Scalar::ONE - t0;
        let u = if span > V::Scalar::ZERO {
            (t1 - t0) / span
        } else {
            V::Scalar::ONE
        };
        right.subdivide(u).0
    }

    /// The same cubic in Hermite form: `m₀ = 3(P₁−P₀)`, `m₁ = 3(P₃−P₂)`.
    pub fn to_hermite(&self) -> CubicHermite<V> {
        let three = V::Scalar::from_f64(3.0);
        CubicHermite::new(
            self.p0,
            self.p3,
            (self.p1 - self.p0) * three,
            (self.p3 - self.p2) * three,
        )
    }

    /// The Bézier form of a Hermite cubic: `P₁ = P₀ + m₀/3`,
    /// `P₂ = P₃ − m₁/3`.
    pub fn from_hermite(h: &CubicHermite<V>) -> Self {
        let third = V::Scalar::from_f64(1.0 / 3.0);
        Self::new(h.p0, h.p0 + h.m0 * third, h.p1 - h.m1 * third, h.p1)
    }
}

impl<V: VectorSpace> Curve for CubicBez<V> {
    type Param = V::Scalar;
    type Point = V;
    fn domain(&self) -> Interval<V::Scalar> {
        Interval::ordered(V::Scalar::ZERO, V::Scalar::ONE)
    }
    /// De Casteljau's point (the last lerp of [`CubicBez::subdivide`]).
    fn sample(&self, t: V::Scalar) -> V {
        self.subdivide(t).0.p3
    }
}

impl<V: VectorSpace> CurveDeriv for CubicBez<V> {
    /// `B'(t) = 3[(1−t)²(P₁−P₀) + 2(1−t)t(P₂−P₁) + t²(P₃−P₂)]`, the
    /// quadratic Bézier of the differences, again by de Casteljau.
    fn deriv(&self, t: V::Scalar) -> V {
        let t = clamp_param(t, V::Scalar::ZERO, V::Scalar::ONE);
        let three = V::Scalar::from_f64(3.0);
        let d0 = (self.p1 - self.p0) * three;
        let d1 = (self.p2 - self.p1) * three;
        let d2 = (self.p3 - self.p2) * three;
        d0.lerp_to(d1, t).lerp_to(d1.lerp_to(d2, t), t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hermite_round_trip() {
        let c = CubicBez::new(0.0_f64, 2.0, -1.0, 3.0);
        let back = CubicBez::from_hermite(&c.to_hermite());
        assert!((back.p1 - c.p1).abs() < 1e-12 && (back.p2 - c.p2).abs() < 1e-12);
        for i in 0..=8 {
            let t = i as f64 / 8.0;
            assert!((c.sample(t) - c.to_hermite().sample(t)).abs() < 1e-12);
        }
    }

    #[test]
    fn subsegment_matches() {
        let c = CubicBez::new(0.0_f64, 2.0, -1.0, 3.0);
        let s = c.subsegment(0.2, 0.6);
        assert!((s.sample(0.5) - c.sample(0.4)).abs() < 1e-12);
    }
}
