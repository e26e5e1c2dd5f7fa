//! Playback's sampler: a [`TrackCursor`] remembers its segment.

use super::segment::Segment;
use super::{Track, TrackValue};

/// Samples a track at increasing times in O(1) each: it keeps the current
/// segment (a copy, so the common case touches nothing else), steps to the
/// next one, and jumps (O(1) on uniform keys, galloping search otherwise)
/// when time skips ahead. Going back in time searches again.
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
    /// The track's segments, held here so the hot path reads one slice.
    segments: &'a [Segment<T>],
    /// The current segment (0 until the first sample finds one).
    index: usize,
}

impl<'a, T: TrackValue> TrackCursor<'a, T> {
    /// A cursor at the start of `track`.
    pub(super) fn new(track: &'a Track<T>) -> Self {
        TrackCursor {
            track,
            segments: &track.segments,
            index: 0,
        }
    }

    /// The value at time `t`.
    #[inline]
    pub fn sample(&mut self, t: f32) -> T {
        let (i, track) = (self.index, self.track);
        if let Some(s) = self.segments.get(i)
            && s.holds(t)
        {
            return track.eval(i, s, t);
        }
        // Playback's usual case: the next segment.
        if let Some(s) = self.segments.get(i + 1)
            && s.holds(t)
        {
            self.index = i + 1;
            return track.eval(i + 1, s, t);
        }
        self.seek(t)
    }

    /// Anywhere else: on uniform keys one O(1) guess (as random access),
    /// on uneven ones a gallop. Kept out of line so that the two checks
    /// above stay a short loop body.
    #[inline(never)]
    fn seek(&mut self, t: f32) -> T {
        let track = self.track;
        let found = if track.uniform.is_some() {
            track.find(t)
        } else {
            self.gallop(t)
        };
        match found {
            Some((i, s)) => {
                self.index = i;
                track.eval(i, s, t)
            }
            None => track.held(t),
        }
    }

    /// On uneven keys, the segment holding `t`: skipping ahead, gallop
    /// (1, 2, 4, … segments) from the current one and bisect the last gap,
    /// O(log gap); otherwise search the whole track.
    #[inline(never)]
    fn gallop(&self, t: f32) -> Option<(usize, &'a Segment<T>)> {
        let track: &'a Track<T> = self.track;
        let times = &track.times;
        let n = self.segments.len();
        if !(t >= track.first.0 && t < track.last.0 && times[self.index] <= t) {
            return track.find(t);
        }
        let (mut lo, mut step) = (self.index, 1);
        while lo + step < n && times[lo + step] <= t {
            lo += step;
            step *= 2;
        }
        let hi = (lo + step).min(n);
        let i = lo + times[lo..hi].partition_point(|&k| k <= t) - 1;
        Some((i, &self.segments[i]))
    }
}
