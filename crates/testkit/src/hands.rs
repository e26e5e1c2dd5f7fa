//! The hands the segmenter is measured on, each a documented parameter set,
//! and the corpus cases they draw with the truth of what was drawn.
//!
//! | hand | what it does to a doodle |
//! | --- | --- |
//! | clean | the test kit's first hand: 120 Hz, sub-pixel tremor, 2.5–6 H/s, a little slant and drift |
//! | hasty | 2–3 px tremor at 7–13 Hz over sensor noise (on while held still too), each landing up to ±6 % H off the ground line and drifting, gestures stretched ±10 % in x and ±12 % in y, speed swinging ±35 % within a gesture, quick spikes whose strokes cross, loops as tilted ellipses |
//! | mouse | uneven 60–125 Hz events with some dropped, whole-pixel positions, each gesture leaning up to ±0.3 of its height, 250–1100 px/s, crossing spikes and tilted loops |
//! | tablet | 200–240 Hz, very smooth, slow and deliberate (1.2–2.5 H/s) |
//! | trackpad | *not designed against*: written before the reader was changed and only ever measured held out. 45–80 Hz with drops, a slower 4–6 Hz tremor of about 1.5 px, speed swinging ±50 %, gestures stretched ±15 %, landings up to ±8 % H off, leaning ±0.2 |
//! | shaky | *not designed against*, added after the reader's last fit and only ever measured held out: a slow, trembling hand (an older hand, or an essential or rest tremor) drawing small. H 80–160 px, 0.9–2 H/s, a 3–6 Hz tremor of up to 2 px that goes on while the pen is held, the pace hesitating ±45 % over short stretches, gestures stretched ±8 % in x and ±10 % in y, landings up to ±5 % H off, leaning ±0.1 |
//!
//! Every hand but the shaky one draws characters of H from 100 to 230 px
//! ([`H_RANGE`]; the shaky hand draws smaller, [`HandParams::h`]), facing either
//! way, and every kind in every legal direction. Sizes stay well inside
//! their class after a stretch (see [`keep_in_class`]): the truth is what
//! the person meant, so a stretch that would carry a gesture over a class
//! boundary is held short of it.
//!
//! # Seeds: fit on one set, report on another
//!
//! A case is named by its hand and a seed. Seeds below [`HELD_OUT`] are
//! **tuning** seeds: every threshold and weight of the reader fitted from
//! data was fitted on them. Seeds from [`HELD_OUT`] on are **held back**:
//! the figures the corpus test reports and asserts are computed on them
//! only, and nothing was ever tuned by looking at them.

use super::doodle::{self, Doodle, DoodleSpec, Gesture, Variety};
use super::hand::Rng;
use super::quirks::Quirks;
use doodle_sketch::{Direction, Facing, MotionKind};
use glam::Vec2;

/// The first held-back seed; below it, tuning seeds.
pub const HELD_OUT: u64 = 1 << 40;

/// A hand to draw doodles with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Style {
    Clean,
    Hasty,
    Mouse,
    Tablet,
    /// A hand the reader was not designed against (module docs).
    Trackpad,
    /// A slow, trembling hand drawing small, added after the reader's
    /// last fit as a generalization check: nothing is tuned to it.
    Shaky,
}

impl Style {
    pub const ALL: [Style; 6] = [
        Style::Clean,
        Style::Hasty,
        Style::Mouse,
        Style::Tablet,
        Style::Trackpad,
        Style::Shaky,
    ];

    /// Whether the reader was ever tuned on this hand's tuning seeds (the
    /// trackpad and shaky hands are only ever measured held back).
    pub fn tuned_on(self) -> bool {
        !matches!(self, Style::Trackpad | Style::Shaky)
    }

    pub fn name(self) -> &'static str {
        match self {
            Style::Clean => "clean",
            Style::Hasty => "hasty",
            Style::Mouse => "mouse",
            Style::Tablet => "tablet",
            Style::Trackpad => "trackpad",
            Style::Shaky => "shaky",
        }
    }

    /// The hand's parameter set.
    pub fn params(self) -> HandParams {
        let base = HandParams {
            h: H_RANGE,
            speed: Speed::PerH(2.5, 6.0),
            rate: (120.0, 120.0),
            unsteadiness: 1.0,
            shear: 0.15,
            drift: 0.02,
            quirks: Quirks::NONE,
            stretch: (0.0, 0.0),
            wander: 0.0,
            lean: 0.0,
            cross_chance: 0.0,
            loop_aspect: 1.0,
            loop_tilt: 0.0,
        };
        match self {
            Style::Clean => base,
            Style::Hasty => HandParams {
                speed: Speed::PerH(3.0, 7.0),
                quirks: Quirks {
                    shake: 3.0,
                    shake_hz: (7.0, 13.0),
                    swing: 0.35,
                    swing_period: (0.4, 1.2),
                    ..Quirks::NONE
                },
                stretch: (0.10, 0.12),
                wander: 0.06,
                cross_chance: 0.5,
                loop_aspect: 1.6,
                loop_tilt: 0.6,
                ..base
            },
            Style::Mouse => HandParams {
                speed: Speed::Px(250.0, 1100.0),
                quirks: Quirks {
                    rate: Some((60.0, 125.0)),
                    drop: 0.08,
                    integer: true,
                    ..Quirks::NONE
                },
                shear: 0.0,
                lean: 0.3,
                cross_chance: 0.5,
                loop_aspect: 1.6,
                loop_tilt: 0.6,
                ..base
            },
            Style::Tablet => HandParams {
                speed: Speed::PerH(1.2, 2.5),
                rate: (200.0, 240.0),
                unsteadiness: 0.3,
                ..base
            },
            Style::Trackpad => HandParams {
                speed: Speed::PerH(2.0, 9.0),
                unsteadiness: 1.5,
                quirks: Quirks {
                    shake: 1.5,
                    shake_hz: (4.0, 6.0),
                    swing: 0.5,
                    swing_period: (0.3, 1.5),
                    rate: Some((45.0, 80.0)),
                    drop: 0.04,
                    integer: false,
                },
                stretch: (0.15, 0.15),
                wander: 0.08,
                lean: 0.2,
                cross_chance: 0.3,
                loop_aspect: 1.8,
                loop_tilt: 0.8,
                ..base
            },
            // A slow hand that trembles: the tremor of an older hand or of
            // essential and parkinsonian tremor is slower than a tense
            // hand's (3-6 Hz, not 7-13) and goes on at rest; the pen
            // moves slowly and hesitates (its pace swinging over a fifth
            // to a half of H), and such a hand draws small, so the same
            // tremor is a larger part of every gesture.
            Style::Shaky => HandParams {
                h: (80.0, 160.0),
                speed: Speed::PerH(0.9, 2.0),
                rate: (90.0, 120.0),
                unsteadiness: 1.2,
                drift: 0.03,
                quirks: Quirks {
                    shake: 2.0,
                    shake_hz: (3.0, 6.0),
                    swing: 0.45,
                    swing_period: (0.2, 0.5),
                    ..Quirks::NONE
                },
                stretch: (0.08, 0.10),
                wander: 0.05,
                lean: 0.1,
                cross_chance: 0.2,
                loop_aspect: 1.4,
                loop_tilt: 0.5,
                ..base
            },
        }
    }
}

/// Pen speed on straight stretches.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Speed {
    /// In multiples of H per second.
    PerH(f32, f32),
    /// In px per second, whatever H.
    Px(f32, f32),
}

/// A hand as a parameter set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HandParams {
    /// The range of H the hand draws characters at, px.
    pub h: (f32, f32),
    pub speed: Speed,
    /// Steady event rate range, Hz (one rate drawn per doodle).
    pub rate: (f64, f64),
    /// Scale of the Gaussian sensor noise and slow wobble, px.
    pub unsteadiness: f32,
    /// Largest italic shear and baseline drift of the whole doodle.
    pub shear: f32,
    pub drift: f32,
    /// The pen's device and tremor; the swing's period is in multiples of
    /// H here (scaled to px per doodle).
    pub quirks: Quirks,
    /// Largest stretch of each gesture, in x and in y (0.1: ±10 %).
    pub stretch: (f32, f32),
    /// Largest distance of a landing off the ground line, in H; each
    /// landing moves from the last by up to 5/6 of it (drifting).
    pub wander: f32,
    /// Largest lean of a gesture (px per px above its baseline).
    pub lean: f32,
    /// Chance that a jump in place is flicked with crossing strokes.
    pub cross_chance: f64,
    /// Largest ratio of a loop's axes, and largest tilt of its axes (rad).
    pub loop_aspect: f32,
    pub loop_tilt: f32,
}

/// The H range every hand but the shaky one draws for.
pub const H_RANGE: (f32, f32) = (100.0, 230.0);

/// One corpus case: hand `style`, seed `seed`, either one gesture of the
/// vocabulary (`single`, cycling through it by seed) or a mixed sequence of
/// 1 to 8 with a pen lift now and then, starting at x = 2000 on a ground
/// line at y = 600.
pub fn case(style: Style, seed: u64, single: bool) -> (DoodleSpec, Doodle) {
    let hp = style.params();
    // The style is mixed into the seed, so two hands never draw the same
    // sequence with the same randomness.
    let mut rng = Rng::new(seed ^ ((style as u64 + 1) << 52));
    let facing = if rng.chance(0.5) {
        Facing::Right
    } else {
        Facing::Left
    };
    let seq = if single {
        let vocab = doodle::vocabulary();
        vec![vocab[(seed % vocab.len() as u64) as usize]]
    } else {
        let n = 1 + rng.below(8);
        sequence(n, &mut rng)
    };
    let variety = Variety {
        h: hp.h,
        speed: match hp.speed {
            Speed::PerH(lo, hi) => (lo, hi),
            Speed::Px(..) => (1.0, 1.0),
        },
        unsteadiness: hp.unsteadiness,
        shear: hp.shear,
        drift: hp.drift,
        lift_chance: if single { 0.0 } else { 0.05 },
    };
    let start = Vec2::new(2000.0, 600.0);
    let mut spec = doodle::spec_for(&seq, facing, start, 1.0, &variety, &mut rng);
    let h = spec.h;
    if let Speed::Px(lo, hi) = hp.speed {
        spec.hand.speed = rng.range(lo, hi);
    }
    spec.hand.rate = hp.rate.0 + (hp.rate.1 - hp.rate.0) * rng.unit();
    let mut off = 0.0f32;
    let mut prev = None;
    for g in &mut spec.gestures {
        style_gesture(g, &hp, h, &mut off, &mut rng);
        // A V after an arc's landing is the arc's stomp unless the pen runs
        // along the ground first (shorter than a shuffle).
        if g.kind == MotionKind::StompInPlace
            && prev.is_some_and(|p| !doodle::may_follow(p, MotionKind::StompInPlace))
        {
            g.lead = h * rng.range(0.15, 0.25);
        }
        prev = Some(g.kind);
    }
    let quirks = Quirks {
        swing_period: (hp.quirks.swing_period.0 * h, hp.quirks.swing_period.1 * h),
        ..hp.quirks
    };
    let drawn = doodle::draw_with(&spec, quirks, &mut rng);
    (spec, drawn)
}

/// A random sequence of `n` gestures of the whole vocabulary in legal
/// directions: as [`doodle::random_sequence`], and a stomp in place may
/// follow anything (led in along the ground where it follows an arc).
pub fn sequence(n: usize, rng: &mut Rng) -> Vec<(MotionKind, Direction)> {
    let vocab = doodle::vocabulary();
    let mut out: Vec<(MotionKind, Direction)> = Vec::with_capacity(n);
    while out.len() < n {
        let next = vocab[rng.below(vocab.len())];
        let ok = out.last().is_none_or(|last| {
            doodle::may_follow(last.0, next.0) || next.0 == MotionKind::StompInPlace
        });
        if ok {
            out.push(next);
        }
    }
    out
}

/// The hand's changes to one gesture: stretch, wander, lean, a crossed
/// spike, a tilted elliptic loop. `off` is the pen's height off the ground
/// line, px, carried from gesture to gesture.
fn style_gesture(g: &mut Gesture, hp: &HandParams, h: f32, off: &mut f32, rng: &mut Rng) {
    use MotionKind::*;
    let sx = 1.0 + rng.range(-hp.stretch.0, hp.stretch.0);
    let sy = 1.0 + rng.range(-hp.stretch.1, hp.stretch.1);
    g.length *= sx;
    g.height *= sy;
    g.dip *= sy;
    g.radius *= sy.sqrt() * sx.sqrt();
    keep_in_class(g, h);
    if hp.wander > 0.0 && g.kind != Pause {
        let max = hp.wander * h;
        let next = (*off + rng.range(-max, max) * 5.0 / 6.0).clamp(-max, max);
        g.rise = next - *off;
        *off = next;
    }
    if hp.lean > 0.0 {
        g.lean = rng.range(-hp.lean, hp.lean);
    }
    if g.kind == JumpInPlace && rng.chance(hp.cross_chance) {
        g.cross = h * rng.range(0.02, 0.07);
        g.length = h * rng.range(0.02, 0.08);
    }
    if matches!(g.kind, FrontFlip | BackFlip) && hp.loop_aspect > 1.0 {
        let a = rng.range(1.0, hp.loop_aspect);
        g.loop_aspect = if rng.chance(0.5) { a } else { 1.0 / a };
        g.loop_tilt = rng.range(-hp.loop_tilt, hp.loop_tilt);
    }
}

/// Holds a stretched gesture well inside its class of `gestures.md`, with
/// the margins [`Gesture::random`] keeps: a stretch changes how a gesture
/// looks, not what was meant.
pub fn keep_in_class(g: &mut Gesture, h: f32) {
    use MotionKind::*;
    let clamp_l = |g: &mut Gesture, lo: f32, hi: f32| g.length = g.length.clamp(lo * h, hi * h);
    match g.kind {
        Walk | Stomp => clamp_l(g, 0.3, 1.0),
        Tiptoe => clamp_l(g, 0.25, 0.62),
        Hop => clamp_l(g, 0.25, 0.53),
        Jump => clamp_l(g, 0.7, 1.5),
        Leap => clamp_l(g, 1.35, 2.4),
        _ => {}
    }
    match g.kind {
        // Low arcs stay under h = 0.45 L and over 0.1 H.
        Walk | Tiptoe | Stomp | Leap => {
            g.height = g.height.min(0.45 * g.length).max(0.11 * h);
        }
        Hop | Jump => g.height = g.height.max(0.72 * g.length),
        JumpInPlace => g.height = g.height.max(0.42 * h),
        _ => {}
    }
    if matches!(g.kind, Stomp | StompInPlace) {
        g.dip = g.dip.max(0.12 * h);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_hand_draws_the_same_case_from_the_same_seed() {
        for style in Style::ALL {
            let a = case(style, 7, false);
            let b = case(style, 7, false);
            assert_eq!(a.1, b.1, "{}", style.name());
        }
    }

    #[test]
    fn the_mouse_reports_whole_pixels_at_uneven_rates() {
        let (_, d) = case(Style::Mouse, 3, false);
        let pts = &d.strokes[0].points;
        assert!(pts.iter().all(|s| s.x.fract() == 0.0 && s.y.fract() == 0.0));
        let gaps: Vec<f64> = pts.windows(2).map(|w| w[1].t - w[0].t).collect();
        let (lo, hi) = gaps.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &g| {
            (lo.min(g), hi.max(g))
        });
        assert!(lo < 1.0 / 100.0 && hi > 1.0 / 70.0, "{lo} {hi}");
    }

    #[test]
    fn the_shaky_hand_draws_small_and_slow() {
        for seed in 0..16 {
            let (spec, d) = case(Style::Shaky, seed, false);
            assert!((80.0..=160.0).contains(&spec.h), "{}", spec.h);
            let pts = &d.strokes[0].points;
            let (a, b) = (pts[0], pts[pts.len() - 1]);
            let pace = (b.x - a.x).abs() as f64 / (b.t - a.t).max(1e-9) / spec.h as f64;
            assert!(pace < 2.0, "{pace} H/s");
        }
    }

    #[test]
    fn a_hasty_pause_trembles_by_pixels() {
        let seed = (0..64)
            .find(|&s| {
                let (spec, _) = case(Style::Hasty, s, true);
                spec.gestures[0].kind == MotionKind::Pause
            })
            .unwrap();
        let (_, d) = case(Style::Hasty, seed, true);
        let pts = &d.strokes[0].points;
        let (lo, hi) = pts.iter().fold((f32::INFINITY, f32::NEG_INFINITY), |b, s| {
            (b.0.min(s.y), b.1.max(s.y))
        });
        assert!(hi - lo > 3.0, "{}", hi - lo);
    }
}
