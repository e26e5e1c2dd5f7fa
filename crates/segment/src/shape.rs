//! Pointed or rounded: an arc's points against two models, by least
//! squares, so that the decision rests on the whole arc rather than on the
//! curvature at its apex (which a tremor of a few pixels swamps).
//!
//! In the arc's own frame (u from 0 at take-off to 1 at landing along the
//! chord, v the height above it), with the apex at u = c and w the
//! distance to the ends in units of the apex's (w = u / c before it,
//! (1 − u) / (1 − c) after):
//!
//! ```text
//! pointed  v = h · w · (1 + β (1 − w))   two lines, bowed by β ≤ 0.3
//! rounded  v = h · sin(π/2 · w)
//! ```
//!
//! each plus a tremor, a · sin(2π f t) + b · cos(2π f t) in the pen's time
//! t. Each model takes its best h, a and b (closed form), and its best c,
//! β and f (over grids); the costs are the sums of squared residuals. A
//! leaning arc moves c; both models follow it. The tremor is a wave in
//! time, the shapes are in space: a hasty hand draws a tiptoe in about one
//! tremor period, and a 3 px wave on a 15 px arc bends a pointed arc round
//! or a rounded one pointed unless it is fitted and taken out of both.

use super::prep::Point;
use std::f32::consts::FRAC_PI_2;

/// Bins along the chord.
const BINS: usize = 16;

/// The apex positions tried, as fractions of the chord.
const APEX_GRID: [f32; 11] = [
    0.2, 0.26, 0.32, 0.38, 0.44, 0.5, 0.56, 0.62, 0.68, 0.74, 0.8,
];

/// How far a pointed arc's flanks may bow outward: v = h·w·(1 + β(1 − w))
/// for β in this grid. A hand's straight stroke bows a little (the test
/// kit's by 0.15); 0.3 is still far from a rounded arc (a half sine is
/// nearest at β ≈ 0.8).
const BOWS: [f32; 3] = [0.0, 0.15, 0.3];

/// The tremor frequencies tried, Hz: a hand's physiological tremor is
/// 8–12 Hz (a hasty hand's 7–13 Hz, its frequency wandering), a margin
/// either side. The tremor is a wave in *time*, the shapes are in space:
/// fitted with both models, it is taken out of both, where it otherwise
/// bends a pointed arc round or a rounded one pointed (a tiptoe takes
/// about one tremor period to draw).
pub(crate) const TREMOR_HZ: [f32; 10] = [6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0];

/// The tremor's sine and cosine at time `t` (s) at each of `TREMOR_HZ`,
/// which are evenly spaced: from the first frequency's by turning it on
/// by the spacing's, two `sin_cos` a point instead of ten.
pub(crate) fn waves_at(t: f32) -> [(f32, f32); TREMOR_HZ.len()] {
    let (s0, c0) = (std::f32::consts::TAU * TREMOR_HZ[0] * t).sin_cos();
    let (ds, dc) = (std::f32::consts::TAU * (TREMOR_HZ[1] - TREMOR_HZ[0]) * t).sin_cos();
    let mut out = [(0.0f32, 0.0f32); TREMOR_HZ.len()];
    let (mut s, mut c) = (s0, c0);
    for w in &mut out {
        *w = (s, c);
        (s, c) = (s * dc + c * ds, c * dc - s * ds);
    }
    out
}

/// One bin's means: chord position, height, and the tremor's sine and
/// cosine at each frequency.
#[derive(Clone, Copy)]
struct Bin {
    u: f32,
    v: f32,
    wave: [(f32, f32); TREMOR_HZ.len()],
}

/// Sums of squared residuals of the pointed and the rounded model, px²,
/// over the binned pts[a..=b] (None for a degenerate chord), each with the
/// pen's tremor fitted too (the best of `TREMOR_HZ`).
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
    // curls where the pen slows, at the apex above all). Time is taken
    // from the take-off, for the tremor's phase.
    let t0 = pts[a].t;
    let mut sums = [(0.0f32, 0.0f32, [(0.0f32, 0.0f32); TREMOR_HZ.len()], 0u32); BINS];
    for p in &pts[a..=b] {
        let d = p.pos - pa;
        let (u, v) = (d.dot(along) / len, d.dot(up));
        let k = ((u.clamp(0.0, 1.0) * BINS as f32) as usize).min(BINS - 1);
        let t = (p.t - t0) as f32;
        let bin = &mut sums[k];
        bin.0 += u;
        bin.1 += v;
        for (w, (sin, cos)) in bin.2.iter_mut().zip(waves_at(t)) {
            *w = (w.0 + sin, w.1 + cos);
        }
        bin.3 += 1;
    }
    let bins: Vec<Bin> = sums
        .iter()
        .filter(|b| b.3 > 0)
        .map(|&(u, v, wave, n)| {
            let n = n as f32;
            Bin {
                u: u / n,
                v: v / n,
                wave: wave.map(|(s, c)| (s / n, c / n)),
            }
        })
        .collect();
    let waves: Vec<Wave> = (0..TREMOR_HZ.len()).map(|i| Wave::new(&bins, i)).collect();
    let best = |shape: &dyn Fn(f32) -> f32| {
        APEX_GRID
            .iter()
            .map(|&c| fit(&bins, &waves, c, shape))
            .fold(f32::INFINITY, f32::min)
    };
    let pointed = BOWS
        .iter()
        .map(|&bow| best(&|w| w * (1.0 + bow * (1.0 - w))))
        .fold(f32::INFINITY, f32::min);
    let rounded = best(&|w| (FRAC_PI_2 * w).sin());
    Some((pointed, rounded))
}

/// One tremor frequency over the bins: the heights with the wave taken
/// out (the part of v the wave's sine and cosine cannot explain), and the
/// wave's own Gram matrix, inverted, to take it out of a shape's column.
struct Wave {
    /// Index into `TREMOR_HZ`.
    i: usize,
    /// (SᵀS)⁻¹ for S = [sin cos], and Sᵀv.
    inv: [[f32; 2]; 2],
    sv: [f32; 2],
    /// ‖v‖² − vᵀS (SᵀS)⁻¹ Sᵀv: what the wave leaves of the heights.
    rest: f32,
}

impl Wave {
    fn new(bins: &[Bin], i: usize) -> Wave {
        let (mut ss, mut sc, mut cc, mut sv, mut cv, mut vv) = (0.0f32, 0.0, 0.0, 0.0, 0.0, 0.0);
        for b in bins {
            let (s, c) = b.wave[i];
            ss += s * s;
            sc += s * c;
            cc += c * c;
            sv += s * b.v;
            cv += c * b.v;
            vv += b.v * b.v;
        }
        let det = ss * cc - sc * sc;
        if det.abs() < 1e-9 * (1.0 + ss * cc) {
            // Too short a stretch to hold a wave: no tremor fitted.
            return Wave {
                i,
                inv: [[0.0; 2]; 2],
                sv: [0.0; 2],
                rest: vv,
            };
        }
        let inv = [[cc / det, -sc / det], [-sc / det, ss / det]];
        let proj = sv * (inv[0][0] * sv + inv[0][1] * cv) + cv * (inv[1][0] * sv + inv[1][1] * cv);
        Wave {
            i,
            inv,
            sv: [sv, cv],
            rest: (vv - proj).max(0.0),
        }
    }
}

/// The least-squares cost of v = h · shape(w) + tremor, w the distance to
/// the ends in units of the apex's (0 at the ends, 1 at the apex), h and
/// the tremor's sine and cosine at their best, the best tremor frequency:
/// with the wave's columns S, the shape's column f taken out of them
/// (f⊥ = f − S(SᵀS)⁻¹Sᵀf, v⊥ likewise), the cost is ‖v⊥‖² − (f⊥·v⊥)²/‖f⊥‖².
fn fit(bins: &[Bin], waves: &[Wave], c: f32, shape: &dyn Fn(f32) -> f32) -> f32 {
    let w = |u: f32| {
        let u = u.clamp(0.0, 1.0);
        if u <= c { u / c } else { (1.0 - u) / (1.0 - c) }
    };
    let mut f = [0.0f32; BINS];
    let (mut ff, mut fv) = (0.0f32, 0.0f32);
    for (k, b) in bins.iter().enumerate() {
        f[k] = shape(w(b.u));
        ff += f[k] * f[k];
        fv += f[k] * b.v;
    }
    let mut best = f32::INFINITY;
    for wave in waves {
        let (mut fs, mut fc) = (0.0f32, 0.0f32);
        for (k, b) in bins.iter().enumerate() {
            let (s, c) = b.wave[wave.i];
            fs += f[k] * s;
            fc += f[k] * c;
        }
        // f⊥·f⊥ and f⊥·v⊥.
        let (a0, a1) = (
            wave.inv[0][0] * fs + wave.inv[0][1] * fc,
            wave.inv[1][0] * fs + wave.inv[1][1] * fc,
        );
        let ffp = ff - (a0 * fs + a1 * fc);
        let fvp = fv - (a0 * wave.sv[0] + a1 * wave.sv[1]);
        let cost = if ffp < 1e-9 {
            wave.rest
        } else {
            (wave.rest - fvp * fvp / ffp).max(0.0)
        };
        best = best.min(cost);
    }
    best
}

/// How slowly the pen crosses the middle of the chord against its flanks
/// either side: ln of the time per unit of chord from `q` to 1 − `q`
/// over that from `q` − `side` to `q` and from 1 − `q` to 1 − `q` +
/// `side`. The pen runs a pointed arc's straight flanks at an even pace
/// along the chord and slows at its corner; it runs a rounded arc's flat
/// top faster along the chord than its steeper sides. Time is the one
/// measure a tremor of the position does not blur; the flanks either side
/// make it the drawing's own pace, whatever the hand's speed, and a pace
/// that rises or falls across the arc cancels between them.
pub fn middle_pace(pts: &[Point], a: usize, b: usize, q: f32, side: f32) -> Option<f32> {
    let (pa, pb) = (pts[a].pos, pts[b].pos);
    let chord = pb - pa;
    let len2 = chord.length_squared();
    if len2 < 1e-6 {
        return None;
    }
    let u = |i: usize| (pts[i].pos - pa).dot(chord) / len2;
    let mut at = a;
    let mut cross = |x: f32| -> Option<f64> {
        at = (at..=b).find(|&i| u(i) >= x)?;
        Some(pts[at].t)
    };
    let t = [q - side, q, 1.0 - q, 1.0 - q + side].map(&mut cross);
    let [Some(t0), Some(t1), Some(t2), Some(t3)] = t else {
        return None;
    };
    let middle = (t2 - t1) / (1.0 - 2.0 * q) as f64;
    let sides = (t1 - t0 + t3 - t2) / (2.0 * side) as f64;
    (middle > 0.0 && sides > 0.0).then(|| (middle / sides).ln() as f32)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec2;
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
