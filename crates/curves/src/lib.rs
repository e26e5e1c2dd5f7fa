//! Keyframes, interpolation, rotations and timing curves: the layer beneath
//! every stage. The formulas, their sources and their accuracy contracts
//! are in `docs/curves.md`.
//!
//! One interface, [`Curve`] (after bevy_math's `Curve<T>` and kurbo's
//! `ParamCurve`): a value for every parameter of a closed [`Interval`].
//! Every type below that is evaluated over a parameter implements it, and
//! those with a derivative ([`CurveDeriv`]) get arc length with an
//! explicit accuracy ([`ParamCurveArclen`]).
//!
//! The pieces, one module per curve type (kurbo-style small `Copy` values
//! where a curve has a fixed size, owned splines where it has many points):
//!
//! - [`curve`]: [`Curve`], [`CurveDeriv`], [`TimingFn`] and [`Interval`].
//! - [`space`]: [`Scalar`] and [`VectorSpace`], the values curves move
//!   through (f32/f64, glam vectors, quaternions as 4-vectors).
//! - [`hermite`]: the cubic Hermite basis and segment.
//! - [`catmull_rom`]: Catmull–Rom splines through points, uniform and
//!   centripetal.
//! - [`bezier`]: cubic Bézier with de Casteljau subdivision.
//! - [`bspline`] and [`nurbs`]: B-splines (de Boor) and rational B-splines.
//! - [`arclen`]: arc-length tables and distance → parameter cursors.
//! - [`easing`] and [`timing`]: slow-in/slow-out `s(t)` curves, named or
//!   read from data, and the retimed path `x(T) = x(d(L·s(T)))`.
//! - [`rotation`] and [`dual_quat`]: slerp and nlerp behind
//!   [`RotationInterp`], axis–angle, Euler angles, dual quaternions (ScLERP,
//!   DLB); [`planar`]: planar angle tracks and [`planar::MAX_KEY_STEP`].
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
pub mod curve;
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

pub use arclen::{ArcLength, ArcLengthCursor, ParamCurveArclen};
pub use bezier::CubicBez;
pub use bspline::BSpline;
pub use catmull_rom::{CatmullRom, Parameterization};
pub use clip::{AnyTrack, Clip, ClipError, ClipFormat};
pub use curve::{Curve, CurveDeriv, Interval, IntervalError, TimingFn};
pub use dual_quat::DualQuat;
pub use easing::{CubicBezierEasing, EaseFamily, EaseMode, Easing, smoothstep};
pub use hermite::CubicHermite;
pub use nurbs::Nurbs;
pub use rotation::{AxisAngle, Nlerp, RotationInterp, Slerp, SlerpPath};
pub use space::{Scalar, VectorSpace};
pub use timing::{Retimed, TimingCurve};
pub use track::{Interp, Key, Track, TrackCursor, TrackError, TrackValue};

use thiserror::Error;

/// Why a curve could not be built or measured.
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
    /// A knot vector of the wrong length (a B-spline of degree `p` with
    /// `n` points needs `n + p + 1` knots).
    #[error("need {needed} knots, got {got}")]
    KnotCount {
        /// `points + degree + 1`.
        needed: usize,
        /// What was given.
        got: usize,
    },
    /// A knot smaller than the one before it.
    #[error("knot {index} is smaller than knot {prev}", prev = index - 1)]
    KnotsDecreasing {
        /// The first knot below its predecessor.
        index: usize,
    },
    /// Knots `u_p` and `u_n` coincide: the curve's domain is empty.
    #[error("the knots leave an empty domain")]
    EmptyDomain,
    /// A NURBS weight that is not strictly positive.
    #[error("weight {index} is not positive")]
    BadWeight {
        /// Index of the weight.
        index: usize,
    },
    /// Weights and points of different counts.
    #[error("{points} points but {weights} weights")]
    WeightCount {
        /// Number of points.
        points: usize,
        /// Number of weights.
        weights: usize,
    },
    /// A degree of 0 or above [`bspline::MAX_DEGREE`].
    #[error("degree {0} is not supported (1 to {max})", max = bspline::MAX_DEGREE)]
    BadDegree(usize),
    /// A Catmull–Rom exponent `α` outside `[0, 1]`.
    #[error("Catmull–Rom alpha {0} is outside [0, 1]")]
    BadAlpha(f64),
    /// An accuracy that is not positive and finite.
    #[error("accuracy {0} is not positive and finite")]
    BadAccuracy(f64),
    /// A curve's domain is not a finite interval.
    #[error("bad curve domain: {0}")]
    Domain(#[from] IntervalError),
    /// A maximum key step outside `(0, π)`.
    #[error("maximum key step {0} is outside (0, π)")]
    BadMaxStep(f32),
    /// Timing samples whose distance never grows.
    #[error("timing samples do not move")]
    NoMotion,
    /// CSS `cubic-bezier` with `x1` or `x2` outside `[0, 1]`.
    #[error("cubic-bezier x1 = {x1} and x2 = {x2} must be in [0, 1]")]
    CubicBezierX {
        /// First control point's x.
        x1: f64,
        /// Second control point's x.
        x2: f64,
    },
    /// `cubic-bezier(…)` without exactly four numbers.
    #[error("cubic-bezier needs four numbers")]
    CubicBezierArgs,
    /// An easing name that is none of the names in [`easing`].
    #[error("unknown easing name {0:?}")]
    UnknownEasing(String),
    /// A dual quaternion with a zero real part (no rotation in it).
    #[error("dual quaternion has a zero real part")]
    ZeroRealPart,
}

/// Clamps `t` into `[lo, hi]`, mapping NaN to `lo` (see
/// [`Interval::clamp`]).
#[inline]
pub(crate) fn clamp_param<S: Scalar>(t: S, lo: S, hi: S) -> S {
    Interval::ordered(lo, hi).clamp(t)
}

/// Index of the first non-finite value, if any.
pub(crate) fn first_non_finite<V: VectorSpace>(points: &[V]) -> Option<usize> {
    points.iter().position(|p| !p.is_finite_all())
}
