//! Cubic Hermite interpolation (Hermite form as used by Catmull & Rom, 1974;
//! `docs/curves.md`, Hermite).
//!
//! A cubic `x(t) = a₀ + a₁t + a₂t² + a₃t³` on `t ∈ [0, 1]` fixed by its end
//! values `x₀, x₁` and end tangents `ẋ₀, ẋ₁` has
//!
//! ```text
//! a₀ = x₀,  a₁ = ẋ₀,  a₂ = 3(x₁ − x₀) − 2ẋ₀ − ẋ₁,  a₃ = 2(x₀ − x₁) + ẋ₀ + ẋ₁
//! ```
//!
//! or, in the Hermite basis,
//!
//! ```text
//! x(t) = h₀(t)·x₀ + h₁(t)·x₁ + h₀'(t)·ẋ₀ + h₁'(t)·ẋ₁
//! h₀ = 1 − 3t² + 2t³   h₁ = 3t² − 2t³   h₀' = t − 2t² + t³   h₁' = −t² + t³
//! ```
//!
//! (`h₀'` and `h₁'` name the tangent weights (`g₀`, `g₁` in `docs/curves.md`), not
//! derivatives of `h₀`, `h₁`.)

use super::clamp_param;
use super::curve::{Curve, CurveDeriv, Interval};
use super::space::{Scalar, VectorSpace};

/// The Hermite basis `[h₀, h₁, h₀', h₁']` at `t`, as in `docs/curves.md` (Hermite).
///
/// ```
/// use doodle_curves::hermite::basis;
/// assert_eq!(basis(0.0_f32), [1.0, 0.0, 0.0, 0.0]);
/// assert_eq!(basis(1.0_f32), [0.0, 1.0, 0.0, 0.0]);
/// assert_eq!(basis(0.5_f64), [0.5, 0.5, 0.125, -0.125]);
/// ```
#[inline]
pub fn basis<S: Scalar>(t: S) -> [S; 4] {
    let two = S::ONE + S::ONE;
    let three = two + S::ONE;
    let t2 = t * t;
    let t3 = t2 * t;
    [
        S::ONE - three * t2 + two * t3,
        three * t2 - two * t3,
        t - two * t2 + t3,
        t3 - t2,
    ]
}

/// `d/dt` of [`basis`]: `[−6t + 6t², 6t − 6t², 1 − 4t + 3t², −2t + 3t²]`.
///
/// ```
/// use doodle_curves::hermite::basis_deriv;
/// assert_eq!(basis_deriv(0.0_f32), [0.0, 0.0, 1.0, 0.0]);
/// assert_eq!(basis_deriv(1.0_f32), [0.0, 0.0, 0.0, 1.0]);
/// ```
#[inline]
pub fn basis_deriv<S: Scalar>(t: S) -> [S; 4] {
    let two = S::ONE + S::ONE;
    let three = two + S::ONE;
    let six = three + three;
    let t2 = t * t;
    [
        six * (t2 - t),
        six * (t - t2),
        S::ONE - two * two * t + three * t2,
        three * t2 - two * t,
    ]
}

/// One cubic Hermite segment on `t ∈ [0, 1]`: values `p0`, `p1` and
/// tangents `m0`, `m1` (per unit of `t`).
///
/// ```
/// use doodle_curves::{CubicHermite, Curve, CurveDeriv};
/// let h = CubicHermite::new(0.0_f32, 1.0, 0.0, 0.0); // smoothstep
/// assert_eq!(h.sample(0.5), 0.5);
/// assert_eq!(h.deriv(0.0), 0.0);
/// assert_eq!(h.coefficients(), [0.0, 0.0, 3.0, -2.0]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CubicHermite<V> {
    /// Value at `t = 0`.
    pub p0: V,
    /// Value at `t = 1`.
    pub p1: V,
    /// Tangent `dx/dt` at `t = 0`.
    pub m0: V,
    /// Tangent `dx/dt` at `t = 1`.
    pub m1: V,
}

impl<V: VectorSpace> CubicHermite<V> {
    /// A segment from its end values and tangents.
    pub fn new(p0: V, p1: V, m0: V, m1: V) -> Self {
        Self { p0, p1, m0, m1 }
    }

    /// The power-basis coefficients `[a₀, a₁, a₂, a₃]` (`docs/curves.md`, Hermite), so
    /// `x(t) = a₀ + t(a₁ + t(a₂ + t·a₃))` (Horner: 3 multiply-adds a sample).
    #[inline]
    pub fn coefficients(&self) -> [V; 4] {
        let d = self.p1 - self.p0;
        let a2 = d + d + d - self.m0 - self.m0 - self.m1;
        let a3 = self.m0 + self.m1 - d - d;
        [self.p0, self.m0, a2, a3]
    }
}

impl<V: VectorSpace> Curve for CubicHermite<V> {
    type Param = V::Scalar;
    type Point = V;
    fn domain(&self) -> Interval<V::Scalar> {
        Interval::ordered(V::Scalar::ZERO, V::Scalar::ONE)
    }
    fn sample(&self, t: V::Scalar) -> V {
        let t = clamp_param(t, V::Scalar::ZERO, V::Scalar::ONE);
        let [h0, h1, g0, g1] = basis(t);
        self.p0 * h0 + self.p1 * h1 + self.m0 * g0 + self.m1 * g1
    }
}

impl<V: VectorSpace> CurveDeriv for CubicHermite<V> {
    fn deriv(&self, t: V::Scalar) -> V {
        let t = clamp_param(t, V::Scalar::ZERO, V::Scalar::ONE);
        let [h0, h1, g0, g1] = basis_deriv(t);
        self.p0 * h0 + self.p1 * h1 + self.m0 * g0 + self.m1 * g1
    }
}

/// Evaluates power-basis coefficients by Horner's rule.
#[inline(always)]
pub fn horner<V: VectorSpace>(c: &[V; 4], t: V::Scalar) -> V {
    c[0] + (c[1] + (c[2] + c[3] * t) * t) * t
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coefficients_match_basis() {
        let h = CubicHermite::new(1.0_f64, -2.0, 0.5, 3.0);
        let c = h.coefficients();
        for i in 0..=10 {
            let t = i as f64 / 10.0;
            assert!((horner(&c, t) - h.sample(t)).abs() < 1e-12);
        }
    }
}
