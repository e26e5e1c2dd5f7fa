//! Shape measures of a stretch of the resampled curve: height over a
//! baseline, turning, loops, and how pointed an apex is.

use super::prep::Point;
use glam::Vec2;

/// Height of `p` above the line through `a` and `b` (canvas y grows down,
/// so "above" is smaller y). A vertical or degenerate baseline falls back
/// to the mean height of its ends.
pub fn above(a: Vec2, b: Vec2, p: Vec2) -> f32 {
    let dx = b.x - a.x;
    let base_y = if dx.abs() < 1e-3 {
        0.5 * (a.y + b.y)
    } else {
        a.y + (b.y - a.y) * ((p.x - a.x) / dx).clamp(-1.0, 2.0)
    };
    base_y - p.y
}

/// The highest point of pts[a..=b] above the baseline through its ends:
/// (height, index).
pub fn apex(pts: &[Point], a: usize, b: usize) -> (f32, usize) {
    let (pa, pb) = (pts[a].pos, pts[b].pos);
    (a..=b)
        .map(|i| (above(pa, pb, pts[i].pos), i))
        .fold((0.0, a), |best, x| if x.0 > best.0 { x } else { best })
}

/// The deepest point of pts[a..=b] below the baseline through its ends:
/// (depth ≥ 0, index).
pub fn deepest(pts: &[Point], a: usize, b: usize) -> (f32, usize) {
    let (pa, pb) = (pts[a].pos, pts[b].pos);
    (a..=b)
        .map(|i| (-above(pa, pb, pts[i].pos), i))
        .fold((0.0, a), |best, x| if x.0 > best.0 { x } else { best })
}

/// Cumulative signed turning along pts[a..=b], one value per point:
/// positive is clockwise on screen (canvas y down), as `gestures.md`
/// defines a loop's sense by the cross products x₁y₂ − x₂y₁ of successive
/// directions.
pub fn turning(pts: &[Point], a: usize, b: usize) -> Vec<f32> {
    let mut out = Vec::with_capacity(b + 1 - a);
    out.push(0.0);
    let mut total = 0.0;
    let mut prev: Option<Vec2> = None;
    for i in a..b {
        let d = pts[i + 1].pos - pts[i].pos;
        if let Some(p) = prev
            && d.length_squared() > 1e-8
        {
            total += p.perp_dot(d).atan2(p.dot(d));
        }
        if d.length_squared() > 1e-8 {
            prev = Some(d);
        }
        out.push(total);
    }
    out
}

/// Loops in a stretch: a loop is where the direction turns a full turn more
/// than the arc around it. Measured as the largest change of the cumulative
/// turning over any window: a plain arc changes direction by at most about
/// half a turn, a spike by half a turn at its tip, a loop adds a whole turn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Loops {
    pub count: u32,
    pub clockwise: bool,
    /// The shortest window that turns one full turn: the first loop, as
    /// indices into the stretch's turning (add the stretch start).
    pub window: (usize, usize),
}

pub fn loops(turn: &[f32]) -> Option<Loops> {
    // Largest rise and largest fall of the cumulative turning.
    let (mut lo, mut hi) = (f32::INFINITY, f32::NEG_INFINITY);
    let (mut rise, mut fall) = (0.0f32, 0.0f32);
    for &t in turn {
        lo = lo.min(t);
        hi = hi.max(t);
        rise = rise.max(t - lo);
        fall = fall.max(hi - t);
    }
    let (span, clockwise) = if rise >= fall {
        (rise, true)
    } else {
        (fall, false)
    };
    let turns = span / std::f32::consts::TAU;
    // A loop drawn a little short of a full turn still counts: the arc
    // around it adds its own turning to the window.
    let count = (turns + 0.15).floor() as u32;
    if count == 0 {
        return None;
    }
    Some(Loops {
        count,
        clockwise,
        window: shortest_turn(turn, clockwise, std::f32::consts::TAU * 0.92),
    })
}

/// The shortest window (i, j) over which the turning changes by at least
/// `amount` in the given sense. Quadratic, but only run on a gesture that
/// has a loop (a few hundred points).
fn shortest_turn(turn: &[f32], clockwise: bool, amount: f32) -> (usize, usize) {
    let sign = if clockwise { 1.0 } else { -1.0 };
    let mut best = (0, turn.len().saturating_sub(1));
    for i in 0..turn.len() {
        for j in i + 1..turn.len() {
            if j - i >= best.1 - best.0 {
                break;
            }
            if sign * (turn[j] - turn[i]) >= amount {
                best = (i, j);
                break;
            }
        }
    }
    best
}

/// How much of a stretch's turning happens near its apex: about 1 for a
/// pointed arc (two straight strokes meeting at a corner, a tiptoe), well
/// under 1/2 for a rounded one.
pub fn pointedness(pts: &[Point], a: usize, b: usize, apex: usize) -> f32 {
    let turn = turning(pts, a, b);
    let total = turn.last().copied().unwrap_or(0.0).abs();
    if total < 1e-3 || b <= a {
        return 0.0;
    }
    let reach = 0.12 * (pts[b].s - pts[a].s);
    let s_apex = pts[apex].s;
    let lo = (a..=apex)
        .find(|&i| pts[i].s >= s_apex - reach)
        .unwrap_or(a);
    let hi = (apex..=b)
        .rev()
        .find(|&i| pts[i].s <= s_apex + reach)
        .unwrap_or(b);
    ((turn[hi - a] - turn[lo - a]).abs() / total).min(1.0)
}

/// The mean position of pts[a..=b].
pub fn centroid(pts: &[Point], a: usize, b: usize) -> Vec2 {
    let sum: Vec2 = pts[a..=b].iter().map(|p| p.pos).sum();
    sum / (b + 1 - a) as f32
}

/// How far the two halves of pts[a..=b], split at `apex`, bow from their
/// chords, relative to the chords' lengths (the larger of the two): about 0
/// for a pointed arc drawn as two strokes, about 0.05 to 0.1 for a rounded
/// one.
pub fn half_bow(pts: &[Point], a: usize, b: usize, apex: usize) -> f32 {
    let bow = |i: usize, j: usize| {
        let (p, q) = (pts[i].pos, pts[j].pos);
        let chord = p.distance(q);
        if chord < 1e-3 {
            return 0.0;
        }
        let n = (q - p).perp() / chord;
        let far = (i..=j)
            .map(|k| (pts[k].pos - p).dot(n).abs())
            .fold(0.0, f32::max);
        far / chord
    };
    bow(a, apex).max(bow(apex, b))
}
