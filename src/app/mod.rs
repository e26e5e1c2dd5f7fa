//! The app: the window a person meets. `doodle [FILE]` opens it on a new
//! sketch or on FILE; `doodle play FILE` replays a drawing in it.
//!
//! Split as lyon's wgpu example is: [`window`] (winit's events and each
//! frame), [`gpu`] (surface, device, canvas picture, egui's renderer),
//! [`ui`] (the egui panels; [`dialogs`] on top of them; [`curves`], the curve panel), and the pure state beneath them,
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
pub mod curves;
mod dialogs;
pub mod gpu;
pub mod hooks;
pub mod playhead;
pub mod recovery;
pub mod session;
mod ui;
mod window;

use crate::sketch::{LoadError, Sketch};
use session::Session;
use std::path::PathBuf;

/// How the window was asked for.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Options {
    /// The sketch to open (created on first save when it does not exist).
    pub file: Option<PathBuf>,
    /// Restore the recovery file without asking.
    pub restore: bool,
    /// `doodle play`: replay the drawing, then loop the animation.
    pub play: bool,
}

/// Why the window did not run.
#[derive(Debug, thiserror::Error)]
pub enum AppError {
    #[error(transparent)]
    Load(#[from] LoadError),
    #[error("cannot open a window: {0} (is DISPLAY set to a running X server?)")]
    Window(String),
    #[error(transparent)]
    Gpu(#[from] gpu::GpuError),
    #[error("{0}")]
    Hook(String),
}

impl AppError {
    /// Whether the person named a file that does not load (exit 2).
    pub fn is_bad_input(&self) -> bool {
        matches!(self, AppError::Load(_))
    }
}

/// Opens the window and runs it until it closes.
pub fn run(options: Options) -> Result<(), AppError> {
    let sketch = match &options.file {
        Some(path) if options.play || path.exists() => Sketch::load(path)?,
        _ => Sketch::default(),
    };
    let mut session = Session::new(sketch, options.file.clone());
    let mut recovery = None;
    let mut status = String::new();
    if !options.play
        && let Some((path, found)) = recovery::find(options.file.as_deref())
    {
        match found {
            Ok(sketch) if options.restore => {
                session = Session::new(sketch, options.file.clone());
                session.mark_dirty();
                status = format!("restored {}", path.display());
            }
            Ok(sketch) => recovery = Some((path, sketch)),
            Err(e) => status = format!("the recovery file does not load: {e}"),
        }
    }
    let mut app = window::App::new(session, &options);
    if let Some((path, _)) = &recovery {
        app.hooks
            .log(format_args!("restore offered {}", path.display()));
    }
    app.dialogs.recovery = recovery;
    app.status = status;
    app.run()
}

/// The window's title: the file's name, starred when unsaved.
fn title(session: &Session) -> String {
    let name = session.path().and_then(|p| p.file_name()).map_or_else(
        || "untitled".to_string(),
        |n| n.to_string_lossy().into_owned(),
    );
    format!(
        "{name}{} — Motion Doodle",
        if session.is_dirty() { " *" } else { "" }
    )
}
