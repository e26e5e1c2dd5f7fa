// The resolve of a partial redraw (crates/render/src/headless.rs,
// `Offscreen::submit_changed`): each pixel of the region becomes the mean
// of its samples, as the render pass's own resolve makes it. A render
// pass resolves its whole target, which on a software rasterizer costs
// more than drawing the small region a playing character moves through;
// this resolves the region alone, covered exactly (rect.wgsl).

struct Region {
    // The region in normalised device coordinates: left, top, right, bottom.
    rect: vec4<f32>,
};

@group(0) @binding(0) var<uniform> region: Region;
@group(0) @binding(1) var samples: texture_multisampled_2d<f32>;

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    return rect_corner(region.rect, i, 0.0);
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
