//! One segment of a [`Track`](super::Track) as sampling reads it.

use super::{Interp, Key, TrackValue};
use crate::hermite::CubicHermite;

#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum SegKind {
    /// Horner on the coefficients (constant, straight lines, Hermite,
    /// Catmull–Rom).
    Cubic,
    /// `T::interpolate(c[0], c[1], u)` (slerp).
    Interpolate,
    /// `lerp(c[0], c[1], s(u))` with the start key's easing.
    Ease,
}

/// One segment as sampling reads it: its power-basis coefficients in
/// `u = (t − t0)·inv_dt ∈ [0, 1)` and its span `[t0, t1)`, in one record,
/// so that finding and evaluating a segment touches one cache line (two
/// at most), where separate arrays of times and coefficients cost a load
/// in each.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Segment<T> {
    pub(super) c: [T; 4],
    pub(super) t0: f32,
    pub(super) t1: f32,
    pub(super) inv_dt: f32,
    pub(super) kind: SegKind,
}

impl<T: TrackValue> Segment<T> {
    /// Whether `t` is in `[t0, t1)` (false for NaN).
    #[inline(always)]
    pub(super) fn holds(&self, t: f32) -> bool {
        t >= self.t0 && t < self.t1
    }

    /// `u` at `t`, exactly `(t − t0)·inv_dt` (the exports' bytes depend on
    /// this arithmetic, so every path computes it the same way).
    #[inline(always)]
    pub(super) fn u(&self, t: f32) -> f32 {
        (t - self.t0) * self.inv_dt
    }

    /// The segment from key `a` to key `b` (their tangents already filled).
    pub(super) fn between(a: &Key<T>, b: &Key<T>) -> Self {
        let (kind, c) = coefficients(a, b);
        Segment {
            c,
            t0: a.time,
            t1: b.time,
            inv_dt: 1.0 / (b.time - a.time),
            kind,
        }
    }
}

/// The power-basis coefficients of the segment from `a` to `b`, and how
/// they are evaluated.
fn coefficients<T: TrackValue>(a: &Key<T>, b: &Key<T>) -> (SegKind, [T; 4]) {
    let dt = b.time - a.time;
    let zero = T::ZERO;
    match a.interp {
        Interp::Constant => (SegKind::Cubic, [a.value, zero, zero, zero]),
        Interp::Linear if T::LINEAR_IS_LERP => {
            (SegKind::Cubic, [a.value, b.value - a.value, zero, zero])
        }
        Interp::Linear => (SegKind::Interpolate, [a.value, b.value, zero, zero]),
        Interp::Ease(_) => (SegKind::Ease, [a.value, b.value, zero, zero]),
        Interp::Hermite | Interp::CatmullRom => {
            let m0 = a.tangent.unwrap_or(zero) * dt;
            let m1 = b.tangent.unwrap_or(zero) * dt;
            (
                SegKind::Cubic,
                CubicHermite::new(a.value, b.value, m0, m1).coefficients(),
            )
        }
    }
}
