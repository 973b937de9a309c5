// A scrolling textured quad: SEPARATE texture and sampler objects (sokol-shdc style),
// combined at the call site with sampler2D(tex, smp).
@module textured_separate
@ctype mat4 float[16]

@pipeline textured_separate cull=back front=ccw depth=less

@vs vs
layout(binding=0) uniform VsParams {
    mat4 mvp;
    vec2 uv_scale;
    vec2 scroll;
    float time;
} u;

in vec3 position;
in vec2 uv;
out vec2 v_uv;

void main() {
    v_uv = uv * u.uv_scale + u.scroll * u.time;
    gl_Position = u.mvp * vec4(position, 1.0);
}
@end

@fs fs
layout(binding=0) uniform texture2D tex;
layout(binding=0) uniform sampler smp;

in vec2 v_uv;
out vec4 frag_color;

void main() {
    frag_color = texture(sampler2D(tex, smp), v_uv);
}
@end

@program textured_separate vs fs
