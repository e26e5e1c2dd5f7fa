//! The window: winit's event loop, pointer input to the [`Session`], each
//! frame (egui's panels, the canvas through the shared renderer, present),
//! and the CPU state, [`App`], which alone changes: the panels and dialogs
//! return [`Command`]s and [`App::apply`] carries them out, asking first
//! before one that would discard unsaved work.
//!
//! Pen samples are taken here, as winit delivers them, each stamped with
//! the time it arrived: egui only sees one batch of events per frame, and
//! the reader needs each sample's own time.

use super::commands::{self, Answer, Command};
use super::dialogs::{Dialogs, FileAction, FileDialog};
use super::gpu::{EmptyCanvas, Gpu, GpuError, Presented};
use super::hooks::Hooks;
use super::playhead::Playhead;
use super::session::{Mode, Session};
use super::ui::{BOTTOM, LEFT, Place, RIGHT, Shown, TOP};
use crate::render::film::{Film, Look};
use crate::sketch::{LoadError, Sketch};
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;
use winit::application::ApplicationHandler;
use winit::event::{ElementState, MouseButton, StartCause, TouchPhase, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::window::{Window, WindowId};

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
    Gpu(#[from] GpuError),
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
        && let Some((path, found)) = super::recovery::find(options.file.as_deref())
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
    let mut app = App::new(session, &options);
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

/// A replay (`doodle play`): the drawing as it was made, then the
/// animation looping.
pub struct Replay {
    /// Still in the first pass, the trail drawn only as far as the pen.
    pub first_pass: bool,
    /// `DOODLE_FRAMES`: the next frame to write.
    pub next_frame: usize,
}

/// The whole app: session state, view settings, the window and its GPU.
pub struct App {
    session: Session,
    playhead: Playhead,
    look: Look,
    /// Canvas px per logical px.
    zoom: f32,
    /// Where the canvas was on screen in the last frame.
    place: Place,
    dialogs: Dialogs,
    /// The motion selected in the panel, by index.
    selected: Option<usize>,
    status: String,
    /// The curve panel's joint (a track name) and the joints'
    /// interpolation in the window.
    curve_joint: String,
    interpolation: super::curves::CurveView,
    replay: Option<Replay>,
    hooks: Hooks,
    quit: bool,
    window: Option<Arc<Window>>,
    gpu: Option<Gpu>,
    egui_ctx: egui::Context,
    egui_state: Option<egui_winit::State>,
    film: Option<Film>,
    /// The terrain's mesh when there is no film (a character that cannot
    /// be read yet): the world still shows while it is drawn.
    bare_terrain: Option<crate::render::MeshHandle>,
    /// What the film was made from: the session's generation and the
    /// interpolation.
    film_generation: Option<(u64, super::curves::CurveView)>,
    /// Sketch time of `opened`: new strokes continue the file's clock.
    time_base: f64,
    opened: Instant,
    last_frame: Instant,
    frame_count: u64,
    pointer: Option<egui::Pos2>,
    touch: Option<u64>,
    /// A pen-up not yet shown: when it was, and the clip's length before.
    lifted: Option<(Instant, f32)>,
    logged_canvas: Option<(egui::Pos2, f32)>,
    /// What the canvas picture shows now.
    last_canvas: Option<CanvasKey>,
    failure: Option<AppError>,
    /// When egui asked for its next frame, if it did (otherwise the
    /// window waits for an event and draws nothing).
    repaint_at: Option<Instant>,
    /// A finished stroke to write to the recovery file once the frame
    /// showing it is presented.
    autosave_after_frame: bool,
}

impl App {
    pub fn new(session: Session, options: &Options) -> App {
        let now = Instant::now();
        let time_base = session.sketch().next_stroke_time();
        let mut app = App {
            session,
            playhead: Playhead::default(),
            look: Look::default(),
            zoom: 1.0,
            place: Place::NOTHING,
            dialogs: Dialogs::default(),
            selected: None,
            status: String::new(),
            curve_joint: String::new(),
            interpolation: Default::default(),
            replay: options.play.then_some(Replay {
                first_pass: true,
                next_frame: 0,
            }),
            hooks: Hooks::from_env(),
            quit: false,
            window: None,
            gpu: None,
            egui_ctx: egui::Context::default(),
            egui_state: None,
            film: None,
            bare_terrain: None,
            film_generation: None,
            time_base,
            opened: now,
            last_frame: now,
            frame_count: 0,
            pointer: None,
            touch: None,
            lifted: None,
            logged_canvas: None,
            last_canvas: None,
            failure: None,
            repaint_at: None,
            autosave_after_frame: false,
        };
        if app.replay.is_some() {
            app.playhead.t = 0.0;
        }
        // The panels are not filled: the surface is cleared to their
        // colour instead (`gpu::BACKGROUND`), which costs a software
        // rasterizer nothing, where egui's fills cost it most of a frame.
        app.egui_ctx.global_style_mut(|s| {
            s.visuals.panel_fill = egui::Color32::TRANSPARENT;
        });
        app
    }

    /// Runs the window until it closes.
    pub fn run(mut self) -> Result<(), AppError> {
        let event_loop = EventLoop::new().map_err(|e| AppError::Window(e.to_string()))?;
        event_loop.set_control_flow(ControlFlow::Wait);
        event_loop
            .run_app(&mut self)
            .map_err(|e| AppError::Window(e.to_string()))?;
        match self.failure {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }

    /// The session was replaced (a file opened, a recovery restored): the
    /// clock continues the new sketch's.
    fn reset_clock(&mut self) {
        self.time_base = self.session.sketch().next_stroke_time();
        self.opened = Instant::now();
        self.playhead.t = 0.0;
        self.selected = None;
    }

    /// The canvas picture's egui texture, once the GPU is up, when egui is
    /// to draw it (rather than the GPU copying it onto the surface).
    fn gpu_texture(&self) -> Option<egui::TextureId> {
        self.gpu
            .as_ref()
            .filter(|g| !g.copies_canvas)
            .map(|g| g.canvas_texture)
    }

    /// The sketch time of now.
    fn now(&self) -> f64 {
        self.time_base + self.opened.elapsed().as_secs_f64()
    }

    /// One frame of the panels and dialogs; what was asked in them (and
    /// by the keys) is applied after.
    fn ui(&mut self, ui: &mut egui::Ui) {
        let mut asked = Vec::new();
        // A dialog takes the keys (Ctrl+S under the restore prompt would
        // save over the work it offers to restore), all but the screenshot.
        if !ui.ctx().egui_wants_keyboard_input() {
            let dialog = self.dialogs.any_open();
            asked.extend(
                commands::pressed(ui.ctx())
                    .into_iter()
                    .filter(|c| !dialog || *c == Command::Screenshot),
            );
        }
        let title = title(&self.session);
        let shown = Shown {
            session: &self.session,
            playhead: &self.playhead,
            look: &self.look,
            zoom: self.zoom,
            selected: self.selected,
            status: &self.status,
            title: &title,
            curve_joint: &self.curve_joint,
            curves: self.interpolation,
            texture: self.gpu_texture(),
        };
        let (place, from_panels) = super::ui::panels(ui, &shown);
        self.place = place;
        asked.extend(from_panels);
        asked.extend(super::dialogs::show(ui.ctx(), &mut self.dialogs));
        // What a command changed shows in the next frame.
        if !asked.is_empty() {
            ui.ctx().request_repaint();
        }
        for command in asked {
            self.apply(command);
        }
    }

    fn pen_down(&mut self, p: egui::Pos2) {
        // Only on the canvas, and not under a window or menu on top of it
        // (egui's own hover state may be a frame old: the press can come
        // with the move that brought the pointer here).
        let on_top = self
            .egui_ctx
            .layer_id_at(p)
            .is_none_or(|l| l.order == egui::Order::Background);
        if !on_top || !self.place.rect.contains(p) || self.dialogs.any_open() {
            return;
        }
        let (x, y) = self.place.to_canvas(p);
        let t = self.now();
        self.session.pen_down(x, y, t);
        if self.replay.is_some() {
            // Drawing into a replay ends it: the window is the editor again.
            self.replay = None;
        }
        self.playhead.playing = true;
    }

    fn pen_move(&mut self, p: egui::Pos2) {
        if self.session.is_drawing() {
            let (x, y) = self.place.to_canvas(p);
            let t = self.now();
            self.session.pen_move(x, y, t);
        }
    }

    fn pen_up(&mut self) {
        let before = self.session.clip().duration;
        if self.session.pen_up() {
            self.lifted = Some((Instant::now(), before));
            // After the frame that shows the lift: the write waits on the
            // disk (it syncs), and the character should move at once.
            self.autosave_after_frame = true;
        }
    }

    /// Writes the recovery file (after each finished stroke and each
    /// change).
    fn autosave(&mut self) {
        let path = self.session.path().cloned();
        match super::recovery::save(self.session.sketch(), path.as_deref()) {
            Ok(written) => self
                .hooks
                .log(format_args!("autosaved {}", written.display())),
            Err(e) => self.status = format!("autosave failed: {e}"),
        }
    }

    fn redraw(&mut self) -> Result<(), AppError> {
        let (Some(window), Some(_)) = (self.window.clone(), self.gpu.as_ref()) else {
            return Ok(());
        };
        let start = Instant::now();
        let interval = start.duration_since(self.last_frame).as_secs_f32();
        self.last_frame = start;
        self.rebuild_film()?;
        let duration = self.session.clip().duration;
        let dumping = self.replay.is_some() && self.hooks.frames.is_some();
        if !dumping {
            self.playhead
                .advance(interval, duration, self.session.is_drawing());
        }
        // The egui pass: panels, the canvas image, shortcuts.
        let raw = self
            .egui_state
            .as_mut()
            .map(|s| s.take_egui_input(&window))
            .unwrap_or_default();
        let ctx = self.egui_ctx.clone();
        let output = ctx.run_ui(raw, |ui| {
            // (Each pass, should egui run this twice in one frame.)
            super::live::begin_frame(ui.ctx());
            self.ui(ui)
        });
        let live = super::live::painted(&ctx);
        if let Some(state) = self.egui_state.as_mut() {
            state.handle_platform_output(&window, output.platform_output);
        }
        let ppp = output.pixels_per_point;
        let (paint, overlay_from) = tessellate(&ctx, output.shapes, ppp, self.place.visible, &live);
        let ui_done = Instant::now();
        self.log_canvas(ppp);
        // The canvas: the replay's frame, or the playhead's.
        let (t, until) = match &self.replay {
            Some(r) if dumping => {
                let t = (r.next_frame as f64 / FRAME_RATE) as f32;
                (t, t)
            }
            Some(r) if r.first_pass => (self.playhead.t, self.playhead.t),
            _ => (self.playhead.t, f32::INFINITY),
        };
        let canvas = self.session.sketch().canvas;
        let gpu = self.gpu.as_mut().expect("checked above");
        let (w, h) = if dumping {
            (canvas.width, canvas.height)
        } else {
            (
                canvas.width * self.zoom * ppp,
                canvas.height * self.zoom * ppp,
            )
        };
        gpu.set_canvas_size(
            w.round().clamp(1.0, 8192.0) as u32,
            h.round().clamp(1.0, 8192.0) as u32,
        )?;
        let empty = EmptyCanvas {
            canvas: (canvas.width, canvas.height),
            ground: self.session.sketch().ground,
            terrain: self.bare_terrain,
        };
        // The canvas is drawn again only when what it shows changed: while
        // the pen moves the character often waits at the end of the clip.
        let key = CanvasKey {
            film: self.film_generation,
            t,
            until,
            look: self.look,
            size: gpu.canvas.size(),
        };
        let mut redrawn = crate::render::headless::Redrawn::Nothing;
        if self.last_canvas != Some(key) {
            redrawn = gpu.draw_canvas(self.film.as_ref(), &empty, t, until, &self.look)?;
            self.last_canvas = Some(key);
        }
        let canvas_done = Instant::now();
        let screenshot = self.dialogs.screenshot.take();
        let mut textures = output.textures_delta;
        let uploads = textures.set.len();
        let on_screen = super::gpu::OnScreen {
            canvas: self.place.rect,
            visible: self.place.visible,
        };
        let paint = super::gpu::Paint {
            primitives: &paint,
            overlay_from,
        };
        let presented = gpu.present(
            paint,
            &mut textures,
            ppp,
            Some(on_screen),
            screenshot.as_deref(),
        )?;
        let panels_were = gpu.panels_were;
        if let Some(path) = &screenshot {
            self.hooks
                .log(format_args!("screenshot {}", path.display()));
            self.status = format!("screenshot: {}", path.display());
        }
        if dumping {
            self.dump_frame()?;
        }
        if presented == Presented::Shown {
            self.frame_count += 1;
            let ms = start.elapsed().as_secs_f64() * 1000.0;
            self.hooks.log(format_args!(
                "frame n={} ms={ms:.3} ui_ms={:.3} canvas_ms={:.3} interval_ms={:.3} drawing={} t={:.4} canvas={} panels={} uploads={uploads}",
                self.frame_count,
                (ui_done - start).as_secs_f64() * 1000.0,
                (canvas_done - ui_done).as_secs_f64() * 1000.0,
                interval * 1000.0,
                u8::from(self.session.is_drawing()),
                self.playhead.t,
                redrawn.as_str(),
                panels_were.as_str(),
            ));
            // The lift is read at once, so the first frame presented after
            // it shows the clip grown by what the lift made final.
            if let Some((at, before)) = self.lifted.take()
                && self.session.clip().duration > before
            {
                self.hooks.log(format_args!(
                    "lift latency_ms={:.3}",
                    at.elapsed().as_secs_f64() * 1000.0
                ));
            }
        }
        if std::mem::take(&mut self.autosave_after_frame) {
            self.autosave();
        }
        if let Some(r) = self.replay.as_mut()
            && r.first_pass
            && !dumping
            && self.playhead.t >= duration
        {
            r.first_pass = false;
        }
        if self.quit {
            return Ok(());
        }
        let moving = self.playhead.playing
            && duration > 0.0
            && (self.playhead.t < duration || self.playhead.looping);
        // egui asks for a frame now (a layout that settles over two
        // passes) or later (a tooltip's delay, an animation's next step).
        let egui_delay = output
            .viewport_output
            .get(&egui::ViewportId::ROOT)
            .map_or(std::time::Duration::MAX, |v| v.repaint_delay);
        let busy = moving || self.session.is_drawing() || dumping || egui_delay.is_zero();
        self.repaint_at = None;
        if busy {
            window.request_redraw();
        } else if egui_delay < std::time::Duration::MAX {
            self.repaint_at = Instant::now().checked_add(egui_delay);
        }
        Ok(())
    }

    /// `DOODLE_FRAMES`: reads back the replay's next frame and writes it;
    /// after the last, the window closes.
    fn dump_frame(&mut self) -> Result<(), AppError> {
        let (Some(dir), Some(film), Some(gpu), Some(replay)) = (
            self.hooks.frames.clone(),
            self.film.as_ref(),
            self.gpu.as_mut(),
            self.replay.as_mut(),
        ) else {
            return Ok(());
        };
        let k = replay.next_frame;
        let duration = film.clip().duration;
        let frames = (f64::from(duration) * FRAME_RATE + 1e-9).floor() as usize + 1;
        let t = (k as f64 / FRAME_RATE) as f32;
        let image = gpu.capture_canvas(film, t, t, &self.look)?;
        crate::render::output::write_frame(&dir, k, &image)
            .map_err(|e| AppError::Hook(e.to_string()))?;
        replay.next_frame += 1;
        if replay.next_frame >= frames {
            self.report_live();
            self.hooks.log(format_args!("frames done {frames}"));
            self.quit = true;
        }
        Ok(())
    }

    /// Makes the film anew when the clip, the character or the finished
    /// strokes changed (keeping the meshes that did not).
    fn rebuild_film(&mut self) -> Result<(), AppError> {
        let generation = (self.session.generation(), self.interpolation);
        if self.film_generation == Some(generation) {
            return Ok(());
        }
        let Some(gpu) = self.gpu.as_mut() else {
            return Ok(());
        };
        // The film is remade from the old one, keeping the meshes that
        // still show the same (`Film::remake`), or let go without a
        // character.
        let mut old_film = self.film.take();
        if self.session.character().is_err()
            && let Some(old) = old_film.take()
        {
            old.release(gpu.canvas.renderer());
        }
        if let Some(old) = self.bare_terrain.take() {
            gpu.canvas.renderer().remove_mesh(old);
        }
        let sketch = self.session.sketch();
        if self.session.character().is_err() && !sketch.terrain.is_empty() {
            let mesh = crate::figure::Mesh::terrain(
                &sketch.terrain,
                sketch.ground,
                sketch.canvas.height,
                &crate::figure::MeshOptions::default(),
            )
            .map_err(|e| AppError::Gpu(GpuError::Surface(e.to_string())))?;
            let handle = gpu
                .canvas
                .renderer()
                .upload_mesh(&mesh)
                .map_err(|e| AppError::Gpu(GpuError::Surface(e.to_string())))?;
            self.bare_terrain = Some(handle);
        }
        if let Ok(character) = self.session.character() {
            let renderer = gpu.canvas.renderer();
            let clip = super::curves::with_interpolation(self.session.clip(), self.interpolation);
            let film = match old_film {
                Some(old) => old.remake(renderer, sketch, character, clip),
                None => Film::new(renderer, sketch, character, clip),
            }
            .map_err(|e| AppError::Gpu(GpuError::Surface(e.to_string())))?;
            self.film = Some(film);
        }
        self.film_generation = Some(generation);
        Ok(())
    }

    fn log_canvas(&mut self, ppp: f32) {
        // What is on screen: the zoom the canvas was laid out at.
        let now = (self.place.rect.min, self.place.zoom);
        if self.logged_canvas != Some(now) && self.place.rect.is_positive() {
            self.logged_canvas = Some(now);
            self.hooks.log(format_args!(
                "canvas x={} y={} zoom={} ppp={ppp}",
                now.0.x, now.0.y, now.1
            ));
        }
    }

    /// Opens the sketch at `path` in place of this one.
    fn open(&mut self, path: &std::path::Path) {
        match Sketch::load(path) {
            Ok(sketch) => {
                self.session.replace(sketch, Some(path.to_owned()));
                self.reset_clock();
                self.status = format!("opened {}", path.display());
            }
            Err(e) => self.status = e.to_string(),
        }
    }

    /// Saves to `path` (the file's name from now on); the recovery file
    /// goes.
    fn save(&mut self, path: &std::path::Path) {
        let old = self.session.path().cloned();
        if let Err(e) = self.session.sketch().save(path) {
            self.status = e.to_string();
            return;
        }
        let _ = super::recovery::discard(old.as_deref());
        let _ = super::recovery::discard(Some(path));
        self.session.set_path(path.to_owned());
        self.session.mark_saved();
        self.status = format!("saved {}", path.display());
        self.hooks.log(format_args!("saved {}", path.display()));
        self.report_live();
    }

    /// The hooks' view of the live reading: each motion in the log, and
    /// the live clip exported to `DOODLE_LIVE_CLIP`.
    fn report_live(&mut self) {
        let motions: Vec<String> = self
            .session
            .motions()
            .iter()
            .map(|m| format!("motion kind={} t0={:.6} t1={:.6}", m.kind, m.t0, m.t1))
            .collect();
        for m in motions {
            self.hooks.log(format_args!("{m}"));
        }
        if let Some(out) = self.hooks.live_clip.clone()
            && let Some(anim) = self.session.animation()
        {
            let options = crate::export::ExportOptions {
                fps: 30.0,
                cubic: false,
            };
            let terrain = &self.session.sketch().terrain;
            if let Err(e) = crate::export::write_file_with_terrain(&out, &anim, terrain, &options) {
                self.status = e.to_string();
            }
        }
    }

    /// Does what a panel, a menu, a key or a dialog asked. A command that
    /// throws away unsaved work asks first ([`Command::discards_work`]).
    fn apply(&mut self, command: Command) {
        if command.discards_work() && self.session.is_dirty() {
            self.hooks.log(format_args!("{} asked", ask_name(&command)));
            self.dialogs.confirm = Some(command);
            return;
        }
        self.perform(command);
    }

    /// Does `command` without asking.
    fn perform(&mut self, command: Command) {
        let duration = self.session.clip().duration;
        match command {
            Command::New => {
                self.session.replace(Sketch::default(), None);
                self.reset_clock();
                self.hooks.log(format_args!("new sketch"));
            }
            Command::Open => self.open_dialog(FileAction::Open),
            Command::Save => self.save_or_ask(None),
            Command::SaveAs => self.open_dialog(FileAction::Save),
            Command::Export => self.open_dialog(FileAction::Export),
            Command::Quit => self.quit = true,
            Command::Undo => {
                if self.session.undo() {
                    self.autosave();
                }
            }
            Command::Redo => {
                if self.session.redo() {
                    self.autosave();
                }
            }
            Command::CutGesture => {
                if self.session.cut_last_gesture() {
                    self.autosave();
                }
            }
            Command::ZoomReset => self.zoom = 1.0,
            Command::ZoomIn => self.zoom = commands::zoom_step(self.zoom, 1),
            Command::ZoomOut => self.zoom = commands::zoom_step(self.zoom, -1),
            Command::CheatSheet => self.dialogs.cheat_sheet = !self.dialogs.cheat_sheet,
            Command::Screenshot => self.dialogs.screenshot = Some(self.hooks.next_screenshot()),
            Command::PlayPause => self.playhead.toggle(),
            Command::StepBack => self.playhead.step(-1, duration),
            Command::StepOn => self.playhead.step(1, duration),
            Command::ToggleLoop => self.playhead.looping = !self.playhead.looping,
            Command::ToggleOnion => {
                self.look.onion = if self.look.onion == 0 { ONION } else { 0 };
            }
            Command::SetMode(mode) => {
                if self.session.mode != mode {
                    self.session.mode = mode;
                    let name = match mode {
                        Mode::Character => "character",
                        Mode::Motion => "motion",
                        Mode::World => "world",
                    };
                    self.hooks.log(format_args!("mode {name}"));
                }
            }
            Command::SetRate(rate) => self.playhead.set_rate(rate),
            Command::SetSpeed(speed) => {
                self.session.set_speed(speed);
                self.autosave();
            }
            Command::Seek(t) => {
                self.playhead.playing = false;
                self.playhead.seek(t, duration);
            }
            Command::Select(i) => self.selected = Some(i),
            Command::SetEdit(edit) => {
                self.session.set_edit(edit);
                self.autosave();
            }
            Command::AssignLink(stroke, link) => {
                if self.session.assign_link(stroke, link) {
                    self.autosave();
                }
            }
            Command::SetCurveJoint(name) => self.curve_joint = name,
            Command::SetCurveView(view) => self.interpolation = view,
            Command::Answer(answer) => self.answer(answer),
        }
    }

    /// What the person chose in a dialog.
    fn answer(&mut self, answer: Answer) {
        match answer {
            Answer::SaveThen(then) => {
                self.dialogs.confirm = None;
                self.save_or_ask(Some(*then));
            }
            Answer::Discard(then) => {
                self.dialogs.confirm = None;
                self.hooks.log(format_args!("discarded"));
                self.perform(*then);
            }
            Answer::Cancel => {
                self.dialogs.confirm = None;
                self.hooks.log(format_args!("cancelled"));
            }
            Answer::Restore => {
                if let Some((path, sketch)) = self.dialogs.recovery.take() {
                    let file = self.session.path().cloned();
                    self.session.replace(sketch, file);
                    self.session.mark_dirty();
                    self.reset_clock();
                    self.hooks.log(format_args!("restored {}", path.display()));
                }
            }
            Answer::DiscardRecovery => {
                if let Some((path, _)) = self.dialogs.recovery.take() {
                    let _ = super::recovery::discard(self.session.path().map(|p| p.as_path()));
                    self.hooks
                        .log(format_args!("recovery discarded {}", path.display()));
                }
            }
            Answer::SaveTo(path, then) => {
                self.save(&path);
                if let Some(then) = then
                    && !self.session.is_dirty()
                {
                    self.apply(*then);
                }
            }
            Answer::OpenPath(path) => self.open(&path),
            Answer::ExportTo(path) => self.export(&path),
        }
    }

    fn open_dialog(&mut self, action: FileAction) {
        self.dialogs.file = Some(FileDialog::new(action, self.session.path()));
        self.hooks.log(format_args!("dialog {}", action.name()));
    }

    /// Ctrl+S: saves to the file's name, or asks for one; then does `then`
    /// (what a "Save" in the question before discarding goes on to do).
    fn save_or_ask(&mut self, then: Option<Command>) {
        match self.session.path().cloned() {
            Some(path) => self.answer(Answer::SaveTo(path, then.map(Box::new))),
            None => {
                self.open_dialog(FileAction::Save);
                if let Some(dialog) = self.dialogs.file.as_mut() {
                    dialog.then = then.map(Box::new);
                }
            }
        }
    }

    /// Export from the menu: the same calls as `doodle export` and `doodle
    /// render`, on the sketch as it is now.
    fn export(&mut self, path: &std::path::Path) {
        self.status = match super::dialogs::export(self.session.sketch(), path) {
            Ok(written) => format!("exported {written}"),
            Err(e) => e,
        };
        let status = self.status.clone();
        self.hooks.log(format_args!("{status}"));
    }
}

/// How the log names the question before a command that discards work.
fn ask_name(command: &Command) -> &'static str {
    match command {
        Command::New => "new",
        Command::Open => "open",
        _ => "quit",
    }
}

/// The onion skin's ghosts when it is on: three earlier poses, enough to
/// read a motion's arc without hiding the character.
const ONION: u32 = 3;

/// egui's shapes as triangles, in their order. The canvas overlay (the
/// shapes clipped to the canvas view: the doodle's coloured lines, the
/// pen's stroke, the labels) goes without feathering: its lines grow with
/// the doodle, and feathering triples their triangles, which a software
/// rasterizer pays for each one (half of a drawing frame on lavapipe, for
/// a doodle of a few hundred samples). The panels keep theirs.
///
/// Also where the overlay starts, when it comes last (the panels before
/// it can then be drawn once and kept: `gpu::Paint`).
fn tessellate(
    ctx: &egui::Context,
    mut shapes: Vec<egui::epaint::ClippedShape>,
    ppp: f32,
    overlay: egui::Rect,
    live: &[egui::Rect],
) -> (Vec<egui::ClippedPrimitive>, Option<usize>) {
    let on_canvas = |s: &egui::epaint::ClippedShape| overlay.expand(1.0).contains_rect(s.clip_rect);
    let feathered = ctx.tessellation_options(|t| t.feathering);
    // The playhead's shapes (`live.rs`), when they are the frame's last:
    // drawn after the overlay, over the cached panels.
    let n = live.len();
    let live_last = n > 0
        && shapes.len() >= n
        && shapes[shapes.len() - n..]
            .iter()
            .zip(live)
            .all(|(s, r)| s.clip_rect == *r);
    let live_shapes = if live_last {
        shapes.split_off(shapes.len() - n)
    } else {
        Vec::new()
    };
    let mut out = Vec::new();
    // Where each run of overlay shapes started, and whether the last run
    // is the overlay.
    let mut overlay_runs = Vec::new();
    let mut last_is_overlay = false;
    let mut shapes = shapes.into_iter().peekable();
    while let Some(first) = shapes.next() {
        let flat = on_canvas(&first);
        if flat {
            overlay_runs.push(out.len());
        }
        last_is_overlay = flat;
        let mut run = vec![first];
        while let Some(next) = shapes.next_if(|s| on_canvas(s) == flat) {
            run.push(next);
        }
        ctx.tessellation_options_mut(|t| t.feathering = feathered && !flat);
        out.extend(ctx.tessellate(run, ppp));
    }
    ctx.tessellation_options_mut(|t| t.feathering = feathered);
    let overlay_from = match overlay_runs[..] {
        [] => Some(out.len()),
        [from] if last_is_overlay => Some(from),
        _ => None,
    };
    if !live_shapes.is_empty() {
        out.extend(ctx.tessellate(live_shapes, ppp));
    }
    (out, overlay_from)
}

/// Everything the canvas picture depends on.
#[derive(Clone, Copy, Debug, PartialEq)]
struct CanvasKey {
    film: Option<(u64, super::curves::CurveView)>,
    t: f32,
    until: f32,
    look: Look,
    size: (u32, u32),
}

/// Frames per clip second of `DOODLE_FRAMES` (as `doodle render`'s
/// default `--fps`).
const FRAME_RATE: f64 = 30.0;

impl ApplicationHandler for App {
    fn new_events(&mut self, _: &ActiveEventLoop, cause: StartCause) {
        if let (StartCause::ResumeTimeReached { .. }, Some(window)) = (cause, &self.window) {
            self.repaint_at = None;
            window.request_redraw();
        }
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        event_loop.set_control_flow(match self.repaint_at {
            Some(at) => ControlFlow::WaitUntil(at),
            None => ControlFlow::Wait,
        });
    }

    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.window.is_some() {
            return;
        }
        let canvas = self.session.sketch().canvas;
        let size = winit::dpi::LogicalSize::new(
            (canvas.width + LEFT + RIGHT + 24.0).min(1900.0),
            (canvas.height + TOP + BOTTOM + 24.0).min(1060.0),
        );
        let attributes = Window::default_attributes()
            .with_title(title(&self.session))
            .with_inner_size(size);
        let window = match event_loop.create_window(attributes) {
            Ok(w) => Arc::new(w),
            Err(e) => {
                self.failure = Some(AppError::Window(e.to_string()));
                event_loop.exit();
                return;
            }
        };
        let pixels = (canvas.width.round() as u32, canvas.height.round() as u32);
        match Gpu::new(window.clone(), pixels) {
            Ok(gpu) => {
                self.hooks
                    .log(format_args!("ready adapter={}", gpu.adapter_name()));
                self.gpu = Some(gpu);
            }
            Err(e) => {
                self.failure = Some(AppError::Gpu(e));
                event_loop.exit();
                return;
            }
        }
        self.egui_state = Some(egui_winit::State::new(
            self.egui_ctx.clone(),
            egui::ViewportId::ROOT,
            &window,
            Some(window.scale_factor() as f32),
            None,
            Some(8192),
        ));
        self.last_frame = Instant::now();
        window.request_redraw();
        self.window = Some(window);
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        let Some(window) = self.window.clone() else {
            return;
        };
        // Only what egui shows changing (a hover, a key, a resize) or a pen
        // sample asks for a frame: a window with nothing changing draws none.
        let mut repaint = self
            .egui_state
            .as_mut()
            .is_some_and(|s| s.on_window_event(&window, &event).repaint);
        let redrawn = event == WindowEvent::RedrawRequested;
        let ppp = self.egui_ctx.pixels_per_point();
        let logical = |x: f64, y: f64| egui::pos2(x as f32 / ppp, y as f32 / ppp);
        match event {
            WindowEvent::CloseRequested => {
                self.apply(Command::Quit);
                repaint = true;
            }
            WindowEvent::Resized(size) => {
                if let Some(gpu) = self.gpu.as_mut() {
                    gpu.resize(size.width, size.height);
                }
            }
            WindowEvent::CursorMoved { position, .. } => {
                let p = logical(position.x, position.y);
                self.pointer = Some(p);
                self.pen_move(p);
            }
            WindowEvent::CursorLeft { .. } => self.pointer = None,
            WindowEvent::MouseInput {
                state,
                button: MouseButton::Left,
                ..
            } => match (state, self.pointer) {
                (ElementState::Pressed, Some(p)) => self.pen_down(p),
                (ElementState::Released, _) => self.pen_up(),
                _ => {}
            },
            WindowEvent::Touch(touch) => {
                let p = logical(touch.location.x, touch.location.y);
                match touch.phase {
                    TouchPhase::Started if self.touch.is_none() => {
                        self.touch = Some(touch.id);
                        self.pen_down(p);
                    }
                    TouchPhase::Moved if self.touch == Some(touch.id) => self.pen_move(p),
                    TouchPhase::Ended if self.touch == Some(touch.id) => {
                        self.touch = None;
                        self.pen_up();
                    }
                    TouchPhase::Cancelled if self.touch == Some(touch.id) => {
                        self.touch = None;
                        self.session.pen_cancel();
                    }
                    _ => {}
                }
            }
            WindowEvent::RedrawRequested => {
                if let Err(e) = self.redraw() {
                    self.failure = Some(e);
                    event_loop.exit();
                    return;
                }
            }
            _ => {}
        }
        if self.quit {
            event_loop.exit();
            return;
        }
        // A redraw asks for the next itself, when something moves.
        if !redrawn && (repaint || self.session.is_drawing()) {
            window.request_redraw();
        }
    }
}
