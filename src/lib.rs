//! # Motion Doodle
//!
//! Sketch a character, doodle its motion, watch it move: after Thorne, Burke
//! and van de Panne, *Motion Doodles: An Interface for Sketching Character
//! Motion* (SIGGRAPH 2004).
//!
//! The pipeline, one module per stage; data flows forward and a stage uses
//! only the types of the stages before it:
//!
//! ```text
//! sketch ─► character ─► segment ─► synth ─► render / export ─► app
//!                 (curves beneath them all)
//! ```
//!
//! - [`sketch`]: what was drawn, with timing; the file format.
//! - [`character`]: seven drawn links become a skeleton; the built-in
//!   character.
//! - [`curves`]: keyframes, interpolation, rotations and timing curves.
//! - [`render`]: the character skinned on wgpu, the ground, the trail and
//!   onion skin; headless pictures (PNG, GIF, frame folders).
//! - [`app`]: the window: drawing, live reading, playback, edits,
//!   files and autosave.
//! - [`testkit`]: hand-like doodles and characters with their truth, for
//!   tests, benchmarks and the sample sketches.

pub mod app;
pub mod atomic;
pub mod character;
pub mod curves;
pub mod export;
pub mod render;
pub mod segment;
pub mod sketch;
pub mod synth;
pub mod testkit;
