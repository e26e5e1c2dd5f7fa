//! The window's GPU state: the surface, the device, the canvas picture and
//! egui's renderer.
//!
//! The canvas is drawn by the shared [`Renderer`] into an [`Offscreen`]
//! target on the window's own device (the same format and sample count as
//! `doodle render` on that adapter), and egui shows that picture in the
//! central panel. So zoom and pan are only the size and place of an image,
//! the panels sit beside the canvas, and a frame of the window reads back
//! exactly what `doodle render` would draw.

use crate::render::film::{Film, Look};
use crate::render::headless::{Offscreen, OffscreenOptions, Redrawn};
use crate::render::{Background, Frame, RenderError, View};
use image::RgbaImage;
use std::path::Path;
use std::sync::Arc;
use winit::window::Window;

/// Why the window could not draw.
#[derive(Debug, thiserror::Error)]
pub enum GpuError {
    #[error(
        "no graphics adapter can draw into the window (tried {tried}); install a Vulkan driver (mesa-vulkan-drivers) or GL"
    )]
    NoAdapter { tried: String },
    #[error("cannot draw into the window: {0}")]
    Surface(String),
    #[error("cannot open the graphics device: {0}")]
    Device(String),
    #[error(transparent)]
    Render(#[from] RenderError),
    #[error("cannot write the screenshot {path}: {message}")]
    Screenshot { path: String, message: String },
}

/// What became of a frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Presented {
    Shown,
    /// The surface was not ready (timeout, occluded, reconfigured after
    /// being outdated or lost): the frame is skipped, the next one drawn.
    Skipped,
}

/// The surface, the device and what is drawn with them.
pub struct Gpu {
    window: Arc<Window>,
    instance: wgpu::Instance,
    adapter: wgpu::Adapter,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    device: wgpu::Device,
    queue: wgpu::Queue,
    /// The canvas picture and the renderer that draws it.
    pub canvas: Offscreen,
    egui: egui_wgpu::Renderer,
    /// The canvas picture as egui knows it.
    pub canvas_texture: egui::TextureId,
    /// Whether the canvas picture is copied straight onto the surface
    /// (egui then draws only around and over it); otherwise egui draws it
    /// as an image, which costs a software rasterizer far more.
    pub copies_canvas: bool,
    /// The panels as last drawn, copied onto the surface while they stay
    /// the same.
    panels: Option<PanelCache>,
    /// Whether the panels are kept (`DOODLE_PANEL_CACHE=0` draws them
    /// every frame, to measure what keeping them saves).
    panels_cached: bool,
    /// How the last frame presented came by its panels (for the frame log).
    pub panels_were: PanelsWere,
}

/// How a frame's panels were drawn: what the frame log says of them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PanelsWere {
    /// Drawn into the cache, then copied.
    Drawn,
    /// Copied from the cache as they were.
    Kept,
    /// Drawn on the surface with the rest of egui's frame (no cache).
    Direct,
}

impl PanelsWere {
    pub fn as_str(self) -> &'static str {
        match self {
            PanelsWere::Drawn => "drawn",
            PanelsWere::Kept => "kept",
            PanelsWere::Direct => "direct",
        }
    }
}

/// The panels (everything egui draws outside the canvas view) drawn into
/// a texture of the surface's size and kept while their triangles stay the
/// same: a software rasterizer then draws, each frame, only the overlay on
/// the canvas, and copies the rest (a copy costs a small part of drawing
/// the panels' text again).
struct PanelCache {
    texture: wgpu::Texture,
    /// What was drawn into it, primitive by primitive; `None` when it
    /// must be drawn whole.
    drawn: Option<Vec<Piece>>,
}

/// One of egui's primitives as drawn into the panels' cache: its
/// fingerprint and the rectangle (logical px) it can have coloured.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Piece {
    print: u64,
    reach: egui::Rect,
}

/// When the panels change, only the rectangles where their primitives
/// changed are drawn again (the motions list growing by a line, the
/// timeline's spans), each cleared to the background and every primitive
/// drawn again clipped to it, in order: what a whole redraw makes there.
/// Past this many rectangles (after merging those that overlap) they are
/// drawn as one, their bounds.
const MAX_DIRTY_RECTS: usize = 8;
/// And when the rectangles cover more than this share of the window, the
/// panels are drawn whole: clipping saves nothing then.
const MAX_DIRTY_SHARE: f32 = 0.6;

/// Each primitive's [`Piece`].
fn pieces(primitives: &[egui::ClippedPrimitive]) -> Vec<Piece> {
    primitives
        .iter()
        .map(|p| {
            let reach = match &p.primitive {
                egui::epaint::Primitive::Mesh(mesh) => {
                    // One pixel more each side: a triangle's antialiased
                    // edge and the rounding of the scissor.
                    p.clip_rect.intersect(mesh.calc_bounds().expand(1.0))
                }
                egui::epaint::Primitive::Callback(_) => p.clip_rect,
            };
            Piece {
                print: fingerprint(std::slice::from_ref(p)),
                reach,
            }
        })
        .collect()
}

/// Where `now` differs from `was`: the rectangles, whole pixels at
/// `ppp`, that the primitives that changed (or came or went) covered or
/// cover; `None` to draw everything.
fn dirty_rects(
    was: &[Piece],
    now: &[Piece],
    ppp: f32,
    screen: egui::Rect,
) -> Option<Vec<egui::Rect>> {
    let mut rects: Vec<egui::Rect> = Vec::new();
    for i in 0..was.len().max(now.len()) {
        let (a, b) = (was.get(i), now.get(i));
        if a == b {
            continue;
        }
        for piece in [a, b].into_iter().flatten() {
            let r = piece.reach.intersect(screen);
            if r.is_positive() {
                rects.push(r);
            }
        }
    }
    // Overlapping rectangles become their bounds, until none overlap.
    let mut merged = true;
    while merged {
        merged = false;
        'outer: for i in 0..rects.len() {
            for j in i + 1..rects.len() {
                if rects[i].intersects(rects[j]) {
                    rects[i] = rects[i].union(rects[j]);
                    rects.swap_remove(j);
                    merged = true;
                    break 'outer;
                }
            }
        }
    }
    if rects.len() > MAX_DIRTY_RECTS {
        let all = rects.iter().fold(egui::Rect::NOTHING, |a, r| a.union(*r));
        rects = vec![all];
    }
    let area: f32 = rects.iter().map(|r| r.area()).sum();
    if area > MAX_DIRTY_SHARE * screen.area() {
        return None;
    }
    // Whole physical pixels, so the scissor egui sets is the rectangle.
    let snap = |v: f32, round: fn(f32) -> f32| round(v * ppp) / ppp;
    Some(
        rects
            .into_iter()
            .map(|r| {
                egui::Rect::from_min_max(
                    egui::pos2(snap(r.min.x, f32::floor), snap(r.min.y, f32::floor)),
                    egui::pos2(snap(r.max.x, f32::ceil), snap(r.max.y, f32::ceil)),
                )
            })
            .collect(),
    )
}

/// The primitives that draw `panels` again within `rects` only: each
/// rectangle cleared to the background colour, then every primitive that
/// reaches into it, clipped to it.
fn clipped_to(
    panels: &[egui::ClippedPrimitive],
    reach: &[Piece],
    rects: &[egui::Rect],
) -> Vec<egui::ClippedPrimitive> {
    let [r, g, b, _] = BACKGROUND_RGB;
    let mut out = Vec::new();
    for &rect in rects {
        let mut clear = egui::Mesh::default();
        clear.add_colored_rect(rect, egui::Color32::from_rgb(r, g, b));
        out.push(egui::ClippedPrimitive {
            clip_rect: rect,
            primitive: egui::epaint::Primitive::Mesh(clear),
        });
        for (p, piece) in panels.iter().zip(reach) {
            let clip = p.clip_rect.intersect(rect);
            if clip.is_positive() && piece.reach.intersects(rect) {
                out.push(egui::ClippedPrimitive {
                    clip_rect: clip,
                    primitive: p.primitive.clone(),
                });
            }
        }
    }
    out
}

/// egui's output for one frame, and where on it the canvas overlay starts
/// (`None`: the overlay is not last, e.g. under a dialog or a menu, so the
/// panels cannot be kept apart from it).
pub struct Paint<'a> {
    pub primitives: &'a [egui::ClippedPrimitive],
    pub overlay_from: Option<usize>,
}

/// A hash of triangles: equal triangles, equal fingerprint.
fn fingerprint(primitives: &[egui::ClippedPrimitive]) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    for p in primitives {
        for v in [p.clip_rect.min, p.clip_rect.max] {
            (v.x.to_bits(), v.y.to_bits()).hash(&mut h);
        }
        match &p.primitive {
            egui::epaint::Primitive::Mesh(mesh) => {
                mesh.texture_id.hash(&mut h);
                mesh.indices.hash(&mut h);
                for v in &mesh.vertices {
                    (v.pos.x.to_bits(), v.pos.y.to_bits()).hash(&mut h);
                    (v.uv.x.to_bits(), v.uv.y.to_bits()).hash(&mut h);
                    v.color.to_array().hash(&mut h);
                }
            }
            // A callback draws what it likes: never the same twice.
            egui::epaint::Primitive::Callback(_) => h.write_u64(rand_u64()),
        }
    }
    h.finish()
}

/// Whether egui's texture changes can alter what the cached panels show.
///
/// The font atlas grows a few glyphs at a time as new text (a label, a
/// number at a new subpixel offset) appears: a delta with a position
/// writes only atlas space nothing used before, so the panels drawn from
/// the old atlas look the same with the new one, and a panel that uses
/// the new glyphs has new triangles (a new fingerprint) anyway. Keeping
/// the panels through those deltas matters: while the character plays, the
/// live time's digits bring one every few frames, and each would draw all
/// the panels again. A whole texture replaced (no position: the atlas
/// made anew, or a new image) or freed may change anything.
fn stales_panels(textures: &egui::TexturesDelta) -> bool {
    !textures.free.is_empty() || textures.set.values().flatten().any(|d| d.pos.is_none())
}

/// A number that differs on each call (for what must never match).
fn rand_u64() -> u64 {
    use std::sync::atomic::{AtomicU64, Ordering};
    static N: AtomicU64 = AtomicU64::new(0);
    N.fetch_add(1, Ordering::Relaxed) ^ 0x9e37_79b9_7f4a_7c15
}

/// The colour around the canvas and under the panels: egui's dark panel
/// colour (27, 27, 27), as the surface is cleared to it.
pub const BACKGROUND: wgpu::Color = wgpu::Color {
    r: BACKGROUND_RGB[0] as f64 / 255.0,
    g: BACKGROUND_RGB[1] as f64 / 255.0,
    b: BACKGROUND_RGB[2] as f64 / 255.0,
    a: 1.0,
};
const BACKGROUND_RGB: [u8; 4] = [27, 27, 27, 255];

/// Where the canvas is on screen, in logical px: its whole rectangle, and
/// the part of it that is visible (inside the scrolled view).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OnScreen {
    pub canvas: egui::Rect,
    pub visible: egui::Rect,
}

impl Gpu {
    /// Opens a device that can draw into `window`: Vulkan first, then GL
    /// (`WGPU_BACKEND` overrides), as the headless renderer does.
    pub fn new(window: Arc<Window>, canvas: (u32, u32)) -> Result<Gpu, GpuError> {
        let tries = match wgpu::Backends::from_env() {
            Some(chosen) => vec![chosen],
            None => vec![wgpu::Backends::VULKAN, wgpu::Backends::GL],
        };
        let tried = format!("{tries:?}");
        let mut found = None;
        for backends in tries {
            // GL needs the display to make its context; Vulkan does not.
            let mut desc = wgpu::InstanceDescriptor::new_with_display_handle_from_env(Box::new(
                window.clone(),
            ));
            desc.backends = backends;
            let instance = wgpu::Instance::new(desc);
            let Ok(surface) = instance.create_surface(window.clone()) else {
                continue;
            };
            let request = |fallback| {
                pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
                    power_preference: wgpu::PowerPreference::HighPerformance,
                    force_fallback_adapter: fallback,
                    compatible_surface: Some(&surface),
                    ..Default::default()
                }))
                .ok()
            };
            if let Some(adapter) = request(false).or_else(|| request(true)) {
                found = Some((instance, surface, adapter));
                break;
            }
        }
        let (instance, surface, adapter) = found.ok_or(GpuError::NoAdapter { tried })?;
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("doodle window"),
            required_features: wgpu::Features::empty(),
            required_limits: adapter.limits(),
            ..Default::default()
        }))
        .map_err(|e| GpuError::Device(e.to_string()))?;
        let size = window.inner_size();
        let config = configuration(&surface, &adapter, size.width, size.height)?;
        surface.configure(&device, &config);
        let copies_canvas = config.usage.contains(wgpu::TextureUsages::COPY_DST)
            && matches!(
                config.format.remove_srgb_suffix(),
                wgpu::TextureFormat::Rgba8Unorm | wgpu::TextureFormat::Bgra8Unorm
            );
        let canvas_format = if copies_canvas {
            config.format.remove_srgb_suffix()
        } else {
            crate::render::headless::FORMAT
        };
        let canvas = Offscreen::on_device(
            &adapter,
            device.clone(),
            queue.clone(),
            OffscreenOptions {
                width: canvas.0.max(1),
                height: canvas.1.max(1),
                sample_count: None,
            },
            canvas_format,
        )?;
        let mut egui = egui_wgpu::Renderer::new(
            &device,
            config.format,
            egui_wgpu::RendererOptions {
                msaa_samples: 1,
                depth_stencil_format: None,
                // Exact colours: a screenshot shows what was drawn.
                dithering: false,
                predictable_texture_filtering: false,
            },
        );
        let canvas_texture =
            egui.register_native_texture(&device, canvas.picture(), wgpu::FilterMode::Linear);
        Ok(Gpu {
            window,
            instance,
            adapter,
            surface,
            config,
            device,
            queue,
            canvas,
            egui,
            canvas_texture,
            copies_canvas,
            panels: None,
            panels_cached: std::env::var_os("DOODLE_PANEL_CACHE").is_none_or(|v| v != "0"),
            panels_were: PanelsWere::Direct,
        })
    }

    /// Which adapter draws, e.g. "llvmpipe (LLVM 19) on Vulkan".
    pub fn adapter_name(&self) -> String {
        let info = self.adapter.get_info();
        format!(
            "{} on {:?}, {:?} {:?}",
            info.name, info.backend, self.config.present_mode, self.config.format
        )
    }

    /// The window's new size in physical pixels.
    pub fn resize(&mut self, width: u32, height: u32) {
        if width > 0 && height > 0 {
            self.config.width = width;
            self.config.height = height;
            self.surface.configure(&self.device, &self.config);
        }
    }

    /// The canvas picture's size in pixels (the canvas at the zoom and the
    /// screen's pixel density).
    pub fn set_canvas_size(&mut self, width: u32, height: u32) -> Result<(), GpuError> {
        let (width, height) = (width.max(1), height.max(1));
        if self.canvas.size() != (width, height) {
            self.canvas.resize(width, height)?;
            self.egui.update_egui_texture_from_wgpu_texture(
                &self.device,
                self.canvas.picture(),
                wgpu::FilterMode::Linear,
                self.canvas_texture,
            );
        }
        Ok(())
    }

    /// Draws the canvas at clip time `t`, the trail up to `trail_until`;
    /// without a film (a character that cannot be read), paper and ground.
    /// Submitted, not waited for: the frame's panels are prepared while
    /// the GPU draws it, and the surface's copy of it is queued after.
    pub fn draw_canvas(
        &mut self,
        film: Option<&Film>,
        empty: &EmptyCanvas,
        t: f32,
        trail_until: f32,
        look: &Look,
    ) -> Result<Redrawn, GpuError> {
        // Again only where it changed: while the character plays, the
        // rectangle it moves through (`Offscreen::submit_changed`).
        let canvas = &mut self.canvas;
        Ok(match film {
            Some(film) => film.frame(t, trail_until, look, |frame| canvas.submit_changed(frame))?,
            None => canvas.submit_changed(&empty.frame())?,
        })
    }

    /// The canvas drawn at clip time `t` and read back: the frames of
    /// `DOODLE_FRAMES`, pixel for pixel what `doodle render` draws.
    pub fn capture_canvas(
        &mut self,
        film: &Film,
        t: f32,
        trail_until: f32,
        look: &Look,
    ) -> Result<RgbaImage, GpuError> {
        let canvas = &mut self.canvas;
        Ok(film.frame(t, trail_until, look, |frame| canvas.render(frame))?)
    }

    /// Draws egui's frame (the canvas picture inside it) on the surface and
    /// presents it; `screenshot`: also writes the window's picture there.
    pub fn present(
        &mut self,
        paint: Paint,
        textures: &mut egui::TexturesDelta,
        pixels_per_point: f32,
        on_screen: Option<OnScreen>,
        screenshot: Option<&Path>,
    ) -> Result<Presented, GpuError> {
        // egui's textures (its font atlas) change even in a skipped frame;
        // the panels drawn with the old ones may then be stale.
        if stales_panels(textures)
            && let Some(cache) = self.panels.as_mut()
        {
            cache.drawn = None;
        }
        for (id, deltas) in &textures.set {
            for delta in deltas {
                self.egui
                    .update_texture(&self.device, &self.queue, *id, delta);
            }
        }
        let presented = self.present_frame(paint, pixels_per_point, on_screen, screenshot);
        for id in &textures.free {
            self.egui.free_texture(id);
        }
        textures.clear();
        presented
    }

    fn present_frame(
        &mut self,
        paint: Paint,
        pixels_per_point: f32,
        on_screen: Option<OnScreen>,
        screenshot: Option<&Path>,
    ) -> Result<Presented, GpuError> {
        let texture = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t) => t,
            wgpu::CurrentSurfaceTexture::Suboptimal(t) => {
                // Shown, then reconfigured for the next frame.
                self.surface.configure(&self.device, &self.config);
                t
            }
            wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => {
                return Ok(Presented::Skipped);
            }
            wgpu::CurrentSurfaceTexture::Outdated => {
                self.surface.configure(&self.device, &self.config);
                return Ok(Presented::Skipped);
            }
            wgpu::CurrentSurfaceTexture::Lost => {
                self.surface = self
                    .instance
                    .create_surface(self.window.clone())
                    .map_err(|e| GpuError::Surface(e.to_string()))?;
                self.surface.configure(&self.device, &self.config);
                return Ok(Presented::Skipped);
            }
            wgpu::CurrentSurfaceTexture::Validation => {
                return Err(GpuError::Surface(
                    "the surface texture failed validation".into(),
                ));
            }
        };
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: [self.config.width, self.config.height],
            pixels_per_point,
        };
        let view = texture.texture.create_view(&Default::default());
        let background = BACKGROUND;
        let copy = on_screen
            .filter(|_| self.copies_canvas)
            .and_then(|o| self.canvas_copy(o, pixels_per_point));
        // The panels from their cache where they can be kept apart from
        // the overlay; otherwise all of egui's frame in one pass.
        let cached = copy.is_some() && paint.overlay_from.is_some() && self.panels_cached;
        let (under, over) = match paint.overlay_from {
            Some(i) if cached => paint.primitives.split_at(i),
            _ => (&[][..], paint.primitives),
        };
        self.panels_were = if !cached {
            PanelsWere::Direct
        } else if self.draw_panels(under, &screen) {
            PanelsWere::Drawn
        } else {
            PanelsWere::Kept
        };
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("doodle window"),
            });
        let extra =
            self.egui
                .update_buffers(&self.device, &self.queue, &mut encoder, over, &screen);
        if let Some((from, to, size)) = copy {
            // The panels (or a clear), the canvas picture in its place,
            // then egui on top (its labels over the canvas).
            match self.panels.as_ref().filter(|_| cached) {
                Some(cache) => encoder.copy_texture_to_texture(
                    cache.texture.as_image_copy(),
                    texture.texture.as_image_copy(),
                    cache.texture.size(),
                ),
                None => drop(encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("doodle clear"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: &view,
                        resolve_target: None,
                        depth_slice: None,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(background),
                            store: wgpu::StoreOp::Store,
                        },
                    })],
                    ..Default::default()
                })),
            }
            encoder.copy_texture_to_texture(
                wgpu::TexelCopyTextureInfo {
                    texture: self.canvas.picture_texture(),
                    mip_level: 0,
                    origin: from,
                    aspect: wgpu::TextureAspect::All,
                },
                wgpu::TexelCopyTextureInfo {
                    texture: &texture.texture,
                    mip_level: 0,
                    origin: to,
                    aspect: wgpu::TextureAspect::All,
                },
                size,
            );
        }
        {
            let mut pass = encoder
                .begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("doodle egui"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: &view,
                        resolve_target: None,
                        depth_slice: None,
                        ops: wgpu::Operations {
                            load: if copy.is_some() {
                                wgpu::LoadOp::Load
                            } else {
                                wgpu::LoadOp::Clear(background)
                            },
                            store: wgpu::StoreOp::Store,
                        },
                    })],
                    ..Default::default()
                })
                .forget_lifetime();
            self.egui.render(&mut pass, over, &screen);
        }
        let readback = screenshot.map(|_| self.copy_out(&mut encoder, &texture.texture));
        self.queue
            .submit(extra.into_iter().chain([encoder.finish()]));
        if let (Some(path), Some(buffer)) = (screenshot, readback) {
            self.write_screenshot(path, &buffer, texture.texture.format())?;
        }
        self.window.pre_present_notify();
        self.queue.present(texture);
        Ok(Presented::Shown)
    }

    /// Draws the panels into their cache, unless it holds them already
    /// (its own submission: egui's renderer holds one frame's buffers at a
    /// time, and the overlay's come after). Returns whether it drew.
    fn draw_panels(
        &mut self,
        panels: &[egui::ClippedPrimitive],
        screen: &egui_wgpu::ScreenDescriptor,
    ) -> bool {
        let size = wgpu::Extent3d {
            width: self.config.width,
            height: self.config.height,
            depth_or_array_layers: 1,
        };
        if self
            .panels
            .as_ref()
            .is_none_or(|c| c.texture.size() != size)
        {
            let texture = self.device.create_texture(&wgpu::TextureDescriptor {
                label: Some("doodle panels"),
                size,
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: self.config.format,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
                view_formats: &[],
            });
            self.panels = Some(PanelCache {
                texture,
                drawn: None,
            });
        }
        let now = pieces(panels);
        let Some(cache) = self.panels.as_mut() else {
            return false;
        };
        if cache.drawn.as_ref() == Some(&now) {
            return false;
        }
        let whole = egui::Rect::from_min_size(
            egui::Pos2::ZERO,
            egui::vec2(size.width as f32, size.height as f32) / screen.pixels_per_point,
        );
        let rects = cache
            .drawn
            .as_ref()
            .and_then(|was| dirty_rects(was, &now, screen.pixels_per_point, whole));
        let clipped;
        let (primitives, load) = match &rects {
            Some(rects) => {
                clipped = clipped_to(panels, &now, rects);
                (&clipped[..], wgpu::LoadOp::Load)
            }
            None => (panels, wgpu::LoadOp::Clear(BACKGROUND)),
        };
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("doodle panels"),
            });
        let extra =
            self.egui
                .update_buffers(&self.device, &self.queue, &mut encoder, primitives, screen);
        let view = cache.texture.create_view(&Default::default());
        {
            let mut pass = encoder
                .begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("doodle panels"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: &view,
                        resolve_target: None,
                        depth_slice: None,
                        ops: wgpu::Operations {
                            load,
                            store: wgpu::StoreOp::Store,
                        },
                    })],
                    ..Default::default()
                })
                .forget_lifetime();
            self.egui.render(&mut pass, primitives, screen);
        }
        self.queue
            .submit(extra.into_iter().chain([encoder.finish()]));
        cache.drawn = Some(now);
        true
    }

    /// The part of the canvas picture to copy, and where to on the surface:
    /// (origin in the picture, origin on the surface, size), in pixels.
    fn canvas_copy(
        &self,
        on: OnScreen,
        ppp: f32,
    ) -> Option<(wgpu::Origin3d, wgpu::Origin3d, wgpu::Extent3d)> {
        let screen = egui::Rect::from_min_size(
            egui::Pos2::ZERO,
            egui::vec2(self.config.width as f32, self.config.height as f32) / ppp,
        );
        let shown = on.canvas.intersect(on.visible).intersect(screen);
        if !shown.is_positive() {
            return None;
        }
        let px = |v: f32| (v * ppp).round().max(0.0) as u32;
        let (pw, ph) = self.canvas.size();
        let (sx, sy) = (
            px(shown.min.x - on.canvas.min.x),
            px(shown.min.y - on.canvas.min.y),
        );
        let (dx, dy) = (px(shown.min.x), px(shown.min.y));
        let w = px(shown.width())
            .min(pw.saturating_sub(sx))
            .min(self.config.width.saturating_sub(dx));
        let h = px(shown.height())
            .min(ph.saturating_sub(sy))
            .min(self.config.height.saturating_sub(dy));
        (w > 0 && h > 0).then_some((
            wgpu::Origin3d { x: sx, y: sy, z: 0 },
            wgpu::Origin3d { x: dx, y: dy, z: 0 },
            wgpu::Extent3d {
                width: w,
                height: h,
                depth_or_array_layers: 1,
            },
        ))
    }

    /// Copies the surface texture into a buffer to read back.
    fn copy_out(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        texture: &wgpu::Texture,
    ) -> wgpu::Buffer {
        let (w, h) = (self.config.width, self.config.height);
        let row = crate::render::headless::padded_row_bytes(w);
        let buffer = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("doodle screenshot"),
            size: u64::from(row) * u64::from(h),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        encoder.copy_texture_to_buffer(
            texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(row),
                    rows_per_image: Some(h),
                },
            },
            wgpu::Extent3d {
                width: w,
                height: h,
                depth_or_array_layers: 1,
            },
        );
        buffer
    }

    fn write_screenshot(
        &self,
        path: &Path,
        buffer: &wgpu::Buffer,
        format: wgpu::TextureFormat,
    ) -> Result<(), GpuError> {
        let fail = |message: String| GpuError::Screenshot {
            path: path.display().to_string(),
            message,
        };
        let (w, h) = (self.config.width, self.config.height);
        let row = crate::render::headless::padded_row_bytes(w) as usize;
        let slice = buffer.slice(..);
        let (send, receive) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let _ = send.send(r);
        });
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| fail(e.to_string()))?;
        receive
            .recv()
            .map_err(|e| fail(e.to_string()))?
            .map_err(|e| fail(e.to_string()))?;
        let bgra = matches!(
            format,
            wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb
        );
        let mut pixels = Vec::with_capacity(w as usize * h as usize * 4);
        {
            let data = slice.get_mapped_range().map_err(|e| fail(e.to_string()))?;
            for chunk in data.chunks(row).take(h as usize) {
                for p in chunk[..w as usize * 4].chunks_exact(4) {
                    let [r, g, b] = if bgra {
                        [p[2], p[1], p[0]]
                    } else {
                        [p[0], p[1], p[2]]
                    };
                    pixels.extend_from_slice(&[r, g, b, 255]);
                }
            }
        }
        buffer.unmap();
        let image = RgbaImage::from_raw(w, h, pixels).ok_or_else(|| fail("wrong size".into()))?;
        crate::render::output::write_png(path, &image).map_err(|e| fail(e.to_string()))
    }
}

/// A canvas with no character to draw: paper, the ground line and the
/// terrain (a mesh from `Mesh::terrain`, when the sketch has any).
pub struct EmptyCanvas {
    pub canvas: (f32, f32),
    pub ground: f32,
    pub terrain: Option<crate::render::MeshHandle>,
}

impl EmptyCanvas {
    fn frame(&self) -> Frame<'static> {
        Frame {
            view: View::fit(self.canvas.0, self.canvas.1),
            background: Background::Paper,
            ground: Some(self.ground),
            terrain: self.terrain,
            trail: &[],
            figures: &[],
        }
    }
}

/// The surface's settings: a plain (not sRGB) format, as egui blends in
/// gamma space; copyable where the surface allows it, for screenshots.
fn configuration(
    surface: &wgpu::Surface,
    adapter: &wgpu::Adapter,
    width: u32,
    height: u32,
) -> Result<wgpu::SurfaceConfiguration, GpuError> {
    let caps = surface.get_capabilities(adapter);
    let format = caps
        .formats
        .iter()
        .copied()
        .find(|f| !f.is_srgb())
        .or_else(|| caps.formats.first().copied())
        .ok_or_else(|| GpuError::Surface("the surface offers no format".into()))?;
    // Copyable to (the canvas picture goes on by a copy) and from (for
    // screenshots) where the surface allows it.
    let usage = wgpu::TextureUsages::RENDER_ATTACHMENT
        | (caps.usages & (wgpu::TextureUsages::COPY_SRC | wgpu::TextureUsages::COPY_DST));
    Ok(wgpu::SurfaceConfiguration {
        usage,
        format,
        color_space: wgpu::SurfaceColorSpace::Auto,
        width: width.max(1),
        height: height.max(1),
        // Fifo waits for the display; on a software driver under Xvfb
        // there is no vblank, and latency matters more than tearing.
        present_mode: [wgpu::PresentMode::Mailbox, wgpu::PresentMode::Immediate]
            .into_iter()
            .find(|m| caps.present_modes.contains(m) && std::env::var_os("DOODLE_VSYNC").is_none())
            .unwrap_or(wgpu::PresentMode::AutoVsync),
        desired_maximum_frame_latency: 1,
        alpha_mode: caps
            .alpha_modes
            .first()
            .copied()
            .unwrap_or(wgpu::CompositeAlphaMode::Auto),
        view_formats: vec![],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn piece(print: u64, x0: f32, y0: f32, x1: f32, y1: f32) -> Piece {
        Piece {
            print,
            reach: egui::Rect::from_min_max(egui::pos2(x0, y0), egui::pos2(x1, y1)),
        }
    }

    const SCREEN: egui::Rect = egui::Rect {
        min: egui::Pos2::ZERO,
        max: egui::pos2(1000.0, 500.0),
    };

    #[test]
    fn only_what_changed_is_drawn_again() {
        let was = [
            piece(1, 0.0, 0.0, 100.0, 500.0),
            piece(2, 900.0, 10.0, 950.0, 20.5),
        ];
        // The second primitive changed and moved: where it was and is,
        // merged as they overlap, in whole pixels.
        let now = [was[0], piece(3, 905.0, 15.0, 960.0, 30.0)];
        let rects = dirty_rects(&was, &now, 1.0, SCREEN).unwrap();
        assert_eq!(
            rects,
            vec![egui::Rect::from_min_max(
                egui::pos2(900.0, 10.0),
                egui::pos2(960.0, 30.0)
            )]
        );
        // Nothing changed: nothing to draw.
        assert_eq!(dirty_rects(&was, &was, 1.0, SCREEN), Some(vec![]));
        // A primitive gone: where it was.
        let rects = dirty_rects(&was, &was[..1], 1.0, SCREEN).unwrap();
        assert_eq!(
            rects,
            vec![egui::Rect::from_min_max(
                egui::pos2(900.0, 10.0),
                egui::pos2(950.0, 21.0)
            )]
        );
    }

    #[test]
    fn most_of_the_window_changed_is_drawn_whole() {
        let was = [piece(1, 0.0, 0.0, 800.0, 500.0)];
        let now = [piece(2, 0.0, 0.0, 800.0, 500.0)];
        assert_eq!(dirty_rects(&was, &now, 1.0, SCREEN), None);
    }
}
