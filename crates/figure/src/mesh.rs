//! Stroke meshes, made once on the CPU (no GPU types here, so export can
//! use the same triangles): every stroke tessellated by lyon as a pen line
//! with round caps and joins, each vertex bound to up to two bones.
//!
//! # Weights at a joint
//!
//! A vertex is weighed by where its point *on the stroke's centre line*
//! lies (so both edges of the line at one place get the same weights and
//! the line does not shear across its width). Let b be the stroke's bone
//! and x the point's coordinate along b's axis (b's rest frame). At a
//! *blend joint* J (a joint where exactly one bone continues: elbow, knee,
//! ankle, neck) a short zone of half-width w straddles J:
//!
//! ```text
//! at b's distal joint (child c, at x = ℓ along b):  w_c = S((x − ℓ)/w),  w_b = 1 − w_c
//! at b's proximal joint (parent p, at x = 0):      w_p = 1 − S(x/w),    w_b = 1 − w_p
//! S(u) = smoothstep from u = −1 to u = +1 (½ at the joint itself)
//! ```
//!
//! only for points within 2w of b's axis line at J (a wide oval's far side
//! does not bend), and of two candidate joints the nearer one. A stroke
//! that runs on past a joint follows the other bone there. Weights sum to 1.

use super::rig::{Layer, Rig, RigError, Rigid2, StrokeKind};
use doodle_curves::smoothstep;
use doodle_sketch::Stroke;
use glam::Vec2;
use lyon::math::point;
use lyon::path::Path;
use lyon::tessellation::{
    BuffersBuilder, LineCap, LineJoin, StrokeOptions, StrokeTessellator, StrokeVertex,
    StrokeVertexConstructor, VertexBuffers,
};
use std::ops::Range;

/// Which palette colour a vertex takes (`globals.palette[shade]` in
/// `shaders/skin.wgsl`).
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Shade {
    /// Near-side and centre strokes.
    Ink = 0,
    /// Far-side strokes: lighter, and behind.
    Far = 1,
    /// The doodle's trail.
    Trail = 2,
    /// The ground line.
    Ground = 3,
    /// The light fill under a terrain stroke.
    Fill = 4,
}

/// One mesh vertex, as the vertex buffer holds it (32 bytes).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Vertex {
    /// Canvas px, rest pose.
    pub position: [f32; 2],
    /// Two bone indices (the same twice when one bone holds the vertex).
    pub bones: [u32; 2],
    /// Their weights, summing to 1.
    pub weights: [f32; 2],
    /// A [`Shade`] as u32.
    pub shade: u32,
    /// For the trail: seconds after the trail's origin at which the pen
    /// passed here (the fragment is dropped after the draw's `until`). 0
    /// for everything else.
    pub along: f32,
}

/// Pen widths and the blend zone, in canvas px.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshOptions {
    /// Line width of the link strokes.
    pub width: f32,
    /// Line width of detail strokes.
    pub detail_width: f32,
    /// Line width of the doodle's trail.
    pub trail_width: f32,
    /// Thickness of the ground line.
    pub ground_width: f32,
    /// Line width of the terrain strokes.
    pub terrain_width: f32,
    /// Half-width w of the blend zone at a joint; 0 binds each vertex to
    /// one bone.
    pub blend_zone: f32,
    /// Largest distance between a round cap or join and its polygon.
    pub tolerance: f32,
}

impl Default for MeshOptions {
    fn default() -> Self {
        MeshOptions {
            width: 3.0,
            detail_width: 2.4,
            trail_width: 2.0,
            ground_width: 1.5,
            terrain_width: 2.4,
            blend_zone: 6.0,
            tolerance: 0.05,
        }
    }
}

/// Why a mesh could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MeshError {
    #[error(transparent)]
    Rig(#[from] RigError),
    #[error("lyon could not tessellate stroke {stroke}: {message}")]
    Tessellation { stroke: usize, message: String },
    #[error("the mesh would have more than {} vertices", u32::MAX)]
    TooLarge,
}

/// Triangles for the GPU and for export.
///
/// Indices are ordered far side first ([`Mesh::far`]), then centre and near
/// ([`Mesh::front`]): drawn in one call, the far side lands behind.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    pub vertices: Vec<Vertex>,
    pub indices: Vec<u32>,
    /// The range of [`Mesh::indices`] holding far-side strokes.
    pub far: Range<u32>,
    /// The range holding centre and near-side strokes (and everything of a
    /// trail or ground mesh).
    pub front: Range<u32>,
    /// Each bone's inverse rest frame, `rest[i]⁻¹`: the skinning transform
    /// of bone i is `pose[i] ∘ rest[i]⁻¹`.
    pub rest_inverse: Vec<Rigid2>,
}

impl Mesh {
    /// Tessellates every stroke of `rig` and weighs its vertices (module
    /// docs). Strokes with no finite point are skipped.
    pub fn from_rig(rig: &Rig, options: &MeshOptions) -> Result<Mesh, MeshError> {
        rig.validate()?;
        let joints = Joints::new(rig, options.blend_zone);
        let mut buffers: VertexBuffers<Vertex, u32> = VertexBuffers::new();
        let mut tessellator = StrokeTessellator::new();
        let mut far_end = 0;
        // Far strokes first, so they sit behind in index order.
        for far_pass in [true, false] {
            for (i, stroke) in rig.strokes.iter().enumerate() {
                if (stroke.layer == Layer::Far) != far_pass {
                    continue;
                }
                let Some(path) = polyline(stroke.points.iter().map(|p| (*p, 0.0)), false) else {
                    continue;
                };
                let width = match stroke.kind {
                    StrokeKind::Link => options.width,
                    StrokeKind::Detail => options.detail_width,
                };
                let ctor = Weigh {
                    joints: &joints,
                    bone: stroke.bone,
                    shade: if stroke.layer == Layer::Far {
                        Shade::Far
                    } else {
                        Shade::Ink
                    },
                };
                tessellate(
                    &mut tessellator,
                    &path,
                    width,
                    options,
                    &mut buffers,
                    ctor,
                    i,
                )?;
            }
            if far_pass {
                far_end = buffers.indices.len();
            }
        }
        finish(buffers, far_end, joints.rest_inverse)
    }

    /// The doodle as a plain line: one bone (the identity), shade
    /// [`Shade::Trail`], each vertex's `along` the sample time minus
    /// `origin` (seconds), so a draw can show only the part drawn by a
    /// given time. Non-finite samples are skipped.
    pub fn trail(
        strokes: &[Stroke],
        origin: f64,
        options: &MeshOptions,
    ) -> Result<Mesh, MeshError> {
        let mut buffers: VertexBuffers<Vertex, u32> = VertexBuffers::new();
        let mut tessellator = StrokeTessellator::new();
        for (i, stroke) in strokes.iter().enumerate() {
            let samples = stroke
                .points
                .iter()
                .map(|s| (s.pos(), (s.t - origin) as f32));
            let Some(path) = polyline(samples, true) else {
                continue;
            };
            tessellate(
                &mut tessellator,
                &path,
                options.trail_width,
                options,
                &mut buffers,
                Flat(Shade::Trail),
                i,
            )?;
        }
        finish(buffers, 0, vec![Rigid2::IDENTITY])
    }

    /// The world's strokes (format version 2) as every picture draws them:
    /// a light fill ([`Shade::Fill`]) from each terrain stroke's top down to
    /// the next surface below it (another terrain stroke's top or the ground
    /// line) or to `bottom` (the canvas bottom), then each stroke as drawn,
    /// in ink ([`Shade::Ink`], `terrain_width` wide). One bone (the
    /// identity). The fill is [`Mesh::far`] and the ink [`Mesh::front`]:
    /// the renderer draws the fill under the ground line and the ink over
    /// it. The ground line itself gets no fill. Non-finite samples are
    /// skipped.
    pub fn terrain(
        strokes: &[Stroke],
        ground: f32,
        bottom: f32,
        options: &MeshOptions,
    ) -> Result<Mesh, MeshError> {
        let mut buffers: VertexBuffers<Vertex, u32> = VertexBuffers::new();
        fill_under(strokes, ground, bottom, &mut buffers)?;
        let far_end = buffers.indices.len();
        let mut tessellator = StrokeTessellator::new();
        for (i, stroke) in strokes.iter().enumerate() {
            let Some(path) = polyline(stroke.points.iter().map(|s| (s.pos(), 0.0)), false) else {
                continue;
            };
            tessellate(
                &mut tessellator,
                &path,
                options.terrain_width,
                options,
                &mut buffers,
                Flat(Shade::Ink),
                i,
            )?;
        }
        finish(buffers, far_end, vec![Rigid2::IDENTITY])
    }

    /// A horizontal line through y = 0, wide enough for any view (±100 000
    /// px), `width` thick: the renderer moves it to the ground's y.
    pub fn ground(width: f32) -> Mesh {
        const REACH: f32 = 100_000.0;
        let h = if width.is_finite() && width > 0.0 {
            width * 0.5
        } else {
            0.75
        };
        let corner = |x: f32, y: f32| Vertex {
            position: [x, y],
            bones: [0, 0],
            weights: [1.0, 0.0],
            shade: Shade::Ground as u32,
            along: 0.0,
        };
        Mesh {
            vertices: vec![
                corner(-REACH, -h),
                corner(REACH, -h),
                corner(REACH, h),
                corner(-REACH, h),
            ],
            indices: vec![0, 1, 2, 0, 2, 3],
            far: 0..0,
            front: 0..6,
            rest_inverse: vec![Rigid2::IDENTITY],
        }
    }

    /// How many bones a pose for this mesh must have.
    pub fn bone_count(&self) -> usize {
        self.rest_inverse.len()
    }

    /// The rest-pose bounding box of the vertices (min, max), if any.
    pub fn bounds(&self) -> Option<(Vec2, Vec2)> {
        let mut it = self.vertices.iter().map(|v| Vec2::from(v.position));
        let first = it.next()?;
        Some(it.fold((first, first), |(lo, hi), p| (lo.min(p), hi.max(p))))
    }
}

fn finish(
    buffers: VertexBuffers<Vertex, u32>,
    far_end: usize,
    rest_inverse: Vec<Rigid2>,
) -> Result<Mesh, MeshError> {
    let count = u32::try_from(buffers.indices.len()).map_err(|_| MeshError::TooLarge)?;
    u32::try_from(buffers.vertices.len()).map_err(|_| MeshError::TooLarge)?;
    // far_end ≤ indices.len(), which fits in u32.
    let far_end = far_end as u32;
    Ok(Mesh {
        vertices: buffers.vertices,
        indices: buffers.indices,
        far: 0..far_end,
        front: far_end..count,
        rest_inverse,
    })
}

/// Columns of the terrain fill are at most this wide (px): where the
/// surface below changes inside a run (two strokes crossing), the fill's
/// edge is off by at most a column.
const FILL_COLUMN: f32 = 2.0;

/// The most work (pieces and surfaces weighed) and the most quads the fill
/// of one mesh may take: far above any drawn world (a few thousand quads),
/// so that a file of millions of terrain samples still renders in bounded
/// time and memory, with part of its fill. Deterministic: the same terrain
/// always gets the same fill.
const FILL_WORK: u64 = 50_000_000;
const FILL_QUADS: usize = 500_000;

/// The terrain fill of [`Mesh::terrain`]: for each stroke, trapezoid
/// columns from its top (the height function of `doodle_sketch::Surface`)
/// down to the next surface strictly below, or to `bottom`.
///
/// One sweep over every piece end, left to right: between two ends every
/// surface is the lowest of the few straight pieces spanning the run.
fn fill_under(
    strokes: &[Stroke],
    ground: f32,
    bottom: f32,
    buffers: &mut VertexBuffers<Vertex, u32>,
) -> Result<(), MeshError> {
    // Each stroke's pieces, left end first, finite only, by left end.
    let profiles: Vec<Vec<(Vec2, Vec2)>> = strokes
        .iter()
        .map(|s| {
            let mut pieces: Vec<(Vec2, Vec2)> = s
                .points
                .windows(2)
                .map(|w| (w[0].pos(), w[1].pos()))
                .filter(|(a, b)| a.is_finite() && b.is_finite())
                .map(|(a, b)| if a.x <= b.x { (a, b) } else { (b, a) })
                .collect();
            pieces.sort_by(|p, q| p.0.x.total_cmp(&q.0.x));
            pieces
        })
        .collect();
    let mut xs: Vec<f32> = profiles
        .iter()
        .flatten()
        .flat_map(|(a, b)| [a.x, b.x])
        .collect();
    xs.sort_by(f32::total_cmp);
    xs.dedup();
    let floor = if bottom.is_finite() { bottom } else { ground };
    let vertex = |x: f32, y: f32| Vertex {
        position: [x, y],
        bones: [0, 0],
        weights: [1.0, 0.0],
        shade: Shade::Fill as u32,
        along: 0.0,
    };
    // Per stroke: the next piece to come in, and the pieces spanning the
    // run (a vertical piece spans none).
    let mut next = vec![0usize; profiles.len()];
    let mut active: Vec<Vec<(Vec2, Vec2)>> = vec![Vec::new(); profiles.len()];
    let mut work: u64 = 0;
    let mut quads = 0usize;
    // (stroke, its top at each column of the run)
    let mut present: Vec<(usize, Vec<f32>)> = Vec::new();
    for run in xs.windows(2) {
        let (x0, x1) = (run[0], run[1]);
        for (s, pieces) in profiles.iter().enumerate() {
            while next[s] < pieces.len() && pieces[next[s]].0.x <= x0 {
                active[s].push(pieces[next[s]]);
                next[s] += 1;
            }
            work += 1 + active[s].len() as u64;
            active[s].retain(|(a, b)| b.x >= x1 && b.x > a.x);
        }
        if work > FILL_WORK {
            break;
        }
        if x1 - x0 <= 1e-4 {
            continue;
        }
        let n = ((x1 - x0) / FILL_COLUMN).ceil().clamp(1.0, 4096.0) as usize;
        let at = |k: usize| x0 + (x1 - x0) * (k as f32 / n as f32);
        present.clear();
        for (s, pieces) in active.iter().enumerate() {
            if pieces.is_empty() {
                continue;
            }
            work += (pieces.len() * (n + 1)) as u64;
            let tops = (0..=n)
                .map(|k| {
                    let x = at(k);
                    pieces
                        .iter()
                        .map(|(a, b)| a.y + (b.y - a.y) * ((x - a.x) / (b.x - a.x)))
                        .fold(f32::INFINITY, f32::min)
                })
                .collect();
            present.push((s, tops));
        }
        work += (present.len() * present.len() * (n + 1)) as u64;
        if work > FILL_WORK {
            break;
        }
        for (i, tops) in &present {
            // The next surface strictly below at each column.
            let below = |k: usize| {
                let y = tops[k];
                let mut below = floor.max(y);
                // A stroke drawn along the ground line fills nothing.
                if ground >= y {
                    below = below.min(ground);
                }
                for (j, other) in &present {
                    if j != i && other[k] > y + 1e-3 {
                        below = below.min(other[k]);
                    }
                }
                below
            };
            for k in 0..n {
                let (a, b) = (
                    (at(k), tops[k], below(k)),
                    (at(k + 1), tops[k + 1], below(k + 1)),
                );
                if a.2 - a.1 <= 0.0 && b.2 - b.1 <= 0.0 {
                    continue;
                }
                quads += 1;
                if quads > FILL_QUADS {
                    return Ok(());
                }
                let base =
                    u32::try_from(buffers.vertices.len()).map_err(|_| MeshError::TooLarge)?;
                buffers.vertices.extend_from_slice(&[
                    vertex(a.0, a.1),
                    vertex(b.0, b.1),
                    vertex(b.0, b.2),
                    vertex(a.0, a.2),
                ]);
                buffers.indices.extend_from_slice(&[
                    base,
                    base + 1,
                    base + 2,
                    base,
                    base + 2,
                    base + 3,
                ]);
            }
        }
    }
    Ok(())
}

/// A lyon path through the finite points, each with one attribute (the
/// trail's time; unused for the character). `None` without a finite
/// point. A single point still makes a (round) dot.
fn polyline(points: impl Iterator<Item = (Vec2, f32)>, with_time: bool) -> Option<Path> {
    let mut finite: Vec<(Vec2, f32)> = points
        .filter(|(p, t)| p.is_finite() && t.is_finite())
        .collect();
    let (first, t0) = *finite.first()?;
    if finite.iter().all(|(p, _)| *p == first) {
        // lyon draws nothing for a path of one point: a hundredth of a
        // pixel makes it a round dot.
        finite.truncate(1);
        finite.push((first + Vec2::new(0.01, 0.0), t0));
    }
    let mut builder = Path::builder_with_attributes(usize::from(with_time));
    for (i, (p, t)) in finite.into_iter().enumerate() {
        let attrs = [t];
        let attrs: &[f32] = if with_time { &attrs } else { &[] };
        if i == 0 {
            builder.begin(point(p.x, p.y), attrs);
        } else {
            builder.line_to(point(p.x, p.y), attrs);
        }
    }
    builder.end(false);
    Some(builder.build())
}

fn tessellate<C: StrokeVertexConstructor<Vertex>>(
    tessellator: &mut StrokeTessellator,
    path: &Path,
    width: f32,
    options: &MeshOptions,
    buffers: &mut VertexBuffers<Vertex, u32>,
    ctor: C,
    stroke: usize,
) -> Result<(), MeshError> {
    let width = if width.is_finite() && width > 0.0 {
        width
    } else {
        MeshOptions::default().width
    };
    let tolerance = if options.tolerance.is_finite() && options.tolerance > 0.0 {
        options.tolerance
    } else {
        MeshOptions::default().tolerance
    };
    let stroke_options = StrokeOptions::default()
        .with_line_width(width)
        .with_line_cap(LineCap::Round)
        .with_line_join(LineJoin::Round)
        .with_tolerance(tolerance);
    tessellator
        .tessellate_path(
            path,
            &stroke_options,
            &mut BuffersBuilder::new(buffers, ctor),
        )
        .map_err(|e| MeshError::Tessellation {
            stroke,
            message: format!("{e:?}"),
        })
}

/// Vertices with one bone, a shade, and the path's first attribute (if
/// any) as `along`.
struct Flat(Shade);

impl StrokeVertexConstructor<Vertex> for Flat {
    fn new_vertex(&mut self, mut vertex: StrokeVertex) -> Vertex {
        let p = vertex.position();
        let along = vertex.interpolated_attributes().first().copied();
        Vertex {
            position: [p.x, p.y],
            bones: [0, 0],
            weights: [1.0, 0.0],
            shade: self.0 as u32,
            along: along.unwrap_or(0.0),
        }
    }
}

/// Where each bone may share its vertices: the blend joints of the module
/// docs, in each bone's rest frame.
struct Joints {
    rest_inverse: Vec<Rigid2>,
    /// Bone b blends with its parent at its own origin.
    proximal: Vec<Option<usize>>,
    /// Bone b's blend children, with the child's origin in b's frame.
    distal: Vec<Vec<(usize, Vec2)>>,
    zone: f32,
}

impl Joints {
    fn new(rig: &Rig, zone: f32) -> Self {
        let n = rig.bones.len();
        let rest_inverse: Vec<Rigid2> = rig.bones.iter().map(|b| b.rest.inverse()).collect();
        let mut proximal = vec![None; n];
        let mut distal = vec![Vec::new(); n];
        // Bones sharing a start point (both hips, both shoulders) within
        // half a pixel branch there: no blending.
        const SAME_POINT: f32 = 0.5;
        for (c, bone) in rig.bones.iter().enumerate() {
            let Some(p) = bone.parent else { continue };
            let origin = bone.rest.translation;
            let siblings_here = rig
                .bones
                .iter()
                .filter(|o| {
                    o.parent == Some(p) && (o.rest.translation - origin).length() <= SAME_POINT
                })
                .count();
            if siblings_here == 1 {
                proximal[c] = Some(p);
                distal[p].push((c, rest_inverse[p].apply(origin)));
            }
        }
        let zone = if zone.is_finite() { zone.max(0.0) } else { 0.0 };
        Joints {
            rest_inverse,
            proximal,
            distal,
            zone,
        }
    }

    /// Bones and weights for a centre-line point `q` of a stroke on bone
    /// `b`.
    fn weigh(&self, b: usize, q: Vec2) -> ([u32; 2], [f32; 2]) {
        let alone = ([b as u32; 2], [1.0, 0.0]);
        let w = self.zone;
        let Some(inv) = self.rest_inverse.get(b) else {
            return alone;
        };
        if w <= 0.0 || !q.is_finite() {
            return alone;
        }
        let local = inv.apply(q);
        // (distance² to the joint, partner bone, partner's weight)
        let mut best: Option<(f32, usize, f32)> = None;
        let mut consider = |joint: Vec2, partner: usize, partner_weight: f32| {
            if (local.y - joint.y).abs() > 2.0 * w || partner_weight <= 0.0 {
                return;
            }
            let d2 = (local - joint).length_squared();
            if best.is_none_or(|(bd, _, _)| d2 < bd) {
                best = Some((d2, partner, partner_weight));
            }
        };
        if let Some(p) = self.proximal[b] {
            consider(Vec2::ZERO, p, 1.0 - across(local.x / w));
        }
        for &(c, joint) in &self.distal[b] {
            consider(joint, c, across((local.x - joint.x) / w));
        }
        match best {
            Some((_, partner, pw)) => ([b as u32, partner as u32], [1.0 - pw, pw]),
            None => alone,
        }
    }
}

/// 0 at u ≤ −1, 1 at u ≥ 1, ½ at 0, smooth (C¹) between: the curves
/// library's smoothstep over `[−1, 1]`.
fn across(u: f32) -> f32 {
    smoothstep((u + 1.0) * 0.5)
}

/// The character's vertex constructor: weights from the joints.
struct Weigh<'a> {
    joints: &'a Joints,
    bone: usize,
    shade: Shade,
}

impl StrokeVertexConstructor<Vertex> for Weigh<'_> {
    fn new_vertex(&mut self, vertex: StrokeVertex) -> Vertex {
        let p = vertex.position();
        let on = vertex.position_on_path();
        let (bones, weights) = self.joints.weigh(self.bone, Vec2::new(on.x, on.y));
        Vertex {
            position: [p.x, p.y],
            bones,
            weights,
            shade: self.shade as u32,
            along: 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rig::{RigBone, RigStroke};
    use doodle_sketch::Sample;

    /// Shoulder (100,100) → elbow (140,100) → wrist (180,100); one stroke
    /// per bone, both running 10 px past the elbow.
    fn arm() -> Rig {
        let (s, e, w) = (
            Vec2::new(100.0, 100.0),
            Vec2::new(140.0, 100.0),
            Vec2::new(180.0, 100.0),
        );
        let line = |a: Vec2, b: Vec2| (0..=20).map(|i| a.lerp(b, i as f32 / 20.0)).collect();
        Rig {
            bones: vec![
                RigBone {
                    name: "upper".into(),
                    parent: None,
                    rest: Rigid2::bone_frame(s, e),
                },
                RigBone {
                    name: "lower".into(),
                    parent: Some(0),
                    rest: Rigid2::bone_frame(e, w),
                },
            ],
            strokes: vec![
                RigStroke {
                    points: line(s, e + Vec2::X * 10.0),
                    bone: 0,
                    layer: Layer::Near,
                    kind: StrokeKind::Link,
                },
                RigStroke {
                    points: line(e - Vec2::X * 10.0, w),
                    bone: 1,
                    layer: Layer::Far,
                    kind: StrokeKind::Link,
                },
            ],
        }
    }

    #[test]
    fn weights_blend_at_the_elbow_only() {
        let mesh = Mesh::from_rig(&arm(), &MeshOptions::default()).unwrap();
        assert!(!mesh.vertices.is_empty());
        for v in &mesh.vertices {
            let sum = v.weights[0] + v.weights[1];
            assert!((sum - 1.0).abs() < 1e-5);
            let x = v.position[0];
            let share_lower: f32 = (0..2)
                .filter(|&k| v.bones[k] == 1)
                .map(|k| v.weights[k])
                .sum();
            if x < 140.0 - 6.0 {
                assert!(share_lower < 1e-6, "x {x}: lower arm has {share_lower}");
            } else if x > 140.0 + 6.0 {
                assert!(
                    share_lower > 1.0 - 1e-6,
                    "x {x}: lower arm has {share_lower}"
                );
            } else if (x - 140.0).abs() < 0.5 {
                assert!((share_lower - 0.5).abs() < 0.2, "x {x}: {share_lower}");
            }
        }
    }

    #[test]
    fn far_side_comes_first() {
        let mesh = Mesh::from_rig(&arm(), &MeshOptions::default()).unwrap();
        assert!(mesh.far.end > 0 && mesh.front.end as usize == mesh.indices.len());
        let shade_of = |i: u32| mesh.vertices[mesh.indices[i as usize] as usize].shade;
        assert!(mesh.far.clone().all(|i| shade_of(i) == Shade::Far as u32));
        assert!(mesh.front.clone().all(|i| shade_of(i) == Shade::Ink as u32));
        let (lo, hi) = mesh.bounds().unwrap();
        // Round caps add half the pen width at each end.
        assert!((lo.x - 98.5).abs() < 0.1 && (hi.x - 181.5).abs() < 0.1);
        assert!((lo.y - 98.5).abs() < 0.1 && (hi.y - 101.5).abs() < 0.1);
    }

    #[test]
    fn branching_joints_do_not_blend() {
        // Two children starting at the same point of the root: the root's
        // stroke must not follow either.
        let mut rig = arm();
        rig.bones.push(RigBone {
            name: "twin".into(),
            parent: Some(0),
            rest: rig.bones[1].rest,
        });
        let joints = Joints::new(&rig, 6.0);
        assert_eq!(joints.proximal, vec![None, None, None]);
        assert_eq!(joints.weigh(0, Vec2::new(140.0, 100.0)).1, [1.0, 0.0]);
    }

    #[test]
    fn odd_input_makes_no_panic() {
        let mut rig = arm();
        rig.strokes[0].points = vec![Vec2::NAN, Vec2::new(f32::INFINITY, 0.0)];
        rig.strokes[1].points = vec![Vec2::new(120.0, 100.0)]; // a dot
        let options = MeshOptions {
            width: f32::NAN,
            blend_zone: -3.0,
            tolerance: 0.0,
            ..MeshOptions::default()
        };
        let mesh = Mesh::from_rig(&rig, &options).unwrap();
        assert!(!mesh.indices.is_empty(), "the dot is drawn");
        assert!(
            mesh.indices
                .iter()
                .all(|&i| (i as usize) < mesh.vertices.len())
        );
        rig.strokes[0].bone = 7;
        assert!(matches!(
            Mesh::from_rig(&rig, &options),
            Err(MeshError::Rig(RigError::StrokeBone { .. }))
        ));
    }

    #[test]
    fn terrain_fills_down_to_the_next_surface() {
        let line = |pts: &[(f32, f32)]| {
            Stroke::new(pts.iter().map(|&(x, y)| Sample::new(x, y, 0.0)).collect())
        };
        let platform = line(&[(100.0, 400.0), (300.0, 400.0)]);
        // A shelf under the platform's right half, and a run on the ground.
        let shelf = line(&[(200.0, 500.0), (400.0, 500.0)]);
        let floor = line(&[(500.0, 600.0), (600.0, 600.0)]);
        let mesh = Mesh::terrain(
            &[platform, shelf, floor],
            600.0,
            720.0,
            &MeshOptions::default(),
        )
        .unwrap();
        assert!(!mesh.far.is_empty() && !mesh.front.is_empty());
        let shade_of = |i: u32| mesh.vertices[mesh.indices[i as usize] as usize].shade;
        assert!(mesh.far.clone().all(|i| shade_of(i) == Shade::Fill as u32));
        assert!(mesh.front.clone().all(|i| shade_of(i) == Shade::Ink as u32));
        // The fill's extent at x: (top, bottom) over its vertices there.
        let fill_at = |x: f32| {
            mesh.vertices
                .iter()
                .filter(|v| v.shade == Shade::Fill as u32 && (v.position[0] - x).abs() < 1e-3)
                .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), v| {
                    (lo.min(v.position[1]), hi.max(v.position[1]))
                })
        };
        // Under the platform's left half: the ground; over the shelf: the
        // shelf; under the shelf: the ground; on the ground: nothing.
        assert_eq!(fill_at(150.0), (400.0, 600.0));
        assert_eq!(fill_at(250.0), (400.0, 600.0));
        assert_eq!(fill_at(350.0), (500.0, 600.0));
        let platform_only = mesh
            .vertices
            .iter()
            .filter(|v| {
                v.shade == Shade::Fill as u32 && v.position[0] > 200.5 && v.position[0] < 299.5
            })
            .map(|v| v.position[1])
            .filter(|&y| y > 400.0)
            .fold(f32::INFINITY, f32::min);
        assert_eq!(platform_only, 500.0, "the platform fills down to the shelf");
        assert_eq!(fill_at(550.0), (f32::INFINITY, f32::NEG_INFINITY));
        // Without terrain, nothing.
        let empty = Mesh::terrain(&[], 600.0, 720.0, &MeshOptions::default()).unwrap();
        assert!(empty.indices.is_empty());
    }

    #[test]
    fn trail_carries_time() {
        let stroke = Stroke::new(
            (0..=10)
                .map(|i| Sample::new(10.0 * i as f32, 50.0, 2.0 + 0.1 * i as f64))
                .collect(),
        );
        let mesh = Mesh::trail(&[stroke], 2.0, &MeshOptions::default()).unwrap();
        for v in &mesh.vertices {
            // along ≈ x / 100 s, within the round cap's reach.
            let expect = (v.position[0] / 100.0).clamp(0.0, 1.0);
            assert!((v.along - expect).abs() < 0.02, "{v:?}");
        }
        assert_eq!(mesh.bone_count(), 1);
        assert!(
            Mesh::trail(&[], 0.0, &MeshOptions::default())
                .unwrap()
                .indices
                .is_empty()
        );
    }
}
