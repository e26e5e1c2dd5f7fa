// Paper over a region of the canvas: the clear of a partial redraw
// (crates/render/src/gpu.rs, `Renderer::draw_region`). Two triangles cover
// the region's rectangle exactly (a triangle over the whole target, left
// to the scissor, painted a column past the scissor's left edge on
// lavapipe). Depth 1.0 is the depth buffer's clear value, so the strokes
// drawn after it test as after a clear.

struct Paper {
    colour: vec4<f32>,
    // The region in normalised device coordinates: left, top, right, bottom.
    rect: vec4<f32>,
};

@group(0) @binding(0) var<uniform> paper: Paper;

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    // Corners 0 1 2, 2 1 3 of the rectangle.
    let corner = array<vec2<u32>, 6>(
        vec2<u32>(0u, 0u), vec2<u32>(1u, 0u), vec2<u32>(0u, 1u),
        vec2<u32>(0u, 1u), vec2<u32>(1u, 0u), vec2<u32>(1u, 1u),
    )[i];
    let x = select(paper.rect.x, paper.rect.z, corner.x == 1u);
    let y = select(paper.rect.y, paper.rect.w, corner.y == 1u);
    return vec4<f32>(x, y, 1.0, 1.0);
}

@fragment
fn fs_main() -> @location(0) vec4<f32> {
    return paper.colour;
}
