//! The playback clock: where in the clip the window is, and how it moves.
//!
//! Time advances by the frame's wall-clock interval times the view's
//! playback rate (0.25× to 2×; a view setting, unlike the file's `speed`).
//! At the end of the clip the playhead waits while the person is still
//! drawing (the clip is about to grow), and loops otherwise when looping is
//! on: the character performs each gesture as soon as it is read, and
//! nothing is skipped.

/// The slowest and fastest playback rates.
pub const RATES: (f32, f32) = (0.25, 2.0);

/// One step of the arrow keys: a frame at 30 fps.
pub const FRAME_STEP: f32 = 1.0 / 30.0;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Playhead {
    /// Clip time, s.
    pub t: f32,
    pub playing: bool,
    pub looping: bool,
    /// Playback rate, clamped to [`RATES`].
    pub rate: f32,
}

impl Default for Playhead {
    fn default() -> Self {
        Playhead {
            t: 0.0,
            playing: true,
            looping: true,
            rate: 1.0,
        }
    }
}

impl Playhead {
    /// Moves on by `dt` seconds of wall-clock time in a clip of `duration`;
    /// `drawing`: a stroke is under the pen, so the end is not an end yet.
    pub fn advance(&mut self, dt: f32, duration: f32, drawing: bool) {
        let duration = duration.max(0.0);
        if !self.playing || !dt.is_finite() || dt <= 0.0 {
            self.t = self.t.clamp(0.0, duration);
            return;
        }
        let at_end = self.t >= duration;
        self.t += dt * self.rate.clamp(RATES.0, RATES.1);
        if self.t > duration {
            // Only a playhead that had already reached the end loops, so
            // the last pose is shown for at least one frame.
            self.t = if self.looping && !drawing && at_end && duration > 0.0 {
                0.0
            } else {
                duration
            };
        }
    }

    pub fn toggle(&mut self) {
        self.playing = !self.playing;
    }

    /// Pauses and steps `frames` frames (negative: back).
    pub fn step(&mut self, frames: i32, duration: f32) {
        self.playing = false;
        self.t = (self.t + frames as f32 * FRAME_STEP).clamp(0.0, duration.max(0.0));
    }

    /// Moves to clip time `t` (the timeline's scrub).
    pub fn seek(&mut self, t: f32, duration: f32) {
        if t.is_finite() {
            self.t = t.clamp(0.0, duration.max(0.0));
        }
    }

    pub fn set_rate(&mut self, rate: f32) {
        if rate.is_finite() {
            self.rate = rate.clamp(RATES.0, RATES.1);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn waits_at_the_end_while_drawing_then_loops() {
        let mut p = Playhead::default();
        p.advance(0.6, 1.0, true);
        p.advance(0.6, 1.0, true);
        assert_eq!(p.t, 1.0);
        p.advance(0.1, 1.0, true);
        assert_eq!(p.t, 1.0, "waits for the clip to grow");
        p.advance(0.1, 1.0, false);
        assert_eq!(p.t, 0.0, "loops once the pen is up");
    }

    #[test]
    fn a_growing_clip_plays_on_from_where_it_waited() {
        let mut p = Playhead::default();
        p.advance(0.5, 0.0, true);
        assert_eq!(p.t, 0.0);
        p.advance(0.25, 1.0, true);
        assert_eq!(p.t, 0.25);
    }

    #[test]
    fn rate_scales_time_and_is_clamped() {
        let mut p = Playhead::default();
        p.set_rate(0.25);
        p.advance(1.0, 10.0, false);
        assert!((p.t - 0.25).abs() < 1e-6);
        p.set_rate(9.0);
        assert_eq!(p.rate, 2.0);
        p.set_rate(0.0);
        assert_eq!(p.rate, 0.25);
    }

    #[test]
    fn paused_and_stepped() {
        let mut p = Playhead::default();
        p.toggle();
        p.advance(1.0, 10.0, false);
        assert_eq!(p.t, 0.0);
        p.step(3, 10.0);
        assert!((p.t - 0.1).abs() < 1e-6);
        p.step(-10, 10.0);
        assert_eq!(p.t, 0.0);
        p.seek(20.0, 10.0);
        assert_eq!(p.t, 10.0);
    }

    #[test]
    fn without_looping_it_stops_at_the_end() {
        let mut p = Playhead {
            looping: false,
            ..Default::default()
        };
        for _ in 0..5 {
            p.advance(0.5, 1.0, false);
        }
        assert_eq!(p.t, 1.0);
    }
}
