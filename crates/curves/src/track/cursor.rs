//! Playback's sampler: a [`TrackCursor`] remembers its segment.

use super::{Track, TrackValue};
use crate::Curve;

/// Samples a track at increasing times in O(1) each. On uneven keys it
/// tests the segment it sampled last, then the next one, and gallops when
/// time skips ahead; going back in time searches again. On uniform cubic
/// keys it is random access, O(1) anywhere and quicker there than any
/// test of the current segment.
///
/// ```
/// use doodle_curves::{Curve, Track};
/// let times: Vec<f32> = (0..10).map(|i| i as f32 * 0.1).collect();
/// let values: Vec<f32> = times.iter().map(|t| t * t).collect();
/// let track = Track::catmull_rom(&times, &values)?;
/// let mut cursor = track.cursor();
/// for k in 0..100 {
///     let t = k as f32 * 0.01;
///     assert_eq!(cursor.sample(t), track.sample(t));
/// }
/// # Ok::<(), doodle_curves::TrackError>(())
/// ```
#[derive(Debug, Clone)]
pub struct TrackCursor<'a, T: TrackValue> {
    track: &'a Track<T>,
    /// The segment sampled last (0 until the first sample finds one).
    index: usize,
    /// Whether the track's keys are uniform and its segments cubic: the
    /// cursor is then random access ([`Track::sample_uniform`]). Held here,
    /// in the caller's registers, so that a loop tests it once.
    uniform: bool,
}

impl<'a, T: TrackValue> TrackCursor<'a, T> {
    /// A cursor at the start of `track`.
    pub(super) fn new(track: &'a Track<T>) -> Self {
        TrackCursor {
            track,
            index: 0,
            uniform: track.is_uniform_cubic(),
        }
    }

    /// The value at time `t`.
    ///
    /// The out-of-line jump is a function of the track and the index only,
    /// not of `&mut self`, so that the cursor stays in registers in a
    /// caller's loop (a cursor passed by reference to an out-of-line call
    /// is kept in memory, and so is everything the loop holds across it).
    #[inline(always)]
    pub fn sample(&mut self, t: f32) -> T {
        // On uniform cubic keys the O(1) guess beats testing the current
        // segment, whose test fails every other frame at 60 fps over 30 fps
        // keys and every frame of a sweep that skips keys: 4.6 against
        // 5.4 ns a sample (`benches/curves.rs`).
        if self.uniform {
            return self.track.sample(t);
        }
        self.step(t)
    }

    /// On other keys: the current segment, the next, or a jump.
    #[inline]
    fn step(&mut self, t: f32) -> T {
        let (i, track) = (self.index, self.track);
        let n = track.segment_count();
        if i < n && track.holds(i, t) {
            return track.eval(i, &track.segments[i], t);
        }
        // Playback's usual case on uneven keys: the next segment.
        if i + 1 < n && track.holds(i + 1, t) {
            self.index = i + 1;
            return track.eval(i + 1, &track.segments[i + 1], t);
        }
        let (j, v) = track.seek_from(i, t);
        self.index = j;
        v
    }
}

impl<T: TrackValue> Track<T> {
    /// A cursor's jump from segment `from` to wherever `t` is, and the
    /// value there: on uniform keys the O(1) lookup, on uneven ones a
    /// gallop; outside the keys the held value (and `from` kept).
    #[inline(never)]
    fn seek_from(&self, from: usize, t: f32) -> (usize, T) {
        let found = if self.uniform.is_some() {
            self.find(t)
        } else {
            self.gallop(from, t)
        };
        match found {
            Some((i, s)) => (i, self.eval(i, s, t)),
            None => (from, self.held(t)),
        }
    }

    /// On uneven keys, the segment holding `t`: skipping ahead from segment
    /// `from`, gallop (1, 2, 4, … segments) and bisect the last gap,
    /// O(log gap); otherwise search the whole track.
    fn gallop(&self, from: usize, t: f32) -> Option<(usize, &super::segment::Segment<T>)> {
        let times = &self.times;
        let n = self.segment_count();
        if !(t >= self.first.0 && t < self.last.0 && times[from] <= t) {
            return self.find(t);
        }
        let (mut lo, mut step) = (from, 1);
        while lo + step < n && times[lo + step] <= t {
            lo += step;
            step *= 2;
        }
        let hi = (lo + step).min(n);
        let i = lo + times[lo..hi].partition_point(|&k| k <= t) - 1;
        Some((i, &self.segments[i]))
    }
}
