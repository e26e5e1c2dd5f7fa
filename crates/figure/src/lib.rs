//! The character as every output draws it, with no GPU: bones with rest
//! frames and strokes bound to them ([`Rig`]), a pose per frame ([`RigPose`]),
//! the strokes tessellated by lyon ([`Mesh`]), the skinning transforms
//! ([`skin`]) and the [`Palette`].
//!
//! The renderer uploads these to wgpu; the glTF export writes the same mesh
//! and bones into its file, so a picture and an export cannot disagree.
//!
//! ```text
//! Character ──rig_of──► Rig ──Mesh::from_rig──► Mesh
//! Clip pose ──pose_of──► RigPose (every bone's world frame)
//! ```

pub mod mesh;
pub mod of_character;
pub mod palette;
pub mod rig;
pub mod sample;
pub mod skin;

pub use mesh::{Mesh, MeshError, MeshOptions, Shade, Vertex};
pub use of_character::{pose_of, rig_of};
pub use palette::Palette;
pub use rig::{Layer, MAX_BONES, Rig, RigBone, RigError, RigPose, RigStroke, Rigid2, StrokeKind};
pub use skin::{DualQuat, Skinning};
