//! Keyframe tracks: keys `(time, value, interpolation)`, sampled at any time.
//!
//! Each key says how the segment *from it to the next key* is interpolated
//! ([`Interp`]): held, linear, cubic Hermite with auto-clamped tangents,
//! Catmull–Rom, or a named [`Easing`]. A cubic segment from `(t₀, v₀, m₀)`
//! to `(t₁, v₁, m₁)` is the Hermite cubic in `u = (t − t₀)/Δt` with tangents
//! `m·Δt` (tangents are stored per second, so they survive retiming).
//!
//! Missing tangents are computed once when the track is built and stored in
//! the keys, so export writes what playback uses:
//!
//! - next to a **Hermite** segment, auto-clamped (Fritsch–Carlson, see
//!   [`monotone`](super::monotone)): flat at a local extremum, never
//!   overshooting between two keys;
//! - otherwise next to a **Catmull–Rom** segment, `(v₊ − v₋)/(t₊ − t₋)`
//!   (Catmull & Rom 1974, the non-uniform cardinal form; at the first and
//!   last key the one-sided chord `(v₁ − v₀)/(t₁ − t₀)`, which on uniform
//!   keys is Bevy's mirrored-end rule).
//!
//! Sampling: segments are cached as power-basis coefficients (one Horner
//! evaluation a sample). [`Curve::sample`] finds the segment in O(1) when
//! the keys are uniformly spaced (detected at build) and by binary search
//! otherwise; a [`TrackCursor`] remembers its segment on uneven keys, so
//! playback at increasing times costs O(1) a sample on any keys. Before the first key the track
//! holds the first value, after the last the last; a NaN time gives the
//! first value.

use serde::{Deserialize, Serialize};
use thiserror::Error;

use glam::{Quat, Vec2, Vec3, Vec4};

use super::curve::{Curve, CurveDeriv, Interval};
use super::easing::Easing;
use super::hermite::horner;
use super::monotone;
use super::rotation::{RotationInterp, Slerp};
use super::space::VectorSpace;

mod cursor;
mod segment;

pub use cursor::TrackCursor;
use segment::{SegKind, Segment};

/// How the segment from a key to the next is interpolated.
///
/// ```
/// use doodle_curves::Interp;
/// let i: Interp = ron::from_str(r#"Ease("back-out")"#)?;
/// assert_eq!(ron::to_string(&i)?, r#"Ease("back-out")"#);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub enum Interp {
    /// Hold this key's value until the next key.
    Constant,
    /// Straight to the next value (slerp for rotations).
    Linear,
    /// Cubic Hermite through the keys' tangents (auto-clamped by default).
    #[default]
    Hermite,
    /// Cubic Hermite with Catmull–Rom tangents.
    CatmullRom,
    /// `lerp(v₀, v₁, s(u))` with a named easing `s`.
    Ease(Easing),
}

/// One key.
///
/// ```
/// use doodle_curves::{Interp, Key};
/// let k = Key::new(0.5, 2.0_f32, Interp::Linear);
/// assert_eq!(k.tangent, None); // computed when a track is built, if needed
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Key<T> {
    /// Time in seconds.
    pub time: f32,
    /// Value at that time.
    pub value: T,
    /// How the segment to the next key is interpolated.
    pub interp: Interp,
    /// `dv/dt` at this key, per second; `None` to let the track compute it.
    #[serde(default = "none", skip_serializing_if = "Option::is_none")]
    pub tangent: Option<T>,
}

fn none<T>() -> Option<T> {
    None
}

impl<T> Key<T> {
    /// A key whose tangent (if it needs one) is computed by the track.
    pub fn new(time: f32, value: T, interp: Interp) -> Self {
        Self {
            time,
            value,
            interp,
            tangent: None,
        }
    }
}

/// What a track can hold: a vector space over f32 with two hooks for
/// rotations.
///
/// ```
/// use glam::Quat;
/// use doodle_curves::TrackValue;
/// let q = Quat::from_xyzw(0.0, 0.0, 0.0, 2.0).finish();
/// assert_eq!(q, Quat::IDENTITY);
/// ```
pub trait TrackValue: VectorSpace<Scalar = f32> {
    /// Whether `Linear` is the straight line `v₀ + u(v₁ − v₀)` (so it can be
    /// cached as a polynomial). False for quaternions, which slerp.
    const LINEAR_IS_LERP: bool = true;
    /// Applied to every sampled value (quaternions are normalised).
    #[inline]
    fn finish(self) -> Self {
        self
    }
    /// `Linear` interpolation when it is not a straight line.
    #[inline]
    fn interpolate(a: Self, b: Self, u: f32) -> Self {
        a.lerp_to(b, u)
    }
    /// A cubic segment's power-basis coefficients at `u`, by Horner's
    /// rule ([`horner`]). A type may compute it another way if every lane
    /// gets the same operations in the same order (so the same bits).
    #[inline(always)]
    fn cubic(c: &[Self; 4], u: f32) -> Self {
        horner(c, u)
    }
    /// A key value made consistent with the previous one (quaternions are
    /// normalised and put in the previous key's hemisphere, so cubic and
    /// linear segments take the short way).
    #[inline]
    fn align(self, _prev: Option<Self>) -> Self {
        self
    }
}

impl TrackValue for f32 {}

impl TrackValue for Vec2 {
    /// Horner's rule with both lanes in one SIMD register (glam's `Vec4`):
    /// the compiler packs a `Vec2` by itself only in some callers, and the
    /// packed form is a third quicker (`benches/curves.rs`). The same
    /// multiplies and adds per lane, with no fused multiply-add, so the
    /// same bits as [`horner`].
    #[inline(always)]
    fn cubic(c: &[Self; 4], u: f32) -> Self {
        let w = |v: Vec2| Vec4::new(v.x, v.y, 0.0, 0.0);
        let r = w(c[0]) + (w(c[1]) + (w(c[2]) + w(c[3]) * u) * u) * u;
        Vec2::new(r.x, r.y)
    }
}

impl TrackValue for Vec3 {}

impl TrackValue for Quat {
    const LINEAR_IS_LERP: bool = false;
    #[inline]
    fn finish(self) -> Self {
        let n = self.length();
        if n > 1e-12 {
            self * (1.0 / n)
        } else {
            Quat::IDENTITY
        }
    }
    fn interpolate(a: Self, b: Self, u: f32) -> Self {
        Slerp::default().interpolate(a, b, u)
    }
    fn align(self, prev: Option<Self>) -> Self {
        // Leave already-unit keys bit for bit (renormalising moves them by
        // an ulp, and a load → save round trip must be exact).
        let q = if (self.length_squared() - 1.0).abs() <= 1e-6 {
            self
        } else {
            self.finish()
        };
        match prev {
            Some(p) if p.dot(q) < 0.0 => -q,
            _ => q,
        }
    }
}

/// Why a track could not be built.
///
/// ```
/// use doodle_curves::{Interp, Track, TrackError};
/// let err = Track::from_values(&[1.0, 1.0], &[0.0_f32, 1.0], Interp::Linear).unwrap_err();
/// assert_eq!(err, TrackError::NotIncreasing { index: 1 });
/// assert_eq!(err.to_string(), "key 1 is not after key 0");
/// ```
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TrackError {
    /// No keys.
    #[error("a track needs at least one key")]
    Empty,
    /// A time, value or tangent is NaN or infinite.
    #[error("key {index} has a non-finite time, value or tangent")]
    NonFinite {
        /// The key.
        index: usize,
    },
    /// Key times must strictly increase.
    #[error("key {index} is not after key {prev}", prev = index - 1)]
    NotIncreasing {
        /// The first key not after its predecessor.
        index: usize,
    },
    /// Mismatched input lengths.
    #[error("{times} times but {values} values")]
    Length {
        /// Number of times.
        times: usize,
        /// Number of values.
        values: usize,
    },
}

/// A keyframe track.
///
/// ```
/// use doodle_curves::{Curve, Interp, Key, Track};
/// let track = Track::new(vec![
///     Key::new(0.0, 0.0_f32, Interp::Hermite),
///     Key::new(1.0, 1.0, Interp::Hermite),
///     Key::new(2.0, 0.0, Interp::Hermite),
/// ])?;
/// assert_eq!(track.sample(1.0), 1.0);
/// assert!(track.sample(0.5) <= 1.0); // auto-clamped: no overshoot
/// assert_eq!(track.keys()[1].tangent, Some(0.0)); // flat at the peak, stored
/// let mut cursor = track.cursor();
/// assert_eq!(cursor.sample(0.25), track.sample(0.25));
/// # Ok::<(), doodle_curves::TrackError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Track<T: TrackValue> {
    keys: Vec<Key<T>>,
    /// One record per segment (one fewer than the keys), and one more at
    /// the last key where the last segment ends: segment `i` holds
    /// `[segments[i].t0, segments[i + 1].t0)`.
    segments: Vec<Segment<T>>,
    /// Each segment's kind (one fewer than the keys).
    kinds: Vec<SegKind>,
    /// Key times alone, for the binary search on uneven keys (4 bytes a
    /// key, so a search touches few cache lines).
    times: Vec<f32>,
    /// First and last key: `(time, value)`, held outside the keys.
    first: (f32, T),
    last: (f32, T),
    /// The O(1) lookup, when keys are uniformly spaced.
    uniform: Option<Uniform>,
}

/// What the O(1) lookup on uniform keys reads: `i = ⌊(t − t₀)/Δt⌋`,
/// clamped to the segments.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Uniform {
    t0: f32,
    inv_dt: f32,
    /// The last segment's index, as a float (exact: at most
    /// [`MAX_UNIFORM_KEYS`], under 2²⁴).
    last: f32,
    /// Whether every segment is a cubic, so that the hot path
    /// ([`Track::sample_uniform`]) tests this once, not each segment's kind.
    cubic: bool,
}

impl Uniform {
    /// The index of the segment that holds `t` if the keys are exactly
    /// uniform (one step off at most when they are only nearly so),
    /// clamped to the segments; 0 at NaN. Branch-free, so the range check
    /// waits for the segment's own test.
    #[inline(always)]
    fn guess(&self, t: f32) -> usize {
        let x = (t - self.t0) * self.inv_dt;
        // Selects, not `f32::max`/`min`: each compiles to one instruction
        // (`maxss`, `minss`), and NaN fails the first and becomes 0.
        let x = if x > 0.0 { x } else { 0.0 };
        let x = if x < self.last { x } else { self.last };
        floor_index(x)
    }
}

/// Below this `u`, a segment's `t` is before its end: the hot path
/// ([`Track::sample_uniform`]) tests `u` and never loads the end.
///
/// Why it is exact: with `d = fl(t₁ − t₀)` and `inv_dt = fl(1/d)`, any
/// `t ≥ t₁` has `fl(t − t₀) ≥ d` (rounding is monotone), so
/// `u = fl(fl(t − t₀)·inv_dt) ≥ fl(d·fl(1/d)) ≥ 1 − 2⁻²³`. A `u` under
/// `1 − 2⁻²⁰` therefore means `t < t₁`: the segment holds `t`, and the
/// sample is bit for bit the search's. The few times in the last 2⁻²⁰ of
/// a segment take the slow path, which finds the segment by its end.
const U_INSIDE: f32 = 1.0 - 1.0 / (1u32 << 20) as f32;

/// Keys count as uniform when each is within this fraction of a step of
/// `t₀ + i·Δt` (a lookup is then corrected by one segment at most).
const UNIFORM_TOLERANCE: f32 = 1e-3;

/// The most keys a track samples in O(1) as uniform (more are searched):
/// under 2²⁴, every segment index is exact as an f32, so the lookup
/// clamps in floats ([`Uniform::guess`]). A 60 fps track of this many
/// keys lasts 77 hours.
const MAX_UNIFORM_KEYS: usize = 1 << 24;

impl<T: TrackValue> Track<T> {
    /// Builds a track: checks the keys (at least one, finite, strictly
    /// increasing times), aligns rotations, computes missing tangents and
    /// caches the segments.
    pub fn new(mut keys: Vec<Key<T>>) -> Result<Self, TrackError> {
        if keys.is_empty() {
            return Err(TrackError::Empty);
        }
        for (i, k) in keys.iter().enumerate() {
            let tangent_ok = k.tangent.is_none_or(|m| m.is_finite_all());
            if !k.time.is_finite() || !k.value.is_finite_all() || !tangent_ok {
                return Err(TrackError::NonFinite { index: i });
            }
            if i > 0 && k.time <= keys[i - 1].time {
                return Err(TrackError::NotIncreasing { index: i });
            }
        }
        for i in 0..keys.len() {
            let prev = i.checked_sub(1).map(|j| keys[j].value);
            keys[i].value = keys[i].value.align(prev);
        }
        fill_tangents(&mut keys);
        // (Room for the end segment from the start: pushed onto the exact
        // vector `unzip` makes, it reallocated and copied every segment.)
        let mut segments = Vec::with_capacity(keys.len());
        let mut kinds = Vec::with_capacity(keys.len() - 1);
        for w in keys.windows(2) {
            let (segment, kind) = Segment::between(&w[0], &w[1]);
            segments.push(segment);
            kinds.push(kind);
        }
        segments.push(Segment::end(&keys[keys.len() - 1]));
        let times = keys.iter().map(|k| k.time).collect();
        let uniform = uniform_step(&keys, &kinds);
        let (a, b) = (&keys[0], &keys[keys.len() - 1]);
        Ok(Self {
            first: (a.time, a.value),
            last: (b.time, b.value),
            keys,
            segments,
            kinds,
            times,
            uniform,
        })
    }

    /// A track through `values` at `times`, every key with `interp`.
    pub fn from_values(times: &[f32], values: &[T], interp: Interp) -> Result<Self, TrackError> {
        if times.len() != values.len() {
            return Err(TrackError::Length {
                times: times.len(),
                values: values.len(),
            });
        }
        Self::new(
            times
                .iter()
                .zip(values)
                .map(|(&t, &v)| Key::new(t, v, interp))
                .collect(),
        )
    }

    /// A Catmull–Rom track through `values` at `times`.
    pub fn catmull_rom(times: &[f32], values: &[T]) -> Result<Self, TrackError> {
        Self::from_values(times, values, Interp::CatmullRom)
    }

    /// The keys, with their computed tangents.
    pub fn keys(&self) -> &[Key<T>] {
        &self.keys
    }

    /// Time of the first key.
    pub fn start(&self) -> f32 {
        self.keys[0].time
    }

    /// Time of the last key.
    pub fn end(&self) -> f32 {
        self.keys[self.keys.len() - 1].time
    }

    /// Whether the keys were found uniformly spaced (O(1) random access).
    pub fn is_uniform(&self) -> bool {
        self.uniform.is_some()
    }

    /// A cursor for sampling at (mostly) increasing times.
    pub fn cursor(&self) -> TrackCursor<'_, T> {
        TrackCursor::new(self)
    }

    /// Whether segment `i` (one that exists) holds `t`: `[t0, t1)`, false
    /// for NaN.
    #[inline(always)]
    fn holds(&self, i: usize, t: f32) -> bool {
        t >= self.segments[i].t0 && t < self.segments[i + 1].t0
    }

    /// The number of segments.
    #[inline(always)]
    fn segment_count(&self) -> usize {
        self.kinds.len()
    }

    /// The segment containing `t` and its index, or `None` outside the
    /// keys (and at NaN, which fails every comparison here).
    #[inline(always)]
    fn find(&self, t: f32) -> Option<(usize, &Segment<T>)> {
        if let Some(inv) = &self.uniform {
            let i = inv.guess(t);
            if self.holds(i, t) {
                return Some((i, &self.segments[i]));
            }
            return self.beside(i, t);
        }
        if !(t >= self.first.0 && t < self.last.0) {
            return None;
        }
        let i = self.times.partition_point(|&k| k <= t) - 1;
        Some((i, &self.segments[i]))
    }

    /// When the O(1) guess `i` on uniform keys does not hold `t`: `None`
    /// outside the keys (or at NaN), else the segment beside it, since
    /// nearly uniform keys put it one step off at most (`t` is inside the
    /// keys, so `i > 0` when it is early and `i + 1 < n` when it is late).
    #[cold]
    #[inline(never)]
    fn beside(&self, i: usize, t: f32) -> Option<(usize, &Segment<T>)> {
        if !(t >= self.first.0 && t < self.last.0) {
            return None;
        }
        let j = if t < self.segments[i].t0 {
            i - 1
        } else {
            i + 1
        };
        Some((j, &self.segments[j]))
    }

    /// The value held outside the keys: the last at or after the end, the
    /// first before the start or at NaN.
    #[inline]
    fn held(&self, t: f32) -> T {
        if t >= self.last.0 {
            self.last.1
        } else {
            self.first.1
        }
    }

    /// Whether [`Track::sample_uniform`] applies: uniform keys, cubic
    /// segments.
    #[inline(always)]
    pub(super) fn is_uniform_cubic(&self) -> bool {
        self.uniform.as_ref().is_some_and(|u| u.cubic)
    }

    /// Random access's hot path: on uniform cubic keys, the value at `t`
    /// when the guessed segment holds it; `None` otherwise. Everything else
    /// is [`Track::sample_anywhere`], out of line, so that this path is a
    /// handful of instructions with no call to spill registers around
    /// (about 10% over a bare lookup and cubic, `benches/curves.rs`).
    ///
    /// Rounding puts the guess one segment off for a frame that falls on
    /// a key's time (one in 17 at 60 fps over 10,000 keys at 30 fps), and
    /// those take the slow path. Stepping to the neighbour without a branch
    /// instead was measured: a dependent second load on every sample, 2 ns
    /// slower in all.
    #[inline(always)]
    pub(super) fn sample_uniform(&self, t: f32) -> Option<T> {
        let u = self.uniform.as_ref().filter(|u| u.cubic)?;
        let i = u.guess(t);
        debug_assert!(i < self.segment_count());
        debug_assert_eq!(self.kinds[i], SegKind::Cubic);
        // SAFETY: `guess` clamps its index to the last segment's.
        let s = unsafe { self.segments.get_unchecked(i) };
        let u = s.u(t);
        // `t ≥ t₀` and `u < U_INSIDE` together prove that segment `i`
        // holds `t` without reading where it ends (the next record, often
        // another cache line): see [`U_INSIDE`].
        (t >= s.t0 && u < U_INSIDE).then(|| T::cubic(&s.c, u).finish())
    }

    /// The value at `t`, by any path: outside the keys, at NaN, on uneven
    /// keys, on a non-cubic segment or one step off the uniform guess.
    #[inline(never)]
    fn sample_anywhere(&self, t: f32) -> T {
        match self.find(t) {
            Some((i, s)) => self.eval(i, s, t),
            None => self.held(t),
        }
    }

    /// Segment `i`, `s`, at `t` (inside it or at its end).
    #[inline(always)]
    fn eval(&self, i: usize, s: &Segment<T>, t: f32) -> T {
        let u = s.u(t);
        let kind = self.kinds[i];
        if kind == SegKind::Cubic {
            T::cubic(&s.c, u).finish()
        } else {
            self.eval_kind(kind, &s.c, i, u)
        }
    }

    /// A segment that may not be cubic.
    #[inline(never)]
    fn eval_kind(&self, kind: SegKind, c: &[T; 4], i: usize, u: f32) -> T {
        match kind {
            SegKind::Cubic => T::cubic(c, u).finish(),
            SegKind::Interpolate => T::interpolate(c[0], c[1], u),
            SegKind::Ease => {
                let e = match self.keys[i].interp {
                    Interp::Ease(e) => e.sample(u as f64) as f32,
                    _ => u,
                };
                c[0].lerp_to(c[1], e).finish()
            }
        }
    }
}

/// A track is a curve over its key times: before the first key it holds
/// the first value, after the last the last (the clamp of [`Curve`]), and
/// NaN gives the first value. O(1) on uniform keys, O(log n) otherwise.
impl<T: TrackValue> Curve for Track<T> {
    type Param = f32;
    type Point = T;
    fn domain(&self) -> Interval<f32> {
        Interval::ordered(self.first.0, self.last.0)
    }
    #[inline]
    fn sample(&self, t: f32) -> T {
        if let Some(v) = self.sample_uniform(t) {
            return v;
        }
        self.sample_anywhere(t)
    }
}

/// Step, in a segment's `u`, of the central difference used where a
/// segment is not a polynomial (slerp, eased and quaternion segments):
/// its error is `O(h²)` of the segment's third derivative, about 1e-6 of
/// the value's scale for the segments tracks hold.
const DERIV_STEP: f32 = 1e-3;

/// `dv/dt`, per second: exact on polynomial segments (the derivative of
/// the cached cubic, `(a₁ + 2a₂u + 3a₃u²)/Δt`); a central difference of
/// step [`DERIV_STEP`] (one-sided at a segment's ends) on slerp, eased
/// and quaternion segments. Zero outside the keys, where the track holds.
impl<T: TrackValue> CurveDeriv for Track<T> {
    fn deriv(&self, t: f32) -> T {
        let Some((i, s)) = self.find(t) else {
            return T::ZERO;
        };
        let u = s.u(t);
        let c = &s.c;
        let kind = self.kinds[i];
        if T::LINEAR_IS_LERP && kind == SegKind::Cubic {
            let two = 2.0;
            return (c[1] + (c[2] * two + c[3] * (3.0 * u)) * u) * s.inv_dt;
        }
        let (lo, hi) = ((u - DERIV_STEP).max(0.0), (u + DERIV_STEP).min(1.0));
        let at = |u: f32| self.eval_kind(kind, c, i, u);
        (at(hi) - at(lo)) * (s.inv_dt / (hi - lo))
    }
}

/// Uniform step detection: the O(1) lookup if every key is within
/// [`UNIFORM_TOLERANCE`] steps of `t₀ + i·Δt`.
fn uniform_step<T: TrackValue>(keys: &[Key<T>], kinds: &[SegKind]) -> Option<Uniform> {
    let n = keys.len();
    if !(2..=MAX_UNIFORM_KEYS).contains(&n) {
        return None;
    }
    let t0 = keys[0].time as f64;
    let dt = (keys[n - 1].time as f64 - t0) / (n - 1) as f64;
    let tol = dt * UNIFORM_TOLERANCE as f64;
    keys.iter()
        .enumerate()
        .all(|(i, k)| (k.time as f64 - (t0 + i as f64 * dt)).abs() <= tol)
        .then_some(Uniform {
            t0: keys[0].time,
            inv_dt: (1.0 / dt) as f32,
            last: (n - 2) as f32,
            cubic: kinds.iter().all(|&k| k == SegKind::Cubic),
        })
}

/// Fills `None` tangents by the rules in the module docs.
fn fill_tangents<T: TrackValue>(keys: &mut [Key<T>]) {
    let n = keys.len();
    // Whether key `i`'s segments (the one before it, the one after) are of
    // kind `x`.
    let touches = |keys: &[Key<T>], i: usize, x: Interp| {
        (i > 0 && keys[i - 1].interp == x) || (i + 1 < n && keys[i].interp == x)
    };
    let wants = |keys: &[Key<T>], i: usize| {
        keys[i].tangent.is_none()
            && (touches(keys, i, Interp::Hermite) || touches(keys, i, Interp::CatmullRom))
    };
    // Keys that bring their tangents (the synthesizer's all do), and keys
    // whose segments use none (a rotation track's slerps), need no monotone
    // tangents of the whole track: computing them anyway was a third of
    // the time of building a synthesized clip's tracks.
    if n < 2 || !(0..n).any(|i| wants(keys, i)) {
        return;
    }
    let ts: Vec<f32> = keys.iter().map(|k| k.time).collect();
    let vs: Vec<T> = keys.iter().map(|k| k.value).collect();
    let mono = monotone::tangents(&ts, &vs);
    for i in 0..n {
        if keys[i].tangent.is_some() {
            continue;
        }
        keys[i].tangent = if touches(keys, i, Interp::Hermite) {
            Some(mono[i])
        } else if touches(keys, i, Interp::CatmullRom) {
            let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
            Some((vs[b] - vs[a]) * (1.0 / (ts[b] - ts[a])))
        } else {
            None
        };
    }
}

/// `⌊x⌋` as an index, for `x` in `[0, MAX_UNIFORM_KEYS]` (the caller
/// clamps it, NaN included).
#[inline(always)]
fn floor_index(x: f32) -> usize {
    debug_assert!((0.0..=MAX_UNIFORM_KEYS as f32).contains(&x));
    // SAFETY: `x` is finite and in `[0, MAX_UNIFORM_KEYS]`, which fits an
    // i32, so the truncation is defined. `as i32` would be the same
    // instruction plus six for NaN and saturation, a tenth of a sample's
    // cost on the hot path.
    unsafe { x.to_int_unchecked::<i32>() as usize }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::easing::{EaseFamily, EaseMode};

    /// The value by the slow, obvious route: binary search over the key
    /// times, then the segment's evaluation.
    fn by_search<T: TrackValue>(track: &Track<T>, t: f32) -> T {
        if !(t >= track.first.0 && t < track.last.0) {
            return track.held(t);
        }
        let i = track.times.partition_point(|&k| k <= t) - 1;
        track.eval(i, &track.segments[i], t)
    }

    /// Times at key times, one ulp either side of them, between them and
    /// outside the track.
    fn probes(times: &[f32]) -> Vec<f32> {
        let mut ts = vec![f32::NAN, -1.0, 1e9, f32::INFINITY, f32::NEG_INFINITY];
        for w in times.windows(2) {
            for t in [w[0], w[0].next_down(), w[0].next_up(), 0.5 * (w[0] + w[1])] {
                ts.push(t);
            }
            // The last ulps of the segment, where the hot path's `u` bound
            // ([`U_INSIDE`]) hands over to the search.
            let mut t = w[1];
            for _ in 0..8 {
                t = t.next_down();
                ts.push(t);
            }
            ts.push(w[0] + (w[1] - w[0]) * U_INSIDE);
        }
        ts.push(times[times.len() - 1]);
        ts
    }

    /// The O(1) path on uniform keys gives the bits the binary search
    /// gives, on exactly and nearly uniform keys (each key up to the
    /// tolerance off its grid time), through `sample` and the cursor.
    #[test]
    fn uniform_lookup_is_the_search_bit_for_bit() {
        // A step of 1/30 s, and one whose `fl(d·fl(1/d))` rounds below 1
        // (as 15% of steps do, though none of `i/30` and `i/60`): there
        // `u` at a segment's end is under 1, which the hot path must not
        // take for inside (`U_INSIDE`).
        for (step, jitter) in [
            (1.0 / 30.0, 0.0),
            (1.0 / 30.0, 0.9 * UNIFORM_TOLERANCE),
            (0.907_542_3, 0.0),
        ] {
            let n = 200;
            let times: Vec<f32> = (0..n)
                .map(|i| {
                    let off = if i % 3 == 1 { jitter } else { -jitter };
                    (i as f32 + if i == 0 || i == n - 1 { 0.0 } else { off }) * step
                })
                .collect();
            let values: Vec<Vec2> = (0..n)
                .map(|i| Vec2::new((i as f32 * 0.7).sin(), i as f32 * 0.1))
                .collect();
            let track = Track::catmull_rom(&times, &values).unwrap();
            assert!(track.is_uniform_cubic(), "jitter {jitter}");
            let mut cursor = track.cursor();
            for t in probes(&times) {
                let want = by_search(&track, t);
                assert_eq!(
                    track.sample(t).to_array().map(f32::to_bits),
                    want.to_array().map(f32::to_bits),
                    "at {t}"
                );
                if !t.is_nan() {
                    assert_eq!(cursor.sample(t), want, "cursor at {t}");
                }
            }
        }
    }

    /// Vec2's packed Horner is the scalar one, bit for bit.
    #[test]
    fn packed_cubic_is_horner() {
        let c = [
            Vec2::new(0.1, -3.7),
            Vec2::new(1.0 / 3.0, 2.9),
            Vec2::new(-7.25, 1e-3),
            Vec2::new(0.7, -1.1),
        ];
        for k in 0..=1000 {
            let u = k as f32 / 1000.0;
            let (a, b) = (Vec2::cubic(&c, u), horner(&c, u));
            assert_eq!(
                a.to_array().map(f32::to_bits),
                b.to_array().map(f32::to_bits),
                "at {u}"
            );
        }
    }

    /// A uniform track with a segment that is not a cubic (here eased)
    /// leaves the hot path and still finds its segments in O(1).
    #[test]
    fn uniform_track_with_an_eased_segment() {
        let times: Vec<f32> = (0..8).map(|i| i as f32 * 0.5).collect();
        let mut keys: Vec<Key<f32>> = times
            .iter()
            .map(|&t| Key::new(t, t * t, Interp::CatmullRom))
            .collect();
        keys[3].interp = Interp::Ease(Easing::Penner(EaseFamily::Back, EaseMode::InOut));
        let track = Track::new(keys).unwrap();
        assert!(track.is_uniform() && !track.is_uniform_cubic());
        for t in probes(&times) {
            let (a, b) = (track.sample(t), by_search(&track, t));
            assert!(a.to_bits() == b.to_bits(), "at {t}: {a} {b}");
        }
    }
}
