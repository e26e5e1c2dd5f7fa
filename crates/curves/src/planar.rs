//! Planar joint angles (turns about +z): made continuous, and turned into
//! quaternion keys no more than [`MAX_KEY_STEP`] apart, so that slerp's
//! shortest arc between neighbours is the turn the angles meant (a flip's
//! 2π included). Exports and the synthesizer share these.

use glam::Quat;

use crate::CurveError;
use crate::curve::Curve;
use crate::track::{Interp, Key, Track, TrackError};

/// Largest rotation between consecutive quaternion keys, wherever a stage
/// writes them (the glTF export's baked and cubic rotation channels, the
/// quaternion tracks of [`planar_track_to_quat`]): 120°. Below 180°, so
/// slerp's shortest path between neighbours is the intended one; and a 2π
/// flip needs only three keys.
pub const MAX_KEY_STEP: f32 = 2.0 * std::f32::consts::PI / 3.0;

/// An angle wrapped into `(−π, π]`: `((a + π) mod 2π) − π`, with `−π`
/// moved up to `π`. The step that [`unwrap_angles`] takes between
/// neighbours, and how a joint's angle relative to its parent is kept
/// within a half turn.
///
/// ```
/// use std::f32::consts::PI;
/// use doodle_curves::planar::wrap_angle;
/// assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-6);
/// assert_eq!(wrap_angle(-PI), PI);
/// ```
#[inline]
pub fn wrap_angle(a: f32) -> f32 {
    use std::f32::consts::{PI, TAU};
    let shifted = a + PI;
    // Within [0, 2π) the remainder is `shifted` itself, exactly (fmod is
    // exact and the divisor is larger), and most angles wrapped are already
    // within a half turn: the division-free test skips an `fmodf` call,
    // which the synthesizer makes tens of times a key.
    let w = if (0.0..TAU).contains(&shifted) {
        shifted
    } else {
        shifted.rem_euclid(TAU)
    } - PI;
    if w <= -PI { w + TAU } else { w }
}

/// Makes a sequence of angles continuous: each step is wrapped into
/// `(−π, π]` ([`wrap_angle`]), so an `atan2` jump from `π` to `−π` becomes
/// a small step and a full turn accumulates to `2π` instead of returning
/// to 0. Non-finite steps are left as they are.
///
/// ```
/// use doodle_curves::planar::unwrap_angles;
/// let mut a = [3.0, -3.0, -1.0]; // crossing ±π
/// unwrap_angles(&mut a);
/// assert!((a[1] - (2.0 * std::f32::consts::PI - 3.0)).abs() < 1e-6);
/// ```
pub fn unwrap_angles(angles: &mut [f32]) {
    if let Some((first, rest)) = angles.split_first_mut() {
        unwrap_angles_after(*first, rest);
    }
}

/// [`unwrap_angles`] of `angles` after `prev`: the same as unwrapping
/// `[prev, angles…]` (`prev` kept), without making that sequence.
///
/// ```
/// use doodle_curves::planar::{unwrap_angles, unwrap_angles_after};
/// let mut whole = [3.0_f32, -3.0, 3.1, -3.1];
/// let mut after = [-3.0_f32, 3.1, -3.1];
/// unwrap_angles(&mut whole);
/// unwrap_angles_after(3.0, &mut after);
/// assert_eq!(whole[1..], after);
/// ```
pub fn unwrap_angles_after(prev: f32, angles: &mut [f32]) {
    let mut prev = prev;
    for a in angles {
        let step = *a - prev;
        if step.is_finite() {
            *a = prev + wrap_angle(step);
        }
        prev = *a;
    }
}

/// Deepest halving in [`split_turns`]: an interval is cut into at most
/// 2¹⁶ pieces, so a turn of up to 2¹⁶·[`MAX_KEY_STEP`] is split fully.
pub const MAX_SPLIT_DEPTH: u32 = 16;

/// Keys between `a` and `b` no more than `max_step` apart: while `turn`
/// (the largest rotation of any joint) between the ends of an interval is
/// more than `max_step`, the interval is halved in time and its midpoint
/// sampled with `at` (at most [`MAX_SPLIT_DEPTH`] halvings). Pushes the
/// keys after `a`, up to and including `b`, onto `out`. Export bakes every
/// frame and splits each frame interval so; the keys of all joints share
/// their times, and each pose is sampled once.
///
/// ```
/// use std::f32::consts::TAU;
/// use doodle_curves::planar::{split_turns, MAX_KEY_STEP};
/// // A full turn in one second, sampled as an angle.
/// let mut keys = vec![(0.0, 0.0)];
/// let turn = |a: &f32, b: &f32| (b - a).abs();
/// split_turns((0.0, 0.0), (1.0, TAU), MAX_KEY_STEP, &turn, &mut |t| t * TAU, &mut keys);
/// assert_eq!(keys.len(), 5); // halved twice: 90° apart
/// assert!(keys.windows(2).all(|w| (w[1].1 - w[0].1) <= MAX_KEY_STEP));
/// ```
pub fn split_turns<P: Copy>(
    a: (f32, P),
    b: (f32, P),
    max_step: f32,
    turn: &dyn Fn(&P, &P) -> f32,
    at: &mut dyn FnMut(f32) -> P,
    out: &mut Vec<(f32, P)>,
) {
    fn go<P: Copy>(
        a: (f32, P),
        b: (f32, P),
        depth: u32,
        max_step: f32,
        turn: &dyn Fn(&P, &P) -> f32,
        at: &mut dyn FnMut(f32) -> P,
        out: &mut Vec<(f32, P)>,
    ) {
        if depth < MAX_SPLIT_DEPTH && turn(&a.1, &b.1) > max_step {
            let tm = 0.5 * (a.0 + b.0);
            let m = (tm, at(tm));
            go(a, m, depth + 1, max_step, turn, at, out);
            go(m, b, depth + 1, max_step, turn, at, out);
        } else {
            out.push(b);
        }
    }
    go(a, b, 0, max_step, turn, at, out);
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
        return Err(CurveError::BadMaxStep(max_step));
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
