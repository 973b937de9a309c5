// Two programs sharing one vertex stage (as sokol-shdc allows): a flat-coloured "solid" and a
// "stripes" program with a procedural pattern. The scene renders "stripes".
@module two_programs
@ctype mat4 float[16]
@ctype vec4 float[4]

@pipeline solid cull=back front=ccw depth=less depth_write=true
@pipeline stripes cull=back front=ccw depth=less depth_write=true

@block params
layout(binding=0) uniform Params {
    mat4 mvp;
    vec4 color_a;
    vec4 color_b;
    float stripe_count;
    float time;
} params;
@end

@vs vs
@include_block params
in vec3 position;
in vec2 uv;
out vec2 v_uv;

void main() {
    v_uv = uv;
    gl_Position = params.mvp * vec4(position, 1.0);
}
@end

@fs fs_solid
@include_block params
in vec2 v_uv;
out vec4 frag_color;

void main() {
    frag_color = params.color_a;
}
@end

@fs fs_stripes
@include_block params
in vec2 v_uv;
out vec4 frag_color;

void main() {
    float s = sin((v_uv.x + v_uv.y) * params.stripe_count * 3.14159265 + params.time * 2.0);
    frag_color = mix(params.color_a, params.color_b, step(0.0, s));
}
@end

@program solid vs fs_solid
@program stripes vs fs_stripes
