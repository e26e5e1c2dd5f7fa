//! The window: winit's event loop, pointer input to the [`Session`], and
//! each frame (egui's panels, the canvas through the shared renderer,
//! present).
//!
//! Pen samples are taken here, as winit delivers them, each stamped with
//! the time it arrived: egui only sees one batch of events per frame, and
//! the reader needs each sample's own time.

use super::dialogs::Dialogs;
use super::gpu::{EmptyCanvas, Gpu, GpuError, Presented};
use super::hooks::Hooks;
use super::playhead::Playhead;
use super::session::Session;
use super::{AppError, Options};
use crate::render::film::{Film, Look};
use crate::sketch::Sketch;
use std::sync::Arc;
use std::time::Instant;
use winit::application::ApplicationHandler;
use winit::event::{ElementState, MouseButton, TouchPhase, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::window::{Window, WindowId};

/// The left and right panels' widths and the menu bar and timeline
/// heights, in logical px: the canvas (1280 × 720 at 1:1) sits between
/// them in a window sized to fit it.
pub const LEFT: f32 = 190.0;
pub const RIGHT: f32 = 280.0;
pub const TOP: f32 = 26.0;
pub const BOTTOM: f32 = 96.0;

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
    pub(super) session: Session,
    pub(super) playhead: Playhead,
    pub(super) look: Look,
    /// Canvas px per logical px.
    pub(super) zoom: f32,
    /// Where the canvas was on screen in the last frame (logical px), and
    /// the part of the screen its scrolled view shows.
    pub(super) canvas_rect: egui::Rect,
    pub(super) canvas_clip: egui::Rect,
    pub(super) dialogs: Dialogs,
    /// The motion selected in the panel, by index.
    pub(super) selected: Option<usize>,
    pub(super) status: String,
    /// The curve panel's joint (a track name) and the joints'
    /// interpolation in the window.
    pub(super) curve_joint: String,
    pub(super) interpolation: super::curves::CurveView,
    pub(super) replay: Option<Replay>,
    pub(super) hooks: Hooks,
    pub(super) quit: bool,
    window: Option<Arc<Window>>,
    gpu: Option<Gpu>,
    egui_ctx: egui::Context,
    egui_state: Option<egui_winit::State>,
    film: Option<Film>,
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
            canvas_rect: egui::Rect::NOTHING,
            canvas_clip: egui::Rect::NOTHING,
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
    pub(super) fn reset_clock(&mut self) {
        self.time_base = self.session.sketch().next_stroke_time();
        self.opened = Instant::now();
        self.playhead.t = 0.0;
        self.selected = None;
    }

    /// The canvas picture's egui texture, once the GPU is up, when egui is
    /// to draw it (rather than the GPU copying it onto the surface).
    pub(super) fn gpu_texture(&self) -> Option<egui::TextureId> {
        self.gpu
            .as_ref()
            .filter(|g| !g.copies_canvas)
            .map(|g| g.canvas_texture)
    }

    /// The sketch time of now.
    fn now(&self) -> f64 {
        self.time_base + self.opened.elapsed().as_secs_f64()
    }

    /// A window position (logical px) in canvas px.
    pub(super) fn to_canvas(&self, p: egui::Pos2) -> (f32, f32) {
        let c = (p - self.canvas_rect.min) / self.zoom;
        (c.x, c.y)
    }

    /// A canvas point in window logical px.
    pub(super) fn to_screen(&self, x: f32, y: f32) -> egui::Pos2 {
        self.canvas_rect.min + egui::vec2(x, y) * self.zoom
    }

    fn pen_down(&mut self, p: egui::Pos2) {
        // Only on the canvas, and not under a window or menu on top of it
        // (egui's own hover state may be a frame old: the press can come
        // with the move that brought the pointer here).
        let on_top = self
            .egui_ctx
            .layer_id_at(p)
            .is_none_or(|l| l.order == egui::Order::Background);
        if !on_top || !self.canvas_rect.contains(p) || self.dialogs.any_open() {
            return;
        }
        let (x, y) = self.to_canvas(p);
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
            let (x, y) = self.to_canvas(p);
            let t = self.now();
            self.session.pen_move(x, y, t);
        }
    }

    fn pen_up(&mut self) {
        let before = self.session.clip().duration;
        if self.session.pen_up() {
            self.lifted = Some((Instant::now(), before));
            self.autosave();
        }
    }

    /// Writes the recovery file (after each finished stroke and each
    /// change).
    pub(super) fn autosave(&mut self) {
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
        let output = ctx.run_ui(raw, |ui| self.ui(ui));
        if let Some(state) = self.egui_state.as_mut() {
            state.handle_platform_output(&window, output.platform_output);
        }
        let ppp = output.pixels_per_point;
        let paint = ctx.tessellate(output.shapes, ppp);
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
        if self.last_canvas != Some(key) {
            gpu.draw_canvas(self.film.as_ref(), &empty, t, until, &self.look)?;
            self.last_canvas = Some(key);
        }
        let canvas_done = Instant::now();
        let screenshot = self.dialogs.screenshot.take();
        let mut textures = output.textures_delta;
        let on_screen = super::gpu::OnScreen {
            canvas: self.canvas_rect,
            visible: self.canvas_clip,
        };
        let presented = gpu.present(
            &paint,
            &mut textures,
            ppp,
            Some(on_screen),
            screenshot.as_deref(),
        )?;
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
                "frame n={} ms={ms:.3} ui_ms={:.3} canvas_ms={:.3} interval_ms={:.3} drawing={} t={:.4}",
                self.frame_count,
                (ui_done - start).as_secs_f64() * 1000.0,
                (canvas_done - ui_done).as_secs_f64() * 1000.0,
                interval * 1000.0,
                u8::from(self.session.is_drawing()),
                self.playhead.t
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
        let busy = moving
            || self.session.is_drawing()
            || dumping
            || output
                .viewport_output
                .get(&egui::ViewportId::ROOT)
                .is_some_and(|v| v.repaint_delay.is_zero());
        if busy {
            window.request_redraw();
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
    /// strokes changed.
    fn rebuild_film(&mut self) -> Result<(), AppError> {
        let generation = (self.session.generation(), self.interpolation);
        if self.film_generation == Some(generation) {
            return Ok(());
        }
        let Some(gpu) = self.gpu.as_mut() else {
            return Ok(());
        };
        if let Some(old) = self.film.take() {
            old.release(gpu.canvas.renderer());
        }
        if let Ok(character) = self.session.character() {
            let film = Film::new(
                gpu.canvas.renderer(),
                self.session.sketch(),
                character,
                super::curves::with_interpolation(self.session.clip(), self.interpolation),
            )
            .map_err(|e| AppError::Gpu(GpuError::Surface(e.to_string())))?;
            self.film = Some(film);
        }
        self.film_generation = Some(generation);
        Ok(())
    }

    fn log_canvas(&mut self, ppp: f32) {
        let now = (self.canvas_rect.min, self.zoom);
        if self.logged_canvas != Some(now) && self.canvas_rect.is_positive() {
            self.logged_canvas = Some(now);
            self.hooks.log(format_args!(
                "canvas x={} y={} zoom={} ppp={ppp}",
                now.0.x, now.0.y, now.1
            ));
        }
    }

    /// Opens the sketch at `path` in place of this one.
    pub(super) fn open(&mut self, path: &std::path::Path) {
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
    pub(super) fn save(&mut self, path: &std::path::Path) {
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
            if let Err(e) = crate::export::write_file(&out, &anim, &options) {
                self.status = e.to_string();
            }
        }
    }

    /// Asks before quitting with unsaved work.
    pub(super) fn request_quit(&mut self) {
        if self.session.is_dirty() {
            self.dialogs.confirm_quit = true;
            self.hooks.log(format_args!("quit asked"));
        } else {
            self.quit = true;
        }
    }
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
            .with_title(super::title(&self.session))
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
        if let Some(state) = self.egui_state.as_mut() {
            let _ = state.on_window_event(&window, &event);
        }
        let ppp = self.egui_ctx.pixels_per_point();
        let logical = |x: f64, y: f64| egui::pos2(x as f32 / ppp, y as f32 / ppp);
        match event {
            WindowEvent::CloseRequested => self.request_quit(),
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
        window.request_redraw();
    }
}
