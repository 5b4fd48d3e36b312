#version 330 core
// One instanced quad per point: the quad's corner comes from a 4-vertex strip, the point's
// position and colour from per-instance attributes.
layout(location = 0) in vec2 corner;    // in [-1, 1]^2
layout(location = 1) in vec2 position;  // point in the unit square
layout(location = 2) in vec4 color;     // RGBA8, normalised; alpha 0 hides the point

uniform vec2 domain_to_ndc_scale;   // unit square -> normalised device coordinates
uniform vec2 domain_to_ndc_offset;
uniform vec2 tile_offset;           // (0,0) for the set itself, +-1 for the 3x3 tiling preview
uniform vec2 radius_ndc;            // sprite radius, in NDC units along x and y
uniform float tile_alpha;           // outer tiles of the preview are dimmed

out vec2 v_corner;
out vec4 v_color;

void main() {
    v_corner = corner;
    v_color = vec4(color.rgb, color.a * tile_alpha);
    vec2 center = (position + tile_offset) * domain_to_ndc_scale + domain_to_ndc_offset;
    // Hidden points go behind the far plane rather than through a branch in the fragment stage.
    float hidden = color.a > 0.0 ? 0.0 : 1.0;
    gl_Position = vec4(center + corner * radius_ndc, 2.0 * hidden, 1.0);
}
