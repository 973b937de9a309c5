// Test program for the pipeline descriptors (tests/test_descriptors.py): per-instance data in a
// second vertex buffer (one attribute as 4 x unorm8), alpha blending, a separate texture + sampler.
// The test's mesh also provides normals, which this program never reads (a warning, not an error).
@module instanced

@pipeline instanced blend=alpha cull=back front=cw depth=less_equal depth_write=false
@pipeline instanced attr.offset.buffer=1 attr.tint.buffer=1 attr.tint=unorm8x4
@pipeline instanced buffer[1].step=instance

@vs vs
layout(binding=0) uniform Params {
    mat4 mvp;
} params;
in vec3 position;
in vec2 uv;
in vec3 offset;   // per instance
in vec4 tint;     // per instance, 4 x unorm8
out vec2 v_uv;
out vec4 v_tint;

void main() {
    v_uv = uv;
    v_tint = tint;
    gl_Position = params.mvp * vec4(position + offset, 1.0);
}
@end

@fs fs
layout(binding=0) uniform texture2D tex;
layout(binding=0) uniform sampler smp;
in vec2 v_uv;
in vec4 v_tint;
out vec4 frag_color;

void main() {
    frag_color = texture(sampler2D(tex, smp), v_uv) * v_tint;
}
@end

@program instanced vs fs
