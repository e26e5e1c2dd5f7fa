//! What a real pointer adds to a hand's stroke beyond [`Hand`]'s
//! Gaussian tremor and slow wobble: the physiological tremor of a tense
//! hand, a pen speed that swings within a gesture, and the sampling of a
//! cheap device (uneven event intervals, dropped events, whole pixels).
//!
//! [`Quirks::NONE`] changes nothing and draws no random numbers, so every
//! stroke drawn before quirks existed is drawn exactly as before.
//!
//! [`Hand`]: super::hand::Hand

use super::rng::Rng;
use glam::Vec2;
use std::f64::consts::TAU;

/// Extra unsteadiness and device behaviour for a [`Pen`](super::hand::Pen).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quirks {
    /// Peak amplitude of the oscillating tremor, px (0: none). It depends on
    /// time, not on the path, so it goes on while the pen is held still.
    pub shake: f32,
    /// Its frequency range, Hz: each axis oscillates at a frequency drawn
    /// from it, drifting slowly within it.
    pub shake_hz: (f64, f64),
    /// The pen's speed swings by up to this fraction either way (0.35:
    /// ±35 %), over a period of `swing_period` px of path.
    pub swing: f32,
    pub swing_period: (f32, f32),
    /// Event rate range, Hz: each interval is drawn afresh from it (None:
    /// the hand's steady rate).
    pub rate: Option<(f64, f64)>,
    /// Chance that an event is lost (never the first or last).
    pub drop: f64,
    /// Positions reported in whole pixels (a mouse).
    pub integer: bool,
}

impl Quirks {
    pub const NONE: Quirks = Quirks {
        shake: 0.0,
        shake_hz: (8.0, 12.0),
        swing: 0.0,
        swing_period: (100.0, 200.0),
        rate: None,
        drop: 0.0,
        integer: false,
    };

    /// Whether these quirks change anything.
    pub fn is_none(&self) -> bool {
        self.shake == 0.0
            && self.swing == 0.0
            && self.rate.is_none()
            && self.drop == 0.0
            && !self.integer
    }
}

impl Default for Quirks {
    fn default() -> Self {
        Quirks::NONE
    }
}

/// The random draws of one stroke's quirks, made once when the pen starts.
#[derive(Clone, Debug)]
pub(super) struct Drawn {
    pub q: Quirks,
    /// Tremor per axis: amplitude, base frequency (Hz), phase, and the slow
    /// drift of the frequency (rad/s of modulation).
    shake: [(f64, f64, f64, f64); 2],
    /// Speed swing: period (px) and phase.
    swing: (f64, f64),
    rng: Rng,
}

impl Drawn {
    pub fn new(q: Quirks, rng: &mut Rng) -> Drawn {
        if q.is_none() {
            return Drawn {
                q,
                shake: [(0.0, 0.0, 0.0, 0.0); 2],
                swing: (1.0, 0.0),
                rng: Rng::new(0),
            };
        }
        let axis = |rng: &mut Rng| {
            (
                q.shake as f64 * rng.range(0.8, 1.0) as f64,
                rng.range(q.shake_hz.0 as f32, q.shake_hz.1 as f32) as f64,
                rng.unit() * TAU,
                rng.range(0.3, 1.2) as f64,
            )
        };
        let shake = [axis(rng), axis(rng)];
        let swing = (
            rng.range(q.swing_period.0, q.swing_period.1) as f64,
            rng.unit() * TAU,
        );
        Drawn {
            q,
            shake,
            swing,
            rng: rng.fork(),
        }
    }

    /// The tremor's offset at time t.
    pub fn shake_at(&self, t: f64) -> Vec2 {
        if self.q.shake == 0.0 {
            return Vec2::ZERO;
        }
        let [x, y] = self.shake.map(|(amp, hz, phase, drift)| {
            // The frequency wanders by ±10 % around its base: a hand's
            // tremor is no pure tone.
            let f = hz * (1.0 + 0.1 * (drift * t).sin());
            amp * (TAU * f * t + phase).sin()
        });
        Vec2::new(x as f32, y as f32)
    }

    /// The speed factor after `travelled` px of path.
    pub fn speed_at(&self, travelled: f64) -> f64 {
        if self.q.swing == 0.0 {
            return 1.0;
        }
        1.0 + self.q.swing as f64 * (TAU * travelled / self.swing.0 + self.swing.1).sin()
    }

    /// The interval to the next event, s, given the hand's steady one.
    pub fn interval(&mut self, steady: f64) -> Option<f64> {
        let (lo, hi) = self.q.rate?;
        let (lo, hi) = (lo.max(1.0), hi.max(lo.max(1.0)));
        Some(1.0 / (lo + (hi - lo) * self.rng.unit()))
            .filter(|dt| dt.is_finite())
            .or(Some(steady))
    }

    /// Whether this event is lost.
    pub fn dropped(&mut self) -> bool {
        self.q.drop > 0.0 && self.rng.chance(self.q.drop)
    }

    /// How a device reports a position.
    pub fn report(&self, p: Vec2) -> Vec2 {
        if self.q.integer {
            p.round()
        } else {
            (p * 100.0).round() / 100.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_quirks_change_nothing() {
        let d = Drawn::new(Quirks::NONE, &mut Rng::new(3));
        assert_eq!(d.shake_at(1.234), Vec2::ZERO);
        assert_eq!(d.speed_at(77.0), 1.0);
        assert_eq!(d.report(Vec2::new(1.234, 5.678)), Vec2::new(1.23, 5.68));
    }

    #[test]
    fn tremor_stays_within_its_amplitude_and_swing_within_its_range() {
        let q = Quirks {
            shake: 3.0,
            swing: 0.35,
            ..Quirks::NONE
        };
        let d = Drawn::new(q, &mut Rng::new(9));
        for i in 0..1000 {
            let t = i as f64 * 0.003;
            let s = d.shake_at(t);
            assert!(s.x.abs() <= 3.0 && s.y.abs() <= 3.0);
            let v = d.speed_at(i as f64);
            assert!((0.65 - 1e-9..=1.35 + 1e-9).contains(&v));
        }
    }
}
