//! A hand holding a pen: turns an ideal path into samples as a pointer
//! device would deliver them.
//!
//! What makes a drawn stroke look drawn, and what the readers downstream
//! must cope with:
//!
//! - **timing**: samples at a fixed rate (120 Hz by default, with a little
//!   jitter in the clock), the pen accelerating from rest, slowing at corners
//!   in proportion to how sharply the path turns (the two-thirds power law
//!   of handwriting, Lacquaniti et al. 1983, in its simplest form), and
//!   holding still where the path says to;
//! - **shape**: a slow wobble along the stroke and a small tremor on every
//!   sample.
//!
//! Everything is seeded ([`Rng`]), so a seed always draws the same stroke.

use super::quirks::{Drawn, Quirks};
pub use super::rng::Rng;
use doodle_sketch::{Sample, Stroke};
use glam::Vec2;

/// How a hand draws: speed, sample rate, and how unsteady it is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hand {
    /// Pen speed on straight stretches, canvas px per second.
    pub speed: f32,
    /// Pointer sample rate in Hz.
    pub rate: f64,
    /// Standard deviation of the per-sample tremor, px.
    pub tremor: f32,
    /// Amplitude of the slow wobble along the stroke, px.
    pub wobble: f32,
    /// How much the pen slows at a sharp corner: speed there is this
    /// fraction of `speed`.
    pub corner_slowdown: f32,
}

impl Default for Hand {
    fn default() -> Self {
        Hand {
            speed: 600.0,
            rate: 120.0,
            tremor: 0.35,
            wobble: 1.2,
            corner_slowdown: 0.3,
        }
    }
}

impl Hand {
    /// A steady hand: no tremor, no wobble (for tests that need exact
    /// geometry; the timing is still a hand's).
    pub fn steady(speed: f32) -> Self {
        Hand {
            speed,
            tremor: 0.0,
            wobble: 0.0,
            ..Hand::default()
        }
    }

    /// A varied hand, drawn from `rng`: speed from `speed.0` to `speed.1`
    /// px/s, tremor and wobble up to `unsteadiness` px.
    pub fn varied(rng: &mut Rng, speed: (f32, f32), unsteadiness: f32) -> Self {
        Hand {
            speed: rng.range(speed.0, speed.1),
            rate: 120.0,
            tremor: rng.range(0.1, 0.35) * unsteadiness,
            wobble: rng.range(0.3, 1.0) * unsteadiness,
            corner_slowdown: rng.range(0.2, 0.45),
        }
    }
}

/// A pen drawing one stroke: the path is given as dense points, holds and
/// marks; [`Pen::finish`] times it and samples it.
///
/// ```
/// use doodle_testkit::{Hand, Pen, Rng};
/// use glam::Vec2;
/// let mut pen = Pen::new(Hand::default(), Rng::new(1));
/// pen.line_to(Vec2::new(0.0, 0.0), 1.0);
/// let m = pen.mark();
/// pen.line_to(Vec2::new(100.0, 0.0), 1.0);
/// let (stroke, times) = pen.finish(2.0);
/// assert!(stroke.points.len() > 10);
/// assert_eq!(stroke.points[0].t, 2.0);
/// assert!(times[m] >= 2.0);
/// ```
pub struct Pen {
    hand: Hand,
    rng: Rng,
    /// Dense path points with the extra time the pen rests on each.
    path: Vec<(Vec2, f64)>,
    marks: Vec<usize>,
    quirks: Drawn,
}

impl Pen {
    pub fn new(hand: Hand, rng: Rng) -> Self {
        Pen {
            hand,
            rng,
            path: Vec::new(),
            marks: Vec::new(),
            quirks: Drawn::new(Quirks::NONE, &mut Rng::new(0)),
        }
    }

    /// The same pen with a real device's and a tense hand's [`Quirks`].
    pub fn with_quirks(mut self, quirks: Quirks) -> Self {
        self.quirks = Drawn::new(quirks, &mut self.rng);
        self
    }

    /// The last point of the path, if any.
    pub fn position(&self) -> Option<Vec2> {
        self.path.last().map(|p| p.0)
    }

    /// Adds one path point.
    pub fn point(&mut self, p: Vec2) {
        if self.position() != Some(p) {
            self.path.push((p, 0.0));
        }
    }

    /// Adds a straight line to `p`, in steps of at most `step` px.
    pub fn line_to(&mut self, p: Vec2, step: f32) {
        let Some(from) = self.position() else {
            self.point(p);
            return;
        };
        let n = (from.distance(p) / step.max(0.05)).ceil().max(1.0) as usize;
        for i in 1..=n {
            self.point(from.lerp(p, i as f32 / n as f32));
        }
    }

    /// Adds the points of a curve, `f(u)` for u in (0, 1], in about 1 px
    /// steps.
    pub fn curve(&mut self, f: impl Fn(f32) -> Vec2) {
        // Estimate the length to choose the number of steps.
        let coarse: f32 = (0..32)
            .map(|i| f(i as f32 / 32.0).distance(f((i + 1) as f32 / 32.0)))
            .sum();
        let n = coarse.ceil().max(4.0) as usize;
        if self.position().is_none() {
            self.point(f(0.0));
        }
        for i in 1..=n {
            self.point(f(i as f32 / n as f32));
        }
    }

    /// Holds the pen still where it is for `seconds`.
    pub fn hold(&mut self, seconds: f64) {
        if let Some(last) = self.path.last_mut() {
            last.1 += seconds;
        }
    }

    /// Marks the current end of the path; [`finish`](Pen::finish) returns
    /// the time the pen passes each mark (the end of any hold there).
    pub fn mark(&mut self) -> usize {
        self.marks.push(self.path.len().saturating_sub(1));
        self.marks.len() - 1
    }

    /// Times the path from `t0`, samples it at the hand's rate, and returns
    /// the stroke with the time of each mark.
    pub fn finish(mut self, t0: f64) -> (Stroke, Vec<f64>) {
        let times = self.time_path(t0);
        let marks = self
            .marks
            .iter()
            .map(|&i| times.get(i).map_or(t0, |t| t.1))
            .collect();
        (self.sample(&times), marks)
    }

    /// For each path point, the time the pen arrives and the time it leaves.
    fn time_path(&self, t0: f64) -> Vec<(f64, f64)> {
        let n = self.path.len();
        let hand = self.hand;
        let speed = hand.speed.max(1.0) as f64;
        let mut out = Vec::with_capacity(n);
        let mut t = t0;
        let mut travelled = 0.0f64;
        let total: f64 = self
            .path
            .windows(2)
            .map(|w| w[0].0.distance(w[1].0) as f64)
            .sum();
        for i in 0..n {
            if i > 0 {
                let d = self.path[i - 1].0.distance(self.path[i].0) as f64;
                travelled += d;
                // Speed falls with the turning over the next few px, and the
                // pen starts from rest and stops at the end.
                let turn = self.turning_near(i, 6.0) as f64;
                let corner = 1.0 - (1.0 - hand.corner_slowdown as f64) * (turn / 1.2).min(1.0);
                let ramp_in = (travelled / 25.0).min(1.0);
                let ramp_out = ((total - travelled) / 25.0).min(1.0);
                let ramp = 0.35 + 0.65 * ramp_in.min(ramp_out);
                let v = speed * corner * ramp * self.quirks.speed_at(travelled);
                t += d / v.max(1.0);
            }
            let arrive = t;
            t += self.path[i].1;
            out.push((arrive, t));
        }
        out
    }

    /// Total turning, radians, of the path within `reach` px of point i.
    fn turning_near(&self, i: usize, reach: f32) -> f32 {
        let p = &self.path;
        let (mut a, mut b) = (i, i);
        while a > 0 && p[a].0.distance(p[i].0) < reach {
            a -= 1;
        }
        while b + 1 < p.len() && p[b].0.distance(p[i].0) < reach {
            b += 1;
        }
        let d1 = p[i].0 - p[a].0;
        let d2 = p[b].0 - p[i].0;
        if d1.length() < 1e-3 || d2.length() < 1e-3 {
            return 0.0;
        }
        d1.angle_to(d2).abs()
    }

    /// Samples the timed path at the hand's rate, with wobble and tremor.
    fn sample(&mut self, times: &[(f64, f64)]) -> Stroke {
        let Some(&(_, end)) = times.last() else {
            return Stroke::default();
        };
        let start = times[0].0;
        let dt = 1.0 / self.hand.rate.max(1.0);
        let (phase1, phase2) = (self.rng.range(0.0, 6.3), self.rng.range(0.0, 6.3));
        let (wave1, wave2) = (self.rng.range(60.0, 140.0), self.rng.range(20.0, 45.0));
        let mut points = Vec::new();
        let mut seg = 0;
        let mut k = 0u64;
        let mut t_uneven = start;
        loop {
            // The clock ticks at the rate with a little jitter, never
            // backward (or, on an uneven device, at intervals drawn afresh);
            // the last sample is the pen lifting at the end.
            let jitter = self.rng.range(-0.15, 0.15) as f64 * dt;
            let mut t = match self.quirks.interval(dt) {
                Some(step) if k > 0 => {
                    t_uneven += step;
                    t_uneven
                }
                _ => start + k as f64 * dt + if k == 0 { 0.0 } else { jitter },
            };
            let last = t >= end;
            if last {
                t = end;
            }
            while seg + 1 < times.len() && times[seg + 1].0 <= t {
                seg += 1;
            }
            let (pos, along) = self.position_at(times, seg, t);
            let wob = self.hand.wobble
                * Vec2::new(
                    (along / wave1 + phase1).sin(),
                    (along / wave2 + phase2).sin() * 0.7,
                );
            let tremor = self.hand.tremor * Vec2::new(self.rng.normal(), self.rng.normal());
            // Pointer APIs report to a fraction of a pixel and of a
            // millisecond; rounding keeps the sample files small.
            let p = self
                .quirks
                .report(pos + wob + tremor + self.quirks.shake_at(t));
            if k == 0 || last || !self.quirks.dropped() {
                points.push(Sample::new(p.x, p.y, (t * 1e5).round() / 1e5));
            }
            if last {
                break;
            }
            k += 1;
        }
        Stroke::new(points)
    }

    /// Position at time t within segment `seg`, and arc length so far
    /// (approximate: for the wobble's phase only).
    fn position_at(&self, times: &[(f64, f64)], seg: usize, t: f64) -> (Vec2, f32) {
        let (p0, (_, leave)) = (self.path[seg].0, times[seg]);
        let along = seg as f32;
        if t <= leave || seg + 1 >= self.path.len() {
            return (p0, along);
        }
        let (p1, (arrive, _)) = (self.path[seg + 1].0, times[seg + 1]);
        let u = ((t - leave) / (arrive - leave).max(1e-9)).clamp(0.0, 1.0) as f32;
        (p0.lerp(p1, u), along + u)
    }
}

/// How a drawing leans: italic shear, and a baseline that drifts up or down,
/// both about an origin (a doodle's first point, a character's feet).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Slant {
    pub origin: Vec2,
    /// x moves by `shear` px per px above the origin (tan of the lean).
    pub shear: f32,
    /// The baseline rises by `drift` px per px along x (negative: it sinks).
    /// In canvas coordinates rising means y decreasing.
    pub drift: f32,
}

impl Slant {
    pub const NONE: Slant = Slant {
        origin: Vec2::ZERO,
        shear: 0.0,
        drift: 0.0,
    };

    pub fn apply(&self, p: Vec2) -> Vec2 {
        let d = p - self.origin;
        let above = -d.y;
        self.origin + Vec2::new(d.x + self.shear * above, d.y - self.drift * d.x)
    }
}
