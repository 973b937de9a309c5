// A checkerboard-textured, lit cube: a GL-style COMBINED image sampler (sampler2D), which
// Prism splits into a texture + sampler for WGSL/MSL. Lighting comes from an @include'd file.
@module textured_combined
@ctype mat4 float[16]
@ctype vec3 float[3]

@pipeline textured_combined cull=back front=ccw depth=less depth_write=true

@include include/lighting.glsl

@vs vs
layout(binding=0) uniform VsParams {
    mat4 model;
    mat4 view;
    mat4 projection;
};

in vec3 position;
in vec3 normal;
in vec2 uv;
out vec3 v_normal;
out vec2 v_uv;

void main() {
    v_normal = mat3(model) * normal;
    v_uv = uv;
    gl_Position = projection * view * model * vec4(position, 1.0);
}
@end

@fs fs
@include_block lighting
layout(binding=0) uniform sampler2D tex;
layout(binding=1) uniform FsParams {
    vec3 light_dir;
    float ambient;
};

in vec3 v_normal;
in vec2 v_uv;
out vec4 frag_color;

void main() {
    vec4 albedo = texture(tex, v_uv);
    vec3 c = shade_lambert(normalize(v_normal), normalize(light_dir), albedo.rgb, ambient);
    frag_color = vec4(c, 1.0);
}
@end

@program textured_combined vs fs
