//! Preprocessing of one motion stroke, incrementally, as the pen moves:
//! duplicates and jitter dropped, even arc-length resampling that keeps the
//! pen's time at every point, light smoothing, and pen holds found.
//!
//! Every output depends only on the samples before it (smoothing waits one
//! point), so feeding a stroke sample by sample and feeding it whole give
//! the same points.

use doodle_sketch::Sample;
use glam::Vec2;

/// A point of the resampled, smoothed curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    pub pos: Vec2,
    /// Sketch time the pen passed here.
    pub t: f64,
    /// Arc length from the stroke's first sample, px.
    pub s: f32,
}

pub use super::still::Hold;
use super::still::Still;

/// Incremental preprocessing of one stroke.
#[derive(Clone, Debug)]
pub struct Prep {
    step: f32,
    jitter: f32,
    /// The last sample kept, and the arc length there.
    kept: Option<(Vec2, f64, f32)>,
    /// Time of the latest sample seen.
    latest: f64,
    /// Arc length at which the next resampled point falls.
    next_s: f32,
    /// Resampled, not yet smoothed.
    raw: Vec<Point>,
    /// Resampled and smoothed: the curve the reader works on.
    pub points: Vec<Point>,
    /// Holds found so far, in time order.
    pub holds: Vec<Hold>,
    /// The latest samples that fit in a hold's box.
    still: Still,
    finished: bool,
}

impl Prep {
    /// `step` and `jitter` in px; `hold`: the half-side of a hold's box (px)
    /// and its least duration (s);
    /// `hold.2` in seconds too: the pen's position is averaged over it
    /// before a hold is looked for, and travels at most `hold.3` px/s in
    /// one, or `hold.4` times its own pace before it where that is more.
    pub fn new(step: f32, jitter: f32, hold: (f32, f64, f64, f32, f32)) -> Self {
        Prep {
            step: step.max(0.1),
            jitter: jitter.max(0.0),
            kept: None,
            latest: f64::NEG_INFINITY,
            next_s: 0.0,
            raw: Vec::new(),
            points: Vec::new(),
            holds: Vec::new(),
            still: Still::new(hold.0, hold.1, hold.2, hold.3, hold.4),
            finished: false,
        }
    }

    /// Arc length the pen has drawn so far (including the stretch after the
    /// last resampled point).
    pub fn pen_s(&self) -> f32 {
        self.kept.map_or(0.0, |k| k.2)
    }

    /// Time of the latest sample.
    pub fn latest(&self) -> f64 {
        self.latest
    }

    /// The hold going on now, if the pen has been still long enough.
    pub fn ongoing_hold(&self) -> Option<Hold> {
        self.still.current().filter(|_| !self.finished)
    }

    /// Feeds one sample. Samples that are not finite, or earlier than the
    /// last, are ignored: the reader must survive any stream.
    pub fn push(&mut self, s: Sample) {
        if self.finished || !(s.x.is_finite() && s.y.is_finite() && s.t.is_finite()) {
            return;
        }
        if s.t < self.latest {
            return;
        }
        let p = s.pos();
        if let Some(hold) = self.still.push(p, s.t) {
            self.holds.push(hold);
        }
        self.latest = s.t;
        match self.kept {
            None => {
                self.kept = Some((p, s.t, 0.0));
                self.emit(Point {
                    pos: p,
                    t: s.t,
                    s: 0.0,
                });
                self.next_s = self.step;
            }
            Some((q, tq, sq)) => {
                let d = q.distance(p);
                if d < self.jitter.max(1e-4) {
                    return;
                }
                let s_end = sq + d;
                while self.next_s <= s_end {
                    // (At most 1: far from the origin `next_s − sq` rounds
                    // up past `d`, and a point timed after its sample put
                    // the next point's time before it, a motion ending
                    // before it started.)
                    let u = ((self.next_s - sq) / d).min(1.0);
                    self.emit(Point {
                        pos: q.lerp(p, u),
                        t: tq + (s.t - tq) * u as f64,
                        s: self.next_s,
                    });
                    self.next_s += self.step;
                }
                self.kept = Some((p, s.t, s_end));
            }
        }
    }

    /// The stroke has ended: the last stretch and the last hold are
    /// flushed.
    pub fn finish(&mut self) {
        if self.finished {
            return;
        }
        if let Some((p, t, s)) = self.kept {
            let last_s = self.raw.last().map_or(-1.0, |r| r.s);
            if s - last_s > 0.3 * self.step {
                self.emit(Point { pos: p, t, s });
            }
        }
        if let Some(hold) = self.still.current() {
            self.holds.push(hold);
        }
        if let Some(&last) = self.raw.last()
            && self.points.len() < self.raw.len()
        {
            self.points.push(last);
        }
        self.finished = true;
    }

    /// A resampled point: smoothing with the [1 2 1] / 4 kernel makes the
    /// point before it final.
    fn emit(&mut self, p: Point) {
        self.raw.push(p);
        let n = self.raw.len();
        if n == 2 {
            self.points.push(self.raw[0]);
        } else if n > 2 {
            let (a, b, c) = (self.raw[n - 3], self.raw[n - 2], p);
            self.points.push(Point {
                pos: (a.pos + 2.0 * b.pos + c.pos) * 0.25,
                ..b
            });
        }
    }
}

/// Index of the last point at or before time `t` (0 if none).
pub fn index_at(points: &[Point], t: f64) -> usize {
    points.partition_point(|p| p.t <= t).saturating_sub(1)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(n: usize, dx: f32, dt: f64) -> Vec<Sample> {
        (0..n)
            .map(|i| Sample::new(i as f32 * dx, 0.0, i as f64 * dt))
            .collect()
    }

    #[test]
    fn resamples_evenly_and_keeps_time() {
        let mut prep = Prep::new(2.0, 0.5, (3.0, 0.25, 0.0, f32::INFINITY, 0.0));
        for s in line(101, 1.0, 0.01) {
            prep.push(s);
        }
        prep.finish();
        let pts = &prep.points;
        assert_eq!(pts.len(), 51);
        for w in pts.windows(2) {
            assert!((w[1].s - w[0].s - 2.0).abs() < 1e-4);
            assert!((w[1].pos.x - w[0].pos.x - 2.0).abs() < 1e-3);
            assert!((w[1].t - w[0].t - 0.02).abs() < 1e-9);
        }
    }

    #[test]
    fn a_still_pen_is_a_hold_and_adds_no_points() {
        let mut prep = Prep::new(2.0, 0.5, (3.0, 0.25, 0.0, f32::INFINITY, 0.0));
        for i in 0..120 {
            let wiggle = if i % 2 == 0 { 0.2 } else { -0.2 };
            prep.push(Sample::new(10.0 + wiggle, 5.0, i as f64 / 120.0));
        }
        prep.push(Sample::new(30.0, 5.0, 1.01));
        prep.finish();
        assert_eq!(prep.holds.len(), 1);
        let h = prep.holds[0];
        assert!(h.t0 < 0.01 && (h.t1 - 119.0 / 120.0).abs() < 1e-9);
        assert!(prep.points.len() <= 12, "{}", prep.points.len());
    }

    #[test]
    fn bad_samples_are_ignored() {
        let mut prep = Prep::new(2.0, 0.5, (3.0, 0.25, 0.0, f32::INFINITY, 0.0));
        prep.push(Sample::new(f32::NAN, 0.0, 0.0));
        prep.push(Sample::new(0.0, 0.0, 1.0));
        prep.push(Sample::new(5.0, 0.0, 0.5));
        prep.push(Sample::new(5.0, 0.0, f64::INFINITY));
        prep.finish();
        assert_eq!(prep.points.len(), 1);
    }
}
