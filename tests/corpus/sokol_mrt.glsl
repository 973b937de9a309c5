// feature: mrt_outputs
// The sokol mrt sample's offscreen pass: three colour attachments from one fragment shader.
@module sokol_mrt
@ctype mat4 float[16]

@vs vs_offscreen
layout(binding=0) uniform offscreen_params {
    mat4 mvp;
};
in vec4 pos;
in float bright;
out float b;
void main() {
    gl_Position = mvp * pos;
    b = bright;
}
@end

@fs fs_offscreen
in float b;
layout(location=0) out vec4 frag_color_0;
layout(location=1) out vec4 frag_color_1;
layout(location=2) out vec4 frag_color_2;
void main() {
    frag_color_0 = vec4(b, 0.0, 0.0, 1.0);
    frag_color_1 = vec4(0.0, b, 0.0, 1.0);
    frag_color_2 = vec4(0.0, 0.0, b, 1.0);
}
@end

@program offscreen vs_offscreen fs_offscreen
