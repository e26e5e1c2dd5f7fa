//! Keyframes, interpolation, rotations and timing curves: the layer beneath
//! every stage (see `lesson-animation-curves.txt`).
//!
//! The pieces, one module per curve type (kurbo-style small `Copy` values
//! where a curve has a fixed size, owned splines where it has many points):
//!
//! - [`space`]: [`Scalar`] and [`VectorSpace`], the values curves move
//!   through (f32/f64, glam vectors, quaternions as 4-vectors).
//! - [`hermite`]: the cubic Hermite basis and segment.
//! - [`catmull_rom`]: Catmull–Rom splines through points, uniform and
//!   centripetal.
//! - [`bezier`]: cubic Bézier with de Casteljau subdivision.
//! - [`bspline`] and [`nurbs`]: B-splines (de Boor) and rational B-splines.
//! - [`arclen`]: arc-length tables and distance → parameter cursors.
//! - [`easing`] and [`timing`]: slow-in/slow-out `s(t)` curves, named or
//!   read from data, and the lesson's `x(T) = x(d(t(T)))`.
//! - [`rotation`] and [`dual_quat`]: slerp, axis–angle, Euler angles,
//!   planar angle tracks, dual quaternions (ScLERP, DLB).
//! - [`track`] and [`clip`]: keyframe tracks with cursors, and the clip
//!   file format (`.clip.ron`, `.clip.json`).
//!
//! Every approximate answer takes an explicit accuracy, and every
//! constructor that can be handed bad input returns a [`CurveError`] (or the
//! track's and clip's own errors) instead of panicking.

pub mod arclen;
pub mod bezier;
pub mod bspline;
pub mod catmull_rom;
pub mod clip;
pub mod dual_quat;
pub mod easing;
pub mod hermite;
pub mod monotone;
pub mod nurbs;
pub mod planar;
pub mod rotation;
pub mod space;
pub mod timing;
pub mod track;

pub use arclen::{ArcLength, ArcLengthCursor};
pub use bezier::CubicBez;
pub use bspline::BSpline;
pub use catmull_rom::{CatmullRom, Parameterization};
pub use clip::{AnyTrack, Clip, ClipError, ClipFormat};
pub use dual_quat::DualQuat;
pub use easing::{CubicBezierEasing, EaseFamily, EaseMode, Easing};
pub use hermite::CubicHermite;
pub use nurbs::Nurbs;
pub use rotation::{AxisAngle, SlerpPath};
pub use space::{Scalar, VectorSpace};
pub use timing::{Retimed, TimingCurve, TimingFn};
pub use track::{Interp, Key, Track, TrackCursor, TrackError, TrackValue};

use thiserror::Error;

/// A parametric curve `C(t)` over a closed parameter interval.
///
/// ```
/// use glam::Vec2;
/// use doodle_curves::{CubicBez, Curve};
/// let c = CubicBez::new(Vec2::ZERO, Vec2::X, Vec2::ONE, Vec2::Y);
/// assert_eq!(c.domain(), (0.0, 1.0));
/// assert_eq!(c.eval(0.0), Vec2::ZERO);
/// assert_eq!(c.deriv(0.0), Vec2::X * 3.0);
/// ```
pub trait Curve {
    /// The space the curve moves through.
    type Point: VectorSpace;
    /// `[t_min, t_max]`; evaluation outside it clamps to it.
    fn domain(&self) -> (Param<Self>, Param<Self>);
    /// `C(t)`.
    fn eval(&self, t: Param<Self>) -> Self::Point;
    /// `C'(t) = dC/dt`.
    fn deriv(&self, t: Param<Self>) -> Self::Point;
}

/// The parameter type of a curve: its point space's scalar.
pub type Param<C> = <<C as Curve>::Point as VectorSpace>::Scalar;

/// Why a curve could not be built.
///
/// ```
/// use doodle_curves::{CatmullRom, CurveError, Parameterization};
/// let err = CatmullRom::<f32>::new(&[1.0], Parameterization::Uniform).unwrap_err();
/// assert_eq!(err, CurveError::TooFewPoints { needed: 2, got: 1 });
/// ```
#[derive(Debug, Clone, PartialEq, Error)]
pub enum CurveError {
    /// Fewer control points than the curve type needs.
    #[error("too few points: need at least {needed}, got {got}")]
    TooFewPoints {
        /// The minimum.
        needed: usize,
        /// What was given.
        got: usize,
    },
    /// A point, weight, knot or parameter was NaN or infinite.
    #[error("non-finite value at index {index}")]
    NonFinite {
        /// Index of the first offending value.
        index: usize,
    },
    /// A knot vector that is decreasing, of the wrong length, or whose
    /// domain is empty.
    #[error("bad knot vector: {0}")]
    BadKnots(&'static str),
    /// A NURBS weight that is not strictly positive.
    #[error("weight {index} is not positive")]
    BadWeight {
        /// Index of the weight.
        index: usize,
    },
    /// A degree of 0 or above [`bspline::MAX_DEGREE`].
    #[error("degree {0} is not supported (1 to {max})", max = bspline::MAX_DEGREE)]
    BadDegree(usize),
    /// An argument outside its documented range.
    #[error("{0}")]
    OutOfRange(&'static str),
}

/// Clamps `t` into `[lo, hi]`, mapping NaN to `lo` so every curve is NaN
/// safe: a NaN parameter evaluates at the start instead of spreading.
#[inline]
pub(crate) fn clamp_param<S: Scalar>(t: S, lo: S, hi: S) -> S {
    if t >= lo {
        if t <= hi { t } else { hi }
    } else {
        lo
    }
}

/// Index of the first non-finite value, if any.
pub(crate) fn first_non_finite<V: VectorSpace>(points: &[V]) -> Option<usize> {
    points.iter().position(|p| !p.is_finite_all())
}
