// texture() (an implicit-derivative sample) in control flow that depends on a varying. WGSL requires
// uniform control flow there; naga does not enforce it, Tint (Chromium's WebGPU) does ("'textureSample'
// must only be called from uniform control flow") unless the module turns the check off: Prism's WGSL
// starts with `diagnostic(off, derivative_uniformity);` (tests/test_browser.py).
@module nonuniform_sample

@pipeline nonuniform_sample cull=back front=ccw

@vs vs
layout(binding=0) uniform VsParams {
    mat4 mvp;
} u;

in vec3 position;
in vec2 uv;
out vec2 v_uv;

void main() {
    v_uv = uv;
    gl_Position = u.mvp * vec4(position, 1.0);
}
@end

@fs fs
layout(binding=0) uniform texture2D tex;
layout(binding=0) uniform sampler smp;

in vec2 v_uv;
out vec4 frag_color;

void main() {
    frag_color = vec4(0.2, 0.4, 0.8, 1.0);
    if (v_uv.x > 0.5) {
        frag_color = texture(sampler2D(tex, smp), v_uv * 2.0);
    }
}
@end

@program nonuniform_sample vs fs
