//! Pointed or rounded: an arc's points against two models, by least
//! squares, so that the decision rests on the whole arc rather than on the
//! curvature at its apex (which a tremor of a few pixels swamps).
//!
//! In the arc's own frame (u from 0 at take-off to 1 at landing along the
//! chord, v the height above it), with the apex at u = c:
//!
//! ```text
//! pointed  v = h · u / c,            u ≤ c;   h · (1 − u) / (1 − c), u ≥ c
//! rounded  v = h · sin(π/2 · u / c), u ≤ c;   h · sin(π/2 · (1 − u) / (1 − c))
//! ```
//!
//! Each model takes its best h (closed form) and its best c (over a grid);
//! the costs are the sums of squared residuals. A tremor adds the same
//! noise to both sums, the shapes' difference stays. A leaning arc moves c;
//! both models follow it.

use super::prep::Point;
use glam::Vec2;
use std::f32::consts::FRAC_PI_2;

/// Bins along the chord.
const BINS: usize = 16;

/// The apex positions tried, as fractions of the chord.
const APEX_GRID: [f32; 11] = [
    0.2, 0.26, 0.32, 0.38, 0.44, 0.5, 0.56, 0.62, 0.68, 0.74, 0.8,
];

/// Sums of squared residuals of the pointed and the rounded model, px²,
/// over the binned pts[a..=b] (None for a degenerate chord).
pub fn costs(pts: &[Point], a: usize, b: usize) -> Option<(f32, f32)> {
    let (pa, pb) = (pts[a].pos, pts[b].pos);
    let chord = pb - pa;
    let len = chord.length();
    if len < 1e-3 || b <= a + 2 {
        return None;
    }
    let along = chord / len;
    // The normal pointing up the screen (canvas y grows down).
    let mut up = along.perp();
    if up.y > 0.0 {
        up = -up;
    }
    // The points binned along the chord, each bin its mean: every part of
    // the arc weighs the same, however much path a tremor drew there (it
    // curls where the pen slows, at the apex above all).
    let mut bins = [(0.0f32, 0.0f32, 0u32); BINS];
    for p in &pts[a..=b] {
        let d = p.pos - pa;
        let (u, v) = (d.dot(along) / len, d.dot(up));
        let k = ((u.clamp(0.0, 1.0) * BINS as f32) as usize).min(BINS - 1);
        bins[k] = (bins[k].0 + u, bins[k].1 + v, bins[k].2 + 1);
    }
    let uv: Vec<Vec2> = bins
        .iter()
        .filter(|b| b.2 > 0)
        .map(|&(u, v, n)| Vec2::new(u, v) / n as f32)
        .collect();
    let best = |shape: fn(f32) -> f32| {
        APEX_GRID
            .iter()
            .map(|&c| fit(&uv, c, shape))
            .fold(f32::INFINITY, f32::min)
    };
    Some((best(|w| w), best(|w| (FRAC_PI_2 * w).sin())))
}

/// The least-squares cost of v = h · shape(w), w the distance to the ends
/// in units of the apex's (0 at the ends, 1 at the apex), h at its best.
fn fit(uv: &[Vec2], c: f32, shape: fn(f32) -> f32) -> f32 {
    let w = |u: f32| {
        let u = u.clamp(0.0, 1.0);
        if u <= c { u / c } else { (1.0 - u) / (1.0 - c) }
    };
    let (mut fv, mut ff, mut vv) = (0.0f32, 0.0f32, 0.0f32);
    for p in uv {
        let f = shape(w(p.x));
        fv += f * p.y;
        ff += f * f;
        vv += p.y * p.y;
    }
    if ff < 1e-9 {
        return vv;
    }
    // Σ(v − h f)² at h = Σfv / Σff.
    (vv - fv * fv / ff).max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn arc(f: impl Fn(f32) -> f32, l: f32, h: f32, lean: f32, noise: &[f32]) -> Vec<Point> {
        let n = noise.len().max(2) - 1;
        (0..=n)
            .map(|i| {
                let s = i as f32 / n as f32;
                let v = h * f(s) + noise.get(i).copied().unwrap_or(0.0);
                Point {
                    pos: Vec2::new(100.0 + l * s + lean * v, 500.0 - v),
                    t: i as f64,
                    s: i as f32,
                }
            })
            .collect()
    }

    proptest! {
        /// A tent reads pointed and a half sine rounded, at any size and
        /// lean, under noise of a twentieth of the height.
        #[test]
        fn tents_are_pointed_and_sines_rounded(
            l in 30.0f32..200.0, ratio in 0.15f32..0.5, lean in -0.3f32..0.3,
            noise in prop::collection::vec(-1.0f32..1.0, 40..80),
        ) {
            let h = ratio * l;
            let noise: Vec<f32> = noise.iter().map(|e| e * 0.05 * h).collect();
            let tent = arc(|s| 1.0 - (2.0 * s - 1.0).abs(), l, h, lean, &noise);
            let (p, r) = costs(&tent, 0, tent.len() - 1).unwrap();
            prop_assert!(p < r, "tent {p} {r}");
            let sine = arc(|s| (std::f32::consts::PI * s).sin(), l, h, lean, &noise);
            let (p, r) = costs(&sine, 0, sine.len() - 1).unwrap();
            prop_assert!(r < p, "sine {p} {r}");
        }
    }
}
