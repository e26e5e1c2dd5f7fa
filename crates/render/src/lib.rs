//! The renderer: the character's strokes skinned on the GPU, the terrain, the ground,
//! the doodle's trail and onion skin, in a window or headless.
//!
//! The split follows lyon's `wgpu` example: CPU-side state that needs no
//! GPU (the rig, skinning and mesh of `doodle_figure`, and the camera in
//! [`view`]) and GPU state that uploads and draws it ([`gpu`]), plus an
//! offscreen target ([`headless`]), files ([`output`]), a sketch's frames
//! ([`film`]) and whole render requests ([`job`]).
//!
//! ```text
//! Rig ──Mesh::from_rig──► Mesh ──Renderer::upload_mesh──► MeshHandle
//! RigPose (per frame) ──► Frame { view, ground, terrain, trail, figures } ──Renderer::draw──► pixels
//! ```

pub mod film;
pub mod follow;
pub mod gpu;
pub mod headless;
pub mod job;
pub mod output;
pub mod strip;
pub mod view;

pub use gpu::{Background, Figure, Frame, MeshHandle, RenderError, Renderer, TrailDraw};
pub use view::{Camera, View, ViewTransform};
