#version 330 core
// Density in the red channel, normalised to [0, 1]; shown as a faint warm grey.
in vec2 v_uv;

uniform sampler2D density;
uniform float opacity;
uniform vec3 tint;

out vec4 frag_color;

void main() {
    float d = texture(density, v_uv).r;
    frag_color = vec4(tint * d, opacity);
}
