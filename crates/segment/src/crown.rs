//! Pointed or rounded, judged on an arc's crown alone: its points above
//! `frac` of its height, against a wedge (two straight flanks meeting at
//! the apex) and a cap (two parabolic flanks), each with its own apex
//! position, height and flank steepness, by least squares.
//!
//! The whole-arc fit of [`shape`](super::shape) pins both models to the
//! take-off and the landing; where either is found a little off (a landing
//! that wanders, a take-off that turns back along the ground), the pinned
//! models misfit the arc's feet and the feet decide. The crown's fit does
//! not look at the feet at all: the two fits together judge the arc on its
//! whole shape and on its top.

use super::prep::Point;
use super::shape::{TREMOR_HZ, waves_at};
use glam::Vec2;

/// Bins across the crown, as the whole-arc fit bins its points: every part
/// of the crown weighs the same, however much a tremor curled there.
const BINS: usize = 14;

/// The fewest filled bins the crown is fitted on: the models' three
/// parameters and two to spare.
const MIN_BINS: usize = 5;

/// Sums of squared residuals of the wedge and the cap over the crown of
/// pts[a..=b] (None when the crown is too small to fit); with `tremor`,
/// each model fits the pen's tremor too (a sine and a cosine in time, the
/// best of `shape::TREMOR_HZ`), as the whole arc's fit does.
pub fn costs(pts: &[Point], a: usize, b: usize, frac: f32, tremor: bool) -> Option<(f32, f32)> {
    let (pa, pb) = (pts[a].pos, pts[b].pos);
    let chord = pb - pa;
    let len = chord.length();
    if len < 1e-3 {
        return None;
    }
    let along = chord / len;
    // The normal pointing up the screen (canvas y grows down).
    let mut up = along.perp();
    if up.y > 0.0 {
        up = -up;
    }
    let uv = |p: &Point| {
        let d = p.pos - pa;
        Vec2::new(d.dot(along) / len, d.dot(up))
    };
    let top = pts[a..=b].iter().map(|p| uv(p).y).fold(0.0f32, f32::max);
    let crown = || {
        pts[a..=b]
            .iter()
            .map(move |p| (uv(p), (p.t - pts[a].t) as f32))
            .filter(|(q, _)| q.y >= frac * top)
    };
    let (lo, hi) = crown().fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), (q, _)| {
        (lo.min(q.x), hi.max(q.x))
    });
    let span = hi - lo;
    // No crown, or a crown of no width (an empty crown spans −∞).
    if span.is_nan() || span <= 1e-4 {
        return None;
    }
    let waves = if tremor { TREMOR_HZ.len() } else { 0 };
    let mut bins = [(Vec2::ZERO, [(0.0f32, 0.0f32); TREMOR_HZ.len()], 0u32); BINS];
    for (q, t) in crown() {
        let k = (((q.x - lo) / span * BINS as f32) as usize).min(BINS - 1);
        let bin = &mut bins[k];
        bin.0 += q;
        if tremor {
            for (w, (sin, cos)) in bin.1.iter_mut().zip(waves_at(t)) {
                *w = (w.0 + sin, w.1 + cos);
            }
        }
        bin.2 += 1;
    }
    let bins: Vec<(Vec2, [(f32, f32); TREMOR_HZ.len()])> = bins
        .iter()
        .filter(|b| b.2 > 0)
        .map(|&(q, w, n)| (q / n as f32, w.map(|(s, c)| (s / n as f32, c / n as f32))))
        .collect();
    if bins.len() < MIN_BINS {
        return None;
    }
    // The apex anywhere across the crown but its two outer bins each side
    // (a flank needs points).
    let (mut wedge, mut cap) = (f32::INFINITY, f32::INFINITY);
    for i in 2..=BINS - 2 {
        let c = lo + span * i as f32 / BINS as f32;
        if waves == 0 {
            wedge = wedge.min(fit(&bins, c, |d| d, None));
            cap = cap.min(fit(&bins, c, |d| d * d, None));
        }
        if waves > 0 {
            wedge = wedge.min(fit_trembling(&bins, c, |d| d));
            cap = cap.min(fit_trembling(&bins, c, |d| d * d));
        }
    }
    Some((wedge, cap))
}

/// The residual of v = h − kₗ·f((c − u)⁺) − kᵣ·f((u − c)⁺) at its least
/// squares (h, kₗ, kᵣ), plus a·sin + b·cos of the tremor's `wave`-th
/// frequency where one is given.
fn fit(
    bins: &[(Vec2, [(f32, f32); TREMOR_HZ.len()])],
    c: f32,
    f: fn(f32) -> f32,
    wave: Option<usize>,
) -> f32 {
    let n = if wave.is_some() { 5 } else { 3 };
    let mut m = [[0.0f64; 5]; 5];
    let mut r = [0.0f64; 5];
    let mut vv = 0.0f64;
    for (q, w) in bins {
        let (s, co) = wave.map_or((0.0, 0.0), |i| w[i]);
        let x = [
            1.0,
            -f((c - q.x).max(0.0)) as f64,
            -f((q.x - c).max(0.0)) as f64,
            s as f64,
            co as f64,
        ];
        for i in 0..n {
            for j in 0..n {
                m[i][j] += x[i] * x[j];
            }
            r[i] += x[i] * q.y as f64;
        }
        vv += q.y as f64 * q.y as f64;
    }
    match solve(m, r, n) {
        // Σv² − βᵀXᵀv at the normal equations' solution.
        Some(beta) => (vv - (0..n).map(|k| beta[k] * r[k]).sum::<f64>()).max(0.0) as f32,
        None => f32::INFINITY,
    }
}

/// As [`fit`] with a tremor's wave, at the best of `TREMOR_HZ`: the same
/// least squares, the wave's two columns S taken out of the shape's three
/// X by their Schur complement (M = XᵀX − XᵀS (SᵀS)⁻¹ SᵀX, and so on), so
/// that each frequency costs its six sums XᵀS, not a fit of five columns.
fn fit_trembling(bins: &[(Vec2, [(f32, f32); TREMOR_HZ.len()])], c: f32, f: fn(f32) -> f32) -> f32 {
    let xs: Vec<[f64; 3]> = bins
        .iter()
        .map(|(q, _)| {
            [
                1.0,
                -f((c - q.x).max(0.0)) as f64,
                -f((q.x - c).max(0.0)) as f64,
            ]
        })
        .collect();
    let mut a = [[0.0f64; 3]; 3];
    let mut r = [0.0f64; 3];
    let mut vv = 0.0f64;
    for (x, (q, _)) in xs.iter().zip(bins) {
        let v = q.y as f64;
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] += x[i] * x[j];
            }
            r[i] += x[i] * v;
        }
        vv += v * v;
    }
    let mut best = f32::INFINITY;
    for w in 0..TREMOR_HZ.len() {
        // SᵀS, Sᵀv and XᵀS.
        let (mut ss, mut sc, mut cc, mut sv, mut cv) = (0.0f64, 0.0, 0.0, 0.0, 0.0);
        let mut b = [[0.0f64; 2]; 3];
        for (x, (q, waves)) in xs.iter().zip(bins) {
            let (s, co) = (waves[w].0 as f64, waves[w].1 as f64);
            let v = q.y as f64;
            ss += s * s;
            sc += s * co;
            cc += co * co;
            sv += s * v;
            cv += co * v;
            for i in 0..3 {
                b[i][0] += x[i] * s;
                b[i][1] += x[i] * co;
            }
        }
        let det = ss * cc - sc * sc;
        if det.abs() < 1e-12 * (1.0 + ss * cc) {
            continue;
        }
        let g = [[cc / det, -sc / det], [-sc / det, ss / det]];
        // B G⁻¹, then M, q and what the wave leaves of v.
        let bg: [[f64; 2]; 3] = std::array::from_fn(|i| {
            [
                b[i][0] * g[0][0] + b[i][1] * g[1][0],
                b[i][0] * g[0][1] + b[i][1] * g[1][1],
            ]
        });
        let mut m = [[0.0f64; 3]; 3];
        let mut q = [0.0f64; 3];
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] = a[i][j] - (bg[i][0] * b[j][0] + bg[i][1] * b[j][1]);
            }
            q[i] = r[i] - (bg[i][0] * sv + bg[i][1] * cv);
        }
        let rest = vv - (sv * (g[0][0] * sv + g[0][1] * cv) + cv * (g[1][0] * sv + g[1][1] * cv));
        if let Some(beta) = solve3(m, q) {
            let cost = (rest - (0..3).map(|k| beta[k] * q[k]).sum::<f64>()).max(0.0) as f32;
            best = best.min(cost);
        }
    }
    best
}

/// m β = r by Cramer's rule, for the tremor's many small fits (None when
/// m is singular).
fn solve3(m: [[f64; 3]; 3], r: [f64; 3]) -> Option<[f64; 3]> {
    let det = |m: &[[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(&m);
    if d.abs() < 1e-12 * (1.0 + m[0][0].powi(3)) {
        return None;
    }
    let mut beta = [0.0; 3];
    for (k, b) in beta.iter_mut().enumerate() {
        let mut mk = m;
        for i in 0..3 {
            mk[i][k] = r[i];
        }
        *b = det(&mk) / d;
    }
    Some(beta)
}

/// The first n rows and columns of m β = r, by Gaussian elimination with
/// partial pivoting (None when m is singular: a flank with no points, a
/// wave the crown's few bins cannot hold).
fn solve(mut m: [[f64; 5]; 5], mut r: [f64; 5], n: usize) -> Option<[f64; 5]> {
    let scale = (0..n)
        .map(|i| m[i][i].abs())
        .fold(0.0f64, f64::max)
        .max(1e-30);
    for col in 0..n {
        let piv = (col..n).max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))?;
        if m[piv][col].abs() < 1e-10 * scale {
            return None;
        }
        m.swap(col, piv);
        r.swap(col, piv);
        for row in col + 1..n {
            let k = m[row][col] / m[col][col];
            let pivot = m[col];
            for (x, p) in m[row][col..n].iter_mut().zip(&pivot[col..n]) {
                *x -= k * p;
            }
            r[row] -= k * r[col];
        }
    }
    let mut beta = [0.0f64; 5];
    for row in (0..n).rev() {
        let rest: f64 = (row + 1..n).map(|j| m[row][j] * beta[j]).sum();
        beta[row] = (r[row] - rest) / m[row][row];
    }
    Some(beta)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn arc(f: impl Fn(f32) -> f32, l: f32, h: f32, feet: f32, noise: &[f32]) -> Vec<Point> {
        let n = noise.len().max(2) - 1;
        (0..=n)
            .map(|i| {
                let s = i as f32 / n as f32;
                let v = h * f(s) + noise.get(i).copied().unwrap_or(0.0);
                // The feet found a little off: the arc starts `feet` px
                // along the ground before it rises.
                let x = 100.0 - feet + (l + feet) * s;
                Point {
                    pos: Vec2::new(x, 500.0 - v.max(0.0)),
                    t: i as f64,
                    s: i as f32,
                }
            })
            .collect()
    }

    proptest! {
        /// A tent's crown is a wedge and a half sine's a cap, at any size,
        /// under noise of a twentieth of the height, whatever the feet.
        #[test]
        fn tents_crown_in_wedges_and_sines_in_caps(
            l in 30.0f32..200.0, ratio in 0.15f32..0.5, feet in 0.0f32..0.15,
            noise in prop::collection::vec(-1.0f32..1.0, 40..80),
        ) {
            let h = ratio * l;
            let noise: Vec<f32> = noise.iter().map(|e| e * 0.05 * h).collect();
            let tent = arc(|s| 1.0 - (2.0 * s - 1.0).abs(), l, h, feet * l, &noise);
            let (w, c) = costs(&tent, 0, tent.len() - 1, 0.15, false).unwrap();
            prop_assert!(w < c, "tent {w} {c}");
            let sine = arc(|s| (std::f32::consts::PI * s).sin(), l, h, feet * l, &noise);
            let (w, c) = costs(&sine, 0, sine.len() - 1, 0.15, false).unwrap();
            prop_assert!(c < w, "sine {w} {c}");
        }
    }
}
