// Paper over a region of the canvas: the clear of a partial redraw
// (crates/render/src/gpu.rs, `Renderer::draw_region`), over the region's
// rectangle exactly (rect.wgsl). Depth 1.0 is the depth buffer's clear
// value, so the strokes drawn after it test as after a clear.

struct Paper {
    colour: vec4<f32>,
    // The region in normalised device coordinates: left, top, right, bottom.
    rect: vec4<f32>,
};

@group(0) @binding(0) var<uniform> paper: Paper;

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    return rect_corner(paper.rect, i, 1.0);
}

@fragment
fn fs_main() -> @location(0) vec4<f32> {
    return paper.colour;
}
