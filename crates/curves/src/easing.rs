//! Named timing curves `s(t)` on `[0, 1]` with `s(0) = 0`, `s(1) = 1`:
//! slow-in / slow-out (accelerated, decelerated motion: `docs/curves.md`, arc length and timing).
//!
//! - **Hermite smoothstep** (`smooth-*`): in-out is the Hermite basis
//!   `h₁(t) = 3t² − 2t³`; in is its first half stretched, `2h₁(t/2)`.
//! - **Penner's families** (R. Penner, *Programming Macromedia Flash MX*,
//!   2002, ch. 7 "Motion, Tweening, and Easing"; the 2001 easing equations),
//!   each given by its *in* form `f`:
//!   quad `t²`, cubic `t³`, quart `t⁴`, quint `t⁵`, sine `1 − cos(πt/2)`,
//!   expo `2^(10t − 10)` (0 at 0), circ `1 − √(1 − t²)`, back
//!   `c₃t³ − c₁t²` (`c₁ = 1.70158`, `c₃ = c₁ + 1`: a 10% overshoot), elastic
//!   `−2^(10t−10)·sin((10t − 10.75)·2π/3)`, bounce `1 − bounce_out(1 − t)`
//!   (the four parabolas, `n = 7.5625`, `d = 2.75`). Then
//!   `out(t) = 1 − f(1 − t)` and `in_out(t) = f(2t)/2` for `t < ½`,
//!   `1 − f(2 − 2t)/2` after: one function per family, so in, out and
//!   in-out are exact mirror images. (Penner's own back and elastic in-out
//!   use slightly larger constants; ours are their in/out joined.)
//! - **CSS `cubic-bezier(x1, y1, x2, y2)`** (W3C *CSS Easing Functions
//!   Level 1*, §2.3): the Bézier from `(0,0)` to `(1,1)` with those control
//!   points, read as `y` over `x`; `x1, x2 ∈ [0, 1]` keeps `x(u)` monotone.
//!   `x(u) = t` is solved by Newton's method from `u = t`, falling back to
//!   bisection (always converges on a monotone `x`) when Newton stalls.
//!   Named presets `ease`, `ease-in`, `ease-out`, `ease-in-out` as in the
//!   spec.
//!
//! Names (serde and `FromStr`): `linear`, `{family}-{in|out|in-out}` with
//! family one of `smooth quad cubic quart quint sine expo circ back elastic
//! bounce`, the CSS presets, and `cubic-bezier(x1, y1, x2, y2)`.

use std::f64::consts::PI;
use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use super::curve::{Curve, Interval, TimingFn};
use super::space::Scalar;
use super::{CurveError, clamp_param};

/// Smoothstep, the Hermite basis function `h₁(x) = 3x² − 2x³` with `x`
/// clamped into `[0, 1]` (NaN stays NaN): 0 and 1 at the ends with zero
/// slope there, ½ at ½. The one blend used wherever a stage fades one
/// thing into another (motion carry-over, the turn of a flip, skin
/// weights across a joint). Computed as `x·x·(3 − 2x)`.
///
/// ```
/// use doodle_curves::smoothstep;
/// assert_eq!(smoothstep(0.5_f32), 0.5);
/// assert_eq!(smoothstep(-1.0_f32), 0.0);
/// assert_eq!(smoothstep(2.0_f64), 1.0);
/// ```
#[inline]
pub fn smoothstep<S: Scalar>(x: S) -> S {
    let x = if x.is_finite() {
        x.max(S::ZERO).min(S::ONE)
    } else if x > S::ZERO {
        S::ONE
    } else if x < S::ZERO {
        S::ZERO
    } else {
        x
    };
    let (two, three) = (S::ONE + S::ONE, S::ONE + S::ONE + S::ONE);
    x * x * (three - two * x)
}

/// A family of easing curves (the shape of its *in* form).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum EaseFamily {
    /// Hermite smoothstep `3t² − 2t³` (in-out).
    Smooth,
    /// `t²`.
    Quad,
    /// `t³`.
    Cubic,
    /// `t⁴`.
    Quart,
    /// `t⁵`.
    Quint,
    /// `1 − cos(πt/2)`.
    Sine,
    /// `2^(10t − 10)`.
    Expo,
    /// `1 − √(1 − t²)`.
    Circ,
    /// Overshoots backwards by 10% first.
    Back,
    /// A decaying spring.
    Elastic,
    /// A ball bouncing to rest.
    Bounce,
}

/// Which end is slow.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum EaseMode {
    /// Slow in (accelerates).
    In,
    /// Slow out (decelerates).
    Out,
    /// Slow in and slow out.
    InOut,
}

const FAMILIES: [(EaseFamily, &str); 11] = [
    (EaseFamily::Smooth, "smooth"),
    (EaseFamily::Quad, "quad"),
    (EaseFamily::Cubic, "cubic"),
    (EaseFamily::Quart, "quart"),
    (EaseFamily::Quint, "quint"),
    (EaseFamily::Sine, "sine"),
    (EaseFamily::Expo, "expo"),
    (EaseFamily::Circ, "circ"),
    (EaseFamily::Back, "back"),
    (EaseFamily::Elastic, "elastic"),
    (EaseFamily::Bounce, "bounce"),
];

impl EaseFamily {
    /// Every family, in name order of the module docs.
    pub const ALL: [EaseFamily; 11] = {
        let mut a = [EaseFamily::Smooth; 11];
        let mut i = 0;
        while i < 11 {
            a[i] = FAMILIES[i].0;
            i += 1;
        }
        a
    };

    /// The *in* form `f(t)`.
    ///
    /// ```
    /// use doodle_curves::EaseFamily;
    /// assert_eq!(EaseFamily::Quad.ease_in(0.5), 0.25);
    /// assert_eq!(EaseFamily::Bounce.ease_in(1.0), 1.0);
    /// ```
    pub fn ease_in(self, t: f64) -> f64 {
        const C1: f64 = 1.70158;
        match self {
            Self::Smooth => t * t * (1.5 - 0.5 * t),
            Self::Quad => t * t,
            Self::Cubic => t * t * t,
            Self::Quart => (t * t) * (t * t),
            Self::Quint => (t * t) * (t * t) * t,
            Self::Sine => 1.0 - (t * PI * 0.5).cos(),
            Self::Expo if t <= 0.0 => 0.0,
            Self::Expo => 2f64.powf(10.0 * t - 10.0),
            Self::Circ => 1.0 - (1.0 - t * t).max(0.0).sqrt(),
            Self::Back => (C1 + 1.0) * t * t * t - C1 * t * t,
            Self::Elastic if t <= 0.0 || t >= 1.0 => t.clamp(0.0, 1.0),
            Self::Elastic => {
                -(2f64.powf(10.0 * t - 10.0)) * ((10.0 * t - 10.75) * (2.0 * PI / 3.0)).sin()
            }
            Self::Bounce => 1.0 - bounce_out(1.0 - t),
        }
    }

    fn name(self) -> &'static str {
        FAMILIES.iter().find(|f| f.0 == self).map_or("?", |f| f.1)
    }
}

/// Penner's bounce: four parabolic arcs of decreasing height.
fn bounce_out(t: f64) -> f64 {
    const N: f64 = 7.5625;
    const D: f64 = 2.75;
    if t < 1.0 / D {
        N * t * t
    } else if t < 2.0 / D {
        let t = t - 1.5 / D;
        N * t * t + 0.75
    } else if t < 2.5 / D {
        let t = t - 2.25 / D;
        N * t * t + 0.9375
    } else {
        let t = t - 2.625 / D;
        N * t * t + 0.984375
    }
}

/// CSS `cubic-bezier(x1, y1, x2, y2)`.
///
/// ```
/// use doodle_curves::CubicBezierEasing;
/// let ease = CubicBezierEasing::EASE_IN_OUT;
/// assert!((ease.solve(0.5, 1e-9) - 0.5).abs() < 1e-9);
/// assert!(CubicBezierEasing::new(1.5, 0.0, 0.5, 1.0).is_err()); // x outside [0, 1]
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CubicBezierEasing {
    x1: f64,
    y1: f64,
    x2: f64,
    y2: f64,
}

/// Accuracy of [`CubicBezierEasing`] when used as a [`TimingFn`]: `x(u)`
/// is solved to 1e-7 in `t`, well below a frame at any clip length.
pub const CSS_ACCURACY: f64 = 1e-7;

impl CubicBezierEasing {
    /// CSS `ease`.
    pub const EASE: Self = Self::raw(0.25, 0.1, 0.25, 1.0);
    /// CSS `ease-in`.
    pub const EASE_IN: Self = Self::raw(0.42, 0.0, 1.0, 1.0);
    /// CSS `ease-out`.
    pub const EASE_OUT: Self = Self::raw(0.0, 0.0, 0.58, 1.0);
    /// CSS `ease-in-out`.
    pub const EASE_IN_OUT: Self = Self::raw(0.42, 0.0, 0.58, 1.0);

    const fn raw(x1: f64, y1: f64, x2: f64, y2: f64) -> Self {
        Self { x1, y1, x2, y2 }
    }

    /// The easing `cubic-bezier(x1, y1, x2, y2)`; `x1` and `x2` must lie in
    /// `[0, 1]` and all four be finite (as the CSS spec requires).
    pub fn new(x1: f64, y1: f64, x2: f64, y2: f64) -> Result<Self, CurveError> {
        if ![x1, y1, x2, y2].iter().all(|v| v.is_finite()) {
            return Err(CurveError::NonFinite { index: 0 });
        }
        if !(0.0..=1.0).contains(&x1) || !(0.0..=1.0).contains(&x2) {
            return Err(CurveError::CubicBezierX { x1, x2 });
        }
        Ok(Self::raw(x1, y1, x2, y2))
    }

    /// The control values `[x1, y1, x2, y2]`.
    pub fn control(&self) -> [f64; 4] {
        [self.x1, self.y1, self.x2, self.y2]
    }

    /// `3(1−u)²u·a + 3(1−u)u²·b + u³`, in power form.
    fn bez(u: f64, a: f64, b: f64) -> f64 {
        let c = 3.0 * a;
        let bb = 3.0 * (b - a) - c;
        let aa = 1.0 - c - bb;
        ((aa * u + bb) * u + c) * u
    }

    fn bez_deriv(u: f64, a: f64, b: f64) -> f64 {
        let c = 3.0 * a;
        let bb = 3.0 * (b - a) - c;
        let aa = 1.0 - c - bb;
        (3.0 * aa * u + 2.0 * bb) * u + c
    }

    /// The Bézier parameter `u` with `|x(u) − t| ≤ accuracy`: up to 8
    /// Newton steps from `u = t`, then bisection (about `log₂(1/accuracy)`
    /// halvings) when Newton has not converged or its slope vanished.
    pub fn param_for(&self, t: f64, accuracy: f64) -> f64 {
        let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
        let accuracy = accuracy.max(f64::EPSILON);
        let mut u = t;
        for _ in 0..8 {
            let err = Self::bez(u, self.x1, self.x2) - t;
            if err.abs() <= accuracy {
                return u;
            }
            let d = Self::bez_deriv(u, self.x1, self.x2);
            if d.abs() < 1e-6 {
                break;
            }
            u -= err / d;
            if !(0.0..=1.0).contains(&u) {
                break;
            }
        }
        let (mut lo, mut hi) = (0.0, 1.0);
        u = t;
        for _ in 0..100 {
            let x = Self::bez(u, self.x1, self.x2);
            if (x - t).abs() <= accuracy {
                break;
            }
            if x < t {
                lo = u
            } else {
                hi = u
            }
            u = 0.5 * (lo + hi);
        }
        u
    }

    /// `y(u)` where `x(u) = t` to `accuracy`.
    pub fn solve(&self, t: f64, accuracy: f64) -> f64 {
        Self::bez(self.param_for(t, accuracy), self.y1, self.y2)
    }
}

/// A named timing curve.
///
/// ```
/// use doodle_curves::{Curve, EaseFamily, EaseMode, Easing};
/// let e: Easing = "quad-in-out".parse()?;
/// assert_eq!(e, Easing::Penner(EaseFamily::Quad, EaseMode::InOut));
/// assert_eq!(e.sample(0.25), 0.125);
/// assert_eq!(e.to_string(), "quad-in-out");
/// let css: Easing = "cubic-bezier(0.42, 0, 1, 1)".parse()?;
/// assert!((css.sample(1.0) - 1.0).abs() < 1e-7);
/// # Ok::<(), doodle_curves::CurveError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(into = "String", try_from = "String")]
pub enum Easing {
    /// `s = t`.
    Linear,
    /// A family and which end is slow.
    Penner(EaseFamily, EaseMode),
    /// CSS `cubic-bezier`.
    CubicBezier(CubicBezierEasing),
}

impl Curve for Easing {
    type Param = f64;
    type Point = f64;
    fn domain(&self) -> Interval<f64> {
        Interval::unit()
    }
    /// `s(t)` for `t ∈ [0, 1]` (clamped; NaN gives 0).
    fn sample(&self, t: f64) -> f64 {
        let t = clamp_param(t, 0.0, 1.0);
        match *self {
            Easing::Linear => t,
            Easing::Penner(f, EaseMode::In) => f.ease_in(t),
            Easing::Penner(f, EaseMode::Out) => 1.0 - f.ease_in(1.0 - t),
            Easing::Penner(f, EaseMode::InOut) if t < 0.5 => 0.5 * f.ease_in(2.0 * t),
            Easing::Penner(f, EaseMode::InOut) => 1.0 - 0.5 * f.ease_in(2.0 - 2.0 * t),
            Easing::CubicBezier(c) => c.solve(t, CSS_ACCURACY),
        }
    }
}

impl TimingFn for Easing {}

/// CSS `cubic-bezier` as a timing curve: `y(u)` where `x(u) = t` to
/// [`CSS_ACCURACY`].
impl Curve for CubicBezierEasing {
    type Param = f64;
    type Point = f64;
    fn domain(&self) -> Interval<f64> {
        Interval::unit()
    }
    fn sample(&self, t: f64) -> f64 {
        self.solve(t, CSS_ACCURACY)
    }
}

impl TimingFn for CubicBezierEasing {}

impl fmt::Display for Easing {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Easing::Linear => f.write_str("linear"),
            Easing::Penner(fam, mode) => {
                let m = match mode {
                    EaseMode::In => "in",
                    EaseMode::Out => "out",
                    EaseMode::InOut => "in-out",
                };
                write!(f, "{}-{m}", fam.name())
            }
            Easing::CubicBezier(c) => {
                write!(f, "cubic-bezier({}, {}, {}, {})", c.x1, c.y1, c.x2, c.y2)
            }
        }
    }
}

impl FromStr for Easing {
    type Err = CurveError;
    fn from_str(s: &str) -> Result<Self, CurveError> {
        let s = s.trim();
        let unknown = || CurveError::UnknownEasing(s.to_owned());
        let preset = match s {
            "linear" => return Ok(Easing::Linear),
            "ease" => Some(CubicBezierEasing::EASE),
            "ease-in" => Some(CubicBezierEasing::EASE_IN),
            "ease-out" => Some(CubicBezierEasing::EASE_OUT),
            "ease-in-out" => Some(CubicBezierEasing::EASE_IN_OUT),
            _ => None,
        };
        if let Some(c) = preset {
            return Ok(Easing::CubicBezier(c));
        }
        if let Some(args) = s
            .strip_prefix("cubic-bezier(")
            .and_then(|r| r.strip_suffix(')'))
        {
            let v: Vec<f64> = args
                .split(',')
                .map(|a| a.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|_| CurveError::CubicBezierArgs)?;
            let [x1, y1, x2, y2] = v[..] else {
                return Err(CurveError::CubicBezierArgs);
            };
            return CubicBezierEasing::new(x1, y1, x2, y2).map(Easing::CubicBezier);
        }
        let (fam, mode) = if let Some(f) = s.strip_suffix("-in-out") {
            (f, EaseMode::InOut)
        } else if let Some(f) = s.strip_suffix("-in") {
            (f, EaseMode::In)
        } else if let Some(f) = s.strip_suffix("-out") {
            (f, EaseMode::Out)
        } else {
            return Err(unknown());
        };
        let fam = FAMILIES.iter().find(|f| f.1 == fam).ok_or_else(unknown)?.0;
        Ok(Easing::Penner(fam, mode))
    }
}

impl From<Easing> for String {
    fn from(e: Easing) -> String {
        e.to_string()
    }
}

impl TryFrom<String> for Easing {
    type Error = CurveError;
    fn try_from(s: String) -> Result<Self, CurveError> {
        s.parse()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_round_trips_and_hits_its_ends() {
        for fam in EaseFamily::ALL {
            for mode in [EaseMode::In, EaseMode::Out, EaseMode::InOut] {
                let e = Easing::Penner(fam, mode);
                let back: Easing = e.to_string().parse().unwrap();
                assert_eq!(back, e);
                assert!(e.sample(0.0).abs() < 1e-12, "{e} at 0");
                assert!((e.sample(1.0) - 1.0).abs() < 1e-12, "{e} at 1");
            }
        }
    }

    #[test]
    fn smooth_in_out_is_hermite_h1() {
        let e = Easing::Penner(EaseFamily::Smooth, EaseMode::InOut);
        for i in 0..=20 {
            let t = i as f64 / 20.0;
            assert!((e.sample(t) - (3.0 * t * t - 2.0 * t * t * t)).abs() < 1e-12);
        }
    }

    #[test]
    fn css_solver_is_accurate_on_steep_curves() {
        // Nearly vertical start: Newton's slope vanishes, bisection saves it.
        let c = CubicBezierEasing::new(0.0, 1.0, 0.0, 1.0).unwrap();
        for i in 0..=100 {
            let t = i as f64 / 100.0;
            let u = c.param_for(t, 1e-10);
            assert!((CubicBezierEasing::bez(u, 0.0, 0.0) - t).abs() <= 1e-10);
        }
    }
}
