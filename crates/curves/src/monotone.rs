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
    clamped_weighted(weights(h0, h1), d0, d1)
}

/// The harmonic mean's weights at an interior key from its spans:
/// `3(h₀ + h₁)`, `2h₁ + h₀`, `h₁ + 2h₀`.
fn weights<S: Scalar>(h0: S, h1: S) -> [S; 3] {
    let two = S::ONE + S::ONE;
    let three = two + S::ONE;
    [three * (h0 + h1), two * h1 + h0, h1 + two * h0]
}

/// [`clamped_tangent`] from the spans' weights.
#[inline]
fn clamped_weighted<V: VectorSpace>(w: [V::Scalar; 3], d0: V, d1: V) -> V {
    let zero = V::Scalar::ZERO;
    let three = V::Scalar::ONE + V::Scalar::ONE + V::Scalar::ONE;
    d0.zip_with(d1, |a, b| {
        if (a * b).partial_cmp(&zero) != Some(Ordering::Greater) {
            return zero;
        }
        let m = w[0] / (w[1] / a + w[2] / b);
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
    Spacing::new(&ts[..n]).tangents(&vs[..n])
}

/// Key times that several tracks share (a synthesized motion's joints),
/// worked out once for all their [`tangents`]: each span's `1/h` and each
/// interior key's weights of the harmonic mean. The same operations on the
/// same numbers, so the same tangents, bit for bit.
///
/// ```
/// use doodle_curves::monotone::{Spacing, tangents};
/// let ts = [0.0_f32, 0.5, 2.0, 2.25];
/// let spacing = Spacing::new(&ts);
/// for vs in [[0.0_f32, 1.0, 1.5, 0.0], [3.0, 2.0, 1.0, 0.5]] {
///     assert_eq!(spacing.tangents(&vs), tangents(&ts, &vs));
/// }
/// ```
#[derive(Clone, Debug)]
pub struct Spacing<S> {
    keys: usize,
    /// `1/(tᵢ₊₁ − tᵢ)`, one a span.
    inverse: Vec<S>,
    /// One an interior key (key `k` at `k − 1`).
    weights: Vec<[S; 3]>,
}

impl<S: Scalar> Spacing<S> {
    /// The spacing of `ts` (strictly increasing).
    pub fn new(ts: &[S]) -> Spacing<S> {
        let n = ts.len();
        let spans = n.saturating_sub(1);
        Spacing {
            keys: n,
            inverse: (0..spans).map(|i| S::ONE / (ts[i + 1] - ts[i])).collect(),
            weights: (1..spans)
                .map(|k| weights(ts[k] - ts[k - 1], ts[k + 1] - ts[k]))
                .collect(),
        }
    }

    /// [`tangents`] of values at these times (the first as many as there
    /// are values, when there are fewer).
    pub fn tangents<V: VectorSpace<Scalar = S>>(&self, vs: &[V]) -> Vec<V> {
        let n = self.keys.min(vs.len());
        if n < 2 {
            return vec![V::ZERO; n];
        }
        // Each secant once (an interior key reads the two either side of it).
        let secants: Vec<V> = (0..n - 1)
            .map(|i| (vs[i + 1] - vs[i]) * self.inverse[i])
            .collect();
        (0..n)
            .map(|k| match k {
                0 => secants[0],
                k if k == n - 1 => secants[n - 2],
                k => clamped_weighted(self.weights[k - 1], secants[k - 1], secants[k]),
            })
            .collect()
    }
}
