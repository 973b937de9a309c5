// A post-processing style pass: fullscreen triangle (no vertex buffer), separate texture and
// sampler, an 8-tap blur whose weights/offsets live in a `vec4 weights[8]` uniform array.
@module fullscreen_blur

@pipeline fullscreen_blur cull=none depth=none

@vs vs
out vec2 v_uv;

void main() {
    vec2 p = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2));
    v_uv = vec2(p.x, 1.0 - p.y);   // texture space: v = 0 at the top of the screen
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
@end

@fs fs
layout(binding=0) uniform BlurParams {
    vec4 weights[8];   // x = weight, y = tap offset in texels
    vec2 direction;    // blur direction in uv units per texel
    int taps;
} blur;
layout(binding=1) uniform texture2D src;
layout(binding=1) uniform sampler src_smp;

in vec2 v_uv;
out vec4 frag_color;

void main() {
    vec4 acc = texture(sampler2D(src, src_smp), v_uv) * blur.weights[0].x;
    for (int i = 1; i < 8; i++) {
        if (i >= blur.taps) {
            break;
        }
        vec2 o = blur.direction * blur.weights[i].y;
        acc += texture(sampler2D(src, src_smp), v_uv + o) * blur.weights[i].x;
        acc += texture(sampler2D(src, src_smp), v_uv - o) * blur.weights[i].x;
    }
    frag_color = vec4(acc.rgb, 1.0);
}
@end

@program fullscreen_blur vs fs
