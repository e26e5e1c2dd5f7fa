//! GPU state: one pipeline, meshes uploaded once, a frame drawn into any
//! colour target the caller owns (a window's surface texture or an
//! offscreen one): the caller keeps device, surface and present, so the
//! window's UI can draw into the same frame.
//!
//! # Layers without sorting
//!
//! Each draw (the terrain's fill, the ground, the terrain's ink, the
//! trail, each figure) gets its own depth, every
//! one nearer than the draw before, and a figure's front strokes one step
//! nearer than its far side. The depth test is `Less` with writes on, so a
//! later draw always lands on top, while a second triangle of the *same*
//! layer on an already covered pixel fails the test: a translucent ghost
//! whose strokes overlap (a knee, a crossing doodle) blends once there, not
//! twice.
//!
//! Colours are blended premultiplied, so a transparent background reads
//! back with correct alpha.

use super::view::View;
use doodle_figure::Palette;
use doodle_figure::mesh::Mesh;
use doodle_figure::rig::{MAX_BONES, RigPose, Rigid2};
use doodle_figure::skin::Skinning;
use std::ops::Range;
use wgpu::util::DeviceExt;

/// The depth format of the layering trick (module docs).
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// A figure's bounds for a partial redraw reach this far past its bones'
/// disks, px, and this share of its size further (`Renderer::figure_bounds`).
const FIGURE_MARGIN_PX: f32 = 4.0;
const FIGURE_MARGIN_SHARE: f32 = 0.1;

/// Size of one `Draw` slot in `shaders/skin.wgsl`: params + 2 vec4 a bone.
const DRAW_SIZE: u64 = 16 + 32 * MAX_BONES as u64;

/// Whether the frame starts from paper or from nothing.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Background {
    #[default]
    Paper,
    /// Cleared to (0, 0, 0, 0): only what is drawn has alpha.
    Transparent,
}

/// A mesh uploaded with [`Renderer::upload_mesh`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct MeshHandle(usize);

/// The doodle's trail: a mesh from [`Mesh::trail`] and the time (seconds
/// after the trail's origin) up to which it shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrailDraw {
    pub mesh: MeshHandle,
    /// `f32::INFINITY` for the whole doodle.
    pub until: f32,
}

/// The character (or one ghost of it) in one pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Figure<'a> {
    pub mesh: MeshHandle,
    /// At least as many bones as the mesh has.
    pub pose: &'a RigPose,
    /// 1 for the character, less for onion-skin ghosts; clamped to 0..=1.
    pub alpha: f32,
    pub skinning: Skinning,
}

/// Ghost poses before and after the current one, fading with distance,
/// then the current pose: draw order, furthest ghost first.
///
/// The k-th ghost away (k = 1 nearest) of n on its side has alpha
/// `ghost_alpha · (n + 1 − k) / n`.
pub fn onion_skin<'a>(
    mesh: MeshHandle,
    before: &'a [RigPose],
    current: &'a RigPose,
    after: &'a [RigPose],
    skinning: Skinning,
    ghost_alpha: f32,
) -> Vec<Figure<'a>> {
    let fade = |k: usize, n: usize| ghost_alpha * (n + 1 - k) as f32 / n as f32;
    let figure = |pose, alpha| Figure {
        mesh,
        pose,
        alpha,
        skinning,
    };
    let mut out = Vec::with_capacity(before.len() + after.len() + 1);
    // `before` is in time order: the last one is nearest.
    for (i, pose) in before.iter().enumerate() {
        out.push(figure(pose, fade(before.len() - i, before.len())));
    }
    for (i, pose) in after.iter().enumerate().rev() {
        out.push(figure(pose, fade(i + 1, after.len())));
    }
    out.push(figure(current, 1.0));
    out
}

/// Everything one picture shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame<'a> {
    pub view: View,
    pub background: Background,
    /// The ground line's y in canvas px.
    pub ground: Option<f32>,
    /// The world's strokes, a mesh from [`Mesh::terrain`]: its fill is
    /// drawn under the ground line, its ink over it, both under the trail.
    pub terrain: Option<MeshHandle>,
    /// The doodle's strokes, a mesh each, drawn in order at one depth, as
    /// one mesh of them all would be (so a finished stroke adds a mesh and
    /// the strokes before keep theirs).
    pub trail: &'a [TrailDraw],
    /// Drawn in order, each on top of the ones before.
    pub figures: &'a [Figure<'a>],
}

/// Why a picture could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RenderError {
    #[error(
        "no GPU adapter found (tried {tried}); install a Vulkan driver: on Debian or Ubuntu \
         `apt-get install mesa-vulkan-drivers libvulkan1` gives lavapipe, Mesa's software Vulkan"
    )]
    NoAdapter { tried: String },
    #[error("the GPU device could not be opened: {0}")]
    Device(String),
    #[error("mesh handle {0:?} is not (or no longer) uploaded")]
    UnknownMesh(MeshHandle),
    #[error("a pose has {got} bones; its mesh needs {needed}")]
    PoseTooShort { needed: usize, got: usize },
    #[error("a pose holds a bone transform that is not finite")]
    PoseNotFinite,
    #[error("a frame of {got} draws; this device holds at most {max}")]
    TooManyDraws { got: usize, max: usize },
    #[error("a mesh binds {0} bones; the renderer takes at most {MAX_BONES}")]
    TooManyBones(usize),
    #[error("sample count {0} is not one of 1, 2, 4, 8, 16")]
    SampleCount(u32),
    #[error("the target does not fit this renderer: {0}")]
    Target(String),
    #[error("picture size {width}×{height} is outside 1 to {max}")]
    Size { width: u32, height: u32, max: u32 },
    #[error("reading the picture back failed: {0}")]
    Readback(String),
    #[error("the GPU reported an error: {0}")]
    Gpu(String),
}

/// `Globals` of `shaders/skin.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Globals {
    view: [f32; 4],
    misc: [f32; 4],
    palette: [[f32; 4]; 8],
}

struct GpuMesh {
    /// `None` for a mesh without triangles: nothing to draw.
    buffers: Option<(wgpu::Buffer, wgpu::Buffer)>,
    /// Far side first, then the front: one call, in index order.
    index_count: u32,
    /// The far side's indices, and the front's.
    far: Range<u32>,
    front: Range<u32>,
    rest_inverse: Vec<Rigid2>,
    /// Per bone, a disk (centre, radius; canvas px, rest pose) holding
    /// every vertex the bone moves: a posed figure lies within the disks
    /// moved by their bones' skinning transforms (its bounds for a partial
    /// redraw, [`Renderer::figure_bounds`]).
    disks: Vec<(glam::Vec2, f32)>,
    /// The box (canvas px, rest pose) holding every vertex: where an
    /// unmoved mesh such as a trail stroke draws ([`Renderer::mesh_bounds`]).
    rest_box: Option<(glam::Vec2, glam::Vec2)>,
}

impl GpuMesh {
    fn new(device: &wgpu::Device, mesh: &Mesh) -> Result<Self, RenderError> {
        if mesh.rest_inverse.len() > MAX_BONES {
            return Err(RenderError::TooManyBones(mesh.rest_inverse.len()));
        }
        let n = mesh.vertices.len() as u32;
        let bones = mesh.rest_inverse.len() as u32;
        // Checked here so that a hand-made mesh cannot make the GPU read out
        // of bounds (wgpu would reject the draw, by panicking by default).
        let bad_index = mesh.indices.iter().any(|&i| i >= n);
        let bad_bone = mesh
            .vertices
            .iter()
            .any(|v| v.bones.iter().any(|&b| b >= bones));
        let len = mesh.indices.len() as u32;
        let bad_range = |r: &Range<u32>| r.start > r.end || r.end > len;
        if bad_index || bad_bone || bad_range(&mesh.far) || bad_range(&mesh.front) {
            return Err(RenderError::Target(
                "the mesh indexes past its vertices or bones".into(),
            ));
        }
        let buffers = (!mesh.indices.is_empty()).then(|| {
            let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("doodle mesh vertices"),
                contents: bytemuck::cast_slice(&mesh.vertices),
                usage: wgpu::BufferUsages::VERTEX,
            });
            let indices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("doodle mesh indices"),
                contents: bytemuck::cast_slice(&mesh.indices),
                usage: wgpu::BufferUsages::INDEX,
            });
            (vertices, indices)
        });
        let mut boxes = vec![None::<(glam::Vec2, glam::Vec2)>; mesh.rest_inverse.len()];
        let mut rest_box = None::<(glam::Vec2, glam::Vec2)>;
        for v in &mesh.vertices {
            let p = glam::Vec2::from(v.position);
            rest_box = Some(rest_box.map_or((p, p), |(lo, hi)| (lo.min(p), hi.max(p))));
            for (&b, &w) in v.bones.iter().zip(&v.weights) {
                if w > 0.0 {
                    let b = &mut boxes[b as usize];
                    *b = Some(b.map_or((p, p), |(lo, hi)| (lo.min(p), hi.max(p))));
                }
            }
        }
        let disks = boxes
            .into_iter()
            .map(|b| {
                b.map_or((glam::Vec2::ZERO, 0.0), |(lo, hi)| {
                    ((lo + hi) * 0.5, (hi - lo).length() * 0.5)
                })
            })
            .collect();
        Ok(GpuMesh {
            buffers,
            index_count: len,
            far: mesh.far.clone(),
            front: mesh.front.clone(),
            rest_inverse: mesh.rest_inverse.clone(),
            disks,
            rest_box,
        })
    }
}

/// Which of a mesh's indices a call draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Part {
    All,
    Far,
    Front,
}

/// One draw call of a frame, after [`Renderer::prepare`].
struct Call {
    /// `None`: the ground.
    mesh: Option<MeshHandle>,
    slot: u32,
    part: Part,
}

struct DrawSlots {
    buffer: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    capacity: usize,
}

/// Draws [`Frame`]s into colour targets of one format and sample count.
pub struct Renderer {
    device: wgpu::Device,
    queue: wgpu::Queue,
    format: wgpu::TextureFormat,
    sample_count: u32,
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    globals: wgpu::Buffer,
    slots: DrawSlots,
    /// Bytes between draw slots: `DRAW_SIZE` rounded up to the device's
    /// uniform offset alignment.
    stride: u64,
    meshes: Vec<Option<GpuMesh>>,
    ground: GpuMesh,
    depth: Option<(wgpu::TextureView, wgpu::Extent3d)>,
    palette: Palette,
    /// Slot bytes of the frame being prepared, reused between frames.
    staging: Vec<u8>,
    calls: Vec<Call>,
    /// Paper over a region, for a partial redraw (`shaders/clear.wgsl`).
    clear: ClearPass,
    /// Counts every change to the meshes and the palette.
    generation: u64,
    /// Counts the changes that can make a handle drawn before show
    /// something else: a mesh removed (its slot goes to the next upload)
    /// and a palette set. An upload alone leaves every handle drawn before
    /// as it was, so a partial redraw over a picture of the same epoch
    /// draws the same things under the same handles.
    epoch: u64,
}

/// Depth written by every draw, tested by `compare`.
fn depth_writing(compare: wgpu::CompareFunction) -> wgpu::DepthStencilState {
    wgpu::DepthStencilState {
        format: DEPTH_FORMAT,
        depth_write_enabled: Some(true),
        depth_compare: Some(compare),
        stencil: Default::default(),
        bias: Default::default(),
    }
}

/// `count` samples a pixel, all of them drawn.
fn multisample(count: u32) -> wgpu::MultisampleState {
    wgpu::MultisampleState {
        count,
        mask: !0,
        alpha_to_coverage_enabled: false,
    }
}

/// What differs between the pipelines that draw a rectangle given by a
/// uniform (the paper's clear here, the region's resolve in `headless`).
pub(crate) struct RectPipeline<'a> {
    pub label: &'a str,
    pub shader: &'a wgpu::ShaderModule,
    pub layout: &'a wgpu::BindGroupLayout,
    pub format: wgpu::TextureFormat,
    pub depth_stencil: Option<wgpu::DepthStencilState>,
    pub multisample: wgpu::MultisampleState,
}

/// A pipeline whose vertex shader makes a rectangle from the vertex index
/// alone (no vertex buffers) and whose colour replaces the target's, not
/// blended: what a clear or a resolve writes.
pub(crate) fn rect_pipeline(device: &wgpu::Device, p: RectPipeline) -> wgpu::RenderPipeline {
    let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(p.label),
        bind_group_layouts: &[Some(p.layout)],
        immediate_size: 0,
    });
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(p.label),
        layout: Some(&layout),
        vertex: wgpu::VertexState {
            module: p.shader,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers: &[],
        },
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: p.depth_stencil,
        multisample: p.multisample,
        fragment: Some(wgpu::FragmentState {
            module: p.shader,
            entry_point: Some("fs_main"),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format: p.format,
                blend: None,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// The pipeline that paints paper (and the depth buffer's clear value)
/// over a region: a partial redraw's clear.
struct ClearPass {
    pipeline: wgpu::RenderPipeline,
    paper: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
}

impl ClearPass {
    fn new(device: &wgpu::Device, format: wgpu::TextureFormat, sample_count: u32) -> Self {
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("doodle clear.wgsl"),
            source: wgpu::ShaderSource::Wgsl(
                concat!(
                    include_str!("../../../shaders/rect.wgsl"),
                    include_str!("../../../shaders/clear.wgsl")
                )
                .into(),
            ),
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("doodle clear layout"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: wgpu::BufferSize::new(32),
                },
                count: None,
            }],
        });
        let paper = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("doodle clear paper"),
            size: 32,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("doodle clear bind group"),
            layout: &layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: paper.as_entire_binding(),
            }],
        });
        let pipeline = rect_pipeline(
            device,
            RectPipeline {
                label: "doodle clear",
                shader: &shader,
                layout: &layout,
                format,
                // Depth 1.0 written whatever was there: the clear value.
                depth_stencil: Some(depth_writing(wgpu::CompareFunction::Always)),
                multisample: multisample(sample_count),
            },
        );
        ClearPass {
            pipeline,
            paper,
            bind_group,
        }
    }
}

impl Renderer {
    /// A renderer for targets of `format` with `sample_count` samples (1
    /// for none; 4 for MSAA where the adapter supports it, see
    /// [`supported_sample_count`]).
    pub fn new(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        format: wgpu::TextureFormat,
        sample_count: u32,
    ) -> Result<Self, RenderError> {
        if ![1, 2, 4, 8, 16].contains(&sample_count) {
            return Err(RenderError::SampleCount(sample_count));
        }
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("doodle skin.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../../shaders/skin.wgsl").into()),
        });
        let uniform = |binding, visibility, dynamic, size: u64| wgpu::BindGroupLayoutEntry {
            binding,
            visibility,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: dynamic,
                min_binding_size: wgpu::BufferSize::new(size),
            },
            count: None,
        };
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("doodle bind group layout"),
            entries: &[
                uniform(
                    0,
                    wgpu::ShaderStages::VERTEX,
                    false,
                    size_of::<Globals>() as u64,
                ),
                uniform(1, wgpu::ShaderStages::VERTEX_FRAGMENT, true, DRAW_SIZE),
            ],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("doodle pipeline layout"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let attributes = wgpu::vertex_attr_array![
            0 => Float32x2, 1 => Uint32x2, 2 => Float32x2, 3 => Uint32, 4 => Float32
        ];
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("doodle skinned strokes"),
            layout: Some(&pipeline_layout),
            vertex: wgpu::VertexState {
                module: &shader,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: size_of::<doodle_figure::mesh::Vertex>() as u64,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &attributes,
                })],
            },
            // lyon's winding varies along a stroke: no culling.
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: Some(depth_writing(wgpu::CompareFunction::Less)),
            multisample: multisample(sample_count),
            fragment: Some(wgpu::FragmentState {
                module: &shader,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format,
                    blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        let globals = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("doodle globals"),
            size: size_of::<Globals>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let align = u64::from(device.limits().min_uniform_buffer_offset_alignment.max(1));
        let stride = DRAW_SIZE.div_ceil(align) * align;
        let slots = Self::make_slots(device, &layout, &globals, stride, 8);
        let ground = GpuMesh::new(
            device,
            &Mesh::ground(doodle_figure::MeshOptions::default().ground_width),
        )?;
        Ok(Renderer {
            device: device.clone(),
            queue: queue.clone(),
            format,
            sample_count,
            pipeline,
            layout,
            globals,
            slots,
            stride,
            meshes: Vec::new(),
            ground,
            depth: None,
            palette: Palette::default(),
            staging: Vec::new(),
            calls: Vec::new(),
            clear: ClearPass::new(device, format, sample_count),
            generation: 0,
            epoch: 0,
        })
    }

    fn make_slots(
        device: &wgpu::Device,
        layout: &wgpu::BindGroupLayout,
        globals: &wgpu::Buffer,
        stride: u64,
        capacity: usize,
    ) -> DrawSlots {
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("doodle draw slots"),
            size: stride * capacity as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("doodle bind group"),
            layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: globals.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                        buffer: &buffer,
                        offset: 0,
                        size: wgpu::BufferSize::new(DRAW_SIZE),
                    }),
                },
            ],
        });
        DrawSlots {
            buffer,
            bind_group,
            capacity,
        }
    }

    pub fn format(&self) -> wgpu::TextureFormat {
        self.format
    }

    pub fn sample_count(&self) -> u32 {
        self.sample_count
    }

    pub fn palette(&self) -> &Palette {
        &self.palette
    }

    pub fn set_palette(&mut self, palette: Palette) {
        self.palette = palette;
        self.generation += 1;
        self.epoch += 1;
    }

    /// Changes with every mesh uploaded or removed and every palette set.
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// Changes with every mesh removed and every palette set, not with an
    /// upload: while it stays, every handle shows what it showed.
    pub fn epoch(&self) -> u64 {
        self.epoch
    }

    /// Canvas-px bounds (min, max) that hold a figure of `mesh` posed with
    /// `bones` as drawn: each bone's
    /// disk moved by its skinning transform, with a margin for dual
    /// quaternion blending, which bends a vertex between two bones off the
    /// straight line between their placements (by under a tenth of their
    /// distance), and for antialiasing. `None` for a mesh not uploaded.
    pub fn figure_bounds(
        &self,
        mesh: MeshHandle,
        bones: &[Rigid2],
    ) -> Option<(glam::Vec2, glam::Vec2)> {
        let mesh = self.mesh(mesh).ok()?;
        let mut out: Option<(glam::Vec2, glam::Vec2)> = None;
        // The skinning transforms, as `RigPose::skinning_transforms`.
        let transforms = bones
            .iter()
            .zip(&mesh.rest_inverse)
            .map(|(b, inv)| *b * *inv);
        for (m, &(c, r)) in transforms.zip(&mesh.disks) {
            let p = m.apply(c);
            let (lo, hi) = (p - glam::Vec2::splat(r), p + glam::Vec2::splat(r));
            out = Some(out.map_or((lo, hi), |(a, b)| (a.min(lo), b.max(hi))));
        }
        out.map(|(lo, hi)| {
            let margin = FIGURE_MARGIN_PX + FIGURE_MARGIN_SHARE * (hi - lo).max_element();
            (
                lo - glam::Vec2::splat(margin),
                hi + glam::Vec2::splat(margin),
            )
        })
    }

    /// Canvas-px bounds (min, max) that hold `mesh` drawn unmoved (a trail
    /// stroke, the terrain), with the antialiasing margin of
    /// [`Renderer::figure_bounds`]. `None` for a mesh not uploaded or
    /// without vertices.
    pub fn mesh_bounds(&self, mesh: MeshHandle) -> Option<(glam::Vec2, glam::Vec2)> {
        let (lo, hi) = self.mesh(mesh).ok()?.rest_box?;
        let margin = glam::Vec2::splat(FIGURE_MARGIN_PX);
        Some((lo - margin, hi + margin))
    }

    /// Uploads a mesh ([`Mesh::from_rig`] or [`Mesh::trail`]) once; frames
    /// then name it by the handle.
    pub fn upload_mesh(&mut self, mesh: &Mesh) -> Result<MeshHandle, RenderError> {
        let gpu = GpuMesh::new(&self.device, mesh)?;
        self.generation += 1;
        let free = self.meshes.iter().position(Option::is_none);
        let index = match free {
            Some(i) => {
                self.meshes[i] = Some(gpu);
                i
            }
            None => {
                self.meshes.push(Some(gpu));
                self.meshes.len() - 1
            }
        };
        Ok(MeshHandle(index))
    }

    /// Frees a mesh; its handle (and a later mesh given the same slot)
    /// must not be drawn with it in mind.
    pub fn remove_mesh(&mut self, handle: MeshHandle) {
        if let Some(slot) = self.meshes.get_mut(handle.0) {
            *slot = None;
        }
        self.generation += 1;
        self.epoch += 1;
    }

    fn mesh(&self, handle: MeshHandle) -> Result<&GpuMesh, RenderError> {
        self.meshes
            .get(handle.0)
            .and_then(Option::as_ref)
            .ok_or(RenderError::UnknownMesh(handle))
    }

    /// The CPU half of a frame: poses → skinning dual quaternions → draw
    /// slots, uploaded with `queue.write_buffer` (they reach the GPU at the
    /// next submit, before the commands of that submit run). `size` is the
    /// target's in pixels.
    pub fn prepare(&mut self, frame: &Frame, size: (u32, u32)) -> Result<(), RenderError> {
        let view = frame.view.transform(size);
        let mut calls = std::mem::take(&mut self.calls);
        calls.clear();
        let mut staging = std::mem::take(&mut self.staging);
        staging.clear();
        // The terrain is two draws: its fill, then (over the ground line)
        // its ink. Without terrain the depths are what they always were.
        let count = usize::from(frame.ground.is_some_and(f32::is_finite))
            + 2 * usize::from(frame.terrain.is_some())
            + frame.trail.len()
            + frame.figures.len();
        // Depth layers: a draw each, but the trail's strokes share one.
        let layers = count + usize::from(!frame.trail.is_empty()) - frame.trail.len();
        // One slot a draw, in one buffer the device must be able to make.
        let limits = self.device.limits();
        let max = (limits.max_buffer_size.min(1 << 30) / self.stride) as usize;
        if count > max {
            self.calls = calls;
            self.staging = staging;
            return Err(RenderError::TooManyDraws { got: count, max });
        }
        // Depths 1 − (2k+1)·step for layer k (far part) and one step less
        // (front).
        let step = 1.0 / (2 * layers + 2) as f32;
        let mut layer = 0;
        let result = (|| {
            // `same_layer`: at the depth of the draw before.
            let mut push = |mesh: Option<MeshHandle>,
                            part: Part,
                            transforms: &mut dyn Iterator<Item = Rigid2>,
                            mode: Skinning,
                            until: f32,
                            alpha: f32,
                            same_layer: bool| {
                let k = calls.len();
                if k > 0 && !same_layer {
                    layer += 1;
                }
                let depth = 1.0 - (2 * layer + 1) as f32 * step;
                let params = [depth, mode.shader_mode(), until, alpha.clamp(0.0, 1.0)];
                let start = staging.len();
                staging.extend_from_slice(bytemuck::cast_slice(&params));
                for m in transforms.take(MAX_BONES) {
                    staging.extend_from_slice(bytemuck::cast_slice(
                        &doodle_figure::skin::gpu_layout(&m.dual_quat()),
                    ));
                }
                staging.resize(start + self.stride as usize, 0);
                calls.push(Call {
                    mesh,
                    slot: k as u32,
                    part,
                });
            };
            if let Some(terrain) = frame.terrain {
                self.mesh(terrain)?;
                push(
                    Some(terrain),
                    Part::Far,
                    &mut std::iter::once(Rigid2::IDENTITY),
                    Skinning::Dqs,
                    f32::INFINITY,
                    1.0,
                    false,
                );
            }
            if let Some(y) = frame.ground.filter(|y| y.is_finite()) {
                let at = Rigid2::from_translation(glam::Vec2::new(0.0, y));
                push(
                    None,
                    Part::All,
                    &mut std::iter::once(at),
                    Skinning::Dqs,
                    f32::INFINITY,
                    1.0,
                    false,
                );
            }
            if let Some(terrain) = frame.terrain {
                push(
                    Some(terrain),
                    Part::Front,
                    &mut std::iter::once(Rigid2::IDENTITY),
                    Skinning::Dqs,
                    f32::INFINITY,
                    1.0,
                    false,
                );
            }
            for (i, trail) in frame.trail.iter().enumerate() {
                self.mesh(trail.mesh)?;
                // NaN shows nothing (NaN comparisons fail the other way).
                let until = if trail.until.is_nan() {
                    f32::NEG_INFINITY
                } else {
                    trail.until
                };
                push(
                    Some(trail.mesh),
                    Part::All,
                    &mut std::iter::once(Rigid2::IDENTITY),
                    Skinning::Dqs,
                    until,
                    1.0,
                    i > 0,
                );
            }
            for figure in frame.figures {
                let mesh = self.mesh(figure.mesh)?;
                let needed = mesh.rest_inverse.len();
                if figure.pose.bones.len() < needed {
                    return Err(RenderError::PoseTooShort {
                        needed,
                        got: figure.pose.bones.len(),
                    });
                }
                if !figure.pose.bones[..needed].iter().all(Rigid2::is_finite) {
                    return Err(RenderError::PoseNotFinite);
                }
                let alpha = if figure.alpha.is_nan() {
                    0.0
                } else {
                    figure.alpha
                };
                push(
                    Some(figure.mesh),
                    Part::All,
                    &mut figure.pose.skinning_transforms(&mesh.rest_inverse),
                    figure.skinning,
                    f32::INFINITY,
                    alpha,
                    false,
                );
            }
            Ok(())
        })();
        if let Err(e) = result {
            self.calls = calls;
            self.staging = staging;
            return Err(e);
        }
        if calls.len() > self.slots.capacity {
            let capacity = calls.len().next_power_of_two();
            self.slots = Self::make_slots(
                &self.device,
                &self.layout,
                &self.globals,
                self.stride,
                capacity,
            );
        }
        if !staging.is_empty() {
            self.queue.write_buffer(&self.slots.buffer, 0, &staging);
        }
        let mut palette = [[0.0; 4]; 8];
        let srgb = self.format.is_srgb();
        for (out, colour) in palette.iter_mut().zip(self.palette.by_shade()) {
            *out = to_shader_colour(colour, srgb);
        }
        let globals = Globals {
            view: view.ndc_coefficients(),
            misc: [step, 0.0, 0.0, 0.0],
            palette,
        };
        self.queue
            .write_buffer(&self.globals, 0, bytemuck::bytes_of(&globals));
        self.calls = calls;
        self.staging = staging;
        Ok(())
    }

    /// Draws `frame` into `target` (this renderer's format and sample
    /// count), resolving into `resolve` when given (for a multisampled
    /// target). The target is cleared first; nothing is presented.
    ///
    /// The frame's data goes up with `queue.write_buffer`, so submit the
    /// encoder before drawing another frame with this renderer.
    pub fn draw(
        &mut self,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::TextureView,
        resolve: Option<&wgpu::TextureView>,
        frame: &Frame,
    ) -> Result<(), RenderError> {
        self.draw_region(encoder, target, resolve, frame, None)
    }

    /// [`Renderer::draw`] within `region` (`[x, y, width, height]` in
    /// target px) only, over what the target (and the depth buffer) hold
    /// from the last draw: paper is painted over the region, and the
    /// frame's draws are clipped to it. Every sample in the region comes
    /// out as a whole draw makes it, and every sample outside is the last
    /// draw's, so when nothing outside the region changed the picture is
    /// the whole draw's, pixel for pixel, for the rasterizing of the
    /// region alone. `None`: the whole target, cleared.
    pub fn draw_region(
        &mut self,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::TextureView,
        resolve: Option<&wgpu::TextureView>,
        frame: &Frame,
        region: Option<[u32; 4]>,
    ) -> Result<(), RenderError> {
        let texture = target.texture();
        let size = texture.size();
        if texture.format() != self.format || texture.sample_count() != self.sample_count {
            return Err(RenderError::Target(format!(
                "the target is {:?} with {} samples; this renderer draws {:?} with {}",
                texture.format(),
                texture.sample_count(),
                self.format,
                self.sample_count
            )));
        }
        if let Some(r) = resolve {
            let rt = r.texture();
            if rt.sample_count() != 1 || rt.size() != size || self.sample_count == 1 {
                return Err(RenderError::Target(
                    "a resolve target needs a multisampled target and one sample of the same size"
                        .into(),
                ));
            }
        }
        self.prepare(frame, (size.width, size.height))?;
        self.ensure_depth(size);
        let Some((depth, _)) = &self.depth else {
            return Err(RenderError::Target("no depth buffer".into()));
        };
        let clear = match frame.background {
            Background::Paper => {
                let [r, g, b, a] = to_shader_colour(self.palette.paper, self.format.is_srgb());
                // Premultiplied, as everything else.
                wgpu::Color {
                    r: f64::from(r * a),
                    g: f64::from(g * a),
                    b: f64::from(b * a),
                    a: f64::from(a),
                }
            }
            Background::Transparent => wgpu::Color::TRANSPARENT,
        };
        if let Some([x, y, w, h]) = region {
            let (tw, th) = (size.width as f32, size.height as f32);
            let ndc_x = |px: u32| 2.0 * px as f32 / tw - 1.0;
            let ndc_y = |px: u32| 1.0 - 2.0 * px as f32 / th;
            let paper: [f32; 8] = [
                clear.r as f32,
                clear.g as f32,
                clear.b as f32,
                clear.a as f32,
                ndc_x(x),
                ndc_y(y),
                ndc_x(x + w),
                ndc_y(y + h),
            ];
            self.queue
                .write_buffer(&self.clear.paper, 0, bytemuck::cast_slice(&paper));
        }
        let (colour_load, depth_load) = match region {
            None => (wgpu::LoadOp::Clear(clear), wgpu::LoadOp::Clear(1.0)),
            Some(_) => (wgpu::LoadOp::Load, wgpu::LoadOp::Load),
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("doodle frame"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: target,
                depth_slice: None,
                resolve_target: resolve,
                ops: wgpu::Operations {
                    load: colour_load,
                    // Kept, resolved or not: a partial redraw draws over
                    // them.
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: depth,
                depth_ops: Some(wgpu::Operations {
                    load: depth_load,
                    store: wgpu::StoreOp::Store,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        if let Some([x, y, w, h]) = region {
            pass.set_scissor_rect(x, y, w, h);
            pass.set_pipeline(&self.clear.pipeline);
            pass.set_bind_group(0, &self.clear.bind_group, &[]);
            pass.draw(0..6, 0..1);
        }
        self.draw_calls(&mut pass, frame, size)
    }

    /// The frame's draws, in order, into `pass`.
    fn draw_calls(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        frame: &Frame,
        size: wgpu::Extent3d,
    ) -> Result<(), RenderError> {
        if self.calls.is_empty() {
            return Ok(());
        }
        // The viewport clips the picture to the canvas in Fit (view.rs).
        let [x, y, w, h] = frame.view.transform((size.width, size.height)).viewport;
        pass.set_viewport(x, y, w, h, 0.0, 1.0);
        pass.set_pipeline(&self.pipeline);
        for call in &self.calls {
            let mesh = match call.mesh {
                None => &self.ground,
                Some(handle) => self
                    .meshes
                    .get(handle.0)
                    .and_then(Option::as_ref)
                    .ok_or(RenderError::UnknownMesh(handle))?,
            };
            let Some((vertices, indices)) = &mesh.buffers else {
                continue;
            };
            let offset = (u64::from(call.slot) * self.stride) as u32;
            pass.set_bind_group(0, &self.slots.bind_group, &[offset]);
            pass.set_vertex_buffer(0, vertices.slice(..));
            pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
            let range = match call.part {
                Part::All => 0..mesh.index_count,
                Part::Far => mesh.far.clone(),
                Part::Front => mesh.front.clone(),
            };
            if range.is_empty() {
                continue;
            }
            pass.draw_indexed(range, 0, 0..1);
        }
        Ok(())
    }

    fn ensure_depth(&mut self, size: wgpu::Extent3d) {
        if self.depth.as_ref().is_some_and(|(_, s)| *s == size) {
            return;
        }
        let texture = self.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("doodle depth"),
            size,
            mip_level_count: 1,
            sample_count: self.sample_count,
            dimension: wgpu::TextureDimension::D2,
            format: DEPTH_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            view_formats: &[],
        });
        self.depth = Some((texture.create_view(&Default::default()), size));
    }
}

/// 4 where the adapter can multisample `format` (and the depth buffer) 4×,
/// else 1: a software adapter may not.
pub fn supported_sample_count(adapter: &wgpu::Adapter, format: wgpu::TextureFormat) -> u32 {
    let ok = |f| {
        adapter
            .get_texture_format_features(f)
            .flags
            .sample_count_supported(4)
    };
    if ok(format) && ok(DEPTH_FORMAT) { 4 } else { 1 }
}

/// sRGB bytes → the shader's colour: linear for an sRGB target (the GPU
/// encodes again on write), as is otherwise.
fn to_shader_colour(c: [u8; 4], srgb_target: bool) -> [f32; 4] {
    let unit = |v: u8| f32::from(v) / 255.0;
    let channel = |v: u8| {
        let s = unit(v);
        if !srgb_target {
            s
        } else if s <= 0.04045 {
            s / 12.92
        } else {
            ((s + 0.055) / 1.055).powf(2.4)
        }
    };
    [channel(c[0]), channel(c[1]), channel(c[2]), unit(c[3])]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn onion_fades_away_from_now() {
        let poses: Vec<RigPose> = (0..5).map(|_| RigPose::default()).collect();
        let figs = onion_skin(
            MeshHandle(0),
            &poses[0..2],
            &poses[2],
            &poses[3..5],
            Skinning::Dqs,
            0.4,
        );
        let alphas: Vec<f32> = figs.iter().map(|f| f.alpha).collect();
        // before: far (0.2) then near (0.4); after: far then near; then now.
        assert_eq!(alphas, vec![0.2, 0.4, 0.2, 0.4, 1.0]);
        assert!(std::ptr::eq(figs[4].pose, &poses[2]));
        assert!(std::ptr::eq(figs[2].pose, &poses[4]));
    }

    #[test]
    fn srgb_conversion_ends_are_fixed() {
        assert_eq!(
            to_shader_colour([0, 255, 255, 128], true)[..3],
            [0.0, 1.0, 1.0]
        );
        assert!((to_shader_colour([128, 0, 0, 255], true)[0] - 0.2158).abs() < 1e-3);
        assert_eq!(to_shader_colour([51, 0, 0, 255], false)[0], 0.2);
    }
}
