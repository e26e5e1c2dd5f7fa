//! Monotone cubic tangents: Fritsch & Carlson, *Monotone piecewise cubic
//! interpolation*, SIAM J. Numer. Anal. 17(2), 1980, with the weighted
//! harmonic mean of Fritsch & Butland (1984) for uneven spacing — the rule
//! behind "auto-clamped" keys (Blender's auto-clamped handles aim at the
//! same thing: flat at extrema, no overshoot between keys).
//!
//! With spans `h₀ = tₖ − tₖ₋₁`, `h₁ = tₖ₊₁ − tₖ` and secants `δ₀`, `δ₁`:
//!
//! ```text
//! mₖ = 0                                              if δ₀·δ₁ ≤ 0 (extremum or flat)
//! mₖ = 3(h₀ + h₁) / ((2h₁ + h₀)/δ₀ + (h₁ + 2h₀)/δ₁)  otherwise
//! ```
//!
//! Then `0 ≤ mₖ/δ ≤ 3` for both neighbouring secants, inside Fritsch &
//! Carlson's monotonicity region, so each Hermite segment is monotone and
//! stays between its two keys. End keys take the one-sided secant (ratio 1,
//! also inside the region). Vectors are handled per component.

use std::cmp::Ordering;

use super::space::{Scalar, VectorSpace};

/// The clamped tangent at an interior key from its spans and secants.
///
/// ```
/// use doodle_curves::monotone::clamped_tangent;
/// assert_eq!(clamped_tangent(1.0_f32, 1.0, 1.0_f32, 1.0), 1.0); // a line stays a line
/// assert_eq!(clamped_tangent(1.0_f32, 1.0, 1.0_f32, -1.0), 0.0); // a peak is flat
/// ```
pub fn clamped_tangent<V: VectorSpace>(h0: V::Scalar, h1: V::Scalar, d0: V, d1: V) -> V {
    let zero = V::Scalar::ZERO;
    let two = V::Scalar::ONE + V::Scalar::ONE;
    let three = two + V::Scalar::ONE;
    d0.zip_with(d1, |a, b| {
        if (a * b).partial_cmp(&zero) != Some(Ordering::Greater) {
            return zero;
        }
        let m = three * (h0 + h1) / ((two * h1 + h0) / a + (h1 + two * h0) / b);
        // Rounding can only push past 3δ by an ulp; clamp it back.
        let lim = three * if a.abs() < b.abs() { a } else { b };
        if lim > zero { m.min(lim) } else { m.max(lim) }
    })
}

/// Monotone tangents `dv/dt` for every key (`ts` strictly increasing,
/// `vs.len() == ts.len()`; fewer than 2 keys give zero tangents).
///
/// ```
/// use doodle_curves::monotone::tangents;
/// let m = tangents(&[0.0_f64, 1.0, 2.0], &[0.0, 1.0, 1.0]);
/// assert_eq!(m, vec![1.0, 0.0, 0.0]);
/// ```
pub fn tangents<V: VectorSpace>(ts: &[V::Scalar], vs: &[V]) -> Vec<V> {
    let n = ts.len().min(vs.len());
    if n < 2 {
        return vec![V::ZERO; n];
    }
    // Each secant once (an interior key reads the two either side of it).
    let secants: Vec<V> = (0..n - 1)
        .map(|i| (vs[i + 1] - vs[i]) * (V::Scalar::ONE / (ts[i + 1] - ts[i])))
        .collect();
    (0..n)
        .map(|k| match k {
            0 => secants[0],
            k if k == n - 1 => secants[n - 2],
            k => clamped_tangent(
                ts[k] - ts[k - 1],
                ts[k + 1] - ts[k],
                secants[k - 1],
                secants[k],
            ),
        })
        .collect()
}
