//! The renderer's own picture of a character: bones with rest frames,
//! strokes bound to bones, and poses.
//!
//! These types are deliberately small and free of the `character` and
//! `synth` stages: whoever holds a skeleton and a clip fills them in (see
//! [`Rig`] and [`RigPose::from_turns`]).
//!
//! # Coordinates and the sign of an angle
//!
//! Everything is in canvas pixels with the origin top left and **y down**, as
//! the sketch is. Take the third axis z = x × y so that (x, y, z) is
//! right-handed: in a y-down canvas z points *into* the screen. A
//! [`Rigid2`] angle θ is a rotation about that +z axis: positive θ turns +x
//! toward +y, which on screen is **clockwise**. An angle measured the y-up
//! way (counter-clockwise on screen, about the axis out of the screen, as
//! `docs/skeleton.md` speaks of joints) is −θ here.

use glam::Vec2;

/// The most bones a rig may have: the size of the per-draw bone array in
/// `shaders/skin.wgsl`. The skeleton of `docs/skeleton.md` has 12.
pub const MAX_BONES: usize = 32;

/// A planar rigid transform: rotate by `angle` about the origin, then
/// translate.
///
/// `p ↦ R(θ) p + t`, with `R(θ) = [cos θ  −sin θ; sin θ  cos θ]` in canvas
/// coordinates (y down), so θ > 0 is clockwise on screen (module docs).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Rigid2 {
    /// Radians; any value (a flip may carry 2π).
    pub angle: f32,
    /// Canvas pixels.
    pub translation: Vec2,
}

impl Rigid2 {
    /// The transform that changes nothing.
    pub const IDENTITY: Rigid2 = Rigid2 {
        angle: 0.0,
        translation: Vec2::ZERO,
    };

    pub const fn new(angle: f32, translation: Vec2) -> Self {
        Rigid2 { angle, translation }
    }

    /// A pure translation.
    pub const fn from_translation(translation: Vec2) -> Self {
        Rigid2 {
            angle: 0.0,
            translation,
        }
    }

    /// A rotation by `angle` about the point `centre`.
    pub fn rotation_about(angle: f32, centre: Vec2) -> Self {
        // c + R (p − c) = R p + (c − R c)
        Rigid2::new(angle, centre - Vec2::from_angle(angle).rotate(centre))
    }

    /// The frame of a bone from joint `from` to joint `to`: origin at
    /// `from`, +x along the bone. A bone of zero length points along +x.
    pub fn bone_frame(from: Vec2, to: Vec2) -> Self {
        let d = to - from;
        let angle = if d.length_squared() > 0.0 {
            d.y.atan2(d.x)
        } else {
            0.0
        };
        Rigid2::new(angle, from)
    }

    /// `R p + t`.
    pub fn apply(&self, p: Vec2) -> Vec2 {
        Vec2::from_angle(self.angle).rotate(p) + self.translation
    }

    /// The inverse: `p ↦ R(−θ)(p − t)`.
    pub fn inverse(&self) -> Self {
        Rigid2::new(
            -self.angle,
            -Vec2::from_angle(-self.angle).rotate(self.translation),
        )
    }

    /// `self ∘ inner`: apply `inner` first, then `self`.
    ///
    /// `R_a (R_b p + t_b) + t_a = R(θ_a + θ_b) p + (R_a t_b + t_a)`.
    pub fn then_after(&self, inner: &Rigid2) -> Self {
        Rigid2::new(self.angle + inner.angle, self.apply(inner.translation))
    }

    /// Whether both angle and translation are finite numbers.
    pub fn is_finite(&self) -> bool {
        self.angle.is_finite() && self.translation.is_finite()
    }
}

impl std::ops::Mul for Rigid2 {
    type Output = Rigid2;

    /// `a * b` is `a ∘ b` (apply `b` first), as with matrices.
    fn mul(self, rhs: Rigid2) -> Rigid2 {
        self.then_after(&rhs)
    }
}

/// The layer a stroke is drawn in, by the side of the body it is on (seen
/// from the side; `character::Side` names the limb, this the drawing order).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Layer {
    /// The limb nearer the viewer (the drawn one).
    Near,
    /// The limb behind the body: drawn first, in a lighter shade.
    Far,
    /// Head and torso.
    Center,
}

/// What a stroke is; it sets the pen width.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StrokeKind {
    /// One of the seven drawn links (or a far-side copy of one).
    Link,
    /// Hair, a hat, a nose: drawn a little thinner.
    Detail,
}

/// One bone: its name, parent, and its frame at rest.
#[derive(Clone, Debug, PartialEq)]
pub struct RigBone {
    /// As in `docs/skeleton.md` (`torso`, `near_lower_arm`, …); only for
    /// messages and export.
    pub name: String,
    /// Index of the parent bone; `None` for the root. A parent must come
    /// before its children in [`Rig::bones`].
    pub parent: Option<usize>,
    /// Bone frame → canvas at rest: origin at the bone's proximal joint
    /// (the one it turns about, e.g. the shoulder for an upper arm), +x
    /// toward its distal joint. [`Rigid2::bone_frame`] makes one from two
    /// joints.
    pub rest: Rigid2,
}

/// One stroke as drawn, bound to a bone.
#[derive(Clone, Debug, PartialEq)]
pub struct RigStroke {
    /// Canvas pixels, in the rest pose (as drawn, or as placed).
    pub points: Vec<Vec2>,
    /// Index into [`Rig::bones`].
    pub bone: usize,
    pub layer: Layer,
    pub kind: StrokeKind,
}

/// A character for the renderer.
///
/// Built from the `character` stage's skeleton like this (one bone per row
/// of `docs/skeleton.md`, parents first):
///
/// ```text
/// bones[i] = RigBone { name, parent, rest: Rigid2::bone_frame(from_joint, to_joint) }
/// strokes: each link stroke bound to its bone (Layer::Near for the drawn
///   arm and leg, Layer::Center for head and torso), and a copy of each arm
///   and leg stroke bound to the far_* bone with Layer::Far; details bound
///   to their link's bone with StrokeKind::Detail.
/// ```
///
/// Strokes are tessellated once ([`crate::Mesh::from_rig`]); a
/// vertex near a joint where exactly one bone continues (elbow, knee,
/// ankle, neck) is shared between the two bones, so the stroke bends
/// smoothly there. Where several bones start at one point of their parent
/// (both hips, both shoulders) nothing blends: the torso's stroke cannot
/// know which limb to follow.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Rig {
    pub bones: Vec<RigBone>,
    pub strokes: Vec<RigStroke>,
}

/// What is wrong with a rig or a pose.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RigError {
    #[error("the rig has no bones")]
    NoBones,
    #[error("the rig has {0} bones; the renderer takes at most {MAX_BONES}")]
    TooManyBones(usize),
    #[error("bone {bone} (\"{name}\") names parent {parent}, which does not come before it")]
    ParentNotBefore {
        bone: usize,
        name: String,
        parent: usize,
    },
    #[error("bone {bone} (\"{name}\") has a rest frame that is not finite")]
    RestNotFinite { bone: usize, name: String },
    #[error("stroke {stroke} is bound to bone {bone}, but the rig has {bones} bones")]
    StrokeBone {
        stroke: usize,
        bone: usize,
        bones: usize,
    },
    #[error("{got} joint turns given for a rig of {bones} bones")]
    TurnCount { got: usize, bones: usize },
}

impl Rig {
    /// Checks what the renderer relies on: 1 to [`MAX_BONES`] bones,
    /// parents before children, finite rest frames, strokes bound to bones
    /// that exist. Non-finite stroke points are no error: the mesh skips
    /// them.
    pub fn validate(&self) -> Result<(), RigError> {
        if self.bones.is_empty() {
            return Err(RigError::NoBones);
        }
        if self.bones.len() > MAX_BONES {
            return Err(RigError::TooManyBones(self.bones.len()));
        }
        for (i, b) in self.bones.iter().enumerate() {
            if let Some(p) = b.parent
                && p >= i
            {
                return Err(RigError::ParentNotBefore {
                    bone: i,
                    name: b.name.clone(),
                    parent: p,
                });
            }
            if !b.rest.is_finite() {
                return Err(RigError::RestNotFinite {
                    bone: i,
                    name: b.name.clone(),
                });
            }
        }
        for (i, s) in self.strokes.iter().enumerate() {
            if s.bone >= self.bones.len() {
                return Err(RigError::StrokeBone {
                    stroke: i,
                    bone: s.bone,
                    bones: self.bones.len(),
                });
            }
        }
        Ok(())
    }

    /// The index of the bone called `name`.
    pub fn bone(&self, name: &str) -> Option<usize> {
        self.bones.iter().position(|b| b.name == name)
    }

    /// Bone `i`'s frame in its parent's frame at rest: `rest_parent⁻¹ ∘
    /// rest_i` (its rest frame in the canvas for a root). `None` past the
    /// last bone.
    pub fn rest_local(&self, i: usize) -> Option<Rigid2> {
        let bone = self.bones.get(i)?;
        Some(match bone.parent.and_then(|p| self.bones.get(p)) {
            Some(parent) => parent.rest.inverse() * bone.rest,
            None => bone.rest,
        })
    }
}

/// The character at one instant: each bone's frame → canvas.
///
/// Vertex skinning uses, for bone i, `pose[i] ∘ rest[i]⁻¹`: a point drawn at
/// rest goes into the bone's frame, then out with the bone's current frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RigPose {
    pub bones: Vec<Rigid2>,
}

impl RigPose {
    /// Every bone at rest.
    pub fn rest(rig: &Rig) -> RigPose {
        RigPose {
            bones: rig.bones.iter().map(|b| b.rest).collect(),
        }
    }

    /// Forward kinematics from the rest pose.
    ///
    /// `turns[i]` turns bone i about its proximal joint, relative to its
    /// rest angle to its parent (radians, clockwise on screen, as
    /// [`Rigid2`]); `moved` then moves the whole character rigidly in the
    /// canvas (e.g. a translation to where the clip puts the pelvis). For
    /// each bone, parents first:
    ///
    /// ```text
    /// world[root] = moved ∘ rest[root] ∘ Rot(turns[root])
    /// world[i]    = world[parent] ∘ rest_local[i] ∘ Rot(turns[i])
    /// ```
    ///
    /// All zeros and [`Rigid2::IDENTITY`] give [`RigPose::rest`].
    pub fn from_turns(rig: &Rig, moved: Rigid2, turns: &[f32]) -> Result<RigPose, RigError> {
        rig.validate()?;
        if turns.len() != rig.bones.len() {
            return Err(RigError::TurnCount {
                got: turns.len(),
                bones: rig.bones.len(),
            });
        }
        let mut world: Vec<Rigid2> = Vec::with_capacity(rig.bones.len());
        for (i, (bone, &turn)) in rig.bones.iter().zip(turns).enumerate() {
            let turn = Rigid2::new(turn, Vec2::ZERO);
            let frame = match bone.parent {
                // validate() has checked p < i, so world[p] exists.
                Some(p) => {
                    let local = rig.rest_local(i).unwrap_or(bone.rest);
                    world[p] * local * turn
                }
                None => moved * bone.rest * turn,
            };
            world.push(frame);
        }
        Ok(RigPose { bones: world })
    }

    /// The skinning transform of every bone, `pose[i] ∘ rest[i]⁻¹`, given
    /// the inverse rest frames. Bones past the shorter list are left out.
    pub fn skinning_transforms<'a>(
        &'a self,
        rest_inverse: &'a [Rigid2],
    ) -> impl Iterator<Item = Rigid2> + 'a {
        self.bones
            .iter()
            .zip(rest_inverse)
            .map(|(pose, inv)| *pose * *inv)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::FRAC_PI_2;

    fn close(a: Vec2, b: Vec2) -> bool {
        (a - b).length() < 1e-4
    }

    #[test]
    fn positive_angle_turns_x_toward_y_down() {
        // Clockwise on a y-down screen: +x goes to +y (down).
        let r = Rigid2::new(FRAC_PI_2, Vec2::ZERO);
        assert!(close(r.apply(Vec2::X), Vec2::Y));
    }

    #[test]
    fn compose_and_inverse() {
        let a = Rigid2::new(0.7, Vec2::new(3.0, -2.0));
        let b = Rigid2::new(-1.9, Vec2::new(10.0, 5.0));
        let p = Vec2::new(1.5, 4.0);
        assert!(close((a * b).apply(p), a.apply(b.apply(p))));
        assert!(close((a * a.inverse()).apply(p), p));
        assert!(close(a.inverse().apply(a.apply(p)), p));
    }

    #[test]
    fn rotation_about_keeps_centre() {
        let c = Vec2::new(40.0, 60.0);
        let r = Rigid2::rotation_about(1.1, c);
        assert!(close(r.apply(c), c));
        assert!(((r.apply(c + Vec2::X * 5.0) - c).length() - 5.0).abs() < 1e-4);
    }

    fn arm() -> Rig {
        let shoulder = Vec2::new(100.0, 100.0);
        let elbow = Vec2::new(140.0, 100.0);
        let wrist = Vec2::new(180.0, 100.0);
        Rig {
            bones: vec![
                RigBone {
                    name: "upper".into(),
                    parent: None,
                    rest: Rigid2::bone_frame(shoulder, elbow),
                },
                RigBone {
                    name: "lower".into(),
                    parent: Some(0),
                    rest: Rigid2::bone_frame(elbow, wrist),
                },
            ],
            strokes: vec![],
        }
    }

    #[test]
    fn turns_bend_at_the_joint() {
        let rig = arm();
        let rest = RigPose::from_turns(&rig, Rigid2::IDENTITY, &[0.0, 0.0]).unwrap();
        assert_eq!(rest.bones.len(), 2);
        for (a, b) in rest.bones.iter().zip(&RigPose::rest(&rig).bones) {
            assert!(close(a.translation, b.translation) && (a.angle - b.angle).abs() < 1e-6);
        }
        // Bend the elbow 90° clockwise: the wrist goes from (180,100) to (140,140).
        let bent = RigPose::from_turns(&rig, Rigid2::IDENTITY, &[0.0, FRAC_PI_2]).unwrap();
        let skin: Vec<Rigid2> = bent
            .skinning_transforms(&[rig.bones[0].rest.inverse(), rig.bones[1].rest.inverse()])
            .collect();
        assert!(close(
            skin[1].apply(Vec2::new(180.0, 100.0)),
            Vec2::new(140.0, 140.0)
        ));
        assert!(close(
            skin[0].apply(Vec2::new(140.0, 100.0)),
            Vec2::new(140.0, 100.0)
        ));
    }

    #[test]
    fn bad_rigs_are_errors() {
        let mut rig = arm();
        rig.bones[1].parent = Some(1);
        assert!(matches!(
            rig.validate(),
            Err(RigError::ParentNotBefore { .. })
        ));
        let mut rig = arm();
        rig.bones[0].rest.angle = f32::NAN;
        assert!(matches!(
            rig.validate(),
            Err(RigError::RestNotFinite { .. })
        ));
        assert_eq!(Rig::default().validate(), Err(RigError::NoBones));
        assert!(matches!(
            RigPose::from_turns(&arm(), Rigid2::IDENTITY, &[0.0]),
            Err(RigError::TurnCount { .. })
        ));
    }
}
