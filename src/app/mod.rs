//! The app: the window a person meets. `doodle [FILE]` opens it on a new
//! sketch or on FILE; `doodle play FILE` replays a drawing in it.
//!
//! Split as lyon's wgpu example is: [`window`] (winit's events and each
//! frame), [`gpu`] (surface, device, canvas picture, egui's renderer),
//! [`ui`] (the egui panels; [`dialogs`] on top of them; [`curves`], the
//! curve panel), [`commands`] (everything a person can ask, as data: the
//! panels return commands and the window applies them), and the pure state
//! beneath them,
//! testable without a window: [`session`] (strokes, undo, the live
//! reading and synthesis), [`playhead`] (the playback clock) and
//! [`recovery`] (autosave). [`hooks`] are the environment switches that
//! tests and measurements use.
//!
//! Everything the window does to a sketch goes through the library calls
//! the command line makes: [`crate::synth::animate`] reads a file,
//! [`crate::render::film::Film`] draws, [`crate::export::write_file`] and
//! [`crate::render::job::render_file`] export.

mod cheat_sheet;
mod colours;
pub mod commands;
pub mod curves;
mod dialogs;
pub mod gpu;
pub mod hooks;
mod live;
pub mod playhead;
pub mod recovery;
pub mod session;
mod ui;
mod window;

pub use window::{AppError, Options, run};
