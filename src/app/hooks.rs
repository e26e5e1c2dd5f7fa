//! Hooks for tests and measurement, each switched on by an environment
//! variable and off by default:
//!
//! - `DOODLE_LOG=PATH`: one line per frame presented, `frame n=… ms=…
//!   ui_ms=… canvas_ms=… interval_ms=… drawing=0|1 t=… canvas=whole|part|none
//!   panels=drawn|kept|direct uploads=N` (`ms`: the frame's work, from the start of
//!   the redraw to present; `canvas`: how much of the canvas picture was
//!   drawn again; `panels`: drawn into their cache (whole or where they
//!   changed), copied from it, or drawn with the rest of egui's frame;
//!   `uploads`: egui textures sent to the GPU, its font atlas as it grows), and
//!   one line per event: `ready
//!   adapter=…`, `canvas x=… y=… zoom=… ppp=…` (the canvas origin in
//!   logical window pixels, whenever it moves), `motion kind=… t0=…`,
//!   `lift latency_ms=…` (pen-up to the first frame presented with the
//!   character performing what the lift made final), `saved PATH`,
//!   `autosaved PATH`, `exported PATH: what it holds, its size` (or why not), `restore offered PATH`, `restored PATH`,
//!   `recovery discarded PATH`, `mode character|motion|world`, `new asked`,
//!   `open asked`, `quit asked` (a command that would discard unsaved work,
//!   asking first), `cancelled` (a question or the file dialog closed),
//!   `discarded` (the work dropped as asked), `new sketch`, `dialog
//!   open|save|export` (the file dialog opened), `screenshot PATH`,
//!   `motion kind=… t0=… t1=…` (after a save or a replay), `frames done N`.
//! - `DOODLE_FRAMES=DIR` (with `doodle play`): the replay is drawn at 30
//!   frames a clip second instead of by the wall clock, each frame's canvas
//!   read back into `DIR/frame-00000.png`, … (the numbering of `doodle
//!   render --replay -o DIR/`), and the window closes after the last.
//! - `DOODLE_LIVE_CLIP=PATH`: on every save the window also exports its
//!   live animation (read and synthesized while drawing) to PATH through
//!   `export::write_file`, to compare with `doodle export` of the saved
//!   file.
//!
//! - `DOODLE_PANEL_CACHE=0`: the panels drawn every frame instead of kept
//!   in a texture while they stay the same (`gpu.rs`), to measure what
//!   keeping them saves.
//!
//! F12 writes a screenshot of the window, `doodle-screenshot-N.png` in the
//! current folder (or in `DOODLE_SCREENSHOTS=DIR`).

use std::io::Write;
use std::path::PathBuf;

/// The hooks switched on for this run.
#[derive(Default)]
pub struct Hooks {
    log: Option<std::fs::File>,
    pub frames: Option<PathBuf>,
    pub live_clip: Option<PathBuf>,
    pub screenshots: PathBuf,
    shots: usize,
}

impl Hooks {
    pub fn from_env() -> Hooks {
        let path = |name| {
            std::env::var_os(name)
                .filter(|v| !v.is_empty())
                .map(PathBuf::from)
        };
        Hooks {
            log: path("DOODLE_LOG").and_then(|p| {
                std::fs::File::create(&p)
                    .map_err(|e| eprintln!("doodle: DOODLE_LOG {}: {e}", p.display()))
                    .ok()
            }),
            frames: path("DOODLE_FRAMES"),
            live_clip: path("DOODLE_LIVE_CLIP"),
            screenshots: path("DOODLE_SCREENSHOTS").unwrap_or_else(|| PathBuf::from(".")),
            shots: 0,
        }
    }

    /// Writes one line to the log (when there is one). Each line is
    /// flushed, so a test can wait for it.
    pub fn log(&mut self, line: std::fmt::Arguments) {
        if let Some(f) = self.log.as_mut() {
            let _ = writeln!(f, "{line}");
            let _ = f.flush();
        }
    }

    pub fn logging(&self) -> bool {
        self.log.is_some()
    }

    /// The next screenshot's path.
    pub fn next_screenshot(&mut self) -> PathBuf {
        self.shots += 1;
        self.screenshots
            .join(format!("doodle-screenshot-{}.png", self.shots))
    }
}
