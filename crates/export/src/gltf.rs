//! glTF 2.0 (`docs/commands.md`, glTF): the joints as a node hierarchy
//! with a skin ([`super::hierarchy`]), the character's strokes as a skinned
//! triangle mesh (the renderer's own tessellation, [`Mesh::from_rig`]) in
//! two unlit materials (near side dark, far side light, the renderer's
//! palette), and one animation. A sketch with terrain adds a `terrain`
//! node: its strokes as drawn, one line strip (mode 3) each, in the same
//! space as the character and in its ink, so a viewer shows the character
//! on its ground. Without terrain the document is exactly as before.
//!
//! Keys are baked LINEAR at the frame rate by default, as Blender's
//! importer drops cubic tangents. With `cubic`, a track whose keys are all
//! Hermite is written as CUBICSPLINE from the clip's own keys and tangents
//! (glTF's tangents are per second, as the clip's are); the rest is baked.
//! Consecutive rotation keys are never more than the curves library's
//! [`MAX_KEY_STEP`] (120°) apart: a baked interval that turns further is
//! split ([`split_turns`]), and a cubic track with a larger step is baked,
//! so slerp cannot take the short way round a flip.
//!
//! A planar angle θ about +z is the quaternion (0, 0, sin θ/2, cos θ/2);
//! its time derivative, for the cubic tangents, is
//! (0, 0, cos θ/2, −sin θ/2) · θ'/2.

use super::hierarchy::{Hierarchy, Space, depth};
use super::{ExportError, ExportOptions};
use doodle_character::{Bone, Character, Joint, Pose};
use doodle_curves::planar::{MAX_KEY_STEP, split_turns};
use doodle_curves::{AnyTrack, Clip, Interp, Track};
use doodle_figure::rig_of;
use doodle_figure::{Mesh, MeshOptions, Palette, Shade};
use doodle_sketch::Stroke;
use doodle_synth::{Animation, Sampler, angle_track, pose_at, tracks};
use glam::Vec2;
use serde_json::{Value, json};

/// Metres per cm: glTF's unit is the metre.
const M: f32 = 0.01;

/// The binary chunk being filled, with its buffer views and accessors.
#[derive(Default)]
struct Bin {
    data: Vec<u8>,
    views: Vec<Value>,
    accessors: Vec<Value>,
}

const FLOAT: u32 = 5126;
const UNSIGNED_BYTE: u32 = 5121;
const UNSIGNED_INT: u32 = 5125;
const ARRAY_BUFFER: u32 = 34962;
const ELEMENT_ARRAY_BUFFER: u32 = 34963;

impl Bin {
    /// A buffer view of `bytes`, 4-byte aligned.
    fn view(&mut self, bytes: &[u8], target: Option<u32>) -> usize {
        while !self.data.len().is_multiple_of(4) {
            self.data.push(0);
        }
        let mut view = json!({
            "buffer": 0,
            "byteOffset": self.data.len(),
            "byteLength": bytes.len(),
        });
        if let Some(target) = target {
            view["target"] = json!(target);
        }
        self.data.extend_from_slice(bytes);
        self.views.push(view);
        self.views.len() - 1
    }

    /// An accessor of `n`-component floats, with bounds when asked (glTF
    /// requires them for positions and animation inputs).
    fn floats(&mut self, values: &[f32], n: usize, target: Option<u32>, bounds: bool) -> usize {
        let view = self.view(bytemuck::cast_slice(values), target);
        let mut accessor = json!({
            "bufferView": view,
            "componentType": FLOAT,
            "count": values.len() / n,
            "type": kind(n),
        });
        if bounds {
            let (mut lo, mut hi) = (vec![f32::INFINITY; n], vec![f32::NEG_INFINITY; n]);
            for item in values.chunks(n) {
                for (c, &v) in item.iter().enumerate() {
                    lo[c] = lo[c].min(v);
                    hi[c] = hi[c].max(v);
                }
            }
            accessor["min"] = json!(lo);
            accessor["max"] = json!(hi);
        }
        self.accessors.push(accessor);
        self.accessors.len() - 1
    }

    fn integers(
        &mut self,
        bytes: &[u8],
        component: u32,
        count: usize,
        n: usize,
        target: u32,
    ) -> usize {
        let view = self.view(bytes, Some(target));
        self.accessors.push(json!({
            "bufferView": view,
            "componentType": component,
            "count": count,
            "type": kind(n),
        }));
        self.accessors.len() - 1
    }
}

fn kind(n: usize) -> &'static str {
    match n {
        1 => "SCALAR",
        2 => "VEC2",
        3 => "VEC3",
        4 => "VEC4",
        _ => "MAT4",
    }
}

/// The export's space for an animation: x from the doodle's first sample
/// (where the character's ankles stand at clip time 0).
pub fn space_of(anim: &Animation) -> Space {
    Space {
        x0: anim.settings.start_x,
        ground: anim.settings.ground,
    }
}

/// A glTF document and its binary buffer.
pub struct Gltf {
    pub json: Value,
    pub bin: Vec<u8>,
}

impl Gltf {
    /// The `.glb` container: header, JSON chunk, BIN chunk.
    pub fn to_glb(&self) -> Vec<u8> {
        let mut json = self.json.clone();
        json["buffers"] = json!([{ "byteLength": self.bin.len() }]);
        let mut text = serde_json::to_vec(&json).unwrap_or_default();
        while !text.len().is_multiple_of(4) {
            text.push(b' ');
        }
        let mut bin = self.bin.clone();
        while !bin.len().is_multiple_of(4) {
            bin.push(0);
        }
        let total = 12 + 8 + text.len() + 8 + bin.len();
        let mut out = Vec::with_capacity(total);
        out.extend_from_slice(b"glTF");
        out.extend_from_slice(&2u32.to_le_bytes());
        out.extend_from_slice(&(total as u32).to_le_bytes());
        out.extend_from_slice(&(text.len() as u32).to_le_bytes());
        out.extend_from_slice(b"JSON");
        out.extend_from_slice(&text);
        out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
        out.extend_from_slice(b"BIN\0");
        out.extend_from_slice(&bin);
        out
    }

    /// The `.gltf` text, the buffer embedded as a base64 data URI.
    pub fn to_gltf(&self) -> String {
        use base64::Engine as _;
        let mut json = self.json.clone();
        let data = base64::engine::general_purpose::STANDARD.encode(&self.bin);
        json["buffers"] = json!([{
            "byteLength": self.bin.len(),
            "uri": format!("data:application/octet-stream;base64,{data}"),
        }]);
        serde_json::to_string_pretty(&json).unwrap_or_default() + "\n"
    }
}

/// glTF's primitive mode for a line strip.
const LINE_STRIP: u32 = 3;

/// Builds the glTF of `anim`, without terrain.
pub fn document(anim: &Animation, options: &ExportOptions) -> Result<Gltf, ExportError> {
    document_with_terrain(anim, &[], options)
}

/// Builds the glTF of `anim` over `terrain` (the sketch's terrain strokes):
/// with terrain, a `terrain` node holds them as line strips; with none, the
/// document is [`document`]'s, byte for byte.
pub fn document_with_terrain(
    anim: &Animation,
    terrain: &[Stroke],
    options: &ExportOptions,
) -> Result<Gltf, ExportError> {
    let character = &anim.character;
    let hierarchy = Hierarchy::new(&character.skeleton, space_of(anim));
    let mut bin = Bin::default();
    let mesh = skinned_mesh(&mut bin, character, &hierarchy)?;
    let count = hierarchy.nodes.len();
    let mesh_node = count;

    let mut nodes: Vec<Value> = hierarchy
        .nodes
        .iter()
        .enumerate()
        .map(|(i, node)| {
            let mut v = json!({
                "name": node.joint.as_str(),
                "translation": (node.offset * M).to_array(),
            });
            let children: Vec<usize> = hierarchy.children(i).collect();
            if !children.is_empty() {
                v["children"] = json!(children);
            }
            v
        })
        .collect();
    nodes.push(json!({ "name": "character", "mesh": 0, "skin": 0 }));

    // Skin joint i is bone i's start joint, so a vertex's bone index is its
    // JOINTS_0 index; the leaves (head, wrists, toes) follow, so that every
    // joint is part of the skeleton a tool imports. Inverse bind matrices
    // undo the rest translations.
    let mut joints: Vec<usize> = Bone::ALL.iter().map(|b| b.start() as usize).collect();
    joints.extend((0..count).filter(|&j| hierarchy.nodes[j].bone.is_none()));
    let ibm: Vec<f32> = joints
        .iter()
        .flat_map(|&j| glam::Mat4::from_translation(-hierarchy.nodes[j].rest * M).to_cols_array())
        .collect();
    let ibm = bin.floats(&ibm, 16, None, false);

    let animation = animation(&mut bin, anim, &hierarchy, options);
    let palette = Palette::default();
    let material = |name: &str, rgb: [u8; 4]| {
        json!({
            "name": name,
            "pbrMetallicRoughness": {
                "baseColorFactor": linear(rgb),
                "metallicFactor": 0.0,
                "roughnessFactor": 1.0,
            },
            "doubleSided": true,
            "extensions": { "KHR_materials_unlit": {} },
        })
    };
    let mut scene_nodes = vec![Joint::Pelvis as usize, mesh_node];
    let mut meshes = vec![mesh];
    let mut materials = vec![material("near", palette.ink), material("far", palette.far)];
    // After everything else, so a document without terrain is unchanged.
    if let Some(lines) = terrain_mesh(&mut bin, terrain, &hierarchy, materials.len()) {
        scene_nodes.push(nodes.len());
        nodes.push(json!({ "name": "terrain", "mesh": meshes.len() }));
        meshes.push(lines);
        materials.push(material("terrain", palette.ink));
    }
    let json = json!({
        "asset": { "version": "2.0", "generator": concat!("motion-doodle ", env!("CARGO_PKG_VERSION")) },
        "extensionsUsed": ["KHR_materials_unlit"],
        "scene": 0,
        "scenes": [{ "name": "doodle", "nodes": scene_nodes }],
        "nodes": nodes,
        "skins": [{
            "name": "skeleton",
            "joints": joints,
            "skeleton": Joint::Pelvis as usize,
            "inverseBindMatrices": ibm,
        }],
        "meshes": meshes,
        "materials": materials,
        "animations": [animation],
        "accessors": bin.accessors,
        "bufferViews": bin.views,
    });
    Ok(Gltf {
        json,
        bin: bin.data,
    })
}

/// An sRGB colour as glTF's linear base colour factor.
fn linear(rgb: [u8; 4]) -> [f32; 4] {
    let f = |c: u8| {
        let c = c as f32 / 255.0;
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    };
    [f(rgb[0]), f(rgb[1]), f(rgb[2]), rgb[3] as f32 / 255.0]
}

/// The character's strokes as one mesh of two primitives: far side, then
/// near side and centre.
fn skinned_mesh(
    bin: &mut Bin,
    character: &Character,
    hierarchy: &Hierarchy,
) -> Result<Value, ExportError> {
    let mesh = Mesh::from_rig(&rig_of(character), &MeshOptions::default())
        .map_err(|e| ExportError::Mesh(e.to_string()))?;
    let mut positions = Vec::with_capacity(mesh.vertices.len() * 3);
    let mut joints = Vec::with_capacity(mesh.vertices.len() * 4);
    let mut weights = Vec::with_capacity(mesh.vertices.len() * 4);
    for v in &mesh.vertices {
        let bone = Bone::ALL[v.bones[0] as usize];
        let z = if v.shade == Shade::Far as u32 {
            depth(Some(doodle_character::Side::Far))
        } else {
            depth(bone.side())
        };
        let p = hierarchy
            .space
            .point(Vec2::from(v.position) + hierarchy.shift, z);
        positions.extend_from_slice(&(p * M).to_array());
        // One bone twice is one bone; weights are renormalised in f32 so
        // they sum to 1 as the format asks.
        let (b, w) = if v.bones[0] == v.bones[1] {
            ([v.bones[0], 0], [v.weights[0] + v.weights[1], 0.0])
        } else {
            (v.bones, v.weights)
        };
        // The heavier bone first; a joint with no weight is written as 0
        // (the validator asks that of unused joint slots).
        let (b, w) = if w[1] > w[0] {
            ([b[1], b[0]], [w[1], w[0]])
        } else {
            (b, w)
        };
        let sum = w[0] + w[1];
        let w = if sum > 0.0 {
            [w[0] / sum, w[1] / sum]
        } else {
            [1.0, 0.0]
        };
        let second = if w[1] > 0.0 { b[1] as u8 } else { 0 };
        joints.extend_from_slice(&[b[0] as u8, second, 0, 0]);
        weights.extend_from_slice(&[w[0], w[1], 0.0, 0.0]);
    }
    let n = mesh.vertices.len();
    let position = bin.floats(&positions, 3, Some(ARRAY_BUFFER), true);
    let joint = bin.integers(&joints, UNSIGNED_BYTE, n, 4, ARRAY_BUFFER);
    let weight = bin.floats(&weights, 4, Some(ARRAY_BUFFER), false);
    let mut primitives = Vec::new();
    for (range, material) in [(mesh.far.clone(), 1), (mesh.front.clone(), 0)] {
        if range.is_empty() {
            continue;
        }
        let indices = &mesh.indices[range.start as usize..range.end as usize];
        let count = indices.len();
        let indices = bin.integers(
            bytemuck::cast_slice(indices),
            UNSIGNED_INT,
            count,
            1,
            ELEMENT_ARRAY_BUFFER,
        );
        primitives.push(json!({
            "attributes": { "POSITION": position, "JOINTS_0": joint, "WEIGHTS_0": weight },
            "indices": indices,
            "material": material,
        }));
    }
    Ok(json!({ "name": "strokes", "primitives": primitives }))
}

/// The terrain strokes as drawn, one line strip each, in the picture plane
/// (z = 0) of the export's space, or `None` when no stroke has two
/// distinct finite points (a line strip needs two; a tap is left out).
fn terrain_mesh(
    bin: &mut Bin,
    terrain: &[Stroke],
    hierarchy: &Hierarchy,
    material: usize,
) -> Option<Value> {
    let mut primitives = Vec::new();
    for stroke in terrain {
        let points: Vec<Vec2> = stroke
            .points
            .iter()
            .map(|s| s.pos())
            .filter(|p| p.is_finite())
            .collect();
        if points.iter().all(|&p| p == points[0]) {
            continue;
        }
        let positions: Vec<f32> = points
            .iter()
            .flat_map(|&p| (hierarchy.space.point(p, 0.0) * M).to_array())
            .collect();
        let position = bin.floats(&positions, 3, Some(ARRAY_BUFFER), true);
        primitives.push(json!({
            "attributes": { "POSITION": position },
            "mode": LINE_STRIP,
            "material": material,
        }));
    }
    (!primitives.is_empty()).then(|| json!({ "name": "terrain", "primitives": primitives }))
}

/// The baked keys, each pose sampled once: every frame, with an interval
/// halved (again and again) while some joint turns more than
/// [`MAX_KEY_STEP`] across it ([`split_turns`]).
fn baked_keys(clip: &Clip, hierarchy: &Hierarchy, fps: f64) -> Vec<(f32, Pose)> {
    let turn = |a: &Pose, b: &Pose| {
        (0..hierarchy.nodes.len())
            .map(|i| (hierarchy.angle(i, b) - hierarchy.angle(i, a)).abs())
            .fold(0.0, f32::max)
    };
    let mut at = |t: f32| pose_at(clip, t);
    let last = (clip.duration as f64 * fps + 1e-9).floor() as usize;
    let mut sampler = Sampler::new(clip);
    let mut frames = (0..=last).map(|k| {
        let t = (k as f64 / fps) as f32;
        (t, sampler.pose(t))
    });
    let Some(first) = frames.next() else {
        return Vec::new();
    };
    let mut keys = vec![first];
    for frame in frames {
        let before = keys[keys.len() - 1];
        split_turns(before, frame, MAX_KEY_STEP, &turn, &mut at, &mut keys);
    }
    keys
}

/// The rotation about +z by `angle`, as glTF's (x, y, z, w).
fn rotation(angle: f32) -> [f32; 4] {
    let (s, c) = (angle * 0.5).sin_cos();
    [0.0, 0.0, s, c]
}

/// The animation: the pelvis's translation and every turning joint's
/// rotation.
fn animation(
    bin: &mut Bin,
    anim: &Animation,
    hierarchy: &Hierarchy,
    options: &ExportOptions,
) -> Value {
    let clip = &anim.clip;
    let (times, poses): (Vec<f32>, Vec<Pose>) =
        baked_keys(clip, hierarchy, options.fps).into_iter().unzip();
    let baked_input = bin.floats(&times, 1, None, true);
    let mut samplers = Vec::new();
    let mut channels = Vec::new();
    let mut add = |samplers: &mut Vec<Value>, node: usize, path: &str, sampler: Value| {
        samplers.push(sampler);
        channels.push(
            json!({ "sampler": samplers.len() - 1, "target": { "node": node, "path": path } }),
        );
    };

    // The pelvis's path.
    let pelvis = Joint::Pelvis as usize;
    let cubic_position = match clip.tracks.get(tracks::ROOT_POSITION) {
        Some(AnyTrack::Vec2(t)) if options.cubic => cubic_keys(t),
        _ => None,
    };
    let sampler = match cubic_position {
        Some(keys) => {
            let space = hierarchy.space;
            let times: Vec<f32> = keys.iter().map(|k| k.time).collect();
            let mut out = Vec::with_capacity(keys.len() * 9);
            for k in &keys {
                out.extend_from_slice(&(space.vector(k.arrive) * M).to_array());
                out.extend_from_slice(&(space.point(k.value, 0.0) * M).to_array());
                out.extend_from_slice(&(space.vector(k.leave) * M).to_array());
            }
            cubic_sampler(bin, &times, &out, 3)
        }
        None => {
            let out: Vec<f32> = poses
                .iter()
                .flat_map(|p| (hierarchy.root(p) * M).to_array())
                .collect();
            let output = bin.floats(&out, 3, None, false);
            json!({ "input": baked_input, "output": output, "interpolation": "LINEAR" })
        }
    };
    add(&mut samplers, pelvis, "translation", sampler);

    // Each turning joint.
    for (i, node) in hierarchy.nodes.iter().enumerate() {
        let Some(bone) = node.bone else { continue };
        let name = angle_track(bone).unwrap_or(tracks::ROOT_ANGLE);
        let cubic = match clip.tracks.get(name) {
            Some(AnyTrack::Scalar(t)) if options.cubic && steps_within(t) => cubic_keys(t),
            _ => None,
        };
        let sampler = match cubic {
            Some(keys) => {
                let times: Vec<f32> = keys.iter().map(|k| k.time).collect();
                let mut out = Vec::with_capacity(keys.len() * 12);
                for k in &keys {
                    // dq/dt = (0, 0, cos θ/2, −sin θ/2) · θ'/2.
                    let (s, c) = (k.value * 0.5).sin_cos();
                    let rate = |m: f32| [0.0, 0.0, c * m * 0.5, -s * m * 0.5];
                    out.extend_from_slice(&rate(k.arrive));
                    out.extend_from_slice(&rotation(k.value));
                    out.extend_from_slice(&rate(k.leave));
                }
                cubic_sampler(bin, &times, &out, 4)
            }
            None => {
                let out: Vec<f32> = poses
                    .iter()
                    .flat_map(|p| rotation(hierarchy.angle(i, p)))
                    .collect();
                let output = bin.floats(&out, 4, None, false);
                json!({ "input": baked_input, "output": output, "interpolation": "LINEAR" })
            }
        };
        add(&mut samplers, i, "rotation", sampler);
    }
    json!({ "name": "doodle", "samplers": samplers, "channels": channels })
}

fn cubic_sampler(bin: &mut Bin, times: &[f32], out: &[f32], n: usize) -> Value {
    let input = bin.floats(times, 1, None, true);
    let output = bin.floats(out, n, None, false);
    json!({ "input": input, "output": output, "interpolation": "CUBICSPLINE" })
}

/// A key of a CUBICSPLINE sampler: glTF gives each key an arriving and a
/// leaving tangent (per second), so each segment's own kind decides both.
#[derive(Clone, Copy, Debug, PartialEq)]
struct CubicKey<T> {
    time: f32,
    arrive: T,
    value: T,
    leave: T,
}

/// `track`'s own keys as cubic Hermite segments, exactly: a Hermite or
/// Catmull-Rom segment with its stored tangents, a linear one with its
/// slope at both ends, and a hold whose next key has the same value with
/// flat tangents. `None` when some segment is none of these (a held step,
/// an easing): the track is baked instead.
fn cubic_keys<T: doodle_curves::TrackValue>(track: &Track<T>) -> Option<Vec<CubicKey<T>>> {
    let keys = track.keys();
    if keys.len() < 2 {
        return None;
    }
    let mut out: Vec<CubicKey<T>> = keys
        .iter()
        .map(|k| CubicKey {
            time: k.time,
            arrive: T::ZERO,
            value: k.value,
            leave: T::ZERO,
        })
        .collect();
    for (i, w) in keys.windows(2).enumerate() {
        let (a, b) = (&w[0], &w[1]);
        let (leave, arrive) = match a.interp {
            Interp::Hermite | Interp::CatmullRom => (a.tangent?, b.tangent?),
            Interp::Linear if T::LINEAR_IS_LERP => {
                let slope = (b.value - a.value) * (1.0 / (b.time - a.time));
                (slope, slope)
            }
            Interp::Constant if (b.value - a.value).norm() < 1e-6 => (T::ZERO, T::ZERO),
            _ => return None,
        };
        out[i].leave = leave;
        out[i + 1].arrive = arrive;
    }
    Some(out)
}

/// Whether consecutive keys of an angle track are within [`MAX_KEY_STEP`].
fn steps_within(track: &Track<f32>) -> bool {
    track
        .keys()
        .windows(2)
        .all(|w| (w[1].value - w[0].value).abs() <= MAX_KEY_STEP)
}
