//! The renderer: the character's strokes skinned on the GPU, the ground,
//! the doodle's trail and onion skin, in a window or headless.
//!
//! The split follows lyon's `wgpu` example: CPU-side state that needs no
//! GPU ([`rig`], [`skin`], [`mesh`], [`view`]) and GPU state that uploads
//! and draws it ([`gpu`]), plus an offscreen target ([`headless`]) and
//! files ([`output`]).
//!
//! ```text
//! Rig ──Mesh::from_rig──► Mesh ──Renderer::upload_mesh──► MeshHandle
//! Pose (per frame) ──► Frame { view, ground, trail, figures } ──Renderer::draw──► pixels
//! ```

pub mod film;
pub mod gpu;
pub mod headless;
pub mod job;
pub mod mesh;
pub mod output;
pub mod rig;
pub mod sample;
pub mod skin;
pub mod strip;
pub mod view;

pub use gpu::{Background, Figure, Frame, MeshHandle, Palette, RenderError, Renderer, TrailDraw};
pub use mesh::{Mesh, MeshError, MeshOptions, Shade, Vertex};
pub use rig::{MAX_BONES, Pose, Rig, RigBone, RigError, RigStroke, Rigid2, Side, StrokeKind};
pub use skin::{DualQuat, Skinning};
pub use view::{Camera, View, ViewTransform};
