//! The ground line the parse measures heights from, followed point by
//! point, and the touch-downs that land off it.
//!
//! The line moves with the pen where it runs along the ground, slowly, so
//! a take-off never drags it up. A hasty hand lands a little above the line
//! now and then (its landings wander by up to ±6 % H, a tremor adds 3 px):
//! the pen comes down to a valley that stays "in the air" by the line's
//! measure, and every gesture after it would run into the one before. So a
//! valley close above the line, after a descent as tall as an arc, is a
//! touch-down once the pen has risen out of it again or run along from it:
//! the line is moved to it there, and the heights after it are measured
//! again.

use super::Params;
use super::prep::Point;

/// Where a point is against the ground line: on it, above it (an arc's
/// region) or below it (a V's).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Label {
    Ground,
    Up,
    Down,
}

/// The pen runs along the ground where it climbs less than this many px
/// per px of travel (17°): a take-off climbs steeper, a drift far less.
const ALONG_SLOPE: f32 = 0.3;

/// Where the pen runs along the ground, the line moves this fraction of
/// the way to each point: over the few points of 0.1 H a tremor's 3 px
/// averages out, and a baseline drifting 0.02 H is followed.
const FOLLOW_RATE: f32 = 0.2;

/// Below the line, the pen is down at this fraction of `air`: a stomp's V
/// (0.08 H) is shallower than the lowest arc is high.
const DOWN_OF_AIR: f32 = 2.0 / 3.0;

/// What the ground line makes of the next point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Seen {
    /// The point's height over the line, and its label.
    At(f32, Label),
    /// The pen touched down at an earlier point k, off the line: the line
    /// has moved there, and the points from k on are to be labelled again.
    LandedAt(usize),
}

/// The running ground line and what the pen did since it last touched it.
#[derive(Clone, Copy, Debug)]
pub(crate) struct GroundLine {
    /// The ground line's y.
    pub base: f32,
    /// The highest height since the pen was last on the ground (or last
    /// touched down off it).
    peak: f32,
    /// The lowest point since that peak: (height, index).
    valley: Option<(f32, usize)>,
    /// Below the line, the highest point since the valley (height, index).
    crest: Option<(f32, usize)>,
    /// The run of points within the touch band of each other that the pen
    /// is on: (first index, lowest and highest height).
    run: Option<(usize, f32, f32)>,
}

impl GroundLine {
    pub fn new(base: f32) -> Self {
        GroundLine {
            base,
            peak: 0.0,
            valley: None,
            crest: None,
            run: None,
        }
    }

    /// Point i seen from the line, which moves with it.
    pub fn step(&mut self, pts: &[Point], i: usize, h: f32, p: &Params) -> Seen {
        let pt = pts[i];
        let height = self.base - pt.pos.y;
        // Along the ground, measured over `along` H of path back: a
        // tremor's wiggle from one point to the next is no take-off.
        let back = (p.along / p.step).round().max(1.0) as usize;
        let along = i > 0 && {
            let d = pt.pos - pts[i.saturating_sub(back)].pos;
            d.y.abs() < ALONG_SLOPE * d.x.abs()
        };
        if height.abs() < p.follow * h && along {
            self.base += FOLLOW_RATE * (pt.pos.y - self.base);
        }
        let label = if height >= p.air * h {
            Label::Up
        } else if height <= -p.air * h * DOWN_OF_AIR {
            Label::Down
        } else {
            Label::Ground
        };
        if label == Label::Ground {
            *self = GroundLine {
                peak: height.max(0.0),
                ..GroundLine::new(self.base)
            };
            return Seen::At(height, label);
        }
        if label == Label::Up && height > self.peak {
            *self = GroundLine {
                peak: height,
                ..GroundLine::new(self.base)
            };
            return Seen::At(height, label);
        }
        // The lowest point since the peak (below the line: since the pen
        // went below it), the highest since that, and the flat run the pen
        // is on.
        if self.valley.is_none_or(|(low, _)| height < low) {
            self.valley = Some((height, i));
            self.crest = None;
        } else if self.crest.is_none_or(|(high, _)| height > high) {
            self.crest = Some((height, i));
        }
        self.run = match self.run {
            Some((k, lo, hi)) if hi.max(height) - lo.min(height) < p.touch * h => {
                Some((k, lo.min(height), hi.max(height)))
            }
            _ => Some((i, height, height)),
        };
        let (low, k) = self.valley.unwrap_or((height, i));
        let run = self.run.map_or(i, |r| r.0);
        let at = if label == Label::Up {
            // Above the line, a valley the pen rises out of again. (A run
            // along a valley is no evidence: a tremor slows a descent to
            // as flat a stretch.)
            let risen = height - low >= p.reland_rise * h;
            let came_down = low <= p.reland * h && self.peak - low >= p.min_arc * h;
            (risen && came_down).then_some(k)
        } else {
            // Below the line, only a run along the ground tells a landing
            // from a stomp's V, which goes down and back up. The run is
            // measured along x: a pen trembling at the V's bottom draws
            // path there, but goes nowhere.
            let ran = (pt.pos.x - pts[run].pos.x).abs() >= p.final_after * h;
            // Or, as above the line, a crest the pen comes up to out of a
            // V and goes down from again into the next: a hasty hand's V
            // lands up to 0.06 H below the line, and two Vs would run into
            // one. The crest is near the line (within `reland`), the V
            // under it as deep as a V, the pen down from it by
            // `reland_rise`.
            let relanded = self.crest.and_then(|(high, c)| {
                let fell = high - height >= p.reland_rise * h;
                let came_up = high >= -p.reland * h && high - low >= p.dip * h;
                (fell && came_up).then_some(c)
            });
            if ran { Some(run) } else { relanded }
        };
        if let Some(k) = at {
            *self = GroundLine::new(pts[k].pos.y);
            return Seen::LandedAt(k);
        }
        Seen::At(height, label)
    }
}
