//! Arc length and its inverse: distance along a curve → parameter, for
//! constant-speed motion along a path and velocity control `s(t)` on top
//! (`docs/curves.md`, arc-length timing).
//!
//! `s(t) = ∫ |C'(τ)| dτ` has no closed form for cubics, so [`ArcLength::new`]
//! builds a table once: the domain is cut adaptively into intervals, each
//! measured by 5-point Gauss–Legendre quadrature (exact for polynomials of
//! degree 9, so the error falls like h¹⁰ on smooth speed), and on each the
//! inverse `t(s)` is the cubic Hermite interpolant of the end parameters
//! with slopes `dt/ds = 1/|C'|`. An interval is split until (a) its
//! quadrature agrees with the sum over its halves to its share of a
//! quarter of the accuracy (`accuracy/4 · width/domain`, so the errors of
//! all intervals together, which add up along the table, stay below
//! `accuracy/4`), and (b) at its quarter points the Hermite inverse lands
//! within `accuracy/8` of the distance (an error that does not add up).
//!
//! **Accuracy contract.** For every `s` in `[0, length]`, the true arc
//! length from the start to `param_at(s)` is within `accuracy` of `s`
//! (absolute, in the curve's units), and [`ArcLength::length`] is within
//! `accuracy/4` of the true length. The budget: `accuracy/4` for the
//! accumulated quadrature, `accuracy/8` for the inverse at the checked
//! points, and the rest as margin for the inverse between them and for
//! rounding. The property tests check it against an independent
//! reference, between the checked points too (on an S-shaped cubic
//! 100 units across, requests of 1e-3, 1e-6 and 1e-9 reach 5.8e-5, 1.2e-7
//! and 1.1e-10 with 48, 238 and 1480 intervals). An f32 curve's own
//! rounding, about 1e-7 of its length, is the floor: below it the table
//! refines to its depth limit and the answer is as good as the curve. A
//! curve whose speed vanishes (a cusp) is still handled: there the inverse
//! falls back to the secant slope, and the table refines down to 2⁻⁴⁰ of
//! the domain before it gives up on that interval.
//!
//! [`ParamCurveArclen`] (after kurbo's trait of that name) gives every
//! differentiable curve `arclen(accuracy)` and `inv_arclen(s, accuracy)`.
//!
//! Lookups: [`ArcLength::param_at`] is a binary search, O(log n);
//! [`ArcLengthCursor::param_at`] walks forward from the last answer, O(1)
//! amortised for increasing distances (playback).

use super::CurveError;
use super::curve::CurveDeriv;
use super::hermite::CubicHermite;
use super::space::{Scalar, VectorSpace};

/// Arc length with an explicit accuracy, for every differentiable curve
/// (kurbo's `ParamCurveArclen`). Each call builds an [`ArcLength`] table;
/// keep the table to ask many questions of one curve.
///
/// ```
/// use glam::DVec2;
/// use doodle_curves::{CubicBez, ParamCurveArclen};
/// let line = CubicBez::new(DVec2::ZERO, DVec2::X, DVec2::X * 2.0, DVec2::X * 3.0);
/// assert!((line.arclen(1e-9)? - 3.0).abs() <= 1e-9);
/// assert!((line.inv_arclen(1.5, 1e-9)? - 0.5).abs() <= 1e-9);
/// # Ok::<(), doodle_curves::CurveError>(())
/// ```
pub trait ParamCurveArclen: CurveDeriv {
    /// The length of the whole curve, within `accuracy`.
    fn arclen(&self, accuracy: f64) -> Result<f64, CurveError> {
        Ok(ArcLength::new(self, accuracy)?.length())
    }

    /// The parameter at which the length from the start is `s` (clamped to
    /// `[0, length]`), within `accuracy` in distance.
    fn inv_arclen(&self, s: f64, accuracy: f64) -> Result<Self::Param, CurveError> {
        let table = ArcLength::new(self, accuracy)?;
        Ok(Self::Param::from_f64(table.param_at(s)))
    }
}

impl<C: CurveDeriv + ?Sized> ParamCurveArclen for C {}

/// Abscissae and weights of 5-point Gauss–Legendre on `[−1, 1]`.
const GL5: [(f64, f64); 5] = [
    (0.0, 0.568_888_888_888_888_9),
    (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
    (0.906_179_845_938_664, 0.236_926_885_056_189_1),
];

/// Deepest subdivision: intervals no smaller than 2⁻⁴⁰ of the domain.
const MAX_DEPTH: u32 = 40;

/// A distance ↔ parameter table for one curve.
///
/// ```
/// use glam::DVec2;
/// use doodle_curves::{ArcLength, CubicBez, Curve};
/// let c = CubicBez::new(DVec2::ZERO, DVec2::new(0.0, 2.0), DVec2::new(3.0, 2.0), DVec2::X * 3.0);
/// let table = ArcLength::new(&c, 1e-9)?;
/// let mut cursor = table.cursor();
/// let n = 10;
/// let pts: Vec<DVec2> = (0..=n)
///     .map(|k| c.sample(cursor.param_at(table.length() * k as f64 / n as f64)))
///     .collect();
/// // Equal steps along the curve: chords of equal arcs are nearly equal.
/// let d0 = pts[0].distance(pts[1]);
/// assert!(pts.windows(2).all(|w| (w[0].distance(w[1]) - d0).abs() < 0.05 * d0));
/// # Ok::<(), doodle_curves::CurveError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ArcLength {
    /// Parameters of the interval ends, increasing.
    ts: Vec<f64>,
    /// Cumulative distance at each `ts`.
    ss: Vec<f64>,
    /// Speed `|C'|` at each `ts` (the inverse's slopes are `1/speed`).
    speeds: Vec<f64>,
    accuracy: f64,
}

struct Builder<'a, C: ?Sized> {
    curve: &'a C,
    accuracy: f64,
    /// Domain width, for each interval's share of the quadrature budget.
    width: f64,
    ts: Vec<f64>,
    ss: Vec<f64>,
    speeds: Vec<f64>,
}

impl<C: CurveDeriv + ?Sized> Builder<'_, C> {
    fn speed(&self, t: f64) -> f64 {
        self.curve.deriv(C::Param::from_f64(t)).norm().to_f64()
    }

    fn quad(&self, a: f64, b: f64) -> f64 {
        let (m, h) = ((a + b) * 0.5, (b - a) * 0.5);
        GL5.iter()
            .map(|&(x, w)| w * self.speed(m + h * x))
            .sum::<f64>()
            * h
    }

    /// Appends `(b, s_a + len)` after checking `[a, b]`, splitting if needed.
    fn interval(&mut self, a: f64, b: f64, len: f64, va: f64, vb: f64, depth: u32) {
        let m = 0.5 * (a + b);
        let (left, right) = (self.quad(a, m), self.quad(m, b));
        let vm = self.speed(m);
        let ok = depth >= MAX_DEPTH || {
            let share = (b - a) / self.width;
            let quad_ok = (left + right - len).abs() <= self.accuracy * 0.25 * share;
            let whole = left + right;
            let inv = Inverse::new(a, b, whole, va, vb);
            let q1 = self.quad(a, 0.5 * (a + m));
            let q3 = left + self.quad(m, 0.5 * (m + b));
            // Distance error ≈ parameter error × local speed.
            let err = |s: f64, t: f64, v: f64| (inv.t(s) - t).abs() * v;
            let e = err(left, m, vm)
                .max(err(q1, 0.5 * (a + m), self.speed(0.5 * (a + m))))
                .max(err(q3, 0.5 * (m + b), self.speed(0.5 * (m + b))));
            quad_ok && e <= self.accuracy * 0.125
        };
        if ok {
            let s = self.ss.last().copied().unwrap_or(0.0) + left + right;
            self.ts.push(b);
            self.ss.push(s);
            self.speeds.push(vb);
        } else {
            self.interval(a, m, left, va, vm, depth + 1);
            self.interval(m, b, right, vm, vb, depth + 1);
        }
    }
}

/// The Hermite inverse `t(s)` on one interval.
struct Inverse {
    h: CubicHermite<f64>,
    len: f64,
}

impl Inverse {
    fn new(a: f64, b: f64, len: f64, va: f64, vb: f64) -> Self {
        let secant = if len > 0.0 { (b - a) / len } else { 0.0 };
        // A vanishing speed would give an infinite slope: use the secant.
        let slope = |v: f64| {
            if v > 1e-9 * len / (b - a) {
                1.0 / v
            } else {
                secant
            }
        };
        Self {
            h: CubicHermite::new(a, b, slope(va) * len, slope(vb) * len),
            len,
        }
    }
    fn t(&self, s: f64) -> f64 {
        if self.len <= 0.0 {
            return self.h.p0;
        }
        let x = s / self.len;
        if x >= 1.0 {
            // Exactly the interval's end, so cursors and searches agree.
            return self.h.p1;
        }
        let x = x.max(0.0);
        let [c0, c1, c2, c3] = self.h.coefficients();
        (c0 + x * (c1 + x * (c2 + x * c3))).clamp(self.h.p0, self.h.p1)
    }
}

impl ArcLength {
    /// Builds the table for `curve` so that distance lookups are within
    /// `accuracy` (absolute, curve units; must be positive and finite; see
    /// the module's accuracy contract).
    pub fn new<C: CurveDeriv + ?Sized>(curve: &C, accuracy: f64) -> Result<Self, CurveError> {
        if !(accuracy > 0.0 && accuracy.is_finite()) {
            return Err(CurveError::BadAccuracy(accuracy));
        }
        let domain = curve.domain();
        let (lo, hi) = (domain.start().to_f64(), domain.end().to_f64());
        let mut b = Builder {
            curve,
            accuracy,
            width: (hi - lo).max(f64::MIN_POSITIVE),
            ts: vec![lo],
            ss: vec![0.0],
            speeds: Vec::new(),
        };
        b.speeds.push(b.speed(lo));
        // Start from 8 pieces so a symmetric curve cannot fool the
        // midpoint checks of one big interval.
        let pieces = if hi > lo { 8 } else { 0 };
        for k in 0..pieces {
            let a = lo + (hi - lo) * k as f64 / pieces as f64;
            let c = lo + (hi - lo) * (k + 1) as f64 / pieces as f64;
            let (va, vc) = (b.speed(a), b.speed(c));
            let len = b.quad(a, c);
            b.interval(a, c, len, va, vc, 0);
        }
        if b.ss.iter().any(|s| !s.is_finite()) {
            return Err(CurveError::NonFinite { index: 0 });
        }
        Ok(Self {
            ts: b.ts,
            ss: b.ss,
            speeds: b.speeds,
            accuracy,
        })
    }

    /// Total length.
    pub fn length(&self) -> f64 {
        *self.ss.last().unwrap_or(&0.0)
    }

    /// The accuracy the table was built for.
    pub fn accuracy(&self) -> f64 {
        self.accuracy
    }

    /// Number of table intervals.
    pub fn intervals(&self) -> usize {
        self.ts.len() - 1
    }

    /// The parameter at distance `s` from the start (clamped to
    /// `[0, length]`; NaN gives the start). O(log n).
    pub fn param_at(&self, s: f64) -> f64 {
        let i = self.ss.partition_point(|&x| x <= s);
        self.param_in(i.saturating_sub(1), s)
    }

    /// Distance from the start to parameter `t`, read from the table by
    /// inverting the per-interval Hermite (accurate to `accuracy`).
    pub fn length_at(&self, t: f64) -> f64 {
        let i = self.ts.partition_point(|&x| x <= t).saturating_sub(1);
        if i + 1 >= self.ts.len() {
            return self.length();
        }
        // Bisection on the monotone inverse: 60 halvings reach f64 limits.
        let (mut a, mut b) = (self.ss[i], self.ss[i + 1]);
        for _ in 0..60 {
            let m = 0.5 * (a + b);
            if self.param_in(i, m) < t {
                a = m
            } else {
                b = m
            }
        }
        0.5 * (a + b)
    }

    /// A forward-walking lookup.
    pub fn cursor(&self) -> ArcLengthCursor<'_> {
        ArcLengthCursor { table: self, i: 0 }
    }

    #[inline]
    fn param_in(&self, i: usize, s: f64) -> f64 {
        let last = self.ts.len() - 1;
        if i >= last || s.is_nan() || s < 0.0 {
            return if i >= last && s >= 0.0 {
                self.ts[last]
            } else {
                self.ts[0]
            };
        }
        let (a, b, len) = (self.ts[i], self.ts[i + 1], self.ss[i + 1] - self.ss[i]);
        Inverse::new(a, b, len, self.speeds[i], self.speeds[i + 1]).t(s - self.ss[i])
    }
}

/// Distance → parameter at increasing distances in O(1) amortised.
///
/// ```
/// use doodle_curves::{ArcLength, CubicHermite};
/// let c = CubicHermite::new(0.0_f64, 1.0, 3.0, 0.0);
/// let table = ArcLength::new(&c, 1e-10)?;
/// let mut cur = table.cursor();
/// for k in 0..=4 {
///     let s = k as f64 * 0.25 * table.length();
///     assert_eq!(cur.param_at(s), table.param_at(s));
/// }
/// # Ok::<(), doodle_curves::CurveError>(())
/// ```
#[derive(Debug, Clone)]
pub struct ArcLengthCursor<'a> {
    table: &'a ArcLength,
    i: usize,
}

impl ArcLengthCursor<'_> {
    /// The parameter at distance `s`; walks forward from the previous
    /// interval, or searches again when `s` went backwards.
    pub fn param_at(&mut self, s: f64) -> f64 {
        let ss = &self.table.ss;
        if s.is_nan() || s < ss[self.i] {
            return self.reset_to(s);
        }
        while self.i + 1 < ss.len() - 1 && s >= ss[self.i + 1] {
            self.i += 1;
        }
        self.table.param_in(self.i, s)
    }

    fn reset_to(&mut self, s: f64) -> f64 {
        self.i = self.table.ss.partition_point(|&x| x <= s).saturating_sub(1);
        self.i = self.i.min(self.table.ts.len().saturating_sub(2));
        self.table.param_in(self.i, s)
    }
}
