// feature: combined_image_sampler uniform_block
// The sokol texcube sample: a textured cube through a combined sampler2D.
@module sokol_texcube
@ctype mat4 float[16]

@vs vs
layout(binding=0) uniform vs_params {
    mat4 mvp;
};
in vec4 pos;
in vec4 color0;
in vec2 texcoord0;
out vec4 color;
out vec2 uv;
void main() {
    gl_Position = mvp * pos;
    color = color0;
    uv = texcoord0 * 5.0;
}
@end

@fs fs
layout(binding=0) uniform sampler2D tex;
in vec4 color;
in vec2 uv;
out vec4 frag_color;
void main() {
    frag_color = texture(tex, uv) * color;
}
@end

@program texcube vs fs
