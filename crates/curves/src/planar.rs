//! Planar joint angles (turns about +z): made continuous, and turned into
//! quaternion keys no more than [`MAX_KEY_STEP`] apart, so that slerp's
//! shortest arc between neighbours is the turn the angles meant (a flip's
//! 2π included). Exports and the synthesizer share these.

use glam::Quat;

use crate::CurveError;
use crate::track::{Interp, Key, Track, TrackError};

/// Largest rotation between consecutive exported quaternion keys: 120°.
/// Below 180°, so the shortest path between neighbours is the intended one.
pub const MAX_KEY_STEP: f32 = 2.0 * std::f32::consts::PI / 3.0;

/// Makes a sequence of angles continuous: each step is wrapped into
/// `(−π, π]`, so an `atan2` jump from `π` to `−π` becomes a small step and
/// a full turn accumulates to `2π` instead of returning to 0.
///
/// ```
/// use doodle_curves::planar::unwrap_angles;
/// let mut a = [3.0, -3.0, -1.0]; // crossing ±π
/// unwrap_angles(&mut a);
/// assert!((a[1] - (2.0 * std::f32::consts::PI - 3.0)).abs() < 1e-6);
/// ```
pub fn unwrap_angles(angles: &mut [f32]) {
    use std::f32::consts::{PI, TAU};
    for i in 1..angles.len() {
        let step = angles[i] - angles[i - 1];
        if step.is_finite() {
            let wrapped = step - TAU * ((step + PI) / TAU).floor();
            // floor maps +π to −π; keep +π so the range is (−π, π].
            let wrapped = if wrapped == -PI && step > 0.0 {
                PI
            } else {
                wrapped
            };
            angles[i] = angles[i - 1] + wrapped;
        }
    }
}

/// Quaternion keys for one unwrapped planar angle track (rotation about
/// +z): each `(time, angle)` becomes `(time, Rz(angle))`, and between keys
/// more than `max_step` apart, evenly spaced keys (in time and angle) are
/// inserted so none are more; a 2π flip becomes at least 3 steps and
/// slerp (shortest) between them turns once the right way.
///
/// ```
/// use std::f32::consts::TAU;
/// use doodle_curves::planar::{planar_quat_keys, MAX_KEY_STEP};
/// let keys = planar_quat_keys(&[(0.0, 0.0), (1.0, TAU)], MAX_KEY_STEP)?;
/// assert_eq!(keys.len(), 4); // 0°, 120°, 240°, 360°
/// assert!(keys.windows(2).all(|w| w[0].1.angle_between(w[1].1) <= MAX_KEY_STEP + 1e-5));
/// # Ok::<(), doodle_curves::CurveError>(())
/// ```
pub fn planar_quat_keys(
    keys: &[(f32, f32)],
    max_step: f32,
) -> Result<Vec<(f32, Quat)>, CurveError> {
    if !(max_step > 0.0 && max_step < std::f32::consts::PI) {
        return Err(CurveError::OutOfRange("max_step must be in (0, π)"));
    }
    if let Some(index) = keys
        .iter()
        .position(|(t, a)| !t.is_finite() || !a.is_finite())
    {
        return Err(CurveError::NonFinite { index });
    }
    let mut out = Vec::with_capacity(keys.len());
    for (i, &(t, a)) in keys.iter().enumerate() {
        if let Some(&(t0, a0)) = i.checked_sub(1).map(|j| &keys[j]) {
            let pieces = ((a - a0).abs() / max_step).ceil().max(1.0) as usize;
            for k in 1..pieces {
                let f = k as f32 / pieces as f32;
                out.push((t0 + (t - t0) * f, Quat::from_rotation_z(a0 + (a - a0) * f)));
            }
        }
        out.push((t, Quat::from_rotation_z(a)));
    }
    Ok(out)
}

/// A quaternion track (rotation about +z) from an unwrapped planar angle
/// track, for export: each segment of `angles` is cut into equal-time
/// pieces, enough that the angle varies by at most `max_step` (clamped to
/// `[0.001, MAX_KEY_STEP]`; NaN means [`MAX_KEY_STEP`]) along each piece
/// (its variation is measured at 16 points a segment), and the pieces are
/// `Linear` (slerp, shortest way — which, below 180°, is the intended way).
///
/// ```
/// use std::f32::consts::TAU;
/// use doodle_curves::{Interp, Track};
/// use doodle_curves::planar::{planar_track_to_quat, MAX_KEY_STEP};
/// let flip = Track::from_values(&[0.0, 1.0], &[0.0, TAU], Interp::Hermite)?;
/// let q = planar_track_to_quat(&flip, MAX_KEY_STEP)?;
/// assert!(q.keys().len() >= 4);
/// assert!(q.keys().windows(2).all(|w| w[0].value.angle_between(w[1].value) <= MAX_KEY_STEP + 1e-4));
/// # Ok::<(), doodle_curves::TrackError>(())
/// ```
pub fn planar_track_to_quat(angles: &Track<f32>, max_step: f32) -> Result<Track<Quat>, TrackError> {
    let max_step = if max_step.is_nan() {
        MAX_KEY_STEP
    } else {
        max_step.clamp(1e-3, MAX_KEY_STEP)
    };
    let keys = angles.keys();
    let key = |t: f32| Key::new(t, Quat::from_rotation_z(angles.sample(t)), Interp::Linear);
    let mut out = Vec::with_capacity(keys.len());
    for w in keys.windows(2) {
        let (t0, t1) = (w[0].time, w[1].time);
        const PROBES: usize = 16;
        let at = |k: usize| angles.sample(t0 + (t1 - t0) * k as f32 / PROBES as f32);
        let variation: f32 = (0..PROBES).map(|k| (at(k + 1) - at(k)).abs()).sum();
        let pieces = (variation / max_step).ceil().max(1.0) as usize;
        out.push(key(t0));
        for k in 1..pieces {
            let t = t0 + (t1 - t0) * k as f32 / pieces as f32;
            if t > out.last().map_or(t0, |k: &Key<Quat>| k.time) && t < t1 {
                out.push(key(t));
            }
        }
    }
    out.push(key(angles.end()));
    Track::new(out)
}
