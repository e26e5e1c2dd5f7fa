//! Holds: the pen staying within a small box for a while, whatever it
//! trembles inside it.
//!
//! Each sample is first averaged with the samples of the last `smooth`
//! seconds: a tremor of 7–13 Hz averages out over a period or two, wherever
//! it is and however large, while a pen that moves, however slowly (round a
//! corner, starting from rest), keeps moving on average. The window is then
//! the longest run of the latest averaged positions whose bounding box
//! fits in a square of side 2r (no anchor: a window anchored on its first
//! sample would break on a tremor half the size). A window is a hold when
//! it has lasted long enough and the averaged pen has rested in it: over
//! some stretch of `time` s its path is at most `speed` px per second long
//! (the stretch, not the whole window, which also holds the average
//! catching up as the pen stops and starts). That tells a
//! pause from a pen rounding a sharp touch-down slowly (the two-thirds
//! power law slows it there), whose x hardly moves while y goes down and
//! back up, inside a small box, but along a path. Each sample costs O(1)
//! but when it breaks the box, when the window is searched back for the
//! longest run that still fits.

use glam::Vec2;
use std::collections::VecDeque;

/// The pen held still: within a small box for a while.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hold {
    /// The centre of the box the pen stayed in.
    pub pos: Vec2,
    pub t0: f64,
    pub t1: f64,
}

/// The window of the latest samples that fit in the box.
#[derive(Clone, Debug)]
pub struct Still {
    side: f32,
    time: f64,
    speed: f32,
    /// The share of the pen's own pace it may keep in a hold (`new`).
    pace: f32,
    /// The first sample's time: a hold starts no earlier.
    first: f64,
    /// The samples of the last `smooth` s, and their sum.
    smooth: f64,
    recent: VecDeque<(Vec2, f64)>,
    sum: (f64, f64),
    /// Averaged positions, their times and the averaged pen's path length
    /// up to each (from any origin: only differences count).
    window: VecDeque<(Vec2, f64, f32)>,
    lo: Vec2,
    hi: Vec2,
    /// The shortest averaged path over any `time` s of the window.
    calm: f32,
    /// The averaged pen's path so far, measured between positions at least
    /// [`PATH_STEP`] s apart (so that the noise left in the average adds up
    /// as a random walk, not step by step), and the last such position.
    path: f32,
    node: Option<(Vec2, f64)>,
}

/// The time between the positions the averaged pen's path is measured on.
const PATH_STEP: f64 = 0.04;

impl Still {
    /// Holds of at least `time` s within a box of side `2 * radius` px,
    /// the pen's position averaged over `smooth` s, travelling at most
    /// `speed` px/s on average, or `pace` times the averaged pen's own pace
    /// before the hold where that is more (a fast hand's tremor leaves more
    /// of a creep in the average; a slow hand rounds its corners slower).
    pub fn new(radius: f32, time: f64, smooth: f64, speed: f32, pace: f32) -> Still {
        Still {
            side: 2.0 * radius.max(0.0),
            time,
            speed,
            pace,
            first: f64::NAN,
            smooth: smooth.max(0.0),
            recent: VecDeque::new(),
            sum: (0.0, 0.0),
            window: VecDeque::new(),
            lo: Vec2::splat(f32::INFINITY),
            hi: Vec2::splat(f32::NEG_INFINITY),
            calm: f32::INFINITY,
            path: 0.0,
            node: None,
        }
    }

    /// The hold the window is now, if it has lasted long enough. An
    /// average stands for the pen half its span earlier: so do the times.
    pub fn current(&self) -> Option<Hold> {
        let (&(_, t0, s0), &(_, t1, _)) = (self.window.front()?, self.window.back()?);
        let lag = |t: f64| (t - 0.5 * self.smooth).max(self.first);
        // The averaged pen's pace from its first average to the window,
        // once it has gone on for a hold's time (before, no pace is known).
        let drawn = t0 - self.first - self.smooth;
        let pace = if drawn >= self.time {
            s0 / drawn as f32
        } else {
            0.0
        };
        let speed = self.speed.max(self.pace * pace);
        let still = self.calm <= speed * self.time as f32;
        (t1 - t0 >= self.time && still).then(|| Hold {
            pos: 0.5 * (self.lo + self.hi),
            t0: lag(t0),
            t1: lag(t1),
        })
    }

    /// Adds a sample; returns the hold it ended, if any.
    pub fn push(&mut self, p: Vec2, t: f64) -> Option<Hold> {
        if self.first.is_nan() {
            self.first = t;
        }
        let p = self.average(p, t);
        // Until the average spans its full time it lags the pen by less,
        // and would creep at a fraction of the pen's speed.
        if t - self.first < self.smooth {
            return None;
        }
        match self.node {
            Some((q, tq)) if t - tq >= PATH_STEP => {
                self.path += q.distance(p);
                self.node = Some((p, t));
            }
            None => self.node = Some((p, t)),
            _ => {}
        }
        let path = self.path;
        let (lo, hi) = (self.lo.min(p), self.hi.max(p));
        if (hi - lo).max_element() <= self.side {
            self.window.push_back((p, t, path));
            (self.lo, self.hi) = (lo, hi);
            if t - self.window.front().map_or(t, |e| e.1) >= self.time {
                self.calm = self.calm.min(self.path_before(self.window.len() - 1));
            }
            return None;
        }
        let ended = self.current();
        if ended.is_some() {
            // A hold is over: what follows starts afresh, not from the
            // tail of the rest.
            self.window.clear();
        }
        // The longest run ending at p that fits: search back from p.
        let (mut lo, mut hi) = (p, p);
        let mut keep = 0;
        for &(q, _, _) in self.window.iter().rev() {
            let (l, h) = (lo.min(q), hi.max(q));
            if (h - l).max_element() > self.side {
                break;
            }
            (lo, hi) = (l, h);
            keep += 1;
        }
        let drop = self.window.len() - keep;
        self.window.drain(..drop);
        self.window.push_back((p, t, path));
        (self.lo, self.hi) = (lo, hi);
        // Only a window that lasts long enough has a stretch to measure.
        let span =
            self.window.back().map_or(0.0, |e| e.1) - self.window.front().map_or(0.0, |e| e.1);
        self.calm = if span < self.time {
            f32::INFINITY
        } else {
            (0..self.window.len())
                .map(|i| self.path_before(i))
                .fold(f32::INFINITY, f32::min)
        };
        ended
    }

    /// The averaged path over the `time` s up to window entry i (infinite
    /// when the window does not reach that far back).
    fn path_before(&self, i: usize) -> f32 {
        let (_, t, s) = self.window[i];
        let n = self.window.partition_point(|e| e.1 <= t - self.time);
        if n == 0 || n > i {
            return f32::INFINITY;
        }
        s - self.window[n - 1].2
    }

    /// The mean of the samples of the last `smooth` s, this one included.
    fn average(&mut self, p: Vec2, t: f64) -> Vec2 {
        self.recent.push_back((p, t));
        self.sum.0 += p.x as f64;
        self.sum.1 += p.y as f64;
        while let Some(&(q, tq)) = self.recent.front() {
            if t - tq <= self.smooth {
                break;
            }
            self.recent.pop_front();
            self.sum.0 -= q.x as f64;
            self.sum.1 -= q.y as f64;
        }
        let n = self.recent.len() as f64;
        Vec2::new((self.sum.0 / n) as f32, (self.sum.1 / n) as f32)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn a_pen_trembling_inside_the_box_is_held() {
        let mut s = Still::new(4.0, 0.25, 0.0, f32::INFINITY, 0.0);
        for i in 0..60 {
            let t = i as f64 / 120.0;
            let wobble = 3.0 * (t * 10.0 * std::f64::consts::TAU).sin() as f32;
            assert_eq!(s.push(Vec2::new(50.0 + wobble, 20.0 - wobble), t), None);
        }
        let h = s.current().expect("held");
        assert!(h.t0 == 0.0 && h.pos.distance(Vec2::new(50.0, 20.0)) < 0.5);
        let ended = s.push(Vec2::new(80.0, 20.0), 0.6).expect("ended");
        assert_eq!(ended.t0, 0.0);
        assert!(s.current().is_none());
    }

    #[test]
    fn a_moving_pen_is_never_held() {
        let mut s = Still::new(4.0, 0.25, 0.0, f32::INFINITY, 0.0);
        for i in 0..200 {
            let t = i as f64 / 120.0;
            assert_eq!(s.push(Vec2::new(i as f32 * 2.0, 0.0), t), None);
            assert!(s.current().is_none());
        }
    }

    #[test]
    fn a_large_tremor_averages_out_and_a_slow_corner_does_not() {
        // The reader's sizes for H = 100 px: a box of half-side 2 px, at
        // most 15 px/s. 3 px of tremor at 13 Hz: too much for the box, held
        // once averaged over 0.15 s. (At 10 Hz, where a 0.15 s boxcar
        // leaves a fifth of it, such a tremor can still break a pause.)
        let mut s = Still::new(2.0, 0.25, 0.15, 15.0, 0.0);
        let mut held = false;
        for i in 0..72 {
            let t = i as f64 / 120.0;
            let wobble = 3.0 * (t * 13.0 * std::f64::consts::TAU).sin() as f32;
            s.push(Vec2::new(50.0 + wobble, 20.0), t);
            held |= s.current().is_some();
        }
        assert!(held);
        // Round a sharp touch-down at 30 px/s: down 3.75 px and back up,
        // the average inside the box, but travelling.
        let mut s = Still::new(2.0, 0.25, 0.15, 15.0, 0.0);
        for i in 0..30 {
            let t = i as f64 / 120.0;
            let y = 3.75 - (30.0 * t as f32 - 3.75).abs();
            s.push(Vec2::new(0.5 * t as f32, y), t);
            assert!(s.current().is_none(), "{t}");
        }
        // 20 px/s, steadily: always on the move.
        let mut s = Still::new(2.0, 0.25, 0.15, 15.0, 0.0);
        for i in 0..120 {
            let t = i as f64 / 120.0;
            s.push(Vec2::new(20.0 * t as f32, 0.0), t);
            assert!(s.current().is_none());
        }
    }

    proptest! {
        /// The window always fits in the box, and is the longest run of the
        /// latest samples that does.
        #[test]
        fn the_window_is_the_longest_fitting_run(
            steps in prop::collection::vec((-3.0f32..3.0, -3.0f32..3.0), 1..120)
        ) {
            let mut s = Still::new(2.5, 1e9, 0.0, f32::INFINITY, 0.0);
            let mut all = Vec::new();
            let mut p = Vec2::ZERO;
            for (i, (dx, dy)) in steps.into_iter().enumerate() {
                p += Vec2::new(dx, dy);
                all.push(p);
                s.push(p, i as f64);
                let fits = |run: &[Vec2]| {
                    let lo = run.iter().fold(Vec2::INFINITY, |a, &b| a.min(b));
                    let hi = run.iter().fold(Vec2::NEG_INFINITY, |a, &b| a.max(b));
                    (hi - lo).max_element() <= 5.0
                };
                let n = s.window.len();
                prop_assert!(n <= all.len() && fits(&all[all.len() - n..]));
                prop_assert!(n == all.len() || !fits(&all[all.len() - n - 1..]));
            }
        }
    }
}
