// feature: nonuniform_sample separate_texture_sampler
// A sokol fragment shader that samples a texture inside a varying-dependent branch.
@module sokol_nonuniform

@vs vs
in vec2 position;
in vec2 texcoord0;
out vec2 uv;
void main() {
    gl_Position = vec4(position, 0.0, 1.0);
    uv = texcoord0;
}
@end

@fs fs
layout(binding=0) uniform texture2D tex;
layout(binding=0) uniform sampler smp;
in vec2 uv;
out vec4 frag_color;
void main() {
    vec4 c = vec4(uv, 0.0, 1.0);
    if (uv.x > 0.5) {
        c = texture(sampler2D(tex, smp), uv);
    }
    frag_color = c;
}
@end

@program nonuniform vs fs
