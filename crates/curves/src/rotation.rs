//! Rotations (`docs/curves.md`, Rotations): slerp and nlerp between quaternions, axis–angle
//! extraction from a matrix, and Euler angles as `Qx·Qy·Qz`. Planar joint
//! angles become quaternion keys in [`crate::planar`].
//!
//! **Slerp** (K. Shoemake, *Animating rotation with quaternion curves*,
//! SIGGRAPH 1985): `slerp(p₀, p₁; t) = sin((1−t)Ω)/sin Ω · p₀ + sin(tΩ)/sin Ω
//! · p₁` with `cos Ω = p₀·p₁`. Since `q` and `−q` are the same rotation,
//! the arc from `p₀` to `p₁` may be the short or the long way round; which
//! one is explicit ([`SlerpPath`]). `Ω` is computed as `2·atan2(|p₁ − p₀|,
//! |p₁ + p₀|)`, accurate for tiny and near-π angles where `acos` is not.
//!
//! **Axis–angle**: for a rotation matrix `R`,
//! `θ = acos((R₁₁ + R₂₂ + R₃₃ − 1)/2)` and the axis from the skew part,
//! `n = (R₃₂ − R₂₃, R₁₃ − R₃₁, R₂₁ − R₁₂)/(2 sin θ)`. (Dividing instead by
//! `s = 2 sin θ/θ`, which gives the rotation vector `θn` directly.) Both
//! fail at the ends: at `θ ≈ 0` the axis is undefined (we return +x, angle
//! 0, or the normalised skew part when it is not exactly zero); at `θ ≈ π`
//! the skew part vanishes and the axis is read from the symmetric part,
//! `(R + Rᵀ)/2 = cos θ·I + (1 − cos θ)·nnᵀ`, using its largest diagonal
//! column for stability, with the sign from the skew part.
//!
//! **Euler angles**: `Qx = [cos(a/2), (sin(a/2), 0, 0)]`, `Qy`,
//! `Qz` likewise, and the rotation is `Qx·Qy·Qz` (so `R = Rx·Ry·Rz`: `z` is
//! applied first to a vector).

use std::f64::consts::PI;

use glam::{DMat3, DQuat, DVec3, Mat3, Quat, Vec3};

/// Which of the two arcs between `p₀` and `p₁` (and `p₀` and `−p₁`) to take.
///
/// ```
/// use glam::Quat;
/// use doodle_curves::{SlerpPath, rotation::slerp};
/// let a = Quat::IDENTITY;
/// let b = -Quat::from_rotation_z(0.5); // the same rotation, other sign
/// let short = slerp(a, b, 0.5, SlerpPath::Shortest);
/// assert!(short.angle_between(Quat::from_rotation_z(0.25)) < 1e-5);
/// let long = slerp(a, b, 0.5, SlerpPath::AsGiven); // the long way: 180° - 0.25 rad
/// assert!((long.angle_between(a) - (std::f32::consts::PI - 0.25)).abs() < 1e-4);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SlerpPath {
    /// Flip `p₁` to `−p₁` when `p₀·p₁ < 0`: the rotation of at most 180°.
    #[default]
    Shortest,
    /// Interpolate the quaternions as given: the long way when `p₀·p₁ < 0`
    /// (a rotation of more than 180°, e.g. most of a flip).
    AsGiven,
}

fn orient(a: Quat, b: Quat, path: SlerpPath) -> Quat {
    if path == SlerpPath::Shortest && a.dot(b) < 0.0 {
        -b
    } else {
        b
    }
}

/// Spherical linear interpolation (Shoemake 1985) of unit quaternions;
/// the result is unit length and moves at constant angular speed.
/// `t` is not clamped (extrapolation follows the same great circle).
///
/// ```
/// use glam::Quat;
/// use doodle_curves::{SlerpPath, rotation::slerp};
/// let q = slerp(Quat::IDENTITY, Quat::from_rotation_x(1.0), 0.25, SlerpPath::Shortest);
/// assert!(q.angle_between(Quat::from_rotation_x(0.25)) < 1e-6);
/// ```
pub fn slerp(a: Quat, b: Quat, t: f32, path: SlerpPath) -> Quat {
    let b = orient(a, b, path);
    let (da, db) = (a.as_dquat(), b.as_dquat());
    let t = t as f64;
    let diff = (db - da).length();
    let sum = (db + da).length();
    let omega = 2.0 * diff.atan2(sum);
    let q = if omega < 1e-6 {
        // sin x / sin Ω → x / Ω: the chord and the arc agree to 1e-12.
        da * (1.0 - t) + db * t
    } else if PI - omega < 1e-6 {
        // Antipodal as given: every great circle joins them; take the one
        // through a quaternion orthogonal to p₀.
        let p = DQuat::from_xyzw(-da.y, da.x, -da.w, da.z);
        da * (PI * t).cos() + p * (PI * t).sin()
    } else {
        let s = omega.sin();
        da * (((1.0 - t) * omega).sin() / s) + db * ((t * omega).sin() / s)
    };
    q.normalize().as_quat()
}

/// How a rotation moves from `p₀` to `p₁` as `t` goes from 0 to 1: the
/// one interface for rotation interpolation ([`Slerp`], [`Nlerp`]), so a
/// track or a panel picks one by value.
///
/// ```
/// use glam::Quat;
/// use doodle_curves::{Nlerp, RotationInterp, Slerp};
/// let (a, b) = (Quat::IDENTITY, Quat::from_rotation_z(1.0));
/// let s = Slerp::default().interpolate(a, b, 0.5);
/// let n = Nlerp::default().interpolate(a, b, 0.5);
/// assert!(s.angle_between(n) < 1e-6); // they agree at ½, by symmetry
/// ```
pub trait RotationInterp {
    /// The rotation a fraction `t` of the way from `a` to `b`.
    fn interpolate(&self, a: Quat, b: Quat, t: f32) -> Quat;
}

/// Spherical linear interpolation ([`slerp`]): constant angular speed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Slerp(pub SlerpPath);

/// Normalised linear interpolation ([`nlerp`]): the same path as slerp,
/// cheaper, faster in the middle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Nlerp(pub SlerpPath);

impl RotationInterp for Slerp {
    #[inline]
    fn interpolate(&self, a: Quat, b: Quat, t: f32) -> Quat {
        slerp(a, b, t, self.0)
    }
}

impl RotationInterp for Nlerp {
    #[inline]
    fn interpolate(&self, a: Quat, b: Quat, t: f32) -> Quat {
        nlerp(a, b, t, self.0)
    }
}

/// Normalised linear interpolation: `(1 − t)p₀ + t·p₁`, normalised. Cheaper
/// than slerp, the same path, but not constant speed (fast in the middle).
/// At `t = ½` of antipodal quaternions taken as given the sum is zero; the
/// result is then `p₀`.
///
/// ```
/// use glam::Quat;
/// use doodle_curves::{SlerpPath, rotation::nlerp};
/// let q = nlerp(Quat::IDENTITY, Quat::from_rotation_y(1.0), 0.5, SlerpPath::Shortest);
/// assert!(q.angle_between(Quat::from_rotation_y(0.5)) < 1e-6);
/// ```
pub fn nlerp(a: Quat, b: Quat, t: f32, path: SlerpPath) -> Quat {
    let b = orient(a, b, path);
    let q = a * (1.0 - t) + b * t;
    let len = q.length();
    if len > 1e-6 { q * (1.0 / len) } else { a }
}

/// A rotation as a unit axis and an angle in `[0, π]`.
///
/// ```
/// use glam::{Mat3, Vec3};
/// use doodle_curves::AxisAngle;
/// let r = Mat3::from_axis_angle(Vec3::new(0.0, 0.6, 0.8), 3.0);
/// let aa = AxisAngle::from_matrix(&r);
/// assert!((aa.angle - 3.0).abs() < 1e-5);
/// assert!((aa.axis - Vec3::new(0.0, 0.6, 0.8)).length() < 1e-4);
/// // θ = π exactly: the skew part is zero, the symmetric part gives the axis.
/// let half_turn = AxisAngle::from_matrix(&Mat3::from_rotation_y(std::f32::consts::PI));
/// assert!((half_turn.axis.y.abs() - 1.0).abs() < 1e-6);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisAngle {
    /// Unit axis.
    pub axis: Vec3,
    /// Angle in radians, `[0, π]`.
    pub angle: f32,
}

/// Below this angle the skew part's direction is noise (f64 rounding of a
/// unit matrix is ~1e-16, so 1e-7 rad keeps the axis to ~1e-9).
const SMALL_ANGLE: f64 = 1e-7;
/// Within this of π the skew part is too small; use the symmetric part.
const NEAR_PI: f64 = 1e-3;

impl AxisAngle {
    /// Axis and angle of a rotation matrix (`docs/curves.md`, Rotations, with the
    /// θ ≈ 0 and θ ≈ π cases handled; see the module docs). Computed in
    /// f64.
    pub fn from_matrix(m: &Mat3) -> Self {
        Self::from_dmatrix(&m.as_dmat3())
    }

    /// As [`from_matrix`](Self::from_matrix), for an f64 matrix.
    pub fn from_dmatrix(m: &DMat3) -> Self {
        // r(i, j) is R_{i+1, j+1} of the formula: row i, column j.
        let r = |i: usize, j: usize| m.col(j)[i];
        let trace = r(0, 0) + r(1, 1) + r(2, 2);
        let cos = ((trace - 1.0) * 0.5).clamp(-1.0, 1.0);
        let skew = DVec3::new(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
        // 2 sin θ = |skew|: atan2 keeps θ accurate at both ends.
        let angle = skew.length().atan2(2.0 * cos);
        let axis = if angle < SMALL_ANGLE {
            skew.try_normalize().unwrap_or(DVec3::X)
        } else if PI - angle > NEAR_PI {
            skew / (2.0 * angle.sin())
        } else {
            let sym = |i: usize, j: usize| 0.5 * (r(i, j) + r(j, i));
            let k = (0..3)
                .max_by(|&a, &b| sym(a, a).total_cmp(&sym(b, b)))
                .unwrap_or(0);
            let col = DVec3::new(sym(0, k), sym(1, k), sym(2, k)) - unit(k) * cos;
            let n = col.try_normalize().unwrap_or(DVec3::X);
            if n.dot(skew) < 0.0 { -n } else { n }
        };
        Self {
            axis: axis.normalize().as_vec3(),
            angle: angle as f32,
        }
    }

    /// The rotation vector `θ·n` = `(n_x, n_y, n_z)`.
    pub fn rotation_vector(&self) -> Vec3 {
        self.axis * self.angle
    }

    /// The same rotation as a quaternion.
    pub fn to_quat(&self) -> Quat {
        Quat::from_axis_angle(self.axis, self.angle)
    }
}

fn unit(k: usize) -> DVec3 {
    match k {
        0 => DVec3::X,
        1 => DVec3::Y,
        _ => DVec3::Z,
    }
}

/// Matrix interpolation (`docs/curves.md`, Rotations): `R = R₁ᵀR₂`, its axis and angle, then
/// `R₁·Rot(n, tθ)`.
///
/// ```
/// use glam::Mat3;
/// use doodle_curves::rotation::interpolate_matrices;
/// let m = interpolate_matrices(&Mat3::IDENTITY, &Mat3::from_rotation_z(1.0), 0.5);
/// assert!(m.abs_diff_eq(Mat3::from_rotation_z(0.5), 1e-6));
/// ```
pub fn interpolate_matrices(r1: &Mat3, r2: &Mat3, t: f32) -> Mat3 {
    let rel = AxisAngle::from_matrix(&(r1.transpose() * *r2));
    *r1 * Mat3::from_axis_angle(rel.axis, rel.angle * t)
}

/// `Qx(a)·Qy(b)·Qz(c)` (Euler angles, radians; `docs/curves.md`).
///
/// ```
/// use glam::{EulerRot, Quat};
/// use doodle_curves::rotation::{euler_from_quat, quat_from_euler};
/// let q = quat_from_euler(0.1, 0.2, 0.3);
/// assert!(q.angle_between(Quat::from_euler(EulerRot::XYZ, 0.1, 0.2, 0.3)) < 1e-6);
/// let (a, b, c) = euler_from_quat(q);
/// assert!((a - 0.1).abs() < 1e-6 && (b - 0.2).abs() < 1e-6 && (c - 0.3).abs() < 1e-6);
/// ```
pub fn quat_from_euler(a: f32, b: f32, c: f32) -> Quat {
    Quat::from_rotation_x(a) * Quat::from_rotation_y(b) * Quat::from_rotation_z(c)
}

/// Inverse of [`quat_from_euler`]: `(a, b, c)` with `b ∈ [−π/2, π/2]`.
/// From `R = Rx·Ry·Rz`: `sin b = R₁₃`, `a = atan2(−R₂₃, R₃₃)`,
/// `c = atan2(−R₁₂, R₁₁)`; in gimbal lock (`|sin b| ≈ 1`) only `a ± c` is
/// defined, and we set `c = 0`, `a = atan2(R₃₂, R₂₂)`.
pub fn euler_from_quat(q: Quat) -> (f32, f32, f32) {
    let q = q.as_dquat().normalize();
    let (x, y, z, w) = (q.x, q.y, q.z, q.w);
    let r02 = 2.0 * (x * z + w * y);
    let b = r02.clamp(-1.0, 1.0).asin();
    if r02.abs() > 1.0 - 1e-12 {
        let r21 = 2.0 * (y * z + w * x);
        let r11 = 1.0 - 2.0 * (x * x + z * z);
        return (r21.atan2(r11) as f32, b as f32, 0.0);
    }
    let r12 = 2.0 * (y * z - w * x);
    let r22 = 1.0 - 2.0 * (x * x + y * y);
    let r01 = 2.0 * (x * y - w * z);
    let r00 = 1.0 - 2.0 * (y * y + z * z);
    ((-r12).atan2(r22) as f32, b as f32, (-r01).atan2(r00) as f32)
}
