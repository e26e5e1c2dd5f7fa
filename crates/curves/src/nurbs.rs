//! NURBS: non-uniform rational B-splines (Piegl & Tiller, *The NURBS Book*,
//! 2nd ed. 1997, ch. 4; eq. 4.2 and 4.8 for the derivative).
//!
//! With weights `wᵢ > 0`,
//!
//! ```text
//! C(u) = Σ Nᵢ,ₚ(u)·wᵢ·Pᵢ / Σ Nᵢ,ₚ(u)·wᵢ  =  A(u) / w(u)
//! C'(u) = (A'(u) − w'(u)·C(u)) / w(u)
//! ```
//!
//! i.e. a B-spline of the homogeneous points `(wᵢPᵢ, wᵢ)` projected back
//! (a B-spline in projective coordinates: `docs/curves.md`, NURBS). That is
//! how it is computed: one de Boor pass in homogeneous space, one divide.
//! Conics are exact: the quarter circle with points `(1,0), (1,1), (0,1)`,
//! weights `(1, √2/2, 1)` and knots `(0,0,0,1,1,1)` lies on the unit circle
//! (we measure at most 1.8e-7 relative in f32, 2.2e-16 in f64).

use std::cmp::Ordering;
use std::ops::{Add, Mul, Sub};

use super::CurveError;
use super::bspline::BSpline;
use super::curve::{Curve, CurveDeriv, Interval};
use super::space::{Scalar, VectorSpace};

/// A point in homogeneous coordinates `(w·P, w)`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Homogeneous<V: VectorSpace>(V, V::Scalar);

impl<V: VectorSpace> Add for Homogeneous<V> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self(self.0 + o.0, self.1 + o.1)
    }
}
impl<V: VectorSpace> Sub for Homogeneous<V> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self(self.0 - o.0, self.1 - o.1)
    }
}
impl<V: VectorSpace> Mul<V::Scalar> for Homogeneous<V> {
    type Output = Self;
    #[inline]
    fn mul(self, s: V::Scalar) -> Self {
        Self(self.0 * s, self.1 * s)
    }
}
impl<V: VectorSpace> VectorSpace for Homogeneous<V> {
    type Scalar = V::Scalar;
    const ZERO: Self = Self(V::ZERO, V::Scalar::ZERO);
    fn dot(self, o: Self) -> V::Scalar {
        self.0.dot(o.0) + self.1 * o.1
    }
    fn zip_with(self, o: Self, mut f: impl FnMut(V::Scalar, V::Scalar) -> V::Scalar) -> Self {
        let w = f(self.1, o.1);
        Self(self.0.zip_with(o.0, f), w)
    }
    fn is_finite_all(self) -> bool {
        self.0.is_finite_all() && self.1.is_finite()
    }
}

/// A rational B-spline.
///
/// ```
/// use glam::DVec2;
/// use doodle_curves::{Curve, Nurbs};
/// let quarter = Nurbs::new(
///     2,
///     vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0],
///     &[DVec2::X, DVec2::ONE, DVec2::Y],
///     &[1.0, std::f64::consts::FRAC_1_SQRT_2, 1.0],
/// )?;
/// assert!((quarter.sample(0.3).length() - 1.0).abs() < 1e-12);
/// # Ok::<(), doodle_curves::CurveError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Nurbs<V: VectorSpace> {
    homogeneous: BSpline<Homogeneous<V>>,
}

impl<V: VectorSpace> Nurbs<V> {
    /// A NURBS curve: the [`BSpline::new`] rules for degree, knots and
    /// points, plus one positive finite weight per point.
    pub fn new(
        degree: usize,
        knots: Vec<V::Scalar>,
        points: &[V],
        weights: &[V::Scalar],
    ) -> Result<Self, CurveError> {
        if weights.len() != points.len() {
            return Err(CurveError::WeightCount {
                points: points.len(),
                weights: weights.len(),
            });
        }
        if let Some(index) = weights
            .iter()
            .position(|w| w.partial_cmp(&V::Scalar::ZERO) != Some(Ordering::Greater))
        {
            return Err(CurveError::BadWeight { index });
        }
        if let Some(index) = weights.iter().position(|w| !w.is_finite()) {
            return Err(CurveError::NonFinite { index });
        }
        let h = points
            .iter()
            .zip(weights)
            .map(|(&p, &w)| Homogeneous(p * w, w))
            .collect();
        Ok(Self {
            homogeneous: BSpline::new(degree, knots, h)?,
        })
    }

    /// Weights all 1: the same curve as the plain B-spline.
    pub fn from_bspline(s: &BSpline<V>) -> Self {
        Self {
            homogeneous: s.map_points(|&p| Homogeneous(p, V::Scalar::ONE)),
        }
    }

    /// `(A(u), w(u), A'(u), w'(u))`.
    fn parts(&self, u: V::Scalar) -> (V, V::Scalar, V, V::Scalar) {
        let Homogeneous(a, w) = self.homogeneous.sample(u);
        let Homogeneous(da, dw) = self.homogeneous.deriv(u);
        (a, w, da, dw)
    }
}

impl<V: VectorSpace> Curve for Nurbs<V> {
    type Param = V::Scalar;
    type Point = V;
    fn domain(&self) -> Interval<V::Scalar> {
        self.homogeneous.domain()
    }
    fn sample(&self, u: V::Scalar) -> V {
        let Homogeneous(a, w) = self.homogeneous.sample(u);
        a * (V::Scalar::ONE / w)
    }
}

impl<V: VectorSpace> CurveDeriv for Nurbs<V> {
    fn deriv(&self, u: V::Scalar) -> V {
        let (a, w, da, dw) = self.parts(u);
        let inv = V::Scalar::ONE / w;
        (da - a * (dw * inv)) * inv
    }
}
