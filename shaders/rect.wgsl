// A rectangle from the vertex index alone, shared by clear.wgsl and
// resolve.wgsl (each is compiled with this file in front of it). Two
// triangles cover the rectangle exactly: a triangle over the whole target,
// left to the scissor, is painted a column past the scissor's left edge on
// lavapipe.

// Corner `i` (0 1 2, 2 1 3) of `rect` (normalised device coordinates:
// left, top, right, bottom), at depth `z`.
fn rect_corner(rect: vec4<f32>, i: u32, z: f32) -> vec4<f32> {
    let corner = array<vec2<u32>, 6>(
        vec2<u32>(0u, 0u), vec2<u32>(1u, 0u), vec2<u32>(0u, 1u),
        vec2<u32>(0u, 1u), vec2<u32>(1u, 0u), vec2<u32>(1u, 1u),
    )[i];
    let x = select(rect.x, rect.z, corner.x == 1u);
    let y = select(rect.y, rect.w, corner.y == 1u);
    return vec4<f32>(x, y, z, 1.0);
}
