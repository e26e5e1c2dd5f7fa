//! Skinning maths on the CPU: planar rigid transforms as unit dual
//! quaternions, and the same blend the vertex shader does
//! (`shaders/skin.wgsl`), so tests and export can skin a vertex without a
//! GPU.
//!
//! # Dual-quaternion skinning
//!
//! Kavan, Collins, Žára and O'Sullivan, *Skinning with Dual Quaternions*
//! (I3D 2007). A rigid transform (rotation quaternion r, translation t) is
//! the unit dual quaternion
//!
//! ```text
//! q = r + ε d,   d = ½ t r      (t as the pure quaternion (t, 0))
//! ```
//!
//! A vertex bound to bones i with weights wᵢ is moved by the normalised
//! blend (Dual quaternion Linear Blending, DLB):
//!
//! ```text
//! b = Σ wᵢ sᵢ qᵢ,    sᵢ = sign(r₀ · rᵢ)    (q and −q are the same transform:
//!                                            take the one on r₀'s side)
//! q̂ = b / ‖b.r‖
//! p' = r̂ p r̂* + 2 d̂ r̂*                     (rotate, then translate)
//! ```
//!
//! The blend of two rotations is a rotation, so a bent elbow keeps its
//! width; linear blend skinning (blend the moved points, `Σ wᵢ Mᵢ p`)
//! shrinks it toward the chord ("candy-wrapper" in 3D, a pinched elbow in
//! 2D). [`Skinning`] switches between the two.
//!
//! # Planar transforms
//!
//! A [`Rigid2`] with angle θ is a rotation about +z (into a y-down
//! screen, see [`crate::rig`]): `r = (0, 0, sin θ/2, cos θ/2)` in
//! (x, y, z, w) order. Then `d = ½ (tx cos θ/2 + ty sin θ/2,
//! ty cos θ/2 − tx sin θ/2, 0, 0)`: only r.z, r.w, d.x, d.y are non-zero,
//! and blends keep that shape. The shader does the general 3D maths
//! anyway, so it reads like the paper.

use super::rig::Rigid2;
pub use doodle_curves::DualQuat;
use glam::{Quat, Vec2};

/// How vertices bound to two bones are blended.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Skinning {
    /// Dual-quaternion skinning (Kavan et al. 2007): keeps volume at a bent
    /// joint.
    #[default]
    Dqs,
    /// Linear blend skinning: the weighted mean of the bones' moved points.
    Lbs,
}

impl Skinning {
    /// The value the shader switches on (`params.y` of a draw).
    pub fn shader_mode(self) -> f32 {
        match self {
            Skinning::Dqs => 0.0,
            Skinning::Lbs => 1.0,
        }
    }
}

impl Rigid2 {
    /// The unit dual quaternion of this planar rigid transform (module
    /// docs): the curves library's own [`DualQuat`], rotation about +z.
    pub fn dual_quat(&self) -> DualQuat {
        DualQuat::from_rotation_translation(
            Quat::from_rotation_z(self.angle),
            self.translation.extend(0.0),
        )
    }
}

/// The layout of one bone in the shader's bone array: real (x, y, z, w)
/// then dual (x, y, z, w).
pub fn gpu_layout(q: &DualQuat) -> [f32; 8] {
    let (r, d) = (q.real, q.dual);
    [r.x, r.y, r.z, r.w, d.x, d.y, d.z, d.w]
}

/// Kavan's DLB of two bones, as the shader does it: the library's
/// [`DualQuat::blend`] (sign fix toward the first, weighted sum,
/// normalised); a zero blend (weights cancelling) falls back to the first
/// bone.
pub fn blend2(a: &DualQuat, b: &DualQuat, wa: f32, wb: f32) -> DualQuat {
    DualQuat::blend(&[(wa, *a), (wb, *b)]).unwrap_or(*a)
}

/// Skins one vertex, as `shaders/skin.wgsl` does: `bones` index
/// `transforms` (the skinning transforms `pose ∘ rest⁻¹` as dual
/// quaternions); an index past the end counts as the identity.
pub fn skin_point(
    skinning: Skinning,
    transforms: &[DualQuat],
    bones: [u32; 2],
    weights: [f32; 2],
    p: Vec2,
) -> Vec2 {
    let get = |i: u32| {
        transforms
            .get(i as usize)
            .copied()
            .unwrap_or(DualQuat::IDENTITY)
    };
    let (a, b) = (get(bones[0]), get(bones[1]));
    let moved = |q: &DualQuat| q.transform_point(p.extend(0.0)).truncate();
    match skinning {
        Skinning::Dqs => moved(&blend2(&a, &b, weights[0], weights[1])),
        Skinning::Lbs => moved(&a) * weights[0] + moved(&b) * weights[1],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::{FRAC_PI_2, PI};

    #[test]
    fn dual_quat_moves_like_the_rigid_transform() {
        for &(angle, tx, ty) in &[(0.0, 0.0, 0.0), (0.9, 12.0, -7.0), (-2.5, 300.0, 40.0)] {
            let m = Rigid2::new(angle, Vec2::new(tx, ty));
            let q = m.dual_quat();
            for p in [Vec2::ZERO, Vec2::new(5.0, 9.0), Vec2::new(-40.0, 2.0)] {
                let moved = q.transform_point(p.extend(0.0)).truncate();
                assert!((moved - m.apply(p)).length() < 1e-3);
            }
            // Planar shape: only r.z, r.w, d.x, d.y.
            let g = gpu_layout(&q);
            assert_eq!([g[0], g[1], g[6], g[7]], [0.0; 4]);
        }
    }

    #[test]
    fn sign_fix_takes_the_short_way() {
        // 170° and −170° are 20° apart; without the sign fix the blend goes
        // through 0° the long way round.
        let a = Rigid2::new(170f32.to_radians(), Vec2::ZERO).dual_quat();
        let b = Rigid2::new((-170f32).to_radians() + 2.0 * PI, Vec2::ZERO).dual_quat();
        let b_neg = DualQuat {
            real: -b.real,
            dual: -b.dual,
        };
        let m = blend2(&a, &b_neg, 0.5, 0.5);
        let x = m.transform_point(glam::Vec3::X).truncate();
        assert!((x - Vec2::new(-1.0, 0.0)).length() < 1e-3, "{x:?}");
    }

    #[test]
    fn dqs_keeps_the_elbow_wide_where_lbs_pinches_it() {
        // Elbow at the origin; upper bone fixed, lower turned 120°. A point
        // 10 px off the axis right at the joint, half to each bone.
        let upper = DualQuat::IDENTITY;
        let lower = Rigid2::new(2.0 * PI / 3.0, Vec2::ZERO).dual_quat();
        let p = Vec2::new(0.0, 10.0);
        let dqs = skin_point(Skinning::Dqs, &[upper, lower], [0, 1], [0.5, 0.5], p);
        let lbs = skin_point(Skinning::Lbs, &[upper, lower], [0, 1], [0.5, 0.5], p);
        assert!((dqs.length() - 10.0).abs() < 1e-3, "DQS keeps the radius");
        assert!(
            lbs.length() < 5.5,
            "LBS pulls it in toward the joint: {lbs:?}"
        );
    }

    #[test]
    fn blend_of_equal_bones_is_that_bone() {
        let m = Rigid2::new(FRAC_PI_2, Vec2::new(3.0, 4.0));
        let q = m.dual_quat();
        let p = Vec2::new(2.0, 1.0);
        for s in [Skinning::Dqs, Skinning::Lbs] {
            let out = skin_point(s, &[q], [0, 0], [0.3, 0.7], p);
            assert!((out - m.apply(p)).length() < 1e-4);
        }
        // Out of range bones are the identity.
        assert_eq!(skin_point(Skinning::Dqs, &[], [4, 9], [1.0, 0.0], p), p);
    }
}
