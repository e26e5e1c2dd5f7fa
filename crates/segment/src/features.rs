//! Shape measures of a stretch of the resampled curve: height over a
//! baseline, turning, loops, and the area a loop encloses.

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
/// directions. Directions are taken between points at least `scale` px
/// apart: a tremor's curls smaller than that (where the pen slows, at a
/// spike's tip) add no turning, a drawn loop keeps all of its.
pub fn turning(pts: &[Point], a: usize, b: usize, scale: f32) -> Vec<f32> {
    let mut out = Vec::with_capacity(b + 1 - a);
    out.push(0.0);
    let mut total = 0.0;
    let mut prev: Option<Vec2> = None;
    let mut anchor = pts[a].pos;
    let reach = scale.max(1e-4);
    for p in &pts[a + 1..=b] {
        let d = p.pos - anchor;
        if d.length() >= reach {
            if let Some(q) = prev {
                total += q.perp_dot(d).atan2(q.dot(d));
            }
            prev = Some(d);
            anchor = p.pos;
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
    /// The shortest window that turns one full turn, as indices into the
    /// stretch's turning (add the stretch start); the parse replaces it by
    /// the roundest such window (`loop_window`).
    pub window: (usize, usize),
}

/// How far short of a full turn a drawn loop may fall and still count.
pub const SHORT_OF_A_TURN: f32 = 0.15;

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
    let count = (turns + SHORT_OF_A_TURN).floor() as u32;
    if count == 0 {
        return None;
    }
    Some(Loops {
        count,
        clockwise,
        // The window that turns as much as a counted loop must: it always
        // exists, so the loop's evidence is measured on the loop itself.
        window: shortest_turn(
            turn,
            clockwise,
            std::f32::consts::TAU * (1.0 - SHORT_OF_A_TURN),
        ),
    })
}

/// The shortest window (i, j) over which the turning changes by at least
/// `amount` in the given sense (the whole stretch if none does). For each
/// j, the latest i with a low enough value is found by binary search among
/// the indices whose values rise (a later, lower value makes an earlier one
/// useless): O(n log n).
fn shortest_turn(turn: &[f32], clockwise: bool, amount: f32) -> (usize, usize) {
    let sign = if clockwise { 1.0 } else { -1.0 };
    let v = |k: usize| sign * turn[k];
    let mut best = (0, turn.len().saturating_sub(1));
    let mut rising: Vec<usize> = Vec::with_capacity(turn.len());
    for j in 0..turn.len() {
        let target = v(j) - amount;
        let n = rising.partition_point(|&i| v(i) <= target);
        if n > 0 {
            let i = rising[n - 1];
            if j - i < best.1 - best.0 {
                best = (i, j);
            }
        }
        while rising.last().is_some_and(|&i| v(i) >= v(j)) {
            rising.pop();
        }
        rising.push(j);
    }
    best
}

/// The window of the largest change of the cumulative turning, either
/// way: its size (rad), its sense (clockwise: rising) and (i, j).
pub fn widest_turn(turn: &[f32]) -> (f32, bool, (usize, usize)) {
    let (mut lo, mut hi) = (0, 0);
    let mut best = (0.0f32, true, (0, 0));
    for (j, &t) in turn.iter().enumerate() {
        if t < turn[lo] {
            lo = j;
        }
        if t > turn[hi] {
            hi = j;
        }
        if t - turn[lo] > best.0 {
            best = (t - turn[lo], true, (lo, j));
        }
        if turn[hi] - t > best.0 {
            best = (turn[hi] - t, false, (hi, j));
        }
    }
    best
}

/// The cumulative winding of pts[a..=b] about `centre`, one value per
/// point, signed as [`turning`]: the angle the pen sweeps as seen from the
/// centre. A loop around the centre sweeps a full turn, the strokes into
/// and out of it next to none, and a tremor's curls away from the centre
/// none at all.
pub fn winding(pts: &[Point], a: usize, b: usize, centre: Vec2) -> Vec<f32> {
    let mut out = Vec::with_capacity(b + 1 - a);
    let mut total = 0.0;
    out.push(total);
    for w in pts[a..=b].windows(2) {
        let (q, d) = (w[0].pos - centre, w[1].pos - centre);
        total += q.perp_dot(d).atan2(q.dot(d));
        out.push(total);
    }
    out
}

/// The mean position of pts[a..=b].
pub fn centroid(pts: &[Point], a: usize, b: usize) -> Vec2 {
    let sum: Vec2 = pts[a..=b].iter().map(|p| p.pos).sum();
    sum / (b + 1 - a) as f32
}

/// The area pts[a..=b] encloses, closed by its chord (the shoelace
/// formula, px², unsigned), and how round that is: the isoperimetric
/// quotient 4πA / P², 1 for a circle, about 0.8 for an ellipse twice as
/// long as wide, near 0 for a spike whose strokes run back along each other
/// (or cross, their lobes cancelling). The direct measure, against which
/// `loop_window`'s prefix sums, which give it for every window at once,
/// are checked.
#[cfg(test)]
pub fn enclosed(pts: &[Point], a: usize, b: usize) -> (f32, f32) {
    if b <= a + 1 {
        return (0.0, 0.0);
    }
    let o = pts[a].pos;
    let mut twice = 0.0f32;
    let mut perimeter = pts[b].pos.distance(o);
    for w in pts[a..=b].windows(2) {
        let (p, q) = (w[0].pos - o, w[1].pos - o);
        twice += p.perp_dot(q);
        perimeter += (q - p).length();
    }
    let area = 0.5 * twice.abs();
    let round = if perimeter > 1e-3 {
        4.0 * std::f32::consts::PI * area / (perimeter * perimeter)
    } else {
        0.0
    };
    (area, round)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn pts(f: impl Fn(f32) -> Vec2, n: usize) -> Vec<Point> {
        (0..=n)
            .map(|i| Point {
                pos: f(i as f32 / n as f32),
                t: i as f64,
                s: i as f32,
            })
            .collect()
    }

    /// The quadratic search the fast one replaces.
    fn shortest_by_brute_force(turn: &[f32], cw: bool, amount: f32) -> (usize, usize) {
        let sign = if cw { 1.0 } else { -1.0 };
        let mut best = (0, turn.len().saturating_sub(1));
        for i in 0..turn.len() {
            for j in i + 1..turn.len() {
                if sign * (turn[j] - turn[i]) >= amount && j - i < best.1 - best.0 {
                    best = (i, j);
                }
            }
        }
        best
    }

    /// A circle winds a full turn about its centre, clockwise on screen
    /// as drawn here, and none about a point outside it; a spike winds
    /// nearly a full turn about a point between its strokes (why a loop
    /// found by winding must enclose area roundly), next to none about a
    /// point above its tip.
    #[test]
    fn winding_counts_turns_about_a_centre() {
        let c = Vec2::new(50.0, 80.0);
        let circle = pts(
            |u| c + 30.0 * Vec2::from_angle(std::f32::consts::TAU * u),
            100,
        );
        let about = |p: &[Point], q: Vec2| *winding(p, 0, p.len() - 1, q).last().unwrap();
        assert!((about(&circle, c) - std::f32::consts::TAU).abs() < 1e-3);
        assert!(about(&circle, c + Vec2::new(100.0, 0.0)).abs() < 1e-3);
        let spike = pts(
            |u| Vec2::new(10.0 * u, -100.0 * (1.0 - (2.0 * u - 1.0).abs())),
            100,
        );
        let between = about(&spike, Vec2::new(5.0, -50.0)).abs() / std::f32::consts::TAU;
        assert!(between > 0.9, "{between}");
        let above = about(&spike, Vec2::new(5.0, -150.0)).abs() / std::f32::consts::TAU;
        assert!(above < 0.1, "{above}");
    }

    proptest! {
        /// The shortest window turning far enough is as short as the brute
        /// force finds.
        #[test]
        fn shortest_turn_is_shortest(
            steps in prop::collection::vec(-0.5f32..0.6, 2..120), cw: bool,
        ) {
            let turn: Vec<f32> = steps.iter().scan(0.0, |t, d| { *t += d; Some(*t) }).collect();
            let (i, j) = shortest_turn(&turn, cw, 2.0);
            let (bi, bj) = shortest_by_brute_force(&turn, cw, 2.0);
            prop_assert_eq!(j - i, bj - bi);
        }

        /// A circle of any size, anywhere, encloses πr² and is round; a
        /// spike up and back down the same way encloses almost nothing.
        #[test]
        fn circles_are_round_and_spikes_are_not(
            r in 5.0f32..200.0, cx in -500.0f32..500.0, cy in -500.0f32..500.0,
            w in 0.5f32..2.0,
        ) {
            let c = Vec2::new(cx, cy);
            let circle = pts(|u| c + r * Vec2::from_angle(std::f32::consts::TAU * u), 200);
            let (area, round) = enclosed(&circle, 0, 200);
            prop_assert!((area / (std::f32::consts::PI * r * r) - 1.0).abs() < 0.01);
            prop_assert!(round > 0.98);
            let spike = pts(|u| c + Vec2::new(w * u, -10.0 * r * (1.0 - (2.0 * u - 1.0).abs())), 200);
            let (_, round) = enclosed(&spike, 0, 200);
            prop_assert!(round < 0.1, "{round}");
        }
    }
}
