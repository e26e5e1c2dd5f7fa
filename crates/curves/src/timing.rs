//! Timing: the retimed path `x(T) = x(d(t(T)))` (`docs/curves.md`, arc-length timing) — a path `x(u)`, its
//! arc-length inverse `d` (distance → parameter), and a timing curve that
//! says how far along the path the motion is at each time.
//!
//! A [`TimingFn`] is any `s(t)` on `[0, 1]` (named [`Easing`]s, or a
//! [`TimingCurve`] read from data such as a pen's arc length over time);
//! [`Retimed`] composes one with a curve: `T ↦ x(d(L · s(T)))` with `L` the
//! path's length, so `s` is the fraction of the path covered.
//!
//! [`Easing`]: super::Easing

use super::arclen::ArcLength;
use super::curve::{Curve, CurveDeriv, Interval, TimingFn};
use super::hermite::CubicHermite;
use super::monotone;
use super::{CurveError, Scalar, clamp_param};

/// A timing curve read from samples `(t, s)`: sorted, made monotone
/// (running maximum: a pen that backtracks does not make the motion go
/// back), smoothed, normalised to `[0, 1]²`, then interpolated by
/// monotone cubics (Fritsch–Carlson, see [`monotone`]).
///
/// ```
/// use doodle_curves::{Curve, TimingCurve};
/// // A pen that starts slowly and speeds up (and jitters back once).
/// let samples = [(0.0, 0.0), (1.0, 1.0), (2.0, 0.9), (3.0, 9.0), (4.0, 16.0)];
/// let tc = TimingCurve::from_samples(&samples, 0)?;
/// assert_eq!(tc.sample(0.0), 0.0);
/// assert_eq!(tc.sample(1.0), 1.0);
/// assert!(tc.sample(0.5) <= tc.sample(0.6));
/// # Ok::<(), doodle_curves::CurveError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct TimingCurve {
    ts: Vec<f64>,
    ss: Vec<f64>,
    ms: Vec<f64>,
}

impl TimingCurve {
    /// Builds from `(time, distance)` samples in any order; non-finite
    /// samples are skipped and samples at equal times keep the largest
    /// distance. `smoothing` is the half-width of a centred moving average
    /// (0: none); the average of a nondecreasing sequence stays
    /// nondecreasing. Errors: fewer than 2 distinct times, or no motion.
    pub fn from_samples(samples: &[(f64, f64)], smoothing: usize) -> Result<Self, CurveError> {
        let mut pts: Vec<(f64, f64)> = samples
            .iter()
            .copied()
            .filter(|(t, s)| t.is_finite() && s.is_finite())
            .collect();
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        pts.dedup_by(|later, kept| {
            let same = later.0 == kept.0;
            if same {
                kept.1 = kept.1.max(later.1);
            }
            same
        });
        if pts.len() < 2 {
            return Err(CurveError::TooFewPoints {
                needed: 2,
                got: pts.len(),
            });
        }
        let mut ss: Vec<f64> = pts
            .iter()
            .scan(f64::NEG_INFINITY, |m, p| {
                *m = m.max(p.1);
                Some(*m)
            })
            .collect();
        if smoothing > 0 {
            ss = moving_average(&ss, smoothing);
        }
        let (t0, t1) = (pts[0].0, pts[pts.len() - 1].0);
        let (s0, s1) = (ss[0], ss[ss.len() - 1]);
        if s1 <= s0 {
            return Err(CurveError::NoMotion);
        }
        let ts: Vec<f64> = pts.iter().map(|p| (p.0 - t0) / (t1 - t0)).collect();
        let ss: Vec<f64> = ss.iter().map(|s| (s - s0) / (s1 - s0)).collect();
        let ms = monotone::tangents(&ts, &ss);
        Ok(Self { ts, ss, ms })
    }
}

/// Centred moving average with the window shrunk symmetrically at the
/// ends, so the first and last values are kept and order is preserved.
fn moving_average(v: &[f64], half: usize) -> Vec<f64> {
    let n = v.len();
    (0..n)
        .map(|i| {
            let w = half.min(i).min(n - 1 - i);
            v[i - w..=i + w].iter().sum::<f64>() / (2 * w + 1) as f64
        })
        .collect()
}

impl Curve for TimingCurve {
    type Param = f64;
    type Point = f64;
    fn domain(&self) -> Interval<f64> {
        Interval::unit()
    }
    fn sample(&self, t: f64) -> f64 {
        let t = clamp_param(t, 0.0, 1.0);
        let i = self
            .ts
            .partition_point(|&x| x <= t)
            .clamp(1, self.ts.len() - 1)
            - 1;
        let h = self.ts[i + 1] - self.ts[i];
        let seg = CubicHermite::new(
            self.ss[i],
            self.ss[i + 1],
            self.ms[i] * h,
            self.ms[i + 1] * h,
        );
        seg.sample((t - self.ts[i]) / h).clamp(0.0, 1.0)
    }
}

impl TimingFn for TimingCurve {}

/// A curve played with a timing curve: `x(T) = x(d(L·s(T)))`, an adaptor
/// that is itself a [`Curve`] over normalised time `T ∈ [0, 1]`.
///
/// `d` is the arc-length inverse of `curve` (distance → parameter) and `L`
/// its length, so `s(T)` is the fraction of the path covered at `T`. Any
/// [`CurveDeriv`] can be retimed: a Bézier, a spline, a keyframe
/// [`Track`](crate::Track).
///
/// ```
/// use glam::DVec2;
/// use doodle_curves::{CubicBez, Curve, Easing, Retimed};
/// let path = CubicBez::new(DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(2.0, 2.0), DVec2::X * 3.0);
/// let ease: Easing = "smooth-in-out".parse()?;
/// let played = Retimed::new(path, ease, 1e-9)?;
/// assert!(played.sample(0.0).length() < 1e-12);
/// assert!((played.sample(1.0) - DVec2::X * 3.0).length() < 1e-9);
/// // Half the time, half the distance (smoothstep is symmetric).
/// assert!((played.distance(0.5) - 0.5 * played.table().length()).abs() < 1e-9);
/// # Ok::<(), doodle_curves::CurveError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Retimed<C, F> {
    curve: C,
    timing: F,
    table: ArcLength,
}

impl<C: CurveDeriv, F: TimingFn> Retimed<C, F> {
    /// Measures `curve` to `accuracy` (see [`ArcLength`]) and pairs it with
    /// `timing`.
    pub fn new(curve: C, timing: F, accuracy: f64) -> Result<Self, CurveError> {
        let table = ArcLength::new(&curve, accuracy)?;
        Ok(Self {
            curve,
            timing,
            table,
        })
    }
}

impl<C: Curve, F: TimingFn> Retimed<C, F> {
    /// The arc-length table.
    pub fn table(&self) -> &ArcLength {
        &self.table
    }

    /// Distance along the path at normalised time `T`.
    pub fn distance(&self, time: f64) -> f64 {
        self.timing.sample(time) * self.table.length()
    }

    /// Points at the given times through one arc-length cursor: O(1) each
    /// while the distances increase (playback).
    pub fn sample_many(&self, times: impl IntoIterator<Item = f64>) -> Vec<C::Point> {
        let mut cursor = self.table.cursor();
        times
            .into_iter()
            .map(|time| {
                let u = cursor.param_at(self.distance(time));
                self.curve.sample(C::Param::from_f64(u))
            })
            .collect()
    }
}

impl<C: Curve, F: TimingFn> Curve for Retimed<C, F> {
    type Param = f64;
    type Point = C::Point;
    fn domain(&self) -> Interval<f64> {
        Interval::unit()
    }
    /// The point at normalised time `T ∈ [0, 1]`.
    fn sample(&self, time: f64) -> C::Point {
        let u = self.table.param_at(self.distance(time));
        self.curve.sample(C::Param::from_f64(u))
    }
}
