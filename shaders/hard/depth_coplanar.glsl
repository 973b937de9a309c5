// Scene hard case (toolchain/precision/scenes.py): depth precision. Two nearly coplanar quads (per
// instance: z offset and colour), the back one (blue) drawn first, the front one (red) second with
// depth=less; near 0.01, far 1e5. Where the depth buffer cannot separate them the blue one shows.
@module depth_coplanar
@ctype mat4 float[16]

@pipeline depth_coplanar cull=none depth=less depth_write=true
@pipeline depth_coplanar buffer[1].step=instance attr.inst_offset.buffer=1 attr.inst_color.buffer=1

@vs vs
layout(binding=0) uniform VsParams {
    mat4 model;
    mat4 view;
    mat4 projection;
};

in vec3 position;
in vec3 inst_offset;   // per instance
in vec4 inst_color;    // per instance
out vec4 v_color;

void main() {
    v_color = inst_color;
    gl_Position = projection * view * (model * vec4(position, 1.0) + vec4(inst_offset, 0.0));
}
@end

@fs fs
in vec4 v_color;
out vec4 frag_color;

void main() {
    frag_color = v_color;
}
@end

@program depth_coplanar vs fs
