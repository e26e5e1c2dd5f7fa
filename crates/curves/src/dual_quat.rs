//! Dual quaternions for rigid transforms, with screw interpolation (ScLERP)
//! and dual-quaternion linear blending (DLB) for skinning: L. Kavan,
//! S. Collins, J. Žára, C. O'Sullivan, *Skinning with dual quaternions*,
//! I3D 2007 (and their TCD tech report *Dual quaternions for rigid
//! transformation blending*, 2006, for the screw formulas).
//!
//! `q̂ = q_r + ε·q_d` with `ε² = 0`. A rotation `r` followed by a
//! translation `t` is `q_r = r`, `q_d = ½·(0, t)·r`; back, `t = 2·q_d·q_r*`.
//! Any unit `q̂` is a screw motion: rotation `θ` about a line with direction
//! `l` and moment `m`, and slide `d` along it:
//!
//! ```text
//! q̂ = (cos θ/2, l·sin θ/2) + ε·(−d/2·sin θ/2, m·sin θ/2 + l·d/2·cos θ/2)
//! ```
//!
//! so `q̂ᵗ` is the same with `tθ`, `td`. **ScLERP** is
//! `q̂₀·(q̂₀*·q̂₁)ᵗ`: constant speed along the screw, the rigid analogue of
//! slerp. **DLB** is `Σwᵢq̂ᵢ / ‖Σwᵢq̂ᵢ‖` with every `q̂ᵢ` first flipped into
//! the hemisphere of the first (`q̂` and `−q̂` are the same transform): a
//! rigid blend, so skinned joints keep their volume (no "candy wrapper"
//! collapse of linear blend skinning).

use std::ops::Mul;

use glam::{Mat4, Quat, Vec3};
use serde::{Deserialize, Serialize};

use super::CurveError;
use super::rotation::SlerpPath;

/// A unit dual quaternion: a rigid transform.
///
/// ```
/// use glam::{Quat, Vec3};
/// use doodle_curves::DualQuat;
/// let r = Quat::from_rotation_z(std::f32::consts::FRAC_PI_2);
/// let t = Vec3::new(1.0, 2.0, 3.0);
/// let dq = DualQuat::from_rotation_translation(r, t);
/// assert!((dq.transform_point(Vec3::X) - Vec3::new(1.0, 3.0, 3.0)).length() < 1e-6);
/// let (r2, t2) = dq.to_rotation_translation();
/// assert!(r2.abs_diff_eq(r, 1e-6) && (t2 - t).length() < 1e-6);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DualQuat {
    /// Rotation part `q_r`.
    pub real: Quat,
    /// Translation part `q_d = ½·(0, t)·q_r`.
    pub dual: Quat,
}

const ZERO_Q: Quat = Quat::from_xyzw(0.0, 0.0, 0.0, 0.0);

impl DualQuat {
    /// The identity transform.
    pub const IDENTITY: Self = Self {
        real: Quat::IDENTITY,
        dual: ZERO_Q,
    };

    /// Rotation `r` (unit) then translation `t`.
    pub fn from_rotation_translation(r: Quat, t: Vec3) -> Self {
        Self {
            real: r,
            dual: Quat::from_xyzw(t.x, t.y, t.z, 0.0) * r * 0.5,
        }
    }

    /// A pure translation.
    pub fn from_translation(t: Vec3) -> Self {
        Self::from_rotation_translation(Quat::IDENTITY, t)
    }

    /// The rotation.
    pub fn rotation(&self) -> Quat {
        self.real
    }

    /// The translation `2·q_d·q_r*`.
    pub fn translation(&self) -> Vec3 {
        let t = self.dual * self.real.conjugate();
        Vec3::new(t.x, t.y, t.z) * 2.0
    }

    /// `(rotation, translation)`.
    pub fn to_rotation_translation(&self) -> (Quat, Vec3) {
        (self.real, self.translation())
    }

    /// The rigid part of a matrix (rotation and translation; scale and
    /// shear are discarded).
    pub fn from_mat4(m: &Mat4) -> Self {
        let (_, r, t) = m.to_scale_rotation_translation();
        Self::from_rotation_translation(r, t)
    }

    /// As a 4×4 matrix.
    pub fn to_mat4(&self) -> Mat4 {
        Mat4::from_rotation_translation(self.real, self.translation())
    }

    /// Conjugate `q_r* + ε·q_d*`: the inverse of a unit dual quaternion.
    pub fn conjugate(&self) -> Self {
        Self {
            real: self.real.conjugate(),
            dual: self.dual.conjugate(),
        }
    }

    /// Applies the transform to a point: `r·p·r* + t`.
    pub fn transform_point(&self, p: Vec3) -> Vec3 {
        self.real * p + self.translation()
    }

    /// Scales to unit length and removes the dual part along the real one,
    /// so the result is an exact rigid transform. Errors on a zero real
    /// part (no rotation can be recovered).
    pub fn normalize(&self) -> Result<Self, CurveError> {
        let n = self.real.length();
        if !n.is_finite() || n <= 1e-12 {
            return Err(CurveError::ZeroRealPart);
        }
        let real = self.real * (1.0 / n);
        let dual = self.dual * (1.0 / n);
        Ok(Self {
            real,
            dual: dual - real * real.dot(dual),
        })
    }

    /// Screw parameters `(θ, d, l, m)` of a unit dual quaternion; `None`
    /// when it has no rotation (a pure translation: no axis).
    fn screw(&self) -> Option<(f32, f32, Vec3, Vec3)> {
        let v = Vec3::new(self.real.x, self.real.y, self.real.z);
        let s = v.length();
        if s < 1e-6 {
            return None;
        }
        let theta = 2.0 * s.atan2(self.real.w);
        let l = v / s;
        let d = -2.0 * self.dual.w / s;
        let e = Vec3::new(self.dual.x, self.dual.y, self.dual.z);
        let m = (e - l * (d * 0.5 * self.real.w)) / s;
        Some((theta, d, l, m))
    }

    /// `q̂ᵗ`: the screw motion scaled to a fraction `t` of its angle and
    /// slide.
    pub fn powf(&self, t: f32) -> Self {
        match self.screw() {
            None => {
                // No rotation: real = ±1, translation scales linearly.
                let sign = if self.real.w < 0.0 { -1.0 } else { 1.0 };
                Self::from_translation(self.translation() * sign * t)
            }
            Some((theta, d, l, m)) => {
                let (ht, hd) = (0.5 * t * theta, 0.5 * t * d);
                let (s, c) = ht.sin_cos();
                let e = m * s + l * (hd * c);
                Self {
                    real: Quat::from_xyzw(l.x * s, l.y * s, l.z * s, c),
                    dual: Quat::from_xyzw(e.x, e.y, e.z, -hd * s),
                }
            }
        }
    }

    /// Screw linear interpolation (Kavan et al.): `q̂₀·(q̂₀*·q̂₁)ᵗ`, the
    /// rigid motion of constant screw speed from `self` (t = 0) to `other`
    /// (t = 1); `path` chooses between `q̂₁` and `−q̂₁` as for slerp.
    ///
    /// ```
    /// use glam::{Quat, Vec3};
    /// use doodle_curves::{DualQuat, SlerpPath};
    /// let a = DualQuat::IDENTITY;
    /// let b = DualQuat::from_rotation_translation(Quat::from_rotation_z(1.0), Vec3::new(0.0, 0.0, 2.0));
    /// let mid = a.sclerp(&b, 0.5, SlerpPath::Shortest);
    /// // A screw about z: half the turn, half the slide.
    /// assert!(mid.rotation().angle_between(Quat::from_rotation_z(0.5)) < 1e-5);
    /// assert!((mid.translation() - Vec3::new(0.0, 0.0, 1.0)).length() < 1e-5);
    /// ```
    pub fn sclerp(&self, other: &Self, t: f32, path: SlerpPath) -> Self {
        let other = if path == SlerpPath::Shortest && self.real.dot(other.real) < 0.0 {
            other.neg()
        } else {
            *other
        };
        *self * (self.conjugate() * other).powf(t)
    }

    fn neg(&self) -> Self {
        Self {
            real: -self.real,
            dual: -self.dual,
        }
    }

    /// Dual-quaternion linear blending (Kavan et al. 2007, DLB):
    /// `Σwᵢq̂ᵢ / ‖Σwᵢq̂ᵢ‖`, each `q̂ᵢ` sign-aligned with the first. Errors
    /// when there is nothing to blend or the weighted sum has no real part.
    ///
    /// ```
    /// use glam::{Quat, Vec3};
    /// use doodle_curves::DualQuat;
    /// let a = DualQuat::from_rotation_translation(Quat::from_rotation_z(0.0), Vec3::ZERO);
    /// let b = DualQuat::from_rotation_translation(Quat::from_rotation_z(1.0), Vec3::ZERO);
    /// let m = DualQuat::blend(&[(0.5, a), (0.5, b)])?;
    /// assert!(m.rotation().angle_between(Quat::from_rotation_z(0.5)) < 1e-5);
    /// # Ok::<(), doodle_curves::CurveError>(())
    /// ```
    pub fn blend(items: &[(f32, DualQuat)]) -> Result<Self, CurveError> {
        let Some(&(_, pivot)) = items.first() else {
            return Err(CurveError::TooFewPoints { needed: 1, got: 0 });
        };
        let mut sum = Self {
            real: ZERO_Q,
            dual: ZERO_Q,
        };
        for &(w, q) in items {
            let w = if pivot.real.dot(q.real) < 0.0 { -w } else { w };
            sum.real += q.real * w;
            sum.dual += q.dual * w;
        }
        sum.normalize()
    }
}

impl Mul for DualQuat {
    type Output = Self;
    /// Composition: `(a·b)` applies `b` first, then `a`.
    fn mul(self, b: Self) -> Self {
        Self {
            real: self.real * b.real,
            dual: self.real * b.dual + self.dual * b.real,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn composition_matches_points() {
        let a = DualQuat::from_rotation_translation(
            Quat::from_rotation_x(0.7),
            Vec3::new(1.0, 0.0, 2.0),
        );
        let b = DualQuat::from_rotation_translation(
            Quat::from_rotation_y(-0.4),
            Vec3::new(0.0, 3.0, 0.0),
        );
        let p = Vec3::new(0.3, -1.0, 2.0);
        let ab = (a * b).transform_point(p);
        assert!((ab - a.transform_point(b.transform_point(p))).length() < 1e-5);
    }

    #[test]
    fn sclerp_ends() {
        let a = DualQuat::from_rotation_translation(
            Quat::from_rotation_x(0.7),
            Vec3::new(1.0, 0.0, 2.0),
        );
        let b = DualQuat::from_rotation_translation(
            Quat::from_rotation_y(2.4),
            Vec3::new(0.0, 3.0, 0.0),
        );
        let e = a.sclerp(&b, 1.0, SlerpPath::Shortest);
        assert!(e.rotation().angle_between(b.rotation()) < 1e-4);
        assert!((e.translation() - b.translation()).length() < 1e-4);
        let pure = DualQuat::from_translation(Vec3::X).powf(0.5);
        assert!((pure.translation() - Vec3::X * 0.5).length() < 1e-6);
    }

    #[test]
    fn blend_rejects_nothing() {
        assert!(DualQuat::blend(&[]).is_err());
        assert!(DualQuat::blend(&[(0.0, DualQuat::IDENTITY)]).is_err());
    }
}
