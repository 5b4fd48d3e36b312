#version 330 core
// The target density drawn under the points: one quad over the unit square (per tile).
layout(location = 0) in vec2 corner;  // in [-1, 1]^2

uniform vec2 domain_to_ndc_scale;
uniform vec2 domain_to_ndc_offset;
uniform vec2 tile_offset;

out vec2 v_uv;

void main() {
    vec2 unit = corner * 0.5 + 0.5;
    // Image row 0 is the top of the domain (y = 1), as in the target's density.
    v_uv = vec2(unit.x, 1.0 - unit.y);
    gl_Position = vec4((unit + tile_offset) * domain_to_ndc_scale + domain_to_ndc_offset, 0.0, 1.0);
}
