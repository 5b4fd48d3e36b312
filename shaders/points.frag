#version 330 core
// A disc with an antialiased edge and, on sprites large enough to show it, a slightly darker
// rim, so that touching points stay distinguishable.
in vec4 v_color;

uniform float edge_softness;  // width of the antialiased edge, as a fraction of the radius
uniform float rim_strength;   // 0 on small sprites, where a rim would only darken them
uniform int blend_mode;       // 0 over the canvas, 1 ink multiplied on paper, 2 light added

out vec4 frag_color;

void main() {
    float r = length(gl_PointCoord * 2.0 - 1.0);
    float coverage = 1.0 - smoothstep(1.0 - edge_softness, 1.0, r);
    if (coverage <= 0.0) discard;
    float rim = smoothstep(0.55, 1.0, r);
    vec3 rgb = mix(v_color.rgb, v_color.rgb * 0.55, rim * rim_strength);
    float alpha = v_color.a * coverage;
    if (blend_mode == 1)
        frag_color = vec4(mix(vec3(1.0), rgb, alpha), 1.0);  // blended as dst * src
    else
        frag_color = vec4(rgb, alpha);
}
