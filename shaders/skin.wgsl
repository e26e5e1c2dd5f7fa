// Skinned strokes, the trail and the ground line: one pipeline.
//
// Every draw binds one `Draw` slot (a dynamic offset into one uniform
// buffer): its bones' skinning transforms `pose[i] ∘ rest[i]⁻¹` as unit dual
// quaternions, its skinning mode, its alpha and its depth.
//
// Dual-quaternion skinning after Kavan, Collins, Žára and O'Sullivan,
// "Skinning with Dual Quaternions" (I3D 2007): blend the bones' dual
// quaternions with the sign fix, normalise by the real part's norm, then
// rotate and translate. Planar transforms are rotations about +z, which in
// the y-down canvas turns +x toward +y (clockwise on screen); see
// src/render/skin.rs, the CPU twin of this file.

const MAX_BONES: u32 = 32u;
const SHADE_FAR: u32 = 1u;

struct Globals {
    // ndc = (x * view.x + view.z, y * view.y + view.w), canvas px in.
    view: vec4<f32>,
    // x: the depth between a draw's far layer and its front layer.
    misc: vec4<f32>,
    // Premultiplied-ready colours (straight alpha) by shade index.
    palette: array<vec4<f32>, 8>,
};

struct Draw {
    // x: depth of the far layer, y: 0 DQS / 1 LBS, z: until (trail time),
    // w: alpha.
    params: vec4<f32>,
    // Bone i: bones[2i] the real part (x, y, z, w), bones[2i+1] the dual.
    bones: array<vec4<f32>, 64>,
};

@group(0) @binding(0) var<uniform> globals: Globals;
@group(0) @binding(1) var<uniform> draw: Draw;

struct VertexIn {
    @location(0) position: vec2<f32>,
    @location(1) bones: vec2<u32>,
    @location(2) weights: vec2<f32>,
    @location(3) shade: u32,
    @location(4) along: f32,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) colour: vec4<f32>,
    @location(1) along: f32,
};

struct DualQuat {
    real: vec4<f32>,
    dual: vec4<f32>,
};

fn bone(i: u32) -> DualQuat {
    // An index past the array is the identity, as on the CPU.
    if (i >= MAX_BONES) {
        return DualQuat(vec4<f32>(0.0, 0.0, 0.0, 1.0), vec4<f32>(0.0));
    }
    return DualQuat(draw.bones[2u * i], draw.bones[2u * i + 1u]);
}

// p' = r p r* + 2 d r*: rotation by the unit real part, then the
// translation 2 (r.w d⃗ − d.w r⃗ + r⃗ × d⃗).
fn transform(q: DualQuat, p: vec3<f32>) -> vec3<f32> {
    let r = q.real;
    let d = q.dual;
    let rotated = p + 2.0 * cross(r.xyz, cross(r.xyz, p) + r.w * p);
    let t = 2.0 * (r.w * d.xyz - d.w * r.xyz + cross(r.xyz, d.xyz));
    return rotated + t;
}

// Kavan's DLB: q and −q are one transform, so bring b to a's hemisphere
// before the weighted sum, then divide by the real part's norm.
fn blend(a: DualQuat, b: DualQuat, wa: f32, wb_in: f32) -> DualQuat {
    var wb = wb_in;
    if (dot(a.real, b.real) < 0.0) {
        wb = -wb;
    }
    let real = a.real * wa + b.real * wb;
    let dual = a.dual * wa + b.dual * wb;
    let norm = length(real);
    if (norm <= 1.0e-7) {
        return a;
    }
    return DualQuat(real / norm, dual / norm);
}

@vertex
fn vs_main(v: VertexIn) -> VertexOut {
    let p = vec3<f32>(v.position, 0.0);
    let a = bone(v.bones.x);
    let b = bone(v.bones.y);
    var moved: vec3<f32>;
    if (draw.params.y < 0.5) {
        moved = transform(blend(a, b, v.weights.x, v.weights.y), p);
    } else {
        // Linear blend skinning: the weighted mean of the moved points.
        moved = transform(a, p) * v.weights.x + transform(b, p) * v.weights.y;
    }
    // The far side one layer behind the front (see gpu.rs: each layer is
    // drawn at its own depth, so overlaps inside a layer blend once).
    var depth = draw.params.x;
    if (v.shade != SHADE_FAR) {
        depth = depth - globals.misc.x;
    }
    var out: VertexOut;
    out.clip = vec4<f32>(
        moved.x * globals.view.x + globals.view.z,
        moved.y * globals.view.y + globals.view.w,
        depth,
        1.0,
    );
    let c = globals.palette[min(v.shade, 7u)];
    let alpha = c.a * draw.params.w;
    // Premultiplied: the blend state is (One, OneMinusSrcAlpha).
    out.colour = vec4<f32>(c.rgb * alpha, alpha);
    out.along = v.along;
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    // The trail shows only what the pen had drawn by `until`.
    if (in.along > draw.params.z) {
        discard;
    }
    return in.colour;
}
