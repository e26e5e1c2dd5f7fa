//! Where a loop is: of the stretches that turn a full turn, the one that
//! encloses area most roundly.
//!
//! The shortest stretch that turns a full turn is where a tremor curls
//! most tightly, more often than not, on a hasty hand: a curl of a few px
//! at a spike's tip turns as much as the loop beside it and encloses next
//! to nothing, and a loop it is then rejected for. So every stretch that
//! turns far enough, ending at each point and starting as late as it may,
//! is weighed by the area it encloses and its roundness (both in O(1) from
//! prefix sums), and the best one that passes both bars is the loop.

use super::prep::Point;

/// The window (i, j), as indices into `turn` (pts from `a` on), that
/// turns at least `amount` in the given sense, encloses at least
/// `min_area` px² and is at least `min_round` round, with the largest area
/// × roundness; None if no window passes.
pub fn roundest(
    pts: &[Point],
    a: usize,
    turn: &[f32],
    clockwise: bool,
    amount: f32,
    (min_area, min_round): (f32, f32),
) -> Option<(usize, usize)> {
    let n = turn.len();
    if n < 3 {
        return None;
    }
    let o = pts[a].pos;
    let at = |k: usize| pts[a + k].pos - o;
    // Prefix sums of the shoelace's cross products and of the path length.
    let mut cross = Vec::with_capacity(n);
    let mut path = Vec::with_capacity(n);
    let (mut c, mut l) = (0.0f32, 0.0f32);
    for k in 0..n {
        if k > 0 {
            c += at(k - 1).perp_dot(at(k));
            l += (at(k) - at(k - 1)).length();
        }
        cross.push(c);
        path.push(l);
    }
    let sign = if clockwise { 1.0 } else { -1.0 };
    let v = |k: usize| sign * turn[k];
    let mut best: Option<((usize, usize), f32)> = None;
    // Indices whose values rise, as in `features::shortest_turn`: for each
    // j, the latest i low enough by binary search.
    let mut rising: Vec<usize> = Vec::with_capacity(n);
    for j in 0..n {
        let target = v(j) - amount;
        let m = rising.partition_point(|&i| v(i) <= target);
        if m > 0 {
            let i = rising[m - 1];
            let twice = cross[j] - cross[i] + at(j).perp_dot(at(i));
            let area = 0.5 * twice.abs();
            let perimeter = path[j] - path[i] + (at(j) - at(i)).length();
            let round = if perimeter > 1e-3 {
                4.0 * std::f32::consts::PI * area / (perimeter * perimeter)
            } else {
                0.0
            };
            let score = area * round;
            if area >= min_area && round >= min_round && best.is_none_or(|b| score > b.1) {
                best = Some(((i, j), score));
            }
        }
        while rising.last().is_some_and(|&i| v(i) >= v(j)) {
            rising.pop();
        }
        rising.push(j);
    }
    best.map(|b| b.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::features::{enclosed, turning};
    use glam::Vec2;

    /// A spike whose tip curls tightly, then a loop: the loop is found, not
    /// the curl, and its window's area is what `enclosed` measures.
    #[test]
    fn the_loop_not_the_curl() {
        let mut pos = Vec::new();
        // Up a spike to (0, -100), a curl of radius 3 there, down again.
        for k in 0..50 {
            pos.push(Vec2::new(0.0, -2.0 * k as f32));
        }
        for k in 0..40 {
            let phi = std::f32::consts::TAU * k as f32 / 40.0;
            pos.push(Vec2::new(3.0 * phi.sin(), -100.0 - 3.0 + 3.0 * phi.cos()));
        }
        for k in 0..30 {
            pos.push(Vec2::new(2.0 * k as f32, -100.0 + 2.0 * k as f32));
        }
        // A loop of radius 30 on the way down, turning the same way.
        let c = Vec2::new(60.0, -70.0 + 30.0);
        for k in 0..120 {
            let phi = std::f32::consts::TAU * k as f32 / 120.0;
            pos.push(c + 30.0 * Vec2::new(phi.sin(), -phi.cos()));
        }
        let pts: Vec<Point> = pos
            .iter()
            .enumerate()
            .map(|(k, &p)| Point {
                pos: p,
                t: k as f64,
                s: k as f32,
            })
            .collect();
        let b = pts.len() - 1;
        let turn = turning(&pts, 0, b, 1.0);
        let cw = turn[b] > 0.0;
        let amount = 0.85 * std::f32::consts::TAU;
        let (i, j) = roundest(&pts, 0, &turn, cw, amount, (500.0, 0.3)).unwrap();
        let (area, round) = enclosed(&pts, i, j);
        assert!(i >= 119, "{i} {j}");
        assert!(area > 2000.0 && round > 0.8, "{area} {round}");
    }
}
