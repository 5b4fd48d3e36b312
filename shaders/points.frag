#version 330 core
// A disc with an antialiased edge and a slightly darker rim, so that touching points stay
// distinguishable.
in vec2 v_corner;
in vec4 v_color;

uniform float edge_softness;  // width of the antialiased edge, as a fraction of the radius

out vec4 frag_color;

void main() {
    float r = length(v_corner);
    float coverage = 1.0 - smoothstep(1.0 - edge_softness, 1.0, r);
    if (coverage <= 0.0) discard;
    float rim = smoothstep(0.55, 1.0, r);
    vec3 rgb = mix(v_color.rgb, v_color.rgb * 0.55, rim * 0.6);
    frag_color = vec4(rgb, v_color.a * coverage);
}
