#version 330 core
// One point sprite per point (GL_POINTS: one vertex each, four times fewer than instanced
// quads, which matters where the vertex stage runs on the CPU: llvmpipe).
layout(location = 1) in vec2 position;  // point in the unit square
layout(location = 2) in vec4 color;     // RGBA8, normalised; alpha 0 hides the point

uniform vec2 domain_to_ndc_scale;   // unit square -> normalised device coordinates
uniform vec2 domain_to_ndc_offset;
uniform vec2 tile_offset;           // (0,0) for the set itself, +-1 for the 3x3 tiling preview
uniform float point_size;           // sprite diameter in pixels, antialiased edge included
uniform float tile_alpha;           // outer tiles of the preview are dimmed
uniform float density_alpha;        // below a pixel-sized sprite, coverage becomes opacity

out vec4 v_color;

void main() {
    v_color = vec4(color.rgb, color.a * tile_alpha * density_alpha);
    vec2 center = (position + tile_offset) * domain_to_ndc_scale + domain_to_ndc_offset;
    // Hidden points go behind the far plane rather than through a branch in the fragment stage.
    float hidden = color.a > 0.0 ? 0.0 : 1.0;
    gl_Position = vec4(center, 2.0 * hidden, 1.0);
    gl_PointSize = point_size;
}
