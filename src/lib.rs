//! # Motion Doodle
//!
//! Sketch a character, doodle its motion, watch it move: after Thorne, Burke
//! and van de Panne, *Motion Doodles: An Interface for Sketching Character
//! Motion* (SIGGRAPH 2004).
//!
//! This crate is the application: the `doodle` command line and the
//! window ([`app`]). The pipeline lives in the library crates under
//! `crates/`, one crate per stage. Data flows forward, and each crate
//! depends only on the crates of the stages before it, so Cargo itself
//! refuses an arrow back (`docs/architecture.md`):
//!
//! ```text
//! sketch ─┬─► character ─┬─► synth ─► figure ─┬─► render ─┐
//!         └─► segment ───┘                    └─► export ─┴─► app (this crate)
//!        (curves beneath them all; testkit for tests only)
//! ```
//!
//! - [`sketch`] (`doodle-sketch`): what was drawn, with timing; the file
//!   format; atomic writes.
//! - [`character`] (`doodle-character`): seven drawn links become a
//!   skeleton; the built-in character.
//! - [`segment`] (`doodle-segment`): the doodle read as motions, live.
//! - [`curves`] (`doodle-curves`): keyframes, interpolation, rotations and
//!   timing curves; no file I/O, no project dependency.
//! - [`synth`] (`doodle-synth`): motions become a clip of keyframes; the
//!   pipeline in one type ([`synth::Pipeline`]).
//! - [`figure`] (`doodle-figure`): the character as every output draws it,
//!   GPU-free: rig, pose, mesh, palette.
//! - [`render`] (`doodle-render`): the figure skinned on wgpu; headless
//!   pictures (PNG, GIF, frame folders).
//! - [`export`] (`doodle-export`): clip RON/JSON, CSV, glTF 2.0, BVH.
//! - [`app`]: the window: drawing, live reading, playback, edits, files
//!   and autosave.
//!
//! The stage crates are re-exported under their stage's name, so a user of
//! the application crate writes `motion_doodle::synth::animate`.

pub mod app;

pub use doodle_character as character;
pub use doodle_curves as curves;
pub use doodle_export as export;
pub use doodle_figure as figure;
pub use doodle_render as render;
pub use doodle_segment as segment;
pub use doodle_sketch as sketch;
pub use doodle_synth as synth;
