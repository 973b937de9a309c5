// A translucent, softly-edged quad over the clear colour: alpha blending, no depth writes.
@module alpha_blend
@ctype mat4 float[16]
@ctype vec4 float[4]

@pipeline alpha_blend blend=alpha cull=none depth=less depth_write=false

@vs vs
layout(binding=0) uniform VsParams {
    mat4 mvp;
};

in vec3 position;
in vec2 uv;
out vec2 v_uv;

void main() {
    v_uv = uv;
    gl_Position = mvp * vec4(position, 1.0);
}
@end

@fs fs
layout(binding=1) uniform FsParams {
    vec4 color;        // rgb + base alpha
    float edge_softness;
};

in vec2 v_uv;
out vec4 frag_color;

void main() {
    // Alpha falls off towards the quad's edges; the centre keeps the base alpha.
    vec2 d = abs(v_uv - 0.5) * 2.0;
    float edge = max(d.x, d.y);
    float a = color.a * (1.0 - smoothstep(1.0 - edge_softness, 1.0, edge));
    frag_color = vec4(color.rgb, a);
}
@end

@program alpha_blend vs fs
