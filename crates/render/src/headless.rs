//! Rendering without a window: a device of its own, an offscreen target,
//! pixels read back as an [`image::RgbaImage`].
//!
//! The device comes from Vulkan, else GL (`WGPU_BACKEND` overrides), and
//! any adapter will do, a software one included: Mesa's lavapipe is what CI
//! renders on. No adapter at all is [`RenderError::NoAdapter`], whose
//! message says which driver to install.

use super::gpu::{
    Background, Frame, MeshHandle, RenderError, Renderer, TrailDraw, supported_sample_count,
};
use super::view::View;
use doodle_figure::rig::Rigid2;
use doodle_figure::skin::Skinning;
use image::RgbaImage;
use std::sync::{Arc, Mutex};

/// The offscreen colour format: plain 8-bit RGBA, blended in sRGB space
/// like most 2D drawing, so a palette colour reads back exactly.
pub const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// What to open.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OffscreenOptions {
    pub width: u32,
    pub height: u32,
    /// Samples per pixel; `None`: 4 where the adapter supports it, else 1.
    pub sample_count: Option<u32>,
}

/// An offscreen target with its own device and renderer.
pub struct Offscreen {
    device: wgpu::Device,
    queue: wgpu::Queue,
    info: wgpu::AdapterInfo,
    renderer: Renderer,
    /// [`FORMAT`], or the window's surface format for a window's canvas.
    format: wgpu::TextureFormat,
    width: u32,
    height: u32,
    /// The multisampled target, when drawing with more than one sample.
    msaa: Option<wgpu::TextureView>,
    /// Resolves a partial redraw's region alone (`shaders/resolve.wgsl`),
    /// when drawing with more than one sample.
    resolver: Option<Resolver>,
    /// The single-sample picture that is copied out.
    resolve: wgpu::Texture,
    resolve_view: wgpu::TextureView,
    readback: wgpu::Buffer,
    /// Bytes per row in `readback`: 4 × width rounded up to 256.
    padded_row: u32,
    /// wgpu reports validation errors to a handler that panics by
    /// default; this one keeps the message for [`RenderError::Gpu`].
    errors: Arc<Mutex<Option<String>>>,
    /// What the picture (and the samples and depths behind it) show: the
    /// last frame drawn, for [`Offscreen::submit_changed`].
    last: Option<Drawn>,
    /// Frames [`Offscreen::submit_changed`] drew in part or not at all.
    partial: u64,
}

/// A frame as drawn, owned, to compare the next with.
#[derive(Clone, Debug, PartialEq)]
struct Drawn {
    /// The renderer's [`Renderer::epoch`]: while it stays, every handle
    /// drawn shows what it showed.
    epoch: u64,
    view: View,
    background: Background,
    ground: Option<f32>,
    terrain: Option<MeshHandle>,
    trail: Vec<TrailDraw>,
    figures: Vec<(MeshHandle, Vec<Rigid2>, f32, Skinning)>,
}

impl Drawn {
    fn of(frame: &Frame, epoch: u64) -> Drawn {
        Drawn {
            epoch,
            view: frame.view,
            background: frame.background,
            ground: frame.ground,
            terrain: frame.terrain,
            trail: frame.trail.to_vec(),
            figures: frame
                .figures
                .iter()
                .map(|f| (f.mesh, f.pose.bones.clone(), f.alpha, f.skinning))
                .collect(),
        }
    }

    /// When `now` differs from this picture only in the figures' poses and
    /// in doodle strokes added after the trail's last (a finished stroke),
    /// the added strokes (often none): then only where the figures were and
    /// are, and where the added strokes lie, has changed. `None` when more
    /// changed.
    fn strokes_added<'a>(&self, now: &'a Drawn) -> Option<&'a [TrailDraw]> {
        let key = |t: &TrailDraw| (t.mesh, t.until.to_bits());
        let kept = now.trail.get(..self.trail.len())?;
        let same = self.epoch == now.epoch
            && self.view == now.view
            && self.background == now.background
            && self.ground.map(f32::to_bits) == now.ground.map(f32::to_bits)
            && self.terrain == now.terrain
            && self.figures.len() == now.figures.len()
            && self.trail.iter().map(key).eq(kept.iter().map(key));
        same.then(|| &now.trail[self.trail.len()..])
    }
}

/// How much of the picture [`Offscreen::submit_changed`] drew again.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Redrawn {
    /// All of it (the first frame, or more than the figures changed).
    Whole,
    /// The rectangle the moving figures were and are in.
    Part,
    /// Nothing: the picture already showed the frame.
    Nothing,
}

impl Redrawn {
    /// A word for the window's frame log.
    pub fn as_str(self) -> &'static str {
        match self {
            Redrawn::Whole => "whole",
            Redrawn::Part => "part",
            Redrawn::Nothing => "none",
        }
    }
}

/// Set `DOODLE_PARTIAL=0` to draw every window frame whole (to measure
/// what [`Offscreen::submit_changed`] saves).
fn partial_redraws() -> bool {
    std::env::var("DOODLE_PARTIAL").map_or(true, |v| v != "0")
}

impl Offscreen {
    /// A `width` × `height` target, 4× MSAA where supported.
    pub fn new(width: u32, height: u32) -> Result<Self, RenderError> {
        Self::with_options(OffscreenOptions {
            width,
            height,
            sample_count: None,
        })
    }

    pub fn with_options(options: OffscreenOptions) -> Result<Self, RenderError> {
        let (adapter, device, queue) = open()?;
        Self::on_device(&adapter, device, queue, options, FORMAT)
    }

    /// An offscreen target on a device the caller opened: the window draws
    /// its canvas here, with the same renderer settings as a headless
    /// render on that adapter, in the surface's `format` (RGBA or BGRA, 8
    /// bits, not sRGB) so the picture can be copied onto the surface.
    /// Pictures read back are RGBA whatever the format.
    pub fn on_device(
        adapter: &wgpu::Adapter,
        device: wgpu::Device,
        queue: wgpu::Queue,
        options: OffscreenOptions,
        format: wgpu::TextureFormat,
    ) -> Result<Self, RenderError> {
        let info = adapter.get_info();
        let sample_count = match options.sample_count {
            Some(n) if n > 1 && supported_sample_count(adapter, format) < n => 1,
            Some(n) => n,
            None => supported_sample_count(adapter, format),
        };
        let errors = Arc::new(Mutex::new(None));
        let sink = errors.clone();
        device.on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
            if let Ok(mut slot) = sink.lock() {
                slot.get_or_insert_with(|| e.to_string());
            }
        }));
        let renderer = Renderer::new(&device, &queue, format, sample_count)?;
        let max = device.limits().max_texture_dimension_2d;
        check_size(options.width, options.height, max)?;
        let targets = Targets::new(&device, options.width, options.height, sample_count, format);
        // Only on a software rasterizer, where resolving the whole target
        // costs more than drawing a playing character's region, and where
        // the shader's resolve is the render pass's to the bit (tested on
        // lavapipe: `tests/render_partial.rs`); a GPU resolves in its own
        // way, cheaply.
        let resolver = targets
            .msaa
            .as_ref()
            .filter(|_| info.device_type == wgpu::DeviceType::Cpu)
            .map(|msaa| Resolver::new(&device, format, msaa));
        let offscreen = Offscreen {
            resolver,
            device,
            queue,
            info,
            renderer,
            format,
            width: options.width,
            height: options.height,
            msaa: targets.msaa,
            resolve: targets.resolve,
            resolve_view: targets.resolve_view,
            readback: targets.readback,
            padded_row: targets.padded_row,
            errors,
            last: None,
            partial: 0,
        };
        offscreen.take_error()?;
        Ok(offscreen)
    }

    /// The renderer, to upload meshes and set the palette.
    pub fn renderer(&mut self) -> &mut Renderer {
        &mut self.renderer
    }

    /// The device, for work beside the renderer's (and benchmarks).
    pub fn device(&self) -> &wgpu::Device {
        &self.device
    }

    pub fn queue(&self) -> &wgpu::Queue {
        &self.queue
    }

    /// Which adapter draws (name, backend, whether it is a CPU device).
    pub fn adapter_info(&self) -> &wgpu::AdapterInfo {
        &self.info
    }

    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    pub fn sample_count(&self) -> u32 {
        self.renderer.sample_count()
    }

    /// A new picture size; meshes stay uploaded.
    pub fn resize(&mut self, width: u32, height: u32) -> Result<(), RenderError> {
        check_size(width, height, self.device.limits().max_texture_dimension_2d)?;
        let t = Targets::new(
            &self.device,
            width,
            height,
            self.sample_count(),
            self.format,
        );
        (self.width, self.height) = (width, height);
        if let (Some(resolver), Some(msaa)) = (self.resolver.as_mut(), t.msaa.as_ref()) {
            resolver.bind(&self.device, msaa);
        }
        self.msaa = t.msaa;
        self.resolve = t.resolve;
        self.resolve_view = t.resolve_view;
        self.readback = t.readback;
        self.padded_row = t.padded_row;
        self.last = None;
        Ok(())
    }

    /// The single-sample picture the last draw made (for a window to show).
    pub fn picture(&self) -> &wgpu::TextureView {
        &self.resolve_view
    }

    /// The same picture as a texture, to copy from.
    pub fn picture_texture(&self) -> &wgpu::Texture {
        &self.resolve
    }

    /// Draws `frame` and waits for the GPU to finish.
    pub fn draw(&mut self, frame: &Frame) -> Result<(), RenderError> {
        let encoder = self.encode(frame)?;
        self.queue.submit([encoder.finish()]);
        self.wait()?;
        self.take_error()
    }

    /// Submits the drawing of `frame` and returns without waiting for the
    /// GPU. Work submitted to the same queue later (the window's copy of
    /// the picture onto its surface) runs after it, so the caller's own
    /// work overlaps the rasterizing; on a software rasterizer that is most
    /// of a frame. A GPU error in this frame is reported by the next call.
    pub fn submit(&mut self, frame: &Frame) -> Result<(), RenderError> {
        self.take_error()?;
        let encoder = self.encode(frame)?;
        self.queue.submit([encoder.finish()]);
        Ok(())
    }

    /// Draws `frame` and reads the picture back. With a transparent
    /// background the pixels come back straight (not premultiplied), as
    /// PNG wants them.
    pub fn render(&mut self, frame: &Frame) -> Result<RgbaImage, RenderError> {
        let encoder = self.encode(frame)?;
        self.read_picture(encoder, frame)
    }

    /// Copies the picture out after `encoder`'s work and reads it back.
    fn read_picture(
        &mut self,
        mut encoder: wgpu::CommandEncoder,
        frame: &Frame,
    ) -> Result<RgbaImage, RenderError> {
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: &self.resolve,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &self.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(self.padded_row),
                    rows_per_image: Some(self.height),
                },
            },
            wgpu::Extent3d {
                width: self.width,
                height: self.height,
                depth_or_array_layers: 1,
            },
        );
        self.queue.submit([encoder.finish()]);
        let mut pixels = self.read_back()?;
        self.take_error()?;
        if matches!(
            self.format,
            wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb
        ) {
            for p in pixels.chunks_exact_mut(4) {
                p.swap(0, 2);
            }
        }
        let mut image = RgbaImage::from_raw(self.width, self.height, pixels)
            .ok_or_else(|| RenderError::Readback("the picture has the wrong size".into()))?;
        if frame.background == super::gpu::Background::Transparent {
            unpremultiply(&mut image);
        }
        Ok(image)
    }

    /// As [`Offscreen::submit`], drawing again only where the frame
    /// differs from the last one drawn: when only figures moved (the
    /// character playing), the rectangle they were and are in; when nothing
    /// changed, nothing. The picture is the whole draw's, pixel for pixel
    /// (`Renderer::draw_region`). The window draws its canvas so: a
    /// software rasterizer spends most of a frame on the whole canvas.
    pub fn submit_changed(&mut self, frame: &Frame) -> Result<Redrawn, RenderError> {
        self.take_error()?;
        let drawn = Drawn::of(frame, self.renderer.epoch());
        let added = match &self.last {
            Some(last) if partial_redraws() && frame.background == Background::Paper => {
                last.strokes_added(&drawn)
            }
            _ => None,
        };
        let region = match (&self.last, added) {
            (Some(last), Some(added)) => {
                self.partial += 1;
                match self.changed_region(last, frame, added) {
                    Some(region) => Some(region),
                    // Nothing moved: the picture is already this frame.
                    None => return Ok(Redrawn::Nothing),
                }
            }
            _ => None,
        };
        let encoder = self.encode_region(frame, region)?;
        self.queue.submit([encoder.finish()]);
        self.last = Some(drawn);
        Ok(if region.is_some() {
            Redrawn::Part
        } else {
            Redrawn::Whole
        })
    }

    /// The target-px rectangle holding every figure of `frame` whose pose
    /// differs from `last`'s, where it was and where it is, and the trail
    /// strokes `added`; `None` when nothing differs or the rectangle is
    /// empty.
    fn changed_region(&self, last: &Drawn, frame: &Frame, added: &[TrailDraw]) -> Option<[u32; 4]> {
        let size = (self.width, self.height);
        let to_target = frame.view.transform(size);
        let mut bounds: Option<(glam::Vec2, glam::Vec2)> = None;
        let mut add = |b: Option<(glam::Vec2, glam::Vec2)>| {
            if let Some((lo, hi)) = b {
                bounds = Some(bounds.map_or((lo, hi), |(a, c)| (a.min(lo), c.max(hi))));
            }
        };
        for (figure, before) in frame.figures.iter().zip(&last.figures) {
            let same = figure.mesh == before.0
                && figure.alpha.to_bits() == before.2.to_bits()
                && figure.skinning == before.3
                && figure.pose.bones == before.1;
            if same {
                continue;
            }
            add(self.renderer.figure_bounds(figure.mesh, &figure.pose.bones));
            add(self.renderer.figure_bounds(before.0, &before.1));
        }
        for stroke in added {
            add(self.renderer.mesh_bounds(stroke.mesh));
        }
        let (lo, hi) = bounds?;
        let (a, b) = (to_target.to_target(lo), to_target.to_target(hi));
        let (w, h) = (self.width as f32, self.height as f32);
        // Whole pixels holding the bounds, one more each side.
        let x0 = (a.x.min(b.x).floor() - 1.0).clamp(0.0, w);
        let y0 = (a.y.min(b.y).floor() - 1.0).clamp(0.0, h);
        let x1 = (a.x.max(b.x).ceil() + 1.0).clamp(0.0, w);
        let y1 = (a.y.max(b.y).ceil() + 1.0).clamp(0.0, h);
        (x1 > x0 && y1 > y0).then_some([x0 as u32, y0 as u32, (x1 - x0) as u32, (y1 - y0) as u32])
    }

    /// How many frames [`Offscreen::submit_changed`] drew in part, or not
    /// at all since nothing had changed.
    pub fn partial_draws(&self) -> u64 {
        self.partial
    }

    /// Draws `frame` with [`Offscreen::submit_changed`] and reads the
    /// picture back: the window's canvas, as a test sees it.
    pub fn render_changed(&mut self, frame: &Frame) -> Result<RgbaImage, RenderError> {
        self.submit_changed(frame)?;
        let encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("doodle offscreen readback"),
            });
        self.read_picture(encoder, frame)
    }

    fn encode(&mut self, frame: &Frame) -> Result<wgpu::CommandEncoder, RenderError> {
        let encoder = self.encode_region(frame, None)?;
        self.last = Some(Drawn::of(frame, self.renderer.epoch()));
        Ok(encoder)
    }

    fn encode_region(
        &mut self,
        frame: &Frame,
        region: Option<[u32; 4]>,
    ) -> Result<wgpu::CommandEncoder, RenderError> {
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("doodle offscreen"),
            });
        match &self.msaa {
            Some(msaa) => {
                // A region is resolved alone, after its draw.
                let resolve = match (region, &self.resolver) {
                    (Some(_), Some(_)) => None,
                    _ => Some(&self.resolve_view),
                };
                self.renderer
                    .draw_region(&mut encoder, msaa, resolve, frame, region)?;
                if let (Some(region), Some(resolver)) = (region, &self.resolver) {
                    resolver.resolve(
                        &self.queue,
                        &mut encoder,
                        &self.resolve_view,
                        region,
                        (self.width, self.height),
                    );
                }
            }
            None => {
                self.renderer
                    .draw_region(&mut encoder, &self.resolve_view, None, frame, region)?
            }
        }
        Ok(encoder)
    }

    fn wait(&self) -> Result<(), RenderError> {
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map(|_| ())
            .map_err(|e| RenderError::Gpu(e.to_string()))
    }

    /// Maps the readback buffer and drops the row padding.
    fn read_back(&self) -> Result<Vec<u8>, RenderError> {
        let slice = self.readback.slice(..);
        let (send, receive) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |result| {
            let _ = send.send(result);
        });
        self.wait()?;
        receive
            .recv()
            .map_err(|e| RenderError::Readback(e.to_string()))?
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        let row = self.width as usize * 4;
        let mut pixels = Vec::with_capacity(row * self.height as usize);
        {
            let view = slice
                .get_mapped_range()
                .map_err(|e| RenderError::Readback(e.to_string()))?;
            for chunk in view
                .chunks(self.padded_row as usize)
                .take(self.height as usize)
            {
                pixels.extend_from_slice(&chunk[..row]);
            }
        }
        self.readback.unmap();
        Ok(pixels)
    }

    fn take_error(&self) -> Result<(), RenderError> {
        match self.errors.lock().ok().and_then(|mut e| e.take()) {
            Some(message) => Err(RenderError::Gpu(message)),
            None => Ok(()),
        }
    }
}

fn check_size(width: u32, height: u32, max: u32) -> Result<(), RenderError> {
    if width == 0 || height == 0 || width > max || height > max {
        return Err(RenderError::Size { width, height, max });
    }
    Ok(())
}

/// 4 × width bytes rounded up to wgpu's 256-byte copy row alignment.
pub fn padded_row_bytes(width: u32) -> u32 {
    let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    (width * 4).div_ceil(align) * align
}

struct Targets {
    msaa: Option<wgpu::TextureView>,
    resolve: wgpu::Texture,
    resolve_view: wgpu::TextureView,
    readback: wgpu::Buffer,
    padded_row: u32,
}

impl Targets {
    fn new(
        device: &wgpu::Device,
        width: u32,
        height: u32,
        samples: u32,
        format: wgpu::TextureFormat,
    ) -> Self {
        let size = wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        };
        let texture = |samples, usage, label| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size,
                mip_level_count: 1,
                sample_count: samples,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let msaa = (samples > 1).then(|| {
            texture(
                samples,
                // Read by the resolve of a partial redraw.
                wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
                "doodle offscreen samples",
            )
            .create_view(&Default::default())
        });
        let resolve = texture(
            1,
            // Sampled too: the window shows the picture through egui.
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::COPY_SRC
                | wgpu::TextureUsages::TEXTURE_BINDING,
            "doodle offscreen picture",
        );
        let resolve_view = resolve.create_view(&Default::default());
        let padded_row = padded_row_bytes(width);
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("doodle readback"),
            size: u64::from(padded_row) * u64::from(height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        Targets {
            msaa,
            resolve,
            resolve_view,
            readback,
            padded_row,
        }
    }
}

/// Resolves a rectangle of the multisampled target into the picture
/// (`shaders/resolve.wgsl`).
struct Resolver {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    region: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
}

impl Resolver {
    fn new(device: &wgpu::Device, format: wgpu::TextureFormat, msaa: &wgpu::TextureView) -> Self {
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("doodle resolve.wgsl"),
            source: wgpu::ShaderSource::Wgsl(
                concat!(
                    include_str!("../../../shaders/rect.wgsl"),
                    include_str!("../../../shaders/resolve.wgsl")
                )
                .into(),
            ),
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("doodle resolve layout"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::VERTEX,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: wgpu::BufferSize::new(16),
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: false },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: true,
                    },
                    count: None,
                },
            ],
        });
        let region = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("doodle resolve region"),
            size: 16,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let pipeline = super::gpu::rect_pipeline(
            device,
            super::gpu::RectPipeline {
                label: "doodle resolve",
                shader: &shader,
                layout: &layout,
                format,
                depth_stencil: None,
                multisample: wgpu::MultisampleState::default(),
            },
        );
        let bind_group = Self::bind_group(device, &layout, &region, msaa);
        Resolver {
            pipeline,
            layout,
            region,
            bind_group,
        }
    }

    fn bind_group(
        device: &wgpu::Device,
        layout: &wgpu::BindGroupLayout,
        region: &wgpu::Buffer,
        msaa: &wgpu::TextureView,
    ) -> wgpu::BindGroup {
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("doodle resolve bind group"),
            layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: region.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(msaa),
                },
            ],
        })
    }

    /// A new multisampled target (after a resize).
    fn bind(&mut self, device: &wgpu::Device, msaa: &wgpu::TextureView) {
        self.bind_group = Self::bind_group(device, &self.layout, &self.region, msaa);
    }

    /// Resolves `[x, y, width, height]` (target px) into `picture`.
    fn resolve(
        &self,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        picture: &wgpu::TextureView,
        [x, y, w, h]: [u32; 4],
        (tw, th): (u32, u32),
    ) {
        let ndc_x = |px: u32| 2.0 * px as f32 / tw as f32 - 1.0;
        let ndc_y = |px: u32| 1.0 - 2.0 * px as f32 / th as f32;
        let rect = [ndc_x(x), ndc_y(y), ndc_x(x + w), ndc_y(y + h)];
        queue.write_buffer(&self.region, 0, bytemuck::cast_slice(&rect));
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("doodle resolve"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: picture,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Load,
                    store: wgpu::StoreOp::Store,
                },
            })],
            ..Default::default()
        });
        pass.set_scissor_rect(x, y, w, h);
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.bind_group, &[]);
        pass.draw(0..6, 0..1);
    }
}

/// Premultiplied → straight alpha.
fn unpremultiply(image: &mut RgbaImage) {
    for p in image.pixels_mut() {
        let a = u32::from(p[3]);
        if a > 0 && a < 255 {
            for c in &mut p.0[..3] {
                *c = ((u32::from(*c) * 255 + a / 2) / a).min(255) as u8;
            }
        }
    }
}

/// Any adapter: Vulkan first, then GL (or the `WGPU_BACKEND` list), a
/// hardware one before a fallback (software) one. Each backend gets its own
/// instance, so GL (and its display probing) is only started when Vulkan
/// has nothing.
/// The environment setting that keeps the Vulkan loader's adapter probe
/// quiet where it would only print noise, if it should be set.
///
/// Mesa's device-select layer (an implicit Vulkan layer, loaded with every
/// instance) asks the Wayland compositor for the default GPU whenever an
/// instance enables Wayland surfaces, as wgpu's do; with no
/// `XDG_RUNTIME_DIR` (ssh, cron, CI) libwayland then prints `error:
/// XDG_RUNTIME_DIR is invalid or not set in the environment.` once a probe,
/// though nothing is wrong. There is no compositor to ask in that case, so
/// the layer has nothing to choose by: `NODEVICE_SELECT=1` turns it off.
/// Where a person chose a device for it (`MESA_VK_DEVICE_SELECT`,
/// `DRI_PRIME`) or set `NODEVICE_SELECT` themselves, nothing is changed.
/// Adapters are still enumerated as before, so a machine without one still
/// gets [`RenderError::NoAdapter`].
///
/// The process must set it before any thread starts (`doodle`'s `main`
/// does), which is why this only says what to set.
pub fn quiet_probe_setting() -> Option<(&'static str, &'static str)> {
    let set = |name: &str| std::env::var_os(name).is_some_and(|v| !v.is_empty());
    let runtime_dir = std::env::var_os("XDG_RUNTIME_DIR")
        .is_some_and(|dir| !dir.is_empty() && std::path::Path::new(&dir).is_dir());
    let chosen = ["NODEVICE_SELECT", "MESA_VK_DEVICE_SELECT", "DRI_PRIME"]
        .iter()
        .any(|name| set(name));
    (!runtime_dir && !chosen).then_some(("NODEVICE_SELECT", "1"))
}

fn open() -> Result<(wgpu::Adapter, wgpu::Device, wgpu::Queue), RenderError> {
    let tries = match wgpu::Backends::from_env() {
        Some(chosen) => vec![chosen],
        None => vec![wgpu::Backends::VULKAN, wgpu::Backends::GL],
    };
    let tried = tries
        .iter()
        .map(|&b| match b {
            wgpu::Backends::VULKAN => "Vulkan".to_string(),
            wgpu::Backends::GL => "GL".to_string(),
            other => format!("{other:?}"),
        })
        .collect::<Vec<_>>()
        .join(", then ");
    let adapter = tries
        .into_iter()
        .find_map(adapter_on)
        .ok_or(RenderError::NoAdapter { tried })?;
    let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
        label: Some("doodle headless"),
        required_features: wgpu::Features::empty(),
        // Big pictures need the adapter's own texture size limit.
        required_limits: adapter.limits(),
        ..Default::default()
    }))
    .map_err(|e| RenderError::Device(e.to_string()))?;
    Ok((adapter, device, queue))
}

fn adapter_on(backends: wgpu::Backends) -> Option<wgpu::Adapter> {
    let mut desc = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
    desc.backends = backends;
    let instance = wgpu::Instance::new(desc);
    let request = |fallback| {
        pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: fallback,
            compatible_surface: None,
            ..Default::default()
        }))
        .ok()
    };
    request(false).or_else(|| request(true)).or_else(|| {
        pollster::block_on(instance.enumerate_adapters(backends))
            .into_iter()
            .next()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_pad_to_256_bytes() {
        assert_eq!(padded_row_bytes(64), 256);
        assert_eq!(padded_row_bytes(65), 512);
        assert_eq!(padded_row_bytes(1280), 5120);
        assert_eq!(padded_row_bytes(1), 256);
    }

    #[test]
    fn unpremultiply_restores_colour() {
        let mut img = RgbaImage::from_pixel(1, 1, image::Rgba([64, 32, 0, 128]));
        unpremultiply(&mut img);
        assert_eq!(img.get_pixel(0, 0).0, [128, 64, 0, 128]);
    }
}
