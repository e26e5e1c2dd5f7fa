//! B-splines over a knot vector, evaluated by de Boor's algorithm (C. de
//! Boor, *On calculating with B-splines*, J. Approx. Theory 6, 1972; the
//! algorithms are those of Piegl & Tiller, *The NURBS Book*, 2nd ed. 1997,
//! A2.1 FindSpan, A2.2 BasisFuns, and §3.3 for derivatives).
//!
//! A degree-`p` B-spline with control points `P₀..Pₙ` and nondecreasing
//! knots `U₀..U_{n+p+1}` is `C(u) = Σᵢ Nᵢ,ₚ(u)·Pᵢ` on `[U_p, U_{n+1}]`,
//! with Cox–de Boor's recurrence
//!
//! ```text
//! Nᵢ,₀(u) = 1 if Uᵢ ≤ u < Uᵢ₊₁ else 0
//! Nᵢ,ₚ(u) = (u−Uᵢ)/(Uᵢ₊ₚ−Uᵢ)·Nᵢ,ₚ₋₁(u) + (Uᵢ₊ₚ₊₁−u)/(Uᵢ₊ₚ₊₁−Uᵢ₊₁)·Nᵢ₊₁,ₚ₋₁(u)
//! ```
//!
//! On span `k` (`U_k ≤ u < U_{k+1}`) only `P_{k−p}..P_k` matter, with
//! nonnegative weights summing to 1: the curve stays inside the convex hull
//! of those `p + 1` points. De Boor evaluates it by `p` rounds of
//! interpolation, `dⱼ ← (1−α)dⱼ₋₁ + α·dⱼ`, `α = (u − U_{j+k−p}) /
//! (U_{j+1+k−r} − U_{j+k−p})`. The derivative is the degree `p − 1` spline
//! on `U₁..U_{n+p}` with points `Qᵢ = p(Pᵢ₊₁ − Pᵢ)/(Uᵢ₊ₚ₊₁ − Uᵢ₊₁)`.

use super::curve::{Curve, CurveDeriv, Interval};
use super::space::{Scalar, VectorSpace};
use super::{CurveError, first_non_finite};

/// The highest degree supported (local work arrays are fixed-size, so
/// evaluation never allocates).
pub const MAX_DEGREE: usize = 7;

/// A B-spline curve of degree `1..=MAX_DEGREE`.
///
/// ```
/// use doodle_curves::{BSpline, Curve};
/// // Uniform cubic: each span blends 4 points by (1, 4, 1)/6 at its knots.
/// let s = BSpline::uniform(3, &[0.0_f64, 6.0, 0.0, 6.0])?;
/// assert_eq!((s.domain().start(), s.domain().end()), (3.0, 4.0));
/// assert!((s.sample(3.0) - 4.0).abs() < 1e-12);
/// // Clamped: passes through its end points.
/// let c = BSpline::clamped_uniform(2, &[1.0_f64, 5.0, 2.0])?;
/// assert_eq!(c.sample(0.0), 1.0);
/// assert_eq!(c.sample(1.0), 2.0);
/// # Ok::<(), doodle_curves::CurveError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct BSpline<V: VectorSpace> {
    degree: usize,
    knots: Vec<V::Scalar>,
    points: Vec<V>,
}

impl<V: VectorSpace> BSpline<V> {
    /// A B-spline from an explicit knot vector: `knots.len() ==
    /// points.len() + degree + 1`, nondecreasing, finite, with a nonempty
    /// domain `[U_p, U_{n+1}]`.
    pub fn new(degree: usize, knots: Vec<V::Scalar>, points: Vec<V>) -> Result<Self, CurveError> {
        if degree == 0 || degree > MAX_DEGREE {
            return Err(CurveError::BadDegree(degree));
        }
        if points.len() < degree + 1 {
            return Err(CurveError::TooFewPoints {
                needed: degree + 1,
                got: points.len(),
            });
        }
        if let Some(index) = first_non_finite(&points) {
            return Err(CurveError::NonFinite { index });
        }
        if knots.len() != points.len() + degree + 1 {
            return Err(CurveError::KnotCount {
                needed: points.len() + degree + 1,
                got: knots.len(),
            });
        }
        if let Some(index) = knots.iter().position(|k| !k.is_finite()) {
            return Err(CurveError::NonFinite { index });
        }
        if let Some(i) = knots.windows(2).position(|w| w[1] < w[0]) {
            return Err(CurveError::KnotsDecreasing { index: i + 1 });
        }
        if knots[degree] >= knots[points.len()] {
            return Err(CurveError::EmptyDomain);
        }
        Ok(Self {
            degree,
            knots,
            points,
        })
    }

    /// Uniform knots `0, 1, …, n + p + 1` (unclamped: the curve starts near,
    /// not at, its first point). Domain `[p, n + 1]`.
    pub fn uniform(degree: usize, points: &[V]) -> Result<Self, CurveError> {
        let knots = (0..points.len() + degree + 1)
            .map(V::Scalar::from_usize)
            .collect();
        Self::new(degree, knots, points.to_vec())
    }

    /// Open uniform knots (`p + 1` repeated at each end), so the curve
    /// starts at the first point and ends at the last. Domain
    /// `[0, n − p + 1]`.
    pub fn clamped_uniform(degree: usize, points: &[V]) -> Result<Self, CurveError> {
        let inner = points.len().saturating_sub(degree);
        let knots = (0..points.len() + degree + 1)
            .map(|i| V::Scalar::from_usize(i.saturating_sub(degree).min(inner)))
            .collect();
        Self::new(degree, knots, points.to_vec())
    }

    /// The degree `p`.
    pub fn degree(&self) -> usize {
        self.degree
    }
    /// The knot vector.
    pub fn knots(&self) -> &[V::Scalar] {
        &self.knots
    }
    /// The control points.
    pub fn points(&self) -> &[V] {
        &self.points
    }

    /// The span `k` with `U_k ≤ u < U_{k+1}` (A2.1), for `u` in the domain;
    /// at the domain's end the last nonempty span.
    pub fn find_span(&self, u: V::Scalar) -> usize {
        let (p, n) = (self.degree, self.points.len() - 1);
        let mut k = p + self.knots[p + 1..=n].partition_point(|&x| x <= u);
        while k > p && self.knots[k] >= self.knots[k + 1] {
            k -= 1;
        }
        k
    }

    /// The `p + 1` nonzero basis values `N_{k−p,p}(u)..N_{k,p}(u)` on span
    /// `k` (A2.2): nonnegative, summing to 1.
    pub fn basis_funs(&self, span: usize, u: V::Scalar) -> [V::Scalar; MAX_DEGREE + 1] {
        let (p, k) = (self.degree, span);
        let zero = V::Scalar::ZERO;
        let mut n = [zero; MAX_DEGREE + 1];
        let mut left = [zero; MAX_DEGREE + 1];
        let mut right = [zero; MAX_DEGREE + 1];
        n[0] = V::Scalar::ONE;
        for j in 1..=p {
            left[j] = u - self.knots[k + 1 - j];
            right[j] = self.knots[k + j] - u;
            let mut saved = zero;
            for r in 0..j {
                let temp = n[r] / (right[r + 1] + left[j - r]);
                n[r] = saved + right[r + 1] * temp;
                saved = left[j - r] * temp;
            }
            n[j] = saved;
        }
        n
    }

    /// The same knots and degree with each point mapped (valid by
    /// construction: only the points change, and `f` is trusted to keep
    /// them finite).
    pub(crate) fn map_points<W: VectorSpace<Scalar = V::Scalar>>(
        &self,
        f: impl FnMut(&V) -> W,
    ) -> BSpline<W> {
        BSpline {
            degree: self.degree,
            knots: self.knots.clone(),
            points: self.points.iter().map(f).collect(),
        }
    }

    fn clamp(&self, u: V::Scalar) -> V::Scalar {
        self.domain().clamp(u)
    }
}

/// De Boor's triangle on `d[0..=p]` for span `k` of `knots`.
fn de_boor<V: VectorSpace>(
    p: usize,
    knots: &[V::Scalar],
    k: usize,
    d: &mut [V; MAX_DEGREE + 1],
    u: V::Scalar,
) -> V {
    for r in 1..=p {
        for j in (r..=p).rev() {
            let lo = knots[j + k - p];
            let a = (u - lo) / (knots[j + 1 + k - r] - lo);
            d[j] = d[j - 1] * (V::Scalar::ONE - a) + d[j] * a;
        }
    }
    d[p]
}

impl<V: VectorSpace> Curve for BSpline<V> {
    type Param = V::Scalar;
    type Point = V;
    fn domain(&self) -> Interval<V::Scalar> {
        Interval::ordered(self.knots[self.degree], self.knots[self.points.len()])
    }
    fn sample(&self, u: V::Scalar) -> V {
        let u = self.clamp(u);
        let (p, k) = (self.degree, self.find_span(u));
        let mut d = [V::ZERO; MAX_DEGREE + 1];
        d[..=p].copy_from_slice(&self.points[k - p..=k]);
        de_boor(p, &self.knots, k, &mut d, u)
    }
}

impl<V: VectorSpace> CurveDeriv for BSpline<V> {
    fn deriv(&self, u: V::Scalar) -> V {
        let u = self.clamp(u);
        let (p, k) = (self.degree, self.find_span(u));
        let pf = V::Scalar::from_usize(p);
        let mut d = [V::ZERO; MAX_DEGREE + 1];
        for (j, dj) in d.iter_mut().enumerate().take(p) {
            let i = j + k - p;
            let span = self.knots[i + p + 1] - self.knots[i + 1];
            *dj = (self.points[i + 1] - self.points[i]) * (pf / span);
        }
        if p == 1 {
            return d[0];
        }
        de_boor(p - 1, &self.knots[1..], k - 1, &mut d, u)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivative_matches_difference() {
        let s = BSpline::clamped_uniform(3, &[0.0_f64, 2.0, -1.0, 4.0, 3.0, 0.5]).unwrap();
        let (lo, hi) = (s.domain().start(), s.domain().end());
        for i in 1..40 {
            let u = lo + (hi - lo) * i as f64 / 40.0;
            let h = 1e-6;
            let fd = (s.sample(u + h) - s.sample(u - h)) / (2.0 * h);
            assert!(
                (fd - s.deriv(u)).abs() < 1e-5,
                "{u}: {fd} vs {}",
                s.deriv(u)
            );
        }
    }

    #[test]
    fn rejects_bad_knots() {
        assert!(BSpline::new(2, vec![0.0_f32, 1.0, 0.5, 2.0, 3.0, 4.0], vec![0.0_f32; 3]).is_err());
        assert!(BSpline::new(2, vec![0.0_f32; 6], vec![0.0_f32; 3]).is_err());
        assert!(BSpline::new(9, vec![0.0_f32; 6], vec![0.0_f32; 3]).is_err());
        assert!(BSpline::<f32>::uniform(3, &[0.0, 1.0]).is_err());
    }
}
