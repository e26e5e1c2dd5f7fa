//! The one curve interface: a value `C(t)` for every parameter `t` of a
//! closed [`Interval`] (after bevy_math's `Curve<T>` and kurbo's
//! `ParamCurve`; see `docs/curves.md`).
//!
//! Everything that is evaluated over a parameter implements [`Curve`]:
//! the spline types (Hermite, Catmull–Rom, Bézier, B-spline, NURBS), the
//! keyframe [`Track`](crate::Track), the easings and timing curves
//! (`s(t)` on `[0, 1]`), and the [`Retimed`](crate::Retimed) adaptor. A
//! curve that also knows its derivative implements [`CurveDeriv`], and
//! every such curve gets arc length with an explicit accuracy
//! ([`ParamCurveArclen`](crate::arclen::ParamCurveArclen)).

use thiserror::Error;

use super::space::{Scalar, VectorSpace};

/// A closed parameter interval `[start, end]` with `start ≤ end`, both
/// finite.
///
/// ```
/// use doodle_curves::Interval;
/// let i = Interval::new(1.0_f32, 3.0)?;
/// assert_eq!(i.length(), 2.0);
/// assert_eq!(i.clamp(5.0), 3.0);
/// assert_eq!(i.clamp(f32::NAN), 1.0); // NaN goes to the start
/// assert!(Interval::new(2.0_f32, 1.0).is_err());
/// # Ok::<(), doodle_curves::IntervalError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval<S> {
    start: S,
    end: S,
}

/// Why an [`Interval`] could not be made.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum IntervalError {
    /// An end is NaN or infinite.
    #[error("interval end is not finite")]
    NonFinite,
    /// `start > end`.
    #[error("interval start {start} is after its end {end}")]
    Reversed {
        /// The start, as f64.
        start: f64,
        /// The end, as f64.
        end: f64,
    },
}

impl<S: Scalar> Interval<S> {
    /// `[start, end]`; both finite, `start ≤ end`.
    pub fn new(start: S, end: S) -> Result<Self, IntervalError> {
        let (a, b) = (start.to_f64(), end.to_f64());
        if !(a.is_finite() && b.is_finite()) {
            return Err(IntervalError::NonFinite);
        }
        if a > b {
            return Err(IntervalError::Reversed { start: a, end: b });
        }
        Ok(Self { start, end })
    }

    /// `[0, 1]`, the domain of every segment, easing and timing curve.
    #[inline]
    pub fn unit() -> Self {
        Self {
            start: S::ZERO,
            end: S::ONE,
        }
    }

    /// `[start, end]` from ends the caller knows are ordered and finite
    /// (checked in debug builds).
    #[inline]
    pub(crate) fn ordered(start: S, end: S) -> Self {
        debug_assert!(start <= end);
        Self { start, end }
    }

    /// The start.
    #[inline]
    pub fn start(&self) -> S {
        self.start
    }

    /// The end.
    #[inline]
    pub fn end(&self) -> S {
        self.end
    }

    /// `end − start`.
    #[inline]
    pub fn length(&self) -> S {
        self.end - self.start
    }

    /// Whether `t ∈ [start, end]` (false for NaN).
    #[inline]
    pub fn contains(&self, t: S) -> bool {
        t >= self.start && t <= self.end
    }

    /// `t` clamped into the interval, NaN to the start, so a NaN
    /// parameter evaluates at the start instead of spreading.
    #[inline]
    pub fn clamp(&self, t: S) -> S {
        if t >= self.start {
            if t <= self.end { t } else { self.end }
        } else {
            self.start
        }
    }

    /// The parameter a fraction `f ∈ [0, 1]` of the way along.
    #[inline]
    pub fn lerp(&self, f: S) -> S {
        self.start + (self.end - self.start) * f
    }
}

/// A parametric curve `C(t)` over a closed [`Interval`].
///
/// `sample` clamps `t` into the domain (NaN gives the start), so every
/// curve is total: a track holds its first and last values outside its
/// keys, an easing is flat outside `[0, 1]`.
///
/// ```
/// use glam::Vec2;
/// use doodle_curves::{CubicBez, Curve, CurveDeriv, Easing, Interp, Track};
/// let c = CubicBez::new(Vec2::ZERO, Vec2::X, Vec2::ONE, Vec2::Y);
/// assert_eq!(c.domain().end(), 1.0);
/// assert_eq!(c.sample(0.0), Vec2::ZERO);
/// assert_eq!(c.deriv(0.0), Vec2::X * 3.0);
/// // Tracks and easings are curves too.
/// let track = Track::from_values(&[0.0, 2.0], &[0.0_f32, 4.0], Interp::Linear)?;
/// assert_eq!(track.sample(1.0), 2.0);
/// assert_eq!(Easing::Linear.sample(0.25), 0.25);
/// # Ok::<(), doodle_curves::TrackError>(())
/// ```
pub trait Curve {
    /// The parameter's type.
    type Param: Scalar;
    /// The values the curve takes.
    type Point: Copy;
    /// The parameter interval.
    fn domain(&self) -> Interval<Self::Param>;
    /// `C(t)`, with `t` clamped into [`domain`](Self::domain).
    fn sample(&self, t: Self::Param) -> Self::Point;
}

/// A curve with a derivative `C'(t) = dC/dt` (kurbo's `ParamCurveDeriv`).
pub trait CurveDeriv: Curve<Point: VectorSpace> {
    /// `C'(t)`, with `t` clamped into the domain.
    fn deriv(&self, t: Self::Param) -> Self::Point;
}

/// A timing curve `s(t)`: normalised time in, normalised distance out, on
/// the unit interval with `s(0) = 0` and `s(1) = 1` (the easings and
/// [`TimingCurve`](crate::TimingCurve)). A marker: its values are
/// [`Curve::sample`].
///
/// ```
/// use doodle_curves::{Curve, Easing, TimingFn};
/// fn halfway<F: TimingFn>(f: &F) -> f64 { f.sample(0.5) }
/// assert_eq!(halfway(&Easing::Linear), 0.5);
/// ```
pub trait TimingFn: Curve<Param = f64, Point = f64> {}

/// `&C` is a curve wherever `C` is, so adaptors can borrow.
impl<C: Curve + ?Sized> Curve for &C {
    type Param = C::Param;
    type Point = C::Point;
    #[inline]
    fn domain(&self) -> Interval<C::Param> {
        (**self).domain()
    }
    #[inline]
    fn sample(&self, t: C::Param) -> C::Point {
        (**self).sample(t)
    }
}

impl<C: CurveDeriv + ?Sized> CurveDeriv for &C {
    #[inline]
    fn deriv(&self, t: C::Param) -> C::Point {
        (**self).deriv(t)
    }
}

impl<F: TimingFn + ?Sized> TimingFn for &F {}
