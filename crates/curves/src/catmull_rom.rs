//! Catmull–Rom splines through a list of points (Catmull & Rom, *A class of
//! local interpolating splines*, 1974), uniform and centripetal.
//!
//! **Uniform.** Segment `i` is the Hermite cubic from `Pᵢ` to `Pᵢ₊₁` with
//! the tangents `Dᵢ = ½(Pᵢ₊₁ − Pᵢ₋₁)` (`docs/curves.md`, Catmull–Rom).
//!
//! **Centripetal** (and any `α`): knots `tᵢ₊₁ = tᵢ + |Pᵢ₊₁ − Pᵢ|^α`, and
//! each segment is Barry & Goldman's pyramid (*A recursive evaluation
//! algorithm for a class of Catmull–Rom splines*, SIGGRAPH 1988): three
//! linear interpolations `A₁..A₃` over the knot spans, two blends `B₁, B₂`
//! over the double spans, one blend over the middle span. With `α = ½` the
//! segment has no cusp or self-intersection within it (Yuksel, Schaefer &
//! Keyser, *Parameterization and applications of Catmull–Rom curves*, CAD
//! 2011) — which is what uneven doodle samples need. The same segment in
//! Hermite form has tangents (per unit of the segment's own parameter)
//!
//! ```text
//! m₁ = (t₂−t₁)·[(P₁−P₀)/(t₁−t₀) − (P₂−P₀)/(t₂−t₀) + (P₂−P₁)/(t₂−t₁)]
//! m₂ = (t₂−t₁)·[(P₂−P₁)/(t₂−t₁) − (P₃−P₁)/(t₃−t₁) + (P₃−P₂)/(t₃−t₂)]
//! ```
//!
//! which is how segments are stored (power-basis coefficients, so a sample
//! is one Horner evaluation); [`CatmullRom::eval_pyramid`] is the pyramid
//! itself, kept as the reference.
//!
//! **Ends.** The first and last points have no outer neighbour; we add the
//! mirrored phantoms `P₋₁ = 2P₀ − P₁` and `Pₙ = 2Pₙ₋₁ − Pₙ₋₂` (as Bevy does),
//! so the end tangent is the chord to the neighbour, `P₁ − P₀` in the
//! uniform case, and the curve starts moving straight at its neighbour.
//!
//! The curve's parameter is the knot parameter, `t₀ = 0` at the first
//! point and `tᵢ` at `Pᵢ` ([`CatmullRom::knot`]): `[0, n − 1]` when uniform,
//! `[0, Σ|ΔP|^½]` when centripetal. In it the spline is C1 (a per-segment
//! `[0, 1]` parameter would only be G1 at the points where spans differ).

use super::curve::{Curve, CurveDeriv, Interval};
use super::hermite::{CubicHermite, horner};
use super::space::{Scalar, VectorSpace};
use super::{CurveError, clamp_param, first_non_finite};

/// How knot spacing follows the points: `Δtᵢ = |Pᵢ₊₁ − Pᵢ|^α`.
///
/// ```
/// use doodle_curves::Parameterization;
/// assert_eq!(Parameterization::Centripetal.alpha(), 0.5);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Parameterization {
    /// `α = 0`: equal spans, `Dᵢ = ½(Pᵢ₊₁ − Pᵢ₋₁)`.
    Uniform,
    /// `α = ½`: no cusps or loops within a segment (Yuksel et al. 2011).
    Centripetal,
    /// `α = 1`: spans proportional to chord length.
    Chordal,
    /// Any `α ∈ [0, 1]`.
    Alpha(f64),
}

impl Parameterization {
    /// The exponent `α`.
    pub fn alpha(self) -> f64 {
        match self {
            Self::Uniform => 0.0,
            Self::Centripetal => 0.5,
            Self::Chordal => 1.0,
            Self::Alpha(a) => a,
        }
    }
}

/// A Catmull–Rom spline through its points.
///
/// ```
/// use glam::Vec2;
/// use doodle_curves::{CatmullRom, Curve, Parameterization};
/// let pts = [Vec2::ZERO, Vec2::new(1.0, 1.0), Vec2::new(2.0, 0.0), Vec2::new(8.0, 1.0)];
/// let c = CatmullRom::new(&pts, Parameterization::Centripetal)?;
/// assert_eq!(c.domain().start(), 0.0);
/// assert!((c.sample(c.knot(1)) - pts[1]).length() < 1e-6);
/// let mid = 0.5 * (c.knot(1) + c.knot(2));
/// assert!((c.sample(mid) - c.eval_pyramid(mid)).length() < 1e-5);
/// let uniform = CatmullRom::new(&pts, Parameterization::Uniform)?;
/// assert_eq!(uniform.domain().end(), 3.0);
/// # Ok::<(), doodle_curves::CurveError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct CatmullRom<V: VectorSpace> {
    points: Vec<V>,
    /// Knots of the extended list `P₋₁, P₀, …, Pₙ` (n + 2 of them).
    knots: Vec<V::Scalar>,
    /// Power-basis coefficients of each segment in its own `u ∈ [0, 1]`.
    segments: Vec<[V; 4]>,
}

impl<V: VectorSpace> CatmullRom<V> {
    /// Builds the spline through `points` (at least 2, all finite).
    pub fn new(points: &[V], param: Parameterization) -> Result<Self, CurveError> {
        let n = points.len();
        if n < 2 {
            return Err(CurveError::TooFewPoints { needed: 2, got: n });
        }
        if let Some(index) = first_non_finite(points) {
            return Err(CurveError::NonFinite { index });
        }
        let alpha = param.alpha();
        if !(0.0..=1.0).contains(&alpha) {
            return Err(CurveError::BadAlpha(alpha));
        }
        let ext = extended(points);
        let knots = knots(&ext, alpha);
        let segments = (0..n - 1)
            .map(|i| segment(&ext[i..i + 4], &knots[i..i + 4]).coefficients())
            .collect();
        Ok(Self {
            points: points.to_vec(),
            knots,
            segments,
        })
    }

    /// The points it passes through.
    pub fn points(&self) -> &[V] {
        &self.points
    }

    /// The parameter at point `i` (clamped index).
    pub fn knot(&self, i: usize) -> V::Scalar {
        self.knots[i.min(self.points.len() - 1) + 1]
    }

    /// Segment `i` as a Hermite cubic on its own `u ∈ [0, 1]` (clamped
    /// index; tangents per unit of `u`).
    pub fn segment(&self, i: usize) -> CubicHermite<V> {
        let i = i.min(self.segments.len() - 1);
        let [a0, a1, a2, a3] = self.segments[i];
        // Invert `coefficients`: p1 = Σa, m1 = a1 + 2a2 + 3a3.
        CubicHermite::new(a0, a0 + a1 + a2 + a3, a1, a1 + a2 + a2 + a3 + a3 + a3)
    }

    /// Barry & Goldman's pyramid at `t` (the reference form; `eval` gives
    /// the same curve through the Hermite form, to rounding).
    pub fn eval_pyramid(&self, t: V::Scalar) -> V {
        let (i, u, _) = self.locate(t);
        let ext = extended_window(&self.points, i);
        let k = &self.knots[i..i + 4];
        let s = k[1] + (k[2] - k[1]) * u;
        let lerp = |a: V, b: V, ta: V::Scalar, tb: V::Scalar| {
            let w = (s - ta) / (tb - ta);
            a * (V::Scalar::ONE - w) + b * w
        };
        let a1 = lerp(ext[0], ext[1], k[0], k[1]);
        let a2 = lerp(ext[1], ext[2], k[1], k[2]);
        let a3 = lerp(ext[2], ext[3], k[2], k[3]);
        let b1 = lerp(a1, a2, k[0], k[2]);
        let b2 = lerp(a2, a3, k[1], k[3]);
        lerp(b1, b2, k[1], k[2])
    }

    /// `(segment, u ∈ [0, 1], du/dt)` for a parameter, clamped to the
    /// domain.
    #[inline]
    fn locate(&self, t: V::Scalar) -> (usize, V::Scalar, V::Scalar) {
        let segs = self.segments.len();
        let k = &self.knots;
        let t = clamp_param(t, k[1], k[segs + 1]);
        let i = k[2..segs + 1].partition_point(|&x| x <= t);
        let inv = V::Scalar::ONE / (k[i + 2] - k[i + 1]);
        (i, (t - k[i + 1]) * inv, inv)
    }
}

impl<V: VectorSpace> Curve for CatmullRom<V> {
    type Param = V::Scalar;
    type Point = V;
    fn domain(&self) -> Interval<V::Scalar> {
        Interval::ordered(self.knots[1], self.knots[self.points.len()])
    }
    #[inline]
    fn sample(&self, t: V::Scalar) -> V {
        let (i, u, _) = self.locate(t);
        horner(&self.segments[i], u)
    }
}

impl<V: VectorSpace> CurveDeriv for CatmullRom<V> {
    /// `dC/dt = dC/du · du/dt`.
    fn deriv(&self, t: V::Scalar) -> V {
        let (i, u, inv) = self.locate(t);
        let [_, a1, a2, a3] = self.segments[i];
        let two = V::Scalar::ONE + V::Scalar::ONE;
        (a1 + (a2 * two + a3 * (two + V::Scalar::ONE) * u) * u) * inv
    }
}

/// `P₋₁, P₀, …, Pₙ₋₁, Pₙ` with mirrored phantom ends.
fn extended<V: VectorSpace>(p: &[V]) -> Vec<V> {
    let n = p.len();
    let mut e = Vec::with_capacity(n + 2);
    e.push(p[0] + p[0] - p[1]);
    e.extend_from_slice(p);
    e.push(p[n - 1] + p[n - 1] - p[n - 2]);
    e
}

/// The four extended points around segment `i` without allocating.
fn extended_window<V: VectorSpace>(p: &[V], i: usize) -> [V; 4] {
    let n = p.len();
    let at = |j: usize| -> V {
        // j indexes the extended list: 0 is P₋₁, n + 1 is Pₙ.
        if j == 0 {
            p[0] + p[0] - p[1]
        } else if j == n + 1 {
            p[n - 1] + p[n - 1] - p[n - 2]
        } else {
            p[j - 1]
        }
    };
    [at(i), at(i + 1), at(i + 2), at(i + 3)]
}

/// Cumulative knots `tᵢ₊₁ = tᵢ + |Pᵢ₊₁ − Pᵢ|^α`. A zero span (repeated
/// point) would divide by zero in the pyramid, so spans are floored at a
/// millionth of the largest (all-zero spans become 1).
fn knots<V: VectorSpace>(ext: &[V], alpha: f64) -> Vec<V::Scalar> {
    let spans: Vec<f64> = ext
        .windows(2)
        .map(|w| (w[1] - w[0]).norm().to_f64().powf(alpha))
        .collect();
    let max = spans.iter().cloned().fold(0.0, f64::max);
    let floor = if max > 0.0 { max * 1e-6 } else { 1.0 };
    // P₀ at 0, so P₋₁ is at minus the first span.
    let mut t = -spans[0].max(floor);
    let mut k = Vec::with_capacity(ext.len());
    k.push(V::Scalar::from_f64(t));
    for s in spans {
        t += s.max(floor);
        k.push(V::Scalar::from_f64(t));
    }
    k
}

/// The Hermite form of the segment between `p[1]` and `p[2]`.
fn segment<V: VectorSpace>(p: &[V], t: &[V::Scalar]) -> CubicHermite<V> {
    let (d0, d1, d2) = (t[1] - t[0], t[2] - t[1], t[3] - t[2]);
    let m1 = ((p[1] - p[0]) * (V::Scalar::ONE / d0)
        - (p[2] - p[0]) * (V::Scalar::ONE / (t[2] - t[0])))
        * d1
        + (p[2] - p[1]);
    let m2 = (p[2] - p[1])
        + ((p[3] - p[2]) * (V::Scalar::ONE / d2)
            - (p[3] - p[1]) * (V::Scalar::ONE / (t[3] - t[1])))
            * d1;
    CubicHermite::new(p[1], p[2], m1, m2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    #[test]
    fn uniform_tangent_is_the_half_chord() {
        let p = [0.0_f64, 1.0, 4.0, 9.0];
        let c = CatmullRom::new(&p, Parameterization::Uniform).unwrap();
        assert!((c.deriv(1.0) - 0.5 * (4.0 - 0.0)).abs() < 1e-12);
        // End: chord to the neighbour.
        assert!((c.deriv(0.0) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn repeated_points_stay_finite() {
        let p = [DVec2::ZERO, DVec2::ZERO, DVec2::ONE, DVec2::ONE];
        let c = CatmullRom::new(&p, Parameterization::Centripetal).unwrap();
        for i in 0..=30 {
            assert!(c.sample(i as f64 / 10.0).is_finite());
        }
    }

    #[test]
    fn rejects_bad_input() {
        assert!(CatmullRom::<f32>::new(&[1.0], Parameterization::Uniform).is_err());
        assert!(CatmullRom::new(&[1.0, f32::NAN], Parameterization::Uniform).is_err());
    }
}
