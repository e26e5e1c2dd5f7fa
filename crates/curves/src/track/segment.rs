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

/// One segment as sampling reads it: where it starts, `1/Δt`, and its
/// power-basis coefficients in `u = (t − t0)·inv_dt ∈ [0, 1)`, in one
/// record, so that finding and evaluating a segment touches one cache
/// line (two at most), where separate arrays of times and coefficients
/// cost a load in each. It ends where the next record starts (the track
/// keeps one more record, at the last key, for the last segment's end), and
/// its kind is kept apart (`Track::kinds`): both are needed only off the
/// hot path, which proves a time inside from `u` alone (`U_INSIDE`). 40 bytes for a `Vec2` track,
/// so 10,000 of them and a frame's worth of times stay in a 512 KB L2
/// (48 bytes with the end and kind inside did not).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Segment<T> {
    pub(super) t0: f32,
    pub(super) inv_dt: f32,
    pub(super) c: [T; 4],
}

impl<T: TrackValue> Segment<T> {
    /// `u` at `t`, exactly `(t − t0)·inv_dt` (the exports' bytes depend on
    /// this arithmetic, so every path computes it the same way).
    #[inline(always)]
    pub(super) fn u(&self, t: f32) -> f32 {
        (t - self.t0) * self.inv_dt
    }

    /// The segment from key `a` to key `b` (their tangents already filled),
    /// and its kind.
    pub(super) fn between(a: &Key<T>, b: &Key<T>) -> (Self, SegKind) {
        let (kind, c) = coefficients(a, b);
        let segment = Segment {
            t0: a.time,
            inv_dt: 1.0 / (b.time - a.time),
            c,
        };
        (segment, kind)
    }

    /// The record after the last segment: where it ends.
    pub(super) fn end(key: &Key<T>) -> Self {
        Segment {
            t0: key.time,
            inv_dt: 0.0,
            c: [key.value, T::ZERO, T::ZERO, T::ZERO],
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
