// feature: sample_index
// cannot: essl300 sample_index
// cannot: hlsl5 sample_position
// cannot: hlsl6 sample_position
// cannot: wgsl sample_position
// Per-sample shading: gl_SampleID and gl_SamplePosition make the shader run once per sample.
#version 450

layout(location = 0) in vec3 inColor;
layout(location = 0) out vec4 outColor;

void main() {
    vec2 p = gl_SamplePosition - vec2(0.5);
    float edge = float(gl_SampleID & 1) * 0.1;
    outColor = vec4(inColor * (1.0 - dot(p, p)) + edge, 1.0);
}
