// The resolve of a partial redraw (crates/render/src/headless.rs,
// `Offscreen::submit_changed`): each pixel of the region becomes the mean
// of its samples, as the render pass's own resolve makes it. A render
// pass resolves its whole target, which on a software rasterizer costs
// more than drawing the small region a playing character moves through;
// this resolves the region alone. Two triangles cover the region exactly
// (as in clear.wgsl: lavapipe paints past a scissor's edge for a triangle
// over the whole target).

struct Region {
    // The region in normalised device coordinates: left, top, right, bottom.
    rect: vec4<f32>,
};

@group(0) @binding(0) var<uniform> region: Region;
@group(0) @binding(1) var samples: texture_multisampled_2d<f32>;

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let corner = array<vec2<u32>, 6>(
        vec2<u32>(0u, 0u), vec2<u32>(1u, 0u), vec2<u32>(0u, 1u),
        vec2<u32>(0u, 1u), vec2<u32>(1u, 0u), vec2<u32>(1u, 1u),
    )[i];
    let x = select(region.rect.x, region.rect.z, corner.x == 1u);
    let y = select(region.rect.y, region.rect.w, corner.y == 1u);
    return vec4<f32>(x, y, 0.0, 1.0);
}

@fragment
fn fs_main(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let at = vec2<i32>(floor(position.xy));
    let n = textureNumSamples(samples);
    // Summed in sample order, then scaled: the resolve's own arithmetic.
    var sum = vec4<f32>(0.0);
    for (var k = 0u; k < n; k = k + 1u) {
        sum = sum + textureLoad(samples, at, i32(k));
    }
    return sum * (1.0 / f32(n));
}
