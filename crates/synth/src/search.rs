//! The one search the adaptations share: where a monotone test starts to
//! pass, by bisection.

/// The least `x` in `lo..=hi` at which `passes(x)` holds, to within
/// `(hi − lo)·2⁻ˢᵗᵉᵖˢ`, for a test that holds at `hi` and, once it holds,
/// holds for every larger `x` (how low a pelvis must sit, how far a heel
/// must rise). The upper end of the last bracket is returned, so the
/// answer passes; `passes` is not asked at either end.
pub(crate) fn least(lo: f32, hi: f32, steps: usize, mut passes: impl FnMut(f32) -> bool) -> f32 {
    let (mut lo, mut hi) = (lo, hi);
    for _ in 0..steps {
        let mid = 0.5 * (lo + hi);
        if passes(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

#[cfg(test)]
mod tests {
    use super::least;

    #[test]
    fn the_least_passing_value_is_found_from_above() {
        let x = least(0.0, 1.0, 20, |x| x >= 0.3);
        assert!((0.3..0.3 + 1.0 / (1 << 20) as f32).contains(&x), "{x}");
        assert_eq!(least(0.0, 1.0, 0, |_| unreachable!()), 1.0);
    }
}
